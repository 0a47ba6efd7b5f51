//! Two frames side by side, each under its label, for the animated straight/bent comparison.
//!
//! The background and labels are drawn once into a template; each frame then costs a copy of
//! the template and of the two cells.

use tiny_skia::{Pixmap, PixmapPaint, Transform};

use super::colours;
use super::error::{FigureError, check_cell, new_pixmap};
use super::text::{Align, Font, TextStyle};

/// Lays out and composes `left | right` frames of one size with a label above each.
#[derive(Clone, Debug)]
pub struct SideBySide {
    cell_w: u32,
    cell_h: u32,
    margin: u32,
    gap: u32,
    label_h: u32,
    template: Pixmap,
}

impl SideBySide {
    /// Straight on the left, bent on the right, for cells of `cell_w` x `cell_h`.
    pub fn new(cell_w: u32, cell_h: u32) -> Result<SideBySide, FigureError> {
        SideBySide::with_labels(cell_w, cell_h, "straight", "bent")
    }

    /// Any two labels. Type size, margins and gap follow the cell width.
    pub fn with_labels(cell_w: u32, cell_h: u32, left: &str, right: &str) -> Result<SideBySide, FigureError> {
        if cell_w == 0 || cell_h == 0 || cell_w > 8192 || cell_h > 8192 {
            return Err(FigureError::BadSize {
                width: cell_w,
                height: cell_h,
                reason: "a side-by-side cell must be from 1x1 to 8192x8192 pixels",
            });
        }
        let label_px = (cell_w as f32 * 0.065).clamp(12.0, 44.0);
        let margin = (cell_w / 32).max(4);
        let gap = (cell_w / 48).max(3);
        let label_h = (label_px * 1.8).round() as u32;
        let width = 2 * margin + 2 * cell_w + gap;
        let height = 2 * margin + label_h + cell_h;
        let mut template = new_pixmap(width, height)?;
        template.fill(colours::paper());
        let font = Font::ubuntu_light();
        let style = TextStyle::new(label_px, colours::ink()).aligned(Align::Center);
        let baseline = margin as f32 + (label_h as f32 + font.ascent(label_px) * 0.75) / 2.0;
        for (i, text) in [left, right].into_iter().enumerate() {
            let centre = (margin + i as u32 * (cell_w + gap)) as f32 + cell_w as f32 / 2.0;
            font.draw(&mut template, text, centre, baseline, &style);
        }
        // A one-pixel rule down the middle of the gap.
        if let Some(rule) = tiny_skia::Rect::from_xywh(
            (margin + cell_w + gap / 2) as f32,
            margin as f32,
            1.0,
            (label_h + cell_h) as f32,
        ) {
            let mut paint = tiny_skia::Paint::default();
            paint.set_color(colours::rule());
            template.fill_rect(rule, &paint, Transform::identity(), None);
        }
        Ok(SideBySide {
            cell_w,
            cell_h,
            margin,
            gap,
            label_h,
            template,
        })
    }

    /// The composed frame's `(width, height)`.
    #[must_use]
    pub fn size(&self) -> (u32, u32) {
        (self.template.width(), self.template.height())
    }

    /// The top-left corner of the left (0) or right (1) cell.
    #[must_use]
    pub fn cell_origin(&self, side: u32) -> (u32, u32) {
        (
            self.margin + side.min(1) * (self.cell_w + self.gap),
            self.margin + self.label_h,
        )
    }

    /// Both frames composed into a new pixmap of [`SideBySide::size`].
    pub fn compose(&self, left: &Pixmap, right: &Pixmap) -> Result<Pixmap, FigureError> {
        let mut out = self.template.clone();
        self.place(&mut out, left, right)?;
        Ok(out)
    }

    /// Both frames composed into `out`, reusing its memory (it is resized if needed).
    pub fn compose_into(&self, out: &mut Pixmap, left: &Pixmap, right: &Pixmap) -> Result<(), FigureError> {
        if out.width() == self.template.width() && out.height() == self.template.height() {
            out.data_mut().copy_from_slice(self.template.data());
        } else {
            *out = self.template.clone();
        }
        self.place(out, left, right)
    }

    fn place(&self, out: &mut Pixmap, left: &Pixmap, right: &Pixmap) -> Result<(), FigureError> {
        for (side, (cell, name)) in [(left, "left"), (right, "right")].into_iter().enumerate() {
            check_cell(|| format!("the {name} frame"), cell, self.cell_w, self.cell_h)?;
            let (x, y) = self.cell_origin(side as u32);
            if cell.pixels().iter().all(|p| p.alpha() == 255) {
                // Over an opaque cell, source-over is a copy: row by row, without the pipeline.
                copy_rows(out, cell, x, y);
                continue;
            }
            out.draw_pixmap(
                x as i32,
                y as i32,
                cell.as_ref(),
                &PixmapPaint::default(),
                Transform::identity(),
                None,
            );
        }
        Ok(())
    }
}

/// Copies `cell` into `out` with its top-left corner at `(x, y)`; the cell fits (checked by
/// the layout).
fn copy_rows(out: &mut Pixmap, cell: &Pixmap, x: u32, y: u32) {
    let (row, stride) = (cell.width() as usize * 4, out.width() as usize * 4);
    let start = y as usize * stride + x as usize * 4;
    let dst = out.data_mut();
    for (i, src) in cell.data().chunks_exact(row).enumerate() {
        let at = start + i * stride;
        dst[at..at + row].copy_from_slice(src);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tiny_skia::Color;

    fn flat(w: u32, h: u32, c: Color) -> Pixmap {
        let mut p = Pixmap::new(w, h).unwrap();
        p.fill(c);
        p
    }

    fn rgb(p: &Pixmap, x: u32, y: u32) -> [u8; 3] {
        let c = p.pixel(x, y).unwrap();
        [c.red(), c.green(), c.blue()]
    }

    #[test]
    fn opaque_cells_are_copied_as_the_pipeline_would_draw_them_and_translucent_ones_blended() {
        let sbs = SideBySide::new(37, 21).unwrap();
        let mut left = flat(37, 21, Color::from_rgba8(10, 20, 30, 255));
        for (i, p) in left.pixels_mut().iter_mut().enumerate() {
            let v = (i * 7 % 256) as u8;
            *p = tiny_skia::PremultipliedColorU8::from_rgba(v, 255 - v, v / 3, 255).unwrap();
        }
        let right = flat(37, 21, Color::from_rgba8(200, 0, 0, 128));
        let out = sbs.compose(&left, &right).unwrap();
        let mut want = sbs.template.clone();
        for (side, cell) in [&left, &right].into_iter().enumerate() {
            let (x, y) = sbs.cell_origin(side as u32);
            want.draw_pixmap(
                x as i32,
                y as i32,
                cell.as_ref(),
                &PixmapPaint::default(),
                Transform::identity(),
                None,
            );
        }
        assert_eq!(out.data(), want.data());
    }

    #[test]
    fn frames_land_in_their_halves_under_labels() {
        let sbs = SideBySide::new(256, 200).unwrap();
        let (w, h) = sbs.size();
        let red = flat(256, 200, Color::from_rgba8(255, 0, 0, 255));
        let blue = flat(256, 200, Color::from_rgba8(0, 0, 255, 255));
        let out = sbs.compose(&red, &blue).unwrap();
        if let Some(dir) = std::env::var_os("TOONBEND_FIGURE_DIR") {
            let png = crate::encode::encode_png(&out, crate::encode::PngCompression::Fast).unwrap();
            std::fs::write(std::path::Path::new(&dir).join("side_by_side_dummy.png"), png).unwrap();
        }
        assert_eq!((out.width(), out.height()), (w, h));
        assert!(w > 512 && h > 200);
        let (lx, ly) = sbs.cell_origin(0);
        let (rx, ry) = sbs.cell_origin(1);
        assert_eq!(ly, ry);
        assert!(rx >= lx + 256);
        assert_eq!(rgb(&out, lx, ly), [255, 0, 0]);
        assert_eq!(rgb(&out, lx + 255, ly + 199), [255, 0, 0]);
        assert_eq!(rgb(&out, rx, ry), [0, 0, 255]);
        assert_eq!(rgb(&out, rx + 255, ry + 199), [0, 0, 255]);
        assert_ne!(rgb(&out, lx + 256, ly), [255, 0, 0]);
        assert_ne!(rgb(&out, rx - 1, ry), [0, 0, 255]);
        // Each label draws ink above its own cell.
        let ink_above = |x0: u32| {
            (x0..x0 + 256)
                .flat_map(|x| (0..ly).map(move |y| (x, y)))
                .filter(|&(x, y)| rgb(&out, x, y)[0] < 120)
                .count()
        };
        assert!(ink_above(lx) > 30 && ink_above(rx) > 30);
        // "straight" is the longer word.
        assert!(ink_above(lx) > ink_above(rx));
    }

    #[test]
    fn compose_into_reuses_and_matches_compose() {
        let sbs = SideBySide::with_labels(64, 48, "a", "b").unwrap();
        let l = flat(64, 48, Color::from_rgba8(10, 20, 30, 255));
        let r = flat(64, 48, Color::from_rgba8(200, 100, 0, 255));
        let once = sbs.compose(&l, &r).unwrap();
        let mut reused = Pixmap::new(1, 1).unwrap();
        sbs.compose_into(&mut reused, &r, &l).unwrap();
        sbs.compose_into(&mut reused, &l, &r).unwrap();
        assert_eq!(once.data(), reused.data());
    }

    #[test]
    fn wrong_sizes_are_errors() {
        assert!(SideBySide::new(0, 10).is_err());
        let sbs = SideBySide::new(32, 32).unwrap();
        let ok = flat(32, 32, Color::WHITE);
        let bad = flat(31, 32, Color::WHITE);
        assert!(matches!(
            sbs.compose(&ok, &bad),
            Err(FigureError::WrongCellSize { .. })
        ));
    }
}
