//! The pops table of the README: per clip and per limb, the paper's rule beside the default
//! (steady) smoothing, whole-clip; then per clip the default with `--causal` and in a
//! `RealtimeBender` at a jittered 60 Hz.
//!
//! ```sh
//! scripts/pops_table.sh            # imports the CMU walk from $TOONBEND_MOCAP_DIR, then runs:
//! cargo run --release --example pops_table -- [CMU.json]
//! ```
//!
//! A pop (see `toonbend::pops`): a step where the drawn bend changes sign with 10 degrees or
//! more on both sides, or changes faster than 30 degrees per 1/24 s; a looping clip counts its
//! wrap. "Kept" is the mean |bend| over the limbs as a share of the paper's rule's.

use toonbend::pops;
use toonbend::realtime::{JitteredTicks, play};
use toonbend::{ClipBends, RealtimeBender, RealtimeOptions, Rig, Smoothing, SolveOptions};

/// Per limb: pops, mean |bend| and largest change in a frame, in degrees.
struct Limb {
    name: String,
    pops: usize,
    mean: f32,
    jump: f32,
}

fn limbs(rig: &Rig, clip: &str, options: &SolveOptions) -> Vec<Limb> {
    let id = rig.clip_id(clip).expect("the clip");
    let looping = rig.clip(id).looping();
    let bends = ClipBends::solve(rig, id, options);
    bends
        .bones()
        .iter()
        .map(|&b| {
            let s = bends.series(b);
            Limb {
                name: rig.bone(b).name().to_string(),
                pops: pops::count_pops(&s, looping, rig.fps()),
                mean: (s.iter().map(|x| x.abs()).sum::<f32>() / s.len() as f32).to_degrees(),
                jump: pops::steps(&s, looping)
                    .map(|(a, b)| (b - a).abs())
                    .fold(0.0, f32::max)
                    .to_degrees(),
            }
        })
        .collect()
}

/// Pops and the mean |bend| (degrees) over the limbs of a `RealtimeBender` fed the clip at
/// 60 Hz give or take half a tick (three cycles of a loop, the clip once otherwise).
fn realtime(rig: &Rig, clip: &str) -> (usize, f32) {
    let id = rig.clip_id(clip).expect("the clip");
    let mut bender = RealtimeBender::new(rig, RealtimeOptions::default());
    let cycles = if rig.clip(id).looping() { 3.0 } else { 1.0 };
    let seconds = cycles * rig.clip(id).frames() as f32 / rig.fps();
    let played = play(&mut bender, rig, id, seconds, JitteredTicks::new(60.0, 7));
    (played.pops(), played.mean_abs.to_degrees())
}

fn mean(limbs: &[Limb]) -> f32 {
    limbs.iter().map(|l| l.mean).sum::<f32>() / limbs.len() as f32
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let walker = Rig::from_json(include_str!("walk_cycle/walker.json"))?;
    let quadruped = Rig::from_json(include_str!("quadruped/quadruped.json"))?;
    let mut clips: Vec<(String, Rig, String)> = vec![
        ("walker walk".into(), walker.clone(), "walk".into()),
        ("walker run".into(), walker.clone(), "run".into()),
        ("walker throw".into(), walker, "throw".into()),
        ("quadruped trot".into(), quadruped, "trot".into()),
    ];
    if let Some(path) = std::env::args().nth(1) {
        let cmu = Rig::from_json(&std::fs::read_to_string(&path)?)?;
        let clip = cmu.clip(cmu.default_clip().ok_or("no clip")?).name().to_string();
        clips.push(("CMU 07_01 walk".into(), cmu, clip));
    }
    let paper = SolveOptions {
        smoothing: Some(Smoothing::Paper),
        ..SolveOptions::default()
    };
    let steady = SolveOptions::default();
    let causal = |s: &SolveOptions| SolveOptions { causal: true, ..*s };

    println!(
        "| clip | limb | pops, paper | pops, default | mean \\|bend\\|, paper | mean \\|bend\\|, default | largest change, paper | largest change, default |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|---:|");
    for (name, rig, clip) in &clips {
        for (p, s) in limbs(rig, clip, &paper).iter().zip(limbs(rig, clip, &steady)) {
            println!(
                "| {name} | {} | {} | {} | {:.1}° | {:.1}° | {:.1}° | {:.1}° |",
                p.name, p.pops, s.pops, p.mean, s.mean, p.jump, s.jump
            );
        }
    }
    println!();
    println!(
        "| clip | pops, paper | pops, default | `--causal` | real time | kept: default | `--causal` | real time | largest change, default |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (name, rig, clip) in &clips {
        let (p, s, c) = (
            limbs(rig, clip, &paper),
            limbs(rig, clip, &steady),
            limbs(rig, clip, &causal(&steady)),
        );
        let (rt_pops, rt_mean) = realtime(rig, clip);
        let count = |l: &[Limb]| l.iter().map(|x| x.pops).sum::<usize>();
        let jump = s.iter().map(|l| l.jump).fold(0.0, f32::max);
        let kept = |m: f32| 100.0 * m / mean(&p);
        // The real-time run covers three cycles of a loop: its pops are given per cycle.
        let cycles = if rig.clip(rig.clip_id(clip).unwrap()).looping() {
            3
        } else {
            1
        };
        println!(
            "| {name} | {} | {} | {} | {} | {:.0}% | {:.0}% | {:.0}% | {:.1}° |",
            count(&p),
            count(&s),
            count(&c),
            rt_pops.div_ceil(cycles),
            kept(mean(&s)),
            kept(mean(&c)),
            kept(rt_mean),
            jump
        );
    }
    Ok(())
}
