//! HYOID's equations of motion (core::chain::dynamics), checked against
//! what they must be: the mass matrix symmetric, positive definite and
//! equal to the kinetic energy of the bodies' own motion (placements
//! differenced, not twists); a pose the statics balance does not
//! accelerate; energy kept without damping (an RK4 written here, small
//! steps) and lost to the bushings' damping at the rate it must.

use neckload::core::chain::dynamics::{
    acceleration_rad_s2, bushing_damping_nm, kinetic_energy_j, mass_matrix_kg_m2,
    potential_energy_j, DynamicsError, MotionForces,
};
use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::model::ChainModel;
use neckload::core::chain::simulate::{
    parse_pulse_csv, simulate, simulate_with, Method, Pulse, Simulation, SimulationError,
    REAR_8_KM_H,
};
use neckload::core::chain::statics::{solve_chain, ChainLoads};

mod common;

use common::{hyoid, tol, Rng};

/// A pose within 60 % of every coordinate's range, and rates up to 2 rad/s.
fn state(m: &ChainModel, rng: &mut Rng) -> (Vec<f64>, Vec<f64>) {
    let q = m
        .coordinates
        .iter()
        .map(|c| 0.6 * rng.range(c.min_rad, c.max_rad))
        .collect();
    let v = m.coordinates.iter().map(|_| rng.range(-2.0, 2.0)).collect();
    (q, v)
}

#[test]
fn the_mass_matrix_is_symmetric_positive_definite() {
    let m = hyoid();
    let mut rng = Rng::new(28);
    for case in 0..20 {
        let (q, _) = state(&m, &mut rng);
        let kin = ChainKinematics::new(&m, &q).expect("in range");
        let mm = mass_matrix_kg_m2(&m, &kin);
        let k = q.len();
        for i in 0..k {
            for j in 0..k {
                assert_eq!(mm[i * k + j], mm[j * k + i], "case {case}: M[{i}][{j}]");
            }
        }
        // Cholesky: every pivot positive.
        let mut l = mm.clone();
        for j in 0..k {
            for p in 0..j {
                let f = l[j * k + p];
                for i in j..k {
                    l[i * k + j] -= l[i * k + p] * f;
                }
            }
            let d = l[j * k + j];
            assert!(d > 0.0, "case {case}: pivot {j} is {d}");
            let s = d.sqrt();
            for i in j..k {
                l[i * k + j] /= s;
            }
        }
    }
}

/// The kinetic energy of every moving body from its placements at
/// `q ∓ ε q̇`: its centre's velocity and its angular velocity by central
/// differences, its inertia from the file (kg·mm² at neutral).
fn kinetic_energy_by_placements(m: &ChainModel, q: &[f64], v: &[f64]) -> f64 {
    let eps = 1e-6;
    let at = |s: f64| {
        let qq: Vec<f64> = q.iter().zip(v).map(|(a, b)| a + s * b).collect();
        ChainKinematics::unchecked(m, &qq)
    };
    let (a, b, c) = (at(-eps), at(eps), at(0.0));
    let mut e = 0.0;
    for (i, body) in m.bodies.iter().enumerate() {
        if body.parent.is_none() {
            continue;
        }
        let vel = (b.point_mm(i, body.com_mm) - a.point_mm(i, body.com_mm)) / (2.0 * eps) / 1000.0;
        // R(+ε) R(−ε)ᵀ ≈ I + 2ε [ω]×.
        let d = b.world_from_body[i].matrix3 * a.world_from_body[i].matrix3.transpose();
        let w = glam::DVec3::new(
            d.y_axis.z - d.z_axis.y,
            d.z_axis.x - d.x_axis.z,
            d.x_axis.y - d.y_axis.x,
        ) / (4.0 * eps);
        let [xx, yy, zz, xy, xz, yz] = body.inertia_kg_mm2;
        let i0 = glam::DMat3::from_cols(
            glam::DVec3::new(xx, xy, xz),
            glam::DVec3::new(xy, yy, yz),
            glam::DVec3::new(xz, yz, zz),
        ) * 1e-6;
        let r = c.world_from_body[i].matrix3;
        let inertia = r * i0 * r.transpose();
        e += 0.5 * body.mass_kg * vel.length_squared() + 0.5 * w.dot(inertia * w);
    }
    e
}

#[test]
fn the_mass_matrix_gives_the_bodies_own_kinetic_energy() {
    let m = hyoid();
    let mut rng = Rng::new(1996);
    let mut worst = 0.0f64;
    for _ in 0..20 {
        let (q, v) = state(&m, &mut rng);
        let kin = ChainKinematics::new(&m, &q).expect("in range");
        let ours = kinetic_energy_j(&m, &kin, &v);
        let theirs = kinetic_energy_by_placements(&m, &q, &v);
        worst = worst.max(((ours - theirs) / theirs).abs());
    }
    println!(
        "kinetic energy, ½ q̇ᵀMq̇ against the placements differenced: worst {worst:.2e} relative"
    );
    assert!(worst < tol::CENTRAL_DIFFERENCE_REL, "{worst:e}");
}

#[test]
fn a_pose_the_statics_balance_does_not_accelerate() {
    let m = hyoid();
    let loads = ChainLoads::default();
    let mut rng = Rng::new(7);
    let mut checked = 0;
    for _ in 0..10 {
        let (q, _) = state(&m, &mut rng);
        let Ok(s) = solve_chain(&m, ChainKinematics::new(&m, &q).expect("in range"), &loads) else {
            continue;
        };
        let forces = MotionForces {
            loads: &loads,
            muscle_force_n: Some(&s.force_n),
            muscle_nm: None,
            bushing_damping: true,
            limits: None,
            restraint: None,
            base_rotation: Default::default(),
        };
        let rest = vec![0.0; q.len()];
        let a = acceleration_rad_s2(&m, &q, &rest, &forces).expect("an acceleration");
        let worst = a.iter().fold(0.0f64, |w, x| w.max(x.abs()));
        assert!(worst < tol::BALANCED_ACCELERATION_RAD_S2, "{a:?}");
        // Without its muscles the same pose falls.
        let passive = MotionForces {
            muscle_force_n: None,
            ..forces
        };
        let fall = acceleration_rad_s2(&m, &q, &rest, &passive).expect("an acceleration");
        assert!(fall.iter().any(|x| x.abs() > 1.0), "{fall:?}");
        checked += 1;
    }
    assert!(checked >= 5, "{checked} poses balanced");
}

/// One RK4 step of the passive chain (no muscles, no damping).
fn rk4(
    m: &ChainModel,
    f: &MotionForces<'_>,
    q: &[f64],
    v: &[f64],
    dt: f64,
) -> (Vec<f64>, Vec<f64>) {
    let acc = |q: &[f64], v: &[f64]| acceleration_rad_s2(m, q, v, f).expect("an acceleration");
    let add = |x: &[f64], d: &[f64], s: f64| -> Vec<f64> {
        x.iter().zip(d).map(|(a, b)| a + s * b).collect()
    };
    let (k1q, k1v) = (v.to_vec(), acc(q, v));
    let (q2, v2) = (add(q, &k1q, dt / 2.0), add(v, &k1v, dt / 2.0));
    let (k2q, k2v) = (v2.clone(), acc(&q2, &v2));
    let (q3, v3) = (add(q, &k2q, dt / 2.0), add(v, &k2v, dt / 2.0));
    let (k3q, k3v) = (v3.clone(), acc(&q3, &v3));
    let (q4, v4) = (add(q, &k3q, dt), add(v, &k3v, dt));
    let (k4q, k4v) = (v4.clone(), acc(&q4, &v4));
    let step = |x: &[f64], a: &[f64], b: &[f64], c: &[f64], d: &[f64]| -> Vec<f64> {
        (0..x.len())
            .map(|i| x[i] + dt / 6.0 * (a[i] + 2.0 * b[i] + 2.0 * c[i] + d[i]))
            .collect()
    };
    (
        step(q, &k1q, &k2q, &k3q, &k4q),
        step(v, &k1v, &k2v, &k3v, &k4v),
    )
}

/// Neutral but `pitch2` at −0.2 rad: released at rest, the head falls
/// forward and the bushings catch it.
fn released_flexed(m: &ChainModel) -> Vec<f64> {
    let mut q = vec![0.0; m.coordinates.len()];
    q[m.coordinate("pitch2").expect("pitch2")] = -0.2;
    q
}

/// The kinetic and the potential energy (J) under 1 G.
fn energies_j(m: &ChainModel, q: &[f64], v: &[f64]) -> (f64, f64) {
    let kin = ChainKinematics::unchecked(m, q);
    (
        kinetic_energy_j(m, &kin, v),
        potential_energy_j(m, &kin, &ChainLoads::default()),
    )
}

#[test]
fn without_damping_the_passive_chain_keeps_its_energy() {
    let m = hyoid();
    let loads = ChainLoads::default();
    let forces = MotionForces {
        loads: &loads,
        muscle_force_n: None,
        muscle_nm: None,
        bushing_damping: false,
        limits: None,
        restraint: None,
        base_rotation: Default::default(),
    };
    let mut q = released_flexed(&m);
    let mut v = vec![0.0; q.len()];
    let energy = |q: &[f64], v: &[f64]| {
        let (k, p) = energies_j(&m, q, v);
        k + p
    };
    let e0 = energy(&q, &v);
    let (dt, steps) = (2e-4, 5000);
    let (mut worst, mut swing) = (0.0f64, 0.0f64);
    for _ in 0..steps {
        (q, v) = rk4(&m, &forces, &q, &v, dt);
        let kin = ChainKinematics::unchecked(&m, &q);
        swing = swing.max(kinetic_energy_j(&m, &kin, &v));
        worst = worst.max((energy(&q, &v) - e0).abs());
    }
    println!(
        "energy over {} ms: worst drift {worst:.2e} J of {swing:.3} J kinetic at most",
        steps as f64 * dt * 1e3
    );
    assert!(swing > 1e-3, "the chain moved ({swing} J)");
    assert!(
        worst / swing < tol::ENERGY_DRIFT_REL,
        "{worst:e} J against {swing:e} J"
    );
}

#[test]
fn the_bushings_damping_only_takes_energy() {
    let m = hyoid();
    let mut rng = Rng::new(10);
    for _ in 0..20 {
        let (q, v) = state(&m, &mut rng);
        let kin = ChainKinematics::new(&m, &q).expect("in range");
        let power: f64 = bushing_damping_nm(&m, &kin, &v)
            .iter()
            .zip(&v)
            .map(|(t, w)| t * w)
            .sum();
        assert!(power < 0.0, "the damping's power {power} W");
        let none: f64 = bushing_damping_nm(&m, &kin, &vec![0.0; v.len()])
            .iter()
            .map(|t| t.abs())
            .sum();
        assert_eq!(none, 0.0);
    }
}

#[test]
fn a_state_of_the_wrong_size_or_not_finite_is_refused() {
    let m = hyoid();
    let loads = ChainLoads::default();
    let f = MotionForces {
        loads: &loads,
        muscle_force_n: None,
        muscle_nm: None,
        bushing_damping: true,
        limits: None,
        restraint: None,
        base_rotation: Default::default(),
    };
    assert_eq!(
        acceleration_rad_s2(&m, &[0.0; 3], &[0.0; 6], &f),
        Err(DynamicsError::WrongSize {
            expected: 6,
            got: 3
        })
    );
    let mut v = vec![0.0; 6];
    v[2] = f64::NAN;
    assert_eq!(
        acceleration_rad_s2(&m, &[0.0; 6], &v, &f),
        Err(DynamicsError::NotFinite)
    );
}

#[test]
fn the_integrator_keeps_the_undamped_chains_energy_over_one_second() {
    let m = hyoid();
    let q = released_flexed(&m);
    let sim = Simulation {
        bushing_damping: false,
        ..Simulation::passive(&m, Pulse::None)
    };
    let t = simulate(sim, (&q, &vec![0.0; q.len()]), 1.0, 0.01).expect("runs");
    let energy = |q: &[f64], v: &[f64]| energies_j(&m, q, v);
    let (k0, p0) = energy(&t.q_rad[0], &t.qdot_rad_s[0]);
    let (mut worst, mut swing) = (0.0f64, 0.0f64);
    for (q, v) in t.q_rad.iter().zip(&t.qdot_rad_s) {
        let (k, p) = energy(q, v);
        swing = swing.max(k);
        worst = worst.max((k + p - k0 - p0).abs());
    }
    println!(
        "Dormand–Prince over 1 s: energy drift {worst:.2e} J of {swing:.3} J kinetic; {} evaluations, {} steps ({} rejected)",
        t.evaluations, t.accepted_steps, t.rejected_steps
    );
    assert_eq!(t.time_s.len(), 101);
    assert!(swing > 1e-3);
    assert!(
        worst / swing < tol::ENERGY_DRIFT_REL,
        "{worst:e} J against {swing:e} J"
    );
}

#[test]
fn a_rear_impact_pulse_throws_the_head_back_relative_to_t1() {
    let m = hyoid();
    let pulse = REAR_8_KM_H;
    // 3.6 G for 100 ms: Δv 8.1 km/h, the JARI volunteers' sled.
    let dv_km_h = pulse.delta_v_m_s(9.80665, 1.0).x * 3.6;
    assert!((dv_km_h - 8.09).abs() < 0.01, "{dv_km_h}");
    let sim = Simulation::passive(&m, pulse);
    let rest = vec![0.0; m.coordinates.len()];
    // Gravity alone moves the passive neck from neutral too: the pulse's
    // effect is the difference from the same start without it.
    let run =
        |pulse| simulate(Simulation { pulse, ..sim }, (&rest, &rest), 0.15, 0.005).expect("runs");
    let (hit, still) = (run(pulse), run(Pulse::None));
    let pitch = m.coordinate("pitch2").expect("pitch2");
    let at =
        |t: &neckload::core::chain::simulate::Trajectory, i: usize| t.q_rad[i][pitch].to_degrees();
    let last = hit.time_s.len() - 1;
    println!(
        "rear impact, muscles off: lower neck pitch at 150 ms {:.1}° (without the pulse {:.1}°)",
        at(&hit, last),
        at(&still, last)
    );
    // OpenSim's pitch + extends: T1 pushed forward leaves the head behind.
    assert!(at(&hit, last) - at(&still, last) > 5.0);
    // Before the pulse acts (t = 0) both are the same state.
    assert_eq!(hit.q_rad[0], still.q_rad[0]);
}

#[test]
fn a_simulation_refuses_a_duration_or_step_out_of_range() {
    let m = hyoid();
    let sim = Simulation::passive(&m, Pulse::None);
    let rest = vec![0.0; 6];
    for (d, dt) in [
        (0.0, 0.01),
        (f64::NAN, 0.01),
        (11.0, 0.01),
        (0.1, 0.0),
        (0.1, 0.2),
    ] {
        assert!(
            matches!(
                simulate(sim, (&rest, &rest), d, dt),
                Err(SimulationError::Input(_))
            ),
            "duration {d}, step {dt}"
        );
    }
    assert!(matches!(
        simulate(sim, (&rest[..3], &rest), 0.1, 0.01),
        Err(SimulationError::Input(_))
    ));
}

#[test]
fn dormand_prince_and_a_fine_rk4_agree_through_a_rear_impact() {
    let m = hyoid();
    let sim = Simulation::passive(&m, REAR_8_KM_H);
    let rest = vec![0.0; m.coordinates.len()];
    let dp = simulate(sim, (&rest, &rest), 0.15, 0.005).expect("Dormand–Prince runs");
    let rk = simulate_with(
        sim,
        (&rest, &rest),
        0.15,
        0.005,
        Method::Rk4 { step_s: 1e-4 },
    )
    .expect("RK4 runs");
    let mut worst = 0.0f64;
    for (t, q) in dp.time_s.iter().zip(&dp.q_rad) {
        let i = (t / 1e-4).round() as usize;
        for (a, b) in q.iter().zip(&rk.q_rad[i]) {
            worst = worst.max((a - b).abs());
        }
    }
    println!(
        "rear impact, 150 ms: Dormand–Prince ({} evaluations) against RK4 at 0.1 ms ({}): worst {:.2e}°",
        dp.evaluations,
        rk.evaluations,
        worst.to_degrees()
    );
    assert!(
        worst.to_degrees() < tol::INTEGRATORS_AGREE_DEG,
        "{worst:e} rad"
    );
}

#[test]
fn simulate_writes_a_rear_impact_from_the_command_line() {
    // Without the range limits, as HYOID's file and OpenSim have it.
    let (code, csv, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "simulate",
        "--half-sine",
        "3.6,0.1",
        "--duration",
        "0.3",
        "--dt-out",
        "0.05",
        "--no-limits",
    ]);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = csv.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header[0], "t_s");
    assert_eq!(header.last(), Some(&"in_range"));
    assert_eq!(lines.len(), 1 + 7, "{csv}");
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let last: Vec<&str> = lines[7].split(',').collect();
    let pitch2: f64 = last[col("pitch2_deg")].parse().expect("a number");
    println!("pitch2 at 300 ms: {pitch2:.1}°");
    // OpenSim itself: past 80° by 300 ms (issue 28); reported, the test
    // only asks that the neck extended far and that the CSV says it left
    // its range.
    assert!(pitch2 > 45.0, "{pitch2}");
    assert_eq!(last[col("in_range")], "0");
    assert_eq!(lines[1].split(',').nth(col("in_range")), Some("1"));
    // The 1991 model has no dynamics, a bad pulse is named.
    let (code, _, err) = common::neckload(&["simulate"]);
    assert_eq!(code, 2);
    assert!(err.contains("simulate takes a chain model"), "{err}");
    let (code, _, err) =
        common::neckload(&["--model-name", "hyoid12", "simulate", "--half-sine", "3.6"]);
    assert_eq!(code, 2);
    assert!(err.contains("PEAK_G,DURATION_S"), "{err}");
}

/// OpenSim 4.6's own forward simulation of HYOID (its Manager; muscles
/// off, bushings on: tests/reference/hyoid/make_dynamics_reference.py)
/// against ours, every independent coordinate at every 5 ms.
#[test]
fn hyoid_moves_as_opensims_own_forward_simulation() {
    let m = hyoid();
    let r = common::hyoid_reference("dynamics.json");
    let rest = vec![0.0; m.coordinates.len()];
    let mut report = Vec::new();
    for (name, case) in r["cases"].as_object().expect("cases") {
        let forward_g = common::num(&case["forward_g"]);
        let times: Vec<f64> = case["time_s"]
            .as_array()
            .expect("times")
            .iter()
            .map(common::num)
            .collect();
        let duration = *times.last().expect("a time");
        let sim = Simulation {
            loads: ChainLoads {
                acceleration_g: glam::DVec3::new(forward_g, 0.0, 1.0),
                ..ChainLoads::default()
            },
            ..Simulation::passive(&m, Pulse::None)
        };
        let ours = simulate(sim, (&rest, &rest), duration, 0.005).expect("runs");
        assert_eq!(ours.time_s.len(), times.len(), "{name}");
        let mut worst = (0.0f64, String::new(), 0.0);
        for (c, coord) in m.coordinates.iter().enumerate() {
            let theirs = case["coordinates_rad"][&coord.name]
                .as_array()
                .expect("a coordinate");
            for (i, v) in theirs.iter().enumerate() {
                let d = (ours.q_rad[i][c] - common::num(v)).abs().to_degrees();
                if d > worst.0 {
                    worst = (d, coord.name.clone(), times[i]);
                }
            }
        }
        report.push(format!(
            "{name}: worst {:.2e}° ({} at {:.3} s)",
            worst.0, worst.1, worst.2
        ));
        assert!(worst.0 < tol::OPENSIM_MOTION_DEG, "{name}: {worst:?}");
    }
    println!(
        "against OpenSim's forward simulation: {}",
        report.join("; ")
    );
}

/// NIC (Boström 1996) from the simulation's own velocities, against NIC
/// from the CSV's positions alone (second differences of the top of the
/// neck's x), through a rear impact.
#[test]
fn nic_follows_from_the_top_of_the_necks_motion() {
    let (code, csv, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "simulate",
        "--half-sine",
        "3.6,0.1",
        "--duration",
        "0.15",
        "--dt-out",
        "0.0005",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            // Every cell a number but Nkm's kind.
            l.split(',')
                .map(|c| c.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    let (t, x, nic) = (col("t_s"), col("neck_top_x_mm"), col("nic_m2_s2"));
    let (mut worst, mut largest) = (0.0f64, 0.0f64);
    for i in 1..rows.len() - 1 {
        // At the pulse's end (0.1 s) the acceleration has a kink, which
        // the two central differences straddle differently: left out.
        if (rows[i][t] - 0.1).abs() < 1e-9 {
            continue;
        }
        let dt = rows[i + 1][t] - rows[i][t];
        let v = (rows[i + 1][x] - rows[i - 1][x]) / (2.0 * dt) / 1000.0;
        let a = (rows[i + 1][x] - 2.0 * rows[i][x] + rows[i - 1][x]) / (dt * dt) / 1000.0;
        let theirs = 0.2 * -a + v * v;
        worst = worst.max((theirs - rows[i][nic]).abs());
        largest = largest.max(rows[i][nic].abs());
    }
    println!(
        "NIC: the positions' against the model's, worst {worst:.2e} m²/s² of {largest:.2} m²/s²"
    );
    assert!(largest > 1.0, "the pulse moves the neck ({largest} m²/s²)");
    assert!(worst < tol::NIC_BY_POSITIONS_REL * largest, "{worst:e}");
}

#[test]
fn a_pulse_from_a_csv_file_moves_the_neck_as_the_half_sine_it_samples() {
    let dir = std::env::temp_dir().join(format!("neckload-pulse-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let file = dir.join("rear.csv");
    let mut text = "t_s,forward_g\n".to_string();
    for i in 0..=100 {
        let t = i as f64 * 1e-3;
        text += &format!("{t},{}\n", 3.6 * (std::f64::consts::PI * t / 0.1).sin());
    }
    std::fs::write(&file, &text).expect("written");
    // The samples: linear between them, 0 outside, their Δv the trapezoid's.
    let samples = parse_pulse_csv(&text, "rear.csv").expect("a pulse");
    let table = Pulse::Table(&samples);
    assert_eq!(table.forward_g(-0.01), 0.0);
    assert_eq!(table.forward_g(0.2), 0.0);
    assert!(
        (table.forward_g(0.0005) - 0.5 * (samples[0].forward_g + samples[1].forward_g)).abs()
            < 1e-12
    );
    let half = REAR_8_KM_H;
    assert!((table.delta_v_m_s(9.80665, 1.0) - half.delta_v_m_s(9.80665, 1.0)).length() < 1e-3);
    let pitch2_at_150_ms = |pulse: &[&str]| -> f64 {
        let mut args = vec![
            "--model-name",
            "hyoid12",
            "simulate",
            "--duration",
            "0.15",
            "--dt-out",
            "0.05",
        ];
        args.extend_from_slice(pulse);
        let (code, csv, err) = common::neckload(&args);
        assert_eq!(code, 0, "{err}");
        let header: Vec<&str> = csv.lines().next().expect("header").split(',').collect();
        let col = header
            .iter()
            .position(|h| *h == "pitch2_deg")
            .expect("pitch2");
        csv.lines()
            .last()
            .expect("a row")
            .split(',')
            .nth(col)
            .expect("a cell")
            .parse()
            .expect("a number")
    };
    let from_file = pitch2_at_150_ms(&["--pulse", file.to_str().expect("a path")]);
    let from_formula = pitch2_at_150_ms(&["--half-sine", "3.6,0.1"]);
    println!(
        "pitch2 at 150 ms: {from_file:.4}° from the file, {from_formula:.4}° from the formula"
    );
    assert!(
        (from_file - from_formula).abs() < 0.01,
        "{from_file} against {from_formula}"
    );
    // Bad files are named at their line.
    for (body, says) in [
        ("time,g\n0,1\n", "rear.csv:1: the header"),
        (
            "t_s,forward_g\n0,1\n0,2\n",
            "rear.csv:3: the time 0 s does not come after",
        ),
        ("t_s,forward_g\n0,1,2\n", "rear.csv:2: 3 values"),
        ("t_s,forward_g\n0,1\n0.1,99\n", "rear.csv:3: 99 G"),
        ("t_s,forward_g\n0,x\n", "rear.csv:2:"),
    ] {
        let e = parse_pulse_csv(body, "rear.csv").expect_err(says);
        assert!(e.contains(says), "{e}");
    }
    let (code, _, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "simulate",
        "--pulse",
        "/nonexistent/p.csv",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("cannot read the pulse file"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The output step only chooses where the motion is read: the state at
/// 150 ms read by 50 ms steps is the one read by 1 ms steps (ode_solvers
/// 0.6.2's own last output, where the summed steps land on the end, came
/// from a stale step: 91.9° for 36.8°).
#[test]
fn the_output_step_does_not_change_the_motion() {
    let m = hyoid();
    let sim = Simulation::passive(&m, REAR_8_KM_H);
    let rest = vec![0.0; m.coordinates.len()];
    let coarse = simulate(sim, (&rest, &rest), 0.15, 0.05).expect("runs");
    let fine = simulate(sim, (&rest, &rest), 0.15, 0.001).expect("runs");
    assert_eq!(coarse.time_s.len(), 4);
    assert_eq!(fine.time_s.len(), 151);
    for (i, j) in [(1, 50), (2, 100), (3, 150)] {
        assert!((coarse.time_s[i] - fine.time_s[j]).abs() < 1e-12);
        for (a, b) in coarse.q_rad[i].iter().zip(&fine.q_rad[j]) {
            assert!(
                (a - b).abs().to_degrees() < tol::INTEGRATORS_AGREE_DEG,
                "t {}: {a} against {b}",
                fine.time_s[j]
            );
        }
    }
}

/// The velocity terms two ways: Newton–Euler over the bodies (what the
/// simulation uses) and Lagrange's from the mass matrix's derivatives.
#[test]
fn the_velocity_terms_are_the_same_by_newton_euler_and_by_lagrange() {
    use neckload::core::chain::dynamics::{velocity_terms_by_mass_matrix_nm, velocity_terms_nm};
    let m = hyoid();
    let mut rng = Rng::new(2803);
    let (mut worst, mut largest) = (0.0_f64, 0.0_f64);
    for _ in 0..20 {
        let (q, v) = state(&m, &mut rng);
        let a = velocity_terms_nm(&m, &q, &v);
        let b = velocity_terms_by_mass_matrix_nm(&m, &q, &v);
        for (x, y) in a.iter().zip(&b) {
            worst = worst.max((x - y).abs());
            largest = largest.max(y.abs());
        }
    }
    println!(
        "velocity terms, Newton–Euler against Lagrange: worst {worst:.2e} N·m of {largest:.3} N·m"
    );
    assert!(largest > 1e-3);
    assert!(worst < 1e-6 * largest.max(1.0), "{worst}");
}
