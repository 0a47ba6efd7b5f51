//! `validate` and `inspect`: a rig's summary, and its bends frame by frame.

use std::fmt::Write as _;
use std::path::PathBuf;

use toonbend::{BendStats, ClipBends};

use super::common::{BendFlags, choose_clip, load_rig};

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
    /// Print per bone the mean and largest |bend|, sign flips and largest jump per cycle.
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
    let frames: u32 = rig.clips().iter().map(|c| c.frames()).sum();
    println!(
        "{}: ok: {} bones ({} bendable), {} strokes, {} clips, {} frames",
        a.rig.display(),
        rig.bones().len(),
        rig.bendable_bones().count(),
        rig.strokes().len(),
        rig.clips().len(),
        frames
    );
    Ok(())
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
    let bends = ClipBends::solve(&rig, clip, &options);
    let out = if a.summary {
        summary(&rig, &bends, rig.clip(clip).looping(), a.format)
    } else {
        rows(&rig, &bends, a.format)
    };
    print!("{out}");
    Ok(())
}

fn rows(rig: &toonbend::Rig, bends: &ClipBends, format: Format) -> String {
    let mut table: Vec<[String; 11]> = Vec::new();
    for t in 0..bends.frames() {
        for &b in bends.bones() {
            let c = bends.get(t, b).expect("bendable bone");
            let s = &c.solution;
            table.push([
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
                s.kind.as_str().to_string(),
            ]);
        }
    }
    render(&COLUMNS, &table, format)
}

fn summary(rig: &toonbend::Rig, bends: &ClipBends, looping: bool, format: Format) -> String {
    let columns = [
        "bone",
        "mean_abs_bend_deg",
        "max_abs_bend_deg",
        "sign_flips",
        "max_jump_deg",
    ];
    let table: Vec<[String; 5]> = bends
        .bones()
        .iter()
        .map(|&b| {
            let s = BendStats::of(&bends.series(b), looping);
            [
                rig.bone(b).name().to_string(),
                format!("{:.2}", s.mean_abs.to_degrees()),
                format!("{:.2}", s.max_abs.to_degrees()),
                s.sign_flips.to_string(),
                format!("{:.2}", s.max_jump.to_degrees()),
            ]
        })
        .collect();
    render(&columns, &table, format)
}

/// Writes rows as an aligned table, CSV, or a JSON array of objects (numbers as numbers).
fn render<const N: usize>(columns: &[&str; N], rows: &[[String; N]], format: Format) -> String {
    let mut out = String::new();
    match format {
        Format::Csv => {
            out.push_str(&columns.join(","));
            out.push('\n');
            for r in rows {
                out.push_str(&r.join(","));
                out.push('\n');
            }
        }
        Format::Table => {
            let mut width = columns.map(str::len);
            for r in rows {
                for (w, cell) in width.iter_mut().zip(r) {
                    *w = (*w).max(cell.len());
                }
            }
            for (i, c) in columns.iter().enumerate() {
                let _ = write!(out, "{:>w$}  ", c, w = width[i]);
            }
            out.push('\n');
            for r in rows {
                for (i, c) in r.iter().enumerate() {
                    let _ = write!(out, "{:>w$}  ", c, w = width[i]);
                }
                out.push('\n');
            }
        }
        Format::Json => {
            let items: Vec<serde_json::Value> = rows
                .iter()
                .map(|r| {
                    let map: serde_json::Map<String, serde_json::Value> = columns
                        .iter()
                        .zip(r)
                        .map(|(c, v)| {
                            let value = if v.is_empty() {
                                serde_json::Value::Null
                            } else if let Ok(n) = v.parse::<f64>() {
                                serde_json::json!(n)
                            } else {
                                serde_json::Value::String(v.clone())
                            };
                            (c.to_string(), value)
                        })
                        .collect();
                    serde_json::Value::Object(map)
                })
                .collect();
            out = serde_json::to_string_pretty(&items).expect("plain values");
            out.push('\n');
        }
    }
    out
}
