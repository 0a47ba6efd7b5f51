//! The stage as Lottie layers, in canvas pixels as the PNG renderer paints it: the
//! background, the ground (its band, and its ticks fixed in the world, sliding as the camera
//! follows), and the contact shadows (radial gradients in ellipses).

use std::collections::BTreeMap;

use glam::Vec2;

use super::doc::{self, J, Keys, animated, arr, fixed, group, identity, obj, shape_layer};
use super::record::FrameRecord;
use crate::render::{SHADOW, SHADOW_STOPS};
use crate::rig2d::Rgba;

/// Decimals of pixel coordinates: a 0.005 px rounding at most.
const PX: i32 = 2;

/// A rectangle from `(x0, y0)` to `(x1, y1)`, filled.
fn rect(x0: f32, y0: f32, x1: f32, y1: f32, colour: Rgba) -> Vec<J> {
    let c = Vec2::new(0.5 * (x0 + x1), 0.5 * (y0 + y1));
    vec![
        obj! {
            "ty": "rc", "d": 1, "p": fixed(doc::point(c, PX)),
            "s": fixed(doc::point(Vec2::new(x1 - x0, y1 - y0), PX)), "r": fixed(J::Int(0))
        },
        doc::fill(colour),
    ]
}

/// The background layer.
pub(super) fn background(frames: &[FrameRecord], size: (u32, u32), ind: usize) -> J {
    let (w, h) = (size.0 as f32, size.1 as f32);
    let shapes = vec![group(
        "background",
        rect(0.0, 0.0, w, h, frames[0].background),
        identity(false),
    )];
    shape_layer("background", ind, frames.len(), identity(true), shapes)
}

/// The ground layer, or `None` when no frame has a ground.
pub(super) fn ground(frames: &[FrameRecord], size: (u32, u32), keys: Keys, ind: usize) -> Option<J> {
    let (first, colour) = frames.iter().find_map(|f| f.ground.clone())?;
    let w = size.0 as f32;
    let band = group(
        "band",
        rect(
            0.0,
            first.y - 0.5 * first.weight,
            w,
            first.y + 0.5 * first.weight,
            colour,
        ),
        identity(false),
    );
    // Each tick belongs to a world x: the union of every frame's ticks is one pattern, moved
    // by the camera's x as the character's layer is.
    let mut ticks: BTreeMap<i64, (Vec2, Vec2)> = BTreeMap::new();
    for f in frames {
        let Some((marks, _)) = &f.ground else { continue };
        let (sx, tx) = (f.transform.sx, f.transform.tx);
        for (a, b) in &marks.ticks {
            let world = (a.x - tx) / sx;
            let base = Vec2::new(sx * world, a.y);
            ticks
                .entry((f64::from(world) * 100.0).round() as i64)
                .or_insert((base, base + Vec2::new(b.x - a.x, b.y - a.y)));
        }
    }
    let mut items: Vec<J> = ticks
        .values()
        .map(|&(a, b)| {
            let path = obj! {
                "c": false, "v": arr![doc::point(a, PX), doc::point(b, PX)],
                "i": arr![arr![0, 0], arr![0, 0]], "o": arr![arr![0, 0], arr![0, 0]]
            };
            obj! { "ty": "sh", "ks": fixed(path) }
        })
        .collect();
    items.push(doc::stroke(colour, fixed(doc::num(first.weight, PX))));
    let offsets = frames
        .iter()
        .map(|f| {
            let dy = f.ground.as_ref().map_or(0.0, |(m, _)| m.y - first.y);
            doc::point(Vec2::new(f.transform.tx, dy), PX)
        })
        .collect();
    let tr = doc::transform(
        animated(offsets, keys),
        fixed(J::Int(0)),
        fixed(arr![100, 100]),
        fixed(J::Int(100)),
        false,
    );
    let shapes = vec![group("ticks", items, tr), band];
    Some(shape_layer("ground", ind, frames.len(), identity(true), shapes))
}

/// The shadows layer: one group for each shadow a frame has at most, hidden on frames with
/// fewer. Each is a circle of radius 100 scaled to the oval, so its radial gradient is
/// squashed with it as the renderer's is.
pub(super) fn shadows(frames: &[FrameRecord], keys: Keys, ind: usize) -> Option<J> {
    let most = frames.iter().map(|f| f.shadows.len()).max().unwrap_or(0);
    if most == 0 {
        return None;
    }
    let (r, g, b, a) = SHADOW;
    let ch = |v: u8| doc::num(f32::from(v) / 255.0, 4);
    let mut stops: Vec<J> = Vec::new();
    for (at, _) in SHADOW_STOPS {
        stops.extend([doc::num(at, 3), ch(r), ch(g), ch(b)]);
    }
    for (at, k) in SHADOW_STOPS {
        stops.extend([doc::num(at, 3), doc::num(a * k, 4)]);
    }
    let gradient = obj! {
        "ty": "gf", "o": fixed(J::Int(100)), "r": 1,
        "g": obj! { "p": SHADOW_STOPS.len(), "k": fixed(J::Arr(stops)) },
        "s": fixed(arr![0, 0]), "e": fixed(arr![100, 0]), "t": 2,
        "h": fixed(J::Int(0)), "a": fixed(J::Int(0))
    };
    let circle = obj! { "ty": "el", "d": 1, "p": fixed(arr![0, 0]), "s": fixed(arr![200, 200]) };
    let mut shapes = Vec::with_capacity(most);
    for i in 0..most {
        // A frame without this shadow holds the last one's place, unseen.
        let mut last = None;
        let ovals: Vec<_> = frames
            .iter()
            .map(|f| {
                last = f.shadows.get(i).copied().or(last);
                (last, f.shadows.len() > i)
            })
            .collect();
        let fallback = ovals.iter().find_map(|(o, _)| *o);
        let at = |k: usize| ovals[k].0.or(fallback).expect("some frame has this shadow");
        let n = frames.len();
        let p = (0..n)
            .map(|k| doc::point(Vec2::new(at(k).cx, at(k).cy), PX))
            .collect();
        let s = (0..n)
            .map(|k| doc::point(Vec2::new(at(k).rx, at(k).ry), PX))
            .collect();
        let o = (0..n)
            .map(|k| doc::num(if ovals[k].1 { 100.0 * at(k).alpha } else { 0.0 }, 2))
            .collect();
        let tr = doc::transform(
            animated(p, keys),
            fixed(J::Int(0)),
            animated(s, keys),
            animated(o, keys),
            false,
        );
        shapes.push(group(
            &format!("shadow {i}"),
            vec![circle.clone(), gradient.clone()],
            tr,
        ));
    }
    Some(shape_layer("shadows", ind, frames.len(), identity(true), shapes))
}
