//! The Figure 3 sheet (a strip of frames in labelled rows: straight above bent, or more rows)
//! and the Figure 9 sweep (one frame at several `b_max` values side by side), laid out around
//! cells that a closure renders. A long strip may wrap into bands of rows, one under another.
//!
//! The layout is plain arithmetic ([`SheetLayout`], [`SweepLayout`]); the composition asks the
//! closure for each cell at the layout's cell size and copies it into place.

use tiny_skia::{Color, Paint, Pixmap, PixmapPaint, Rect, Transform};

use super::colours;
use super::error::{FigureError, check_cell, new_pixmap};
use super::text::{Align, Font, TextStyle};

/// The width the default sizes are chosen for.
const BASE_WIDTH: f32 = 1600.0;
/// The smallest cell worth drawing.
const MIN_CELL: u32 = 16;
/// The largest output side, against runaway memory.
const MAX_SIDE: u32 = 16384;

/// How a sheet or sweep looks. Sizes in pixels; [`SheetStyle::for_width`] scales them all.
#[derive(Clone, Debug, PartialEq)]
pub struct SheetStyle {
    /// The width of the whole image. Default 1600.
    pub width: u32,
    /// A cell's height over its width. Default 1.3 (a standing character with its ground).
    pub cell_aspect: f32,
    /// Space around everything. Default 24.
    pub margin: u32,
    /// Space between neighbouring cells. Default 8.
    pub gap: u32,
    /// Space between the two rows of a sheet. Default 16.
    pub row_gap: u32,
    /// Row labels ("straight", "bent") and sweep labels. Default 30.
    pub label_px: f32,
    /// Frame numbers under the cells. Default 22.
    pub number_px: f32,
    /// An optional title above everything. Default none.
    pub title: Option<String>,
    /// The sheet's rows, top to bottom: the label of each. Default `straight`, `bent`.
    pub rows: Vec<String>,
    /// Frames in one band of rows; the strip wraps into bands under one another. Default 0:
    /// every frame in one band.
    pub per_band: usize,
    /// Title size. Default 34.
    pub title_px: f32,
    /// Background. Default [`super::paper`] (`#f6f1e7`).
    pub background: Color,
    /// Labels. Default [`super::ink`].
    pub ink: Color,
    /// Frame numbers. Default [`super::muted`].
    pub muted: Color,
    /// The thin separators. Default [`super::rule`].
    pub rule: Color,
}

impl Default for SheetStyle {
    fn default() -> Self {
        SheetStyle::for_width(1600)
    }
}

impl SheetStyle {
    /// The default look scaled for an image `width` pixels wide.
    #[must_use]
    pub fn for_width(width: u32) -> SheetStyle {
        let k = width as f32 / BASE_WIDTH;
        let px = |v: f32| (v * k).round().max(1.0) as u32;
        SheetStyle {
            width,
            cell_aspect: 1.3,
            margin: px(24.0),
            gap: px(8.0),
            row_gap: px(16.0),
            label_px: (30.0 * k).max(9.0),
            number_px: (22.0 * k).max(8.0),
            title: None,
            rows: vec!["straight".into(), "bent".into()],
            per_band: 0,
            title_px: (34.0 * k).max(10.0),
            background: colours::paper(),
            ink: colours::ink(),
            muted: colours::muted(),
            rule: colours::rule(),
        }
    }

    fn title_height(&self) -> u32 {
        match &self.title {
            Some(_) => (self.title_px * 1.7).round() as u32,
            None => 0,
        }
    }

    fn caption_height(&self, px: f32) -> u32 {
        (px * 1.7).round() as u32
    }
}

/// Where everything of a sheet goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SheetLayout {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Cells per row.
    pub columns: u32,
    /// Rows in a band (the style's rows).
    pub rows: u32,
    /// Bands of rows, one under another.
    pub bands: u32,
    /// Cell width, as the closure is asked for.
    pub cell_w: u32,
    /// Cell height, as the closure is asked for.
    pub cell_h: u32,
    /// The left edge of the first column.
    pub grid_left: u32,
    /// The top of the straight row.
    pub grid_top: u32,
    /// The right end of the row labels (they are right-aligned to it).
    pub label_right: u32,
    /// Cell-to-cell step across.
    pub step_x: u32,
    /// Row-to-row step down within a band (cell, frame numbers and the gap between rows).
    pub step_y: u32,
    /// Band-to-band step down.
    pub band_step: u32,
    /// Height under a cell that holds its frame number.
    pub number_h: u32,
}

impl SheetLayout {
    /// The layout of `frames` frames in the style's rows, wrapped into bands of
    /// [`SheetStyle::per_band`] frames.
    pub fn new(frames: usize, style: &SheetStyle) -> Result<SheetLayout, FigureError> {
        let frames = u32::try_from(frames)
            .ok()
            .filter(|&c| c > 0)
            .ok_or(FigureError::Empty("no frames"))?;
        let rows = u32::try_from(style.rows.len())
            .ok()
            .filter(|&r| r > 0)
            .ok_or(FigureError::Empty("no rows"))?;
        let columns = match u32::try_from(style.per_band) {
            Ok(0) | Err(_) => frames,
            Ok(per) => per.min(frames),
        };
        let bands = frames.div_ceil(columns);
        check_aspect(style)?;
        let font = Font::ubuntu_light();
        let label_w = style
            .rows
            .iter()
            .map(String::as_str)
            .chain(["frame"])
            .map(|t| font.measure(t, style.label_px))
            .fold(0.0f32, f32::max)
            .ceil() as u32;
        let pad = (style.label_px * 0.6).round() as u32;
        let label_right = style.margin + label_w;
        let fixed = label_right + pad + style.margin + (columns - 1) * style.gap;
        let cell_w = style.width.checked_sub(fixed).map_or(0, |free| free / columns);
        if cell_w < MIN_CELL {
            return Err(too_narrow(style.width, columns));
        }
        // The pixels that do not divide evenly go to the left, to centre the grid.
        let used = cell_w * columns + (columns - 1) * style.gap;
        let grid_left = label_right + pad + (style.width - fixed - cell_w * columns) / 2;
        debug_assert!(grid_left + used + style.margin <= style.width);
        let cell_h = (cell_w as f32 * style.cell_aspect).round().max(1.0) as u32;
        let number_h = style.caption_height(style.number_px);
        let grid_top = style.margin + style.title_height();
        let step_y = cell_h + number_h + style.row_gap;
        // A band is its rows; bands are kept apart by twice the gap between rows.
        let band_h = rows * (cell_h + number_h) + (rows - 1) * style.row_gap;
        let band_step = band_h + 3 * style.row_gap;
        let height = grid_top + bands * band_h + (bands - 1) * 3 * style.row_gap + style.margin;
        check_side(style.width, height)?;
        Ok(SheetLayout {
            width: style.width,
            height,
            columns,
            rows,
            bands,
            cell_w,
            cell_h,
            grid_left,
            grid_top,
            label_right,
            step_x: cell_w + style.gap,
            step_y,
            band_step,
            number_h,
        })
    }

    /// The top-left corner of the cell in `row` and `column`, counting rows down the whole
    /// sheet: row `b * rows + r` is row `r` of band `b` (with the default rows and one band,
    /// 0 straight and 1 bent).
    #[must_use]
    pub fn cell_origin(&self, row: u32, column: u32) -> (u32, u32) {
        let (band, r) = (row / self.rows, row % self.rows);
        (
            self.grid_left + column * self.step_x,
            self.grid_top + band * self.band_step + r * self.step_y,
        )
    }

    /// The sheet row and the column of the `i`th frame in `row` of the style's rows.
    #[must_use]
    pub fn place_of(&self, i: usize, row: u32) -> (u32, u32) {
        let (band, column) = (i as u32 / self.columns, i as u32 % self.columns);
        (band * self.rows + row, column)
    }

    /// The baseline of the frame numbers under `row`.
    #[must_use]
    pub fn number_baseline(&self, row: u32, number_px: f32) -> f32 {
        let (_, top) = self.cell_origin(row, 0);
        let font = Font::ubuntu_light();
        // Centre the digits' height (about the ascent) in the band under the cell.
        (top + self.cell_h) as f32 + (self.number_h as f32 + font.ascent(number_px) * 0.75) / 2.0
    }
}

fn check_aspect(style: &SheetStyle) -> Result<(), FigureError> {
    if style.cell_aspect.is_finite() && style.cell_aspect > 0.01 && style.cell_aspect < 100.0 {
        Ok(())
    } else {
        Err(FigureError::BadSize {
            width: style.width,
            height: 0,
            reason: "the cell aspect (height over width) must be from 0.01 to 100",
        })
    }
}

fn check_side(width: u32, height: u32) -> Result<(), FigureError> {
    if width <= MAX_SIDE && height <= MAX_SIDE {
        Ok(())
    } else {
        Err(FigureError::BadSize {
            width,
            height,
            reason: "a figure side must be at most 16384 pixels",
        })
    }
}

fn too_narrow(width: u32, columns: u32) -> FigureError {
    FigureError::BadSize {
        width,
        height: 0,
        reason: if columns > 1 {
            "too narrow for that many cells (each needs 16 pixels or more)"
        } else {
            "too narrow for a cell of 16 pixels"
        },
    }
}

fn fill(pixmap: &mut Pixmap, x: f32, y: f32, w: f32, h: f32, color: Color) {
    let Some(rect) = Rect::from_xywh(x, y, w, h) else {
        return;
    };
    let mut paint = Paint::default();
    paint.set_color(color);
    paint.anti_alias = false;
    pixmap.fill_rect(rect, &paint, Transform::identity(), None);
}

fn place(canvas: &mut Pixmap, cell: &Pixmap, x: u32, y: u32) {
    canvas.draw_pixmap(
        x as i32,
        y as i32,
        cell.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}

/// The Figure 3 sheet: `frames` left to right in each of the style's rows (straight above
/// bent by default), wrapped into bands of [`SheetStyle::per_band`] frames.
///
/// `cell(frame, row, cell_w, cell_h)` is called row by row (`row` indexes the style's rows)
/// and must return a pixmap of exactly `cell_w` x `cell_h`.
pub fn compose_sheet(
    frames: &[usize],
    style: &SheetStyle,
    mut cell: impl FnMut(usize, usize, u32, u32) -> Pixmap,
) -> Result<Pixmap, FigureError> {
    let layout = SheetLayout::new(frames.len(), style)?;
    let mut canvas = new_pixmap(layout.width, layout.height)?;
    canvas.fill(style.background);
    let font = Font::ubuntu_light();
    draw_title(&mut canvas, style, font);
    let label = TextStyle::new(style.label_px, style.ink).aligned(Align::Right);
    let number = TextStyle::new(style.number_px, style.muted).aligned(Align::Center);
    let caption = TextStyle::new(style.number_px, style.muted).aligned(Align::Right);
    for (r, name) in style.rows.iter().enumerate() {
        for (i, &frame) in frames.iter().enumerate() {
            let (row, col) = layout.place_of(i, r as u32);
            let pix = cell(frame, r, layout.cell_w, layout.cell_h);
            check_cell(
                || format!("the {name} cell of frame {frame}"),
                &pix,
                layout.cell_w,
                layout.cell_h,
            )?;
            let (x, y) = layout.cell_origin(row, col);
            place(&mut canvas, &pix, x, y);
            let centre = x as f32 + layout.cell_w as f32 / 2.0;
            font.draw(
                &mut canvas,
                &frame.to_string(),
                centre,
                layout.number_baseline(row, style.number_px),
                &number,
            );
        }
        for band in 0..layout.bands {
            let row = band * layout.rows + r as u32;
            let (_, top) = layout.cell_origin(row, 0);
            let mid = top as f32 + layout.cell_h as f32 / 2.0 + font.ascent(style.label_px) * 0.35;
            font.draw(&mut canvas, name, layout.label_right as f32, mid, &label);
            font.draw(
                &mut canvas,
                "frame",
                layout.label_right as f32,
                layout.number_baseline(row, style.number_px),
                &caption,
            );
        }
    }
    for band in 0..layout.bands {
        let cells = (frames.len() as u32 - band * layout.columns).min(layout.columns);
        draw_separators(&mut canvas, &layout, style, band, cells);
    }
    Ok(canvas)
}

fn draw_title(canvas: &mut Pixmap, style: &SheetStyle, font: &Font) {
    if let Some(title) = &style.title {
        let baseline = style.margin as f32 + font.ascent(style.title_px);
        font.draw(
            canvas,
            title,
            style.margin as f32,
            baseline,
            &TextStyle::new(style.title_px, style.ink),
        );
    }
}

/// One-pixel rules in the middle of the gaps between the first `cells` columns of `band` and
/// between its rows.
fn draw_separators(canvas: &mut Pixmap, layout: &SheetLayout, style: &SheetStyle, band: u32, cells: u32) {
    let line = (layout.width as f32 / BASE_WIDTH).round().max(1.0);
    let first = band * layout.rows;
    let (left, top) = layout.cell_origin(first, 0);
    let right = left + cells * layout.step_x - style.gap;
    let bottom = top + (layout.rows - 1) * layout.step_y + layout.cell_h + layout.number_h;
    for col in 1..cells {
        let x = layout.cell_origin(first, col).0 as f32 - style.gap as f32 / 2.0 - line / 2.0;
        fill(
            canvas,
            x.round(),
            top as f32,
            line,
            (bottom - top) as f32,
            style.rule,
        );
    }
    for r in 1..layout.rows {
        let (_, row_top) = layout.cell_origin(first + r, 0);
        let y = row_top as f32 - style.row_gap as f32 / 2.0 - line / 2.0;
        fill(
            canvas,
            style.margin as f32,
            y.round(),
            (right - style.margin) as f32,
            line,
            style.rule,
        );
    }
}

/// Where everything of a sweep goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SweepLayout {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Number of values.
    pub columns: u32,
    /// Cell width, as the closure is asked for.
    pub cell_w: u32,
    /// Cell height, as the closure is asked for.
    pub cell_h: u32,
    /// The left edge of the first cell.
    pub grid_left: u32,
    /// The top of the cells.
    pub grid_top: u32,
    /// Cell-to-cell step across.
    pub step_x: u32,
    /// Height under a cell that holds its label.
    pub label_h: u32,
}

impl SweepLayout {
    /// The layout of `columns` cells in one row.
    pub fn new(columns: usize, style: &SheetStyle) -> Result<SweepLayout, FigureError> {
        let columns = u32::try_from(columns)
            .ok()
            .filter(|&c| c > 0)
            .ok_or(FigureError::Empty("no b_max values"))?;
        check_aspect(style)?;
        let fixed = 2 * style.margin + (columns - 1) * style.gap;
        let cell_w = style.width.checked_sub(fixed).map_or(0, |free| free / columns);
        if cell_w < MIN_CELL {
            return Err(too_narrow(style.width, columns));
        }
        let grid_left = style.margin + (style.width - fixed - cell_w * columns) / 2;
        let cell_h = (cell_w as f32 * style.cell_aspect).round().max(1.0) as u32;
        let label_h = style.caption_height(style.label_px);
        let grid_top = style.margin + style.title_height();
        let height = grid_top + cell_h + label_h + style.margin;
        check_side(style.width, height)?;
        Ok(SweepLayout {
            width: style.width,
            height,
            columns,
            cell_w,
            cell_h,
            grid_left,
            grid_top,
            step_x: cell_w + style.gap,
            label_h,
        })
    }

    /// The top-left corner of cell `column`.
    #[must_use]
    pub fn cell_origin(&self, column: u32) -> (u32, u32) {
        (self.grid_left + column * self.step_x, self.grid_top)
    }
}

/// The label of a sweep cell: `b_max = 20°`, and `(straight)` at zero.
#[must_use]
pub fn sweep_label(b_max_deg: f32) -> String {
    let value = if b_max_deg.fract() == 0.0 {
        format!("{b_max_deg:.0}")
    } else {
        format!("{b_max_deg:.1}")
    };
    if b_max_deg == 0.0 {
        format!("b_max = {value}\u{b0} (straight)")
    } else {
        format!("b_max = {value}\u{b0}")
    }
}

/// The Figure 9 sweep: the same frame at each of `b_max_deg`, left to right, each labelled.
///
/// `cell(b_max_deg, cell_w, cell_h)` must return a pixmap of exactly `cell_w` x `cell_h`.
pub fn compose_sweep(
    b_max_deg: &[f32],
    style: &SheetStyle,
    mut cell: impl FnMut(f32, u32, u32) -> Pixmap,
) -> Result<Pixmap, FigureError> {
    if let Some(&bad) = b_max_deg
        .iter()
        .find(|b| !(b.is_finite() && (0.0..=180.0).contains(*b)))
    {
        return Err(FigureError::BadAngle(bad));
    }
    let labels: Vec<String> = b_max_deg.iter().map(|&b| sweep_label(b)).collect();
    compose_labelled(&labels, style, |i, w, h| cell(b_max_deg[i], w, h))
}

/// A sweep of any setting: one cell per label, left to right, each labelled under it.
///
/// `cell(index, cell_w, cell_h)` must return a pixmap of exactly `cell_w` x `cell_h`.
pub fn compose_labelled(
    labels: &[String],
    style: &SheetStyle,
    mut cell: impl FnMut(usize, u32, u32) -> Pixmap,
) -> Result<Pixmap, FigureError> {
    let layout = SweepLayout::new(labels.len(), style)?;
    let mut canvas = new_pixmap(layout.width, layout.height)?;
    canvas.fill(style.background);
    let font = Font::ubuntu_light();
    draw_title(&mut canvas, style, font);
    let label = TextStyle::new(style.label_px, style.ink).aligned(Align::Center);
    let line = (layout.width as f32 / BASE_WIDTH).round().max(1.0);
    for (i, text) in labels.iter().enumerate() {
        let col = i as u32;
        let pix = cell(i, layout.cell_w, layout.cell_h);
        check_cell(
            || format!("the cell of {text}"),
            &pix,
            layout.cell_w,
            layout.cell_h,
        )?;
        let (x, y) = layout.cell_origin(col);
        place(&mut canvas, &pix, x, y);
        let baseline =
            (y + layout.cell_h) as f32 + (layout.label_h as f32 + font.ascent(style.label_px) * 0.75) / 2.0;
        font.draw(
            &mut canvas,
            text,
            x as f32 + layout.cell_w as f32 / 2.0,
            baseline,
            &label,
        );
        if col > 0 {
            let sx = x as f32 - style.gap as f32 / 2.0 - line / 2.0;
            fill(
                &mut canvas,
                sx.round(),
                y as f32,
                line,
                (layout.cell_h + layout.label_h) as f32,
                style.rule,
            );
        }
    }
    Ok(canvas)
}

#[cfg(test)]
#[path = "sheet_tests.rs"]
mod tests;
