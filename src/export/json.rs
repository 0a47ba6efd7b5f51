//! Bent geometry as JSON (`toonbend-geometry/1`, documented in `docs/export.md`): per frame,
//! every stroke's outline as polygons with its style, every bone's joints and bend.
//!
//! The same structs serialize and deserialize, so a Rust reader gets back exactly the numbers
//! written (f32 values round-trip through their shortest decimal form).

use serde::{Deserialize, Serialize};

use crate::geom::{DeformedStroke, Polylines};
use crate::render::{ClipRenderer, RenderError};
use crate::rig2d::{Rgba, StrokeKind, YAxis};

/// The `format` of a geometry file.
pub const GEOMETRY_FORMAT: &str = "toonbend-geometry/1";

/// A geometry file: one clip's frames (all of them, a range, or one), and what they share.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeometryFile {
    /// Always [`GEOMETRY_FORMAT`].
    pub format: String,
    /// The rig's name, if it has one.
    pub rig: Option<String>,
    /// The clip's name.
    pub clip: String,
    /// Frames per second of the clip.
    pub fps: f32,
    /// Frames in the whole clip (a file may hold fewer).
    pub clip_frames: usize,
    /// Whether the clip loops.
    pub looping: bool,
    /// Which way the rig's y points, `"up"` or `"down"`; every point is in rig units and axes.
    pub y_axis: String,
    /// Whether every bend was forced to 0 (`--straight`).
    pub straight: bool,
    /// The canvas the frames were framed and flattened for.
    pub canvas: Canvas,
    /// The ground line's y in rig units.
    pub ground: f32,
    /// The frames, in order.
    pub frames: Vec<FrameGeometry>,
}

/// The canvas of the PNG and SVG frames, in pixels.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Canvas {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Pixels per rig unit.
    pub scale: f32,
    /// Largest distance, in rig units, between the polylines and the true bent curves.
    pub tolerance: f32,
}

/// One frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrameGeometry {
    /// Frame number in the clip, from 0.
    pub frame: usize,
    /// Its time in seconds: `frame / fps`.
    pub time: f32,
    /// Rig units to canvas pixels, `[a, b, c, d, e, f]` as in SVG's `matrix()`:
    /// `px = a x + c y + e`, `py = b x + d y + f`.
    pub to_canvas: [f32; 6],
    /// Every bone, in the rig's order.
    pub bones: Vec<BoneGeometry>,
    /// Every stroke, in drawing order (back to front).
    pub strokes: Vec<StrokeGeometry>,
}

/// A bone on one frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoneGeometry {
    /// Its name.
    pub name: String,
    /// Its start joint, `[x, y]`.
    pub start: [f32; 2],
    /// Its end joint, `[x, y]`.
    pub end: [f32; 2],
    /// The bend drawn, in degrees (positive: bulging toward the bone's front); absent for a
    /// bone that does not bend.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bend: Option<f32>,
    /// Whether the bone is half of a hyperextended pair (drawn on one arc with its parent).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub hyperextended: bool,
}

/// A stroke on one frame, bent.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StrokeGeometry {
    /// Its name.
    pub name: String,
    /// Its place in the drawing order, from 0 (drawn first).
    pub order: usize,
    /// Its index in the rig file's `strokes`.
    pub index: usize,
    /// `"limb"`, `"shape"` or `"line"`.
    pub kind: String,
    /// The bones it follows, in chain order.
    pub bones: Vec<String>,
    /// Fill colour, `#rrggbb` or `#rrggbbaa`.
    pub fill: Option<String>,
    /// Ink colour.
    pub ink: Option<String>,
    /// Ink width in rig units.
    pub ink_width: f32,
    /// A limb's widths at the start and end of its centreline.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width: Option<[f32; 2]>,
    /// A limb drawn as one shape with the stroke before it: ink the whole group's
    /// `ink_polygons`, then fill the whole group's `fill_polygons`.
    pub joins_previous: bool,
    /// The bent path: a shape's outline, a line's line, a limb's centreline.
    pub centreline: Vec<Run>,
    /// Closed polygons to fill with `fill` (nonzero rule, all of them as one path): a limb's
    /// tube, a shape's outline. Empty without a fill and for a line.
    pub fill_polygons: Vec<Vec<[f32; 2]>>,
    /// A limb's tube grown by `ink_width`, filled with `ink` under `fill_polygons`. Empty for
    /// shapes and lines, whose ink is a line of `ink_width` along `centreline` (round joins
    /// and caps).
    pub ink_polygons: Vec<Vec<[f32; 2]>>,
}

/// An open or closed polyline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Run {
    /// Whether its last point joins back to its first.
    pub closed: bool,
    /// Its points, `[x, y]`.
    pub points: Vec<[f32; 2]>,
}

impl GeometryFile {
    /// The shared part of a file of `renderer`'s clip, with no frames yet.
    #[must_use]
    pub fn new(renderer: &ClipRenderer<'_>) -> GeometryFile {
        let rig = renderer.rig();
        let clip = rig.clip(renderer.clip());
        let settings = renderer.settings();
        GeometryFile {
            format: GEOMETRY_FORMAT.to_string(),
            rig: rig.name().map(str::to_string),
            clip: clip.name().to_string(),
            fps: rig.fps(),
            clip_frames: renderer.frames(),
            looping: clip.looping(),
            y_axis: match rig.y_axis() {
                YAxis::Up => "up",
                YAxis::Down => "down",
            }
            .to_string(),
            straight: renderer.options().straight,
            canvas: Canvas {
                width: settings.width,
                height: settings.height,
                scale: renderer.scale(),
                tolerance: settings.tolerance_px / renderer.scale(),
            },
            ground: renderer.ground(),
            frames: Vec::new(),
        }
    }
}

/// Frame `frame` of `renderer`: its bones, bends and bent strokes, flattened as for the PNG.
///
/// # Errors
/// [`RenderError::FrameOutOfRange`].
pub fn frame_geometry(renderer: &ClipRenderer<'_>, frame: usize) -> Result<FrameGeometry, RenderError> {
    let (pose, _, art) = renderer.deform(frame)?;
    let rig = renderer.rig();
    let bends = renderer.bends();
    let t = renderer.transform(frame);
    let bones = rig
        .bone_ids()
        .map(|b| {
            let p = pose.bone(b);
            let cell = bends.get(frame, b);
            BoneGeometry {
                name: rig.bone(b).name().to_string(),
                start: p.start.to_array(),
                end: p.end.to_array(),
                bend: cell.map(|c| c.bend.to_degrees()),
                hyperextended: cell.is_some_and(|c| c.hyperextended),
            }
        })
        .collect();
    let strokes = art
        .strokes()
        .iter()
        .enumerate()
        .map(|(order, s)| stroke_geometry(renderer, order, s))
        .collect();
    Ok(FrameGeometry {
        frame,
        time: frame as f32 / rig.fps(),
        to_canvas: [t.sx, t.ky, t.kx, t.sy, t.tx, t.ty],
        bones,
        strokes,
    })
}

fn stroke_geometry(renderer: &ClipRenderer<'_>, order: usize, s: &DeformedStroke) -> StrokeGeometry {
    let rig = renderer.rig();
    let stroke = &rig.strokes()[s.stroke];
    let style = &s.style;
    let polygons = |lines: &Polylines| -> Vec<Vec<[f32; 2]>> {
        lines
            .runs()
            .map(|(run, _)| run.iter().map(|p| p.to_array()).collect())
            .collect()
    };
    let (fill_polygons, ink_polygons) = match s.kind {
        StrokeKind::Limb => (polygons(&s.body), polygons(&s.ink_body)),
        StrokeKind::Shape if style.fill.is_some() => (polygons(&s.centreline), Vec::new()),
        StrokeKind::Shape | StrokeKind::Line => (Vec::new(), Vec::new()),
    };
    StrokeGeometry {
        name: stroke.name().to_string(),
        order,
        index: s.stroke,
        kind: match s.kind {
            StrokeKind::Limb => "limb",
            StrokeKind::Shape => "shape",
            StrokeKind::Line => "line",
        }
        .to_string(),
        bones: stroke
            .bones()
            .iter()
            .map(|&b| rig.bone(b).name().to_string())
            .collect(),
        fill: style.fill.map(Rgba::to_hex),
        ink: style.ink.map(Rgba::to_hex),
        ink_width: style.ink_width,
        width: (s.kind == StrokeKind::Limb).then_some(style.width),
        joins_previous: s.joins_previous,
        centreline: s
            .centreline
            .runs()
            .map(|(run, closed)| Run {
                closed,
                points: run.iter().map(|p| p.to_array()).collect(),
            })
            .collect(),
        fill_polygons,
        ink_polygons,
    }
}
