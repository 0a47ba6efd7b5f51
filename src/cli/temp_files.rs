//! The temporary files outputs are written under before they are renamed into place: created
//! exclusively under a random name, removed when the program is interrupted, and recognised
//! (and removed) by a later run once the run that made them is gone.
//!
//! A name is `.toonbend-HOST-PID-RANDOM.tmp`, whatever the output is called: short (an output
//! name of 255 bytes still has a temporary name that fits), hidden, and telling which machine
//! and process it belongs to, so that a run on another machine sharing the directory (a render
//! farm's shot folder) never takes a live file of another machine for a stale one.

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

use tempfile::NamedTempFile;

/// What every temporary name starts with.
pub const TEMP_PREFIX: &str = ".toonbend-";
/// What every temporary name ends with.
pub const TEMP_SUFFIX: &str = ".tmp";
/// Random characters in a name: 62^10 names, so a planted file is never guessed in advance.
const RANDOM_CHARS: usize = 10;
/// The longest host name kept in a temporary name.
const HOST_CHARS: usize = 32;

/// The temporary files of this process that exist now.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// The directories already searched for stale temporary files.
static SWEPT: Mutex<Option<HashSet<PathBuf>>> = Mutex::new(None);

fn live() -> MutexGuard<'static, Vec<PathBuf>> {
    // A thread that panicked holding the list left it whole: each step is one push or remove.
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// This machine's name as it goes into a temporary name (letters, digits, `.` and `_`), or
/// `None` where the system does not tell it. Read once: a render makes a temporary file a
/// frame.
fn host() -> Option<&'static str> {
    static HOST: std::sync::OnceLock<Option<String>> = std::sync::OnceLock::new();
    HOST.get_or_init(read_host).as_deref()
}

fn read_host() -> Option<String> {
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
        .take(HOST_CHARS)
        .collect();
    (!name.is_empty()).then_some(name)
}

/// The start of this process's temporary names.
fn own_prefix() -> String {
    let host = host().unwrap_or("unknown");
    format!("{TEMP_PREFIX}{host}-{}-", std::process::id())
}

/// The host and process id a temporary name of ours tells, if it is one.
fn owner(name: &str) -> Option<(&str, u32)> {
    let inner = name.strip_prefix(TEMP_PREFIX)?.strip_suffix(TEMP_SUFFIX)?;
    let (host_pid, random) = inner.rsplit_once('-')?;
    let (host, pid) = host_pid.rsplit_once('-')?;
    if random.len() != RANDOM_CHARS || host.is_empty() {
        return None;
    }
    Some((host, pid.parse().ok()?))
}

/// Whether process `pid` of this machine is running; `None` where the system cannot tell.
fn running(pid: u32) -> Option<bool> {
    let proc = Path::new("/proc");
    if !proc.join("self").exists() {
        return None;
    }
    Some(proc.join(pid.to_string()).exists())
}

/// Removes the temporary files in `dir` left by runs of this machine that are gone (killed
/// before they could clean up). Once per directory and process; files of other machines, of
/// running processes and any name not of our form are left alone. `dir` is not empty (`.`
/// for the working directory).
fn sweep_stale(dir: &Path) {
    {
        let mut swept = SWEPT.lock().unwrap_or_else(|e| e.into_inner());
        if !swept.get_or_insert_with(HashSet::new).insert(dir.to_path_buf()) {
            return;
        }
    }
    let Some(here) = host() else { return };
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some((host, pid)) = name.to_str().and_then(owner) else {
            continue;
        };
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if is_file && host == here && running(pid) == Some(false) {
            // Another run may be removing it at the same moment: either way it is gone.
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// A new temporary file in `dir`: created exclusively (a name that exists, even as a link,
/// is never opened: another random name is tried), readable as a file made by `File::create`
/// would be, and listed for removal on an interrupt until [`forget`] is called.
pub fn create_in(dir: &Path) -> std::io::Result<NamedTempFile> {
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    sweep_stale(dir);
    let prefix = own_prefix();
    let mut builder = tempfile::Builder::new();
    builder
        .prefix(&prefix)
        .suffix(TEMP_SUFFIX)
        .rand_bytes(RANDOM_CHARS);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        // As `File::create`: the umask decides (tempfile's own default is owner-only).
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    // Held while the file is made, so that an interrupt either sees it listed or comes first.
    let mut live = live();
    let file = builder.tempfile_in(dir)?;
    live.push(file.path().to_path_buf());
    Ok(file)
}

/// Takes `path` off the list of files removed on an interrupt (it was renamed or removed).
pub fn forget(path: &Path) {
    live().retain(|p| p != path);
}

/// Makes SIGINT, SIGTERM and SIGHUP remove this process's temporary files, then end the
/// process as the signal would have (a shell reports 130 for Ctrl-C). Finished outputs stay:
/// each is whole.
#[cfg(unix)]
pub fn remove_on_interrupt() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    // A signal the process was started ignoring stays ignored (`nohup`, a script's `&` job).
    let ignored = ignored_signals();
    let wanted: Vec<i32> = [SIGINT, SIGTERM, SIGHUP]
        .into_iter()
        .filter(|&s| ignored & (1 << (s - 1)) == 0)
        .collect();
    // Without the handler an interrupt leaves a temporary file, which a later run removes.
    let Ok(mut signals) = signal_hook::iterator::Signals::new(wanted) else {
        return;
    };
    let spawned = std::thread::Builder::new()
        .name("toonbend-signals".to_string())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                // The list stays locked to the end: no new temporary file is made after this.
                let live = live();
                for path in live.iter() {
                    let _ = std::fs::remove_file(path);
                }
                let _ = signal_hook::low_level::emulate_default_handler(signal);
                // Only if the default action did not end the process.
                std::process::exit(128 + signal);
            }
        });
    drop(spawned);
}

/// The signals this process ignores, as a mask (bit `n - 1` for signal `n`), from
/// `/proc/self/status`; where it cannot be read, SIGHUP is taken as ignored (so `nohup` is
/// never undone) and the others as not.
#[cfg(unix)]
fn ignored_signals() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("SigIgn:"))
        .and_then(|mask| u64::from_str_radix(mask.trim(), 16).ok())
        .unwrap_or(1 << (signal_hook::consts::SIGHUP - 1))
}

/// Elsewhere an interrupt leaves temporary files, for a later run or the user to remove.
#[cfg(not(unix))]
pub fn remove_on_interrupt() {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_tell_their_owner_and_nothing_else_is_taken_for_ours() {
        assert_eq!(
            owner(".toonbend-farm-07.local-4242-AbCdEfGhIj.tmp"),
            Some(("farm-07.local", 4242))
        );
        assert_eq!(owner(".toonbend-host-12-short.tmp"), None);
        assert_eq!(owner(".toonbend--12-AbCdEfGhIj.tmp"), None);
        assert_eq!(owner(".toonbend-host-x1-AbCdEfGhIj.tmp"), None);
        assert_eq!(owner(".out.png.12-0.tmp"), None);
        assert_eq!(owner("frame_0000.png"), None);
    }

    #[cfg(unix)]
    #[test]
    fn the_ignored_signals_are_read() {
        // The test process does not ignore SIGTERM (it would be started so only on purpose).
        assert_eq!(ignored_signals() & (1 << (signal_hook::consts::SIGTERM - 1)), 0);
    }

    #[test]
    fn a_temporary_name_is_short_and_ours() {
        let dir = std::env::temp_dir();
        let file = create_in(&dir).unwrap();
        let name = file.path().file_name().unwrap().to_str().unwrap().to_string();
        assert!(
            name.len() <= TEMP_PREFIX.len() + HOST_CHARS + 12 + RANDOM_CHARS + 4,
            "{name}"
        );
        let (_, pid) = owner(&name).unwrap();
        assert_eq!(pid, std::process::id());
        assert!(live().iter().any(|p| p == file.path()));
        forget(file.path());
        assert!(!live().iter().any(|p| p == file.path()));
    }
}
