//! Bends that never pop, by default (issue 13): on the walker's walk, run and throw, on a
//! quadruped written apart from it and on the CMU walk, whole-clip, `--causal` and in the
//! real-time bender at a jittered 60 Hz, with the bend kept; and `--smoothing paper` exactly
//! as the paper's rule printed its bends before.
//!
//! A pop ([`toonbend::pops`]): a step where the drawn bend changes sign with 10 degrees or more
//! on both sides, or changes faster than 30 degrees per 1/24 s.

use toonbend::bvh::{Bvh, ImportOptions, import};
use toonbend::pops;
use toonbend::realtime::{JitteredTicks, play};
use toonbend::{ClipBends, RealtimeBender, RealtimeOptions, Rig, Smoothing, SolveOptions};

use crate::support::root;

fn rig(path: &str) -> Rig {
    Rig::from_json(&std::fs::read_to_string(root().join(path)).unwrap()).unwrap()
}

/// The clips of the goal: the walker's three, the quadruped's trot, and the CMU walk when
/// `TOONBEND_MOCAP_DIR` names its directory (said aloud when it does not).
fn clips() -> Vec<(String, Rig, String)> {
    let walker = rig("examples/walk_cycle/walker.json");
    let mut out: Vec<(String, Rig, String)> = ["walk", "run", "throw"]
        .iter()
        .map(|c| (format!("walker {c}"), walker.clone(), c.to_string()))
        .collect();
    out.push((
        "quadruped trot".into(),
        rig("examples/quadruped/quadruped.json"),
        "trot".into(),
    ));
    match std::env::var_os("TOONBEND_MOCAP_DIR") {
        None => eprintln!("note: TOONBEND_MOCAP_DIR is unset; the CMU walk is left out of the pop counts"),
        Some(dir) => {
            let text =
                std::fs::read_to_string(std::path::Path::new(&dir).join("cmu_07_01_walk.bvh")).unwrap();
            let options = ImportOptions {
                first_frame: 1,
                ..ImportOptions::default()
            };
            let imported = import(&Bvh::parse(&text).unwrap(), &options).unwrap();
            let cmu = Rig::from_json(&imported.to_json()).unwrap();
            let clip = cmu.clip(cmu.default_clip().unwrap()).name().to_string();
            out.push(("CMU 07_01 walk".into(), cmu, clip));
        }
    }
    out
}

/// Pops over every bendable bone, the mean |bend| over them, and the largest change in a frame.
fn measure(rig: &Rig, clip: &str, options: &SolveOptions) -> (usize, f32, f32) {
    let id = rig.clip_id(clip).unwrap();
    let looping = rig.clip(id).looping();
    let bends = ClipBends::solve(rig, id, options);
    let (mut popped, mut mean, mut jump) = (0, 0.0, 0.0f32);
    for &b in bends.bones() {
        let s = bends.series(b);
        popped += pops::count_pops(&s, looping, rig.fps());
        mean += s.iter().map(|x| x.abs()).sum::<f32>() / s.len() as f32 / bends.bones().len() as f32;
        for (a, next) in pops::steps(&s, looping) {
            jump = jump.max((next - a).abs());
        }
    }
    (popped, mean, jump)
}

fn smoothing(s: Smoothing, causal: bool) -> SolveOptions {
    SolveOptions {
        smoothing: Some(s),
        causal,
        ..SolveOptions::default()
    }
}

#[test]
fn the_default_does_not_pop_and_keeps_the_bend() {
    for (name, rig, clip) in clips() {
        let (paper_pops, paper_mean, _) = measure(&rig, &clip, &smoothing(Smoothing::Paper, false));
        let (popped, mean, jump) = measure(&rig, &clip, &SolveOptions::default());
        let (causal_pops, causal_mean, _) = measure(
            &rig,
            &clip,
            &SolveOptions {
                causal: true,
                ..SolveOptions::default()
            },
        );
        eprintln!(
            "{name}: paper {paper_pops} pops, mean {:.1}; default {popped} pops, {:.0}% kept; causal {causal_pops}, {:.0}%",
            paper_mean.to_degrees(),
            100.0 * mean / paper_mean,
            100.0 * causal_mean / paper_mean
        );
        assert!(
            paper_pops > 0,
            "{name}: the paper's rule pops here, so the test means something"
        );
        assert_eq!(popped, 0, "{name}: pops with the default");
        assert_eq!(causal_pops, 0, "{name}: pops with --causal");
        assert!(mean >= 0.85 * paper_mean, "{name}: {mean} kept of {paper_mean}");
        assert!(
            causal_mean >= 0.85 * paper_mean,
            "{name}: causal {causal_mean} of {paper_mean}"
        );
        assert!(
            jump <= 30f32.to_radians(),
            "{name}: a jump of {} degrees",
            jump.to_degrees()
        );
    }
}

#[test]
fn the_real_time_bender_does_not_pop_at_a_jittered_60_hz() {
    for (name, rig, clip) in clips() {
        let id = rig.clip_id(&clip).unwrap();
        let (_, paper_mean, _) = measure(&rig, &clip, &smoothing(Smoothing::Paper, false));
        let mut bender = RealtimeBender::new(&rig, RealtimeOptions::default());
        // Three cycles of a loop, or the clip once, at 60 Hz give or take half a tick.
        let cycles = if rig.clip(id).looping() { 3.0 } else { 1.0 };
        let seconds = cycles * rig.clip(id).frames() as f32 / rig.fps();
        let played = play(&mut bender, &rig, id, seconds, JitteredTicks::new(60.0, 7));
        eprintln!(
            "{name}: {} pops in {} ticks, {:.0}% kept",
            played.pops(),
            played.ticks,
            100.0 * played.mean_abs / paper_mean
        );
        assert!(
            played.ticks as f32 > 50.0 * seconds,
            "{name}: {} ticks",
            played.ticks
        );
        assert_eq!(played.pops(), 0, "{name}: pops in real time");
        assert!(
            played.mean_abs >= 0.85 * paper_mean,
            "{name}: {} kept of {paper_mean}",
            played.mean_abs
        );
    }
}

#[test]
fn a_hinge_fades_into_its_pair_over_frames_and_is_whole_at_its_limit() {
    // The walker's far knee leaves its limit between frames 2 and 3: the paper's pair arc
    // gives way to two arcs of other signs there, in one frame.
    let walker = rig("examples/walk_cycle/walker.json");
    let walk = walker.clip_id("walk").unwrap();
    let paper = ClipBends::solve(&walker, walk, &smoothing(Smoothing::Paper, false));
    let steady = ClipBends::solve(&walker, walk, &SolveOptions::default());
    let shin = walker.bone_id("shin_r").unwrap();
    let weight = |t: usize| steady.get(t, shin).unwrap().pair_blend.map_or(0.0, |p| p.weight);
    assert!(paper.get(2, shin).unwrap().hyperextended && !paper.get(3, shin).unwrap().hyperextended);
    for t in 0..steady.frames() {
        if paper.get(t, shin).unwrap().hyperextended {
            assert_eq!(weight(t), 1.0, "frame {t}: at the limit the pair is whole");
        }
        let next = (t + 1) % steady.frames();
        assert!(
            (weight(next) - weight(t)).abs() <= 1.0 / 3.0 + 1e-6,
            "frame {t}: the pair's weight jumps from {} to {}",
            weight(t),
            weight(next)
        );
    }
    assert!(
        weight(3) > 0.0 && weight(3) < 1.0,
        "frame 3 fades out of the pair"
    );
}

/// `toonbend inspect builtin:walker --clip C --format csv --smoothing paper` against the rows
/// the paper's rule printed before the steady smoothing existed, `tests/data/inspect/*.csv`
/// (written by `toonbend inspect builtin:walker --clip C --format csv` at commit 6445469, when
/// the paper's rule was the default). Every number is the same text; the `kind` column now
/// names the drawn bend's side, so it is checked against `bend_deg` instead.
#[cfg(feature = "cli")]
#[test]
fn the_papers_smoothing_prints_the_papers_bends_exactly() {
    for clip in ["walk", "run", "throw"] {
        let out = crate::support::toonbend(&[
            "inspect",
            "builtin:walker",
            "--clip",
            clip,
            "--format",
            "csv",
            "--smoothing",
            "paper",
        ]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let now = String::from_utf8(out.stdout).unwrap();
        let path = root().join(format!("tests/data/inspect/walker_{clip}_paper.csv"));
        let before = std::fs::read_to_string(&path).unwrap();
        assert_eq!(now.lines().count(), before.lines().count(), "{clip}: rows");
        for (i, (n, b)) in now.lines().zip(before.lines()).enumerate() {
            let (n, b): (Vec<&str>, Vec<&str>) = (n.split(',').collect(), b.split(',').collect());
            assert_eq!(n[..10], b[..10], "{clip} row {i}");
            if i == 0 {
                assert_eq!(n[10], "kind");
                continue;
            }
            let bend: f32 = n[9].parse().unwrap();
            let want = match () {
                _ if bend > 0.0 => "convex",
                _ if bend < 0.0 => "concave",
                _ if b[10] == "still" => "still",
                _ => "none",
            };
            assert_eq!(n[10], want, "{clip} row {i}: the kind of a bend of {bend}");
        }
    }
}

/// The walker reflected left to right: world x negated, every relative turn and offset across
/// a parent negated, and each bone's front with them.
fn mirrored(text: &str) -> String {
    let mut rig: serde_json::Value = serde_json::from_str(text).unwrap();
    let negate = |v: &mut serde_json::Value| {
        if let Some(x) = v.as_f64() {
            *v = (-x).into();
        }
    };
    for bone in rig["bones"].as_array_mut().unwrap() {
        let root = bone.get("parent").is_none();
        if root {
            // A root's rotation is absolute: 90 (up) stays 90, as 180 minus itself.
            let r = bone
                .get("rotation")
                .and_then(serde_json::Value::as_f64)
                .unwrap_or(0.0);
            bone["rotation"] = (180.0 - r).into();
            if let Some(x) = bone.get_mut("x") {
                negate(x);
            }
        } else {
            // Only the fields the bone has: indexing a missing one would add a null.
            for key in ["rotation", "y"] {
                if let Some(v) = bone.get_mut(key) {
                    negate(v);
                }
            }
        }
        // The front is a whole number, +1 or -1.
        if let Some(front) = bone.get_mut("bend").and_then(|b| b.get_mut("front")) {
            *front = (-front.as_i64().unwrap()).into();
        }
    }
    let roots: Vec<String> = rig["bones"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|b| b.get("parent").is_none())
        .map(|b| b["name"].as_str().unwrap().to_string())
        .collect();
    for clip in rig["clips"].as_object_mut().unwrap().values_mut() {
        for (bone, t) in clip["timelines"].as_object_mut().unwrap() {
            for key in t
                .get_mut("rotate")
                .and_then(|r| r.as_array_mut())
                .into_iter()
                .flatten()
            {
                negate(&mut key["value"]);
            }
            // A root moves in world x; a child's offset across its parent flips.
            let axis = if roots.contains(bone) { 0 } else { 1 };
            for key in t
                .get_mut("translate")
                .and_then(|r| r.as_array_mut())
                .into_iter()
                .flatten()
            {
                negate(&mut key["value"][axis]);
            }
        }
    }
    rig.to_string()
}

#[test]
fn a_mirrored_rig_bends_and_flips_as_the_original() {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    let (rig, mirror) = (
        Rig::from_json(&text).unwrap(),
        Rig::from_json(&mirrored(&text)).unwrap(),
    );
    for s in [Smoothing::Paper, Smoothing::STEADY] {
        for clip in ["walk", "run", "throw"] {
            let (a, b) = (
                ClipBends::solve(&rig, rig.clip_id(clip).unwrap(), &smoothing(s, false)),
                ClipBends::solve(&mirror, mirror.clip_id(clip).unwrap(), &smoothing(s, false)),
            );
            for &bone in a.bones() {
                let (x, y) = (a.series(bone), b.series(bone));
                let off = x.iter().zip(&y).map(|(p, q)| (p - q).abs()).fold(0.0, f32::max);
                // Rounding, grown where a straight joint's angle is read by an arccosine: a
                // quarter of a degree at most.
                assert!(
                    off < 5e-3,
                    "{s} {clip} {}: bends differ by {off}",
                    rig.bone(bone).name()
                );
                let looping = rig.clip(rig.clip_id(clip).unwrap()).looping();
                assert_eq!(
                    pops::count_sign_flips(&x, looping),
                    pops::count_sign_flips(&y, looping),
                    "{s} {clip} {}: flips",
                    rig.bone(bone).name()
                );
            }
        }
    }
}
