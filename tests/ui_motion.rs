//! HYOID's motion mode in the app: a link opens a scenario at an instant,
//! the body is the simulation's at that instant, playing moves the
//! instant on at the chosen speed, the scrubber and step buttons move it,
//! the link round-trips, and a snapshot of a rear impact.

mod common;
#[path = "common/ui.rs"]
mod ui_common;

use egui_kittest::kittest::Queryable;
use neckload::core::chain::run::{run_motion, MotionRequest};
use ui_common::{app_harness, snapshot_options, Dropped};

#[test]
fn a_link_opens_a_scenario_at_its_instant_with_the_simulations_pose() {
    let mut h = app_harness();
    h.run();
    h.state_mut()
        .apply_link("#model=hyoid12&scenario=rear8&t=0.12&speed=0.1");
    h.run();
    h.run();
    let app = h.state();
    assert_eq!(app.link(), "#model=hyoid12&scenario=rear8&t=0.12&speed=0.1");
    let c = app.chain_state().expect("HYOID");
    assert!(c.motion.open && !c.motion.playing);
    assert_eq!(c.motion.t_s, 0.12);
    // The pose shown is the simulation's at 120 ms (an output time).
    let run = run_motion(&c.model, MotionRequest::named("rear8").expect("rear8")).expect("runs");
    let i = run
        .trajectory
        .time_s
        .iter()
        .position(|t| (t - 0.12).abs() < 1e-9)
        .expect("an output at 120 ms");
    let shown = &c
        .solved
        .as_ref()
        .expect("a frame")
        .solution
        .kinematics
        .q_rad;
    for (a, b) in shown.iter().zip(&run.trajectory.q_rad[i]) {
        assert!((a - b).abs() < 1e-12, "{a} against {b}");
    }
    assert!(
        run.trajectory.q_rad[i].iter().any(|q| q.abs() > 0.2),
        "the neck has moved by 120 ms"
    );
    // The panels say what is shown.
    assert!(h.query_by_label_contains("rear8 at t = 120 ms").is_some());
    assert!(h.query_by_label_contains("NIC max").is_some());
    assert!(h.query_by_label_contains("Nkm max").is_some());
    assert!(h
        .query_all_by_label_contains("head extension (°)")
        .next()
        .is_some());
}

#[test]
fn playing_moves_the_instant_at_the_speed_and_stops_at_the_end() {
    let mut h = app_harness();
    h.run();
    h.state_mut()
        .apply_link("#model=hyoid12&scenario=rear4&speed=0.05");
    let c = h.state().chain_state().expect("HYOID");
    assert!(c.motion.playing, "a link without t= plays");
    h.step();
    let before = h.state().chain_state().expect("HYOID").motion.t_s;
    let frames = h.state().chain_state().expect("HYOID").solve_count;
    for _ in 0..10 {
        h.step();
    }
    let c = h.state().chain_state().expect("HYOID");
    let moved = c.motion.t_s - before;
    println!("10 frames at 1/20 ×: {moved:.5} s");
    // Each frame moves it by the frame's time (kittest's 0.25 s, taken
    // at most 0.1 s) times the speed.
    assert!((moved - 10.0 * 0.1 * 0.05).abs() < 1e-9, "{moved}");
    assert!(c.solve_count > frames, "each new instant is a new frame");
    // Step and the end.
    let end = c.motion.duration_s();
    h.get_by_label("pause").click();
    h.run();
    let t0 = h.state().chain_state().expect("HYOID").motion.t_s;
    h.get_by_label("step +").click();
    h.run();
    let t1 = h.state().chain_state().expect("HYOID").motion.t_s;
    assert!((t1 - t0 - 0.001).abs() < 1e-9, "{t0} → {t1}");
    {
        let c = h.state_mut().chain_state_mut().expect("HYOID");
        c.motion.t_s = end - 0.0005;
        c.motion.playing = true;
    }
    for _ in 0..5 {
        h.step();
    }
    let c = h.state().chain_state().expect("HYOID");
    assert_eq!(c.motion.t_s, end);
    assert!(!c.motion.playing, "it stops at the end");
    // Leaving motion mode gives the static pose back.
    h.get_by_label("Motion: a crash or a G onset").click();
    h.run();
    let c = h.state().chain_state().expect("HYOID");
    assert!(!c.motion.open);
    let q = &c.solved.as_ref().expect("solves").solution.kinematics.q_rad;
    assert!(q.iter().all(|v| *v == 0.0), "{q:?}");
}

#[test]
fn a_bad_scenario_in_a_link_is_named() {
    let mut h = app_harness();
    h.run();
    let app = h.state_mut();
    app.apply_link("#model=hyoid12&scenario=rear99");
    let notice = app.notice.clone().unwrap_or_default();
    assert!(
        notice.contains("rear99") && notice.contains("rear8"),
        "{notice}"
    );
    assert!(!app.chain_state().expect("HYOID").motion.open);
    app.apply_link("#model=hyoid12&t=0.1");
    let notice = app.notice.clone().unwrap_or_default();
    assert!(notice.contains("give scenario="), "{notice}");
}

#[test]
fn snapshot_hyoid_rear_impact() {
    let mut h = app_harness();
    h.run();
    h.state_mut()
        .apply_link("#model=hyoid12&scenario=rear8&t=0.15");
    h.run();
    h.run();
    h.snapshot_options("ui_hyoid_rear8", &snapshot_options());
}

#[test]
fn a_head_restraint_from_a_link_is_drawn_and_pushes_the_head() {
    let mut h = app_harness();
    h.run();
    h.state_mut()
        .apply_link("#model=hyoid12&scenario=rear8&restraint=40,50&t=0.11");
    h.run();
    let app = h.state();
    assert_eq!(
        app.link(),
        "#model=hyoid12&scenario=rear8&restraint=40,50&t=0.11"
    );
    let c = app.chain_state().expect("HYOID");
    let scene = c
        .scene(neckload::scene::SceneStyle::default(), None)
        .expect("a scene");
    assert!(!scene.surfaces.is_empty(), "the pad is drawn");
    let run = c.motion.ok_run().expect("a run");
    let pushed = run.loads[110].restraint.expect("the pad touches at 110 ms");
    assert!(pushed.force_n.length() > 100.0, "{:?}", pushed.force_n);
    assert!(h.query_by_label_contains("head restraint").is_some());
    // A bad restraint is named and left off.
    let app = h.state_mut();
    app.apply_link("#model=hyoid12&scenario=rear8&restraint=500,0");
    let notice = app.notice.clone().unwrap_or_default();
    assert!(
        notice.contains("restraint=500,0") && notice.contains("backset"),
        "{notice}"
    );
    assert!(app.chain_state().expect("HYOID").motion.restraint.is_none());
}

#[test]
fn a_dropped_pulse_file_runs_in_motion_mode_or_is_named_at_its_line() {
    let mut h = app_harness();
    h.run();
    h.state_mut().apply_link("#model=hyoid12");
    h.run();
    // A bad file: named at its line, nothing changes.
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(
            "sled.csv".into(),
            b"t_s,forward_g\n0,1\n0.05,99\n".to_vec(),
        )));
    h.step();
    let n = h.state().notice.clone().unwrap_or_default();
    assert!(n.contains("sled.csv:3: 99 G"), "{n}");
    assert!(!h.state().chain_state().expect("HYOID").motion.open);
    // A good one: motion mode runs it, and the notice says a link cannot carry it.
    let mut text = "t_s,forward_g\n".to_string();
    for i in 0..=100 {
        let t = i as f64 * 1e-3;
        text += &format!("{t},{}\n", 3.6 * (std::f64::consts::PI * t / 0.1).sin());
    }
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(
            "sled.csv".into(),
            text.into_bytes(),
        )));
    h.step();
    h.step();
    let n = h.state().notice.clone().unwrap_or_default();
    assert!(
        n.contains("sled.csv: 101 samples") && n.contains("a link cannot carry"),
        "{n}"
    );
    let c = h.state().chain_state().expect("HYOID");
    assert!(c.motion.open);
    assert_eq!(c.motion.scenario_name(), "pulse-file");
    let run = c.motion.ok_run().expect("it ran");
    assert!((run.request.duration_s - 0.3).abs() < 1e-12);
    // The same half-sine as rear8: the same motion, to the table's sampling.
    let rear8 = run_motion(&c.model, MotionRequest::named("rear8").expect("rear8")).expect("runs");
    let peak = |r: &neckload::core::chain::run::MotionRun| {
        r.head
            .iter()
            .map(|h| h.extension_deg)
            .fold(f64::MIN, f64::max)
    };
    assert!(
        (peak(run) - peak(&rear8)).abs() < 0.05,
        "{} against {}",
        peak(run),
        peak(&rear8)
    );
    assert!(
        !h.state().link().contains("scenario="),
        "{}",
        h.state().link()
    );
}
