//! The atlas page: each stroke's straight art in a cell of its own, packed in shelves, painted
//! through the one composition (`paint_strokes` into the tiny-skia painter), and the `.atlas`
//! text that names every cell.

use glam::Vec2;
use tiny_skia::{Pixmap, Transform};

use super::error::SpineExportError;
use crate::geom::{Bounds, DeformedStroke};
use crate::render::{Painter, PixmapPainter, paint_strokes};

/// Free pixels round each cell's art, so that no sample of one cell reaches the next.
const PAD: u32 = 2;

/// The widest and tallest page written.
pub(super) const MAX_PAGE: u32 = 8192;

/// One stroke's place on the page.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Cell {
    /// The art's box in Spine's local axes of the chain (y mirrored for a y-down rig), grown to
    /// whole pixels.
    min: Vec2,
    max: Vec2,
    /// Its size in pixels.
    width: u32,
    height: u32,
    /// Its top-left pixel on the page.
    x: u32,
    y: u32,
}

impl Cell {
    /// The cell of art whose box (chain-local, toonbend's axes) is `bounds`, drawn at
    /// `texels` pixels per unit; `m` mirrors y (-1 for a y-down rig).
    pub(super) fn of(bounds: Bounds, m: f32, texels: f32) -> Cell {
        let (y0, y1) = if m > 0.0 {
            (bounds.min.y, bounds.max.y)
        } else {
            (-bounds.max.y, -bounds.min.y)
        };
        let pad = PAD as f32 / texels;
        let min = Vec2::new(bounds.min.x - pad, y0 - pad);
        let size = Vec2::new(bounds.max.x + pad, y1 + pad) - min;
        let width = (size.x * texels).ceil().max(1.0) as u32;
        let height = (size.y * texels).ceil().max(1.0) as u32;
        Cell {
            min,
            max: min + Vec2::new(width as f32, height as f32) / texels,
            width,
            height,
            x: 0,
            y: 0,
        }
    }

    /// The cell's box in the bone's Spine axes.
    pub(super) fn local_bounds(&self) -> (Vec2, Vec2) {
        (self.min, self.max)
    }
}

/// The page.
pub(super) struct Atlas {
    width: u32,
    height: u32,
    texels: f32,
}

impl Atlas {
    /// Places every cell on one page, tallest first, in shelves about as wide as the page is
    /// tall.
    pub(super) fn pack<'c>(
        cells: impl Iterator<Item = &'c mut Cell>,
        texels: f32,
    ) -> Result<Atlas, SpineExportError> {
        let mut cells: Vec<&mut Cell> = cells.collect();
        let area: u64 = cells
            .iter()
            .map(|c| u64::from(c.width + PAD) * u64::from(c.height + PAD))
            .sum();
        let widest = cells.iter().map(|c| c.width + PAD).max().unwrap_or(1);
        let side = ((area as f64).sqrt() * 1.1).ceil() as u32;
        let width = side.max(widest).next_power_of_two();
        cells.sort_by_key(|c| std::cmp::Reverse(c.height));
        let (mut x, mut y, mut shelf) = (PAD, PAD, 0);
        for c in cells {
            if x + c.width + PAD > width {
                x = PAD;
                y += shelf + PAD;
                shelf = 0;
            }
            c.x = x;
            c.y = y;
            x += c.width + PAD;
            shelf = shelf.max(c.height);
        }
        let height = (y + shelf + PAD).next_power_of_two();
        if width > MAX_PAGE || height > MAX_PAGE {
            return Err(SpineExportError::PageTooLarge {
                width,
                height,
                most: MAX_PAGE,
            });
        }
        Ok(Atlas {
            width,
            height,
            texels,
        })
    }

    /// Where a point of a cell's art (Spine axes, y up) is in its region, as a fraction of
    /// the region's size from its top-left corner: a mesh's `uvs` are relative to its region,
    /// which the runtime finds on the page through the atlas.
    pub(super) fn uv(&self, cell: &Cell, p: Vec2) -> Vec2 {
        Vec2::new(
            (p.x - cell.min.x) * self.texels / cell.width as f32,
            (cell.max.y - p.y) * self.texels / cell.height as f32,
        )
    }

    /// The page: every stroke drawn straight in its cell, once, with its ink.
    pub(super) fn paint<'s>(
        &self,
        strokes: impl Iterator<Item = (&'s DeformedStroke, &'s Cell)>,
        m: f32,
    ) -> Pixmap {
        let mut page = Pixmap::new(self.width, self.height).expect("a page within MAX_PAGE");
        {
            let mut target = page.as_mut();
            let mut painter = PixmapPainter::new(&mut target);
            for (stroke, cell) in strokes {
                // Chain-local (toonbend's axes) to page pixels: y mirrored into Spine's axes,
                // then flipped to the page's y down.
                let t = self.texels;
                let to_page = Transform::from_row(
                    t,
                    0.0,
                    0.0,
                    -m * t,
                    cell.x as f32 - cell.min.x * t,
                    cell.y as f32 + cell.max.y * t,
                );
                painter.begin_group("stroke", to_page);
                paint_strokes(std::slice::from_ref(stroke), &mut painter);
                painter.end_group();
            }
        }
        page
    }

    /// The `.atlas` text: the page, then each region's name and bounds.
    pub(super) fn text<'c>(&self, page: &str, regions: impl Iterator<Item = (String, &'c Cell)>) -> String {
        let mut s = format!(
            "{page}\nsize: {},{}\nfilter: Linear,Linear\n",
            self.width, self.height
        );
        for (name, c) in regions {
            s.push_str(&format!(
                "{name}\nbounds: {},{},{},{}\n",
                c.x, c.y, c.width, c.height
            ));
        }
        s
    }
}
