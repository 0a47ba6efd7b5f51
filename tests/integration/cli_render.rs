//! The `render` and `still` commands, run as a user would.

use std::path::Path;

use crate::support::{root, scratch, toonbend};

fn leg() -> String {
    root().join("tests/data/leg.json").display().to_string()
}

/// Renders the leg's swing clip into `dir` with extra flags; panics unless it succeeds.
fn render(dir: &Path, extra: &[&str]) {
    let (rig, out) = (leg(), dir.display().to_string());
    let mut args = vec![
        "render",
        rig.as_str(),
        "--out",
        out.as_str(),
        "--size",
        "64x64",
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

fn frames(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    files.sort();
    files
}

#[test]
fn render_writes_every_frame_as_a_png_of_the_size_asked() {
    let dir = scratch("every");
    render(&dir, &[]);
    let files = frames(&dir);
    let names: Vec<String> = (0..24).map(|t| format!("frame_{t:04}.png")).collect();
    assert_eq!(files.iter().map(|f| f.0.clone()).collect::<Vec<_>>(), names);
    for (name, bytes) in &files {
        let img = image::load_from_memory(bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((img.width(), img.height()), (64, 64), "{name}");
    }
}

#[test]
fn bent_frames_differ_from_straight_and_b_max_zero_is_straight_byte_for_byte() {
    let (bent, straight, zero) = (scratch("bent"), scratch("straight"), scratch("bmax0"));
    render(&bent, &[]);
    render(&straight, &["--straight"]);
    render(&zero, &["--b-max", "0"]);
    let (bent, straight, zero) = (frames(&bent), frames(&straight), frames(&zero));
    let differ = bent.iter().zip(&straight).filter(|(a, b)| a.1 != b.1).count();
    assert!(
        differ * 3 >= bent.len() * 2,
        "only {differ} of {} frames bend",
        bent.len()
    );
    assert_eq!(
        straight, zero,
        "--b-max 0 must draw exactly what --straight draws"
    );
}

#[test]
fn two_runs_write_the_same_bytes() {
    let (a, b) = (scratch("run_a"), scratch("run_b"));
    render(&a, &[]);
    render(&b, &[]);
    assert_eq!(frames(&a), frames(&b));
}

#[test]
fn a_frame_range_writes_the_files_of_the_full_render() {
    let (full, part) = (scratch("full"), scratch("part"));
    render(&full, &[]);
    render(&part, &["--frames", "3..5"]);
    let full = frames(&full);
    assert_eq!(frames(&part), full[3..=5].to_vec());
}

#[test]
fn a_second_run_into_the_same_directory_needs_force() {
    let dir = scratch("again");
    render(&dir, &["--frames", "0..1"]);
    let out = dir.display().to_string();
    let o = toonbend(&["render", &leg(), "--out", &out, "--size", "64x64", "--quiet"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("not empty") && err.contains("--force"), "{err}");
    assert_eq!(frames(&dir).len(), 2, "nothing written by the refused run");
    render(&dir, &["--force"]);
    assert_eq!(frames(&dir).len(), 24);
}

#[test]
fn bad_ranges_and_sizes_are_refused_before_anything_is_written() {
    let dir = scratch("refused").join("out");
    let out = dir.display().to_string();
    for (flags, says) in [
        (vec!["--frames", "20..30"], "frames 0 to 23"),
        (vec!["--frames", "5..3"], "empty"),
        (vec!["--size", "0x64"], "at least 1"),
        (vec!["--size", "20000x20"], "16384"),
        (vec!["--clip", "nope"], "unknown clip"),
        (vec!["--b-max", "400"], "--b-max"),
    ] {
        let rig = leg();
        let mut args = vec!["render", rig.as_str(), "--out", out.as_str()];
        args.extend(flags.iter().copied());
        let o = toonbend(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flags:?}: {err}");
        assert!(err.contains(says), "{flags:?}: {err}");
        assert!(!dir.exists(), "{flags:?}: the output directory was created");
    }
}

#[test]
fn still_writes_one_frame_equal_to_that_frame_of_a_render_and_will_not_overwrite() {
    let dir = scratch("still");
    render(&dir.join("all"), &[]);
    let file = dir.join("seven.png");
    let path = file.display().to_string();
    let rig = leg();
    let args = [
        "still",
        rig.as_str(),
        "--frame",
        "7",
        "-o",
        path.as_str(),
        "--size",
        "64x64",
    ];
    let o = toonbend(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        std::fs::read(&file).unwrap(),
        std::fs::read(dir.join("all/frame_0007.png")).unwrap()
    );
    let o = toonbend(&args);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("exists"));
    let mut forced = args.to_vec();
    forced.push("--force");
    assert!(toonbend(&forced).status.success());
    let o = toonbend(&["still", &leg(), "--frame", "24", "-o", path.as_str(), "--force"]);
    assert_eq!(o.status.code(), Some(2));
}
