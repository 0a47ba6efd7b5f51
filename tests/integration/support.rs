//! Helpers shared by the integration tests.

use std::path::PathBuf;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the `toonbend` binary with `args`.
#[cfg(feature = "cli")]
pub fn toonbend(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_toonbend"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// A fresh, empty directory under the target dir for one test.
#[cfg(feature = "cli")]
pub fn scratch(name: &str) -> PathBuf {
    let dir = root().join("target/cli-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
