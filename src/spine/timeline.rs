//! One animated value of a Spine bone (a rotation, the x of a translation, ...): its keys in
//! seconds and the curve from each key to the next, as Spine 4 writes them (a Bezier's
//! control points in the timeline's own time and value, one Bezier per value of the key).

/// How a value moves from one key to the next.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Curve {
    /// A straight line (the default when a key has no `curve`).
    Linear,
    /// The value holds until the next key (`"curve": "stepped"`).
    Stepped,
    /// The cubic Bezier from `(time, value)` of this key through `(cx1, cy1)` and
    /// `(cx2, cy2)` to the next key's `(time, value)`: control points in seconds and in the
    /// value's own units, as Spine 4 writes them.
    Bezier {
        /// First control point's time.
        cx1: f64,
        /// First control point's value.
        cy1: f64,
        /// Second control point's time.
        cx2: f64,
        /// Second control point's value.
        cy2: f64,
    },
}

/// One key of a channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Key {
    /// Seconds from the animation's start.
    pub time: f64,
    /// The value at that time.
    pub value: f64,
    /// How the value moves on to the next key.
    pub curve: Curve,
}

/// One value's keys, in time order.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Channel {
    /// The keys; times never go back.
    pub keys: Vec<Key>,
}

/// Bisection steps of a Bezier's time: 2^-48 of a key's span.
const BEZIER_STEPS: u32 = 48;

impl Channel {
    /// The value at `time`, or `None` before the first key, where the bone keeps its setup
    /// value (as Spine's runtimes pose a timeline before its first key). After the last key
    /// the last value holds.
    #[must_use]
    pub fn value_at(&self, time: f64) -> Option<f64> {
        let first = self.keys.first()?;
        if time < first.time {
            return None;
        }
        // The last key at or before `time`.
        let i = self.keys.partition_point(|k| k.time <= time) - 1;
        let a = &self.keys[i];
        let Some(b) = self.keys.get(i + 1) else {
            return Some(a.value);
        };
        let span = b.time - a.time;
        if span <= 0.0 {
            return Some(b.value);
        }
        Some(match a.curve {
            Curve::Linear => a.value + (b.value - a.value) * ((time - a.time) / span),
            Curve::Stepped => a.value,
            Curve::Bezier { cx1, cy1, cx2, cy2 } => {
                // Control times outside the keys' span would make time run back: held in it.
                let (x1, x2) = (cx1.clamp(a.time, b.time), cx2.clamp(a.time, b.time));
                let cubic = |p0: f64, p1: f64, p2: f64, p3: f64, s: f64| {
                    let m = 1.0 - s;
                    m * m * m * p0 + 3.0 * m * m * s * p1 + 3.0 * m * s * s * p2 + s * s * s * p3
                };
                let (mut lo, mut hi) = (0.0f64, 1.0f64);
                for _ in 0..BEZIER_STEPS {
                    let mid = 0.5 * (lo + hi);
                    if cubic(a.time, x1, x2, b.time, mid) < time {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                cubic(a.value, cy1, cy2, b.value, 0.5 * (lo + hi))
            }
        })
    }

    /// The time of the last key (0 without keys).
    #[must_use]
    pub fn end(&self) -> f64 {
        self.keys.last().map_or(0.0, |k| k.time)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(time: f64, value: f64, curve: Curve) -> Key {
        Key { time, value, curve }
    }

    #[test]
    fn keys_interpolate_hold_and_step() {
        let c = Channel {
            keys: vec![
                key(0.5, 10.0, Curve::Linear),
                key(1.5, 30.0, Curve::Stepped),
                key(2.0, 50.0, Curve::Linear),
            ],
        };
        assert_eq!(c.value_at(0.25), None, "before the first key: the setup value");
        assert_eq!(c.value_at(1.0), Some(20.0));
        assert_eq!(c.value_at(1.99), Some(30.0));
        assert_eq!(c.value_at(2.0), Some(50.0));
        assert_eq!(c.value_at(9.0), Some(50.0));
    }

    #[test]
    fn a_bezier_runs_in_the_keys_own_time_and_value() {
        // Control points on the straight line from (0, 0) to (2, 40): the line itself.
        let on_line = Curve::Bezier {
            cx1: 2.0 / 3.0,
            cy1: 40.0 / 3.0,
            cx2: 4.0 / 3.0,
            cy2: 80.0 / 3.0,
        };
        let c = Channel {
            keys: vec![key(0.0, 0.0, on_line), key(2.0, 40.0, Curve::Linear)],
        };
        assert!((c.value_at(0.5).unwrap() - 10.0).abs() < 1e-9);
        // An ease-in: slow at the start, the ends fixed.
        let ease = Curve::Bezier {
            cx1: 1.0,
            cy1: 0.0,
            cx2: 2.0,
            cy2: 40.0,
        };
        let c = Channel {
            keys: vec![key(0.0, 0.0, ease), key(2.0, 40.0, Curve::Linear)],
        };
        assert!(c.value_at(0.5).unwrap() < 10.0);
        assert!(c.value_at(0.0).unwrap().abs() < 1e-9);
        assert!((c.value_at(2.0).unwrap() - 40.0).abs() < 1e-9);
    }
}
