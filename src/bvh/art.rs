//! Plain strokes for an imported capture, so that it renders at once: tapered tubes on the
//! limbs, ellipses on the rest, sized by the figure's height, the far side drawn first.

use crate::bvh::Limb;
use crate::format::{StrokeFile, StrokeKindFile};

/// What a bone draws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Role {
    /// The root handle: a disc at the hips.
    Pelvis,
    /// A thigh, shin, upper arm or forearm: a tapered limb stroke.
    Limb(Limb),
    /// A foot: a flat ellipse.
    Foot,
    /// A hand: a small ellipse.
    Hand,
    /// The head: a disc.
    Head,
    /// A spine or neck segment: a broad ellipse.
    Torso,
    /// Anything else on one side (clavicle, hip joint, toe, finger): a thin ellipse.
    Small,
}

/// Where a bone's art is drawn, from back to front.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Layer {
    /// The side away from the viewer, under the body.
    Far,
    /// The spine, neck, head and pelvis.
    Body,
    /// The side toward the viewer (both sides in a front view), over the body.
    Near,
}

/// One bone as the art sees it.
#[derive(Clone, Debug)]
pub(crate) struct BoneArt {
    pub name: String,
    pub length: f32,
    pub role: Role,
    pub layer: Layer,
    /// Arms are drawn over legs in the same layer.
    pub arm: bool,
}

const INK: &str = "#2a2a2a";

/// An ellipse centred at `(cx, 0)` in the bone's frame, as four cubic arcs.
fn ellipse(cx: f32, rx: f32, ry: f32) -> String {
    const K: f32 = 0.552_284_8;
    let (kx, ky) = (K * rx, K * ry);
    let (l, r) = (cx - rx, cx + rx);
    format!(
        "M{l:.4} 0 C{l:.4} {:.4} {:.4} {:.4} {cx:.4} {:.4} C{:.4} {:.4} {r:.4} {:.4} {r:.4} 0 \
         C{r:.4} {ky:.4} {:.4} {ry:.4} {cx:.4} {ry:.4} C{:.4} {ry:.4} {l:.4} {ky:.4} {l:.4} 0 Z",
        -ky,
        cx - kx,
        -ry,
        -ry,
        cx + kx,
        -ry,
        -ky,
        cx + kx,
        cx - kx,
    )
}

pub(crate) fn strokes(bones: &[BoneArt], height: f32) -> Vec<StrokeFile> {
    let h = height;
    bones
        .iter()
        .map(|b| {
            let l = b.length;
            let fill = match b.layer {
                Layer::Far => "#c99a72",
                Layer::Body => "#e2b184",
                Layer::Near => "#f2c9a0",
            };
            let (kind, path, width) = match b.role {
                Role::Limb(limb) => {
                    let w = match limb {
                        Limb::Thigh => [0.075, 0.06],
                        Limb::Shin => [0.06, 0.045],
                        Limb::UpperArm => [0.05, 0.04],
                        _ => [0.042, 0.034],
                    };
                    (
                        StrokeKindFile::Limb,
                        format!("M0 0 L{l:.4} 0"),
                        Some([w[0] * h, w[1] * h]),
                    )
                }
                Role::Pelvis => (StrokeKindFile::Shape, ellipse(0.0, 0.07 * h, 0.07 * h), None),
                Role::Head => {
                    let r = (0.6 * l).max(0.07 * h);
                    (StrokeKindFile::Shape, ellipse(0.5 * l, r, r), None)
                }
                Role::Foot => (
                    StrokeKindFile::Shape,
                    ellipse(0.5 * l, 0.5 * l + 0.02 * h, 0.03 * h),
                    None,
                ),
                Role::Hand => (
                    StrokeKindFile::Shape,
                    ellipse(0.5 * l, 0.5 * l + 0.015 * h, 0.025 * h),
                    None,
                ),
                Role::Torso => (
                    StrokeKindFile::Shape,
                    ellipse(0.5 * l, 0.5 * l + 0.03 * h, 0.07 * h),
                    None,
                ),
                Role::Small => {
                    let ry = (0.3 * l).clamp(0.01 * h, 0.03 * h);
                    (StrokeKindFile::Shape, ellipse(0.5 * l, 0.5 * l, ry), None)
                }
            };
            let base = match b.layer {
                Layer::Far => -20,
                Layer::Body => 0,
                Layer::Near => 20,
            };
            let order = base
                + if b.arm { 5 } else { 0 }
                + match b.role {
                    Role::Head => 2,
                    Role::Pelvis => 1,
                    _ => 0,
                };
            StrokeFile {
                name: b.name.clone(),
                bones: vec![b.name.clone()],
                kind,
                path,
                width,
                fill: Some(fill.to_string()),
                ink: Some(INK.to_string()),
                ink_width: 0.006 * h,
                order,
            }
        })
        .collect()
}
