//! An imported rig written in the `toonbend/1` file form: the skeleton's bones with the limbs'
//! bend settings, the clips' keys, the art, the ground, and the limits raised where a long
//! capture needs it.

use super::skeleton::Skeleton;
use crate::format::{
    BoneBendFile, BoneFile, BoneTimelinesFile, ClipFile, CurveFile, GlobalBendFile, KeyFile, LimitsFile,
    OrderedMap, RigFile, StageFile, StrokeFile, YAxisFile,
};
use crate::load::Limits;

/// One clip: the keys of the bones it moves.
#[derive(Debug, Default)]
pub struct ClipKeys {
    /// The clip's name.
    pub name: String,
    /// Its length in frames.
    pub frames: u32,
    /// Whether frame `frames` is the next cycle's frame 0.
    pub looping: bool,
    /// The keys of each bone the clip moves (a bone index and its timelines), written in
    /// this order. Rotations are degrees added to the setup rotation, translations added to
    /// the setup offset, stretches factors on the setup length.
    pub bones: Vec<(usize, BoneTimelinesFile)>,
}

/// A key that moves on to the next in a straight line.
#[must_use]
pub fn linear_key<T>(frame: usize, value: T) -> KeyFile<T> {
    KeyFile {
        frame: frame as f32,
        value,
        curve: CurveFile::Linear,
    }
}

/// An imported rig in parts, before it is written.
#[derive(Debug, Default)]
pub struct RigDraft {
    /// The character's name.
    pub name: Option<String>,
    /// Frames per second of every clip.
    pub fps: f32,
    /// The bones.
    pub skeleton: Skeleton,
    /// The bend settings of the bones that bend (see [`LimbPair::bend`](super::LimbPair::bend)),
    /// by bone index; a later entry for a bone replaces an earlier one.
    pub bends: Vec<(usize, BoneBendFile)>,
    /// The full-bend speed of every bone, rig units per second.
    pub v_max: f32,
    /// The art (see [`tube_art`](super::tube_art)).
    pub strokes: Vec<StrokeFile>,
    /// The clips; the first is the default.
    pub clips: Vec<ClipKeys>,
    /// The y of the ground line, if the importer knows where the figure stands.
    pub ground: Option<f32>,
}

impl RigDraft {
    /// The rig in its file form: every key as given, and the file's `limits` raised where
    /// the defaults would refuse it.
    ///
    /// # Panics
    /// If a bend or a clip names a bone index the skeleton does not have.
    #[must_use]
    pub fn into_file(self) -> RigFile {
        let bones = self.skeleton.bones();
        let mut files: Vec<BoneFile> = bones
            .iter()
            .map(|b| BoneFile {
                name: b.name.clone(),
                parent: b.parent.map(|p| bones[p].name.clone()),
                x: b.offset.x,
                y: b.offset.y,
                rotation: b.rotation,
                length: b.length,
                bend: None,
            })
            .collect();
        for (k, bend) in self.bends {
            files[k].bend = Some(bend);
        }
        let frames = self.clips.iter().map(|c| c.frames).max().unwrap_or(0);
        let mut keys = 0;
        let clips = self
            .clips
            .into_iter()
            .map(|clip| {
                let timelines = clip
                    .bones
                    .into_iter()
                    .map(|(k, t)| {
                        keys += t.rotate.len() + t.translate.len() + t.stretch.len();
                        (bones[k].name.clone(), t)
                    })
                    .collect();
                let file = ClipFile {
                    frames: clip.frames,
                    looping: clip.looping,
                    timelines: OrderedMap(timelines),
                    overrides: OrderedMap::default(),
                };
                (clip.name, file)
            })
            .collect();
        RigFile {
            format: "toonbend/1".into(),
            name: self.name,
            fps: self.fps,
            y: YAxisFile::Up,
            bend: GlobalBendFile {
                v_max: self.v_max,
                ..GlobalBendFile::default()
            },
            bones: files,
            strokes: self.strokes,
            clips: OrderedMap(clips),
            limits: limits_for(bones.len(), keys, frames),
            stage: self.ground.map(|ground| StageFile {
                ground: Some(ground),
                shadows: None,
            }),
        }
    }
}

/// A rig file as pretty-printed `toonbend/1` JSON, ending in a line break.
#[must_use]
pub fn file_text(file: &RigFile) -> String {
    let mut s = serde_json::to_string_pretty(file).expect("a rig file is plain data");
    s.push('\n');
    s
}

/// The limits of the file written, raised where a long capture needs it.
fn limits_for(bones: usize, keys: usize, frames: u32) -> Option<LimitsFile> {
    let d = Limits::default();
    let mut l = LimitsFile::default();
    let mut any = false;
    if bones > d.max_bones {
        l.max_bones = Some(bones);
        any = true;
    }
    if keys > d.max_keys {
        l.max_keys = Some(keys);
        any = true;
    }
    if frames > d.max_frames {
        l.max_frames = Some(frames);
        any = true;
    }
    any.then_some(l)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::import::SkeletonBone;

    fn chain(bones: usize) -> Skeleton {
        let mut s = Skeleton::default();
        for k in 0..bones {
            s.push(SkeletonBone {
                name: format!("b{k}"),
                reads_as: None,
                parent: k.checked_sub(1),
                offset: glam::Vec2::new(if k == 0 { 0.0 } else { 1.0 }, 0.0),
                rotation: 0.0,
                length: 1.0,
            });
        }
        s
    }

    #[test]
    fn limits_are_raised_only_where_the_defaults_refuse() {
        let d = Limits::default();
        let small = RigDraft {
            fps: 24.0,
            skeleton: chain(3),
            v_max: 1.0,
            clips: vec![ClipKeys {
                name: "c".into(),
                frames: d.max_frames,
                ..ClipKeys::default()
            }],
            ..RigDraft::default()
        };
        assert!(small.into_file().limits.is_none());
        let long = RigDraft {
            fps: 24.0,
            skeleton: chain(d.max_bones + 1),
            v_max: 1.0,
            clips: vec![ClipKeys {
                name: "c".into(),
                frames: d.max_frames + 1,
                ..ClipKeys::default()
            }],
            ..RigDraft::default()
        };
        let limits = long.into_file().limits.expect("raised");
        assert_eq!(limits.max_bones, Some(d.max_bones + 1));
        assert_eq!(limits.max_frames, Some(d.max_frames + 1));
        assert_eq!(limits.max_keys, None);
    }

    #[test]
    fn bones_keys_and_bends_are_written_by_name() {
        let skeleton = chain(2);
        let bend = crate::import::LimbPair {
            side: None,
            kind: crate::import::LimbKind::Arm,
            upper: Some(1),
            lower: None,
        }
        .bend(&skeleton, 1, -1);
        let spin = BoneTimelinesFile {
            rotate: vec![linear_key(0, 0.0), linear_key(4, 90.0)],
            ..BoneTimelinesFile::default()
        };
        let draft = RigDraft {
            name: Some("two".into()),
            fps: 12.0,
            skeleton,
            bends: vec![(1, bend)],
            v_max: 5.0,
            clips: vec![ClipKeys {
                name: "spin".into(),
                frames: 5,
                looping: true,
                bones: vec![(1, spin)],
            }],
            ground: Some(-2.0),
            ..RigDraft::default()
        };
        let rig = crate::Rig::from_json(&file_text(&draft.into_file())).unwrap();
        let b1 = rig.bone_id("b1").unwrap();
        assert_eq!(rig.bone(b1).parent(), rig.bone_id("b0"));
        assert_eq!(rig.bone(b1).bend().map(|b| b.front), Some(-1.0));
        let clip = rig.clip(rig.clip_id("spin").unwrap());
        assert!(clip.looping());
        assert_eq!(clip.timelines(b1).rotate.len(), 2);
        assert_eq!(rig.stage().ground(), Some(-2.0));
        assert_eq!(rig.global_bend().v_max, 5.0);
    }
}
