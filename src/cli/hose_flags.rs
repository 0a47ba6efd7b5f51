//! The rubber-hose flags, shared by every command that solves: they replace the rig's hose
//! settings for every hose of the clip, or make every limb chain a hose (`--hose`).

use toonbend::rig2d::Overshoot;
use toonbend::solve::{FlopMode, HoseOptions};
use toonbend::{Rig, SolveOptions};

use super::fault::bad_input;
use super::words::words;

/// `--hose-length`: a length, or `auto` (the sum of the bones' lengths).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HoseLength {
    /// The sum of the chain's bones' setup lengths.
    Auto,
    /// This length, in rig units.
    Set(f32),
}

impl std::str::FromStr for HoseLength {
    type Err = String;

    fn from_str(s: &str) -> Result<HoseLength, String> {
        if s == "auto" {
            return Ok(HoseLength::Auto);
        }
        s.parse::<f32>()
            .map(HoseLength::Set)
            .map_err(|_| format!("expected a length in rig units or `auto`, found \"{s}\""))
    }
}

/// The hose flags.
#[derive(Debug, Clone, clap::Args)]
pub struct HoseFlags {
    /// Draw every two-bone limb chain (thigh and shin, upper arm and forearm) as one rubber
    /// hose of fixed length from its root joint to its end joint (beyond the paper; the
    /// motion bends still shape it). Without it, only the chains the rig makes hoses.
    #[arg(long, conflicts_with = "no_hose")]
    pub hose: bool,
    /// Draw no hose, whatever the rig says.
    #[arg(long)]
    pub no_hose: bool,
    /// The hoses' roundness, from 0 (the bones' straight segments with a round joint) to 1
    /// (one arc; the default).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub roundness: Option<f32>,
    /// The hoses' length in rig units, or `auto` (the sum of the chain's bones' lengths).
    #[arg(long, value_name = "L|auto", allow_hyphen_values = true)]
    pub hose_length: Option<HoseLength>,
    /// From 0 (the straightening eased) to 1 (snaps straight as two-bone IK; the default).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub realism: Option<f32>,
    /// What a hose does past its length: `stretch` (the default) or `clamp`.
    #[arg(long, value_name = "MODE", value_parser = words::<Overshoot>())]
    pub hose_overshoot: Option<Overshoot>,
    /// The hoses' bend side: `hinge` (the skeleton's middle joint, the default) or `auto`
    /// (the same, turned through straight over `--flop-frames` frames when it changes).
    #[arg(long, value_name = "MODE", value_parser = words::<FlopMode>())]
    pub flop: Option<FlopMode>,
    /// Frames an automatic flop takes from one side to the other (default 4).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub flop_frames: Option<f32>,
}

impl HoseFlags {
    /// The hose options these flags ask for, checked.
    pub fn options(&self) -> anyhow::Result<HoseOptions> {
        let unit = |flag: &str, v: Option<f32>| match v {
            Some(x) if !(x.is_finite() && (0.0..=1.0).contains(&x)) => Err(bad_input(format!(
                "{flag}: expected a number from 0 to 1, found {x}"
            ))),
            _ => Ok(v),
        };
        let length = match self.hose_length {
            None => None,
            Some(HoseLength::Auto) => Some(None),
            Some(HoseLength::Set(l)) if l.is_finite() && l > 0.0 => Some(Some(l)),
            Some(HoseLength::Set(l)) => {
                return Err(bad_input(format!(
                    "--hose-length: expected a length above 0 (rig units) or `auto`, found {l}"
                )));
            }
        };
        if let Some(n) = self.flop_frames
            && !(n.is_finite() && (1.0..=1000.0).contains(&n))
        {
            return Err(bad_input(format!(
                "--flop-frames: expected frames from 1 to 1000, found {n}"
            )));
        }
        Ok(HoseOptions {
            all: self.hose,
            off: self.no_hose,
            roundness: unit("--roundness", self.roundness)?,
            length,
            realism: unit("--realism", self.realism)?,
            overshoot: self.hose_overshoot,
            flop: self.flop,
            flop_frames: self.flop_frames,
        })
    }
}

/// The cells of a hose sweep: a label and the options of each value asked for.
pub fn hose_cells(
    rig: &Rig,
    roundness: &[f32],
    lengths: &[HoseLength],
) -> anyhow::Result<Vec<(String, SolveOptions)>> {
    let mut base = SolveOptions::default();
    // The rig's hoses, or every limb chain when it has none.
    base.hose.all = toonbend::solve::hose_chains(rig, &base.hose).is_empty();
    let mut cells = Vec::new();
    for &r in roundness {
        if !(r.is_finite() && (0.0..=1.0).contains(&r)) {
            return Err(bad_input(format!(
                "--roundness: expected numbers from 0 to 1, found {r}"
            )));
        }
        let mut o = base;
        o.hose.roundness = Some(r);
        cells.push((format!("roundness {r}"), o));
    }
    for &l in lengths {
        let mut o = base;
        let label = match l {
            HoseLength::Auto => {
                o.hose.length = Some(None);
                "hose length auto".to_string()
            }
            HoseLength::Set(v) if v.is_finite() && v > 0.0 => {
                o.hose.length = Some(Some(v));
                format!("hose length {v}")
            }
            HoseLength::Set(v) => {
                return Err(bad_input(format!(
                    "--hose-length: expected lengths above 0 (rig units) or `auto`, found {v}"
                )));
            }
        };
        cells.push((label, o));
    }
    Ok(cells)
}
