//! A stroke's path as a kurbo [`BezPath`], the form the flattening walks: lines and curves as
//! they are, each elliptical arc as the cubic curves that follow it.

use kurbo::{BezPath, Point};

use crate::rig2d::path::{PathSegment, StrokePath};

/// How far, in rig units, the cubic curves that draw an elliptical arc may stray from it.
/// The flattening's own tolerance comes on top of this.
pub const ARC_TOLERANCE: f64 = 0.1;

fn point(p: glam::DVec2) -> Point {
    Point::new(p.x, p.y)
}

/// The path as a [`BezPath`]: arcs become cubic curves within [`ARC_TOLERANCE`], a
/// straight arc (see [`EllipticalArc::is_straight`](crate::rig2d::path::EllipticalArc::is_straight))
/// a line.
///
/// An arc starts where the drawing is: after another arc, at the end of the last cubic
/// curve drawn for it (within rounding of the arc's end), so that the two meet exactly.
#[must_use]
pub fn bez_path(path: &StrokePath) -> BezPath {
    let mut out = BezPath::new();
    let (mut current, mut start) = (Point::ORIGIN, Point::ORIGIN);
    for segment in path.segments() {
        current = match *segment {
            PathSegment::MoveTo(p) => {
                start = point(p);
                out.move_to(start);
                start
            }
            PathSegment::LineTo(p) => {
                out.line_to(point(p));
                point(p)
            }
            PathSegment::QuadTo(q, p) => {
                out.quad_to(point(q), point(p));
                point(p)
            }
            PathSegment::CubicTo(c1, c2, p) => {
                out.curve_to(point(c1), point(c2), point(p));
                point(p)
            }
            PathSegment::ArcTo(arc) => {
                let svg = kurbo::SvgArc {
                    from: current,
                    to: point(arc.to),
                    radii: kurbo::Vec2::new(arc.radii.x, arc.radii.y),
                    x_rotation: arc.x_rotation,
                    large_arc: arc.large_arc,
                    sweep: arc.sweep,
                };
                match kurbo::Arc::from_svg_arc(&svg) {
                    Some(a) => {
                        let mut end = svg.to;
                        a.to_cubic_beziers(ARC_TOLERANCE, |c1, c2, p| {
                            out.curve_to(c1, c2, p);
                            end = p;
                        });
                        end
                    }
                    None => {
                        out.line_to(svg.to);
                        svg.to
                    }
                }
            }
            PathSegment::Close => {
                out.close_path();
                start
            }
        };
    }
    out
}
