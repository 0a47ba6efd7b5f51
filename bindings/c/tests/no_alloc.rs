//! A tick through the C ABI allocates nothing after warm-up, as the Rust bender does
//! (`tests/no_alloc.rs` at the root): sampling a pose, updating from it and from raw joints,
//! and deforming points. A global allocator is per binary, so this is a test binary of its own;
//! it counts the allocations made on the test's thread while counting is on.

// A counting global allocator, and calls into the ABI's raw pointers.
#![allow(unsafe_code)]

#[path = "../../../tests/common/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::allocations;
use toonbend_c::realtime::{
    toonbend_bender_bone_count, toonbend_bender_deform, toonbend_bender_free, toonbend_bender_new,
    toonbend_bender_update_joints, toonbend_bender_update_pose,
};
use toonbend_c::rig::{
    toonbend_rig_bone_count, toonbend_rig_find_clip, toonbend_rig_free, toonbend_rig_load_path,
    toonbend_rig_sample,
};
use toonbend_c::{TOONBEND_OK, ToonbendBonePose, ToonbendVec2, toonbend_options_default};

#[test]
fn ticks_through_the_abi_allocate_nothing_after_the_first() {
    assert!(allocations(|| drop(std::hint::black_box(vec![1u8; 64]))) > 0);
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/walk_cycle/walker.json\0"
    );
    let (mut rig, mut walk) = (std::ptr::null_mut(), 0usize);
    // SAFETY: a NUL-terminated path and writable out-pointers.
    unsafe {
        assert_eq!(
            toonbend_rig_load_path(path.as_ptr().cast(), &mut rig),
            TOONBEND_OK
        );
        assert_eq!(
            toonbend_rig_find_clip(rig, c"walk".as_ptr(), &mut walk),
            TOONBEND_OK
        );
    }
    for smoothing in [c"spring", c"paper", c"none"] {
        let mut options = toonbend_options_default();
        options.smoothing = smoothing.as_ptr();
        let mut bender = std::ptr::null_mut();
        // SAFETY: a live rig, options with a NUL-terminated word, a writable out-pointer.
        assert_eq!(
            unsafe { toonbend_bender_new(rig, &options, &mut bender) },
            TOONBEND_OK
        );
        // SAFETY: live handles.
        let (bones, columns) = unsafe { (toonbend_rig_bone_count(rig), toonbend_bender_bone_count(bender)) };
        let mut pose = vec![ToonbendBonePose::default(); bones];
        let mut joints = vec![ToonbendVec2::default(); 2 * bones];
        let mut bends = vec![0.0f32; columns];
        let local = [ToonbendVec2 { x: 20.0, y: 1.0 }; 4];
        let mut world = [ToonbendVec2::default(); 4];
        let mut checksum = 0.0f32;
        let mut tick = |i: usize| {
            let dt = (1.0 + 0.5 * ((i * 7919 % 13) as f32 / 13.0 - 0.5)) / 60.0;
            // SAFETY: live handles; every buffer is as long as the length passed with it.
            unsafe {
                let frame = i as f32 * 0.4;
                assert_eq!(
                    toonbend_rig_sample(rig, walk, frame, pose.as_mut_ptr(), bones),
                    TOONBEND_OK
                );
                let (p, b) = (pose.as_ptr(), bends.as_mut_ptr());
                if i.is_multiple_of(2) {
                    assert_eq!(
                        toonbend_bender_update_pose(bender, p, bones, dt, b, columns),
                        TOONBEND_OK
                    );
                } else {
                    for (k, bone) in pose.iter().enumerate() {
                        joints[2 * k] = bone.start;
                        joints[2 * k + 1] = bone.end;
                    }
                    let j = joints.as_ptr();
                    assert_eq!(
                        toonbend_bender_update_joints(bender, j, 2 * bones, dt, b, columns),
                        TOONBEND_OK
                    );
                }
                let w = world.as_mut_ptr();
                assert_eq!(
                    toonbend_bender_deform(bender, 3, local.as_ptr(), w, 4),
                    TOONBEND_OK
                );
            }
            checksum += bends.iter().map(|b| b.abs()).sum::<f32>() + world[0].y.abs();
        };
        tick(0);
        tick(1);
        let n = allocations(|| (2..1000).for_each(&mut tick));
        assert_eq!(n, 0, "smoothing {smoothing:?}: {n} allocations over 998 ticks");
        assert!(checksum > 1.0, "the ticks bent ({checksum})");
        // SAFETY: the bender from toonbend_bender_new, freed once.
        unsafe { toonbend_bender_free(bender) };
    }
    // SAFETY: the rig from toonbend_rig_load_path, freed once.
    unsafe { toonbend_rig_free(rig) };
}
