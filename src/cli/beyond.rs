//! Flags for what `render` and `still` draw besides the character, beyond the paper: the line
//! of action over the frame and speed lines behind fast hands and feet.

use toonbend::geom::SpeedLineSettings;
use toonbend::render::RenderSettings;

/// `--overlay` and `--motion-lines`.
#[derive(Debug, Clone, clap::Args)]
pub struct OverlayArgs {
    /// Draw over the frame (may be given more than once): `line-of-action`, the curve from
    /// the supporting foot up the spine, as a translucent blue stroke.
    #[arg(long, value_name = "WHAT")]
    pub overlay: Vec<OverlayArg>,
    /// Speed lines: thin tapered lines trailing behind the fastest hands and feet along their
    /// path over the last four frames, longer and more of them the faster they move (made
    /// for stills; on every frame of a render too).
    #[arg(long)]
    pub motion_lines: bool,
}

/// `--overlay` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OverlayArg {
    /// The line of action.
    LineOfAction,
}

impl OverlayArgs {
    /// Whether any overlay is asked for.
    pub fn any(&self) -> bool {
        !self.overlay.is_empty() || self.motion_lines
    }

    /// Turns on in `settings` what the flags ask for.
    pub fn apply(&self, settings: &mut RenderSettings) {
        if self.overlay.contains(&OverlayArg::LineOfAction) {
            settings.overlays.line_of_action = true;
        }
        if self.motion_lines {
            settings.overlays.motion_lines = Some(SpeedLineSettings::default());
        }
    }
}
