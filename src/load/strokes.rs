//! The strokes: bone chains, widths, colours and path data.

use std::collections::HashMap;

use super::Problem;
use super::issues::Issues;
use super::limits::Limits;
use super::path::PathError;
use super::skeleton::BoneIndex;
use crate::format::{RigFile, StrokeKindFile};
use crate::rig2d::path::StrokePath;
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
        let parsed = read_path(issues, &format!("{at}.path"), &s.path, limits.max_path_segments);
        if ids.iter().any(|b| bones[b.index()].bend.is_some()) {
            let chain: f64 = ids.iter().map(|b| f64::from(bones[b.index()].length)).sum();
            let margin = f64::from(0.5 * width[0].max(width[1]) + s.ink_width);
            let reach = path_reach(&parsed) + margin;
            let max = limits.max_art_reach;
            if reach > f64::from(max) * chain {
                issues.push(
                    format!("{at}.path"),
                    Problem::ArtReach {
                        reach,
                        chain,
                        ratio: reach / chain,
                        max,
                    },
                );
            }
        }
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
            parsed,
        });
    }
    issues.subject = None;
    out
}

/// The largest coordinate a path reaches, control points included (a Bezier curve lies in
/// their hull) and an arc's diameter added to its end (radii too small to reach are scaled
/// up to the chord, so the diameter is taken as at least the chord).
fn path_reach(path: &StrokePath) -> f64 {
    use crate::rig2d::path::PathSegment as S;
    let far = |p: glam::DVec2| p.x.abs().max(p.y.abs());
    let mut last = 0.0f64;
    let mut reach = 0.0f64;
    for seg in path.segments() {
        let r = match *seg {
            S::MoveTo(p) | S::LineTo(p) => far(p),
            S::QuadTo(c, p) => far(c).max(far(p)),
            S::CubicTo(c1, c2, p) => far(c1).max(far(c2)).max(far(p)),
            S::ArcTo(a) => far(a.to) + 2.0 * a.radii.x.abs().max(a.radii.y.abs()).max(last + far(a.to)),
            S::Close => 0.0,
        };
        if !matches!(seg, S::Close) {
            last = r;
        }
        reach = reach.max(r);
    }
    reach
}

/// Reads SVG path data, pushing an issue (and giving an empty path) if it does not parse,
/// has too many segments or reaches out of range.
fn read_path(issues: &mut Issues, at: &str, data: &str, max_segments: usize) -> StrokePath {
    match StrokePath::parse(data, max_segments) {
        Ok(path) => path,
        Err(PathError::Syntax { offset, message }) => {
            issues.push(at, Problem::BadPath { offset, message });
            StrokePath::default()
        }
        Err(PathError::TooManySegments { found }) => {
            issues.push(
                at,
                Problem::OutOfRange {
                    what: "the path's segment count",
                    expected: "at most the limit max_path_segments; raise it with \"limits\": {\"max_path_segments\": N} in the file",
                    value: found as f64,
                },
            );
            StrokePath::default()
        }
    }
}
