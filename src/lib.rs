//! neckload: the forces in the human neck, after Snijders et al. (1991).
//!
//! [`core`] is the physics (model data, kinematics, statics); [`cli`] the
//! command line. See ARCHITECTURE.md for the data flow.

#[cfg(feature = "app")]
pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod bench;
#[cfg(not(target_arch = "wasm32"))]
pub mod bench_chain;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod core;
#[cfg(all(feature = "app", not(target_arch = "wasm32")))]
pub mod import;
#[cfg(feature = "app")]
pub mod render;
pub mod scene;
#[cfg(all(feature = "app", target_arch = "wasm32"))]
pub mod web;
