//! Targets: planted links, special files, links as outputs, names taken before the first
//! frame, the same exit code for the same condition, long names.

use super::*;
use crate::support::scratch;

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
