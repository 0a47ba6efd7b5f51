//! The strokes: bone chains, widths, colours and path data.

use std::collections::HashMap;

use super::Problem;
use super::issues::Issues;
use super::limits::Limits;
use super::skeleton::BoneIndex;
use crate::format::{RigFile, StrokeKindFile};
use crate::rig2d::{Bone, Rgba, Stroke, StrokeKind};

fn colour(issues: &mut Issues, path: String, value: &Option<String>) -> Option<Rgba> {
    let s = value.as_ref()?;
    let c = Rgba::parse(s);
    if c.is_none() {
        issues.push(path, Problem::BadColour(s.clone()));
    }
    c
}

pub(super) fn convert_strokes(
    file: &RigFile,
    bones: &[Bone],
    index: &BoneIndex<'_>,
    limits: &Limits,
    issues: &mut Issues,
) -> Vec<Stroke> {
    let mut out = Vec::with_capacity(file.strokes.len());
    let mut first: HashMap<&str, usize> = HashMap::with_capacity(file.strokes.len());
    for (i, s) in file.strokes.iter().enumerate() {
        let at = format!("strokes[{i}]");
        issues.subject = Some(format!("stroke \"{}\"", s.name));
        if let Some(&f) = first.get(s.name.as_str()) {
            issues.push(
                format!("{at}.name"),
                Problem::DuplicateName {
                    what: "stroke",
                    name: s.name.clone(),
                    first: format!("strokes[{f}]"),
                },
            );
        } else {
            first.insert(s.name.as_str(), i);
        }
        if s.bones.is_empty() {
            issues.push(format!("{at}.bones"), Problem::NoBones);
        }
        let mut ids = Vec::with_capacity(s.bones.len());
        for (j, name) in s.bones.iter().enumerate() {
            let Some(id) = index.lookup(name, format!("{at}.bones[{j}]"), issues) else {
                continue;
            };
            if let Some(&prev) = ids.last()
                && bones[id.index()].parent != Some(prev)
            {
                issues.push(
                    format!("{at}.bones[{j}]"),
                    Problem::BrokenChain {
                        parent: bones[prev.index()].name.clone(),
                        child: name.clone(),
                    },
                );
            }
            ids.push(id);
        }
        let kind = match s.kind {
            StrokeKindFile::Limb => StrokeKind::Limb,
            StrokeKindFile::Shape => StrokeKind::Shape,
            StrokeKindFile::Line => StrokeKind::Line,
        };
        let width = match (kind, s.width) {
            (StrokeKind::Limb, None) => {
                issues.push(format!("{at}.width"), Problem::MissingWidth);
                [1.0, 1.0]
            }
            (_, Some(w)) => {
                for (j, v) in w.iter().enumerate() {
                    issues.size(&format!("{at}.width[{j}]"), "width", *v);
                }
                w
            }
            (_, None) => [1.0, 1.0],
        };
        issues.range(
            &format!("{at}.ink_width"),
            "ink_width",
            s.ink_width,
            (0.0..=crate::rig2d::ranges::MAX_COORD).contains(&s.ink_width),
            "from 0 to 1000000",
        );
        let fill = colour(issues, format!("{at}.fill"), &s.fill);
        let ink = colour(issues, format!("{at}.ink"), &s.ink);
        check_path(issues, &format!("{at}.path"), &s.path, limits.max_path_segments);
        out.push(Stroke {
            name: s.name.clone(),
            bones: ids,
            kind,
            path: s.path.clone(),
            width,
            fill,
            ink,
            ink_width: s.ink_width,
            order: s.order,
        });
    }
    issues.subject = None;
    out
}

/// Checks SVG path data: that it parses, its segment count, and that its numbers are in range.
#[cfg(feature = "render")]
fn check_path(issues: &mut Issues, at: &str, data: &str, max_segments: usize) {
    match crate::geom::parse_path(data, max_segments) {
        Ok(_) => {}
        Err(crate::geom::PathError::Syntax { offset, message }) => {
            issues.push(at, Problem::BadPath { offset, message });
        }
        Err(crate::geom::PathError::TooManySegments { found }) => {
            issues.push(
                at,
                Problem::OutOfRange {
                    what: "the path's segment count",
                    expected: "at most the limit max_path_segments; raise it with \"limits\": {\"max_path_segments\": N} in the file",
                    value: found as f64,
                },
            );
        }
    }
}

/// Without the `render` feature path data is kept as text; only its length is bounded.
#[cfg(not(feature = "render"))]
fn check_path(issues: &mut Issues, at: &str, data: &str, max_segments: usize) {
    // A segment takes at least two bytes ("L1"); 64 bytes a segment bounds the count loosely.
    if data.len() > max_segments.saturating_mul(64) {
        issues.push(
            at,
            Problem::OutOfRange {
                what: "the path data's length in bytes",
                expected: "at most 64 x max_path_segments; raise it with \"limits\": {\"max_path_segments\": N} in the file",
                value: data.len() as f64,
            },
        );
    }
}
