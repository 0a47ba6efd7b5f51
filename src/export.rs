//! Bent frames as files for other tools: an SVG document per frame that draws what the PNG
//! renderer draws, in the same order and on the same pixels, and JSON geometry (each stroke's
//! bent outline as polygons, its style, the bones and their bends) for a game or an editor.
//!
//! Both read a [`ClipRenderer`](crate::render::ClipRenderer), so a frame exported at a size is
//! framed and flattened exactly as the PNG frame of that size. `docs/export.md` documents the
//! JSON format.
//!
//! ```
//! use toonbend::{Rig, SolveOptions};
//! use toonbend::render::{ClipRenderer, RenderSettings};
//! use toonbend::export::{GeometryFile, frame_svg};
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
//!
//! let svg = frame_svg(&renderer, 3)?;
//! assert!(svg.starts_with("<?xml") && svg.contains("<path"));
//!
//! let mut file = GeometryFile::new(&renderer);
//! file.frames.push(toonbend::export::frame_geometry(&renderer, 3)?);
//! let leg = &file.frames[0].strokes[0];
//! assert_eq!((leg.name.as_str(), leg.kind.as_str()), ("leg", "limb"));
//! assert!(!leg.fill_polygons.is_empty() && !leg.ink_polygons.is_empty());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod json;
mod lottie;
mod svg;

pub use json::{
    BoneGeometry, Canvas, FrameGeometry, GEOMETRY_FORMAT, GeometryFile, Run, StrokeGeometry, frame_geometry,
};
pub use lottie::{LottieOptions, compare_lottie_json, dotlottie, lottie_json};
pub use svg::{SvgPainter, frame_svg, write_art_svg};
