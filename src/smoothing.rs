//! Smoothing of one bone's bends over time: the paper's rule, a Gaussian window, a spring and
//! the steady smoothing (its pieces in [`steady`]), each in its whole-clip form ([`Smoothing::smooth_clip`], what [`ClipBends::solve`] runs) and,
//! where it can do without the future, its causal step ([`Smoothing::causal`], what the
//! [`RealtimeBender`] runs).
//!
//! Every mode is one variant of [`Smoothing`], and its two forms sit together below. A new
//! mode is, all in this file:
//! - its variant, with its parameter;
//! - its whole-clip form, an arm of [`Smoothing::smooth_clip`];
//! - its causal step, an arm of [`Smoothing::causal`] with a state of its own in the private
//!   `CausalStep` (and its arms in [`CausalSmoother`]'s methods), or [`NotCausal`] there when
//!   it must see the future;
//! - its word, in [`Named::NAMES`], `FromStr` and `Display`.
//!
//! Every match on the variants (all but `FromStr`'s, which matches words) has no catch-all
//! arm, so the compiler names each place a new variant is missing from; the tests read every
//! word of `NAMES` back. For the rig file to name it too, the file form (`SmoothingFile` in
//! `format.rs`) and the loader's match (`load/skeleton.rs`) take its word.
//!
//! The steady smoothing is more than a filter on each bone's series: it also filters the end
//! joints' motion before the frame rule and fades each hinge into its pair, which the clip's
//! solve and the real-time bender run before its guard; its arms here are the guard alone.
//!
//! Depends on [`crate::words`] and [`crate::pops`] (themselves on [`crate::bend`] at most):
//! nothing above the math.
//!
//! [`ClipBends::solve`]: crate::ClipBends::solve
//! [`RealtimeBender`]: crate::RealtimeBender

pub mod steady;

pub use steady::Steady;

use crate::words::{Named, WordError};

/// How a bone's bends are smoothed over the frames of a clip, or from tick to tick.
///
/// The words (`FromStr`, `Display`) are those of the rig file's `smoothing` field, with an
/// optional parameter after a colon: `none`, `paper`, `gaussian` (sigma 1.5 frames),
/// `gaussian:SIGMA` (in frames), `spring` (a 40 ms half-life), `spring:HALF_LIFE_S` (in
/// seconds), `steady` (a motion window of sigma 2 frames), `steady:SIGMA` (in frames). A
/// parameter must be a number above 0.
///
/// ```
/// use toonbend::Smoothing;
///
/// assert_eq!("gaussian:2.5".parse(), Ok(Smoothing::Gaussian { sigma: 2.5 }));
/// assert_eq!("spring".parse(), Ok(Smoothing::SPRING));
/// assert_eq!(Smoothing::Spring { half_life: 0.1 }.to_string(), "spring:0.1");
/// assert!("gaussian:-1".parse::<Smoothing>().is_err());
/// assert_eq!("steady".parse(), Ok(Smoothing::STEADY));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Smoothing {
    /// The raw bends. Causal, no latency.
    None,
    /// The paper's rule (section 5.6): where a frame's bend and the next one's have opposite
    /// signs, the frame takes their sum. It looks one frame ahead, so in real time it runs one
    /// tick late. The test vectors and the figures that recreate the paper's use it.
    Paper,
    /// A Gaussian window over the frames (wrapping on looping clips). It looks `3 sigma`
    /// frames ahead, so it needs the whole clip: the real-time bender refuses it with
    /// [`NotCausal`].
    Gaussian {
        /// Standard deviation in frames.
        sigma: f32,
    },
    /// A critically damped spring following the raw bend. Causal, no latency.
    Spring {
        /// Seconds for the follower to close half the gap to a held target.
        half_life: f32,
    },
    /// Bends that do not pop ([`steady`]): the end joints' motion filtered before the frame
    /// rule, each hinge faded into its pair's arc, and every bend guarded against a jump or a
    /// snap through zero. Causal too, with no latency. The default.
    Steady(Steady),
}

impl Default for Smoothing {
    /// [`Smoothing::STEADY`]: the paper's own rule pops (see [`crate::pops`]), and is one
    /// word away, `paper`.
    fn default() -> Smoothing {
        Smoothing::STEADY
    }
}

impl Smoothing {
    /// The default Gaussian, the word `gaussian`: sigma 1.5 frames.
    pub const GAUSSIAN: Smoothing = Smoothing::Gaussian { sigma: 1.5 };
    /// The default spring, the word `spring`: a 40 ms half-life.
    pub const SPRING: Smoothing = Smoothing::Spring { half_life: 0.04 };
    /// The default steady smoothing, the word `steady`: a motion window of sigma 2 frames.
    pub const STEADY: Smoothing = Smoothing::Steady(Steady { sigma: 2.0 });

    /// Smooths one bone's bends over a whole clip into `out`. `fps` is the clip's, for the
    /// spring's time step.
    ///
    /// # Panics
    /// If `out` and `bends` differ in length.
    pub fn smooth_clip(self, bends: &[f32], looping: bool, fps: f32, out: &mut [f32]) {
        assert_eq!(bends.len(), out.len(), "smooth_clip: lengths differ");
        match self {
            Smoothing::None => out.copy_from_slice(bends),
            Smoothing::Paper => smooth_paper_into(bends, looping, out),
            Smoothing::Gaussian { sigma } => smooth_gaussian_into(bends, looping, sigma, out),
            Smoothing::Spring { half_life } => smooth_spring_into(bends, looping, half_life, fps, out),
            // On a finished series, its guard: the clip's solve runs the rest first.
            Smoothing::Steady(_) => steady::guard_clip(bends, looping, fps, out),
        }
    }

    /// The causal form, for one bone tick by tick; [`NotCausal`] for a mode that must see
    /// the future.
    ///
    /// # Errors
    /// For [`Smoothing::Gaussian`].
    pub fn causal(self) -> Result<CausalSmoother, NotCausal> {
        let step = match self {
            Smoothing::None => CausalStep::None,
            Smoothing::Paper => CausalStep::Paper { previous: 0.0 },
            Smoothing::Gaussian { .. } => return Err(NotCausal { smoothing: self }),
            Smoothing::Spring { half_life } => CausalStep::Spring(SpringFollower::new(half_life)),
            Smoothing::Steady(_) => CausalStep::Guard { previous: 0.0 },
        };
        Ok(CausalSmoother { step })
    }
}

impl Named for Smoothing {
    const WHAT: &'static str = "smoothing";
    const NAMES: &'static [&'static str] = &["none", "paper", "gaussian", "spring", "steady"];
}

impl std::str::FromStr for Smoothing {
    type Err = WordError;

    fn from_str(s: &str) -> Result<Smoothing, WordError> {
        let (word, parameter) = match s.split_once(':') {
            Some((word, p)) => (word, Some(p)),
            None => (s, None),
        };
        // A parameter is a finite number above 0.
        let number = |reason| {
            parameter
                .and_then(|p| p.parse::<f32>().ok())
                .filter(|v| v.is_finite() && *v > 0.0)
                .ok_or_else(|| WordError::bad_parameter::<Smoothing>(s, reason))
        };
        match (word, parameter) {
            ("none", None) => Ok(Smoothing::None),
            ("paper", None) => Ok(Smoothing::Paper),
            ("gaussian", None) => Ok(Smoothing::GAUSSIAN),
            ("gaussian", Some(_)) => Ok(Smoothing::Gaussian {
                sigma: number("sigma must be a number of frames above 0")?,
            }),
            ("spring", None) => Ok(Smoothing::SPRING),
            ("spring", Some(_)) => Ok(Smoothing::Spring {
                half_life: number("the half-life must be a number of seconds above 0")?,
            }),
            ("steady", None) => Ok(Smoothing::STEADY),
            ("steady", Some(_)) => Ok(Smoothing::Steady(Steady {
                sigma: number("sigma must be a number of frames above 0")?,
            })),
            ("none" | "paper", Some(_)) => {
                Err(WordError::bad_parameter::<Smoothing>(s, "takes no parameter"))
            }
            _ => Err(WordError::unknown::<Smoothing>(s)),
        }
    }
}

impl std::fmt::Display for Smoothing {
    /// The bare word for the defaults, the word and its parameter otherwise.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Smoothing::None => f.write_str("none"),
            Smoothing::Paper => f.write_str("paper"),
            s if s == Smoothing::GAUSSIAN => f.write_str("gaussian"),
            Smoothing::Gaussian { sigma } => write!(f, "gaussian:{sigma}"),
            s if s == Smoothing::SPRING => f.write_str("spring"),
            Smoothing::Spring { half_life } => write!(f, "spring:{half_life}"),
            s if s == Smoothing::STEADY => f.write_str("steady"),
            Smoothing::Steady(Steady { sigma }) => write!(f, "steady:{sigma}"),
        }
    }
}

/// A smoothing that looks ahead, asked to run tick by tick.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error(
    "{smoothing} smoothing looks at frames ahead, so it cannot run tick by tick; \
     use steady, spring, paper (one tick late) or none"
)]
pub struct NotCausal {
    /// The smoothing refused.
    pub smoothing: Smoothing,
}

/// One bone's smoothing tick by tick: the causal form of a [`Smoothing`], from
/// [`Smoothing::causal`].
///
/// Each tick hands it that tick's raw bend; what it returns belongs to the tick
/// [`latency`](CausalSmoother::latency) ticks before.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CausalSmoother {
    step: CausalStep,
}

/// The state each causal mode keeps between ticks.
#[derive(Clone, Copy, Debug, PartialEq)]
enum CausalStep {
    /// Nothing.
    None,
    /// The last tick's raw bend, paired with this tick's.
    Paper { previous: f32 },
    /// The follower.
    Spring(SpringFollower),
    /// The guard's last output.
    Guard { previous: f32 },
}

impl CausalSmoother {
    /// Ticks between a raw bend and the output it gives: 1 for the paper's rule, else 0.
    #[must_use]
    pub fn latency(&self) -> u32 {
        match self.step {
            CausalStep::None | CausalStep::Spring(_) | CausalStep::Guard { .. } => 0,
            CausalStep::Paper { .. } => 1,
        }
    }

    /// The first tick, or the first after a cut: nothing before it is known, and the raw bend
    /// is returned as it is. `dt` is the tick's length in seconds (0 when it has none).
    pub fn first_tick(&mut self, raw: f32, dt: f32) -> f32 {
        match &mut self.step {
            CausalStep::None => raw,
            CausalStep::Paper { previous } => {
                *previous = raw;
                raw
            }
            CausalStep::Spring(spring) => {
                spring.reset(raw);
                spring.step(raw, dt)
            }
            CausalStep::Guard { previous } => {
                *previous = raw;
                raw
            }
        }
    }

    /// A later tick, `dt` seconds after the last (0 when it has no length).
    pub fn tick(&mut self, raw: f32, dt: f32) -> f32 {
        match &mut self.step {
            CausalStep::None => raw,
            CausalStep::Paper { previous } => {
                let out = paper_pair(*previous, raw);
                *previous = raw;
                out
            }
            CausalStep::Spring(spring) => spring.step(raw, dt),
            CausalStep::Guard { previous } => {
                *previous = steady::guard_step(*previous, raw, dt);
                *previous
            }
        }
    }
}

// The paper's rule.

/// The paper's rule for one frame: its bend, summed with the next frame's where their signs
/// differ. A zero has no sign.
#[inline]
fn paper_pair(bend: f32, next: f32) -> f32 {
    if bend * next < 0.0 { bend + next } else { bend }
}

/// The paper's smoothing rule (section 5.6) over one bone's bends, written into `out`.
///
/// Where `bends[t]` and `bends[t + 1]` have opposite signs, frame `t` takes their sum (of the
/// unsmoothed values); elsewhere it keeps its value. A looping clip pairs its last frame with
/// its first; a clip that does not loop leaves its last frame as it is. A zero has no sign.
///
/// # Panics
/// If `out` and `bends` differ in length.
pub fn smooth_paper_into(bends: &[f32], looping: bool, out: &mut [f32]) {
    assert_eq!(bends.len(), out.len(), "smooth_paper_into: lengths differ");
    let n = bends.len();
    for t in 0..n {
        let next = if t + 1 < n {
            Some(bends[t + 1])
        } else if looping {
            Some(bends[0])
        } else {
            None
        };
        out[t] = next.map_or(bends[t], |next| paper_pair(bends[t], next));
    }
}

/// The paper's smoothing rule, returning a new vector; see [`smooth_paper_into`].
#[must_use]
pub fn smooth_paper(bends: &[f32], looping: bool) -> Vec<f32> {
    let mut out = vec![0.0; bends.len()];
    smooth_paper_into(bends, looping, &mut out);
    out
}

// The Gaussian.

/// A Gaussian window of `sigma` frames over one bone's bends, into `out`; a looping clip
/// wraps, and a clip that does not loop weighs only the frames it has. A sigma of 0 (or NaN)
/// has no window: the bends as they are.
///
/// # Panics
/// If `out` and `bends` differ in length.
pub fn smooth_gaussian_into(bends: &[f32], looping: bool, sigma: f32, out: &mut [f32]) {
    assert_eq!(bends.len(), out.len(), "smooth_gaussian_into: lengths differ");
    if sigma.is_nan() || sigma <= 0.0 {
        out.copy_from_slice(bends);
        return;
    }
    let n = bends.len();
    // A window wider than the clip is cut at its length: a bound on the work (and on `d * d`)
    // for any sigma; the smoothing's sigma of a few frames is far below it.
    let radius = ((3.0 * sigma).ceil() as i64).min(n as i64);
    for (t, slot) in out.iter_mut().enumerate() {
        let (mut sum, mut weight) = (0.0, 0.0);
        for d in -radius..=radius {
            let i = t as i64 + d;
            let i = if looping {
                i.rem_euclid(n as i64)
            } else if i < 0 || i >= n as i64 {
                continue;
            } else {
                i
            };
            // The frame itself weighs 1 (what the formula gives, unless `sigma * sigma`
            // underflows to 0 and it gives 0 / 0).
            let w = if d == 0 {
                1.0
            } else {
                (-(d * d) as f32 / (2.0 * sigma * sigma)).exp()
            };
            sum += w * bends[i as usize];
            weight += w;
        }
        *slot = sum / weight;
    }
}

// The spring.

/// A critically damped spring of `half_life` seconds following one bone's bends at `fps`,
/// into `out`. A looping clip runs one cycle first, so that the second starts warm; a clip
/// that does not loop starts at rest on its first bend.
///
/// # Panics
/// If `out` and `bends` differ in length.
pub fn smooth_spring_into(bends: &[f32], looping: bool, half_life: f32, fps: f32, out: &mut [f32]) {
    assert_eq!(bends.len(), out.len(), "smooth_spring_into: lengths differ");
    let mut spring = SpringFollower::new(half_life);
    let dt = 1.0 / fps;
    if looping {
        for &b in bends {
            spring.step(b, dt);
        }
    } else if let Some(&first) = bends.first() {
        spring.reset(first);
    }
    for (slot, &b) in out.iter_mut().zip(bends) {
        *slot = spring.step(b, dt);
    }
}

/// `omega * dt` past which a spring step lands on its target.
const SPRING_SETTLED: f32 = 60.0;

/// A critically damped spring that follows a target; causal, for real-time use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringFollower {
    omega: f32,
    value: f32,
    velocity: f32,
}

impl SpringFollower {
    /// A follower that closes half the gap to a still target in `half_life` seconds.
    #[must_use]
    pub fn new(half_life: f32) -> SpringFollower {
        // (1 + x) e^-x = 1/2 at x = 1.678...: the critically damped step response.
        SpringFollower {
            omega: 1.678_347 / half_life.max(1e-6),
            value: 0.0,
            velocity: 0.0,
        }
    }

    /// Jumps to `value` at rest.
    pub fn reset(&mut self, value: f32) {
        self.value = value;
        self.velocity = 0.0;
    }

    /// The current value.
    #[must_use]
    pub fn value(&self) -> f32 {
        self.value
    }

    /// Advances by `dt` seconds toward `target` (exact for a target held over the step).
    pub fn step(&mut self, target: f32, dt: f32) -> f32 {
        let x = self.value - target;
        let settling = self.omega * dt;
        if settling.is_nan() || settling > SPRING_SETTLED {
            // A step this long leaves e^-(omega dt) below 1e-26: the spring has settled. (The
            // formula below would multiply an overflowing `j * dt` by a zero.)
            self.value = target;
            self.velocity = 0.0;
            return self.value;
        }
        let e = (-self.omega * dt).exp();
        let j = self.velocity + self.omega * x;
        self.value = target + (x + j * dt) * e;
        self.velocity = (self.velocity - self.omega * j * dt) * e;
        self.value
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smoothing_sums_opposite_neighbours() {
        assert_eq!(smooth_paper(&[1.0, -3.0, -1.0], false), vec![-2.0, -3.0, -1.0]);
        assert_eq!(smooth_paper(&[1.0, 2.0, -1.0], true), vec![1.0, 1.0, 0.0]);
    }

    #[test]
    fn the_paper_step_is_the_clip_rule_one_tick_late() {
        let bends = [0.3, -0.5, -0.2, 0.0, 0.4, -0.1, 0.25];
        let clip = smooth_paper(&bends, false);
        let mut step = Smoothing::Paper.causal().unwrap();
        assert_eq!(step.latency(), 1);
        assert_eq!(step.first_tick(bends[0], 0.1), bends[0]);
        for t in 1..bends.len() {
            // Tick t gives frame t - 1, which needed frame t.
            assert_eq!(step.tick(bends[t], 0.1), clip[t - 1], "tick {t}");
        }
    }

    #[test]
    fn the_spring_step_is_the_clip_spring() {
        let bends = [0.3, -0.5, -0.2, 0.0, 0.4, -0.1, 0.25];
        let mut clip = [0.0; 7];
        Smoothing::SPRING.smooth_clip(&bends, false, 24.0, &mut clip);
        let mut step = Smoothing::SPRING.causal().unwrap();
        assert_eq!(step.latency(), 0);
        assert_eq!(step.first_tick(bends[0], 1.0 / 24.0), clip[0]);
        for t in 1..bends.len() {
            assert_eq!(step.tick(bends[t], 1.0 / 24.0), clip[t], "tick {t}");
        }
    }

    #[test]
    fn the_gaussian_has_no_causal_step() {
        let err = Smoothing::GAUSSIAN.causal().unwrap_err();
        assert_eq!(err.smoothing, Smoothing::GAUSSIAN);
        assert!(
            err.to_string()
                .starts_with("gaussian smoothing looks at frames ahead"),
            "{err}"
        );
    }

    #[test]
    fn spring_settles_on_a_held_target() {
        let mut s = SpringFollower::new(0.05);
        for _ in 0..200 {
            s.step(1.0, 1.0 / 60.0);
        }
        assert!((s.value() - 1.0).abs() < 1e-4);
    }

    #[test]
    fn spring_half_life_is_what_it_says() {
        let mut s = SpringFollower::new(0.1);
        s.step(1.0, 0.1);
        assert!((s.value() - 0.5).abs() < 1e-3, "{}", s.value());
    }

    #[test]
    fn gaussian_keeps_a_constant_and_wraps() {
        let mut out = [0.0; 5];
        Smoothing::GAUSSIAN.smooth_clip(&[2.0; 5], true, 24.0, &mut out);
        assert!(out.iter().all(|v| (v - 2.0).abs() < 1e-5));
        Smoothing::GAUSSIAN.smooth_clip(&[1.0, 0.0, 0.0, 0.0, 0.0], true, 24.0, &mut out);
        assert!((out[1] - out[4]).abs() < 1e-6, "wraps symmetrically: {out:?}");
    }

    #[test]
    fn a_gaussian_too_narrow_to_square_keeps_the_bends() {
        // 2 sigma^2 underflows to 0: the frame's own weight must not become 0 / 0.
        let mut out = [0.0; 3];
        smooth_gaussian_into(&[0.5, -0.25, 1.0], false, 1e-30, &mut out);
        assert_eq!(out, [0.5, -0.25, 1.0]);
    }

    #[test]
    fn words_read_back() {
        for s in [
            Smoothing::None,
            Smoothing::Paper,
            Smoothing::GAUSSIAN,
            Smoothing::Gaussian { sigma: 2.5 },
            Smoothing::SPRING,
            Smoothing::Spring { half_life: 0.125 },
            Smoothing::STEADY,
            Smoothing::Steady(Steady { sigma: 2.0 }),
        ] {
            assert_eq!(s.to_string().parse::<Smoothing>(), Ok(s), "{s}");
        }
        for &word in Smoothing::NAMES {
            assert_eq!(word.parse::<Smoothing>().unwrap().to_string(), word);
        }
        assert_eq!("gaussian:1.5".parse::<Smoothing>(), Ok(Smoothing::GAUSSIAN));
    }

    #[test]
    fn bad_words_and_parameters_are_refused_with_what_is_wanted() {
        let message = |s: &str| s.parse::<Smoothing>().unwrap_err().to_string();
        assert_eq!(
            message("smooth"),
            "unknown smoothing \"smooth\"; possible values: none, paper, gaussian, spring, steady"
        );
        assert_eq!(
            message("gaussian:0"),
            "smoothing \"gaussian:0\": sigma must be a number of frames above 0"
        );
        for bad in [
            "gaussian:",
            "gaussian:-1",
            "gaussian:inf",
            "gaussian:NaN",
            "gaussian:x",
        ] {
            assert!(message(bad).contains("sigma must be"), "{bad}");
        }
        assert_eq!(
            message("spring:0"),
            "smoothing \"spring:0\": the half-life must be a number of seconds above 0"
        );
        assert_eq!(message("paper:2"), "smoothing \"paper:2\": takes no parameter");
        assert!(message("Gaussian").starts_with("unknown smoothing"));
    }
}
