//! The pictures of the README's "Rubber hoses" section, from the hose walker
//! (`examples/walk_cycle/walker_hose.json`): a sweep of roundness, an automatic flop beside
//! the hinge's snap, and the motion bend on and off on the same hose.
//!
//! Run with `cargo run --release --example hose_figures -- docs` (the directory to write
//! into; existing pictures are replaced). `scripts/hose_figures.sh` runs it.

use std::path::PathBuf;

use toonbend::encode::{PngCompression, encode_png};
use toonbend::figure::{SheetStyle, compose_sheet, option_sweep};
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::solve::{FlopMode, HoseOptions};
use toonbend::{BendTuning, Rig, SolveOptions};

/// The hose walker's own hoses with `f` changed.
fn hose(f: impl FnOnce(&mut HoseOptions)) -> SolveOptions {
    let mut o = SolveOptions::default();
    f(&mut o.hose);
    o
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

    // The run's arm swing, elbows folded: a corner with a round joint, then one curve.
    let mut style = SheetStyle::for_width(1200);
    style.title = Some("the run, frame 4: hose roundness".into());
    let cells: Vec<(String, SolveOptions)> = [0.0, 0.5, 1.0]
        .iter()
        .map(|&r| (format!("--roundness {r}"), hose(|h| h.roundness = Some(r))))
        .collect();
    write(
        "hose_roundness.png",
        &option_sweep(&rig, clip("run")?, 4, &cells, &style)?,
    )?;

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
