//! Where a clip's frames go, in two halves: a [`FrameEncoder`] per drawing thread does the
//! work a frame needs alone (converting, palette mapping, compressing), then the
//! [`FrameSink`] takes the frames in order and writes them.
//!
//! The bytes never depend on which thread encoded a frame, nor on how many there were. Two
//! sinks make one (`(A, B)`), and `Option<S>` is a sink that may be absent, so a render to a
//! directory, an APNG and a GIF at once is one sink driven by one loop.

use tiny_skia::Pixmap;

use super::error::EncodeError;

/// The part of a sink that each drawing thread keeps: it takes frame `frame`'s pixels and
/// returns what the sink needs of them.
///
/// Cloned from [`FrameSink::encoder`] for every thread; a clone made before the sink has
/// seen any frame picks up whatever the sink learns later (a GIF's palette).
pub trait FrameEncoder: Clone + Send + Sync {
    /// What a frame becomes on the drawing thread.
    type Encoded: Send;

    /// Does the work of frame `frame` that needs no other frame.
    ///
    /// # Errors
    /// [`EncodeError`] for a frame of the wrong size, or an encoder or write that fails.
    fn encode(&mut self, frame: usize, pixmap: &Pixmap) -> Result<Self::Encoded, EncodeError>;
}

/// An output of frames: encoded on any thread by its [`FrameEncoder`]s, accepted in
/// frame order, then finished. Nothing is complete before [`FrameSink::finish`]: a caller
/// writing a file keeps it under a temporary name until then.
///
/// ```
/// use toonbend::encode::{ApngWriter, FrameEncoder, FrameSink};
///
/// let mut frame = tiny_skia::Pixmap::new(4, 4).unwrap();
/// let mut bytes = Vec::new();
/// let mut apng = ApngWriter::new(&mut bytes, 4, 4, 24.0, 2)?;
/// let mut encoder = apng.encoder();
/// for t in 0..2 {
///     frame.fill(tiny_skia::Color::from_rgba8(0, 0, 60 * t as u8, 255));
///     apng.accept(t, encoder.encode(t, &frame)?)?;
/// }
/// FrameSink::finish(apng)?;
/// assert_eq!(&bytes[1..4], b"PNG");
/// # Ok::<(), toonbend::encode::EncodeError>(())
/// ```
pub trait FrameSink: Send {
    /// What its encoders make of a frame.
    type Encoded: Send;
    /// Its per-thread half.
    type Encoder: FrameEncoder<Encoded = Self::Encoded>;

    /// An encoder for one drawing thread (clone it for more).
    fn encoder(&self) -> Self::Encoder;

    /// Takes frame `frame`, as an encoder of this sink left it. Frames come in order, each
    /// once.
    ///
    /// # Errors
    /// [`EncodeError`] when the frame does not fit the output or writing fails.
    fn accept(&mut self, frame: usize, encoded: Self::Encoded) -> Result<(), EncodeError>;

    /// Ends the output.
    ///
    /// # Errors
    /// [`EncodeError`] when frames are missing or the last write fails.
    fn finish(self) -> Result<(), EncodeError>;
}

impl<A: FrameEncoder, B: FrameEncoder> FrameEncoder for (A, B) {
    type Encoded = (A::Encoded, B::Encoded);

    fn encode(&mut self, frame: usize, pixmap: &Pixmap) -> Result<Self::Encoded, EncodeError> {
        Ok((self.0.encode(frame, pixmap)?, self.1.encode(frame, pixmap)?))
    }
}

/// Both sinks, each frame to the first then the second.
impl<A: FrameSink, B: FrameSink> FrameSink for (A, B) {
    type Encoded = (A::Encoded, B::Encoded);
    type Encoder = (A::Encoder, B::Encoder);

    fn encoder(&self) -> Self::Encoder {
        (self.0.encoder(), self.1.encoder())
    }

    fn accept(&mut self, frame: usize, (a, b): Self::Encoded) -> Result<(), EncodeError> {
        self.0.accept(frame, a)?;
        self.1.accept(frame, b)
    }

    fn finish(self) -> Result<(), EncodeError> {
        self.0.finish()?;
        self.1.finish()
    }
}

impl<E: FrameEncoder> FrameEncoder for Option<E> {
    type Encoded = Option<E::Encoded>;

    fn encode(&mut self, frame: usize, pixmap: &Pixmap) -> Result<Self::Encoded, EncodeError> {
        self.as_mut().map(|e| e.encode(frame, pixmap)).transpose()
    }
}

/// A sink that may be absent: `None` takes every frame and writes nothing.
impl<S: FrameSink> FrameSink for Option<S> {
    type Encoded = Option<S::Encoded>;
    type Encoder = Option<S::Encoder>;

    fn encoder(&self) -> Self::Encoder {
        self.as_ref().map(S::encoder)
    }

    fn accept(&mut self, frame: usize, encoded: Self::Encoded) -> Result<(), EncodeError> {
        match (self, encoded) {
            (Some(sink), Some(encoded)) => sink.accept(frame, encoded),
            (None, None) => Ok(()),
            // An encoder of this sink is `Some` exactly when the sink is.
            _ => Err(EncodeError::ForeignFrame),
        }
    }

    fn finish(self) -> Result<(), EncodeError> {
        self.map_or(Ok(()), S::finish)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Records what it is given, to check the combinators.
    #[derive(Default)]
    struct Log(Vec<(usize, u8)>);

    #[derive(Clone)]
    struct Shade;

    impl FrameEncoder for Shade {
        type Encoded = u8;
        fn encode(&mut self, _: usize, pixmap: &Pixmap) -> Result<u8, EncodeError> {
            Ok(pixmap.pixels()[0].red())
        }
    }

    impl FrameSink for &mut Log {
        type Encoded = u8;
        type Encoder = Shade;
        fn encoder(&self) -> Shade {
            Shade
        }
        fn accept(&mut self, frame: usize, encoded: u8) -> Result<(), EncodeError> {
            self.0.push((frame, encoded));
            Ok(())
        }
        fn finish(self) -> Result<(), EncodeError> {
            self.0.push((usize::MAX, 0));
            Ok(())
        }
    }

    #[test]
    fn a_pair_feeds_both_and_an_absent_sink_takes_frames_and_writes_nothing() {
        let (mut a, mut b) = (Log::default(), Log::default());
        let mut sink = (&mut a, (Some(&mut b), None::<&mut Log>));
        let mut encoder = sink.encoder();
        let mut p = Pixmap::new(1, 1).unwrap();
        for t in 0..3 {
            p.fill(tiny_skia::Color::from_rgba8(10 * t as u8, 0, 0, 255));
            let encoded = encoder.encode(t, &p).unwrap();
            sink.accept(t, encoded).unwrap();
        }
        sink.finish().unwrap();
        let want = vec![(0, 0), (1, 10), (2, 20), (usize::MAX, 0)];
        assert_eq!(a.0, want);
        assert_eq!(b.0, want);
    }

    #[test]
    fn a_frame_for_an_absent_sink_is_refused_by_a_present_one() {
        let mut log = Log::default();
        let mut sink = Some(&mut log);
        assert!(matches!(sink.accept(0, None), Err(EncodeError::ForeignFrame)));
        assert!(matches!(
            None::<&mut Log>.accept(0, Some(1)),
            Err(EncodeError::ForeignFrame)
        ));
    }
}
