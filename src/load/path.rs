//! SVG path data read into a [`StrokePath`]: every command of SVG 1.1 (`M L H V C S Q T A Z`,
//! absolute and relative), implicit repeats (`L1 2 3 4`), numbers as SVG writes them (`1e-3`,
//! `.5.5`, `-1-2`) and arc flags written together (`a5 5 0 011 1`). The same reader in every
//! build, so a rig loads, or is refused, alike with or without rendering; a fault is placed
//! by its byte offset in the path data.
//!
//! Every point, control points included, and every point an arc passes through, must lie
//! within [`MAX_COORD`] of the origin once relative moves are added up.

use glam::DVec2;

use crate::rig2d::path::{EllipticalArc, PathSegment, StrokePath};
use crate::rig2d::ranges::MAX_COORD;

/// Why path data could not be read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PathError {
    /// The text is not SVG path data, or reaches outside the coordinate range.
    #[error("path data does not parse at byte {offset}: {message}")]
    Syntax {
        /// Byte offset of the fault.
        offset: usize,
        /// What was found, and what was expected.
        message: String,
    },
    /// More segments than the limit allows.
    #[error("path has {found} segments, above the limit")]
    TooManySegments {
        /// Segments in the path (up to the first fault, if there is one after the limit).
        found: usize,
    },
}

impl StrokePath {
    /// Parses SVG path data. Each segment counts against `max_segments`, an arc as one and
    /// a moveto that SVG implies after a `Z` as one; a run of `Z` is one.
    ///
    /// ```
    /// use toonbend::rig2d::path::{PathSegment, StrokePath};
    /// let path = StrokePath::parse("M1,2 h3 v-1 z", 100)?;
    /// assert_eq!(path.segments()[2], PathSegment::LineTo(glam::DVec2::new(4.0, 1.0)));
    /// assert_eq!(path.segments().len(), 4);
    /// # Ok::<(), toonbend::load::PathError>(())
    /// ```
    ///
    /// # Errors
    /// [`PathError::Syntax`] with the byte offset of the first fault (a point out of range is
    /// placed at the number that puts it there), or [`PathError::TooManySegments`] when
    /// there are more than `max_segments`.
    pub fn parse(data: &str, max_segments: usize) -> Result<StrokePath, PathError> {
        let mut reader = Reader { text: data, at: 0 };
        reader.skip_spaces();
        match reader.peek() {
            None => return Err(syntax(0, "empty path data")),
            Some(b'M' | b'm') => {}
            Some(_) => {
                let found = reader.text[reader.at..].chars().next().unwrap_or(' ');
                return Err(syntax(
                    reader.at,
                    format!("found '{found}', expected a moveto (M or m) first"),
                ));
            }
        }
        let mut pen = Pen::new(max_segments);
        let mut previous = b'M';
        loop {
            reader.skip_spaces();
            let Some(b) = reader.peek() else {
                break;
            };
            let start = reader.at;
            let letter = if is_command(b) {
                reader.at += 1;
                b
            } else if starts_number(b) {
                // A repeat of the previous command; a moveto's repeats are linetos.
                match previous {
                    b'Z' | b'z' => {
                        return pen.fail(syntax(start, "found a number after Z, expected a path command"));
                    }
                    b'M' => b'L',
                    b'm' => b'l',
                    p => p,
                }
            } else {
                return pen.fail(syntax(
                    start,
                    "unexpected data, expected a path command (M L H V C S Q T A Z, or lower case) or a number",
                ));
            };
            let command = match reader.arguments(letter, start) {
                Ok(c) => c,
                Err(e) => return pen.fail(e),
            };
            pen.draw(&command)?;
            previous = letter;
        }
        pen.finish()
    }
}

fn syntax(offset: usize, message: impl Into<String>) -> PathError {
    PathError::Syntax {
        offset,
        message: message.into(),
    }
}

fn is_command(b: u8) -> bool {
    matches!(
        b.to_ascii_uppercase(),
        b'M' | b'Z' | b'L' | b'H' | b'V' | b'C' | b'S' | b'Q' | b'T' | b'A'
    )
}

fn starts_number(b: u8) -> bool {
    b.is_ascii_digit() || matches!(b, b'.' | b'-' | b'+')
}

/// One command as written: its letter, where it starts, and its numbers with their offsets
/// (an arc's flags as 0 and 1).
struct Command {
    letter: u8,
    start: usize,
    values: [f64; 7],
    offsets: [usize; 7],
}

/// A cursor over the path data.
struct Reader<'a> {
    text: &'a str,
    at: usize,
}

impl Reader<'_> {
    fn peek(&self) -> Option<u8> {
        self.text.as_bytes().get(self.at).copied()
    }

    /// Skips the white space SVG allows: space, tab, line feed, carriage return.
    fn skip_spaces(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.at += 1;
        }
    }

    /// After a number or a flag: spaces, and one comma.
    fn skip_separator(&mut self) {
        self.skip_spaces();
        if self.peek() == Some(b',') {
            self.at += 1;
        }
    }

    fn end_of_data(&self) -> PathError {
        syntax(self.text.len(), "the path data ends where a number is expected")
    }

    fn skip_digits(&mut self) -> usize {
        let from = self.at;
        while self.peek().is_some_and(|b| b.is_ascii_digit()) {
            self.at += 1;
        }
        self.at - from
    }

    /// A number: a sign, digits with at most one point, and an exponent (`e` or `E`, a sign,
    /// digits). A number ends where the next cannot continue it, so `.5.5` is two.
    fn number(&mut self) -> Result<(f64, usize), PathError> {
        self.skip_spaces();
        let start = self.at;
        if self.peek().is_none() {
            return Err(self.end_of_data());
        }
        if matches!(self.peek(), Some(b'+' | b'-')) {
            self.at += 1;
        }
        let mut digits = self.skip_digits();
        if self.peek() == Some(b'.') {
            self.at += 1;
            digits += self.skip_digits();
        }
        if digits == 0 {
            self.at = start;
            return Err(syntax(start, "expected a number"));
        }
        if matches!(self.peek(), Some(b'e' | b'E')) {
            let mantissa_end = self.at;
            self.at += 1;
            if matches!(self.peek(), Some(b'+' | b'-')) {
                self.at += 1;
            }
            if self.skip_digits() == 0 {
                // Not an exponent (`1em`): the number ends before the `e`.
                self.at = mantissa_end;
            }
        }
        let text = &self.text[start..self.at];
        let value: f64 = text.parse().map_err(|_| syntax(start, "expected a number"))?;
        if !value.is_finite() {
            return Err(syntax(start, format!("the number {text} is too large")));
        }
        self.skip_separator();
        Ok((value, start))
    }

    /// An arc flag: `0` or `1`, one character, so that `011` is three numbers.
    fn flag(&mut self) -> Result<(f64, usize), PathError> {
        self.skip_spaces();
        let start = self.at;
        match self.peek() {
            None => Err(self.end_of_data()),
            Some(b @ (b'0' | b'1')) => {
                self.at += 1;
                self.skip_separator();
                Ok((f64::from(b - b'0'), start))
            }
            Some(_) => Err(syntax(start, "expected an arc flag (0 or 1)")),
        }
    }

    /// The numbers of a command whose letter has been read.
    fn arguments(&mut self, letter: u8, start: usize) -> Result<Command, PathError> {
        let lower = letter.to_ascii_lowercase();
        let count = match lower {
            b'z' => 0,
            b'h' | b'v' => 1,
            b'm' | b'l' | b't' => 2,
            b's' | b'q' => 4,
            b'c' => 6,
            _ => 7,
        };
        let mut command = Command {
            letter,
            start,
            values: [0.0; 7],
            offsets: [start; 7],
        };
        for i in 0..count {
            let (value, offset) = if lower == b'a' && (i == 3 || i == 4) {
                self.flag()?
            } else {
                self.number()?
            };
            command.values[i] = value;
            command.offsets[i] = offset;
        }
        Ok(command)
    }
}

/// The pen: where it is, and what the smooth commands reflect; the segments drawn so far.
struct Pen {
    /// The segments kept: those up to the limit.
    segments: Vec<PathSegment>,
    /// Segments drawn, including those past the limit (which are only counted).
    count: usize,
    max: usize,
    current: DVec2,
    /// Where the subpath started: a close returns here.
    start: DVec2,
    /// The second control point of the last segment, if it was a cubic (for `S`).
    last_cubic: Option<DVec2>,
    /// The control point of the last segment, if it was a quadratic (for `T`).
    last_quad: Option<DVec2>,
    /// Whether the last command closed the subpath.
    closed: bool,
}

/// A number out of range as a message shows it: to the unit when that still shows it out of
/// range (a sum or an arc's extreme has no digits worth reading past it), with an exponent
/// from 1e15.
fn show(v: f64) -> String {
    if v.is_nan() || v.abs() >= 1e15 {
        format!("{v:e}")
    } else if v.round().abs() > f64::from(MAX_COORD) {
        format!("{v:.0}")
    } else {
        v.to_string()
    }
}

impl Pen {
    fn new(max: usize) -> Pen {
        Pen {
            segments: Vec::new(),
            count: 0,
            max,
            current: DVec2::ZERO,
            start: DVec2::ZERO,
            last_cubic: None,
            last_quad: None,
            closed: false,
        }
    }

    fn over_limit(&self) -> bool {
        self.count > self.max
    }

    /// A fault ends the path; past the limit the limit is what is reported.
    fn fail(&self, e: PathError) -> Result<StrokePath, PathError> {
        if self.over_limit() {
            Err(PathError::TooManySegments { found: self.count })
        } else {
            Err(e)
        }
    }

    fn finish(self) -> Result<StrokePath, PathError> {
        if self.over_limit() {
            return Err(PathError::TooManySegments { found: self.count });
        }
        Ok(StrokePath {
            segments: self.segments,
        })
    }

    fn push(&mut self, segment: PathSegment) {
        self.count += 1;
        if !self.over_limit() {
            self.segments.push(segment);
        }
    }

    /// Checks that `v` is in range; `offsets` place its x and y.
    fn check(&self, v: DVec2, offsets: [usize; 2], relative: bool) -> Result<DVec2, PathError> {
        if self.over_limit() {
            return Ok(v);
        }
        for (axis, value, offset) in [("x", v.x, offsets[0]), ("y", v.y, offsets[1])] {
            // Not within the range, NaN included.
            if value.is_nan() || value.abs() > f64::from(MAX_COORD) {
                let why = if relative { " (relative moves add up)" } else { "" };
                return Err(syntax(
                    offset,
                    format!(
                        "segment {} reaches {axis} = {}, beyond -1000000 to 1000000{why}",
                        self.count + 1,
                        show(value)
                    ),
                ));
            }
        }
        Ok(v)
    }

    /// Draws one command: the segment it makes, absolute, checked against the range.
    fn draw(&mut self, c: &Command) -> Result<(), PathError> {
        let lower = c.letter.to_ascii_lowercase();
        let relative = c.letter.is_ascii_lowercase();
        if lower == b'z' {
            if !self.closed {
                self.push(PathSegment::Close);
            }
            self.current = self.start;
            self.closed = true;
            self.last_cubic = None;
            self.last_quad = None;
            return Ok(());
        }
        if self.closed && lower != b'm' {
            // SVG: drawing on after a close starts a subpath where the closed one started.
            self.push(PathSegment::MoveTo(self.start));
        }
        self.closed = false;
        let base = if relative { self.current } else { DVec2::ZERO };
        // A relative move from the origin is as good as absolute: nothing has added up.
        let relative = relative && base != DVec2::ZERO;
        let v = &c.values;
        let point = |pen: &Pen, i: usize| {
            let p = base + DVec2::new(v[i], v[i + 1]);
            pen.check(p, [c.offsets[i], c.offsets[i + 1]], relative)
        };
        let here = [c.start; 2];
        let (segment, cubic, quad) = match lower {
            b'm' => (PathSegment::MoveTo(point(self, 0)?), None, None),
            b'l' => (PathSegment::LineTo(point(self, 0)?), None, None),
            b'h' => {
                let x = if relative { self.current.x + v[0] } else { v[0] };
                let p = self.check(DVec2::new(x, self.current.y), [c.offsets[0]; 2], relative)?;
                (PathSegment::LineTo(p), None, None)
            }
            b'v' => {
                let y = if relative { self.current.y + v[0] } else { v[0] };
                let p = self.check(DVec2::new(self.current.x, y), [c.offsets[0]; 2], relative)?;
                (PathSegment::LineTo(p), None, None)
            }
            b'c' => {
                let (c1, c2, to) = (point(self, 0)?, point(self, 2)?, point(self, 4)?);
                (PathSegment::CubicTo(c1, c2, to), Some(c2), None)
            }
            b's' => {
                let reflected = self.last_cubic.map_or(self.current, |c2| self.current * 2.0 - c2);
                let c1 = self.check(reflected, here, false)?;
                let (c2, to) = (point(self, 0)?, point(self, 2)?);
                (PathSegment::CubicTo(c1, c2, to), Some(c2), None)
            }
            b'q' => {
                let (q, to) = (point(self, 0)?, point(self, 2)?);
                (PathSegment::QuadTo(q, to), None, Some(q))
            }
            b't' => {
                let reflected = self.last_quad.map_or(self.current, |q| self.current * 2.0 - q);
                let q = self.check(reflected, here, false)?;
                (PathSegment::QuadTo(q, point(self, 0)?), None, Some(q))
            }
            _ => (PathSegment::ArcTo(self.arc(c, base, relative)?), None, None),
        };
        self.current = match segment {
            PathSegment::MoveTo(p) => {
                self.start = p;
                p
            }
            PathSegment::LineTo(p) | PathSegment::QuadTo(_, p) | PathSegment::CubicTo(_, _, p) => p,
            PathSegment::ArcTo(a) => a.to,
            PathSegment::Close => self.start,
        };
        self.last_cubic = cubic;
        self.last_quad = quad;
        self.push(segment);
        Ok(())
    }

    /// An arc: radii within range, its end, and every point it passes through.
    fn arc(&self, c: &Command, base: DVec2, relative: bool) -> Result<EllipticalArc, PathError> {
        let v = &c.values;
        let radii = DVec2::new(v[0], v[1]);
        for (value, offset) in [(v[0], c.offsets[0]), (v[1], c.offsets[1])] {
            if !self.over_limit() && value.abs() > f64::from(MAX_COORD) {
                return Err(syntax(
                    offset,
                    format!(
                        "segment {}: an arc's radius must be at most 1000000, found {}",
                        self.count + 1,
                        show(value)
                    ),
                ));
            }
        }
        let to = base + DVec2::new(v[5], v[6]);
        let arc = EllipticalArc {
            radii,
            x_rotation: v[2].to_radians(),
            large_arc: v[3] != 0.0,
            sweep: v[4] != 0.0,
            to: self.check(to, [c.offsets[5], c.offsets[6]], relative)?,
        };
        let (lo, hi) = arc.bounds(self.current);
        self.check(lo, [c.start; 2], false)?;
        self.check(hi, [c.start; 2], false)?;
        Ok(arc)
    }
}

#[cfg(test)]
#[path = "path_tests.rs"]
mod tests;
