//! The torso bent along the line of action (`SolveOptions::bend_torso`).

use glam::Vec2;

use toonbend::line_of_action::{line_of_action, spine_chain, support_weights};
use toonbend::solve::torso_bends;
use toonbend::{ClipBends, Rig, SolveOptions, anim};

use crate::support::root;

fn walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

fn bent_torso() -> SolveOptions {
    SolveOptions {
        bend_torso: true,
        ..SolveOptions::default()
    }
}

#[test]
fn the_spine_below_the_head_bends_and_nothing_else_changes() {
    let rig = walker();
    let spine = spine_chain(&rig);
    let head = *spine.last().unwrap();
    for clip in ["walk", "run", "throw"] {
        let id = rig.clip_id(clip).unwrap();
        let (paper, bent) = (
            ClipBends::solve(&rig, id, &SolveOptions::default()),
            ClipBends::solve(&rig, id, &bent_torso()),
        );
        let mut largest = 0.0f32;
        for t in 0..bent.frames() {
            let pose = anim::sample(&rig, Some(id), t as f32);
            let (a, b) = (paper.deformers(&rig, &pose, t), bent.deformers(&rig, &pose, t));
            let bends = torso_bends(&rig, &pose);
            assert_eq!(bends.len(), spine.len() - 1, "every spine bone but the head");
            for bone in rig.bone_ids() {
                let on_spine = bends.iter().find(|(s, _)| *s == bone);
                match on_spine {
                    Some(&(_, k)) => {
                        assert_eq!(b[bone.index()].arc.bend(), k, "{clip} {t}");
                        largest = largest.max(k.abs());
                        // The joints stay where the skeleton puts them.
                        let bp = pose.bone(bone);
                        let len = bp.length();
                        assert!(b[bone.index()].map(Vec2::ZERO).distance(bp.start) < 1e-3);
                        assert!(b[bone.index()].map(Vec2::new(len, 0.0)).distance(bp.end) < 1e-3);
                    }
                    None => assert_eq!(
                        a[bone.index()],
                        b[bone.index()],
                        "{clip} {t}: {}",
                        rig.bone(bone).name()
                    ),
                }
            }
            assert_eq!(b[head.index()].arc.bend(), 0.0, "the head stays rigid");
        }
        assert!(
            largest > 5f32.to_radians(),
            "{clip}: the torso bends ({} degrees at most)",
            largest.to_degrees()
        );
    }
}

#[test]
fn the_torso_bulges_toward_the_line_of_action() {
    let rig = walker();
    let torso = rig.bone_id("torso").unwrap();
    let id = rig.clip_id("run").unwrap();
    let bent = ClipBends::solve(&rig, id, &bent_torso());
    let mut checked = 0;
    for t in 0..bent.frames() {
        let pose = anim::sample(&rig, Some(id), t as f32);
        let d = bent.deformers(&rig, &pose, t);
        let bp = pose.bone(torso);
        if d[torso.index()].arc.bend().abs() < 10f32.to_radians() {
            continue;
        }
        // Where the lowest foot's line passes the torso's middle, against the chord.
        let line = line_of_action(&rig, &pose).unwrap();
        let mid = (bp.start + bp.end) * 0.5;
        let toward_line = line.point(line.nearest_t(mid)) - mid;
        let moved = d[torso.index()].map(Vec2::new(0.5 * bp.length(), 0.0)) - mid;
        assert!(moved.length() > 1.0, "frame {t}: the middle moves ({moved})");
        assert!(
            moved.dot(toward_line) > 0.0,
            "frame {t}: {moved} away from the line ({toward_line})"
        );
        checked += 1;
    }
    assert!(checked >= 4, "{checked} frames with a strong bow");
}

#[test]
fn the_torso_does_not_flip_when_the_support_passes_to_the_other_foot() {
    let rig = walker();
    let torso = rig.bone_id("torso").unwrap();
    let id = rig.clip_id("walk").unwrap();
    let frames = rig.clip(id).frames() as usize;
    let series: Vec<f32> = (0..frames)
        .map(|t| {
            let pose = anim::sample(&rig, Some(id), t as f32);
            torso_bends(&rig, &pose).iter().find(|b| b.0 == torso).unwrap().1
        })
        .collect();
    // The lowest foot changes twice a cycle; the hard choice of line would jump by 15 to
    // 20 degrees there.
    let mut support_changes = 0;
    for t in 0..frames {
        let lowest = |t: usize| {
            let pose = anim::sample(&rig, Some(id), t as f32);
            let w = support_weights(&rig, &pose, 1e-6);
            w.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap().0
        };
        support_changes += usize::from(lowest(t) != lowest((t + 1) % frames));
        let jump = (series[(t + 1) % frames] - series[t]).abs().to_degrees();
        assert!(jump < 5.0, "frame {t}: the torso's bend jumps {jump} degrees");
    }
    assert!(support_changes >= 2, "the walk changes feet");
    // The line standing on the lowest foot alone does jump there.
    let hard: Vec<f32> = (0..frames)
        .map(|t| {
            let pose = anim::sample(&rig, Some(id), t as f32);
            let bp = pose.bone(torso);
            -line_of_action(&rig, &pose)
                .unwrap()
                .turn_between(bp.start, bp.end)
        })
        .collect();
    let hard_jump = (0..frames)
        .map(|t| (hard[(t + 1) % frames] - hard[t]).abs().to_degrees())
        .fold(0.0, f32::max);
    assert!(hard_jump > 10.0, "{hard_jump}");
}

#[test]
fn support_weights_are_a_soft_minimum_of_the_feet() {
    let rig = walker();
    let id = rig.clip_id("walk").unwrap();
    for t in 0..28 {
        let pose = anim::sample(&rig, Some(id), t as f32);
        let w = support_weights(&rig, &pose, 6.0);
        let total: f32 = w.iter().map(|x| x.1).sum();
        assert!((total - 1.0).abs() < 1e-5);
        let lowest = w
            .iter()
            .min_by(|a, b| pose.bone(a.0).end.y.total_cmp(&pose.bone(b.0).end.y))
            .unwrap();
        assert!(
            w.iter().all(|x| x.1 <= lowest.1 + 1e-6),
            "frame {t}: the lowest end weighs most"
        );
        let names: Vec<&str> = w.iter().map(|x| rig.bone(x.0).name()).collect();
        assert!(
            names
                .iter()
                .all(|n| n.starts_with("shin") || n.starts_with("forearm")),
            "{names:?}"
        );
    }
}
