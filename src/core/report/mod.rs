//! Every output format of a solution and of the analyses, one file each:
//! [`json`] (the versioned JSON of docs/json.md), [`text`] (the readable
//! table of `neckload solve`), [`csv`] (sweep rows) and [`markdown`] (Table 1
//! and the sensitivity study). The compute modules return data only.

pub mod chain;
pub mod csv;
pub mod inverse;
pub mod json;
pub mod markdown;
pub mod motion;
pub mod osim;
pub mod storage;
pub mod strength;
pub mod text;

pub use csv::{csv_header, csv_row};
pub use json::*;
pub use text::to_text;

use super::model::Model;
use super::statics::{Solution, Status};

/// A one-line reason for an infeasible pose.
pub fn status_message(model: &Model, sol: &Solution) -> Option<String> {
    match sol.status {
        Status::Ok => None,
        Status::Infeasible { step } if sol.options.bounded => {
            let s = &model.steps[step];
            Some(format!(
                "capacity-bounded: with every muscle within its capacity, no combination of {} balances the {} ({}) when the bodies are solved one after another, as the paper does (the validity line says whether all bodies at once could be held)",
                s.unknowns.iter().map(|u| model.unknown_name(*u)).collect::<Vec<_>>().join(", "),
                s.label,
                s.name
            ))
        }
        Status::Infeasible { step } => {
            let s = &model.steps[step];
            Some(format!(
                "no tension-only equilibrium for the {} ({}): no combination of three of {} balances it with muscles that only pull",
                s.label,
                s.name,
                s.unknowns.iter().map(|u| model.unknown_name(*u)).collect::<Vec<_>>().join(", ")
            ))
        }
    }
}

/// An angle in degrees rounded to 1e-9° (removes the noise of the
/// degrees → radians → degrees round trip: 30, not 29.999999999999996).
pub fn round_deg(v: f64) -> f64 {
    let r = (v * 1e9).round() / 1e9;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// Rounds values that print as −0.0 to 0.0.
pub(crate) fn clean(v: f64, decimals: i32) -> f64 {
    let unit = 0.5 * 10f64.powi(-decimals);
    if v.abs() < unit {
        0.0
    } else {
        v
    }
}
