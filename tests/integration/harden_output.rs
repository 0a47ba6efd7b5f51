//! What toonbend writes, tried as an attacker sharing the output directory and as a careless
//! user would: planted links, special files, two runs at once, closed and full streams,
//! interrupts, long names. Each test runs the built binary. Special files are FIFOs and
//! sockets made here: no test writes to, or risks replacing, a real device.

use std::io::Read as _;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::{root, scratch, toonbend};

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

#[test]
fn temp_file_link_is_not_followed() {
    let dir = scratch("harden-link");
    let victim = dir.join("victim.txt");
    std::fs::write(&victim, "KEEP").unwrap();
    // Links planted under the names an older build would pick next (its PID and serials),
    // and a link of the new form: none may be written through.
    let script = format!(
        "cd '{d}' && for i in 0 1 2 3; do ln -s '{v}' \".out.png.$$-$i.tmp\"; done && \
         ln -s '{v}' .toonbend-planted-1-AAAAAAAAAA.tmp && exec '{b}' still '{rig}' --frame 0 -o out.png --size 64x64",
        d = dir.display(),
        v = victim.display(),
        b = env!("CARGO_BIN_EXE_toonbend"),
        rig = leg(),
    );
    let o = Command::new("bash")
        .args(["-c", &script])
        .output()
        .expect("bash runs");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "KEEP");
    let out = std::fs::symlink_metadata(dir.join("out.png")).unwrap();
    assert!(out.file_type().is_file(), "out.png is a regular file, not a link");
    assert!(
        std::fs::read(dir.join("out.png"))
            .unwrap()
            .starts_with(b"\x89PNG")
    );
    // The planted links are left as they are; no temporary file of this run is left.
    let left: Vec<String> = names(&dir).into_iter().filter(|n| n.ends_with(".tmp")).collect();
    assert_eq!(left.len(), 5, "{left:?}");
    for n in &left {
        assert!(
            std::fs::symlink_metadata(dir.join(n))
                .unwrap()
                .file_type()
                .is_symlink(),
            "{n}"
        );
    }
}

#[test]
fn temp_name_is_random_short_and_recognisable() {
    let dir = scratch("harden-temp-name");
    let apng = dir.join("walk.png");
    let mut child = long_apng(&apng);
    wait_until(&mut child, "a temporary file", || !temp_names(&dir).is_empty());
    let name = temp_names(&dir)[0].clone();
    signal(&child, "TERM");
    finish(child);
    // .toonbend-HOST-PID-RANDOM.tmp: nothing of the output's own name, a fixed short length.
    assert!(!name.contains("walk"), "{name}");
    assert!(name.len() <= 70, "{name}");
    let inner = name
        .strip_prefix(".toonbend-")
        .unwrap()
        .strip_suffix(".tmp")
        .unwrap();
    let (_, random) = inner.rsplit_once('-').unwrap();
    assert_eq!(random.len(), 10, "{name}");
    assert!(random.bytes().all(|b| b.is_ascii_alphanumeric()), "{name}");
}

#[test]
fn force_refuses_device_target() {
    let dir = scratch("harden-special");
    let fifo = dir.join("pipe.png");
    if mkfifo(&fifo) {
        let o = toonbend(&["still", &leg(), "--frame", "0", "-o", s(&fifo), "--force"]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("not a regular file"), "{}", stderr(&o));
        use std::os::unix::fs::FileTypeExt as _;
        assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    }
    let socket = dir.join("sock.png");
    let _listener = std::os::unix::net::UnixListener::bind(&socket).unwrap();
    let o = toonbend(&["still", &leg(), "--frame", "0", "-o", s(&socket), "--force"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let sub = dir.join("sub.png");
    std::fs::create_dir(&sub).unwrap();
    let o = toonbend(&["still", &leg(), "--frame", "0", "-o", s(&sub), "--force"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(sub.is_dir());
    // /dev/null only looked at: the check refuses it before anything is created.
    let o = toonbend(&[
        "still",
        &leg(),
        "--frame",
        "0",
        "-o",
        "/dev/null/x.png",
        "--force",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn force_refuses_symlink_target() {
    let dir = scratch("harden-symlink");
    let real = dir.join("real.png");
    std::fs::write(&real, "KEEP").unwrap();
    let link = dir.join("link.png");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    for force in [false, true] {
        let mut args = vec!["still", &*leg(), "--frame", "0", "-o", s(&link)]
            .into_iter()
            .map(String::from)
            .collect::<Vec<_>>();
        if force {
            args.push("--force".into());
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = toonbend(&args);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("symbolic link"), "{}", stderr(&o));
    }
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    assert_eq!(std::fs::read_to_string(&real).unwrap(), "KEEP");
}

#[test]
fn import_bvh_refuses_a_dangling_link() {
    let dir = scratch("harden-dangling");
    let link = dir.join("rig.json");
    let target = dir.join("nowhere.json");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    for extra in [None, Some("--force")] {
        let mut args = vec!["import-bvh", &*bvh(), "-o", s(&link)]
            .into_iter()
            .map(String::from)
            .collect::<Vec<_>>();
        args.extend(extra.map(String::from));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = toonbend(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains("symbolic link"), "{}", stderr(&o));
    }
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    assert!(!target.exists(), "the link was followed");
}

#[test]
fn concurrent_still_does_not_clobber() {
    let dir = scratch("harden-two-stills");
    for round in 0..3 {
        let out = dir.join(format!("same{round}.png"));
        let run = || {
            spawn(&[
                "still",
                "builtin:walker",
                "--frame",
                "3",
                "-o",
                s(&out),
                "--size",
                "768x768",
            ])
        };
        let (a, b) = (run(), run());
        let results = [finish(a), finish(b)];
        let won = results.iter().filter(|r| r.0 == Some(0)).count();
        assert_eq!(
            won, 1,
            "round {round}: exactly one run writes the file: {results:?}"
        );
        let lost = results.iter().find(|r| r.0 != Some(0)).unwrap();
        assert_eq!(lost.0, Some(2), "{lost:?}");
        assert!(
            lost.1.contains("exists") || lost.1.contains("appeared"),
            "{lost:?}"
        );
    }
}

#[test]
fn no_clobber_is_held_at_the_final_rename() {
    let dir = scratch("harden-final-rename");
    let apng = dir.join("walk.png");
    let mut child = spawn(&[
        "render",
        "builtin:walker",
        "--apng",
        s(&apng),
        "--size",
        "256x256",
        "--cycles",
        "2",
        "--quiet",
    ]);
    wait_until(&mut child, "a temporary file", || !temp_names(&dir).is_empty());
    // Another writer puts the file in place while the render works.
    std::fs::write(&apng, "THEIRS").unwrap();
    let (code, err) = finish(child);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("appeared") || err.contains("exists"), "{err}");
    assert_eq!(std::fs::read_to_string(&apng).unwrap(), "THEIRS");
    assert!(temp_names(&dir).is_empty(), "{:?}", names(&dir));
}

#[test]
fn render_dir_is_locked() {
    let dir = scratch("harden-lock");
    let frames = dir.join("shot");
    let mut first = spawn(&[
        "render",
        "builtin:walker",
        "--out",
        s(&frames),
        "--size",
        "512x512",
        "--cycles",
        "20",
        "--quiet",
    ]);
    wait_until(&mut first, "a frame being written", || {
        frames.is_dir() && !names(&frames).is_empty()
    });
    // With --force the directory's contents would not stop it: the lock does, at once.
    let second = toonbend(&[
        "render",
        &leg(),
        "--out",
        s(&frames),
        "--size",
        "64x64",
        "--force",
        "--quiet",
    ]);
    signal(&first, "TERM");
    finish(first);
    assert_eq!(second.status.code(), Some(2), "{}", stderr(&second));
    assert!(stderr(&second).contains(s(&frames)), "{}", stderr(&second));
    assert!(
        stderr(&second).contains("another toonbend run"),
        "{}",
        stderr(&second)
    );
    // The second run wrote nothing: the walker's 480 frames are named frame_0000.png and on,
    // so a leg frame (of 24) would be an image 64 pixels wide.
    for n in names(&frames).iter().filter(|n| n.ends_with(".png")) {
        let width = image::open(frames.join(n)).unwrap().width();
        assert_eq!(width, 512, "{n}");
    }
}

#[test]
fn concurrent_renders_into_one_empty_dir_do_not_mix() {
    let dir = scratch("harden-two-renders");
    let frames = dir.join("shot");
    std::fs::create_dir(&frames).unwrap();
    let run = |size: &str| spawn(&["render", &leg(), "--out", s(&frames), "--size", size, "--quiet"]);
    let (a, b) = (run("300x300"), run("200x200"));
    let results = [finish(a), finish(b)];
    assert_eq!(
        results.iter().filter(|r| r.0 == Some(0)).count(),
        1,
        "{results:?}"
    );
    assert!(results.iter().any(|r| r.0 == Some(2)), "{results:?}");
    // Every frame is of one size: the winner's.
    let sizes: std::collections::BTreeSet<u32> = names(&frames)
        .iter()
        .map(|n| image::open(frames.join(n)).unwrap().width())
        .collect();
    assert_eq!(sizes.len(), 1, "{sizes:?}");
    assert_eq!(names(&frames).len(), 24);
}

#[test]
fn shards_of_a_shot_share_the_dir_lock() {
    let dir = scratch("harden-shards");
    let frames = dir.join("shot");
    let shard = |range: &str| {
        spawn(&[
            "render",
            &leg(),
            "--out",
            s(&frames),
            "--size",
            "256x256",
            "--frames",
            range,
            "--force",
            "--quiet",
        ])
    };
    std::fs::create_dir(&frames).unwrap();
    let (a, b) = (shard("0..11"), shard("12..23"));
    for r in [finish(a), finish(b)] {
        assert_eq!(r.0, Some(0), "{r:?}");
    }
    assert_eq!(names(&frames).len(), 24);
}

#[test]
fn closed_stdout_does_not_panic() {
    let dir = scratch("harden-closed-stdout");
    let (png, gif, sweep, rig) = (
        dir.join("c.png"),
        dir.join("c.gif"),
        dir.join("s.png"),
        dir.join("r.json"),
    );
    let bvh = bvh();
    let runs: Vec<Vec<&str>> = vec![
        vec![
            "compare",
            "builtin:walker",
            "-o",
            s(&png),
            "--gif",
            s(&gif),
            "--count",
            "2",
            "--size",
            "48x60",
        ],
        vec![
            "sweep",
            "builtin:walker",
            "--frame",
            "0",
            "-o",
            s(&sweep),
            "--size",
            "48x60",
        ],
        vec!["import-bvh", &bvh, "-o", s(&rig)],
        vec!["inspect", "builtin:walker"],
        vec!["validate", "builtin:walker"],
    ];
    for args in &runs {
        let mut child = spawn(args);
        // The reader goes before the first line.
        drop(child.stdout.take());
        let (code, err) = finish(child);
        assert_eq!(code, Some(0), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    // Every file was written, the second of compare's two as well.
    for f in [&png, &gif, &sweep, &rig] {
        assert!(f.is_file(), "{}", f.display());
    }
}

#[test]
fn full_stdout_is_an_error_after_every_file() {
    let full = Path::new("/dev/full");
    if !full.exists() {
        eprintln!("SKIPPED full_stdout_is_an_error_after_every_file: no /dev/full");
        return;
    }
    let dir = scratch("harden-full-stdout");
    let (png, gif) = (dir.join("c.png"), dir.join("c.gif"));
    // /dev/full is only written to, as any program's stdout may be; it is never a target.
    let o = Command::new(env!("CARGO_BIN_EXE_toonbend"))
        .args([
            "compare",
            "builtin:walker",
            "-o",
            s(&png),
            "--gif",
            s(&gif),
            "--count",
            "2",
            "--size",
            "48x60",
        ])
        .stdout(std::fs::OpenOptions::new().write(true).open(full).unwrap())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("stdout"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
    assert!(png.is_file() && gif.is_file());
}

#[test]
fn every_output_name_is_checked_before_the_first_frame() {
    let dir = scratch("harden-names");
    // A frame's name taken by a directory, even with --force.
    let shot = dir.join("shot");
    std::fs::create_dir_all(shot.join("frame_0003.png")).unwrap();
    let o = toonbend(&[
        "render",
        &leg(),
        "--out",
        s(&shot),
        "--size",
        "64x64",
        "--force",
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("frame_0003.png"), "{}", stderr(&o));
    assert_eq!(names(&shot), ["frame_0003.png"], "nothing was drawn");
    // An animation named as a frame inside the frame directory, however the path is spelled.
    let frames = dir.join("frames");
    std::fs::create_dir(&frames).unwrap();
    for apng in [
        frames.join("frame_0000.png"),
        frames.join("../frames/frame_0010.png"),
    ] {
        let o = toonbend(&[
            "render",
            &leg(),
            "--out",
            s(&frames),
            "--apng",
            s(&apng),
            "--size",
            "64x64",
            "--force",
            "--quiet",
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("frame's name"), "{}", stderr(&o));
        assert!(names(&frames).is_empty(), "{:?}", names(&frames));
    }
    // The same for export: a frame's name taken by a directory.
    let svg = dir.join("svg");
    std::fs::create_dir_all(svg.join("frame_0005.svg")).unwrap();
    let o = toonbend(&[
        "export",
        &leg(),
        "--format",
        "svg",
        "--out",
        s(&svg),
        "--force",
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(names(&svg), ["frame_0005.svg"]);
}

#[test]
fn interrupted_animation_leaves_no_temp_file() {
    for sig in ["TERM", "INT"] {
        let dir = scratch(&format!("harden-interrupt-{sig}"));
        let (apng, gif) = (dir.join("walk.png"), dir.join("walk.gif"));
        let mut child = spawn(&[
            "render",
            "builtin:walker",
            "--apng",
            s(&apng),
            "--gif",
            s(&gif),
            "--size",
            "512x512",
            "--cycles",
            "20",
            "--quiet",
        ]);
        wait_until(&mut child, "two temporary files", || temp_names(&dir).len() == 2);
        signal(&child, sig);
        let (code, err) = finish(child);
        assert_eq!(code, Some(130), "SIG{sig}: {err}");
        assert!(names(&dir).is_empty(), "SIG{sig}: {:?}", names(&dir));
    }
}

/// This machine's name as temporary names carry it, if the system tells it.
fn host() -> Option<String> {
    let name = std::fs::read_to_string("/proc/sys/kernel/hostname").ok()?;
    let name: String = name
        .trim()
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '.' {
                c
            } else {
                '_'
            }
        })
        .take(32)
        .collect();
    (!name.is_empty()).then_some(name)
}

#[test]
fn stale_temp_file_of_a_gone_run_is_removed() {
    let Some(host) = host() else {
        eprintln!("SKIPPED stale_temp_file_of_a_gone_run_is_removed: the host name is not known");
        return;
    };
    let dir = scratch("harden-stale");
    // A process id that has ended (and is not reused this soon).
    let mut gone = Command::new("true").spawn().unwrap();
    gone.wait().unwrap();
    let stale = format!(".toonbend-{host}-{}-AbCdEfGhIj.tmp", gone.id());
    let alive = format!(".toonbend-{host}-{}-AbCdEfGhIj.tmp", std::process::id());
    let elsewhere = format!(".toonbend-another.host-{}-AbCdEfGhIj.tmp", gone.id());
    let foreign = ".notes.tmp".to_string();
    for n in [&stale, &alive, &elsewhere, &foreign] {
        std::fs::write(dir.join(n), "x").unwrap();
    }
    let out = dir.join("out.png");
    let o = toonbend(&["still", &leg(), "--frame", "0", "-o", s(&out), "--size", "64x64"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut want = vec![alive, elsewhere, foreign, "out.png".to_string()];
    want.sort();
    assert_eq!(names(&dir), want);
}

#[test]
fn same_condition_same_exit_code() {
    let dir = scratch("harden-exit-codes");
    // A missing directory, and a directory where a file is named (with the right extension).
    let missing = dir.join("no/such");
    let taken = dir.join("taken");
    for ext in ["png", "json"] {
        std::fs::create_dir_all(taken.with_extension(ext)).unwrap();
    }
    let bvh = bvh();
    for base in [&missing, &taken] {
        let (png, json) = (base.with_extension("png"), base.with_extension("json"));
        let (png, json) = (s(&png), s(&json));
        let runs: Vec<Vec<&str>> = vec![
            vec!["still", leg_static(), "--frame", "0", "-o", png],
            vec!["import-bvh", &bvh, "-o", json],
            vec!["compare", "builtin:walker", "-o", png],
            vec!["sweep", "builtin:walker", "--frame", "0", "-o", png],
            vec!["curves", "-o", png],
            vec!["export", leg_static(), "--format", "lottie", "-o", json],
            vec!["render", leg_static(), "--apng", png],
        ];
        for args in runs {
            let o = toonbend(&args);
            assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
            let named = if base == &missing {
                s(&missing)
            } else {
                args.last().unwrap()
            };
            assert!(stderr(&o).contains(named), "{args:?}: {}", stderr(&o));
        }
    }
}

fn leg_static() -> &'static str {
    static LEG: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    LEG.get_or_init(leg)
}

#[test]
fn long_output_name_works() {
    let dir = scratch("harden-long-name");
    // 244 bytes, under NAME_MAX (255): the temporary name beside it must not be longer.
    let png = dir.join(format!("{}.png", "a".repeat(240)));
    let o = toonbend(&["still", &leg(), "--frame", "0", "-o", s(&png), "--size", "64x64"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(png.is_file());
    let rig = dir.join(format!("{}.json", "b".repeat(249)));
    let o = toonbend(&["import-bvh", &bvh(), "-o", s(&rig)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(rig.is_file());
    assert!(temp_names(&dir).is_empty());
}

#[test]
fn single_file_export_streams_the_frames_of_the_per_frame_files() {
    let dir = scratch("harden-single-file");
    let (one, each) = (dir.join("one"), dir.join("each"));
    for (out, extra) in [(&one, Some("--single-file")), (&each, None)] {
        let mut args = vec![
            "export",
            leg_static(),
            "--format",
            "json",
            "--out",
            s(out),
            "--quiet",
        ];
        args.extend(extra);
        let o = toonbend(&args);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let text = std::fs::read_to_string(one.join("frames.json")).unwrap();
    let whole: serde_json::Value = serde_json::from_str(&text).unwrap();
    let frames = whole["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 24);
    for (t, frame) in frames.iter().enumerate() {
        let part: serde_json::Value =
            serde_json::from_slice(&std::fs::read(each.join(format!("frame_{t:04}.json"))).unwrap()).unwrap();
        assert_eq!(&part["frames"][0], frame, "frame {t}");
        // The fields around the frames are the per-frame file's.
        let (mut a, mut b) = (whole.clone(), part.clone());
        a["frames"] = serde_json::Value::Null;
        b["frames"] = serde_json::Value::Null;
        assert_eq!(a, b);
    }
    // Written as serde_json writes the whole file: compact, one line.
    assert_eq!(serde_json::to_string(&whole).unwrap().len(), text.len());
}
