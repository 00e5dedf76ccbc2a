//! All parameters at once, each by a seeded random factor in 0.9 … 1.1
//! (§4), and the spread of the results.

use super::{StudySetup, VARIATION};
use crate::core::rng;

/// One random sample: every parameter's factor and the results per pose.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Per pose; `None` without an equilibrium. Empty if the varied model
    /// file was invalid.
    pub outputs: Vec<Option<Vec<f64>>>,
    pub invalid_model: bool,
}

/// All parameters at once, random within ±10 %.
#[derive(Clone)]
pub struct RandomStudy {
    pub setup: StudySetup,
    pub seed: u64,
}

/// SplitMix64 of (seed, index): the same factors for a sample index on
/// every machine and thread.
fn uniform(seed: u64, index: u64, k: u64) -> f64 {
    let z = seed
        .wrapping_mul(rng::GOLDEN_GAMMA)
        .wrapping_add(index.wrapping_mul(0xD1B5_4A32_D192_ED03))
        .wrapping_add(k.wrapping_mul(0x8CB9_2BA7_2F3D_8DD7));
    rng::unit_from_bits(rng::mix64(z))
}

impl RandomStudy {
    pub fn new(setup: StudySetup, seed: u64) -> RandomStudy {
        RandomStudy { setup, seed }
    }

    /// The factors of sample `index`: each uniform in 0.9 … 1.1, except
    /// φ₀ (joint), which stays 1: φ₀ is varied once, by its E-alone
    /// reading (docs/model.md §Sensitivity).
    pub fn factors(&self, index: u64) -> Vec<f64> {
        self.setup
            .params
            .iter()
            .enumerate()
            .map(|(k, p)| match p.kind {
                super::ParamKind::Phi0Joint => 1.0,
                _ => 1.0 + VARIATION * (2.0 * uniform(self.seed, index, k as u64) - 1.0),
            })
            .collect()
    }

    /// Sample `index`.
    pub fn sample(&self, index: u64) -> Sample {
        match self.setup.run(&self.factors(index)) {
            Ok(outputs) => Sample {
                outputs,
                invalid_model: false,
            },
            Err(_) => Sample {
                outputs: Vec::new(),
                invalid_model: true,
            },
        }
    }

    /// Samples `range`, on every core natively (rayon), in order.
    pub fn samples(&self, range: std::ops::Range<u64>) -> Vec<Sample> {
        #[cfg(not(target_arch = "wasm32"))]
        {
            use rayon::prelude::*;
            range.into_par_iter().map(|i| self.sample(i)).collect()
        }
        #[cfg(target_arch = "wasm32")]
        {
            range.map(|i| self.sample(i)).collect()
        }
    }
}

/// The spread of one result at one pose over the samples.
#[derive(Debug, Clone, PartialEq)]
pub struct Spread {
    pub pose: usize,
    pub output: usize,
    pub base: f64,
    pub min: f64,
    pub max: f64,
    pub p5: f64,
    pub p95: f64,
    /// Largest |relative deviation| from the base.
    pub max_dev: f64,
    /// The 95th percentile of |relative deviation|.
    pub p95_dev: f64,
    /// Samples with an equilibrium at this pose.
    pub solved: usize,
}

/// The spread of every result at every pose, and the counts of samples
/// without an equilibrium and with an invalid model.
pub fn spread(setup: &StudySetup, samples: &[Sample]) -> (Vec<Spread>, usize) {
    let invalid = samples.iter().filter(|s| s.invalid_model).count();
    let mut out = Vec::new();
    for (pi, _) in setup.poses.iter().enumerate() {
        for (o, _) in setup.outputs.iter().enumerate() {
            let mut v: Vec<f64> = samples
                .iter()
                .filter_map(|s| s.outputs.get(pi)?.as_ref()?.get(o).copied())
                .filter(|x| x.is_finite())
                .collect();
            if v.is_empty() {
                continue;
            }
            v.sort_by(f64::total_cmp);
            let mut dev: Vec<f64> = v.iter().map(|x| setup.relative(pi, o, *x).abs()).collect();
            dev.sort_by(f64::total_cmp);
            let q = |s: &[f64], f: f64| s[((s.len() - 1) as f64 * f).round() as usize];
            out.push(Spread {
                pose: pi,
                output: o,
                base: setup.base[pi][o],
                min: v[0],
                max: v[v.len() - 1],
                p5: q(&v, 0.05),
                p95: q(&v, 0.95),
                max_dev: dev[dev.len() - 1],
                p95_dev: q(&dev, 0.95),
                solved: v.len(),
            });
        }
    }
    (out, invalid)
}
