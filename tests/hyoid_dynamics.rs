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
            bushing_damping: true,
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

#[test]
fn without_damping_the_passive_chain_keeps_its_energy() {
    let m = hyoid();
    let loads = ChainLoads::default();
    let forces = MotionForces {
        loads: &loads,
        muscle_force_n: None,
        bushing_damping: false,
    };
    // Released from a flexed pose at rest: the head falls forward and the
    // bushings catch it.
    let mut q: Vec<f64> = m.coordinates.iter().map(|_| 0.0).collect();
    q[m.coordinate("pitch2").expect("pitch2")] = -0.2;
    let mut v = vec![0.0; q.len()];
    let energy = |q: &[f64], v: &[f64]| {
        let kin = ChainKinematics::unchecked(&m, q);
        kinetic_energy_j(&m, &kin, v) + potential_energy_j(&m, &kin, &loads)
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
        bushing_damping: true,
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
