//! The spec's test vectors (`tests/data/bend-vectors.json`, or the file named by
//! `TOONBEND_BEND_VECTORS`): every case of every section within the tolerances in `about`.

use glam::Vec2;
use serde_json::Value;
use std::f64::consts::TAU;
use toonbend::bend::{self, BendParams, BoneArc, BoneMotion, Curve};

use crate::support::root;

const ANGLE_EPS: f64 = 1e-3;
const VALUE_EPS: f64 = 1e-3;
const SPEED_REL: f64 = 1e-3;
const ARC_REL: f64 = 1e-3;
const KIND_RAW_ABOVE: f64 = 0.01;

fn load_vectors() -> (String, Value) {
    let path = std::env::var_os("TOONBEND_BEND_VECTORS")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| root().join("tests/data/bend-vectors.json"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (path.display().to_string(), value)
}

fn num(v: &Value, what: &str) -> f64 {
    v.as_f64()
        .unwrap_or_else(|| panic!("{what}: expected a number, found {v}"))
}

fn vec2(v: &Value, what: &str) -> Vec2 {
    let a = v.as_array().unwrap_or_else(|| panic!("{what}: expected [x, y]"));
    assert_eq!(a.len(), 2, "{what}: expected [x, y]");
    Vec2::new(num(&a[0], what) as f32, num(&a[1], what) as f32)
}

fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

/// Checks one section; returns the number of cases checked and every mismatch found.
fn check_bend(cases: &[Value]) -> (usize, Vec<String>) {
    let mut errors = Vec::new();
    for case in cases {
        let input = &case["input"];
        let expect = &case["expect"];
        let name = input["name"].as_str().unwrap_or("?").to_string();
        let j1 = vec2(&input["j1"], "j1");
        let j2 = vec2(&input["j2"], "j2");
        let motion = BoneMotion {
            j1,
            j2,
            j2_next: vec2(&input["j2_next"], "j2_next"),
            j3: (!input["j3"].is_null()).then(|| vec2(&input["j3"], "j3")),
        };
        let params = BendParams {
            b_max: num(&input["b_max"], "b_max") as f32,
            v_max: num(&input["v_max"], "v_max") as f32,
            alpha: num(&input["alpha"], "alpha") as f32,
            child_bias: num(&input["child_bias"], "child_bias") as f32,
            front: num(&input["front"], "front") as f32,
            fps: num(&input["fps"], "fps") as f32,
            curve: Curve::Paper,
        };
        let got = bend::solve(&motion, &params);
        let mut check = |field: &str, ok: bool, got: String, want: String| {
            if !ok {
                errors.push(format!("bend case {name}: {field} = {got}, expected {want}"));
            }
        };
        let speed = num(&expect["speed"], "speed");
        check(
            "speed",
            (f64::from(got.speed) - speed).abs() <= SPEED_REL * speed.abs().max(1e-9),
            got.speed.to_string(),
            speed.to_string(),
        );
        for (field, value) in [("theta", got.theta), ("gamma", got.gamma)] {
            let want = num(&expect[field], field);
            check(
                field,
                angle_gap(f64::from(value), want) <= ANGLE_EPS,
                value.to_string(),
                want.to_string(),
            );
        }
        for (field, value) in [
            ("skew", got.skew),
            ("raw", got.raw),
            ("factor", got.factor),
            ("bend", got.bend),
        ] {
            let want = num(&expect[field], field);
            check(
                field,
                (f64::from(value) - want).abs() <= VALUE_EPS,
                value.to_string(),
                want.to_string(),
            );
        }
        match (&expect["phi"], got.phi) {
            (Value::Null, None) => {}
            (Value::Null, Some(p)) => check("phi", false, p.to_string(), "null".into()),
            (want, got_phi) => {
                let want = num(want, "phi");
                let ok = got_phi.is_some_and(|p| (f64::from(p) - want).abs() <= ANGLE_EPS);
                check("phi", ok, format!("{got_phi:?}"), want.to_string());
            }
        }
        let want_kind = expect["kind"].as_str().unwrap_or("?");
        if want_kind == "still" || num(&expect["raw"], "raw").abs() > KIND_RAW_ABOVE {
            check(
                "kind",
                got.kind.as_str() == want_kind,
                got.kind.as_str().into(),
                want_kind.into(),
            );
        }
        let arc = BoneArc::new(j1, j2, params.front, got.bend);
        let length = f64::from((j2 - j1).length());
        for probe in case["arc"].as_array().map(Vec::as_slice).unwrap_or(&[]) {
            let (u, v) = (num(&probe["u"], "u") as f32, num(&probe["v"], "v") as f32);
            let want = vec2(&probe["p"], "p");
            let p = arc.point(u, v);
            let ok = f64::from(p.distance(want)) <= ARC_REL * length;
            check(&format!("arc({u}, {v})"), ok, p.to_string(), want.to_string());
        }
    }
    (cases.len(), errors)
}

fn check_smoothing(cases: &[Value]) -> (usize, Vec<String>) {
    let mut errors = Vec::new();
    for (i, case) in cases.iter().enumerate() {
        let input: Vec<f32> = case["input"]
            .as_array()
            .expect("input")
            .iter()
            .map(|v| num(v, "input") as f32)
            .collect();
        let want: Vec<f64> = case["expect"]
            .as_array()
            .expect("expect")
            .iter()
            .map(|v| num(v, "expect"))
            .collect();
        let looping = case["looping"].as_bool().expect("looping");
        let got = toonbend::smoothing::smooth_paper(&input, looping);
        let ok = got.len() == want.len()
            && got
                .iter()
                .zip(&want)
                .all(|(g, w)| (f64::from(*g) - w).abs() <= VALUE_EPS);
        if !ok {
            errors.push(format!(
                "smoothing_paper case {i}: got {got:?}, expected {want:?}"
            ));
        }
    }
    (cases.len(), errors)
}

fn check_hyperextension(cases: &[Value]) -> (usize, Vec<String>) {
    let mut errors = Vec::new();
    for (i, case) in cases.iter().enumerate() {
        let interior = bend::interior_angle(
            vec2(&case["j0"], "j0"),
            vec2(&case["j1"], "j1"),
            vec2(&case["j2"], "j2"),
        );
        let want = num(&case["interior"], "interior");
        if (f64::from(interior) - want).abs() > ANGLE_EPS {
            errors.push(format!(
                "hyperextension case {i}: interior {interior}, expected {want}"
            ));
        }
    }
    (cases.len(), errors)
}

/// Runs every section of a vectors document; an error for each mismatch, a missing section
/// or a document with no cases.
fn check_document(doc: &Value) -> Vec<String> {
    let mut errors = Vec::new();
    let mut total = 0;
    type Check = fn(&[Value]) -> (usize, Vec<String>);
    let sections: [(&str, Check); 3] = [
        ("bend", check_bend),
        ("smoothing_paper", check_smoothing),
        ("hyperextension", check_hyperextension),
    ];
    for (name, check) in sections {
        match doc[name].as_array() {
            Some(cases) => {
                let (n, e) = check(cases);
                total += n;
                errors.extend(e);
            }
            None => errors.push(format!("section {name} is missing")),
        }
    }
    if total == 0 {
        errors.push("the vectors file has no cases".into());
    }
    errors
}

#[test]
fn bend_vectors_pass() {
    let (path, doc) = load_vectors();
    let errors = check_document(&doc);
    assert!(
        errors.is_empty(),
        "{path}: {} mismatches:\n{}",
        errors.len(),
        errors.join("\n")
    );
}

#[test]
fn bend_vectors_check_fails_on_any_wrong_value() {
    let (_, doc) = load_vectors();
    // Corrupt one expected value in each section: the check must notice each.
    let mut bad = doc.clone();
    let b = bad["bend"][5]["expect"]["bend"].as_f64().unwrap();
    bad["bend"][5]["expect"]["bend"] = (b + 0.01).into();
    assert!(!check_document(&bad).is_empty(), "a wrong bend passed");
    let mut bad = doc.clone();
    let p = bad["bend"][7]["arc"][2]["p"][0].as_f64().unwrap();
    bad["bend"][7]["arc"][2]["p"][0] = (p + 1.0).into();
    assert!(!check_document(&bad).is_empty(), "a wrong arc point passed");
    let mut bad = doc.clone();
    bad["smoothing_paper"][0]["expect"][1] = 0.3.into();
    assert!(!check_document(&bad).is_empty(), "a wrong smoothed value passed");
    let mut bad = doc.clone();
    bad["hyperextension"][1]["interior"] = 3.0.into();
    assert!(!check_document(&bad).is_empty(), "a wrong interior angle passed");
    let mut bad = doc;
    bad["bend"][9]["expect"]["kind"] = "none".into();
    assert!(!check_document(&bad).is_empty(), "a wrong kind passed");
}

#[test]
fn bend_vectors_check_fails_on_an_empty_file() {
    let empty: Value =
        serde_json::json!({"about": "", "bend": [], "smoothing_paper": [], "hyperextension": []});
    assert!(!check_document(&empty).is_empty());
    assert!(!check_document(&serde_json::json!({})).is_empty());
}
