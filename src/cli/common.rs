//! What the subcommands share: reading a rig with the file named in errors, choosing a clip,
//! the bend flags, and the exit code of an error.

use anyhow::Context;
use std::io::Read;
use std::path::Path;
use std::sync::OnceLock;
use toonbend::{ClipId, Limits, Rig, RigError};

/// The built-in example character, embedded so that it works from any directory.
pub const BUILTIN_WALKER: &str = include_str!("../../examples/walk_cycle/walker.json");
/// The name that selects it on the command line.
pub const BUILTIN_WALKER_NAME: &str = "builtin:walker";

/// A fault in what the user gave: a bad file, a bad flag value. Exits with code 2.
#[derive(Debug)]
pub struct BadInput(pub String);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// 2 for bad input or usage anywhere in the chain, 1 otherwise.
pub fn exit_code(e: &anyhow::Error) -> u8 {
    if e.chain().any(|c| c.is::<BadInput>() || c.is::<RigError>()) {
        2
    } else {
        1
    }
}

/// Whether the error is a write to a pipe whose reader has gone.
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// A bad-input error with a message.
pub fn bad_input(message: impl Into<String>) -> anyhow::Error {
    anyhow::Error::new(BadInput(message.into()))
}

/// The limits every subcommand reads its rig with: the defaults changed by the global flags.
static LIMITS: OnceLock<Limits> = OnceLock::new();

/// Sets the limits [`load_rig`] uses (once, from the global flags, before any rig is read).
pub fn set_limits(limits: Limits) {
    let _ = LIMITS.set(limits);
}

fn limits() -> Limits {
    LIMITS.get().copied().unwrap_or_default()
}

/// Reads and validates a rig; errors name the file, and each line of a list of problems
/// starts with it.
pub fn load_rig(path: &Path) -> anyhow::Result<Rig> {
    let shown = path.display().to_string();
    let limits = limits();
    let bytes = if shown == BUILTIN_WALKER_NAME {
        BUILTIN_WALKER.as_bytes().to_vec()
    } else {
        read_rig_file(path, &shown, &limits)?
    };
    Rig::from_slice(&bytes, &limits).map_err(|e| {
        let lines: Vec<String> = e.to_string().lines().map(|l| format!("{shown}: {l}")).collect();
        bad_input(lines.join("\n"))
    })
}

/// The bytes of a regular file of at most `max_file_bytes`, read without trusting its size.
fn read_rig_file(path: &Path, shown: &str, limits: &Limits) -> anyhow::Result<Vec<u8>> {
    let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => bad_input(format!("{shown}: no such file")),
        _ => anyhow::Error::new(e).context(format!("{shown}: cannot read")),
    })?;
    if meta.is_dir() {
        return Err(bad_input(format!(
            "{shown}: is a directory, expected a toonbend/1 JSON file"
        )));
    }
    if !meta.is_file() {
        // A pipe or a device may never end (or never start): only files are read.
        return Err(bad_input(format!(
            "{shown}: not a regular file (a device, pipe or socket), expected a toonbend/1 JSON file"
        )));
    }
    let too_big = |found: u64| {
        bad_input(format!(
            "{shown}: the file is {found} bytes or more, above the limit max_file_bytes = {} ({} MiB); \
             raise it with --max-file-mb",
            limits.max_file_bytes,
            limits.max_file_bytes >> 20
        ))
    };
    if meta.len() > limits.max_file_bytes {
        return Err(too_big(meta.len()));
    }
    let file = std::fs::File::open(path).with_context(|| format!("{shown}: cannot read"))?;
    // The file may grow between the size check and the read: read one byte past the limit.
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limits.max_file_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .with_context(|| format!("{shown}: cannot read"))?;
    if bytes.len() as u64 > limits.max_file_bytes {
        return Err(too_big(bytes.len() as u64));
    }
    Ok(bytes)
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
    #[arg(long, value_name = "SPACE")]
    pub motion_space: Option<MotionSpaceArg>,
    /// Measure motion from the previous frame, as a game must.
    #[arg(long)]
    pub causal: bool,
    /// Smoothing over frames (default: the rig's, normally `paper`).
    #[arg(long)]
    pub smoothing: Option<SmoothingArg>,
    /// The interpolation curve: `paper` (default), `sin2`, `smoothstep`, or `table:FILE` (samples
    /// from 0 to 1 over the first half lobe, theta 0 to 45 degrees, as numbers separated by
    /// commas or white space; the first must be 0).
    #[arg(long, value_parser = parse_curve, value_name = "CURVE")]
    pub curve: Option<CurveArg>,
    /// Blend a hinge into its hyperextended pair over DEG degrees before its limit, instead of
    /// the paper's hard switch at the limit.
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
}

/// `--motion-space` values.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum MotionSpaceArg {
    /// World space.
    World,
    /// Relative to the root bone.
    Root,
}

/// `--smoothing` values.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum SmoothingArg {
    /// Raw bends.
    None,
    /// The paper's rule.
    Paper,
    /// A Gaussian window (sigma 1.5 frames).
    Gaussian,
    /// A critically damped spring (40 ms half-life).
    Spring,
}

/// `--curve` values.
#[derive(Debug, Clone)]
pub enum CurveArg {
    /// A curve by name.
    Named(toonbend::Curve),
    /// A table read from a file.
    Table(std::path::PathBuf),
}

fn parse_curve(s: &str) -> Result<CurveArg, String> {
    match s {
        "paper" => Ok(CurveArg::Named(toonbend::Curve::Paper)),
        "sin2" => Ok(CurveArg::Named(toonbend::Curve::Sin2)),
        "smoothstep" => Ok(CurveArg::Named(toonbend::Curve::Smoothstep)),
        _ => match s.strip_prefix("table:") {
            Some(file) if !file.is_empty() => Ok(CurveArg::Table(file.into())),
            _ => Err("expected paper, sin2, smoothstep or table:FILE".into()),
        },
    }
}

impl CurveArg {
    /// The curve, reading a table file if one is named.
    pub fn curve(&self) -> anyhow::Result<toonbend::Curve> {
        match self {
            CurveArg::Named(c) => Ok(*c),
            CurveArg::Table(path) => {
                let shown = path.display();
                let text = std::fs::read_to_string(path)
                    .map_err(|e| bad_input(format!("{shown}: cannot read: {e}")))?;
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
                    .map(toonbend::Curve::Table)
                    .map_err(|e| bad_input(format!("{shown}: {e}")))
            }
        }
    }
}

impl BendFlags {
    /// The solve options these flags ask for, checked.
    pub fn options(&self) -> anyhow::Result<toonbend::SolveOptions> {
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
        Ok(toonbend::SolveOptions {
            b_max: self.b_max.map(f32::to_radians),
            v_max: self.v_max,
            motion_space: self.motion_space.map(|m| match m {
                MotionSpaceArg::World => toonbend::MotionSpace::World,
                MotionSpaceArg::Root => toonbend::MotionSpace::Root,
            }),
            smoothing: self.smoothing.map(|s| match s {
                SmoothingArg::None => toonbend::Smoothing::None,
                SmoothingArg::Paper => toonbend::Smoothing::Paper,
                SmoothingArg::Gaussian => toonbend::Smoothing::GAUSSIAN,
                SmoothingArg::Spring => toonbend::Smoothing::SPRING,
            }),
            curve: self.curve.as_ref().map(CurveArg::curve).transpose()?,
            causal: self.causal,
            hyper_blend: self.hyper_blend.map(f32::to_radians),
            straight: false,
            sbend: self.sbend,
            bend_torso: self.bend_torso,
        })
    }
}
