//! Biovision Hierarchy (BVH) motion capture: the parser, 3D forward kinematics, and the import
//! that projects a capture onto a plane, levels its floor and writes a `toonbend/1` rig (see
//! [`import()`]) through what every importer shares ([`crate::import`]: limbs by name, the
//! tube art, the file form).
//!
//! Lean: this module needs `glam` alone (and `serde` for the rig it writes).
//!
//! ```
//! use toonbend::bvh::Bvh;
//!
//! let bvh = Bvh::parse("HIERARCHY\nROOT hip\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n \
//!     End Site\n {\n  OFFSET 0 -10 0\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.5\n0 10 0\n0 10 4\n")?;
//! assert_eq!(bvh.joints().len(), 2);
//! let mut at = Vec::new();
//! bvh.positions_at(0.25, &mut at);
//! assert_eq!(at[1], glam::Vec3::new(0.0, 0.0, 2.0));
//! # Ok::<(), toonbend::bvh::BvhError>(())
//! ```

mod capture;
mod floor;
mod import;
mod looks;
mod options;
mod parse;
mod project;
mod segments;

/// The limb names a BVH import reads and reports (see [`crate::import`]).
pub use crate::import::{Limb, Side, limb_of};
pub use capture::{Bvh, BvhError, BvhProblem, Channel, Joint, JointPose};
pub use import::{CLIP_NAME, ImportReport, Imported, import};
pub use options::{ImportError, ImportOptions, Plane};
