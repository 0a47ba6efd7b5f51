//! Spine 4.x JSON read into a [`SpineSkeleton`], from the format as Esoteric publishes it
//! (<https://esotericsoftware.com/spine-json-format>): every field checked where it is, and
//! every fault named by its place in the file. What changes the pose is read; the art
//! (slots' attachments, skins) is only walked far enough to know which bone each slot is on.

use serde_json::{Map, Value};

use super::error::SpineError;
use super::skeleton::{
    BoneTimelines, ChannelKind, Constraint, ConstraintKind, Inherit, Local, SpineAnimation, SpineBone,
    SpineSkeleton, SpineSlot,
};
use super::timeline::{Channel, Curve, Key};

/// The top-level sections of a Spine 4 file.
const SECTIONS: &[&str] = &[
    "skeleton",
    "bones",
    "slots",
    "ik",
    "transform",
    "path",
    "physics",
    "skins",
    "events",
    "animations",
];

/// A bone's fields (`transform` is `inherit`'s name before 4.2; `color`, `icon` and
/// `visible` are nonessential).
const BONE_FIELDS: &[&str] = &[
    "name",
    "parent",
    "length",
    "x",
    "y",
    "rotation",
    "scaleX",
    "scaleY",
    "shearX",
    "shearY",
    "inherit",
    "transform",
    "skin",
    "color",
    "icon",
    "visible",
];

/// The sections of an animation.
const ANIMATION_SECTIONS: &[&str] = &[
    "bones",
    "slots",
    "ik",
    "transform",
    "path",
    "physics",
    "attachments",
    "deform",
    "drawOrder",
    "draworder",
    "events",
];

/// The bone timelines, each with the channels its keys give.
const BONE_TIMELINES: &[(&str, &[(&str, ChannelKind)])] = &[
    ("rotate", &[("value", ChannelKind::Rotate)]),
    (
        "translate",
        &[("x", ChannelKind::TranslateX), ("y", ChannelKind::TranslateY)],
    ),
    ("translatex", &[("value", ChannelKind::TranslateX)]),
    ("translatey", &[("value", ChannelKind::TranslateY)]),
    ("scale", &[("x", ChannelKind::ScaleX), ("y", ChannelKind::ScaleY)]),
    ("scalex", &[("value", ChannelKind::ScaleX)]),
    ("scaley", &[("value", ChannelKind::ScaleY)]),
    ("shear", &[("x", ChannelKind::ShearX), ("y", ChannelKind::ShearY)]),
    ("shearx", &[("value", ChannelKind::ShearX)]),
    ("sheary", &[("value", ChannelKind::ShearY)]),
];

/// The slot timelines (they change the art, never the pose).
const SLOT_TIMELINES: &[&str] = &["attachment", "rgba", "rgb", "alpha", "rgba2", "rgb2"];

/// Reads a Spine 4.x JSON skeleton.
///
/// # Errors
/// A [`SpineError`] naming the place: text that is not JSON (its line and column), a file of
/// another Spine version, an unknown section, field or timeline type, a bone whose parent
/// is unknown or comes after it, a number out of range, keys that go back in time, a curve
/// with the wrong count of numbers.
pub fn read_skeleton(text: &str) -> Result<SpineSkeleton, SpineError> {
    let root: Value = serde_json::from_str(text).map_err(|e| {
        SpineError::at(
            format!("line {} column {}", e.line(), e.column()),
            format!(
                "not JSON: {}",
                e.to_string().split(" at line ").next().unwrap_or_default()
            ),
        )
    })?;
    let root = object(&root, "")?;
    root.only(SECTIONS)?;
    let (version, fps) = header(&root)?;
    let bones = read_bones(&root)?;
    let find_bone = |name: &str| bones.iter().position(|b: &SpineBone| b.name == name);
    let mut slots = Vec::new();
    if let Some(list) = root.array("slots")? {
        for (i, v) in list.iter().enumerate() {
            let slot = object(v, &format!("slots[{i}]"))?;
            let name = slot.string("name")?;
            let bone_name = slot.string("bone")?;
            let bone = find_bone(&bone_name)
                .ok_or_else(|| slot.fault("bone", format!("no bone named \"{bone_name}\"")))?;
            slots.push(SpineSlot { name, bone });
        }
    }
    let mut constraints = Vec::new();
    for kind in [
        ConstraintKind::Ik,
        ConstraintKind::Transform,
        ConstraintKind::Path,
        ConstraintKind::Physics,
    ] {
        for (i, v) in root.array(kind.section())?.unwrap_or(&[]).iter().enumerate() {
            let place = format!("{}[{i}]", kind.section());
            let c = object(v, &place)?;
            constraints.push(Constraint {
                kind,
                name: c.string("name")?,
                place,
            });
        }
    }
    let mut animations = Vec::new();
    if let Some(v) = root.get("animations") {
        let all = object(v, "animations")?;
        // serde_json's map is sorted by name: the file's order, which makes the first the
        // default clip, is read again from the text.
        let order: AnimationOrder =
            serde_json::from_str(text).map_err(|e| SpineError::at("animations", format!("{e}")))?;
        for (name, _) in order.animations.0 {
            let v = &all.map[&name];
            let place = format!("animations.{name}");
            animations.push(read_animation(&name, &object(v, &place)?, &bones)?);
        }
    }
    Ok(SpineSkeleton {
        version,
        fps,
        bones,
        slots,
        constraints,
        animations,
    })
}

/// The animations' names in file order (a name twice is refused).
#[derive(serde::Deserialize)]
struct AnimationOrder {
    #[serde(default)]
    animations: crate::format::OrderedMap<serde::de::IgnoredAny>,
}

/// The Spine version (only 4.x is read) and the nonessential frame rate.
fn header(root: &Obj<'_>) -> Result<(String, Option<f64>), SpineError> {
    let Some(v) = root.get("skeleton") else {
        return Err(SpineError::at(
            "skeleton",
            "missing: a Spine file opens with its skeleton section, which names the Spine version",
        ));
    };
    let skeleton = object(v, "skeleton")?;
    let version = skeleton.string("spine")?;
    let major = version.split('.').next().unwrap_or("");
    match major {
        "4" => {}
        "3" | "2" | "1" => {
            return Err(skeleton.fault(
                "spine",
                format!(
                    "\"{version}\" is a Spine {major} file: toonbend reads Spine 4.x JSON (its curves and \
                     timelines differ); export the skeleton again from Spine 4"
                ),
            ));
        }
        _ => {
            return Err(skeleton.fault(
                "spine",
                format!("\"{version}\" is no Spine version toonbend reads: expected 4.x"),
            ));
        }
    }
    let fps = skeleton.opt_number("fps")?;
    if let Some(f) = fps
        && f <= 0.0
    {
        return Err(skeleton.fault("fps", format!("must be above 0, found {f}")));
    }
    Ok((version, fps))
}

fn read_bones(root: &Obj<'_>) -> Result<Vec<SpineBone>, SpineError> {
    let list = root
        .array("bones")?
        .filter(|l| !l.is_empty())
        .ok_or_else(|| SpineError::at("bones", "missing or empty: a skeleton has at least its root bone"))?;
    let names: Vec<Option<&str>> = list
        .iter()
        .map(|v| v.get("name").and_then(Value::as_str))
        .collect();
    let mut bones: Vec<SpineBone> = Vec::with_capacity(list.len());
    for (i, v) in list.iter().enumerate() {
        let bone = object(v, &format!("bones[{i}]"))?;
        bone.only(BONE_FIELDS)?;
        let name = bone.string("name")?;
        if name.is_empty() {
            return Err(bone.fault("name", "is empty"));
        }
        if let Some(first) = bones.iter().position(|b| b.name == name) {
            return Err(bone.fault(
                "name",
                format!("\"{name}\" is already the name of bones[{first}]"),
            ));
        }
        let parent = match bone.get("parent") {
            None => None,
            Some(_) => {
                let p = bone.string("parent")?;
                match bones.iter().position(|b| b.name == p) {
                    Some(k) => Some(k),
                    None => {
                        let later = names.iter().position(|n| *n == Some(p.as_str()));
                        let why = match later {
                            Some(j) => format!(
                                "\"{p}\" is bones[{j}], after bone \"{name}\": a parent must come before \
                                 its children"
                            ),
                            None => format!("no bone named \"{p}\""),
                        };
                        return Err(bone.fault("parent", why));
                    }
                }
            }
        };
        if parent.is_none() && i > 0 {
            return Err(bone.fault(
                "parent",
                format!("missing: only the first bone is the root, and \"{name}\" is bones[{i}]"),
            ));
        }
        let length = bone.number("length", 0.0)?;
        if length < 0.0 {
            return Err(bone.fault("length", format!("must not be negative, found {length}")));
        }
        let inherit = match (bone.get("inherit"), bone.get("transform")) {
            (Some(_), _) => bone.inherit("inherit")?,
            (None, Some(_)) => bone.inherit("transform")?,
            (None, None) => Inherit::Normal,
        };
        bones.push(SpineBone {
            name,
            parent,
            length,
            setup: Local {
                x: bone.number("x", 0.0)?,
                y: bone.number("y", 0.0)?,
                rotation: bone.number("rotation", 0.0)?,
                scale_x: bone.number("scaleX", 1.0)?,
                scale_y: bone.number("scaleY", 1.0)?,
                shear_x: bone.number("shearX", 0.0)?,
                shear_y: bone.number("shearY", 0.0)?,
            },
            inherit,
        });
    }
    Ok(bones)
}

fn read_animation(name: &str, anim: &Obj<'_>, bones: &[SpineBone]) -> Result<SpineAnimation, SpineError> {
    anim.only(ANIMATION_SECTIONS)?;
    let mut duration = 0.0f64;
    let mut timelines: Vec<(usize, BoneTimelines)> = Vec::new();
    if let Some(v) = anim.get("bones") {
        let all = object(v, &anim.child("bones"))?;
        for (bone_name, v) in all.map {
            let Some(k) = bones.iter().position(|b| b.name == *bone_name) else {
                let nearest = crate::load::nearest(bone_name, bones.iter().map(|b| b.name.as_str()));
                let hint = nearest.map_or(String::new(), |n| format!(" (did you mean \"{n}\"?)"));
                return Err(all.fault(bone_name, format!("no bone named \"{bone_name}\"{hint}")));
            };
            let bt = read_bone_timelines(&object(v, &all.child(bone_name))?)?;
            for c in bt.channels.iter().flatten() {
                duration = duration.max(c.end());
            }
            if let Some(&(t, _)) = bt.inherit.last() {
                duration = duration.max(t);
            }
            timelines.push((k, bt));
        }
    }
    timelines.sort_by_key(|(k, _)| *k);
    if let Some(v) = anim.get("slots") {
        let all = object(v, &anim.child("slots"))?;
        for (slot, v) in all.map {
            let one = object(v, &all.child(slot))?;
            one.only(SLOT_TIMELINES)?;
        }
    }
    let mut constraint_timelines = Vec::new();
    for section in ["ik", "transform", "path", "physics"] {
        if let Some(v) = anim.get(section) {
            let all = object(v, &anim.child(section))?;
            constraint_timelines.extend(all.map.keys().map(|k| all.child(k)));
        }
    }
    // Whatever else is keyed (the art, events, the draw order) counts toward the length.
    for &section in ANIMATION_SECTIONS {
        if let Some(v) = anim.get(section) {
            latest_time(v, &mut duration);
        }
    }
    Ok(SpineAnimation {
        name: name.to_string(),
        duration,
        bones: timelines,
        constraint_timelines,
    })
}

/// The latest `time` of any key under `v`.
fn latest_time(v: &Value, latest: &mut f64) {
    match v {
        Value::Object(m) => {
            if let Some(t) = m.get("time").and_then(Value::as_f64)
                && t.is_finite()
            {
                *latest = latest.max(t);
            }
            m.values().for_each(|v| latest_time(v, latest));
        }
        Value::Array(a) => a.iter().for_each(|v| latest_time(v, latest)),
        _ => {}
    }
}

fn read_bone_timelines(bone: &Obj<'_>) -> Result<BoneTimelines, SpineError> {
    let mut out = BoneTimelines::default();
    for (kind, v) in bone.map {
        let place = bone.child(kind);
        if kind == "inherit" {
            out.inherit = read_inherit_keys(v, &place)?;
            continue;
        }
        let Some((_, channels)) = BONE_TIMELINES.iter().find(|(n, _)| n == kind) else {
            let mut known: Vec<&str> = BONE_TIMELINES.iter().map(|(n, _)| *n).collect();
            known.push("inherit");
            return Err(SpineError::at(
                place,
                format!(
                    "unknown bone timeline type (expected one of {})",
                    known.join(", ")
                ),
            ));
        };
        let keys = read_keys(v, &place, channels)?;
        for ((_, channel), keys) in channels.iter().zip(keys) {
            let slot = &mut out.channels[*channel as usize];
            if slot.is_some() {
                return Err(SpineError::at(
                    place,
                    format!(
                        "a second timeline for the bone's {}: {kind} keys what another timeline already keys",
                        channel_noun(*channel)
                    ),
                ));
            }
            *slot = Some(keys);
        }
    }
    Ok(out)
}

fn channel_noun(c: ChannelKind) -> &'static str {
    match c {
        ChannelKind::Rotate => "rotation",
        ChannelKind::TranslateX => "translation x",
        ChannelKind::TranslateY => "translation y",
        ChannelKind::ScaleX => "scale x",
        ChannelKind::ScaleY => "scale y",
        ChannelKind::ShearX => "shear x",
        ChannelKind::ShearY => "shear y",
    }
}

/// The keys of one timeline, split into one channel per value (`x` and `y` for a
/// translation), each key's curve read with one Bezier per value.
fn read_keys(v: &Value, place: &str, values: &[(&str, ChannelKind)]) -> Result<Vec<Channel>, SpineError> {
    let list = v
        .as_array()
        .ok_or_else(|| SpineError::at(place, format!("expected an array of keys, found {}", kind_of(v))))?;
    let scale = matches!(values[0].1, ChannelKind::ScaleX | ChannelKind::ScaleY);
    let mut fields = vec!["time", "curve"];
    fields.extend(values.iter().map(|(f, _)| *f));
    let mut out = vec![Channel::default(); values.len()];
    let mut last_time = f64::NEG_INFINITY;
    for (i, v) in list.iter().enumerate() {
        let key = object(v, &format!("{place}[{i}]"))?;
        if key.get("angle").is_some() && values[0].0 == "value" {
            return Err(key.fault(
                "angle",
                "a Spine 3 field: Spine 4 writes a rotation key's degrees as \"value\"",
            ));
        }
        key.only(&fields)?;
        let time = key.number("time", 0.0)?;
        if time < 0.0 {
            return Err(key.fault("time", format!("must not be negative, found {time}")));
        }
        if time < last_time {
            return Err(key.fault(
                "time",
                format!("{time} comes before the previous key's {last_time}: keys go forward in time"),
            ));
        }
        last_time = time;
        let curves = read_curve(&key, values)?;
        for (c, ((field, _), curve)) in values.iter().zip(curves).enumerate() {
            let value = key.number(field, if scale { 1.0 } else { 0.0 })?;
            out[c].keys.push(Key { time, value, curve });
        }
    }
    Ok(out)
}

/// A key's `curve`: absent (linear), `"stepped"`, or four numbers per value.
fn read_curve(key: &Obj<'_>, values: &[(&str, ChannelKind)]) -> Result<Vec<Curve>, SpineError> {
    let n = values.len();
    match key.get("curve") {
        None => Ok(vec![Curve::Linear; n]),
        Some(Value::String(s)) if s == "stepped" => Ok(vec![Curve::Stepped; n]),
        Some(Value::String(s)) if s == "linear" => Ok(vec![Curve::Linear; n]),
        Some(Value::Array(numbers)) => {
            let per_value = if n == 1 {
                String::new()
            } else {
                let names: Vec<&str> = values.iter().map(|(f, _)| *f).collect();
                format!(" (4 for each of {})", names.join(" and "))
            };
            if numbers.len() != 4 * n {
                return Err(key.fault(
                    "curve",
                    format!(
                        "expected {} numbers{per_value}: the Bezier handles cx1, cy1, cx2, cy2 of each value; \
                         found {}",
                        4 * n,
                        numbers.len()
                    ),
                ));
            }
            let mut c = Vec::with_capacity(4 * n);
            for (i, v) in numbers.iter().enumerate() {
                c.push(finite(v, &format!("{}[{i}]", key.child("curve")))?);
            }
            Ok(c.chunks(4)
                .map(|h| Curve::Bezier {
                    cx1: h[0],
                    cy1: h[1],
                    cx2: h[2],
                    cy2: h[3],
                })
                .collect())
        }
        Some(other) => Err(key.fault(
            "curve",
            format!(
                "expected \"stepped\" or {} numbers (Bezier handles), found {}",
                4 * n,
                kind_of(other)
            ),
        )),
    }
}

fn read_inherit_keys(v: &Value, place: &str) -> Result<Vec<(f64, Inherit)>, SpineError> {
    let list = v
        .as_array()
        .ok_or_else(|| SpineError::at(place, format!("expected an array of keys, found {}", kind_of(v))))?;
    let mut out: Vec<(f64, Inherit)> = Vec::new();
    for (i, v) in list.iter().enumerate() {
        let key = object(v, &format!("{place}[{i}]"))?;
        key.only(&["time", "inherit"])?;
        let time = key.number("time", 0.0)?;
        if out.last().is_some_and(|&(t, _)| time < t) || time < 0.0 {
            return Err(key.fault("time", format!("{time}: keys go forward in time from 0")));
        }
        let mode = if key.get("inherit").is_some() {
            key.inherit("inherit")?
        } else {
            Inherit::Normal
        };
        out.push((time, mode));
    }
    Ok(out)
}

/// A JSON object with its place in the file.
struct Obj<'a> {
    map: &'a Map<String, Value>,
    place: String,
}

fn object<'a>(v: &'a Value, place: &str) -> Result<Obj<'a>, SpineError> {
    match v {
        Value::Object(map) => Ok(Obj {
            map,
            place: place.to_string(),
        }),
        other => Err(SpineError::at(
            if place.is_empty() { "the file" } else { place },
            format!("expected an object, found {}", kind_of(other)),
        )),
    }
}

fn kind_of(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// A finite number that fits an `f32` (what the rig written holds).
fn finite(v: &Value, place: &str) -> Result<f64, SpineError> {
    match v.as_f64() {
        Some(x) if x.is_finite() && x.abs() <= f64::from(f32::MAX) => Ok(x),
        Some(x) => Err(SpineError::at(place, format!("{x} is out of range"))),
        None => Err(SpineError::at(
            place,
            format!("expected a number, found {}", kind_of(v)),
        )),
    }
}

impl<'a> Obj<'a> {
    fn get(&self, key: &str) -> Option<&'a Value> {
        self.map.get(key)
    }

    fn child(&self, key: &str) -> String {
        if self.place.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.place)
        }
    }

    fn fault(&self, key: &str, message: impl Into<String>) -> SpineError {
        SpineError::at(self.child(key), message)
    }

    /// Refuses a field not in `known`.
    fn only(&self, known: &[&str]) -> Result<(), SpineError> {
        match self.map.keys().find(|k| !known.contains(&k.as_str())) {
            None => Ok(()),
            Some(k) => Err(self.fault(k, format!("unknown field (expected one of {})", known.join(", ")))),
        }
    }

    fn string(&self, key: &str) -> Result<String, SpineError> {
        match self.get(key) {
            Some(Value::String(s)) => Ok(s.clone()),
            Some(other) => Err(self.fault(key, format!("expected a string, found {}", kind_of(other)))),
            None => Err(self.fault(key, "missing")),
        }
    }

    fn number(&self, key: &str, default: f64) -> Result<f64, SpineError> {
        Ok(self.opt_number(key)?.unwrap_or(default))
    }

    fn opt_number(&self, key: &str) -> Result<Option<f64>, SpineError> {
        self.get(key).map(|v| finite(v, &self.child(key))).transpose()
    }

    fn array(&self, key: &str) -> Result<Option<&'a [Value]>, SpineError> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::Array(a)) => Ok(Some(a)),
            Some(other) => Err(self.fault(key, format!("expected an array, found {}", kind_of(other)))),
        }
    }

    fn inherit(&self, key: &str) -> Result<Inherit, SpineError> {
        let word = self.string(key)?;
        Inherit::from_name(&word).ok_or_else(|| {
            self.fault(
                key,
                format!(
                    "\"{word}\" is no inherit mode (expected normal, onlyTranslation, noRotationOrReflection, \
                     noScale or noScaleOrReflection)"
                ),
            )
        })
    }
}
