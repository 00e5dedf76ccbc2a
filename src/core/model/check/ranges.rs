//! `[ranges]`: the range of each head angle.

use super::Checker;
use crate::core::error::ModelError;
use crate::core::ids::{Angle, AngleRange};
use crate::core::model::file::RawRanges;

impl Checker<'_> {
    /// Each range holds 0, is increasing and lies within ±180°.
    pub(super) fn ranges(&self, raw: &RawRanges) -> Result<[AngleRange; 3], ModelError> {
        let mut ranges = [AngleRange {
            min_deg: 0.0,
            max_deg: 0.0,
        }; 3];
        for (angle, r) in [
            (Angle::Beta, &raw.beta),
            (Angle::Alpha, &raw.alpha),
            (Angle::Gamma, &raw.gamma),
        ] {
            let span = r.span();
            let v = r.get_ref();
            self.finite(
                &span,
                &format!("range of {}", angle.name()),
                &[v.min_deg, v.max_deg],
            )?;
            if v.min_deg > 0.0 || v.max_deg < 0.0 || v.min_deg >= v.max_deg {
                return Err(self.err(
                    &span,
                    format!(
                        "range of {} must satisfy min_deg ≤ 0 ≤ max_deg and min_deg < max_deg (got {} … {})",
                        angle.name(),
                        v.min_deg,
                        v.max_deg
                    ),
                ));
            }
            if v.min_deg < -180.0 || v.max_deg > 180.0 {
                return Err(self.err(
                    &span,
                    format!("range of {} must lie within −180° … 180°", angle.name()),
                ));
            }
            ranges[angle.index()] = AngleRange {
                min_deg: v.min_deg,
                max_deg: v.max_deg,
            };
        }
        Ok(ranges)
    }
}
