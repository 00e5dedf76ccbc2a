//! Inverse dynamics over a motion (core::chain::inverse): a forward
//! simulation's own motion, read back from its CSV, gives back the
//! generalised force its muscles supplied; the static optimum supplies it;
//! the command line writes CSV and an OpenSim storage file; bad motions are
//! named at their line.

use neckload::core::chain::inverse::{inverse_dynamics, parse_motion};
use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::paths::chain_paths;
use neckload::core::chain::run::{run_motion, MotionRequest};
use neckload::core::chain::simulate::Simulation;
use neckload::core::chain::statics::{muscle_generalised_nm, ChainOptions};
use neckload::core::report::motion::motion_csv;

mod common;

use common::hyoid;

#[test]
fn a_simulated_motion_gives_back_the_muscles_generalised_force() {
    let m = hyoid();
    let request = MotionRequest {
        dt_out_s: 0.001,
        duration_s: 0.15,
        limits: None,
        ..MotionRequest::named("rear8").expect("rear8")
    };
    let run = run_motion(&m, request.clone()).expect("runs");
    let csv = motion_csv(&m, &run);
    let motion = parse_motion(&csv, "rear4.csv", &m).expect("a motion");
    assert_eq!(motion.time_s.len(), run.trajectory.time_s.len());
    let sim = Simulation {
        loads: request.loads(&m),
        pulse: request.pulse.pulse(),
        ..Simulation::passive(&m, request.pulse.pulse())
    };
    let rows = inverse_dynamics(&sim, &motion, &ChainOptions::default());
    let (mut worst, mut largest, mut beyond) = (0.0_f64, 0.0_f64, 0);
    let mut worst_at = 0.0;
    // Away from the ends, where the differences are one-sided, and from the
    // pulse's end (0.1 s), where the acceleration has a kink the central
    // differences straddle.
    for i in (5..rows.len() - 5).step_by(2) {
        if (rows[i].time_s - 0.1).abs() < 0.0035 {
            continue;
        }
        let kin = ChainKinematics::unchecked(&m, &run.trajectory.q_rad[i]);
        let supplied = muscle_generalised_nm(
            &chain_paths(&m, &kin),
            &run.loads[i].tension_n,
            m.coordinates.len(),
        );
        for (a, b) in rows[i].muscles_nm.iter().zip(&supplied) {
            if (a - b).abs() > worst {
                worst = (a - b).abs();
                worst_at = rows[i].time_s;
            }
            largest = largest.max(b.abs());
        }
        match &rows[i].solution {
            Ok(s) => {
                // The optimum balances it: its muscles' generalised force is it.
                let got = muscle_generalised_nm(&s.paths, &s.force_n, m.coordinates.len());
                for (a, b) in got.iter().zip(&rows[i].muscles_nm) {
                    assert!(
                        (a - b).abs() < 1e-6,
                        "{a} against {b} at {} s",
                        rows[i].time_s
                    );
                }
            }
            Err(_) => beyond += 1,
        }
    }
    println!("inverse dynamics of rear8 (1 ms samples): worst {worst:.2e} N·m at {worst_at:.3} s of {largest:.2} N·m; {beyond} times beyond strength");
    assert!(largest > 1.0);
    // The motion's positions are the integrator's (to a relative 1e-7),
    // differenced twice over 1 ms: their error, not the formula's (the
    // test below inverts the exact accelerations to 2e-15 N·m).
    assert!(worst < 1e-2 * largest, "{worst} of {largest}");
}

#[test]
fn inverse_writes_csv_and_opensim_storage_and_names_a_bad_motion() {
    let dir = std::env::temp_dir().join(format!("neckload-inverse-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let motion = dir.join("rear4.csv");
    let sto = dir.join("rear4.sto");
    let (code, _, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "simulate",
        "--scenario",
        "rear4",
        "--duration",
        "0.05",
        "--dt-out",
        "0.001",
        "--csv",
        motion.to_str().expect("a path"),
    ]);
    assert_eq!(code, 0, "{err}");
    let (code, out, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "inverse",
        motion.to_str().expect("a path"),
        "--scenario",
        "rear4",
        "--out",
        sto.to_str().expect("a path"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("wrote 51 times"), "{out}");
    let text = std::fs::read_to_string(&sto).expect("the .sto");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("neckload inverse dynamics"));
    let header = text
        .lines()
        .skip_while(|l| *l != "endheader")
        .nth(1)
        .expect("columns");
    assert!(header.starts_with("time\tpitch2_moment\t"), "{header}");
    assert_eq!(header.split('\t').count(), 1 + 6 + 72);
    // The .sto read back as a motion is refused: it has no coordinates.
    let (code, _, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "inverse",
        sto.to_str().expect("a path"),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("no column pitch2"), "{err}");
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "t_s,pitch2_deg,roll2_deg,yaw2_deg,pitch1_deg,roll1_deg,yaw1_deg\n0,0,0,0,0,0,0\n0,1,0,0,0,0,0\n").expect("written");
    let (code, _, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "inverse",
        bad.to_str().expect("a path"),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("bad.csv:3: the time 0 s does not come after"),
        "{err}"
    );
}

#[test]
fn with_the_exact_accelerations_it_is_the_forward_dynamics_inverted() {
    use neckload::core::chain::inverse::inverse_at;
    let m = hyoid();
    let request = MotionRequest {
        limits: None,
        ..MotionRequest::named("rear8").expect("rear8")
    };
    let run = run_motion(&m, request.clone()).expect("runs");
    let sim = Simulation {
        loads: request.loads(&m),
        ..Simulation::passive(&m, request.pulse.pulse())
    };
    let mut worst = 0.0_f64;
    for i in (0..run.trajectory.time_s.len()).step_by(20) {
        let t = &run.trajectory;
        let row = inverse_at(
            &sim,
            t.time_s[i],
            (&t.q_rad[i], &t.qdot_rad_s[i], &run.loads[i].qddot_rad_s2),
            &ChainOptions::default(),
        );
        let kin = ChainKinematics::unchecked(&m, &t.q_rad[i]);
        let supplied = muscle_generalised_nm(
            &chain_paths(&m, &kin),
            &run.loads[i].tension_n,
            m.coordinates.len(),
        );
        for (a, b) in row.muscles_nm.iter().zip(&supplied) {
            worst = worst.max((a - b).abs());
        }
    }
    println!("inverse of the forward dynamics with its own accelerations: worst {worst:.2e} N·m");
    assert!(worst < 1e-8, "{worst}");
}
