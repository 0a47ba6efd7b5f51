//! What each bone of an imported skeleton looks like: its role in the figure (a limb part,
//! the head, a hand...) and its side, read from its names, and the layer it is drawn in.

use super::limbs::Limbs;
use super::names::{Limb, Side, limb_of, side_of_name};
use super::skeleton::Skeleton;

/// What a bone draws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Role {
    /// The root handle: a disc at the hips when there is no spine to hang the body on.
    Pelvis,
    /// A thigh, shin, upper arm or forearm: part of a tapered limb stroke.
    Limb(Limb),
    /// A foot: a shoe, joined with its first child (the toe).
    Foot,
    /// A hand: a mitten.
    Hand,
    /// The head: a disc.
    Head,
    /// A neck segment: a tube.
    Neck,
    /// A spine segment: the torso.
    Torso,
    /// Anything else on one side (clavicle, hip joint, toe, finger): hidden when the body or a
    /// hand or shoe covers it, else a thin tube.
    Small,
}

/// Where a bone's art is drawn, from back to front.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layer {
    /// The side away from the viewer, under the body.
    Far,
    /// The spine, neck, head and pelvis.
    Body,
    /// The side toward the viewer (both sides in a front view), over the body.
    Near,
}

/// How one bone is drawn: what it is, in which layer, and which way it faces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneLook {
    /// What the bone draws.
    pub role: Role,
    /// Where it is drawn.
    pub layer: Layer,
    /// In a side view, which of the bone's local ±y matters (`+1.0` or `-1.0`): for the
    /// head, the side the figure faces; for a foot, the sole. `None` in a front view.
    pub toward: Option<f32>,
}

impl Role {
    /// The role a bone's names give it: a root is the pelvis; a limb bone its part
    /// (`limb`); then a head, a neck (on no side), a foot, a hand; anything else on one
    /// `side` is small, and on none the torso.
    #[must_use]
    pub fn of(read_name: &str, root: bool, limb: Option<Limb>, side: Option<Side>) -> Role {
        let name = read_name.to_ascii_lowercase();
        match limb {
            _ if root => Role::Pelvis,
            Some(l) => Role::Limb(l),
            None if name.contains("head") => Role::Head,
            None if name.contains("neck") && side.is_none() => Role::Neck,
            None => match limb_of(read_name) {
                Some((_, Limb::Foot)) => Role::Foot,
                Some((_, Limb::Hand)) => Role::Hand,
                _ if side.is_some() => Role::Small,
                _ => Role::Torso,
            },
        }
    }

    /// Every bone's role by its names and `limbs` (see [`Role::of`]), with its side.
    #[must_use]
    pub fn all(skeleton: &Skeleton, limbs: &Limbs) -> Vec<(Role, Option<Side>)> {
        let sides = sides(skeleton);
        (0..skeleton.bones().len())
            .map(|k| {
                let bone = &skeleton.bones()[k];
                let root = bone.parent.is_none();
                (
                    Role::of(bone.read_name(), root, limbs.part_of(k), sides[k]),
                    sides[k],
                )
            })
            .collect()
    }
}

impl Layer {
    /// The layer of a bone on `side`, when `far` is the side away from the viewer (`None`:
    /// neither is, as in a front view).
    #[must_use]
    pub fn of(side: Option<Side>, far: Option<Side>) -> Layer {
        match (side, far) {
            (Some(s), Some(f)) if s == f => Layer::Far,
            (Some(_), _) => Layer::Near,
            (None, _) => Layer::Body,
        }
    }
}

/// Each bone's side: the one its name gives (see [`side_of_name`]), else its parent's; a
/// root is on neither.
#[must_use]
pub fn sides(skeleton: &Skeleton) -> Vec<Option<Side>> {
    let bones = skeleton.bones();
    let mut side: Vec<Option<Side>> = vec![None; bones.len()];
    for k in 0..bones.len() {
        if let Some(p) = bones[k].parent {
            side[k] = side_of_name(bones[k].read_name()).or(side[p]);
        }
    }
    side
}
