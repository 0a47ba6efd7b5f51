//! One frame as an SVG document, painted from the frame's [scene](crate::render::Scene) as
//! the PNG renderer paints it: background, ground line, ticks and contact shadows in canvas
//! pixels, then the character's bent strokes and overlays in world units under the frame's
//! world-to-canvas matrix, in the same order and with the same constructions, so the SVG
//! overlays the PNG.

use std::fmt::Write;

use crate::geom::{DeformedFrame, Polylines};
use crate::render::{
    ClipRenderer, Fade, FrameScratch, GroundMarks, Painter, Part, PathStyle, RenderError, SHADOW,
    SHADOW_STOPS, ShadowOval, Transform, paint_scene, paint_strokes,
};
use crate::rig2d::{Rgba, Rig};

/// Decimals of canvas coordinates: a 0.005 px rounding at most.
const PX_DECIMALS: usize = 2;

/// Frame `frame` of `renderer` as an SVG document of the renderer's canvas size, which draws
/// what [`ClipRenderer::render_into`] paints into a pixmap: its [scene](ClipRenderer::scene),
/// overlays included, through the [`SvgPainter`].
///
/// The character is one group, `<g id="character" transform="matrix(...)">`, whose
/// coordinates are world (rig) units: the matrix is [`ClipRenderer::transform`]. Every path
/// in it carries `class` (its [`Layer`](crate::render::Layer) name: `ink`, `fill`, `shape`,
/// `line`, `line-of-action`, or `speed-line`) and, when it draws strokes, `data-strokes` (their
/// names, separated by `, `).
///
/// # Errors
/// [`RenderError::FrameOutOfRange`].
pub fn frame_svg(renderer: &ClipRenderer<'_>, frame: usize) -> Result<String, RenderError> {
    let mut scratch = FrameScratch::default();
    renderer.prepare(frame, &mut scratch)?;
    let rig = renderer.rig();
    let title = format!(
        "{} - clip {} - frame {frame}",
        rig.name().unwrap_or("rig"),
        rig.clip(renderer.clip()).name()
    );
    let mut painter = SvgPainter::new(rig, &title);
    paint_scene(&renderer.scene(&scratch), &mut painter);
    Ok(painter.finish())
}

/// Appends the SVG elements of a frame's bent strokes to `out`, in world units and drawing
/// order, with `decimals` decimals on every coordinate: one `<path>` per painted layer, as
/// [`frame_svg`] describes. Wrap them in a group with a transform to place them.
pub fn write_art_svg(frame: &DeformedFrame, rig: &Rig, decimals: usize, out: &mut String) {
    let mut painter = SvgPainter::new(rig, "");
    painter.decimals = decimals;
    paint_strokes(frame.strokes(), &mut painter);
    out.push_str(&painter.out);
}

/// A [`Painter`] that writes an SVG document: the stage in canvas pixels, each group as a
/// `<g>` with its transform as a `matrix()`, each path as a `<path>` with its layer as its
/// `class` and its strokes' names in `data-strokes`.
pub struct SvgPainter<'r> {
    rig: &'r Rig,
    title: String,
    out: String,
    /// The canvas width in pixels.
    width: u32,
    /// Decimals of coordinates in the open group.
    decimals: usize,
    /// Whether the shadows' gradient is defined and their group open.
    shadows_open: bool,
    shadow_gradient: bool,
    /// Gradients defined so far, for unique ids.
    fades: usize,
}

impl<'r> SvgPainter<'r> {
    /// A painter for frames of `rig`, titled `title`.
    #[must_use]
    pub fn new(rig: &'r Rig, title: &str) -> SvgPainter<'r> {
        SvgPainter {
            rig,
            title: title.to_string(),
            out: String::with_capacity(4096),
            width: 0,
            decimals: PX_DECIMALS,
            shadows_open: false,
            shadow_gradient: false,
            fades: 0,
        }
    }

    /// The document.
    #[must_use]
    pub fn finish(mut self) -> String {
        self.close_shadows();
        self.out.push_str("</svg>\n");
        self.out
    }

    fn close_shadows(&mut self) {
        if self.shadows_open {
            self.out.push_str("</g>\n");
            self.shadows_open = false;
        }
    }

    fn num(&self, v: f32) -> String {
        num(v, self.decimals)
    }
}

impl Painter for SvgPainter<'_> {
    fn clear(&mut self, width: u32, height: u32, background: Rgba) {
        self.width = width;
        let out = &mut self.out;
        out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{width}\" height=\"{height}\" \
             viewBox=\"0 0 {width} {height}\">"
        );
        let _ = writeln!(out, "<title>{}</title>", escape(&self.title));
        let _ = writeln!(
            out,
            "<rect id=\"background\" width=\"{width}\" height=\"{height}\"{}/>",
            paint_attrs("fill", background)
        );
    }

    fn ground(&mut self, marks: &GroundMarks, colour: Rgba) {
        self.close_shadows();
        let px = |v: f32| num(v, PX_DECIMALS);
        let _ = writeln!(
            self.out,
            "<rect id=\"ground\" x=\"0\" y=\"{}\" width=\"{}\" height=\"{}\"{}/>",
            px(marks.y - 0.5 * marks.weight),
            self.width,
            px(marks.weight),
            paint_attrs("fill", colour)
        );
        if !marks.ticks.is_empty() {
            let mut d = String::new();
            for (a, b) in &marks.ticks {
                let _ = write!(d, "M{},{} L{},{} ", px(a.x), px(a.y), px(b.x), px(b.y));
            }
            let _ = writeln!(
                self.out,
                "<path id=\"ticks\" fill=\"none\"{} stroke-width=\"{}\" stroke-linecap=\"round\" d=\"{}\"/>",
                paint_attrs("stroke", colour),
                px(marks.weight),
                d.trim_end()
            );
        }
    }

    fn shadow(&mut self, o: &ShadowOval) {
        let out = &mut self.out;
        if !self.shadow_gradient {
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
            out.push_str("</radialGradient></defs>\n");
            self.shadow_gradient = true;
        }
        if !self.shadows_open {
            out.push_str("<g id=\"shadows\">\n");
            self.shadows_open = true;
        }
        let px = |v: f32| num(v, PX_DECIMALS);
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

    fn begin_group(&mut self, name: &str, transform: Transform) {
        self.close_shadows();
        // The transform scales alike along both axes (a flip at most).
        self.decimals = world_decimals(transform.sx.abs());
        let _ = writeln!(
            self.out,
            "<g id=\"{}\" transform=\"{}\">",
            escape(name),
            matrix(transform)
        );
    }

    fn end_group(&mut self) {
        self.out.push_str("</g>\n");
        self.decimals = PX_DECIMALS;
    }

    fn path(&mut self, part: &Part<'_>, style: PathStyle) {
        let d = path_data(part.runs(), self.decimals);
        let _ = write!(self.out, "<path class=\"{}\"", part.layer.name());
        if !part.strokes.is_empty() {
            let rig = self.rig;
            let names: Vec<&str> = part
                .strokes
                .iter()
                .map(|s| rig.strokes().get(s.stroke).map_or("", |s| s.name()))
                .collect();
            let _ = write!(self.out, " data-strokes=\"{}\"", escape(&names.join(", ")));
        }
        let fill = style
            .fill
            .map_or_else(|| " fill=\"none\"".to_string(), |c| paint_attrs("fill", c));
        let ink = style
            .ink
            .map_or(String::new(), |(c, width)| ink_attrs(c, width, self.decimals));
        let _ = writeln!(self.out, "{fill}{ink} d=\"{d}\"/>");
    }

    fn fade(&mut self, fade: &Fade<'_>) {
        let id = self.fades;
        self.fades += 1;
        let c = fade.colour;
        let opacity = (fade.opacity * f32::from(c.a) / 255.0).clamp(0.0, 1.0);
        let colour = format!("#{:02x}{:02x}{:02x}", c.r, c.g, c.b);
        let _ = writeln!(
            self.out,
            "<defs><linearGradient id=\"fade{id}\" gradientUnits=\"userSpaceOnUse\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\">\
             <stop offset=\"0\" stop-color=\"{colour}\" stop-opacity=\"{}\"/>\
             <stop offset=\"1\" stop-color=\"{colour}\" stop-opacity=\"0\"/></linearGradient></defs>",
            self.num(fade.from.x),
            self.num(fade.from.y),
            self.num(fade.to.x),
            self.num(fade.to.y),
            num(opacity, 4)
        );
        let mut d = String::new();
        for (i, p) in fade.outline.iter().enumerate() {
            let _ = write!(
                d,
                "{}{},{}",
                if i == 0 { "M" } else { " L" },
                self.num(p.x),
                self.num(p.y)
            );
        }
        let _ = writeln!(
            self.out,
            "<path class=\"speed-line\" fill=\"url(#fade{id})\" d=\"{d} Z\"/>"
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
