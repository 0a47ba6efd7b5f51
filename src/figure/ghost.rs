//! A faint ghost of the straight limbs behind a bent figure cell, so that a bow reads against
//! the bone it bends from.
//!
//! The cell is drawn as usual; the straight character is then laid over it as a pale, flat
//! silhouette, and the bent character over that again. The ghost so shows only where the
//! straight limbs leave the bent ones: behind them, on the background.

use tiny_skia::{Pixmap, PixmapPaint, PremultipliedColorU8, Transform};

use crate::render::{ClipRenderer, RenderError, RenderSettings};
use crate::rig2d::{ClipId, Rgba, Rig};
use crate::solve::SolveOptions;

/// How opaque the ghost is: faint enough to sit behind the art, dark enough to read at the
/// size a README shows a sheet.
const GHOST_ALPHA: f32 = 0.22;

/// The ghost's flat colour: the ink, so it reads as a pencil line under the drawing.
const GHOST_INK: [u8; 3] = [0x1d, 0x1a, 0x1f];

/// The two character layers a ghosted cell needs, on clear backgrounds with the cell's camera.
pub(crate) struct Ghost<'r> {
    straight: ClipRenderer<'r>,
    bent: ClipRenderer<'r>,
}

impl<'r> Ghost<'r> {
    /// The layers of a `w` x `h` cell of `clip` bent with `options`.
    pub(crate) fn new(
        rig: &'r Rig,
        clip: ClipId,
        options: &SolveOptions,
        w: u32,
        h: u32,
    ) -> Result<Ghost<'r>, RenderError> {
        // No background, ground or shadows: the character alone. The camera depends on the
        // size, framing and margin only, so it is the cell's own.
        let settings = RenderSettings {
            background: Rgba::parse("#00000000").expect("a colour"),
            ground: None,
            shadows: false,
            ..RenderSettings::cell(w, h)
        };
        let straight = SolveOptions {
            straight: true,
            ..*options
        };
        Ok(Ghost {
            straight: ClipRenderer::new(rig, clip, &straight, &settings)?,
            bent: ClipRenderer::new(rig, clip, options, &settings)?,
        })
    }

    /// Lays the ghost of `frame` into `cell` (already drawn bent), then the bent character
    /// over it.
    pub(crate) fn draw(&self, frame: usize, cell: &mut Pixmap) -> Result<(), RenderError> {
        let mut straight = self.straight.frame_pixmap(frame)?;
        for p in straight.pixels_mut() {
            let a = (f32::from(p.alpha()) * GHOST_ALPHA).round() as u8;
            let tint = |c: u8| (u16::from(c) * u16::from(a) / 255) as u8;
            *p = PremultipliedColorU8::from_rgba(
                tint(GHOST_INK[0]),
                tint(GHOST_INK[1]),
                tint(GHOST_INK[2]),
                a,
            )
            .expect("each channel at most the alpha");
        }
        let bent = self.bent.frame_pixmap(frame)?;
        for layer in [&straight, &bent] {
            cell.draw_pixmap(
                0,
                0,
                layer.as_ref(),
                &PixmapPaint::default(),
                Transform::identity(),
                None,
            );
        }
        Ok(())
    }
}
