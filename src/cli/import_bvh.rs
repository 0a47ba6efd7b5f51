//! `import-bvh`: a BVH motion capture projected onto a plane, written as a `toonbend/1` rig.

use anyhow::Context;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use toonbend::bvh::{Bvh, ImportOptions, Plane, import};
use toonbend::{Limits, Rig};

use super::common::{bad_input, words};

/// `toonbend import-bvh FILE.bvh -o RIG.json`.
#[derive(Debug, clap::Args)]
pub struct ImportBvhArgs {
    /// The BVH file.
    bvh: PathBuf,
    /// The rig file to write.
    #[arg(short, long, value_name = "RIG.json")]
    output: PathBuf,
    /// The plane to draw in: `sagittal` (side view: +Z forward, +Y up), `frontal` (front
    /// view: +X across), or `auto` (the side view about the root's direction of travel).
    #[arg(long, default_value = "sagittal", value_parser = words::<Plane>())]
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
    if a.output.exists() && !a.force {
        return Err(bad_input(format!(
            "{}: exists; pass --force to overwrite it",
            a.output.display()
        )));
    }
    let text = read_text(&a.bvh)?;
    let bvh = Bvh::parse(&text).map_err(|e| bad_input(format!("{shown}: {e}")))?;
    let options = ImportOptions {
        plane: a.plane,
        fps: a.fps,
        scale: a.scale,
        first_frame: a.first_frame,
        name: a.bvh.file_stem().map(|s| s.to_string_lossy().into_owned()),
        level_floor: !a.keep_tilt,
    };
    let imported = import(&bvh, &options).map_err(|e| bad_input(format!("{shown}: {e}")))?;
    let json = imported.to_json();
    // The rig written must load: checked before anything is written.
    Rig::from_json_with_limits(&json, &Limits::default())
        .context("the imported rig does not validate (a fault of the importer)")?;
    write_new(&a.output, json.as_bytes(), a.force)?;

    let r = &imported.report;
    if let Some(ratio) = r.first_frame_jump {
        eprintln!(
            "warning: {shown}: frame {} jumps to the next {ratio:.0} times as far as the frames after \
             it move (an added T-pose?); --first-frame {} skips it",
            a.first_frame,
            a.first_frame + 1
        );
    }
    let limbs: Vec<String> = r
        .limbs
        .iter()
        .map(|(side, limb, bone)| format!("{} {} = {bone}", side.letter(), limb.as_str()))
        .collect();
    println!(
        "{}: {} bones, {} frames at {} fps, +x = capture ({:.3}, {:.3}, {:.3}), figure {:.2} units tall",
        a.output.display(),
        imported.file.bones.len(),
        r.frames,
        r.fps,
        r.right.x,
        r.right.y,
        r.right.z,
        r.height
    );
    if let Some(tilt) = r.floor_tilt {
        println!(
            "the floor under the planted feet sloped {:.2} degrees: turned level (--keep-tilt keeps it)",
            tilt.to_degrees()
        );
    }
    if limbs.is_empty() {
        println!("no limbs recognized by name: nothing bends (see docs/embedding.md for the names read)");
    } else {
        println!("limbs: {}", limbs.join(", "));
    }
    Ok(())
}

fn read_text(path: &Path) -> anyhow::Result<String> {
    let shown = path.display().to_string();
    let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => bad_input(format!("{shown}: no such file")),
        _ => anyhow::Error::new(e).context(format!("{shown}: cannot read")),
    })?;
    if meta.is_dir() {
        return Err(bad_input(format!("{shown}: is a directory, expected a BVH file")));
    }
    let max = Limits::default().max_file_bytes;
    if meta.len() > max {
        return Err(bad_input(format!(
            "{shown}: the file is {} bytes, above the limit of {max} bytes",
            meta.len()
        )));
    }
    let bytes = std::fs::read(path).with_context(|| format!("{shown}: cannot read"))?;
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let line = e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count() + 1;
        bad_input(format!("{shown}: line {line}: not UTF-8 text"))
    })
}

/// Writes through a temporary file beside the target, then renames it into place, so that a
/// failure never leaves half a file.
fn write_new(path: &Path, bytes: &[u8], force: bool) -> anyhow::Result<()> {
    let shown = path.display().to_string();
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create_new(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        if !force && path.exists() {
            return Err(std::io::Error::new(std::io::ErrorKind::AlreadyExists, "exists"));
        }
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        if e.kind() == std::io::ErrorKind::AlreadyExists && path.exists() {
            return Err(bad_input(format!(
                "{shown}: exists; pass --force to overwrite it"
            )));
        }
        return Err(anyhow::Error::new(e).context(format!("{shown}: cannot write")));
    }
    Ok(())
}
