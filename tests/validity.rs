//! Where the model stops being credible (docs/model.md §Validity): the
//! capacity factor is the least any sharing needs, the labels follow their
//! rules, and docs/model.md holds the everyday grid as measured now.

mod common;

use common::{shipped, Rng};
use neckload::core::capacity::{capacities, neutral_lengths_mm};
use neckload::core::options::{Criterion, PathMode, Stress};
use neckload::core::validity::{assess, everyday_grid, grid_summary, Validity};
use neckload::core::{Loads, Model, Pose, Solution, SolveOptions};

fn solve(model: &Model, pose: Pose, options: &SolveOptions) -> Solution {
    Solution::solve_with(
        model,
        pose,
        Loads::default_for(model),
        options,
        &mut Default::default(),
    )
    .expect("valid")
}

#[test]
fn no_criterion_holds_a_pose_with_less_than_the_capacity_factor() {
    let model = shipped();
    let mut rng = Rng::new(33);
    let mut checked = 0;
    for _ in 0..60 {
        let pose = rng.pose(&model);
        for c in Criterion::ALL {
            let options = model.defaults.with_paths(PathMode::Paper).with_criterion(c);
            let Ok(sol) = Solution::solve_with(
                &model,
                pose,
                Loads::default_for(&model),
                &options,
                &mut Default::default(),
            ) else {
                continue;
            };
            let a = assess(&model, &sol).expect("assessable");
            if !sol.is_ok() {
                continue;
            }
            // The criterion's own largest force / capacity is at least k.
            let caps = capacities(
                &model,
                &sol,
                neutral_lengths_mm(&model, options.paths),
                options.stress,
            );
            let used = caps
                .iter()
                .enumerate()
                .filter_map(|(i, c)| c.map(|c| c.used(sol.muscle_n[i])))
                .fold(0.0, f64::max);
            let k = a.capacity_factor.expect("a solved pose has a factor");
            assert!(
                used >= k * (1.0 - 1e-6) - 1e-9,
                "{c:?} at {pose:?}: uses {used}, k = {k}"
            );
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
}

#[test]
fn the_capacity_factor_scales_inversely_with_the_muscle_stress() {
    let model = shipped();
    let pose = Pose::from_deg(30.0, 15.0, -40.0);
    let k = |stress| {
        let options = SolveOptions {
            stress,
            ..model.defaults
        };
        assess(&model, &solve(&model, pose, &options))
            .expect("ok")
            .capacity_factor
            .expect("holds")
    };
    let (k50, k46) = (k(Stress::Table003), k(Stress::Specific002));
    assert!((k46 / k50 - 50.0 / 46.0).abs() < 1e-6, "{k50} {k46}");
}

#[test]
fn labels_follow_their_rules() {
    let model = shipped();
    let o = model.defaults;
    let label = |b, a, g| assess(&model, &solve(&model, Pose::from_deg(b, a, g), &o)).expect("ok");
    assert_eq!(label(0.0, 0.0, 0.0).validity, Validity::PaperPose);
    assert_eq!(label(40.0, 0.0, 0.0).validity, Validity::PaperPose);
    assert_eq!(label(20.0, 0.0, 30.0).validity, Validity::Combined);
    // The two cases: beyond the muscles, with their factor.
    let a = label(40.0, 20.0, -50.0);
    assert_eq!(a.validity, Validity::BeyondMuscles);
    assert!(a.capacity_factor.expect("finite") > 4.0);
    let a = label(12.5, -19.7, -61.5);
    assert_eq!(a.validity, Validity::BeyondMuscles);
    assert!(a.capacity_factor.expect("finite") > 50.0);
    assert!(a.message(&model).contains("× their capacity"));
    // γ = 75° with wrapped lines: the head has no tension-only balance.
    assert_eq!(label(0.0, 0.0, 75.0).validity, Validity::NoEquilibrium);
    // γ = 98° under −1 G: all at once the muscles could hold it, but the
    // bodies one after another cannot: not a result, and the message says
    // what all at once would need.
    let mut loads = Loads::default_for(&model);
    loads.acceleration_g = glam::DVec3::new(0.0, 0.0, -1.0);
    let sol = Solution::solve_with(
        &model,
        Pose::from_deg(0.0, 0.0, 98.0),
        loads,
        &o,
        &mut Default::default(),
    )
    .expect("valid");
    assert!(!sol.is_ok());
    let a = assess(&model, &sol).expect("ok");
    assert_eq!(a.validity, Validity::NoEquilibrium);
    assert!(a.capacity_factor.is_some_and(|k| k < 1.0));
    assert!(
        a.message(&model).contains("one after another"),
        "{}",
        a.message(&model)
    );
}

#[test]
fn model_md_holds_the_everyday_grid_as_measured() {
    let model = shipped();
    let mut rows = Vec::new();
    for p in [PathMode::Paper, PathMode::Wrapped] {
        for c in Criterion::ALL {
            let o = model.defaults.with_paths(p).with_criterion(c);
            rows.push(
                grid_summary(&model, &o, Loads::default_for(&model), &everyday_grid())
                    .expect("valid"),
            );
        }
    }
    let table = neckload::core::report::markdown::validity_grid(&rows);
    let doc = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/model.md"),
    )
    .expect("doc");
    assert!(
        doc.contains(table.trim()),
        "docs/model.md §Validity is out of date; paste:\n{table}"
    );
}

#[test]
fn the_quick_label_is_the_assessments_label() {
    let model = shipped();
    let mut rng = Rng::new(44);
    for k in 0..300 {
        let paths = if k % 2 == 0 {
            PathMode::Paper
        } else {
            PathMode::Wrapped
        };
        let options = model.defaults.with_paths(paths);
        let Ok(sol) = Solution::solve_with(
            &model,
            rng.pose(&model),
            Loads::default_for(&model),
            &options,
            &mut Default::default(),
        ) else {
            continue;
        };
        let quick = neckload::core::validity::label(&model, &sol).expect("label");
        assert_eq!(
            quick,
            assess(&model, &sol).expect("assess").validity,
            "{:?}",
            sol.kin.pose
        );
    }
}
