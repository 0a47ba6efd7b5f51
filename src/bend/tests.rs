//! Unit tests of the bend math: the arctangent, the arc, the solve's degenerate bones and the
//! magnitude curves.

use super::*;

#[test]
fn the_solve_arctangent_is_within_its_bound_all_round() {
    let mut worst = 0.0f64;
    for i in 0..20_000 {
        let a = -std::f64::consts::PI + std::f64::consts::TAU * f64::from(i) / 20_000.0;
        for r in [1e-6f64, 0.3, 1.0, 7.0, 1e6] {
            let (y, x) = ((a.sin() * r) as f32, (a.cos() * r) as f32);
            let want = f64::from(y).atan2(f64::from(x));
            let got = f64::from(super::atan2(y, x));
            // The same angle; +pi and -pi are one direction.
            let gap = (got - want).abs();
            let gap = gap.min((gap - std::f64::consts::TAU).abs());
            worst = worst.max(gap);
        }
    }
    // Near pi one f32 step is 2.4e-7: this is a step and a bit.
    assert!(worst < 3e-7, "worst error {worst}");
    for (y, x) in [(0.0f32, 1.0f32), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (0.0, 0.0)] {
        assert!((super::atan2(y, x) - y.atan2(x)).abs() < 1e-6, "({y}, {x})");
    }
    assert!(super::atan2(f32::NAN, 1.0).is_nan());
}

fn params() -> BendParams {
    BendParams {
        b_max: 1.0,
        v_max: 240.0,
        alpha: 1.0,
        child_bias: 1.0,
        front: 1.0,
        fps: 24.0,
        curve: Curve::Paper,
    }
}

#[test]
fn arc_is_the_textbook_circle_for_a_large_bend() {
    let j1 = Vec2::new(0.0, 0.0);
    let j2 = Vec2::new(0.0, -100.0);
    let k = 1.2_f32;
    let arc = BoneArc::new(j1, j2, 1.0, k);
    // The direct formula of the spec.
    let l = 100.0_f32;
    let r = l / (2.0 * (k / 2.0).sin());
    for &(u, v) in &[(0.0, 0.0), (30.0, 5.0), (50.0, -7.0), (100.0, 0.0), (130.0, 2.0)] {
        let s = u / l;
        let psi = (s - 0.5) * k;
        let xa = (r + v) * psi.sin();
        let xn = (r + v) * psi.cos() - r * (k / 2.0).cos();
        let want = arc.mid + xa * arc.axis + xn * arc.normal;
        let got = arc.point(u, v);
        assert!((got - want).length() < 1e-3, "u={u} v={v}: {got} vs {want}");
    }
    let mid = arc.point(50.0, 0.0);
    assert!((mid.distance(Vec2::new(0.0, -50.0)) - arc.sagitta()).abs() < 1e-3);
}

#[test]
fn arc_keeps_the_joints() {
    let arc = BoneArc::new(Vec2::new(3.0, 4.0), Vec2::new(-20.0, 40.0), -1.0, 2.5);
    assert!(arc.point(0.0, 0.0).distance(Vec2::new(3.0, 4.0)) < 1e-4);
    assert!(arc.point(arc.length(), 0.0).distance(Vec2::new(-20.0, 40.0)) < 1e-4);
}

#[test]
fn tangent_is_the_derivative_of_the_point() {
    let arc = BoneArc::new(Vec2::ZERO, Vec2::new(80.0, 0.0), 1.0, 0.9);
    let h = 1e-2;
    for &u in &[0.0, 20.0, 40.0, 79.0] {
        let d = (arc.point(u + h, 0.0) - arc.point(u - h, 0.0)) / (2.0 * h);
        let f = arc.frame(u, 0.0);
        assert!(d.normalize().distance(f.tangent) < 1e-2, "u={u}");
        assert!(f.tangent.dot(f.normal).abs() < 1e-5);
    }
}

#[test]
fn still_bone_has_no_bend() {
    let m = BoneMotion {
        j1: Vec2::ZERO,
        j2: Vec2::new(0.0, -1.0),
        j2_next: Vec2::new(0.0, -1.0),
        j3: None,
    };
    assert_eq!(solve(&m, &params()), BendSolution::STILL);
}

#[test]
fn zero_length_bone_is_still_not_nan() {
    let m = BoneMotion {
        j1: Vec2::ONE,
        j2: Vec2::ONE,
        j2_next: Vec2::new(5.0, 1.0),
        j3: Some(Vec2::ZERO),
    };
    assert_eq!(solve(&m, &params()).kind, BendKind::Still);
}

#[test]
fn curve_tables_are_checked() {
    assert!(CurveTable::new(&[0.0]).is_err());
    assert!(CurveTable::new(&[0.1, 1.0]).is_err());
    assert!(CurveTable::new(&[0.0, 1.5]).is_err());
    let t = CurveTable::new(&[0.0, 1.0]).unwrap();
    // A linear half lobe: halfway to the peak at pi/8, mirrored past pi/4.
    let c = Curve::Table(t);
    assert!((c.magnitude(std::f32::consts::PI / 8.0) - 0.5).abs() < 1e-4);
    assert!((c.magnitude(3.0 * std::f32::consts::PI / 8.0) - 0.5).abs() < 1e-4);
}

#[test]
fn curves_vanish_along_and_across_and_peak_between() {
    let table = Curve::Table(CurveTable::new(&[0.0, 0.2, 0.7, 1.0]).unwrap());
    for curve in [Curve::Paper, Curve::Sin2, Curve::Smoothstep, table] {
        for k in 0..4 {
            let g = k as f32 * std::f32::consts::FRAC_PI_2;
            assert!(curve.magnitude(g).abs() < 1e-5, "{curve:?} at {g}");
            assert!((curve.magnitude(g + FRAC_PI_4) - 1.0).abs() < 1e-5, "{curve:?}");
        }
    }
}
