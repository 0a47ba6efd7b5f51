//! `toonbend curves`: the Figure 8 plot written as a PNG, refusing to overwrite without --force.

use std::path::PathBuf;
use std::process::Command;

fn toonbend() -> Command {
    Command::new(env!("CARGO_BIN_EXE_toonbend"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("curves_cli");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

#[test]
fn curves_writes_a_png_of_the_asked_size() {
    let out = scratch("fig8.png");
    let run = toonbend()
        .args(["curves", "--size", "640x480", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let img = image::open(&out).unwrap();
    assert_eq!((img.width(), img.height()), (640, 480));
    // No temporary file is left beside it.
    let leftovers: Vec<_> = std::fs::read_dir(out.parent().unwrap())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn curves_refuses_to_overwrite_without_force() {
    let out = scratch("exists.png");
    std::fs::write(&out, b"keep me").unwrap();
    let run = toonbend().args(["curves", "-o"]).arg(&out).output().unwrap();
    assert_eq!(run.status.code(), Some(2));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("exists.png") && err.contains("--force"), "{err}");
    assert_eq!(std::fs::read(&out).unwrap(), b"keep me");
    let run = toonbend()
        .args(["curves", "--force", "--all-curves", "--size", "500x400", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    assert_eq!(image::open(&out).unwrap().width(), 500);
}

#[test]
fn curves_bad_flags_exit_2_and_write_nothing() {
    let out = scratch("bad.png");
    for args in [
        vec!["--size", "0x10"],
        vec!["--size", "big"],
        vec!["--size", "100x100"],
        vec!["--alpha", "500"],
        vec!["--phi", "NaN"],
    ] {
        let run = toonbend()
            .arg("curves")
            .args(&args)
            .arg("-o")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(
            run.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&run.stderr)
        );
        assert!(!String::from_utf8_lossy(&run.stderr).is_empty());
        assert!(!out.exists(), "{args:?} wrote a file");
    }
    let run = toonbend()
        .args(["curves", "-o"])
        .arg(scratch("plot.gif"))
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&run.stderr).contains(".png"));
}
