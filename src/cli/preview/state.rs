//! What the preview holds: the last good rig read from its file (and the loader's message
//! when a later save of the file is broken), the watcher that reloads it, and the frames
//! drawn so far.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, SystemTime};

use toonbend::Rig;

use super::super::common::{is_builtin, rig_bytes, rig_from_bytes};

/// How often the watcher looks at the rig file.
pub const WATCH_EVERY: Duration = Duration::from_millis(250);

/// What tells one version of a file from the next without reading it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stamp {
    modified: Option<SystemTime>,
    len: u64,
}

impl Stamp {
    /// The file's stamp now; `None` when it cannot be read (being replaced, or gone).
    pub fn of(path: &Path) -> Option<Stamp> {
        let m = std::fs::metadata(path).ok()?;
        Some(Stamp {
            modified: m.modified().ok(),
            len: m.len(),
        })
    }
}

/// The rig on screen.
pub struct Loaded {
    /// The last rig that loaded.
    pub rig: Arc<Rig>,
    /// Its bytes, as read: a save is refused when the file no longer holds them.
    pub bytes: Arc<Vec<u8>>,
    /// Counts good loads: the page redraws when it changes.
    pub generation: u64,
    /// The loader's message for the file as it is now, when it does not load.
    pub error: Option<String>,
    /// The file's stamp when it was last read, good or bad.
    pub stamp: Option<Stamp>,
}

/// The preview's state, shared by the request threads and the watcher.
pub struct Preview {
    /// The rig file as given (or `builtin:walker`).
    pub rig_path: PathBuf,
    /// `--allow-write`: "Save to rig" may write the file.
    pub allow_write: bool,
    /// The clip first shown.
    pub first_clip: String,
    loaded: Mutex<Loaded>,
    /// Frames drawn, by what drew them.
    pub frames: FrameCache,
}

impl Preview {
    /// The state of `rig`, loaded from `bytes`, read from `rig_path` when it had `stamp`.
    pub fn new(
        rig_path: &Path,
        (rig, bytes, stamp): (Rig, Vec<u8>, Option<Stamp>),
        allow_write: bool,
        first_clip: String,
    ) -> Preview {
        Preview {
            rig_path: rig_path.to_path_buf(),
            allow_write,
            first_clip,
            loaded: Mutex::new(Loaded {
                rig: Arc::new(rig),
                bytes: Arc::new(bytes),
                generation: 1,
                error: None,
                stamp,
            }),
            frames: FrameCache::default(),
        }
    }

    /// Reads the rig at `rig_path` (or the built-in walker) with its bytes and stamp, the
    /// stamp taken first: a save after it is seen by the watcher.
    pub fn read(rig_path: &Path) -> anyhow::Result<(Rig, Vec<u8>, Option<Stamp>)> {
        let stamp = if is_builtin(rig_path) {
            None
        } else {
            Stamp::of(rig_path)
        };
        let bytes = rig_bytes(rig_path)?;
        Ok((rig_from_bytes(rig_path, &bytes)?, bytes, stamp))
    }

    /// The rig on screen, locked.
    pub fn loaded(&self) -> MutexGuard<'_, Loaded> {
        // A request thread that panicked while holding the lock leaves data that is whole
        // (every change below is one assignment), so the lock is taken back.
        self.loaded.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Whether the rig is the built-in walker, which has no file to watch or save.
    pub fn is_builtin(&self) -> bool {
        is_builtin(&self.rig_path)
    }

    /// Reads the file again if its stamp changed: a good file replaces the rig (and the
    /// frames drawn from the old one), a bad one leaves it and records the loader's message.
    pub fn reload_if_changed(&self) {
        if self.is_builtin() {
            return;
        }
        let Some(now) = Stamp::of(&self.rig_path) else {
            return;
        };
        if self.loaded().stamp == Some(now) {
            return;
        }
        self.reload(now);
    }

    fn reload(&self, stamp: Stamp) {
        let read = rig_bytes(&self.rig_path);
        let result = read.and_then(|bytes| rig_from_bytes(&self.rig_path, &bytes).map(|rig| (rig, bytes)));
        let mut l = self.loaded();
        // If the file changes again after this stamp, the next look sees a new one.
        l.stamp = Some(stamp);
        match result {
            Ok((rig, bytes)) => {
                l.rig = Arc::new(rig);
                l.bytes = Arc::new(bytes);
                l.generation += 1;
                l.error = None;
                drop(l);
                self.frames.clear();
            }
            Err(e) => l.error = Some(format!("{e:#}")),
        }
    }

    /// Takes a rig this process wrote itself (a save) as the one on screen.
    pub fn replace(&self, rig: Rig, bytes: Vec<u8>) {
        let mut l = self.loaded();
        l.rig = Arc::new(rig);
        l.bytes = Arc::new(bytes);
        l.generation += 1;
        l.error = None;
        l.stamp = Stamp::of(&self.rig_path);
        drop(l);
        self.frames.clear();
    }

    /// Watches the rig file for as long as the process runs.
    pub fn watch(self: &Arc<Preview>) {
        if self.is_builtin() {
            return;
        }
        let me = Arc::clone(self);
        std::thread::Builder::new()
            .name("toonbend-watch".into())
            .spawn(move || {
                loop {
                    std::thread::sleep(WATCH_EVERY);
                    me.reload_if_changed();
                }
            })
            .expect("a thread to watch the rig file");
    }
}

/// How many settings keep their frames: the ones moved between lately.
const KEPT_SETTINGS: usize = 12;

/// PNG frames by the settings that drew them, a few settings at a time.
#[derive(Default)]
pub struct FrameCache {
    inner: Mutex<CacheInner>,
}

#[derive(Default)]
struct CacheInner {
    /// Frames by settings key, then by frame.
    by_key: HashMap<String, HashMap<usize, Arc<Vec<u8>>>>,
    /// Keys, least recently used first.
    order: Vec<String>,
    /// The last two keys asked for (the straight half and the bent one): a fill of frames
    /// for any other key stops.
    latest: Vec<String>,
    /// Keys whose remaining frames are being drawn.
    filling: Vec<String>,
}

impl FrameCache {
    fn lock(&self) -> MutexGuard<'_, CacheInner> {
        self.inner.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The frame if drawn; marks `key` as the latest asked for.
    pub fn get(&self, key: &str, frame: usize) -> Option<Arc<Vec<u8>>> {
        let mut c = self.lock();
        if c.latest.first().is_none_or(|k| k != key) {
            c.latest.retain(|k| k != key);
            c.latest.insert(0, key.to_string());
            c.latest.truncate(2);
        }
        if let Some(i) = c.order.iter().position(|k| k == key) {
            let k = c.order.remove(i);
            c.order.push(k);
        }
        c.by_key.get(key).and_then(|f| f.get(&frame)).cloned()
    }

    /// Whether a frame is drawn.
    pub fn has(&self, key: &str, frame: usize) -> bool {
        self.lock()
            .by_key
            .get(key)
            .is_some_and(|f| f.contains_key(&frame))
    }

    /// Keeps a frame.
    pub fn put(&self, key: &str, frame: usize, png: Arc<Vec<u8>>) {
        let mut c = self.lock();
        if !c.by_key.contains_key(key) {
            if c.order.len() >= KEPT_SETTINGS {
                let old = c.order.remove(0);
                c.by_key.remove(&old);
            }
            c.order.push(key.to_string());
        }
        c.by_key.entry(key.to_string()).or_default().insert(frame, png);
    }

    /// Whether `key` is still one the page shows (a fill for it goes on).
    pub fn is_latest(&self, key: &str) -> bool {
        self.lock().latest.iter().any(|k| k == key)
    }

    /// Claims the fill of `key`'s frames; false when one is already running.
    pub fn start_fill(&self, key: &str) -> bool {
        let mut c = self.lock();
        if c.filling.iter().any(|k| k == key) {
            return false;
        }
        c.filling.push(key.to_string());
        true
    }

    /// The fill of `key` is over.
    pub fn end_fill(&self, key: &str) {
        self.lock().filling.retain(|k| k != key);
    }

    /// Forgets every frame (the rig changed).
    pub fn clear(&self) {
        let mut c = self.lock();
        c.by_key.clear();
        c.order.clear();
    }
}
