//! The walk-cycle comparison through the library's API.
//!
//! Run with `cargo run --release --example walk_cycle`.

fn main() {}
