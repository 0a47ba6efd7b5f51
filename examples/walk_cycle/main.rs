//! The paper's Figure 3, the same walk straight and bent, through the library's API.
//!
//! ```sh
//! cargo run --release --example walk_cycle            # writes walk_cycle.png
//! cargo run --release --example walk_cycle -- out.png
//! ```

use toonbend::encode::{PngCompression, encode_png};
use toonbend::figure::{SheetStyle, comparison_sheet};
use toonbend::{Rig, SolveOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "walk_cycle.png".into());
    if std::path::Path::new(&out).exists() {
        return Err(format!("{out} exists; name another file").into());
    }
    // The built-in character, carried in the binary.
    let rig = Rig::from_json(include_str!("walker.json"))?;
    let walk = rig.clip_id("walk").ok_or("the walker has no walk clip")?;
    // Ten frames of one cycle: the straight row above the bent row, 1600 px wide.
    let sheet = comparison_sheet(&rig, walk, &SolveOptions::default(), 10, &SheetStyle::default())?;
    std::fs::write(&out, encode_png(&sheet, PngCompression::Default)?)?;
    println!("wrote {out}");
    Ok(())
}
