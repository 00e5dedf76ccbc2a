//! The strength window: the same numbers as `neckload strength`, a polar
//! chart per plane, recomputed when the pose changes.

#[path = "common/ui.rs"]
mod ui_common;

use egui_kittest::kittest::Queryable;
use ui_common::{app_harness, set_pose, snapshot_options};
use neckload::core::strength::{Principal, Push, StrengthSetup};
use neckload::core::Pose;

#[test]
fn the_strength_window_shows_the_principal_directions_as_the_command_line_does() {
    let mut h = app_harness();
    h.state_mut().strength.open = true;
    h.run();
    let (model, inputs) = (h.state().model.clone(), h.state().inputs);
    let setup = StrengthSetup::new(&model, Pose::NEUTRAL, inputs.loads(), &inputs.options, Push::Moment).expect("valid");
    for p in Principal::ALL {
        let v = setup.principal(p).chain_nm().expect("neutral holds");
        assert!(h.query_all_by_label(&format!("{v:.1}")).next().is_some(), "{p:?}: {v:.1} shown");
    }
    assert!(h.query_by_label("flexion–extension × lateral bending").is_some());
    assert!(h.query_all_by_label_contains("m. rectus capitis").next().is_some(), "the limiting muscle named");
    h.snapshot_options("ui_strength", &snapshot_options());
    // Another pose: recomputed.
    set_pose(&mut h, 30.0, 0.0, 0.0);
    let setup = StrengthSetup::new(&model, Pose::from_deg(30.0, 0.0, 0.0), inputs.loads(), &inputs.options, Push::Moment).expect("valid");
    let ext = setup.principal(Principal::Extension).chain_nm().expect("holds");
    assert!(h.query_all_by_label(&format!("{ext:.1}")).next().is_some(), "extension at β 30°: {ext:.1}");
}
