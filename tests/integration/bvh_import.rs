//! BVH import: parsing the files under tests/data/bvh, and a capture generated from known
//! joint angles, whose projected joints the imported rig must reproduce.

use std::f64::consts::TAU;
use std::fmt::Write as _;

use glam::Vec2;
use toonbend::bvh::{Bvh, ImportOptions, Limb, Plane, Side, import};
use toonbend::{BendStats, ClipBends, Rig, SolveOptions, sample};

use crate::support::root;

fn read(name: &str) -> String {
    std::fs::read_to_string(root().join("tests/data/bvh").join(name)).unwrap()
}

type M3 = [[f64; 3]; 3];

fn mul(a: &M3, b: &M3) -> M3 {
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

fn apply(m: &M3, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| (0..3).map(|k| m[i][k] * v[k]).sum())
}

/// The rotation of `deg` degrees about axis `axis` (0 = x, 1 = y, 2 = z), right-handed.
fn rot(axis: usize, deg: f64) -> M3 {
    let (s, c) = deg.to_radians().sin_cos();
    match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// A joint of the test skeleton: name, parent, offset, rotation channel axes in file order.
type TestJoint = (&'static str, Option<usize>, [f64; 3], &'static [usize]);

const SKELETON: &[TestJoint] = &[
    ("Hips", None, [0.0, 0.0, 0.0], &[1, 0, 2]),
    // On its parent: merged into it, no bone of its own.
    ("LHipJoint", Some(0), [0.0, 0.0, 0.0], &[2, 1, 0]),
    ("LeftUpLeg", Some(1), [1.2, -0.8, 0.3], &[2, 0, 1]),
    ("LeftLeg", Some(2), [0.0, -4.5, 0.0], &[0, 2, 1]),
    ("LeftFoot", Some(3), [0.0, -4.2, 0.0], &[0, 1, 2]),
    ("LeftFoot_end", Some(4), [0.0, -0.5, 1.4], &[]),
    ("Spine", Some(0), [0.0, 1.5, 0.0], &[2, 1, 0]),
    ("Neck", Some(6), [0.0, 3.0, 0.2], &[0, 1, 2]),
    ("Neck_end", Some(7), [0.0, 2.0, 0.0], &[]),
    ("LeftArm", Some(6), [1.8, 2.6, 0.0], &[1, 2, 0]),
    ("LeftArm_end", Some(9), [0.0, -3.0, 0.0], &[]),
];

/// Joint angles (degrees, per rotation channel) and the root's position at time `t` seconds.
fn angles(t: f64, travel: [f64; 2]) -> (Vec<Vec<f64>>, [f64; 3]) {
    let p = TAU * t / 1.2;
    let a = vec![
        vec![8.0 * p.sin(), 3.0 * p.cos(), 2.0],
        vec![0.0, 0.0, 0.0],
        vec![4.0, -35.0 * p.sin(), 6.0 * p.cos()],
        vec![30.0 + 28.0 * p.cos(), 3.0, -2.0],
        vec![-15.0 * p.sin(), 0.0, 5.0],
        vec![],
        vec![2.0, 4.0 * p.sin(), 5.0],
        vec![-6.0, 0.0, 3.0 * p.sin()],
        vec![],
        vec![0.0, -70.0, 25.0 * p.sin()],
        vec![],
    ];
    let root = [
        travel[0] * t + 0.2 * (2.0 * p).sin(),
        9.0 + 0.3 * (2.0 * p).cos(),
        travel[1] * t,
    ];
    (a, root)
}

/// World positions of every joint, by 3x3 matrices in f64.
fn truth(t: f64, travel: [f64; 2]) -> Vec<[f64; 3]> {
    let (a, root_pos) = angles(t, travel);
    let mut world: Vec<(M3, [f64; 3])> = Vec::new();
    for (j, &(_, parent, offset, axes)) in SKELETON.iter().enumerate() {
        let mut r = rot(0, 0.0);
        for (&axis, &deg) in axes.iter().zip(&a[j]) {
            r = mul(&r, &rot(axis, deg));
        }
        let (m, p) = match parent {
            None => (r, [0, 1, 2].map(|i| offset[i] + root_pos[i])),
            Some(pi) => {
                let (pm, pp) = world[pi];
                let o = apply(&pm, offset);
                (mul(&pm, &r), [0, 1, 2].map(|i| pp[i] + o[i]))
            }
        };
        world.push((m, p));
    }
    world.into_iter().map(|(_, p)| p).collect()
}

/// The BVH text of the test skeleton, sampled `frames` times at `fps`.
fn generate(frames: usize, fps: f64, travel: [f64; 2]) -> String {
    const AXIS: [&str; 3] = ["Xrotation", "Yrotation", "Zrotation"];
    let mut s = String::from("HIERARCHY\n");
    let mut depth = 0;
    let mut open: Vec<usize> = Vec::new();
    for (j, &(name, parent, o, axes)) in SKELETON.iter().enumerate() {
        while open.last().is_some_and(|&top| Some(top) != parent) {
            open.pop();
            depth -= 1;
            let _ = writeln!(s, "{}}}", "  ".repeat(depth));
        }
        let pad = "  ".repeat(depth);
        if axes.is_empty() {
            let _ = writeln!(
                s,
                "{pad}End Site\n{pad}{{\n{pad}  OFFSET {} {} {}\n{pad}}}",
                o[0], o[1], o[2]
            );
            continue;
        }
        let kw = if parent.is_none() { "ROOT" } else { "JOINT" };
        let _ = writeln!(
            s,
            "{pad}{kw} {name}\n{pad}{{\n{pad}  OFFSET {} {} {}",
            o[0], o[1], o[2]
        );
        let rotations: Vec<&str> = axes.iter().map(|&a| AXIS[a]).collect();
        if parent.is_none() {
            // Positions in an unusual order, after the rotations.
            let _ = writeln!(
                s,
                "{pad}  CHANNELS 6 {} Zposition Xposition Yposition",
                rotations.join(" ")
            );
        } else {
            let _ = writeln!(s, "{pad}  CHANNELS 3 {}", rotations.join(" "));
        }
        open.push(j);
        depth += 1;
    }
    while depth > 0 {
        depth -= 1;
        let _ = writeln!(s, "{}}}", "  ".repeat(depth));
    }
    let _ = writeln!(s, "MOTION\nFrames: {frames}\nFrame Time: {}", 1.0 / fps);
    for f in 0..frames {
        let (a, r) = angles(f as f64 / fps, travel);
        let mut values: Vec<String> = Vec::new();
        for (j, joint) in SKELETON.iter().enumerate() {
            values.extend(a[j].iter().map(|v| format!("{v:.6}")));
            if joint.1.is_none() {
                values.extend([r[2], r[0], r[1]].iter().map(|v| format!("{v:.6}")));
            }
        }
        let _ = writeln!(s, "{}", values.join(" "));
    }
    s
}

/// The rig bones of the test skeleton: name, start joint, end joint.
const BONES: &[(&str, usize, usize)] = &[
    ("LHipJoint", 1, 2),
    ("LeftUpLeg", 2, 3),
    ("LeftLeg", 3, 4),
    ("LeftFoot", 4, 5),
    ("Hips>Spine", 0, 6),
    ("Spine>Neck", 6, 7),
    ("Neck", 7, 8),
    ("Spine>LeftArm", 6, 9),
    ("LeftArm", 9, 10),
];

/// Imports a generated capture and checks every joint of every frame against the truth.
fn check_against_truth(
    source_fps: f64,
    frames: usize,
    options: &ImportOptions,
    travel: [f64; 2],
    tolerance: f32,
) {
    let bvh = Bvh::parse(&generate(frames, source_fps, travel)).unwrap();
    let imported = import(&bvh, options).unwrap();
    let rig = Rig::from_json(&imported.to_json()).unwrap();
    let report = &imported.report;
    assert_eq!(report.merged, ["LHipJoint"]);
    let right = report.right.as_dvec3();
    let clip = rig.default_clip();
    let duration = (frames - 1) as f64 / source_fps;
    assert_eq!(
        report.frames,
        (duration * f64::from(options.fps) + 1e-3).floor() as usize + 1
    );
    let mut worst = 0.0f32;
    for i in 0..report.frames {
        let t = i as f64 / f64::from(options.fps);
        let want: Vec<Vec2> = truth(t, travel)
            .iter()
            .map(|p| {
                let x = p[0] * right.x + p[1] * right.y + p[2] * right.z;
                Vec2::new(x as f32, p[1] as f32) * options.scale
            })
            .collect();
        let pose = sample(&rig, clip, i as f32);
        for &(name, from, to) in BONES {
            let b = pose.bone(rig.bone_id(name).unwrap_or_else(|| panic!("no bone {name}")));
            worst = worst
                .max((b.start - want[from]).length())
                .max((b.end - want[to]).length());
        }
    }
    assert!(
        worst < tolerance,
        "largest joint error {worst} (tolerance {tolerance})"
    );
}

#[test]
fn imported_joints_match_the_generating_angles_frame_for_frame() {
    let options = ImportOptions {
        fps: 30.0,
        scale: 3.0,
        ..ImportOptions::default()
    };
    check_against_truth(30.0, 40, &options, [0.0, 15.0], 1e-3);
}

#[test]
fn imported_joints_match_the_generating_angles_when_resampled() {
    // 120 fps down to 24: every fifth frame, and fractional ones at 22 fps.
    for fps in [24.0, 22.0] {
        let options = ImportOptions {
            fps,
            ..ImportOptions::default()
        };
        // Rotations are slerped between capture frames: off the truth by a few thousandths.
        check_against_truth(120.0, 150, &options, [0.0, 15.0], 5e-3);
    }
}

#[test]
fn the_front_view_and_the_travel_plane_project_as_asked() {
    let frontal = ImportOptions {
        plane: Plane::Frontal,
        fps: 30.0,
        ..ImportOptions::default()
    };
    check_against_truth(30.0, 30, &frontal, [0.0, 15.0], 1e-3);
    // Travel along a diagonal: `auto` draws the plane of that travel.
    let auto = ImportOptions {
        plane: Plane::Auto,
        fps: 30.0,
        ..ImportOptions::default()
    };
    let bvh = Bvh::parse(&generate(30, 30.0, [9.0, 12.0])).unwrap();
    let right = import(&bvh, &auto).unwrap().report.right;
    assert!(
        (right - glam::Vec3::new(0.6, 0.0, 0.8)).length() < 0.02,
        "{right}"
    );
    check_against_truth(30.0, 30, &auto, [9.0, 12.0], 1e-3);
}

/// Imports a test file and checks what every import must give.
fn import_file(name: &str) -> (Bvh, Rig, Vec<(Side, Limb, String)>) {
    let bvh = Bvh::parse(&read(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    let imported = import(&bvh, &ImportOptions::default()).unwrap();
    let rig = Rig::from_json(&imported.to_json()).unwrap_or_else(|e| panic!("{name}: {e}"));
    (bvh, rig, imported.report.limbs)
}

fn limb_names(limbs: &[(Side, Limb, String)]) -> Vec<String> {
    limbs.iter().map(|(_, _, n)| n.clone()).collect()
}

#[test]
fn hip_knee_ankle_names_in_xyz_order_import() {
    let (bvh, rig, limbs) = import_file("hip_knee_xyz.bvh");
    assert_eq!(bvh.frames(), 12);
    assert_eq!(bvh.channel_count(), 6 + 18 * 3);
    assert!(bvh.joints().iter().filter(|j| j.end_site).count() == 5);
    let names = limb_names(&limbs);
    // `Shoulder` is the upper arm here: the bone above the elbow.
    for want in [
        "LeftHip",
        "LeftKnee",
        "LeftShoulder",
        "LeftElbow",
        "RightHip",
        "RightKnee",
        "RightShoulder",
        "RightElbow",
    ] {
        assert!(names.contains(&want.to_string()), "{want} in {names:?}");
    }
    let knee = rig.bone(rig.bone_id("LeftKnee").unwrap()).bend().unwrap();
    assert_eq!(knee.child, rig.bone_id("LeftAnkle"));
    assert!(knee.hinge_limit.is_some() && knee.child_bias == 1.0 && knee.front == 1.0);
    let thigh = rig.bone(rig.bone_id("LeftHip").unwrap()).bend().unwrap();
    assert_eq!((thigh.child, thigh.child_bias), (rig.bone_id("LeftKnee"), -1.0));
    assert!(thigh.hinge_limit.is_none());
}

#[test]
fn mixamo_names_in_zxy_order_with_crlf_import() {
    let text = read("mixamo_zxy_crlf.bvh");
    assert!(text.contains("\r\n"), "the file keeps its CRLF line ends");
    let (bvh, rig, limbs) = import_file("mixamo_zxy_crlf.bvh");
    assert_eq!(bvh.joints()[0].name, "mixamorig:Hips");
    assert_eq!(limbs.len(), 8, "{limbs:?}");
    assert!(limb_names(&limbs).contains(&"mixamorig:RightForeArm".to_string()));
    let forearm = rig
        .bone(rig.bone_id("mixamorig:LeftForeArm").unwrap())
        .bend()
        .unwrap();
    assert_eq!(forearm.child, rig.bone_id("mixamorig:LeftHand"));
    // The same text with LF line ends parses to the same capture.
    assert_eq!(Bvh::parse(&text.replace("\r\n", "\n")).unwrap(), bvh);
    // The same motion keyed in XYZ order: the channel order is honoured (the thighs turn
    // about two axes, so a wrong order would move the knees).
    let (_, other, _) = import_file("hip_knee_xyz.bvh");
    let (a, b) = (
        sample(&rig, rig.default_clip(), 5.0),
        sample(&other, other.default_clip(), 5.0),
    );
    let knee = |r: &Rig, p: &toonbend::Pose, n: &str| p.bone(r.bone_id(n).unwrap()).start;
    let d = knee(&rig, &a, "mixamorig:LeftLeg") - knee(&other, &b, "LeftKnee");
    assert!(d.length() < 0.05, "{d}");
}

#[test]
fn a_bad_file_is_refused_with_its_line() {
    let text = read("hip_knee_xyz.bvh");
    let broken = text.replacen(
        "CHANNELS 3 Xrotation Yrotation Zrotation",
        "CHANNELS 3 Xrotation Wrotation Zrotation",
        2,
    );
    let e = Bvh::parse(&broken).unwrap_err();
    let line = text.lines().position(|l| l.contains("CHANNELS 3")).unwrap() + 1;
    assert_eq!(e.line, line, "{e}");
    assert!(e.to_string().contains("Wrotation"), "{e}");
    let truncated: String = text
        .lines()
        .take(text.lines().count() - 3)
        .map(|l| format!("{l}\n"))
        .collect();
    let e = Bvh::parse(&truncated).unwrap_err();
    assert!(e.to_string().contains("Frames: says 12"), "{e}");
}

/// The CMU walk: imports, validates, and bends in world space. Prints per limb the mean and
/// largest |bend| and the sign flips.
#[test]
fn the_cmu_walk_imports_and_bends() {
    let Some(dir) = std::env::var_os("TOONBEND_MOCAP_DIR") else {
        eprintln!("note: TOONBEND_MOCAP_DIR is unset; skipping the CMU walk import");
        return;
    };
    let path = std::path::Path::new(&dir).join("cmu_07_01_walk.bvh");
    let bvh = Bvh::parse(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(
        (bvh.frames(), bvh.joints().iter().filter(|j| !j.end_site).count()),
        (317, 31)
    );
    let whole = import(&bvh, &ImportOptions::default()).unwrap();
    assert!(
        whole.report.first_frame_jump.is_some(),
        "frame 0 is an added T-pose"
    );
    // Frame 0 is a T-pose added to the capture (see its SOURCES.md): start at frame 1.
    let options = ImportOptions {
        first_frame: 1,
        ..ImportOptions::default()
    };
    let imported = import(&bvh, &options).unwrap();
    assert!(imported.report.first_frame_jump.is_none());
    let rig = Rig::from_json(&imported.to_json()).unwrap();
    assert_eq!(imported.report.limbs.len(), 8);
    let clip = rig.default_clip().unwrap();
    // The hips travel forward, +x in the side view: about 24 units a second.
    let frames = rig.clip(clip).frames() as f32;
    let travel =
        sample(&rig, Some(clip), frames - 1.0).bones[0].start - sample(&rig, Some(clip), 0.0).bones[0].start;
    let speed = travel.x / ((frames - 1.0) / rig.fps());
    assert!((18.0..30.0).contains(&speed), "hip speed {speed}");
    let bends = ClipBends::solve(&rig, clip, &SolveOptions::default());
    eprintln!("limb  mean|bend|  max|bend|  sign flips  hyperextended frames  (degrees, {frames} frames)");
    for (side, limb, name) in &imported.report.limbs {
        let b = rig.bone_id(name).unwrap();
        let s = BendStats::of(&bends.series(b), false, rig.fps());
        let hyper = (0..bends.frames())
            .filter(|&t| bends.get(t, b).unwrap().hyperextended)
            .count();
        eprintln!(
            "{} {:<9} {:>6.2} {:>9.2} {:>8} {:>10}",
            side.letter(),
            limb.as_str(),
            s.mean_abs.to_degrees(),
            s.max_abs.to_degrees(),
            s.sign_flips,
            hyper
        );
        assert!(s.mean_abs.to_degrees() > 3.0, "{name}: mean {s:?}");
        assert!(s.max_abs.to_degrees() > 10.0, "{name}: {s:?}");
    }
}
