//! The paper's comparison figures drawn from a rig: Figure 3 (a cycle straight above the same
//! cycle bent, or above several bent rows), its animated form (the two side by side), and
//! Figure 9 (one frame at several largest bends). Each cell is a [`ClipRenderer`] frame framed
//! on the character; a bent row may show a faint ghost of the straight limbs behind its own.

use std::cell::RefCell;
use std::io::Write;

use tiny_skia::Pixmap;

use super::error::{FigureError, new_pixmap};
use super::ghost::Ghost;
use super::sheet::{SheetLayout, SheetStyle, SweepLayout, compose_labelled, compose_sheet, sweep_label};
use super::side_by_side::SideBySide;
use crate::encode::{GifOptions, GifWriter};
use crate::render::{ClipRenderer, RenderError, RenderSettings};
use crate::rig2d::{ClipId, Rig};
use crate::solve::SolveOptions;

/// `count` frames evenly spaced over one cycle of `frames` (all of them when `count` is larger).
#[must_use]
pub fn cycle_frames(frames: usize, count: usize) -> Vec<usize> {
    let count = count.min(frames);
    (0..count).map(|i| i * frames / count).collect()
}

/// The straight and bent renderers of one clip at one cell size: the same framing, so every
/// joint sits on the same pixel in both.
struct Pair<'r> {
    straight: ClipRenderer<'r>,
    bent: ClipRenderer<'r>,
}

impl<'r> Pair<'r> {
    fn new(rig: &'r Rig, clip: ClipId, bent: &SolveOptions, w: u32, h: u32) -> Result<Pair<'r>, RenderError> {
        let settings = RenderSettings::cell(w, h);
        let straight = SolveOptions {
            straight: true,
            ..*bent
        };
        Ok(Pair {
            straight: ClipRenderer::new(rig, clip, &straight, &settings)?,
            bent: ClipRenderer::new(rig, clip, bent, &settings)?,
        })
    }
}

/// Renders inside a closure that cannot fail: the first error is kept and the cell left blank.
struct FirstError(RefCell<Option<RenderError>>);

impl FirstError {
    fn new() -> FirstError {
        FirstError(RefCell::new(None))
    }

    fn cell(&self, r: Result<Pixmap, RenderError>, w: u32, h: u32) -> Pixmap {
        r.unwrap_or_else(|e| {
            self.0.borrow_mut().get_or_insert(e);
            Pixmap::new(w.max(1), h.max(1)).expect("a cell size the layout checked")
        })
    }

    fn finish(self, out: Pixmap) -> Result<Pixmap, FigureError> {
        match self.0.into_inner() {
            Some(e) => Err(FigureError::Render(e)),
            None => Ok(out),
        }
    }
}

/// Figure 3: `count` evenly spaced frames of one cycle of `clip`, straight above bent with
/// `bent` options, laid out by `style` (1600 px wide by default), rows labelled and frame
/// numbers under the cells. [`comparison_rows`] draws other rows.
///
/// # Errors
/// [`FigureError`] for a layout that does not fit or a frame that does not render.
pub fn comparison_sheet(
    rig: &Rig,
    clip: ClipId,
    bent: &SolveOptions,
    count: usize,
    style: &SheetStyle,
) -> Result<Pixmap, FigureError> {
    let rows = [SheetRow::straight(bent), SheetRow::new("bent", bent)];
    comparison_rows(rig, clip, &rows, count, style)
}

/// One row of a comparison sheet.
#[derive(Clone, Debug, PartialEq)]
pub struct SheetRow {
    /// The label at the row's left.
    pub label: String,
    /// How its cells are solved.
    pub options: SolveOptions,
    /// A faint ghost of the straight limbs behind the row's own, so that a bow reads against
    /// the bone it bends from.
    pub ghost: bool,
}

impl SheetRow {
    /// A row labelled `label`, drawn with `options`, without a ghost.
    #[must_use]
    pub fn new(label: &str, options: &SolveOptions) -> SheetRow {
        SheetRow {
            label: label.to_string(),
            options: *options,
            ghost: false,
        }
    }

    /// The straight row of the animation that `options` bend.
    #[must_use]
    pub fn straight(options: &SolveOptions) -> SheetRow {
        let straight = SolveOptions {
            straight: true,
            ..*options
        };
        SheetRow::new("straight", &straight)
    }

    /// The same row with a ghost of the straight limbs (see [`SheetRow::ghost`]).
    #[must_use]
    pub fn with_ghost(mut self, ghost: bool) -> SheetRow {
        self.ghost = ghost;
        self
    }
}

/// Figure 3 with any rows: `count` evenly spaced frames of one cycle of `clip` in each of
/// `rows`, top to bottom, laid out by `style` (whose row labels are the rows'), and wrapped
/// into bands of [`SheetStyle::per_band`] frames. Every row is framed alike, so a joint sits
/// on the same pixel in each.
///
/// # Errors
/// [`FigureError`] for a layout that does not fit or a frame that does not render.
pub fn comparison_rows(
    rig: &Rig,
    clip: ClipId,
    rows: &[SheetRow],
    count: usize,
    style: &SheetStyle,
) -> Result<Pixmap, FigureError> {
    let frames = cycle_frames(rig.clip(clip).frames() as usize, count);
    let style = SheetStyle {
        rows: rows.iter().map(|r| r.label.clone()).collect(),
        ..style.clone()
    };
    let layout = SheetLayout::new(frames.len(), &style)?;
    let (w, h) = (layout.cell_w, layout.cell_h);
    let settings = RenderSettings::cell(w, h);
    let renderers = rows
        .iter()
        .map(|r| ClipRenderer::new(rig, clip, &r.options, &settings))
        .collect::<Result<Vec<_>, _>>()?;
    let ghosts = rows
        .iter()
        .map(|r| {
            r.ghost
                .then(|| Ghost::new(rig, clip, &r.options, w, h))
                .transpose()
        })
        .collect::<Result<Vec<_>, _>>()?;
    let first = FirstError::new();
    let sheet = compose_sheet(&frames, &style, |frame, row, w, h| {
        let cell = renderers[row].frame_pixmap(frame);
        let cell = match &ghosts[row] {
            Some(ghost) => cell.and_then(|mut c| ghost.draw(frame, &mut c).map(|()| c)),
            None => cell,
        };
        first.cell(cell, w, h)
    })?;
    first.finish(sheet)
}

/// The animated comparison: every frame of one cycle of `clip`, straight and bent side by
/// side (each cell `cell_w` x `cell_h`), written to `out` as a looping GIF at the rig's speed
/// with one palette for the whole animation.
///
/// # Errors
/// [`FigureError`] for a bad size, a frame that does not render, or a write that fails.
pub fn comparison_gif<W: Write>(
    rig: &Rig,
    clip: ClipId,
    bent: &SolveOptions,
    cell_w: u32,
    cell_h: u32,
    out: W,
) -> Result<W, FigureError> {
    let side = SideBySide::new(cell_w, cell_h)?;
    let pair = Pair::new(rig, clip, bent, cell_w, cell_h)?;
    let (w, h) = side.size();
    let mut gif = GifWriter::new(out, w, h, rig.fps(), GifOptions::default())?;
    let mut canvas = Pixmap::new(w, h).ok_or(FigureError::BadSize {
        width: w,
        height: h,
        reason: "expected a drawable area",
    })?;
    let (mut left, mut right) = (new_pixmap(cell_w, cell_h)?, new_pixmap(cell_w, cell_h)?);
    for frame in 0..pair.bent.frames() {
        pair.straight.render_frame(frame, &mut left)?;
        pair.bent.render_frame(frame, &mut right)?;
        side.compose_into(&mut canvas, &left, &right)?;
        gif.push(&canvas)?;
    }
    Ok(gif.finish()?)
}

/// Figure 9: frame `frame` of `clip` at each largest bend of `b_max_deg` (degrees), side by
/// side and labelled, framed alike.
///
/// # Errors
/// [`FigureError`] for a bad value, a layout that does not fit or a frame that does not render.
pub fn bmax_sweep(
    rig: &Rig,
    clip: ClipId,
    frame: usize,
    base: &SolveOptions,
    b_max_deg: &[f32],
    style: &SheetStyle,
) -> Result<Pixmap, FigureError> {
    let mut cells = Vec::with_capacity(b_max_deg.len());
    for &b in b_max_deg {
        if !(b.is_finite() && (0.0..=180.0).contains(&b)) {
            return Err(FigureError::BadAngle(b));
        }
        let mut options = *base;
        options.tuning.b_max = Some(b.to_radians());
        cells.push((sweep_label(b), options));
    }
    option_sweep(rig, clip, frame, &cells, style)
}

/// A sweep of any solve setting: the same frame solved with each of `cells`' options, left
/// to right, each under its label (as [`bmax_sweep`] does for the largest bend).
pub fn option_sweep(
    rig: &Rig,
    clip: ClipId,
    frame: usize,
    cells: &[(String, SolveOptions)],
    style: &SheetStyle,
) -> Result<Pixmap, FigureError> {
    let layout = SweepLayout::new(cells.len(), style)?;
    let settings = RenderSettings::cell(layout.cell_w, layout.cell_h);
    let mut renderers = Vec::with_capacity(cells.len());
    for (_, options) in cells {
        renderers.push(ClipRenderer::new(rig, clip, options, &settings)?);
    }
    let labels: Vec<String> = cells.iter().map(|c| c.0.clone()).collect();
    let first = FirstError::new();
    let sheet = compose_labelled(&labels, style, |i, w, h| {
        first.cell(renderers[i].frame_pixmap(frame), w, h)
    })?;
    first.finish(sheet)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cycle_frames_are_evenly_spaced_within_the_cycle() {
        assert_eq!(cycle_frames(28, 7), vec![0, 4, 8, 12, 16, 20, 24]);
        assert_eq!(cycle_frames(3, 10), vec![0, 1, 2]);
        assert_eq!(cycle_frames(28, 10).last(), Some(&25));
    }
}
