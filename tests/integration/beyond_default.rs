//! The options beyond the paper leave its method alone: with the paper's smoothing and rigid
//! end art, the walker's frames are byte for byte the PNGs rendered before any of them
//! existed. (The paper's method was the default then; the steady smoothing and end art that
//! follows the limb are now, and `--smoothing paper --end-art rigid` draws the paper's way.)
//!
//! `tests/golden/default_walker_*.png` were written by `toonbend still builtin:walker --clip C
//! --frame N --size 160x160` at the commit before the options were added. The comparison is
//! exact (no per-channel threshold): PNG bytes through the library's encoder at a fixed
//! compression, and the decoded pixels of the command's output.

use std::process::Command;

use toonbend::encode::{PngCompression, encode_png};
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::{Rig, Smoothing, SolveOptions};

use crate::support::root;

/// (clip, frame) of each reference.
const CASES: [(&str, usize); 4] = [("walk", 0), ("walk", 7), ("run", 5), ("throw", 10)];
const SIDE: u32 = 160;

fn reference(clip: &str, frame: usize) -> Vec<u8> {
    let path = root().join(format!("tests/golden/default_walker_{clip}_{frame}.png"));
    std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

#[test]
fn the_papers_options_render_the_reference_bytes() {
    let rig = walker();
    let settings = RenderSettings {
        width: SIDE,
        height: SIDE,
        ..RenderSettings::default()
    };
    for (clip, frame) in CASES {
        let id = rig.clip_id(clip).unwrap();
        let paper = SolveOptions {
            smoothing: Some(Smoothing::Paper),
            follow_ends: false,
            ..SolveOptions::default()
        };
        let renderer = ClipRenderer::new(&rig, id, &paper, &settings).unwrap();
        let png = encode_png(&renderer.frame_pixmap(frame).unwrap(), PngCompression::Fast).unwrap();
        assert!(
            png == reference(clip, frame),
            "{clip} frame {frame}: the paper's render differs from tests/golden/default_walker_{clip}_{frame}.png"
        );
    }
}

#[test]
fn the_still_command_with_the_papers_smoothing_draws_the_reference_pixels() {
    let dir = root().join("target/cli-tests/beyond_default");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (clip, frame) in CASES {
        let out = dir.join(format!("{clip}_{frame}.png"));
        let o = Command::new(env!("CARGO_BIN_EXE_toonbend"))
            .args(["still", "builtin:walker", "--clip", clip, "--frame"])
            .arg(frame.to_string())
            .args([
                "--size",
                "160x160",
                "--smoothing",
                "paper",
                "--end-art",
                "rigid",
                "-o",
            ])
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let drawn = image::open(&out).unwrap().to_rgba8();
        let expected = image::load_from_memory(&reference(clip, frame))
            .unwrap()
            .to_rgba8();
        assert!(
            drawn == expected,
            "{clip} frame {frame}: pixels differ from the reference"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
