//! The pictures of the README's "Rubber hoses" section, from the hose walker
//! (`examples/walk_cycle/walker_hose.json`): a sweep of roundness, an automatic flop beside
//! the hinge's snap, and the motion bend on and off on the same hose.
//!
//! Run with `cargo run --release --example hose_figures -- docs` (the directory to write
//! into; existing pictures are replaced). `scripts/hose_figures.sh` runs it.

use std::path::PathBuf;

use tiny_skia::{FilterQuality, Pixmap, PixmapPaint, Transform};

use toonbend::encode::{PngCompression, encode_png};
use toonbend::figure::{SheetStyle, compose_labelled, compose_sheet, option_sweep};
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::solve::{FlopMode, HoseOptions};
use toonbend::{BendTuning, Rig, SolveOptions};

/// The hose walker's own hoses with `f` changed.
fn hose(f: impl FnOnce(&mut HoseOptions)) -> SolveOptions {
    let mut o = SolveOptions::default();
    f(&mut o.hose);
    o
}

/// The bones whose joints the close-up frames: both arms.
const ARM_BONES: [&str; 4] = ["upper_arm_l", "forearm_l", "upper_arm_r", "forearm_r"];

/// Frame `frame` drawn four times larger than a `w` x `h` cell, cut to the arms' joints (with a
/// margin of an arm's length) and scaled back into the cell.
fn arms_close_up(
    rig: &Rig,
    clip: toonbend::ClipId,
    frame: usize,
    options: &SolveOptions,
    w: u32,
    h: u32,
) -> Result<Pixmap, Box<dyn std::error::Error>> {
    const ZOOM: u32 = 4;
    let settings = RenderSettings::cell(w * ZOOM, h * ZOOM);
    let renderer = ClipRenderer::new(rig, clip, options, &settings)?;
    let big = renderer.frame_pixmap(frame)?;
    let (pose, _, _) = renderer.deform(frame)?;
    let to_pixels = renderer.transform(frame);
    let (mut lo, mut hi) = (glam::Vec2::splat(f32::MAX), glam::Vec2::splat(f32::MIN));
    let mut reach = 0.0f32;
    for name in ARM_BONES {
        let id = rig.bone_id(name).ok_or_else(|| format!("no bone {name}"))?;
        let bone = pose.bone(id);
        for joint in [bone.start, bone.end] {
            let mut p = tiny_skia::Point::from_xy(joint.x, joint.y);
            to_pixels.map_point(&mut p);
            lo = lo.min(glam::Vec2::new(p.x, p.y));
            hi = hi.max(glam::Vec2::new(p.x, p.y));
        }
        reach = reach.max(bone.length() * renderer.scale());
    }
    // The joints' box with an arm's length around it, widened to the cell's shape.
    let centre = (lo + hi) / 2.0;
    let mut half = (hi - lo) / 2.0 + glam::Vec2::splat(reach);
    let aspect = w as f32 / h as f32;
    if half.x / half.y < aspect {
        half.x = half.y * aspect;
    } else {
        half.y = half.x / aspect;
    }
    let fit = w as f32 / (2.0 * half.x);
    let mut cell = Pixmap::new(w, h).ok_or("an empty cell")?;
    let b = settings.background;
    cell.fill(tiny_skia::Color::from_rgba8(b.r, b.g, b.b, b.a));
    let paint = PixmapPaint {
        quality: FilterQuality::Bicubic,
        ..PixmapPaint::default()
    };
    let place = Transform::from_translate(half.x - centre.x, half.y - centre.y).post_scale(fit, fit);
    cell.draw_pixmap(0, 0, big.as_ref(), &paint, place, None);
    Ok(cell)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "docs".into()));
    let rig = Rig::from_json(include_str!("walk_cycle/walker_hose.json"))?;
    let clip = |name: &str| rig.clip_id(name).ok_or_else(|| format!("no clip {name}"));
    let write = |file: &str, pixmap: &tiny_skia::Pixmap| -> Result<(), Box<dyn std::error::Error>> {
        let path = dir.join(file);
        std::fs::write(&path, encode_png(pixmap, PngCompression::Best)?)?;
        println!("wrote {}", path.display());
        Ok(())
    };

    // The run's arm swing, elbows folded: a corner with a round joint, then one curve. The
    // arms are small beside the whole character, so each cell is a close-up of them.
    let mut style = SheetStyle::for_width(1200);
    style.title = Some("the run, frame 4: hose roundness (the arms, close up)".into());
    let roundness = [0.0, 0.5, 1.0];
    let labels: Vec<String> = roundness.iter().map(|r| format!("--roundness {r}")).collect();
    let sheet = compose_labelled(&labels, &style, |i, w, h| {
        let options = hose(|o| o.roundness = Some(roundness[i]));
        arms_close_up(&rig, clip("run").expect("the run"), 4, &options, w, h).expect("a close-up renders")
    })?;
    write("hose_roundness.png", &sheet)?;

    // The wave: the keyed elbow changes sides between frames 5 and 6.
    let frames: Vec<usize> = (4..=10).collect();
    let mut style = SheetStyle::for_width(1600);
    style.title = Some("the wave: the elbow keyed to the other side between frames 5 and 6".into());
    style.rows = vec!["--flop hinge".into(), "--flop auto".into()];
    let rows = [
        hose(|h| h.flop = Some(FlopMode::Hinge)),
        hose(|h| h.flop = Some(FlopMode::Auto)),
    ];
    let layout = toonbend::figure::SheetLayout::new(frames.len(), &style)?;
    let settings = RenderSettings::cell(layout.cell_w, layout.cell_h);
    let renderers = rows
        .iter()
        .map(|o| ClipRenderer::new(&rig, clip("wave")?, o, &settings).map_err(Into::into))
        .collect::<Result<Vec<_>, Box<dyn std::error::Error>>>()?;
    let sheet = compose_sheet(&frames, &style, |frame, row, _, _| {
        renderers[row].frame_pixmap(frame).expect("a cell renders")
    })?;
    write("hose_flop.png", &sheet)?;

    // The run's arm swinging forward with its elbow folded: the same hose without and with
    // the motion bend, and the paper's arcs.
    let mut style = SheetStyle::for_width(1200);
    style.title = Some("the run, frame 1: the motion bend on the hose".into());
    let unbent = SolveOptions {
        tuning: BendTuning {
            b_max: Some(0.0),
            ..BendTuning::default()
        },
        ..SolveOptions::default()
    };
    let cells = vec![
        ("hose, --b-max 0".to_string(), unbent),
        ("hose + motion bend".to_string(), SolveOptions::default()),
        ("the paper's arcs (--no-hose)".to_string(), hose(|h| h.off = true)),
    ];
    write(
        "hose_motion.png",
        &option_sweep(&rig, clip("run")?, 1, &cells, &style)?,
    )?;
    Ok(())
}
