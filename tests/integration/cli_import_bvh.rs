//! `toonbend import-bvh` on the command line: output that validates, no overwrite without
//! `--force`, bad input named with its line and exit code 2.

use std::path::Path;

use crate::support::{root, scratch, toonbend};

fn bvh(name: &str) -> String {
    root().join("tests/data/bvh").join(name).display().to_string()
}

fn text(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap()
}

#[test]
fn writes_a_rig_that_validates_and_never_overwrites_without_force() {
    let dir = scratch("import-ok");
    let out = dir.join("rig.json");
    let o = out.to_str().unwrap();
    let r = toonbend(&["import-bvh", &bvh("mixamo_zxy_crlf.bvh"), "-o", o, "--fps", "30"]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let said = String::from_utf8_lossy(&r.stdout);
    assert!(
        said.contains("12 frames at 30 fps") && said.contains("l shin = mixamorig:LeftLeg"),
        "{said}"
    );
    let v = toonbend(&["validate", o]);
    assert!(v.status.success(), "{}", String::from_utf8_lossy(&v.stderr));
    assert!(String::from_utf8_lossy(&v.stdout).contains("(8 bendable)"));

    let before = text(&out);
    let again = toonbend(&["import-bvh", &bvh("hip_knee_xyz.bvh"), "-o", o]);
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    assert_eq!(text(&out), before, "the existing file is untouched");
    let forced = toonbend(&[
        "import-bvh",
        &bvh("hip_knee_xyz.bvh"),
        "-o",
        o,
        "--force",
        "--plane",
        "frontal",
    ]);
    assert!(
        forced.status.success(),
        "{}",
        String::from_utf8_lossy(&forced.stderr)
    );
    assert_ne!(text(&out), before);
    let summary = toonbend(&["inspect", o, "--summary"]);
    assert!(String::from_utf8_lossy(&summary.stdout).contains("LeftKnee"));
    // No temporary file is left behind.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_exits_2_naming_the_file_and_line() {
    let dir = scratch("import-bad");
    let broken = dir.join("broken.bvh");
    let good = text(&root().join("tests/data/bvh/hip_knee_xyz.bvh"));
    std::fs::write(
        &broken,
        good.replacen("OFFSET 0.0000 -4.2000 0.0000", "OFFSET 0.0000 -4.2O00 0.0000", 1),
    )
    .unwrap();
    let out = dir.join("rig.json");
    let o = out.to_str().unwrap();
    let r = toonbend(&["import-bvh", broken.to_str().unwrap(), "-o", o]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    let line = good.lines().position(|l| l.contains("-4.2000")).unwrap() + 1;
    assert!(
        err.contains("broken.bvh") && err.contains(&format!("line {line}")) && err.contains("-4.2O00"),
        "{err}"
    );
    assert!(!out.exists(), "nothing is written");

    let file = bvh("hip_knee_xyz.bvh");
    for (flag, says) in [
        ("--fps=0", "fps must be above 0"),
        ("--scale=-1", "scale must be"),
        (
            "--first-frame=12",
            "first frame 12 is past the capture's last frame (11)",
        ),
    ] {
        let all = ["import-bvh", file.as_str(), "-o", o, flag];
        let r = toonbend(&all);
        assert_eq!(r.status.code(), Some(2), "{all:?}");
        assert!(String::from_utf8_lossy(&r.stderr).contains(says), "{all:?}");
    }
    let missing = toonbend(&["import-bvh", "no/such.bvh", "-o", o]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("no/such.bvh: no such file"));
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn import_honours_max_file_mb_and_reads_only_regular_files() {
    let dir = scratch("import-limits");
    // A capture padded past 1 MiB with blank lines, which BVH allows at the end.
    let mut text = std::fs::read_to_string(bvh("mixamo_zxy_crlf.bvh")).unwrap();
    text.push_str(&"\n".repeat(1 << 20));
    let big = dir.join("big.bvh");
    std::fs::write(&big, &text).unwrap();
    let out = dir.join("rig.json");
    let (b, o) = (big.to_str().unwrap(), out.to_str().unwrap());

    let refused = toonbend(&["--max-file-mb", "1", "import-bvh", b, "-o", o]);
    assert_eq!(refused.status.code(), Some(2));
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(err.contains("big.bvh") && err.contains("--max-file-mb"), "{err}");
    assert!(!out.exists(), "nothing is written");

    let raised = toonbend(&["--max-file-mb", "2", "import-bvh", b, "-o", o]);
    assert!(
        raised.status.success(),
        "{}",
        String::from_utf8_lossy(&raised.stderr)
    );

    // A pipe may never end: it is refused, not read.
    let fifo = dir.join("capture.bvh");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let r = toonbend(&["import-bvh", fifo.to_str().unwrap(), "-o", o, "--force"]);
        assert_eq!(r.status.code(), Some(2));
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(err.contains("not a regular file"), "{err}");
    } else {
        eprintln!("SKIPPED part of import_honours_max_file_mb: mkfifo is not available");
    }
}
