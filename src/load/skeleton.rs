//! The global settings and the bones: names resolved, hierarchy checked, numbers in range.

use std::collections::HashMap;

use glam::Vec2;

use super::issues::Issues;
use super::limits::{Limits, exceeded};
use super::{Problem, RigError, nearest};
use crate::format::{MotionSpaceFile, RigFile, SmoothingFile};
use crate::rig2d::ranges::MAX_FPS;
use crate::rig2d::{Bone, BoneBend, BoneId, GlobalBend, MotionSpace};
use crate::smoothing::Smoothing;

/// Bone names to ids, for lookups in linear time over a file.
pub(super) struct BoneIndex<'a> {
    ids: HashMap<&'a str, BoneId>,
    names: Vec<&'a str>,
}

impl<'a> BoneIndex<'a> {
    pub fn new(bones: &'a [Bone]) -> BoneIndex<'a> {
        let mut ids = HashMap::with_capacity(bones.len());
        for (i, b) in bones.iter().enumerate() {
            // The first of two bones with one name wins (the second is an issue already).
            ids.entry(b.name.as_str()).or_insert(BoneId(i as u16));
        }
        BoneIndex {
            ids,
            names: bones.iter().map(|b| b.name.as_str()).collect(),
        }
    }

    /// The bone called `name`, or an issue at `path` (with a "did you mean" while issues are
    /// still listed in full).
    pub fn lookup(&self, name: &str, path: impl Into<String>, issues: &mut Issues) -> Option<BoneId> {
        if let Some(&id) = self.ids.get(name) {
            return Some(id);
        }
        let nearest = if issues.full() {
            None
        } else {
            nearest(name, self.names.iter().copied())
        };
        issues.push(
            path,
            Problem::UnknownBone {
                name: name.to_string(),
                nearest,
            },
        );
        None
    }
}

pub(super) fn global_bend(file: &RigFile, issues: &mut Issues) -> GlobalBend {
    issues.range(
        "fps",
        "fps",
        file.fps,
        file.fps > 0.0 && file.fps <= MAX_FPS,
        "above 0 and at most 1000",
    );
    let g = &file.bend;
    let degrees = |issues: &mut Issues, path: &str, what, v: f32, hi: f32, expected| {
        issues.range(path, what, v, (0.0..=hi).contains(&v), expected);
    };
    degrees(
        issues,
        "bend.b_max_deg",
        "b_max_deg",
        g.b_max_deg,
        180.0,
        "from 0 to 180",
    );
    degrees(
        issues,
        "bend.alpha_deg",
        "alpha_deg",
        g.alpha_deg,
        180.0,
        "from 0 to 180",
    );
    degrees(
        issues,
        "bend.hinge_tolerance_deg",
        "hinge_tolerance_deg",
        g.hinge_tolerance_deg,
        90.0,
        "from 0 to 90",
    );
    issues.range("bend.v_max", "v_max", g.v_max, g.v_max > 0.0, "above 0");
    GlobalBend {
        b_max: g.b_max_deg.to_radians(),
        v_max: g.v_max,
        alpha: g.alpha_deg.to_radians(),
        smoothing: match g.smoothing {
            SmoothingFile::None => Smoothing::None,
            SmoothingFile::Paper => Smoothing::Paper,
            SmoothingFile::Gaussian => Smoothing::GAUSSIAN,
            SmoothingFile::Spring => Smoothing::SPRING,
            SmoothingFile::Steady => Smoothing::STEADY,
        },
        motion_space: match g.motion_space {
            MotionSpaceFile::World => MotionSpace::World,
            MotionSpaceFile::Root => MotionSpace::Root,
        },
        hinge_tolerance: g.hinge_tolerance_deg.to_radians(),
        curve: crate::bend::Curve::Paper,
    }
}

pub(super) fn convert_bones(
    file: &RigFile,
    global: &GlobalBend,
    limits: &Limits,
    issues: &mut Issues,
) -> Result<Vec<Bone>, RigError> {
    if file.bones.is_empty() {
        issues.push("bones", Problem::NoBonesInRig);
    }
    // Every name with its first index: a parent named later in the file is out of order,
    // not unknown.
    let mut first: HashMap<&str, usize> = HashMap::with_capacity(file.bones.len());
    for (i, b) in file.bones.iter().enumerate() {
        first.entry(b.name.as_str()).or_insert(i);
    }
    let mut bones: Vec<Bone> = Vec::with_capacity(file.bones.len());
    let mut depth: Vec<usize> = Vec::with_capacity(file.bones.len());
    for (i, b) in file.bones.iter().enumerate() {
        let at = format!("bones[{i}]");
        issues.subject = Some(format!("bone \"{}\"", b.name));
        if b.name.is_empty() {
            issues.push(format!("{at}.name"), Problem::EmptyName);
        }
        if let Some(&f) = first.get(b.name.as_str())
            && f < i
        {
            issues.push(
                format!("{at}.name"),
                Problem::DuplicateName {
                    what: "bone",
                    name: b.name.clone(),
                    first: format!("bones[{f}]"),
                },
            );
        }
        let parent = match &b.parent {
            None => None,
            Some(p) => match first.get(p.as_str()) {
                Some(&pi) if pi < i => Some(BoneId(pi as u16)),
                Some(_) => {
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
                    let nearest = if issues.full() {
                        None
                    } else {
                        nearest(p, file.bones.iter().map(|o| o.name.as_str()))
                    };
                    issues.push(
                        format!("{at}.parent"),
                        Problem::UnknownBone {
                            name: p.clone(),
                            nearest,
                        },
                    );
                    None
                }
            },
        };
        let d = parent.map_or(1, |p| depth[p.index()] + 1);
        exceeded(
            limits,
            "max_depth",
            limits.max_depth as u64,
            d as u64,
            format!("{at}.parent"),
        )?;
        depth.push(d);
        issues.coordinate(&format!("{at}.x"), "x", b.x);
        issues.coordinate(&format!("{at}.y"), "y", b.y);
        issues.coordinate(&format!("{at}.rotation"), "rotation", b.rotation);
        issues.size(&format!("{at}.length"), "length", b.length);
        bones.push(Bone {
            name: b.name.clone(),
            parent,
            offset: Vec2::new(b.x, b.y),
            rotation: b.rotation.to_radians(),
            length: b.length,
            bend: None,
            hose: None,
            children: Vec::new(),
        });
        if let Some(p) = parent {
            bones[p.index()].children.push(BoneId(i as u16));
        }
    }
    // Bend settings need the children lists.
    for (i, b) in file.bones.iter().enumerate() {
        let Some(bf) = &b.bend else { continue };
        issues.subject = Some(format!("bone \"{}\"", b.name));
        let at = format!("bones[{i}].bend");
        for (what, value) in [("front", bf.front), ("child_bias", bf.child_bias)] {
            if value != 1 && value != -1 {
                issues.push(format!("{at}.{what}"), Problem::NotASign { what, value });
            }
        }
        let child = bf.child.as_ref().and_then(|c| match first.get(c.as_str()) {
            Some(&ci) if bones[ci].parent == Some(BoneId(i as u16)) => Some(BoneId(ci as u16)),
            Some(_) => {
                issues.push(
                    format!("{at}.child"),
                    Problem::NotAChild {
                        bone: b.name.clone(),
                        child: c.clone(),
                    },
                );
                None
            }
            None => {
                let nearest = if issues.full() {
                    None
                } else {
                    let children = bones[i].children.iter().map(|c| bones[c.index()].name.as_str());
                    nearest(c, children)
                };
                issues.push(
                    format!("{at}.child"),
                    Problem::UnknownBone {
                        name: c.clone(),
                        nearest,
                    },
                );
                None
            }
        });
        let angle = |issues: &mut Issues, what: &'static str, v: Option<f32>| {
            if let Some(v) = v {
                let ok = (0.0..=180.0).contains(&v);
                issues.range(&format!("{at}.{what}"), what, v, ok, "from 0 to 180");
            }
        };
        angle(issues, "alpha_deg", bf.alpha_deg);
        angle(issues, "b_max_deg", bf.b_max_deg);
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
        let deg = |v: Option<f32>, default: f32| v.map_or(default, f32::to_radians);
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
            issues.subject = Some(format!("bone \"{}\"", b.name));
            issues.push(
                format!("bones[{i}].bend.hinge_limit_deg"),
                Problem::HingeWithoutBendableParent { bone: b.name.clone() },
            );
        }
    }
    // Hoses need the bend children.
    for (i, b) in file.bones.iter().enumerate() {
        let Some(hf) = b.bend.as_ref().and_then(|bf| bf.hose.as_ref()) else {
            continue;
        };
        issues.subject = Some(format!("bone \"{}\"", b.name));
        let at = format!("bones[{i}].bend.hose");
        let chain = bones[i]
            .bend
            .and_then(|bb| bb.child)
            .is_some_and(|c| bones[c.index()].bend.is_some());
        if !chain {
            issues.push(at.clone(), Problem::HoseWithoutChain { bone: b.name.clone() });
        }
        bones[i].hose = Some(super::hose::hose(issues, &at, hf));
    }
    issues.subject = None;
    Ok(bones)
}
