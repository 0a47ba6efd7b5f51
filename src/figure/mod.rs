//! The paper's figures and the pictures that compare straight and bent animation, as layouts
//! into pixmaps: labels in a shipped font, the interpolation-curve plot (Figure 8), the
//! straight/bent sheet (Figure 3), the `b_max` sweep (Figure 9) and side-by-side frames.
//! Turning them into files is the [`encode`](crate::encode) module's work (the animated
//! comparison is written through its GIF writer).
//!
//! Nothing here knows how a character is drawn: every composition takes a closure that renders
//! one cell into a [`tiny_skia::Pixmap`] of the size it is asked for, so the layout is tested
//! with plain rectangles and the renderer is tested on its own.

mod colours;
pub mod comparison;
pub mod curves;
mod curves_plot;
mod error;
mod ghost;
pub mod sheet;
pub mod side_by_side;
pub mod text;

pub use colours::{ink, muted, paper, rule};
pub use comparison::{
    SheetRow, bmax_sweep, comparison_gif, comparison_rows, comparison_sheet, cycle_frames, option_sweep,
};
pub use curves::{CurvePlot, CurveSeries};
pub use curves_plot::{plot_curves, plot_curves_rgb};
pub use error::FigureError;
pub use sheet::{
    SheetLayout, SheetStyle, SweepLayout, compose_labelled, compose_sheet, compose_sweep, sweep_label,
};
pub use side_by_side::SideBySide;
pub use text::{Align, Font, TextStyle};
