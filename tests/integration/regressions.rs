//! Inputs that once panicked, hung or drew NaN, each named after what broke; every one is
//! checked through the public API (or the binary) as a user would meet it.

use glam::Vec2;
use toonbend::{ClipBends, Rig, Smoothing, SolveOptions};

/// A two-bone rig whose arm swings over a 6-frame loop; `extra` goes into the clip.
fn swing(fps: &str, smoothing: &str, arm: &str, clip_extra: &str) -> Rig {
    let text = format!(
        r#"{{"format": "toonbend/1", "fps": {fps}, "bend": {{"smoothing": "{smoothing}", "b_max_deg": 180}},
        "bones": [{{"name": "root", "length": 1}},
                  {{"name": "arm", "parent": "root", {arm}, "bend": {{"front": 1}}}}],
        "clips": {{"c": {{"frames": 6, "loop": true,
          "timelines": {{"arm": {{"rotate": [{{"frame": 0, "value": 0}}, {{"frame": 3, "value": 90}}]}}}}
          {clip_extra}}}}}}}"#
    );
    Rig::from_json(&text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn all_bends(rig: &Rig, options: &SolveOptions) -> Vec<f32> {
    let clip = rig.clip_id("c").unwrap();
    let arm = rig.bone_id("arm").unwrap();
    ClipBends::solve(rig, clip, options).series(arm)
}

#[test]
fn sampling_at_a_nan_frame_panicked() {
    // The key search found no key at or before NaN and subtracted one from zero.
    let rig = swing("24", "paper", r#""length": 10"#, "");
    let clip = rig.clip_id("c");
    for frame in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let pose = toonbend::sample(&rig, clip, frame);
        assert!(
            pose.bones
                .iter()
                .all(|b| b.start.is_finite() && b.end.is_finite()),
            "{frame}: {pose:?}"
        );
    }
}

#[test]
fn a_spring_at_a_tiny_fps_drew_nan_bends() {
    // A frame of 1e40 seconds made the spring multiply an infinite step by a zero decay.
    let rig = swing("1e-40", "spring", r#""length": 10"#, "");
    let bends = all_bends(&rig, &SolveOptions::default());
    assert!(bends.iter().all(|b| b.is_finite()), "{bends:?}");
}

#[test]
fn a_gaussian_of_zero_sigma_drew_nan_bends() {
    // The window's weight was exp(0 / 0).
    let rig = swing("24", "none", r#""length": 10"#, "");
    let options = SolveOptions {
        smoothing: Some(Smoothing::Gaussian { sigma: 0.0 }),
        ..SolveOptions::default()
    };
    let raw = all_bends(&rig, &SolveOptions::default());
    let smoothed = all_bends(&rig, &options);
    assert!(smoothed.iter().all(|b| b.is_finite()), "{smoothed:?}");
    assert_eq!(raw, smoothed, "no window is no smoothing");
}

#[test]
fn a_bone_of_vanishing_length_carried_its_art_to_nan() {
    // A bone 1e-24 long stretched 1000 times, with art a million units along it: the arc's
    // formula squared u / L past the largest f32 and gave NaN and infinities.
    let stretch = r#""stretch": [{"frame": 0, "value": 1000}], "#;
    let rig = swing("24", "none", r#""length": 1e-24"#, "");
    let text = r#"{"format": "toonbend/1", "fps": 24, "bones": [{"name": "root", "length": 1},
      {"name": "arm", "parent": "root", "length": 1e-24, "bend": {"front": 1}}],
      "clips": {"c": {"frames": 6, "loop": true, "timelines": {"arm": {STRETCH
        "rotate": [{"frame": 0, "value": 0}, {"frame": 3, "value": 90}]}}}}}"#
        .replace("STRETCH", stretch);
    let stretched = Rig::from_json(&text).unwrap();
    for rig in [&rig, &stretched] {
        let clip = rig.clip_id("c").unwrap();
        let bends = ClipBends::solve(rig, clip, &SolveOptions::default());
        let arm = rig.bone_id("arm").unwrap();
        for t in 0..bends.frames() {
            let pose = toonbend::sample(rig, Some(clip), t as f32);
            let deform = bends.deformers(rig, &pose, t);
            for local in [Vec2::new(1e6, 0.0), Vec2::new(-5.0, 3.0), Vec2::new(1e6, 1e6)] {
                let p = deform[arm.index()].map(local);
                assert!(p.is_finite(), "frame {t}, {local}: {p}");
            }
        }
    }
}

#[test]
fn an_override_scale_drew_bends_past_a_full_turn() {
    // A scale of 100 on a bend of up to 180 degrees asked for arcs of many turns, which have no
    // circle through both joints.
    let scale = r#", "overrides": {"arm": {"scale": [{"frame": 0, "value": 100}]}}"#;
    let rig = swing("24", "none", r#""length": 10"#, scale);
    let bends = all_bends(&rig, &SolveOptions::default());
    assert!(
        bends.iter().any(|b| b.abs() > 1.0),
        "the override applies: {bends:?}"
    );
    assert!(
        bends.iter().all(|b| b.abs() <= 340f32.to_radians() + 1e-6),
        "{bends:?}"
    );
}

#[test]
fn trailing_text_after_the_rig_was_accepted() {
    // The path-tracking reader stopped after the object and never looked further.
    let text = r#"{"format": "toonbend/1", "fps": 24, "bones": [{"name": "r", "length": 1}]} {"#;
    let e = Rig::from_json(text).unwrap_err().to_string();
    assert!(
        e.contains("column 76") && e.contains("trailing characters"),
        "{e}"
    );
}

#[test]
fn an_unknown_field_listed_empty_names() {
    // The known names were picked from the wrong pieces of serde's message.
    let text = r#"{"format": "toonbend/1", "fps": 24, "bones": [{"name": "r", "lenght": 1}]}"#;
    let e = Rig::from_json(text).unwrap_err().to_string();
    assert!(
        e.contains("known fields: name, parent, x, y, rotation, length, bend"),
        "{e}"
    );
    assert!(e.contains("did you mean \"length\""), "{e}");
}

#[cfg(feature = "cli")]
#[test]
fn validate_overflowed_adding_up_frames() {
    // 43 000 clips of 100 000 frames: 4.3e9 frames, past u32, summed in u32.
    let clips: Vec<String> = (0..43_000)
        .map(|i| format!(r#""c{i}": {{"frames": 100000}}"#))
        .collect();
    let text = format!(
        r#"{{"format": "toonbend/1", "fps": 24, "limits": {{"max_clips": 50000}},
        "bones": [{{"name": "r", "length": 1}}], "clips": {{{}}}}}"#,
        clips.join(",")
    );
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("regressions");
    std::fs::create_dir_all(&dir).unwrap();
    let rig = dir.join("many_frames.json");
    std::fs::write(&rig, text).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_toonbend"))
        .arg("validate")
        .arg(&rig)
        // The file raises max_clips: the command line takes that only when told to.
        .arg("--allow-file-limits")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("43000 clips, 4300000000 frames"), "{stdout}");
}

/// Found by the `geometry` fuzz target: a limb over three bending bones (1, 1e6 and 36 units)
/// whose path reaches 1e6 units, within `max_art_reach`, at the smallest tolerance; its
/// flattening subdivided without end. Its points are bounded now.
#[cfg(feature = "render")]
#[test]
fn geometry_flattening_a_huge_limb_finely_subdivided_without_bound() {
    const RIG: &str = r##"{"bones":[{"length":1,"name":"root"},{"bend":{"front":1},"length":1000.0,"name":"b0","parent":"root","rotation":340.0,"x":0.0},{"bend":{"front":1},"length":1.0,"name":"b1","parent":"b0","rotation":1.0,"x":1000.0},{"bend":{"front":1},"length":1000000.0,"name":"b2","parent":"b1","rotation":-45.0,"x":1.0},{"bend":{"front":1},"length":36.0,"name":"b3","parent":"b2","rotation":1000000.0,"x":1000000.0}],"clips":{"c":{"frames":4,"loop":false,"timelines":{"b0":{"rotate":[{"frame":0,"value":0},{"frame":2,"value":90.0}]},"b1":{"rotate":[{"frame":0,"value":0},{"frame":2,"value":90.0}]},"b2":{"rotate":[{"frame":0,"value":0},{"frame":2,"value":-45.0}]},"b3":{"rotate":[{"frame":0,"value":0},{"frame":2,"value":340.0}]}}}},"format":"toonbend/1","fps":24,"strokes":[{"bones":["b1","b2","b3"],"fill":"#808080","ink":"#000000","ink_width":1.0,"kind":"limb","name":"s0","path":"M-1000000,1000 Q-1000000,0 36,0.5 C36,36 -1000000,1000 -0.000000000000000000000000000001,-3","width":[0.001,0.001]}]}"##;
    let rig = Rig::from_json(RIG).expect("within every limit");
    let clip = rig.default_clip().unwrap();
    let bends = ClipBends::solve(&rig, clip, &SolveOptions::default());
    for frame in 0..4 {
        let pose = toonbend::sample(&rig, Some(clip), frame as f32);
        let deformers = bends.deformers(&rig, &pose, frame);
        // The tolerance the fuzzer gave (-1, taken as the smallest).
        let drawn = toonbend::geom::PreparedRig::new(&rig).deform(&deformers, -1.0);
        for s in drawn.strokes() {
            let n = s.centreline.points().len();
            assert!(
                n <= toonbend::geom::MAX_FLAT_POINTS + 4,
                "frame {frame}: {n} points"
            );
            assert!(s.body.points().iter().all(|p| p.is_finite()));
            // The outline of each of its pieces ends within one piece's points of the bound.
            let outline = s.body.points().len().max(s.ink_body.points().len());
            assert!(
                outline <= 4 * toonbend::geom::MAX_FLAT_POINTS + 4 * 1024,
                "{outline} points"
            );
        }
    }
}
