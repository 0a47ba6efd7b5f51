//! Which limb a joint drives, read from its name: the CMU names (`LeftUpLeg`, `LeftLeg`,
//! `LeftArm`, `LeftForeArm`), Mixamo's (`mixamorig:LeftUpLeg`), and `Hip`/`Thigh`/`Knee`/
//! `Shin`/`Ankle`, `Shoulder`-less `Elbow`/`Wrist` styles, with the side as a `Left`/`Right`
//! or `L`/`R` prefix, or an `_L`/`.L`/`Left` suffix.

/// The side of the body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// The character's left.
    Left,
    /// The character's right.
    Right,
}

impl Side {
    /// `l` or `r`.
    #[must_use]
    pub fn letter(self) -> char {
        match self {
            Side::Left => 'l',
            Side::Right => 'r',
        }
    }
}

/// The part of a limb a joint starts (the bone from that joint to its child).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Limb {
    /// Hip to knee.
    Thigh,
    /// Knee to ankle.
    Shin,
    /// Ankle to toe.
    Foot,
    /// Shoulder to elbow.
    UpperArm,
    /// Elbow to wrist.
    Forearm,
    /// Wrist onward.
    Hand,
}

impl Limb {
    /// The snake-case name: `thigh`, `shin`, `foot`, `upper_arm`, `forearm`, `hand`.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Limb::Thigh => "thigh",
            Limb::Shin => "shin",
            Limb::Foot => "foot",
            Limb::UpperArm => "upper_arm",
            Limb::Forearm => "forearm",
            Limb::Hand => "hand",
        }
    }
}

/// The side and limb part of a joint's name, if it names one of each.
///
/// ```
/// use toonbend::import::{Limb, Side, limb_of};
/// assert_eq!(limb_of("LeftUpLeg"), Some((Side::Left, Limb::Thigh)));
/// assert_eq!(limb_of("mixamorig:RightForeArm"), Some((Side::Right, Limb::Forearm)));
/// assert_eq!(limb_of("L_Knee"), Some((Side::Left, Limb::Shin)));
/// assert_eq!(limb_of("shin.R"), Some((Side::Right, Limb::Shin)));
/// // A CMU clavicle, and the root: no limb.
/// assert_eq!(limb_of("LeftShoulder"), None);
/// assert_eq!(limb_of("Hips"), None);
/// ```
#[must_use]
pub fn limb_of(name: &str) -> Option<(Side, Limb)> {
    // A namespace such as Mixamo's `mixamorig:` is not part of the name.
    let name = name.rsplit(':').next().unwrap_or(name);
    let (side, rest) = side_of(name)?;
    let part: String = rest
        .chars()
        .filter(|c| c.is_ascii_alphanumeric())
        .map(|c| c.to_ascii_lowercase())
        .collect();
    let limb = match part.as_str() {
        "upleg" | "upperleg" | "thigh" | "hip" | "femur" => Limb::Thigh,
        "leg" | "lowerleg" | "knee" | "shin" | "calf" | "tibia" => Limb::Shin,
        "foot" | "ankle" => Limb::Foot,
        "arm" | "upperarm" | "humerus" => Limb::UpperArm,
        "forearm" | "lowerarm" | "elbow" => Limb::Forearm,
        "hand" | "wrist" => Limb::Hand,
        _ => return None,
    };
    Some((side, limb))
}

/// The side a name gives, if any (`LeftShoulder`, `LThumb`, `hand_r`).
///
/// ```
/// use toonbend::import::{Side, side_of_name};
/// assert_eq!(side_of_name("mixamorig:LeftHandThumb1"), Some(Side::Left));
/// assert_eq!(side_of_name("Spine"), None);
/// ```
#[must_use]
pub fn side_of_name(name: &str) -> Option<Side> {
    side_of(name.rsplit(':').next().unwrap_or(name)).map(|(side, _)| side)
}

/// The side a name gives and the name without it.
fn side_of(name: &str) -> Option<(Side, &str)> {
    let lower = name.to_ascii_lowercase();
    for (word, side) in [("left", Side::Left), ("right", Side::Right)] {
        if lower.starts_with(word) {
            return Some((side, &name[word.len()..]));
        }
        if lower.ends_with(word) && lower.len() > word.len() {
            return Some((side, &name[..name.len() - word.len()]));
        }
    }
    let bytes = name.as_bytes();
    let letter = |b: u8| match b {
        b'L' | b'l' => Some(Side::Left),
        b'R' | b'r' => Some(Side::Right),
        _ => None,
    };
    // `L_Knee`, `LKnee` (a capital after the letter, so `Leg` and `LowerBack` are not sided).
    if bytes.len() > 2
        && let Some(side) = letter(bytes[0])
        && bytes[0].is_ascii_uppercase()
        && (bytes[1] == b'_' || bytes[1] == b'.' || bytes[1].is_ascii_uppercase())
    {
        let rest = name[1..].trim_start_matches(['_', '.']);
        return Some((side, rest));
    }
    // `knee_L`, `shin.r`.
    if bytes.len() > 2
        && let Some(side) = letter(bytes[bytes.len() - 1])
        && matches!(bytes[bytes.len() - 2], b'_' | b'.' | b' ')
    {
        return Some((side, &name[..name.len() - 2]));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_naming_styles() {
        let cases = [
            ("LeftLeg", Some((Side::Left, Limb::Shin))),
            ("RightToeBase", None),
            ("LeftHip", Some((Side::Left, Limb::Thigh))),
            ("RightAnkle", Some((Side::Right, Limb::Foot))),
            ("LeftElbow", Some((Side::Left, Limb::Forearm))),
            ("RightWrist", Some((Side::Right, Limb::Hand))),
            ("RThigh", Some((Side::Right, Limb::Thigh))),
            ("mixamorig:LeftArm", Some((Side::Left, Limb::UpperArm))),
            ("upperarm_l", Some((Side::Left, Limb::UpperArm))),
            ("LHipJoint", None),
            ("LowerBack", None),
            ("Leg", None),
            ("lhand", None),
        ];
        for (name, want) in cases {
            assert_eq!(limb_of(name), want, "{name}");
        }
    }
}
