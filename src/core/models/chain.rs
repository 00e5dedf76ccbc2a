//! Chain models (HYOID 1.2) behind the model interface: a request's loads
//! and coordinates, the solve (kinematics → statics → reactions) written
//! once, its reports and its sweep.

use super::{CoordinateInfo, ModelSolution, NeckModel, Request, RequestLoads, RequestOptions};
use crate::core::chain::criterion::ChainCriterion;
use crate::core::chain::kinematics::ChainKinematics;
use crate::core::chain::model::ChainModel;
use crate::core::chain::pose::HeadAngles;
use crate::core::chain::reactions::{joint_reactions, JointReaction};
use crate::core::chain::statics::{
    solve_chain_with, ChainHelmet, ChainLoads, ChainOptions, ChainSolution,
};
use crate::core::ids::Angle;
use crate::core::options::Criterion;
use crate::core::report::chain::{
    chain_csv_header, chain_csv_row, chain_json, chain_text, csv_joint_names,
};

/// A chain model under a registry name.
pub struct Chain {
    pub name: String,
    pub model: ChainModel,
    /// How β, α, γ split over the coordinates (computed once).
    split: Option<HeadAngles>,
}

impl Chain {
    pub fn new(name: impl Into<String>, model: ChainModel) -> Chain {
        let split = HeadAngles::new(&model);
        Chain {
            name: name.into(),
            model,
            split,
        }
    }
}

/// The chain criterion a request names: `min-stress2` and
/// `min-max-activation` as for the 1991 model; none given, Σ activation²
/// (OpenSim's).
pub fn chain_criterion(c: Option<Criterion>) -> Result<ChainCriterion, String> {
    match c {
        None => Ok(ChainCriterion::Activation2),
        Some(Criterion::MinStress2) => Ok(ChainCriterion::Stress2),
        Some(Criterion::MinMaxActivation) => Ok(ChainCriterion::MinMaxActivation),
        Some(other) => Err(format!(
            "--criterion {} is the 1991 model's body-by-body rule; HYOID takes min-stress2 or min-max-activation (leave it out for Σ activation², OpenSim's static optimisation)",
            other.name()
        )),
    }
}

/// The chain's options of a request: its criterion, the passive force and
/// the fibre force; `--paths` and the like refused.
pub fn chain_options(o: &RequestOptions) -> Result<ChainOptions, String> {
    if o.paths.is_some() || o.muscle_curve.is_some() || o.bounded {
        return Err("--paths, --muscle-curve and --bounded apply to the 1991 model; HYOID is solved as OpenSim's static optimisation does (straight paths through its via points, every activation within its bounds): leave them out".into());
    }
    Ok(ChainOptions {
        criterion: chain_criterion(o.criterion)?,
        passive_fibres: o.passive,
        fibre_force: o.fibre_force,
    })
}

/// The loads of a request that a chain model takes: the acceleration and a
/// helmet (its centre in the model frame at neutral, mm; the skull's centre
/// of mass if none is given).
pub fn chain_loads(model: &ChainModel, loads: &RequestLoads) -> Result<ChainLoads, String> {
    if loads.head_weight_n.is_some() || loads.segment_weights {
        return Err("HYOID's bodies carry their own masses: leave out --head-weight and --segment-weights (a helmet is --helmet-mass and --helmet-com)".into());
    }
    let helmet = match (loads.helmet_mass_kg, loads.helmet_com_mm) {
        (None, None) => None,
        (None, Some(_)) => return Err("--helmet-com needs --helmet-mass".into()),
        (Some(mass_kg), com) => Some(ChainHelmet {
            mass_kg,
            com_mm: match com {
                Some(c) => c,
                None => model
                    .head()
                    .map(|b| model.bodies[b].com_mm)
                    .ok_or("this model has no skull to carry a helmet")?,
            },
        }),
    };
    let l = ChainLoads {
        acceleration_g: loads.acceleration_g,
        helmet,
    };
    l.check()
        .map_err(|e| format!("{e}: give --gx, --gy, --gz, --helmet-mass within range"))?;
    Ok(l)
}

/// The coordinates of a request: β, α, γ split over the model's
/// coordinates (docs/model.md §HYOID posture), then each (name, degrees)
/// given.
pub fn chain_coordinates(model: &ChainModel, request: &Request) -> Result<Vec<f64>, String> {
    let split = HeadAngles::new(model).ok_or("the model has no body named skull")?;
    chain_coordinates_with(model, &split, request)
}

fn chain_coordinates_with(
    model: &ChainModel,
    split: &HeadAngles,
    request: &Request,
) -> Result<Vec<f64>, String> {
    let [b, a, g] = request.head_deg;
    let mut q = split.coordinates(b, a, g).map_err(|e| e.to_string())?;
    for (name, deg) in &request.coordinates_deg {
        let k = model.coordinate(name.trim()).ok_or_else(|| {
            format!(
                "--coordinate {name:?}: the model's coordinates are {}",
                model.coordinate_names()
            )
        })?;
        q[k] = deg.to_radians();
    }
    Ok(q)
}

/// A chain's solved posture with its joint reactions, or the coordinates
/// the muscles cannot hold (a sweep's "beyond-strength" row).
struct Solved<'m> {
    model: &'m ChainModel,
    head_deg: [f64; 3],
    q_rad: Vec<f64>,
    loads: ChainLoads,
    solved: Result<(ChainSolution, Vec<JointReaction>), String>,
}

impl ModelSolution for Solved<'_> {
    #[cfg(not(target_arch = "wasm32"))]
    fn numbers(&self) -> super::SolutionNumbers {
        use super::SolutionNumbers;
        use crate::core::chain::reactions::joint_load;
        match &self.solved {
            Ok((s, r)) => SolutionNumbers {
                muscle_force_n: s.force_n.clone(),
                muscle_capacity_n: s.full_force_n.clone(),
                joint_load_n: r
                    .iter()
                    .map(|j| {
                        let l = joint_load(self.model, &s.kinematics, j);
                        [l.compression_n, l.shear_ap_n, l.shear_lateral_n]
                    })
                    .collect(),
            },
            Err(_) => SolutionNumbers {
                muscle_force_n: vec![f64::NAN; self.model.muscles.len()],
                muscle_capacity_n: vec![f64::NAN; self.model.muscles.len()],
                joint_load_n: vec![[f64::NAN; 3]; csv_joint_names(self.model).len()],
            },
        }
    }
    /// A posture beyond the muscles is the document `status:
    /// "beyond-strength"` with the message (docs/json.md §Chain models).
    fn json(&self) -> Result<String, String> {
        let doc = match &self.solved {
            Ok((s, r)) => chain_json(self.model, s, r, &self.loads),
            Err(e) => serde_json::json!({
                "schema": crate::core::report::JSON_SCHEMA, "model": self.model.name,
                "kind": "chain", "status": "beyond-strength", "message": e,
            }),
        };
        serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())
    }
    fn text(&self) -> String {
        match &self.solved {
            Ok((s, r)) => chain_text(self.model, s, r),
            Err(e) => format!("{e}\n"),
        }
    }
    fn csv_row(&self) -> String {
        let solved = self.solved.as_ref().ok().map(|(s, r)| (s, r.as_slice()));
        let joints = csv_joint_names(self.model).len();
        let row = chain_csv_row(self.model, self.head_deg, &self.q_rad, solved, joints);
        row.trim_end_matches('\n').to_string()
    }
    fn is_ok(&self) -> bool {
        self.solved.is_ok()
    }
}

impl Chain {
    /// Solves one request, the failure of a posture beyond the muscles
    /// kept in the solution (bad input is the error).
    fn solved(&self, request: &Request) -> Result<Solved<'_>, String> {
        let options = chain_options(&request.options)?;
        let loads = chain_loads(&self.model, &request.loads)?;
        let split = self
            .split
            .as_ref()
            .ok_or("the model has no body named skull")?;
        let q_rad = chain_coordinates_with(&self.model, split, request)?;
        let kin = ChainKinematics::new(&self.model, &q_rad).map_err(|e| e.to_string())?;
        let solved = solve_chain_with(&self.model, kin, &loads, &options)
            .map(|s| {
                let r = joint_reactions(&self.model, &s, &loads);
                (s, r)
            })
            .map_err(|e| e.to_string());
        Ok(Solved {
            model: &self.model,
            head_deg: request.head_deg,
            q_rad,
            loads,
            solved,
        })
    }
}

impl NeckModel for Chain {
    fn name(&self) -> &str {
        &self.name
    }
    fn label(&self) -> String {
        self.model.name.clone()
    }
    fn head_range_deg(&self, angle: Angle) -> (f64, f64) {
        self.split
            .as_ref()
            .map(|s| s.ranges_deg[angle.index()])
            .unwrap_or((0.0, 0.0))
    }
    fn coordinates(&self) -> Vec<CoordinateInfo> {
        self.model
            .coordinates
            .iter()
            .map(|c| CoordinateInfo {
                name: c.name.clone(),
                label: c.label.clone(),
                min_deg: c.min_rad.to_degrees(),
                max_deg: c.max_rad.to_degrees(),
            })
            .collect()
    }
    /// A posture beyond the muscles is the error here (the CLI's `solve`
    /// answers it so); the sweep keeps it as a row.
    fn solve<'m>(&'m self, request: &Request) -> Result<Box<dyn ModelSolution + 'm>, String> {
        let s = self.solved(request)?;
        if let Err(e) = &s.solved {
            return Err(e.clone());
        }
        Ok(Box::new(s))
    }
    #[cfg(not(target_arch = "wasm32"))]
    fn force_names(&self) -> super::ForceNames {
        super::ForceNames {
            muscles: self.model.muscles.iter().map(|m| m.name.clone()).collect(),
            joints: csv_joint_names(&self.model),
        }
    }
    #[cfg(not(target_arch = "wasm32"))]
    fn solve_keeping<'m>(
        &'m self,
        request: &Request,
    ) -> Result<Box<dyn ModelSolution + 'm>, String> {
        Ok(Box::new(self.solved(request)?))
    }
    fn csv_header(&self) -> String {
        let header = chain_csv_header(&self.model, &csv_joint_names(&self.model));
        header.trim_end_matches('\n').to_string()
    }
    /// A pose beyond the muscles keeps its row (`beyond-strength`).
    fn sweep_row(&self, request: &Request) -> Result<(String, bool), String> {
        let s = self.solved(request)?;
        Ok((s.csv_row(), s.is_ok()))
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}
