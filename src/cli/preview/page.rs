//! The page, shipped inside the binary: no file beside it, nothing fetched from elsewhere.

/// The page.
pub const HTML: &str = include_str!("page/index.html");
/// Its script: builds the controls from `/api/controls`, plays, plots.
pub const JS: &str = include_str!("page/page.js");
/// The plots, beside it.
pub const PLOT_JS: &str = include_str!("page/plot.js");
/// Its style.
pub const CSS: &str = include_str!("page/page.css");
