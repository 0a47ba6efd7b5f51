//! `render` on several threads, over ranges and cycles, into animations; and `bench`.

use std::path::{Path, PathBuf};
use std::process::Output;

use crate::support::{root, toonbend};

fn ok(args: &[&str]) -> Output {
    let o = toonbend(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn scratch(name: &str) -> PathBuf {
    let dir = root().join("target/cli-tests/parallel").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn leg() -> String {
    root().join("tests/data/leg.json").display().to_string()
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

/// The files of a directory, sorted by name.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let name = e.file_name().to_string_lossy().into_owned();
            (name, std::fs::read(e.path()).unwrap())
        })
        .collect();
    files.sort();
    files
}

/// Renders the leg's `clip` at 48x48 into `dir` with extra flags.
fn render(dir: &Path, clip: &str, extra: &[&str]) {
    let (rig, out) = (leg(), s(dir));
    let mut args = vec![
        "render", &rig, "--clip", clip, "--size", "48x48", "--quiet", "--out", &out,
    ];
    args.extend_from_slice(extra);
    ok(&args);
}

#[test]
fn one_thread_and_two_write_the_same_files_and_a_range_on_two_is_a_slice_of_one() {
    let (one, two, part) = (scratch("one"), scratch("two"), scratch("part"));
    render(&one, "stride", &["--threads", "1"]);
    render(&two, "stride", &["--threads", "2"]);
    render(&part, "stride", &["--threads", "2", "--frames", "5..17"]);
    let one = files(&one);
    assert_eq!(one.len(), 24);
    assert_eq!(files(&two), one);
    assert_eq!(files(&part), one[5..=17].to_vec());
}

#[test]
fn shards_of_a_shot_add_up_to_the_whole_shot() {
    let (whole, shards) = (scratch("whole"), scratch("shards"));
    render(&whole, "stride", &["--cycles", "3"]);
    // Three machines, each its own range, into one directory.
    for (range, threads) in [("0..19", "2"), ("20..50", "1"), ("51..71", "2")] {
        render(
            &shards,
            "stride",
            &[
                "--cycles",
                "3",
                "--frames",
                range,
                "--threads",
                threads,
                "--force",
            ],
        );
    }
    let whole = files(&whole);
    assert_eq!(whole.len(), 72);
    assert_eq!(whole.last().unwrap().0, "frame_0071.png");
    assert_eq!(files(&shards), whole);
}

#[test]
fn later_cycles_of_a_still_standing_loop_repeat_the_first_byte_for_byte() {
    let dir = scratch("cycles");
    render(&dir, "swing", &["--cycles", "2"]);
    let f = files(&dir);
    assert_eq!(f.len(), 48);
    for t in [0, 7, 23] {
        assert_eq!(f[t + 24].1, f[t].1, "frame {}", t + 24);
    }
    // Past the cycles asked for, and cycles of a clip that does not loop, are refused.
    let out = s(&scratch("refused").join("out"));
    let o = toonbend(&[
        "render",
        &leg(),
        "--clip",
        "swing",
        "--cycles",
        "2",
        "--frames",
        "40..48",
        "--out",
        &out,
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("played 2 times") && err.contains("0 to 47"), "{err}");
    let o = toonbend(&[
        "render",
        "builtin:walker",
        "--clip",
        "throw",
        "--cycles",
        "2",
        "--out",
        &out,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("does not loop"));
    assert!(!Path::new(&out).exists(), "nothing written by refused runs");
}

#[test]
fn apng_and_gif_hold_every_frame_in_order_and_the_apng_the_exact_pixels() {
    let dir = scratch("anim");
    let (apng, gif, frames) = (dir.join("leg.png"), dir.join("leg.gif"), dir.join("frames"));
    render(
        &frames,
        "swing",
        &["--apng", &s(&apng), "--gif", &s(&gif), "--threads", "2"],
    );

    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&apng).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    assert_eq!(reader.info().animation_control().unwrap().num_frames, 24);
    let pngs = files(&frames);
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    for (t, (name, bytes)) in pngs.iter().enumerate() {
        reader
            .next_frame(&mut buf)
            .unwrap_or_else(|e| panic!("APNG frame {t}: {e}"));
        let want = image::load_from_memory(bytes).unwrap().to_rgba8();
        assert_eq!(
            &buf[..],
            want.as_raw().as_slice(),
            "APNG frame {t} against {name}"
        );
    }

    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(std::fs::File::open(&gif).unwrap()).unwrap();
    assert_eq!((decoder.width(), decoder.height()), (48, 48));
    let mut count = 0;
    let mut last = Vec::new();
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        assert_ne!(
            frame.buffer.to_vec(),
            last,
            "GIF frame {count} repeats the one before"
        );
        last = frame.buffer.to_vec();
        count += 1;
    }
    assert_eq!(count, 24);

    // The GIF's frames are encoded by whichever thread drew them: the bytes do not change.
    let (gif1, apng1) = (dir.join("one.gif"), dir.join("one.png"));
    let (rig, g, a) = (leg(), s(&gif1), s(&apng1));
    ok(&[
        "render",
        &rig,
        "--clip",
        "swing",
        "--size",
        "48x48",
        "-q",
        "--threads",
        "1",
        "--gif",
        &g,
        "--apng",
        &a,
    ]);
    assert_eq!(std::fs::read(&gif1).unwrap(), std::fs::read(&gif).unwrap());
    assert_eq!(std::fs::read(&apng1).unwrap(), std::fs::read(&apng).unwrap());
}

#[test]
fn an_animation_file_is_not_replaced_without_force_and_a_gif_needs_its_extension() {
    let dir = scratch("anim_force");
    let gif = dir.join("leg.gif");
    std::fs::write(&gif, b"keep").unwrap();
    let (rig, path) = (leg(), s(&gif));
    let o = toonbend(&["render", &rig, "--gif", &path, "--size", "32x32"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--force"));
    assert_eq!(std::fs::read(&gif).unwrap(), b"keep");
    ok(&["render", &rig, "--gif", &path, "--size", "32x32", "--force", "-q"]);
    assert!(std::fs::read(&gif).unwrap().starts_with(b"GIF89a"));
    let wrong = s(&dir.join("leg.png"));
    let o = toonbend(&["render", &rig, "--gif", &wrong, "--size", "32x32"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains(".gif"));
    assert_eq!(files(&dir).len(), 1, "no temporary file is left behind");
}

#[test]
fn png_compression_levels_give_the_same_pixels_and_best_is_no_larger_than_fast() {
    let (fast, best) = (scratch("fast"), scratch("best"));
    render(&fast, "swing", &["--frames", "3..4"]);
    render(&best, "swing", &["--frames", "3..4", "--png-compression", "best"]);
    for ((name, a), (_, b)) in files(&fast).iter().zip(&files(&best)) {
        let (ia, ib) = (
            image::load_from_memory(a).unwrap(),
            image::load_from_memory(b).unwrap(),
        );
        assert_eq!(ia.to_rgba8(), ib.to_rgba8(), "{name}");
        assert!(b.len() <= a.len(), "{name}: best {} > fast {}", b.len(), a.len());
    }
}

#[test]
fn bench_json_has_its_keys_and_the_geometry_dump_one_drawing_per_frame() {
    let dir = scratch("bench");
    let dump = dir.join("geometry.json");
    let o = ok(&[
        "bench",
        &leg(),
        "--clip",
        "swing",
        "--size",
        "40x30",
        "--frames",
        "6",
        "--threads",
        "2",
        "--json",
        "--no-compare-gif",
        "--dump-geometry",
        &s(&dump),
    ]);
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(report["frames"], 6);
    assert_eq!(
        (report["width"].as_u64(), report["height"].as_u64()),
        (Some(40), Some(30))
    );
    assert_eq!(report["threads"], 2);
    for key in ["fps", "bend_ns_per_bone_frame"] {
        assert!(
            report[key].as_f64().is_some_and(|v| v > 0.0),
            "{key}: {}",
            report[key]
        );
    }
    if cfg!(target_os = "linux") {
        assert!(report["peak_rss_mb"].as_f64().is_some_and(|v| v > 1.0));
    }
    for stage in ["sample", "bend", "deform", "raster", "encode"] {
        assert!(
            report["stages_ms"][stage].as_f64().is_some_and(|v| v >= 0.0),
            "{stage}"
        );
    }
    assert_eq!(
        report["realtime"]["bends_per_tick"], 2,
        "the leg bends its thigh and shin"
    );

    let dumped: serde_json::Value = serde_json::from_slice(&std::fs::read(&dump).unwrap()).unwrap();
    let frames = dumped["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 6);
    for (t, f) in frames.iter().enumerate() {
        assert_eq!(f["frame"], t);
        let ops = f["ops"].as_array().unwrap();
        let fills = ops.iter().filter(|op| op["op"] == "fill").count();
        assert!(fills >= 3, "frame {t}: {fills} fills");
        for op in ops.iter().filter(|op| op["op"] == "fill") {
            for polygon in op["polygons"].as_array().unwrap() {
                for p in polygon.as_array().unwrap() {
                    let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
                    assert!(
                        (-5.0..45.0).contains(&x) && (-5.0..35.0).contains(&y),
                        "{p} off the canvas"
                    );
                }
            }
        }
    }
    // The dump is not replaced without --force.
    let o = toonbend(&[
        "bench",
        &leg(),
        "--frames",
        "1",
        "--size",
        "8x8",
        "--dump-geometry",
        &s(&dump),
    ]);
    assert_eq!(o.status.code(), Some(2));
}
