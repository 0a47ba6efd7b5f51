//! Stroke geometry apart from pixels: each stroke's path (read by the loader) as a Bezier
//! path, flattened so that the bent curve stays within a tolerance, and carried through each
//! bone's arc.
//!
//! [`PreparedRig`] converts a rig's strokes once; [`PreparedRig::deform_into`] takes one frame's
//! [`BoneDeform`](crate::BoneDeform)s and gives a [`DeformedFrame`]: per stroke, in drawing
//! order, world-space polylines and, for limbs, the tube outlines to fill.

mod bez;
mod deform;
mod flatten;
mod polyline;
mod speed_lines;
#[cfg(test)]
mod tests;
mod tube;

pub use bez::{ARC_TOLERANCE, bez_path};
pub use deform::{DeformedFrame, DeformedStroke, PreparedRig, StrokeStyle, area_keeping_width};
pub use flatten::{ChainMap, FlatSink, MAX_FLAT_POINTS, flatten_mapped};
pub use polyline::{Bounds, Polylines, distance_to_polyline, distance_to_segment};
pub use speed_lines::{SpeedLine, SpeedLineSettings, speed_lines};
pub use tube::{TubeScratch, signed_area2, tube_outline};
