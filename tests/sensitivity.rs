//! The sensitivity study (§4): parameters, one at a time, random samples.

use neckload::core::model::ModelDraft;
use neckload::core::sensitivity::{
    one_at_a_time, parameters, spread, study_poses, Change, ParamKind, RandomStudy, StudySetup,
    VARIATION,
};
use neckload::core::wrap::PathMode;
use neckload::core::{Criterion, Loads, Model};

fn setup() -> StudySetup {
    let draft = ModelDraft::builtin().expect("built-in model file");
    StudySetup::paper(&draft).expect("the study poses solve")
}

#[test]
fn parameters_are_every_nonzero_coordinate_phi0_and_the_head_weight() {
    let draft = ModelDraft::builtin().expect("model file");
    let model = Model::builtin().expect("model");
    let params = parameters(&draft);
    let nonzero: usize = model
        .points
        .iter()
        .map(|p| {
            p.neutral_mm
                .to_array()
                .iter()
                .filter(|v| **v != 0.0)
                .count()
        })
        .sum();
    let coords = params
        .iter()
        .filter(|p| matches!(p.kind, ParamKind::Coordinate { .. }))
        .count();
    assert_eq!(coords, nonzero);
    let phi = params
        .iter()
        .find(|p| p.kind == ParamKind::Phi0)
        .expect("φ₀ (E alone)");
    assert!(params.iter().any(|p| p.kind == ParamKind::Phi0Joint));
    // Table 2: E = (35, 0, 98) → atan(98/35) = 70.35°.
    assert!((phi.base - 70.346).abs() < 0.01, "φ₀ = {}", phi.base);
    assert!(params.iter().any(|p| p.kind == ParamKind::HeadWeight));
}

#[test]
fn the_head_weight_moves_every_result_by_exactly_ten_percent() {
    // The statics are linear in the loads: a check of the whole machinery.
    let s = setup();
    assert_eq!(s.poses.len(), 5, "skipped: {:?}", s.skipped);
    let effects = one_at_a_time(&s);
    let w = s
        .params
        .iter()
        .position(|p| p.kind == ParamKind::HeadWeight)
        .expect("head weight");
    for e in effects.iter().filter(|e| e.param == w) {
        for o in 0..s.reactions {
            let (lo, hi) = (e.low[o].relative(), e.high[o].relative());
            assert!((lo.expect("solves") + VARIATION).abs() < 1e-9, "{lo:?}");
            assert!((hi.expect("solves") - VARIATION).abs() < 1e-9, "{hi:?}");
        }
    }
}

#[test]
fn phi0_turns_e_about_o_by_ten_percent_keeping_oe() {
    let s = setup();
    let phi = s
        .params
        .iter()
        .position(|p| p.kind == ParamKind::Phi0)
        .expect("φ₀");
    let mut f = vec![1.0; s.params.len()];
    f[phi] = 1.1;
    // E turned by hand, to compare with the study's own variant.
    let mut d = s.draft.clone();
    let e = d.point_mm("E").expect("E");
    let r = e[0].hypot(e[2]);
    let angle = e[2].atan2(e[0]) * 1.1;
    d.set_point_mm("E", [r * angle.cos(), 0.0, r * angle.sin()]);
    let by_hand = d.build().expect("valid");
    let ee = by_hand.point("E").expect("E").neutral_mm;
    assert!((ee.length() - r).abs() < 1e-9);
    assert!((ee.z.atan2(ee.x) - angle).abs() < 1e-12);
    // The study's own variant gives the same results as the hand-made one.
    let loads = Loads::default_for(&by_hand);
    let direct: Vec<f64> = s
        .poses
        .iter()
        .map(|(_, pose)| {
            let m = by_hand.clone().with_paths(PathMode::Paper);
            neckload::core::Solution::solve(&m, *pose, loads)
                .expect("valid")
                .reaction_n(&m, "FR")
                .map_or(f64::NAN, |v| v.length())
        })
        .collect();
    let fr = s.outputs.iter().position(|o| o == "FR").expect("FR");
    for (p, run) in s.run(&f).expect("valid").iter().enumerate() {
        if let Some(v) = run {
            assert!(
                (v[fr] - direct[p]).abs() < 1e-9,
                "{} vs {}",
                v[fr],
                direct[p]
            );
        }
    }
}

#[test]
fn random_samples_are_seeded_in_range_and_the_same_on_any_thread() {
    let study = RandomStudy::new(setup(), 42);
    let f = study.factors(7);
    assert!(f
        .iter()
        .all(|k| (1.0 - VARIATION..=1.0 + VARIATION).contains(k)));
    assert_eq!(f, study.factors(7));
    assert_ne!(f, study.factors(8));
    let mean: f64 = (0..200).flat_map(|i| study.factors(i)).sum::<f64>() / (200.0 * f.len() as f64);
    assert!((mean - 1.0).abs() < 0.005, "mean factor {mean}");
    let parallel = study.samples(0..64);
    let serial: Vec<_> = (0..64).map(|i| study.sample(i)).collect();
    assert_eq!(parallel, serial);
    // Straight lines: no variant is invalid (the surfaces are left out).
    assert!(parallel.iter().all(|s| !s.invalid_model));
    let (spreads, invalid) = spread(&study.setup, &parallel);
    assert_eq!(invalid, 0);
    for r in &spreads {
        assert!(r.min <= r.p5 && r.p5 <= r.p95 && r.p95 <= r.max, "{r:?}");
        assert!(r.p95_dev <= r.max_dev);
    }
    // All parameters at once move FR at neutral by more than any single
    // one but, in 95 % of samples, by less than 25 %.
    let fr = study
        .setup
        .outputs
        .iter()
        .position(|o| o == "FR")
        .expect("FR");
    let neutral = spreads
        .iter()
        .find(|r| r.pose == 0 && r.output == fr)
        .expect("neutral FR");
    assert!(
        neutral.p95_dev > 0.02 && neutral.p95_dev < 0.25,
        "{neutral:?}"
    );
}

#[test]
fn wrapped_variants_that_break_a_surface_check_are_counted_not_solved() {
    let draft = ModelDraft::builtin().expect("model file");
    let model = draft.build().expect("model");
    let s = StudySetup::new(
        &draft,
        neckload::core::SolveOptions {
            paths: PathMode::Wrapped,
            criterion: Criterion::Paper,
            ..Default::default()
        },
        Loads::default_for(&model),
        study_poses(),
    )
    .expect("setup");
    // γ 75° has no equilibrium with wrapped paths (docs/model.md §Wrap surfaces).
    assert_eq!(s.skipped, vec!["γ 75°".to_string()]);
    let effects = one_at_a_time(&s);
    // PO is 3 mm outside the occiput: −10 % of PO.x (−48 → −43.2 mm) puts it inside.
    let po_x = s
        .params
        .iter()
        .position(|p| p.name == "PO.x")
        .expect("PO.x");
    let e = effects.iter().find(|e| e.param == po_x).expect("effect");
    assert_eq!(e.low[0], Change::InvalidModel);
    assert!(matches!(e.high[0], Change::Relative(_)));
}

#[test]
fn phi0_as_a_joint_angle_turns_everything_above_o() {
    use neckload::core::sensitivity::PHI0_JOINT;
    let s = setup();
    let k = s
        .params
        .iter()
        .position(|p| p.name == PHI0_JOINT)
        .expect("φ₀ (joint)");
    assert_eq!(s.params[k].kind, ParamKind::Phi0Joint);
    let base = s.draft.build().expect("valid");
    let mut d = s.draft.clone();
    let o = d.point_mm("O").expect("O");
    let turn = (s.params[k].base * 0.1).to_radians();
    d.turn_moving_bodies(o, turn);
    let turned = d.build().expect("valid");
    let ground = base
        .bodies
        .iter()
        .position(|b| b.parent.is_none())
        .expect("ground");
    for (p, q) in base.points.iter().zip(&turned.points) {
        let (a, b) = (p.neutral_mm, q.neutral_mm);
        if p.body.index() == ground {
            assert_eq!(a, b, "{} stays", p.name);
        } else {
            // Same distance from O, turned by the same angle in the x–z plane.
            assert!((a.length() - b.length()).abs() < 1e-9, "{}", p.name);
            assert!((a.y - b.y).abs() < 1e-12);
            let da = a.z.atan2(a.x);
            let db = b.z.atan2(b.x);
            assert!(
                ((db - da) - turn).abs() < 1e-9 || a.x.hypot(a.z) < 1e-9,
                "{}: {da} → {db}",
                p.name
            );
        }
    }
    // The relative positions above O are unchanged: E–D, B–TC.
    let dist = |m: &neckload::core::Model, a: &str, b: &str| {
        m.point(a)
            .expect("a")
            .neutral_mm
            .distance(m.point(b).expect("b").neutral_mm)
    };
    for (a, b) in [("E", "D"), ("B", "TC"), ("C1V", "PB")] {
        assert!((dist(&base, a, b) - dist(&turned, a, b)).abs() < 1e-9);
    }
    // The paper's "FR up to 25 %" is this reading (docs/model.md
    // §Sensitivity): 23.1 % in neutral, 25.0 % at β = −80°.
    let effects = one_at_a_time(&s);
    let fr = s.outputs.iter().position(|o| o == "FR").expect("FR");
    let size = |pose: &str| {
        effects
            .iter()
            .find(|e| e.param == k && s.poses[e.pose].0 == pose)
            .map(|e| e.finite_size(fr))
            .expect("effect")
    };
    assert!(
        (size("neutral") - 0.231).abs() < 0.001,
        "{}",
        size("neutral")
    );
    assert!((size("β −80°") - 0.250).abs() < 0.001, "{}", size("β −80°"));
}
