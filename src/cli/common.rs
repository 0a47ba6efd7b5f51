//! What the subcommands share: reading a rig with the file named in errors, choosing a clip,
//! and the bend flags.

use std::path::{Path, PathBuf};
use toonbend::{BendTuning, ClipId, Curve, MotionSpace, Rig, Smoothing, SolveOptions};

use super::fault::bad_input;
use super::hose_flags::HoseFlags;
use super::input;
use super::words::words;

/// The built-in example character, embedded so that it works from any directory.
pub const BUILTIN_WALKER: &str = include_str!("../../examples/walk_cycle/walker.json");
/// The name that selects it on the command line.
pub const BUILTIN_WALKER_NAME: &str = "builtin:walker";

/// Whether `path` names the built-in walker rather than a file.
pub fn is_builtin(path: &Path) -> bool {
    path.as_os_str() == BUILTIN_WALKER_NAME
}

/// The bytes of the rig `path` names: the built-in walker's, or the file's through the one
/// reader.
pub fn rig_bytes(path: &Path) -> anyhow::Result<Vec<u8>> {
    if is_builtin(path) {
        Ok(BUILTIN_WALKER.as_bytes().to_vec())
    } else {
        input::read_file(path, "a toonbend/1 JSON file")
    }
}

/// Reads and validates a rig; errors name the file, and each line of a list of problems
/// starts with it.
pub fn load_rig(path: &Path) -> anyhow::Result<Rig> {
    rig_from_bytes(path, &rig_bytes(path)?)
}

/// A rig from the bytes of the file at `path` (already read), with the errors of
/// [`load_rig`].
pub fn rig_from_bytes(path: &Path, bytes: &[u8]) -> anyhow::Result<Rig> {
    Rig::from_slice(bytes, &input::limits()).map_err(|e| {
        let mut message = e.in_file(&path.display().to_string());
        if let toonbend::RigError::Limit(l) = &e
            && !l.file_may_raise
            && !l.ceiling
            && !matches!(l.limit, "max_file_bytes" | "max_json_depth")
        {
            message.push_str(&format!(
                " without --allow-file-limits (with it, \"limits\": {{\"{}\": N}} in the file raises it)",
                l.limit
            ));
        }
        bad_input(message)
    })
}

/// Solves `clip` of `rig` (read from `file`), a failure to reserve its memory refused as bad
/// input naming the file and its limits.
pub fn solve(
    rig: &Rig,
    file: &Path,
    clip: ClipId,
    options: &SolveOptions,
) -> anyhow::Result<toonbend::ClipBends> {
    toonbend::ClipBends::try_solve(rig, clip, options)
        .map_err(|e| bad_input(format!("{}: {e}", file.display())))
}

/// The clip named, or the rig's first.
pub fn choose_clip(rig: &Rig, name: Option<&str>, file: &Path) -> anyhow::Result<ClipId> {
    match name {
        Some(n) => rig.clip_id(n).ok_or_else(|| {
            let known: Vec<&str> = rig.clips().iter().map(|c| c.name()).collect();
            let hint = toonbend::load::nearest(n, known.iter().copied())
                .map_or(String::new(), |k| format!(" (did you mean \"{k}\"?)"));
            bad_input(format!(
                "--clip: unknown clip \"{n}\"{hint}; {} has {}",
                file.display(),
                if known.is_empty() {
                    "no clips".to_string()
                } else {
                    format!("clips {}", known.join(", "))
                }
            ))
        }),
        None => rig
            .default_clip()
            .ok_or_else(|| bad_input(format!("{}: the rig has no clips", file.display()))),
    }
}

/// The bend flags shared by every command that solves.
#[derive(Debug, Clone, clap::Args)]
pub struct BendFlags {
    /// Largest bend in degrees, for every bone (0 draws the animation straight).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub b_max: Option<f32>,
    /// Full-bend speed in rig units per second, for every bone.
    #[arg(long, value_name = "V", allow_negative_numbers = true)]
    pub v_max: Option<f32>,
    /// Where motion is measured: `world` (default), or `root` (as on a treadmill).
    #[arg(long, value_name = "SPACE", value_parser = words::<MotionSpace>())]
    pub motion_space: Option<MotionSpace>,
    /// Measure motion from the previous frame, as a game must.
    #[arg(long)]
    pub causal: bool,
    /// Smoothing over frames (default: the rig's, normally `steady`): `steady` (bends that do
    /// not pop; `steady:SIGMA` sets its motion window in frames), `paper` (the paper's exact
    /// rule), `none`, `gaussian` (sigma 1.5 frames) or `gaussian:SIGMA` (in frames), `spring`
    /// (a 40 ms half-life) or `spring:HALF_LIFE_S` (in seconds).
    #[arg(long, value_parser = words::<Smoothing>())]
    pub smoothing: Option<Smoothing>,
    /// The interpolation curve: `paper` (default), `sin2`, `smoothstep`, or `table:FILE` (samples
    /// from 0 to 1 over the first half lobe, theta 0 to 45 degrees, as numbers separated by
    /// commas or white space; the first must be 0).
    #[arg(long, value_name = "CURVE")]
    pub curve: Option<CurveFlag>,
    /// Blend a hinge into its hyperextended pair over DEG degrees before its limit, instead of
    /// the paper's hard switch at the limit (with `--smoothing paper`, `none`, `gaussian` or
    /// `spring`: the default `steady` fades every hinge by its own rule).
    #[arg(long, value_name = "DEG")]
    pub hyper_blend: Option<f32>,
    /// Draw each limb (thigh and shin, upper arm and forearm) as one S- or C-shaped curve
    /// with one tangent at the knee or elbow (beyond the paper; changes the drawing, not the
    /// bends).
    #[arg(long)]
    pub sbend: bool,
    /// Bend the torso along the line of action of each frame (beyond the paper; changes the
    /// drawing, not the limbs' bends).
    #[arg(long)]
    pub bend_torso: bool,
    /// The rigid art at the end of a bent limb (a hand, a shoe): `follow` (the default) turns
    /// it about the wrist or ankle by the limb's end tangent, `rigid` carries it by its bone,
    /// as the paper does.
    #[arg(long, value_name = "MODE", default_value = "follow")]
    pub end_art: EndArt,
    #[command(flatten)]
    pub hose: HoseFlags,
}

/// `--end-art`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum EndArt {
    /// Turned by the bent limb's end tangent.
    Follow,
    /// Carried by its bone.
    Rigid,
}

/// `--curve`: a curve by its word, or `table:FILE`, a table read from a file once the flags
/// are checked (the file is the command line's business, not the model's).
#[derive(Debug, Clone)]
pub enum CurveFlag {
    /// A curve by its word.
    Named(Curve),
    /// A table read from a file.
    Table(PathBuf),
}

impl std::str::FromStr for CurveFlag {
    type Err = String;

    fn from_str(s: &str) -> Result<CurveFlag, String> {
        match s.strip_prefix("table:") {
            Some("") => Err("table:FILE needs a file name".into()),
            Some(file) => Ok(CurveFlag::Table(file.into())),
            None => s
                .parse()
                .map(CurveFlag::Named)
                .map_err(|e| format!("{e}, or table:FILE")),
        }
    }
}

impl CurveFlag {
    /// The curve, reading a table file if one is named.
    pub fn curve(&self) -> anyhow::Result<Curve> {
        match self {
            CurveFlag::Named(c) => Ok(*c),
            CurveFlag::Table(path) => {
                let shown = path.display();
                let text = input::read_text(path, "a curve table (numbers from 0 to 1)")?;
                let mut samples = Vec::new();
                for (i, word) in text
                    .split(|c: char| c == ',' || c.is_whitespace())
                    .filter(|w| !w.is_empty())
                    .enumerate()
                {
                    let v: f32 = word
                        .parse()
                        .map_err(|_| bad_input(format!("{shown}: sample {i} \"{word}\" is not a number")))?;
                    samples.push(v);
                }
                toonbend::bend::CurveTable::new(&samples)
                    .map(Curve::Table)
                    .map_err(|e| bad_input(format!("{shown}: {e}")))
            }
        }
    }
}

impl BendFlags {
    /// The bend settings these flags replace, checked (a curve table is read here).
    pub fn tuning(&self) -> anyhow::Result<BendTuning> {
        if let Some(b) = self.b_max
            && !(b.is_finite() && (0.0..=180.0).contains(&b))
        {
            return Err(bad_input(format!(
                "--b-max: expected degrees from 0 to 180, found {b}"
            )));
        }
        if let Some(v) = self.v_max
            && !(v.is_finite() && v > 0.0)
        {
            return Err(bad_input(format!(
                "--v-max: expected a speed above 0 (rig units per second), found {v}"
            )));
        }
        if let Some(h) = self.hyper_blend
            && !(h.is_finite() && h > 0.0 && h <= 90.0)
        {
            return Err(bad_input(format!(
                "--hyper-blend must be above 0 and at most 90 degrees, found {h}"
            )));
        }
        Ok(BendTuning {
            b_max: self.b_max.map(f32::to_radians),
            v_max: self.v_max,
            curve: self.curve.as_ref().map(CurveFlag::curve).transpose()?,
            motion_space: self.motion_space,
            hyper_blend: self.hyper_blend.map(f32::to_radians),
        })
    }

    /// The solve options these flags ask for, checked.
    pub fn options(&self) -> anyhow::Result<SolveOptions> {
        Ok(SolveOptions {
            tuning: self.tuning()?,
            smoothing: self.smoothing,
            causal: self.causal,
            straight: false,
            sbend: self.sbend,
            bend_torso: self.bend_torso,
            follow_ends: self.end_art == EndArt::Follow,
            hose: self.hose.options()?,
        })
    }
}
