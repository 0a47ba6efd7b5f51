//! The legs and arms of an imported skeleton, found by their bones' names or given by hand
//! (`UPPER,LOWER`), and the humanoid bend settings each of their bones gets.

use std::str::FromStr;

use glam::Vec2;

use super::names::{Limb, Side, limb_of, side_of_name};
use super::skeleton::Skeleton;
use crate::format::BoneBendFile;

/// Interior-angle limit of the knees and elbows written, degrees: a hinge this straight (less
/// the rig's 1 degree tolerance) bends with its parent as one bone.
pub const HINGE_LIMIT_DEG: f32 = 178.0;

/// What a limb is: it decides the child bias of its upper bone and how it is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LimbKind {
    /// Thigh and shin: the thigh favours a convex bend toward the knee's front.
    Leg,
    /// Upper arm and forearm.
    Arm,
}

impl LimbKind {
    /// The upper and the lower part.
    #[must_use]
    pub fn parts(self) -> (Limb, Limb) {
        match self {
            LimbKind::Leg => (Limb::Thigh, Limb::Shin),
            LimbKind::Arm => (Limb::UpperArm, Limb::Forearm),
        }
    }

    /// The kind a part belongs to: a foot to a leg, a hand to an arm.
    #[must_use]
    pub fn of(part: Limb) -> LimbKind {
        match part {
            Limb::Thigh | Limb::Shin | Limb::Foot => LimbKind::Leg,
            Limb::UpperArm | Limb::Forearm | Limb::Hand => LimbKind::Arm,
        }
    }
}

/// One leg or arm: its upper bone and the lower one hinged on it (either may be missing
/// when found by name).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LimbPair {
    /// The side, when the names give it.
    pub side: Option<Side>,
    /// Leg or arm.
    pub kind: LimbKind,
    /// The thigh or upper arm, a bone index.
    pub upper: Option<usize>,
    /// The shin or forearm: a child of `upper` when both are known.
    pub lower: Option<usize>,
}

impl LimbPair {
    /// The pair's bones with their parts, the upper first.
    pub fn bones(&self) -> impl Iterator<Item = (Limb, usize)> + '_ {
        let (upper, lower) = self.kind.parts();
        let upper_bone = self.upper.map(|k| (upper, k));
        upper_bone.into_iter().chain(self.lower.map(|k| (lower, k)))
    }

    /// The bend settings of `bone`, the pair's upper or lower bone, with its `front` (see
    /// [`front_toward`]): the upper bends toward the lower one (a thigh favouring convex,
    /// an upper arm concave), the lower toward its first child, hinged on the upper at
    /// [`HINGE_LIMIT_DEG`] when there is one.
    #[must_use]
    pub fn bend(&self, skeleton: &Skeleton, bone: usize, front: i32) -> BoneBendFile {
        let (child, child_bias, hinge) = if Some(bone) == self.upper {
            let bias = if self.kind == LimbKind::Leg { -1 } else { 1 };
            let lower = self.lower.filter(|&c| skeleton.bones()[c].parent == Some(bone));
            (lower, bias, false)
        } else {
            (skeleton.children(bone).next(), 1, self.upper.is_some())
        };
        BoneBendFile {
            front,
            child: child.map(|c| skeleton.bones()[c].name.clone()),
            child_bias,
            alpha_deg: None,
            b_max_deg: None,
            v_max: None,
            hinge_limit_deg: hinge.then_some(HINGE_LIMIT_DEG),
            hose: None,
        }
    }
}

/// `+1` or `-1`: the `front` that turns the front normal of a bone whose mean direction (as
/// drawn, over a clip) is `mean_axis` toward +x when `toward_x` is positive, toward -x when
/// it is negative.
#[must_use]
pub fn front_toward(mean_axis: Vec2, toward_x: f32) -> i32 {
    // The front normal front * perp(a) has x component -front * a.y.
    if mean_axis.y * toward_x > 0.0 { -1 } else { 1 }
}

/// A limb given by hand, as `UPPER,LOWER` (bone names), or `leg:UPPER,LOWER` and
/// `arm:UPPER,LOWER` when the names do not tell which it is.
///
/// ```
/// use toonbend::import::{LimbKind, LimbSpec};
/// let spec: LimbSpec = "arm:bicep_l,forearm_l".parse()?;
/// assert_eq!(spec.kind, Some(LimbKind::Arm));
/// assert_eq!((spec.upper.as_str(), spec.lower.as_str()), ("bicep_l", "forearm_l"));
/// # Ok::<(), toonbend::import::LimbError>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LimbSpec {
    /// Leg or arm, if given.
    pub kind: Option<LimbKind>,
    /// The upper bone's name.
    pub upper: String,
    /// The lower bone's name: a child of the upper.
    pub lower: String,
}

impl FromStr for LimbSpec {
    type Err = LimbError;

    fn from_str(text: &str) -> Result<LimbSpec, LimbError> {
        let (kind, pair) = match (text.strip_prefix("leg:"), text.strip_prefix("arm:")) {
            (Some(rest), _) => (Some(LimbKind::Leg), rest),
            (_, Some(rest)) => (Some(LimbKind::Arm), rest),
            _ => (None, text),
        };
        match pair.split_once(',') {
            Some((upper, lower)) if !upper.is_empty() && !lower.is_empty() && !lower.contains(',') => {
                Ok(LimbSpec {
                    kind,
                    upper: upper.to_string(),
                    lower: lower.to_string(),
                })
            }
            _ => Err(LimbError::BadSpec(text.to_string())),
        }
    }
}

/// Why limbs given by hand cannot be used.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum LimbError {
    /// Not `UPPER,LOWER`.
    #[error("expected UPPER,LOWER (or leg:UPPER,LOWER or arm:UPPER,LOWER), found \"{0}\"")]
    BadSpec(String),
    /// A name that is no bone's.
    #[error("unknown bone \"{name}\"{}", nearest.as_ref().map_or(String::new(), |n| format!(" (did you mean \"{n}\"?)")))]
    UnknownBone {
        /// The name given.
        name: String,
        /// The closest bone name, if one is close.
        nearest: Option<String>,
    },
    /// The lower bone is not a child of the upper.
    #[error("\"{lower}\" is not a child of \"{upper}\": a limb is a bone and one of its children")]
    NotAChild {
        /// The upper bone.
        upper: String,
        /// The lower bone.
        lower: String,
    },
    /// A bone in two limbs.
    #[error("bone \"{0}\" is in two limbs")]
    Twice(String),
    /// Neither the spec nor the names say leg or arm.
    #[error(
        "the names do not tell whether {upper},{lower} is a leg or an arm: write leg:{upper},{lower} or arm:{upper},{lower}"
    )]
    KindUnknown {
        /// The upper bone.
        upper: String,
        /// The lower bone.
        lower: String,
    },
}

/// The limbs of a skeleton, in the order they are reported and drawn.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Limbs {
    pairs: Vec<LimbPair>,
}

impl Limbs {
    /// The limbs read from the bones' names (see [`Limbs::by_names`]).
    #[must_use]
    pub fn by_name(skeleton: &Skeleton) -> Limbs {
        let names: Vec<(&str, Option<usize>)> = (0..skeleton.bones().len())
            .map(|k| (skeleton.bones()[k].read_name(), Some(k)))
            .collect();
        Limbs::by_names(skeleton, &names)
    }

    /// The limbs read from `names`: each a name to read (see [`limb_of`]) and the bone it
    /// starts, if any, in the order to search. For each side, the leg then the arm: the
    /// lower bone (a knee, an elbow) found by name and the upper as its parent (unless that is
    /// a root); or, when no lower bone is named, the upper by name and its only child.
    #[must_use]
    pub fn by_names(skeleton: &Skeleton, names: &[(&str, Option<usize>)]) -> Limbs {
        let named = |side: Side, part: Limb| {
            names
                .iter()
                .find(|(name, _)| limb_of(name) == Some((side, part)))
                .and_then(|&(_, bone)| bone)
        };
        let bones = skeleton.bones();
        let mut pairs = Vec::new();
        for side in [Side::Left, Side::Right] {
            for kind in [LimbKind::Leg, LimbKind::Arm] {
                let (upper_part, lower_part) = kind.parts();
                let (upper, lower) = match named(side, lower_part) {
                    Some(low) => {
                        let up = bones[low].parent.filter(|&p| bones[p].parent.is_some());
                        (up, Some(low))
                    }
                    None => {
                        let up = named(side, upper_part);
                        let low = up.and_then(|u| {
                            let mut c = skeleton.children(u);
                            match (c.next(), c.next()) {
                                (Some(only), None) => Some(only),
                                _ => None,
                            }
                        });
                        (up, low)
                    }
                };
                if upper.is_some() || lower.is_some() {
                    pairs.push(LimbPair {
                        side: Some(side),
                        kind,
                        upper,
                        lower,
                    });
                }
            }
        }
        Limbs { pairs }
    }

    /// The limbs given by hand. Each pair's kind is the spec's, else read from the names; its
    /// side is read from the names.
    ///
    /// # Errors
    /// A [`LimbError`] for a name that is no bone's (with the nearest), a lower bone that
    /// is not a child of its upper, a bone in two limbs, or a kind that cannot be told.
    pub fn given(skeleton: &Skeleton, specs: &[LimbSpec]) -> Result<Limbs, LimbError> {
        let find = |name: &str| {
            skeleton.index_of(name).ok_or_else(|| LimbError::UnknownBone {
                name: name.to_string(),
                nearest: crate::load::nearest(name, skeleton.bones().iter().map(|b| b.name.as_str())),
            })
        };
        let mut pairs: Vec<LimbPair> = Vec::with_capacity(specs.len());
        for spec in specs {
            let (upper, lower) = (find(&spec.upper)?, find(&spec.lower)?);
            if skeleton.bones()[lower].parent != Some(upper) {
                return Err(LimbError::NotAChild {
                    upper: spec.upper.clone(),
                    lower: spec.lower.clone(),
                });
            }
            for (k, name) in [(upper, &spec.upper), (lower, &spec.lower)] {
                if pairs.iter().any(|p| p.bones().any(|(_, b)| b == k)) {
                    return Err(LimbError::Twice(name.clone()));
                }
            }
            let read = [upper, lower].map(|k| skeleton.bones()[k].read_name());
            let kind = spec
                .kind
                .or_else(|| {
                    read.iter()
                        .find_map(|n| limb_of(n))
                        .map(|(_, part)| LimbKind::of(part))
                })
                .ok_or_else(|| LimbError::KindUnknown {
                    upper: spec.upper.clone(),
                    lower: spec.lower.clone(),
                })?;
            pairs.push(LimbPair {
                side: read.iter().find_map(|n| side_of_name(n)),
                kind,
                upper: Some(upper),
                lower: Some(lower),
            });
        }
        Ok(Limbs { pairs })
    }

    /// The pairs.
    #[must_use]
    pub fn pairs(&self) -> &[LimbPair] {
        &self.pairs
    }

    /// Every limb bone: its pair's side, its part and the bone, pair by pair.
    pub fn bones(&self) -> impl Iterator<Item = (Option<Side>, Limb, usize)> + '_ {
        self.pairs
            .iter()
            .flat_map(|p| p.bones().map(move |(part, k)| (p.side, part, k)))
    }

    /// The part bone `k` plays in a limb, if it is in one.
    #[must_use]
    pub fn part_of(&self, k: usize) -> Option<Limb> {
        self.bones().find(|&(_, _, b)| b == k).map(|(_, part, _)| part)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::import::SkeletonBone;

    /// hip > thigh > shin > foot, and hip > spine.
    fn leg(names: [&str; 5]) -> Skeleton {
        let mut s = Skeleton::default();
        for (i, parent) in [None, Some(0), Some(1), Some(2), Some(0)].into_iter().enumerate() {
            s.push(SkeletonBone {
                name: names[i].to_string(),
                reads_as: None,
                parent,
                offset: Vec2::ZERO,
                rotation: 0.0,
                length: 1.0,
            });
        }
        s
    }

    #[test]
    fn a_leg_found_by_its_knee_and_its_bend_settings() {
        let s = leg(["hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "spine"]);
        let limbs = Limbs::by_name(&s);
        let found: Vec<_> = limbs.bones().collect();
        assert_eq!(
            found,
            [
                (Some(Side::Left), Limb::Thigh, 1),
                (Some(Side::Left), Limb::Shin, 2)
            ]
        );
        let pair = limbs.pairs()[0];
        let thigh = pair.bend(&s, 1, 1);
        assert_eq!(
            (thigh.child.as_deref(), thigh.child_bias, thigh.hinge_limit_deg),
            (Some("LeftLeg"), -1, None)
        );
        let shin = pair.bend(&s, 2, -1);
        assert_eq!(
            (
                shin.front,
                shin.child.as_deref(),
                shin.child_bias,
                shin.hinge_limit_deg
            ),
            (-1, Some("LeftFoot"), 1, Some(HINGE_LIMIT_DEG))
        );
        assert_eq!(limbs.part_of(2), Some(Limb::Shin));
        assert_eq!(limbs.part_of(3), None);
    }

    #[test]
    fn a_limb_given_by_hand_is_checked_against_the_skeleton() {
        let s = leg(["root", "bone1", "bone2", "bone3", "bone4"]);
        let spec = |t: &str| t.parse::<LimbSpec>().unwrap();
        let limbs = Limbs::given(&s, &[spec("leg:bone1,bone2")]).unwrap();
        let pair = limbs.pairs()[0];
        assert_eq!(
            (pair.kind, pair.side, pair.upper, pair.lower),
            (LimbKind::Leg, None, Some(1), Some(2))
        );
        assert_eq!(
            Limbs::given(&s, &[spec("bone1,bone2")]),
            Err(LimbError::KindUnknown {
                upper: "bone1".into(),
                lower: "bone2".into()
            })
        );
        assert_eq!(
            Limbs::given(&s, &[spec("arm:bone1,bone3")]),
            Err(LimbError::NotAChild {
                upper: "bone1".into(),
                lower: "bone3".into()
            })
        );
        assert_eq!(
            Limbs::given(&s, &[spec("arm:bone1,bone2"), spec("leg:bone2,bone3")]),
            Err(LimbError::Twice("bone2".into()))
        );
        let unknown = Limbs::given(&s, &[spec("arm:bone1,bnoe2")]).unwrap_err();
        assert_eq!(
            unknown.to_string(),
            "unknown bone \"bnoe2\" (did you mean \"bone2\"?)"
        );
        // The names tell the kind and the side when they can.
        let s = leg(["hips", "thigh_r", "knee_r", "ankle_r", "spine"]);
        let pair = Limbs::given(&s, &[spec("thigh_r,knee_r")]).unwrap().pairs()[0];
        assert_eq!((pair.kind, pair.side), (LimbKind::Leg, Some(Side::Right)));
        assert!("thigh".parse::<LimbSpec>().is_err());
        assert!("a,b,c".parse::<LimbSpec>().is_err());
    }

    #[test]
    fn front_turns_the_normal_toward_the_side_asked() {
        // A bone hanging down (-y): perp is +x, so front +1 points it to +x.
        assert_eq!(front_toward(Vec2::new(0.0, -1.0), 1.0), 1);
        assert_eq!(front_toward(Vec2::new(0.0, -1.0), -1.0), -1);
        assert_eq!(front_toward(Vec2::new(0.0, 1.0), 1.0), -1);
    }
}
