//! HYOID's loads in motion (core::chain::motion) and its scenarios
//! (core::chain::scenario), checked against what they must be: at a
//! balanced rest the joint reactions are the statics'; the neck's load on
//! the head is the head's mass times its acceleration (its positions
//! differenced along a trajectory, not the twists) less its weight; with
//! the muscles off it is the skull's joint reaction; Nkm by hand.

use glam::DVec3;
use neckload::core::chain::injury::{
    nkm, NKM_EXTENSION_INTERCEPT_NM, NKM_FLEXION_INTERCEPT_NM, NKM_SHEAR_INTERCEPT_N,
};
use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::motion::{loads_at, HeadLoad};
use neckload::core::chain::reactions::joint_reactions;
use neckload::core::chain::scenario::{scenario, start_drive, MuscleDrive, Start, SCENARIOS};
use neckload::core::chain::simulate::{simulate, Pulse, Simulation, REAR_8_KM_H};
use neckload::core::chain::statics::{solve_chain, ChainLoads};

mod common;

use common::{hyoid, tol};

#[test]
fn at_a_balanced_rest_the_reactions_are_the_statics() {
    let m = hyoid();
    let loads = ChainLoads::default();
    let MuscleDrive::Held(tensions) =
        start_drive(&m, &loads, Start::Balanced).expect("neutral balances")
    else {
        panic!("held tensions")
    };
    let rest = vec![0.0; m.coordinates.len()];
    let sim = Simulation {
        muscle_force_n: Some(&tensions),
        ..Simulation::passive(&m, Pulse::None)
    };
    let got = loads_at(&sim, 0.0, (&rest, &rest), &[]).expect("loads");
    let worst_acc = got.qddot_rad_s2.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    assert!(
        worst_acc < tol::BALANCED_ACCELERATION_RAD_S2,
        "{worst_acc:e} rad/s²"
    );
    let kin = ChainKinematics::new(&m, &rest).expect("neutral");
    let s = solve_chain(&m, kin, &loads).expect("balanced");
    let want = joint_reactions(&m, &s, &loads);
    assert_eq!(got.reactions.len(), want.len());
    for (g, w) in got.reactions.iter().zip(&want) {
        // The inertia's share is the mass times the residual acceleration.
        assert!(
            (g.force_n - w.force_n).length() < 1e-3,
            "{:?} against {:?}",
            g.force_n,
            w.force_n
        );
        assert!((g.moment_nm - w.moment_nm).length() < 1e-3);
    }
}

/// The head's centre of mass (mm) and the skull's turn at `q`.
fn head_com_mm(m: &neckload::core::chain::model::ChainModel, q: &[f64]) -> DVec3 {
    let skull = m.body("skull").expect("skull");
    ChainKinematics::unchecked(m, q).point_mm(skull, m.bodies[skull].com_mm)
}

#[test]
fn the_neck_pushes_the_head_by_its_mass_times_its_acceleration() {
    // A rear impact with the muscles off; every 0.2 ms, the head's centre
    // of mass differenced twice against the force from the twists.
    let m = hyoid();
    let sim = Simulation::passive(&m, REAR_8_KM_H);
    let rest = vec![0.0; m.coordinates.len()];
    let dt = 2e-4;
    let t = simulate(sim, (&rest, &rest), 0.12, dt).expect("runs");
    let skull = m.body("skull").expect("skull");
    let mass = m.bodies[skull].mass_kg;
    let g = m.gravity_m_s2.length();
    let (mut worst, mut largest) = (0.0_f64, 0.0_f64);
    for i in (1..t.time_s.len() - 1).step_by(25) {
        let p = |j: usize| head_com_mm(&m, &t.q_rad[j]);
        let acc = (p(i + 1) - 2.0 * p(i) + p(i - 1)) / (dt * dt) / 1000.0;
        let field = -g * sim.loads_at(t.time_s[i]).acceleration_g;
        let want = mass * (acc - field);
        let l = loads_at(&sim, t.time_s[i], (&t.q_rad[i], &t.qdot_rad_s[i]), &[]).expect("loads");
        let head = l.head.expect("a head");
        let turn = ChainKinematics::unchecked(&m, &t.q_rad[i]).world_from_body[skull].matrix3;
        let got = turn * head.force_n;
        worst = worst.max((got - want).length());
        largest = largest.max(want.length());
    }
    println!("the head's force from the twists against its positions: worst {worst:.2e} N of {largest:.1} N");
    assert!(largest > 50.0, "{largest}");
    assert!(worst < 2e-3 * largest, "{worst} N of {largest} N");
}

#[test]
fn with_the_muscles_off_the_head_load_is_the_skull_joint_reaction() {
    let m = hyoid();
    let sim = Simulation::passive(&m, REAR_8_KM_H);
    let rest = vec![0.0; m.coordinates.len()];
    let t = simulate(sim, (&rest, &rest), 0.1, 0.01).expect("runs");
    let skull = m.body("skull").expect("skull");
    for i in [3, 6, 9] {
        let l = loads_at(&sim, t.time_s[i], (&t.q_rad[i], &t.qdot_rad_s[i]), &[]).expect("loads");
        let head = l.head.expect("head");
        let r = l
            .reactions
            .iter()
            .find(|r| r.child == skull)
            .expect("the skull's joint");
        let turn = ChainKinematics::unchecked(&m, &t.q_rad[i]).world_from_body[skull].matrix3;
        let d = (turn * head.force_n - r.force_n).length();
        assert!(d < 1e-6, "{d} N at {} s", t.time_s[i]);
    }
}

#[test]
fn nkm_is_each_load_over_its_intercept() {
    let head = |fx: f64, my: f64| HeadLoad {
        force_n: DVec3::new(fx, 0.0, 0.0),
        moment_nm: DVec3::new(0.0, my, 0.0),
    };
    // The head's moment on the neck is minus the neck's on the head.
    let n = nkm(&head(-200.0, 20.0));
    assert_eq!(n.kind, "ep");
    assert!(
        (n.value - (200.0 / NKM_SHEAR_INTERCEPT_N + 20.0 / NKM_EXTENSION_INTERCEPT_NM)).abs()
            < 1e-12
    );
    let n = nkm(&head(300.0, -30.0));
    assert_eq!(n.kind, "fa");
    assert!(
        (n.value - (300.0 / NKM_SHEAR_INTERCEPT_N + 30.0 / NKM_FLEXION_INTERCEPT_NM)).abs() < 1e-12
    );
}

#[test]
fn every_scenario_has_its_named_pulse() {
    let g = 9.80665;
    for s in SCENARIOS.iter() {
        assert_eq!(scenario(s.name).expect("found").name, s.name);
        let dv = s.pulse.delta_v_m_s(g, s.duration_s);
        println!(
            "{}: Δv {:.2} km/h, peak {:?}",
            s.name,
            dv.length() * 3.6,
            s.pulse
        );
    }
    let dv = |name: &str| scenario(name).expect(name).pulse.delta_v_m_s(g, 1.0).x * 3.6;
    assert!((dv("rear8") - 8.09).abs() < 0.01);
    assert!((dv("rear6") - 6.0).abs() < 0.01);
    assert!((dv("rear4") - 4.0).abs() < 0.01);
    assert!((dv("frontal8") + 8.09).abs() < 0.01);
    let gz = scenario("gz9").expect("gz9").pulse;
    assert!((gz.acceleration_g(1.0).z + 1.0 - 9.0).abs() < 1e-12);
    assert!((gz.acceleration_g(0.5).z + 1.0 - 5.0).abs() < 1e-12);
    let e = scenario("nope").expect_err("no such");
    assert!(e.contains("rear8") && e.contains("ejection"), "{e}");
}

#[test]
fn a_balanced_start_stays_near_neutral_without_a_pulse() {
    let m = hyoid();
    let loads = ChainLoads::default();
    let MuscleDrive::Held(tensions) = start_drive(&m, &loads, Start::Balanced).expect("balances")
    else {
        panic!("held tensions")
    };
    let rest = vec![0.0; m.coordinates.len()];
    let held = Simulation {
        muscle_force_n: Some(&tensions),
        ..Simulation::passive(&m, Pulse::None)
    };
    let t = simulate(held, (&rest, &rest), 0.3, 0.01).expect("runs");
    let drift = t
        .q_rad
        .iter()
        .flatten()
        .fold(0.0_f64, |a, v| a.max(v.abs().to_degrees()));
    let free = simulate(
        Simulation::passive(&m, Pulse::None),
        (&rest, &rest),
        0.3,
        0.01,
    )
    .expect("runs");
    let fall = free
        .q_rad
        .iter()
        .flatten()
        .fold(0.0_f64, |a, v| a.max(v.abs().to_degrees()));
    println!("300 ms without a pulse: balanced drifts {drift:.2e}°, at rest with the muscles off {fall:.2}°");
    assert!(drift < 0.01, "{drift}°");
    assert!(fall > 1.0, "{fall}°");
}

#[test]
fn a_range_limit_is_its_energys_slope_and_zero_within_the_range() {
    use neckload::core::chain::limits::DEFAULT_LIMITS as L;
    let range = (-0.3, 0.4);
    let h = 1e-7;
    for q in [-0.5, -0.33, -0.31, -0.3, 0.0, 0.39, 0.4, 0.41, 0.42, 0.6] {
        let slope = -(L.energy_j(range, q + h) - L.energy_j(range, q - h)) / (2.0 * h);
        let f = L.force_nm(range, q, 0.0);
        assert!(
            (f - slope).abs() < 1e-5 * (1.0 + f.abs()),
            "{q}: {f} against {slope}"
        );
    }
    assert_eq!(L.force_nm(range, 0.1, 3.0), 0.0);
    // Past the transition: the full stiffness (N·m per degree) and damping.
    let past = 0.4 + 5f64.to_radians();
    let k = L.stiffness_nm_per_deg * 180.0 / std::f64::consts::PI;
    assert!((L.force_nm(range, past, 0.0) + k * 5f64.to_radians()).abs() < 1e-9);
    let c = L.damping_nm_s_per_deg * 180.0 / std::f64::consts::PI;
    assert!((L.force_nm(range, past, 1.0) - L.force_nm(range, past, 0.0) + c).abs() < 1e-9);
}

/// The kinetic energy, gravity's and the bushings' and the limits'.
fn total_energy_j(
    m: &neckload::core::chain::model::ChainModel,
    limits: &neckload::core::chain::limits::RangeLimits,
    q: &[f64],
    v: &[f64],
) -> f64 {
    use neckload::core::chain::dynamics::{kinetic_energy_j, potential_energy_j};
    let kin = ChainKinematics::unchecked(m, q);
    let stops: f64 = m
        .coordinates
        .iter()
        .zip(q)
        .map(|(c, q)| limits.energy_j((c.min_rad, c.max_rad), *q))
        .sum();
    kinetic_energy_j(m, &kin, v) + potential_energy_j(m, &kin, &ChainLoads::default()) + stops
}

#[test]
fn undamped_range_limits_keep_the_energy_through_a_fall_into_them() {
    // Released well past pitch2's lower end, nothing damped: the head
    // falls, the limit throws it back, and the energy stays.
    use neckload::core::chain::limits::{RangeLimits, DEFAULT_LIMITS};
    let m = hyoid();
    let limits = RangeLimits {
        damping_nm_s_per_deg: 0.0,
        ..DEFAULT_LIMITS
    };
    let pitch = m.coordinate("pitch2").expect("pitch2");
    let mut q = vec![0.0; m.coordinates.len()];
    q[pitch] = m.coordinates[pitch].min_rad + 0.01;
    let sim = Simulation {
        bushing_damping: false,
        limits: Some(limits),
        ..Simulation::passive(&m, Pulse::None)
    };
    let t = simulate(sim, (&q, &vec![0.0; q.len()]), 0.5, 0.005).expect("runs");
    let e0 = total_energy_j(&m, &limits, &t.q_rad[0], &t.qdot_rad_s[0]);
    let (mut worst, mut deepest, mut swing) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (q, v) in t.q_rad.iter().zip(&t.qdot_rad_s) {
        worst = worst.max((total_energy_j(&m, &limits, q, v) - e0).abs());
        deepest = deepest.max(m.coordinates[pitch].min_rad - q[pitch]);
        let kin = ChainKinematics::unchecked(&m, q);
        swing = swing.max(neckload::core::chain::dynamics::kinetic_energy_j(
            &m, &kin, v,
        ));
    }
    println!(
        "into the limit and back: {:.2}° past the end, energy drift {worst:.2e} J of {swing:.3} J kinetic ({} evaluations)",
        deepest.to_degrees(),
        t.evaluations
    );
    assert!(deepest > 0.5f64.to_radians(), "it reached the limit");
    assert!(
        worst < tol::ENERGY_DRIFT_REL * 10.0 * swing,
        "{worst} J of {swing} J"
    );
}

#[test]
fn the_range_limits_hold_a_rear_impact_near_the_ends() {
    use neckload::core::chain::run::{run_motion, MotionRequest};
    let m = hyoid();
    let free = run_motion(
        &m,
        MotionRequest {
            limits: None,
            ..MotionRequest::named("rear8").expect("rear8")
        },
    )
    .expect("runs");
    let held = run_motion(&m, MotionRequest::named("rear8").expect("rear8")).expect("runs");
    let past = |run: &neckload::core::chain::run::MotionRun| -> f64 {
        run.trajectory
            .q_rad
            .iter()
            .flat_map(|q| {
                m.coordinates
                    .iter()
                    .zip(q)
                    .map(|(c, q)| (q - c.max_rad).max(c.min_rad - q).max(0.0))
            })
            .fold(0.0, f64::max)
            .to_degrees()
    };
    let (f, h) = (past(&free), past(&held));
    println!("rear8 at 300 ms: furthest past an end {f:.1}° without limits, {h:.1}° with");
    assert!(f > 10.0, "{f}");
    assert!(h < 8.0, "{h}");
}

#[test]
fn simulate_runs_a_scenario_as_csv_and_as_json_with_the_same_numbers() {
    let args = |json: bool| {
        let mut a = vec![
            "--model-name",
            "hyoid12",
            "simulate",
            "--scenario",
            "rear8",
            "--dt-out",
            "0.01",
        ];
        if json {
            a.push("--json");
        }
        let (code, out, err) = common::neckload(&a);
        assert_eq!(code, 0, "{err}");
        out
    };
    let csv = args(false);
    let doc: serde_json::Value = serde_json::from_str(&args(true)).expect("JSON");
    assert_eq!(doc["schema"], 2);
    assert_eq!(doc["kind"], "simulation");
    assert_eq!(doc["scenario"], "rear8");
    assert_eq!(doc["start"], "excited");
    let times = doc["time_s"].as_array().expect("times");
    assert_eq!(times.len(), 31);
    for key in ["q_deg", "t1_acceleration_g", "in_range"] {
        assert_eq!(doc[key].as_array().expect(key).len(), 31, "{key}");
    }
    for key in [
        "extension_deg",
        "retraction_mm",
        "force_n",
        "moment_nm",
        "com_mm",
    ] {
        assert_eq!(doc["head"][key].as_array().expect(key).len(), 31, "{key}");
    }
    let joints = doc["joints"].as_array().expect("joints");
    assert_eq!(
        joints.len(),
        8,
        "the eight moving joints, not the jaw's weld"
    );
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let col = |n: &str| header.iter().position(|h| *h == n).expect(n);
    for (i, row) in rows.iter().enumerate() {
        let cell = |n: &str| row[col(n)].parse::<f64>().expect(n);
        let same =
            |a: f64, b: &serde_json::Value| (a - common::num(b)).abs() <= 1e-12 * (1.0 + a.abs());
        assert!(same(cell("nic_m2_s2"), &doc["nic"]["values"][i]));
        assert!(same(cell("nkm"), &doc["nkm"]["values"][i]));
        assert!(same(
            cell("head_retraction_mm"),
            &doc["head"]["retraction_mm"][i]
        ));
        assert!(same(
            cell("C0-C1_compression_n"),
            &doc["joints"][7]["compression_n"][i]
        ));
    }
    // The head lags T1: it moves back relative to T1 through the pulse,
    // and its extension peaks after the pulse has ended (100 ms).
    let ret = |i: usize| common::num(&doc["head"]["retraction_mm"][i]);
    let ext = |i: usize| common::num(&doc["head"]["extension_deg"][i]);
    assert!(
        (2..=10).all(|i| ret(i) < 0.0),
        "retraction through the pulse"
    );
    let peak = (0..31)
        .max_by(|a, b| ext(*a).total_cmp(&ext(*b)))
        .expect("times");
    assert!(peak > 10, "the extension peaks at {} ms", peak * 10);
    assert!(ext(peak) > 20.0, "{}°", ext(peak));
}

#[test]
fn simulate_names_what_is_wrong_with_its_arguments() {
    for (args, says) in [
        (vec!["--scenario", "rear9"], "choose one of rear8"),
        (
            vec!["--scenario", "rear8", "--start", "sitting"],
            "write excited, balanced or rest",
        ),
        (
            vec!["--scenario", "rear8", "--helmet-mass", "9"],
            "from 0 to 5 kg",
        ),
        (
            vec!["--scenario", "rear8", "--duration", "20"],
            "at most 10 s",
        ),
    ] {
        let mut a = vec!["--model-name", "hyoid12", "simulate"];
        a.extend(args);
        let (code, _, err) = common::neckload(&a);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(says), "{err}");
    }
}

/// The scenarios' table of docs/validation.md §Motion: each scenario from
/// its balanced start, with the range limits and without.
fn scenario_table() -> String {
    use neckload::core::chain::run::{run_motion, MotionRequest};
    let m = hyoid();
    let mut t = String::from(
        "| scenario | NIC max, m²/s² (ms) | Nkm max (ms) | first at a range end (ms) | head extension, most and least (°) | Nkm max without limits |\n|---|---|---|---|---|---|\n",
    );
    for s in SCENARIOS.iter() {
        let run = run_motion(&m, MotionRequest::of(s)).expect("runs");
        let free = run_motion(
            &m,
            MotionRequest {
                limits: None,
                ..MotionRequest::of(s)
            },
        )
        .expect("runs");
        let (nic, nic_at) = run.nic_max.expect("NIC");
        let (nkm, nkm_at) = run.nkm_max.expect("Nkm");
        let ext = run.head.iter().map(|h| h.extension_deg);
        let (lo, hi) = ext.fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
        // One decimal, no "-0.0".
        let one = |v: f64| match format!("{v:.1}") {
            z if z == "-0.0" => "0.0".to_string(),
            z => z,
        };
        let (hi, lo) = (one(hi), one(lo));
        let range = run
            .leaves_range
            .as_ref()
            .map_or("—".to_string(), |(at, c)| {
                format!("{:.0} (`{c}`)", at * 1000.0)
            });
        t += &format!(
            "| `{}` | {nic:.1} ({:.0}) | {:.2} {} ({:.0}) | {range} | {hi} / {lo} | {:.2} |\n",
            s.name,
            nic_at * 1000.0,
            nkm.value,
            nkm.kind,
            nkm_at * 1000.0,
            free.nkm_max.expect("Nkm").0.value,
        );
    }
    t
}

#[test]
fn validation_md_holds_the_scenario_table() {
    let table = scenario_table();
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/validation.md"))
        .expect("docs/validation.md");
    assert!(
        doc.contains(&table),
        "docs/validation.md §Motion is out of date; paste:\n{table}"
    );
}

#[test]
fn an_excited_start_stays_still_without_a_pulse_and_its_muscles_resist_one() {
    use neckload::core::chain::run::{run_motion, MotionRequest, PulseSource};
    let m = hyoid();
    let still = run_motion(
        &m,
        MotionRequest {
            pulse: PulseSource::Fixed(Pulse::None),
            ..MotionRequest::named("rear8").expect("rear8")
        },
    )
    .expect("runs");
    let drift = still
        .trajectory
        .q_rad
        .iter()
        .flatten()
        .fold(0.0_f64, |a, v| a.max(v.abs().to_degrees()));
    println!("300 ms from the excited start without a pulse: drift {drift:.1e}°");
    assert!(drift < 1e-6, "{drift}°");
    // Under the pulse the muscles' force–velocity and force–length resist:
    // less extension than with tensions held.
    let excited = run_motion(&m, MotionRequest::named("rear8").expect("rear8")).expect("runs");
    let held = run_motion(
        &m,
        MotionRequest {
            start: Start::Balanced,
            ..MotionRequest::named("rear8").expect("rear8")
        },
    )
    .expect("runs");
    let peak = |r: &neckload::core::chain::run::MotionRun| {
        r.head
            .iter()
            .map(|h| h.extension_deg)
            .fold(f64::MIN, f64::max)
    };
    println!(
        "rear8 peak head extension: {:.1}° excited, {:.1}° held",
        peak(&excited),
        peak(&held)
    );
    assert!(peak(&excited) < peak(&held) - 3.0);
    // The tensions change as the muscles stretch.
    let t0 = &excited.loads[0].tension_n;
    let t1 = &excited.loads[150].tension_n;
    assert!(t0.iter().zip(t1).any(|(a, b)| (a - b).abs() > 1.0));
}
