//! The clips: timelines and overrides by bone, keys in order and in range.

use glam::Vec2;

use super::Problem;
use super::issues::Issues;
use super::keys::keys;
use super::skeleton::BoneIndex;
use crate::format::{BoneTimelinesFile, OverrideFile, RigFile};
use crate::rig2d::ranges::{MAX_BEND_DEG, MAX_BEND_SCALE, MAX_COORD, MAX_STRETCH};
use crate::rig2d::{BendOverride, BoneTimelines, Clip};

pub(super) fn convert_clips(file: &RigFile, index: &BoneIndex<'_>, issues: &mut Issues) -> Vec<Clip> {
    let mut out = Vec::with_capacity(file.clips.0.len());
    for (name, c) in &file.clips.0 {
        let at = format!("clips.{name}");
        if c.frames == 0 {
            issues.push(format!("{at}.frames"), Problem::EmptyClip);
        }
        // Only the bones a clip animates are stored: a clip costs what its file text says.
        let mut timelines = Vec::with_capacity(c.timelines.0.len());
        for (bone, t) in &c.timelines.0 {
            let tat = format!("{at}.timelines.{bone}");
            if let Some(id) = index.lookup(bone, tat.as_str(), issues) {
                timelines.push((id, convert_timelines(issues, &tat, t, c.frames)));
            }
        }
        let mut overrides = Vec::with_capacity(c.overrides.0.len());
        for (bone, o) in &c.overrides.0 {
            let oat = format!("{at}.overrides.{bone}");
            if let Some(id) = index.lookup(bone, oat.as_str(), issues) {
                if file.bones[id.index()].bend.is_none() {
                    issues.push(oat.as_str(), Problem::OverrideNotBendable { bone: bone.clone() });
                }
                overrides.push((id, convert_override(issues, &oat, o, c.frames)));
            }
        }
        // Names are unique in a clip's maps, so ids are too; sorted for lookups by id.
        timelines.sort_by_key(|(id, _)| *id);
        overrides.sort_by_key(|(id, _)| *id);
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

fn bounded(v: f32, what: &'static str, ok: bool, expected: &'static str) -> Result<f32, Problem> {
    if !v.is_finite() {
        Err(Problem::NotFinite { what, value: v })
    } else if !ok {
        Err(Problem::OutOfRange {
            what,
            expected,
            value: f64::from(v),
        })
    } else {
        Ok(v)
    }
}

fn coordinate(v: f32, what: &'static str) -> Result<f32, Problem> {
    bounded(v, what, v.abs() <= MAX_COORD, "from -1000000 to 1000000")
}

fn convert_timelines(issues: &mut Issues, at: &str, t: &BoneTimelinesFile, frames: u32) -> BoneTimelines {
    BoneTimelines {
        rotate: keys(issues, &format!("{at}.rotate"), &t.rotate, frames, |v| {
            coordinate(*v, "rotate").map(f32::to_radians).map_err(|p| ("", p))
        }),
        translate: keys(issues, &format!("{at}.translate"), &t.translate, frames, |v| {
            let x = coordinate(v[0], "translate x").map_err(|p| ("[0]", p))?;
            let y = coordinate(v[1], "translate y").map_err(|p| ("[1]", p))?;
            Ok(Vec2::new(x, y))
        }),
        stretch: keys(issues, &format!("{at}.stretch"), &t.stretch, frames, |v| {
            let ok = *v > 0.0 && *v <= MAX_STRETCH;
            bounded(*v, "stretch", ok, "greater than 0 and at most 1000").map_err(|p| ("", p))
        }),
    }
}

fn convert_override(issues: &mut Issues, at: &str, o: &OverrideFile, frames: u32) -> BendOverride {
    let degrees = |what: &'static str| {
        move |v: &f32| {
            let ok = v.abs() <= MAX_BEND_DEG;
            bounded(*v, what, ok, "from -340 to 340 degrees (the largest bend drawn)")
                .map(f32::to_radians)
                .map_err(|p| ("", p))
        }
    };
    BendOverride {
        add: keys(issues, &format!("{at}.add"), &o.add, frames, degrees("add")),
        scale: keys(issues, &format!("{at}.scale"), &o.scale, frames, |v| {
            let ok = v.abs() <= MAX_BEND_SCALE;
            bounded(*v, "scale", ok, "from -100 to 100").map_err(|p| ("", p))
        }),
        replace: keys(
            issues,
            &format!("{at}.replace"),
            &o.replace,
            frames,
            degrees("replace"),
        ),
    }
}
