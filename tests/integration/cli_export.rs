//! `toonbend export` run as a user would: the files named as `render` names its frames, SVG
//! that parses, JSON that reads back, `--straight` unlike bent, no overwrite without
//! `--force`, no file left half-written.

#![cfg(feature = "cli")]

use std::path::{Path, PathBuf};

use toonbend::export::GeometryFile;

use crate::support::{root, toonbend};

/// A fresh directory under the target dir for one test (not created: export creates it).
fn scratch(name: &str) -> PathBuf {
    let dir = root().join("target/cli-tests/export").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.parent().unwrap()).unwrap();
    dir
}

/// Exports the walker into `dir`; panics unless it succeeds silently.
fn export(dir: &Path, extra: &[&str]) {
    let out = dir.display().to_string();
    let mut args = vec![
        "export",
        "builtin:walker",
        "--out",
        out.as_str(),
        "--size",
        "128x128",
        "--quiet",
    ];
    args.extend_from_slice(extra);
    let o = toonbend(&args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        o.stdout.is_empty() && o.stderr.is_empty(),
        "--quiet prints nothing"
    );
}

/// Every file in `dir`, sorted by name.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap_or_default(),
            )
        })
        .collect();
    files.sort();
    files
}

fn names(files: &[(String, Vec<u8>)]) -> Vec<String> {
    files.iter().map(|f| f.0.clone()).collect()
}

#[test]
fn svg_export_writes_one_well_formed_document_per_frame() {
    let dir = scratch("svg");
    export(&dir, &["--format", "svg", "--frames", "2..5"]);
    let files = files(&dir);
    let want: Vec<String> = (2..=5).map(|t| format!("frame_{t:04}.svg")).collect();
    assert_eq!(names(&files), want);
    for (name, bytes) in &files {
        let text = std::str::from_utf8(bytes).unwrap();
        let doc = roxmltree::Document::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(doc.root_element().attribute("viewBox"), Some("0 0 128 128"));
        assert!(
            doc.descendants().filter(|n| n.has_tag_name("path")).count() > 20,
            "{name}"
        );
    }
}

#[test]
fn json_export_reads_back_per_frame_and_in_one_file() {
    let (per_frame, single) = (scratch("json"), scratch("json_single"));
    export(&per_frame, &["--format", "json", "--frames", "0..2"]);
    export(
        &single,
        &["--format", "json", "--frames", "0..2", "--single-file"],
    );
    let per_frame = files(&per_frame);
    assert_eq!(
        names(&per_frame),
        ["frame_0000.json", "frame_0001.json", "frame_0002.json"]
    );
    let read = |bytes: &[u8]| -> GeometryFile { serde_json::from_slice(bytes).unwrap() };
    let single_files = files(&single);
    assert_eq!(names(&single_files), ["frames.json"]);
    let all = read(&single_files[0].1);
    assert_eq!(all.format, "toonbend-geometry/1");
    assert_eq!((all.clip.as_str(), all.frames.len()), ("walk", 3));
    for (t, (_, bytes)) in per_frame.iter().enumerate() {
        let one = read(bytes);
        assert_eq!(one.frames.len(), 1);
        assert_eq!(
            one.frames[0], all.frames[t],
            "frame {t} is the same in both forms"
        );
        assert_eq!(one.frames[0].frame, t);
    }
}

#[test]
fn straight_export_differs_from_bent() {
    let (bent, straight) = (scratch("bent"), scratch("straight"));
    export(&bent, &["--format", "svg", "--frames", "0..7"]);
    export(&straight, &["--format", "svg", "--frames", "0..7", "--straight"]);
    let (bent, straight) = (files(&bent), files(&straight));
    assert_eq!(names(&bent), names(&straight));
    let differ = bent.iter().zip(&straight).filter(|(a, b)| a.1 != b.1).count();
    assert!(differ >= 6, "only {differ} of 8 frames differ");
}

#[test]
fn existing_files_are_kept_without_force_and_no_temporary_file_is_left() {
    let dir = scratch("force");
    export(&dir, &["--format", "json", "--frames", "0..1"]);
    let before = files(&dir);
    let out = dir.display().to_string();
    let again = toonbend(&[
        "export",
        "builtin:walker",
        "--format",
        "svg",
        "--out",
        &out,
        "--frames",
        "0..1",
    ]);
    assert_eq!(again.status.code(), Some(2));
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(err.contains("not empty") && err.contains("--force"), "{err}");
    assert_eq!(files(&dir), before, "nothing written");

    export(&dir, &["--format", "svg", "--frames", "0..1", "--force"]);
    let after = names(&files(&dir));
    assert_eq!(
        after,
        [
            "frame_0000.json",
            "frame_0000.svg",
            "frame_0001.json",
            "frame_0001.svg"
        ]
    );

    // A name that cannot be replaced: the run fails, the other frames are whole, and no
    // temporary file stays behind.
    std::fs::remove_file(dir.join("frame_0001.svg")).unwrap();
    std::fs::create_dir(dir.join("frame_0001.svg")).unwrap();
    let blocked = toonbend(&[
        "export",
        "builtin:walker",
        "--format",
        "svg",
        "--out",
        &out,
        "--frames",
        "0..1",
        "--force",
    ]);
    assert_eq!(
        blocked.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&blocked.stderr)
    );
    assert!(String::from_utf8_lossy(&blocked.stderr).contains("frame_0001.svg"));
    for (name, bytes) in files(&dir) {
        assert!(!name.contains(".tmp"), "left behind: {name}");
        if name == "frame_0000.svg" {
            roxmltree::Document::parse(std::str::from_utf8(&bytes).unwrap()).unwrap();
        }
    }
}

#[test]
fn bad_usage_exits_2_before_writing() {
    let dir = scratch("usage");
    let out = dir.display().to_string();
    for (args, says) in [
        (vec!["--format", "svg", "--single-file"], "--single-file"),
        (vec!["--format", "json", "--frames", "0..999"], "--frames"),
        (
            vec!["--format", "json", "--clip", "wlak"],
            "did you mean \"walk\"",
        ),
        (vec!["--format", "json", "--size", "0x10"], "width"),
        (vec!["--format", "png"], "svg"),
    ] {
        let mut all = vec!["export", "builtin:walker", "--out", out.as_str()];
        all.extend(args.iter().copied());
        let o = toonbend(&all);
        assert_eq!(o.status.code(), Some(2), "{all:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(says), "{all:?}: {err}");
        assert!(!dir.exists(), "{all:?} created the directory");
    }
}

#[test]
fn svg_export_draws_the_overlays_it_is_asked_for() {
    let plain = scratch("overlay-none");
    let drawn = scratch("overlay-both");
    export(&plain, &["--format", "svg", "--frames", "6..6"]);
    export(
        &drawn,
        &[
            "--format",
            "svg",
            "--frames",
            "6..6",
            "--overlay",
            "line-of-action",
            "--motion-lines",
        ],
    );
    let read = |dir: &Path| std::fs::read_to_string(dir.join("frame_0006.svg")).unwrap();
    let (plain, drawn) = (read(&plain), read(&drawn));
    assert_ne!(plain, drawn, "the overlays change the document");
    let doc = roxmltree::Document::parse(&drawn).unwrap();
    let class = |c: &str| {
        doc.descendants()
            .filter(|n| n.attribute("class") == Some(c))
            .count()
    };
    assert_eq!(class("line-of-action"), 1, "one line of action");
    assert!(class("speed-line") >= 1, "the walk's fast feet trail speed lines");
    // The line of action is drawn last, over the character, and speed lines fill with
    // gradients defined in the document.
    let last = doc.descendants().rfind(|n| n.has_tag_name("path")).unwrap();
    assert_eq!(last.attribute("class"), Some("line-of-action"));
    for line in doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("speed-line"))
    {
        let id = line
            .attribute("fill")
            .unwrap()
            .trim_start_matches("url(#")
            .trim_end_matches(')');
        assert!(
            doc.descendants().any(|n| n.attribute("id") == Some(id)),
            "gradient {id} is defined"
        );
    }
    let plain_doc = roxmltree::Document::parse(&plain).unwrap();
    assert!(
        !plain_doc
            .descendants()
            .any(|n| matches!(n.attribute("class"), Some("line-of-action" | "speed-line"))),
        "no overlays unless asked"
    );
}

#[test]
fn json_export_refuses_overlays_it_cannot_hold() {
    for flag in [&["--overlay", "line-of-action"][..], &["--motion-lines"][..]] {
        let dir = scratch("overlay-json");
        let out = dir.display().to_string();
        let mut args = vec![
            "export",
            "builtin:walker",
            "--format",
            "json",
            "--out",
            out.as_str(),
        ];
        args.extend_from_slice(flag);
        let o = toonbend(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("--format svg"), "{err}");
        assert!(!dir.exists(), "nothing written");
    }
}
