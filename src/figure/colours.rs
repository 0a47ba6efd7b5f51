//! The colours of the figures' paper, ink and rules: the walker's own.

/// The background of every figure, the walker's paper colour `#f6f1e7`.
#[must_use]
pub fn paper() -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(0xf6, 0xf1, 0xe7, 0xff)
}

/// The ink of labels, `#1d1a1f` (dark, not pure black, as the character's outline).
#[must_use]
pub fn ink() -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(0x1d, 0x1a, 0x1f, 0xff)
}

/// Thin separators and secondary labels, `#b9ad98` (the ground line's colour).
#[must_use]
pub fn rule() -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(0xb9, 0xad, 0x98, 0xff)
}

/// Frame numbers and other quiet labels, `#6d6459`: readable on the paper, quieter than ink.
#[must_use]
pub fn muted() -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(0x6d, 0x64, 0x59, 0xff)
}
