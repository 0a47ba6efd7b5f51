//! One frame as an SVG document: the PNG frame's background, ground line, ticks and contact
//! shadows in canvas pixels, then the character's bent strokes in world units under the
//! frame's world-to-canvas matrix, painted in the PNG renderer's order with its constructions
//! (a limb's ink tube filled under its fill tube, joined limbs inked together and then filled
//! together, shapes filled then inked, lines inked), so the SVG overlays the PNG.

use std::fmt::Write;

use crate::geom::{DeformedFrame, DeformedStroke, Polylines};
use crate::render::stage::{self, SHADOW, SHADOW_STOPS};
use crate::render::{ClipRenderer, RenderError, Transform};
use crate::rig2d::{Rgba, Rig, StrokeKind};

/// Decimals of canvas coordinates: a 0.005 px rounding at most.
const PX_DECIMALS: usize = 2;

/// Frame `frame` of `renderer` as an SVG document of the renderer's canvas size, which draws
/// what [`ClipRenderer::render_into`] paints into a pixmap.
///
/// The character is one group, `<g id="character" transform="matrix(...)">`, whose
/// coordinates are world (rig) units: the matrix is [`ClipRenderer::transform`]. Every path
/// in it carries `class` (`ink`, `fill`, `shape` or `line`) and `data-strokes` (the names of
/// the strokes it draws, separated by `, `).
///
/// # Errors
/// [`RenderError::FrameOutOfRange`].
pub fn frame_svg(renderer: &ClipRenderer<'_>, frame: usize) -> Result<String, RenderError> {
    let (pose, _, art) = renderer.deform(frame)?;
    let rig = renderer.rig();
    let settings = renderer.settings();
    let transform = renderer.transform(frame);
    let (w, h) = (settings.width as f32, settings.height as f32);
    let plan = renderer.stage();
    let px = |v: f32| num(v, PX_DECIMALS);

    let mut out = String::with_capacity(4096 + 64 * art.strokes().len());
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" \
         viewBox=\"0 0 {0} {1}\">",
        settings.width, settings.height
    );
    let title = format!(
        "{} - clip {} - frame {frame}",
        rig.name().unwrap_or("rig"),
        rig.clip(renderer.clip()).name()
    );
    let _ = writeln!(out, "<title>{}</title>", escape(&title));
    let _ = writeln!(
        out,
        "<rect id=\"background\" width=\"{}\" height=\"{}\"{}/>",
        settings.width,
        settings.height,
        paint_attrs("fill", settings.background)
    );

    if let Some(colour) = settings.ground {
        let marks = stage::ground_marks(plan, transform, w, h);
        let _ = writeln!(
            out,
            "<rect id=\"ground\" x=\"0\" y=\"{}\" width=\"{}\" height=\"{}\"{}/>",
            px(marks.y - 0.5 * marks.weight),
            settings.width,
            px(marks.weight),
            paint_attrs("fill", colour)
        );
        if !marks.ticks.is_empty() {
            let mut d = String::new();
            for (a, b) in &marks.ticks {
                let _ = write!(d, "M{},{} L{},{} ", px(a.x), px(a.y), px(b.x), px(b.y));
            }
            let _ = writeln!(
                out,
                "<path id=\"ticks\" fill=\"none\"{} stroke-width=\"{}\" stroke-linecap=\"round\" d=\"{}\"/>",
                paint_attrs("stroke", colour),
                px(marks.weight),
                d.trim_end()
            );
        }
    }

    if settings.shadows {
        let ovals = stage::shadow_ovals(plan, &art, &pose, transform);
        if !ovals.is_empty() {
            let (r, g, b, a) = SHADOW;
            out.push_str("<defs><radialGradient id=\"shadow\" cx=\"0.5\" cy=\"0.5\" r=\"0.5\">");
            for (at, k) in SHADOW_STOPS {
                let _ = write!(
                    out,
                    "<stop offset=\"{}\" stop-color=\"#{r:02x}{g:02x}{b:02x}\" stop-opacity=\"{}\"/>",
                    num(at, 3),
                    num(a * k, 4)
                );
            }
            out.push_str("</radialGradient></defs>\n<g id=\"shadows\">\n");
            for o in ovals {
                let _ = writeln!(
                    out,
                    "<ellipse cx=\"{}\" cy=\"{}\" rx=\"{}\" ry=\"{}\" fill=\"url(#shadow)\" fill-opacity=\"{}\"/>",
                    px(o.cx),
                    px(o.cy),
                    px(o.rx),
                    px(o.ry),
                    num(o.alpha, 4)
                );
            }
            out.push_str("</g>\n");
        }
    }

    let decimals = world_decimals(renderer.scale());
    let _ = writeln!(out, "<g id=\"character\" transform=\"{}\">", matrix(transform));
    write_art_svg(&art, rig, decimals, &mut out);
    out.push_str("</g>\n</svg>\n");
    Ok(out)
}

/// Appends the SVG elements of a frame's bent strokes to `out`, in world units and drawing
/// order, with `decimals` decimals on every coordinate: one `<path>` per painted layer, as
/// [`frame_svg`] describes. Wrap them in a group with a transform to place them.
pub fn write_art_svg(frame: &DeformedFrame, rig: &Rig, decimals: usize, out: &mut String) {
    let strokes = frame.strokes();
    let name = |s: &DeformedStroke| rig.strokes().get(s.stroke).map_or("", |s| s.name());
    let mut i = 0;
    while i < strokes.len() {
        let len = 1 + strokes[i + 1..].iter().take_while(|s| s.joins_previous).count();
        let group = &strokes[i..i + len];
        i += len;
        let names: Vec<&str> = group.iter().map(name).collect();
        let names = escape(&names.join(", "));
        let first = &group[0];
        let style = &first.style;
        match first.kind {
            StrokeKind::Limb => {
                // Ink under fill, each one path over the whole group: one outline round the union.
                if let Some(ink) = style.ink {
                    let d = path_data(group.iter().map(|s| &s.ink_body), decimals);
                    fill_path(out, "ink", &names, ink, &d);
                }
                if let Some(fill) = style.fill {
                    let d = path_data(group.iter().map(|s| &s.body), decimals);
                    fill_path(out, "fill", &names, fill, &d);
                }
            }
            StrokeKind::Shape => {
                let ink = style.ink.filter(|_| style.ink_width > 0.0);
                if style.fill.is_none() && ink.is_none() {
                    continue;
                }
                let d = path_data(std::iter::once(&first.centreline), decimals);
                if d.is_empty() {
                    continue;
                }
                let fill = style
                    .fill
                    .map_or_else(|| " fill=\"none\"".to_string(), |c| paint_attrs("fill", c));
                let _ = writeln!(
                    out,
                    "<path class=\"shape\" data-strokes=\"{names}\"{fill}{} d=\"{d}\"/>",
                    ink.map_or(String::new(), |c| ink_attrs(c, style.ink_width, decimals))
                );
            }
            StrokeKind::Line => {
                let Some(colour) = style.ink.or(style.fill) else {
                    continue;
                };
                if style.ink_width <= 0.0 || style.ink_width.is_nan() {
                    continue;
                }
                let d = path_data(std::iter::once(&first.centreline), decimals);
                if d.is_empty() {
                    continue;
                }
                let _ = writeln!(
                    out,
                    "<path class=\"line\" data-strokes=\"{names}\" fill=\"none\"{} d=\"{d}\"/>",
                    ink_attrs(colour, style.ink_width, decimals)
                );
            }
        }
    }
}

fn fill_path(out: &mut String, class: &str, names: &str, colour: Rgba, d: &str) {
    if !d.is_empty() {
        let _ = writeln!(
            out,
            "<path class=\"{class}\" data-strokes=\"{names}\"{} d=\"{d}\"/>",
            paint_attrs("fill", colour)
        );
    }
}

fn ink_attrs(colour: Rgba, width: f32, decimals: usize) -> String {
    format!(
        "{} stroke-width=\"{}\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
        paint_attrs("stroke", colour),
        num(width, decimals.max(3))
    )
}

/// ` fill="#rrggbb"` (or `stroke`), with ` fill-opacity` when the colour is translucent.
fn paint_attrs(what: &str, c: Rgba) -> String {
    let mut s = format!(" {what}=\"#{:02x}{:02x}{:02x}\"", c.r, c.g, c.b);
    if c.a < 255 {
        let _ = write!(s, " {what}-opacity=\"{}\"", num(f32::from(c.a) / 255.0, 4));
    }
    s
}

/// The runs of every polyline as SVG path data, `M x,y L x,y x,y ... Z`.
fn path_data<'a>(all: impl Iterator<Item = &'a Polylines>, decimals: usize) -> String {
    let mut d = String::new();
    for lines in all {
        for (run, closed) in lines.runs() {
            let Some((first, rest)) = run.split_first() else {
                continue;
            };
            if !d.is_empty() {
                d.push(' ');
            }
            let _ = write!(d, "M{},{}", num(first.x, decimals), num(first.y, decimals));
            if !rest.is_empty() {
                d.push_str(" L");
                for p in rest {
                    let _ = write!(d, "{},{} ", num(p.x, decimals), num(p.y, decimals));
                }
                d.pop();
            }
            if closed {
                d.push_str(" Z");
            }
        }
    }
    d
}

/// `matrix(a b c d e f)` of a transform (x' = a x + c y + e, y' = b x + d y + f).
fn matrix(t: Transform) -> String {
    let n = |v: f32| num(v, 6);
    format!(
        "matrix({} {} {} {} {} {})",
        n(t.sx),
        n(t.ky),
        n(t.kx),
        n(t.sy),
        n(t.tx),
        n(t.ty)
    )
}

/// Decimals of world coordinates that keep rounding under 0.005 px at `scale` px per unit.
pub(crate) fn world_decimals(scale: f32) -> usize {
    if !(scale.is_finite() && scale > 0.0) {
        return 4;
    }
    ((scale * 200.0).log10().ceil().max(0.0) as usize).min(7)
}

/// A number with at most `decimals` decimals, trailing zeros dropped, never `-0`, and `0` for
/// a value that is not finite (so the document stays valid).
fn num(v: f32, decimals: usize) -> String {
    if !v.is_finite() {
        return "0".into();
    }
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        let trimmed = s.trim_end_matches('0').trim_end_matches('.').len();
        s.truncate(trimmed);
    }
    if s == "-0" { "0".into() } else { s }
}

/// Text escaped for an attribute value or element content.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            // Characters XML 1.0 does not allow at all.
            c if (c as u32) < 0x20 && !matches!(c, '\t' | '\n' | '\r') => out.push('\u{fffd}'),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_never_negative_zero() {
        assert_eq!(num(1.5000, 4), "1.5");
        assert_eq!(num(-0.00001, 3), "0");
        assert_eq!(num(12.0, 2), "12");
        assert_eq!(num(-4.567, 2), "-4.57");
        assert_eq!(num(f32::NAN, 2), "0");
    }

    #[test]
    fn world_decimals_keep_rounding_under_a_hundredth_of_a_pixel() {
        for scale in [0.01f32, 0.5, 3.0, 17.0, 400.0] {
            let d = world_decimals(scale);
            assert!(0.5 * 10f32.powi(-(d as i32)) * scale <= 0.005, "{scale}: {d}");
        }
    }

    #[test]
    fn markup_is_escaped() {
        assert_eq!(escape("a<b & \"c\"'"), "a&lt;b &amp; &quot;c&quot;&apos;");
        assert_eq!(escape("x\u{1}y"), "x\u{fffd}y");
    }
}
