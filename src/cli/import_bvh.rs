//! `import-bvh`: a BVH motion capture projected onto a plane, written as a `toonbend/1` rig.

use std::io::Write as _;
use std::path::PathBuf;

use toonbend::Rig;
use toonbend::bvh::{Bvh, ImportOptions, Plane, import};

use super::fault::bad_input;
use super::input::{limits, own_limits, read_text};
use super::output::{check_output, write_file};
use super::words::words;

/// `toonbend import-bvh FILE.bvh -o RIG.json`.
#[derive(Debug, clap::Args)]
pub struct ImportBvhArgs {
    /// The BVH file.
    bvh: PathBuf,
    /// The rig file to write.
    #[arg(short, long, value_name = "RIG.json")]
    output: PathBuf,
    /// The plane to draw in: `sagittal` (side view: +Z forward, +Y up), `frontal` (front
    /// view: +X across), or `auto` (the default: the side view about the root's direction of
    /// travel, +Z when it barely travels).
    #[arg(long, default_value = "auto", value_parser = words::<Plane>())]
    plane: Plane,
    /// Frames per second of the clip written (the capture is resampled).
    #[arg(long, default_value_t = 24.0, value_name = "N")]
    fps: f32,
    /// Factor from capture units to rig units.
    #[arg(long, default_value_t = 1.0, value_name = "S")]
    scale: f32,
    /// The first capture frame to use (0-based), to skip an added T-pose frame.
    #[arg(long, default_value_t = 0, value_name = "N")]
    first_frame: usize,
    /// Keep the capture's floor as it is: by default a floor that slopes by a little (under
    /// 5 degrees) under the planted feet is turned level.
    #[arg(long)]
    keep_tilt: bool,
    /// Overwrite the output file if it exists.
    #[arg(long)]
    force: bool,
}

pub fn import_bvh(a: &ImportBvhArgs) -> anyhow::Result<()> {
    let shown = a.bvh.display().to_string();
    // Every check comes before the first byte is written.
    check_output(&a.output, a.force)?;
    let text = read_text(&a.bvh, "a BVH motion capture")?;
    let bvh = Bvh::parse(&text).map_err(|e| bad_input(format!("{shown}: {e}")))?;
    let options = ImportOptions {
        plane: a.plane,
        fps: a.fps,
        scale: a.scale,
        first_frame: a.first_frame,
        name: a.bvh.file_stem().map(|s| s.to_string_lossy().into_owned()),
        level_floor: !a.keep_tilt,
        limits: limits(),
    };
    let imported = import(&bvh, &options).map_err(|e| bad_input(format!("{shown}: {e}")))?;
    let json = imported.to_json();
    // The rig written must load (within the limits the importer raised in it, as a long
    // capture needs): checked before anything is written. A capture whose numbers make a rig
    // out of range (an offset of 1e30) is refused as the bad input it is.
    Rig::from_json_with_limits(&json, &own_limits()).map_err(|e| {
        bad_input(format!(
            "{shown}: the capture makes a rig that does not load ({}); check its OFFSET and channel values",
            e.to_string().lines().next().unwrap_or_default()
        ))
    })?;
    write_file(&a.output, json.as_bytes(), a.force)?;

    let r = &imported.report;
    if let Some(ratio) = r.first_frame_jump {
        super::messages::warn(format_args!(
            "{shown}: frame {} jumps to the next {ratio:.0} times as far as the frames after \
             it move (an added T-pose?); --first-frame {} skips it",
            a.first_frame,
            a.first_frame + 1
        ));
    }
    let limbs: Vec<String> = r
        .limbs
        .iter()
        .map(|(side, limb, bone)| format!("{} {} = {bone}", side.letter(), limb.as_str()))
        .collect();
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{}: {} bones, {} frames at {} fps, +x = capture ({:.3}, {:.3}, {:.3}), figure {:.2} units tall",
        a.output.display(),
        imported.file.bones.len(),
        r.frames,
        r.fps,
        r.right.x,
        r.right.y,
        r.right.z,
        r.height
    )?;
    if let Some(tilt) = r.floor_tilt {
        writeln!(
            out,
            "the floor under the planted feet sloped {:.2} degrees: turned level (--keep-tilt keeps it)",
            tilt.to_degrees()
        )?;
    }
    if limbs.is_empty() {
        writeln!(
            out,
            "no limbs recognized by name: nothing bends (see docs/embedding.md for the names read)"
        )?;
    } else {
        writeln!(out, "limbs: {}", limbs.join(", "))?;
    }
    out.flush()?;
    Ok(())
}
