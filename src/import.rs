//! What every importer shares, whatever it reads (BVH motion capture today, a Spine skeleton
//! or another 2D rig tomorrow): a [`Skeleton`] in the rig's terms, clips of per-bone keys
//! ([`ClipKeys`]), the legs and arms found by their bones' names or given by hand
//! ([`Limbs`]), cartoon tube art sized by the figure ([`tube_art`]), and the `toonbend/1`
//! file written from all of it ([`RigDraft`]). It sits on the model (the file form and the
//! loader's limits) and needs no renderer.
//!
//! An importer builds the skeleton and the keys from its own source, then:
//!
//! ```
//! use glam::Vec2;
//! use toonbend::import::{
//!     BoneLook, ClipKeys, Layer, Limbs, RigDraft, Role, Skeleton, SkeletonBone, front_toward,
//!     linear_key, tube_art,
//! };
//!
//! // A hip and one leg hanging down, named as many rigs name them.
//! let mut skeleton = Skeleton::default();
//! for (name, parent, rotation, length) in
//!     [("hips", None, 0.0, 5.0), ("thigh_l", Some(0), -90.0, 40.0), ("shin_l", Some(1), 0.0, 40.0)]
//! {
//!     let offset = match parent {
//!         Some(p) if p > 0 => Vec2::new(40.0, 0.0), // at the parent's end
//!         Some(_) => Vec2::ZERO,                     // at the root's start
//!         None => Vec2::new(0.0, 90.0),
//!     };
//!     skeleton.push(SkeletonBone { name: name.into(), reads_as: None, parent, offset, rotation, length });
//! }
//! // Limbs by name (or `Limbs::given(&skeleton, &["leg:thigh_l,shin_l".parse()?])`).
//! let limbs = Limbs::by_name(&skeleton);
//! let mut bends = Vec::new();
//! for pair in limbs.pairs() {
//!     for (_, bone) in pair.bones() {
//!         // The leg hangs down (-y): its front normal then faces +x.
//!         bends.push((bone, pair.bend(&skeleton, bone, front_toward(Vec2::NEG_Y, 1.0))));
//!     }
//! }
//! // The art: roles and sides from the names, every side drawn near.
//! let looks: Vec<BoneLook> = Role::all(&skeleton, &limbs)
//!     .into_iter()
//!     .map(|(role, side)| BoneLook { role, layer: Layer::of(side, None), toward: None })
//!     .collect();
//! let strokes = tube_art(&skeleton, &looks, 90.0);
//! // A swing of the thigh.
//! let swing = toonbend::format::BoneTimelinesFile {
//!     rotate: vec![linear_key(0, -20.0), linear_key(12, 20.0)],
//!     ..Default::default()
//! };
//! let draft = RigDraft {
//!     name: Some("leg".into()),
//!     fps: 24.0,
//!     skeleton,
//!     bends,
//!     v_max: 90.0,
//!     strokes,
//!     clips: vec![ClipKeys { name: "swing".into(), frames: 13, looping: false, bones: vec![(1, swing)] }],
//!     ground: None,
//! };
//! let text = toonbend::import::file_text(&draft.into_file());
//! let rig = toonbend::Rig::from_json(&text)?;
//! assert_eq!(rig.bendable_bones().count(), 2);
//! assert!(rig.strokes().iter().any(|s| s.name() == "thigh_l"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod art;
mod limbs;
mod looks;
mod names;
mod skeleton;
mod write;

pub use art::{sole_below_joint, tube_art};
pub use limbs::{HINGE_LIMIT_DEG, LimbError, LimbKind, LimbPair, LimbSpec, Limbs, front_toward};
pub use looks::{BoneLook, Layer, Role, sides};
pub use names::{Limb, Side, limb_of, side_of_name};
pub use skeleton::{Skeleton, SkeletonBone};
pub use write::{ClipKeys, RigDraft, file_text, linear_key};
