//! The HTTP side: a tiny_http server on the address asked (loopback by default), a few
//! threads taking requests, every request checked before a route sees it: its body bounded,
//! its `Host` one of ours (a page elsewhere cannot reach the API through a name that points
//! here), its POSTs JSON (so a form on another site cannot send one without the browser
//! asking first, which this server never allows), and a panic answered as an error.

use std::io::Read;
use std::net::{IpAddr, SocketAddr};
use std::panic::AssertUnwindSafe;
use std::sync::Arc;

use super::routes::{self, Method, Reply};
use super::state::Preview;

/// The largest request body read: settings are a few hundred bytes.
pub const MAX_BODY: usize = 64 * 1024;

/// Threads answering requests: a frame being drawn does not hold up the page's other calls.
const WORKERS: usize = 4;

/// A server bound and not yet serving.
pub struct Bound {
    server: Arc<tiny_http::Server>,
    /// Where it listens (the port chosen, when 0 was asked).
    pub addr: SocketAddr,
}

/// Binds `host:port`.
pub fn bind(host: IpAddr, port: u16) -> anyhow::Result<Bound> {
    let server = tiny_http::Server::http(SocketAddr::new(host, port))
        .map_err(|e| anyhow::anyhow!("cannot listen on {host}:{port}: {e}"))?;
    let addr = server
        .server_addr()
        .to_ip()
        .ok_or_else(|| anyhow::anyhow!("the server has no IP address"))?;
    Ok(Bound {
        server: Arc::new(server),
        addr,
    })
}

impl Bound {
    /// Answers requests on [`WORKERS`] threads; returns when they stop (never, unless the
    /// listening socket fails).
    pub fn serve(self, preview: Arc<Preview>) {
        let workers: Vec<_> = (0..WORKERS)
            .map(|i| {
                let server = Arc::clone(&self.server);
                let preview = Arc::clone(&preview);
                let addr = self.addr;
                std::thread::Builder::new()
                    .name(format!("toonbend-http-{i}"))
                    .spawn(move || {
                        while let Ok(request) = server.recv() {
                            answer(&preview, addr, request);
                        }
                    })
                    .expect("a thread to answer requests")
            })
            .collect();
        for w in workers {
            let _ = w.join();
        }
    }
}

fn answer(preview: &Arc<Preview>, addr: SocketAddr, mut request: tiny_http::Request) {
    let reply = match read(&mut request, addr) {
        Ok((method, path, body)) => {
            std::panic::catch_unwind(AssertUnwindSafe(|| routes::handle(preview, method, &path, &body)))
                .unwrap_or_else(|_| Reply::error(500, "internal error (the preview goes on)"))
        }
        Err(reply) => reply,
    };
    let mut response = tiny_http::Response::from_data(reply.body.as_slice())
        .with_status_code(reply.status)
        .with_header(header("Content-Type", reply.content_type))
        .with_header(header("Cache-Control", "no-store"))
        .with_header(header("X-Content-Type-Options", "nosniff"));
    if reply.content_type.starts_with("text/html") {
        // The page loads its own script and style, and nothing from anywhere else.
        response = response.with_header(header(
            "Content-Security-Policy",
            "default-src 'self'; img-src 'self' blob: data:; connect-src 'self'",
        ));
    }
    // A browser that went away is no error of ours.
    let _ = request.respond(response);
}

fn header(name: &str, value: &str) -> tiny_http::Header {
    tiny_http::Header::from_bytes(name.as_bytes(), value.as_bytes()).expect("ASCII header")
}

fn header_value<'r>(request: &'r tiny_http::Request, name: &str) -> Option<&'r str> {
    request
        .headers()
        .iter()
        .find(|h| h.field.as_str().as_str().eq_ignore_ascii_case(name))
        .map(|h| h.value.as_str())
}

/// The request's method, path (its query dropped) and body, or the refusal.
fn read(request: &mut tiny_http::Request, addr: SocketAddr) -> Result<(Method, String, Vec<u8>), Reply> {
    if let Some(host) = header_value(request, "Host")
        && !is_our_host(host, addr)
    {
        return Err(Reply::error(403, format!("Host {host}: not this server")));
    }
    let method = match request.method() {
        tiny_http::Method::Get => Method::Get,
        tiny_http::Method::Post => Method::Post,
        _ => Method::Other,
    };
    let path = request.url().split(['?', '#']).next().unwrap_or("/").to_string();
    if method != Method::Post {
        return Ok((method, path, Vec::new()));
    }
    let json = header_value(request, "Content-Type")
        .is_some_and(|t| t.trim().to_ascii_lowercase().starts_with("application/json"));
    if !json {
        return Err(Reply::error(415, "expected Content-Type: application/json"));
    }
    if request.body_length().is_some_and(|n| n > MAX_BODY) {
        return Err(too_large());
    }
    let mut body = Vec::new();
    request
        .as_reader()
        .take(MAX_BODY as u64 + 1)
        .read_to_end(&mut body)
        .map_err(|e| Reply::error(400, format!("cannot read the request: {e}")))?;
    if body.len() > MAX_BODY {
        return Err(too_large());
    }
    Ok((method, path, body))
}

fn too_large() -> Reply {
    Reply::error(413, format!("the request body is above {} KiB", MAX_BODY / 1024))
}

/// Whether a `Host` header names this server: its address, or `localhost` when it listens
/// on loopback; any name when it listens on every address (`--host 0.0.0.0`, where the
/// user chose to be reached by any name).
pub fn is_our_host(host: &str, addr: SocketAddr) -> bool {
    if addr.ip().is_unspecified() {
        return true;
    }
    let name = match host.rsplit_once(':') {
        Some((name, port)) if !name.is_empty() && !port.contains(']') => {
            if port != addr.port().to_string() {
                return false;
            }
            name
        }
        _ => host,
    };
    let name = name.trim_start_matches('[').trim_end_matches(']');
    if name.eq_ignore_ascii_case("localhost") {
        return addr.ip().is_loopback();
    }
    name.parse::<IpAddr>().is_ok_and(|ip| ip == addr.ip())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_our_own_names_are_hosts() {
        let a: SocketAddr = "127.0.0.1:8123".parse().unwrap();
        assert!(is_our_host("127.0.0.1:8123", a));
        assert!(is_our_host("localhost:8123", a));
        assert!(is_our_host("LOCALHOST:8123", a));
        assert!(!is_our_host("localhost:9999", a));
        assert!(!is_our_host("evil.example:8123", a));
        assert!(!is_our_host("evil.example", a));
        assert!(!is_our_host("10.0.0.1:8123", a));
        let v6: SocketAddr = "[::1]:80".parse().unwrap();
        assert!(is_our_host("[::1]:80", v6));
        assert!(is_our_host("localhost:80", v6));
        let any: SocketAddr = "0.0.0.0:80".parse().unwrap();
        assert!(is_our_host("my-laptop.local:80", any));
    }
}
