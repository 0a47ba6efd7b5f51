//! The walker through the library's own API, written to files for the bindings' tests to
//! compare with: the C test program (`tests/c/`) and `pytest` (`bindings/python/tests/`) run
//! the same scenario through their bindings and must give the same bits.
//!
//! Every file is a flat array of little-endian `f32` (or bytes, for pixels):
//!
//! | file | what | shape |
//! |---|---|---|
//! | `walk.f32` | the walk solved with the default options | frames x bendable bones |
//! | `walk_options.f32` | the walk solved with [`SOLVE_OPTIONS`] | frames x bendable bones |
//! | `pose.f32` | the walk sampled at frame [`POSE_FRAME`]: start x, y, end x, y, angle, stretch | bones x 6 |
//! | `ticks_dt.f32`, `ticks_frame.f32` | each tick's `dt` and the clip frame sampled | ticks |
//! | `ticks_pose.f32` | a default bender fed the sampled poses | ticks x bendable bones |
//! | `ticks_joints.f32` | a bender with [`JOINT_BENDER_OPTIONS`] fed the poses' joints | ticks x bendable bones |
//! | `ticks_deform.f32` | [`LOCAL_POINTS`] of every bone through the default bender after the last tick | bones x points x 2 |
//! | `clip_deform.f32` | [`LOCAL_POINTS`] of every bone on frame [`DEFORM_FRAME`] of the default solve | bones x points x 2 |
//! | `frame.rgba` | frame [`RENDER_FRAME`] of the walk at [`RENDER_SIZE`], default options | height x width x 4 |

use std::io;
use std::path::Path;

use glam::Vec2;
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::solve::HoseOptions;
use toonbend::{
    BendTuning, ClipBends, Curve, MotionSpace, Pose, RealtimeBender, RealtimeOptions, Rig, Smoothing,
    SolveOptions, sample, sample_into,
};

/// The clip of every step.
pub const CLIP: &str = "walk";
/// Ticks of the real-time benders.
pub const TICKS: usize = 1000;
/// The frame (fractional) the pose file samples.
pub const POSE_FRAME: f32 = 3.5;
/// The frame the clip deform file maps through.
pub const DEFORM_FRAME: usize = 7;
/// The frame rendered.
pub const RENDER_FRAME: usize = 5;
/// The canvas, width and height.
pub const RENDER_SIZE: (u32, u32) = (160, 120);
/// Bone-local points mapped through every bone.
pub const LOCAL_POINTS: [[f32; 2]; 4] = [[0.0, 0.0], [10.0, 2.0], [22.5, 0.0], [40.0, -3.0]];

/// The options of `walk_options.f32`, as the bindings spell them: smoothing `spring:0.05`,
/// curve `sin2`, motion space `root`, `b_max` 0.5 radians, causal.
pub const SOLVE_OPTIONS: SolveOptions = SolveOptions {
    tuning: BendTuning {
        b_max: Some(0.5),
        v_max: None,
        curve: Some(Curve::Sin2),
        motion_space: Some(MotionSpace::Root),
        hyper_blend: None,
    },
    smoothing: Some(Smoothing::Spring { half_life: 0.05 }),
    causal: true,
    straight: false,
    sbend: false,
    bend_torso: false,
    follow_ends: true,
    hose: HoseOptions::RIGS,
};

/// The options of the joint-fed bender: smoothing `paper` (one tick late), `v_max` 300.
pub const JOINT_BENDER_OPTIONS: RealtimeOptions = RealtimeOptions {
    smoothing: Smoothing::Paper,
    tuning: BendTuning {
        b_max: None,
        v_max: Some(300.0),
        curve: None,
        motion_space: None,
        hyper_blend: None,
    },
    follow_ends: true,
    hose: HoseOptions::RIGS,
};

/// Tick `i`'s length in seconds: 60 Hz with a deterministic jitter of +-25%.
#[must_use]
pub fn tick_dt(i: usize) -> f32 {
    (1.0 + 0.5 * ((i * 7919 % 13) as f32 / 13.0 - 0.5)) / 60.0
}

/// Runs the scenario on the rig at `rig` and writes its files into `dir` (made if missing).
///
/// # Errors
/// When the rig cannot be read or a file cannot be written.
///
/// # Panics
/// If the rig has no clip [`CLIP`] or cannot be rendered.
pub fn write(rig: &Path, dir: &Path) -> io::Result<()> {
    let text = std::fs::read_to_string(rig)?;
    let rig = Rig::from_json(&text).map_err(|e| io::Error::other(e.to_string()))?;
    let clip = rig.clip_id(CLIP).expect("the walker has a walk");
    std::fs::create_dir_all(dir)?;
    let put = |name: &str, values: &[f32]| {
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        std::fs::write(dir.join(name), bytes)
    };
    let table = |bends: &ClipBends| -> Vec<f32> {
        (0..bends.frames())
            .flat_map(|t| bends.bones().iter().map(move |&b| bends.bend(t, b)))
            .collect()
    };
    let walk = ClipBends::solve(&rig, clip, &SolveOptions::default());
    put("walk.f32", &table(&walk))?;
    put(
        "walk_options.f32",
        &table(&ClipBends::solve(&rig, clip, &SOLVE_OPTIONS)),
    )?;

    let pose = sample(&rig, Some(clip), POSE_FRAME);
    let cells: Vec<f32> = pose
        .bones
        .iter()
        .flat_map(|b| [b.start.x, b.start.y, b.end.x, b.end.y, b.angle, b.stretch])
        .collect();
    put("pose.f32", &cells)?;

    let mut by_pose = RealtimeBender::new(&rig, RealtimeOptions::default());
    let mut by_joints = RealtimeBender::new(&rig, JOINT_BENDER_OPTIONS);
    let (mut dts, mut frames, mut ticks_pose, mut ticks_joints) = (vec![], vec![], vec![], vec![]);
    let (mut time, mut pose) = (0.0f32, Pose::default());
    for i in 0..TICKS {
        let dt = tick_dt(i);
        time += dt;
        let frame = time * rig.fps();
        sample_into(&rig, Some(clip), frame, &mut pose);
        ticks_pose.extend(by_pose.update(&pose, dt).iter().map(|c| c.bend));
        let joints: Vec<[Vec2; 2]> = pose.bones.iter().map(|b| [b.start, b.end]).collect();
        ticks_joints.extend(by_joints.update_joints(&joints, dt).iter().map(|c| c.bend));
        dts.push(dt);
        frames.push(frame);
    }
    put("ticks_dt.f32", &dts)?;
    put("ticks_frame.f32", &frames)?;
    put("ticks_pose.f32", &ticks_pose)?;
    put("ticks_joints.f32", &ticks_joints)?;
    let through = |deformers: &[toonbend::BoneDeform]| -> Vec<f32> {
        deformers
            .iter()
            .flat_map(|d| LOCAL_POINTS.iter().map(|&p| d.map(Vec2::from(p))))
            .flat_map(|w| [w.x, w.y])
            .collect()
    };
    put("ticks_deform.f32", &through(by_pose.deformers(&rig)))?;
    let framed = sample(&rig, Some(clip), DEFORM_FRAME as f32);
    put(
        "clip_deform.f32",
        &through(&walk.deformers(&rig, &framed, DEFORM_FRAME)),
    )?;

    let settings = RenderSettings {
        width: RENDER_SIZE.0,
        height: RENDER_SIZE.1,
        ..RenderSettings::default()
    };
    let renderer =
        ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings).expect("the walker renders");
    let pixmap = renderer.frame_pixmap(RENDER_FRAME).expect("the frame renders");
    std::fs::write(dir.join("frame.rgba"), pixmap.data())
}
