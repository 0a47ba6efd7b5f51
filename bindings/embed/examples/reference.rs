//! Writes the walker scenario of `toonbend_embed::reference`, run through the library's own
//! API, for the Python tests to compare with.
//!
//! `cargo run -p toonbend-embed --example reference -- [RIG.json] [DIR]` (default: the walker
//! and `target/toonbend-reference`).

use std::path::PathBuf;

fn main() -> std::io::Result<()> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut args = std::env::args_os().skip(1);
    let rig = args
        .next()
        .map_or_else(|| root.join("examples/walk_cycle/walker.json"), PathBuf::from);
    let dir = args
        .next()
        .map_or_else(|| root.join("target/toonbend-reference"), PathBuf::from);
    toonbend_embed::reference::write(&rig, &dir)?;
    println!("{}", dir.display());
    Ok(())
}
