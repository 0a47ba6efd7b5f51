//! What the page shows, made by the library as `still` and `inspect` make it: PNG frames of
//! a clip (bent, or straight beside it) and each limb's bends over the clip with its pops.

use std::sync::Arc;

use serde_json::{Value, json};

use toonbend::encode::{PngCompression, encode_png};
use toonbend::render::ClipRenderer;
use toonbend::{ClipBends, ClipId, Rig};

use super::super::inspect::drawn_kind;
use super::super::look::Look;
use super::settings::Settings;
use super::state::Preview;

/// Which half of the page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// Every bend 0, as `still --straight` draws it.
    Straight,
    /// The settings' bends, as `still` draws them.
    Bent,
}

impl View {
    /// The view a request names.
    pub fn parse(s: Option<&str>) -> Result<View, String> {
        match s {
            Some("straight") => Ok(View::Straight),
            Some("bent") | None => Ok(View::Bent),
            Some(other) => Err(format!("view: expected straight or bent, found \"{other}\"")),
        }
    }
}

/// The clip of `rig` a request names.
pub fn clip_of(rig: &Rig, name: Option<&str>) -> Result<ClipId, String> {
    match name {
        Some(n) => rig
            .clip_id(n)
            .ok_or_else(|| format!("clip: no clip \"{n}\" in the rig")),
        None => rig
            .default_clip()
            .ok_or_else(|| "the rig has no clips".to_string()),
    }
}

/// The PNG of one frame, drawn now if it is not drawn yet; the clip's other frames for the
/// same settings are then drawn on a thread of their own, so that playing does not wait.
pub fn frame_png(
    preview: &Arc<Preview>,
    clip_name: Option<&str>,
    frame: usize,
    view: View,
    settings: &Settings,
) -> Result<Arc<Vec<u8>>, String> {
    let (rig, generation) = {
        let l = preview.loaded();
        (Arc::clone(&l.rig), l.generation)
    };
    let clip = clip_of(&rig, clip_name)?;
    let frames = rig.clip(clip).frames() as usize;
    if frame >= frames {
        return Err(format!(
            "frame {frame}: the clip \"{}\" has frames 0 to {}",
            rig.clip(clip).name(),
            frames.saturating_sub(1)
        ));
    }
    let settings_key = match view {
        View::Straight => settings.straight_key(),
        View::Bent => settings.key(),
    };
    let key = format!("{generation}|{}|{view:?}|{settings_key}", rig.clip(clip).name());
    if let Some(png) = preview.frames.get(&key, frame) {
        return Ok(png);
    }
    let renderer = renderer_for(&rig, clip, view, &settings.look)?;
    let png = draw(&renderer, frame)?;
    preview.frames.put(&key, frame, Arc::clone(&png));
    if preview.frames.start_fill(&key) {
        let preview = Arc::clone(preview);
        let look = settings.look.clone();
        std::thread::spawn(move || {
            // The page asks for the plot's numbers right after a new frame: they go first.
            std::thread::sleep(std::time::Duration::from_millis(40));
            if let Ok(r) = renderer_for(&rig, clip, view, &look) {
                // Onwards from the frame shown, as playing will ask for them.
                for t in (frame + 1..frames).chain(0..frame) {
                    if !preview.frames.is_latest(&key) {
                        break;
                    }
                    if !preview.frames.has(&key, t)
                        && let Ok(png) = draw(&r, t)
                    {
                        preview.frames.put(&key, t, png);
                    }
                }
            }
            preview.frames.end_fill(&key);
        });
    }
    Ok(png)
}

/// The clip solved and framed as `still` frames it (`--straight` for the straight view).
fn renderer_for<'r>(rig: &'r Rig, clip: ClipId, view: View, look: &Look) -> Result<ClipRenderer<'r>, String> {
    let mut look = look.clone();
    look.options.straight = view == View::Straight;
    ClipRenderer::new(rig, clip, &look.options, &look.settings).map_err(|e| e.to_string())
}

fn draw(renderer: &ClipRenderer<'_>, frame: usize) -> Result<Arc<Vec<u8>>, String> {
    let pixmap = renderer
        .frame_pixmap(frame)
        .map_err(|e| format!("rendering: {e}"))?;
    encode_png(&pixmap, PngCompression::Fast)
        .map(Arc::new)
        .map_err(|e| format!("encoding: {e}"))
}

/// Each bendable bone's numbers on every frame (the columns of `inspect`, in degrees) and the
/// frames where its drawn bend pops into the next (by `toonbend::pops`, as `inspect
/// --summary` counts them).
pub fn bends(rig: &Rig, clip: ClipId, settings: &Settings) -> Value {
    let bends = ClipBends::solve(rig, clip, &settings.look.options);
    let c = rig.clip(clip);
    let dt = 1.0 / rig.fps();
    let deg = |r: f32| (f64::from(r.to_degrees()) * 1000.0).round() / 1000.0;
    let bones: Vec<Value> = bends
        .bones()
        .iter()
        .map(|&b| {
            let series = bends.series(b);
            let pops: Vec<usize> = toonbend::pops::steps(&series, c.looping())
                .enumerate()
                .filter(|&(_, (a, next))| toonbend::pops::is_pop(a, next, dt))
                .map(|(t, _)| t)
                .collect();
            let frames: Vec<Value> = (0..bends.frames())
                .map(|t| match bends.get(t, b) {
                    Some(f) => {
                        let s = &f.solution;
                        json!({
                            "bend_deg": deg(f.bend),
                            "theta_deg": deg(s.theta),
                            "phi_deg": s.phi.map(deg),
                            "skew_deg": deg(s.skew),
                            "gamma_deg": deg(s.gamma),
                            "speed": (f64::from(s.speed) * 1000.0).round() / 1000.0,
                            "factor": (f64::from(s.factor) * 10000.0).round() / 10000.0,
                            "raw": (f64::from(s.raw) * 10000.0).round() / 10000.0,
                            "kind": drawn_kind(f).as_str(),
                            "hyperextended": f.hyperextended,
                        })
                    }
                    None => Value::Null,
                })
                .collect();
            // A limb is a bendable bone and its bendable children (thigh and shin): the page
            // plots each limb's bones together.
            let parent = rig
                .bone(b)
                .parent()
                .filter(|p| bends.bones().contains(p))
                .map(|p| rig.bone(p).name().to_string());
            json!({ "bone": rig.bone(b).name(), "parent": parent, "pops": pops, "frames": frames })
        })
        .collect();
    json!({
        "clip": c.name(),
        "frames": bends.frames(),
        "fps": rig.fps(),
        "looping": c.looping(),
        "bones": bones,
    })
}
