//! A rig's strokes flattened and deformed for a frame, with the geometry's work budget on
//! (the loader's `max_art_reach`): a chain of bones that bend, art made of lines, curves and
//! arcs with coordinates at their extremes, a pose and a tolerance from the fuzz bytes. A rig
//! the loader takes must deform to finite points, and a bounded number of them.

#![no_main]

use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use serde_json::json;
use toonbend::geom::PreparedRig;
use toonbend::{ClipBends, Rig, SolveOptions};

/// Numbers at the edges of what a file may hold, and ordinary ones.
const COORDS: &[f64] = &[0.0, 1e-30, -1e-30, 0.5, 1.0, -3.0, 36.0, 100.0, 1e3, -1e4, 1e6, -1e6];
const LENGTHS: &[f64] = &[1e-30, 1e-3, 1.0, 36.0, 1e3, 1e6];
const ANGLES: &[f64] = &[0.0, 1.0, -45.0, 90.0, 179.9, -180.0, 340.0, 1e6];
const TOLERANCES: &[f32] = &[1e-6, 1e-3, 0.1, 1.0, 100.0, 0.0, -1.0, f32::NAN];

/// Most points one frame may come to: art within max_art_reach of its bones flattens to a
/// few thousand points a segment at most.
const MOST_POINTS: usize = 4_000_000;

fn pick<T: Copy>(u: &mut Unstructured<'_>, from: &[T]) -> Result<T> {
    Ok(*u.choose(from)?)
}

fn path(u: &mut Unstructured<'_>) -> Result<String> {
    let mut d = format!("M{},{}", pick(u, COORDS)?, pick(u, COORDS)?);
    for _ in 0..u.int_in_range(1..=12)? {
        let p = |u: &mut Unstructured<'_>| -> Result<String> {
            Ok(format!("{},{}", pick(u, COORDS)?, pick(u, COORDS)?))
        };
        let seg = match u.int_in_range(0..=4)? {
            0 => format!(" L{}", p(u)?),
            1 => format!(" Q{} {}", p(u)?, p(u)?),
            2 => format!(" C{} {} {}", p(u)?, p(u)?, p(u)?),
            3 => {
                let (rx, ry) = (pick(u, COORDS)?, pick(u, COORDS)?);
                let (large, sweep) = (u.arbitrary::<bool>()? as u8, u.arbitrary::<bool>()? as u8);
                format!(" A{rx},{ry} {} {large} {sweep} {}", pick(u, ANGLES)?, p(u)?)
            }
            _ => " Z".to_string(),
        };
        d.push_str(&seg);
    }
    Ok(d)
}

fn rig(u: &mut Unstructured<'_>) -> Result<String> {
    let n = u.int_in_range(1..=4usize)?;
    let mut bones = vec![json!({"name": "root", "length": 1})];
    let mut timelines = serde_json::Map::new();
    for i in 0..n {
        let length = pick(u, LENGTHS)?;
        let parent = if i == 0 { "root".to_string() } else { format!("b{}", i - 1) };
        let x = if i == 0 { 0.0 } else { bones[i]["length"].as_f64().unwrap_or(1.0) };
        bones.push(json!({
            "name": format!("b{i}"), "parent": parent, "x": x, "length": length,
            "rotation": pick(u, ANGLES)?, "bend": {"front": 1},
        }));
        timelines.insert(
            format!("b{i}"),
            json!({"rotate": [{"frame": 0, "value": 0}, {"frame": 2, "value": pick(u, ANGLES)?}]}),
        );
    }
    let mut strokes = Vec::new();
    for s in 0..u.int_in_range(1..=3usize)? {
        let first = u.int_in_range(0..=n - 1)?;
        let last = u.int_in_range(first..=n - 1)?;
        let chain: Vec<String> = (first..=last).map(|i| format!("b{i}")).collect();
        let kind = pick(u, &["limb", "shape", "line"])?;
        strokes.push(json!({
            "name": format!("s{s}"), "bones": chain, "kind": kind, "path": path(u)?,
            "width": [pick(u, LENGTHS)?, pick(u, LENGTHS)?], "fill": "#808080", "ink": "#000000",
            "ink_width": pick(u, &[0.0, 1.0, 1e3])?,
        }));
    }
    Ok(json!({
        "format": "toonbend/1", "fps": 24, "bones": bones, "strokes": strokes,
        "clips": {"c": {"frames": 4, "loop": u.arbitrary::<bool>()?, "timelines": timelines}},
    })
    .to_string())
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let (Ok(text), Ok(tolerance), Ok(frame)) = (rig(&mut u), pick(&mut u, TOLERANCES), u.int_in_range(0..=3usize))
    else {
        return;
    };
    // `TOONBEND_FUZZ_SHOW=1` prints the rig, to turn an artifact into a regression test.
    if std::env::var_os("TOONBEND_FUZZ_SHOW").is_some() {
        eprintln!("rig: {text}\ntolerance: {tolerance}, frame: {frame}");
    }
    // The default limits, the work budget (max_art_reach) among them, as the CLI loads with.
    let Ok(rig) = Rig::from_json_with_limits(&text, &toonbend_fuzz::limits()) else {
        return;
    };
    let clip = rig.default_clip().expect("the rig has a clip");
    let bends = ClipBends::try_solve(&rig, clip, &SolveOptions::default()).expect("a tiny solve");
    let pose = toonbend::sample(&rig, Some(clip), frame as f32);
    let deformers = bends.deformers(&rig, &pose, frame);
    let drawn = PreparedRig::new(&rig).deform(&deformers, tolerance);
    let mut points = 0;
    for s in drawn.strokes() {
        for lines in [&s.centreline, &s.body, &s.ink_body] {
            points += lines.points().len();
            assert!(lines.points().iter().all(|p| p.is_finite()), "{text}");
        }
    }
    assert!(points <= MOST_POINTS, "{points} points for {text}");
});
