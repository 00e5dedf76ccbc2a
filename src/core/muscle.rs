//! Muscle physiology shared by the statics and the analyses: Thelen's
//! active force–length curve (002 §3.2, eq. 3.1) and 003 Table B2's
//! muscle (optimal length and passive element).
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

/// 003 Table B2: the optimal length Lopt, in rest lengths (the neutral
/// path length stands for the rest length).
pub const LOPT_003: f64 = 1.05;
/// 003 Table B2: the passive element's shape Ksh.
pub const KSH_003: f64 = 3.0;
/// 003 Table B2: the passive element's strain at full isometric force, Lmax.
pub const LMAX_003: f64 = 0.6;

/// The passive force of a stretched muscle, as a fraction of its maximum
/// isometric force, at `l_rest` (length over rest length): 003 eq. B6 (the
/// equation is lost in the converted text; Table B2's Ksh and Lmax are the
/// parameters of 002 eq. 3.2's form), zero at or below the rest length.
pub fn passive_force_length_003(l_rest: f64) -> f64 {
    if l_rest <= 1.0 {
        return 0.0;
    }
    ((KSH_003 * (l_rest - 1.0) / LMAX_003).exp() - 1.0) / (KSH_003.exp() - 1.0)
}

/// The capacity factors (active, passive) of `curve` at `l_rest` (length
/// over the neutral length): the capacity is the maximum isometric force
/// times their sum.
///
/// # Example
/// ```
/// use neckload::core::muscle::capacity_factors;
/// use neckload::core::options::ForceLength;
/// assert_eq!(capacity_factors(ForceLength::Thelen, 1.0), (1.0, 0.0));
/// let (a, p) = capacity_factors(ForceLength::Table003, 1.05);
/// assert!((a - 1.0).abs() < 1e-12 && p > 0.0);
/// ```
pub fn capacity_factors(curve: super::options::ForceLength, l_rest: f64) -> (f64, f64) {
    match curve {
        super::options::ForceLength::Thelen => (active_force_length(l_rest), 0.0),
        super::options::ForceLength::Table003 => (
            active_force_length(l_rest / LOPT_003),
            passive_force_length_003(l_rest),
        ),
    }
}
