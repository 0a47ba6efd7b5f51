//! The `toonbend/1` JSON file form: plain serde structs, read once and turned into a
//! validated [`Rig`](crate::rig2d::Rig), and written by importers (see [`crate::import`]).
//! Only the loader and the writers see these types.
//!
//! Field names and meanings are documented in `docs/format.md`; the JSON Schema in
//! `schema/toonbend-1.schema.json` is generated from these structs.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::marker::PhantomData;

/// The format tags this version reads.
pub const KNOWN_FORMATS: &[&str] = &["toonbend/1"];

/// The whole file.
#[derive(Debug, Deserialize, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct RigFile {
    /// Must be `"toonbend/1"`.
    pub format: String,
    /// A name for the character (optional).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Frames per second of every clip.
    pub fps: f32,
    /// Which way the rig's y axis points: `"up"` (default) or `"down"`.
    #[serde(default)]
    pub y: YAxisFile,
    /// Global bend settings; each bendable bone may override some of them.
    #[serde(default)]
    pub bend: GlobalBendFile,
    /// Bones in parents-first order.
    pub bones: Vec<BoneFile>,
    /// The art: strokes attached to one bone or to a chain of bones.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub strokes: Vec<StrokeFile>,
    /// Animations by name; the first is the default clip.
    #[serde(default, skip_serializing_if = "OrderedMap::is_empty")]
    pub clips: OrderedMap<ClipFile>,
    /// Limits a file may raise for itself (see `docs/format.md`, "Limits").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsFile>,
    /// Where the renderer puts the ground and which bones cast contact shadows (optional).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stage: Option<StageFile>,
}

/// The stage the renderer draws the character on. Every field is optional.
#[derive(Debug, Deserialize, Serialize, Default)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct StageFile {
    /// The y of the ground line, in rig units (world axes). Absent: the lowest point the art
    /// reaches over the clip being drawn.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ground: Option<f32>,
    /// Bones that cast a soft contact shadow on the ground, shrinking as they lift. Absent:
    /// every bone without children whose art comes down to the ground on some frame of the
    /// clip (the feet, for a character standing on them). `[]`: no shadows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shadows: Option<Vec<String>>,
}

/// The rig's y-axis direction.
#[derive(Debug, Default, Deserialize, Serialize, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum YAxisFile {
    /// y grows upward (mathematical axes, the default).
    #[default]
    Up,
    /// y grows downward (screen axes).
    Down,
}

/// Smoothing of the bends over a clip's frames.
#[derive(Debug, Default, Deserialize, Serialize, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum SmoothingFile {
    /// No smoothing.
    None,
    /// The paper's rule (section 5.6).
    Paper,
    /// A windowed Gaussian over the frames.
    Gaussian,
    /// A critically damped spring following the raw bend.
    Spring,
    /// Bends that do not pop: the motion filtered, hinges faded into their pairs, every bend
    /// guarded (the default).
    #[default]
    Steady,
}

/// Where motion is measured.
#[derive(Debug, Default, Deserialize, Serialize, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum MotionSpaceFile {
    /// World space: a travelling walk bends from its travel (the default).
    #[default]
    World,
    /// Relative to the root bone's position: a walk bends as on a treadmill.
    Root,
}

/// Global bend settings.
#[derive(Debug, Deserialize, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields, default)]
pub struct GlobalBendFile {
    /// The largest bend, as the arc's central angle in degrees (0 to 180). Default 40.
    pub b_max_deg: f32,
    /// The end-joint speed in rig units per second that gives the full bend. Default 300.
    pub v_max: f32,
    /// The child-joint threshold in degrees. Default 30.
    pub alpha_deg: f32,
    /// How bends are smoothed over frames. Default `steady`.
    pub smoothing: SmoothingFile,
    /// Where motion is measured. Default `world`.
    pub motion_space: MotionSpaceFile,
    /// How close to its limit (degrees) a hinge counts as hyperextended. Default 1.
    pub hinge_tolerance_deg: f32,
}

impl Default for GlobalBendFile {
    fn default() -> Self {
        GlobalBendFile {
            b_max_deg: 40.0,
            v_max: 300.0,
            alpha_deg: 30.0,
            smoothing: SmoothingFile::Steady,
            motion_space: MotionSpaceFile::World,
            hinge_tolerance_deg: 1.0,
        }
    }
}

/// One bone of the setup pose.
#[derive(Debug, Deserialize, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct BoneFile {
    /// A unique name.
    pub name: String,
    /// The parent bone's name; it must come earlier in `bones`. Absent for a root.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parent: Option<String>,
    /// Offset of the bone's start along the parent's axis (or world x for a root).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub x: f32,
    /// Offset of the bone's start across the parent's axis (or world y for a root).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub y: f32,
    /// Rotation relative to the parent, in degrees (counter-clockwise when y is up).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub rotation: f32,
    /// Length, greater than zero.
    pub length: f32,
    /// Present on bones that bend.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bend: Option<BoneBendFile>,
}

/// The bend settings of one bendable bone.
#[derive(Debug, Deserialize, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct BoneBendFile {
    /// `1` or `-1`: the side of the bone that is its front (`front * perp(axis)`).
    pub front: i32,
    /// The child bone whose end is `j3` (for instance the foot, for the shin).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub child: Option<String>,
    /// `1` (favours concave, as ankle and elbow) or `-1` (favours convex, as the knee). Default 1.
    #[serde(default = "one")]
    pub child_bias: i32,
    /// The child threshold in degrees; the global `alpha_deg` when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha_deg: Option<f32>,
    /// The largest bend in degrees; the global `b_max_deg` when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub b_max_deg: Option<f32>,
    /// The full-bend speed; the global `v_max` when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_max: Option<f32>,
    /// The hinge at this bone's start: its largest interior angle in degrees (180 = straight).
    /// At that limit the bone and its parent bend as one. Absent: never hyperextends.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge_limit_deg: Option<f32>,
    /// Draws the chain this bone starts (with its `child`) as one rubber hose. Absent: the
    /// paper's arcs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hose: Option<HoseFile>,
}

/// A two-bone chain drawn as one rubber hose from its root joint to its end joint.
#[derive(Debug, Deserialize, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct HoseFile {
    /// The hose's length; absent: the sum of the two bones' lengths.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<f32>,
    /// From 0 (the bones' straight segments with a round joint) to 1 (one arc). Default 1.
    #[serde(default = "one_f32")]
    pub roundness: f32,
    /// From 0 (the straightening eased) to 1 (snaps straight as two-bone IK). Default 1.
    #[serde(default = "one_f32")]
    pub realism: f32,
    /// Past its length: `"stretch"` (longer and thinner, the default) or `"clamp"`.
    #[serde(default)]
    pub overshoot: OvershootFile,
    /// The bend side: `"hinge"` (the skeleton's middle joint, the default), `"auto"` (the
    /// same, turned through straight over `flop_frames` when it changes) or keys of a
    /// multiplier on the hinge's side (1 as the skeleton bends, -1 flopped, between: through
    /// straight).
    #[serde(default)]
    pub flop: FlopFile,
    /// Frames an automatic flop takes from one side to the other. Default 4.
    #[serde(default = "four_f32")]
    pub flop_frames: f32,
}

/// What a hose does past its length.
#[derive(Debug, Default, Deserialize, Serialize, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum OvershootFile {
    /// Longer and thinner, keeping its area.
    #[default]
    Stretch,
    /// Straight at its length.
    Clamp,
}

/// How a hose chooses its bend side.
#[derive(Debug, Deserialize, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(untagged)]
pub enum FlopFile {
    /// `"hinge"` or `"auto"`.
    Word(FlopWordFile),
    /// Keys of a multiplier on the hinge's side, from -1 to 1.
    Keys(Vec<KeyFile<f32>>),
}

impl Default for FlopFile {
    fn default() -> Self {
        FlopFile::Word(FlopWordFile::Hinge)
    }
}

/// A flop chosen by a word.
#[derive(Debug, Deserialize, Serialize, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum FlopWordFile {
    /// The skeleton's middle joint's side.
    Hinge,
    /// The same, turned through straight when it changes.
    Auto,
}

fn one_f32() -> f32 {
    1.0
}

fn four_f32() -> f32 {
    4.0
}

fn is_zero(v: &f32) -> bool {
    *v == 0.0
}

fn one() -> i32 {
    1
}

/// What a stroke draws.
#[derive(Debug, Deserialize, Serialize, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum StrokeKindFile {
    /// A tapered tube along an open centreline: width from `width[0]` to `width[1]`.
    Limb,
    /// A filled closed shape with an ink outline.
    Shape,
    /// An ink line of constant width, not filled.
    Line,
}

/// A piece of art.
#[derive(Debug, Deserialize, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct StrokeFile {
    /// A unique name.
    pub name: String,
    /// One bone, or a chain in which each bone is the child of the one before.
    pub bones: Vec<String>,
    /// `limb`, `shape` or `line`.
    pub kind: StrokeKindFile,
    /// SVG path data in the bone's local frame (x along the bone from its start, y across);
    /// on a chain, x runs along the whole chain.
    pub path: String,
    /// Limb width at the start and end of the centreline; for `shape` and `line`, unused.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width: Option<[f32; 2]>,
    /// Fill colour `#rrggbb` or `#rrggbbaa`; absent: not filled.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fill: Option<String>,
    /// Ink (outline) colour; absent: no outline.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ink: Option<String>,
    /// Ink width in rig units. Default 2.
    #[serde(default = "two")]
    pub ink_width: f32,
    /// Draw order: lower first. Ties keep file order. Default 0.
    #[serde(default)]
    pub order: i32,
}

fn two() -> f32 {
    2.0
}

/// One animation.
#[derive(Debug, Deserialize, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct ClipFile {
    /// Length in frames (at least 1). Keys may sit at frames `0..=frames`.
    pub frames: u32,
    /// Whether the clip loops: its frame `frames` is the next cycle's frame 0.
    #[serde(default, rename = "loop")]
    pub looping: bool,
    /// Per-bone timelines, by bone name.
    #[serde(default, skip_serializing_if = "OrderedMap::is_empty")]
    pub timelines: OrderedMap<BoneTimelinesFile>,
    /// Per-bone keyed changes of the computed bend, by bone name.
    #[serde(default, skip_serializing_if = "OrderedMap::is_empty")]
    pub overrides: OrderedMap<OverrideFile>,
}

/// The timelines of one bone.
#[derive(Debug, Deserialize, Serialize, Default)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct BoneTimelinesFile {
    /// Degrees added to the setup rotation.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rotate: Vec<KeyFile<f32>>,
    /// `[x, y]` added to the setup offset.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub translate: Vec<KeyFile<[f32; 2]>>,
    /// Factor on the bone's length (and on its children's offsets along it).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stretch: Vec<KeyFile<f32>>,
}

/// The keyed manual control of one bone's bend (section 6): `replace`, then `scale`, then `add`.
#[derive(Debug, Deserialize, Serialize, Default)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct OverrideFile {
    /// Degrees added to the bend.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub add: Vec<KeyFile<f32>>,
    /// Factor on the bend.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub scale: Vec<KeyFile<f32>>,
    /// Degrees that replace the bend, between the first and last key only.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub replace: Vec<KeyFile<f32>>,
}

/// One key.
#[derive(Debug, Deserialize, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct KeyFile<T> {
    /// The frame (may be fractional), from 0 to the clip's `frames`.
    pub frame: f32,
    /// The value at that frame.
    pub value: T,
    /// How the value moves to the next key: `"linear"` (default), `"stepped"`, or
    /// `[cx1, cy1, cx2, cy2]`, a cubic Bezier on normalized time and value as in Spine.
    #[serde(default, skip_serializing_if = "CurveFile::is_linear")]
    pub curve: CurveFile,
}

/// Interpolation from one key to the next.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub enum CurveFile {
    /// Straight line.
    #[default]
    Linear,
    /// Hold the value until the next key.
    Stepped,
    /// Cubic Bezier `(0,0) (cx1,cy1) (cx2,cy2) (1,1)` on normalized time and value.
    Bezier([f32; 4]),
}

impl CurveFile {
    /// Whether this is the default, `"linear"` (left out when a file is written).
    #[must_use]
    pub fn is_linear(&self) -> bool {
        *self == CurveFile::Linear
    }
}

impl Serialize for CurveFile {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            CurveFile::Linear => s.serialize_str("linear"),
            CurveFile::Stepped => s.serialize_str("stepped"),
            CurveFile::Bezier(c) => c.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for CurveFile {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = CurveFile;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("\"linear\", \"stepped\" or an array [cx1, cy1, cx2, cy2]")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<CurveFile, E> {
                match s {
                    "linear" => Ok(CurveFile::Linear),
                    "stepped" => Ok(CurveFile::Stepped),
                    other => Err(E::invalid_value(serde::de::Unexpected::Str(other), &self)),
                }
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<CurveFile, A::Error> {
                let mut c = [0.0f32; 4];
                for (i, slot) in c.iter_mut().enumerate() {
                    *slot = seq
                        .next_element()?
                        .ok_or_else(|| serde::de::Error::invalid_length(i, &self))?;
                }
                if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                    return Err(serde::de::Error::invalid_length(5, &self));
                }
                Ok(CurveFile::Bezier(c))
            }
        }
        d.deserialize_any(V)
    }
}

#[cfg(feature = "schema")]
impl schemars::JsonSchema for CurveFile {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Curve".into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "description": "Interpolation to the next key: \"linear\", \"stepped\", or a cubic Bezier [cx1, cy1, cx2, cy2] on normalized time and value.",
            "oneOf": [
                { "type": "string", "enum": ["linear", "stepped"] },
                { "type": "array", "items": { "type": "number" }, "minItems": 4, "maxItems": 4 }
            ]
        })
    }
}

/// Limits a file may raise for itself; each absent field keeps the default.
#[derive(Debug, Deserialize, Serialize, Default)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct LimitsFile {
    /// Most bones.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_bones: Option<usize>,
    /// Most strokes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_strokes: Option<usize>,
    /// Most keys over all timelines.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_keys: Option<usize>,
    /// Most clips.
    #[serde(default)]
    pub max_clips: Option<usize>,
    /// Most frames in one clip.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_frames: Option<u32>,
    /// Most frames x bones in one clip (the work of one solve).
    #[serde(default)]
    pub max_bone_frames: Option<u64>,
    /// Most segments in one stroke's path.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_path_segments: Option<usize>,
    /// Deepest bone hierarchy.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_depth: Option<usize>,
}

/// A JSON object read in file order, refusing duplicate keys (serde_json keeps the last).
#[derive(Debug)]
pub struct OrderedMap<V>(pub Vec<(String, V)>);

impl<V> OrderedMap<V> {
    /// Whether the map has no entries (left out when a file is written).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// Written as a JSON object in its own order.
impl<V: Serialize> Serialize for OrderedMap<V> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

impl<V> Default for OrderedMap<V> {
    fn default() -> Self {
        OrderedMap(Vec::new())
    }
}

impl<'de, V: Deserialize<'de>> Deserialize<'de> for OrderedMap<V> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visit<V>(PhantomData<V>);
        impl<'de, V: Deserialize<'de>> serde::de::Visitor<'de> for Visit<V> {
            type Value = OrderedMap<V>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an object keyed by name")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
                let mut out: Vec<(String, V)> = Vec::new();
                // A set beside the list: a map of a million names is checked in linear time.
                let mut seen = std::collections::HashSet::new();
                while let Some(key) = map.next_key::<String>()? {
                    if !seen.insert(key.clone()) {
                        return Err(serde::de::Error::custom(format_args!(
                            "duplicate name \"{key}\" (each name appears once in an object)"
                        )));
                    }
                    let value = map.next_value()?;
                    out.push((key, value));
                }
                Ok(OrderedMap(out))
            }
        }
        d.deserialize_map(Visit(PhantomData))
    }
}

#[cfg(feature = "schema")]
impl<V: schemars::JsonSchema> schemars::JsonSchema for OrderedMap<V> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        format!("Map_of_{}", V::schema_name()).into()
    }
    fn json_schema(generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let value = generator.subschema_for::<V>();
        schemars::json_schema!({
            "type": "object",
            "additionalProperties": value
        })
    }
}

/// The JSON Schema of the `toonbend/1` format, as pretty-printed JSON.
///
/// The committed `schema/toonbend-1.schema.json` is this text; a test keeps the two equal.
#[cfg(feature = "schema")]
#[must_use]
pub fn json_schema() -> String {
    let mut schema = schemars::schema_for!(RigFile);
    schema.insert(
        "$id".into(),
        "https://toonbend.invalid/schema/toonbend-1.schema.json".into(),
    );
    schema.insert("title".into(), "toonbend/1 rig".into());
    let mut text = serde_json::to_string_pretty(&schema).expect("a schema is plain JSON");
    text.push('\n');
    text
}
