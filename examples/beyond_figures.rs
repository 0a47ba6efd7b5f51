//! The before/after pictures of the README's "Beyond the paper" section: the paper's frame on
//! the left, the same frame with one option on the right, cells of 320 x 320.
//!
//! Run with `cargo run --release --example beyond_figures -- docs` (the directory to write
//! into; existing pictures are replaced). `scripts/beyond_figures.sh` runs it and draws the
//! curves figure with `toonbend curves --all-curves`.

use std::path::PathBuf;

use toonbend::encode::{PngCompression, encode_png};
use toonbend::figure::SideBySide;
use toonbend::geom::SpeedLineSettings;
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::{BendTuning, Rig, Smoothing, SolveOptions};

const CELL: u32 = 320;

/// The paper's method, which each option is set beside: its smoothing, and the art at a
/// limb's end carried rigidly (the defaults are now the steady smoothing and end art that
/// follows the limb).
fn paper() -> SolveOptions {
    SolveOptions {
        smoothing: Some(Smoothing::Paper),
        follow_ends: false,
        ..SolveOptions::default()
    }
}

/// One picture: a clip's frame drawn twice.
struct Picture {
    file: &'static str,
    clip: &'static str,
    frame: usize,
    labels: [&'static str; 2],
    options: SolveOptions,
    settings: fn(&mut RenderSettings),
    /// When the right cell differs from the left in its options only: those options, and
    /// the left cell gets `options` and `settings` instead of the paper's.
    right: Option<SolveOptions>,
    /// Bones to look at closely: the cells are drawn twice as large and cropped around their
    /// joints. Empty: the whole cell.
    focus: &'static [&'static str],
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "docs".into()));
    let rig = Rig::from_json(include_str!("walk_cycle/walker.json"))?;
    let pictures = [
        // The run's float phase: the back leg's thigh and shin bend opposite ways (an S), the
        // near arm's bones the same way (a C).
        Picture {
            file: "beyond_sbend.png",
            clip: "run",
            frame: 6,
            labels: ["paper: an arc per bone", "--sbend"],
            options: SolveOptions {
                sbend: true,
                ..paper()
            },
            settings: |_| {},
            right: None,
            focus: &["thigh_l", "shin_l", "thigh_r", "shin_r", "forearm_l"],
        },
        // The run's strongest lean, where the line of action bows most through the torso: the
        // line drawn over the paper's frame on the left, the torso bent along it on the right.
        Picture {
            file: "beyond_line_of_action.png",
            clip: "run",
            frame: 6,
            labels: ["--overlay line-of-action", "--bend-torso"],
            options: paper(),
            settings: |s| s.overlays.line_of_action = true,
            right: Some(SolveOptions {
                bend_torso: true,
                ..paper()
            }),
            focus: &["torso", "hips"],
        },
        // The throw just after its whip: the throwing hand, the fastest limb end of the clip, has
        // swung over the head and its trail arcs back over it.
        Picture {
            file: "beyond_motion_lines.png",
            clip: "throw",
            frame: 19,
            labels: ["paper", "--motion-lines"],
            options: paper(),
            settings: |s| s.overlays.motion_lines = Some(SpeedLineSettings::default()),
            right: None,
            focus: &[],
        },
        // The walk's frame 17: the near knee has just left its limit. The paper switches from
        // the pair's one arc (frame 16) to the bones' own (the thigh bowed 31 degrees forward)
        // in one frame; the blend is still half on the pair's arc, so the thigh eases out.
        Picture {
            file: "beyond_hyper_blend.png",
            clip: "walk",
            frame: 17,
            labels: ["paper: hard switch", "--hyper-blend 20"],
            options: SolveOptions {
                tuning: BendTuning {
                    hyper_blend: Some(20f32.to_radians()),
                    ..BendTuning::default()
                },
                ..paper()
            },
            settings: |_| {},
            right: None,
            focus: &["thigh_l", "shin_l", "thigh_r", "shin_r"],
        },
    ];
    for p in &pictures {
        let clip = rig.clip_id(p.clip).ok_or("no such clip")?;
        let zoom = if p.focus.is_empty() { 1 } else { 2 };
        let plain = RenderSettings::cell(CELL * zoom, CELL * zoom);
        let mut with = plain;
        (p.settings)(&mut with);
        let (paper, option) = match p.right {
            None => (
                ClipRenderer::new(&rig, clip, &paper(), &plain)?,
                ClipRenderer::new(&rig, clip, &p.options, &with)?,
            ),
            Some(right) => (
                ClipRenderer::new(&rig, clip, &p.options, &with)?,
                ClipRenderer::new(&rig, clip, &right, &plain)?,
            ),
        };
        let (left, right) = (paper.frame_pixmap(p.frame)?, option.frame_pixmap(p.frame)?);
        let (left, right) = if p.focus.is_empty() {
            (left, right)
        } else {
            // Both renderers frame alike: one crop around the focus joints fits both.
            let pose = toonbend::sample(&rig, Some(clip), p.frame as f32);
            let mut centre = glam::Vec2::ZERO;
            for name in p.focus {
                let b = pose.bone(rig.bone_id(name).ok_or("no such bone")?);
                centre += (b.start + b.end) * 0.5 / p.focus.len() as f32;
            }
            let mut c = tiny_skia::Point::from_xy(centre.x, centre.y);
            paper.transform(p.frame).map_points(std::slice::from_mut(&mut c));
            let side = CELL as f32;
            let x = (c.x - side / 2.0).clamp(0.0, side) as i32;
            let y = (c.y - side / 2.0).clamp(0.0, side) as i32;
            let rect = tiny_skia::IntRect::from_xywh(x, y, CELL, CELL).ok_or("bad crop")?;
            (
                left.clone_rect(rect).ok_or("bad crop")?,
                right.clone_rect(rect).ok_or("bad crop")?,
            )
        };
        let sheet = SideBySide::with_labels(CELL, CELL, p.labels[0], p.labels[1])?.compose(&left, &right)?;
        let path = dir.join(p.file);
        std::fs::write(&path, encode_png(&sheet, PngCompression::Default)?)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
