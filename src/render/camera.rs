//! The camera of a clip: one survey of every frame, straight and with the rig's own bends,
//! fixes the scale, where the camera looks (fixed, or following the root's x), the ground,
//! its tick spacing and what casts shadows, so any range of frames is framed as the whole.

use glam::Vec2;
use tiny_skia::Transform;

use super::settings::{Framing, RenderSettings};
use super::stage::{Caster, StagePlan};
use crate::anim::{self, Pose};
use crate::geom::{Bounds, DeformedFrame, PreparedRig};
use crate::rig2d::{ClipId, Rig, YAxis};
use crate::solve::{ClipBends, deformers_into};

/// Where the camera of a clip is on every frame.
#[derive(Clone, Debug)]
pub(crate) struct Camera {
    /// Pixels per rig unit.
    pub scale: f32,
    /// The world point at the canvas centre (x relative to the root's x when following).
    centre: Vec2,
    /// Whether the camera follows the root's x.
    pub follow: bool,
    /// The root's x on each frame of the first cycle.
    root_x: Vec<f32>,
    /// How far the root's x moves over one cycle of a looping clip (0 for other clips).
    travel: f32,
    /// The canvas size in pixels.
    width: f32,
    height: f32,
}

/// A frame's art and skeleton, measured while framing.
struct Survey {
    bounds: Bounds,
    root_x: f32,
}

impl Camera {
    /// Surveys every frame of `clip`, drawn straight and with `own` (the rig's own bends),
    /// and frames it for `settings`: the camera and the stage.
    pub fn survey(
        rig: &Rig,
        clip: ClipId,
        prepared: &PreparedRig,
        own: &ClipBends,
        settings: &RenderSettings,
    ) -> (Camera, StagePlan) {
        let up = match rig.y_axis() {
            YAxis::Up => 1.0,
            YAxis::Down => -1.0,
        };
        let frames = own.frames();

        // Survey every frame, straight and with the rig's own bends.
        let setup = anim::sample(rig, None, 0.0);
        let size = joints_bounds(&setup).size().max_element().max(1e-3);
        let coarse = size * 2e-3;
        let leaves: Vec<Caster> = rig
            .bone_ids()
            .filter(|&b| rig.bone(b).children().is_empty())
            .map(|b| Caster::new(rig, b))
            .collect();
        let mut lowest_of_leaf = vec![f32::INFINITY; leaves.len()];
        let mut surveys = Vec::with_capacity(frames);
        let (mut pose, mut d, mut frame) = (Pose::default(), Vec::new(), DeformedFrame::default());
        for t in 0..frames {
            anim::sample_into(rig, Some(clip), t as f32, &mut pose);
            let mut bounds = joints_bounds(&pose);
            for bent in [false, true] {
                if bent {
                    own.deformers_into(rig, &pose, t, &mut d);
                } else {
                    deformers_into(rig, &pose, |_| None, &mut d);
                }
                prepared.deform_into(&d, coarse, &mut frame);
                if let Some(b) = frame.bounds() {
                    bounds = bounds.union(b);
                }
                for (leaf, low) in leaves.iter().zip(&mut lowest_of_leaf) {
                    *low = low.min(leaf.measure(&frame, &pose, up).low);
                }
            }
            surveys.push(Survey {
                bounds,
                root_x: pose.bones.first().map_or(0.0, |b| b.start.x),
            });
        }

        let lowest = surveys
            .iter()
            .map(|s| if up > 0.0 { s.bounds.min.y } else { -s.bounds.max.y })
            .fold(f32::INFINITY, f32::min);
        let ground = rig.stage().ground().unwrap_or(lowest * up);
        let relative = |s: &Survey| s.bounds.translate(Vec2::new(-s.root_x, 0.0));
        let union = |f: &dyn Fn(&Survey) -> Bounds| surveys.iter().map(f).reduce(Bounds::union);
        let rel = union(&relative).unwrap_or(Bounds::point(Vec2::ZERO));
        let abs = union(&|s: &Survey| s.bounds).unwrap_or(Bounds::point(Vec2::ZERO));
        let travel = surveys.iter().map(|s| s.root_x).fold(f32::NEG_INFINITY, f32::max)
            - surveys.iter().map(|s| s.root_x).fold(f32::INFINITY, f32::min);
        let follow = match settings.framing {
            Framing::Fit => false,
            Framing::Follow => true,
            Framing::Auto => travel > 0.25 * rel.size().max_element(),
        };
        // The character's size, for line weights, tick spacing and what counts as touching
        // the ground: its height, or half its width for a character lying down.
        let height = abs.size().y.max(0.5 * rel.size().x).max(1e-3);
        let casters = match rig.stage().shadows() {
            Some(bones) => bones.iter().map(|&b| Caster::new(rig, b)).collect(),
            None => leaves
                .into_iter()
                .zip(&lowest_of_leaf)
                .filter(|(_, low)| **low - ground * up <= 0.04 * height)
                .map(|(c, _)| c)
                .collect(),
        };
        let stage = StagePlan {
            ground,
            up,
            casters,
            spacing: nice_spacing(height * 0.3),
            height,
        };

        // Frame the character, the ground line and its ticks.
        let mut view = if follow { rel } else { abs };
        let tick = height * 0.05;
        view = view.union(Bounds::point(Vec2::new(view.min.x, ground - up * tick)));
        view = view.union(Bounds::point(Vec2::new(view.min.x, ground)));
        let (w, h) = (settings.width as f32, settings.height as f32);
        let m = settings.margin * w.min(h);
        let span = view.size().max(Vec2::splat(size * 1e-3));
        let scale = ((w - 2.0 * m).max(1.0) / span.x).min((h - 2.0 * m).max(1.0) / span.y);
        let travel = if rig.clip(clip).looping() {
            let root_at = |t: usize| {
                anim::sample(rig, Some(clip), t as f32)
                    .bones
                    .first()
                    .map_or(0.0, |b| b.start.x)
            };
            root_at(frames) - root_at(0)
        } else {
            0.0
        };
        let camera = Camera {
            scale,
            centre: view.centre(),
            follow,
            root_x: surveys.iter().map(|s| s.root_x).collect(),
            travel,
            width: w,
            height: h,
        };
        (camera, stage)
    }

    /// The world-to-pixel transform of `frame` of a clip of `frames` frames (y flipped when
    /// the rig's y is up, `up` = 1). A later cycle of a looping clip is framed as the first,
    /// moved on by the clip's travel per cycle.
    pub fn transform(&self, frame: usize, frames: usize, up: f32) -> Transform {
        let (cycle, local) = (frame / frames, frame % frames);
        let mut centre = self.centre;
        if self.follow {
            centre.x += self.root_x[local];
        }
        if cycle > 0 {
            centre.x += cycle as f32 * self.travel;
        }
        let (w, h) = (self.width, self.height);
        let s = self.scale;
        let sy = s * -up;
        Transform::from_row(s, 0.0, 0.0, sy, 0.5 * w - s * centre.x, 0.5 * h - sy * centre.y)
    }
}

fn joints_bounds(pose: &Pose) -> Bounds {
    pose.bones
        .iter()
        .map(|b| Bounds::point(b.start).union(Bounds::point(b.end)))
        .reduce(Bounds::union)
        .unwrap_or(Bounds::point(Vec2::ZERO))
}

/// 1, 2 or 5 times a power of ten, near `x`.
fn nice_spacing(x: f32) -> f32 {
    if !(x > 0.0 && x.is_finite()) {
        return 1.0;
    }
    let p = 10f32.powf(x.log10().floor());
    let m = x / p;
    let n = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    };
    n * p
}
