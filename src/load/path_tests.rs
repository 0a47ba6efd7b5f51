//! The path data reader: each command in both forms, implicit repeats, SVG's number syntax,
//! and faults placed by their byte offset.

use glam::DVec2;

use super::*;
use crate::rig2d::path::PathSegment::{self, *};

fn p(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn segments(data: &str) -> Vec<PathSegment> {
    match StrokePath::parse(data, 1000) {
        Ok(path) => path.segments().to_vec(),
        Err(e) => panic!("{data:?}: {e}"),
    }
}

/// The byte offset and message of a fault.
fn fault(data: &str) -> (usize, String) {
    match StrokePath::parse(data, 1000) {
        Err(PathError::Syntax { offset, message }) => (offset, message),
        other => panic!("{data:?}: {other:?}"),
    }
}

fn arc(radii: DVec2, degrees: f64, large_arc: bool, sweep: bool, to: DVec2) -> PathSegment {
    ArcTo(EllipticalArc {
        radii,
        x_rotation: degrees.to_radians(),
        large_arc,
        sweep,
        to,
    })
}

#[test]
fn lines_absolute_and_relative() {
    assert_eq!(
        segments("M1,2 L3,4 l1,1 H10 h-2 V0 v5"),
        [
            MoveTo(p(1.0, 2.0)),
            LineTo(p(3.0, 4.0)),
            LineTo(p(4.0, 5.0)),
            LineTo(p(10.0, 5.0)),
            LineTo(p(8.0, 5.0)),
            LineTo(p(8.0, 0.0)),
            LineTo(p(8.0, 5.0)),
        ]
    );
    assert_eq!(segments("m1 2 m3 4"), [MoveTo(p(1.0, 2.0)), MoveTo(p(4.0, 6.0))]);
}

#[test]
fn curves_absolute_and_relative() {
    assert_eq!(
        segments("M0 0 C1 2 3 4 5 6 c1 0 2 0 3 1 Q7 7 8 8 q1 0 2 2"),
        [
            MoveTo(p(0.0, 0.0)),
            CubicTo(p(1.0, 2.0), p(3.0, 4.0), p(5.0, 6.0)),
            CubicTo(p(6.0, 6.0), p(7.0, 6.0), p(8.0, 7.0)),
            QuadTo(p(7.0, 7.0), p(8.0, 8.0)),
            QuadTo(p(9.0, 8.0), p(10.0, 10.0)),
        ]
    );
}

#[test]
fn smooth_curves_reflect_the_last_control_point() {
    // S after C (and after S) reflects the second control point; S after a line starts at
    // the current point.
    assert_eq!(
        segments("M0 0 C0 1 2 1 2 0 S4 -1 4 0 s2 1 2 0 L7 0 S8 1 9 0"),
        [
            MoveTo(p(0.0, 0.0)),
            CubicTo(p(0.0, 1.0), p(2.0, 1.0), p(2.0, 0.0)),
            CubicTo(p(2.0, -1.0), p(4.0, -1.0), p(4.0, 0.0)),
            CubicTo(p(4.0, 1.0), p(6.0, 1.0), p(6.0, 0.0)),
            LineTo(p(7.0, 0.0)),
            CubicTo(p(7.0, 0.0), p(8.0, 1.0), p(9.0, 0.0)),
        ]
    );
    // T after Q reflects its control point, T after T the reflected one; T after a cubic
    // starts at the current point.
    assert_eq!(
        segments("M0 0 Q1 1 2 0 T4 0 t2 0 C7 1 8 1 9 0 T10 0"),
        [
            MoveTo(p(0.0, 0.0)),
            QuadTo(p(1.0, 1.0), p(2.0, 0.0)),
            QuadTo(p(3.0, -1.0), p(4.0, 0.0)),
            QuadTo(p(5.0, 1.0), p(6.0, 0.0)),
            CubicTo(p(7.0, 1.0), p(8.0, 1.0), p(9.0, 0.0)),
            QuadTo(p(9.0, 0.0), p(10.0, 0.0)),
        ]
    );
}

#[test]
fn arcs_absolute_and_relative_with_their_flags() {
    assert_eq!(
        segments("M1 1 A5 6 30 1 0 10 10 a2 3 -45 0 1 1 1"),
        [
            MoveTo(p(1.0, 1.0)),
            arc(p(5.0, 6.0), 30.0, true, false, p(10.0, 10.0)),
            arc(p(2.0, 3.0), -45.0, false, true, p(11.0, 11.0)),
        ]
    );
    // Flags are one character each: `011` is a large-arc flag, a sweep flag and a number.
    assert_eq!(
        segments("M0 0 a5 5 0 011 1"),
        [
            MoveTo(p(0.0, 0.0)),
            arc(p(5.0, 5.0), 0.0, false, true, p(1.0, 1.0))
        ]
    );
    assert_eq!(
        segments("M10-20A5.5.3-4 010-.1")[1],
        arc(p(5.5, 0.3), -4.0, false, true, p(0.0, -0.1))
    );
}

#[test]
fn close_returns_and_a_drawing_after_it_starts_a_subpath_there() {
    assert_eq!(
        segments("M1 1 l1 0 z Z l0 2 z m1 0"),
        [
            MoveTo(p(1.0, 1.0)),
            LineTo(p(2.0, 1.0)),
            Close,
            MoveTo(p(1.0, 1.0)),
            LineTo(p(1.0, 3.0)),
            Close,
            MoveTo(p(2.0, 1.0)),
        ]
    );
}

#[test]
fn implicit_repeats() {
    // A moveto's repeats are linetos, relative after `m`.
    assert_eq!(
        segments("M1 1 2 2 m1 1 1 1"),
        [
            MoveTo(p(1.0, 1.0)),
            LineTo(p(2.0, 2.0)),
            MoveTo(p(3.0, 3.0)),
            LineTo(p(4.0, 4.0)),
        ]
    );
    assert_eq!(
        segments("M0 0 h1 1 v2 2 q1 0 1 1 1 0 1 1"),
        [
            MoveTo(p(0.0, 0.0)),
            LineTo(p(1.0, 0.0)),
            LineTo(p(2.0, 0.0)),
            LineTo(p(2.0, 2.0)),
            LineTo(p(2.0, 4.0)),
            QuadTo(p(3.0, 4.0), p(3.0, 5.0)),
            QuadTo(p(4.0, 5.0), p(4.0, 6.0)),
        ]
    );
    assert_eq!(segments("M0 0 A1 1 0 0 1 2 0 1 1 0 0 1 4 0").len(), 3);
}

#[test]
fn numbers_as_svg_writes_them() {
    assert_eq!(
        segments("M.5.5L1e-3-2E1 +3.,-.25e+2 , 4 5"),
        [
            MoveTo(p(0.5, 0.5)),
            LineTo(p(0.001, -20.0)),
            LineTo(p(3.0, -25.0)),
            LineTo(p(4.0, 5.0)),
        ]
    );
    // Separators: commas and any white space, a comma after a command's last number too.
    assert_eq!(segments("M1,2,L3\t4\r\n5,6").len(), 3);
}

#[test]
fn faults_are_placed_by_their_byte_offset() {
    let cases: [(&str, usize, &str); 11] = [
        ("M0,0 L10,0 X5", 11, "unexpected data, expected a path command"),
        ("L10,0", 0, "found 'L', expected a moveto (M or m) first"),
        ("  é", 2, "found 'é', expected a moveto"),
        ("   ", 0, "empty path data"),
        ("M0 0 L1", 7, "ends where a number is expected"),
        ("M0 0 L1 x", 8, "expected a number"),
        ("M0 0 L1,,2", 8, "expected a number"),
        ("M0 0 Z 2", 7, "found a number after Z"),
        ("M0 0 A1 1 0 2 1 3 3", 12, "expected an arc flag (0 or 1)"),
        ("M0 0 L1e400 0", 6, "the number 1e400 is too large"),
        ("M0 0 L1em 0", 7, "expected a number"),
    ];
    for (data, offset, message) in cases {
        let (at, said) = fault(data);
        assert_eq!(at, offset, "{data:?}: {said}");
        assert!(said.contains(message), "{data:?}: {said}");
    }
}

#[test]
fn coordinates_out_of_range_are_placed_at_the_number() {
    let (at, said) = fault("M0,0 L10,0 L2e7,5");
    assert_eq!(at, 12);
    assert_eq!(said, "segment 3 reaches x = 20000000, beyond -1000000 to 1000000");
    // Relative moves that add up past the range: placed at the move that crosses it.
    let (at, said) = fault("M0,0 l900000,0 l0,5 l900000,0");
    assert_eq!(at, 21);
    assert!(said.starts_with("segment 4 reaches x = 1800000"), "{said}");
    assert!(said.ends_with("(relative moves add up)"), "{said}");
    // A reflected control point is placed at its command.
    let (at, said) = fault("M0 0 C0 0 -900000 0 900000 0 S1 1 2 2");
    assert_eq!(at, 29);
    assert!(said.contains("x = 2700000"), "{said}");
    // A value just past the range shows the digits that put it there.
    let (_, said) = fault("M0 0 L1000000.25 0");
    assert!(said.contains("x = 1000000.25,"), "{said}");
    // Within range, to the last unit.
    assert!(StrokePath::parse("M-1e6 1e6 L1e6 -1e6", 10).is_ok());
}

#[test]
fn an_arc_stays_within_range_on_its_whole_way() {
    // A radius beyond the range, at the number.
    let (at, said) = fault("M0 0 A1 2e6 0 0 1 1 0");
    assert_eq!(at, 8);
    assert!(said.contains("radius must be at most 1000000"), "{said}");
    // Ends in range, but the large arc of a circle 900000 in radius climbs to 1800000:
    // placed at its command.
    let (at, said) = fault("M0 0 L5 0 A900000 900000 0 1 1 15 0");
    assert_eq!(at, 10);
    assert_eq!(said, "segment 3 reaches y = -1800000, beyond -1000000 to 1000000");
    // The small arc of the same circle stays near its chord.
    assert!(StrokePath::parse("M0 0 L5 0 A900000 900000 0 0 1 15 0", 10).is_ok());
    // Radii too small for the chord are scaled up to reach it, however thin they were.
    let (at, _) = fault("M0 0 A1e-3 1e6 0 0 1 1e6 0");
    assert_eq!(at, 5);
}

#[test]
fn an_arcs_box_holds_the_extremes_it_passes() {
    let near = |a: DVec2, b: DVec2| (a - b).abs().max_element() < 1e-9;
    let half = |from: DVec2, a: EllipticalArc| a.bounds(from);
    let unit = EllipticalArc {
        radii: p(1.0, 1.0),
        x_rotation: 0.0,
        large_arc: false,
        sweep: true,
        to: p(1.0, 0.0),
    };
    // From angle pi at increasing angles to 2 pi: through (0, -1).
    let (lo, hi) = half(p(-1.0, 0.0), unit);
    assert!(near(lo, p(-1.0, -1.0)) && near(hi, p(1.0, 0.0)), "{lo} {hi}");
    let (lo, hi) = half(p(-1.0, 0.0), EllipticalArc { sweep: false, ..unit });
    assert!(near(lo, p(-1.0, 0.0)) && near(hi, p(1.0, 1.0)), "{lo} {hi}");
    // An ellipse 2 by 1 turned a quarter: tall, and the half from its bottom to its top.
    let tall = EllipticalArc {
        radii: p(2.0, 1.0),
        x_rotation: std::f64::consts::FRAC_PI_2,
        to: p(0.0, 2.0),
        ..unit
    };
    let (lo, hi) = half(p(0.0, -2.0), tall);
    assert!(near(lo, p(0.0, -2.0)) && near(hi, p(1.0, 2.0)), "{lo} {hi}");
    // Radii too small are scaled up: a half circle of radius 5 under the chord.
    let (lo, hi) = half(
        p(0.0, 0.0),
        EllipticalArc {
            to: p(10.0, 0.0),
            ..unit
        },
    );
    assert!(near(lo, p(0.0, -5.0)) && near(hi, p(10.0, 0.0)), "{lo} {hi}");
    // A zero radius draws a line: its box is the ends'.
    let line = EllipticalArc {
        radii: p(0.0, 3.0),
        ..unit
    };
    assert!(line.is_straight(p(-1.0, 0.0)));
    assert_eq!(half(p(-1.0, 2.0), line), (p(-1.0, 0.0), p(1.0, 2.0)));
}

#[test]
fn segments_are_counted_against_the_limit() {
    assert_eq!(
        StrokePath::parse("M0,0 L1,0 L2,0 L3,0 L4,0", 3),
        Err(PathError::TooManySegments { found: 5 })
    );
    // Past the limit the rest is counted up to the first fault, which the limit outranks.
    assert_eq!(
        StrokePath::parse("M0,0 L1,0 L2,0 L3,0 X", 2),
        Err(PathError::TooManySegments { found: 4 })
    );
    // An arc is one segment, a run of closes one, the moveto implied after a close one.
    assert_eq!(
        StrokePath::parse("M0 0 A1 1 0 1 1 0 2 z z L1 1", 5).map(|p| p.segments().len()),
        Ok(5)
    );
    assert!(StrokePath::parse("M0 0 A1 1 0 1 1 0 2 z z L1 1", 4).is_err());
}
