//! Injury criteria of a simulated motion: NIC (Boström et al. 1996), from
//! the top of the neck's motion relative to T1 (the C0–C1 joint centre,
//! the skull's joint; a point of the skull and of C1 both).
//!
//! NIC(t) = 0.2 · a_rel + v_rel², with a_rel and v_rel T1's forward
//! acceleration and velocity relative to the top of the neck's (m/s², m/s).
//! In the thorax's own frame, where the simulation runs, the top of the
//! neck moves by ẍ relative to T1, so a_rel = −ẍ and v_rel = −ẋ. Its
//! maximum over the first 150 ms is compared with 15 m²/s² (Boström 1996).
//!
//! Nkm (Schmitt et al. 2002) from the upper neck's shear force and
//! flexion–extension moment (`motion::HeadLoad`), each over its intercept;
//! its threshold is 1.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use super::kinematics::ChainKinematics;
use super::model::ChainModel;
use super::motion::HeadLoad;
use super::simulate::Trajectory;

/// NIC's threshold for a risk of lasting neck symptoms (m²/s², Boström et
/// al. 1996).
pub const NIC_THRESHOLD_M2_S2: f64 = 15.0;
/// The window of NIC's maximum from the pulse's start (s).
pub const NIC_WINDOW_S: f64 = 0.15;

/// The top of the neck's forward position (mm) and velocity (m/s)
/// relative to T1 at each output time; `None` without a body named
/// `skull`.
pub fn neck_top_x(model: &ChainModel, t: &Trajectory) -> Option<(Vec<f64>, Vec<f64>)> {
    let skull = model.head()?;
    let top = model.bodies[skull].frame_origin_mm;
    let (mut x, mut v) = (Vec::new(), Vec::new());
    for (q, qd) in t.q_rad.iter().zip(&t.qdot_rad_s) {
        let kin = ChainKinematics::unchecked(model, q);
        let p = kin.point_mm(skull, top);
        let vel: f64 = kin.twists[skull]
            .iter()
            .zip(qd)
            .map(|(tw, w)| tw.velocity_of(p).x * w)
            .sum();
        x.push(p.x);
        v.push(vel / 1000.0);
    }
    Some((x, v))
}

/// NIC at each output time (m²/s²): the acceleration by central
/// differences of the velocity (one-sided at the ends).
pub fn nic_m2_s2(model: &ChainModel, t: &Trajectory) -> Option<Vec<f64>> {
    let (_, v) = neck_top_x(model, t)?;
    let n = v.len();
    let time = &t.time_s;
    let acc = |i: usize| -> f64 {
        let (a, b) = match (i, n) {
            (_, 0 | 1) => return 0.0,
            (0, _) => (0, 1),
            (i, n) if i + 1 == n => (i - 1, i),
            (i, _) => (i - 1, i + 1),
        };
        (v[b] - v[a]) / (time[b] - time[a])
    };
    Some((0..n).map(|i| 0.2 * -acc(i) + v[i] * v[i]).collect())
}

/// NIC's maximum over the first [`NIC_WINDOW_S`] and when it is reached:
/// (m²/s², s).
pub fn nic_max(model: &ChainModel, t: &Trajectory) -> Option<(f64, f64)> {
    let nic = nic_m2_s2(model, t)?;
    t.time_s
        .iter()
        .zip(nic)
        .filter(|(time, _)| **time <= NIC_WINDOW_S + 1e-12)
        .map(|(time, v)| (v, *time))
        .reduce(|a, b| if b.0 > a.0 { b } else { a })
}

/// Nkm's intercepts (Schmitt, Muser, Walz and Niederer 2002): the shear
/// force either way (N), the flexion and the extension moment (N·m).
pub const NKM_SHEAR_INTERCEPT_N: f64 = 845.0;
pub const NKM_FLEXION_INTERCEPT_NM: f64 = 88.1;
pub const NKM_EXTENSION_INTERCEPT_NM: f64 = 47.5;
/// Nkm's threshold (Schmitt 2002): 1.
pub const NKM_THRESHOLD: f64 = 1.0;

/// Nkm at one instant: `|F_x| / F_int + |M_y| / M_int`, from the load the
/// head puts on the top of the neck (minus the neck's on the head,
/// [`HeadLoad`]), in the head's axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nkm {
    pub value: f64,
    /// Schmitt's four: `f`/`e` for a moment that flexes or extends the
    /// neck, `a`/`p` for a neck's force on the head that points forward
    /// (anterior) or back — "fa", "fp", "ea", "ep".
    pub kind: &'static str,
}

/// Nkm of the neck's load on the head.
pub fn nkm(head: &HeadLoad) -> Nkm {
    // The head's moment on the neck: + y bends the neck forward (flexion).
    let my_nm = -head.moment_nm.y;
    let fx_n = head.force_n.x;
    let (m_int, f) = if my_nm >= 0.0 {
        (NKM_FLEXION_INTERCEPT_NM, "f")
    } else {
        (NKM_EXTENSION_INTERCEPT_NM, "e")
    };
    let a = if fx_n >= 0.0 { "a" } else { "p" };
    let kind = match (f, a) {
        ("f", "a") => "fa",
        ("f", _) => "fp",
        (_, "a") => "ea",
        _ => "ep",
    };
    Nkm {
        value: fx_n.abs() / NKM_SHEAR_INTERCEPT_N + my_nm.abs() / m_int,
        kind,
    }
}
