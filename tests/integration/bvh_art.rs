//! The art an imported capture is drawn with: one tube per leg and arm, the joints the body
//! covers left undrawn, a head that faces the way the figure walks, the far side darker and
//! under the body, and planted shoes standing on the ground line.

use glam::Vec2;
use toonbend::bvh::{Bvh, ImportOptions, import};
use toonbend::geom::PreparedRig;
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::{Rig, SolveOptions, sample};

use crate::support::root;

fn mixamo() -> (Rig, f32) {
    let text = std::fs::read_to_string(root().join("tests/data/bvh/mixamo_zxy_crlf.bvh")).unwrap();
    let imported = import(&Bvh::parse(&text).unwrap(), &ImportOptions::default()).unwrap();
    (
        Rig::from_json(&imported.to_json()).unwrap(),
        imported.report.height,
    )
}

fn stroke<'r>(rig: &'r Rig, name: &str) -> &'r toonbend::rig2d::Stroke {
    rig.strokes()
        .iter()
        .find(|s| s.name() == name)
        .unwrap_or_else(|| panic!("no stroke {name}"))
}

fn bone_names(rig: &Rig, s: &toonbend::rig2d::Stroke) -> Vec<String> {
    s.bones()
        .iter()
        .map(|&b| rig.bone(b).name().to_string())
        .collect()
}

fn luminance(hex: toonbend::rig2d::Rgba) -> f32 {
    0.2126 * f32::from(hex.r) + 0.7152 * f32::from(hex.g) + 0.0722 * f32::from(hex.b)
}

#[test]
fn legs_and_arms_are_one_tube_each_and_covered_joints_draw_nothing() {
    let (rig, _) = mixamo();
    for (side, far) in [("Left", true), ("Right", false)] {
        let leg = stroke(&rig, &format!("mixamorig:{side}UpLeg"));
        assert_eq!(
            bone_names(&rig, leg),
            [format!("mixamorig:{side}UpLeg"), format!("mixamorig:{side}Leg")]
        );
        let arm = stroke(&rig, &format!("mixamorig:{side}Arm"));
        assert_eq!(
            bone_names(&rig, arm),
            [format!("mixamorig:{side}Arm"), format!("mixamorig:{side}ForeArm")]
        );
        for s in [leg, arm] {
            assert_eq!(s.kind(), toonbend::rig2d::StrokeKind::Limb);
            let [top, end] = s.width();
            assert!(end < 0.8 * top, "{}: tapers, {top} to {end}", s.name());
        }
        // The far side is drawn under the torso, the near side over it.
        let torso = stroke(&rig, "mixamorig:Hips>mixamorig:Spine");
        assert_eq!(leg.order() < torso.order(), far, "{side} leg");
        assert_eq!(arm.order() < torso.order(), far, "{side} arm");
    }
    // The far leg is a shade darker than the near one.
    let fill = |name: &str| stroke(&rig, name).fill().unwrap();
    assert!(luminance(fill("mixamorig:LeftUpLeg")) < 0.9 * luminance(fill("mixamorig:RightUpLeg")));
    // Hip joints and clavicles lie inside the body: no stroke is on them.
    for hidden in [
        "mixamorig:Hips>mixamorig:LeftUpLeg",
        "mixamorig:Chest>mixamorig:LeftShoulder",
        "mixamorig:LeftShoulder",
    ] {
        let b = rig.bone_id(hidden).unwrap_or_else(|| panic!("no bone {hidden}"));
        assert!(
            rig.strokes().iter().all(|s| !s.bones().contains(&b)),
            "{hidden} is drawn"
        );
    }
}

#[test]
fn the_head_is_big_and_looks_the_way_the_figure_walks() {
    let (rig, height) = mixamo();
    let clip = rig.default_clip();
    let frames = rig.clip(clip.unwrap()).frames() as f32;
    let travel = sample(&rig, clip, frames - 1.0).bones[0].start.x - sample(&rig, clip, 0.0).bones[0].start.x;
    assert!(travel.abs() > 1.0, "the capture travels");
    // The setup pose, straight.
    let prepared = PreparedRig::new(&rig);
    let pose = sample(&rig, None, 0.0);
    let mut d = Vec::new();
    toonbend::solve::deformers_into(&rig, &pose, |_| None, &mut d);
    let art = prepared.deform(&d, 0.01);
    let bounds = |name: &str| {
        let i = rig.strokes().iter().position(|s| s.name() == name).unwrap();
        art.strokes()
            .iter()
            .find(|s| s.stroke == i)
            .unwrap()
            .bounds()
            .unwrap()
    };
    let head = bounds("mixamorig:Head");
    assert!(
        head.size().x > 0.15 * height,
        "head {:?} of a figure {height} tall",
        head.size()
    );
    let eye: Vec2 = bounds("mixamorig:Head eye").centre();
    let nose: Vec2 = bounds("mixamorig:Head nose").centre();
    let ear: Vec2 = bounds("mixamorig:Head ear").centre();
    for (what, p) in [("eye", eye), ("nose", nose)] {
        assert!(
            (p.x - head.centre().x) * travel > 0.0,
            "the {what} is on the side the figure walks toward"
        );
    }
    assert!((ear.x - head.centre().x) * travel < 0.0, "the ear is at the back");
}

/// The lowest joint of each frame, when it is still (a planted foot), and the lowest point
/// of the shoes' ink on those frames.
fn planted(rig: &Rig, height: f32) -> Vec<(f32, f32)> {
    let clip = rig.default_clip().unwrap();
    let settings = RenderSettings::default();
    let r = ClipRenderer::new(rig, clip, &SolveOptions::default(), &settings).unwrap();
    let shoes: Vec<usize> = rig
        .strokes()
        .iter()
        .enumerate()
        .filter(|(_, s)| s.name().contains("Foot") || s.name().contains("Toe"))
        .map(|(i, _)| i)
        .collect();
    let joints = |t: usize| -> Vec<Vec2> {
        sample(rig, Some(clip), t as f32)
            .bones
            .iter()
            .flat_map(|b| [b.start, b.end])
            .collect()
    };
    let still = 0.25 * height / rig.fps();
    (1..r.frames() - 1)
        .filter_map(|t| {
            let (before, now, after) = (joints(t - 1), joints(t), joints(t + 1));
            let j = (0..now.len()).min_by(|&a, &b| now[a].y.total_cmp(&now[b].y))?;
            (after[j].distance(before[j]) * 0.5 < still).then(|| {
                let (_, _, art) = r.deform(t).unwrap();
                let low = art
                    .strokes()
                    .iter()
                    .filter(|s| shoes.contains(&s.stroke))
                    .filter_map(|s| s.bounds())
                    .map(|b| b.min.y)
                    .fold(f32::INFINITY, f32::min);
                (now[j].y, low - r.ground())
            })
        })
        .collect()
}

#[test]
fn the_cmu_walk_plants_its_shoes_on_a_level_ground() {
    let Some(dir) = std::env::var_os("TOONBEND_MOCAP_DIR") else {
        eprintln!("note: TOONBEND_MOCAP_DIR is unset; skipping the CMU walk's ground");
        return;
    };
    let text = std::fs::read_to_string(std::path::Path::new(&dir).join("cmu_07_01_walk.bvh")).unwrap();
    let bvh = Bvh::parse(&text).unwrap();
    let run = |level_floor: bool| {
        let options = ImportOptions {
            first_frame: 1,
            level_floor,
            ..ImportOptions::default()
        };
        let imported = import(&bvh, &options).unwrap();
        let rig = Rig::from_json(&imported.to_json()).unwrap();
        let h = imported.report.height;
        (imported.report.floor_tilt, planted(&rig, h), h)
    };
    let (tilt, level, height) = run(true);
    let tilt = tilt.expect("the capture's floor slopes").to_degrees();
    assert!((0.5..2.0).contains(&tilt.abs()), "tilt {tilt} degrees");
    let (kept, tilted, _) = run(false);
    assert_eq!(kept, None);
    // How far the planted feet climb from the first third of the walk to the last.
    let drift = |v: &[(f32, f32)]| {
        let third = v.len() / 3;
        let mean = |p: &[(f32, f32)]| p.iter().map(|q| q.0).sum::<f32>() / p.len() as f32;
        (mean(&v[v.len() - third..]) - mean(&v[..third])).abs()
    };
    eprintln!(
        "floor tilt {tilt:.2} degrees; planted feet climb {:.3} levelled, {:.3} tilted ({} frames)",
        drift(&level),
        drift(&tilted),
        level.len()
    );
    assert!(level.len() > 20, "{} planted frames", level.len());
    assert!(
        drift(&level) < 0.25 * drift(&tilted),
        "levelled, planted feet climb {} (tilted: {})",
        drift(&level),
        drift(&tilted)
    );
    // The planted shoes stand on the ground line: within 2% of the height on most frames.
    let on = level.iter().filter(|p| p.1.abs() < 0.02 * height).count();
    assert!(
        on * 4 >= level.len() * 3,
        "{on} of {} planted frames on the ground: {level:?}",
        level.len()
    );
}
