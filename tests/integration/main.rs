//! Integration tests: one binary, one module per area.

#[cfg(feature = "cli")]
mod bad_inputs;
mod bend_vectors;
#[cfg(feature = "cli")]
mod beyond_cli;
#[cfg(feature = "cli")]
mod beyond_default;
#[cfg(feature = "render")]
mod beyond_overlays;
#[cfg(feature = "render")]
mod beyond_sbend;
mod beyond_torso;
mod bvh_import;
mod cli_import_bvh;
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
