//! The loader's own checks, through the library API (the CLI's messages are tested with the
//! bad-input corpus in `tests/bad_inputs/`).

use super::*;

fn rig_with(bones: &str, clips: &str, extra: &str) -> String {
    format!(r#"{{"format": "toonbend/1", "fps": 24, "bones": [{bones}], "clips": {{{clips}}}{extra}}}"#)
}

const ONE_BONE: &str = r#"{"name": "root", "length": 1}"#;

fn err(text: &str) -> RigError {
    match Rig::from_json(text) {
        Ok(_) => panic!("loaded: {text}"),
        Err(e) => e,
    }
}

#[test]
fn a_minimal_rig_loads() {
    let rig = Rig::from_json(&rig_with(ONE_BONE, r#""idle": {"frames": 1}"#, "")).unwrap();
    assert_eq!(rig.bones().len(), 1);
    assert_eq!(rig.clips()[0].frames(), 1);
}

#[test]
fn trailing_text_is_refused_with_its_place() {
    let text = format!("{}\n  x", rig_with(ONE_BONE, "", ""));
    match err(&text) {
        RigError::Syntax {
            line,
            column,
            message,
        } => {
            assert_eq!((line, column), (2, 3));
            assert!(message.contains("trailing"), "{message}");
        }
        e => panic!("{e}"),
    }
}

#[test]
fn bytes_that_are_not_utf8_are_placed() {
    let text = rig_with(r#"{"name": "r\u00e9", "length": 1}"#, "", "");
    let mut bytes = text.replace(r"\u00e9", "\u{1}").into_bytes();
    let at = bytes.iter().position(|&b| b == 1).unwrap();
    bytes[at] = 0xE9;
    match Rig::from_slice(&bytes, &Limits::default()) {
        Err(RigError::Syntax {
            line: 1,
            column,
            message,
        }) => {
            assert_eq!(column, at + 1);
            assert!(
                message.contains("0xE9") && message.contains(&format!("offset {at}")),
                "{message}"
            );
        }
        other => panic!("{other:?}"),
    }
    let utf16 = [0xFF, 0xFE, b'{', 0];
    let e = Rig::from_slice(&utf16, &Limits::default()).unwrap_err();
    assert!(e.to_string().contains("UTF-16"), "{e}");
}

#[test]
fn numbers_beyond_f32_and_f64_are_refused_with_a_path() {
    let e = err(&rig_with(r#"{"name": "root", "length": 1e39}"#, "", "")).to_string();
    assert!(
        e.starts_with("bones[0].length (bone \"root\"): length must be a finite number"),
        "{e}"
    );
    match err(&rig_with(r#"{"name": "root", "length": 1e400}"#, "", "")) {
        RigError::Shape { path, message } => {
            assert_eq!(path, "bones[0].length");
            assert!(
                message.contains("number out of range") && message.contains("column"),
                "{message}"
            );
        }
        e => panic!("{e}"),
    }
}

#[test]
fn huge_but_finite_numbers_are_out_of_range() {
    let e = err(&rig_with(r#"{"name": "root", "x": 1e30, "length": 1}"#, "", "")).to_string();
    assert!(
        e.contains("bones[0].x") && e.contains("from -1000000 to 1000000"),
        "{e}"
    );
}

#[test]
fn a_file_raises_its_limits_only_when_allowed() {
    let clips = r#""long": {"frames": 200000}"#;
    let limits = rig_with(ONE_BONE, clips, r#", "limits": {"max_frames": 300000}"#);
    assert!(Rig::from_json(&limits).is_ok());
    let strict = Limits {
        file_may_raise: false,
        ..Limits::default()
    };
    match Rig::from_json_with_limits(&limits, &strict) {
        Err(RigError::Limit(l)) => {
            assert_eq!((l.limit, l.max, l.found), ("max_frames", 100_000, 200_000));
            assert_eq!(l.path, "clips.long.frames");
            assert!(l.to_string().contains("does not let a file raise"), "{l}");
        }
        other => panic!("{other:?}"),
    }
    // Lowering is always allowed.
    let lower = rig_with(
        ONE_BONE,
        r#""c": {"frames": 20}"#,
        r#", "limits": {"max_frames": 10}"#,
    );
    assert!(matches!(
        Rig::from_json_with_limits(&lower, &strict),
        Err(RigError::Limit(l)) if l.max == 10
    ));
}

#[test]
fn the_work_of_a_solve_is_bounded_before_it_starts() {
    let bones: Vec<String> = (0..50)
        .map(|i| format!(r#"{{"name": "b{i}", "length": 1}}"#))
        .collect();
    let text = rig_with(&bones.join(","), r#""long": {"frames": 100000}"#, "");
    match err(&text) {
        RigError::Limit(l) => {
            assert_eq!(l.limit, "max_bone_frames");
            assert_eq!(l.found, 5_000_000);
            assert!(l.to_string().contains("\"max_bone_frames\": N"), "{l}");
        }
        e => panic!("{e}"),
    }
}

#[test]
fn the_file_size_and_nesting_are_checked_first() {
    let small = Limits {
        max_file_bytes: 10,
        ..Limits::default()
    };
    let e = Rig::from_json_with_limits(&rig_with(ONE_BONE, "", ""), &small).unwrap_err();
    assert!(
        matches!(&e, RigError::Limit(l) if l.limit == "max_file_bytes"),
        "{e}"
    );
    assert!(e.to_string().contains("--max-file-mb"), "{e}");
    let deep = format!(
        r#"{{"format": "toonbend/1", "name": {}0{}}}"#,
        "[".repeat(70),
        "]".repeat(70)
    );
    assert!(matches!(err(&deep), RigError::Limit(l) if l.limit == "max_json_depth"));
}

#[test]
fn a_long_list_of_problems_is_cut_and_counted() {
    let bones: Vec<String> = (0..100)
        .map(|i| format!(r#"{{"name": "b{i}", "length": -1}}"#))
        .collect();
    match err(&rig_with(&bones.join(","), "", "")) {
        RigError::Invalid(issues) => {
            assert_eq!(issues.len(), MAX_LISTED_ISSUES + 1);
            assert_eq!(
                issues.last().map(|i| &i.problem),
                Some(&Problem::More {
                    count: 100 - MAX_LISTED_ISSUES
                })
            );
        }
        e => panic!("{e}"),
    }
}

#[test]
fn keys_out_of_order_and_twice_at_a_frame_are_told_apart() {
    let clip = |frames: &str| {
        let keys: Vec<String> = frames
            .split(',')
            .map(|f| format!(r#"{{"frame": {f}, "value": 0}}"#))
            .collect();
        rig_with(
            ONE_BONE,
            &format!(
                r#""c": {{"frames": 8, "timelines": {{"root": {{"rotate": [{}]}}}}}}"#,
                keys.join(",")
            ),
            "",
        )
    };
    let e = err(&clip("0,4,4")).to_string();
    assert!(e.contains("rotate[2].frame: two keys at frame 4"), "{e}");
    let e = err(&clip("0,4,2")).to_string();
    assert!(
        e.contains("rotate[2].frame: key at frame 2 comes after the key at frame 4"),
        "{e}"
    );
}

#[test]
fn a_clip_stores_only_the_bones_it_animates() {
    let bones = format!(r#"{ONE_BONE}, {{"name": "arm", "parent": "root", "length": 2}}"#);
    let clips = r#""c": {"frames": 4, "timelines": {"arm": {"rotate": [{"frame": 0, "value": 90}]}}}"#;
    let rig = Rig::from_json(&rig_with(&bones, clips, "")).unwrap();
    let clip = &rig.clips()[0];
    assert_eq!(clip.animated().len(), 1);
    let arm = rig.bone_id("arm").unwrap();
    let root = rig.bone_id("root").unwrap();
    assert_eq!(clip.timelines(arm).rotate.len(), 1);
    assert!(clip.timelines(root).rotate.is_empty());
    let pose = crate::sample(&rig, Some(crate::ClipId(0)), 0.0);
    assert!((pose.bone(arm).angle - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
}
