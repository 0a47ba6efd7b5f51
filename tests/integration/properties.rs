//! Property tests of the bend math's invariants.

use glam::Vec2;
use proptest::prelude::*;
use toonbend::bend::{self, BendParams, BoneArc, BoneMotion, Curve};

fn point() -> impl Strategy<Value = Vec2> {
    (-500.0f32..500.0, -500.0f32..500.0).prop_map(|(x, y)| Vec2::new(x, y))
}

fn bone() -> impl Strategy<Value = (Vec2, Vec2)> {
    (point(), 1.0f32..300.0, -7.0f32..7.0).prop_map(|(j1, l, a)| (j1, j1 + Vec2::from_angle(a) * l))
}

proptest! {
    #[test]
    fn bend_zero_is_the_straight_bone((j1, j2) in bone(), s in -0.5f32..1.5, v in -40.0f32..40.0, front in prop::bool::ANY) {
        let front = if front { 1.0 } else { -1.0 };
        let arc = BoneArc::new(j1, j2, front, 0.0);
        let l = (j2 - j1).length();
        let a = (j2 - j1) / l;
        let want = j1 + a * (s * l) + front * bend::perp(a) * v;
        prop_assert!(arc.point(s * l, v).distance(want) < 1e-3 * l.max(1.0) + 1e-3);
    }

    #[test]
    fn joints_stay_for_any_bend((j1, j2) in bone(), k in -3.1f32..3.1, front in prop::bool::ANY) {
        let front = if front { 1.0 } else { -1.0 };
        let arc = BoneArc::new(j1, j2, front, k);
        let l = arc.length();
        prop_assert!(arc.point(0.0, 0.0).distance(j1) < 1e-4 * l.max(1.0) + 1e-3);
        prop_assert!(arc.point(l, 0.0).distance(j2) < 1e-4 * l.max(1.0) + 1e-3);
    }

    #[test]
    fn arc_is_continuous_through_zero((j1, j2) in bone(), s in 0.0f32..1.0, v in -30.0f32..30.0, k in 1e-7f32..1e-3) {
        let l = (j2 - j1).length();
        let at = |bend: f32| BoneArc::new(j1, j2, 1.0, bend).point(s * l, v);
        let straight = at(0.0);
        // The gap grows at most like the sagitta, (L/2) tan(k/4) plus the offset's turn.
        let bound = (l + v.abs()) * k + 1e-3 * l.max(1.0);
        prop_assert!(at(k).distance(straight) <= bound);
        prop_assert!(at(-k).distance(straight) <= bound);
    }

    #[test]
    fn finite_input_gives_finite_output(
        (j1, j2) in bone(),
        d in point(),
        j3 in prop::option::of(point()),
        b_max in 0.0f32..3.1,
        v_max in 0.001f32..1e6,
        alpha in 0.0f32..3.1,
        bias in prop::bool::ANY,
        front in prop::bool::ANY,
        fps in 1.0f32..240.0,
        scale in prop::sample::select(vec![1e-6f32, 1e-3, 1.0, 1e3]),
    ) {
        let params = BendParams {
            b_max, v_max, alpha,
            child_bias: if bias { 1.0 } else { -1.0 },
            front: if front { 1.0 } else { -1.0 },
            fps,
            curve: Curve::Paper,
        };
        let motion = BoneMotion { j1, j2, j2_next: j2 + d * scale, j3 };
        let s = bend::solve(&motion, &params);
        for x in [s.speed, s.theta, s.skew, s.gamma, s.raw, s.factor, s.bend] {
            prop_assert!(x.is_finite(), "{s:?}");
        }
        prop_assert!(s.raw.abs() <= 1.0 && s.bend.abs() <= b_max + 1e-6);
        let arc = BoneArc::new(j1, j2, params.front, s.bend);
        prop_assert!(arc.point(arc.length() * 0.5, 5.0).is_finite());
    }
}
