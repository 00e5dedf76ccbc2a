//! Muscle physiology shared by the statics and the analyses: Thelen's
//! active force–length curve (002 §3.2, eq. 3.1).
//!
//! # Example
//! ```
//! use neckload::core::muscle::active_force_length;
//! assert_eq!(active_force_length(1.0), 1.0);
//! assert!(active_force_length(1.3) < 1.0);
//! ```

/// Thelen's Gaussian shape factor γ (002 §3.2, after Gordon et al.).
pub const THELEN_SHAPE: f64 = 0.45;

/// Thelen's active force–length factor (002 eq. 3.1) at normalised length
/// `l_norm` (1 at the optimal length): 1 there, falling off on both sides.
pub fn active_force_length(l_norm: f64) -> f64 {
    (-(l_norm - 1.0).powi(2) / THELEN_SHAPE).exp()
}
