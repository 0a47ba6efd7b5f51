//! Polylines in world space: the flattened, bent output of the deformer.

use glam::Vec2;

/// An axis-aligned box in rig units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// The smallest x and y.
    pub min: Vec2,
    /// The largest x and y.
    pub max: Vec2,
}

impl Bounds {
    /// The box of one point.
    #[must_use]
    pub fn point(p: Vec2) -> Bounds {
        Bounds { min: p, max: p }
    }

    /// The smallest box holding both.
    #[must_use]
    pub fn union(self, other: Bounds) -> Bounds {
        Bounds {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// [`Bounds::union`] of two optional boxes.
    #[must_use]
    pub fn union_opt(a: Option<Bounds>, b: Option<Bounds>) -> Option<Bounds> {
        match (a, b) {
            (Some(a), Some(b)) => Some(a.union(b)),
            (a, None) => a,
            (None, b) => b,
        }
    }

    /// The box grown by `by` on every side.
    #[must_use]
    pub fn grow(self, by: f32) -> Bounds {
        Bounds {
            min: self.min - Vec2::splat(by),
            max: self.max + Vec2::splat(by),
        }
    }

    /// The box moved by `d`.
    #[must_use]
    pub fn translate(self, d: Vec2) -> Bounds {
        Bounds {
            min: self.min + d,
            max: self.max + d,
        }
    }

    /// Width and height.
    #[must_use]
    pub fn size(&self) -> Vec2 {
        self.max - self.min
    }

    /// The centre.
    #[must_use]
    pub fn centre(&self) -> Vec2 {
        (self.min + self.max) * 0.5
    }
}

/// Runs of points, each an open or a closed polyline, stored flat so that a frame's buffers
/// are reused from one frame to the next.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Polylines {
    points: Vec<Vec2>,
    /// End index (exclusive) of each run and whether it is closed.
    runs: Vec<(u32, bool)>,
}

impl Polylines {
    /// Removes every run, keeping the storage.
    pub fn clear(&mut self) {
        self.points.clear();
        self.runs.clear();
    }

    /// Adds a point to the run being built.
    pub fn push(&mut self, p: Vec2) {
        self.points.push(p);
    }

    /// The last point of the run being built, if it has one.
    #[must_use]
    pub fn open_last(&self) -> Option<Vec2> {
        if self.points.len() > self.open_start() {
            self.points.last().copied()
        } else {
            None
        }
    }

    /// Points in the run being built.
    #[must_use]
    pub fn open_len(&self) -> usize {
        self.points.len() - self.open_start()
    }

    fn open_start(&self) -> usize {
        self.runs.last().map_or(0, |r| r.0 as usize)
    }

    /// Ends the run being built (a run without points is dropped).
    pub fn end_run(&mut self, closed: bool) {
        if self.points.len() > self.open_start() {
            self.runs.push((self.points.len() as u32, closed));
        }
    }

    /// Drops the last point of the run being built, if it has one.
    pub fn discard_last_open(&mut self) {
        if self.open_len() > 0 {
            self.points.pop();
        }
    }

    /// Drops the points of the run being built.
    pub fn discard_open(&mut self) {
        let start = self.open_start();
        self.points.truncate(start);
    }

    /// Every run as its points and whether it is closed.
    pub fn runs(&self) -> impl Iterator<Item = (&[Vec2], bool)> + '_ {
        let mut start = 0usize;
        self.runs.iter().map(move |&(end, closed)| {
            let run = &self.points[start..end as usize];
            start = end as usize;
            (run, closed)
        })
    }

    /// Number of finished runs.
    #[must_use]
    pub fn run_count(&self) -> usize {
        self.runs.len()
    }

    /// Whether there is no finished run.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.runs.is_empty()
    }

    /// All points of the finished runs.
    #[must_use]
    pub fn points(&self) -> &[Vec2] {
        &self.points[..self.open_start()]
    }

    /// The box of every point, if there is one.
    #[must_use]
    pub fn bounds(&self) -> Option<Bounds> {
        let mut it = self.points().iter();
        let first = Bounds::point(*it.next()?);
        Some(it.fold(first, |b, &p| b.union(Bounds::point(p))))
    }
}

/// Distance from `p` to the segment `a b`.
#[must_use]
pub fn distance_to_segment(p: Vec2, a: Vec2, b: Vec2) -> f32 {
    let ab = b - a;
    let len2 = ab.length_squared();
    if len2 <= 0.0 {
        return p.distance(a);
    }
    let t = ((p - a).dot(ab) / len2).clamp(0.0, 1.0);
    p.distance(a + ab * t)
}

/// Distance from `p` to the nearest segment of an open polyline.
#[must_use]
pub fn distance_to_polyline(p: Vec2, line: &[Vec2]) -> f32 {
    match line {
        [] => f32::INFINITY,
        [only] => p.distance(*only),
        _ => line
            .windows(2)
            .map(|w| distance_to_segment(p, w[0], w[1]))
            .fold(f32::INFINITY, f32::min),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_keep_their_points_and_closure() {
        let mut p = Polylines::default();
        p.push(Vec2::ZERO);
        p.push(Vec2::X);
        p.end_run(false);
        p.end_run(true); // empty: dropped
        p.push(Vec2::Y);
        p.push(Vec2::ONE);
        p.push(Vec2::X);
        p.end_run(true);
        let runs: Vec<_> = p.runs().map(|(r, c)| (r.len(), c)).collect();
        assert_eq!(runs, vec![(2, false), (3, true)]);
        let b = p.bounds().unwrap();
        assert_eq!((b.min, b.max), (Vec2::ZERO, Vec2::ONE));
    }

    #[test]
    fn distance_to_a_segment_clamps_at_the_ends() {
        let (a, b) = (Vec2::ZERO, Vec2::new(10.0, 0.0));
        assert!((distance_to_segment(Vec2::new(5.0, 3.0), a, b) - 3.0).abs() < 1e-6);
        assert!((distance_to_segment(Vec2::new(13.0, 4.0), a, b) - 5.0).abs() < 1e-6);
    }
}
