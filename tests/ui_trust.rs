//! What makes the numbers trustworthy in the UI: the strength window (the
//! same numbers as `neckload strength`, a polar chart per plane, recomputed
//! when the pose changes), the validity signal beside the forces, the
//! compression/shear reading of the plots, and presets that say why they
//! cannot be solved.

#[path = "common/ui.rs"]
mod ui_common;

use egui_kittest::kittest::Queryable;
use neckload::core::strength::{Principal, Push, StrengthSetup};
use neckload::core::Pose;
use ui_common::{app_harness, set_pose, snapshot_options};

#[test]
fn the_strength_window_shows_the_principal_directions_as_the_command_line_does() {
    let mut h = app_harness();
    h.state_mut().strength.open = true;
    h.run();
    let (model, inputs) = (h.state().model.clone(), h.state().inputs);
    let setup = StrengthSetup::new(
        &model,
        Pose::NEUTRAL,
        inputs.loads(),
        &inputs.options,
        Push::Moment,
    )
    .expect("valid");
    for p in Principal::ALL {
        let v = setup.principal(p).chain_nm().expect("neutral holds");
        assert!(
            h.query_all_by_label(&format!("{v:.1}")).next().is_some(),
            "{p:?}: {v:.1} shown"
        );
    }
    assert!(h
        .query_by_label("flexion–extension × lateral bending")
        .is_some());
    assert!(
        h.query_all_by_label_contains("m. rectus capitis")
            .next()
            .is_some(),
        "the limiting muscle named"
    );
    h.snapshot_options("ui_strength", &snapshot_options());
    // Another pose: recomputed.
    set_pose(&mut h, 30.0, 0.0, 0.0);
    let setup = StrengthSetup::new(
        &model,
        Pose::from_deg(30.0, 0.0, 0.0),
        inputs.loads(),
        &inputs.options,
        Push::Moment,
    )
    .expect("valid");
    let ext = setup
        .principal(Principal::Extension)
        .chain_nm()
        .expect("holds");
    assert!(
        h.query_all_by_label(&format!("{ext:.1}")).next().is_some(),
        "extension at β 30°: {ext:.1}"
    );
}

#[test]
fn the_forces_panel_says_when_a_pose_is_beyond_the_model() {
    let mut h = app_harness();
    set_pose(&mut h, 40.0, 20.0, -50.0);
    let v = h.state().validity.clone().expect("assessed");
    assert_eq!(
        v.validity,
        neckload::core::validity::Validity::BeyondMuscles
    );
    assert!(h
        .query_by_label_contains("Not a result: beyond the model")
        .is_some());
    assert!(
        h.query_by_label_contains("beyond the model's muscles ·")
            .is_some(),
        "the status bar says it too"
    );
    set_pose(&mut h, 0.0, 0.0, 0.0);
    assert!(h
        .query_by_label_contains("within the paper's poses (one angle")
        .is_some());
    // Compression and shear under each reaction bar.
    assert!(h
        .query_all_by_label_contains("compression 69.9 N")
        .next()
        .is_some());
}

#[test]
fn a_preset_without_an_equilibrium_says_why_and_what_solves_it() {
    let mut h = app_harness();
    h.get_by_label("shoulder check (γ 75°)").click();
    h.run();
    h.run();
    let n = h.state().notice.clone().unwrap_or_default();
    assert!(
        n.contains("wrapped lines") && n.contains("\"paper\""),
        "{n}"
    );
    // With the paper's lines it solves, and says nothing.
    h.state_mut().inputs.options.paths = neckload::core::options::PathMode::Paper;
    h.get_by_label("neutral").click();
    h.run();
    h.get_by_label("shoulder check (γ 75°)").click();
    h.run();
    assert!(h.state().notice.is_none(), "{:?}", h.state().notice);
    assert!(h.state().solution.as_ref().is_ok_and(|s| s.is_ok()));
}

#[test]
fn the_plots_read_joints_as_compression_or_shear() {
    use neckload::core::sweep::JointReading;
    let mut h = app_harness();
    h.state_mut().plots.open = true;
    h.run();
    h.get_by_label("compression").click();
    h.run();
    assert_eq!(h.state().plots.reading, JointReading::Compression);
    {
        // Fig. 7's FR curve is now C7–T1 compression, pose by pose.
        let st = h.state();
        let c = st.plots.sweep(0).expect("Fig. 7 computed");
        let fr = neckload::core::sweep::series_as(&st.model, &c.sols, JointReading::Compression)
            .into_iter()
            .find(|s| s.name == "FR")
            .expect("FR");
        for (sol, v) in c.sols.iter().zip(&fr.values) {
            assert_eq!(*v, sol.joint_load(&st.model, 2).map(|j| j.compression_n));
        }
    }
    h.snapshot_options("ui_plots_compression", &snapshot_options());
    h.get_by_label("shear").click();
    h.run();
    assert_eq!(h.state().plots.reading, JointReading::Shear);
}
