//! HYOID 1.2 in the app: the model switch, its panels, its bones placed by
//! its own kinematics, its link, its JSON and CSV, and a snapshot.

mod common;
#[path = "common/ui.rs"]
mod ui_common;

use egui_kittest::kittest::Queryable;
use neckload::core::chain::model::ChainModel;
use neckload::scene::{Pick, SceneStyle};
use parry3d::query::PointQuery;
use parry3d::shape::TriMesh;
use ui_common::{app_harness, snapshot_options};

/// The model switch's label for a model of the shipped registry.
fn label(name: &str) -> String {
    neckload::core::models::Registry::builtin()
        .entry(name)
        .map(|e| e.label.clone())
        .expect("a shipped model")
}

/// The app showing HYOID 1.2, chosen through the model switch as a user would.
fn hyoid_harness() -> egui_kittest::Harness<'static, neckload::app::NeckloadApp> {
    let mut h = app_harness();
    h.run();
    h.get_by_value(&label("snijders1991")).click();
    h.run();
    h.get_by_label(&label("hyoid12")).click();
    h.run();
    h.run();
    h
}

#[test]
fn the_model_switch_shows_hyoid_with_its_own_panels() {
    let mut h = hyoid_harness();
    assert_eq!(h.state().shown_name(), "hyoid12");
    assert!(h.query_by_label_contains("Posture (HYOID 1.2)").is_some());
    assert!(h.query_by_label_contains("Forces (HYOID 1.2)").is_some());
    // Every coordinate has its slider, every muscle group its header.
    let chain = h.state().chain_state().expect("HYOID state");
    for c in &chain.model.coordinates {
        assert!(
            h.query_by_label_contains(&c.label).is_some(),
            "a slider for {}",
            c.name
        );
    }
    let mut groups: Vec<&str> = chain
        .model
        .muscles
        .iter()
        .map(|m| m.group.as_str())
        .collect();
    groups.dedup();
    for g in &groups {
        assert!(
            h.query_by_label_contains(&format!("{g} · ")).is_some(),
            "a header for the {g} group"
        );
    }
    // Its joints' bars, C0–C1 to C7–T1.
    for j in ["C0–C1", "C3–C4", "C7–T1"] {
        assert!(h.query_by_label_contains(&format!("{j} ")).is_some(), "{j}");
    }
    // Back to the paper's model.
    h.get_by_value(&label("hyoid12")).click();
    h.run();
    h.get_by_label(&label("snijders1991")).click();
    h.run();
    assert_eq!(h.state().shown_name(), "snijders1991");
    assert!(h.query_by_label_contains("Posture (HYOID 1.2)").is_none());
}

#[test]
fn moving_beta_re_solves_and_moves_every_coordinate() {
    let mut h = hyoid_harness();
    let before = h.state().chain_state().expect("state").solve_count;
    h.state_mut().set_head_deg(30.0, 0.0, 0.0);
    h.run();
    let c = h.state().chain_state().expect("state");
    assert!(c.solve_count > before);
    let s = c.solved.as_ref().expect("β 30° solves");
    // Flexion: both pitch coordinates negative (extension +), the rest zero.
    let pitch1 = c.model.coordinate("pitch1").expect("pitch1");
    let pitch2 = c.model.coordinate("pitch2").expect("pitch2");
    assert!(
        c.q_deg[pitch1] < -1.0 && c.q_deg[pitch2] < -1.0,
        "{:?}",
        c.q_deg
    );
    assert!(s.solution.kinematics.q_rad[pitch1] < 0.0);
    // Out of range: clamped, with a notice naming the range.
    h.state_mut().set_head_deg(200.0, 0.0, 0.0);
    h.run();
    let notice = h.state().notice.clone().unwrap_or_default();
    assert!(
        notice.contains("outside") && notice.contains("49.0"),
        "{notice}"
    );
}

#[test]
fn hyoid_bones_sit_under_their_own_muscle_attachments() {
    // The bones are the paper's model's meshes taken back by the inverse of
    // their registration and placed by HYOID's kinematics; HYOID's own path
    // points (from its .osim, not from the meshes) must lie on them.
    let h = hyoid_harness();
    let app = h.state();
    let c = app.chain_state().expect("state");
    let scene = c.scene(SceneStyle::default(), None).expect("a scene");
    assert_eq!(scene.bones.len(), 15, "all 15 bones are placed");
    let bones = neckload::scene::anatomy::build_bones(&app.model);
    let mut distances = Vec::new();
    for inst in &scene.bones {
        let b = &bones[inst.mesh];
        let world: Vec<glam::Vec3> = b
            .mesh
            .points()
            .iter()
            .map(|p| inst.world_from_mesh.transform_point3(*p))
            .collect();
        let tri = TriMesh::new(world, b.mesh.triangles()).expect("a mesh");
        let body = c.model.body(&b.osim_body).expect("its HYOID body");
        // The hyoid group's hyoid-bone ends have no mesh: left out.
        for m in c.model.muscles.iter().filter(|m| m.group != "hyoid") {
            for p in m.path.iter().filter(|p| p.body == body) {
                let at = c
                    .solved
                    .as_ref()
                    .expect("solved")
                    .solution
                    .kinematics
                    .point_mm(body, p.xyz_mm);
                let d = tri.distance_to_point(&parry3d::math::Pose::IDENTITY, at.as_vec3(), true);
                distances.push((d, m.name.clone(), b.name.clone()));
            }
        }
    }
    distances.sort_by(|a, b| a.0.total_cmp(&b.0));
    let n = distances.len();
    for d in distances.iter().rev().take(12) {
        println!("  {:.1} mm: {} on {}", d.0, d.1, d.2);
    }
    let median = distances[n / 2].0;
    let p90 = distances[n * 9 / 10].0;
    println!(
        "{n} HYOID attachments on their bones: median {median:.2} mm, 90th percentile {p90:.2} mm, worst {:.1} mm ({} on {})",
        distances[n - 1].0, distances[n - 1].1, distances[n - 1].2
    );
    assert!(n > 100, "{n} attachments on bones");
    // Measured: median 1.43 mm, 90th percentile 3.91 mm (146 attachments).
    assert!(median < 2.0, "median {median} mm");
    assert!(p90 < 5.0, "90th percentile {p90} mm");
}

#[test]
fn the_link_round_trips_and_bad_values_are_named() {
    let mut h = app_harness();
    h.run();
    let app = h.state_mut();
    app.apply_link("#model=hyoid12&beta=20&gamma=-10&gz=3&passive=1&plots=1");
    assert_eq!(app.shown_name(), "hyoid12");
    assert_eq!(
        app.link(),
        "#model=hyoid12&beta=20&gamma=-10&gz=3&passive=1&plots=1"
    );
    let c = app.chain_state().expect("state");
    assert!(c.options.passive_fibres);
    let s = c.solved.as_ref().expect("solves");
    assert!(
        s.solution.passive_force_n.iter().sum::<f64>() > 1.0,
        "the passive force acts"
    );
    app.apply_link("#model=hyoid12&beta=20&gamma=-10&gz=3&plots=1");
    let c = app.chain_state().expect("state");
    assert_eq!(c.head_deg, [20.0, 0.0, -10.0]);
    assert_eq!(c.loads.acceleration_g.z, 3.0);
    // One coordinate on its own: the link carries all six.
    assert!(app.set_coordinate_deg("pitch1", 5.0));
    let link = app.link();
    assert!(
        link.contains("pitch1=5") && link.contains("yaw2="),
        "{link}"
    );
    app.notice = None;
    app.apply_link(&link);
    assert_eq!(app.link(), link);
    assert!(app.notice.is_none(), "{:?}", app.notice);
    app.apply_link("#model=hyoid12&beta=5&criterion=min-max-activation");
    assert_eq!(
        app.link(),
        "#model=hyoid12&beta=5&criterion=min-max-activation"
    );
    let c = app.chain_state().expect("state");
    assert_eq!(
        c.solved.as_ref().map(|s| s.solution.options.criterion),
        Ok(neckload::core::chain::criterion::ChainCriterion::MinMaxActivation)
    );
    // The force along the tendon: lower full-activation forces than
    // OpenSim's expression, and a link that keeps the choice.
    let full = |app: &neckload::app::NeckloadApp| -> f64 {
        let c = app.chain_state().expect("state");
        c.solved
            .as_ref()
            .expect("solves")
            .solution
            .full_force_n
            .iter()
            .sum()
    };
    app.apply_link("#model=hyoid12&beta=5");
    let opensim = full(app);
    app.apply_link("#model=hyoid12&beta=5&fibre_force=along-tendon");
    assert_eq!(app.link(), "#model=hyoid12&beta=5&fibre_force=along-tendon");
    let along = full(app);
    assert!(
        along < 0.99 * opensim,
        "along the tendon {along} N, OpenSim's {opensim} N"
    );
    app.notice = None;
    app.apply_link("#model=hyoid12&fibre_force=sideways");
    assert!(
        app.notice
            .as_deref()
            .is_some_and(|n| n.contains("fibre_force=sideways")),
        "{:?}",
        app.notice
    );
    app.apply_link("#model=hyoid12&gx=0.5&gz=4&helmet=1.5&helmet_at=70,0,210");
    assert_eq!(
        app.link(),
        "#model=hyoid12&gx=0.5&gz=4&helmet=1.5&helmet_at=70,0,210"
    );
    let c = app.chain_state().expect("state");
    assert_eq!(c.loads.helmet.map(|h| h.mass_kg), Some(1.5));
    let json: serde_json::Value = serde_json::from_str(&c.json()).expect("JSON");
    assert_eq!(json["loads"]["helmet"]["com_mm"][0], 70.0);
    assert_eq!(json["loads"]["acceleration_g"][0], 0.5);
    // Bad values: ignored or clamped, each named.
    app.apply_link("#model=hyoid12&beta=abc&pitch1=90&speed=3");
    let n = app.notice.clone().unwrap_or_default();
    assert!(
        n.contains("beta=abc") && n.contains("pitch1 = 90") && n.contains("speed"),
        "{n}"
    );
    // No model key: the paper's model, with its own keys.
    app.apply_link("#beta=10");
    assert_eq!(app.shown_name(), "snijders1991");
    assert_eq!(app.inputs.angles_deg[0], 10.0);
}

#[test]
fn json_and_csv_of_hyoid_are_the_command_lines() {
    let mut h = hyoid_harness();
    h.state_mut().set_head_deg(10.0, 5.0, 0.0);
    h.run();
    let json: serde_json::Value = serde_json::from_str(&h.state().shown_json()).expect("JSON");
    assert_eq!(json["kind"], "chain");
    assert_eq!(json["muscles"].as_array().map(|m| m.len()), Some(72));
    let model = ChainModel::hyoid12().expect("model");
    let core = {
        use neckload::core::chain::{
            kinematics::ChainKinematics,
            pose::HeadAngles,
            reactions::joint_reactions,
            statics::{solve_chain, ChainLoads},
        };
        let q = HeadAngles::new(&model)
            .expect("split")
            .coordinates(10.0, 5.0, 0.0)
            .expect("in range");
        let loads = ChainLoads::default();
        let s = solve_chain(
            &model,
            ChainKinematics::new(&model, &q).expect("kin"),
            &loads,
        )
        .expect("solves");
        let r = joint_reactions(&model, &s, &loads);
        neckload::core::report::chain::chain_json(&model, &s, &r, &loads)
    };
    // The command line's own JSON for the same head angles.
    let (code, out, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "solve",
        "--json",
        "--beta",
        "10",
        "--alpha",
        "5",
    ]);
    assert_eq!(code, 0, "{err}");
    let cli: serde_json::Value = serde_json::from_str(&out).expect("the CLI's JSON");
    // The same document, every number equal to 1e-9 (the CLI's text
    // round trip aside).
    fn numbers(v: &serde_json::Value, out: &mut Vec<f64>) {
        match v {
            serde_json::Value::Number(n) => out.push(n.as_f64().unwrap_or(f64::NAN)),
            serde_json::Value::Array(a) => a.iter().for_each(|x| numbers(x, out)),
            serde_json::Value::Object(o) => o.values().for_each(|x| numbers(x, out)),
            _ => {}
        }
    }
    let (mut x, mut y) = (Vec::new(), Vec::new());
    numbers(&cli, &mut x);
    numbers(&core, &mut y);
    assert_eq!(
        x.len(),
        y.len(),
        "the command line prints the core's document"
    );
    for (a, b) in x.iter().zip(&y) {
        assert!(
            (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
            "the CLI's {a}, the core's {b}"
        );
    }
    let (a, b) = (&json["muscles"], &cli["muscles"]);
    for i in 0..72 {
        let (x, y) = (
            a[i]["force_n"].as_f64().unwrap_or(f64::NAN),
            b[i]["force_n"].as_f64().unwrap_or(0.0),
        );
        assert!(
            (x - y).abs() < 1e-6,
            "muscle {i}: the app's {x} N, the core's {y} N"
        );
    }
    assert_eq!(
        json["joints"].as_array().map(|j| j.len()),
        cli["joints"].as_array().map(|j| j.len())
    );
    let c = h.state_mut().chain_state_mut().expect("state");
    let csv = c.sweep_csv();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 1 + neckload::app::chain::SWEEP_POSES);
    let header = neckload::core::report::chain::chain_csv_header(
        &model,
        &neckload::core::report::chain::csv_joint_names(&model),
    );
    assert_eq!(format!("{}\n", lines[0]), header);
    assert!(lines[1..]
        .iter()
        .all(|l| l.split(',').nth(9) == Some("ok") || l.contains("beyond-strength")));
}

#[test]
fn hovering_a_hyoid_muscle_names_it() {
    let h = hyoid_harness();
    let c = h.state().chain_state().expect("state");
    let bones = neckload::scene::anatomy::build_bones(&h.state().model);
    let text = c.describe(Pick::Muscle(0), &bones);
    assert!(
        text.contains(&c.model.muscles[0].label) && text.contains(" N"),
        "{text}"
    );
    let text = c.describe(Pick::Bone(0), &bones);
    assert!(text.contains("skull"), "{text}");
}

#[test]
fn snapshot_hyoid() {
    let mut h = hyoid_harness();
    h.state_mut().set_head_deg(20.0, 0.0, 0.0);
    h.run();
    h.run();
    h.snapshot_options("ui_hyoid", &snapshot_options());
}

#[test]
fn snapshot_hyoid_plots_sweep_beta_with_a_gap_beyond_strength() {
    let mut h = hyoid_harness();
    h.state_mut()
        .apply_link("#model=hyoid12&beta=10&gz=4&plots=1");
    h.run();
    h.run();
    let c = h.state().chain_state().expect("state");
    let sw = &c.plot.sweep;
    assert_eq!(sw.x_deg.len(), neckload::app::chain::SWEEP_POSES);
    assert_eq!(
        sw.joints.len(),
        8,
        "C0–C1 … C7–T1, the welded mandible left out"
    );
    assert_eq!(sw.groups.len(), 11);
    let solved = sw.group_n.iter().filter(|g| g.is_some()).count();
    println!(
        "β sweep at +4 Gz: {solved} of {} poses within HYOID's strength, in {:.1} ms",
        sw.x_deg.len(),
        c.plot.compute_ms
    );
    let beyond: Vec<f64> = sw
        .x_deg
        .iter()
        .zip(&sw.group_n)
        .filter(|(_, g)| g.is_none())
        .map(|(x, _)| *x)
        .collect();
    println!("beyond strength at β = {beyond:?}");
    assert!(solved > 10, "most of the sweep solves");
    // A solved pose's group totals are the sums of its muscles' forces.
    let i = sw
        .group_n
        .iter()
        .position(|g| g.is_some())
        .expect("one solves");
    let s = neckload::app::chain::solve_at(&c.model, &sw.poses[i].1, &c.loads, &c.options)
        .expect("solves");
    for (gi, g) in sw.groups.iter().enumerate() {
        let sum: f64 = c
            .model
            .muscles
            .iter()
            .zip(&s.solution.force_n)
            .filter(|(m, _)| &m.group == g)
            .map(|(_, f)| f)
            .sum();
        let got = sw.group_n[i].as_ref().map_or(f64::NAN, |v| v[gi]);
        assert!(
            (got - sum).abs() < 1e-9,
            "{g}: {got} N plotted, {sum} N summed"
        );
    }
    h.snapshot_options("ui_hyoid_plots", &snapshot_options());
}

/// The nine-body chain of seed 001 through the same switch: its static
/// torques and dampers in place of muscles, its beads and dampers drawn,
/// a damper named under the mouse.
#[test]
fn the_model_switch_shows_the_nine_body_chain_with_its_static_torques() {
    let mut h = app_harness();
    h.run();
    h.get_by_value(&label("snijders1991")).click();
    h.run();
    h.get_by_label(&label("ninebody")).click();
    h.run();
    h.run();
    assert_eq!(h.state().shown_name(), "ninebody");
    assert!(h
        .query_by_label_contains("Forces (Nine-body chain)")
        .is_some());
    assert!(h
        .query_by_label_contains("held by its static torque")
        .is_some());
    // C7–T1's static torque at neutral, as `solve` gives it (1.58 N·m).
    assert!(h.query_by_label_contains("c7t1 1.58 N·m").is_some());
    assert!(h
        .query_by_label_contains("splenius (extensor) · c = 350 N·s/m")
        .is_some());
    assert!(
        h.query_by_label_contains("react").is_none(),
        "no muscles to start"
    );
    let chain = h.state().chain_state().expect("chain state");
    let scene = chain.scene(SceneStyle::default(), None).expect("a scene");
    // Nine bodies as beads (the head a ball), three dampers as tubes.
    assert_eq!(scene.markers.len(), 9);
    assert_eq!(scene.tubes.len(), 3);
    let words = chain.describe(Pick::Muscle(0), &[]);
    assert!(
        words.contains("splenius") && words.contains("350 N·s/m"),
        "{words}"
    );
}
