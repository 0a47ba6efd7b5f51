//! Frames on every core: a thread pool of the size asked, and an ordered pipeline whose memory
//! does not grow with the clip's length.

use std::io::Write;
use std::ops::Range;
use std::sync::OnceLock;

use anyhow::Context;
use rayon::prelude::*;
use tiny_skia::Pixmap;
use toonbend::figure::{EncodedGifFrame, GifFrameEncoder, GifWriter};

/// `--threads N`: the number asked, or every core.
pub fn thread_count(asked: Option<usize>) -> usize {
    asked.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// A pool of `threads` workers for one command.
pub fn pool(threads: usize) -> anyhow::Result<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("toonbend-frame-{i}"))
        .build()
        .context("cannot start the worker threads")
}

/// Makes every frame of `frames` in parallel with `make` (each thread keeping its own state,
/// made by `init` on first use) and hands the results to `sink` in frame order.
///
/// The frames go in chunks of `window`: while one chunk is made, the one before it is handed
/// to the sink, so at most two chunks are held, however long the clip. The results and their
/// order do not depend on the number of threads. Runs on the current rayon pool.
pub fn ordered<S, T: Send>(
    frames: Range<usize>,
    window: usize,
    init: impl Fn() -> anyhow::Result<S> + Sync + Send,
    make: impl Fn(&mut S, usize) -> anyhow::Result<T> + Sync + Send,
    mut sink: impl FnMut(usize, T) -> anyhow::Result<()> + Send,
) -> anyhow::Result<()> {
    let window = window.max(1);
    let chunk = |start: usize| -> anyhow::Result<Vec<T>> {
        let end = (start + window).min(frames.end);
        (start..end)
            .into_par_iter()
            .map_init(
                || None,
                |state: &mut Option<S>, t| {
                    let s = match state {
                        Some(s) => s,
                        None => state.insert(init()?),
                    };
                    make(s, t)
                },
            )
            .collect()
    };
    let mut held: Option<(usize, Vec<T>)> = None;
    let mut start = frames.start;
    while start < frames.end || held.is_some() {
        let hand_over = held.take();
        let sink = &mut sink;
        let (made, handed) = rayon::join(
            || (start < frames.end).then(|| chunk(start)).transpose(),
            move || -> anyhow::Result<()> {
                if let Some((first, items)) = hand_over {
                    for (i, item) in items.into_iter().enumerate() {
                        sink(first + i, item)?;
                    }
                }
                Ok(())
            },
        );
        handed?;
        if let Some(items) = made? {
            held = Some((start, items));
            start = (start + window).min(frames.end);
        }
    }
    Ok(())
}

/// A drawn frame on its way to the animation writers: its pixels (for an APNG, or a GIF whose
/// palette is not built yet) and its GIF frame, encoded by the thread that drew it.
pub struct AnimFrame {
    /// The pixels, when a writer still needs them.
    pub pixmap: Option<Pixmap>,
    /// The GIF frame, once the palette is known.
    pub gif: Option<EncodedGifFrame>,
}

/// Hands a GIF's frame encoder from the writer to the threads once its palette is built, so
/// that compositing, palette mapping and compression run in parallel; the file's bytes are the
/// same whoever encodes a frame.
#[derive(Default)]
pub struct GifShare {
    encoder: OnceLock<GifFrameEncoder>,
}

impl GifShare {
    /// In a worker: the frame for the writers. `keep_pixels` keeps the pixels for another
    /// writer; `local` is the thread's own copy of the encoder.
    pub fn prepare(
        &self,
        local: &mut Option<GifFrameEncoder>,
        pixmap: &Pixmap,
        keep_pixels: bool,
    ) -> anyhow::Result<AnimFrame> {
        if local.is_none() {
            *local = self.encoder.get().cloned();
        }
        let gif = local.as_mut().map(|e| e.encode(pixmap)).transpose()?;
        Ok(AnimFrame {
            pixmap: (keep_pixels || gif.is_none()).then(|| pixmap.clone()),
            gif,
        })
    }

    /// In the sink: writes the frame to the GIF, and shares the encoder once there is one.
    pub fn push<W: Write>(&self, gif: &mut GifWriter<W>, frame: &mut AnimFrame) -> anyhow::Result<()> {
        match (frame.gif.take(), &frame.pixmap) {
            (Some(encoded), _) => gif.push_encoded(encoded)?,
            (None, Some(pixmap)) => gif.push(pixmap)?,
            (None, None) => anyhow::bail!("a GIF frame without its pixels"),
        }
        if self.encoder.get().is_none()
            && let Some(e) = gif.frame_encoder()
        {
            let _ = self.encoder.set(e);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_in_order_whatever_the_threads_and_window() {
        for threads in [1, 2, 3] {
            for window in [1, 2, 5, 64] {
                let mut seen = Vec::new();
                pool(threads)
                    .unwrap()
                    .install(|| {
                        ordered(
                            3..40,
                            window,
                            || Ok(0usize),
                            |calls, t| {
                                *calls += 1;
                                Ok(t * t)
                            },
                            |t, v| {
                                seen.push((t, v));
                                Ok(())
                            },
                        )
                    })
                    .unwrap();
                let want: Vec<(usize, usize)> = (3..40).map(|t| (t, t * t)).collect();
                assert_eq!(seen, want, "{threads} threads, window {window}");
            }
        }
    }

    #[test]
    fn an_error_stops_the_pipeline_and_is_returned() {
        let mut sunk = 0;
        let e = pool(2)
            .unwrap()
            .install(|| {
                ordered(
                    0..100,
                    4,
                    || Ok(()),
                    |_, t| {
                        if t == 9 {
                            anyhow::bail!("frame {t} failed")
                        }
                        Ok(t)
                    },
                    |_, _| {
                        sunk += 1;
                        Ok(())
                    },
                )
            })
            .unwrap_err();
        assert!(e.to_string().contains("frame 9"), "{e}");
        assert!(sunk <= 8, "frames past the failed chunk were handed on: {sunk}");
    }
}
