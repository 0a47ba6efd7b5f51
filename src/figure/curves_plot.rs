//! Draws the Figure 8 curves ([`CurvePlot`]) with plotters into an RGB buffer or a pixmap.
//!
//! plotters' bitmap backend draws lines without anti-aliasing, so the plot is drawn at twice
//! the size and averaged down: smooth curves and text for the cost of four times the pixels.

use std::sync::Once;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use tiny_skia::Pixmap;

use super::curves::{CurvePlot, CurveSeries};
use super::error::{FigureError, new_pixmap};
use crate::bend::Curve;

/// The family name the shipped font is registered under in plotters.
const FONT_FAMILY: &str = "toonbend-ubuntu-light";
/// Supersampling factor.
const SS: u32 = 2;

static REGISTER: Once = Once::new();

fn register_font() {
    REGISTER.call_once(|| {
        // The bytes are a constant of a dependency that the text module's tests parse.
        let _ = plotters::style::register_font(
            FONT_FAMILY,
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

const PAPER: RGBColor = RGBColor(0xf6, 0xf1, 0xe7);
const PANEL: RGBColor = RGBColor(0xfd, 0xfb, 0xf6);
const INK: RGBColor = RGBColor(0x1d, 0x1a, 0x1f);
const MUTED: RGBColor = RGBColor(0x6d, 0x64, 0x59);
const GRID: RGBColor = RGBColor(0xe4, 0xdc, 0xcd);
const QUADRANT: RGBColor = RGBColor(0xb9, 0xad, 0x98);

/// The solid colour of a curve, and the colour of its dashed standard form.
fn colours(curve: Curve, several: bool) -> (RGBColor, RGBColor) {
    let solid = match curve {
        Curve::Paper => RGBColor(0xc8, 0x3c, 0x30),
        Curve::Sin2 => RGBColor(0x2f, 0x4b, 0x8f),
        Curve::Smoothstep => RGBColor(0x3a, 0x7d, 0x44),
        Curve::Table(_) => RGBColor(0x8a, 0x4f, 0x9e),
    };
    // With one curve the standard is dark ink, as in the paper; with several it takes the
    // curve's colour so that each pair reads together.
    (solid, if several { solid } else { INK })
}

fn plot_error<E: std::fmt::Debug>(e: E) -> FigureError {
    FigureError::Plot(format!("{e:?}"))
}

/// The Figure 8 plot as an RGB buffer of `width * height * 3` bytes, rows top to bottom.
///
/// # Errors
/// What [`CurvePlot::check`] refuses, or [`FigureError::Plot`].
pub fn plot_curves_rgb(plot: &CurvePlot) -> Result<Vec<u8>, FigureError> {
    plot.check()?;
    register_font();
    let (w, h) = (plot.width * SS, plot.height * SS);
    let mut big = vec![0u8; (w as usize) * (h as usize) * 3];
    {
        let root = BitMapBackend::with_buffer(&mut big, (w, h)).into_drawing_area();
        draw_into(&root, plot).map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    Ok(downsample(&big, w as usize, h as usize, SS as usize))
}

/// The Figure 8 plot as an opaque pixmap of `width` x `height`, for
/// [`encode_png`](crate::encode::encode_png).
///
/// # Errors
/// As [`plot_curves_rgb`].
pub fn plot_curves(plot: &CurvePlot) -> Result<Pixmap, FigureError> {
    let rgb = plot_curves_rgb(plot)?;
    let mut pixmap = new_pixmap(plot.width, plot.height)?;
    // Opaque, so premultiplied and straight colour agree.
    for (px, c) in pixmap.data_mut().chunks_exact_mut(4).zip(rgb.chunks_exact(3)) {
        px.copy_from_slice(&[c[0], c[1], c[2], 255]);
    }
    Ok(pixmap)
}

/// Pixel sizes scaled to the output: `k` is 1 at 1200 px wide.
struct Scale {
    k: f64,
}

impl Scale {
    fn px(&self, v: f64) -> u32 {
        (v * self.k).round().max(1.0) as u32
    }
    fn font(&self, v: f64) -> TextStyle<'static> {
        (FONT_FAMILY, v * self.k).into_font().color(&INK)
    }
}

type PlotResult = Result<(), DrawingAreaErrorKind<<BitMapBackend<'static> as DrawingBackend>::ErrorType>>;

fn draw_into(root: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>, plot: &CurvePlot) -> PlotResult {
    let (w, h) = root.dim_in_pixel();
    let s = Scale {
        k: f64::from(w.min(h * 4 / 3)) / 1200.0,
    };
    root.fill(&PAPER)?;
    let several = plot.curves.len() > 1;
    let head_h = if several { 134.0 } else { 100.0 };
    let (head, body) = root.split_vertically(s.px(head_h));
    draw_header(&head, plot, several, &s)?;

    let series = plot.series();
    let panels = body.split_evenly((2, 1));
    for (row, (panel, bias)) in panels.iter().zip([1.0f32, -1.0]).enumerate() {
        let skew = signed_deg(plot.skew(bias).to_degrees());
        let caption = if bias > 0.0 {
            format!("child_bias +1, a joint that favours concave bends (ankle, elbow): skew {skew}")
        } else {
            format!("child_bias \u{2212}1, a joint that favours convex bends (knee): skew {skew}")
        };
        let bottom = row == 1;
        let mut chart = ChartBuilder::on(panel)
            .margin_left(s.px(24.0))
            .margin_right(s.px(96.0))
            .margin_top(s.px(6.0))
            .margin_bottom(s.px(if bottom { 12.0 } else { 20.0 }))
            .caption(caption, s.font(23.0))
            .x_label_area_size(s.px(if bottom { 78.0 } else { 40.0 }))
            .y_label_area_size(s.px(84.0))
            .build_cartesian_2d(
                Ticked::new(0.0, 360.0, 0.0, 45.0),
                Ticked::new(-1.12, 1.12, -1.0, 0.5),
            )?;
        chart.plotting_area().fill(&PANEL)?;
        let mut mesh = chart.configure_mesh();
        mesh.bold_line_style(GRID.stroke_width(s.px(1.0)))
            .light_line_style(TRANSPARENT)
            .axis_style(MUTED.stroke_width(s.px(1.5)))
            .label_style(s.font(19.0))
            .axis_desc_style(s.font(21.0))
            .set_all_tick_mark_size(s.px(6.0))
            .x_label_formatter(&|v| format!("{v:.0}\u{b0}"))
            .y_label_formatter(&|v| signed(*v))
            .y_desc("raw");
        if bottom {
            mesh.x_desc(
                "\u{3b8} (theta): direction of the end joint's motion, from the bone toward its front",
            );
        }
        mesh.draw()?;
        draw_panel(root, &mut chart, &series, bias, several, &s)?;
    }
    Ok(())
}

/// `+0.5`, `0`, `\u{2212}1.0`: signed, with a true minus.
fn signed(v: f64) -> String {
    if v.abs() < 1e-9 {
        "0".to_string()
    } else if v > 0.0 {
        format!("+{v:.1}")
    } else {
        format!("\u{2212}{:.1}", -v)
    }
}

fn signed_deg(v: f32) -> String {
    if v.abs() < 0.05 {
        "0\u{b0}".to_string()
    } else if v > 0.0 {
        format!("+{v:.0}\u{b0}")
    } else {
        format!("\u{2212}{:.0}\u{b0}", -v)
    }
}

/// The title and a legend in the header, so that nothing covers the curves.
fn draw_header(
    head: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    plot: &CurvePlot,
    several: bool,
    s: &Scale,
) -> PlotResult {
    let title = if several {
        "Bend interpolation curves: raw against the direction of motion \u{3b8}, every curve"
    } else {
        "Bend interpolation curve: raw against the direction of motion \u{3b8}"
    };
    let left = s.px(36.0) as i32;
    head.draw(&Text::new(title, (left, s.px(20.0) as i32), s.font(34.0)))?;
    let font = super::text::Font::ubuntu_light();
    let note_px = 20.0;
    let note = s.font(note_px).color(&MUTED);
    let text_w = |t: &str| font.measure(t, (note_px * s.k) as f32).ceil() as i32;
    let sample_w = s.px(44.0) as i32;
    let space = s.px(12.0) as i32;
    let mut x = left;
    let y = s.px(74.0) as i32;
    let (solid, dashed) = if several {
        (MUTED, MUTED)
    } else {
        colours(Curve::Paper, false)
    };
    let dashed_style = dashed.stroke_width(s.px(2.5));
    head.draw(&DashedPathElement::new(
        vec![(x, y), (x + sample_w, y)],
        s.px(9.0),
        s.px(6.0),
        dashed_style,
    ))?;
    x += sample_w + space;
    let first = "standard curve (no child)";
    head.draw(&Text::new(first, (x, y - s.px(4.0) as i32), note.clone()))?;
    x += text_w(first) + 3 * space;
    head.draw(&PathElement::new(
        vec![(x, y), (x + sample_w, y)],
        solid.stroke_width(s.px(3.5)),
    ))?;
    x += sample_w + space;
    let second = format!(
        "with child influence: alpha = {:.0}\u{b0}, phi = {:.0}\u{b0}, skew = \u{b1}(alpha \u{2212} phi) while phi < alpha",
        plot.alpha_deg, plot.phi_deg
    );
    head.draw(&Text::new(second, (x, y - s.px(4.0) as i32), note.clone()))?;
    if several {
        let y = s.px(108.0) as i32;
        let mut x = left;
        for &curve in &plot.curves {
            let (c, _) = colours(curve, true);
            head.draw(&Rectangle::new(
                [(x, y - s.px(7.0) as i32), (x + sample_w, y + s.px(7.0) as i32)],
                c.filled(),
            ))?;
            x += sample_w + space;
            let name = curve_label(curve);
            head.draw(&Text::new(name, (x, y - s.px(4.0) as i32), note.clone()))?;
            x += text_w(name) + 3 * space;
        }
    }
    Ok(())
}

fn curve_label(curve: Curve) -> &'static str {
    match curve {
        Curve::Paper => "paper: (1 \u{2212} cos 4\u{3b3}) / 2",
        Curve::Sin2 => "sin2: |sin 2\u{3b3}|",
        Curve::Smoothstep => "smoothstep",
        Curve::Table(_) => "table",
    }
}

/// A linear axis with ticks every `step` from `first`: plotters' own float axes choose ticks
/// of 1, 2 or 5 times a power of ten, and degrees read best in steps of 45.
#[derive(Clone, Debug)]
struct Ticked {
    lo: f64,
    hi: f64,
    first: f64,
    step: f64,
}

impl Ticked {
    fn new(lo: f64, hi: f64, first: f64, step: f64) -> Ticked {
        Ticked { lo, hi, first, step }
    }
}

impl Ranged for Ticked {
    type ValueType = f64;
    type FormatOption = DefaultFormatting;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let t = (value - self.lo) / (self.hi - self.lo);
        (f64::from(limit.0) + t * f64::from(limit.1 - limit.0)).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            return Vec::new();
        }
        let mut v = self.first;
        let mut out = Vec::new();
        while v <= self.hi + 1e-9 {
            out.push(v);
            v += self.step;
        }
        out
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

type Chart<'a, 'b> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<Ticked, Ticked>>;

fn draw_panel<'a>(
    root: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    chart: &mut Chart<'a, 'a>,
    series: &[CurveSeries],
    bias: f32,
    several: bool,
    s: &Scale,
) -> PlotResult {
    // Quadrant marks and the zero line under the curves.
    for q in [90.0, 180.0, 270.0] {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(q, -1.12), (q, 1.12)],
            QUADRANT.stroke_width(s.px(2.0)),
        )))?;
    }
    chart.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, 0.0), (360.0, 0.0)],
        INK.stroke_width(s.px(1.5)),
    )))?;
    // Which side is which, in the right margin where no curve passes.
    let note = s.font(19.0).color(&MUTED);
    let gap_x = s.px(10.0) as i32;
    for (label, y) in [("convex", 0.5), ("concave", -0.5)] {
        let (x, py) = chart.backend_coord(&(360.0, y));
        root.draw(&Text::new(
            label,
            (x + gap_x, py - s.px(9.0) as i32),
            note.clone(),
        ))?;
    }

    let dash = s.px(11.0);
    let gap = s.px(8.0);
    let picked: Vec<&CurveSeries> = series.iter().filter(|sr| sr.child_bias == bias).collect();
    let n = picked.len() as f64;
    for (i, sr) in picked.into_iter().enumerate() {
        let (solid, dashed) = colours(sr.curve, several);
        // With several curves each is thinner than the one before, so curves that coincide
        // (the paper's and the smoothstep) still show both colours.
        let widen = if several {
            1.0 + 0.45 * (n - 1.0 - i as f64)
        } else {
            1.0
        };
        chart.draw_series(DashedLineSeries::new(
            sr.standard.iter().copied(),
            dash,
            gap,
            dashed.stroke_width(s.px(2.5 * widen)),
        ))?;
        chart.draw_series(LineSeries::new(
            sr.with_child.iter().copied(),
            solid.stroke_width(s.px(3.5 * widen)),
        ))?;
    }
    Ok(())
}

/// Averages `factor` x `factor` blocks of an RGB image.
fn downsample(rgb: &[u8], w: usize, h: usize, factor: usize) -> Vec<u8> {
    let (ow, oh) = (w / factor, h / factor);
    let mut out = vec![0u8; ow * oh * 3];
    let n = (factor * factor) as u32;
    for y in 0..oh {
        for x in 0..ow {
            for ch in 0..3 {
                let mut sum = 0u32;
                for dy in 0..factor {
                    for dx in 0..factor {
                        sum += u32::from(rgb[((y * factor + dy) * w + x * factor + dx) * 3 + ch]);
                    }
                }
                out[(y * ow + x) * 3 + ch] = ((sum + n / 2) / n) as u8;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn downsampling_averages_blocks() {
        let rgb = [0, 0, 0, 255, 255, 255, 100, 100, 100, 101, 101, 101];
        assert_eq!(downsample(&rgb, 2, 2, 2), vec![114, 114, 114]);
    }

    /// Pixels of the plot near a colour.
    fn count_near(rgb: &[u8], c: RGBColor, tol: u8) -> usize {
        rgb.chunks_exact(3)
            .filter(|p| p[0].abs_diff(c.0) <= tol && p[1].abs_diff(c.1) <= tol && p[2].abs_diff(c.2) <= tol)
            .count()
    }

    #[test]
    fn the_plot_has_paper_panels_curves_and_text() {
        let plot = CurvePlot {
            width: 600,
            height: 450,
            ..CurvePlot::default()
        };
        let rgb = plot_curves_rgb(&plot).unwrap();
        assert_eq!(rgb.len(), 600 * 450 * 3);
        let total = 600 * 450;
        let (solid, _) = colours(Curve::Paper, false);
        assert!(count_near(&rgb, PAPER, 2) > total / 20, "paper background");
        assert!(count_near(&rgb, PANEL, 2) > total / 3, "panels");
        assert!(count_near(&rgb, solid, 30) > 400, "the solid curves");
        assert!(
            count_near(&rgb, INK, 40) > 1000,
            "dashed curves, zero line and text"
        );
    }

    #[test]
    fn all_curves_draw_every_colour() {
        let plot = CurvePlot {
            width: 600,
            height: 450,
            curves: CurvePlot::all_curves(),
            ..CurvePlot::default()
        };
        let rgb = plot_curves_rgb(&plot).unwrap();
        for c in CurvePlot::all_curves() {
            let (solid, _) = colours(c, true);
            assert!(count_near(&rgb, solid, 30) > 300, "{c:?}");
        }
    }

    #[test]
    fn the_pixmap_holds_the_rgb_plot_opaque_and_a_bad_plot_is_refused() {
        let mut plot = CurvePlot::default();
        (plot.width, plot.height) = super::super::curves::MIN_PLOT_SIZE;
        let rgb = plot_curves_rgb(&plot).unwrap();
        let pixmap = plot_curves(&plot).unwrap();
        assert_eq!((pixmap.width(), pixmap.height()), (400, 300));
        let got: Vec<u8> = pixmap
            .pixels()
            .iter()
            .flat_map(|p| {
                assert_eq!(p.alpha(), 255);
                [p.red(), p.green(), p.blue()]
            })
            .collect();
        assert!(got == rgb, "the pixmap's colours are the plot's");
        plot.width -= 1;
        assert!(matches!(plot_curves(&plot), Err(FigureError::BadSize { .. })));
    }
}
