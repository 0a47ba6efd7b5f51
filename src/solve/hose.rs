//! Rubber-hose chains on a frame: which two-bone chains are hoses (the rig's, or every chain
//! with [`HoseOptions::all`]), which side each bends to, and the hose laid on their deformers
//! over the paper's arcs (whose motion turns it keeps; see [`crate::hose`]).

use crate::anim::Pose;
use crate::bend::BoneArc;
use crate::hose::{HoseCurve, HoseInput, HoseSpan};
use crate::rig2d::{BoneId, ClipId, Flop, Hose, Rig};

use super::deform::BoneDeform;
use super::options::{FlopMode, HoseOptions};
use super::shape::sbend_chains;

/// One hose: the chain's two bones and its settings with the options applied.
#[derive(Clone, Debug, PartialEq)]
pub struct HoseChain {
    /// The chain's first bone (its start is the hose's root).
    pub upper: BoneId,
    /// The chain's second bone (its end is the hose's end).
    pub lower: BoneId,
    /// The settings.
    pub hose: Hose,
}

/// The hoses of `rig` with `options`, parents first.
#[must_use]
pub fn hose_chains(rig: &Rig, options: &HoseOptions) -> Vec<HoseChain> {
    if options.off {
        return Vec::new();
    }
    sbend_chains(rig)
        .into_iter()
        .filter_map(|(upper, lower)| {
            let own = rig.bone(upper).hose().cloned();
            let mut hose = match own {
                Some(h) => h,
                None if options.all => Hose::default(),
                None => return None,
            };
            let s = &mut hose.settings;
            s.roundness = options.roundness.unwrap_or(s.roundness);
            s.length = options.length.unwrap_or(s.length);
            s.realism = options.realism.unwrap_or(s.realism);
            s.overshoot = options.overshoot.unwrap_or(s.overshoot);
            match options.flop {
                Some(FlopMode::Hinge) => hose.flop = Flop::Hinge,
                Some(FlopMode::Auto) => hose.flop = Flop::Auto,
                None => {}
            }
            hose.flop_frames = options.flop_frames.unwrap_or(hose.flop_frames);
            Some(HoseChain { upper, lower, hose })
        })
        .collect()
}

/// A middle joint closer to the line between the chain's ends than this fraction of the
/// chain's length is on no side: the limb is straight.
const STRAIGHT: f32 = 1e-3;

/// The side of the line from the chain's root joint to its end joint that the skeleton's
/// middle joint is on: +1 left, -1 right, 0 on the line.
#[must_use]
pub fn hinge_side(pose: &Pose, chain: &HoseChain) -> f32 {
    let (a, b) = (pose.bone(chain.upper), pose.bone(chain.lower));
    let reach = a.length() + b.length();
    let cross = (b.end - a.start).perp_dot(a.end - a.start);
    if reach <= 0.0 || cross.abs() <= STRAIGHT * reach * reach {
        0.0
    } else {
        cross.signum()
    }
}

/// The hose's side on a frame from its previous side (`None` on the first frame): the
/// hinge's side, a keyed flop times it, or an automatic flop moving toward it by at most
/// `2 / flop_frames` per frame (`steps` frames since the previous side, which may be a
/// fraction for a game's tick).
#[must_use]
pub fn next_side(
    chain: &HoseChain,
    pose: &Pose,
    keyed_at: Option<(f32, f32, bool)>,
    previous: Option<f32>,
    steps: f32,
) -> f32 {
    let hinge = hinge_side(pose, chain);
    let fallback = previous.map_or(1.0, f32::signum);
    let target = if hinge == 0.0 { fallback } else { hinge };
    match &chain.hose.flop {
        Flop::Hinge => target,
        Flop::Keyed(keys) => {
            let k = keyed_at
                .and_then(|(frame, frames, looping)| crate::anim::evaluate(keys, frame, frames, looping))
                .unwrap_or(1.0);
            k * target
        }
        Flop::Auto => {
            let Some(p) = previous else { return target };
            let step = 2.0 / chain.hose.flop_frames.max(1.0) * steps.max(0.0);
            p + (target - p).clamp(-step, step)
        }
    }
}

/// Each hose's side on every frame of `clip` (frames x hoses, row by row). A looping clip
/// is run through once first, so that its first frame follows its last.
#[must_use]
pub fn clip_sides(rig: &Rig, clip: ClipId, chains: &[HoseChain]) -> Vec<f32> {
    if chains.is_empty() {
        return Vec::new();
    }
    let c = rig.clip(clip);
    let (frames, looping) = (c.frames() as usize, c.looping());
    let mut sides = vec![0.0f32; frames * chains.len()];
    let mut previous: Vec<Option<f32>> = vec![None; chains.len()];
    let mut pose = Pose::default();
    let passes = if looping { 2 } else { 1 };
    for pass in 0..passes {
        for t in 0..frames {
            crate::anim::sample_into(rig, Some(clip), t as f32, &mut pose);
            for (k, chain) in chains.iter().enumerate() {
                let keyed = Some((t as f32, frames as f32, looping));
                let s = next_side(chain, &pose, keyed, previous[k], 1.0);
                previous[k] = Some(s);
                if pass + 1 == passes {
                    sides[t * chains.len() + k] = s;
                }
            }
        }
    }
    sides
}

/// The signed turn of an arc from its start to its end (counter-clockwise positive).
fn arc_turn(arc: &BoneArc) -> f32 {
    let a = arc.frame(0.0, 0.0).tangent;
    let b = arc.frame(arc.length(), 0.0).tangent;
    a.angle_to(b)
}

/// Lays `chain`'s hose on its bones' deformers for one frame, bulging to `side`, with each
/// bone's motion turn read off the arc it already has (the paper's bend, or none).
pub fn apply_hose(rig: &Rig, pose: &Pose, chain: &HoseChain, side: f32, out: &mut [BoneDeform]) {
    let (l1, l2) = (rig.bone(chain.upper).length(), rig.bone(chain.lower).length());
    let setup = l1 + l2;
    if setup <= 0.0 {
        return;
    }
    let length = chain.hose.settings.length.unwrap_or(setup);
    let rate = length / setup;
    let (upper, lower) = (&out[chain.upper.index()], &out[chain.lower.index()]);
    let motion = if upper.arc == lower.arc {
        // A hyperextended pair: one arc over both bones.
        let t = arc_turn(&upper.arc);
        [0.5 * t, 0.5 * t]
    } else {
        [arc_turn(&upper.arc), arc_turn(&lower.arc)]
    };
    let input = HoseInput {
        halves: [l1 * rate, l2 * rate],
        settings: chain.hose.settings,
        motion: motion.map(|m| if m.is_finite() { m } else { 0.0 }),
    };
    let root = pose.bone(chain.upper).start;
    let end = pose.bone(chain.lower).end;
    let curve = HoseCurve::new(root, end, side, &input);
    let front = |b: BoneId| rig.bone(b).bend().map_or(1.0, |s| s.front);
    out[chain.upper.index()].hose = Some(HoseSpan {
        curve,
        start: 0.0,
        rate,
        front: front(chain.upper),
    });
    out[chain.lower.index()].hose = Some(HoseSpan {
        curve,
        start: l1 * rate,
        rate,
        front: front(chain.lower),
    });
}
