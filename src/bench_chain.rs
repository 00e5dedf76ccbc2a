//! Timing of a chain model (HYOID 1.2, the nine-body chain): one pose (kinematics, its paths
//! with their moment arms, static optimisation, joint reactions), a
//! 135-pose β sweep as the plots would take it, and the strength in the
//! six principal directions. Used by `neckload --model-name hyoid12 bench`.

use std::time::Instant;

use crate::core::chain::criterion::ChainCriterion;
use crate::core::chain::kinematics::ChainKinematics;
use crate::core::chain::model::ChainModel;
use crate::core::chain::pose::HeadAngles;
use crate::core::chain::reactions::joint_reactions;
use crate::core::chain::statics::{solve_chain_with, ChainLoads, ChainOptions};
use crate::core::chain::strength::ChainStrength;
use crate::core::strength::Principal;

/// Median timings.
#[derive(Debug, Clone)]
pub struct ChainBenchReport {
    /// The model's short name and its muscle count, for the summary.
    pub model: (String, usize),
    pub pose_median_us: f64,
    pub sweep_poses: usize,
    pub sweep_median_ms: f64,
    pub strength_median_ms: f64,
    /// One pose with each other criterion, and with the passive force (µs).
    pub other_us: Vec<(String, f64)>,
    /// Poses of the timed set the muscles could not hold.
    pub beyond_strength: usize,
    pub repeats: usize,
    /// 300 ms of a rear impact, muscles off, by each integrator: (what,
    /// median ms, right-hand sides evaluated).
    pub motion: Vec<(String, f64, u32)>,
}

impl ChainBenchReport {
    pub fn summary(&self) -> String {
        format!(
            "one {} pose (kinematics + {} muscle paths and moment arms + static optimisation + joint reactions): median {:.1} µs\n{}-pose β sweep: median {:.2} ms\nstrength, 6 principal directions (neutral): median {:.2} ms\n({} of the timed poses beyond the model's strength; medians of {} repeats)",
            self.model.0, self.model.1, self.pose_median_us, self.sweep_poses, self.sweep_median_ms, self.strength_median_ms, self.beyond_strength, self.repeats
        ) + &self
            .other_us
            .iter()
            .map(|(what, us)| format!("\none pose, {what}: median {us:.1} µs"))
            .collect::<String>()
            + &self
                .motion
                .iter()
                .map(|(what, ms, n)| format!("\n{what}: median {ms:.1} ms ({n} evaluations)"))
                .collect::<String>()
    }
}

/// 300 ms of a rear impact (a 3.6 G, 100 ms half-sine on T1), muscles
/// off, bushings damped: by Dormand–Prince (3 rounds) and by RK4 at a
/// 0.1 ms step (1 round: it is the slow one).
fn time_motion(model: &ChainModel) -> Result<Vec<(String, f64, u32)>, String> {
    use crate::core::chain::simulate::{simulate_with, Method, Simulation, REAR_8_KM_H};
    let sim = Simulation::passive(model, REAR_8_KM_H);
    let rest = vec![0.0; model.coordinates.len()];
    let mut out = Vec::new();
    for (what, method, rounds) in [
        (
            "300 ms of a rear impact (3.6 G, 100 ms), muscles off, Dormand–Prince 5(4)",
            Method::Dopri5,
            3,
        ),
        (
            "the same by RK4 at a 0.1 ms step",
            Method::Rk4 { step_s: 1e-4 },
            1,
        ),
    ] {
        let mut times = Vec::new();
        let mut evaluations = 0;
        for _ in 0..rounds {
            let t0 = Instant::now();
            let t = simulate_with(sim, (&rest, &rest), 0.3, 0.001, method)
                .map_err(|e| e.to_string())?;
            times.push(t0.elapsed().as_secs_f64() * 1e3);
            evaluations = t.evaluations;
        }
        out.push((what.to_string(), median(times), evaluations));
    }
    // What the CLI, the app and the JS API run: the scenarios, with the
    // loads read at every millisecond (3 rounds each).
    for name in ["rear8", "gz9"] {
        use crate::core::chain::run::{run_motion, MotionRequest};
        let mut times = Vec::new();
        let mut evaluations = 0;
        for _ in 0..3 {
            let t0 = Instant::now();
            let run = run_motion(model, MotionRequest::named(name)?)?;
            times.push(t0.elapsed().as_secs_f64() * 1e3);
            evaluations = run.trajectory.evaluations;
        }
        let muscles = match model.muscles.is_empty() {
            true => "no muscles: its dampers",
            false => "the excited start: Millard muscles",
        };
        out.push((
            format!("scenario {name} as `simulate --scenario {name}` runs it ({muscles}, range limits, loads every 1 ms)"),
            median(times),
            evaluations,
        ));
    }
    Ok(out)
}

use crate::bench::median;

/// Solves every pose once; returns how many were beyond the model's strength.
fn solve_all(
    model: &ChainModel,
    poses: &[Vec<f64>],
    (loads, options): (&ChainLoads, ChainOptions),
    sink: &mut f64,
) -> usize {
    let mut beyond = 0;
    for q in poses {
        let kin = ChainKinematics::unchecked(model, q);
        match solve_chain_with(model, kin, loads, &options) {
            Ok(s) => {
                let r = joint_reactions(model, &s, loads);
                *sink += r.first().map(|j| j.force_n.z).unwrap_or(0.0);
            }
            Err(_) => beyond += 1,
        }
    }
    beyond
}

/// One pose with each other criterion and with the passive force: the
/// median over `repeats` rounds of `poses` (µs per pose).
fn time_others(
    model: &ChainModel,
    poses: &[Vec<f64>],
    loads: ChainLoads,
    repeats: usize,
    sink: &mut f64,
) -> Vec<(String, f64)> {
    let passive = ChainOptions {
        passive_fibres: true,
        ..ChainOptions::default()
    };
    let others = [
        (
            "Σ stress²",
            loads,
            ChainOptions::with_criterion(ChainCriterion::Stress2),
        ),
        (
            "min max activation (LP, then Σ a²)",
            loads,
            ChainOptions::with_criterion(ChainCriterion::MinMaxActivation),
        ),
        ("Σ activation² with the passive force", loads, passive),
    ];
    others
        .iter()
        .map(|(what, l, c)| {
            let times = (0..repeats)
                .map(|_| {
                    let t0 = Instant::now();
                    solve_all(model, poses, (l, *c), sink);
                    t0.elapsed().as_secs_f64() * 1e6 / poses.len() as f64
                })
                .collect();
            (what.to_string(), median(times))
        })
        .collect()
}

/// Runs the benchmark, `repeats` timed rounds of each (at least 3).
pub fn run(model: &ChainModel, repeats: usize) -> Result<ChainBenchReport, String> {
    let repeats = repeats.max(3);
    let split = HeadAngles::new(model).ok_or("the model has no body named skull")?;
    let loads = ChainLoads::default();
    let (b, a, g) = (
        split.ranges_deg[0],
        split.ranges_deg[1],
        split.ranges_deg[2],
    );
    let poses: Vec<Vec<f64>> = (0..100)
        .map(|i| {
            let t = i as f64 / 99.0;
            split.coordinates(
                b.0 + t * (b.1 - b.0),
                (a.0 + ((t * 7.0) % 1.0) * (a.1 - a.0)) * 0.5,
                (g.0 + ((t * 13.0) % 1.0) * (g.1 - g.0)) * 0.5,
            )
        })
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let sweep: Vec<Vec<f64>> = (0..135)
        .map(|i| split.coordinates(b.0 + (b.1 - b.0) * i as f64 / 134.0, 0.0, 0.0))
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let mut sink = 0.0;
    let (mut per_pose, mut per_sweep, mut per_strength) = (Vec::new(), Vec::new(), Vec::new());
    let mut beyond = 0;
    for _ in 0..repeats + 1 {
        let t0 = Instant::now();
        beyond = solve_all(model, &poses, (&loads, ChainOptions::default()), &mut sink);
        per_pose.push(t0.elapsed().as_secs_f64() * 1e6 / poses.len() as f64);
        let t0 = Instant::now();
        solve_all(model, &sweep, (&loads, ChainOptions::default()), &mut sink);
        per_sweep.push(t0.elapsed().as_secs_f64() * 1e3);
        let t0 = Instant::now();
        let kin = ChainKinematics::unchecked(model, &[0.0; 6]);
        if let Some(st) = ChainStrength::new(model, &kin, &loads, &ChainOptions::default()) {
            for p in Principal::ALL {
                sink += st.along(p.moment_dir()).map(|r| r.0).unwrap_or(0.0);
            }
        }
        per_strength.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    for v in [&mut per_pose, &mut per_sweep, &mut per_strength] {
        v.remove(0);
    }
    let other_us = time_others(model, &poses, loads, repeats, &mut sink);
    std::hint::black_box(sink);
    Ok(ChainBenchReport {
        model: (model.short_name().to_string(), model.muscles.len()),
        pose_median_us: median(per_pose),
        sweep_poses: sweep.len(),
        sweep_median_ms: median(per_sweep),
        strength_median_ms: median(per_strength),
        other_us,
        beyond_strength: beyond,
        repeats,
        motion: time_motion(model)?,
    })
}
