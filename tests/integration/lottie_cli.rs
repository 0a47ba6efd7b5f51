//! `toonbend export --format lottie` run as a user would, and its files played by two Lottie
//! players outside Rust: rlottie (the rlottie-python wheel) and lottie-web in Chromium, each
//! frame against `toonbend still` at the same size, and the file checked against the Lottie
//! specification's JSON schema.
//!
//! The players come from `.ci/run` (a venv with rlottie-python, lottie-specs and jsonschema,
//! `npm ci` in `tests/players/`, Debian's chromium). The players' test is `#[ignore]`d, so a
//! plain `cargo test` counts it as skipped; `.ci/run` runs it with `--include-ignored`, and
//! there a missing player is a failure.
//! `TOONBEND_PYTHON` names the Python with the wheels (default `python3`).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::support::{compare_images, root, scratch, toonbend};

fn run_ok(args: &[&str]) {
    let o = toonbend(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// `toonbend export builtin:walker --clip CLIP --format lottie -o OUT` with `extra` flags.
fn export_lottie(clip: &str, out: &Path, extra: &[&str]) {
    let out = out.display().to_string();
    let args = [
        "export",
        "builtin:walker",
        "--clip",
        clip,
        "--format",
        "lottie",
        "-o",
        &out,
    ];
    run_ok(&[&args[..], extra].concat());
}

fn refused(args: &[&str], says: &str) {
    let o = toonbend(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(err.contains(says), "{args:?}: {err}");
}

#[test]
fn lottie_and_dotlottie_files_are_written_whole() {
    let dir = scratch("lottie-files");
    let json = dir.join("walk.json");
    let zipped = dir.join("walk.lottie");
    export_lottie("walk", &json, &["--size", "128x128"]);
    export_lottie("walk", &zipped, &["--size", "128x128"]);
    let text = std::fs::read(&json).unwrap();
    let doc: serde_json::Value = serde_json::from_slice(&text).unwrap();
    assert_eq!((doc["w"].as_u64(), doc["op"].as_u64()), (Some(128), Some(28)));
    // The archive stores the animation's bytes as they are, beside its manifest.
    let archive = std::fs::read(&zipped).unwrap();
    assert_eq!(&archive[..4], b"PK\x03\x04");
    let at = archive
        .windows(16)
        .position(|w| w == &text[..16])
        .expect("the animation inside");
    assert_eq!(&archive[at..at + text.len()], &text[..]);
    assert!(archive.windows(13).any(|w| w == b"manifest.json"));
    // --cycles plays the walk twice over; --frames picks a range of them.
    let twice = dir.join("twice.json");
    export_lottie(
        "walk",
        &twice,
        &["--size", "128x128", "--cycles", "2", "--frames", "20..39"],
    );
    let doc: serde_json::Value = serde_json::from_slice(&std::fs::read(&twice).unwrap()).unwrap();
    assert_eq!(doc["op"].as_u64(), Some(20));
    // Nothing else in the directory: no temporary file left behind.
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["twice.json", "walk.json", "walk.lottie"]);
}

#[test]
fn lottie_refuses_what_other_outputs_refuse() {
    let dir = scratch("lottie-refusals");
    let file = dir.join("a.json");
    let f = file.display().to_string();
    let base = [
        "export",
        "builtin:walker",
        "--format",
        "lottie",
        "--size",
        "64x64",
    ];
    fn with<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
        [base, extra].concat()
    }
    refused(
        &with(&base, &["-o", &dir.join("a.png").display().to_string()]),
        ".json (Lottie) or .lottie",
    );
    refused(&with(&base, &["-o", &f, "--single-file"]), "--single-file");
    refused(&with(&base, &["-o", &f, "--compare", "--straight"]), "--straight");
    refused(&with(&base, &["-o", &f, "--tolerance", "0"]), "--tolerance");
    refused(
        &with(
            &base,
            &["-o", &f, "--clip", "walk", "--cycles", "2", "--frames", "0..56"],
        ),
        "frames 0 to 55",
    );
    refused(
        &with(&base, &["-o", &f, "--clip", "throw", "--cycles", "2"]),
        "does not loop",
    );
    let missing = dir.join("no/such/dir/a.json");
    refused(
        &with(&base, &["-o", &missing.display().to_string()]),
        "does not exist",
    );
    refused(
        &with(&base, &["-o", &dir.display().to_string()]),
        "expected a file name ending",
    );
    // A place where no file can be made: a failure (exit 1), as for every output.
    if Path::new("/proc/self").exists() {
        let o = toonbend(&with(&base, &["-o", "/proc/toonbend.json"]));
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains("cannot create"), "{err}");
    }
    // The Lottie flags belong to Lottie.
    let out = dir.join("svg").display().to_string();
    for flag in [
        ["--hold-keys"].as_slice(),
        &["--no-stage"],
        &["--compare"],
        &["--tolerance", "1"],
    ] {
        let args = [
            &["export", "builtin:walker", "--format", "svg", "--out", &out][..],
            flag,
        ]
        .concat();
        refused(&args, "only with --format lottie");
    }
    // An existing file is kept without --force, replaced with it.
    std::fs::write(&file, b"keep").unwrap();
    refused(&with(&base, &["-o", &f]), "--force");
    assert_eq!(std::fs::read(&file).unwrap(), b"keep");
    run_ok(&with(&base, &["-o", &f, "--force"]));
    assert!(std::fs::read(&file).unwrap().starts_with(b"{\"v\""));
}

/// A player's name and how to run it, or why it cannot run here.
struct Players {
    python: String,
    node_ok: Result<(), String>,
    python_ok: Result<(), String>,
}

fn players() -> Players {
    let python = std::env::var("TOONBEND_PYTHON").unwrap_or_else(|_| "python3".into());
    let python_ok = Command::new(&python)
        .args(["-c", "import rlottie_python, lottie_specs, jsonschema"])
        .output()
        .map_err(|e| e.to_string())
        .and_then(|o| {
            if o.status.success() {
                Ok(())
            } else {
                Err(String::from_utf8_lossy(&o.stderr).into_owned())
            }
        })
        .map_err(|e| format!("{python} with rlottie-python, lottie-specs and jsonschema: {e}"));
    let chromium = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into());
    let modules = root().join("tests/players/node_modules");
    let node_ok = if !Path::new(&chromium).exists() {
        Err(format!("no Chromium at {chromium}"))
    } else if !modules.join("lottie-web").is_dir() || !modules.join("playwright-core").is_dir() {
        Err("tests/players/node_modules (run npm ci there)".into())
    } else if Command::new("node").arg("--version").output().is_err() {
        Err("node".into())
    } else {
        Ok(())
    };
    Players {
        python,
        node_ok,
        python_ok,
    }
}

/// Fails, saying what is missing, when a player cannot run: the test that calls this is
/// ignored unless asked for, so asking for it means the players must be there.
fn require(what: &str, status: &Result<(), String>) {
    if let Err(why) = status {
        panic!("{what} cannot run here: missing {why}; .ci/run installs it");
    }
}

fn check(cmd: &mut Command) {
    let o = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        o.status.success(),
        "{cmd:?}:\n{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

fn load(path: &Path) -> image::RgbaImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
}

/// Each player's frames of the walk, the run and the throw against `toonbend still`.
#[test]
#[ignore = "needs rlottie-python and lottie-web in Chromium; .ci/run installs them and runs it"]
fn rlottie_and_lottie_web_play_the_frames_toonbend_draws() {
    let p = players();
    require("rlottie (rlottie-python)", &p.python_ok);
    require("lottie-web in Chromium (playwright-core)", &p.node_ok);
    let dir = scratch("lottie-players");
    let drivers = root().join("tests/players");
    let size = "512x512";
    let mut files: Vec<PathBuf> = Vec::new();
    for (clip, frames) in [
        ("walk", [0, 7, 14, 21, 27]),
        ("run", [0, 4, 8, 12, 15]),
        ("throw", [0, 8, 16, 24, 31]),
    ] {
        let file = dir.join(format!("{clip}.json"));
        export_lottie(clip, &file, &["--size", size]);
        files.push(file.clone());
        let frame_args: Vec<String> = frames.iter().map(ToString::to_string).collect();
        let mut players: Vec<(&str, PathBuf)> = Vec::new();
        {
            let out = dir.join(format!("{clip}-rlottie"));
            check(
                Command::new(&p.python)
                    .arg(drivers.join("rlottie_frames.py"))
                    .arg(&file)
                    .arg(&out)
                    .args(&frame_args),
            );
            players.push(("rlottie", out));
        }
        {
            let out = dir.join(format!("{clip}-lottie-web"));
            check(
                Command::new("node")
                    .arg(drivers.join("lottie_web_frames.mjs"))
                    .arg(&file)
                    .arg(&out)
                    .args(&frame_args),
            );
            players.push(("lottie-web", out));
        }
        for t in frames {
            let png = dir.join(format!("{clip}-{t}.png"));
            let ps = png.display().to_string();
            run_ok(&[
                "still",
                "builtin:walker",
                "--clip",
                clip,
                "--frame",
                &t.to_string(),
                "--size",
                size,
                "-o",
                &ps,
            ]);
            let expected = load(&png);
            let allowed = (expected.width() * expected.height()) as usize / 100;
            for (player, out) in &players {
                let actual = load(&out.join(format!("frame_{t}.png")));
                if let Err(e) = compare_images(
                    &format!("lottie_{player}_{clip}_{t}"),
                    &expected,
                    &actual,
                    16,
                    allowed,
                ) {
                    panic!("{player}: {e}");
                }
            }
        }
    }
    let zipped = dir.join("walk.lottie");
    export_lottie("walk", &zipped, &[]);
    files.push(zipped);
    check(
        Command::new(&p.python)
            .arg(drivers.join("validate_schema.py"))
            .args(&files),
    );
}
