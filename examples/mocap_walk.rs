//! Draws an imported capture as a strip of frames, straight above bent (the picture in the
//! README's "Motion capture" section):
//!
//! ```sh
//! toonbend import-bvh cmu_07_01_walk.bvh -o /tmp/cmu.json --first-frame 1
//! cargo run --release --example mocap_walk -- /tmp/cmu.json docs/mocap_walk.png
//! ```
//!
//! Optional third and fourth arguments: the first frame (default 6) and the step between
//! frames (default 3); eight frames are drawn.

use std::process::ExitCode;

use toonbend::encode::{PngCompression, encode_png};
use toonbend::figure::{SheetLayout, SheetStyle, compose_sheet};
use toonbend::render::{ClipRenderer, Pixmap, RenderSettings};
use toonbend::{Rig, SolveOptions};

const COLUMNS: usize = 8;
const WIDTH: u32 = 1440;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("mocap_walk: {e}");
            ExitCode::from(2)
        }
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [rig_path, out, rest @ ..] = args.as_slice() else {
        return Err("usage: mocap_walk RIG.json OUT.png [FIRST [STEP]]".into());
    };
    let number = |i: usize, default: usize| -> Result<usize, String> {
        rest.get(i).map_or(Ok(default), |s| {
            s.parse().map_err(|_| format!("\"{s}\" is not a frame count"))
        })
    };
    let (first, step) = (number(0, 6)?, number(1, 3)?.max(1));
    let text = std::fs::read_to_string(rig_path).map_err(|e| format!("{rig_path}: {e}"))?;
    let rig = Rig::from_json(&text).map_err(|e| format!("{rig_path}: {e}"))?;
    let clip = rig.default_clip().ok_or("the rig has no clips")?;
    let frames: Vec<usize> = (0..COLUMNS).map(|i| first + i * step).collect();
    let last = rig.clip(clip).frames() as usize;
    if frames.iter().any(|&f| f >= last) {
        return Err(format!("frames {frames:?} run past the clip's {last}").into());
    }

    let style = SheetStyle {
        cell_aspect: 1.3,
        ..SheetStyle::for_width(WIDTH)
    };
    // Both rows framed alike, so each joint sits on the same pixel straight and bent.
    let layout = SheetLayout::new(frames.len(), &style)?;
    let settings = RenderSettings::cell(layout.cell_w, layout.cell_h);
    let bent = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings)?;
    let flat = SolveOptions {
        straight: true,
        ..SolveOptions::default()
    };
    let plain = ClipRenderer::new(&rig, clip, &flat, &settings)?;
    let mut failure = None;
    // Row 0 is the style's "straight", row 1 its "bent".
    let sheet = compose_sheet(&frames, &style, |frame, row, w, h| {
        let r = if row == 0 { &plain } else { &bent };
        r.frame_pixmap(frame).unwrap_or_else(|e| {
            failure = Some(e);
            Pixmap::new(w, h).expect("a cell the sheet could allocate")
        })
    })?;
    if let Some(e) = failure {
        return Err(e.into());
    }
    let png = encode_png(&sheet, PngCompression::Best)?;
    std::fs::write(out, &png).map_err(|e| format!("{out}: {e}"))?;
    println!("{out}: {}x{}, {} bytes", sheet.width(), sheet.height(), png.len());
    Ok(())
}
