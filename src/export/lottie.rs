//! A clip as one Lottie animation (Bodymovin JSON, or a dotLottie archive of it) that draws
//! what the PNG frames show, frame for frame: the stage as layers of its own, then the
//! character as one layer whose paths come from the same composition as the PNG's
//! ([`paint_scene`] into a recording painter), in the same order, colours and widths.
//!
//! Bent art is not the rasterizer's polylines: each curve of a stroke is fitted with cubic
//! Beziers through its bones' arcs to a tolerance in pixels at the export size, with as many
//! cubics on every frame as the worst frame needs, so each path has the same vertices on
//! every frame and linear keys between frames stay near the arc at any playback rate. A
//! stroke on one bone that never bends is its art as drawn in the rig, moved by a group
//! transform per frame. `docs/export.md` describes the file.
//!
//! ```
//! use toonbend::{Rig, SolveOptions};
//! use toonbend::render::{ClipRenderer, RenderSettings};
//! use toonbend::export::{LottieOptions, lottie_json};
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
//! let settings = RenderSettings { width: 64, height: 64, ..RenderSettings::default() };
//! let renderer = ClipRenderer::new(&rig, rig.default_clip().unwrap(), &SolveOptions::default(), &settings)?;
//! let json = lottie_json(&renderer, 0..8, &LottieOptions::default())?;
//! let doc: serde_json::Value = serde_json::from_str(&json)?;
//! assert_eq!((doc["w"].as_u64(), doc["op"].as_u64()), (Some(64), Some(8)));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod character;
mod doc;
mod fit;
mod outline;
mod record;
mod stage;
mod zip;

use std::ops::Range;

use doc::{J, arr, obj};

pub use zip::dotlottie;

use crate::render::{ClipRenderer, FrameScratch, RenderError, paint_scene};

/// How a clip becomes a Lottie animation. `Default` gives the values written on each field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LottieOptions {
    /// Largest distance in pixels, at the export size, between a fitted cubic and the bent
    /// curve it stands for (0.01 to 10). Default 0.25.
    pub tolerance_px: f32,
    /// Hold each frame's values until the next (exact frames, no blend between them) instead
    /// of linear keys. Default `false`.
    pub hold_keys: bool,
    /// The background, ground and shadows as layers; without, the character alone on a
    /// transparent canvas. Default `true`.
    pub stage: bool,
}

impl Default for LottieOptions {
    fn default() -> Self {
        LottieOptions {
            tolerance_px: 0.25,
            hold_keys: false,
            stage: true,
        }
    }
}

impl LottieOptions {
    fn check(&self) -> Result<(), RenderError> {
        if self.tolerance_px.is_finite() && (0.01..=10.0).contains(&self.tolerance_px) {
            Ok(())
        } else {
            Err(RenderError::BadSetting {
                what: "tolerance_px",
                expected: "from 0.01 to 10",
                value: self.tolerance_px,
            })
        }
    }
}

/// Frames `frames` of `renderer` as one Lottie animation of the renderer's canvas size at the
/// clip's rate: animation frame 0 is clip frame `frames.start` (a looping clip's later cycles
/// are frames past its length, as `render --cycles` draws them).
///
/// # Errors
/// [`RenderError::FrameOutOfRange`] for an empty range or one past the clip, and
/// [`RenderError::BadSetting`] for a tolerance out of range.
pub fn lottie_json(
    renderer: &ClipRenderer<'_>,
    frames: Range<usize>,
    options: &LottieOptions,
) -> Result<String, RenderError> {
    options.check()?;
    let layers = cell_layers(renderer, frames.clone(), options)?;
    let (w, h) = size(renderer);
    Ok(document(renderer, frames.len(), (w, h), layers, Vec::new()).text())
}

/// Figure 3 as an animation: frames `frames` of `straight` on the left and of `bent` on the
/// right, side by side in one composition twice as wide, each a precomposition clipped to its
/// own canvas.
///
/// # Errors
/// As [`lottie_json`], and [`RenderError::SizeMismatch`] when the two canvases differ.
pub fn compare_lottie_json(
    straight: &ClipRenderer<'_>,
    bent: &ClipRenderer<'_>,
    frames: Range<usize>,
    options: &LottieOptions,
) -> Result<String, RenderError> {
    options.check()?;
    let (w, h) = size(straight);
    if size(bent) != (w, h) {
        return Err(RenderError::SizeMismatch {
            width: w,
            height: h,
            found_width: bent.settings().width,
            found_height: bent.settings().height,
        });
    }
    let n = frames.len();
    let mut assets = Vec::new();
    let mut layers = Vec::new();
    for (i, (name, r)) in [("straight", straight), ("bent", bent)].into_iter().enumerate() {
        assets.push(obj! { "id": name, "nm": name, "layers": cell_layers(r, frames.clone(), options)? });
        let ks = doc::transform(
            doc::fixed(arr![i as u32 * w, 0]),
            doc::fixed(J::from(0)),
            doc::fixed(arr![100, 100]),
            doc::fixed(J::from(100)),
            true,
        );
        layers.push(obj! {
            "ty": 0, "nm": name, "refId": name, "ind": i + 1, "ip": 0, "op": n, "st": 0, "sr": 1,
            "ddd": 0, "ao": 0, "bm": 0, "w": w, "h": h, "ks": ks
        });
    }
    Ok(document(straight, n, (2 * w, h), layers, assets).text())
}

fn size(r: &ClipRenderer<'_>) -> (u32, u32) {
    (r.settings().width, r.settings().height)
}

/// The top of the file.
fn document(r: &ClipRenderer<'_>, frames: usize, (w, h): (u32, u32), layers: Vec<J>, assets: Vec<J>) -> J {
    let rig = r.rig();
    obj! {
        "v": "5.7.0",
        "nm": format!("{} - {}", rig.name().unwrap_or("rig"), rig.clip(r.clip()).name()),
        "fr": rig.fps(), "ip": 0, "op": frames, "w": w, "h": h, "ddd": 0,
        "assets": assets, "layers": layers,
        "meta": obj! { "g": concat!("toonbend ", env!("CARGO_PKG_VERSION")) }
    }
}

/// The layers of one clip's frames, top first: the character, then the stage's.
fn cell_layers(
    renderer: &ClipRenderer<'_>,
    frames: Range<usize>,
    options: &LottieOptions,
) -> Result<Vec<J>, RenderError> {
    if frames.is_empty() {
        return Err(RenderError::FrameOutOfRange {
            frame: frames.start,
            frames: renderer.frames(),
        });
    }
    let rig = renderer.rig();
    let order = rig.draw_order();
    let mut positions = vec![0; rig.strokes().len()];
    for (pos, &index) in order.iter().enumerate() {
        positions[index] = pos;
    }
    let art: Vec<_> = order.iter().map(|&i| outline::StrokeArt::new(rig, i)).collect();
    let mut scratch = FrameScratch::default();
    let (mut records, mut deformers) = (Vec::new(), Vec::new());
    for frame in frames {
        renderer.prepare(frame, &mut scratch)?;
        let mut recorder = record::Recorder::new(&positions);
        paint_scene(&renderer.scene(&scratch), &mut recorder);
        records.push(recorder.record);
        deformers.push(scratch.deformers().to_vec());
    }
    let keys = if options.hold_keys {
        doc::Keys::Hold
    } else {
        doc::Keys::Linear
    };
    let scale = renderer.scale();
    let character = character::Frames {
        records: &records,
        deformers: &deformers,
        art: &art,
        keys,
        tolerance: options.tolerance_px / scale,
        // Rounding within 0.0125 px.
        decimals: (40.0 * scale).log10().ceil().clamp(0.0, 7.0) as i32,
        bone_names: rig.bones().iter().map(|b| b.name().to_string()).collect(),
    };
    let n = records.len();
    let place = |f: &record::FrameRecord| {
        let t = f.transform;
        (
            doc::point(glam::Vec2::new(t.tx, t.ty), 2),
            doc::point(glam::Vec2::new(100.0 * t.sx, 100.0 * t.sy), 4),
        )
    };
    let (p, s): (Vec<J>, Vec<J>) = records.iter().map(place).unzip();
    let ks = doc::transform(
        doc::animated(p, keys),
        doc::fixed(J::from(0)),
        doc::animated(s, keys),
        doc::fixed(J::from(100)),
        true,
    );
    // A null layer places world units on the canvas; the character's layers hang from it.
    let mut layers = vec![obj! {
        "ty": 3, "nm": "character", "ind": 1, "ip": 0, "op": n, "st": 0, "sr": 1,
        "ddd": 0, "ao": 0, "bm": 0, "ks": ks
    }];
    layers.extend(character.layers(2, 1));
    if options.stage {
        let size = size(renderer);
        if let Some(shadows) = stage::shadows(&records, keys, layers.len() + 1) {
            layers.push(shadows);
        }
        if let Some(ground) = stage::ground(&records, size, keys, layers.len() + 1) {
            layers.push(ground);
        }
        layers.push(stage::background(&records, size, layers.len() + 1));
    }
    Ok(layers)
}
