use super::*;

const ROOT: Vec2 = Vec2::new(10.0, 100.0);

fn input(roundness: f32, halves: [f32; 2], motion: [f32; 2]) -> HoseInput {
    HoseInput {
        halves,
        settings: HoseSettings {
            roundness,
            ..HoseSettings::default()
        },
        motion,
    }
}

/// The drawn length of the hose between its ends, from many samples.
fn drawn_length(c: &HoseCurve) -> f32 {
    let n = 4000;
    let mut last = c.at(0.0).0;
    let mut total = 0.0;
    for i in 1..=n {
        let p = c.at(c.length() * i as f32 / n as f32).0;
        total += p.distance(last);
        last = p;
    }
    total
}

/// An end joint at `reach` times `length` from the root, the chord pointing down and a
/// little forward.
fn end_at(reach: f32, length: f32) -> Vec2 {
    ROOT + Vec2::new(0.3, -1.0).normalize() * (reach * length)
}

#[test]
fn the_hose_keeps_its_length_and_its_ends_while_it_reaches() {
    for r in [0.0, 0.2, 0.5, 0.8, 1.0] {
        for motion in [[0.0, 0.0], [0.3, 0.2], [-0.4, 0.1]] {
            for halves in [[30.0, 28.0], [20.0, 40.0]] {
                let l: f32 = halves[0] + halves[1];
                for reach in [0.15, 0.4, 0.7, 0.9, 0.97, 0.995] {
                    // A hose cannot fold shorter than the difference of its straight ends (a
                    // sharp one, as its bones, than the bones' difference).
                    if reach * l < (1.0 - r) * (halves[0] - halves[1]).abs() + 0.05 * l {
                        continue;
                    }
                    for side in [1.0, -1.0] {
                        let end = end_at(reach, l);
                        let c = HoseCurve::new(ROOT, end, side, &input(r, halves, motion));
                        let drawn = drawn_length(&c);
                        let what = format!(
                            "r {r}, motion {motion:?}, halves {halves:?}, reach {reach}, side {side}"
                        );
                        assert!((drawn / l - 1.0).abs() < 0.005, "{what}: drawn {drawn} of {l}");
                        assert!(c.at(0.0).0.distance(ROOT) < 1e-4 * l, "{what}: root");
                        assert!(c.at(l).0.distance(end) < 1e-3 * l, "{what}: end {}", c.at(l).0);
                    }
                }
            }
        }
    }
}

#[test]
fn the_side_is_the_side_it_bulges_to() {
    let end = end_at(0.6, 58.0);
    let chord = end - ROOT;
    for side in [1.0f32, -1.0] {
        let c = HoseCurve::new(ROOT, end, side, &input(1.0, [30.0, 28.0], [0.0; 2]));
        let middle = c.at(29.0).0;
        let left = chord.perp_dot(middle - ROOT);
        assert!(left * side > 5.0, "side {side}: {left}");
    }
}

#[test]
fn roundness_zero_is_the_two_straight_bones() {
    // A skeleton whose bones keep their lengths: the hose's corner is its middle joint.
    let (l1, l2) = (30.0f32, 24.0f32);
    for (a1, a2) in [(-70.0f32, 40.0f32), (-100.0, -30.0), (-20.0, 60.0)] {
        let (a1, a2) = (a1.to_radians(), a2.to_radians());
        let elbow = ROOT + Vec2::from_angle(a1) * l1;
        let wrist = elbow + Vec2::from_angle(a1 + a2) * l2;
        let side = (wrist - ROOT).perp_dot(elbow - ROOT).signum();
        let c = HoseCurve::new(ROOT, wrist, side, &input(0.0, [l1, l2], [0.0; 2]));
        for f in [0.0, 0.25, 0.5, 0.75, 1.0] {
            let on_upper = ROOT.lerp(elbow, f);
            let on_lower = elbow.lerp(wrist, f);
            assert!(c.at(f * l1).0.distance(on_upper) < 1e-3 * l1, "upper at {f}");
            assert!(c.at(l1 + f * l2).0.distance(on_lower) < 1e-3 * l1, "lower at {f}");
        }
        assert!(c.has_corner());
    }
}

#[test]
fn past_its_length_it_stretches_straight_or_stays_clamped() {
    let l = 58.0;
    let end = end_at(1.25, l);
    let mut settings = input(0.7, [30.0, 28.0], [0.0; 2]);
    let c = HoseCurve::new(ROOT, end, 1.0, &settings);
    assert!((c.scale() - 1.25).abs() < 1e-4);
    assert!((c.width_scale() - 0.8).abs() < 1e-4);
    assert!(c.at(l).0.distance(end) < 1e-3);
    assert!(c.at(0.5 * l).0.distance(ROOT.lerp(end, 0.5)) < 1e-3, "straight");
    settings.settings.overshoot = Overshoot::Clamp;
    let c = HoseCurve::new(ROOT, end, 1.0, &settings);
    assert_eq!(c.scale(), 1.0);
    let along = ROOT + (end - ROOT).normalize() * l;
    assert!(c.at(l).0.distance(along) < 1e-3, "clamped end {}", c.at(l).0);
}

/// The hose's turn from root to end.
fn total_turn(c: &HoseCurve) -> f32 {
    c.at(0.0).1.angle_to(c.at(c.length()).1).abs()
}

#[test]
fn realism_eases_the_last_of_the_straightening() {
    let (l, halves) = (58.0, [30.0, 28.0]);
    let turn_at = |realism: f32, gap: f32| {
        let mut i = input(1.0, halves, [0.0; 2]);
        i.settings.realism = realism;
        total_turn(&HoseCurve::new(ROOT, end_at(1.0 - gap, l), 1.0, &i))
    };
    // As IK: the turn grows as the square root of the gap (a quarter of the gap, half the
    // turn). Eased: linearly (a quarter of the gap, a quarter of the turn), so it meets
    // straight without a snap.
    let ik = turn_at(1.0, 0.004) / turn_at(1.0, 0.001);
    let eased = turn_at(0.0, 0.004) / turn_at(0.0, 0.001);
    assert!((ik - 2.0).abs() < 0.1, "IK ratio {ik}");
    assert!((eased - 4.0).abs() < 0.3, "eased ratio {eased}");
    // Far from straight, realism changes nothing.
    assert!((turn_at(0.0, 0.5) - turn_at(1.0, 0.5)).abs() < 1e-4);
    for i in 0..=100 {
        let x = i as f32 / 100.0;
        assert!(ease_reach(x, 0.3) >= x - 1e-6 && ease_reach(x, 0.3) <= 1.0);
        assert!(ease_reach(x + 0.01, 0.3) >= ease_reach(x, 0.3));
    }
}

#[test]
fn a_flop_passes_through_the_straightest_shape() {
    let end = end_at(0.7, 58.0);
    let input = input(1.0, [30.0, 28.0], [0.0; 2]);
    let mut last = None;
    for i in 0..=20 {
        let side = 1.0 - i as f32 / 10.0;
        let c = HoseCurve::new(ROOT, end, side, &input);
        let mid = (end - ROOT).perp_dot(c.at(29.0).0 - ROOT);
        if let Some(prev) = last {
            assert!(mid <= prev + 1e-3, "the bulge moves one way: {prev} then {mid}");
        }
        if i == 10 {
            assert!(mid.abs() < 1e-3, "straight at 0: {mid}");
            assert!(c.at(58.0).0.distance(end) < 1e-3, "the ends stay on the joints");
        }
        last = Some(mid);
    }
}

/// Where along the chord (0 at the root, 1 at the end) the hose bulges most.
fn apex(c: &HoseCurve, root: Vec2, end: Vec2) -> f32 {
    let chord = end - root;
    let (mut best, mut at) = (0.0f32, 0.0f32);
    for i in 0..=400 {
        let p = c.at(c.length() * i as f32 / 400.0).0 - root;
        let off = chord.perp_dot(p).abs();
        if off > best {
            (best, at) = (off, p.dot(chord) / chord.length_squared());
        }
    }
    at
}

#[test]
fn motion_turns_skew_the_hose_and_keep_its_length() {
    // The same fold with the motion turning one bone or the other the hose's way: the bulge
    // moves toward the bone that turns, the length and the ends stay.
    let end = end_at(0.8, 58.0);
    let shape = |motion| HoseCurve::new(ROOT, end, 1.0, &input(0.6, [30.0, 28.0], motion));
    let plain = apex(&shape([0.0; 2]), ROOT, end);
    let upper = apex(&shape([-0.5, 0.0]), ROOT, end);
    let lower = apex(&shape([0.0, -0.5]), ROOT, end);
    assert!(
        upper < plain - 0.03 && lower > plain + 0.03,
        "apex {upper} < {plain} < {lower}"
    );
    for motion in [[-0.5, 0.0], [0.0, -0.5], [0.4, 0.4]] {
        let c = shape(motion);
        assert!((drawn_length(&c) / 58.0 - 1.0).abs() < 0.005);
        assert!(c.at(58.0).0.distance(end) < 1e-3 * 58.0);
    }
}
