//! The capacity-bounded option (docs/model.md §Validity): every criterion
//! keeps each muscle between 0 and its capacity, still in equilibrium, or
//! the step has no solution.

mod common;

use common::{shipped, Rng};
use neckload::core::capacity::{capacities, neutral_lengths_mm};
use neckload::core::options::{Criterion, PathMode};
use neckload::core::{Loads, Model, Pose, Solution, SolveOptions};

fn solve(m: &Model, pose: Pose, o: &SolveOptions) -> Option<Solution> {
    Solution::solve_with(m, pose, Loads::default_for(m), o, &mut Default::default()).ok()
}

#[test]
fn bounded_solutions_keep_every_muscle_within_capacity_and_balance() {
    let m = shipped();
    let mut rng = Rng::new(77);
    let (mut solved, mut refused) = (0, 0);
    for k in 0..160 {
        let pose = rng.pose(&m);
        let paths = if k % 2 == 0 {
            PathMode::Paper
        } else {
            PathMode::Wrapped
        };
        for c in Criterion::ALL {
            let o = SolveOptions {
                bounded: true,
                ..m.defaults.with_paths(paths).with_criterion(c)
            };
            let Some(sol) = solve(&m, pose, &o) else {
                continue;
            };
            if !sol.is_ok() {
                refused += 1;
                continue;
            }
            let caps = capacities(&m, &sol, neutral_lengths_mm(&m, paths), o.stress);
            for (i, cap) in caps.iter().enumerate() {
                let cap = cap.expect("capacity").capacity_n;
                assert!(
                    sol.muscle_n[i] <= cap * (1.0 + 1e-6) + 1e-9,
                    "{c:?} {pose:?}: {} {} > {cap}",
                    m.muscles[i].name,
                    sol.muscle_n[i]
                );
                assert!(sol.muscle_n[i] >= -1e-9);
            }
            for si in 0..m.steps.len() {
                let (f, mo) = sol.residual(&m, si);
                let size = sol.loads.head_weight_n * (1.0 + sol.loads.acceleration_g.length());
                assert!(
                    f.length() < 1e-6 * size.max(1.0) && mo.length() < 1e-3 * size.max(1.0),
                    "{c:?} {pose:?} step {si}: {f} {mo}"
                );
            }
            solved += 1;
        }
    }
    assert!(
        solved > 100 && refused > 20,
        "solved {solved}, refused {refused}"
    );
}

#[test]
fn a_pose_beyond_the_muscles_has_no_bounded_solution_and_one_within_is_unchanged() {
    let m = shipped();
    for c in Criterion::ALL {
        let o = SolveOptions {
            bounded: true,
            ..m.defaults.with_criterion(c)
        };
        let sol = solve(&m, Pose::from_deg(40.0, 20.0, -50.0), &o).expect("valid");
        assert!(!sol.is_ok(), "{c:?}: 4.2 × capacity would be needed");
        let msg = neckload::core::report::status_message(&m, &sol).expect("a message");
        assert!(msg.starts_with("capacity-bounded"), "{msg}");
        // Neutral is within capacity already: the same forces (to 1e-4 N: the
        // bounds' slack variables carry the QP's small ridge too).
        let free = solve(&m, Pose::NEUTRAL, &m.defaults.with_criterion(c)).expect("valid");
        let bounded = solve(&m, Pose::NEUTRAL, &o).expect("valid");
        for (a, b) in free.muscle_n.iter().zip(&bounded.muscle_n) {
            assert!((a - b).abs() < 1e-4 * a.abs().max(1.0), "{c:?}: {a} vs {b}");
        }
    }
}
