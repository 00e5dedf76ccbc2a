//! The nine-body chain of seed 001 (assets/models/ninebody.toml): its
//! geometry against Table 4.1, Table 4.2 and Fig. 4.3; its static torques
//! against the seed's virtual-work formulas (eqs. 4.4-4.41) in neutral and
//! tilted postures; its dampers (F = c·v, the seed's 140 N at 0.4 m/s);
//! and its motion under a rear-impact pulse against an independent planar
//! Lagrangian (tests/common/ninebody.rs: its own kinematics, mass matrix, velocity
//! terms and a fixed-step Runge–Kutta), which shares nothing with the
//! core's twists and Newton–Euler terms but the model file's numbers.

// The seed's formulas are written by index (m_i, b_i, θ_i): so are these.
#![allow(clippy::needless_range_loop)]

mod common;
#[path = "common/ninebody.rs"]
mod seed;

use glam::DVec3;
use neckload::core::chain::dampers::damper_tensions_n;
use neckload::core::chain::dynamics::mass_matrix_kg_m2;
use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::paths::damper_paths;
use neckload::core::chain::simulate::{simulate, Pulse, PulseAxis, Simulation};
use neckload::core::chain::statics::{bushing_generalised_nm, gravity_generalised_nm, ChainLoads};

use seed::{
    body, joint, model, neutral_theta, seed_static_torques, theta, Planar, G, LENGTH_M, MASS_KG,
};

#[test]
fn the_file_is_tables_4_1_and_4_2_on_the_arc_of_fig_4_3() {
    let m = model();
    assert_eq!(m.bodies.len(), 9);
    assert_eq!(m.coordinates.len(), 8);
    let names: Vec<&str> = m.dampers.iter().map(|d| d.name.as_str()).collect();
    assert_eq!(names, ["splenius", "sternocleidomastoid", "sternohyoid"]);
    for i in 0..9 {
        assert_eq!(m.bodies[body(i)].mass_kg, MASS_KG[i], "m{i}");
    }
    // Each link's length is its Table 4.2 height; the centres of mass lie
    // half way (the seed's b/2), the head's r0 from the condyles.
    let low = |i: usize| m.bodies[body(i)].frame_origin_mm;
    for i in 1..8 {
        let length = (low(i - 1) - low(i)).length() / 1000.0;
        assert!((length - LENGTH_M[i]).abs() < 1e-9, "b{i}: {length}");
        let mid = (low(i - 1) + low(i)) / 2.0;
        assert!((m.bodies[body(i)].com_mm - mid).length() < 1e-5, "body {i}");
    }
    let r0 = (m.bodies[body(0)].com_mm - low(0)).length() / 1000.0;
    assert!((r0 - LENGTH_M[0]).abs() < 1e-9);
    // C7's lower end plate … the condyles: on one circle of 190 mm, 37°.
    let points: Vec<DVec3> = (0..8).map(low).collect();
    let (a, b, c) = (points[7], points[3], points[0]);
    let centre = circumcentre(a, b, c);
    for p in &points {
        assert!(((*p - centre).length() - 190.0).abs() < 1e-4, "{p}");
    }
    let sector = (a - centre).angle_between(c - centre).to_degrees();
    assert!((sector - 37.0).abs() < 0.05, "{sector}°");
    // Concave dorsally (a lordosis): the centre lies behind the neck.
    assert!(centre.x < points[3].x - 150.0);
}

fn circumcentre(a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let (ab, ac) = (b - a, c - a);
    let n = ab.cross(ac);
    a + (ac.length_squared() * n.cross(ab) + ab.length_squared() * ac.cross(n))
        / (2.0 * n.length_squared())
}

#[test]
fn static_torques_are_the_seeds_virtual_work_in_neutral_and_tilted_postures() {
    let m = model();
    let th0 = neutral_theta(&m);
    let deg = |d: f64| d.to_radians();
    let postures: [(f64, [f64; 8]); 5] = [
        (0.0, [0.0; 8]),
        (deg(20.0), [0.0; 8]),
        (deg(-15.0), [deg(4.0); 8]),
        (
            0.0,
            [
                deg(3.0),
                deg(-2.0),
                deg(5.0),
                deg(-4.0),
                deg(1.0),
                deg(2.0),
                deg(-6.0),
                deg(8.0),
            ],
        ),
        (
            deg(-30.0),
            [
                deg(-3.0),
                deg(-4.0),
                deg(-5.0),
                deg(-5.0),
                deg(-5.0),
                deg(-4.0),
                deg(-7.0),
                deg(-9.0),
            ],
        ),
    ];
    for (tilt, q) in postures {
        let kin = ChainKinematics::new(&m, &q).expect("in range");
        let loads = ChainLoads {
            acceleration_g: DVec3::new(tilt.sin(), 0.0, tilt.cos()),
            ..ChainLoads::default()
        };
        let gravity = gravity_generalised_nm(&m, &kin, &loads);
        let springs = bushing_generalised_nm(&m, &kin);
        let mut tr = [0.0; 8];
        for (i, t) in tr.iter_mut().enumerate() {
            *t = springs[joint(i)];
        }
        // The resistive torque is the spring's: −k × the joint's angle.
        let k0 = m
            .bushings
            .iter()
            .find(|b| b.child == body(0))
            .expect("C0-C1");
        assert!((tr[0] + k0.stiffness_nm_per_rad.y * q[joint(0)]).abs() < 1e-9);
        let ts = seed_static_torques(&theta(&th0, tilt, &q), &tr);
        for i in 0..8 {
            // What the muscles must add: −(gravity's + the springs').
            let ours = -(gravity[joint(i)] + springs[joint(i)]);
            assert!(
                (ours - ts[i]).abs() < 1e-9,
                "Ts{i} at tilt {tilt}: {ours} vs {}",
                ts[i]
            );
        }
        // Ts8 (eq. 4.41): the moment about T1's lower end of every weight.
        let t1_low = m.bodies[body(8)].frame_origin_mm;
        let w = -G * loads.acceleration_g;
        let moment: f64 = (0..9)
            .map(|i| {
                let b = body(i);
                let r = kin.point_mm(b, m.bodies[b].com_mm) - t1_low;
                // About −y (extension +), the weight's lever.
                -(r.cross(w * MASS_KG[i]).y) / 1000.0
            })
            .sum();
        assert!(
            (-moment - ts[8]).abs() < 1e-9,
            "Ts8: {} vs {}",
            -moment,
            ts[8]
        );
    }
}

#[test]
fn a_damper_pulls_its_c_times_its_lengthening_speed_and_never_pushes() {
    let m = model();
    let kin = ChainKinematics::new(&m, &[0.0; 8]).expect("neutral");
    let paths = damper_paths(&m, &kin);
    // Flexing the upper neck lengthens the splenius (an extensor).
    let c = joint(0);
    let arm_mm = paths.moment_arm_mm[0][c];
    assert!(arm_mm > 0.0, "the splenius extends: {arm_mm}");
    let mut qdot = [0.0; 8];
    qdot[c] = -400.0 / arm_mm; // 0.4 m/s of lengthening
    let f = damper_tensions_n(&m, &paths, &qdot);
    assert!((f[0] - 140.0).abs() < 1e-9, "the seed's 140 N: {}", f[0]);
    qdot[c] = -qdot[c];
    assert_eq!(damper_tensions_n(&m, &paths, &qdot)[0], 0.0);
}

#[test]
fn the_mass_matrix_is_the_planar_lagrangians() {
    let m = model();
    let planar = Planar::new(&m);
    let q = [0.05, -0.03, 0.08, 0.02, -0.06, 0.04, 0.1, -0.05];
    let kin = ChainKinematics::new(&m, &q).expect("in range");
    let ours = mass_matrix_kg_m2(&m, &kin);
    let (planar_m, _) = planar.equations(&q, &[0.0; 8], [0.0, 1.0]);
    for (a, b) in ours.iter().zip(&planar_m) {
        assert!((a - b).abs() < 1e-10, "{a} vs {b}");
    }
    for i in 0..9 {
        let com = planar.com(&q, i);
        let b = body(i);
        let p = kin.point_mm(b, m.bodies[b].com_mm) / 1000.0;
        assert!(
            (p.x - com[0]).abs() < 1e-12 && (p.z - com[1]).abs() < 1e-12,
            "com {i}"
        );
    }
}

#[test]
fn a_rear_impact_moves_it_as_the_planar_lagrangian_does() {
    let m = model();
    let planar = Planar::new(&m);
    let pulse = Pulse::HalfSine {
        peak_g: 3.6,
        duration_s: 0.1,
        axis: PulseAxis::Forward,
    };
    let run = simulate(
        Simulation::passive(&m, pulse),
        (&[0.0; 8], &[0.0; 8]),
        0.2,
        0.05,
    )
    .expect("it runs");
    // The planar chain by the classical Runge–Kutta at 10 µs.
    let states = planar.run(1e-5, 20_000, &|t| {
        let a = pulse.acceleration_g(t) * G;
        (a.x, a.z, 0.0)
    });
    let worst = worst_difference(&run, &states);
    agrees("the planar Lagrangian", worst);
    // The head has moved (an extension of the upper neck), and the two
    // agree to well under a hundredth of a degree.
    assert!(run.q_rad.last().expect("rows")[joint(0)].abs() > 0.01);
}

#[test]
fn the_command_line_solves_and_simulates_it() {
    let (code, out, err) = common::neckload(&["--model-name", "ninebody", "solve", "--json"]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    // The static torques of the seed's eqs. 4.33-4.41 at neutral, the
    // springs slack: Ts7 (C7-T1) the largest, Ts0 the head's weight times
    // its lever r0 cos θ0.
    let ts = &doc["static_torque_nm"];
    let (c7t1, c0c1) = (
        ts["c7t1"].as_f64().expect("c7t1"),
        ts["c0c1"].as_f64().expect("c0c1"),
    );
    let m = model();
    let th0 = neutral_theta(&m);
    let seed = seed_static_torques(&th0, &[0.0; 8]);
    assert!(
        (c7t1 - seed[7]).abs() < 1e-9 && (c0c1 - seed[0]).abs() < 1e-9,
        "{ts}"
    );
    assert_eq!(doc["muscles"].as_array().map(Vec::len), Some(0));
    let (code, out, err) = common::neckload(&[
        "--model-name",
        "ninebody",
        "simulate",
        "--scenario",
        "rear8",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let run: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let words = run["muscles"].as_str().expect("muscles");
    assert!(words.contains("dampers"), "{words}");
}

/// T1 turning back as in the JARI sled tests (a pulse file's
/// `t1_extension_rad_s2`): the core's equations in T1's turning frame
/// against the planar Lagrangian in the world's, with T1's angle and rate
/// integrated beside the chain.
#[test]
fn t1_turning_moves_it_as_the_planar_lagrangian_in_the_world_does() {
    use neckload::core::chain::simulate::PulseSample;
    let m = model();
    let planar = Planar::new(&m);
    // 3.6 G forward for 100 ms and T1 rocked back and forth by ±150 rad/s²
    // (it ends 13.7° extended and still), sampled every millisecond.
    let samples: Vec<PulseSample> = (0..=300)
        .map(|i| {
            let t = i as f64 * 1e-3;
            let on = t <= 0.1;
            PulseSample {
                t_s: t,
                forward_g: if on {
                    3.6 * (std::f64::consts::PI * t / 0.1).sin()
                } else {
                    0.0
                },
                up_g: 0.0,
                extension_rad_s2: if on {
                    150.0 * (2.0 * std::f64::consts::PI * t / 0.1).sin()
                } else {
                    0.0
                },
            }
        })
        .collect();
    let pulse = Pulse::Table(&samples);
    let run = simulate(
        Simulation::passive(&m, pulse),
        (&[0.0; 8], &[0.0; 8]),
        0.2,
        0.05,
    )
    .expect("it runs");
    // The test's own linear interpolation of the samples.
    let at = |t: f64, f: &dyn Fn(&PulseSample) -> f64| {
        let i = ((t / 1e-3).floor() as usize).min(299);
        let (a, b) = (&samples[i], &samples[i + 1]);
        f(a) + (f(b) - f(a)) * (t - a.t_s) / 1e-3
    };
    let states = planar.run(1e-5, 20_000, &|t| {
        let f = |g: &dyn Fn(&PulseSample) -> f64| at(t, g);
        (f(&|p| p.forward_g) * G, 0.0, f(&|p| p.extension_rad_s2))
    });
    let worst = worst_difference(&run, &states);
    let phi = states.last().expect("states").t1_rad;
    assert!(
        (phi.to_degrees() - 13.68).abs() < 0.05,
        "T1 ends at {:.2}°",
        phi.to_degrees()
    );
    agrees("with T1 turning the planar Lagrangian", worst);
}

/// A pulse file with T1's rotation from the command line: T1's angle in
/// the output, and a bad angular acceleration named at its line.
#[test]
fn a_pulse_file_turns_t1_from_the_command_line() {
    let dir = std::env::temp_dir().join(format!("neckload-t1-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp folder");
    let good = dir.join("turn.csv");
    // 100 rad/s² for 50 ms, then -100 for 50 ms: T1 ends 14.3° back, still.
    std::fs::write(
        &good,
        "t_s,forward_g,up_g,t1_extension_rad_s2\n0,0,0,100\n0.05,0,0,100\n0.05001,0,0,-100\n0.1,0,0,-100\n",
    )
    .expect("written");
    let path = good.to_string_lossy().to_string();
    let (code, out, err) = common::neckload(&[
        "--model-name",
        "ninebody",
        "simulate",
        "--pulse",
        &path,
        "--duration",
        "0.15",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let t1 = doc["t1_extension_deg"].as_array().expect("T1's angle");
    let last = t1.last().and_then(|v| v.as_f64()).expect("a number");
    // ∫∫α: ½ 100 0.05² twice, 0.25 rad (the 10 µs ramp between is negligible).
    assert!((last - 14.32).abs() < 0.05, "T1 ends at {last}°");
    // The inverse dynamics of that motion under the same file: a passive
    // motion, so the muscles need supply nothing (but where T1's angular
    // acceleration jumps, which 1 ms differences cannot follow); without
    // the file, T1's turning is missing and they would have to.
    let motion = dir.join("motion.csv");
    let (code, _, err) = common::neckload(&[
        "--model-name",
        "ninebody",
        "simulate",
        "--pulse",
        &path,
        "--duration",
        "0.15",
        "--out",
        &motion.to_string_lossy(),
    ]);
    assert_eq!(code, 0, "{err}");
    let inverse = |extra: &[&str]| -> Vec<f64> {
        let m = motion.to_string_lossy().to_string();
        let mut args = vec!["--model-name", "ninebody", "inverse", m.as_str()];
        args.extend_from_slice(extra);
        let (code, out, err) = common::neckload(&args);
        assert_eq!(code, 0, "{err}");
        let mut lines = out.lines();
        let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
        let cols: Vec<usize> = (0..header.len())
            .filter(|i| header[*i].ends_with("_muscles_nm"))
            .collect();
        assert_eq!(cols.len(), 8);
        lines
            .map(|l| {
                l.split(',')
                    .map(|c| c.parse::<f64>().unwrap_or(f64::NAN))
                    .collect::<Vec<f64>>()
            })
            .filter(|row| {
                [0.0, 0.05, 0.1, 0.15]
                    .iter()
                    .all(|j| (row[0] - j).abs() > 0.0025)
            })
            .map(|row| cols.iter().map(|c| row[*c].abs()).fold(0.0, f64::max))
            .collect()
    };
    let with = inverse(&["--pulse", &path]);
    let worst = with.iter().copied().fold(0.0, f64::max);
    assert!(
        worst < 0.05,
        "with the pulse file the muscles supply up to {worst} N·m"
    );
    let without = inverse(&[]);
    let mut sorted = without.clone();
    sorted.sort_by(f64::total_cmp);
    assert!(sorted[sorted.len() / 2] > 1.0, "without it: {sorted:?}");
    let bad = dir.join("bad.csv");
    std::fs::write(
        &bad,
        "t_s,forward_g,up_g,t1_extension_rad_s2\n0,0,0,0\n0.1,0,0,9000\n",
    )
    .expect("written");
    let (code, _, err) = common::neckload(&[
        "--model-name",
        "ninebody",
        "simulate",
        "--pulse",
        &bad.to_string_lossy(),
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains("bad.csv:3") && err.contains("9000 rad/s²"),
        "{err}"
    );
}

/// The largest difference of any coordinate (rad) between the core's
/// outputs and the planar states at the same times.
fn worst_difference(
    run: &neckload::core::chain::simulate::Trajectory,
    states: &[seed::PlanarState],
) -> f64 {
    let mut worst = 0.0f64;
    let mut compared = 0;
    for (t, q) in run.time_s.iter().zip(&run.q_rad) {
        if let Some(s) = states.iter().find(|s| (s.t_s - t).abs() < 2.5e-6) {
            compared += 1;
            for (a, b) in q.iter().zip(&s.q_rad) {
                worst = worst.max((a - b).abs());
            }
        }
    }
    assert!(compared >= 4, "only {compared} output times compared");
    worst
}

/// The S-shape of a rear impact: the nine-body chain's upper neck flexes
/// while its lower neck extends in the first tens of milliseconds (then
/// both extend); HYOID's two lumped levels turn together and show none
/// (docs/validation.md §Motion).
#[test]
fn the_nine_body_chain_takes_an_s_shape_in_a_rear_impact_and_hyoid_does_not() {
    use neckload::core::chain::run::{run_motion, MotionRequest};
    let m = model();
    let run = run_motion(&m, MotionRequest::named("rear8").expect("rear8")).expect("it runs");
    let t = &run.trajectory;
    let upper = |i: usize| (t.q_rad[i][joint(0)] + t.q_rad[i][joint(1)]).to_degrees();
    let lower = |i: usize| {
        (4..8)
            .map(|j| t.q_rad[i][joint(j)])
            .sum::<f64>()
            .to_degrees()
    };
    let early: Vec<usize> = (0..t.time_s.len())
        .filter(|i| t.time_s[*i] <= 0.04)
        .collect();
    let s = early
        .iter()
        .copied()
        .min_by(|a, b| upper(*a).total_cmp(&upper(*b)))
        .expect("times");
    assert!(
        upper(s) < -0.1 && lower(s) > 0.3,
        "at {} s: upper {:.3}°, lower {:.3}°",
        t.time_s[s],
        upper(s),
        lower(s)
    );
    let at_60 = t
        .time_s
        .iter()
        .position(|x| (*x - 0.06).abs() < 1e-9)
        .expect("60 ms");
    assert!(upper(at_60) > 0.0, "upper {:.3}° at 60 ms", upper(at_60));
    let h = neckload::core::chain::model::ChainModel::hyoid12().expect("HYOID");
    let run = run_motion(&h, MotionRequest::named("rear8").expect("rear8")).expect("it runs");
    let pitch1 = h.coordinate("pitch1").expect("pitch1");
    let least = run
        .trajectory
        .time_s
        .iter()
        .zip(&run.trajectory.q_rad)
        .filter(|(t, _)| **t <= 0.1)
        .map(|(_, q)| q[pitch1].to_degrees())
        .fold(f64::INFINITY, f64::min);
    assert!(least > -0.01, "HYOID's pitch1 flexes to {least:.3}°");
}

/// Against MuJoCo (tests/reference/ninebody/make_mujoco_reference.py: the
/// same file built into MJCF, hinge joints with the bushings' stiffness and
/// damping, the dampers as tendons pulling c × their lengthening speed,
/// RK4 at 10 µs): rear8 without range limits, every coordinate every 10 ms
/// for 300 ms.
#[test]
fn a_rear_impact_moves_it_as_mujoco_does() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/reference/ninebody/mujoco_rear8.json"
    ))
    .expect("the committed reference");
    let doc: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let m = model();
    let names: Vec<&str> = doc["coordinates"]
        .as_array()
        .expect("names")
        .iter()
        .filter_map(|v| v.as_str())
        .collect();
    let ours: Vec<&str> = m.coordinates.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ours, "the same coordinates in the same order");
    let run = simulate(
        Simulation::passive(&m, neckload::core::chain::simulate::REAR_8_KM_H),
        (&[0.0; 8], &[0.0; 8]),
        0.3,
        0.01,
    )
    .expect("it runs");
    let rows = doc["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), run.time_s.len());
    let mut worst = 0.0f64;
    for (row, (t, q)) in rows.iter().zip(run.time_s.iter().zip(&run.q_rad)) {
        assert!((row["t_s"].as_f64().expect("t") - t).abs() < 1e-9);
        let theirs = row["q_rad"].as_array().expect("q");
        for (a, b) in q.iter().zip(theirs) {
            worst = worst.max((a - b.as_f64().expect("a number")).abs());
        }
    }
    let head = run.q_rad.last().expect("rows")[joint(0)].to_degrees();
    assert!(head > 10.0, "the upper neck has extended: {head}°");
    agrees("MuJoCo (rear8, 300 ms)", worst);
}

/// Says how far `what` and the core differ (rad, any coordinate) and holds
/// it under a thousandth of a degree.
fn agrees(what: &str, worst: f64) {
    eprintln!(
        "{what} and the core differ by {:.2e}° at most",
        worst.to_degrees()
    );
    assert!(
        worst.to_degrees() < 1e-3,
        "{what}: worst {:.2e}°",
        worst.to_degrees()
    );
}
