//! `toonbend preview`'s server over real sockets: the settings read by the command line's own
//! parser (its messages for bad values), the frames `still` draws and the bends `inspect`
//! prints, fixed routes only, bounded requests, loopback by default. (Saving into the rig:
//! `preview_save.rs`.)

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use serde_json::{Value, json};

use crate::support::{root, scratch, toonbend};

/// A running `toonbend preview`, killed when dropped.
pub struct Server {
    child: Child,
    /// Where it listens.
    pub addr: SocketAddr,
    /// `http://ADDR/`.
    pub url: String,
}

impl Server {
    /// Starts `toonbend preview RIG --port 0 ARGS` and reads the address it prints.
    pub fn start(rig: &Path, args: &[&str]) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_toonbend"))
            .arg("preview")
            .arg(rig)
            .args(["--port", "0"])
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("the binary runs");
        let mut line = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        let url = line
            .split_whitespace()
            .find(|w| w.starts_with("http://"))
            .unwrap_or_else(|| panic!("no address in {line:?}"))
            .to_string();
        let addr = url
            .trim_start_matches("http://")
            .trim_end_matches('/')
            .parse()
            .unwrap_or_else(|e| panic!("{url}: {e}"));
        Server { child, addr, url }
    }

    /// Sends one raw request; returns the status and the body.
    pub fn raw(&self, request: &[u8]) -> (u16, Vec<u8>) {
        let mut s = TcpStream::connect(self.addr).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
        // A server may answer (413) before reading all of a large body, and close.
        let _ = s.write_all(request);
        let mut reply = Vec::new();
        let _ = s.read_to_end(&mut reply);
        let head_end = reply
            .windows(4)
            .position(|w| w == b"\r\n\r\n")
            .unwrap_or_else(|| panic!("no reply: {:?}", String::from_utf8_lossy(&reply)));
        let head = String::from_utf8_lossy(&reply[..head_end]).into_owned();
        let status = head.split_whitespace().nth(1).unwrap().parse().unwrap();
        let body = &reply[head_end + 4..];
        let chunked = head.to_ascii_lowercase().contains("transfer-encoding: chunked");
        (status, if chunked { dechunk(body) } else { body.to_vec() })
    }

    /// `GET path`.
    pub fn get(&self, path: &str) -> (u16, Vec<u8>) {
        self.raw(
            format!(
                "GET {path} HTTP/1.1\r\nHost: {}\r\nConnection: close\r\n\r\n",
                self.addr
            )
            .as_bytes(),
        )
    }

    /// `POST path` with a JSON body.
    pub fn post(&self, path: &str, body: &Value) -> (u16, Vec<u8>) {
        let body = body.to_string();
        self.raw(
            format!(
                "POST {path} HTTP/1.1\r\nHost: {}\r\nConnection: close\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
                self.addr,
                body.len()
            )
            .as_bytes(),
        )
    }

    /// A POST whose answer is JSON.
    pub fn post_json(&self, path: &str, body: &Value) -> (u16, Value) {
        let (status, bytes) = self.post(path, body);
        (status, serde_json::from_slice(&bytes).unwrap())
    }

    /// Kills the server now (as a crash or a kill -9 would).
    pub fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        self.kill();
    }
}

/// `toonbend still RIG --frame FRAME FLAGS -o OUT --force`, which must succeed.
pub fn still(rig: &Path, frame: usize, flags: &[&str], out: &Path) {
    let frame = frame.to_string();
    let mut args = vec![
        "still",
        rig.to_str().unwrap(),
        "--frame",
        &frame,
        "-o",
        out.to_str().unwrap(),
        "--force",
    ];
    args.extend_from_slice(flags);
    let o = toonbend(&args);
    assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
}

/// A chunked body put together.
fn dechunk(mut body: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    loop {
        let line_end = body
            .windows(2)
            .position(|w| w == b"\r\n")
            .expect("a chunk size line");
        let size = usize::from_str_radix(std::str::from_utf8(&body[..line_end]).unwrap().trim(), 16).unwrap();
        if size == 0 {
            return out;
        }
        out.extend_from_slice(&body[line_end + 2..line_end + 2 + size]);
        body = &body[line_end + 4 + size..];
    }
}

/// A copy of the walker in a fresh directory.
pub fn walker_copy(test: &str) -> (PathBuf, PathBuf) {
    let dir = scratch(test);
    let rig = dir.join("walker.json");
    std::fs::copy(root().join("examples/walk_cycle/walker.json"), &rig).unwrap();
    (dir, rig)
}

/// Bytes as text, for messages.
pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn it_listens_on_loopback_and_serves_only_its_routes() {
    let (_, rig) = walker_copy("preview-routes");
    let s = Server::start(&rig, &[]);
    assert!(s.addr.ip().is_loopback(), "{}", s.addr);
    let (status, page) = s.get("/");
    assert_eq!(status, 200);
    assert!(text(&page).contains("<canvas id=\"bent\""));
    for asset in ["/page.js?v=1", "/plot.js", "/page.css"] {
        assert_eq!(s.get(asset).0, 200, "{asset}");
    }
    for path in [
        "/walker.json",
        "/../walker.json",
        "/api/../../etc/passwd",
        "/page.js/x",
        "/api",
    ] {
        assert_eq!(s.get(path).0, 404, "{path}");
    }
    assert_eq!(s.get("/api/frame").0, 405);
    let (status, state) = s.get("/api/state");
    assert_eq!(status, 200);
    let state: Value = serde_json::from_slice(&state).unwrap();
    assert_eq!(state["first_clip"], "walk");
    assert_eq!(state["clips"][0]["frames"], 28);
    assert_eq!(state["allow_write"], false);
    // A name that points here from elsewhere is not this server's.
    let (status, _) = s.raw(b"GET /api/state HTTP/1.1\r\nHost: evil.example\r\nConnection: close\r\n\r\n");
    assert_eq!(status, 403);
}

#[test]
fn requests_are_bounded_and_posts_are_json() {
    let (_, rig) = walker_copy("preview-limits");
    let s = Server::start(&rig, &[]);
    let big = json!({ "settings": {}, "pad": "x".repeat(70 * 1024) });
    let (status, body) = s.post("/api/bends", &big);
    assert_eq!(status, 413, "{}", text(&body));
    // Bodies without a length are bounded as they are read.
    let chunk = "x".repeat(8192);
    let mut chunked = format!(
        "POST /api/bends HTTP/1.1\r\nHost: {}\r\nConnection: close\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n",
        s.addr
    );
    for _ in 0..10 {
        chunked += &format!("{:x}\r\n{chunk}\r\n", chunk.len());
    }
    chunked += "0\r\n\r\n";
    assert_eq!(s.raw(chunked.as_bytes()).0, 413);
    let form = format!(
        "POST /api/bends HTTP/1.1\r\nHost: {}\r\nConnection: close\r\nContent-Type: text/plain\r\nContent-Length: 2\r\n\r\n{{}}",
        s.addr
    );
    assert_eq!(s.raw(form.as_bytes()).0, 415);
    let (status, v) = s.post_json("/api/bends", &json!([1, 2]));
    assert_eq!(
        (status, v["error"].as_str()),
        (400, Some("expected a JSON object"))
    );
    let (status, body) = s.raw(
        format!(
            "POST /api/bends HTTP/1.1\r\nHost: {}\r\nConnection: close\r\nContent-Type: application/json\r\nContent-Length: 5\r\n\r\n{{{{{{{{{{",
            s.addr
        )
        .as_bytes(),
    );
    assert_eq!(status, 400, "{}", text(&body));
    // The server is still there after all that.
    assert_eq!(s.get("/api/state").0, 200);
}

/// What `toonbend still` says of `flags`, without its `error: `.
fn still_error(flags: &[&str]) -> String {
    let mut args = vec![
        "still",
        "builtin:walker",
        "--frame",
        "0",
        "-o",
        "/nonexistent/x.png",
    ];
    args.extend_from_slice(flags);
    let o = toonbend(&args);
    assert_eq!(o.status.code(), Some(2), "{flags:?}");
    let err = text(&o.stderr);
    err.lines()
        .next()
        .unwrap()
        .trim_start_matches("error: ")
        .to_string()
}

#[test]
fn bad_settings_are_refused_with_the_command_lines_messages() {
    let (_, rig) = walker_copy("preview-settings");
    let s = Server::start(&rig, &[]);
    for (settings, flags) in [
        (json!({"b-max": "200"}), vec!["--b-max", "200"]),
        (json!({"v-max": "-3"}), vec!["--v-max", "-3"]),
        (json!({"hyper-blend": "91"}), vec!["--hyper-blend", "91"]),
        (json!({"size": "0x9"}), vec!["--size", "0x9"]),
    ] {
        let (status, v) = s.post_json("/api/bends", &json!({ "settings": settings }));
        assert_eq!(status, 400, "{settings}");
        assert_eq!(v["error"].as_str().unwrap(), still_error(&flags), "{settings}");
        let (status, _) = s.post_json("/api/frame", &json!({ "frame": 0, "settings": settings }));
        assert_eq!(status, 400, "{settings}");
    }
    // clap's own message for a word it does not know, and for a number that is not one.
    for (settings, flags) in [
        (json!({"smoothing": "wobbly"}), vec!["--smoothing", "wobbly"]),
        (json!({"b-max": "lots"}), vec!["--b-max", "lots"]),
        (json!({"motion-space": "moon"}), vec!["--motion-space", "moon"]),
    ] {
        let (status, v) = s.post_json("/api/bends", &json!({ "settings": settings }));
        assert_eq!(status, 400);
        assert_eq!(v["error"].as_str().unwrap(), still_error(&flags), "{settings}");
    }
    let (status, v) = s.post_json(
        "/api/bends",
        &json!({ "settings": {"curve": "table:/etc/hostname"} }),
    );
    assert_eq!(status, 400);
    assert!(
        v["error"]
            .as_str()
            .unwrap()
            .contains("cannot be named from the preview")
    );
    let (status, v) = s.post_json("/api/frame", &json!({ "frame": 28, "settings": {} }));
    assert_eq!(
        (status, v["error"].as_str()),
        (400, Some("frame 28: the clip \"walk\" has frames 0 to 27"))
    );
    let (status, v) = s.post_json("/api/bends", &json!({ "clip": "moonwalk", "settings": {} }));
    assert_eq!(status, 400, "{v}");
}

#[test]
fn settings_give_the_frames_still_draws_and_the_bends_inspect_prints() {
    let (dir, rig) = walker_copy("preview-frames");
    let s = Server::start(&rig, &[]);
    let (status, png) = s.post(
        "/api/frame",
        &json!({ "frame": 8, "view": "bent", "settings": {"b-max": "30", "sbend": true} }),
    );
    assert_eq!(status, 200);
    let out = dir.join("still.png");
    still(&rig, 8, &["--b-max", "30", "--sbend"], &out);
    let decode = |bytes: &[u8]| image::load_from_memory(bytes).unwrap().to_rgba8();
    assert!(
        decode(&png) == decode(&std::fs::read(&out).unwrap()),
        "the preview's frame is not still's"
    );
    // The straight half is still's --straight.
    let (_, straight) = s.post(
        "/api/frame",
        &json!({ "frame": 8, "view": "straight", "settings": {"b-max": "30"} }),
    );
    still(&rig, 8, &["--straight"], &out);
    assert!(decode(&straight) == decode(&std::fs::read(&out).unwrap()));

    // The plot's numbers are inspect's.
    let (status, bends) = s.post_json(
        "/api/bends",
        &json!({ "clip": "run", "settings": {"b-max": "30"} }),
    );
    assert_eq!(status, 200);
    let o = toonbend(&[
        "inspect",
        rig.to_str().unwrap(),
        "--clip",
        "run",
        "--b-max",
        "30",
        "--format",
        "json",
    ]);
    let rows: Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = rows.as_array().unwrap();
    assert!(!rows.is_empty());
    for row in rows {
        let bone = bends["bones"]
            .as_array()
            .unwrap()
            .iter()
            .find(|b| b["bone"] == row["bone"])
            .unwrap_or_else(|| panic!("{} not plotted", row["bone"]));
        let f = &bone["frames"][row["frame"].as_u64().unwrap() as usize];
        let (ours, theirs) = (f["bend_deg"].as_f64().unwrap(), row["bend_deg"].as_f64().unwrap());
        assert!((ours - theirs).abs() < 0.002, "{row}: {ours}");
        assert_eq!(f["kind"], row["kind"]);
    }
    assert_eq!(bends["flags"], "--b-max 30");
    assert_eq!(bends["rig_fields"]["bend"], json!({"b_max_deg": 30.0}));
    // Pops are where `inspect --summary` counts them.
    let o = toonbend(&[
        "inspect",
        rig.to_str().unwrap(),
        "--clip",
        "run",
        "--smoothing",
        "none",
        "--summary",
        "--format",
        "json",
    ]);
    let summary: Value = serde_json::from_slice(&o.stdout).unwrap();
    let (_, raw) = s.post_json(
        "/api/bends",
        &json!({ "clip": "run", "settings": {"smoothing": "none"} }),
    );
    let mut total = 0;
    for row in summary.as_array().unwrap() {
        let bone = raw["bones"]
            .as_array()
            .unwrap()
            .iter()
            .find(|b| b["bone"] == row["bone"])
            .unwrap();
        assert_eq!(
            bone["pops"].as_array().unwrap().len() as u64,
            row["pops"].as_u64().unwrap(),
            "{row}"
        );
        total += row["pops"].as_u64().unwrap();
    }
    assert!(
        total > 0,
        "the unsmoothed run should pop somewhere for this to test anything"
    );
}

#[test]
fn another_host_is_warned_of_and_bad_arguments_refused_before_listening() {
    let (_, rig) = walker_copy("preview-host");
    let mut child = Command::new(env!("CARGO_BIN_EXE_toonbend"))
        .args([
            "preview",
            rig.to_str().unwrap(),
            "--port",
            "0",
            "--host",
            "0.0.0.0",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut warning = String::new();
    BufReader::new(child.stderr.take().unwrap())
        .read_line(&mut warning)
        .unwrap();
    let _ = child.kill();
    let _ = child.wait();
    assert!(
        warning.starts_with("warning: listening on 0.0.0.0: other machines can reach the preview"),
        "{warning}"
    );
    let o = toonbend(&["preview", rig.to_str().unwrap(), "--clip", "wlak", "--port", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("unknown clip \"wlak\" (did you mean \"walk\"?)"),
        "{}",
        text(&o.stderr)
    );
    let o = toonbend(&["preview", "builtin:walker", "--allow-write", "--port", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("builtin:walker has no file to write"));
}
