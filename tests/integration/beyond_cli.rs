//! The flags beyond the paper on the command line: each changes the still it draws, and
//! nothing else.

use std::path::{Path, PathBuf};

use crate::support::{root, toonbend};

fn scratch(name: &str) -> PathBuf {
    let dir = root().join("target/cli-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The pixels of `still builtin:walker --clip CLIP --frame N` with `extra` flags.
fn still(dir: &Path, clip: &str, frame: &str, extra: &[&str]) -> image::RgbaImage {
    let out = dir.join(format!("{clip}_{frame}_{}.png", extra.join("_").replace('-', "")));
    let out_s = out.display().to_string();
    let mut args = vec![
        "still",
        "builtin:walker",
        "--clip",
        clip,
        "--frame",
        frame,
        "--size",
        "128x128",
        "--force",
        "-o",
        out_s.as_str(),
    ];
    args.extend_from_slice(extra);
    let o = toonbend(&args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    image::open(&out).unwrap().to_rgba8()
}

fn changed(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count()
}

#[test]
fn each_flag_changes_the_still() {
    let dir = scratch("beyond_flags");
    for (clip, frame, flags) in [
        ("run", "6", &["--sbend"][..]),
        ("run", "6", &["--bend-torso"][..]),
        ("run", "6", &["--overlay", "line-of-action"][..]),
        ("throw", "19", &["--motion-lines"][..]),
    ] {
        let plain = still(&dir, clip, frame, &[]);
        let with = still(&dir, clip, frame, flags);
        let n = changed(&plain, &with);
        assert!(n > 20, "{flags:?} changes {n} pixels");
        // A flag changes a part of the picture, not the framing.
        assert!(n < 128 * 128 / 8, "{flags:?} changes {n} pixels");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn render_takes_the_flags_too() {
    let dir = scratch("beyond_render");
    let out = dir.join("frames").display().to_string();
    let o = toonbend(&[
        "render",
        "builtin:walker",
        "--clip",
        "run",
        "--out",
        &out,
        "--size",
        "64x64",
        "--frames",
        "5..6",
        "--sbend",
        "--bend-torso",
        "--overlay",
        "line-of-action",
        "--motion-lines",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for name in ["frame_0005.png", "frame_0006.png"] {
        let img = image::open(Path::new(&out).join(name)).unwrap();
        assert_eq!((img.width(), img.height()), (64, 64));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_overlay_is_bad_usage() {
    let dir = scratch("beyond_bad");
    let out = dir.join("x.png").display().to_string();
    let o = toonbend(&[
        "still",
        "builtin:walker",
        "--frame",
        "0",
        "-o",
        &out,
        "--overlay",
        "skeleton",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--overlay") && err.contains("line-of-action"),
        "{err}"
    );
    assert!(!Path::new(&out).exists(), "nothing written");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_drawing_flags_leave_the_printed_bends_alone() {
    let plain = toonbend(&["inspect", "builtin:walker", "--clip", "walk", "--format", "csv"]);
    let shaped = toonbend(&[
        "inspect",
        "builtin:walker",
        "--clip",
        "walk",
        "--format",
        "csv",
        "--sbend",
        "--bend-torso",
    ]);
    assert!(plain.status.success() && shaped.status.success());
    assert!(!plain.stdout.is_empty());
    assert_eq!(plain.stdout, shaped.stdout);
}
