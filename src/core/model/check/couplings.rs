//! `[[coupling]]`: the coupling laws (§2.1), each a list of linear pieces.

use toml::Spanned;

use super::{Checker, Span};
use crate::core::coupling::{Coupling, CouplingUnit, Piece};
use crate::core::error::ModelError;
use crate::core::ids::{Angle, AngleRange};
use crate::core::model::file::{RawCoupling, RawPiece};

impl Checker<'_> {
    /// Each coupling defined once, driven by a head angle, in deg or mm, its
    /// pieces contiguous and continuous over the driver's range. Returns the
    /// couplings and where each is in the file.
    pub(super) fn couplings(
        &self,
        raw: &[Spanned<RawCoupling>],
        ranges: &[AngleRange; 3],
    ) -> Result<(Vec<Coupling>, Vec<Span>), ModelError> {
        let mut couplings: Vec<Coupling> = Vec::with_capacity(raw.len());
        let mut coupling_spans = Vec::new();
        for c in raw {
            let span = c.span();
            let c = c.get_ref();
            let ctx = format!("coupling '{}'", c.coordinate);
            if couplings.iter().any(|k| k.name == c.coordinate) {
                return Err(self.err(&span, format!("{ctx} is defined twice")));
            }
            let Some(driver) = Angle::parse(&c.driver) else {
                return Err(self.err(
                    &span,
                    format!("{ctx}: driver '{}' must be beta, alpha or gamma", c.driver),
                ));
            };
            let unit = match c.unit.as_str() {
                "deg" => CouplingUnit::Degrees,
                "mm" => CouplingUnit::Millimetres,
                u => return Err(self.err(&span, format!("{ctx}: unit '{u}' must be deg or mm"))),
            };
            let pieces = self.pieces(&c.segments, &ctx)?;
            let coupling = Coupling {
                name: c.coordinate.clone(),
                label: c.label.clone(),
                driver,
                unit,
                pieces,
                source: c.source.clone(),
            };
            coupling.check(ranges[driver.index()]).map_err(|(seg, m)| {
                let at = seg
                    .and_then(|i| c.segments.get(i))
                    .map_or(span.clone(), |s| s.span());
                self.err(&at, format!("{ctx}: {m}"))
            })?;
            couplings.push(coupling);
            coupling_spans.push(span);
        }
        Ok((couplings, coupling_spans))
    }

    /// One coupling's pieces (`segments` in the file): finite, `from < to`,
    /// slopes with a non-zero denominator.
    fn pieces(&self, raw: &[Spanned<RawPiece>], ctx: &str) -> Result<Vec<Piece>, ModelError> {
        let mut pieces = Vec::with_capacity(raw.len());
        for s in raw {
            let span = s.span();
            let s = s.get_ref();
            self.finite(
                &span,
                &format!("{ctx}: segment numbers"),
                &[s.from, s.to, s.at, s.value, s.slope[0], s.slope[1]],
            )?;
            if s.slope[1] == 0.0 {
                return Err(self.err(&span, format!("{ctx}: a slope [num, den] has den = 0")));
            }
            if s.from >= s.to {
                return Err(self.err(
                    &span,
                    format!(
                        "{ctx}: segment from {} to {} must have from < to",
                        s.from, s.to
                    ),
                ));
            }
            pieces.push(Piece {
                from: s.from,
                to: s.to,
                at: s.at,
                value: s.value,
                slope: s.slope[0] / s.slope[1],
            });
        }
        Ok(pieces)
    }
}
