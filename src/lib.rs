//! # toonbend
//!
//! Cartoon limb bending for 2D skeletal animation: the method of Noble & Tang, *Expressive
//! and Dynamic Deformation of Animated Computer-Generated Characters* (2006), carried to planar
//! rigs whose limbs are vector strokes.
//!
//! Each bendable bone gets, on every frame, a bend: the central angle of a circular arc
//! through its two joints, chosen from how fast its end joint moves and at what angle to the
//! bone (convex or concave), skewed by its child joint, merged with its parent at a
//! hyperextended hinge, smoothed over the frames and open to keyed manual overrides. The
//! bone's art is then carried on that arc, so limbs bow like rubber hoses while every joint
//! stays where the skeleton puts it.
//!
//! The default smoothing is the crate's own, [`Smoothing::STEADY`]: it filters each end
//! joint's motion before the paper's frame rule, fades each knee and elbow into its
//! hyperextended pair over a band of angles and a few frames, and guards every bend, so that no
//! bend pops ([`pops`]). [`Smoothing::Paper`] keeps the paper's exact rule.
//!
//! ```
//! use toonbend::{Rig, ClipBends, SolveOptions};
//!
//! let rig = Rig::from_json(r#"{
//!   "format": "toonbend/1", "fps": 24,
//!   "bones": [
//!     { "name": "hip", "length": 1 },
//!     { "name": "thigh", "parent": "hip", "rotation": -90, "length": 40,
//!       "bend": { "front": 1 } }
//!   ],
//!   "clips": { "swing": { "frames": 12, "loop": true, "timelines": {
//!     "thigh": { "rotate": [ { "frame": 0, "value": -30 }, { "frame": 6, "value": 30 } ] }
//!   } } }
//! }"#)?;
//! let clip = rig.clip_id("swing").unwrap();
//! let bends = ClipBends::solve(&rig, clip, &SolveOptions::default());
//! let thigh = rig.bone_id("thigh").unwrap();
//! // The swinging thigh bends on some frame, and never past b_max (40 degrees by default).
//! let most = bends.series(thigh).iter().fold(0.0f32, |m, b| m.max(b.abs()));
//! assert!(most > 0.01 && most <= 40f32.to_radians());
//! # Ok::<(), toonbend::RigError>(())
//! ```
//!
//! ## Conventions
//! - **Units**: lengths in rig units; speeds in rig units per second; time in frames at the
//!   rig's `fps`. Angles are **degrees in files** and on the command line, **radians in the API**.
//! - **Axes**: the rig's own; `"y": "up"` (default) or `"down"` only tells the renderer which
//!   way to draw. A positive rotation turns from +x toward +y.
//! - **A bone's local frame**: x along the bone from its start joint, y a quarter turn from it
//!   (`perp(x, y) = (-y, x)`).
//! - **`front`**: `+1` or `-1` per bendable bone; the bone's front normal is `front * perp(axis)`.
//!   For a character facing +x with y up and limbs hanging down, `+1` is forward.
//! - **Sign of a bend**: positive is convex, the bone's middle bulging toward its front;
//!   negative is concave.
//!
//! ## In a game loop
//!
//! A game cannot see the next frame. [`RealtimeBender`] is kept per character and fed the pose
//! of each tick with its own `dt`; it measures motion from the previous tick, smooths causally
//! (the steady smoothing by default; a spring, or the paper's rule one tick late), and
//! allocates nothing after the first tick.
//!
//! ```
//! # let rig = toonbend::Rig::from_json(r#"{"format": "toonbend/1", "fps": 24,
//! #   "bones": [{ "name": "hip", "length": 1 },
//! #     { "name": "thigh", "parent": "hip", "rotation": -90, "length": 40, "bend": { "front": 1 } }]}"#)?;
//! use toonbend::{RealtimeBender, RealtimeOptions, sample};
//!
//! let mut bender = RealtimeBender::new(&rig, RealtimeOptions::default());
//! for tick in 0..3 {
//!     let pose = sample(&rig, rig.default_clip(), tick as f32 * 0.4);
//!     bender.update(&pose, 1.0 / 60.0);
//! }
//! for (bone, cell) in bender.bones().iter().zip(bender.output()) {
//!     println!("{}: {:.1} degrees", rig.bone(*bone).name(), cell.bend.to_degrees());
//! }
//! assert_eq!(bender.bones().len(), 1);
//! # Ok::<(), toonbend::RigError>(())
//! ```
//!
//! ## Layers
//! - [`bend`]: the math of one bone on one frame, the arc. Depends on `glam` alone.
//! - [`smoothing`]: the paper's rule, the Gaussian, the spring and the steady smoothing over a
//!   bone's frames, each in its whole-clip form and, where it can do without the future, its
//!   causal step; [`pops`]: what a pop is, and counting them.
//! - [`words`]: the words that name the enums ([`Smoothing`], [`MotionSpace`], [`Curve`], ...)
//!   in the file, on the command line and in the API, read by `FromStr` and written by
//!   `Display`.
//! - [`rig2d`] (the validated model, with its coordinate [`ranges`](rig2d::ranges) and stroke
//!   [`path`](rig2d::path)s), [`format`](mod@format) (its serde file form) and [`load`] (the
//!   checks, SVG path data read the same in every build, limits, the rig errors), [`anim`]
//!   (sampling and forward kinematics), [`solve`] (a clip's bends; [`BendTuning`], the
//!   settings it shares with the real-time bender).
//! - [`import`]: what every importer shares, on the model: a skeleton, limbs by name or by
//!   hand, cartoon tube art sized by the figure, the `toonbend/1` file written from them.
//! - [`bvh`]: motion capture read, its 3D kinematics, projected onto a plane, its floor
//!   levelled, and written as a rig through [`import`].
//! - [`spine`]: Spine 4.x skeletons read and posed as Spine composes its transforms, and
//!   written as a rig through [`import`] (the other way, with `render`: `export::spine`).
//! - [`realtime`]: the bends tick by tick, for engines.
//! - [`line_of_action`] and [`sbend`]: options beyond the paper (a spine curve, S- and C-bends),
//!   drawn through [`SolveOptions::sbend`] and [`SolveOptions::bend_torso`] (see
//!   [`solve::Shaping`]); with `render`, the line of action and speed lines as overlays.
//! - [`hose`]: rubber-hose limbs, a two-bone chain drawn as one curve of fixed length between
//!   its end joints (a bone's `"hose"` in the rig, or [`SolveOptions::hose`]), the motion bends
//!   shaping it; also in real time.
//! - With the `render` feature: `geom` (stroke geometry: the model's paths as kurbo Bezier
//!   paths, flattened and bent), `render` (one frame's composition for every painter, and the
//!   tiny-skia painter), `encode` (the one PNG encoder, and the frame sinks: a PNG directory,
//!   APNG, GIF with one palette per animation) and `export` (frames as SVG documents that
//!   overlay the PNG frames, as JSON geometry, or as one Lottie animation). `bench` holds what `toonbend bench` and the
//!   Criterion benches time.
//! - With the `figures` feature: `figure` (labels in a shipped font, the Figure 3, 8 and 9
//!   layouts, side-by-side frames), drawn into pixmaps for `encode`.
//!
//! ## Features
//! - `render` (default): stroke geometry, rasterizing, PNG, APNG and GIF encoding
//!   (tiny-skia, kurbo, png, gif).
//! - `figures` (default): the paper's figures, their labels and the Figure 8 plot (plotters,
//!   ab_glyph, a font crate); implies `render`.
//! - `cli` (default): the `toonbend` binary; implies `figures`.
//! - `schema` (default): `schemars` derives, for the published JSON Schema.
//!
//! With `default-features = false` the crate is the rig model, the format, the bend math, the
//! real-time bender and the importers, on `glam`, `serde`, `serde_json`,
//! `serde_path_to_error` and `thiserror` alone (`docs/embedding.md` shows how to check it):
//!
//! ```toml
//! toonbend = { version = "0.1", default-features = false }
//! ```
//!
//! ## Limitations
//! - Planar rigs only; bones bend in the rig's plane. A BVH capture is projected onto one
//!   plane: motion across it is lost (foreshortened bones are stretched instead).
//! - Only pairs hyperextend: a bone and its parent, never three bones as one.
//! - The paper's smoothing looks one frame ahead: in real time it costs a tick of latency.

#![forbid(unsafe_code)]

pub mod anim;
#[cfg(feature = "render")]
pub mod bench;
pub mod bend;
pub mod bvh;
#[cfg(feature = "render")]
pub mod encode;
#[cfg(feature = "render")]
pub mod export;
#[cfg(feature = "figures")]
pub mod figure;
pub mod format;
#[cfg(feature = "render")]
pub mod geom;
pub mod hose;
pub mod import;
pub mod line_of_action;
pub mod load;
pub mod pops;
pub mod realtime;
#[cfg(feature = "render")]
pub mod render;
pub mod rig2d;
pub mod sbend;
pub mod smoothing;
pub mod solve;
pub mod spine;
pub mod words;

pub use anim::{BonePose, Pose, sample, sample_into};
pub use bend::{BendKind, BendParams, BendSolution, BoneArc, BoneMotion, Curve};
pub use load::{Issue, LimitExceeded, Limits, Problem, RigError};
pub use realtime::{RealtimeBender, RealtimeOptions};
pub use rig2d::{BoneId, ClipId, MotionSpace, Rig};
pub use smoothing::Smoothing;
pub use solve::{BendStats, BendTuning, BoneDeform, BoneFrame, ClipBends, SolveMemoryError, SolveOptions};

/// The code of `docs/embedding.md`, compiled as doctests.
#[cfg(doctest)]
#[doc = include_str!("../docs/embedding.md")]
pub struct EmbeddingDocs;
