//! HYOID's muscles as force elements in motion (core::chain::muscle_dynamics):
//! the force–velocity curve as OpenSim builds it, the rigid-tendon force at
//! rest as the statics' (force along the tendon, passive force), and
//! OpenSim 4.6's own forward simulation with every muscle excited
//! (tests/reference/hyoid/make_muscle_dynamics_reference.py).

use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::muscle_dynamics::{activation_rate_per_s, rigid_tendon_force};
use neckload::core::chain::paths::chain_paths;
use neckload::core::chain::simulate::{simulate, Pulse, Simulation};
use neckload::core::chain::statics::{
    full_activation_force_n, passive_force_n, ChainLoads, FibreForce,
};

mod common;

use common::hyoid;

#[test]
fn the_force_velocity_curve_has_its_parameters_shape() {
    let m = hyoid();
    let c = &m.muscles[0].velocity_curve;
    let [dc, _, diso, de, _, fmax, _, _] = m.muscles[0].dynamics.force_velocity;
    assert!((c.value(0.0) - 1.0).abs() < 1e-12);
    assert!(c.value(-1.0).abs() < 1e-12);
    assert!((c.value(1.0) - fmax).abs() < 1e-12);
    let h = 1e-6;
    let slope = |v: f64| (c.value(v + h) - c.value(v - h)) / (2.0 * h);
    assert!((slope(0.0) - diso).abs() < 1e-5, "{}", slope(0.0));
    // Beyond ±1, the end slopes.
    assert!((c.value(-1.5) - dc * -0.5).abs() < 1e-12);
    assert!((c.value(1.5) - fmax - de * 0.5).abs() < 1e-12);
    let mut last = c.value(-1.0);
    for i in 1..=200 {
        let v = -1.0 + i as f64 * 0.01;
        let f = c.value(v);
        assert!(f >= last - 1e-12, "rises: {v} {f} after {last}");
        last = f;
    }
}

#[test]
fn at_rest_a_rigid_tendon_muscle_gives_the_statics_force_along_its_tendon() {
    let m = hyoid();
    let rest = vec![0.0; m.coordinates.len()];
    let kin = ChainKinematics::new(&m, &rest).expect("neutral");
    let paths = chain_paths(&m, &kin);
    let mut worst = 0.0_f64;
    for (i, mu) in m.muscles.iter().enumerate() {
        let l = paths.length_mm[i];
        for a in [0.05, 0.3, 1.0] {
            let f = rigid_tendon_force(mu, l, 0.0, a);
            let want = a * full_activation_force_n(mu, l, FibreForce::AlongTendon)
                + passive_force_n(mu, l);
            worst = worst.max((f.tendon_n - want).abs() / mu.max_isometric_force_n);
        }
    }
    assert!(worst < 1e-12, "{worst:e} of F_max");
    // Activation rises on its activation time constant, falls on its
    // deactivation one.
    let mu = &m.muscles[0];
    let d = &mu.dynamics;
    let up = activation_rate_per_s(mu, 0.2, 1.0);
    assert!((up - 0.8 / (d.activation_time_constant_s * (0.5 + 1.5 * 0.2))).abs() < 1e-12);
    let down = activation_rate_per_s(mu, 0.2, 0.0);
    assert!((down + 0.2 / (d.deactivation_time_constant_s / (0.5 + 1.5 * 0.2))).abs() < 1e-12);
}

/// OpenSim 4.6's forward simulation with every muscle excited (rigid
/// tendons, activation dynamics) against ours: the six coordinates, every
/// activation and every tendon force at every 5 ms.
#[test]
fn excited_muscles_move_hyoid_as_in_opensims_own_simulation() {
    let m = hyoid();
    let r = common::hyoid_reference("muscle_dynamics.json");
    let rest = vec![0.0; m.coordinates.len()];
    let mut report = Vec::new();
    for (name, case) in r["cases"].as_object().expect("cases") {
        let u = common::num(&case["excitation"]);
        let forward_g = common::num(&case["forward_g"]);
        let times: Vec<f64> = case["time_s"]
            .as_array()
            .expect("times")
            .iter()
            .map(common::num)
            .collect();
        let excitation = vec![u; m.muscles.len()];
        let start: Vec<f64> = m
            .muscles
            .iter()
            .map(|mu| common::num(&case["start_activation"][&mu.name]))
            .collect();
        let sim = Simulation {
            loads: ChainLoads {
                acceleration_g: glam::DVec3::new(forward_g, 0.0, 1.0),
                ..ChainLoads::default()
            },
            excitation: Some(&excitation),
            excitation_series: None,
            activation_start: Some(&start),
            ..Simulation::passive(&m, Pulse::None)
        };
        let duration = *times.last().expect("a time");
        let ours = simulate(sim, (&rest, &rest), duration, 0.005).expect("runs");
        assert_eq!(ours.time_s.len(), times.len());
        let (mut dq, mut da, mut df) = (
            (0.0_f64, String::new(), 0.0),
            0.0_f64,
            (0.0_f64, String::new(), 0.0),
        );
        for (i, t) in times.iter().enumerate() {
            for (c, coord) in m.coordinates.iter().enumerate() {
                let theirs = common::num(&case["coordinates_rad"][&coord.name][i]);
                let d = (ours.q_rad[i][c] - theirs).abs().to_degrees();
                if d > dq.0 {
                    dq = (d, coord.name.clone(), *t);
                }
            }
            let kin = ChainKinematics::unchecked(&m, &ours.q_rad[i]);
            let forces = neckload::core::chain::muscle_dynamics::tendon_forces_n(
                &m,
                &chain_paths(&m, &kin),
                &ours.qdot_rad_s[i],
                &ours.activation[i],
            );
            for (k, mu) in m.muscles.iter().enumerate() {
                let a = common::num(&case["activation"][&mu.name][i]);
                da = da.max((ours.activation[i][k] - a).abs());
                let f = common::num(&case["tendon_force_n"][&mu.name][i]);
                let d = (forces[k] - f).abs() / mu.max_isometric_force_n;
                if d > df.0 {
                    df = (d, mu.name.clone(), *t);
                }
            }
        }
        report.push(format!(
            "{name}: coordinates worst {:.2e}° ({} at {:.3} s), activations {da:.2e}, tendon forces {:.2e} of F_max ({} at {:.3} s); {} evaluations",
            dq.0, dq.1, dq.2, df.0, df.1, df.2, ours.evaluations
        ));
        assert!(dq.0 < 1e-4, "{name}: {dq:?}");
        assert!(da < 1e-6, "{name}: activation {da}");
        assert!(df.0 < 1e-5, "{name}: {df:?}");
    }
    println!(
        "against OpenSim's forward simulation with excited muscles: {}",
        report.join("; ")
    );
}

/// OpenSim's forward simulation of a rear impact (a 3.6 G, 100 ms
/// half-sine on T1 as PrescribedForces −m a(t); make_pulse_reference.py)
/// against ours over 300 ms: the muscles off, and every muscle at an
/// excitation of 0.05 (rigid tendons).
#[test]
fn a_rear_impact_moves_hyoid_as_in_opensims_own_simulation() {
    use neckload::core::chain::simulate::REAR_8_KM_H;
    let m = hyoid();
    let r = common::hyoid_reference("pulse.json");
    let rest = vec![0.0; m.coordinates.len()];
    let mut report = Vec::new();
    for (name, case) in r["cases"].as_object().expect("cases") {
        let excitation = case["excitation"]
            .as_f64()
            .map(|u| vec![u; m.muscles.len()]);
        let sim = Simulation {
            excitation: excitation.as_deref(),
            ..Simulation::passive(&m, REAR_8_KM_H)
        };
        let times: Vec<f64> = case["time_s"]
            .as_array()
            .expect("times")
            .iter()
            .map(common::num)
            .collect();
        let ours =
            simulate(sim, (&rest, &rest), *times.last().expect("a time"), 0.005).expect("runs");
        assert_eq!(ours.time_s.len(), times.len());
        let mut worst = (0.0_f64, String::new(), 0.0);
        for (i, t) in times.iter().enumerate() {
            for (c, coord) in m.coordinates.iter().enumerate() {
                let theirs = common::num(&case["coordinates_rad"][&coord.name][i]);
                let d = (ours.q_rad[i][c] - theirs).abs().to_degrees();
                if d > worst.0 {
                    worst = (d, coord.name.clone(), *t);
                }
            }
        }
        let pitch2 = m.coordinate("pitch2").expect("pitch2");
        report.push(format!(
            "{name}: worst {:.2e}° ({} at {:.3} s), pitch2 at 300 ms {:.1}°",
            worst.0,
            worst.1,
            worst.2,
            ours.q_rad.last().expect("a state")[pitch2].to_degrees()
        ));
        assert!(worst.0 < 1e-3, "{name}: {worst:?}");
    }
    println!(
        "a rear impact against OpenSim's forward simulation: {}",
        report.join("; ")
    );
}

#[test]
fn an_excitation_file_drives_the_muscles_against_time() {
    use neckload::core::chain::excitation::parse_excitation_csv;
    use neckload::core::chain::run::{run_motion, MotionRequest};
    let m = hyoid();
    let base = MotionRequest {
        duration_s: 0.15,
        ..MotionRequest::named("rear4").expect("rear4")
    };
    // Held at 0.05 in the file is `--excitation 0.05`.
    let flat =
        parse_excitation_csv("t_s,all\n0,0.05\n0.15,0.05\n", "flat.csv", &m).expect("a series");
    let a = run_motion(
        &m,
        MotionRequest {
            excitation_series: Some(flat),
            ..base.clone()
        },
    )
    .expect("runs");
    let b = run_motion(
        &m,
        MotionRequest {
            excitation: Some(0.05),
            ..base.clone()
        },
    )
    .expect("runs");
    assert_eq!(a.trajectory.q_rad, b.trajectory.q_rad);
    // A step from 0.02 to 0.5 at 50 ms: activation follows within its time
    // constants (10 ms rising).
    let step = parse_excitation_csv("t_s,all\n0,0.02\n0.05,0.02\n0.051,0.5\n", "step.csv", &m)
        .expect("a series");
    let c = run_motion(
        &m,
        MotionRequest {
            excitation_series: Some(step),
            ..base.clone()
        },
    )
    .expect("runs");
    let act = |t_ms: usize| c.trajectory.activation[t_ms][0];
    assert!((act(40) - 0.02).abs() < 1e-6, "{}", act(40));
    assert!(act(100) > 0.45, "{}", act(100));
    println!(
        "activation of {} after the step: {:.3} at 60 ms, {:.3} at 100 ms",
        m.muscles[0].name,
        act(60),
        act(100)
    );
    // Bad files are named at their line.
    for (text, says) in [
        ("t_s,everything\n0,1\n", "no column \"digastric_post\""),
        (
            "t_s,all\n0,1.5\n",
            "x.csv:2: an excitation that is not a number from 0 to 1",
        ),
        (
            "t_s,all\n0.1,0.2\n0.05,0.2\n",
            "x.csv:3: the time 0.05 s does not come after",
        ),
    ] {
        let e = parse_excitation_csv(text, "x.csv", &m).expect_err(says);
        assert!(e.contains(says), "{e}");
    }
}
