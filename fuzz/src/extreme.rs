//! A rig description built from fuzz bytes: always of valid shape and within the loader's
//! ranges, with the numbers pushed to their extremes (tiny and huge lengths, huge fps,
//! hinge limits next to 180 degrees, frames without motion, Bezier curves at their corners).

use arbitrary::{Arbitrary, Result, Unstructured};
use serde_json::{Value, json};

/// Picks one of `table`, or (for the last choice) a value from the fuzz bytes in `lo..=hi`.
fn pick(u: &mut Unstructured<'_>, table: &[f32], lo: f32, hi: f32) -> Result<f32> {
    let i = u.choose_index(table.len() + 1)?;
    Ok(match table.get(i) {
        Some(&v) => v,
        None => {
            let raw = f32::from_bits(u.arbitrary::<u32>()?);
            if raw.is_finite() { raw.clamp(lo, hi) } else { lo }
        }
    })
}

const LENGTHS: &[f32] = &[1e-30, 1e-6, 1e-3, 1.0, 40.0, 1e3, 1e6];
const COORDS: &[f32] = &[0.0, -0.0, 1e-30, -1e-6, 1.0, -40.0, 1e3, 1e6, -1e6];
const ANGLES: &[f32] = &[0.0, 90.0, -90.0, 179.9999, 180.0, 360.0, 1e6, -1e6];
const FPS: &[f32] = &[1e-30, 1e-3, 1.0, 24.0, 999.99, 1000.0];
const HINGES: &[f32] = &[1e-6, 90.0, 179.0, 179.999, 180.0, 180.001, 360.0];
const SPEEDS: &[f32] = &[1e-30, 1e-6, 1.0, 300.0, 1e9, 3e38];
const STRETCH: &[f32] = &[1e-38, 1e-6, 0.5, 1.0, 1000.0];
const CURVES: &[[f32; 4]] = &[
    [0.0, 0.0, 0.0, 0.0],
    [1.0, 1.0, 1.0, 1.0],
    [0.0, -100.0, 1.0, 100.0],
    [1.0, 100.0, 0.0, -100.0],
    [0.5, 1e-30, 0.5, -1e-30],
    [0.0, 100.0, 0.0, 100.0],
];

/// One rig, as its file.
#[derive(Debug)]
pub struct ExtremeRig(pub Value);

impl<'a> Arbitrary<'a> for ExtremeRig {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let n_bones = u.int_in_range(1..=8usize)?;
        let mut bones = Vec::new();
        let mut bendable = Vec::new();
        let mut parents: Vec<Option<usize>> = Vec::new();
        let mut lengths: Vec<f64> = Vec::new();
        for i in 0..n_bones {
            let parent = if i == 0 { None } else { Some(u.choose_index(i)?) };
            let bends = i > 0 && u.arbitrary::<bool>()?;
            let mut bone = json!({
                "name": format!("b{i}"),
                "length": pick(u, LENGTHS, 1e-30, 1e6)?,
                "x": pick(u, COORDS, -1e6, 1e6)?,
                "y": pick(u, COORDS, -1e6, 1e6)?,
                "rotation": pick(u, ANGLES, -1e6, 1e6)?,
            });
            if let Some(p) = parent {
                bone["parent"] = json!(format!("b{p}"));
            }
            lengths.push(bone["length"].as_f64().unwrap_or(1.0));
            if bends {
                let mut bend = json!({
                    "front": if u.arbitrary::<bool>()? { 1 } else { -1 },
                    "child_bias": if u.arbitrary::<bool>()? { 1 } else { -1 },
                    "b_max_deg": pick(u, &[0.0, 40.0, 179.999, 180.0], 0.0, 180.0)?,
                    "alpha_deg": pick(u, &[0.0, 30.0, 180.0], 0.0, 180.0)?,
                    "v_max": pick(u, SPEEDS, 1e-30, 3e38)?,
                });
                if parent.is_some_and(|p| bendable.contains(&p)) && u.arbitrary::<bool>()? {
                    bend["hinge_limit_deg"] = json!(pick(u, HINGES, 1e-6, 360.0)?);
                }
                bones.push((bone, Some(bend)));
                bendable.push(i);
            } else {
                bones.push((bone, None));
            }
            parents.push(parent);
        }
        // A bend child is a child of its bone.
        for (i, (_, bend)) in bones.iter_mut().enumerate() {
            if let Some(bend) = bend
                && let Some(c) = (0..n_bones).find(|&c| parents[c] == Some(i))
                && u.arbitrary::<bool>()?
            {
                bend["child"] = json!(format!("b{c}"));
            }
        }
        let bones: Vec<Value> = bones
            .into_iter()
            .map(|(mut b, bend)| {
                if let Some(bend) = bend {
                    b["bend"] = bend;
                }
                b
            })
            .collect();

        let mut clips = serde_json::Map::new();
        for c in 0..u.int_in_range(1..=2usize)? {
            let frames = u.int_in_range(1..=240u32)?;
            let mut timelines = serde_json::Map::new();
            let mut overrides = serde_json::Map::new();
            for i in 0..n_bones {
                if u.arbitrary::<bool>()? {
                    let mut t = serde_json::Map::new();
                    t.insert(
                        "rotate".into(),
                        keys(u, frames, |u| pick(u, ANGLES, -1e6, 1e6).map(|v| json!(v)))?,
                    );
                    if u.arbitrary::<bool>()? {
                        t.insert(
                            "translate".into(),
                            keys(u, frames, |u| {
                                Ok(json!([pick(u, COORDS, -1e6, 1e6)?, pick(u, COORDS, -1e6, 1e6)?]))
                            })?,
                        );
                    }
                    if u.arbitrary::<bool>()? {
                        t.insert(
                            "stretch".into(),
                            keys(u, frames, |u| pick(u, STRETCH, 1e-38, 1000.0).map(|v| json!(v)))?,
                        );
                    }
                    timelines.insert(format!("b{i}"), Value::Object(t));
                }
                if bendable.contains(&i) && u.ratio(1, 4)? {
                    let deg = |u: &mut Unstructured<'_>| {
                        pick(u, &[-340.0, 0.0, 340.0], -340.0, 340.0).map(|v| json!(v))
                    };
                    overrides.insert(
                        format!("b{i}"),
                        json!({
                            "add": keys(u, frames, deg)?,
                            "scale": keys(u, frames, |u| pick(u, &[-100.0, 0.0, 100.0], -100.0, 100.0).map(|v| json!(v)))?,
                            "replace": keys(u, frames, deg)?,
                        }),
                    );
                }
            }
            clips.insert(
                format!("c{c}"),
                json!({
                    "frames": frames,
                    "loop": u.arbitrary::<bool>()?,
                    "timelines": timelines,
                    "overrides": overrides,
                }),
            );
        }
        let smoothing = *u.choose(&["none", "paper", "gaussian", "spring"])?;
        let space = *u.choose(&["world", "root"])?;
        // Art at the extremes of its range: ±1e6 on a bone that does not bend, and on one that
        // does as far as max_art_reach lets it (32 bone lengths, width included).
        let strokes: Vec<Value> = (0..n_bones)
            .filter(|_| u.arbitrary::<bool>().unwrap_or(false))
            .map(|i| {
                let far = if bendable.contains(&i) {
                    let length = lengths[i];
                    // Within the reach with the width's half and a rounding's room.
                    (16.0 * length).min(1e6)
                } else {
                    1e6
                };
                json!({
                    "name": format!("s{i}"),
                    "bones": [format!("b{i}")],
                    "kind": "limb",
                    "path": format!("M0,0 L{far:e},{:e} C0,0 1e-30,1e-30 {:e},{far:e}", -far, -far),
                    "width": [1e-30, far],
                })
            })
            .collect();
        Ok(ExtremeRig(json!({
            "format": "toonbend/1",
            "fps": pick(u, FPS, 1e-30, 1000.0)?,
            "bend": {
                "b_max_deg": pick(u, &[0.0, 40.0, 180.0], 0.0, 180.0)?,
                "v_max": pick(u, SPEEDS, 1e-30, 3e38)?,
                "alpha_deg": pick(u, &[0.0, 30.0, 180.0], 0.0, 180.0)?,
                "smoothing": smoothing,
                "motion_space": space,
                "hinge_tolerance_deg": pick(u, &[0.0, 1.0, 90.0], 0.0, 90.0)?,
            },
            "bones": bones,
            "strokes": strokes,
            "clips": clips,
        })))
    }
}

/// Up to 6 keys in increasing frame order within `0..=frames`, some repeating their value
/// (frames without motion), each with a curve.
fn keys(
    u: &mut Unstructured<'_>,
    frames: u32,
    mut value: impl FnMut(&mut Unstructured<'_>) -> Result<Value>,
) -> Result<Value> {
    let n = u.int_in_range(0..=6usize)?;
    let mut out = Vec::new();
    let mut frame = 0.0f32;
    let mut last: Option<Value> = None;
    for _ in 0..n {
        let v = match &last {
            Some(l) if u.arbitrary::<bool>()? => l.clone(),
            _ => value(u)?,
        };
        let curve = match u.choose_index(3)? {
            0 => json!("linear"),
            1 => json!("stepped"),
            _ => json!(*u.choose(CURVES)?),
        };
        out.push(json!({ "frame": frame, "value": v.clone(), "curve": curve }));
        last = Some(v);
        // The next frame: a whole step or a tiny one, never past the clip.
        let step = if u.arbitrary::<bool>()? { 1.0 } else { 1e-3 };
        frame += step * f32::from(u.int_in_range(1..=60u8)?);
        if frame > frames as f32 {
            break;
        }
    }
    Ok(Value::Array(out))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bytes from a fixed xorshift, so the test sees the same rigs every run.
    fn bytes(seed: u64, n: usize) -> Vec<u8> {
        let mut x = seed | 1;
        (0..n)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                x as u8
            })
            .collect()
    }

    #[test]
    fn generated_rigs_load_and_vary() {
        let (mut bones, mut frames, mut bendable) = (0, 0, 0);
        for seed in 0..200u64 {
            let data = bytes(seed, 512);
            let spec = ExtremeRig::arbitrary(&mut Unstructured::new(&data)).unwrap();
            let text = spec.0.to_string();
            let rig = toonbend::Rig::from_json_with_limits(&text, &crate::limits())
                .unwrap_or_else(|e| panic!("{e}\n{text}"));
            bones += rig.bones().len();
            bendable += rig.bendable_bones().count();
            frames += rig.clips().iter().map(|c| c.frames() as usize).sum::<usize>();
            crate::exercise(&rig);
        }
        // Not all trivial: many bones, some bending, clips of some length.
        assert!(
            bones > 400 && bendable > 100 && frames > 4000,
            "{bones} {bendable} {frames}"
        );
        println!("200 rigs: {bones} bones, {bendable} bendable, {frames} frames");
    }
}
