//! The C test program, `tests/c/walker_test.c`, compiled with the system C compiler against the
//! static library and run on the walker. It compares its bends, poses, deformed points and
//! pixels bit for bit with the Rust API's (written by `toonbend_embed::reference` just before)
//! and checks every error path; it exits 0 only when all pass.
//!
//! With `TOONBEND_VALGRIND=1` it runs under `valgrind --leak-check=full --error-exitcode=1`:
//! no leak, no invalid read or write.

#![cfg(feature = "render")]

use std::path::{Path, PathBuf};
use std::process::Command;

fn run(command: &mut Command) -> std::process::Output {
    let output = command
        .output()
        .unwrap_or_else(|e| panic!("cannot run {command:?}: {e}"));
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    assert!(
        output.status.success(),
        "{command:?} failed ({}):\n{}\n{}",
        output.status,
        text(&output.stdout),
        text(&output.stderr)
    );
    output
}

/// The profile directory this test runs from (`target/debug`), and its target directory.
fn profile_dir() -> (PathBuf, PathBuf) {
    let exe = std::env::current_exe().unwrap();
    let profile = exe.parent().and_then(Path::parent).unwrap().to_path_buf();
    let target = profile.parent().unwrap().to_path_buf();
    (profile, target)
}

#[test]
fn the_c_program_gives_the_rust_apis_bends_and_pixels_and_error_codes() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let walker = root.join("examples/walk_cycle/walker.json");
    let (profile, target) = profile_dir();
    let scratch = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("c-abi");
    let reference = scratch.join("reference");
    toonbend_embed::reference::write(&walker, &reference).unwrap();

    // `cargo test` builds the library as an rlib only: build the static library as well
    // (with the root package, so that toonbend's features are the workspace build's).
    let mut build = Command::new(env!("CARGO"));
    build
        .current_dir(&root)
        .args([
            "build",
            "--lib",
            "-p",
            "toonbend",
            "-p",
            "toonbend-c",
            "--target-dir",
        ])
        .arg(&target);
    if profile.ends_with("release") {
        build.arg("--release");
    }
    run(&mut build);

    let program = scratch.join("walker_test");
    run(
        Command::new(std::env::var_os("CC").unwrap_or_else(|| "cc".into()))
            .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-g", "-I"])
            .arg(root.join("bindings/c/include"))
            .arg(root.join("tests/c/walker_test.c"))
            .arg(profile.join("libtoonbend_c.a"))
            .args(["-lpthread", "-ldl", "-lm", "-o"])
            .arg(&program),
    );

    let valgrind = std::env::var_os("TOONBEND_VALGRIND").is_some_and(|v| v != "0");
    let mut test = if valgrind {
        let mut c = Command::new("valgrind");
        c.args(["--leak-check=full", "--error-exitcode=1", "--quiet"])
            .arg(&program);
        c
    } else {
        Command::new(&program)
    };
    let output = run(test.arg(&walker).arg(&reference));
    let stdout = String::from_utf8_lossy(&output.stdout);
    println!("{stdout}{}", String::from_utf8_lossy(&output.stderr));
    assert!(
        stdout.contains(" passed, 0 failed"),
        "the program reports its checks: {stdout}"
    );
}
