//! Rasterizing with tiny-skia: a thin layer that paints a
//! [`DeformedFrame`](crate::geom::DeformedFrame) through a world-to-pixel transform into a
//! caller-owned pixmap, anti-aliased; and [`ClipRenderer`],
//! which frames a whole clip (fit, or following the root), draws the stage (ground line,
//! moving ticks, contact shadows) and the character, frame by frame.
//!
//! ```
//! use toonbend::{Rig, SolveOptions};
//! use toonbend::render::{ClipRenderer, RenderSettings};
//!
//! let rig = Rig::from_json(r##"{
//!   "format": "toonbend/1", "fps": 24,
//!   "bones": [
//!     { "name": "hip", "length": 1 },
//!     { "name": "leg", "parent": "hip", "rotation": -90, "length": 40, "bend": { "front": 1 } }
//!   ],
//!   "strokes": [ { "name": "leg", "bones": ["leg"], "kind": "limb", "path": "M0,0 L40,0",
//!                  "width": [8, 5], "fill": "#2f4b8f", "ink": "#1d1a1f" } ],
//!   "clips": { "swing": { "frames": 8, "loop": true, "timelines": {
//!     "leg": { "rotate": [ { "frame": 0, "value": -30 }, { "frame": 4, "value": 30 } ] } } } }
//! }"##)?;
//! let clip = rig.default_clip().unwrap();
//! let settings = RenderSettings { width: 64, height: 64, ..RenderSettings::default() };
//! let renderer = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings)?;
//! let pixmap = renderer.frame_pixmap(3)?;
//! assert_eq!((pixmap.width(), pixmap.height()), (64, 64));
//! // The leg's ink is drawn: not every pixel is the background's.
//! assert!(pixmap.pixels().iter().any(|p| p != &pixmap.pixels()[0]));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod camera;
mod clip;
mod compose;
pub mod drawing;
mod frame;
mod overlay;
mod scratch;
mod settings;
mod skia;
pub(crate) mod stage;

pub use clip::ClipRenderer;
pub use compose::{
    CHARACTER_GROUP, Fade, GroupStack, InkedLine, Layer, Painter, Part, PathStyle, PlacedFade, Scene,
    paint_scene, paint_strokes,
};
pub use frame::FrameWorker;
pub use overlay::{LINE_OF_ACTION, Overlays};
pub use scratch::FrameScratch;
pub use settings::{Framing, MAX_LOOPED_FRAME, RenderError, RenderSettings};
pub use skia::{PixmapPainter, draw_frame, fit_transform, paint, path_of};
pub use stage::{GroundMarks, SHADOW, SHADOW_STOPS, ShadowOval};
pub use tiny_skia::{Pixmap, PixmapMut, Transform};
