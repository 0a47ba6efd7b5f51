//! The real-time bender allocates nothing per tick after warm-up.
//!
//! A global allocator is per binary, so this is a test binary of its own. It counts the
//! allocations made on the test's own thread while counting is switched on.

// The counting global allocator implements `GlobalAlloc`, an unsafe trait.
#![allow(unsafe_code)]

#[path = "common/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::allocations;
use glam::Vec2;
use toonbend::solve::{FlopMode, HoseOptions};
use toonbend::{BendTuning, MotionSpace, Pose, RealtimeBender, RealtimeOptions, Rig, Smoothing, sample_into};

#[test]
fn ticks_after_the_first_allocate_nothing() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/rigs/legs.json");
    let rig = Rig::from_json(&std::fs::read_to_string(path).unwrap()).unwrap();
    let clip = rig.clip_id("walk");
    // The counter sees an allocation when there is one.
    assert!(allocations(|| drop(std::hint::black_box(vec![1u8; 64]))) > 0);

    let smoothings = [
        Smoothing::STEADY,
        Smoothing::None,
        Smoothing::Spring { half_life: 0.04 },
        Smoothing::Paper,
    ];
    // With every limb a rubber hose too, flopping automatically.
    let hoses = [
        HoseOptions::RIGS,
        HoseOptions {
            all: true,
            flop: Some(FlopMode::Auto),
            roundness: Some(0.6),
            ..HoseOptions::RIGS
        },
    ];
    for (smoothing, hose) in smoothings.into_iter().flat_map(|s| hoses.map(|h| (s, h))) {
        for space in [MotionSpace::World, MotionSpace::Root] {
            let options = RealtimeOptions {
                smoothing,
                tuning: BendTuning {
                    motion_space: Some(space),
                    ..BendTuning::default()
                },
                follow_ends: true,
                hose,
            };
            let mut bender = RealtimeBender::new(&rig, options);
            let mut pose = Pose::default();
            let mut joints: Vec<[Vec2; 2]> = Vec::new();
            let thigh = rig.bone_id("thigh").unwrap();
            let (mut time, mut checksum) = (0.0f32, 0.0f32);
            let mut tick =
                |bender: &mut RealtimeBender, pose: &mut Pose, joints: &mut Vec<[Vec2; 2]>, i: u32| {
                    // A jittered step, as a game's frame times are.
                    let dt = (1.0 + 0.5 * ((i * 7919 % 13) as f32 / 13.0 - 0.5)) / 60.0;
                    time += dt;
                    sample_into(&rig, clip, time * rig.fps(), pose);
                    if i.is_multiple_of(2) {
                        bender.update(pose, dt);
                    } else {
                        joints.clear();
                        joints.extend(pose.bones.iter().map(|b| [b.start, b.end]));
                        bender.update_joints(joints, dt);
                    }
                    let d = bender.deformers(&rig)[thigh.index()];
                    assert_eq!(d.hose.is_some(), hose.all, "the thigh is a hose when asked");
                    std::hint::black_box(d.map(Vec2::new(22.5, 0.0)));
                    checksum += bender.bend(thigh).abs();
                };
            // Warm-up: the first tick of each kind sizes the caller's own buffers.
            tick(&mut bender, &mut pose, &mut joints, 0);
            tick(&mut bender, &mut pose, &mut joints, 1);
            let n = allocations(|| {
                for i in 2..2000 {
                    tick(&mut bender, &mut pose, &mut joints, i);
                }
            });
            assert_eq!(
                n, 0,
                "{smoothing:?} in {space:?}, hose {}: {n} allocations over 1998 ticks",
                hose.all
            );
            assert!(checksum > 1.0, "the ticks bent the thigh ({checksum})");
        }
    }
}
