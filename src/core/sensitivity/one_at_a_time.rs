//! Each parameter −10 % and +10 % alone, at every study pose (§4).

use super::{RunResult, StudySetup, VARIATION};

/// What a varied model gives for one result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Change {
    /// The relative change (0.1 = +10 %).
    Relative(f64),
    /// The varied model has no tension-only equilibrium in this pose.
    NoEquilibrium,
    /// The varied model file breaks a check (a muscle point inside a wrap
    /// surface).
    InvalidModel,
}

impl Change {
    pub fn relative(self) -> Option<f64> {
        match self {
            Change::Relative(v) => Some(v),
            _ => None,
        }
    }

    /// `+12.3 %`, `no equilibrium`, `invalid model`.
    pub fn text(self) -> String {
        match self {
            Change::Relative(v) => format!("{:+.1} %", 100.0 * v),
            Change::NoEquilibrium => "no equilibrium".into(),
            Change::InvalidModel => "invalid model".into(),
        }
    }
}

/// The effect of one parameter at one pose.
#[derive(Debug, Clone, PartialEq)]
pub struct Effect {
    pub param: usize,
    pub pose: usize,
    /// Per output: the change at −10 % and at +10 %.
    pub low: Vec<Change>,
    pub high: Vec<Change>,
}

impl Effect {
    /// The largest |relative change| of output `o` where both variants
    /// solve; infinite where one has no equilibrium or is invalid.
    pub fn size(&self, o: usize) -> f64 {
        [self.low[o], self.high[o]]
            .into_iter()
            .map(|v| v.relative().map_or(f64::INFINITY, f64::abs))
            .fold(0.0, f64::max)
    }

    /// The largest |relative change| among the variants that solve.
    pub fn finite_size(&self, o: usize) -> f64 {
        [self.low[o], self.high[o]]
            .into_iter()
            .filter_map(|v| v.relative().map(f64::abs))
            .fold(0.0, f64::max)
    }
}

/// Varies every parameter alone by ±10 % at every pose of the setup.
pub fn one_at_a_time(setup: &StudySetup) -> Vec<Effect> {
    let n = setup.params.len();
    let mut runs: Vec<[RunResult; 2]> = Vec::with_capacity(n);
    for i in 0..n {
        let run = |k: f64| {
            let mut f = vec![1.0; n];
            f[i] = k;
            setup.run(&f)
        };
        runs.push([run(1.0 - VARIATION), run(1.0 + VARIATION)]);
    }
    let mut out = Vec::new();
    for (pi, _) in setup.poses.iter().enumerate() {
        for (i, r) in runs.iter().enumerate() {
            let rel = |r: &RunResult| -> Vec<Change> {
                (0..setup.outputs.len())
                    .map(|o| match r {
                        Err(_) => Change::InvalidModel,
                        Ok(per_pose) => match per_pose.get(pi).and_then(|v| v.as_ref()?.get(o)) {
                            Some(v) => Change::Relative(setup.relative(pi, o, *v)),
                            None => Change::NoEquilibrium,
                        },
                    })
                    .collect()
            };
            out.push(Effect {
                param: i,
                pose: pi,
                low: rel(&r[0]),
                high: rel(&r[1]),
            });
        }
    }
    out
}
