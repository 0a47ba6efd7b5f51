//! `toonbend preview`'s "Save to rig" and its watch of the rig file: no save without
//! `--allow-write` or over a file that changed or does not load, a broken file reported with
//! the loader's message while the last good rig stays, and never a half-written rig or
//! backup, even when the server is killed mid-save.

use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::Duration;

use serde_json::{Value, json};

use crate::preview_api::{Server, text, walker_copy};
use crate::support::toonbend;

fn save(s: &Server, settings: Value) -> (u16, Value) {
    let (_, state) = s.get("/api/state");
    let state: Value = serde_json::from_slice(&state).unwrap();
    s.post_json(
        "/api/save",
        &json!({ "settings": settings, "generation": state["generation"] }),
    )
}

#[test]
fn save_needs_allow_write_and_an_unchanged_file() {
    let (_, rig) = walker_copy("preview-save");
    let original = std::fs::read(&rig).unwrap();
    {
        let s = Server::start(&rig, &[]);
        let (status, v) = save(&s, json!({"b-max": "30"}));
        assert_eq!(status, 403, "{v}");
        assert!(v["error"].as_str().unwrap().contains("--allow-write"));
        assert_eq!(std::fs::read(&rig).unwrap(), original);
    }
    let s = Server::start(&rig, &["--allow-write"]);
    let (status, v) = save(&s, json!({"b-max": "30", "smoothing": "paper", "sbend": true}));
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["not_saved"], json!(["--sbend"]));
    let backup = rig.with_file_name("walker.json.bak");
    assert_eq!(std::fs::read(&backup).unwrap(), original);
    let saved: Value = serde_json::from_slice(&std::fs::read(&rig).unwrap()).unwrap();
    assert_eq!(saved["bend"]["b_max_deg"], 30.0);
    assert_eq!(saved["bend"]["smoothing"], "paper");
    // Everything else as it was.
    let mut before: Value = serde_json::from_slice(&original).unwrap();
    before["bend"]["b_max_deg"] = json!(30.0);
    before["bend"]["smoothing"] = json!("paper");
    assert_eq!(saved, before);
    let o = toonbend(&["validate", rig.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));

    // The file changed on disk since it was loaded: refused, whatever the page says.
    let (_, state) = s.get("/api/state");
    let state: Value = serde_json::from_slice(&state).unwrap();
    let edited = text(&std::fs::read(&rig).unwrap()).replace("\"walk\"", "\"stroll\"");
    std::fs::write(&rig, &edited).unwrap();
    let (status, v) = s.post_json(
        "/api/save",
        &json!({ "settings": {"b-max": "20"}, "generation": state["generation"] }),
    );
    assert_eq!(status, 409, "{v}");
    assert_eq!(text(&std::fs::read(&rig).unwrap()), edited);
    // Once reloaded, a save goes through again.
    let mut clips = String::new();
    for _ in 0..40 {
        std::thread::sleep(Duration::from_millis(100));
        let (_, state) = s.get("/api/state");
        clips = text(&state);
        if clips.contains("stroll") {
            break;
        }
    }
    assert!(clips.contains("stroll"), "the edit was not reloaded: {clips}");
    let (status, v) = save(&s, json!({"b-max": "20"}));
    assert_eq!(status, 200, "{v}");
}

#[test]
fn a_broken_rig_file_is_reported_and_the_last_good_one_kept() {
    let (_, rig) = walker_copy("preview-broken");
    let s = Server::start(&rig, &["--allow-write"]);
    std::fs::write(&rig, "{ \"format\": \"toonbend/1\",\n  \"bones\": [").unwrap();
    let mut state = Value::Null;
    for _ in 0..40 {
        std::thread::sleep(Duration::from_millis(100));
        state = serde_json::from_slice(&s.get("/api/state").1).unwrap();
        if !state["error"].is_null() {
            break;
        }
    }
    let error = state["error"].as_str().expect("the error is reported");
    // The loader's own message, as `validate` prints it.
    let o = toonbend(&["validate", rig.to_str().unwrap()]);
    let validate = text(&o.stderr);
    assert_eq!(
        error,
        validate.lines().next().unwrap().trim_start_matches("error: ")
    );
    assert_eq!(state["generation"], 1, "the last good rig stays");
    assert_eq!(state["clips"][0]["name"], "walk");
    let (status, _) = s.post("/api/frame", &json!({ "frame": 3, "settings": {} }));
    assert_eq!(status, 200);
    // Nothing is saved over a file that does not load.
    let (status, _) = save(&s, json!({"b-max": "30"}));
    assert_eq!(status, 409);
}

#[test]
fn killed_while_saving_it_leaves_a_whole_rig_and_a_whole_backup() {
    let (_, rig) = walker_copy("preview-kill");
    let backup = rig.with_file_name("walker.json.bak");
    for delay_ms in [0u64, 3, 7, 15, 30] {
        let mut s = Server::start(&rig, &["--allow-write"]);
        let addr = s.addr;
        // Saves one after another until the server dies.
        let saver = std::thread::spawn(move || {
            for i in 0..200 {
                let body = json!({ "settings": {"b-max": (20 + i % 50).to_string()}, "generation": serde_json::Value::Null }).to_string();
                let Ok(mut c) = TcpStream::connect(addr) else {
                    return;
                };
                let state = format!("GET /api/state HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n");
                let _ = c.write_all(state.as_bytes());
                let mut reply = String::new();
                let _ = c.read_to_string(&mut reply);
                let generation = reply
                    .split("\"generation\":")
                    .nth(1)
                    .and_then(|r| r.split([',', '}']).next())
                    .and_then(|g| g.parse::<u64>().ok());
                let body = body.replace("null", &generation.unwrap_or(0).to_string());
                let Ok(mut c) = TcpStream::connect(addr) else {
                    return;
                };
                let post = format!(
                    "POST /api/save HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
                    body.len()
                );
                let _ = c.write_all(post.as_bytes());
                let _ = c.read_to_string(&mut String::new());
            }
        });
        std::thread::sleep(Duration::from_millis(50 + delay_ms * 11));
        s.kill();
        let _ = saver.join();
        // The backup appears with the first save; the rig is always there.
        for file in [&rig, &backup].into_iter().filter(|f| *f == &rig || f.exists()) {
            let o = toonbend(&["validate", file.to_str().unwrap()]);
            assert!(
                o.status.success(),
                "after a kill at {delay_ms}: {}",
                text(&o.stderr)
            );
        }
    }
    // Saves did happen, so the kills fell among them.
    assert!(backup.exists());
    let saved: Value = serde_json::from_slice(&std::fs::read(&rig).unwrap()).unwrap();
    assert!(
        saved["bend"]["b_max_deg"]
            .as_f64()
            .is_some_and(|b| (20.0..70.0).contains(&b))
    );
}
