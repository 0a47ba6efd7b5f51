//! Frames on every core: a thread pool of the size asked, an ordered pipeline whose memory
//! does not grow with the clip's length, and the loops that drive a frame sink through it.

use std::ops::Range;

use anyhow::Context;
use rayon::prelude::*;
use tiny_skia::Pixmap;
use toonbend::encode::{FrameEncoder, FrameSink, PngDirectory, PngFileEncoder};

/// `--threads N`: the number asked, or every core.
pub fn thread_count(asked: Option<usize>) -> usize {
    asked.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Bytes one worker holds for a canvas of `pixels`: its RGBA pixmap and the renderer's
/// scratch (masks and the supersampled layer), measured at about 1.7 times the pixmap.
pub fn worker_bytes(pixels: u64) -> u64 {
    pixels.saturating_mul(68) / 10
}

/// The workers of a render: as asked (or one a core), but no more than there are frames and
/// [`MAX_THREADS_PER_CORE`] a core, and no more than fit `budget_mb` of pixel buffers, each
/// worker holding [`worker_bytes`] and `held` bytes of finished frames waiting their turn.
/// Workers asked for with `--threads` that do not fit are refused, naming `--max-memory-mb`;
/// the default count shrinks to fit, and a request that does not fit one worker is refused.
pub fn workers(
    asked: Option<usize>,
    frames: usize,
    pixels: u64,
    held: u64,
    budget_mb: u64,
) -> anyhow::Result<usize> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let most = (cores * MAX_THREADS_PER_CORE).min(frames.max(1));
    let wanted = asked.unwrap_or(cores).min(most);
    let budget = budget_mb.saturating_mul(1 << 20);
    let cost = |n: usize| (n as u64).saturating_mul(worker_bytes(pixels).saturating_add(held));
    let fit = (1..=wanted).rev().find(|&n| cost(n) <= budget);
    let mb = |b: u64| b.div_ceil(1 << 20);
    match fit {
        Some(n) if asked.is_none() || n == wanted => Ok(n),
        Some(n) => Err(super::fault::bad_input(format!(
            "--threads {wanted}: the pixel buffers of {wanted} workers need about {} MiB, above the budget of \
             {budget_mb} MiB; {n} fit (--threads {n}), or raise the budget with --max-memory-mb",
            mb(cost(wanted))
        ))),
        None => Err(super::fault::bad_input(format!(
            "--size: the pixel buffers of one worker need about {} MiB, above the budget of {budget_mb} MiB; \
             draw smaller, or raise the budget with --max-memory-mb",
            mb(cost(1))
        ))),
    }
}

/// Most workers a core: more only wait for their turn, each holding a canvas.
pub const MAX_THREADS_PER_CORE: usize = 2;

/// The default `--max-memory-mb`.
pub const DEFAULT_MEMORY_MB: u64 = 4096;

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

/// Draws every frame of `frames` on the current pool with `draw` (each thread keeping the
/// state `init` makes, and its own encoder of `sink`), encodes it on that thread, hands it to
/// `sink` in frame order and tells `done`; then finishes the sink. Errors of the sink name
/// `what` (the outputs).
///
/// Frames go through [`ordered`]: memory does not grow with the clip, and the bytes do not
/// depend on the number of threads.
pub fn encode_frames<D, S: FrameSink>(
    frames: Range<usize>,
    window: usize,
    mut sink: S,
    what: &str,
    init: impl Fn() -> anyhow::Result<D> + Sync + Send,
    draw: impl Fn(&mut D, usize) -> anyhow::Result<&Pixmap> + Sync + Send,
    done: impl Fn(usize) + Sync + Send,
) -> anyhow::Result<()> {
    let encoder = sink.encoder();
    ordered(
        frames,
        window,
        || Ok((init()?, encoder.clone())),
        |(state, encoder), t| {
            let pixmap = draw(state, t)?;
            encoder.encode(t, pixmap).with_context(|| what.to_string())
        },
        |t, encoded| {
            sink.accept(t, encoded).with_context(|| what.to_string())?;
            done(t);
            Ok(())
        },
    )?;
    sink.finish().with_context(|| what.to_string())
}

/// [`encode_frames`] for a directory of PNG files alone: no frame waits for another, so each
/// is drawn, encoded and written wherever a thread is free, in any order.
pub fn write_png_files<D, F>(
    frames: Range<usize>,
    sink: PngDirectory<F>,
    init: impl Fn() -> anyhow::Result<D> + Sync + Send,
    draw: impl Fn(&mut D, usize) -> anyhow::Result<&Pixmap> + Sync + Send,
    done: impl Fn(usize) + Sync + Send,
) -> anyhow::Result<()>
where
    F: Fn(&std::path::Path, &[u8]) -> std::io::Result<()> + Send + Sync,
{
    let encoder = sink.encoder();
    frames.into_par_iter().try_for_each_init(
        || None,
        |state: &mut Option<(D, PngFileEncoder<F>)>, t| -> anyhow::Result<()> {
            let (state, encoder) = match state {
                Some(s) => s,
                None => state.insert((init()?, encoder.clone())),
            };
            let pixmap = draw(state, t)?;
            // The file is written here; the sink's `accept` would have nothing to do.
            encoder.encode(t, pixmap).context("encoding")?;
            done(t);
            Ok(())
        },
    )?;
    sink.finish().context("encoding")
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
