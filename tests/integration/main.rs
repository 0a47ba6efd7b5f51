//! Integration tests: one binary, one module per area.

#[cfg(feature = "cli")]
mod bad_inputs;
mod bend_vectors;
mod properties;
mod regressions;
mod rig_properties;
mod support;
