//! The bends of a whole clip: the frame rules, hyperextension, smoothing and manual overrides
//! of `docs/bend-math.md`, in its order: bends, then smoothing, then overrides.
//!
//! - [`options`](SolveOptions): what a caller changes, with [`BendTuning`] shared with the
//!   real-time bender;
//! - `frame_rule`: the bends of one frame, shared with [`RealtimeBender`](crate::RealtimeBender);
//! - `clip`: [`ClipBends::solve`], the whole clip (its smoothing is [`crate::smoothing`]'s);
//! - `deform`: how each bone's art is carried ([`BoneDeform`]);
//! - `hose`: rubber-hose chains laid over the arcs ([`HoseOptions`]);
//! - `shape`: shapes beyond the paper's arcs ([`Shaping`]);
//! - `stats`: how a bend behaves over a cycle ([`BendStats`]);
//! - `steady`: the steady smoothing of a clip and of a game loop, which acts before the frame
//!   rule and between a hinge's bones as well as on each series.

mod clip;
mod deform;
mod frame_rule;
mod hose;
mod memory;
mod options;
mod shape;
mod stats;
mod steady;

pub use clip::ClipBends;
pub use deform::{BoneDeform, deformers_into};
pub use frame_rule::{BoneFrame, PairBlend, hinge_is_hyperextended};
pub(crate) use frame_rule::{FrameSolver, into_motion_space};
pub use hose::{HoseChain, apply_hose, clip_sides, hinge_side, hose_chains, next_side};
pub use memory::SolveMemoryError;
pub use options::{BendTuning, FlopMode, HoseOptions, SolveOptions};
pub use shape::{
    SUPPORT_SOFTNESS, Shaping, apply_sbends, bend_torso, sbend_chains, torso_bends, turn_end_art,
};
pub use stats::BendStats;
pub(crate) use steady::SteadyTicker;
