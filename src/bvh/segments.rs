//! A capture's joints made into rig bones: the root handle, then one bone per segment of
//! nonzero length from a joint to its child, named after the joint it starts at.

use super::capture::Bvh;
use super::options::ImportError;

/// A length below this fraction of its reference is zero: a joint this much closer to its
/// parent than the longest offset sits on it and makes no bone, and a bone projected this
/// much shorter than its length keeps its last direction.
pub(super) const DEGENERATE: f32 = 1e-6;

/// Where a rig bone starts: at the root bone's start, or at another bone's end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Attach {
    Root,
    End(usize),
}

/// One rig bone: the root handle (index 0) or a segment from joint `from` to joint `to`.
#[derive(Clone, Debug)]
pub(super) struct Seg {
    pub from: usize,
    pub to: usize,
    pub parent: Attach,
    /// Setup length in rig units: the segment's length in 3D.
    pub length: f32,
    pub name: String,
}

impl Seg {
    /// The parent bone's index, `None` for the root handle.
    pub fn parent_index(&self, k: usize) -> Option<usize> {
        match (k, self.parent) {
            (0, _) => None,
            (_, Attach::Root) => Some(0),
            (_, Attach::End(p)) => Some(p),
        }
    }
}

/// The rig bones of a capture: the root handle, then one per segment of nonzero length.
pub(super) fn segments(bvh: &Bvh, scale: f32) -> Result<Vec<Seg>, ImportError> {
    let joints = bvh.joints();
    let longest = joints.iter().map(|j| j.offset.length()).fold(0.0f32, f32::max);
    let mut attach = vec![Attach::Root; joints.len()];
    let mut segs = vec![Seg {
        from: 0,
        to: 0,
        parent: Attach::Root,
        length: 0.0,
        name: joints[0].name.clone(),
    }];
    for (j, joint) in joints.iter().enumerate().skip(1) {
        let p = joint.parent.expect("only the root has no parent");
        let length = joint.offset.length();
        if length <= DEGENERATE * longest || length == 0.0 {
            // On its parent: its children start where the parent's do.
            attach[j] = attach[p];
            continue;
        }
        segs.push(Seg {
            from: p,
            to: j,
            parent: attach[p],
            length: length * scale,
            name: String::new(),
        });
        attach[j] = Attach::End(segs.len() - 1);
    }
    if segs.len() == 1 {
        return Err(ImportError::NoSegments);
    }
    // The handle at the root only carries the pelvis shape; its length moves no joint.
    segs[0].length = (0.25 * segs.iter().map(|s| s.length).fold(0.0, f32::max)).max(1e-3);
    name_segments(bvh, &mut segs);
    Ok(segs)
}

/// A segment is named after the joint it starts at (whose rotation turns it), or
/// `from>to` when that joint starts several.
fn name_segments(bvh: &Bvh, segs: &mut [Seg]) {
    let joints = bvh.joints();
    // Counted once: a search of every segment for each made a wide skeleton quadratic.
    let mut starting = vec![0usize; joints.len()];
    for s in segs.iter().skip(1) {
        starting[s.from] += 1;
    }
    let mut taken: std::collections::HashSet<String> = std::collections::HashSet::new();
    taken.insert(segs[0].name.clone());
    for k in 1..segs.len() {
        let from = segs[k].from;
        let plain = joints[from].name.clone();
        let mut name = if starting[from] == 1 && !taken.contains(&plain) {
            plain
        } else {
            format!("{}>{}", joints[from].name, joints[segs[k].to].name)
        };
        let base = name.clone();
        let mut i = 2;
        while taken.contains(&name) {
            name = format!("{base}#{i}");
            i += 1;
        }
        taken.insert(name.clone());
        segs[k].name = name;
    }
}

/// The bone starting at each joint (the first, if it starts several).
pub(super) fn bones_from(joints: usize, segs: &[Seg]) -> Vec<Option<usize>> {
    let mut from = vec![None; joints];
    for (k, s) in segs.iter().enumerate().skip(1) {
        from[s.from].get_or_insert(k);
    }
    from
}

/// The joints that sit on their parent and so made no bone.
pub(super) fn merged(bvh: &Bvh, segs: &[Seg]) -> Vec<String> {
    let mut ends = vec![false; bvh.joints().len()];
    for s in segs.iter().skip(1) {
        ends[s.to] = true;
    }
    (1..bvh.joints().len())
        .filter(|&j| !ends[j] && !bvh.joints()[j].end_site)
        .map(|j| bvh.joints()[j].name.clone())
        .collect()
}
