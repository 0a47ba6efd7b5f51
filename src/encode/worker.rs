//! What one thread keeps to draw frames and encode them as PNG: the renderer's
//! [`FrameWorker`] and a [`PngEncoder`], so that after the first frame nothing is allocated.

use tiny_skia::Pixmap;

use super::EncodeError;
use super::still_png::{PngCompression, PngEncoder};
use crate::render::{ClipRenderer, FrameWorker, RenderError};

/// A [`FrameWorker`] and the PNG encoder of what it draws: one per thread.
#[derive(Debug)]
pub struct PngFrameWorker {
    /// The renderer's scratch and canvas.
    pub frame: FrameWorker,
    /// The encoder's buffers, and the last encoded frame.
    pub png: PngEncoder,
}

impl PngFrameWorker {
    /// A worker for `renderer`'s canvas size, encoding at `compression`.
    ///
    /// # Errors
    /// As [`FrameWorker::new`].
    pub fn new(renderer: &ClipRenderer<'_>, compression: PngCompression) -> Result<Self, RenderError> {
        Ok(PngFrameWorker {
            frame: FrameWorker::new(renderer)?,
            png: PngEncoder::new(compression),
        })
    }

    /// Draws `frame` into the canvas, as [`FrameWorker::render`].
    ///
    /// # Errors
    /// As [`FrameWorker::render`].
    pub fn render(&mut self, renderer: &ClipRenderer<'_>, frame: usize) -> Result<&Pixmap, RenderError> {
        self.frame.render(renderer, frame)
    }

    /// Encodes the canvas as PNG; the bytes stay in [`PngFrameWorker::png`] until the next.
    ///
    /// # Errors
    /// As [`encode_png`](super::encode_png).
    pub fn encode(&mut self) -> Result<&[u8], EncodeError> {
        self.png.encode(&self.frame.pixmap)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::encode::encode_png;
    use crate::render::RenderSettings;
    use crate::solve::SolveOptions;

    #[test]
    fn a_reused_worker_encodes_the_bytes_of_a_fresh_render() {
        let rig = crate::Rig::from_json(include_str!("../../examples/walk_cycle/walker.json")).unwrap();
        let clip = rig.clip_id("walk").unwrap();
        let settings = RenderSettings {
            width: 80,
            height: 96,
            ..RenderSettings::default()
        };
        let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings).unwrap();
        let mut w = PngFrameWorker::new(&r, PngCompression::Fast).unwrap();
        // Out of order, so that every frame follows one with other art in the buffers.
        for t in [17, 3, 27, 0, 9, 3] {
            w.render(&r, t).unwrap();
            let png = w.encode().unwrap().to_vec();
            let fresh = encode_png(&r.frame_pixmap(t).unwrap(), PngCompression::Fast).unwrap();
            assert_eq!(png, fresh, "frame {t}");
            assert_eq!(w.png.bytes(), &fresh[..]);
        }
    }
}
