//! Cartoon strokes for an imported skeleton, so that it renders at once as a figure: one
//! tapered tube per leg (hip to ankle) and per arm (shoulder to wrist), so a bend flows
//! through the knee and elbow; shoes from ankle to toe; mittens; a bean of a torso along the
//! spine with shorts over its bottom; a neck; a big round head. Sized by the figure's height,
//! the far side drawn under the body and a shade darker. Joints the body covers (hip joints,
//! clavicles, fingers) draw nothing.

use super::looks::{BoneLook, Layer, Role};
use super::names::Limb;
use super::skeleton::Skeleton;
use crate::format::{StrokeFile, StrokeKindFile};

/// One bone as the art sees it.
#[derive(Clone, Debug)]
struct BoneArt {
    name: String,
    length: f32,
    role: Role,
    layer: Layer,
    /// The bone's parent (an index into the same list), `None` for the root.
    parent: Option<usize>,
    /// See [`BoneLook::toward`].
    toward: Option<f32>,
}

/// The palette: the ink, and each part's fill on the near side (the far side is darker).
const INK: &str = "#1d1a1f";
const SKIN: [u8; 3] = [0xf4, 0xc9, 0xa0];
const SHIRT: [u8; 3] = [0xd9, 0x48, 0x3b];
const TROUSERS: [u8; 3] = [0x2f, 0x4b, 0x8f];
const SHOES: [u8; 3] = [0x3a, 0x2a, 0x20];
const GLOVES: [u8; 3] = [0xfb, 0xf8, 0xf0];
/// The far side's fills are these colours times this.
const FAR_SHADE: f32 = 0.8;

/// Sizes as fractions of the figure's height.
mod size {
    /// Ink width: about 1/120 of the height.
    pub const INK: f32 = 0.008;
    /// Leg tube widths at the hip and the ankle.
    pub const LEG: [f32; 2] = [0.075, 0.045];
    /// Arm tube widths at the shoulder and the wrist.
    pub const ARM: [f32; 2] = [0.05, 0.032];
    /// Shoe tube widths at the ankle and the toe.
    pub const SHOE: [f32; 2] = [0.06, 0.05];
    /// Neck tube width.
    pub const NECK: f32 = 0.05;
    /// Torso bean widths at the hips and the chest.
    pub const TORSO: [f32; 2] = [0.15, 0.19];
    /// How far the torso reaches below the spine's start, and stops short of its end.
    pub const TORSO_BELOW: f32 = 0.05;
    pub const TORSO_SHORT: f32 = 0.045;
    /// Head radius.
    pub const HEAD: f32 = 0.088;
    /// Mitten half-height; its length is the hand's and its fingers', at least this.
    pub const MITTEN: f32 = 0.034;
    pub const MITTEN_LENGTH: f32 = 0.065;
    /// A bone nothing else covers.
    pub const THIN: f32 = 0.02;
    /// The pelvis disc of a rig without a spine.
    pub const PELVIS: f32 = 0.075;
}

/// How far a shoe's inked outline reaches below the joint at its toe: where the ground
/// goes under a planted foot (a figure `height` tall).
#[must_use]
pub fn sole_below_joint(height: f32) -> f32 {
    (0.5 * size::SHOE[1] + size::INK) * height
}

fn hex(rgb: [u8; 3], layer: Layer) -> String {
    let k = if layer == Layer::Far { FAR_SHADE } else { 1.0 };
    let c = rgb.map(|v| (f32::from(v) * k).round() as u8);
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// An ellipse centred at `(cx, 0)` in the bone's frame, as four cubic arcs.
fn ellipse(cx: f32, rx: f32, ry: f32) -> String {
    ellipse_at(cx, 0.0, rx, ry)
}

/// An ellipse centred at `(cx, cy)` in the bone's frame.
fn ellipse_at(cx: f32, cy: f32, rx: f32, ry: f32) -> String {
    const K: f32 = 0.552_284_8;
    let (kx, ky) = (K * rx, K * ry);
    let p = |x: f32, y: f32| format!("{:.4} {:.4}", cx + x, cy + y);
    format!(
        "M{} C{} {} {} C{} {} {} C{} {} {} C{} {} {} Z",
        p(-rx, 0.0),
        p(-rx, -ky),
        p(-kx, -ry),
        p(0.0, -ry),
        p(kx, -ry),
        p(rx, -ky),
        p(rx, 0.0),
        p(rx, ky),
        p(kx, ry),
        p(0.0, ry),
        p(-kx, ry),
        p(-rx, ky),
        p(-rx, 0.0),
    )
}

/// Shorts in the first spine bone's frame: flat across at `top`, straight sides `w` from the
/// spine, a round seat below `bottom`.
fn shorts(top: f32, bottom: f32, w: f32) -> String {
    const K: f32 = 0.552_284_8;
    let (b, k) = (bottom, K * w);
    format!(
        "M{top:.4} {:.4} L{b:.4} {:.4} C{:.4} {:.4} {:.4} {:.4} {:.4} 0 \
         C{:.4} {:.4} {:.4} {w:.4} {b:.4} {w:.4} L{top:.4} {w:.4} Z",
        -w,
        -w,
        b - k,
        -w,
        b - w,
        -k,
        b - w,
        b - w,
        k,
        b - k,
    )
}

/// A stroke being built.
struct Part {
    name: String,
    bones: Vec<usize>,
    kind: StrokeKindFile,
    path: String,
    width: Option<[f32; 2]>,
    fill: String,
    order: i32,
}

/// The children of every bone, in order, listed once: walking a subtree through them costs
/// its size, where a search of every bone for each step made a deep skeleton cubic.
fn child_lists(bones: &[BoneArt]) -> Vec<Vec<usize>> {
    let mut lists = vec![Vec::new(); bones.len()];
    for (c, b) in bones.iter().enumerate() {
        if let Some(p) = b.parent {
            lists[p].push(c);
        }
    }
    lists
}

/// What the art makes of a skeleton before drawing it.
struct Plan {
    /// Each bone's role, with the hand and foot found where no name gives them.
    roles: Vec<Role>,
    /// The torso bones from the root up to the neck or head.
    spine: Vec<usize>,
    /// Bones inside the body that only carry a limb to where it starts (a hip joint, a
    /// clavicle, the offset from the root or chest to one): the torso covers them.
    connector: Vec<bool>,
}

impl Plan {
    fn new(bones: &[BoneArt]) -> Plan {
        let lists = child_lists(bones);
        let children = |k: usize| lists[k].iter().copied();
        let role = |k: usize| bones[k].role;
        // What each hinge bone ends in: the forearm's hand (named, else its first child that is
        // not a thumb) and the shin's foot (named, else its first child).
        let mut role_of: Vec<Role> = bones.iter().map(|b| b.role).collect();
        for k in 0..bones.len() {
            let (wanted, skip_thumb) = match role(k) {
                Role::Limb(Limb::Forearm) => (Role::Hand, true),
                Role::Limb(Limb::Shin) => (Role::Foot, false),
                _ => continue,
            };
            if children(k).any(|c| role(c) == wanted) {
                continue;
            }
            let pick = children(k).find(|&c| {
                role(c) == Role::Small
                    && !(skip_thumb && bones[c].name.to_ascii_lowercase().contains("thumb"))
            });
            if let Some(c) = pick {
                role_of[c] = wanted;
            }
        }
        let role = |k: usize| role_of[k];

        // The spine: the chain of torso bones that leads to the neck or head.
        let spine: Vec<usize> = {
            let top = (0..bones.len())
                .filter(|&k| matches!(role(k), Role::Neck | Role::Head))
                .filter_map(|k| bones[k].parent)
                .find(|&p| role(p) == Role::Torso);
            let mut chain = Vec::new();
            let mut at = top;
            while let Some(k) = at.filter(|&k| role(k) == Role::Torso) {
                chain.push(k);
                at = bones[k].parent;
            }
            chain.reverse();
            chain
        };

        // Parents come before their children in the list.
        let loose = |k: usize| matches!(role(k), Role::Small | Role::Torso) && !spine.contains(&k);
        let leads_to_limb = |k: usize| {
            let mut stack = vec![k];
            while let Some(at) = stack.pop() {
                for c in children(at) {
                    match role(c) {
                        Role::Limb(_) => return true,
                        _ if loose(c) => stack.push(c),
                        _ => {}
                    }
                }
            }
            false
        };
        let mut connector = vec![false; bones.len()];
        for k in 0..bones.len() {
            let on_body = bones[k]
                .parent
                .is_some_and(|p| matches!(role(p), Role::Pelvis | Role::Torso) || connector[p]);
            connector[k] = loose(k) && on_body && leads_to_limb(k);
        }
        Plan {
            roles: role_of,
            spine,
            connector,
        }
    }

    /// Whether an ancestor of `k` has role `r`.
    fn under(&self, bones: &[BoneArt], k: usize, r: Role) -> bool {
        let mut at = bones[k].parent;
        while let Some(p) = at {
            if self.roles[p] == r {
                return true;
            }
            at = bones[p].parent;
        }
        false
    }
}

/// The strokes of a figure `height` tall: `skeleton` drawn as `looks` says, one look per
/// bone.
///
/// # Panics
/// If `looks` does not have one entry per bone.
#[must_use]
pub fn tube_art(skeleton: &Skeleton, looks: &[BoneLook], height: f32) -> Vec<StrokeFile> {
    assert_eq!(looks.len(), skeleton.bones().len(), "tube_art: one look per bone");
    let bones: Vec<BoneArt> = skeleton
        .bones()
        .iter()
        .zip(looks)
        .map(|(b, look)| BoneArt {
            name: b.name.clone(),
            length: b.length,
            role: look.role,
            layer: look.layer,
            parent: b.parent,
            toward: look.toward,
        })
        .collect();
    strokes(&bones, height)
}

fn strokes(bones: &[BoneArt], height: f32) -> Vec<StrokeFile> {
    let h = height;
    let plan = Plan::new(bones);
    let Plan {
        roles,
        spine,
        connector,
    } = &plan;
    let lists = child_lists(bones);
    let children = |k: usize| lists[k].iter().copied();
    let role = |k: usize| roles[k];
    let under = |k: usize, r: Role| plan.under(bones, k, r);
    let is_limb = |k: usize, l: Limb| role(k) == Role::Limb(l);
    let chain_len = |chain: &[usize]| chain.iter().map(|&k| bones[k].length).sum::<f32>();
    let base = |layer: Layer| match layer {
        Layer::Far => -20,
        Layer::Body => 0,
        Layer::Near => 20,
    };

    let mut parts: Vec<Part> = Vec::new();
    let mut done = vec![false; bones.len()];
    let tube = |name: &str, chain: Vec<usize>, width: [f32; 2], fill: String, order: i32| Part {
        name: name.to_string(),
        path: format!("M0 0 L{:.4} 0", chain_len(&chain)),
        bones: chain,
        kind: StrokeKindFile::Limb,
        width: Some(width.map(|w| w * h)),
        fill,
        order,
    };
    for k in 0..bones.len() {
        if done[k] {
            continue;
        }
        let b = &bones[k];
        let o = base(b.layer);
        let single_child = |k: usize, want: Role| children(k).find(|&c| role(c) == want);
        match role(k) {
            Role::Limb(upper @ (Limb::Thigh | Limb::UpperArm)) => {
                let lower = if upper == Limb::Thigh {
                    Limb::Shin
                } else {
                    Limb::Forearm
                };
                let mut chain = vec![k];
                if let Some(c) = children(k).find(|&c| is_limb(c, lower)) {
                    chain.push(c);
                    done[c] = true;
                }
                parts.push(if upper == Limb::Thigh {
                    tube(&b.name, chain, size::LEG, hex(TROUSERS, b.layer), o)
                } else {
                    tube(&b.name, chain, size::ARM, hex(SKIN, b.layer), o + 5)
                });
            }
            Role::Limb(Limb::Shin) => parts.push(tube(
                &b.name,
                vec![k],
                [size::LEG[0] * 0.8, size::LEG[1]],
                hex(TROUSERS, b.layer),
                o,
            )),
            Role::Limb(_) => parts.push(tube(&b.name, vec![k], size::ARM, hex(SKIN, b.layer), o + 5)),
            Role::Foot => {
                // The foot and its toe each on its own bone, so the toe casts the shadow as
                // it comes down; next to each other with one style, they are drawn as one
                // shoe (a joined limb group: one outline, no seam at the ball of the foot).
                // In a side view the shoe sits low, toward the sole, with a heel behind the
                // ankle, so a planted foot stands on the ground the capture's toes touch.
                let fill = hex(SHOES, b.layer);
                let [w0, w1] = size::SHOE;
                let l = b.length;
                let (heel, drop) = b.toward.map_or((0.0, 0.0), |s| (0.15 * l, s * 0.2 * l));
                let shoe = |name: &str, chain: Vec<usize>, width: [f32; 2]| {
                    let mut p = tube(name, chain, width, fill.clone(), o + 1);
                    p.path = format!("M{:.4} {drop:.4} L{:.4} 0", -heel, chain_len(&p.bones));
                    p
                };
                match single_child(k, Role::Small) {
                    Some(c) => {
                        let mid = 0.5 * (w0 + w1);
                        parts.push(shoe(&b.name, vec![k], [w0, mid]));
                        parts.push(tube(&bones[c].name, vec![c], [mid, w1], fill.clone(), o + 1));
                        done[c] = true;
                    }
                    None => parts.push(shoe(&b.name, vec![k], size::SHOE)),
                }
            }
            Role::Hand => {
                // The mitten runs over the hand and its fingers.
                let fingers = children(k)
                    .filter(|&c| !bones[c].name.to_ascii_lowercase().contains("thumb"))
                    .map(|c| bones[c].length)
                    .fold(0.0f32, f32::max);
                let length = (b.length + fingers).max(size::MITTEN_LENGTH * h);
                let path = ellipse(0.42 * length, 0.55 * length, size::MITTEN * h);
                parts.push(Part {
                    name: b.name.clone(),
                    bones: vec![k],
                    kind: StrokeKindFile::Shape,
                    path,
                    width: None,
                    fill: hex(GLOVES, b.layer),
                    order: o + 6,
                });
            }
            Role::Neck => {
                let mut chain = vec![k];
                while let Some(c) = single_child(*chain.last().unwrap_or(&k), Role::Neck) {
                    chain.push(c);
                    done[c] = true;
                }
                parts.push(tube(&b.name, chain, [size::NECK; 2], hex(SKIN, b.layer), o));
            }
            Role::Head => {
                let r = size::HEAD * h;
                // The skull's top a little past the bone's end, whatever the bone's length.
                let cx = (b.length + 0.15 * r - r).max(0.5 * b.length);
                let head = |name: String, path: String, fill: String, order: i32| Part {
                    name,
                    bones: vec![k],
                    kind: StrokeKindFile::Shape,
                    path,
                    width: None,
                    fill,
                    order,
                };
                parts.push(head(b.name.clone(), ellipse(cx, r, r), hex(SKIN, b.layer), o + 3));
                if let Some(f) = b.toward {
                    // A profile: an ear at the back of the skull, an eye and a nose in front,
                    // so the head shows which way the figure walks.
                    let at =
                        |x: f32, y: f32, rx: f32, ry: f32| ellipse_at(cx + x * r, f * y * r, rx * r, ry * r);
                    let skin = hex(SKIN, b.layer);
                    parts.push(head(
                        format!("{} ear", b.name),
                        at(-0.06, -0.22, 0.24, 0.15),
                        skin.clone(),
                        o + 4,
                    ));
                    parts.push(head(
                        format!("{} eye", b.name),
                        at(0.14, 0.52, 0.19, 0.1),
                        INK.to_string(),
                        o + 4,
                    ));
                    parts.push(head(
                        format!("{} nose", b.name),
                        at(-0.06, 0.97, 0.2, 0.19),
                        skin,
                        o + 4,
                    ));
                }
            }
            Role::Torso if spine.first() == Some(&k) => {
                let below = size::TORSO_BELOW * h;
                let length = chain_len(spine);
                parts.push(Part {
                    name: b.name.clone(),
                    path: format!("M{:.4} 0 L{:.4} 0", -below, length - size::TORSO_SHORT * h),
                    bones: spine.clone(),
                    kind: StrokeKindFile::Limb,
                    width: Some(size::TORSO.map(|w| w * h)),
                    fill: hex(SHIRT, b.layer),
                    order: o + 1,
                });
                let w = 0.5 * size::TORSO[0] * h + 0.25 * size::INK * h;
                let top = 0.0;
                parts.push(Part {
                    name: format!("{} shorts", b.name),
                    bones: vec![k],
                    kind: StrokeKindFile::Shape,
                    path: shorts(top, -below, w),
                    width: None,
                    fill: hex(TROUSERS, b.layer),
                    order: o + 2,
                });
                for &s in spine {
                    done[s] = true;
                }
            }
            Role::Pelvis if spine.is_empty() => {
                let r = size::PELVIS * h;
                parts.push(Part {
                    name: b.name.clone(),
                    bones: vec![k],
                    kind: StrokeKindFile::Shape,
                    path: ellipse(0.0, r, r),
                    width: None,
                    fill: hex(TROUSERS, b.layer),
                    order: o + 2,
                });
            }
            Role::Pelvis => {}
            Role::Small | Role::Torso => {
                // Covered by the body, a mitten (a finger, or a thumb on the wrist) or a shoe.
                let at_wrist = b.parent.is_some_and(|p| is_limb(p, Limb::Forearm));
                if connector[k] || at_wrist || under(k, Role::Hand) || under(k, Role::Foot) {
                    continue;
                }
                let fill = if role(k) == Role::Torso {
                    hex(SHIRT, b.layer)
                } else {
                    hex(SKIN, b.layer)
                };
                parts.push(tube(&b.name, vec![k], [size::THIN; 2], fill, o));
            }
        }
        done[k] = true;
    }

    parts
        .into_iter()
        .map(|p| StrokeFile {
            name: p.name,
            bones: p.bones.iter().map(|&k| bones[k].name.clone()).collect(),
            kind: p.kind,
            path: p.path,
            width: p.width,
            fill: Some(p.fill),
            ink: Some(INK.to_string()),
            ink_width: size::INK * h,
            order: p.order,
        })
        .collect()
}
