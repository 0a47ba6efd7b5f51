//! Pixels and art for a foreign caller: a frame drawn into the caller's RGBA buffer, and a
//! stroke's path flattened in its bones' frames (for a tool that draws the art itself and
//! bends it with [`SolvedClip::deform`](crate::SolvedClip::deform)).

use glam::Vec2;
use kurbo::PathEl;
use toonbend::render::{ClipRenderer, PixmapMut, RenderError, RenderSettings};
use toonbend::{BoneId, ClipId, Rig, SolveOptions};

use crate::error::{Error, ErrorKind, Result};

/// Draws `frame` of `clip` at `width x height` into `rgba`, row after row from the top, 4
/// bytes a pixel (tiny-skia's premultiplied RGBA8, which is straight RGBA where a pixel is
/// opaque, as every pixel is over the default background), exactly as
/// [`ClipRenderer::render_into`] draws it with [`RenderSettings`] of that size.
///
/// # Errors
/// A buffer error unless `rgba` holds `width x height x 4` bytes; an argument error for a
/// size the renderer refuses or a frame past the end of a clip that does not loop; a render
/// error otherwise.
pub fn render_frame(
    rig: &Rig,
    clip: ClipId,
    options: &SolveOptions,
    frame: usize,
    (width, height): (u32, u32),
    rgba: &mut [u8],
) -> Result<()> {
    let expected = (width as usize)
        .checked_mul(height as usize)
        .and_then(|n| n.checked_mul(4))
        .ok_or_else(|| Error::argument(format!("canvas size {width}x{height} is too large")))?;
    Error::check_len("rgba", expected, rgba.len(), "bytes (width x height x 4)")?;
    let settings = RenderSettings {
        width,
        height,
        ..RenderSettings::default()
    };
    let renderer = ClipRenderer::new(rig, clip, options, &settings).map_err(render_error)?;
    let mut pixmap = PixmapMut::from_bytes(rgba, width, height)
        .ok_or_else(|| Error::argument(format!("canvas size {width}x{height} is not allowed")))?;
    renderer.render_into(frame, &mut pixmap).map_err(render_error)
}

fn render_error(e: RenderError) -> Error {
    let kind = match e {
        RenderError::BadSize { .. }
        | RenderError::BadSetting { .. }
        | RenderError::FrameOutOfRange { .. } => ErrorKind::Argument,
        _ => ErrorKind::Render,
    };
    Error::new(kind, e.to_string())
}

/// One run of a stroke's flattened path, in its bones' frames.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StrokeRun {
    /// The run closes back on its first point.
    pub closed: bool,
    /// Each point's bone and its place in that bone's frame (x along the bone from its start
    /// joint, y across, setup units): the input of a deform.
    pub points: Vec<(BoneId, Vec2)>,
}

/// The path of stroke `index` of [`Rig::strokes`], flattened to `tolerance` (rig units) in its
/// local frame, each point given to the bone of its chain that carries it as the renderer
/// gives it: x runs along the chain's setup lengths, and a point belongs to the last bone
/// starting at or before its x. With `spacing`, every line is cut into pieces at most that
/// long (rig units), so that a straight limb has points to bend.
///
/// # Errors
/// An argument error for an index past the last stroke or a tolerance or spacing that is not
/// above 0.
pub fn stroke_runs(rig: &Rig, index: usize, tolerance: f32, spacing: Option<f32>) -> Result<Vec<StrokeRun>> {
    let stroke = rig.strokes().get(index).ok_or_else(|| {
        Error::argument(format!(
            "stroke {index}: the rig has {} strokes",
            rig.strokes().len()
        ))
    })?;
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(Error::argument(format!(
            "tolerance: expected rig units above 0, found {tolerance}"
        )));
    }
    if let Some(step) = spacing
        && !(step.is_finite() && step > 0.0)
    {
        return Err(Error::argument(format!(
            "spacing: expected rig units above 0, found {step}"
        )));
    }
    let path = toonbend::geom::bez_path(stroke.path());
    let bones = stroke.bones();
    if bones.is_empty() {
        return Ok(Vec::new());
    }
    let starts: Vec<f32> = bones
        .iter()
        .scan(0.0, |at, &b| {
            let start = *at;
            *at += rig.bone(b).length();
            Some(start)
        })
        .collect();
    let place = |x: f64, y: f64| {
        let (x, y) = (x as f32, y as f32);
        let k = starts[1..].partition_point(|&s| s <= x);
        (bones[k], Vec2::new(x - starts[k], y))
    };
    // Where a chain bone starts along the chain's x: a point's chain x from its bone-local x.
    let start_of = |b: BoneId| bones.iter().position(|&c| c == b).map_or(0.0, |k| starts[k]);
    let mut runs: Vec<StrokeRun> = Vec::new();
    kurbo::flatten(path.iter(), f64::from(tolerance), |el| match el {
        PathEl::MoveTo(p) => runs.push(StrokeRun {
            closed: false,
            points: vec![place(p.x, p.y)],
        }),
        PathEl::LineTo(p) => {
            if let Some(run) = runs.last_mut() {
                let from = run
                    .points
                    .last()
                    .map_or(Vec2::ZERO, |&(b, q)| q + Vec2::new(start_of(b), 0.0));
                let to = Vec2::new(p.x as f32, p.y as f32);
                let pieces = spacing.map_or(1, |step| ((to - from).length() / step).ceil().max(1.0) as usize);
                for k in 1..=pieces {
                    let at = from.lerp(to, k as f32 / pieces as f32);
                    run.points.push(place(f64::from(at.x), f64::from(at.y)));
                }
            }
        }
        PathEl::ClosePath => {
            if let Some(run) = runs.last_mut() {
                run.closed = true;
            }
        }
        // The flattener hands out lines only.
        PathEl::QuadTo(..) | PathEl::CurveTo(..) => {}
    });
    Ok(runs)
}
