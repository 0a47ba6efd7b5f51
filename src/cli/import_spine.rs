//! `import-spine`: a Spine 4.x JSON skeleton and its animations, written as a `toonbend/1` rig.

use anyhow::Context;
use std::io::Write as _;
use std::path::PathBuf;

use toonbend::Rig;
use toonbend::import::LimbSpec;
use toonbend::spine::{Constraints, SpineImportOptions, import, read_skeleton};

use super::fault::bad_input;
use super::input::{own_limits, read_text};
use super::output::{check_output, write_file};

/// `toonbend import-spine SKELETON.json -o RIG.json`.
#[derive(Debug, clap::Args)]
pub struct ImportSpineArgs {
    /// The Spine skeleton (Spine 4.x JSON export).
    skeleton: PathBuf,
    /// The rig file to write.
    #[arg(short, long, value_name = "RIG.json")]
    output: PathBuf,
    /// An animation to import (repeat for several; default: every one, in the file's order).
    #[arg(long, value_name = "NAME")]
    animation: Vec<String>,
    /// Frames per second of the clips written: each animation is sampled at it (default: the
    /// file's `fps`, else 30).
    #[arg(long, value_name = "N")]
    fps: Option<f32>,
    /// A limb given by hand, `UPPER,LOWER` (or `leg:UPPER,LOWER`, `arm:UPPER,LOWER`) bone
    /// names; repeat for several. Default: limbs found by the bones' names.
    #[arg(long, value_name = "UPPER,LOWER")]
    limb: Vec<LimbSpec>,
    /// Import a skeleton with constraints (IK, transform, path, physics) without them: the
    /// bones move as keyed, not as the constraints would pose them.
    #[arg(long)]
    ignore_constraints: bool,
    /// Overwrite the output file if it exists.
    #[arg(long)]
    force: bool,
}

pub fn import_spine(a: &ImportSpineArgs) -> anyhow::Result<()> {
    let shown = a.skeleton.display().to_string();
    // Every check comes before the first byte is written.
    check_output(&a.output, a.force)?;
    let text = read_text(&a.skeleton, "a Spine JSON skeleton")?;
    let skeleton = read_skeleton(&text).map_err(|e| bad_input(format!("{shown}: {e}")))?;
    let options = SpineImportOptions {
        animations: a.animation.clone(),
        fps: a.fps,
        limbs: a.limb.clone(),
        constraints: if a.ignore_constraints {
            Constraints::Ignore
        } else {
            Constraints::Refuse
        },
        name: a.skeleton.file_stem().map(|s| s.to_string_lossy().into_owned()),
    };
    let imported = import(&skeleton, &options).map_err(|e| bad_input(format!("{shown}: {e}")))?;
    let json = imported.to_json();
    // The rig written must load (within the limits the importer raised in it): checked
    // before anything is written.
    Rig::from_json_with_limits(&json, &own_limits())
        .context("the imported rig does not validate (a fault of the importer)")?;
    write_file(&a.output, json.as_bytes(), a.force)?;

    let r = &imported.report;
    for c in &r.ignored_constraints {
        super::messages::warn(format_args!(
            "{shown}: {c} left out (--ignore-constraints): the bones move as keyed"
        ));
    }
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{}: {} bones, figure {:.2} units tall, {} fps",
        a.output.display(),
        imported.file.bones.len(),
        r.height,
        r.fps
    )?;
    for (name, frames, looping) in &r.clips {
        let how = if *looping { ", loops" } else { "" };
        writeln!(out, "clip {name}: {frames} frames{how}")?;
    }
    let limbs: Vec<String> = r
        .limbs
        .iter()
        .map(|(side, limb, bone)| {
            let side = side.map_or(String::new(), |s| format!("{} ", s.letter()));
            format!("{side}{} = {bone}", limb.as_str())
        })
        .collect();
    if limbs.is_empty() {
        writeln!(
            out,
            "no limbs recognized by name: nothing bends (name them with --limb UPPER,LOWER)"
        )?;
    } else {
        writeln!(out, "limbs: {}", limbs.join(", "))?;
    }
    out.flush()?;
    Ok(())
}
