//! The bad-input corpus (`tests/bad_inputs/`): every `NAME.json` has one defect, named by
//! `NAME`, and `NAME.expect` lists what the error must say. Each case runs through every
//! subcommand of [`SUBCOMMANDS`], which must exit with 2, write the expected fragments to
//! stderr with the file named, print nothing to stdout, write no file, and not panic.
//!
//! The corpus holds the other inputs a user gives too: `NAME.bvh`, a motion capture, runs
//! through `import-bvh`, and `NAME.table`, a curve table, through `inspect GOOD_RIG --curve
//! table:NAME.table`; their errors name that file.
//!
//! `NAME.expect` holds one fragment a line (each must appear in stderr), and settings:
//! - `@commands inspect render`: run only these subcommands (default: every subcommand that
//!   reads a rig). A case for a subcommand not in the table yet is skipped with a note. An
//!   importer's cases (a Spine skeleton, say) name it: `@commands import-spine`.
//! - `@args --clip nope`: arguments after the rig. The defect is then in the flags, and the
//!   message names the flag instead of the file.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use crate::support::root;

/// One way to run `toonbend` on a rig: `{rig}` is replaced by the rig's path, `{out}` by an
/// output directory inside the case's scratch directory.
struct Subcommand {
    name: &'static str,
    args: &'static [&'static str],
    /// Whether a case that names no subcommand runs through it: every reader of a rig does,
    /// an importer (which reads another format) only for the cases that name it.
    reads_rigs: bool,
}

/// Every subcommand that reads a rig. Each must refuse every case the same way.
const SUBCOMMANDS: &[Subcommand] = &[
    Subcommand {
        name: "validate",
        args: &["validate", "{rig}"],
        reads_rigs: true,
    },
    Subcommand {
        name: "inspect",
        args: &["inspect", "{rig}"],
        reads_rigs: true,
    },
    Subcommand {
        name: "render",
        args: &["render", "{rig}", "--out", "{out}", "--size", "64x64", "--quiet"],
        reads_rigs: true,
    },
    Subcommand {
        name: "import-spine",
        args: &["import-spine", "{rig}", "-o", "{out}"],
        reads_rigs: false,
    },
    Subcommand {
        name: "import-bvh",
        args: &["import-bvh", "{rig}", "-o", "{out}"],
        reads_rigs: false,
    },
    Subcommand {
        name: "curve-table",
        args: &["inspect", "{good}", "--curve", "table:{rig}"],
        reads_rigs: false,
    },
];

/// What a case's file is, by its extension: a rig, a capture or a curve table, and the
/// subcommands that read it when its `.expect` names none.
const KINDS: &[(&str, Option<&str>)] = &[
    ("json", None),
    ("bvh", Some("import-bvh")),
    ("table", Some("curve-table")),
];

const BIN: &str = env!("CARGO_BIN_EXE_toonbend");

struct Case {
    name: String,
    rig: PathBuf,
    fragments: Vec<String>,
    commands: Option<Vec<String>>,
    args: Vec<String>,
}

fn corpus() -> Vec<Case> {
    let dir = root().join("tests/bad_inputs");
    let mut cases = Vec::new();
    let mut entries: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        let Some(&(_, reader)) = KINDS
            .iter()
            .find(|(ext, _)| path.extension().is_some_and(|e| e == *ext))
        else {
            continue;
        };
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let expect_path = path.with_extension("expect");
        let expect = std::fs::read_to_string(&expect_path)
            .unwrap_or_else(|e| panic!("{}: {e} (every case needs one)", expect_path.display()));
        let mut case = Case {
            name,
            rig: path,
            fragments: Vec::new(),
            commands: reader.map(|r| vec![r.to_string()]),
            args: Vec::new(),
        };
        for line in expect.lines().filter(|l| !l.trim().is_empty()) {
            if let Some(list) = line.strip_prefix("@commands ") {
                case.commands = Some(list.split_whitespace().map(String::from).collect());
            } else if let Some(args) = line.strip_prefix("@args ") {
                case.args = args.split_whitespace().map(String::from).collect();
            } else {
                assert!(
                    !line.starts_with('@'),
                    "{}: unknown setting {line}",
                    expect_path.display()
                );
                case.fragments.push(line.to_string());
            }
        }
        assert!(
            !case.fragments.is_empty(),
            "{}: no fragment to expect",
            expect_path.display()
        );
        cases.push(case);
    }
    cases
}

/// A fresh, empty directory for one run.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("bad_inputs")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    dir
}

fn run(sub: &Subcommand, rig: &Path, extra: &[String], cwd: &Path) -> Output {
    let out_dir = cwd.join("out");
    let mut args: Vec<OsString> = sub
        .args
        .iter()
        .map(|a| match *a {
            "{rig}" => rig.as_os_str().to_owned(),
            "{out}" => out_dir.as_os_str().to_owned(),
            "{good}" => root().join("tests/data/good_leg.json").into_os_string(),
            "table:{rig}" => {
                let mut flag = OsString::from("table:");
                flag.push(rig.as_os_str());
                flag
            }
            other => other.into(),
        })
        .collect();
    args.extend(extra.iter().map(OsString::from));
    Command::new(BIN)
        .args(&args)
        .current_dir(cwd)
        .output()
        .expect("toonbend runs")
}

/// Every way the run failed to be a clean refusal of the case.
fn check(case: &Case, sub: &Subcommand, cwd: &Path, out: &Output) -> Vec<String> {
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let mut faults = Vec::new();
    if out.status.code() != Some(2) {
        faults.push(format!("exit code {:?}, expected 2", out.status.code()));
    }
    if stderr.contains("panicked") || stderr.contains("RUST_BACKTRACE") {
        faults.push("panicked".into());
    }
    for fragment in &case.fragments {
        if !stderr.contains(fragment.as_str()) {
            faults.push(format!("stderr lacks {fragment:?}"));
        }
    }
    let file = case.rig.display().to_string();
    if case.args.is_empty() {
        // Every line of the error names the file (the ones a list of problems adds, too).
        for line in stderr.lines() {
            if !line.starts_with(&format!("error: {file}: ")) {
                faults.push(format!(
                    "a line does not start with \"error: {file}: \": {line:?}"
                ));
            }
        }
    }
    if stderr.trim().is_empty() {
        faults.push("nothing on stderr".into());
    }
    if !stdout.is_empty() {
        faults.push(format!("stdout is not empty: {stdout:?}"));
    }
    let left: Vec<_> = std::fs::read_dir(cwd)
        .map(|d| d.filter_map(Result::ok).map(|e| e.file_name()).collect())
        .unwrap_or_default();
    if !left.is_empty() {
        faults.push(format!("wrote {left:?}"));
    }
    faults
        .into_iter()
        .map(|f| format!("{} via {}: {f}\n  stderr: {stderr}", case.name, sub.name))
        .collect()
}

#[test]
fn every_bad_input_is_refused_with_its_place() {
    let cases = corpus();
    assert!(
        cases.len() >= 30,
        "the corpus has {} cases, expected 30 or more",
        cases.len()
    );
    let mut faults = Vec::new();
    let mut runs = 0;
    for case in &cases {
        if let Some(wanted) = &case.commands {
            for w in wanted {
                if !SUBCOMMANDS.iter().any(|s| s.name == w) {
                    println!("{}: skipped for `{w}`, which is not in the table", case.name);
                }
            }
        }
        for sub in SUBCOMMANDS {
            let runs_here = match &case.commands {
                Some(c) => c.iter().any(|n| n == sub.name),
                None => sub.reads_rigs,
            };
            if !runs_here {
                continue;
            }
            let cwd = scratch(&format!("{}-{}", case.name, sub.name));
            let out = run(sub, &case.rig, &case.args, &cwd);
            faults.extend(check(case, sub, &cwd, &out));
            runs += 1;
        }
    }
    assert!(runs >= cases.len(), "only {runs} runs for {} cases", cases.len());
    assert!(
        faults.is_empty(),
        "{} faults:\n{}",
        faults.len(),
        faults.join("\n")
    );
}

#[test]
fn the_corpus_checker_catches_a_wrong_expectation() {
    // The base rig is valid: a case made of it must fail every check that matters.
    let good = root().join("tests/data/good_leg.json");
    let case = Case {
        name: "control".into(),
        rig: good.clone(),
        fragments: vec!["no such message".into()],
        commands: None,
        args: Vec::new(),
    };
    let cwd = scratch("control");
    let out = run(&SUBCOMMANDS[0], &good, &[], &cwd);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let faults = check(&case, &SUBCOMMANDS[0], &cwd, &out).join("\n");
    for expected in [
        "exit code Some(0)",
        "lacks \"no such message\"",
        "stdout is not empty",
    ] {
        assert!(faults.contains(expected), "{faults}");
    }
}

#[test]
fn the_good_rig_passes_every_subcommand() {
    let good = root().join("tests/data/good_leg.json");
    for sub in SUBCOMMANDS.iter().filter(|s| s.reads_rigs) {
        let cwd = scratch(&format!("good-{}", sub.name));
        let out = run(sub, &good, &[], &cwd);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}: {}",
            sub.name,
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

fn toonbend(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("toonbend runs")
}

fn stderr_of(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn a_missing_file_is_bad_input() {
    let out = toonbend(&["validate", "no/such/rig.json"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr_of(&out).contains("no/such/rig.json: no such file"),
        "{}",
        stderr_of(&out)
    );
}

#[test]
fn a_directory_is_bad_input() {
    let dir = scratch("a-directory");
    let shown = dir.display().to_string();
    for sub in ["validate", "inspect"] {
        let out = toonbend(&[sub, &shown]);
        assert_eq!(out.status.code(), Some(2));
        assert!(
            stderr_of(&out).contains(&format!("{shown}: is a directory")),
            "{}",
            stderr_of(&out)
        );
    }
}

#[test]
fn a_device_is_refused_without_reading_it() {
    // /dev/zero never ends: reading it would hang (and fill memory).
    if !Path::new("/dev/zero").exists() {
        println!("no /dev/zero here: skipped");
        return;
    }
    let out = toonbend(&["validate", "/dev/zero"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr_of(&out).contains("/dev/zero: not a regular file"),
        "{}",
        stderr_of(&out)
    );
}

#[cfg(unix)]
#[test]
fn an_unreadable_file_is_an_io_failure() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("unreadable");
    let rig = dir.join("locked.json");
    std::fs::copy(root().join("tests/data/good_leg.json"), &rig).unwrap();
    std::fs::set_permissions(&rig, std::fs::Permissions::from_mode(0o000)).unwrap();
    if std::fs::read(&rig).is_ok() {
        // Root reads files whatever their permissions.
        println!("{} stays readable (running as root?): skipped", rig.display());
        return;
    }
    let out = toonbend(&["validate", &rig.display().to_string()]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr_of(&out));
    assert!(
        stderr_of(&out).contains("locked.json: cannot read"),
        "{}",
        stderr_of(&out)
    );
}

#[test]
fn a_file_above_the_size_limit_names_the_flag() {
    let dir = scratch("too-big");
    let rig = dir.join("big.json");
    let good = std::fs::read_to_string(root().join("tests/data/good_leg.json")).unwrap();
    // Valid JSON of 1.5 MiB: the rig with a long name.
    let big = good.replacen("\"leg\"", &format!("\"{}\"", "l".repeat(3 << 19)), 1);
    std::fs::write(&rig, big).unwrap();
    let shown = rig.display().to_string();
    let out = toonbend(&["validate", "--max-file-mb", "1", &shown]);
    assert_eq!(out.status.code(), Some(2));
    let e = stderr_of(&out);
    assert!(
        e.contains("above the limit max_file_bytes = 1048576") && e.contains("--max-file-mb"),
        "{e}"
    );
    let out = toonbend(&["validate", "--max-file-mb", "2", &shown]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr_of(&out));
}

#[test]
fn help_documents_the_exit_codes() {
    let out = toonbend(&["--help"]);
    assert_eq!(out.status.code(), Some(0));
    let help = String::from_utf8_lossy(&out.stdout);
    for line in [
        "0  success",
        "2  bad input or usage",
        "1  any other failure",
        "docs/errors.md",
    ] {
        assert!(help.contains(line), "--help lacks {line:?}:\n{help}");
    }
    let out = toonbend(&["validate"]);
    assert_eq!(out.status.code(), Some(2), "a missing argument is a usage error");
}

#[test]
fn a_closed_pipe_ends_inspect_quietly() {
    // A clip long enough that its table is far larger than a pipe's buffer.
    let dir = scratch("pipe");
    let rig = dir.join("long.json");
    let good = std::fs::read_to_string(root().join("tests/data/good_leg.json")).unwrap();
    std::fs::write(&rig, good.replacen("\"frames\": 12", "\"frames\": 5000", 1)).unwrap();
    let mut child = Command::new(BIN)
        .args(["inspect", &rig.display().to_string()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("toonbend runs");
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("toonbend ends");
    assert_eq!(out.status.code(), Some(0), "{}", stderr_of(&out));
    assert!(out.stderr.is_empty(), "{}", stderr_of(&out));
}
