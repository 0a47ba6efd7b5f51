//! A clip played through a [`RealtimeBender`] as a game would play it, at an uneven tick: what
//! its bends did. For measuring a bender (the pops tests, the README's pops table).

use crate::anim::{Pose, sample_into};
use crate::pops::PopCounter;
use crate::rig2d::{ClipId, Rig};

use super::bender::RealtimeBender;

/// The seconds between the ticks of a game loop at `hz`, each given or taken up to half a
/// tick, from a small deterministic generator: the same uneven clock on every run.
#[derive(Clone, Debug)]
pub struct JitteredTicks {
    hz: f32,
    seed: u32,
}

impl JitteredTicks {
    /// A clock of `hz` ticks a second on average, its jitter drawn from `seed`.
    #[must_use]
    pub fn new(hz: f32, seed: u32) -> JitteredTicks {
        JitteredTicks { hz, seed }
    }
}

impl Iterator for JitteredTicks {
    type Item = f32;

    fn next(&mut self) -> Option<f32> {
        self.seed = self.seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        Some((0.5 + (self.seed >> 8) as f32 / (1u32 << 24) as f32) / self.hz)
    }
}

/// What a bender's bends did over a [`play`].
#[derive(Clone, Debug, PartialEq)]
pub struct Playback {
    /// One counter per bendable bone, in the bender's order: its pops and its fastest change.
    pub counters: Vec<PopCounter>,
    /// Mean |bend| over the bones and ticks, radians.
    pub mean_abs: f32,
    /// Ticks played.
    pub ticks: usize,
}

impl Playback {
    /// Pops over every bone.
    #[must_use]
    pub fn pops(&self) -> usize {
        self.counters.iter().map(|c| c.pops).sum()
    }
}

/// Plays `clip` of `rig` through `bender` for `seconds`, the ticks `dt` apart as `ticks` gives
/// them (a looping clip runs on into its later cycles).
pub fn play(
    bender: &mut RealtimeBender,
    rig: &Rig,
    clip: ClipId,
    seconds: f32,
    ticks: impl IntoIterator<Item = f32>,
) -> Playback {
    let mut counters = vec![PopCounter::default(); bender.bones().len()];
    let (mut pose, mut time, mut sum, mut played) = (Pose::default(), 0.0f32, 0.0f32, 0);
    for dt in ticks {
        if time >= seconds {
            break;
        }
        time += dt;
        sample_into(rig, Some(clip), time * rig.fps(), &mut pose);
        for (counter, cell) in counters.iter_mut().zip(bender.update(&pose, dt)) {
            counter.push(cell.bend, dt);
            sum += cell.bend.abs();
        }
        played += 1;
    }
    let cells = (played * counters.len()).max(1) as f32;
    Playback {
        counters,
        mean_abs: sum / cells,
        ticks: played,
    }
}
