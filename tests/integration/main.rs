//! Integration tests: one binary, one module per area.

mod bend_vectors;
mod curves_cli;
mod format_doc;
mod line_of_action;
mod properties;
mod schema;
mod support;
