//! What toonbend writes, tried as an attacker sharing the output directory and as a careless
//! user would: planted links, special files, two runs at once, closed and full streams,
//! interrupts, long names. Each test runs the built binary. Special files are FIFOs and
//! sockets made here: no test writes to, or risks replacing, a real device.

use std::io::Read as _;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::{root, toonbend};

mod concurrent;
mod streams;
mod targets;

fn leg() -> String {
    root().join("tests/data/leg.json").display().to_string()
}

fn bvh() -> String {
    root()
        .join("tests/data/bvh/hip_knee_xyz.bvh")
        .display()
        .to_string()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Starts the binary with `args`, its output kept.
fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_toonbend"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs")
}

/// Waits for `child` and returns its exit code (None if a signal ended it) and stderr.
fn finish(mut child: Child) -> (Option<i32>, String) {
    let mut err = String::new();
    if let Some(mut e) = child.stderr.take() {
        e.read_to_string(&mut err).unwrap();
    }
    let status = child.wait().unwrap();
    (status.code(), err)
}

/// Names in `dir` (hidden ones too), sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn temp_names(dir: &Path) -> Vec<String> {
    names(dir)
        .into_iter()
        .filter(|n| n.starts_with(".toonbend-") && n.ends_with(".tmp"))
        .collect()
}

/// Waits (at most a minute) until `ready` holds, failing the test if `child` ends first.
fn wait_until(child: &mut Child, what: &str, ready: impl Fn() -> bool) {
    let start = Instant::now();
    while !ready() {
        if let Some(status) = child.try_wait().unwrap() {
            panic!("the run ended ({status}) before {what}");
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no {what} within a minute"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Sends `signal` (TERM, INT) to `child` with the shell's `kill`.
fn signal(child: &Child, signal: &str) {
    let sent = Command::new("sh")
        .args(["-c", &format!("kill -{signal} {}", child.id())])
        .status()
        .expect("sh runs");
    assert!(sent.success());
}

fn mkfifo(path: &Path) -> bool {
    let made = Command::new("mkfifo").arg(path).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("SKIPPED: mkfifo is not available, the FIFO cases are not run");
        return false;
    }
    true
}

/// A long animation, to be caught while it writes.
fn long_apng(path: &Path) -> Child {
    spawn(&[
        "render",
        "builtin:walker",
        "--apng",
        s(path),
        "--size",
        "512x512",
        "--cycles",
        "20",
        "--quiet",
    ])
}

fn leg_static() -> &'static str {
    static LEG: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    LEG.get_or_init(leg)
}
