//! The head restraint in motion (core::chain::restraint): its push is
//! along the line between the pad and the head and zero apart, its
//! generalised force is its power, undamped it keeps the energy through a
//! contact, and its height decides how far a rear impact extends the head.

use neckload::core::chain::dynamics::{kinetic_energy_j, potential_energy_j};
use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::model::ChainModel;
use neckload::core::chain::restraint::{HeadRestraint, HEAD_RADIUS_MM, PAD_RADIUS_MM};
use neckload::core::chain::run::{run_motion, MotionRequest};
use neckload::core::chain::simulate::{simulate, Pulse, Simulation};
use neckload::core::chain::statics::ChainLoads;

mod common;

use common::hyoid;

/// The overlap of head and pad at `q` (mm; negative apart).
fn overlap_mm(m: &ChainModel, r: &HeadRestraint, q: &[f64]) -> f64 {
    let skull = m.body("skull").expect("skull");
    let kin = ChainKinematics::unchecked(m, q);
    let mut d = kin.point_mm(skull, m.bodies[skull].com_mm) - r.pad_axis_mm(m).expect("pad");
    d.y = 0.0;
    HEAD_RADIUS_MM + PAD_RADIUS_MM - d.length()
}

#[test]
fn the_pad_pushes_along_the_line_to_the_head_and_not_apart() {
    let m = hyoid();
    let r = HeadRestraint::new(0.0, 50.0);
    let rest = vec![0.0; m.coordinates.len()];
    let kin = ChainKinematics::new(&m, &rest).expect("neutral");
    // At a zero backset the head just touches: no overlap, no push.
    assert!(overlap_mm(&m, &r, &rest).abs() < 1e-9);
    assert!(r.contact(&m, &kin, &rest).is_none());
    // Extended 10° at the lower neck, it presses into the pad.
    let mut q = rest.clone();
    q[m.coordinate("pitch2").expect("pitch2")] = 10f64.to_radians();
    let kin = ChainKinematics::new(&m, &q).expect("a pose");
    let c = r.contact(&m, &kin, &rest).expect("a contact");
    let delta = overlap_mm(&m, &r, &q);
    assert!(delta > 1.0, "{delta}");
    assert!((c.force_n.length() - r.stiffness_n_per_mm * delta).abs() < 1e-9);
    assert!(
        c.force_n.x > 0.0,
        "it pushes the head forward: {:?}",
        c.force_n
    );
    // Its generalised force is its power: τ · q̇ = F · v of the point.
    let qdot: Vec<f64> = (0..q.len()).map(|i| 0.3 - 0.1 * i as f64).collect();
    let c = r.contact(&m, &kin, &qdot).expect("a contact");
    let tau = r.generalised_nm(&m, &kin, &qdot);
    let skull = m.body("skull").expect("skull");
    let v: glam::DVec3 = kin.twists[skull]
        .iter()
        .zip(&qdot)
        .map(|(t, w)| t.velocity_of(c.point_mm) * *w)
        .sum();
    let power = tau.iter().zip(&qdot).map(|(t, w)| t * w).sum::<f64>();
    assert!((power - c.force_n.dot(v) / 1000.0).abs() < 1e-9, "{power}");
}

#[test]
fn an_undamped_pad_keeps_the_energy_through_a_contact() {
    let m = hyoid();
    let r = HeadRestraint {
        damping_n_s_per_mm: 0.0,
        ..HeadRestraint::new(0.0, 50.0)
    };
    let sim = Simulation {
        bushing_damping: false,
        restraint: Some(r),
        ..Simulation::passive(&m, Pulse::None)
    };
    // Swinging back into the pad from 10° of flexion at the lower neck.
    let mut q = vec![0.0; m.coordinates.len()];
    let pitch = m.coordinate("pitch2").expect("pitch2");
    q[pitch] = -0.05;
    let mut v = vec![0.0; q.len()];
    v[pitch] = 3.0;
    let t = simulate(sim, (&q, &v), 0.3, 0.002).expect("runs");
    let energy = |q: &[f64], v: &[f64]| {
        let kin = ChainKinematics::unchecked(&m, q);
        let pad =
            0.5 * r.stiffness_n_per_mm * 1000.0 * (overlap_mm(&m, &r, q).max(0.0) / 1000.0).powi(2);
        kinetic_energy_j(&m, &kin, v) + potential_energy_j(&m, &kin, &ChainLoads::default()) + pad
    };
    let e0 = energy(&t.q_rad[0], &t.qdot_rad_s[0]);
    let (mut worst, mut deepest, mut swing) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (q, v) in t.q_rad.iter().zip(&t.qdot_rad_s) {
        worst = worst.max((energy(q, v) - e0).abs());
        deepest = deepest.max(overlap_mm(&m, &r, q));
        swing = swing.max(kinetic_energy_j(&m, &ChainKinematics::unchecked(&m, q), v));
    }
    println!("into the pad and back: {deepest:.2} mm deep, energy drift {worst:.2e} J of {swing:.3} J kinetic ({} evaluations)", t.evaluations);
    assert!(deepest > 1.0, "it reached the pad");
    assert!(worst < 1e-5 * swing, "{worst} J of {swing} J");
}

#[test]
fn a_low_restraint_lets_the_head_extend_further_in_a_rear_impact() {
    let m = hyoid();
    let peak = |restraint: Option<HeadRestraint>| {
        let run = run_motion(
            &m,
            MotionRequest {
                restraint,
                ..MotionRequest::named("rear8").expect("rear8")
            },
        )
        .expect("runs");
        run.head
            .iter()
            .map(|h| h.extension_deg)
            .fold(f64::MIN, f64::max)
    };
    let (high, low, none) = (
        peak(Some(HeadRestraint::new(40.0, 50.0))),
        peak(Some(HeadRestraint::new(40.0, -120.0))),
        peak(None),
    );
    println!("rear8 peak head extension: {high:.1}° with the pad's top 50 mm above the head's centre of mass, {low:.1}° 120 mm below it, {none:.1}° without a restraint");
    assert!(
        high < 30.0 && low > high + 20.0 && none > low,
        "{high} {low} {none}"
    );
    // The same run again from the command line, with the pad's force.
    let (code, out, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "simulate",
        "--scenario",
        "rear8",
        "--restraint",
        "40,50",
        "--dt-out",
        "0.01",
    ]);
    assert_eq!(code, 0, "{err}");
    let header: Vec<&str> = out.lines().next().expect("header").split(',').collect();
    let col = header
        .iter()
        .position(|h| *h == "restraint_force_n")
        .expect("the pad's column");
    let most = out
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .nth(col)
                .expect("a cell")
                .parse::<f64>()
                .expect("a number")
        })
        .fold(0.0, f64::max);
    assert!(most > 100.0, "{most} N");
    let (code, _, err) =
        common::neckload(&["--model-name", "hyoid12", "simulate", "--restraint", "40"]);
    assert_eq!(code, 2);
    assert!(err.contains("BACKSET_MM,HEIGHT_MM"), "{err}");
    let (code, _, err) = common::neckload(&[
        "--model-name",
        "hyoid12",
        "simulate",
        "--restraint",
        "400,0",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("from 0 to 200 mm"), "{err}");
}
