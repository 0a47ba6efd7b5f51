//! The preview's routes: a fixed table of paths, each answered from memory or from the rig
//! loaded at start (no part of a request ever names a file), JSON in and out.

use std::sync::Arc;

use serde_json::{Value, json};

use super::controls;
use super::draw::{self, View};
use super::page;
use super::save::{self, Refused};
use super::settings;
use super::state::Preview;

/// An answer: status, content type and body.
#[derive(Debug)]
pub struct Reply {
    /// The HTTP status.
    pub status: u16,
    /// The `Content-Type`.
    pub content_type: &'static str,
    /// The body.
    pub body: Arc<Vec<u8>>,
}

impl Reply {
    fn json(status: u16, v: &Value) -> Reply {
        Reply {
            status,
            content_type: "application/json",
            body: Arc::new(v.to_string().into_bytes()),
        }
    }

    /// An error as `{"error": message}`.
    pub fn error(status: u16, message: impl Into<String>) -> Reply {
        Reply::json(status, &json!({ "error": message.into() }))
    }

    fn asset(content_type: &'static str, text: &'static str) -> Reply {
        Reply {
            status: 200,
            content_type,
            body: Arc::new(text.as_bytes().to_vec()),
        }
    }
}

/// GET or POST.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Reads.
    Get,
    /// Reads a JSON body.
    Post,
    /// Anything else.
    Other,
}

/// Answers one request (the path without its query; the body already bounded).
pub fn handle(preview: &Arc<Preview>, method: Method, path: &str, body: &[u8]) -> Reply {
    use Method::{Get, Post};
    match (path, method) {
        ("/", Get) | ("/index.html", Get) => Reply::asset("text/html; charset=utf-8", page::HTML),
        ("/page.js", Get) => Reply::asset("text/javascript; charset=utf-8", page::JS),
        ("/plot.js", Get) => Reply::asset("text/javascript; charset=utf-8", page::PLOT_JS),
        ("/page.css", Get) => Reply::asset("text/css; charset=utf-8", page::CSS),
        ("/api/controls", Get) => Reply::json(200, &json!({ "controls": controls::controls() })),
        ("/api/state", Get) => state(preview),
        ("/api/bends", Post) => with_body(body, |b| bends(preview, b)),
        ("/api/frame", Post) => with_body(body, |b| frame(preview, b)),
        ("/api/save", Post) => with_body(body, |b| save(preview, b)),
        ("/" | "/index.html" | "/page.js" | "/plot.js" | "/page.css" | "/api/controls" | "/api/state", _)
        | ("/api/bends" | "/api/frame" | "/api/save", _) => Reply::error(405, "method not allowed"),
        _ => Reply::error(404, "not found"),
    }
}

fn with_body(body: &[u8], f: impl FnOnce(&Value) -> Reply) -> Reply {
    match serde_json::from_slice::<Value>(body) {
        Ok(v @ Value::Object(_)) => f(&v),
        Ok(_) => Reply::error(400, "expected a JSON object"),
        Err(e) => Reply::error(400, format!("the request is not JSON: {e}")),
    }
}

fn state(preview: &Preview) -> Reply {
    let l = preview.loaded();
    let clips: Vec<Value> = l
        .rig
        .clips()
        .iter()
        .map(|c| json!({ "name": c.name(), "frames": c.frames(), "looping": c.looping() }))
        .collect();
    Reply::json(
        200,
        &json!({
            "rig": preview.rig_path.display().to_string(),
            "generation": l.generation,
            "error": l.error,
            "fps": l.rig.fps(),
            "clips": clips,
            "first_clip": preview.first_clip,
            "rig_values": controls::rig_values(&l.rig),
            "allow_write": preview.allow_write && !preview.is_builtin(),
            "watching": !preview.is_builtin(),
        }),
    )
}

fn checked(body: &Value) -> Result<settings::Settings, Reply> {
    settings::parse(body.get("settings")).map_err(|e| Reply::error(400, e))
}

fn bends(preview: &Preview, body: &Value) -> Reply {
    let s = match checked(body) {
        Ok(s) => s,
        Err(r) => return r,
    };
    let (rig, generation) = {
        let l = preview.loaded();
        (Arc::clone(&l.rig), l.generation)
    };
    let clip = match draw::clip_of(&rig, body.get("clip").and_then(Value::as_str)) {
        Ok(c) => c,
        Err(e) => return Reply::error(400, e),
    };
    let mut out = draw::bends(&rig, clip, &s);
    let (fields, cli_only) = settings::rig_fields(&s);
    out["generation"] = json!(generation);
    out["flags"] = json!(s.command_line());
    out["rig_fields"] = json!({ "bend": fields });
    out["cli_only"] = json!(cli_only);
    Reply::json(200, &out)
}

fn frame(preview: &Arc<Preview>, body: &Value) -> Reply {
    let s = match checked(body) {
        Ok(s) => s,
        Err(r) => return r,
    };
    let view = match View::parse(body.get("view").and_then(Value::as_str)) {
        Ok(v) => v,
        Err(e) => return Reply::error(400, e),
    };
    let Some(t) = body.get("frame").and_then(Value::as_u64) else {
        return Reply::error(400, "frame: expected a frame number");
    };
    let clip = body.get("clip").and_then(Value::as_str);
    match draw::frame_png(preview, clip, usize::try_from(t).unwrap_or(usize::MAX), view, &s) {
        Ok(png) => Reply {
            status: 200,
            content_type: "image/png",
            body: png,
        },
        Err(e) => Reply::error(400, e),
    }
}

fn save(preview: &Preview, body: &Value) -> Reply {
    if preview.is_builtin() {
        return Reply::error(403, "builtin:walker has no file to save into");
    }
    if !preview.allow_write {
        return Reply::error(
            403,
            "saving is off: start the preview with --allow-write to let it write the rig file",
        );
    }
    let s = match checked(body) {
        Ok(s) => s,
        Err(r) => return r,
    };
    let (bytes, generation, error) = {
        let l = preview.loaded();
        (Arc::clone(&l.bytes), l.generation, l.error.clone())
    };
    if let Some(e) = error {
        return Reply::error(
            409,
            format!("the rig file on disk does not load, nothing was written: {e}"),
        );
    }
    if body.get("generation").and_then(Value::as_u64) != Some(generation) {
        return Reply::error(
            409,
            "the rig file changed since the page loaded it; nothing was written (the page reloads it)",
        );
    }
    let (fields, cli_only) = settings::rig_fields(&s);
    match save::save(&preview.rig_path, &bytes, &fields) {
        Ok((rig, new)) => {
            preview.replace(rig, new);
            let generation = preview.loaded().generation;
            Reply::json(
                200,
                &json!({
                    "saved": preview.rig_path.display().to_string(),
                    "backup": save::backup_path(&preview.rig_path).display().to_string(),
                    "bend": fields,
                    "not_saved": cli_only,
                    "generation": generation,
                }),
            )
        }
        Err(Refused::Conflict(e)) => Reply::error(409, e),
        Err(Refused::Bad(e)) => Reply::error(400, e),
        Err(Refused::Failed(e)) => Reply::error(500, e),
    }
}
