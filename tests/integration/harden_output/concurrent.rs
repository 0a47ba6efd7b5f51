//! Two runs at once, the directory lock, interrupts and stale temporary files.

use super::*;
use crate::support::scratch;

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
        "3",
        "--quiet",
    ]);
    wait_until(&mut child, "a temporary file", || !temp_names(&dir).is_empty());
    // Another writer puts the file in place while the render works (72 frames: seconds).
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
fn interrupted_animation_leaves_no_temp_file() {
    use std::os::unix::process::ExitStatusExt as _;
    for (sig, number) in [("TERM", 15), ("INT", 2)] {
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
        // Ended by the signal itself (as a shell needs to stop a script), after the clean-up:
        // the default action alone would have left the two temporary files.
        let status = child.wait().unwrap();
        assert_eq!(status.signal(), Some(number), "SIG{sig}: {status}");
        assert!(names(&dir).is_empty(), "SIG{sig}: {:?}", names(&dir));
    }
}

#[test]
fn nohup_keeps_hangups_ignored() {
    let dir = scratch("harden-nohup");
    let script = format!(
        "trap '' HUP; exec '{}' render builtin:walker --apng '{}' --size 256x256 --cycles 2 --quiet",
        env!("CARGO_BIN_EXE_toonbend"),
        dir.join("walk.png").display()
    );
    let mut child = Command::new("sh").args(["-c", &script]).spawn().expect("sh runs");
    wait_until(&mut child, "a temporary file", || !temp_names(&dir).is_empty());
    signal(&child, "HUP");
    let status = child.wait().unwrap();
    assert!(status.success(), "{status}");
    assert!(dir.join("walk.png").is_file());
}

/// This machine's name as the binary puts it in a temporary name, caught while it writes;
/// `None` where it does not know it (and so removes no stale file).
fn host() -> Option<String> {
    let dir = scratch("harden-host");
    let mut child = long_apng(&dir.join("walk.png"));
    wait_until(&mut child, "a temporary file", || !temp_names(&dir).is_empty());
    let name = temp_names(&dir)[0].clone();
    signal(&child, "TERM");
    finish(child);
    let inner = name.strip_prefix(".toonbend-")?.strip_suffix(".tmp")?;
    let (host, _pid) = inner.rsplit_once('-')?.0.rsplit_once('-')?;
    (host != "unknown").then(|| host.to_string())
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
