//! The Spine export read back by an independent runtime (the `spine2d` crate, not one of
//! Esoteric's): every bone's world transform is toonbend's pose, every limb mesh's vertices lie
//! on toonbend's own bent geometry (the `toonbend-geometry/1` frame), a frame drawn from the
//! runtime's meshes and the atlas page looks like `toonbend still`, and `import-spine` of the
//! export poses like the rig exported.

use std::sync::Arc;

use glam::Vec2;
use spine2d::{AnimationState, AnimationStateData, Atlas, Physics, Skeleton, SkeletonData};
use tiny_skia::{FillRule, FilterQuality, Paint, PathBuilder, Pattern, Pixmap, SpreadMode, Transform};

use crate::support::{compare_images, root, straight_rgba};
use toonbend::export::spine::{SpineFiles, SpineOptions, spine_files};
use toonbend::export::{FrameGeometry, frame_geometry};
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::{Rig, SolveOptions, sample};

fn walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

/// The still's settings without the stage (the runtime draws the character alone).
fn settings() -> RenderSettings {
    RenderSettings {
        width: 512,
        height: 512,
        ground: None,
        shadows: false,
        ..RenderSettings::default()
    }
}

fn renderers(rig: &Rig) -> Vec<ClipRenderer<'_>> {
    rig.clips()
        .iter()
        .map(|c| {
            let id = rig.clip_id(c.name()).unwrap();
            ClipRenderer::new(rig, id, &SolveOptions::default(), &settings()).unwrap()
        })
        .collect()
}

fn export(rig: &Rig) -> SpineFiles {
    let options = SpineOptions {
        name: "walker".into(),
        texels_per_unit: None,
    };
    spine_files(&renderers(rig), &options).unwrap()
}

/// The runtime's skeleton posed at `time` of `animation`.
fn posed(data: &Arc<SkeletonData>, animation: &str, time: f32) -> Skeleton {
    let mut skeleton = Skeleton::new(data.clone());
    skeleton.set_to_setup_pose();
    let mut state = AnimationState::new(AnimationStateData::new(data.clone()));
    state.set_animation(0, animation, false).unwrap();
    state.update(time);
    state.apply(&mut skeleton);
    skeleton.update_world_transform_with_physics(Physics::None);
    skeleton
}

fn distance_to_runs<'a>(p: Vec2, runs: impl Iterator<Item = (&'a [[f32; 2]], bool)>) -> f32 {
    let mut best = f32::INFINITY;
    for (points, closed) in runs {
        let n = points.len();
        let segments = if closed { n } else { n.saturating_sub(1) };
        for i in 0..segments {
            let a = Vec2::from(points[i]);
            let b = Vec2::from(points[(i + 1) % n]);
            best = best.min(toonbend::geom::distance_to_segment(p, a, b));
        }
        if n == 1 {
            best = best.min(p.distance(Vec2::from(points[0])));
        }
    }
    best
}

/// Every outline a stroke's geometry has: its centreline, its fill and its ink.
fn outlines(g: &toonbend::export::StrokeGeometry) -> impl Iterator<Item = (&[[f32; 2]], bool)> {
    g.centreline
        .iter()
        .map(|r| (&r.points[..], r.closed))
        .chain(g.fill_polygons.iter().map(|p| (&p[..], true)))
        .chain(g.ink_polygons.iter().map(|p| (&p[..], true)))
}

#[test]
fn the_runtime_poses_every_bone_and_mesh_on_toonbends_geometry() {
    let rig = walker();
    let files = export(&rig);
    let data = SkeletonData::from_json_str(&files.json).expect("spine2d reads the export");
    assert_eq!(data.spine_version.as_deref(), Some("4.2.00"));
    assert_eq!(data.bones.len(), rig.bones().len());
    assert_eq!(data.slots.len(), rig.strokes().len());
    let mut meshes_checked = 0;
    let mut worst_px = 0.0f32;
    let mut worst_bone = 0.0f32;
    for r in renderers(&rig) {
        let clip = rig.clip(r.clip());
        let looping = clip.looping();
        let frames = r.frames();
        for f in 0..frames {
            let time = f as f32 / rig.fps();
            let skeleton = posed(&data, clip.name(), time);
            // Bones: where they start, and their axes (x scaled by the stretch).
            let pose = sample(&rig, Some(r.clip()), f as f32);
            for (k, b) in skeleton.bones.iter().enumerate() {
                let p = pose.bones[k];
                let axis = Vec2::from_angle(p.angle);
                let off = [
                    b.world_x - p.start.x,
                    b.world_y - p.start.y,
                    b.a - axis.x * p.stretch,
                    b.c - axis.y * p.stretch,
                    b.b + axis.y,
                    b.d - axis.x,
                ]
                .map(f32::abs)
                .into_iter()
                .fold(0.0, f32::max);
                worst_bone = worst_bone.max(off);
                assert!(
                    off < 1e-3,
                    "{} frame {f}: bone {} is off by {off}",
                    clip.name(),
                    rig.bones()[k].name()
                );
            }
            // Meshes: every vertex of a limb's strip on the frame's bent outlines.
            let geometry: FrameGeometry = frame_geometry(&r, f).unwrap();
            let px = r.scale();
            for (i, slot) in skeleton.slots.iter().enumerate() {
                let name = &data.slots[slot.data_index()].name;
                let Some(vertices) = skeleton.slot_vertex_attachment_world_vertices(i) else {
                    continue;
                };
                let g = geometry.strokes.iter().find(|s| s.name == *name).unwrap();
                if g.kind != "limb" {
                    continue;
                }
                meshes_checked += 1;
                for v in vertices.chunks(2) {
                    let d = distance_to_runs(Vec2::new(v[0], v[1]), outlines(g)) * px;
                    worst_px = worst_px.max(d);
                    assert!(
                        d <= 0.5,
                        "{} frame {f}: a vertex of {name} is {d:.3} px off its outlines",
                        clip.name()
                    );
                }
            }
        }
        let _ = looping;
    }
    assert!(meshes_checked >= 4 * 28, "only {meshes_checked} meshes checked");
    println!("worst bone {worst_bone:e}, worst mesh vertex {worst_px:.3} px");
}

/// Premultiplied page pixels from the exported PNG.
fn page(files: &SpineFiles) -> Pixmap {
    let img = image::load_from_memory(&files.png).unwrap().to_rgba8();
    let mut data = Vec::with_capacity(img.len());
    for p in img.pixels() {
        let a = u16::from(p[3]);
        for c in 0..3 {
            data.push(((u16::from(p[c]) * a + 127) / 255) as u8);
        }
        data.push(p[3]);
    }
    Pixmap::from_vec(
        data,
        tiny_skia::IntSize::from_wh(img.width(), img.height()).unwrap(),
    )
    .unwrap()
}

/// The runtime's draw list of `skeleton` rasterized with the atlas page, through `to_canvas`,
/// supersampled `ss` times and box-filtered down (no seams between triangles).
fn draw(
    skeleton: &Skeleton,
    atlas: &Atlas,
    page: &Pixmap,
    to_canvas: Transform,
    background: tiny_skia::Color,
    ss: u32,
) -> Pixmap {
    let list = spine2d::build_draw_list_with_atlas(skeleton, atlas);
    let (w, h) = (512 * ss, 512 * ss);
    let mut big = Pixmap::new(w, h).unwrap();
    big.fill(background);
    let to_big = to_canvas.post_scale(ss as f32, ss as f32);
    let (pw, ph) = (page.width() as f32, page.height() as f32);
    for d in &list.draws {
        for t in list.indices[d.first_index..d.first_index + d.index_count].chunks(3) {
            let v = [t[0], t[1], t[2]].map(|i| list.vertices[i as usize]);
            let screen = v.map(|v| {
                let mut p = [tiny_skia::Point::from_xy(v.position[0], v.position[1])];
                to_big.map_points(&mut p);
                p[0]
            });
            let tex = v.map(|v| (v.uv[0] * pw, v.uv[1] * ph));
            // The affine map from page pixels to canvas pixels that takes tex to screen.
            let (t0, t1, t2) = (tex[0], tex[1], tex[2]);
            let det = (t1.0 - t0.0) * (t2.1 - t0.1) - (t2.0 - t0.0) * (t1.1 - t0.1);
            if det.abs() < 1e-9 {
                continue;
            }
            let inv = |ex: f32, ey: f32| {
                // Solve [t1-t0, t2-t0] * [a; b] = e.
                let a = (ex * (t2.1 - t0.1) - ey * (t2.0 - t0.0)) / det;
                let b = ((t1.0 - t0.0) * ey - (t1.1 - t0.1) * ex) / det;
                (a, b)
            };
            let (s0, s1, s2) = (screen[0], screen[1], screen[2]);
            // Texture unit x and y through the triangle.
            let (ax, bx) = inv(1.0, 0.0);
            let (ay, by) = inv(0.0, 1.0);
            let sx = (s1.x - s0.x) * ax + (s2.x - s0.x) * bx;
            let ky = (s1.y - s0.y) * ax + (s2.y - s0.y) * bx;
            let kx = (s1.x - s0.x) * ay + (s2.x - s0.x) * by;
            let sy = (s1.y - s0.y) * ay + (s2.y - s0.y) * by;
            let tx = s0.x - sx * t0.0 - kx * t0.1;
            let ty = s0.y - ky * t0.0 - sy * t0.1;
            let shader = Pattern::new(
                page.as_ref(),
                SpreadMode::Pad,
                FilterQuality::Bilinear,
                1.0,
                Transform::from_row(sx, ky, kx, sy, tx, ty),
            );
            let paint = Paint {
                shader,
                anti_alias: false,
                ..Paint::default()
            };
            let mut pb = PathBuilder::new();
            pb.move_to(s0.x, s0.y);
            pb.line_to(s1.x, s1.y);
            pb.line_to(s2.x, s2.y);
            pb.close();
            if let Some(path) = pb.finish() {
                big.fill_path(&path, &paint, FillRule::Winding, Transform::identity(), None);
            }
        }
    }
    // Box filter down to 512x512.
    let mut out = Pixmap::new(512, 512).unwrap();
    let n = ss * ss;
    for y in 0..512 {
        for x in 0..512 {
            let mut sum = [0u32; 4];
            for j in 0..ss {
                for i in 0..ss {
                    let c = big.pixel(x * ss + i, y * ss + j).unwrap();
                    sum[0] += u32::from(c.red());
                    sum[1] += u32::from(c.green());
                    sum[2] += u32::from(c.blue());
                    sum[3] += u32::from(c.alpha());
                }
            }
            let c = sum.map(|s| ((s + n / 2) / n) as u8);
            let px = tiny_skia::PremultipliedColorU8::from_rgba(c[0], c[1], c[2], c[3]).unwrap();
            out.pixels_mut()[(y * 512 + x) as usize] = px;
        }
    }
    out
}

#[test]
fn a_frame_drawn_from_the_runtimes_meshes_looks_like_the_still() {
    let rig = walker();
    let files = export(&rig);
    let data = SkeletonData::from_json_str(&files.json).unwrap();
    let atlas = Atlas::from_str(&files.atlas).expect("spine2d reads the atlas");
    let page = page(&files);
    let out = root().join("target/spine-export");
    std::fs::create_dir_all(&out).unwrap();
    for (clip, frame) in [("walk", 7), ("throw", 24)] {
        let id = rig.clip_id(clip).unwrap();
        // The export keeps end art (hands, shoes) on its own bone, as `--end-art rigid` draws
        // it: turning it with the limb's end would need a rotate timeline of its own.
        let rigid_ends = SolveOptions {
            follow_ends: false,
            ..SolveOptions::default()
        };
        let r = ClipRenderer::new(&rig, id, &rigid_ends, &settings()).unwrap();
        let expected = r.frame_pixmap(frame).unwrap();
        let skeleton = posed(&data, clip, frame as f32 / rig.fps());
        let bg = settings().background;
        let background = tiny_skia::Color::from_rgba8(bg.r, bg.g, bg.b, bg.a);
        let actual = draw(&skeleton, &atlas, &page, r.transform(frame), background, 3);
        let (e, a) = (straight_rgba(&expected), straight_rgba(&actual));
        e.save(out.join(format!("{clip}_{frame}_still.png"))).unwrap();
        a.save(out.join(format!("{clip}_{frame}_spine.png"))).unwrap();
        // 99% of the pixels within 16 levels.
        compare_images(&format!("spine_{clip}_{frame}"), &e, &a, 16, 512 * 512 / 100).unwrap();
    }
}

#[test]
fn import_spine_of_the_export_poses_like_the_walker() {
    let rig = walker();
    let files = export(&rig);
    let skeleton = toonbend::spine::read_skeleton(&files.json).unwrap();
    let imported =
        toonbend::spine::import(&skeleton, &toonbend::spine::SpineImportOptions::default()).unwrap();
    let back = Rig::from_json(&imported.to_json()).unwrap();
    assert_eq!(back.bones().len(), rig.bones().len());
    let mut worst = 0.0f32;
    for clip in rig.clips() {
        let (a, b) = (
            rig.clip_id(clip.name()).unwrap(),
            back.clip_id(clip.name()).unwrap(),
        );
        assert_eq!(back.clip(b).looping(), clip.looping(), "{}", clip.name());
        let last = if clip.looping() {
            clip.frames()
        } else {
            clip.frames() - 1
        };
        for f in 0..=last {
            let (p, q) = (sample(&rig, Some(a), f as f32), sample(&back, Some(b), f as f32));
            for (k, (x, y)) in p.bones.iter().zip(&q.bones).enumerate() {
                let off = x.start.distance(y.start).max(x.end.distance(y.end));
                worst = worst.max(off);
                assert!(
                    off < 1e-3,
                    "{} frame {f}: {} is {off} off",
                    clip.name(),
                    rig.bones()[k].name()
                );
            }
        }
    }
    println!("worst joint {worst:e}");
}
