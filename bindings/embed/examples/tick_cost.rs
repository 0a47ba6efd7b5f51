//! The Rust cost of one real-time tick on the walker (`RealtimeBender::update` with a pose
//! sampled beforehand, as `toonbend bench` times it), in nanoseconds: what
//! `bindings/python/bench_tick.py` compares the Python call with.
//!
//! `cargo run --release -p toonbend-embed --example tick_cost`

use std::time::Duration;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/walk_cycle/walker.json"
    );
    let rig = toonbend::Rig::from_json(&std::fs::read_to_string(path)?)?;
    let clip = rig.clip_id("walk").ok_or("the walker has a walk")?;
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let timing = toonbend::bench::time_realtime(&rig, clip, Duration::from_millis(200));
        best = best.min(timing.ns_per_tick);
    }
    println!("{best:.1}");
    Ok(())
}
