//! Integration tests: one binary, one module per area.

mod bend_vectors;
mod format_doc;
mod line_of_action;
mod properties;
mod schema;
mod support;
