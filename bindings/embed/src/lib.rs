//! What toonbend's C ABI (`toonbend-c`) and Python package (`toonbend-python`) share, in safe
//! Rust, so that the two give the same bends, pixels and error texts:
//!
//! - [`Error`]: a kind (which the C ABI turns into a status code and Python into an exception
//!   class) and the message, worded as the command line words it;
//! - [`rig`]: a rig read from a path or from bytes, errors naming the file, and bones and clips
//!   found by name;
//! - [`options`]: the bend options as plain values and words ([`OptionWords`]), checked and
//!   turned into the library's [`SolveOptions`](toonbend::SolveOptions) and
//!   [`RealtimeOptions`](toonbend::RealtimeOptions);
//! - [`SolvedClip`] and [`Bender`]: a clip's bends and a real-time bender that own a share of
//!   their rig (no lifetimes across a foreign boundary), read and written through flat buffers
//!   whose lengths are checked;
//! - with `render`, [`render`]: a frame into a caller's RGBA buffer, and a stroke's art in its
//!   bones' frames;
//! - [`reference`](mod@reference): a fixed scenario run through the library's own API, which the bindings'
//!   tests compare against.
//!
//! Nothing here panics on bad input: every length, index and word is checked and refused with
//! an [`Error`].

mod bender;
mod error;
pub mod options;
#[cfg(feature = "render")]
pub mod reference;
#[cfg(feature = "render")]
pub mod render;
pub mod rig;
mod solved;

pub use bender::Bender;
pub use error::{Error, ErrorKind, Result};
pub use options::OptionWords;
pub use solved::SolvedClip;
