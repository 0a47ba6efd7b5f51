//! Integration tests: one binary, one module per area.

mod bend_vectors;
mod format_doc;
mod properties;
mod schema;
mod support;
