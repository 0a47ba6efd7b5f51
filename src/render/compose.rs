//! One frame's composition, for every output: what is painted and in which order (the
//! background, the ground band, the contact shadows, then the character's strokes in their
//! joined groups with the overlays among and over them), handed to a [`Painter`].
//!
//! The pixmap renderer, the drawing recorder and the SVG exporter are painters of the same
//! [`Scene`], so they cannot disagree about order or construction; a new output is one
//! `impl Painter`.

use glam::Vec2;
use tiny_skia::Transform;

use super::stage::{GroundMarks, ShadowOval};
use crate::geom::{DeformedStroke, Polylines};
use crate::rig2d::{Rgba, StrokeKind};

/// What a painted path belongs to, so an output can name or group it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Layer {
    /// A limb's ink tube (its outline), filled under its fill tube.
    Ink,
    /// A limb's fill tube.
    Fill,
    /// A shape's outline, filled and inked.
    Shape,
    /// A line, inked.
    Line,
    /// The line of action, over the character.
    LineOfAction,
}

impl Layer {
    /// The layer's name in exported files: `ink`, `fill`, `shape`, `line`, `line-of-action`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Layer::Ink => "ink",
            Layer::Fill => "fill",
            Layer::Shape => "shape",
            Layer::Line => "line",
            Layer::LineOfAction => "line-of-action",
        }
    }
}

/// One painted path: its layer, the strokes it draws (several when joined limbs are painted
/// as one; none for an overlay) and its runs, in the current group's units.
#[derive(Clone, Copy, Debug)]
pub struct Part<'a> {
    /// What the path is.
    pub layer: Layer,
    /// The strokes drawn together in this path, in drawing order.
    pub strokes: &'a [DeformedStroke],
    /// An overlay's own runs (the strokes' runs otherwise).
    lines: Option<&'a Polylines>,
}

impl<'a> Part<'a> {
    /// Every run of the path: painted as one path (filled with the nonzero rule, so the
    /// union of the pieces is anti-aliased once along its rim).
    pub fn runs(&self) -> impl Iterator<Item = &'a Polylines> + Clone + 'a {
        let layer = self.layer;
        self.lines
            .into_iter()
            .chain(self.strokes.iter().map(move |s| match layer {
                Layer::Ink => &s.ink_body,
                Layer::Fill => &s.body,
                _ => &s.centreline,
            }))
    }

    fn is_empty(&self) -> bool {
        self.runs().all(Polylines::is_empty)
    }
}

/// How a path is painted: filled, then inked along its runs with round caps and joins.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathStyle {
    /// The fill colour, if filled.
    pub fill: Option<Rgba>,
    /// The ink colour and width (in the group's units), if inked.
    pub ink: Option<(Rgba, f32)>,
}

/// A closed outline filled with one colour whose opacity fades linearly from `opacity` at
/// `from` to nothing at `to` (a speed line), in the current group's units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fade<'a> {
    /// The outline's points; it closes back to the first.
    pub outline: &'a [Vec2],
    /// Where the fade starts, at full `opacity`.
    pub from: Vec2,
    /// Where it has faded to nothing.
    pub to: Vec2,
    /// The colour (its alpha multiplies `opacity`).
    pub colour: Rgba,
    /// Opacity at `from`, 0 to 1.
    pub opacity: f32,
}

/// What an output does with a frame's composition. [`paint_scene`] calls it in painting
/// order: [`clear`](Painter::clear) once, the stage in canvas pixels, then one group whose
/// coordinates are world units placed by a transform.
pub trait Painter {
    /// Starts a `width` x `height` pixel canvas covered with `background`.
    fn clear(&mut self, width: u32, height: u32, background: Rgba);
    /// The ground: a band across the canvas and its tick marks, in pixels.
    fn ground(&mut self, marks: &GroundMarks, colour: Rgba);
    /// A soft contact shadow, in pixels.
    fn shadow(&mut self, oval: &ShadowOval);
    /// Opens a group named `name` whose coordinates map to pixels through `transform`.
    fn begin_group(&mut self, name: &str, transform: Transform);
    /// Closes the group last opened.
    fn end_group(&mut self);
    /// Paints one path. Never called with an empty path, nor with an ink of width 0.
    fn path(&mut self, part: &Part<'_>, style: PathStyle);
    /// Fills an outline with a linear fade.
    fn fade(&mut self, fade: &Fade<'_>);
}

/// The transforms of a painter's open groups, for painters that map every point to pixels
/// themselves: [`GroupStack::current`] is the innermost group's transform composed with
/// those around it (the identity outside every group).
#[derive(Clone, Debug, Default)]
pub struct GroupStack {
    open: Vec<Transform>,
}

impl GroupStack {
    /// Opens a group placed by `transform` inside the current one.
    pub fn push(&mut self, transform: Transform) {
        let inner = match self.open.last() {
            Some(outer) => outer.pre_concat(transform),
            None => transform,
        };
        self.open.push(inner);
    }

    /// Closes the innermost group.
    pub fn pop(&mut self) {
        self.open.pop();
    }

    /// Where the current group's coordinates go on the canvas.
    #[must_use]
    pub fn current(&self) -> Transform {
        self.open.last().copied().unwrap_or_default()
    }
}

/// A speed line placed among the strokes: painted just before stroke `at` (drawing order).
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedFade {
    /// The stroke it goes under, as a position in drawing order (the count of strokes
    /// before it); never inside a group of joined limbs.
    pub at: usize,
    /// Its closed outline, world units.
    pub outline: Vec<Vec2>,
    /// Head (full opacity) and tail (nothing).
    pub from: Vec2,
    /// See `from`.
    pub to: Vec2,
    /// Its colour.
    pub colour: Rgba,
    /// Opacity at the head.
    pub opacity: f32,
}

/// Everything a frame shows, ready to paint.
#[derive(Clone, Debug)]
pub struct Scene<'a> {
    /// Canvas width in pixels.
    pub width: u32,
    /// Canvas height in pixels.
    pub height: u32,
    /// What the canvas is covered with first.
    pub background: Rgba,
    /// The world-to-pixel transform of the character.
    pub transform: Transform,
    /// The ground's marks and colour, in pixels.
    pub ground: Option<(GroundMarks, Rgba)>,
    /// Contact shadows, in pixels.
    pub shadows: Vec<ShadowOval>,
    /// The bent strokes, in drawing order, world units.
    pub strokes: &'a [DeformedStroke],
    /// Speed lines among the strokes, sorted by where they go.
    pub fades: Vec<PlacedFade>,
    /// The line of action over the character, world units.
    pub line_of_action: Option<InkedLine>,
}

/// An overlay's line: open or closed runs inked at one width.
#[derive(Clone, Debug, PartialEq)]
pub struct InkedLine {
    /// The runs, world units.
    pub runs: Polylines,
    /// The ink.
    pub colour: Rgba,
    /// The width, world units.
    pub width: f32,
}

/// The name of the group that holds the character (and its overlays).
pub const CHARACTER_GROUP: &str = "character";

/// Paints `scene` into `painter`, in the one order every output shares.
pub fn paint_scene(scene: &Scene<'_>, painter: &mut dyn Painter) {
    painter.clear(scene.width, scene.height, scene.background);
    if let Some((marks, colour)) = &scene.ground {
        painter.ground(marks, *colour);
    }
    for oval in &scene.shadows {
        painter.shadow(oval);
    }
    painter.begin_group(CHARACTER_GROUP, scene.transform);
    let mut drawn = 0;
    for fade in &scene.fades {
        let at = fade.at.clamp(drawn, scene.strokes.len());
        paint_strokes(&scene.strokes[drawn..at], painter);
        painter.fade(&Fade {
            outline: &fade.outline,
            from: fade.from,
            to: fade.to,
            colour: fade.colour,
            opacity: fade.opacity,
        });
        drawn = at;
    }
    paint_strokes(&scene.strokes[drawn..], painter);
    if let Some(line) = &scene.line_of_action {
        let part = Part {
            layer: Layer::LineOfAction,
            strokes: &[],
            lines: Some(&line.runs),
        };
        paint_part(painter, &part, None, Some((line.colour, line.width)));
    }
    painter.end_group();
}

/// Paints a run of strokes in drawing order (a run that starts where no stroke
/// [joins](DeformedStroke::joins_previous) the one before), in the current group.
///
/// A limb paints its ink tube, then its fill tube over it; limbs that join are inked
/// together, then filled together, so the ink shows as one outline around their union. A
/// shape is filled, then inked along its outline; a line is inked (its ink colour, or its fill
/// colour when it has no ink).
pub fn paint_strokes(strokes: &[DeformedStroke], painter: &mut dyn Painter) {
    let mut i = 0;
    while i < strokes.len() {
        let len = 1 + strokes[i + 1..].iter().take_while(|s| s.joins_previous).count();
        let group = &strokes[i..i + len];
        i += len;
        let first = &group[0];
        let style = &first.style;
        let part = |layer| Part {
            layer,
            strokes: group,
            lines: None,
        };
        match first.kind {
            // A joined group is always of limbs with the same colours.
            StrokeKind::Limb => {
                if let Some(ink) = style.ink {
                    paint_part(painter, &part(Layer::Ink), Some(ink), None);
                }
                if let Some(fill) = style.fill {
                    paint_part(painter, &part(Layer::Fill), Some(fill), None);
                }
            }
            StrokeKind::Shape => {
                let ink = style.ink.map(|c| (c, style.ink_width));
                paint_part(painter, &part(Layer::Shape), style.fill, ink);
            }
            StrokeKind::Line => {
                let ink = style.ink.or(style.fill).map(|c| (c, style.ink_width));
                paint_part(painter, &part(Layer::Line), None, ink);
            }
        }
    }
}

/// Hands a path to the painter unless it would paint nothing.
fn paint_part(painter: &mut dyn Painter, part: &Part<'_>, fill: Option<Rgba>, ink: Option<(Rgba, f32)>) {
    let ink = ink.filter(|&(_, width)| width > 0.0 && width.is_finite());
    if (fill.is_none() && ink.is_none()) || part.is_empty() {
        return;
    }
    painter.path(part, PathStyle { fill, ink });
}
