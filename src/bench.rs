//! Timing of the solver: one pose, a 1341-pose β sweep (−89…45° in 0.1°
//! steps) and as many poses over the whole γ range (where muscles wrap). Used by `neckload bench` and `cargo bench`.

use std::time::Instant;

use crate::core::sweep::{self, SweepSpec};
use crate::core::wrap::path::PathCache;
use crate::core::{Angle, Criterion, InputError, Loads, Model, Pose, Solution, SolveOptions};

/// Median timings.
#[derive(Debug, Clone)]
pub struct BenchReport {
    /// Median time to solve one pose (kinematics + every step), µs.
    pub pose_median_us: f64,
    /// Median time for the whole β sweep, ms.
    pub sweep_median_ms: f64,
    /// Poses in the sweep.
    pub sweep_poses: usize,
    /// Median time for a sweep of as many poses over the whole γ range, ms
    /// (where muscles wrap).
    pub gamma_sweep_median_ms: f64,
    /// Median time to solve one pose with each criterion, µs.
    pub criteria_pose_us: Vec<(Criterion, f64)>,
    /// Median time of one strength study at neutral (the six principal
    /// directions with their ceilings and limiting muscles, and 26 more
    /// directions), ms.
    pub strength_study_ms: f64,
    /// Median time to label one pose (the capacity factor's programme), µs.
    pub validity_us: f64,
    /// Median time to load the embedded bones (decode, subdivide, smooth
    /// normals: what start-up does instead of meshing), ms.
    pub bones_load_ms: f64,
    /// How many timed repeats each median is over.
    pub repeats: usize,
    /// The options timed.
    pub options: SolveOptions,
}

impl BenchReport {
    /// The report as printed by `neckload bench` and `cargo bench`.
    pub fn summary(&self) -> String {
        let criteria: String = self
            .criteria_pose_us
            .iter()
            .map(|(c, t)| format!("\none pose with criterion {}: median {t:.2} µs", c.name()))
            .collect();
        format!(
            "paths: {}, criterion: {}\none pose (kinematics + paths + 3 steps): median {:.2} µs\n{}-pose β sweep: median {:.3} ms\n{}-pose γ sweep (−98…98°): median {:.3} ms{criteria}\nstrength study (6 principal + 26 directions, neutral): median {:.2} ms\nvalidity of one pose (capacity factor): median {:.1} µs\nbones loaded (decode + subdivide + normals): median {:.1} ms\n(medians of {} repeats)",
            self.options.paths.name(),
            self.options.criterion.name(),
            self.pose_median_us,
            self.sweep_poses,
            self.sweep_median_ms,
            self.sweep_poses,
            self.gamma_sweep_median_ms,
            self.strength_study_ms,
            self.validity_us,
            self.bones_load_ms,
            self.repeats
        )
    }
}

/// The sweep timed: β over the model's whole range in 0.1° steps.
pub fn bench_sweep(model: &Model) -> SweepSpec {
    let r = model.range(Angle::Beta);
    SweepSpec {
        angle: Angle::Beta,
        from_deg: r.min_deg,
        to_deg: r.max_deg,
        step_deg: 0.1,
    }
}

/// The same number of poses over the whole γ range, where wrap surfaces are
/// used most.
pub fn bench_gamma_sweep(model: &Model, poses: usize) -> SweepSpec {
    let r = model.range(Angle::Gamma);
    SweepSpec {
        angle: Angle::Gamma,
        from_deg: r.min_deg,
        to_deg: r.max_deg,
        step_deg: (r.max_deg - r.min_deg) / (poses.max(2) - 1) as f64,
    }
}

/// The median of timings (the upper one of an even count; 0 for none).
pub(crate) fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(0.0)
}

/// The median time (µs) to solve one of `poses`, over `repeats` rounds
/// after a warm-up round.
fn time_poses(
    model: &Model,
    options: &SolveOptions,
    poses: &[Pose],
    loads: Loads,
    repeats: usize,
    sink: &mut f64,
) -> Result<f64, InputError> {
    let mut per_pose = Vec::with_capacity(repeats);
    for _ in 0..repeats + 1 {
        let t0 = Instant::now();
        for p in poses {
            let s = Solution::solve_with(model, *p, loads, options, &mut PathCache::default())?;
            *sink += s.muscle_n.first().copied().unwrap_or(0.0);
        }
        per_pose.push(t0.elapsed().as_secs_f64() * 1e6 / poses.len().max(1) as f64);
    }
    per_pose.remove(0); // warm-up
    Ok(median(per_pose))
}

/// The median times of one strength study at neutral (ms) and of one
/// pose's validity label over `poses` (µs).
fn time_analyses(
    model: &Model,
    options: &SolveOptions,
    poses: &[Pose],
    repeats: usize,
    sink: &mut f64,
) -> Result<(f64, f64), InputError> {
    use crate::core::strength::{sphere, Push, StrengthSetup, Study};
    let loads = Loads::default_for(model);
    let dirs = sphere(26);
    let sols: Vec<Solution> = poses
        .iter()
        .map(|p| Solution::solve_with(model, *p, loads, options, &mut PathCache::default()))
        .collect::<Result<_, _>>()?;
    let (mut study, mut label) = (Vec::new(), Vec::new());
    for _ in 0..repeats + 1 {
        let t0 = Instant::now();
        let setup = StrengthSetup::new(model, Pose::NEUTRAL, loads, options, Push::Moment)?;
        let s = Study::run(&setup, &dirs);
        *sink += s.principal[0].chain_nm().unwrap_or(0.0);
        study.push(t0.elapsed().as_secs_f64() * 1e3);
        let t0 = Instant::now();
        for sol in &sols {
            let a = crate::core::validity::assess(model, sol)?;
            *sink += a.capacity_factor.unwrap_or(0.0);
        }
        label.push(t0.elapsed().as_secs_f64() * 1e6 / sols.len().max(1) as f64);
    }
    study.remove(0);
    label.remove(0);
    Ok((median(study), median(label)))
}

/// Runs the benchmark. `repeats` timed rounds of each (at least 3).
pub fn run(
    model: &Model,
    options: &SolveOptions,
    repeats: usize,
) -> Result<BenchReport, InputError> {
    let repeats = repeats.max(3);
    let loads = Loads::default_for(model);
    // Poses spread over all three angles, solved in rounds of 100.
    let poses: Vec<Pose> = (0..100)
        .map(|i| {
            let t = i as f64 / 99.0;
            let (b, a, g) = (
                model.range(Angle::Beta),
                model.range(Angle::Alpha),
                model.range(Angle::Gamma),
            );
            Pose::from_deg(
                b.min_deg + t * (b.max_deg - b.min_deg),
                (a.min_deg + ((t * 7.0) % 1.0) * (a.max_deg - a.min_deg)) * 0.5,
                (g.min_deg + ((t * 13.0) % 1.0) * (g.max_deg - g.min_deg)) * 0.5,
            )
        })
        .collect();
    let mut sink = 0.0;
    let pose_median_us = time_poses(model, options, &poses, loads, repeats, &mut sink)?;
    let mut criteria_pose_us = Vec::new();
    for c in Criterion::ALL {
        let with_c = options.with_criterion(c);
        criteria_pose_us.push((
            c,
            time_poses(model, &with_c, &poses, loads, repeats, &mut sink)?,
        ));
    }
    let spec = bench_sweep(model);
    let mut per_sweep = Vec::with_capacity(repeats);
    let mut n = 0;
    for _ in 0..repeats + 1 {
        let t0 = Instant::now();
        let sols = sweep::run(model, options, Pose::NEUTRAL, loads, spec)?;
        per_sweep.push(t0.elapsed().as_secs_f64() * 1e3);
        n = sols.len();
        sink += sols.last().map(|s| s.muscle_n[0]).unwrap_or(0.0);
    }
    per_sweep.remove(0);
    let gspec = bench_gamma_sweep(model, n);
    let mut per_gamma = Vec::with_capacity(repeats);
    for _ in 0..repeats + 1 {
        let t0 = Instant::now();
        let sols = sweep::run(model, options, Pose::NEUTRAL, loads, gspec)?;
        per_gamma.push(t0.elapsed().as_secs_f64() * 1e3);
        sink += sols.last().map(|s| s.muscle_n[0]).unwrap_or(0.0);
    }
    per_gamma.remove(0);
    let (strength_study_ms, validity_us) =
        time_analyses(model, options, &poses, repeats, &mut sink)?;
    let mut per_load = Vec::with_capacity(repeats);
    for _ in 0..repeats + 1 {
        let t0 = Instant::now();
        let bones = crate::scene::anatomy::build_bones(model);
        per_load.push(t0.elapsed().as_secs_f64() * 1e3);
        sink += bones.len() as f64;
    }
    per_load.remove(0);
    std::hint::black_box(sink);
    Ok(BenchReport {
        bones_load_ms: median(per_load),
        strength_study_ms,
        validity_us,
        pose_median_us,
        criteria_pose_us,
        sweep_median_ms: median(per_sweep),
        sweep_poses: n,
        gamma_sweep_median_ms: median(per_gamma),
        repeats,
        options: *options,
    })
}
