//! `export --format spine`: a rig's clips as a Spine 4.2 skeleton with its atlas and page.

use anyhow::Context;
use std::path::Path;

use toonbend::export::spine::{SpineOptions, spine_files};

use super::common::{choose_clip, load_rig};
use super::fault::bad_input;
use super::look::LookArgs;
use super::output::{check_out_dir, check_output, create_out_dir, write_file};

/// Writes `DIR/NAME.json`, `DIR/NAME.atlas` and `DIR/NAME.png`: every clip of the rig (or the
/// one asked for) as an animation.
pub fn export_spine(
    rig_path: &Path,
    clip: Option<&str>,
    look: &LookArgs,
    frames: bool,
    single_file: bool,
    out: &Path,
    force: bool,
) -> anyhow::Result<()> {
    let rig = load_rig(rig_path)?;
    // Every check comes before the first byte is written.
    if frames || single_file {
        return Err(bad_input(
            "--frames, --cycles, --single-file: a Spine export holds whole animations in one skeleton; use --clip to \
             choose one",
        ));
    }
    if look.overlays().any() {
        return Err(bad_input(
            "--overlay, --motion-lines: a Spine skeleton carries the strokes alone, not what is drawn over \
             them; use --format svg to export the overlays",
        ));
    }
    let clips = match clip {
        Some(_) => vec![choose_clip(&rig, clip, rig_path)?],
        None => rig
            .clips()
            .iter()
            .filter_map(|c| rig.clip_id(c.name()))
            .collect::<Vec<_>>(),
    };
    if clips.is_empty() {
        return Err(bad_input(format!(
            "{}: the rig has no clip to export as an animation",
            rig_path.display()
        )));
    }
    let look = look.check()?;
    let name = file_name(
        rig.name()
            .map(str::to_string)
            .or_else(|| rig_path.file_stem().map(|s| s.to_string_lossy().into_owned())),
    );
    check_out_dir(out, force)?;
    let paths = ["json", "atlas", "png"].map(|ext| out.join(format!("{name}.{ext}")));
    if out.is_dir() {
        for p in &paths {
            check_output(p, force)?;
        }
    }
    let renderers = clips
        .iter()
        .map(|&c| look.renderer(&rig, rig_path, c))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let files = spine_files(
        &renderers,
        &SpineOptions {
            name: name.clone(),
            texels_per_unit: None,
        },
    )
    .context("exporting")?;
    create_out_dir(out)?;
    write_file(&paths[0], files.json.as_bytes(), force)?;
    write_file(&paths[1], files.atlas.as_bytes(), force)?;
    write_file(&paths[2], &files.png, force)?;
    Ok(())
}

/// A name safe in a file name and on an atlas line: letters, digits, `-` and `_`.
fn file_name(name: Option<String>) -> String {
    let name: String = name
        .unwrap_or_default()
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if name.is_empty() {
        "skeleton".to_string()
    } else {
        name
    }
}
