//! Integration tests: one binary, one module per area. Modules that need the renderer or
//! the binary are built with those features only, so the lean build tests the rest.

mod architecture;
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
#[cfg(feature = "render")]
mod bvh_art;
mod bvh_import;
#[cfg(feature = "cli")]
mod cli_export;
#[cfg(feature = "cli")]
mod cli_figures;
#[cfg(feature = "cli")]
mod cli_import_bvh;
#[cfg(feature = "cli")]
mod cli_parallel;
#[cfg(feature = "cli")]
mod cli_render;
#[cfg(feature = "cli")]
mod curves_cli;
mod end_art;
#[cfg(feature = "render")]
mod export;
mod format_doc;
#[cfg(feature = "render")]
mod framing;
#[cfg(feature = "render")]
mod golden;
#[cfg(feature = "cli")]
mod harden_input;
#[cfg(feature = "cli")]
mod harden_output;
mod hose;
mod hose_walker;
mod hyper_blend;
#[cfg(feature = "render")]
mod joints;
mod line_of_action;
#[cfg(feature = "render")]
mod lottie;
#[cfg(feature = "cli")]
mod lottie_cli;
mod no_pops;
mod path_data;
#[cfg(feature = "cli")]
mod preview_api;
#[cfg(feature = "cli")]
mod preview_browser;
#[cfg(feature = "cli")]
mod preview_save;
mod properties;
mod realtime;
mod regressions;
mod rig_properties;
#[cfg(feature = "schema")]
mod schema;
#[cfg(feature = "render")]
mod spine_export;
mod spine_import;
#[cfg(feature = "render")]
mod stage;
mod support;
mod words;
