//! The skeleton an importer builds: bones in parents-first order, each with its setup pose in
//! the rig's terms (an offset in its parent's frame, a rotation relative to it, a length).

use glam::Vec2;

/// One bone of a [`Skeleton`].
#[derive(Clone, Debug, PartialEq)]
pub struct SkeletonBone {
    /// The bone's name in the rig written; unique in the skeleton.
    pub name: String,
    /// The name the bone's limb part and side are read from (see [`limb_of`](super::limb_of)),
    /// when it is not [`name`](Self::name): a BVH bone named `Hips>LowerBack` reads as the
    /// joint it starts at, `Hips`.
    pub reads_as: Option<String>,
    /// The parent's index, smaller than this bone's; `None` for a root.
    pub parent: Option<usize>,
    /// Where the bone starts in its parent's frame (x along the parent); for a root, in the
    /// rig's axes.
    pub offset: Vec2,
    /// The setup rotation relative to the parent's, degrees.
    pub rotation: f32,
    /// The setup length, above 0.
    pub length: f32,
}

impl SkeletonBone {
    /// The name the bone's part and side are read from.
    #[must_use]
    pub fn read_name(&self) -> &str {
        self.reads_as.as_deref().unwrap_or(&self.name)
    }
}

/// Bones in parents-first order, as an importer builds them.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Skeleton {
    bones: Vec<SkeletonBone>,
}

impl Skeleton {
    /// Adds a bone and gives its index.
    ///
    /// # Panics
    /// If the bone's parent is not already in the skeleton.
    pub fn push(&mut self, bone: SkeletonBone) -> usize {
        assert!(
            bone.parent.is_none_or(|p| p < self.bones.len()),
            "Skeleton::push: the parent of \"{}\" must come before it",
            bone.name
        );
        self.bones.push(bone);
        self.bones.len() - 1
    }

    /// The bones, parents first.
    #[must_use]
    pub fn bones(&self) -> &[SkeletonBone] {
        &self.bones
    }

    /// The index of the bone named `name`.
    #[must_use]
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.bones.iter().position(|b| b.name == name)
    }

    /// The bones whose parent is `k`, in order.
    pub fn children(&self, k: usize) -> impl Iterator<Item = usize> + '_ {
        (0..self.bones.len()).filter(move |&c| self.bones[c].parent == Some(k))
    }
}
