//! `toonbend preview RIG`: a local web page that plays a clip straight and bent side by side,
//! with a control for every look flag, each limb's bends plotted, the rig file watched, and
//! (with `--allow-write`) the settings saved into it.

mod controls;
mod draw;
mod page;
mod routes;
mod save;
mod server;
mod settings;
mod state;

use std::io::Write as _;
use std::net::IpAddr;
use std::path::PathBuf;
use std::sync::Arc;

use super::common::choose_clip;
use super::fault::bad_input;
use super::messages::warn;

/// `toonbend preview RIG`.
#[derive(Debug, clap::Args)]
pub struct PreviewArgs {
    /// The rig file (or `builtin:walker`); watched, and reloaded when it is saved.
    rig: PathBuf,
    /// The clip shown first (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// The port (0: any free one; the address is printed).
    #[arg(long, value_name = "N", default_value_t = 8470)]
    port: u16,
    /// Open the page in the default browser.
    #[arg(long)]
    open: bool,
    /// The address to listen on. Anything but loopback lets other machines drive the
    /// preview (and, with --allow-write, write the rig file).
    #[arg(long, value_name = "H", default_value = "127.0.0.1")]
    host: IpAddr,
    /// Let the page's "Save to rig" write the settings into the rig file (after a backup,
    /// RIG.bak).
    #[arg(long)]
    allow_write: bool,
}

pub fn preview(a: &PreviewArgs) -> anyhow::Result<()> {
    let loaded = state::Preview::read(&a.rig)?;
    let clip = choose_clip(&loaded.0, a.clip.as_deref(), &a.rig)?;
    let first_clip = loaded.0.clip(clip).name().to_string();
    let preview = state::Preview::new(&a.rig, loaded, a.allow_write, first_clip);
    if a.allow_write && preview.is_builtin() {
        return Err(bad_input("--allow-write: builtin:walker has no file to write"));
    }
    if !a.host.is_loopback() {
        warn(format_args!(
            "listening on {}: other machines can reach the preview{}",
            a.host,
            if a.allow_write {
                " and write the rig file"
            } else {
                ""
            }
        ));
    }
    let bound = server::bind(a.host, a.port)?;
    let url = format!("http://{}/", bound.addr);
    {
        let mut out = std::io::stdout().lock();
        writeln!(out, "toonbend preview: {url} (Ctrl-C stops it)")?;
        out.flush()?;
    }
    if a.open {
        open_browser(&url);
    }
    let preview = Arc::new(preview);
    preview.watch();
    bound.serve(preview);
    Ok(())
}

/// Asks the desktop to open `url`; a desktop that cannot is told on stderr, the server goes on.
fn open_browser(url: &str) {
    let (program, args): (&str, Vec<&str>) = if cfg!(target_os = "macos") {
        ("open", vec![url])
    } else if cfg!(windows) {
        ("cmd", vec!["/C", "start", "", url])
    } else {
        ("xdg-open", vec![url])
    };
    if let Err(e) = std::process::Command::new(program)
        .args(&args)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
    {
        warn(format_args!(
            "--open: cannot start {program} ({e}); open {url} by hand"
        ));
    }
}
