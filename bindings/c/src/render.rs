//! A frame of a clip rendered into a caller-owned RGBA buffer.

use crate::ffi;
use crate::guard;
use crate::solve::read_options;
use crate::{ToonbendOptions, ToonbendRig, ToonbendStatus};

/// Renders frame `frame` of clip `clip` with `options` (NULL: the rig's settings) at
/// `width x height` into `rgba`: `rgba_len` bytes, which must be `width * height * 4`; rows
/// from the top, 4 bytes a pixel, premultiplied RGBA8 (straight where a pixel is opaque, as
/// every pixel is over the default background). The framing is the command line's default
/// (`toonbend render`): fit, or following a clip that travels.
///
/// Each call solves and frames the clip. `TOONBEND_ERROR_UNSUPPORTED` from a library built
/// without the `render` feature.
///
/// # Safety
/// `rig` is NULL or a live rig; `options` NULL or a valid `ToonbendOptions`; `rgba` NULL or
/// points to `rgba_len` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_render(
    rig: *const ToonbendRig,
    clip: usize,
    options: *const ToonbendOptions,
    frame: usize,
    width: u32,
    height: u32,
    rgba: *mut u8,
    rgba_len: usize,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let (r, words, rgba) = unsafe {
            (
                ffi::reference(rig, "rig")?,
                read_options(options)?,
                ffi::slice_mut(rgba, rgba_len, "rgba")?,
            )
        };
        draw(r, clip, &words, frame, (width, height), rgba)
    })
}

#[cfg(feature = "render")]
fn draw(
    r: &ToonbendRig,
    clip: usize,
    words: &toonbend_embed::OptionWords<'_>,
    frame: usize,
    size: (u32, u32),
    rgba: &mut [u8],
) -> Result<(), guard::Failure> {
    let options = words.solve_options()?;
    let clip = toonbend_embed::rig::clip_at(&r.rig, clip)?;
    Ok(toonbend_embed::render::render_frame(
        &r.rig, clip, &options, frame, size, rgba,
    )?)
}

#[cfg(not(feature = "render"))]
fn draw(
    _: &ToonbendRig,
    _: usize,
    _: &toonbend_embed::OptionWords<'_>,
    _: usize,
    _: (u32, u32),
    _: &mut [u8],
) -> Result<(), guard::Failure> {
    Err(toonbend_embed::Error::new(
        toonbend_embed::ErrorKind::Unsupported,
        "this toonbend library was built without the `render` feature",
    )
    .into())
}
