//! How the chain model file writes numbers: each in Rust's shortest
//! round-trip form, so the same `.osim` gives the same bytes.

use glam::DVec3;

/// A vector as a TOML array, each number in its shortest round-trip form.
pub(super) fn arr(v: DVec3) -> String {
    let z = |x: f64| if x == 0.0 { 0.0 } else { x };
    format!("[{:?}, {:?}, {:?}]", z(v.x), z(v.y), z(v.z))
}
