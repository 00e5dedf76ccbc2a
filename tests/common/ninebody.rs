//! The nine-body chain of seed 001 by hand, for tests/ninebody.rs: the
//! seed's data (Tables 4.1, 4.2), its static torques by its own formulas
//! (eqs. 4.13-4.41), and a planar Lagrangian of the chain (its own
//! kinematics, mass matrix, velocity terms and damper geometry) that
//! shares nothing with the core but the model file's numbers.
#![allow(dead_code)]
// The seed's formulas are written by index (m_i, b_i, θ_i): so are these.
#![allow(clippy::needless_range_loop)]

use glam::DVec3;
use neckload::core::chain::model::{ChainModel, NINEBODY_NAME, NINEBODY_TOML};

/// Table 4.1 (kg), seed order: head, C1 … C7, T1.
pub const MASS_KG: [f64; 9] = [4.6, 0.22, 0.25, 0.24, 0.23, 0.23, 0.24, 0.22, 1.0235];
/// Table 4.2 (m): r0, b1 … b8 (b3: 17.4 mm, docs/model.md §The nine-body chain).
pub const LENGTH_M: [f64; 9] = [
    0.05961, 0.0174, 0.01823, 0.0174, 0.0174, 0.0174, 0.0174, 0.0174, 0.0166,
];
pub const G: f64 = 9.81;

pub fn model() -> ChainModel {
    ChainModel::from_toml(NINEBODY_TOML, NINEBODY_NAME).expect("the shipped file reads")
}

/// The model's body index of the seed's body `i` (0 head … 8 T1), and its
/// coordinate index of the seed's joint `i` (between bodies i and i+1).
pub fn body(i: usize) -> usize {
    8 - i
}
pub fn joint(i: usize) -> usize {
    7 - i
}

/// The seed's absolute angles θ0 … θ8 at neutral (rad from the ventral
/// horizontal), from the joint points of the file alone: each body's
/// frame origin is its lower joint; the head's direction is the condyles
/// to its centre of mass.
pub fn neutral_theta(m: &ChainModel) -> [f64; 9] {
    let low = |i: usize| m.bodies[body(i)].frame_origin_mm;
    let dir = |a: DVec3, b: DVec3| (b.z - a.z).atan2(b.x - a.x);
    let mut th = [0.0; 9];
    th[0] = dir(low(0), m.bodies[body(0)].com_mm);
    for i in 1..8 {
        th[i] = dir(low(i), low(i - 1));
    }
    th[8] = dir(low(8), low(7));
    th
}

/// θ in a posture: the T1 tilt plus every joint below the body.
pub fn theta(th0: &[f64; 9], tilt: f64, q: &[f64]) -> [f64; 9] {
    let mut th = [0.0; 9];
    for i in 0..9 {
        th[i] = th0[i] + tilt + (i..8).map(|j| q[joint(j)]).sum::<f64>();
    }
    th
}

/// The seed's static torques Ts0 … Ts8 (eqs. 4.13-4.21 with their typos
/// read as their sums say, 4.24-4.32 and 4.33-4.41); `tr` the springs'
/// resistive torques Tr0 … Tr7.
pub fn seed_static_torques(th: &[f64; 9], tr: &[f64; 8]) -> [f64; 9] {
    let mut ud = [0.0; 9];
    ud[0] = MASS_KG[0] * G * LENGTH_M[0] * th[0].cos();
    for k in 1..9 {
        let above: f64 = MASS_KG[..k].iter().sum();
        ud[k] = G * LENGTH_M[k] * th[k].cos() * (above + MASS_KG[k] / 2.0);
    }
    let mut ts = [0.0; 9];
    ts[0] = ud[0] - tr[0];
    for i in 1..8 {
        ts[i] = ud[i] + (ts[i - 1] + tr[i - 1]) - tr[i];
    }
    ts[8] = ud[8] + ts[7] + tr[7];
    ts
}

/// T1's motion in the world for [`Planar::equations_turning`]: its angle,
/// rate and angular acceleration (extension +) and the field on every mass
/// (m/s², world x and z: gravity less T1's origin's acceleration).
#[derive(Debug, Clone, Copy, Default)]
pub struct Base {
    pub angle: f64,
    pub rate: f64,
    pub accel: f64,
    pub field_world_m_s2: [f64; 2],
}

/// A damper's point: its body (seed order) and its place at neutral (m).
type DamperPoint = (usize, [f64; 2]);

/// The chain by hand: in the sagittal plane, each link a rod from its
/// lower joint at its absolute angle θ, T1 fixed.
pub struct Planar {
    th0: [f64; 9],
    /// Pitch inertia about the centre of mass (kg·m²), seed order.
    inertia: [f64; 9],
    /// Joint stiffness and damping, seed joint order.
    k: [f64; 8],
    c: [f64; 8],
    /// The dampers: (c, [(body (seed order), point at neutral, m)]).
    dampers: Vec<(f64, Vec<DamperPoint>)>,
    low0: [[f64; 2]; 9],
}

impl Planar {
    pub fn new(m: &ChainModel) -> Planar {
        let mut p = Planar {
            th0: neutral_theta(m),
            inertia: [0.0; 9],
            k: [0.0; 8],
            c: [0.0; 8],
            dampers: Vec::new(),
            low0: [[0.0; 2]; 9],
        };
        for i in 0..9 {
            let b = &m.bodies[body(i)];
            p.inertia[i] = b.inertia_kg_mm2[1] / 1e6;
            p.low0[i] = [b.frame_origin_mm.x / 1000.0, b.frame_origin_mm.z / 1000.0];
        }
        for bu in &m.bushings {
            let i = 8 - bu.child;
            p.k[i] = bu.stiffness_nm_per_rad.y;
            p.c[i] = bu.damping_nm_s_per_rad.y;
        }
        for d in &m.dampers {
            let pts = d
                .path
                .iter()
                .map(|pp| (8 - pp.body, [pp.xyz_mm.x / 1000.0, pp.xyz_mm.z / 1000.0]));
            p.dampers.push((d.damping_n_s_per_m, pts.collect()));
        }
        p
    }

    /// Every body's lower joint and angle in a posture (T1 fixed).
    pub fn place(&self, q: &[f64]) -> ([[f64; 2]; 9], [f64; 9]) {
        let th = theta(&self.th0, 0.0, q);
        let mut low = [[0.0; 2]; 9];
        low[8] = self.low0[8];
        low[7] = [0.0, 0.0];
        for i in (0..7).rev() {
            low[i] = [
                low[i + 1][0] + LENGTH_M[i + 1] * th[i + 1].cos(),
                low[i + 1][1] + LENGTH_M[i + 1] * th[i + 1].sin(),
            ];
        }
        (low, th)
    }

    /// A point fixed on seed body `i` (its neutral place `p0`).
    pub fn point(&self, q: &[f64], i: usize, p0: [f64; 2]) -> [f64; 2] {
        let (low, th) = self.place(q);
        let a = th[i] - self.th0[i];
        let d = [p0[0] - self.low0[i][0], p0[1] - self.low0[i][1]];
        [
            low[i][0] + a.cos() * d[0] - a.sin() * d[1],
            low[i][1] + a.sin() * d[0] + a.cos() * d[1],
        ]
    }

    pub fn com(&self, q: &[f64], i: usize) -> [f64; 2] {
        let (low, th) = self.place(q);
        let l = if i == 0 {
            LENGTH_M[0]
        } else {
            LENGTH_M[i] / 2.0
        };
        [low[i][0] + l * th[i].cos(), low[i][1] + l * th[i].sin()]
    }

    fn damper_length(&self, q: &[f64], pts: &[(usize, [f64; 2])]) -> f64 {
        let p: Vec<[f64; 2]> = pts.iter().map(|(i, p0)| self.point(q, *i, *p0)).collect();
        p.windows(2)
            .map(|s| (s[1][0] - s[0][0]).hypot(s[1][1] - s[0][1]))
            .sum()
    }

    /// q̈ at (q, q̇) under the field `a_g` (G, x and z): M q̈ + h = τ.
    pub fn acceleration(&self, q: &[f64], v: &[f64], a_g: [f64; 2]) -> Vec<f64> {
        let (mass, rhs) = self.equations(q, v, a_g);
        solve(mass, rhs)
    }

    /// M and τ − h at (q, q̇).
    pub fn equations(&self, q: &[f64], v: &[f64], a_g: [f64; 2]) -> (Vec<f64>, Vec<f64>) {
        let field = [-G * a_g[0], -G * a_g[1]];
        self.equations_turning(
            q,
            v,
            Base {
                field_world_m_s2: field,
                ..Base::default()
            },
        )
    }

    /// M and τ − h at (q, q̇) in the world's frame, T1 turned by
    /// `base.angle` (extension +) and the field (gravity less T1's origin's
    /// acceleration) `base.field_world_m_s2`.
    pub fn equations_turning(&self, q: &[f64], v: &[f64], base: Base) -> (Vec<f64>, Vec<f64>) {
        let (_, th_base) = self.place(q);
        let th: Vec<f64> = th_base.iter().map(|t| t + base.angle).collect();
        let n = 8;
        // ∂θ_i/∂q_c: 1 for every joint below body i.
        let a = |i: usize, c: usize| {
            if (i..8).any(|j| joint(j) == c) {
                1.0
            } else {
                0.0
            }
        };
        let thdot: Vec<f64> = (0..9)
            .map(|i| base.rate + (0..n).map(|c| a(i, c) * v[c]).sum::<f64>())
            .collect();
        let mut mass = vec![0.0; n * n];
        let mut rhs = vec![0.0; n];
        for i in 0..8 {
            // J = ∂com_i/∂q; J̇ q̇ = −Σ l u(θ) θ̇² over the links to it.
            let mut jac = vec![[0.0; 2]; n];
            let mut jdot_v = [0.0; 2];
            for l in i..8 {
                let len = if l == i {
                    if i == 0 {
                        LENGTH_M[0]
                    } else {
                        LENGTH_M[i] / 2.0
                    }
                } else {
                    LENGTH_M[l]
                };
                for (c, jc) in jac.iter_mut().enumerate() {
                    jc[0] += -len * th[l].sin() * a(l, c);
                    jc[1] += len * th[l].cos() * a(l, c);
                }
                // The velocity product, and T1's angular acceleration's share.
                jdot_v[0] -=
                    len * th[l].cos() * thdot[l] * thdot[l] + len * th[l].sin() * base.accel;
                jdot_v[1] -=
                    len * th[l].sin() * thdot[l] * thdot[l] - len * th[l].cos() * base.accel;
            }
            let w = [
                base.field_world_m_s2[0] * MASS_KG[i],
                base.field_world_m_s2[1] * MASS_KG[i],
            ];
            for r in 0..n {
                for c in 0..n {
                    mass[r * n + c] += MASS_KG[i] * (jac[r][0] * jac[c][0] + jac[r][1] * jac[c][1])
                        + self.inertia[i] * a(i, r) * a(i, c);
                }
                rhs[r] += jac[r][0] * (w[0] - MASS_KG[i] * jdot_v[0])
                    + jac[r][1] * (w[1] - MASS_KG[i] * jdot_v[1])
                    - self.inertia[i] * a(i, r) * base.accel;
            }
        }
        for i in 0..8 {
            rhs[joint(i)] -= self.k[i] * q[joint(i)] + self.c[i] * v[joint(i)];
        }
        for (c, pts) in &self.dampers {
            let h = 1e-7;
            let shift = |s: f64, dir: &dyn Fn(usize) -> f64| -> Vec<f64> {
                (0..n).map(|j| q[j] + s * dir(j)).collect()
            };
            let rate = (self.damper_length(&shift(h, &|j| v[j]), pts)
                - self.damper_length(&shift(-h, &|j| v[j]), pts))
                / (2.0 * h);
            let f = c * rate.max(0.0);
            for r in 0..n {
                let e = |j: usize| if j == r { 1.0 } else { 0.0 };
                let dl = (self.damper_length(&shift(h, &e), pts)
                    - self.damper_length(&shift(-h, &e), pts))
                    / (2.0 * h);
                rhs[r] -= f * dl;
            }
        }
        (mass, rhs)
    }
}

/// The linear solve (the core's Gaussian elimination: shared code, but not
/// the mechanics under test).
pub fn solve(mut a: Vec<f64>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    neckload::core::linalg::solve_dense(&mut a, &mut b, n, 1e-14).expect("a regular mass matrix")
}

/// One state of [`Planar::run`]: the time, the coordinates, T1's angle.
pub struct PlanarState {
    pub t_s: f64,
    pub q_rad: Vec<f64>,
    pub t1_rad: f64,
}

impl Planar {
    /// The chain by the classical Runge–Kutta at `dt_s` for `steps`, T1's
    /// angle and rate integrated beside it: `pulse(t)` gives T1's origin's
    /// acceleration in T1's own axes (forward, up; m/s²) and T1's angular
    /// acceleration in extension (rad/s²).
    pub fn run(
        &self,
        dt_s: f64,
        steps: usize,
        pulse: &dyn Fn(f64) -> (f64, f64, f64),
    ) -> Vec<PlanarState> {
        type State = (Vec<f64>, Vec<f64>, f64, f64);
        let deriv = |t: f64, s: &State| -> State {
            let (fwd, up, accel) = pulse(t);
            let (c, si) = (s.2.cos(), s.2.sin());
            // T1's axes turned by φ in the world; the field is gravity less
            // T1's origin's acceleration.
            let a_world = [fwd * c - up * si, fwd * si + up * c];
            let base = Base {
                angle: s.2,
                rate: s.3,
                accel,
                field_world_m_s2: [-a_world[0], -G - a_world[1]],
            };
            let (mass, rhs) = self.equations_turning(&s.0, &s.1, base);
            (s.1.clone(), solve(mass, rhs), s.3, accel)
        };
        let add = |s: &State, d: &State, h: f64| -> State {
            let f = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(a, b)| a + h * b).collect();
            (f(&s.0, &d.0), f(&s.1, &d.1), s.2 + h * d.2, s.3 + h * d.3)
        };
        let mut s: State = (vec![0.0; 8], vec![0.0; 8], 0.0, 0.0);
        let mut out = Vec::with_capacity(steps);
        for step in 0..steps {
            let t = step as f64 * dt_s;
            let k1 = deriv(t, &s);
            let k2 = deriv(t + dt_s / 2.0, &add(&s, &k1, dt_s / 2.0));
            let k3 = deriv(t + dt_s / 2.0, &add(&s, &k2, dt_s / 2.0));
            let k4 = deriv(t + dt_s, &add(&s, &k3, dt_s));
            let mix = |a: f64, b: f64, c: f64, d: f64| dt_s / 6.0 * (a + 2.0 * b + 2.0 * c + d);
            for j in 0..8 {
                s.0[j] += mix(k1.0[j], k2.0[j], k3.0[j], k4.0[j]);
                s.1[j] += mix(k1.1[j], k2.1[j], k3.1[j], k4.1[j]);
            }
            s.2 += mix(k1.2, k2.2, k3.2, k4.2);
            s.3 += mix(k1.3, k2.3, k3.3, k4.3);
            out.push(PlanarState {
                t_s: (step + 1) as f64 * dt_s,
                q_rad: s.0.clone(),
                t1_rad: s.2,
            });
        }
        out
    }
}
