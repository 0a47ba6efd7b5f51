//! Integration tests: one binary, one module per area.

mod bend_vectors;
mod bvh_import;
mod cli_import_bvh;
mod properties;
mod realtime;
mod support;
