//! Bends in a game loop: one [`RealtimeBender`] per character, fed the pose of every tick.
//!
//! A game cannot look at the next frame, so the bender measures each end joint's motion from
//! the previous tick (`j2(t) - j2(t-1)`, the causal mode of [`ClipBends`]) and turns it into a
//! speed with the tick's own `dt`, which may change from tick to tick. Every rule of one frame
//! (the child skew, hyperextended pairs, the curve, `b_max` and `v_max`) is the one
//! [`ClipBends::solve`] uses; only the smoothing differs, since it may not wait for the future:
//! each [`Smoothing`] runs in its causal form, the paper's rule one tick late, and the
//! Gaussian, which looks ahead, is refused ([`RealtimeBender::try_new`]). The default, the
//! steady smoothing, filters each end joint's velocity with a lag of about one frame of the
//! rig's rate, fades each hinge into its pair over a few ticks and guards every bend, each
//! step scaled by the tick's own `dt`: its bends do not pop at any tick rate.
//!
//! After the first tick the bender allocates nothing: it keeps its buffers, sized for the rig.
//!
//! - `bender`: [`RealtimeBender`] and its options;
//! - `playback`: a clip played through a bender at a game's uneven clock, for measuring it
//!   ([`play`]).
//!
//! [`ClipBends`]: crate::solve::ClipBends
//! [`ClipBends::solve`]: crate::solve::ClipBends::solve
//! [`Smoothing`]: crate::Smoothing

mod bender;
mod playback;

pub use bender::{RealtimeBender, RealtimeOptions};
pub use playback::{JitteredTicks, Playback, play};
