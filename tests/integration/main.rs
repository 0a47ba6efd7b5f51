//! Integration tests: one binary, one module per area.

mod bend_vectors;
mod cli_render;
mod framing;
mod golden;
mod joints;
mod properties;
mod stage;
mod support;
