//! Stroke path data is read and checked by the loader in every build: this module runs with
//! and without the `render` feature and expects the same answers in both (a lean build once
//! kept path data as text and accepted rigs the full build refused).

use toonbend::Rig;
use toonbend::rig2d::path::PathSegment;

use crate::support::root;

/// A one-bone rig whose one stroke has path data `path`.
fn rig_with_path(path: &str) -> String {
    format!(
        r##"{{"format": "toonbend/1", "fps": 24,
  "bones": [{{ "name": "arm", "length": 20 }}],
  "strokes": [{{ "name": "hand", "bones": ["arm"], "kind": "shape", "path": "{path}", "fill": "#202020" }}]}}"##
    )
}

/// The loader's answer: `ok` or the error as a person reads it.
fn answer(path: &str) -> String {
    match Rig::from_json(&rig_with_path(path)) {
        Ok(_) => "ok".into(),
        Err(e) => e.to_string(),
    }
}

#[test]
fn validation_gives_the_same_answer_in_every_build() {
    let p = "strokes[0].path (stroke \"hand\"): path data does not parse at byte";
    let cases = [
        ("M0,0 L20,0 A5 5 0 0 1 20,10 q5 0 5 5 T0 10 z", "ok".to_string()),
        ("M.5.5 h3 v-1 s1 1 2 2 c1 1 2 2 3 3 Z l1 1", "ok".to_string()),
        (
            "M0,0 L10,0 X5",
            format!(
                "{p} 11: unexpected data, expected a path command (M L H V C S Q T A Z, or lower case) or a number"
            ),
        ),
        (
            "L10,0",
            format!("{p} 0: found 'L', expected a moveto (M or m) first"),
        ),
        ("", format!("{p} 0: empty path data")),
        (
            "M0 0 L1",
            format!("{p} 7: the path data ends where a number is expected"),
        ),
        (
            "M0 0 A1 1 0 2 1 3 3",
            format!("{p} 12: expected an arc flag (0 or 1)"),
        ),
        (
            "M0,0 L8e7,0",
            format!("{p} 6: segment 2 reaches x = 80000000, beyond -1000000 to 1000000"),
        ),
        (
            "M0 0 L5 0 A900000 900000 0 1 1 15 0",
            format!("{p} 10: segment 3 reaches y = -1800000, beyond -1000000 to 1000000"),
        ),
    ];
    for (path, want) in cases {
        assert_eq!(answer(path), want, "{path:?}");
    }
}

#[test]
fn a_loaded_stroke_holds_its_path_read() {
    let rig = Rig::from_json(&rig_with_path("M1,2 h3 v-1 z")).unwrap();
    let stroke = &rig.strokes()[0];
    assert_eq!(stroke.path_data(), "M1,2 h3 v-1 z");
    let ends: Vec<_> = stroke
        .path()
        .segments()
        .iter()
        .map(|s| match *s {
            PathSegment::MoveTo(p) | PathSegment::LineTo(p) => Some((p.x, p.y)),
            _ => None,
        })
        .collect();
    assert_eq!(ends, [Some((1.0, 2.0)), Some((4.0, 2.0)), Some((4.0, 1.0)), None]);
}

/// The path cases of the bad-input corpus, through the library: the fragments the CLI must
/// print are in the loader's message whatever the build.
#[test]
fn the_corpus_path_cases_are_refused_in_every_build() {
    let dir = root().join("tests/bad_inputs");
    let names = [
        "svg_path_bad_command",
        "svg_path_coordinate_too_large",
        "svg_path_no_moveto",
        "too_many_path_segments",
    ];
    for name in names {
        let text = std::fs::read_to_string(dir.join(format!("{name}.json"))).unwrap();
        let expect = std::fs::read_to_string(dir.join(format!("{name}.expect"))).unwrap();
        let message = match Rig::from_json(&text) {
            Ok(_) => panic!("{name}: loaded"),
            Err(e) => e.to_string(),
        };
        for fragment in expect.lines().filter(|l| !l.trim().is_empty()) {
            assert!(
                message.contains(fragment),
                "{name}: {fragment:?} not in {message:?}"
            );
        }
    }
}
