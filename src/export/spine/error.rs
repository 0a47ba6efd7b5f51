//! Why a Spine export failed.

use crate::render::RenderError;

/// Why an export failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SpineExportError {
    /// No clip to export.
    #[error("no clip to export")]
    NoClips,
    /// The clips are of different rigs.
    #[error("every clip exported must be of one rig")]
    TwoRigs,
    /// The atlas page would be too large.
    #[error("the atlas page would be {width}x{height} pixels, above {most}; lower the texels per unit")]
    PageTooLarge {
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// The most either may be.
        most: u32,
    },
    /// A frame could not be solved.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// The page could not be encoded.
    #[error(transparent)]
    Encode(#[from] crate::encode::EncodeError),
}
