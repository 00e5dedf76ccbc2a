//! The checks of a chain model file's muscles (docs/model.md §HYOID):
//! every number finite and in its physical range, every path point on a
//! body of the file, each at its `FILE:LINE:COL`.
//!
//! Layer: model (tests/layers.rs reads this line).

use glam::DVec3;
use toml::Spanned;

use super::file::{RawDamper, RawMuscle, RawPathPoint};
use super::millard::{ActiveForceLength, FiberForceLength, ForceVelocity};
use super::model::{body_index, Body, Damper, Muscle, MuscleDynamics, PathPoint};
use crate::core::error::{line_col, ModelError};

/// Builds errors at places in one file's text.
pub(super) struct At<'a> {
    pub(super) text: &'a str,
    pub(super) file: &'a str,
}

impl At<'_> {
    pub(super) fn err(&self, span: std::ops::Range<usize>, message: String) -> ModelError {
        let (l, c) = line_col(self.text, span.start);
        ModelError {
            file: self.file.to_string(),
            line: Some(l),
            column: Some(c),
            message,
        }
    }
}

/// Whether every value is finite.
pub(super) fn finite_all(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// One `[[muscle]]` table checked and built.
pub(super) fn muscle(
    m: &Spanned<RawMuscle>,
    bodies: &[Body],
    at: &At,
) -> Result<Muscle, ModelError> {
    let span = m.span();
    let m = m.get_ref();
    if !["left", "right", "middle"].contains(&m.side.get_ref().as_str()) {
        return Err(at.err(m.side.span(), "side must be left, right or middle".into()));
    }
    let positive = [
        m.max_isometric_force_n,
        m.optimal_fibre_length_mm,
        m.tendon_slack_length_mm,
    ];
    if !ActiveForceLength::valid_parameters(m.active_force_length) {
        return Err(at.err(
            span,
            format!("muscle {}: active_force_length must be [min < transition < 0.95, max > 1.05, slope ≥ 0, 0 ≤ minimum < 1]", m.name),
        ));
    }
    if !(0.0..1.0).contains(&m.minimum_activation) {
        return Err(at.err(
            span,
            format!("muscle {}: minimum_activation must be within 0…1", m.name),
        ));
    }
    if positive.iter().any(|v| !v.is_finite() || *v <= 0.0)
        || !(0.0..1.5).contains(&m.pennation_at_optimal_rad)
    {
        return Err(at.err(
            span,
            format!(
                "muscle {}: force and lengths must be finite and positive, pennation within 0…1.5 rad",
                m.name
            ),
        ));
    }
    let dynamics = dynamics(m, at, span.clone())?;
    if m.path.len() < 2 {
        return Err(at.err(
            span,
            format!("muscle {}: a path needs two points or more", m.name),
        ));
    }
    let path = path_points(&m.name, &m.path, bodies, at)?;
    Ok(Muscle {
        name: m.name.clone(),
        label: m.label.clone(),
        group: m.group.clone(),
        side: m.side.get_ref().clone(),
        max_isometric_force_n: m.max_isometric_force_n,
        optimal_fibre_length_mm: m.optimal_fibre_length_mm,
        tendon_slack_length_mm: m.tendon_slack_length_mm,
        pennation_at_optimal_rad: m.pennation_at_optimal_rad,
        minimum_activation: m.minimum_activation,
        active_force_length: m.active_force_length,
        curve: ActiveForceLength::new(m.active_force_length),
        passive_curve: FiberForceLength::opensim_default(),
        velocity_curve: ForceVelocity::new(dynamics.force_velocity),
        path,
        dynamics,
    })
}

/// The muscle's dynamic properties, checked.
fn dynamics(
    m: &RawMuscle,
    at: &At,
    span: std::ops::Range<usize>,
) -> Result<MuscleDynamics, ModelError> {
    let rigid_tendon = match m.tendon.get_ref().as_str() {
        "rigid" => true,
        "compliant" => false,
        _ => {
            return Err(at.err(
                m.tendon.span(),
                "tendon must be \"rigid\" or \"compliant\"".into(),
            ))
        }
    };
    let positive = [
        m.max_contraction_velocity_per_s,
        m.activation_time_constant_s,
        m.deactivation_time_constant_s,
        m.tendon_strain_at_one_norm_force,
    ];
    let ok = positive.iter().all(|v| v.is_finite() && *v > 0.0)
        && (0.0..=1.0).contains(&m.default_activation)
        && m.fibre_damping.is_finite()
        && m.fibre_damping >= 0.0
        && m.maximum_pennation_rad > 0.0
        && m.maximum_pennation_rad < std::f64::consts::FRAC_PI_2
        && ForceVelocity::valid_parameters(m.force_velocity);
    if !ok {
        return Err(at.err(
            span,
            format!(
                "muscle {}: its dynamic properties must be finite, time constants, velocity and tendon strain > 0, default activation within 0…1, damping ≥ 0, maximum pennation within 0…π/2, and a force–velocity curve OpenSim would build (its checks: 0 ≤ slope at v_max < 1 < isometric slope, eccentric force multiplier > 1, …)",
                m.name
            ),
        ));
    }
    Ok(MuscleDynamics {
        rigid_tendon,
        max_contraction_velocity_per_s: m.max_contraction_velocity_per_s,
        activation_time_constant_s: m.activation_time_constant_s,
        deactivation_time_constant_s: m.deactivation_time_constant_s,
        activation_dynamics: m.activation_dynamics,
        default_activation: m.default_activation,
        fibre_damping: m.fibre_damping,
        maximum_pennation_rad: m.maximum_pennation_rad,
        force_velocity: m.force_velocity,
        tendon_strain_at_one_norm_force: m.tendon_strain_at_one_norm_force,
    })
}

/// A muscle's path points, each finite and on a body of the file.
fn path_points(
    name: &str,
    path: &[RawPathPoint],
    bodies: &[Body],
    at: &At,
) -> Result<Vec<PathPoint>, ModelError> {
    path.iter()
        .map(|p| {
            if !finite_all(&p.xyz_mm) {
                return Err(at.err(
                    p.body.span(),
                    format!("{name}: a path point must be finite"),
                ));
            }
            Ok(PathPoint {
                body: body_index(bodies, p.body.get_ref()).ok_or_else(|| {
                    at.err(
                        p.body.span(),
                        format!("unknown body {:?}", p.body.get_ref()),
                    )
                })?,
                xyz_mm: DVec3::from(p.xyz_mm),
            })
        })
        .collect::<Result<_, ModelError>>()
}

/// One `[[damper]]` table checked and built: a damping ≥ 0 and a path of
/// at least two points on bodies of the file.
pub(super) fn damper(
    d: &Spanned<RawDamper>,
    bodies: &[Body],
    at: &At,
) -> Result<Damper, ModelError> {
    let span = d.span();
    let d = d.get_ref();
    if !(d.damping_n_s_per_m.is_finite() && d.damping_n_s_per_m >= 0.0) {
        return Err(at.err(
            span,
            format!(
                "damper {}: damping_n_s_per_m must be finite and ≥ 0",
                d.name
            ),
        ));
    }
    if d.path.len() < 2 {
        return Err(at.err(
            span,
            format!("damper {}: a path needs at least two points", d.name),
        ));
    }
    Ok(Damper {
        name: d.name.clone(),
        label: d.label.clone(),
        damping_n_s_per_m: d.damping_n_s_per_m,
        path: path_points(&d.name, &d.path, bodies, at)?,
    })
}
