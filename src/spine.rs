//! Spine 4.x skeletons: the JSON read as Esoteric publishes the format, posed as Spine's
//! transforms compose, and imported as a `toonbend/1` rig (see [`import()`]) through what every
//! importer shares ([`crate::import`]: limbs by name or by hand, the tube art, the file form).
//!
//! Lean: this module needs `glam`, `serde` and `serde_json` alone. The other direction, a
//! rig's bent animation written as a skeleton Spine runtimes play, is an output
//! (`export::spine`, with the `render` feature).
//!
//! ```
//! use toonbend::spine::{SpineImportOptions, import, read_skeleton};
//!
//! let skeleton = read_skeleton(r#"{
//!   "skeleton": { "spine": "4.2.40" },
//!   "bones": [
//!     { "name": "root" },
//!     { "name": "upper_arm_l", "parent": "root", "rotation": -90, "length": 30 },
//!     { "name": "forearm_l", "parent": "upper_arm_l", "x": 30, "length": 28 }
//!   ],
//!   "animations": { "wave": { "bones": { "forearm_l": { "rotate": [
//!     { "time": 0, "curve": [0.25, 0, 0.75, 40] }, { "time": 1, "value": 40 } ] } } } }
//! }"#)?;
//! let imported = import(&skeleton, &SpineImportOptions::default())?;
//! let rig = toonbend::Rig::from_json(&imported.to_json())?;
//! assert_eq!(imported.report.clips, vec![("wave".to_string(), 30, false)]);
//! assert_eq!(rig.bendable_bones().count(), 2);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod error;
mod import;
mod pose;
mod read;
mod skeleton;
mod timeline;

pub use error::SpineError;
pub use import::{Constraints, DEFAULT_FPS, SpineImportOptions, SpineImportReport, SpineImported, import};
pub use pose::{At, World, pose_into};
pub use read::read_skeleton;
pub use skeleton::{
    BoneTimelines, CHANNELS, ChannelKind, Constraint, ConstraintKind, Inherit, Local, SpineAnimation,
    SpineBone, SpineSkeleton, SpineSlot,
};
pub use timeline::{Channel, Curve, Key};
