//! What a caller changes about a solve: the bend settings that a clip's solve and the
//! real-time bender share ([`BendTuning`]), and the options of a clip's solve
//! ([`SolveOptions`]).

use crate::bend::{BendParams, Curve};
use crate::rig2d::{BoneBend, MotionSpace, Overshoot, Rig};
use crate::smoothing::Smoothing;

/// Replacements for the rig's bend settings, the same for a clip's solve
/// ([`SolveOptions::tuning`]) and for the real-time bender
/// ([`RealtimeOptions::tuning`](crate::RealtimeOptions::tuning)). `Default` keeps the rig's.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BendTuning {
    /// Replaces every bone's `b_max` (radians); `Some(0.0)` draws the animation straight.
    pub b_max: Option<f32>,
    /// Replaces every bone's `v_max` (rig units per second).
    pub v_max: Option<f32>,
    /// Replaces the rig's interpolation curve.
    pub curve: Option<Curve>,
    /// Replaces the rig's motion space.
    pub motion_space: Option<MotionSpace>,
    /// Blends a hinge into its hyperextended pair over this many radians before the limit,
    /// instead of the paper's hard switch at the limit. `None`: the paper's switch. The steady
    /// smoothing fades every hinge into its pair by its own rule and does not read this.
    pub hyper_blend: Option<f32>,
}

impl BendTuning {
    /// The curve: this one's, or the rig's.
    #[must_use]
    pub fn curve_of(&self, rig: &Rig) -> Curve {
        self.curve.unwrap_or(rig.global_bend().curve)
    }

    /// The motion space: this one's, or the rig's.
    #[must_use]
    pub fn motion_space_of(&self, rig: &Rig) -> MotionSpace {
        self.motion_space.unwrap_or(rig.global_bend().motion_space)
    }

    /// The parameters of one bendable bone of `rig`, with its settings `bone`, at the rig's
    /// frame rate.
    #[must_use]
    pub fn params(&self, rig: &Rig, bone: &BoneBend) -> BendParams {
        BendParams {
            b_max: self.b_max.unwrap_or(bone.b_max),
            v_max: self.v_max.unwrap_or(bone.v_max),
            alpha: bone.alpha,
            child_bias: bone.child_bias,
            front: bone.front,
            fps: rig.fps(),
            curve: self.curve_of(rig),
        }
    }
}

/// Choices that change a clip's solve from the rig's own settings. `Default` keeps the rig's,
/// and turns the art at the ends of bent limbs with them ([`SolveOptions::follow_ends`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveOptions {
    /// The bend settings replaced (`b_max`, `v_max`, the curve, the motion space, the
    /// hyperextension blend).
    pub tuning: BendTuning,
    /// Replaces the rig's smoothing.
    pub smoothing: Option<Smoothing>,
    /// Measure motion from the previous frame (`t-1 -> t`) on every frame, as a game must.
    pub causal: bool,
    /// Every bend 0: the same animation, unbent.
    pub straight: bool,
    /// Draws each limb chain (a bendable bone whose child bends) as one S- or C-shaped curve
    /// with one tangent at the middle joint, shaped by the bones' bends (see
    /// [`Shaping`](super::Shaping)). Changes what is drawn, not the bends. `false`: the
    /// paper's one arc per bone.
    pub sbend: bool,
    /// Bends the spine's bones (all but the top one) along the line of action of each frame
    /// (see [`bend_torso`](super::bend_torso)). `false`: the spine drawn rigid, as in the
    /// paper.
    pub bend_torso: bool,
    /// Turns the rigid art at the end of each bent limb (a hand, a shoe) by the limb's end
    /// tangent, about the joint (see [`turn_end_art`](super::turn_end_art)): the default, so
    /// that a wrist or an ankle has no corner at a large bend. `false`: the art is carried
    /// rigidly by its bone, as in the paper.
    pub follow_ends: bool,
    /// Rubber hoses: the rig's hose settings replaced, or every limb chain made a hose
    /// (see [`HoseOptions`]). `Default`: the rig's hoses (none for most rigs).
    pub hose: HoseOptions,
}

impl Default for SolveOptions {
    fn default() -> SolveOptions {
        SolveOptions {
            tuning: BendTuning::default(),
            smoothing: None,
            causal: false,
            straight: false,
            sbend: false,
            bend_torso: false,
            follow_ends: true,
            hose: HoseOptions::default(),
        }
    }
}

/// How a flop is chosen from the command line (a keyed flop comes from the rig file).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FlopMode {
    /// The skeleton's middle joint's side on every frame.
    Hinge,
    /// The same, turned through straight over the hose's flop frames when it changes.
    Auto,
}

// The words of `--flop`.
crate::words::words!(FlopMode, "flop", { Hinge => "hinge", Auto => "auto" });

/// Replacements for the rig's hose settings, for every hose of a solve. `Default` keeps the
/// rig's hoses as they are (none, for a rig without).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HoseOptions {
    /// Every two-bone limb chain is a hose, with the rig's settings where it has them and
    /// the defaults elsewhere.
    pub all: bool,
    /// No chain is a hose, whatever the rig says.
    pub off: bool,
    /// Replaces the hoses' roundness.
    pub roundness: Option<f32>,
    /// Replaces the hoses' length: `Some(None)` is the sum of the bones' lengths.
    pub length: Option<Option<f32>>,
    /// Replaces the hoses' realism.
    pub realism: Option<f32>,
    /// Replaces what the hoses do past their length.
    pub overshoot: Option<Overshoot>,
    /// Replaces the hoses' flop.
    pub flop: Option<FlopMode>,
    /// Replaces the frames an automatic flop takes.
    pub flop_frames: Option<f32>,
}

impl HoseOptions {
    /// The rig's hoses as they are: [`HoseOptions::default`], as a constant.
    pub const RIGS: HoseOptions = HoseOptions {
        all: false,
        off: false,
        roundness: None,
        length: None,
        realism: None,
        overshoot: None,
        flop: None,
        flop_frames: None,
    };
}
