//! `curves`: the paper's Figure 8, the interpolation curve with and without child influence.

use std::path::PathBuf;

use anyhow::Context;
use toonbend::encode::{PngCompression, encode_png};
use toonbend::figure::{CurvePlot, FigureError, plot_curves};

use super::fault::bad_input;
use super::output::{Size, check_extension, check_output, parse_size, write_file};

/// `toonbend curves -o FILE.png`.
#[derive(Debug, clap::Args)]
pub struct CurvesArgs {
    /// The PNG file to write.
    #[arg(short, long, value_name = "FILE.png")]
    output: PathBuf,
    /// Image size in pixels.
    #[arg(long, value_name = "WxH", default_value = "1200x900", value_parser = parse_size)]
    size: Size,
    /// Replace the output file if it exists.
    #[arg(long)]
    force: bool,
    /// Draw every curve (paper, sin2, smoothstep), each in its own colour.
    #[arg(long)]
    all_curves: bool,
    /// The child joint's threshold alpha, degrees.
    #[arg(long, value_name = "DEG", default_value_t = 60.0)]
    alpha: f32,
    /// The angle phi the limb turns at the child joint, degrees (the skew is alpha - phi).
    #[arg(long, value_name = "DEG", default_value_t = 40.0)]
    phi: f32,
}

pub fn curves(a: &CurvesArgs) -> anyhow::Result<()> {
    check_extension(&a.output, "png")?;
    check_output(&a.output, a.force)?;
    for (flag, v) in [("--alpha", a.alpha), ("--phi", a.phi)] {
        if !(v.is_finite() && (0.0..=180.0).contains(&v)) {
            return Err(bad_input(format!(
                "{flag} must be from 0 to 180 degrees, found {v}"
            )));
        }
    }
    let plot = CurvePlot {
        width: a.size.width,
        height: a.size.height,
        alpha_deg: a.alpha,
        phi_deg: a.phi,
        curves: if a.all_curves {
            CurvePlot::all_curves()
        } else {
            CurvePlot::default().curves
        },
        ..CurvePlot::default()
    };
    let pixmap = plot_curves(&plot).map_err(|e| match e {
        FigureError::BadSize { .. } => bad_input(format!("--size: {e}")),
        other => anyhow::Error::new(other).context("cannot draw the curves"),
    })?;
    let png = encode_png(&pixmap, PngCompression::default()).context("encoding the curves")?;
    write_file(&a.output, &png, a.force)?;
    super::messages::note(format_args!("wrote {}", a.output.display()));
    Ok(())
}
