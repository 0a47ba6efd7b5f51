//! Reading a `toonbend/1` file into a validated [`Rig`]: JSON syntax, shape, then meaning.
//! Every check happens here, once; the errors name the place in the file.

use glam::Vec2;

use crate::error::{Issue, LimitExceeded, Problem, RigError, nearest};
use crate::format::{
    self, BoneTimelinesFile, KeyFile, MotionSpaceFile, OverrideFile, RigFile, SmoothingFile, StrokeKindFile,
};
use crate::rig2d::{
    BendOverride, Bone, BoneBend, BoneId, BoneTimelines, Clip, GlobalBend, Interpolation, Key, MotionSpace,
    Rgba, Rig, Smoothing, Stage, Stroke, StrokeKind, YAxis,
};

/// Caps against runaway input, each checked before the work it protects.
///
/// A file may raise them for itself with a `"limits"` object; the CLI has `--max-file-mb`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Largest input file in bytes. Default 64 MiB.
    pub max_file_bytes: u64,
    /// Most bones. Default 1000.
    pub max_bones: usize,
    /// Most strokes. Default 10 000.
    pub max_strokes: usize,
    /// Most keys over all timelines of all clips. Default 1 000 000.
    pub max_keys: usize,
    /// Most frames in one clip. Default 100 000.
    pub max_frames: u32,
    /// Most segments in one stroke's path data. Default 10 000.
    pub max_path_segments: usize,
    /// Deepest bone hierarchy (a root has depth 1). Default 64.
    pub max_depth: usize,
    /// Deepest JSON nesting. Default 64 (the JSON reader refuses past 128 regardless).
    pub max_json_depth: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_file_bytes: 64 << 20,
            max_bones: 1000,
            max_strokes: 10_000,
            max_keys: 1_000_000,
            max_frames: 100_000,
            max_path_segments: 10_000,
            max_depth: 64,
            max_json_depth: 64,
        }
    }
}

impl Rig {
    /// Reads a rig from `toonbend/1` JSON text with the default [`Limits`].
    ///
    /// # Errors
    /// A [`RigError`] naming the place of the first syntax or shape fault, or every semantic
    /// problem found.
    pub fn from_json(text: &str) -> Result<Rig, RigError> {
        Rig::from_json_with_limits(text, &Limits::default())
    }

    /// Reads a rig from bytes (which must be UTF-8), with the given limits.
    ///
    /// # Errors
    /// As [`Rig::from_json`], plus a syntax error at the first byte that is not UTF-8.
    pub fn from_slice(bytes: &[u8], limits: &Limits) -> Result<Rig, RigError> {
        if bytes.len() as u64 > limits.max_file_bytes {
            return Err(RigError::Limit(LimitExceeded {
                limit: "max_file_bytes",
                max: limits.max_file_bytes,
                found: bytes.len() as u64,
                path: String::new(),
            }));
        }
        match std::str::from_utf8(bytes) {
            Ok(text) => Rig::from_json_with_limits(text, limits),
            Err(e) => {
                let (line, column) = line_column(bytes, e.valid_up_to());
                Err(RigError::Syntax {
                    line,
                    column,
                    message: "the file is not UTF-8 text".into(),
                })
            }
        }
    }

    /// Reads a rig from JSON text with the given limits.
    ///
    /// # Errors
    /// As [`Rig::from_json`].
    pub fn from_json_with_limits(text: &str, limits: &Limits) -> Result<Rig, RigError> {
        if text.len() as u64 > limits.max_file_bytes {
            return Err(RigError::Limit(LimitExceeded {
                limit: "max_file_bytes",
                max: limits.max_file_bytes,
                found: text.len() as u64,
                path: String::new(),
            }));
        }
        if text.starts_with('\u{feff}') {
            return Err(RigError::Syntax {
                line: 1,
                column: 1,
                message: "the file starts with a byte-order mark; save it as UTF-8 without BOM".into(),
            });
        }
        if text.trim().is_empty() {
            return Err(RigError::Syntax {
                line: 1,
                column: 1,
                message: "the file is empty; expected a toonbend/1 JSON object".into(),
            });
        }
        check_json_depth(text, limits.max_json_depth)?;
        let file = parse_file(text)?;
        convert(file, limits)
    }
}

fn line_column(bytes: &[u8], offset: usize) -> (usize, usize) {
    let before = &bytes[..offset.min(bytes.len())];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let column = before.iter().rev().take_while(|&&b| b != b'\n').count() + 1;
    (line, column)
}

/// Refuses nesting deeper than `max` before serde recurses into it.
fn check_json_depth(text: &str, max: usize) -> Result<(), RigError> {
    let (mut depth, mut in_string, mut escaped) = (0usize, false, false);
    for (i, b) in text.bytes().enumerate() {
        if in_string {
            match b {
                _ if escaped => escaped = false,
                b'\\' => escaped = true,
                b'"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match b {
            b'"' => in_string = true,
            b'[' | b'{' => {
                depth += 1;
                if depth > max {
                    let (line, column) = line_column(text.as_bytes(), i);
                    return Err(RigError::Limit(LimitExceeded {
                        limit: "max_json_depth",
                        max: max as u64,
                        found: depth as u64,
                        path: format!("line {line}, column {column}"),
                    }));
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    Ok(())
}

fn parse_file(text: &str) -> Result<RigFile, RigError> {
    // Check the format tag first, so a file of another version gets that message and not a
    // list of fields it does not know.
    if let Ok(serde_json::Value::Object(map)) = serde_json::from_str::<serde_json::Value>(text)
        && let Some(tag) = map.get("format")
        && let Some(tag) = tag.as_str()
        && !format::KNOWN_FORMATS.contains(&tag)
    {
        return Err(invalid(
            "format",
            Problem::UnknownFormat {
                found: tag.to_string(),
                known: format::KNOWN_FORMATS.join(", "),
            },
        ));
    }
    let de = &mut serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize::<_, RigFile>(de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        match inner.classify() {
            serde_json::error::Category::Syntax
            | serde_json::error::Category::Eof
            | serde_json::error::Category::Io => RigError::Syntax {
                line: inner.line(),
                column: inner.column(),
                message: strip_position(&inner.to_string()),
            },
            serde_json::error::Category::Data => RigError::Shape {
                path,
                message: format!(
                    "{} (line {}, column {})",
                    explain_unknown_field(&strip_position(&inner.to_string())),
                    inner.line(),
                    inner.column()
                ),
            },
        }
    })
}

/// serde_json appends " at line L column C"; the error carries those apart.
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

/// Adds the nearest known name to serde's "unknown field `x`, expected one of ..." message.
fn explain_unknown_field(message: &str) -> String {
    let Some(rest) = message.strip_prefix("unknown field `") else {
        return message.to_string();
    };
    let Some(end) = rest.find('`') else {
        return message.to_string();
    };
    let field = &rest[..end];
    let known: Vec<&str> = rest[end + 1..].split('`').skip(1).step_by(2).collect();
    match nearest(field, known.iter().copied()) {
        Some(n) => format!(
            "unknown field \"{field}\" (did you mean \"{n}\"?); known fields: {}",
            known.join(", ")
        ),
        None => format!("unknown field \"{field}\"; known fields: {}", known.join(", ")),
    }
}

fn invalid(path: impl Into<String>, problem: Problem) -> RigError {
    RigError::Invalid(vec![Issue {
        path: path.into(),
        problem,
    }])
}

/// Collects issues while the conversion goes on, so one run reports every problem.
#[derive(Default)]
struct Issues(Vec<Issue>);

impl Issues {
    fn push(&mut self, path: impl Into<String>, problem: Problem) {
        self.0.push(Issue {
            path: path.into(),
            problem,
        });
    }

    fn finite(&mut self, path: impl Into<String>, what: &'static str, value: f32) -> bool {
        if value.is_finite() {
            true
        } else {
            self.push(path, Problem::NotFinite { what, value });
            false
        }
    }

    fn range(&mut self, path: &str, what: &'static str, value: f32, ok: bool, expected: &'static str) {
        if !self.finite(path, what, value) {
            return;
        }
        if !ok {
            self.push(
                path,
                Problem::OutOfRange {
                    what,
                    expected,
                    value: f64::from(value),
                },
            );
        }
    }
}

fn limit(limit: &'static str, max: u64, found: u64, path: impl Into<String>) -> Result<(), RigError> {
    if found > max {
        Err(RigError::Limit(LimitExceeded {
            limit,
            max,
            found,
            path: path.into(),
        }))
    } else {
        Ok(())
    }
}

fn effective_limits(file: &RigFile, base: &Limits) -> Limits {
    let mut l = *base;
    if let Some(f) = &file.limits {
        l.max_bones = f.max_bones.unwrap_or(l.max_bones);
        l.max_strokes = f.max_strokes.unwrap_or(l.max_strokes);
        l.max_keys = f.max_keys.unwrap_or(l.max_keys);
        l.max_frames = f.max_frames.unwrap_or(l.max_frames);
        l.max_path_segments = f.max_path_segments.unwrap_or(l.max_path_segments);
        l.max_depth = f.max_depth.unwrap_or(l.max_depth);
    }
    // Bone and clip indices are 16-bit.
    l.max_bones = l.max_bones.min(u16::MAX as usize);
    l
}

fn convert(file: RigFile, base: &Limits) -> Result<Rig, RigError> {
    let limits = effective_limits(&file, base);
    limit(
        "max_bones",
        limits.max_bones as u64,
        file.bones.len() as u64,
        "bones",
    )?;
    limit(
        "max_strokes",
        limits.max_strokes as u64,
        file.strokes.len() as u64,
        "strokes",
    )?;
    limit("max_clips", u16::MAX as u64, file.clips.0.len() as u64, "clips")?;
    let keys: usize = file
        .clips
        .0
        .iter()
        .map(|(_, c)| {
            c.timelines
                .0
                .iter()
                .map(|(_, t)| t.rotate.len() + t.translate.len() + t.stretch.len())
                .sum::<usize>()
                + c.overrides
                    .0
                    .iter()
                    .map(|(_, o)| o.add.len() + o.scale.len() + o.replace.len())
                    .sum::<usize>()
        })
        .sum();
    limit("max_keys", limits.max_keys as u64, keys as u64, "clips")?;
    for (name, clip) in &file.clips.0 {
        limit(
            "max_frames",
            u64::from(limits.max_frames),
            u64::from(clip.frames),
            format!("clips.{name}.frames"),
        )?;
    }

    let mut issues = Issues::default();
    issues.range(
        "fps",
        "fps",
        file.fps,
        file.fps > 0.0 && file.fps <= 1000.0,
        "above 0 and at most 1000",
    );
    let g = &file.bend;
    issues.range(
        "bend.b_max_deg",
        "b_max_deg",
        g.b_max_deg,
        (0.0..=180.0).contains(&g.b_max_deg),
        "from 0 to 180",
    );
    issues.range("bend.v_max", "v_max", g.v_max, g.v_max > 0.0, "above 0");
    issues.range(
        "bend.alpha_deg",
        "alpha_deg",
        g.alpha_deg,
        (0.0..=180.0).contains(&g.alpha_deg),
        "from 0 to 180",
    );
    issues.range(
        "bend.hinge_tolerance_deg",
        "hinge_tolerance_deg",
        g.hinge_tolerance_deg,
        (0.0..=90.0).contains(&g.hinge_tolerance_deg),
        "from 0 to 90",
    );
    let global = GlobalBend {
        b_max: g.b_max_deg.to_radians(),
        v_max: g.v_max,
        alpha: g.alpha_deg.to_radians(),
        smoothing: match g.smoothing {
            SmoothingFile::None => Smoothing::None,
            SmoothingFile::Paper => Smoothing::Paper,
            SmoothingFile::Gaussian => Smoothing::GAUSSIAN,
            SmoothingFile::Spring => Smoothing::SPRING,
        },
        motion_space: match g.motion_space {
            MotionSpaceFile::World => MotionSpace::World,
            MotionSpaceFile::Root => MotionSpace::Root,
        },
        hinge_tolerance: g.hinge_tolerance_deg.to_radians(),
        curve: crate::bend::Curve::Paper,
    };

    if file.bones.is_empty() {
        issues.push("bones", Problem::NoBonesInRig);
    }
    let bones = convert_bones(&file, &global, &limits, &mut issues)?;
    let strokes = convert_strokes(&file, &bones, &limits, &mut issues);
    let clips = convert_clips(&file, &bones, &mut issues);
    let stage = convert_stage(&file, &bones, &mut issues);

    if !issues.0.is_empty() {
        return Err(RigError::Invalid(issues.0));
    }
    Ok(Rig {
        name: file.name,
        fps: file.fps,
        y_axis: match file.y {
            format::YAxisFile::Up => YAxis::Up,
            format::YAxisFile::Down => YAxis::Down,
        },
        bend: global,
        bones,
        strokes,
        clips,
        stage,
    })
}

fn convert_stage(file: &RigFile, bones: &[Bone], issues: &mut Issues) -> Stage {
    let Some(st) = &file.stage else {
        return Stage::default();
    };
    if let Some(g) = st.ground {
        issues.finite("stage.ground", "ground", g);
    }
    let shadows = st.shadows.as_ref().map(|names| {
        let mut ids: Vec<BoneId> = Vec::with_capacity(names.len());
        for (i, name) in names.iter().enumerate() {
            let at = format!("stage.shadows[{i}]");
            match lookup(bones, name) {
                Ok(id) => {
                    if let Some(first) = names[..i].iter().position(|n| n == name) {
                        issues.push(
                            at,
                            Problem::DuplicateName {
                                what: "shadow bone",
                                name: name.clone(),
                                first: format!("stage.shadows[{first}]"),
                            },
                        );
                    } else {
                        ids.push(id);
                    }
                }
                Err(p) => issues.push(at, p),
            }
        }
        ids
    });
    Stage {
        ground: st.ground,
        shadows,
    }
}

fn lookup(bones: &[Bone], name: &str) -> Result<BoneId, Problem> {
    bones
        .iter()
        .position(|b| b.name == name)
        .map(|i| BoneId(i as u16))
        .ok_or_else(|| Problem::UnknownBone {
            name: name.to_string(),
            nearest: nearest(name, bones.iter().map(|b| b.name.as_str())),
        })
}

fn convert_bones(
    file: &RigFile,
    global: &GlobalBend,
    limits: &Limits,
    issues: &mut Issues,
) -> Result<Vec<Bone>, RigError> {
    let mut bones: Vec<Bone> = Vec::with_capacity(file.bones.len());
    let mut depth: Vec<usize> = Vec::with_capacity(file.bones.len());
    for (i, b) in file.bones.iter().enumerate() {
        let at = format!("bones[{i}]");
        if let Some(first) = bones.iter().position(|o| o.name == b.name) {
            issues.push(
                format!("{at}.name"),
                Problem::DuplicateName {
                    what: "bone",
                    name: b.name.clone(),
                    first: format!("bones[{first}]"),
                },
            );
        }
        let parent = match &b.parent {
            None => None,
            Some(p) => match bones.iter().position(|o| o.name == *p) {
                Some(pi) => Some(BoneId(pi as u16)),
                None if p == &b.name || file.bones.iter().any(|o| o.name == *p) => {
                    issues.push(
                        format!("{at}.parent"),
                        Problem::ParentNotBefore {
                            bone: b.name.clone(),
                            parent: p.clone(),
                        },
                    );
                    None
                }
                None => {
                    issues.push(
                        format!("{at}.parent"),
                        Problem::UnknownBone {
                            name: p.clone(),
                            nearest: nearest(p, file.bones.iter().map(|o| o.name.as_str())),
                        },
                    );
                    None
                }
            },
        };
        let d = parent.map_or(1, |p| depth[p.index()] + 1);
        limit(
            "max_depth",
            limits.max_depth as u64,
            d as u64,
            format!("{at}.parent"),
        )?;
        depth.push(d);
        issues.finite(format!("{at}.x"), "x", b.x);
        issues.finite(format!("{at}.y"), "y", b.y);
        issues.finite(format!("{at}.rotation"), "rotation", b.rotation);
        issues.range(
            &format!("{at}.length"),
            "length",
            b.length,
            b.length > 0.0,
            "greater than 0",
        );
        bones.push(Bone {
            name: b.name.clone(),
            parent,
            offset: Vec2::new(b.x, b.y),
            rotation: b.rotation.to_radians(),
            length: b.length,
            bend: None,
            children: Vec::new(),
        });
        if let Some(p) = parent {
            bones[p.index()].children.push(BoneId(i as u16));
        }
    }
    // Bend settings need the children lists.
    for (i, b) in file.bones.iter().enumerate() {
        let Some(bf) = &b.bend else { continue };
        let at = format!("bones[{i}].bend");
        for (what, value) in [("front", bf.front), ("child_bias", bf.child_bias)] {
            if value != 1 && value != -1 {
                issues.push(format!("{at}.{what}"), Problem::NotASign { what, value });
            }
        }
        let child = bf.child.as_ref().and_then(|c| match lookup(&bones, c) {
            Ok(id) if bones[id.index()].parent == Some(BoneId(i as u16)) => Some(id),
            Ok(_) => {
                issues.push(
                    format!("{at}.child"),
                    Problem::NotAChild {
                        bone: b.name.clone(),
                        child: c.clone(),
                    },
                );
                None
            }
            Err(p) => {
                issues.push(format!("{at}.child"), p);
                None
            }
        });
        let deg = |v: Option<f32>, default: f32| v.map_or(default, f32::to_radians);
        if let Some(a) = bf.alpha_deg {
            issues.range(
                &format!("{at}.alpha_deg"),
                "alpha_deg",
                a,
                (0.0..=180.0).contains(&a),
                "from 0 to 180",
            );
        }
        if let Some(m) = bf.b_max_deg {
            issues.range(
                &format!("{at}.b_max_deg"),
                "b_max_deg",
                m,
                (0.0..=180.0).contains(&m),
                "from 0 to 180",
            );
        }
        if let Some(v) = bf.v_max {
            issues.range(&format!("{at}.v_max"), "v_max", v, v > 0.0, "above 0");
        }
        if let Some(h) = bf.hinge_limit_deg {
            issues.range(
                &format!("{at}.hinge_limit_deg"),
                "hinge_limit_deg",
                h,
                h > 0.0 && h <= 360.0,
                "above 0 and at most 360",
            );
        }
        bones[i].bend = Some(BoneBend {
            front: bf.front.signum() as f32,
            child,
            child_bias: bf.child_bias.signum() as f32,
            alpha: deg(bf.alpha_deg, global.alpha),
            b_max: deg(bf.b_max_deg, global.b_max),
            v_max: bf.v_max.unwrap_or(global.v_max),
            hinge_limit: bf.hinge_limit_deg.map(f32::to_radians),
        });
    }
    for (i, b) in file.bones.iter().enumerate() {
        let hinge = b.bend.as_ref().and_then(|bf| bf.hinge_limit_deg).is_some();
        let parent_bends = bones[i].parent.is_some_and(|p| bones[p.index()].bend.is_some());
        if hinge && !parent_bends {
            issues.push(
                format!("bones[{i}].bend.hinge_limit_deg"),
                Problem::HingeWithoutBendableParent { bone: b.name.clone() },
            );
        }
    }
    Ok(bones)
}

fn colour(issues: &mut Issues, path: String, value: &Option<String>) -> Option<Rgba> {
    let s = value.as_ref()?;
    let c = Rgba::parse(s);
    if c.is_none() {
        issues.push(path, Problem::BadColour(s.clone()));
    }
    c
}

fn convert_strokes(file: &RigFile, bones: &[Bone], limits: &Limits, issues: &mut Issues) -> Vec<Stroke> {
    let mut out = Vec::with_capacity(file.strokes.len());
    for (i, s) in file.strokes.iter().enumerate() {
        let at = format!("strokes[{i}]");
        if let Some(first) = file.strokes[..i].iter().position(|o| o.name == s.name) {
            issues.push(
                format!("{at}.name"),
                Problem::DuplicateName {
                    what: "stroke",
                    name: s.name.clone(),
                    first: format!("strokes[{first}]"),
                },
            );
        }
        if s.bones.is_empty() {
            issues.push(format!("{at}.bones"), Problem::NoBones);
        }
        let mut ids = Vec::with_capacity(s.bones.len());
        for (j, name) in s.bones.iter().enumerate() {
            match lookup(bones, name) {
                Ok(id) => {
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
                Err(p) => issues.push(format!("{at}.bones[{j}]"), p),
            }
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
                    issues.range(
                        &format!("{at}.width[{j}]"),
                        "width",
                        *v,
                        *v > 0.0,
                        "greater than 0",
                    );
                }
                w
            }
            (_, None) => [1.0, 1.0],
        };
        issues.range(
            &format!("{at}.ink_width"),
            "ink_width",
            s.ink_width,
            s.ink_width >= 0.0,
            "0 or more",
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
    out
}

/// Checks SVG path data: that it parses, its segment count, and that its numbers are finite.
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
                    what: "path segment count (limit max_path_segments)",
                    expected: "within the limit; raise it with \"limits\": {\"max_path_segments\": N}",
                    value: found as f64,
                },
            );
        }
    }
}

/// Without the `render` feature path data is kept as text; only its length is bounded.
#[cfg(not(feature = "render"))]
fn check_path(issues: &mut Issues, at: &str, data: &str, max_segments: usize) {
    // A segment needs at least two bytes ("L1"), so this bounds the segment count loosely.
    if data.len() > max_segments.saturating_mul(64) {
        issues.push(
            at,
            Problem::OutOfRange {
                what: "path data length (limit max_path_segments)",
                expected: "within the limit; raise it with \"limits\": {\"max_path_segments\": N}",
                value: data.len() as f64,
            },
        );
    }
}

fn convert_clips(file: &RigFile, bones: &[Bone], issues: &mut Issues) -> Vec<Clip> {
    let mut out = Vec::with_capacity(file.clips.0.len());
    for (name, c) in &file.clips.0 {
        let at = format!("clips.{name}");
        if c.frames == 0 {
            issues.push(format!("{at}.frames"), Problem::EmptyClip);
        }
        let mut timelines = vec![BoneTimelines::default(); bones.len()];
        for (bone, t) in &c.timelines.0 {
            let tat = format!("{at}.timelines.{bone}");
            match lookup(bones, bone) {
                Ok(id) => timelines[id.index()] = convert_timelines(issues, &tat, t, c.frames),
                Err(p) => issues.push(tat, p),
            }
        }
        let mut overrides = vec![BendOverride::default(); bones.len()];
        for (bone, o) in &c.overrides.0 {
            let oat = format!("{at}.overrides.{bone}");
            match lookup(bones, bone) {
                Ok(id) => overrides[id.index()] = convert_override(issues, &oat, o, c.frames),
                Err(p) => issues.push(oat, p),
            }
        }
        out.push(Clip {
            name: name.clone(),
            frames: c.frames,
            looping: c.looping,
            timelines,
            overrides,
        });
    }
    out
}

fn convert_timelines(issues: &mut Issues, at: &str, t: &BoneTimelinesFile, frames: u32) -> BoneTimelines {
    BoneTimelines {
        rotate: keys(issues, &format!("{at}.rotate"), &t.rotate, frames, |v| {
            v.is_finite().then(|| v.to_radians())
        }),
        translate: keys(issues, &format!("{at}.translate"), &t.translate, frames, |v| {
            (v[0].is_finite() && v[1].is_finite()).then(|| Vec2::new(v[0], v[1]))
        }),
        stretch: {
            let k = keys(issues, &format!("{at}.stretch"), &t.stretch, frames, |v| {
                v.is_finite().then_some(*v)
            });
            for (i, key) in k.iter().enumerate() {
                if key.value <= 0.0 {
                    issues.push(
                        format!("{at}.stretch[{i}].value"),
                        Problem::OutOfRange {
                            what: "stretch",
                            expected: "greater than 0",
                            value: f64::from(key.value),
                        },
                    );
                }
            }
            k
        },
    }
}

fn convert_override(issues: &mut Issues, at: &str, o: &OverrideFile, frames: u32) -> BendOverride {
    let deg = |v: &f32| v.is_finite().then(|| v.to_radians());
    BendOverride {
        add: keys(issues, &format!("{at}.add"), &o.add, frames, deg),
        scale: keys(issues, &format!("{at}.scale"), &o.scale, frames, |v| {
            v.is_finite().then_some(*v)
        }),
        replace: keys(issues, &format!("{at}.replace"), &o.replace, frames, deg),
    }
}

fn keys<T, U>(
    issues: &mut Issues,
    at: &str,
    file: &[KeyFile<T>],
    frames: u32,
    value: impl Fn(&T) -> Option<U>,
) -> Vec<Key<U>> {
    let mut out = Vec::with_capacity(file.len());
    let mut previous: Option<f32> = None;
    for (i, k) in file.iter().enumerate() {
        let kat = format!("{at}[{i}]");
        if !issues.finite(format!("{kat}.frame"), "frame", k.frame) {
            continue;
        }
        if k.frame < 0.0 || k.frame > frames as f32 {
            issues.push(
                format!("{kat}.frame"),
                Problem::KeyOutsideClip {
                    frame: k.frame,
                    frames,
                },
            );
        }
        if let Some(p) = previous
            && k.frame <= p
        {
            issues.push(
                format!("{kat}.frame"),
                Problem::KeysOutOfOrder {
                    frame: k.frame,
                    previous: p,
                },
            );
        }
        previous = Some(k.frame);
        let interpolation = match k.curve {
            format::CurveFile::Linear => Interpolation::Linear,
            format::CurveFile::Stepped => Interpolation::Stepped,
            format::CurveFile::Bezier(c) => {
                if c.iter().any(|v| !v.is_finite())
                    || !(0.0..=1.0).contains(&c[0])
                    || !(0.0..=1.0).contains(&c[2])
                {
                    issues.push(
                        format!("{kat}.curve"),
                        Problem::OutOfRange {
                            what: "curve",
                            expected: "[cx1, cy1, cx2, cy2] finite, with cx1 and cx2 from 0 to 1",
                            value: f64::NAN,
                        },
                    );
                }
                Interpolation::Bezier(c)
            }
        };
        match value(&k.value) {
            Some(v) => out.push(Key {
                frame: k.frame,
                value: v,
                interpolation,
            }),
            None => issues.push(
                format!("{kat}.value"),
                Problem::NotFinite {
                    what: "value",
                    value: f32::NAN,
                },
            ),
        }
    }
    out
}
