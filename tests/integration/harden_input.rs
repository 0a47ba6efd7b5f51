//! Inputs that cost unbounded memory or time from a few bytes, each refused before the work
//! with exit 2 and a message that names the file, the place and the way out: a rig raising
//! its own limits, a BVH whose frame time or depth explodes, art far larger than its bone, a
//! render whose pixel buffers outgrow the memory, readers of devices and pipes. Each test is
//! named after what it guards; the last runs them all under a memory limit on the child.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use toonbend::bvh::{Bvh, BvhProblem, ImportError, ImportOptions, import};
use toonbend::{Limits, Rig, RigError};

use crate::support::{root, scratch, toonbend};

const BIN: &str = env!("CARGO_BIN_EXE_toonbend");

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts a clean refusal: exit 2, no panic, every fragment on stderr.
fn refused(o: &Output, fragments: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(!e.contains("panicked"), "{e}");
    for f in fragments {
        assert!(e.contains(f), "stderr lacks {f:?}: {e}");
    }
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The issue's 237-byte rig: limits raised to the top of their types and a 2e8-frame clip.
const LIMITS_AT_THEIR_TOP: &str = r#"{"format":"toonbend/1","name":"x","fps":24,
"limits":{"max_frames":4294967295,"max_bone_frames":18446744073709551615},
"bones":[{"name":"a","length":1},{"name":"b","parent":"a","length":1}],"strokes":[],
"clips":{"c":{"frames":200000000}}}"#;

/// A rig whose one clip is `frames` long over `bones` bones in a chain, its limits raised to
/// fit.
fn long_rig(frames: u32, bones: usize) -> String {
    let mut list = vec![r#"{"name": "b0", "length": 1}"#.to_string()];
    for i in 1..bones {
        list.push(format!(
            r#"{{"name": "b{i}", "parent": "b{}", "x": 1, "length": 10, "bend": {{"front": 1}}}}"#,
            i - 1
        ));
    }
    format!(
        r#"{{"format": "toonbend/1", "fps": 24,
        "limits": {{"max_frames": {frames}, "max_bone_frames": {}}},
        "bones": [{}], "strokes": [],
        "clips": {{"c": {{"frames": {frames}, "timelines": {{"b1": {{"rotate": [
            {{"frame": 0, "value": 0}}, {{"frame": {}, "value": 90}}]}}}}}}}}}}"#,
        u64::from(frames) * bones as u64,
        list.join(","),
        frames - 1
    )
}

#[test]
fn item4_a_file_raises_no_limit_past_its_hard_ceiling() {
    let dir = scratch("harden-item4-ceiling");
    let rig = write(&dir, "top.json", LIMITS_AT_THEIR_TOP);
    for args in [
        vec!["validate", s(&rig)],
        vec!["inspect", s(&rig), "--allow-file-limits"],
        vec![
            "still",
            s(&rig),
            "--frame",
            "0",
            "-o",
            "x.png",
            "--allow-file-limits",
        ],
    ] {
        let o = Command::new(BIN).args(&args).current_dir(&dir).output().unwrap();
        refused(
            &o,
            &[
                "top.json: limits.max_frames: 4294967295",
                "hard ceiling of 1000000",
            ],
        );
    }
    assert!(!dir.join("x.png").exists());
    // The library refuses it too, whatever its caller allows.
    match Rig::from_json(LIMITS_AT_THEIR_TOP) {
        Err(RigError::Limit(l)) => {
            assert!(l.ceiling, "{l}");
            assert_eq!(
                (l.limit, l.max),
                ("max_frames", u64::from(Limits::CEILING.max_frames))
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn item4_file_raised_limits_need_allow_file_limits() {
    let dir = scratch("harden-item4-flag");
    let rig = write(&dir, "long.json", &long_rig(150_000, 3));
    let o = toonbend(&["validate", s(&rig)]);
    refused(
        &o,
        &[
            "clips.c.frames: 150000 frames, above the limit max_frames = 100000",
            "--allow-file-limits",
        ],
    );
    let ok = toonbend(&["validate", s(&rig), "--allow-file-limits"]);
    assert!(ok.status.success(), "{}", stderr(&ok));
}

/// A BVH of one joint and an end site over two frames `frame_time` seconds apart.
fn two_frames(frame_time: &str) -> String {
    format!(
        "HIERARCHY\nROOT a\n{{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n JOINT b\n {{\n  \
         OFFSET 0 -1 0\n  CHANNELS 1 Zrotation\n  End Site\n  {{\n   OFFSET 0 -1 0\n  }}\n }}\n}}\n\
         MOTION\nFrames: 2\nFrame Time: {frame_time}\n0 0 0 90\n0 0 1 80\n"
    )
}

#[test]
fn item5_a_huge_frame_time_is_refused_before_resampling() {
    for ft in ["1e30", "1000000", "3e38"] {
        let bvh = Bvh::parse(&two_frames(ft)).unwrap();
        match import(&bvh, &ImportOptions::default()) {
            Err(ImportError::TooManyFrames { line, max, .. }) => {
                assert_eq!((line, max), (18, 100_000), "{ft}");
            }
            other => panic!("Frame Time {ft}: {other:?}"),
        }
    }
    for ft in ["0", "-1", "NaN", "inf"] {
        let e = Bvh::parse(&two_frames(ft)).unwrap_err();
        assert_eq!(e.line, 18, "{ft}: {e}");
    }
    // An ordinary capture still imports.
    let ok = import(
        &Bvh::parse(&two_frames("0.04")).unwrap(),
        &ImportOptions::default(),
    )
    .unwrap();
    assert_eq!(ok.report.frames, 1);
}

/// `depth` joints, each inside the one before.
fn nested(depth: usize) -> String {
    let mut s =
        String::from("HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n");
    for i in 0..depth {
        s += &format!(" JOINT j{i}\n {{\n OFFSET 0 -1 0\n CHANNELS 1 Zrotation\n");
    }
    s += " End Site\n {\n OFFSET 0 -1 0\n }\n";
    s += &" }\n".repeat(depth);
    s += "}\nMOTION\nFrames: 1\nFrame Time: 0.04\n";
    s += &vec!["0"; depth + 3].join(" ");
    s.push('\n');
    s
}

#[test]
fn item6_ten_thousand_nested_joints_are_refused_at_their_line() {
    let e = Bvh::parse(&nested(10_000)).unwrap_err();
    assert!(matches!(e.problem, BvhProblem::TooMany { max: 64, .. }), "{e}");
    // The joint past the limit: the root's block opens on line 3, each joint takes 4 lines.
    assert_eq!(e.line, 2 + 3 + 4 * 63 + 1, "{e}");
    // As deep as a rig may be, the capture imports and the rig loads.
    let bvh = Bvh::parse(&nested(62)).unwrap();
    let rig = import(&bvh, &ImportOptions::default()).unwrap();
    Rig::from_json(&rig.to_json()).expect("the rig of the deepest capture loads");
}

/// The issue's 925-byte rig: a shape of 10 cubics spanning ±1e6 on a 36-unit bone.
fn far_art() -> String {
    let cubics: Vec<String> = (0..10)
        .map(|i| format!("C1000000,1000000 -1000000,-1000000 {},0", 3 * i))
        .collect();
    format!(
        r##"{{"format": "toonbend/1", "fps": 24,
        "bones": [{{"name": "hip", "length": 1}},
          {{"name": "thigh", "parent": "hip", "rotation": -90, "length": 36, "bend": {{"front": 1}}}}],
        "strokes": [{{"name": "s", "bones": ["thigh"], "kind": "shape", "path": "M0,0 {} Z", "fill": "#202020"}}],
        "clips": {{"walk": {{"frames": 4, "loop": true, "timelines": {{"thigh": {{"rotate": [
          {{"frame": 0, "value": -30}}, {{"frame": 2, "value": 30}}]}}}}}}}}}}"##,
        cubics.join(" ")
    )
}

#[test]
fn item7_art_far_larger_than_its_bending_bone_is_refused_at_load() {
    let dir = scratch("harden-item7");
    let rig = write(&dir, "far.json", &far_art());
    for args in [
        vec!["validate", s(&rig)],
        vec!["still", s(&rig), "--frame", "1", "-o", "x.png"],
    ] {
        let o = Command::new(BIN).args(&args).current_dir(&dir).output().unwrap();
        refused(
            &o,
            &[
                "far.json: strokes[0].path (stroke \"s\")",
                "27778 times the 36 units",
                "max_art_reach = 32",
            ],
        );
    }
    assert!(!dir.join("x.png").exists());
    // The limit is the library's: a caller may raise it.
    let wide = Limits {
        max_art_reach: 100_000,
        ..Limits::default()
    };
    Rig::from_json_with_limits(&far_art(), &wide).expect("within a raised reach");
}

#[test]
fn item8_workers_and_canvas_stay_within_the_memory_budget() {
    let dir = scratch("harden-item8");
    let out = dir.join("frames");
    let big = toonbend(&[
        "render",
        "builtin:walker",
        "--out",
        s(&out),
        "--size",
        "8192x8192",
        "--max-memory-mb",
        "100",
        "-q",
    ]);
    refused(
        &big,
        &["--size", "above the budget of 100 MiB", "--max-memory-mb"],
    );
    // One 4096 x 4096 worker needs about 109 MiB: two do not fit 150.
    let many = toonbend(&[
        "render",
        "builtin:walker",
        "--out",
        s(&out),
        "--size",
        "4096x4096",
        "--threads",
        "2",
        "--max-memory-mb",
        "150",
        "-q",
    ]);
    refused(&many, &["--threads 2", "1 fit (--threads 1)", "--max-memory-mb"]);
    assert!(!out.exists(), "nothing is written before the check");
}

#[test]
fn item9_curve_tables_and_captures_go_through_the_one_reader() {
    let good = root().join("tests/data/good_leg.json");
    let good = s(&good);
    let dir = scratch("harden-item9");
    // A device: refused before it is opened.
    let table = toonbend(&["inspect", good, "--curve", "table:/dev/zero"]);
    refused(&table, &["/dev/zero: not a regular file"]);
    let bvh = toonbend(&["import-bvh", "/dev/zero", "-o", s(&dir.join("o.json"))]);
    refused(&bvh, &["/dev/zero: not a regular file"]);
    // A file above --max-file-mb, and the message says the flag.
    let large = dir.join("large.bvh");
    std::fs::write(&large, vec![b' '; (1 << 20) + 10]).unwrap();
    let o = toonbend(&[
        "--max-file-mb",
        "1",
        "import-bvh",
        s(&large),
        "-o",
        s(&dir.join("o.json")),
    ]);
    refused(&o, &["above the limit max_file_bytes", "--max-file-mb"]);
    let o = toonbend(&[
        "--max-file-mb",
        "1",
        "inspect",
        good,
        "--curve",
        &format!("table:{}", s(&large)),
    ]);
    refused(&o, &["--max-file-mb"]);
    // A FIFO no one writes to: refused at once, not read for ever.
    let fifo = dir.join("pipe");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("SKIPPED: item9 FIFO case (mkfifo is not available)");
        return;
    }
    for args in [
        vec![
            "inspect".to_string(),
            good.to_string(),
            "--curve".into(),
            format!("table:{}", s(&fifo)),
        ],
        vec![
            "import-bvh".into(),
            s(&fifo).into(),
            "-o".into(),
            s(&dir.join("o.json")).into(),
        ],
    ] {
        let mut child = Command::new(BIN)
            .args(&args)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let start = Instant::now();
        while child.try_wait().unwrap().is_none() {
            if start.elapsed() > Duration::from_secs(20) {
                child.kill().unwrap();
                panic!("{args:?} blocked on a FIFO");
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        refused(&child.wait_with_output().unwrap(), &["not a regular file"]);
    }
}

#[test]
fn item13_sweep_with_a_thousand_b_max_values_says_so() {
    let dir = scratch("harden-item13-sweep");
    let values: Vec<String> = (0..1000).map(|i| (i % 180).to_string()).collect();
    let o = toonbend(&[
        "sweep",
        "builtin:walker",
        "--frame",
        "0",
        "--b-max",
        &values.join(","),
        "-o",
        s(&dir.join("s.png")),
    ]);
    refused(&o, &["--b-max: at most 32 values", "found 1000"]);
    assert!(!stderr(&o).contains("bad size"));
    assert!(!dir.join("s.png").exists());
}

fn good_leg_with(edit: impl Fn(&mut serde_json::Value)) -> String {
    let text = std::fs::read_to_string(root().join("tests/data/good_leg.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    edit(&mut v);
    serde_json::to_string_pretty(&v).unwrap()
}

fn validate_text(name: &str, text: &str) -> Output {
    let dir = scratch(&format!("harden-{name}"));
    let rig = write(&dir, &format!("{name}.json"), text);
    toonbend(&["validate", s(&rig)])
}

#[test]
fn item13_an_empty_bone_name_is_refused() {
    let text = good_leg_with(|v| {
        v["bones"][0]["name"] = "".into();
        v["bones"][1]["parent"] = "".into();
    });
    refused(
        &validate_text("empty-name", &text),
        &["bones[0].name", "a bone needs a name"],
    );
}

#[test]
fn validate_refuses_a_rig_without_clips_as_every_command_does() {
    let text = good_leg_with(|v| v["clips"] = serde_json::json!({}));
    refused(&validate_text("no-clips", &text), &["the rig has no clips"]);
}

#[test]
fn an_override_on_a_bone_that_cannot_bend_is_refused_naming_it() {
    let text = good_leg_with(|v| {
        v["clips"]["walk"]["overrides"] = serde_json::json!({"foot": {"add": [{"frame": 0, "value": 10}]}});
    });
    refused(
        &validate_text("override", &text),
        &["clips.walk.overrides.foot", "bone \"foot\" cannot bend"],
    );
}

#[test]
fn a_translate_key_with_three_numbers_says_two_are_expected() {
    let text = good_leg_with(|v| {
        v["clips"]["walk"]["timelines"]["hip"] =
            serde_json::json!({"translate": [{"frame": 0, "value": [1, 2, 3]}]});
    });
    let o = validate_text("translate3", &text);
    refused(
        &o,
        &[
            "clips.walk.timelines.hip.translate[0].value",
            "expected 2 numbers [x, y]",
        ],
    );
    assert!(!stderr(&o).contains("trailing characters"));
}

#[test]
fn import_bvh_draws_a_capture_that_walks_along_x_from_the_side() {
    // The root travels along +X: the default plane (auto) draws that as +x.
    let mut text = String::from(
        "HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n JOINT knee\n {\n  \
         OFFSET 0 -1 0\n  CHANNELS 1 Zrotation\n  End Site\n  {\n   OFFSET 0 -1 0\n  }\n }\n}\nMOTION\nFrames: 10\n\
         Frame Time: 0.04\n",
    );
    for f in 0..10 {
        text += &format!("{} 0 0 {}\n", f as f32 * 0.1, f * 3);
    }
    let dir = scratch("harden-plane");
    let bvh = write(&dir, "walk.bvh", &text);
    let o = toonbend(&["import-bvh", s(&bvh), "-o", s(&dir.join("walk.json"))]);
    assert!(o.status.success(), "{}", stderr(&o));
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(said.contains("+x = capture (1.000, 0.000, 0.000)"), "{said}");
}

/// Whether `prlimit` runs; in CI (`TOONBEND_PRLIMIT=1`) its absence is a failure.
fn have_prlimit() -> bool {
    let ok = Command::new("prlimit")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            std::env::var_os("TOONBEND_PRLIMIT").is_none(),
            "TOONBEND_PRLIMIT is set but prlimit (util-linux) does not run"
        );
        eprintln!("SKIPPED: adversarial suite under a memory limit: prlimit (util-linux) is not installed");
    }
    ok
}

#[test]
fn adversarial_inputs_exit_2_under_a_memory_limit() {
    if !have_prlimit() {
        return;
    }
    let dir = scratch("harden-adversarial");
    let top = write(&dir, "top.json", LIMITS_AT_THEIR_TOP);
    let huge = write(&dir, "huge.json", &long_rig(1_000_000, 20));
    let far = write(&dir, "far.json", &far_art());
    let ft30 = write(&dir, "ft30.bvh", &two_frames("1e30"));
    let ft6 = write(&dir, "ft6.bvh", &two_frames("1000000"));
    let deep = write(&dir, "deep.bvh", &nested(10_000));
    let good = root().join("tests/data/good_leg.json");
    let b_max: Vec<String> = (0..1000).map(|i| (i % 180).to_string()).collect();
    let o = |name: &str| dir.join(name).to_str().unwrap().to_string();
    let cases: Vec<Vec<String>> = vec![
        vec!["validate".into(), s(&top).into()],
        vec!["inspect".into(), s(&top).into(), "--allow-file-limits".into()],
        vec![
            "inspect".into(),
            s(&huge).into(),
            "--allow-file-limits".into(),
            "--summary".into(),
        ],
        vec!["inspect".into(), s(&huge).into()],
        vec![
            "still".into(),
            s(&far).into(),
            "--frame".into(),
            "1".into(),
            "-o".into(),
            o("far.png"),
        ],
        vec!["import-bvh".into(), s(&ft30).into(), "-o".into(), o("a.json")],
        vec!["import-bvh".into(), s(&ft6).into(), "-o".into(), o("b.json")],
        vec!["import-bvh".into(), s(&deep).into(), "-o".into(), o("c.json")],
        vec!["import-bvh".into(), "/dev/zero".into(), "-o".into(), o("d.json")],
        vec![
            "inspect".into(),
            s(&good).into(),
            "--curve".into(),
            "table:/dev/zero".into(),
        ],
        vec![
            "render".into(),
            "builtin:walker".into(),
            "--out".into(),
            o("frames"),
            "--size".into(),
            "8192x8192".into(),
            "--threads".into(),
            "64".into(),
            "-q".into(),
            "--max-memory-mb".into(),
            "200".into(),
        ],
        vec![
            "sweep".into(),
            "builtin:walker".into(),
            "--frame".into(),
            "0".into(),
            "--b-max".into(),
            b_max.join(","),
            "-o".into(),
            o("s.png"),
        ],
    ];
    let mut faults = Vec::new();
    for args in &cases {
        // 512 MiB of address space: enough for every refusal, far from what the inputs ask
        // (the huge rig's solve alone would take about 2 GB).
        let out = Command::new("prlimit")
            .arg("--as=536870912")
            .arg(BIN)
            .args(args)
            .current_dir(&dir)
            .output()
            .unwrap();
        let e = stderr(&out);
        let first = e.lines().next().unwrap_or_default();
        if out.status.code() != Some(2) || !first.starts_with("error: ") || e.contains("panicked") {
            faults.push(format!("{args:?}: exit {:?}, stderr {e}", out.status.code()));
        }
    }
    let inputs = [
        "top.json",
        "huge.json",
        "far.json",
        "ft30.bvh",
        "ft6.bvh",
        "deep.bvh",
    ];
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| !inputs.contains(&n.as_str()))
        .collect();
    assert!(left.is_empty(), "wrote {left:?}");
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}
