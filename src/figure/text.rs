//! Labels drawn into a pixmap with a font compiled into the binary (Ubuntu Light, from
//! `epaint_default_fonts`), so figures look the same on a machine with no system fonts.

use std::sync::OnceLock;

use ab_glyph::{Font as _, FontRef, GlyphId, PxScale, ScaleFont, point};
use tiny_skia::{Color, Pixmap};

use super::colours;
use super::error::FigureError;

/// Where the anchor `x` of a label is: at its left end, its middle or its right end.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Align {
    /// `x` is the left end of the text.
    #[default]
    Left,
    /// `x` is the middle of the text.
    Center,
    /// `x` is the right end of the text.
    Right,
}

/// How a label looks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextStyle {
    /// The font size in pixels (ab_glyph's pixel scale: about the height from descender to
    /// ascender). Default 20.
    pub px: f32,
    /// The colour, alpha included. Default [`super::ink`].
    pub color: Color,
    /// Horizontal alignment about the anchor. Default [`Align::Left`].
    pub align: Align,
}

impl Default for TextStyle {
    fn default() -> Self {
        TextStyle {
            px: 20.0,
            color: colours::ink(),
            align: Align::Left,
        }
    }
}

impl TextStyle {
    /// A style of this size and colour, left-aligned.
    #[must_use]
    pub fn new(px: f32, color: Color) -> TextStyle {
        TextStyle {
            px,
            color,
            align: Align::Left,
        }
    }

    /// The same style with another alignment.
    #[must_use]
    pub fn aligned(self, align: Align) -> TextStyle {
        TextStyle { align, ..self }
    }
}

/// A font face for labels.
#[derive(Clone, Debug)]
pub struct Font {
    face: FontRef<'static>,
}

static UBUNTU_LIGHT: OnceLock<Font> = OnceLock::new();

impl Font {
    /// Ubuntu Light, shipped inside `epaint_default_fonts`, parsed once.
    #[must_use]
    pub fn ubuntu_light() -> &'static Font {
        UBUNTU_LIGHT.get_or_init(|| {
            // The bytes are a constant of a dependency; a unit test parses them.
            Font::from_bytes(epaint_default_fonts::UBUNTU_LIGHT).expect("the shipped font parses")
        })
    }

    /// A font from the bytes of a TrueType or OpenType file.
    pub fn from_bytes(bytes: &'static [u8]) -> Result<Font, FigureError> {
        FontRef::try_from_slice(bytes)
            .map(|face| Font { face })
            .map_err(|_| FigureError::BadFont)
    }

    /// Whether the font has a glyph for `c` (else it draws the font's empty box).
    #[must_use]
    pub fn has_glyph(&self, c: char) -> bool {
        self.face.glyph_id(c).0 != 0
    }

    /// The distance from the baseline up to the top of tall letters, at `px`.
    #[must_use]
    pub fn ascent(&self, px: f32) -> f32 {
        self.face.as_scaled(PxScale::from(px)).ascent()
    }

    /// The distance from the baseline down to the bottom of descenders, at `px` (positive).
    #[must_use]
    pub fn descent(&self, px: f32) -> f32 {
        -self.face.as_scaled(PxScale::from(px)).descent()
    }

    /// The advance width of `text` at `px`, kerning included: where the next label would start.
    #[must_use]
    pub fn measure(&self, text: &str, px: f32) -> f32 {
        let mut width = 0.0;
        self.layout(text, px, |_, x| width = x);
        width
    }

    /// Calls `at(glyph, caret)` for each character with the caret before it, and once more at
    /// the end with the total advance (glyph `None`).
    fn layout(&self, text: &str, px: f32, mut at: impl FnMut(Option<GlyphId>, f32)) {
        let font = self.face.as_scaled(PxScale::from(px));
        let mut caret = 0.0;
        let mut prev: Option<GlyphId> = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(p) = prev {
                caret += font.kern(p, id);
            }
            at(Some(id), caret);
            caret += font.h_advance(id);
            prev = Some(id);
        }
        at(None, caret);
    }

    /// Draws `text` with its baseline at `baseline` and its anchor at `x` (see [`Align`]),
    /// anti-aliased, blended over what is there. Pixels outside the pixmap are skipped.
    /// Returns the text's advance width.
    pub fn draw(&self, pixmap: &mut Pixmap, text: &str, x: f32, baseline: f32, style: &TextStyle) -> f32 {
        let width = self.measure(text, style.px);
        let left = match style.align {
            Align::Left => x,
            Align::Center => x - width * 0.5,
            Align::Right => x - width,
        };
        let scale = PxScale::from(style.px);
        let src = style.color.premultiply().to_color_u8();
        let (w, h) = (pixmap.width() as i64, pixmap.height() as i64);
        let pixels = pixmap.pixels_mut();
        self.layout(text, style.px, |id, caret| {
            let Some(id) = id else { return };
            let glyph = id.with_scale_and_position(scale, point(left + caret, baseline));
            let Some(outline) = self.face.outline_glyph(glyph) else {
                return; // a space
            };
            let bounds = outline.px_bounds();
            let (ox, oy) = (bounds.min.x as i64, bounds.min.y as i64);
            outline.draw(|gx, gy, coverage| {
                let (px, py) = (ox + i64::from(gx), oy + i64::from(gy));
                if px < 0 || py < 0 || px >= w || py >= h {
                    return;
                }
                let i = (py * w + px) as usize;
                pixels[i] = blend_over(pixels[i], src, coverage);
            });
        });
        width
    }
}

/// Premultiplied source-over of `src` scaled by `coverage` onto `dst`.
fn blend_over(
    dst: tiny_skia::PremultipliedColorU8,
    src: tiny_skia::PremultipliedColorU8,
    coverage: f32,
) -> tiny_skia::PremultipliedColorU8 {
    let k = coverage.clamp(0.0, 1.0);
    let s = [src.red(), src.green(), src.blue(), src.alpha()].map(|c| f32::from(c) * k);
    let keep = 1.0 - s[3] / 255.0;
    let d = [dst.red(), dst.green(), dst.blue(), dst.alpha()];
    let out: [u8; 4] =
        std::array::from_fn(|i| (s[i] + f32::from(d[i]) * keep).round().clamp(0.0, 255.0) as u8);
    // Colour channels never exceed alpha: each term of a channel is at most the same term of alpha.
    let a = out[3];
    tiny_skia::PremultipliedColorU8::from_rgba(out[0].min(a), out[1].min(a), out[2].min(a), a).unwrap_or(dst)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn blank(w: u32, h: u32) -> Pixmap {
        let mut p = Pixmap::new(w, h).unwrap();
        p.fill(Color::WHITE);
        p
    }

    /// The columns that hold a pixel darker than the background, as (first, last).
    fn ink_columns(p: &Pixmap) -> Option<(u32, u32)> {
        let mut span: Option<(u32, u32)> = None;
        for y in 0..p.height() {
            for x in 0..p.width() {
                if p.pixel(x, y).unwrap().red() < 200 {
                    span = Some(match span {
                        None => (x, x),
                        Some((a, b)) => (a.min(x), b.max(x)),
                    });
                }
            }
        }
        span
    }

    #[test]
    fn the_shipped_font_parses_and_has_latin_glyphs() {
        let font = Font::ubuntu_light();
        assert!(font.ascent(20.0) > 10.0 && font.descent(20.0) > 0.0);
        assert!(font.measure("straight", 20.0) > 40.0);
        assert!(font.measure("ab", 20.0) > font.measure("a", 20.0));
        // The plot's labels use Greek letters, the degree sign and a true minus.
        for c in "θαφγ°−".chars() {
            assert!(font.has_glyph(c), "{c}");
        }
        assert!(!font.has_glyph('\u{e000}'));
    }

    #[test]
    fn measure_scales_with_size() {
        let font = Font::ubuntu_light();
        let (a, b) = (font.measure("frame 12", 10.0), font.measure("frame 12", 30.0));
        assert!((b / a - 3.0).abs() < 0.05, "{a} {b}");
    }

    #[test]
    fn text_draws_ink_inside_its_measured_box() {
        let font = Font::ubuntu_light();
        let mut p = blank(200, 50);
        let style = TextStyle::new(24.0, Color::BLACK);
        let w = font.draw(&mut p, "bent 42", 20.0, 35.0, &style);
        let (first, last) = ink_columns(&p).expect("some ink");
        assert!(first >= 19 && (first as f32) < 20.0 + 4.0, "first {first}");
        assert!(
            (last as f32) <= 20.0 + w + 1.0 && (last as f32) > 20.0 + w - 6.0,
            "last {last} w {w}"
        );
        // Nothing below the baseline plus the descent, nothing above the ascent.
        for y in 0..50 {
            for x in 0..200 {
                let dark = p.pixel(x, y).unwrap().red() < 200;
                if dark {
                    assert!(
                        y as f32 >= 35.0 - font.ascent(24.0) - 1.0
                            && y as f32 <= 35.0 + font.descent(24.0) + 1.0
                    );
                }
            }
        }
    }

    #[test]
    fn text_is_anti_aliased_and_coloured() {
        let font = Font::ubuntu_light();
        let mut p = blank(120, 40);
        let red = Color::from_rgba8(200, 0, 0, 255);
        font.draw(&mut p, "Theta", 5.0, 30.0, &TextStyle::new(28.0, red));
        let mut partial = 0;
        let mut full = 0;
        for px in p.pixels() {
            // Red over white keeps red at 255 and lowers green and blue together.
            assert_eq!(px.green(), px.blue());
            if px.green() < 250 && px.green() > 5 {
                partial += 1;
            }
            if px.green() <= 5 {
                full += 1;
                assert!(px.red() >= 195, "{px:?}");
            }
        }
        assert!(partial > 20, "edge pixels: {partial}");
        assert!(full > 20, "solid pixels: {full}");
    }

    #[test]
    fn centre_and_right_alignment_move_the_ink() {
        let font = Font::ubuntu_light();
        let style = TextStyle::new(20.0, Color::BLACK);
        let mut centred = blank(200, 40);
        let w = font.draw(&mut centred, "mid", 100.0, 30.0, &style.aligned(Align::Center));
        let (a, b) = ink_columns(&centred).unwrap();
        assert!(((a + b) as f32 / 2.0 - 100.0).abs() < 3.0, "{a}..{b}");
        let mut right = blank(200, 40);
        font.draw(&mut right, "mid", 150.0, 30.0, &style.aligned(Align::Right));
        let (_, b) = ink_columns(&right).unwrap();
        assert!(
            (b as f32) <= 150.0 && (b as f32) > 150.0 - 5.0,
            "right end {b}, width {w}"
        );
    }

    #[test]
    fn text_off_the_pixmap_is_clipped_not_a_panic() {
        let font = Font::ubuntu_light();
        let mut p = blank(30, 20);
        font.draw(&mut p, "far away", -500.0, -500.0, &TextStyle::default());
        font.draw(&mut p, "edge", 20.0, 10.0, &TextStyle::new(40.0, Color::BLACK));
        assert!(ink_columns(&p).is_some());
    }
}
