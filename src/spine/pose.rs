//! A Spine skeleton posed: each bone's local transform at a time of an animation, and its
//! world transform (a 2x2 matrix and where the bone starts), composed down the hierarchy as
//! Spine's user guide describes its transforms and inherit modes.
//!
//! A bone's local matrix turns its x axis by `rotation + shearX` and scales it by `scaleX`,
//! and turns its y axis by `rotation + 90 + shearY` and scales it by `scaleY`; a child's
//! start is its `(x, y)` through its parent's world matrix. `normal` composes the parent's
//! matrix with the child's, `onlyTranslation` keeps the child's own. The modes that drop only
//! the parent's scale, or only its rotation, are posed only where their result is not in doubt:
//! under a parent whose world matrix is a rotation, where `noScale` and
//! `noScaleOrReflection` are `normal`, and `noRotationOrReflection` is `onlyTranslation`.
//! Under a parent with scale, shear or reflection the pose is refused, naming the bone.

use super::error::SpineError;
use super::skeleton::{CHANNELS, ChannelKind, Inherit, Local, SpineAnimation, SpineSkeleton};

/// A bone's world transform: `world(p) = (a p.x + b p.y + x, c p.x + d p.y + y)` for a point
/// `p` in the bone's own axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct World {
    /// The matrix's first row, x column.
    pub a: f64,
    /// First row, y column.
    pub b: f64,
    /// Second row, x column.
    pub c: f64,
    /// Second row, y column.
    pub d: f64,
    /// Where the bone starts.
    pub x: f64,
    /// Where the bone starts.
    pub y: f64,
}

impl World {
    /// The bone's x axis in world space (its length is the bone's scale along it).
    #[must_use]
    pub fn x_axis(&self) -> (f64, f64) {
        (self.a, self.c)
    }

    /// Whether the matrix is a rotation: orthonormal, not reflected.
    fn is_rotation(&self) -> bool {
        const TOLERANCE: f64 = 1e-6;
        let det = self.a * self.d - self.b * self.c;
        let x2 = self.a * self.a + self.c * self.c;
        let y2 = self.b * self.b + self.d * self.d;
        let dot = self.a * self.b + self.c * self.d;
        (det - 1.0).abs() < TOLERANCE
            && (x2 - 1.0).abs() < TOLERANCE
            && (y2 - 1.0).abs() < TOLERANCE
            && dot.abs() < TOLERANCE
    }
}

/// A time of one animation: what [`pose_into`] poses.
#[derive(Clone, Copy, Debug)]
pub struct At<'a> {
    /// The animation.
    pub animation: &'a SpineAnimation,
    /// Seconds from its start.
    pub time: f64,
}

/// Every bone's world transform at `at` (the setup pose for `None`) into `out`.
///
/// # Errors
/// A [`SpineError`] naming the bone whose inherit mode cannot be posed exactly there.
pub fn pose_into(
    skeleton: &SpineSkeleton,
    at: Option<At<'_>>,
    out: &mut Vec<World>,
) -> Result<(), SpineError> {
    out.clear();
    let mut animated = at.map_or(&[][..], |a| &a.animation.bones[..]).iter().peekable();
    for (k, bone) in skeleton.bones.iter().enumerate() {
        let mut local = bone.setup;
        let mut inherit = bone.inherit;
        if let (Some(at), Some((_, t))) = (at, animated.next_if(|(b, _)| *b == k)) {
            for (kind, channel) in CHANNELS.iter().zip(&t.channels) {
                if let Some(v) = channel.as_ref().and_then(|c| c.value_at(at.time)) {
                    apply(&mut local, *kind, v);
                }
            }
            if let Some(&(_, mode)) = t.inherit.iter().rev().find(|(time, _)| *time <= at.time) {
                inherit = mode;
            }
        }
        let own = local_matrix(&local);
        let world = match bone.parent {
            None => World {
                x: local.x,
                y: local.y,
                ..own
            },
            Some(p) => {
                let pw = out[p];
                let x = pw.a * local.x + pw.b * local.y + pw.x;
                let y = pw.c * local.x + pw.d * local.y + pw.y;
                let composed = World {
                    a: pw.a * own.a + pw.b * own.c,
                    b: pw.a * own.b + pw.b * own.d,
                    c: pw.c * own.a + pw.d * own.c,
                    d: pw.c * own.b + pw.d * own.d,
                    x,
                    y,
                };
                let only_own = World { x, y, ..own };
                match inherit {
                    Inherit::Normal => composed,
                    Inherit::OnlyTranslation => only_own,
                    mode if pw.is_rotation() => {
                        if mode == Inherit::NoRotationOrReflection {
                            only_own
                        } else {
                            composed
                        }
                    }
                    mode => {
                        let when = at.map_or("in the setup pose".to_string(), |a| {
                            format!("in animation \"{}\" at {} s", a.animation.name, a.time)
                        });
                        return Err(SpineError::at(
                            format!("bones[{k}]"),
                            format!(
                                "bone \"{}\" inherits \"{}\" from a parent (\"{}\") that is scaled, sheared \
                                 or reflected {when}: toonbend poses this mode exactly only under a parent \
                                 that is not; set the bone's inherit to normal or onlyTranslation",
                                bone.name,
                                mode.name(),
                                skeleton.bones[p].name
                            ),
                        ));
                    }
                }
            }
        };
        out.push(world);
    }
    Ok(())
}

/// A timeline's value laid on the setup transform: rotations, translations and shears add,
/// scales multiply.
fn apply(local: &mut Local, kind: ChannelKind, v: f64) {
    match kind {
        ChannelKind::Rotate => local.rotation += v,
        ChannelKind::TranslateX => local.x += v,
        ChannelKind::TranslateY => local.y += v,
        ChannelKind::ScaleX => local.scale_x *= v,
        ChannelKind::ScaleY => local.scale_y *= v,
        ChannelKind::ShearX => local.shear_x += v,
        ChannelKind::ShearY => local.shear_y += v,
    }
}

/// The local matrix (no translation).
fn local_matrix(l: &Local) -> World {
    let x_angle = (l.rotation + l.shear_x).to_radians();
    let y_angle = (l.rotation + 90.0 + l.shear_y).to_radians();
    World {
        a: x_angle.cos() * l.scale_x,
        b: y_angle.cos() * l.scale_y,
        c: x_angle.sin() * l.scale_x,
        d: y_angle.sin() * l.scale_y,
        x: 0.0,
        y: 0.0,
    }
}
