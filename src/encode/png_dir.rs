//! A directory of PNG files, `DIR/frame_0000.png` and on: each frame encoded and written by
//! the thread that drew it, so the frames need no order.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use tiny_skia::Pixmap;

use super::error::EncodeError;
use super::sink::{FrameEncoder, FrameSink};
use super::still_png::{PngCompression, PngEncoder};

/// The file name of frame `frame` of a render of `frames` frames: four digits at least, more
/// when the render needs them, so that the names of any range are the names of the whole
/// render (`frame_0003.png`; `frame_00003.png` in a render of 10001 frames).
#[must_use]
pub fn frame_file_name(frame: usize, frames: usize, ext: &str) -> String {
    let digits = frames.saturating_sub(1).to_string().len().max(4);
    format!("frame_{frame:0digits$}.{ext}")
}

/// A render's frames as PNG files in one directory, named by [`frame_file_name`].
///
/// It opens no file itself: `write` is given each file's path and its whole bytes, and must put
/// them in place whole (the command line writes a temporary file beside it and renames it),
/// naming the file in its error. Frame files do not depend on one another, so each is written
/// in [`FrameEncoder::encode`], on the thread that drew it, and [`FrameSink::accept`] has nothing
/// to do: a caller that drives this sink alone may skip it and encode frames in any order.
///
/// ```
/// use toonbend::encode::{FrameEncoder, FrameSink, PngCompression, PngDirectory};
///
/// let dir = std::env::temp_dir().join(format!("toonbend-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir)?;
/// let frames = PngDirectory::new(&dir, 24, PngCompression::Fast, |path, bytes| {
///     std::fs::write(path, bytes)
/// });
/// let mut encoder = frames.encoder();
/// encoder.encode(7, &tiny_skia::Pixmap::new(4, 4).unwrap())?;
/// frames.finish()?;
/// assert!(dir.join("frame_0007.png").is_file());
/// # std::fs::remove_dir_all(&dir)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct PngDirectory<F> {
    files: PngFileEncoder<F>,
}

impl<F> std::fmt::Debug for PngDirectory<F> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PngDirectory")
            .field("dir", &self.files.dir)
            .field("frames", &self.files.frames)
            .field("compression", &self.files.png.compression)
            .finish_non_exhaustive()
    }
}

impl<F> PngDirectory<F>
where
    F: Fn(&Path, &[u8]) -> std::io::Result<()> + Send + Sync,
{
    /// The frames of a render of `frames` frames (for the width of the names), into `dir`
    /// (which must exist), at `compression`, each file put in place by `write`.
    pub fn new(dir: impl Into<PathBuf>, frames: usize, compression: PngCompression, write: F) -> Self {
        PngDirectory {
            files: PngFileEncoder {
                dir: dir.into().into(),
                frames,
                png: PngEncoder::new(compression),
                write: Arc::new(write),
            },
        }
    }

    /// Where frame `frame` goes.
    #[must_use]
    pub fn path(&self, frame: usize) -> PathBuf {
        self.files.path(frame)
    }
}

impl<F> FrameSink for PngDirectory<F>
where
    F: Fn(&Path, &[u8]) -> std::io::Result<()> + Send + Sync,
{
    type Encoded = ();
    type Encoder = PngFileEncoder<F>;

    fn encoder(&self) -> PngFileEncoder<F> {
        self.files.clone()
    }

    /// Nothing: the file was written when the frame was encoded.
    fn accept(&mut self, _: usize, (): ()) -> Result<(), EncodeError> {
        Ok(())
    }

    fn finish(self) -> Result<(), EncodeError> {
        Ok(())
    }
}

/// A drawing thread's half of a [`PngDirectory`]: its PNG buffers, and the function that
/// writes a file.
pub struct PngFileEncoder<F> {
    dir: Arc<Path>,
    frames: usize,
    png: PngEncoder,
    write: Arc<F>,
}

impl<F> Clone for PngFileEncoder<F> {
    fn clone(&self) -> Self {
        PngFileEncoder {
            dir: Arc::clone(&self.dir),
            frames: self.frames,
            png: self.png.clone(),
            write: Arc::clone(&self.write),
        }
    }
}

impl<F> std::fmt::Debug for PngFileEncoder<F> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PngFileEncoder")
            .field("dir", &self.dir)
            .finish_non_exhaustive()
    }
}

impl<F> PngFileEncoder<F> {
    fn path(&self, frame: usize) -> PathBuf {
        self.dir.join(frame_file_name(frame, self.frames, "png"))
    }
}

impl<F> FrameEncoder for PngFileEncoder<F>
where
    F: Fn(&Path, &[u8]) -> std::io::Result<()> + Send + Sync,
{
    type Encoded = ();

    /// Encodes frame `frame` and writes its file.
    fn encode(&mut self, frame: usize, pixmap: &Pixmap) -> Result<(), EncodeError> {
        let path = self.path(frame);
        let bytes = self.png.encode(pixmap)?;
        (self.write)(&path, bytes)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    #[test]
    fn frame_names_have_four_digits_or_as_many_as_the_render_needs() {
        assert_eq!(frame_file_name(3, 24, "png"), "frame_0003.png");
        assert_eq!(frame_file_name(3, 10_001, "svg"), "frame_00003.svg");
        assert_eq!(frame_file_name(9999, 10_000, "png"), "frame_9999.png");
    }

    #[test]
    fn each_frame_is_written_whole_under_its_name_as_encode_png_makes_it() {
        let written = Mutex::new(Vec::new());
        let sink = PngDirectory::new(
            "shots",
            120,
            PngCompression::Default,
            |path: &Path, bytes: &[u8]| {
                written.lock().unwrap().push((path.to_path_buf(), bytes.to_vec()));
                Ok(())
            },
        );
        assert_eq!(sink.path(7), Path::new("shots/frame_0007.png"));
        let mut p = Pixmap::new(5, 3).unwrap();
        // Two threads' encoders, frames out of order.
        let mut encoders = [sink.encoder(), sink.encoder()];
        for (thread, t) in [(0, 9), (1, 2), (0, 0)] {
            p.fill(tiny_skia::Color::from_rgba8(t as u8 * 20, 1, 2, 255));
            encoders[thread].encode(t, &p).unwrap();
            let want = super::super::still_png::encode_png(&p, PngCompression::Default).unwrap();
            let last = written.lock().unwrap().last().cloned().unwrap();
            assert_eq!(last, (sink.path(t), want));
        }
        sink.finish().unwrap();
        assert_eq!(written.lock().unwrap().len(), 3);
    }

    #[test]
    fn a_failed_write_is_the_error_of_the_frame() {
        let sink = PngDirectory::new("x", 4, PngCompression::Fast, |_: &Path, _: &[u8]| {
            Err(std::io::Error::other("disk full"))
        });
        let e = sink.encoder().encode(1, &Pixmap::new(2, 2).unwrap()).unwrap_err();
        assert!(
            matches!(&e, EncodeError::Io(io) if io.to_string() == "disk full"),
            "{e:?}"
        );
    }
}
