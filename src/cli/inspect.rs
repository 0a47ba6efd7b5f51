//! `validate` and `inspect`: a rig's summary, and its bends frame by frame.

use std::io::{self, BufWriter, Write};
use std::path::PathBuf;

use anyhow::Context as _;

use toonbend::{BendKind, BendStats, BoneFrame, ClipBends};

use super::common::{BendFlags, choose_clip, load_rig, solve};

/// `toonbend validate RIG`.
#[derive(Debug, clap::Args)]
pub struct ValidateArgs {
    /// The rig file.
    rig: PathBuf,
}

/// `toonbend inspect RIG`.
#[derive(Debug, clap::Args)]
pub struct InspectArgs {
    /// The rig file.
    rig: PathBuf,
    /// The clip (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// Output format.
    #[arg(long, default_value = "table")]
    format: Format,
    /// Print per bone the mean and largest |bend|, sign flips, pops and the largest jump over
    /// the clip (a pop: the drawn bend changes sign with 10 degrees or more on both sides, or
    /// by more than 30 degrees per 1/24 s; a looping clip counts its wrap).
    #[arg(long)]
    summary: bool,
    #[command(flatten)]
    bend: BendFlags,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum Format {
    Table,
    Csv,
    Json,
}

pub fn validate(a: &ValidateArgs) -> anyhow::Result<()> {
    let rig = load_rig(&a.rig)?;
    // Every other command needs a clip to draw or solve: a rig that none of them can use is
    // not valid for this program, though the library loads it (a realtime bender keys its
    // own poses).
    choose_clip(&rig, None, &a.rig)?;
    let frames: u64 = rig.clips().iter().map(|c| u64::from(c.frames())).sum();
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{}: ok: {} bones ({} bendable), {} strokes, {} clips, {} frames",
        a.rig.display(),
        rig.bones().len(),
        rig.bendable_bones().count(),
        rig.strokes().len(),
        rig.clips().len(),
        frames
    )
    .and_then(|()| out.flush())
    .context("writing to stdout")
}

const COLUMNS: [&str; 11] = [
    "frame",
    "bone",
    "theta_deg",
    "phi_deg",
    "skew_deg",
    "gamma_deg",
    "speed",
    "factor",
    "raw",
    "bend_deg",
    "kind",
];

pub fn inspect(a: &InspectArgs) -> anyhow::Result<()> {
    let rig = load_rig(&a.rig)?;
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let options = a.bend.options()?;
    let bends = solve(&rig, &a.rig, clip, &options)?;
    // Rows are written as they are made: a long clip of a large rig has millions.
    let mut out = BufWriter::new(std::io::stdout().lock());
    if a.summary {
        summary(&mut out, &rig, &bends, rig.clip(clip).looping(), a.format)
    } else {
        rows(&mut out, &rig, &bends, a.format)
    }
    .and_then(|()| out.flush())
    .context("writing to stdout")
}

/// Calls `each` with every row; called twice for a table (widths, then text).
type Rows<'a, const N: usize> =
    dyn FnMut(&mut dyn FnMut(&[String; N]) -> io::Result<()>) -> io::Result<()> + 'a;

fn rows(out: &mut dyn Write, rig: &toonbend::Rig, bends: &ClipBends, format: Format) -> io::Result<()> {
    let mut each = |emit: &mut dyn FnMut(&[String; 11]) -> io::Result<()>| {
        for t in 0..bends.frames() {
            for &b in bends.bones() {
                let Some(c) = bends.get(t, b) else { continue };
                let s = &c.solution;
                emit(&[
                    t.to_string(),
                    rig.bone(b).name().to_string(),
                    format!("{:.3}", s.theta.to_degrees()),
                    s.phi.map_or(String::new(), |p| format!("{:.3}", p.to_degrees())),
                    format!("{:.3}", s.skew.to_degrees()),
                    format!("{:.3}", s.gamma.to_degrees()),
                    format!("{:.3}", s.speed),
                    format!("{:.4}", s.factor),
                    format!("{:.4}", s.raw),
                    format!("{:.3}", c.bend.to_degrees()),
                    drawn_kind(c).as_str().to_string(),
                ])?;
            }
        }
        Ok(())
    };
    write_rows(out, &COLUMNS, &mut each, format)
}

/// The kind of the bend drawn (after smoothing and overrides), so that the column never
/// contradicts `bend_deg`: a bend printed as 0.000 is none (still where the bone did not move).
pub fn drawn_kind(c: &BoneFrame) -> BendKind {
    let printed = (c.bend.to_degrees() * 1000.0).round();
    if printed > 0.0 {
        BendKind::Convex
    } else if printed < 0.0 {
        BendKind::Concave
    } else if c.solution.kind == BendKind::Still {
        BendKind::Still
    } else {
        BendKind::None
    }
}

fn summary(
    out: &mut dyn Write,
    rig: &toonbend::Rig,
    bends: &ClipBends,
    looping: bool,
    format: Format,
) -> io::Result<()> {
    let columns = [
        "bone",
        "mean_abs_bend_deg",
        "max_abs_bend_deg",
        "sign_flips",
        "visible_flips",
        "pops",
        "max_jump_deg",
        "hyper_frames",
    ];
    let mut each = |emit: &mut dyn FnMut(&[String; 8]) -> io::Result<()>| {
        for &b in bends.bones() {
            let s = BendStats::of(&bends.series(b), looping, rig.fps());
            // Frames drawn on a hyperextended pair's one arc (with the steady smoothing, a
            // parent is drawn there when its lower bone's pair weight is whole).
            let on_pair = |c: &BoneFrame| c.hyperextended || c.pair_blend.is_some_and(|p| p.weight >= 1.0);
            let hyper = (0..bends.frames())
                .filter(|&t| bends.get(t, b).is_some_and(on_pair))
                .count();
            emit(&[
                rig.bone(b).name().to_string(),
                format!("{:.2}", s.mean_abs.to_degrees()),
                format!("{:.2}", s.max_abs.to_degrees()),
                s.sign_flips.to_string(),
                s.visible_flips.to_string(),
                s.pops.to_string(),
                format!("{:.2}", s.max_jump.to_degrees()),
                hyper.to_string(),
            ])?;
        }
        Ok(())
    };
    write_rows(out, &columns, &mut each, format)
}

/// Whether a cell is written as a JSON number: the decimal text of a finite number.
fn is_json_number(v: &str) -> bool {
    v.parse::<f64>().is_ok_and(f64::is_finite)
        && v.bytes().all(|b| b.is_ascii_digit() || b == b'-' || b == b'.')
}

/// Writes rows as an aligned table, CSV, or a JSON array of objects (numbers as numbers).
fn write_rows<const N: usize>(
    out: &mut dyn Write,
    columns: &[&str; N],
    rows: &mut Rows<'_, N>,
    format: Format,
) -> io::Result<()> {
    match format {
        Format::Csv => {
            writeln!(out, "{}", columns.join(","))?;
            rows(&mut |r| writeln!(out, "{}", r.join(",")))
        }
        Format::Table => {
            let mut width = columns.map(str::len);
            rows(&mut |r| {
                for (w, cell) in width.iter_mut().zip(r) {
                    *w = (*w).max(cell.len());
                }
                Ok(())
            })?;
            for (c, w) in columns.iter().zip(width) {
                write!(out, "{c:>w$}  ")?;
            }
            writeln!(out)?;
            rows(&mut |r| {
                for (c, w) in r.iter().zip(width) {
                    write!(out, "{c:>w$}  ")?;
                }
                writeln!(out)
            })
        }
        Format::Json => {
            let mut first = true;
            write!(out, "[")?;
            rows(&mut |r| {
                write!(out, "{}\n  {{", if first { "" } else { "," })?;
                first = false;
                for (i, (c, v)) in columns.iter().zip(r).enumerate() {
                    let sep = if i == 0 { "" } else { ", " };
                    let value = if v.is_empty() {
                        "null".to_string()
                    } else if is_json_number(v) {
                        v.clone()
                    } else {
                        serde_json::Value::String(v.clone()).to_string()
                    };
                    write!(out, "{sep}\"{c}\": {value}")?;
                }
                write!(out, "}}")
            })?;
            writeln!(out, "\n]")
        }
    }
}
