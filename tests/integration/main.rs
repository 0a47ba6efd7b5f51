//! Integration tests: one binary, one module per area.

mod bend_vectors;
mod properties;
mod realtime;
mod support;
