//! What one thread keeps to draw frames and encode them as PNG: the renderer's
//! [`FrameWorker`] and a [`PngEncoder`], so that after the first frame nothing is allocated.

use tiny_skia::Pixmap;

use super::error::EncodeError;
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
    fn the_worker_encodes_what_it_drew_at_its_compression() {
        let rig = crate::bench::limb_rig(2, 8).unwrap();
        let clip = rig.clip_id("swing").unwrap();
        let cell = RenderSettings::cell(48, 40);
        let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &cell).unwrap();
        let mut w = PngFrameWorker::new(&r, PngCompression::Best).unwrap();
        // A second frame into the buffers of the first.
        for t in [5, 1] {
            let drawn = w.render(&r, t).unwrap().clone();
            assert_eq!(drawn.data(), r.frame_pixmap(t).unwrap().data(), "frame {t}");
            let want = encode_png(&drawn, PngCompression::Best).unwrap();
            assert_eq!(w.encode().unwrap(), &want[..], "frame {t}");
        }
    }
}
