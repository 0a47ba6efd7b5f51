//! `toonbend preview` end to end in Debian's Chromium, headless, driven by playwright-core
//! (`tests/players/preview_page.mjs`): no console errors; plays; scrubs to frame 8; b-max to
//! 30 gives on the bent canvas the pixels `toonbend still --frame 8 --b-max 30` writes, and
//! a new bend plot; an edit of the rig file reloads the page and a broken one shows the
//! loader's error. Prints the time from each change to its bent frame on the canvas.
//!
//! Needs node, `npm ci` in `tests/players/` and Debian's chromium, so it is `#[ignore]`d: a
//! plain `cargo test` counts it as skipped, and `.ci/run` runs it with `--ignored`, where a
//! missing program is a failure.

use std::path::Path;
use std::process::Command;

use serde_json::Value;

use crate::golden::{CHANNEL_THRESHOLD, MAX_DIFFERING};
use crate::preview_api::{Server, still, walker_copy};
use crate::support::{compare_images, root};

/// Why the browser cannot run here, if it cannot.
fn missing() -> Option<String> {
    let chromium = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into());
    if !Path::new(&chromium).exists() {
        return Some(format!("no Chromium at {chromium}"));
    }
    if !root().join("tests/players/node_modules/playwright-core").is_dir() {
        return Some("tests/players/node_modules (run npm ci there)".into());
    }
    if Command::new("node").arg("--version").output().is_err() {
        return Some("node".into());
    }
    None
}

#[test]
#[ignore = "needs Chromium and playwright-core; .ci/run installs them and runs it"]
fn the_page_plays_tunes_reloads_and_shows_a_broken_rig() {
    if let Some(why) = missing() {
        panic!("the preview's browser test cannot run here: missing {why}; .ci/run installs it");
    }
    let (dir, rig) = walker_copy("preview-browser");
    // Drawn before the page edits the rig.
    let expected = dir.join("still_8.png");
    still(&rig, 8, &["--b-max", "30"], &expected);
    let server = Server::start(&rig, &[]);
    let o = Command::new("node")
        .arg(root().join("tests/players/preview_page.mjs"))
        .arg(&server.url)
        .arg(&rig)
        .arg(&dir)
        .output()
        .expect("node runs");
    assert!(
        o.status.success(),
        "the page failed:\n{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    let report: Value = serde_json::from_slice(o.stdout.trim_ascii()).unwrap_or_else(|e| {
        panic!("{e}: {}", String::from_utf8_lossy(&o.stdout));
    });
    eprintln!(
        "preview: change to bent frame on the canvas (walk, 512x512, {} build): median {} ms over {}",
        if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        },
        report["median_ms"],
        report["latencies_ms"]
    );
    let load = |p: &Path| {
        image::open(p)
            .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
            .to_rgba8()
    };
    if let Err(e) = compare_images(
        "preview_bent_8_b_max_30",
        &load(&expected),
        &load(&dir.join("bent_8.png")),
        CHANNEL_THRESHOLD,
        MAX_DIFFERING,
    ) {
        panic!("{e}");
    }
}
