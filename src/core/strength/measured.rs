//! Measured neck strength to compare with (docs/validation.md §Strength).

use super::Principal;

/// One measured (or modelled) mean strength in one direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    pub source: &'static str,
    pub direction: Principal,
    pub mean_nm: f64,
    /// Standard deviation across subjects; `None` for a model's value.
    pub sd_nm: Option<f64>,
}

impl Measured {
    /// "30 ± 6" for a measurement, "29.4" for a model's value (N·m).
    pub fn value_label(&self) -> String {
        match self.sd_nm {
            Some(sd) => format!("{:.0} ± {:.0}", self.mean_nm, sd),
            None => format!("{:.1}", self.mean_nm),
        }
    }
}

const FICE: &str = "Fice et al. 2014 (9 men)";
const VASAVADA: &str = "Vasavada et al. 2001";
const MORTENSEN: &str = "Mortensen et al. 2018 (HYOID model)";

/// The values the issue and docs/validation.md compare with. Lateral
/// bending and axial rotation are reported for one side; they stand for
/// both.
pub const MEASURED: [Measured; 10] = [
    m(FICE, Principal::Flexion, 30.0, Some(6.0)),
    m(FICE, Principal::Extension, 51.0, Some(11.0)),
    m(FICE, Principal::LeftBending, 32.0, Some(9.0)),
    m(FICE, Principal::RightBending, 32.0, Some(9.0)),
    m(FICE, Principal::LeftRotation, 13.0, Some(5.0)),
    m(FICE, Principal::RightRotation, 13.0, Some(5.0)),
    m(VASAVADA, Principal::Flexion, 30.0, Some(5.0)),
    m(VASAVADA, Principal::Extension, 52.0, Some(11.0)),
    m(MORTENSEN, Principal::Flexion, 29.4, None),
    m(MORTENSEN, Principal::Extension, 44.3, None),
];

const fn m(
    source: &'static str,
    direction: Principal,
    mean_nm: f64,
    sd_nm: Option<f64>,
) -> Measured {
    Measured {
        source,
        direction,
        mean_nm,
        sd_nm,
    }
}

/// The measured values in direction `p`.
pub fn measured(p: Principal) -> impl Iterator<Item = &'static Measured> {
    MEASURED.iter().filter(move |m| m.direction == p)
}
