//! The pieces of a Lottie document as JSON: numbers rounded to what the canvas can show,
//! properties that are static or keyed frame by frame, paths, colours, transforms, groups and
//! layers.
//!
//! Objects keep their keys in the order written, `ty` first: some players (rlottie) read an
//! item's type before its other keys.

use std::fmt::Write;

use glam::Vec2;

use super::outline::BezierPath;
use crate::rig2d::Rgba;

/// A JSON value whose objects keep their keys in order.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum J {
    Bool(bool),
    Int(i64),
    Num(f64),
    Str(String),
    Arr(Vec<J>),
    Obj(Vec<(&'static str, J)>),
}

/// An object, keys in the order given: `obj! { "ty": "gr", "it": items }`.
macro_rules! obj {
    ($($k:literal : $v:expr),* $(,)?) => { $crate::export::lottie::doc::J::Obj(vec![$(($k, $crate::export::lottie::doc::J::from($v))),*]) };
}

/// An array: `arr![0, 0]`.
macro_rules! arr {
    ($($v:expr),* $(,)?) => { $crate::export::lottie::doc::J::Arr(vec![$($crate::export::lottie::doc::J::from($v)),*]) };
}

pub(super) use {arr, obj};

impl From<bool> for J {
    fn from(v: bool) -> J {
        J::Bool(v)
    }
}

impl From<&str> for J {
    fn from(v: &str) -> J {
        J::Str(v.to_string())
    }
}

impl From<String> for J {
    fn from(v: String) -> J {
        J::Str(v)
    }
}

impl From<Vec<J>> for J {
    fn from(v: Vec<J>) -> J {
        J::Arr(v)
    }
}

macro_rules! from_int {
    ($($t:ty),*) => { $(impl From<$t> for J {
        fn from(v: $t) -> J {
            J::Int(i64::try_from(v).unwrap_or(i64::MAX))
        }
    })* };
}
from_int!(i32, u32, usize);

impl From<f32> for J {
    fn from(v: f32) -> J {
        J::Num(f64::from(v))
    }
}

impl J {
    /// The value as JSON text.
    pub fn text(&self) -> String {
        let mut out = String::new();
        self.write(&mut out);
        out
    }

    /// Appends the value as JSON text.
    pub fn write(&self, out: &mut String) {
        match self {
            J::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
            J::Int(i) => {
                let _ = write!(out, "{i}");
            }
            J::Num(v) if v.is_finite() => {
                let _ = write!(out, "{v}");
            }
            J::Num(_) => out.push('0'),
            J::Str(s) => string(s, out),
            J::Arr(items) => {
                out.push('[');
                for (k, item) in items.iter().enumerate() {
                    if k > 0 {
                        out.push(',');
                    }
                    item.write(out);
                }
                out.push(']');
            }
            J::Obj(fields) => {
                out.push('{');
                for (k, (key, value)) in fields.iter().enumerate() {
                    if k > 0 {
                        out.push(',');
                    }
                    string(key, out);
                    out.push(':');
                    value.write(out);
                }
                out.push('}');
            }
        }
    }

    fn is_arr(&self) -> bool {
        matches!(self, J::Arr(_))
    }
}

/// A JSON string, escaped.
fn string(s: &str, out: &mut String) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

/// A number rounded to `decimals`, written as an integer when it is one (`100`, not `100.0`).
pub(super) fn num(v: f32, decimals: i32) -> J {
    if !v.is_finite() {
        return J::Int(0);
    }
    let k = 10f64.powi(decimals);
    let r = (f64::from(v) * k).round() / k;
    if r == r.trunc() && r.abs() < 1e15 {
        // Never `-0`.
        J::Int(r as i64)
    } else {
        J::Num(r)
    }
}
/// `[x, y]`.
pub(super) fn point(p: Vec2, decimals: i32) -> J {
    arr![num(p.x, decimals), num(p.y, decimals)]
}

/// A colour's red, green and blue from 0 to 1 (its alpha goes into an opacity).
pub(super) fn colour(c: Rgba) -> J {
    let ch = |v: u8| num(f32::from(v) / 255.0, 4);
    arr![ch(c.r), ch(c.g), ch(c.b)]
}

/// A colour's alpha as a Lottie opacity, 0 to 100.
pub(super) fn opacity(c: Rgba) -> J {
    num(f32::from(c.a) / 2.55, 2)
}

/// A path's value: closed, vertices, in and out handles (relative to their vertex).
pub(super) fn path(p: &BezierPath, decimals: i32) -> J {
    let list = |v: &[Vec2]| J::Arr(v.iter().map(|&q| point(q, decimals)).collect());
    obj! { "c": p.closed, "v": list(&p.v), "i": list(&p.i), "o": list(&p.o) }
}

/// How a property changes between frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Keys {
    /// Linear between keys on every frame: a player between frames (at a higher rate) shows
    /// a blend of the two.
    Linear,
    /// Each frame's value held until the next.
    Hold,
}

/// A property with one value per frame of the animation: static when every frame has the same
/// value, else one keyframe per frame where the value changes (a key between two equal
/// neighbours says nothing and is left out). A path's value, and a number, are wrapped in an
/// array as Lottie's keyframes hold them.
pub(super) fn animated(values: Vec<J>, keys: Keys) -> J {
    let Some(first) = values.first() else {
        return fixed(J::Int(0));
    };
    if values.iter().all(|v| v == first) {
        return fixed(first.clone());
    }
    let n = values.len();
    let needed: Vec<bool> = (0..n)
        .map(|t| {
            let same_before = t > 0 && values[t - 1] == values[t];
            let same_after = t + 1 < n && values[t + 1] == values[t];
            match keys {
                Keys::Hold => !same_before,
                Keys::Linear => !(same_before && same_after),
            }
        })
        .collect();
    let mut frames = Vec::new();
    for (t, v) in values.into_iter().enumerate().filter(|&(t, _)| needed[t]) {
        // Shapes are objects, and they too are wrapped.
        let s = if v.is_arr() { v } else { J::Arr(vec![v]) };
        let key = match keys {
            Keys::Hold => obj! { "t": t, "s": s, "h": 1 },
            Keys::Linear if t + 1 < n => obj! {
                "t": t, "s": s,
                "o": obj! { "x": 0, "y": 0 },
                "i": obj! { "x": 1, "y": 1 }
            },
            Keys::Linear => obj! { "t": t, "s": s },
        };
        frames.push(key);
    }
    obj! { "a": 1, "k": frames }
}

/// A static property.
pub(super) fn fixed(v: J) -> J {
    obj! { "a": 0, "k": v }
}

/// A transform (a group's `tr`, or with `layer` a layer's `ks`): position, rotation in
/// degrees, scale in percent and opacity, each a property.
pub(super) fn transform(p: J, r: J, s: J, o: J, layer: bool) -> J {
    let a = fixed(arr![0, 0]);
    if layer {
        obj! { "a": a, "p": p, "s": s, "r": r, "o": o }
    } else {
        obj! {
            "ty": "tr", "a": a, "p": p, "s": s, "r": r, "o": o,
            "sk": fixed(J::Int(0)), "sa": fixed(J::Int(0))
        }
    }
}

/// The transform that does nothing.
pub(super) fn identity(layer: bool) -> J {
    faded(fixed(J::Int(100)), layer)
}

/// A transform that only sets the opacity `o` (a property).
pub(super) fn faded(o: J, layer: bool) -> J {
    transform(
        fixed(arr![0, 0]),
        fixed(J::Int(0)),
        fixed(arr![100, 100]),
        o,
        layer,
    )
}

/// A group of shape items (drawn last first, as Lottie draws them) ending in its transform.
pub(super) fn group(name: &str, mut items: Vec<J>, tr: J) -> J {
    items.push(tr);
    obj! { "ty": "gr", "nm": name, "it": items }
}

/// A solid fill with the nonzero rule.
pub(super) fn fill(c: Rgba) -> J {
    obj! { "ty": "fl", "c": fixed(colour(c)), "o": fixed(opacity(c)), "r": 1 }
}

/// A stroke `width` wide with round caps and joins.
pub(super) fn stroke(c: Rgba, width: J) -> J {
    obj! {
        "ty": "st", "c": fixed(colour(c)), "o": fixed(opacity(c)), "w": width,
        "lc": 2, "lj": 2, "ml": 4
    }
}

/// A shape layer.
pub(super) fn shape_layer(name: &str, ind: usize, frames: usize, ks: J, shapes: Vec<J>) -> J {
    obj! {
        "ty": 4, "nm": name, "ind": ind, "ip": 0, "op": frames, "st": 0, "sr": 1,
        "ddd": 0, "ao": 0, "bm": 0, "ks": ks, "shapes": shapes
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(v: &J) -> String {
        let mut s = String::new();
        v.write(&mut s);
        s
    }

    #[test]
    fn numbers_are_short_and_keys_keep_their_order() {
        assert_eq!(text(&num(1.0, 2)), "1");
        assert_eq!(text(&num(-0.001, 2)), "0");
        assert_eq!(text(&num(12.345_67, 2)), "12.35");
        assert_eq!(text(&num(f32::NAN, 2)), "0");
        assert_eq!(
            text(&obj! { "ty": "gr", "nm": "a\"b", "it": arr![1, true] }),
            r#"{"ty":"gr","nm":"a\"b","it":[1,true]}"#
        );
    }

    #[test]
    fn a_property_is_static_or_keyed_where_it_changes() {
        let same = animated(vec![J::Int(3), J::Int(3)], Keys::Linear);
        assert_eq!(text(&same), r#"{"a":0,"k":3}"#);
        let values: Vec<J> = [1, 1, 1, 2, 2].into_iter().map(J::Int).collect();
        let linear = text(&animated(values.clone(), Keys::Linear));
        let times: Vec<&str> = linear
            .match_indices("\"t\":")
            .map(|(i, _)| &linear[i + 4..i + 5])
            .collect();
        assert_eq!(times, ["0", "2", "3", "4"]);
        let hold = text(&animated(values, Keys::Hold));
        assert_eq!(
            hold,
            r#"{"a":1,"k":[{"t":0,"s":[1],"h":1},{"t":3,"s":[2],"h":1}]}"#
        );
    }
}
