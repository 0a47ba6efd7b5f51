//! The Lottie painter: one frame's [composition](crate::render::paint_scene) recorded as the
//! painter is handed it (the stage in pixels, the character's paths with the strokes they
//! draw and their styles, the overlays), for the animation to be built from every frame.

use glam::Vec2;

use crate::render::{Fade, GroundMarks, Layer, Painter, Part, PathStyle, ShadowOval, Transform};
use crate::rig2d::Rgba;

/// What one frame paints, in painting order.
#[derive(Clone, Debug)]
pub(super) struct FrameRecord {
    pub background: Rgba,
    pub ground: Option<(GroundMarks, Rgba)>,
    pub shadows: Vec<ShadowOval>,
    /// The character group's world-to-pixel transform.
    pub transform: Transform,
    /// The character's paths and overlays.
    pub items: Vec<Item>,
}

/// One painted thing of the character group.
#[derive(Clone, Debug)]
pub(super) enum Item {
    /// A path of `count` strokes from drawing position `first`.
    Strokes {
        first: usize,
        count: usize,
        layer: Layer,
        style: PathStyle,
    },
    /// A speed line, painted before the stroke at drawing position `at`.
    Fade {
        at: usize,
        outline: Vec<Vec2>,
        from: Vec2,
        to: Vec2,
        colour: Rgba,
        opacity: f32,
    },
    /// An overlay's inked runs (the line of action).
    Line {
        runs: Vec<(Vec<Vec2>, bool)>,
        colour: Rgba,
        width: f32,
    },
}

/// A [`Painter`] that records a frame.
pub(super) struct Recorder<'a> {
    /// The drawing position of each stroke, by its index in the rig.
    positions: &'a [usize],
    /// Strokes painted so far.
    drawn: usize,
    pub record: FrameRecord,
}

impl<'a> Recorder<'a> {
    pub fn new(positions: &'a [usize]) -> Recorder<'a> {
        Recorder {
            positions,
            drawn: 0,
            record: FrameRecord {
                background: Rgba {
                    r: 0,
                    g: 0,
                    b: 0,
                    a: 0,
                },
                ground: None,
                shadows: Vec::new(),
                transform: Transform::identity(),
                items: Vec::new(),
            },
        }
    }
}

impl Painter for Recorder<'_> {
    fn clear(&mut self, _width: u32, _height: u32, background: Rgba) {
        self.record.background = background;
    }

    fn ground(&mut self, marks: &GroundMarks, colour: Rgba) {
        self.record.ground = Some((marks.clone(), colour));
    }

    fn shadow(&mut self, oval: &ShadowOval) {
        self.record.shadows.push(*oval);
    }

    fn begin_group(&mut self, _name: &str, transform: Transform) {
        // One group: the character.
        self.record.transform = transform;
    }

    fn end_group(&mut self) {}

    fn path(&mut self, part: &Part<'_>, style: PathStyle) {
        match part.strokes.first() {
            Some(first) => {
                let first = self.positions[first.stroke];
                self.drawn = self.drawn.max(first + part.strokes.len());
                self.record.items.push(Item::Strokes {
                    first,
                    count: part.strokes.len(),
                    layer: part.layer,
                    style,
                });
            }
            None => {
                let Some((colour, width)) = style.ink else {
                    return;
                };
                let runs = part
                    .runs()
                    .flat_map(|lines| lines.runs().map(|(run, closed)| (run.to_vec(), closed)))
                    .filter(|(run, _)| !run.is_empty())
                    .collect();
                self.record.items.push(Item::Line { runs, colour, width });
            }
        }
    }

    fn fade(&mut self, fade: &Fade<'_>) {
        self.record.items.push(Item::Fade {
            at: self.drawn,
            outline: fade.outline.to_vec(),
            from: fade.from,
            to: fade.to,
            colour: fade.colour,
            opacity: fade.opacity,
        });
    }
}
