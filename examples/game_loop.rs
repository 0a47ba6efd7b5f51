//! A game loop driving a `RealtimeBender`: a clip sampled at a jittered time step, the bends
//! of the limbs printed per tick.
//!
//! Run with `cargo run --example game_loop [RIG.json]` (default: the built-in walker). Needs no
//! feature: the bender is part of the lean library.

use toonbend::{Pose, RealtimeBender, RealtimeOptions, Rig, sample_into};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = match std::env::args().nth(1) {
        Some(path) => std::fs::read_to_string(path)?,
        None => include_str!("walk_cycle/walker.json").to_string(),
    };
    let rig = Rig::from_json(&text)?;
    let clip = rig.default_clip();
    let mut bender = RealtimeBender::new(&rig, RealtimeOptions::default());
    let names: Vec<&str> = bender.bones().iter().map(|&b| rig.bone(b).name()).collect();
    println!(
        "tick  dt_ms  {}",
        names.iter().map(|n| format!("{n:>12}")).collect::<String>()
    );

    let (mut pose, mut time, mut seed) = (Pose::default(), 0.0f32, 12345u32);
    for tick in 0..48 {
        // Frame times of 60 Hz with +-50% jitter, from a small deterministic generator.
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        let dt = (0.5 + (seed >> 8) as f32 / (1u32 << 24) as f32) / 60.0;
        time += dt;
        sample_into(&rig, clip, time * rig.fps(), &mut pose);
        let bends = bender.update(&pose, dt);
        let cells: String = bends
            .iter()
            .map(|c| format!("{:>11.2}°", c.bend.to_degrees()))
            .collect();
        println!("{tick:>4}  {:>5.2}  {cells}", dt * 1000.0);
    }
    Ok(())
}
