//! Coupling laws (§2.1.1–2.1.4): each joint coordinate as a piecewise-linear
//! function of one head angle, read from the model file.

use super::ids::{Angle, AngleRange};

/// How far a breakpoint may be from the next piece's start, and how far
/// two pieces' values may differ there (the laws are continuous).
const CONTINUITY_TOL: f64 = 1e-9;

/// The largest joint angle a coupling may reach, degrees.
pub const MAX_ABS_DEG: f64 = 360.0;
/// The largest length a coupling may reach, mm.
pub const MAX_ABS_MM: f64 = 10_000.0;

/// The unit of a coupled coordinate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CouplingUnit {
    Degrees,
    Millimetres,
}

impl CouplingUnit {
    /// `deg` or `mm`.
    pub fn name(self) -> &'static str {
        match self {
            CouplingUnit::Degrees => "deg",
            CouplingUnit::Millimetres => "mm",
        }
    }
}

/// One linear piece: `value + slope · (x − at)` for `from ≤ x ≤ to`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    pub from: f64,
    pub to: f64,
    pub at: f64,
    pub value: f64,
    pub slope: f64,
}

impl Piece {
    fn eval(&self, x: f64) -> f64 {
        self.value + self.slope * (x - self.at)
    }
}

/// A coupled joint coordinate.
#[derive(Debug, Clone)]
pub struct Coupling {
    /// The coordinate name (`lambda`, `theta1`, `oe_length`, …).
    pub name: String,
    pub label: String,
    /// The head angle it follows.
    pub driver: Angle,
    pub unit: CouplingUnit,
    /// Contiguous, increasing pieces (`segments` in the model file).
    pub pieces: Vec<Piece>,
    pub source: String,
}

impl Coupling {
    /// Checks that the segments are contiguous, continuous and cover `range`.
    ///
    /// Returns: the index of the segment at fault (if one is) and a message
    /// saying what is wrong.
    pub fn check(&self, range: AngleRange) -> Result<(), (Option<usize>, String)> {
        let (Some(first), Some(last)) = (self.pieces.first(), self.pieces.last()) else {
            return Err((None, "has no segments".into()));
        };
        for (i, w) in self.pieces.windows(2).enumerate() {
            if (w[0].to - w[1].from).abs() > CONTINUITY_TOL {
                return Err((
                    Some(i + 1),
                    format!(
                        "segments must be contiguous: one ends at {} and the next starts at {}",
                        w[0].to, w[1].from
                    ),
                ));
            }
            let (a, b) = (w[0].eval(w[0].to), w[1].eval(w[1].from));
            if (a - b).abs() > CONTINUITY_TOL * (1.0 + a.abs()) {
                return Err((
                    Some(i + 1),
                    format!(
                        "the law jumps at {} = {}: {} on the left, {} on the right",
                        self.driver.name(),
                        w[0].to,
                        a,
                        b
                    ),
                ));
            }
        }
        let limit = match self.unit {
            CouplingUnit::Degrees => MAX_ABS_DEG,
            CouplingUnit::Millimetres => MAX_ABS_MM,
        };
        for (i, s) in self.pieces.iter().enumerate() {
            for v in [s.eval(s.from), s.eval(s.to)] {
                if !v.is_finite() || v.abs() > limit {
                    return Err((
                        Some(i),
                        format!(
                            "reaches {v} {} between {} = {} and {}: keep |value| ≤ {limit} {}",
                            self.unit.name(),
                            self.driver.name(),
                            s.from,
                            s.to,
                            self.unit.name()
                        ),
                    ));
                }
            }
        }
        if first.from > range.min_deg + CONTINUITY_TOL || last.to < range.max_deg - CONTINUITY_TOL {
            return Err((
                None,
                format!(
                    "covers {} = {} … {} but the range of {} is {} … {}",
                    self.driver.name(),
                    first.from,
                    last.to,
                    self.driver.name(),
                    range.min_deg,
                    range.max_deg
                ),
            ));
        }
        Ok(())
    }

    /// The coordinate's value (degrees or mm) at head angle `x_deg`.
    ///
    /// Behavior: picks the segment containing `x_deg`; values beyond the
    /// table are clamped to its ends (the pose is range-checked before, so
    /// this only absorbs rounding at the range ends).
    pub fn eval(&self, x_deg: f64) -> f64 {
        let n = self.pieces.len();
        for (i, s) in self.pieces.iter().enumerate() {
            if x_deg <= s.to || i + 1 == n {
                return s.eval(x_deg.clamp(s.from, s.to));
            }
        }
        0.0
    }

    /// The derivative d(value)/d(driver) at `x_deg` (right-hand at a
    /// breakpoint).
    pub fn slope(&self, x_deg: f64) -> f64 {
        self.pieces
            .iter()
            .find(|s| x_deg < s.to)
            .or(self.pieces.last())
            .map(|s| s.slope)
            .unwrap_or(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lambda() -> Coupling {
        Coupling {
            name: "lambda".into(),
            label: String::new(),
            driver: Angle::Beta,
            unit: CouplingUnit::Degrees,
            pieces: vec![
                Piece {
                    from: -89.0,
                    to: 0.0,
                    at: 0.0,
                    value: 0.0,
                    slope: 13.0 / 89.0,
                },
                Piece {
                    from: 0.0,
                    to: 8.0,
                    at: 0.0,
                    value: 0.0,
                    slope: 1.0,
                },
                Piece {
                    from: 8.0,
                    to: 45.0,
                    at: 8.0,
                    value: 8.0,
                    slope: -16.0 / 37.0,
                },
            ],
            source: String::new(),
        }
    }

    #[test]
    fn evaluates_the_paper_law() {
        let c = lambda();
        assert_eq!(c.eval(0.0), 0.0);
        assert_eq!(c.eval(8.0), 8.0);
        assert!((c.eval(45.0) + 8.0).abs() < 1e-12);
        assert!((c.eval(-89.0) + 13.0).abs() < 1e-12);
        assert!((c.eval(4.0) - 4.0).abs() < 1e-12);
    }

    #[test]
    fn check_finds_gaps_jumps_and_short_tables() {
        let r = AngleRange {
            min_deg: -89.0,
            max_deg: 45.0,
        };
        assert!(lambda().check(r).is_ok());
        let mut c = lambda();
        c.pieces[2].from = 9.0;
        assert!(c.check(r).expect_err("rejected").1.contains("contiguous"));
        let mut c = lambda();
        c.pieces[2].value = 9.0;
        assert!(c.check(r).expect_err("rejected").1.contains("jumps"));
        let mut c = lambda();
        c.pieces[2].to = 40.0;
        assert!(c.check(r).expect_err("rejected").1.contains("covers"));
    }
}
