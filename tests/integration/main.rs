//! Integration tests: one binary, one module per area.

#[cfg(feature = "cli")]
mod bad_inputs;
mod bend_vectors;
mod bvh_import;
mod cli_import_bvh;
#[cfg(feature = "cli")]
mod cli_parallel;
mod cli_render;
mod curves_cli;
mod format_doc;
mod framing;
mod golden;
mod hyper_blend;
mod joints;
mod line_of_action;
mod properties;
mod realtime;
mod schema;
mod stage;
mod support;
