//! Stroke geometry apart from pixels: SVG path data parsed into Bezier paths, flattened so
//! that the bent curve stays within a tolerance, and carried through each bone's arc.
//!
//! [`PreparedRig`] parses a rig's strokes once; [`PreparedRig::deform_into`] takes one frame's
//! [`BoneDeform`](crate::BoneDeform)s and gives a [`DeformedFrame`]: per stroke, in drawing
//! order, world-space polylines and, for limbs, the tube outlines to fill.

mod deform;
mod flatten;
mod polyline;
mod speed_lines;
#[cfg(test)]
mod tests;
mod tube;

pub use deform::{DeformedFrame, DeformedStroke, PreparedRig, StrokePathError, StrokeStyle};
pub use flatten::{ChainMap, FlatSink, flatten_mapped};
pub use polyline::{Bounds, Polylines, distance_to_polyline, distance_to_segment};
pub use speed_lines::{SpeedLine, SpeedLineSettings, speed_lines};
pub use tube::{TubeScratch, signed_area2, tube_outline};

use kurbo::BezPath;

/// Why path data could not be read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PathError {
    /// The text is not SVG path data.
    #[error("path data does not parse at byte {offset}: {message}")]
    Syntax {
        /// Byte offset of the fault.
        offset: usize,
        /// What the parser found.
        message: String,
    },
    /// More segments than the limit allows.
    #[error("path has {found} segments, above the limit")]
    TooManySegments {
        /// Segments in the path (up to the first fault, if there is one after the limit).
        found: usize,
    },
}

/// Parses SVG path data (every command, relative and absolute) into a [`BezPath`].
///
/// # Errors
/// [`PathError::Syntax`] with the byte offset of the first fault, or
/// [`PathError::TooManySegments`] once more than `max_segments` are read.
pub fn parse_path(data: &str, max_segments: usize) -> Result<BezPath, PathError> {
    use svgtypes::SimplePathSegment as S;
    // svgtypes reports a missing moveto as "unexpected data"; say what is missing.
    if let Some((offset, c)) = data.char_indices().find(|(_, c)| !c.is_ascii_whitespace())
        && c != 'M'
        && c != 'm'
    {
        return Err(PathError::Syntax {
            offset,
            message: format!("found '{c}', expected a moveto (M or m) first"),
        });
    }
    let mut path = BezPath::new();
    let mut count = 0usize;
    let mut open = false;
    let mut segments = svgtypes::SimplifyingPathParser::from(data);
    for segment in segments.by_ref() {
        let segment = segment.map_err(|e| syntax(data, &e))?;
        count += 1;
        if count > max_segments {
            // Count the rest without keeping them, so the message says how many there are.
            let rest = segments.take_while(Result::is_ok).count();
            return Err(PathError::TooManySegments { found: count + rest });
        }
        let limit = f64::from(crate::rig2d::ranges::MAX_COORD);
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite() && x.abs() <= limit);
        let ok = match segment {
            S::MoveTo { x, y } => {
                path.move_to((x, y));
                open = true;
                finite(&[x, y])
            }
            S::LineTo { x, y } => {
                path.line_to((x, y));
                finite(&[x, y])
            }
            S::CurveTo { x1, y1, x2, y2, x, y } => {
                path.curve_to((x1, y1), (x2, y2), (x, y));
                finite(&[x1, y1, x2, y2, x, y])
            }
            S::Quadratic { x1, y1, x, y } => {
                path.quad_to((x1, y1), (x, y));
                finite(&[x1, y1, x, y])
            }
            S::ClosePath => {
                path.close_path();
                true
            }
        };
        if !ok {
            return Err(PathError::Syntax {
                offset: large_number_at(data, limit).unwrap_or(0),
                message: format!(
                    "segment {count} reaches a coordinate beyond -1000000 to 1000000 \
                     (relative moves add up)"
                ),
            });
        }
    }
    if !open && !data.trim().is_empty() {
        return Err(PathError::Syntax {
            offset: 0,
            message: "expected a moveto (M or m) first".into(),
        });
    }
    if data.trim().is_empty() {
        return Err(PathError::Syntax {
            offset: 0,
            message: "empty path data".into(),
        });
    }
    Ok(path)
}

/// The byte offset of the first number in `data` above `limit` in magnitude, if one is.
fn large_number_at(data: &str, limit: f64) -> Option<usize> {
    let bytes = data.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let starts_number = bytes[i].is_ascii_digit() || matches!(bytes[i], b'-' | b'+' | b'.');
        if !starts_number {
            i += 1;
            continue;
        }
        let start = i;
        i += 1;
        while i < bytes.len() {
            let b = bytes[i];
            let exponent_sign = matches!(b, b'-' | b'+') && matches!(bytes[i - 1], b'e' | b'E');
            if b.is_ascii_digit() || b == b'.' || b == b'e' || b == b'E' || exponent_sign {
                i += 1;
            } else {
                break;
            }
        }
        // Every byte of the token is ASCII, so the slice is on character boundaries.
        if data[start..i]
            .parse::<f64>()
            .is_ok_and(|v| v.is_nan() || v.abs() > limit)
        {
            return Some(start);
        }
    }
    None
}

fn syntax(data: &str, e: &svgtypes::Error) -> PathError {
    use svgtypes::Error as E;
    // svgtypes counts positions in characters from 1; report byte offsets from 0.
    let char_pos = match e {
        E::UnexpectedData(p) | E::InvalidChar(_, p) | E::InvalidString(_, p) | E::InvalidNumber(p) => {
            Some(*p)
        }
        _ => None,
    };
    let offset = match char_pos {
        Some(p) => data
            .char_indices()
            .nth(p.saturating_sub(1))
            .map_or(data.len(), |(i, _)| i),
        None => data.len(),
    };
    let message = match e {
        E::UnexpectedData(_) => {
            "unexpected data, expected a path command (M L H V C S Q T A Z, or lower case) or a number"
                .to_string()
        }
        E::InvalidNumber(_) => "expected a number".to_string(),
        _ => {
            let m = e.to_string();
            match m.rfind(" at position ") {
                Some(i) => m[..i].to_string(),
                None => m,
            }
        }
    };
    PathError::Syntax { offset, message }
}

#[cfg(test)]
mod parse_tests {
    use super::*;

    #[test]
    fn parses_relative_and_absolute_commands() {
        let p = parse_path("M0,0 l10,0 h5 v5 c1,1 2,2 3,3 q1,1 2,0 z", 100).unwrap();
        assert!(p.elements().len() >= 6);
    }

    #[test]
    fn reports_the_byte_offset_of_a_fault() {
        match parse_path("M0,0 L10,0 X5", 100) {
            Err(PathError::Syntax { offset, .. }) => assert_eq!(offset, 11),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn places_a_coordinate_out_of_range() {
        match parse_path("M0,0 L10,0 L2e7,5", 100) {
            Err(PathError::Syntax { offset, message }) => {
                assert_eq!(offset, 12);
                assert!(message.contains("segment 3"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        // Small relative moves that add up past the range: the segment says where.
        let far = format!("M0,0 {}", "l900000,0 ".repeat(3));
        assert!(
            matches!(parse_path(&far, 100), Err(PathError::Syntax { message, .. }) if message.contains("segment 3"))
        );
    }

    #[test]
    fn refuses_a_path_without_moveto_and_an_empty_one() {
        assert!(parse_path("L10,0", 100).is_err());
        assert!(parse_path("   ", 100).is_err());
    }

    #[test]
    fn counts_segments_against_the_limit() {
        assert_eq!(
            parse_path("M0,0 L1,0 L2,0 L3,0 L4,0", 3),
            Err(PathError::TooManySegments { found: 5 })
        );
    }
}
