//! What a frame shows besides the character: speed lines (`--motion-lines`) and the line of
//! action (`--overlay line-of-action`), measured as geometry and as pixels.

use glam::Vec2;

use toonbend::geom::{SpeedLineSettings, speed_lines};
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::{Rig, SolveOptions, anim};

use crate::support::root;

/// A fixed body with an arm swung round at three speeds (90, 360 and 720 degrees a second),
/// ending in a hand.
fn spinner() -> Rig {
    let clip = |turns: f32, looping: bool| {
        format!(
            r#"{{ "frames": 24, "loop": {looping}, "timelines": {{ "arm": {{ "rotate": [
                {{ "frame": 0, "value": 0 }}, {{ "frame": 24, "value": {} }} ] }} }} }}"#,
            360.0 * turns
        )
    };
    Rig::from_json(&format!(
        r##"{{ "format": "toonbend/1", "fps": 24,
          "bones": [
            {{ "name": "body", "length": 10 }},
            {{ "name": "arm", "parent": "body", "length": 40, "bend": {{ "front": 1 }} }},
            {{ "name": "hand", "parent": "arm", "x": 40, "length": 10 }} ],
          "strokes": [
            {{ "name": "arm", "bones": ["arm"], "kind": "limb", "path": "M0,0 L40,0", "width": [6, 5],
              "fill": "#2f4b8f", "ink": "#1d1a1f" }},
            {{ "name": "hand", "bones": ["hand"], "kind": "shape", "path": "M0,-4 L10,-4 L10,4 L0,4 Z",
              "fill": "#fbf8f0", "ink": "#1d1a1f" }} ],
          "clips": {{ "still": {}, "slow": {}, "medium": {}, "fast": {}, "once": {} }} }}"##,
        clip(0.0, true),
        clip(0.25, true),
        clip(1.0, true),
        clip(2.0, true),
        clip(2.0, false),
    ))
    .unwrap()
}

/// The character's size the lines are scaled to.
const SIZE: f32 = 100.0;

fn lines_of(rig: &Rig, clip: &str, frame: usize) -> Vec<toonbend::geom::SpeedLine> {
    speed_lines(
        rig,
        rig.clip_id(clip).unwrap(),
        frame,
        SIZE,
        &SpeedLineSettings::default(),
    )
}

#[test]
fn more_and_longer_lines_the_faster_a_hand_moves() {
    let rig = spinner();
    assert!(lines_of(&rig, "still", 10).is_empty(), "nothing moves");
    // 90 degrees a second: the hand (45 units out) moves at 0.7 sizes a second, below the
    // threshold.
    assert!(lines_of(&rig, "slow", 10).is_empty());
    let (medium, fast) = (lines_of(&rig, "medium", 10), lines_of(&rig, "fast", 10));
    assert!(
        !medium.is_empty() && fast.len() > medium.len(),
        "{} then {}",
        medium.len(),
        fast.len()
    );
    let longest = |l: &[toonbend::geom::SpeedLine]| l.iter().map(|x| x.length()).fold(0.0, f32::max);
    assert!(longest(&fast) > 1.3 * longest(&medium));
    assert!(longest(&fast) <= SpeedLineSettings::default().max_length * SIZE + 1e-3);
    let hand = rig.bone_id("hand").unwrap();
    assert!(fast.iter().all(|l| l.bone == hand), "only the hand trails");
}

#[test]
fn lines_trail_behind_along_the_recent_path() {
    let rig = spinner();
    let id = rig.clip_id("fast").unwrap();
    let hand = rig.bone_id("hand").unwrap();
    let at = |t: f32| {
        let p = anim::sample(&rig, Some(id), t);
        (p.bone(hand).start + p.bone(hand).end) * 0.5
    };
    let (now, before) = (at(10.0), at(9.0));
    for line in lines_of(&rig, "fast", 10) {
        let (head, tail) = (line.points[0], *line.points.last().unwrap());
        // The head sits just behind the hand, the tail farther back along the circle it came
        // round (the centre of the hand's circle is the shoulder, 45 units away).
        assert!(head.distance(now) < 15.0, "{head} vs {now}");
        assert!(tail.distance(now) > head.distance(now));
        assert!(
            (tail - now).dot(before - now) > 0.0,
            "the tail lies the way the hand came"
        );
        assert!(
            (tail.length() - 45.0).abs() < 6.0,
            "on the hand's path: {}",
            tail.length()
        );
        // Tapered: the outline is widest at the head and closes at the tail.
        let o = line.outline();
        let n = o.len() / 2;
        assert!((o[0].distance(o[o.len() - 1]) - line.width).abs() < 1e-3);
        assert!(o[n - 1].distance(o[n]) < 1e-3);
    }
}

#[test]
fn a_clip_that_does_not_loop_has_no_path_before_its_start() {
    let rig = spinner();
    assert!(lines_of(&rig, "once", 0).is_empty());
    let early = lines_of(&rig, "once", 1);
    let later = lines_of(&rig, "once", 10);
    let longest = |l: &[toonbend::geom::SpeedLine]| l.iter().map(|x| x.length()).fold(0.0, f32::max);
    assert!(
        longest(&early) < longest(&later),
        "one frame of path is shorter than four"
    );
}

fn walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

/// Pixels of `a` and `b` that differ, as pixel positions.
fn differing(a: &tiny_skia::Pixmap, b: &tiny_skia::Pixmap) -> Vec<Vec2> {
    let mut out = Vec::new();
    for y in 0..a.height() {
        for x in 0..a.width() {
            if a.pixel(x, y) != b.pixel(x, y) {
                out.push(Vec2::new(x as f32, y as f32));
            }
        }
    }
    out
}

fn to_pixels(t: tiny_skia::Transform, p: Vec2) -> Vec2 {
    let mut q = tiny_skia::Point::from_xy(p.x, p.y);
    t.map_points(std::slice::from_mut(&mut q));
    Vec2::new(q.x, q.y)
}

#[test]
fn motion_lines_draw_only_near_the_trails_of_the_throw() {
    let rig = walker();
    let id = rig.clip_id("throw").unwrap();
    let plain = RenderSettings::cell(256, 256);
    let mut with = plain;
    with.overlays.motion_lines = Some(SpeedLineSettings::default());
    let a = ClipRenderer::new(&rig, id, &SolveOptions::default(), &plain).unwrap();
    let b = ClipRenderer::new(&rig, id, &SolveOptions::default(), &with).unwrap();
    let frame = 19;
    let diff = differing(&a.frame_pixmap(frame).unwrap(), &b.frame_pixmap(frame).unwrap());
    assert!(diff.len() > 40, "lines were drawn ({} pixels)", diff.len());
    let lines = speed_lines(&rig, id, frame, a.character_size(), &SpeedLineSettings::default());
    let hand = rig.bone_id("hand_l").unwrap();
    assert!(
        !lines.is_empty() && lines.iter().all(|l| l.bone == hand),
        "the throwing hand"
    );
    let t = a.transform(frame);
    let outline: Vec<Vec<Vec2>> = lines
        .iter()
        .map(|l| l.outline().into_iter().map(|p| to_pixels(t, p)).collect())
        .collect();
    for p in diff {
        let near = outline
            .iter()
            .any(|o| toonbend::geom::distance_to_polyline(p, o) < 2.0 || inside(p, o));
        assert!(near, "pixel {p} changed away from every line");
    }
    // No lines on a frame where nothing moves fast: the end of the follow-through.
    let still = 38;
    assert_eq!(
        differing(&a.frame_pixmap(still).unwrap(), &b.frame_pixmap(still).unwrap()).len(),
        0
    );
}

/// Even-odd point in polygon.
fn inside(p: Vec2, poly: &[Vec2]) -> bool {
    let mut c = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            c = !c;
        }
    }
    c
}

#[test]
fn the_line_of_action_is_a_blue_stroke_along_the_curve() {
    let rig = walker();
    let id = rig.clip_id("run").unwrap();
    let plain = RenderSettings::cell(256, 256);
    let mut with = plain;
    with.overlays.line_of_action = true;
    let a = ClipRenderer::new(&rig, id, &SolveOptions::default(), &plain).unwrap();
    let b = ClipRenderer::new(&rig, id, &SolveOptions::default(), &with).unwrap();
    let frame = 6;
    let (pa, pb) = (a.frame_pixmap(frame).unwrap(), b.frame_pixmap(frame).unwrap());
    let pose = anim::sample(&rig, Some(id), frame as f32);
    let line = toonbend::line_of_action::line_of_action(&rig, &pose).unwrap();
    let t = b.transform(frame);
    let curve: Vec<Vec2> = line.polyline(64).into_iter().map(|p| to_pixels(t, p)).collect();
    let half_width = a.character_size() / 45.0 * a.scale() / 2.0;
    for p in differing(&pa, &pb) {
        let d = toonbend::geom::distance_to_polyline(p, &curve);
        assert!(d < half_width + 2.0, "pixel {p} changed {d} px from the line");
    }
    // Along the curve the stroke tints the frame blue.
    let mut tinted = 0;
    for i in 1..16 {
        let p = to_pixels(t, line.point(i as f32 / 16.0));
        let (x, y) = (p.x.round() as u32, p.y.round() as u32);
        let (before, after) = (pa.pixel(x, y).unwrap(), pb.pixel(x, y).unwrap());
        let blue_shift = |c: tiny_skia::PremultipliedColorU8| i32::from(c.blue()) - i32::from(c.red());
        tinted += usize::from(blue_shift(after) > blue_shift(before) + 20);
    }
    assert!(tinted >= 14, "{tinted} of 15 points along the line are tinted");
}
