//! A closed or full stdout, and the streamed `--single-file`.

use super::*;
use crate::support::scratch;

/// A small `compare` writing a sheet and a GIF.
fn compare<'a>(png: &'a Path, gif: &'a Path) -> Vec<&'a str> {
    let (png, gif) = (s(png), s(gif));
    vec![
        "compare",
        "builtin:walker",
        "-o",
        png,
        "--gif",
        gif,
        "--count",
        "2",
        "--size",
        "48x60",
    ]
}

#[test]
fn closed_stdout_does_not_panic() {
    let dir = scratch("harden-closed-stdout");
    let (png, gif, sweep, rig) = (
        dir.join("c.png"),
        dir.join("c.gif"),
        dir.join("s.png"),
        dir.join("r.json"),
    );
    let bvh = bvh();
    let runs: Vec<Vec<&str>> = vec![
        compare(&png, &gif),
        vec![
            "sweep",
            "builtin:walker",
            "--frame",
            "0",
            "-o",
            s(&sweep),
            "--size",
            "48x60",
        ],
        vec!["import-bvh", &bvh, "-o", s(&rig)],
        vec!["inspect", "builtin:walker"],
        vec!["validate", "builtin:walker"],
    ];
    for args in &runs {
        let mut child = spawn(args);
        // The reader goes before the first line.
        drop(child.stdout.take());
        let (code, err) = finish(child);
        assert_eq!(code, Some(0), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    // Every file was written, the second of compare's two as well.
    for f in [&png, &gif, &sweep, &rig] {
        assert!(f.is_file(), "{}", f.display());
    }
}

#[test]
fn full_stdout_is_an_error_after_every_file() {
    let full = Path::new("/dev/full");
    if !full.exists() {
        eprintln!("SKIPPED full_stdout_is_an_error_after_every_file: no /dev/full");
        return;
    }
    let dir = scratch("harden-full-stdout");
    let (png, gif) = (dir.join("c.png"), dir.join("c.gif"));
    // /dev/full is only written to, as any program's stdout may be; it is never a target.
    let o = Command::new(env!("CARGO_BIN_EXE_toonbend"))
        .args(compare(&png, &gif))
        .stdout(std::fs::OpenOptions::new().write(true).open(full).unwrap())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("stdout"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
    assert!(png.is_file() && gif.is_file());
}

#[test]
fn single_file_export_streams_the_frames_of_the_per_frame_files() {
    let dir = scratch("harden-single-file");
    let (one, each) = (dir.join("one"), dir.join("each"));
    for (out, extra) in [(&one, Some("--single-file")), (&each, None)] {
        let mut args = vec![
            "export",
            leg_static(),
            "--format",
            "json",
            "--out",
            s(out),
            "--quiet",
        ];
        args.extend(extra);
        let o = toonbend(&args);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let text = std::fs::read_to_string(one.join("frames.json")).unwrap();
    let whole: serde_json::Value = serde_json::from_str(&text).unwrap();
    let frames = whole["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 24);
    for (t, frame) in frames.iter().enumerate() {
        let part: serde_json::Value =
            serde_json::from_slice(&std::fs::read(each.join(format!("frame_{t:04}.json"))).unwrap()).unwrap();
        assert_eq!(&part["frames"][0], frame, "frame {t}");
        // The fields around the frames are the per-frame file's.
        let (mut a, mut b) = (whole.clone(), part.clone());
        a["frames"] = serde_json::Value::Null;
        b["frames"] = serde_json::Value::Null;
        assert_eq!(a, b);
    }
    // Written as serde_json writes the whole file: compact, one line.
    assert_eq!(serde_json::to_string(&whole).unwrap().len(), text.len());
}
