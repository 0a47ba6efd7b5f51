//! Integration tests: one binary, one module per area.

mod bend_vectors;
mod curves_cli;
mod properties;
mod support;
