//! A rig's bent animation as a skeleton Spine runtimes play (Spine 4.2 JSON, written from the
//! format as Esoteric publishes it), with its atlas (`NAME.atlas`) and one atlas page
//! (`NAME.png`) on which each stroke is drawn straight, with its ink, once, by the same
//! composition the PNG frames use.
//!
//! Every stroke is a slot, in drawing order, on its first bone. A stroke that never bends nor
//! stretches is a region attachment; any other is a mesh (a limb's a strip along its
//! centreline, see `mesh.rs`) with a deform timeline keyed on every frame, so a runtime plays
//! the exact bent shape. The bones and their motion come along, keyed on every frame too, so
//! the skeleton plays straight with its deform timelines removed. A bone whose parent
//! stretches takes only its parent's translation (`onlyTranslation`, its rotation keyed in
//! world space): Spine would carry a parent's stretch into its children's shape, toonbend
//! does not.

mod atlas;
mod error;
mod mesh;

pub use error::SpineExportError;

use glam::Vec2;
use serde_json::{Map, Value, json};

use self::atlas::{Atlas, Cell};
use self::mesh::Mesh;
use crate::anim::{BonePose, Pose};
use crate::bend::BoneArc;
use crate::geom::{ChainMap, DeformedStroke, PreparedRig};
use crate::render::ClipRenderer;
use crate::rig2d::{BoneId, Rig, StrokeKind, YAxis};
use crate::solve::BoneDeform;

/// The Spine version the JSON declares.
pub const SPINE_VERSION: &str = "4.2.00";

/// A stroke's art moves less than this (rig units, or a factor's change) on every frame: it
/// is rigid on its bone.
const RIGID: f32 = 1e-6;

/// The three files of a Spine export.
#[derive(Clone, Debug)]
pub struct SpineFiles {
    /// `NAME.json`: the skeleton and its animations.
    pub json: String,
    /// `NAME.atlas`: where each attachment's art is on the page.
    pub atlas: String,
    /// `NAME.png`: the atlas page.
    pub png: Vec<u8>,
}

/// Choices for [`spine_files`].
#[derive(Clone, Debug, PartialEq)]
pub struct SpineOptions {
    /// The skeleton's name: the files are `NAME.json`, `NAME.atlas`, `NAME.png`.
    pub name: String,
    /// Atlas pixels per rig unit. Default: twice the pixels per unit of the first clip's
    /// frames, so the art stays sharp at the size they are drawn at.
    pub texels_per_unit: Option<f32>,
}

/// A clip's name and every frame's pose and deformers.
type ClipFrames = (String, Vec<(Pose, Vec<BoneDeform>)>);

/// One stroke as exported.
struct Slot<'r> {
    index: usize,
    name: &'r str,
    bones: Vec<BoneId>,
    starts: Vec<f32>,
    /// The stroke drawn straight (chain-local).
    straight: DeformedStroke,
    cell: Cell,
    mesh: Option<Mesh>,
}

/// The Spine files of `renderers`' clips (one rig; each clip an animation, the first the
/// setup pose's companion), framed as the renderers frame them.
///
/// # Errors
/// A [`SpineExportError`].
pub fn spine_files(
    renderers: &[ClipRenderer<'_>],
    options: &SpineOptions,
) -> Result<SpineFiles, SpineExportError> {
    let first = renderers.first().ok_or(SpineExportError::NoClips)?;
    let rig = first.rig();
    if renderers.iter().any(|r| !std::ptr::eq(r.rig(), rig)) {
        return Err(SpineExportError::TwoRigs);
    }
    let m = match rig.y_axis() {
        YAxis::Up => 1.0,
        YAxis::Down => -1.0,
    };
    let texels = options.texels_per_unit.unwrap_or(2.0 * first.scale());
    let prepared = PreparedRig::new(rig);
    let setup = crate::anim::sample(rig, None, 0.0);
    let setup_deformers = straight_deformers(rig, &setup);

    // Every frame of every clip: its pose and deformers (a looping clip's last key is the next
    // cycle's first frame, so the animation loops seamlessly).
    let mut clips: Vec<ClipFrames> = Vec::new();
    for r in renderers {
        let clip = rig.clip(r.clip());
        let last = if clip.looping() {
            r.frames()
        } else {
            r.frames() - 1
        };
        let mut frames = Vec::with_capacity(last + 1);
        for f in 0..=last {
            let (pose, deformers, _) = r.deform(f)?;
            frames.push((pose, deformers));
        }
        clips.push((clip.name().to_string(), frames));
    }

    // Each stroke drawn straight, and what carries it.
    let mut slots = Vec::new();
    for index in rig.draw_order() {
        let stroke = &rig.strokes()[index];
        let bones = stroke.bones().to_vec();
        let mut starts = Vec::with_capacity(bones.len());
        let mut at = 0.0;
        for &b in &bones {
            starts.push(at);
            at += rig.bone(b).length();
        }
        let layout = chain_layout(rig, &setup_deformers, &bones, &starts);
        let frame = prepared.deform(&layout, 0.1 / texels);
        let straight = frame
            .strokes()
            .iter()
            .find(|s| s.stroke == index)
            .cloned()
            .expect("every stroke is deformed");
        let rigid = bones.len() == 1
            && clips.iter().all(|(_, frames)| {
                frames.iter().all(|(_, d)| {
                    let d = &d[bones[0].index()];
                    d.arc.bend() == 0.0
                        && d.blend.is_none()
                        && d.span.is_none()
                        && (d.pose.stretch - 1.0).abs() < RIGID
                })
            });
        let mesh = (!rigid).then(|| {
            let chain = ChainMap::new(&layout, &bones, &starts);
            let ink = if straight.style.ink.is_some() {
                straight.style.ink_width
            } else {
                0.0
            };
            match straight.kind {
                StrokeKind::Limb => {
                    Mesh::strip(&straight.centreline, straight.style.width, ink, &starts, &chain)
                }
                StrokeKind::Shape | StrokeKind::Line => {
                    let b = straight
                        .bounds()
                        .unwrap_or(crate::geom::Bounds::point(Vec2::ZERO));
                    let step = (0.5 * at / bones.len() as f32 / 8.0)
                        .max(1e-3)
                        .min(b.size().max_element().max(1e-3));
                    Mesh::grid(b.min, b.max, step)
                }
            }
        });
        let bounds = straight
            .bounds()
            .unwrap_or(crate::geom::Bounds::point(Vec2::ZERO));
        slots.push(Slot {
            index,
            name: stroke.name(),
            bones,
            starts,
            straight,
            cell: Cell::of(bounds, m, texels),
            mesh,
        });
    }
    let atlas = Atlas::pack(slots.iter_mut().map(|s| &mut s.cell), texels)?;
    let page = atlas.paint(slots.iter().map(|s| (&s.straight, &s.cell)), m);
    let png = crate::encode::encode_png(&page, crate::encode::PngCompression::default())?;

    let skeleton = skeleton_json(rig, &setup, &setup_deformers, &slots, &clips, &atlas, m, options);
    let mut json = serde_json::to_string(&skeleton).expect("plain data");
    json.push('\n');
    Ok(SpineFiles {
        json,
        atlas: atlas.text(
            &format!("{}.png", options.name),
            slots.iter().map(|s| (region_name(s.index), &s.cell)),
        ),
        png,
    })
}

/// The atlas region of stroke `index`: a name no atlas line can misread.
fn region_name(index: usize) -> String {
    format!("stroke_{index}")
}

/// Every bone's deformer on `pose`, straight.
fn straight_deformers(rig: &Rig, pose: &Pose) -> Vec<BoneDeform> {
    rig.bone_ids()
        .map(|b| {
            let p = *pose.bone(b);
            let front = rig.bone(b).bend().map_or(1.0, |s| s.front);
            BoneDeform {
                pose: p,
                arc: BoneArc::new(p.start, p.end, front, 0.0),
                blend: None,
                span: None,
                hose: None,
            }
        })
        .collect()
}

/// `base` with a chain's bones laid straight along x from the origin, as its art is drawn
/// on the atlas page.
fn chain_layout(rig: &Rig, base: &[BoneDeform], bones: &[BoneId], starts: &[f32]) -> Vec<BoneDeform> {
    let mut out = base.to_vec();
    for (&b, &x) in bones.iter().zip(starts) {
        let start = Vec2::new(x, 0.0);
        let end = Vec2::new(x + rig.bone(b).length(), 0.0);
        let d = &mut out[b.index()];
        d.pose = BonePose {
            start,
            end,
            angle: 0.0,
            stretch: 1.0,
        };
        let front = rig.bone(b).bend().map_or(1.0, |s| s.front);
        d.arc = BoneArc::new(start, end, front, 0.0);
        d.blend = None;
        d.span = None;
    }
    out
}

/// A bone in Spine's world axes on one frame: its start, its angle (radians) and its stretch.
#[derive(Clone, Copy)]
struct SpineBonePose {
    start: Vec2,
    angle: f32,
    stretch: f32,
}

impl SpineBonePose {
    fn of(p: &BonePose, m: f32) -> SpineBonePose {
        SpineBonePose {
            start: Vec2::new(p.start.x, m * p.start.y),
            angle: m * p.angle,
            stretch: p.stretch,
        }
    }

    /// A world point in the bone's Spine axes (its x scaled by the stretch).
    fn to_local(self, world: Vec2) -> Vec2 {
        let d = Vec2::from_angle(-self.angle).rotate(world - self.start);
        Vec2::new(d.x / self.stretch, d.y)
    }
}

fn round(v: f32) -> Value {
    // Six significant decimals keep the file small and every joint well inside 1e-3.
    let r = (f64::from(v) * 1e6).round() / 1e6;
    json!(r)
}

#[allow(clippy::too_many_arguments)]
fn skeleton_json(
    rig: &Rig,
    setup: &Pose,
    setup_deformers: &[BoneDeform],
    slots: &[Slot<'_>],
    clips: &[ClipFrames],
    atlas: &Atlas,
    m: f32,
    _options: &SpineOptions,
) -> Value {
    let spine_pose = |p: &Pose, b: BoneId| SpineBonePose::of(p.bone(b), m);
    // Bones whose parent stretches on some frame take only its translation.
    let stretches = |b: BoneId| {
        clips
            .iter()
            .any(|(_, f)| f.iter().any(|(p, _)| (p.bone(b).stretch - 1.0).abs() > RIGID))
    };
    let only_translation: Vec<bool> = rig
        .bone_ids()
        .map(|b| rig.bone(b).parent().is_some_and(stretches))
        .collect();
    // A bone's local values on a frame: where it starts in its parent's axes, and its angle
    // from its parent's (or its world angle when it takes only the translation).
    let local = |p: &Pose, b: BoneId| -> (Vec2, f32) {
        let me = spine_pose(p, b);
        match rig.bone(b).parent() {
            None => (me.start, me.angle),
            Some(q) => {
                let parent = spine_pose(p, q);
                let angle = if only_translation[b.index()] {
                    me.angle
                } else {
                    me.angle - parent.angle
                };
                (parent.to_local(me.start), angle)
            }
        }
    };
    let bones: Vec<Value> = rig
        .bone_ids()
        .map(|b| {
            let bone = rig.bone(b);
            let (at, angle) = local(setup, b);
            let mut o = Map::new();
            o.insert("name".into(), json!(bone.name()));
            if let Some(p) = bone.parent() {
                o.insert("parent".into(), json!(rig.bone(p).name()));
            }
            o.insert("length".into(), round(bone.length()));
            o.insert("x".into(), round(at.x));
            o.insert("y".into(), round(at.y));
            o.insert("rotation".into(), round(angle.to_degrees()));
            if only_translation[b.index()] {
                o.insert("inherit".into(), json!("onlyTranslation"));
            }
            Value::Object(o)
        })
        .collect();
    let slot_list: Vec<Value> = slots
        .iter()
        .map(|s| json!({ "name": s.name, "bone": rig.bone(s.bones[0]).name(), "attachment": region_name(s.index) }))
        .collect();

    // The attachments, and each mesh's vertices on the setup pose.
    let mut skin = Map::new();
    let mut setup_vertices: Vec<Vec<Vec2>> = Vec::new();
    for s in slots {
        let bone_setup = spine_pose(setup, s.bones[0]);
        let attachment = match &s.mesh {
            None => {
                let (min, max) = s.cell.local_bounds();
                let c = 0.5 * (min + max);
                json!({ "x": round(c.x), "y": round(c.y), "width": round(max.x - min.x), "height": round(max.y - min.y) })
            }
            Some(mesh) => {
                let vertices = mesh_world(mesh, setup_deformers, s, m, bone_setup);
                let uvs: Vec<Value> = mesh
                    .local
                    .iter()
                    .flat_map(|p| {
                        let uv = atlas.uv(&s.cell, Vec2::new(p.x, m * p.y));
                        [round(uv.x), round(uv.y)]
                    })
                    .collect();
                let flat: Vec<Value> = vertices.iter().flat_map(|v| [round(v.x), round(v.y)]).collect();
                let triangles: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
                setup_vertices.push(vertices);
                let (min, max) = s.cell.local_bounds();
                json!({
                    "type": "mesh",
                    "path": region_name(s.index),
                    "uvs": uvs,
                    "triangles": triangles,
                    "vertices": flat,
                    "hull": mesh.local.len(),
                    "width": round(max.x - min.x),
                    "height": round(max.y - min.y),
                })
            }
        };
        skin.insert(s.name.to_string(), json!({ region_name(s.index): attachment }));
    }

    let mut animations = Map::new();
    let fps = rig.fps();
    for (name, frames) in clips {
        let mut bone_timelines = Map::new();
        for b in rig.bone_ids() {
            let (at0, angle0) = local(setup, b);
            let mut rotate = Vec::new();
            let mut translate = Vec::new();
            let mut scale = Vec::new();
            let mut last: Option<f32> = None;
            for (i, (pose, _)) in frames.iter().enumerate() {
                let time = round(i as f32 / fps);
                let (at, angle) = local(pose, b);
                let mut r = wrap(angle - angle0);
                if let Some(l) = last {
                    r = l + wrap(r - l);
                }
                last = Some(r);
                rotate.push((time.clone(), r.to_degrees()));
                translate.push((time.clone(), at - at0));
                scale.push((time, pose.bone(b).stretch));
            }
            let mut t = Map::new();
            if rotate.iter().any(|(_, r)| r.abs() > RIGID) {
                t.insert(
                    "rotate".into(),
                    rotate
                        .into_iter()
                        .map(|(time, v)| json!({ "time": time, "value": round(v) }))
                        .collect(),
                );
            }
            if translate.iter().any(|(_, d)| d.abs().max_element() > RIGID) {
                t.insert(
                    "translate".into(),
                    translate
                        .into_iter()
                        .map(|(time, d)| json!({ "time": time, "x": round(d.x), "y": round(d.y) }))
                        .collect(),
                );
            }
            if scale.iter().any(|(_, s)| (s - 1.0).abs() > RIGID) {
                t.insert(
                    "scale".into(),
                    scale
                        .into_iter()
                        .map(|(time, s)| json!({ "time": time, "x": round(s), "y": 1 }))
                        .collect(),
                );
            }
            if !t.is_empty() {
                bone_timelines.insert(rig.bone(b).name().to_string(), Value::Object(t));
            }
        }
        let mut deforms = Map::new();
        let mut meshes = setup_vertices.iter();
        for s in slots {
            let Some(mesh) = &s.mesh else { continue };
            let rest = meshes.next().expect("one setup per mesh");
            let keys: Vec<Value> = frames
                .iter()
                .enumerate()
                .map(|(i, (pose, deformers))| {
                    let bone = spine_pose(pose, s.bones[0]);
                    let now = mesh_world(mesh, deformers, s, m, bone);
                    let offsets: Vec<Value> = now
                        .iter()
                        .zip(rest)
                        .flat_map(|(v, r)| [round(v.x - r.x), round(v.y - r.y)])
                        .collect();
                    json!({ "time": round(i as f32 / fps), "vertices": offsets })
                })
                .collect();
            deforms.insert(
                s.name.to_string(),
                json!({ region_name(s.index): { "deform": keys } }),
            );
        }
        let mut anim = Map::new();
        anim.insert("bones".into(), Value::Object(bone_timelines));
        if !deforms.is_empty() {
            anim.insert("attachments".into(), json!({ "default": deforms }));
        }
        animations.insert(name.clone(), Value::Object(anim));
    }

    json!({
        "skeleton": {
            "hash": "",
            "spine": SPINE_VERSION,
            "fps": fps,
            "images": "./",
        },
        "bones": bones,
        "slots": slot_list,
        "skins": [ { "name": "default", "attachments": skin } ],
        "animations": animations,
    })
}

/// A mesh's vertices on a frame, in its slot bone's Spine axes.
fn mesh_world(mesh: &Mesh, deformers: &[BoneDeform], s: &Slot<'_>, m: f32, bone: SpineBonePose) -> Vec<Vec2> {
    let chain = ChainMap::new(deformers, &s.bones, &s.starts);
    let mut world = Vec::new();
    mesh.place_into(&chain, &mut world);
    world
        .iter()
        .map(|w| bone.to_local(Vec2::new(w.x, m * w.y)))
        .collect()
}

/// An angle into `(-pi, pi]`.
fn wrap(a: f32) -> f32 {
    let t = std::f32::consts::TAU;
    let w = a.rem_euclid(t);
    if w > std::f32::consts::PI { w - t } else { w }
}
