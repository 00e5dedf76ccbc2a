//! The versioned JSON of a solution (docs/json.md; schema 2).

use std::collections::BTreeMap;

use serde::Serialize;

use super::{round_deg, status_message};
use crate::core::capacity::{capacities, neutral_lengths_mm, Stress};
use crate::core::ids::Angle;
use crate::core::ids::MuscleId;
use crate::core::model::{Model, Unknown};
use crate::core::statics::{ForceKind, Solution, Status};
use crate::core::validity::Validity;

/// Version of the JSON schema (docs/json.md).
pub const JSON_SCHEMA: u32 = 2;

#[derive(Serialize)]
pub struct SolutionJson<'m> {
    pub schema: u32,
    pub model: &'m str,
    /// `ok` or `infeasible`.
    pub status: &'static str,
    /// Why the pose is infeasible; absent when ok.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
    pub pose: PoseJson,
    /// What these forces can be trusted as (docs/model.md §Validity).
    pub validity: Option<ValidityJson<'m>>,
    pub loads: LoadsJson,
    pub joint_coordinates: Vec<CoordinateJson<'m>>,
    pub head_net_rotation_deg: f64,
    pub steps: Vec<StepJson<'m>>,
    pub forces: Vec<ForceSummaryJson<'m>>,
    pub bodies: Vec<BodyJson<'m>>,
    pub points: BTreeMap<&'m str, [f64; 3]>,
    /// `paper` (straight lines) or `wrapped`.
    pub paths: &'static str,
    pub muscle_paths: Vec<MusclePathJson<'m>>,
    /// How the loads were shared: `paper`, `min-joint-force`, `min-stress2`
    /// or `min-max-activation`.
    pub criterion: &'static str,
    /// The maximum muscle stress of the capacities (N/cm²).
    pub muscle_stress_n_per_cm2: f64,
    /// The force–length curve of the capacities: `thelen` or `003`.
    pub muscle_curve: &'static str,
    /// Whether every muscle was kept within its capacity.
    pub bounded: bool,
    /// Each muscle's capacity in this pose (muscles with a cross-section).
    pub capacity: Vec<CapacityJson<'m>>,
}

/// One muscle's capacity (docs/model.md §Muscle capacity).
#[derive(Serialize)]
pub struct CapacityJson<'m> {
    pub name: &'m str,
    pub pcsa_cm2: f64,
    pub isometric_n: f64,
    /// Path length over its neutral length.
    pub length_norm: f64,
    /// The active force–length factor of `muscle_curve`.
    pub force_length: f64,
    /// The passive factor (0 with Thelen's curve).
    pub passive: f64,
    pub capacity_n: f64,
    /// Force over capacity; `null` if the muscle's step was not solved.
    pub used_fraction: Option<f64>,
}

#[derive(Serialize)]
pub struct PoseJson {
    pub beta_deg: f64,
    pub alpha_deg: f64,
    pub gamma_deg: f64,
}

#[derive(Serialize)]
pub struct LoadsJson {
    pub head_weight_n: f64,
    pub acceleration_g: [f64; 3],
    pub helmet: Option<HelmetJson>,
    /// Whether the weights of C1–C7 act (001 Table 4.1).
    pub segment_weights: bool,
}

#[derive(Serialize)]
pub struct HelmetJson {
    pub mass_kg: f64,
    pub com_head_mm: [f64; 3],
}

#[derive(Serialize)]
pub struct CoordinateJson<'m> {
    pub name: &'m str,
    pub label: &'m str,
    pub value: f64,
    pub unit: &'static str,
}

#[derive(Serialize)]
pub struct ValidityJson<'m> {
    /// `paper-pose`, `combined`, `beyond-muscles` or `no-equilibrium`.
    pub label: Validity,
    pub message: String,
    /// The smallest multiple of their capacities the muscles need; null if
    /// none is enough.
    pub capacity_factor: Option<f64>,
    /// The muscles at that multiple of their capacity.
    pub limiting_muscles: Vec<&'m str>,
}

fn validity_json<'m>(model: &'m Model, sol: &Solution) -> Option<ValidityJson<'m>> {
    let a = crate::core::validity::assess(model, sol).ok()?;
    Some(ValidityJson {
        label: a.validity,
        message: a.message(model),
        capacity_factor: a.capacity_factor,
        limiting_muscles: a
            .limiting
            .iter()
            .map(|m| model.muscles[*m].name.as_str())
            .collect(),
    })
}

#[derive(Serialize)]
pub struct StepJson<'m> {
    pub name: &'m str,
    pub label: &'m str,
    pub bodies: Vec<&'m str>,
    pub reaction: &'m str,
    /// `ok`, `infeasible` or `not_solved` (after an infeasible step).
    pub status: &'static str,
    pub chosen: Option<Vec<&'m str>>,
    pub feasible_subsets: Option<usize>,
    pub subsets_tried: usize,
    /// The reaction in the joint's own frame (docs/model.md §Joint frames):
    /// absent if the model gives the joint no frame, null if not solved.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joint_load: Option<Option<JointLoadJson>>,
}

/// A joint's load in its frame (N): compression + squeezes the joint,
/// anterior shear + when the body above pushes the one below forward,
/// lateral shear + to the left; the frame's axes in the pose.
#[derive(Serialize)]
pub struct JointLoadJson {
    pub compression_n: f64,
    pub shear_ap_n: f64,
    pub shear_lateral_n: f64,
    pub normal: [f64; 3],
    pub anterior: [f64; 3],
}

#[derive(Serialize)]
pub struct ForceSummaryJson<'m> {
    pub name: &'m str,
    pub kind: ForceKind,
    /// Magnitude (N); signed for a contact (FT: + loads the ligament);
    /// `null` if its step was not solved.
    pub value_n: Option<f64>,
}

#[derive(Serialize)]
pub struct BodyJson<'m> {
    pub name: &'m str,
    pub label: &'m str,
    pub bodies: Vec<&'m str>,
    pub forces: Vec<ForceJson<'m>>,
    pub residual_force_n: [f64; 3],
    pub residual_moment_nmm: [f64; 3],
}

#[derive(Serialize)]
pub struct ForceJson<'m> {
    pub name: &'m str,
    pub kind: ForceKind,
    pub vector_n: [f64; 3],
    pub point_mm: [f64; 3],
    pub magnitude_n: f64,
    /// Signed value: as magnitude_n, but for a contact + along its own
    /// direction on its own body.
    pub value_n: f64,
}

/// One muscle's path.
#[derive(Debug, Clone, serde::Serialize)]
pub struct MusclePathJson<'m> {
    pub name: &'m str,
    pub length_mm: f64,
    pub wraps: Vec<WrapJson<'m>>,
}

/// Where a path runs over a wrap surface.
#[derive(Debug, Clone, serde::Serialize)]
pub struct WrapJson<'m> {
    pub surface: &'m str,
    pub start_mm: [f64; 3],
    pub end_mm: [f64; 3],
    pub length_mm: f64,
}

fn body_names<'m>(model: &'m Model, s: &crate::core::model::Step) -> Vec<&'m str> {
    s.bodies
        .iter()
        .map(|b| model.bodies[*b].name.as_str())
        .collect()
}

/// The solution as the JSON document of docs/json.md, capacities at the
/// default maximum stress.
pub fn to_json<'m>(model: &'m Model, sol: &Solution) -> SolutionJson<'m> {
    to_json_with_stress(model, sol, Stress::default())
}

/// As [`to_json`], capacities at `stress`.
pub fn to_json_with_stress<'m>(
    model: &'m Model,
    sol: &Solution,
    stress: Stress,
) -> SolutionJson<'m> {
    let pose = sol.kin.pose;
    let steps = steps_json(model, sol);
    let forces = forces_json(model, sol);
    let bodies = bodies_json(model, sol);
    SolutionJson {
        schema: JSON_SCHEMA,
        model: &model.name,
        status: if sol.is_ok() { "ok" } else { "infeasible" },
        message: status_message(model, sol),
        pose: PoseJson {
            beta_deg: round_deg(pose.deg(Angle::Beta)),
            alpha_deg: round_deg(pose.deg(Angle::Alpha)),
            gamma_deg: round_deg(pose.deg(Angle::Gamma)),
        },
        validity: validity_json(model, sol),
        loads: LoadsJson {
            head_weight_n: sol.loads.head_weight_n,
            acceleration_g: sol.loads.acceleration_g.to_array(),
            helmet: sol.loads.helmet.map(|h| HelmetJson {
                mass_kg: h.mass_kg,
                com_head_mm: h.com_head_mm.to_array(),
            }),
            segment_weights: sol.loads.segment_weights,
        },
        joint_coordinates: model
            .couplings
            .iter()
            .zip(&sol.kin.coordinates)
            .map(|(c, v)| CoordinateJson {
                name: &c.name,
                label: &c.label,
                value: *v,
                unit: c.unit.name(),
            })
            .collect(),
        head_net_rotation_deg: model
            .points
            .get(model.head_load_point.index())
            .map(|p| sol.kin.net_rotation_rad(p.body).to_degrees())
            .unwrap_or(0.0),
        steps,
        forces,
        bodies,
        points: model
            .points
            .iter()
            .zip(&sol.kin.points_mm)
            .map(|(p, x)| (p.name.as_str(), x.to_array()))
            .collect(),
        paths: sol.options.paths.name(),
        muscle_paths: muscle_paths_json(model, sol),
        criterion: sol.criterion.name(),
        muscle_stress_n_per_cm2: stress.n_per_cm2(),
        muscle_curve: sol.options.force_length.name(),
        bounded: sol.options.bounded,
        capacity: capacity_json(model, sol, stress),
    }
}

fn steps_json<'m>(model: &'m Model, sol: &Solution) -> Vec<StepJson<'m>> {
    let failed = match sol.status {
        Status::Ok => usize::MAX,
        Status::Infeasible { step } => step.index(),
    };
    model
        .steps
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let r = sol.steps[i];
            StepJson {
                name: &s.name,
                label: &s.label,
                bodies: body_names(model, s),
                reaction: &s.reaction.name,
                status: if r.is_some() {
                    "ok"
                } else if i == failed {
                    "infeasible"
                } else {
                    "not_solved"
                },
                chosen: r.map(|r| r.chosen.iter().map(|u| model.unknown_name(*u)).collect()),
                feasible_subsets: r.map(|r| r.feasible_subsets),
                subsets_tried: s.subsets.len(),
                joint_load: s.reaction.frame.as_ref().map(|_| {
                    sol.joint_load(model, i).map(|j| JointLoadJson {
                        compression_n: j.compression_n,
                        shear_ap_n: j.shear_ap_n,
                        shear_lateral_n: j.shear_lateral_n,
                        normal: j.normal.to_array(),
                        anterior: j.anterior.to_array(),
                    })
                }),
            }
        })
        .collect()
}

fn forces_json<'m>(model: &'m Model, sol: &Solution) -> Vec<ForceSummaryJson<'m>> {
    let solved = |u: Unknown| sol.solved(model, u);
    let mut forces: Vec<ForceSummaryJson> = Vec::new();
    for (i, m) in model.muscles.iter().enumerate() {
        forces.push(ForceSummaryJson {
            name: &m.name,
            kind: ForceKind::Muscle,
            value_n: solved(Unknown::Muscle(MuscleId(i))).then_some(sol.muscle_n[i]),
        });
    }
    for (i, c) in model.ligaments.iter().enumerate() {
        forces.push(ForceSummaryJson {
            name: &c.name,
            kind: ForceKind::Contact,
            value_n: solved(Unknown::Ligament(i)).then_some(sol.ligament_n[i]),
        });
    }
    for (i, s) in model.steps.iter().enumerate() {
        forces.push(ForceSummaryJson {
            name: &s.reaction.name,
            kind: ForceKind::Reaction,
            value_n: sol.steps[i].map(|r| r.reaction_n.length()),
        });
    }
    forces
}

fn bodies_json<'m>(model: &'m Model, sol: &Solution) -> Vec<BodyJson<'m>> {
    model
        .steps
        .iter()
        .enumerate()
        .filter(|(i, _)| sol.steps[*i].is_some())
        .map(|(i, s)| {
            let (rf, rm) = sol.residual(model, i);
            BodyJson {
                name: &s.name,
                label: &s.label,
                bodies: body_names(model, s),
                forces: sol
                    .forces_on_step(model, i)
                    .into_iter()
                    .map(|f| ForceJson {
                        name: f.name,
                        kind: f.kind,
                        vector_n: no_negative_zero(f.vector_n.to_array()),
                        point_mm: no_negative_zero(f.point_mm.to_array()),
                        magnitude_n: f.vector_n.length(),
                        value_n: f.value_n,
                    })
                    .collect(),
                residual_force_n: rf.to_array(),
                residual_moment_nmm: rm.to_array(),
            }
        })
        .collect()
}

fn muscle_paths_json<'m>(model: &'m Model, sol: &Solution) -> Vec<MusclePathJson<'m>> {
    model
        .muscles
        .iter()
        .zip(&sol.paths)
        .map(|(m, p)| MusclePathJson {
            name: &m.name,
            length_mm: p.length_mm,
            wraps: p
                .wraps
                .iter()
                .map(|w| WrapJson {
                    surface: &model.surfaces[w.surface].name,
                    start_mm: w.start_world_mm.to_array(),
                    end_mm: w.end_world_mm.to_array(),
                    length_mm: w.arc.length_mm,
                })
                .collect(),
        })
        .collect()
}

fn capacity_json<'m>(model: &'m Model, sol: &Solution, stress: Stress) -> Vec<CapacityJson<'m>> {
    model
        .muscles
        .iter()
        .enumerate()
        .zip(capacities(
            model,
            sol,
            neutral_lengths_mm(model, sol.options.paths),
            stress,
        ))
        .filter_map(|((i, m), c)| {
            let c = c?;
            Some(CapacityJson {
                name: &m.name,
                pcsa_cm2: m.pcsa_cm2?,
                isometric_n: c.isometric_n,
                length_norm: c.length_norm,
                force_length: c.force_length,
                passive: c.passive,
                capacity_n: c.capacity_n,
                used_fraction: sol
                    .solved(model, Unknown::Muscle(MuscleId(i)))
                    .then(|| c.used(sol.muscle_n[i].max(0.0))),
            })
        })
        .collect()
}

/// −0.0 → 0.0 (a zero muscle along a negative direction), so the JSON reads plainly.
fn no_negative_zero(v: [f64; 3]) -> [f64; 3] {
    v.map(|x| x + 0.0)
}
