//! Frame delays in whole ticks that add up to the clip's true length: what GIF (centiseconds)
//! and APNG (milliseconds, at a frame rate that is not whole) time their frames with.

use super::error::EncodeError;

/// Per-frame delays in whole ticks (`ticks_per_second`) whose running total stays within half
/// a tick of the true time, so a clip lasts as long as it should: at 24 fps in centiseconds the
/// delays run 4, 4, 5, 4, 4, 4, ... and 24 frames last exactly 100 cs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameDelays {
    fps: f64,
    ticks_per_second: f64,
}

impl FrameDelays {
    /// Delays for `fps` frames per second counted in `ticks_per_second` ticks.
    ///
    /// # Errors
    /// [`EncodeError::BadFps`] unless `fps` is finite and above 0 and there are ticks.
    pub fn new(fps: f32, ticks_per_second: u32) -> Result<FrameDelays, EncodeError> {
        if !(fps.is_finite() && fps > 0.0) || ticks_per_second == 0 {
            return Err(EncodeError::BadFps(fps));
        }
        Ok(FrameDelays {
            fps: f64::from(fps),
            ticks_per_second: f64::from(ticks_per_second),
        })
    }

    /// When frame `frame` starts, in ticks from the first frame, rounded.
    #[must_use]
    pub fn start(&self, frame: u64) -> u64 {
        (frame as f64 * self.ticks_per_second / self.fps).round() as u64
    }

    /// How long frame `frame` shows, in ticks.
    #[must_use]
    pub fn delay(&self, frame: u64) -> u64 {
        self.start(frame + 1) - self.start(frame)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_add_up_to_the_clip_length() {
        let d = FrameDelays::new(24.0, 100).unwrap();
        let delays: Vec<u64> = (0..24).map(|i| d.delay(i)).collect();
        assert_eq!(delays.iter().sum::<u64>(), 100);
        assert!(delays.iter().all(|&x| x == 4 || x == 5), "{delays:?}");
        // Over any stretch the total stays within one tick of the truth.
        let d = FrameDelays::new(30.0, 100).unwrap();
        let total: u64 = (0..90).map(|i| d.delay(i)).sum();
        assert_eq!(total, 300);
        let d = FrameDelays::new(23.976, 1000).unwrap();
        let total: u64 = (0..1000).map(|i| d.delay(i)).sum();
        assert!((total as f64 - 1000.0 * 1000.0 / 23.976).abs() <= 0.5 + 1e-9);
        assert!(FrameDelays::new(0.0, 100).is_err());
        assert!(FrameDelays::new(f32::NAN, 100).is_err());
    }
}
