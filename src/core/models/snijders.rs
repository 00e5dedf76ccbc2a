//! The 1991 model (Snijders et al. 1991) behind the model interface: its
//! own solve, report and sweep, unchanged, reached through [`NeckModel`].

use super::{
    CoordinateInfo, ModelSolution, NeckModel, Request, RequestLoads, RequestOptions, SweepTable,
};
use crate::core::chain::statics::FibreForce;
use crate::core::ids::Angle;
use crate::core::kinematics::Pose;
use crate::core::model::Model;
use crate::core::options::SolveOptions;
use crate::core::report;
use crate::core::statics::{Helmet, Loads, Solution};
use crate::core::sweep::{self, SweepSpec};
use crate::core::wrap::path::PathCache;

/// The 1991 model under a registry name.
pub struct Snijders1991 {
    pub name: String,
    pub model: Model,
}

/// The solve options of a request: the model file's defaults, then what
/// the request sets.
pub fn snijders_options(model: &Model, o: &RequestOptions) -> Result<SolveOptions, String> {
    if o.passive {
        return Err("--passive applies to HYOID (--model-name hyoid12); the 1991 model's passive force comes with its muscle curve: --muscle-curve 003".into());
    }
    if o.fibre_force != FibreForce::OpenSim {
        return Err("--fibre-force applies to HYOID (--model-name hyoid12): the 1991 model's muscles have no pennation".into());
    }
    let mut options = model.defaults;
    if let Some(p) = o.paths {
        options.paths = p;
    }
    if let Some(c) = o.criterion {
        options.criterion = c;
    }
    if let Some(c) = o.muscle_curve {
        options.force_length = c;
    }
    options.bounded |= o.bounded;
    Ok(options)
}

/// The 1991 model's loads of a request (the head weight its own where none
/// is given, a helmet at TC where no centre is given).
pub fn snijders_loads(model: &Model, l: &RequestLoads) -> Result<Loads, String> {
    let helmet = match (l.helmet_mass_kg, l.helmet_com_mm) {
        (None, None) => None,
        (None, Some(_)) => return Err("--helmet-com needs --helmet-mass".into()),
        (Some(m), c) => Some(Helmet {
            mass_kg: m,
            com_head_mm: c.unwrap_or(model.points[model.head_load_point].neutral_mm),
        }),
    };
    Ok(Loads {
        head_weight_n: l.head_weight_n.unwrap_or(model.head_weight_n),
        acceleration_g: l.acceleration_g,
        helmet,
        segment_weights: l.segment_weights,
    })
}

fn no_coordinates(request: &Request) -> Result<(), String> {
    if request.coordinates_deg.is_empty() {
        Ok(())
    } else {
        Err("--coordinate sets a chain model's coordinate: use it with --model-name hyoid12 (the 1991 model takes --beta, --alpha and --gamma)".into())
    }
}

/// The steps whose reaction has a joint frame (`joint_load`), in order.
#[cfg(not(target_arch = "wasm32"))]
fn framed_steps(model: &Model) -> impl Iterator<Item = usize> + '_ {
    (0..model.steps.len()).filter(|&i| model.steps[i].reaction.frame.is_some())
}

struct Solved<'m> {
    model: &'m Model,
    solution: Solution,
}

impl ModelSolution for Solved<'_> {
    #[cfg(not(target_arch = "wasm32"))]
    fn numbers(&self) -> super::SolutionNumbers {
        use crate::core::{ids::MuscleId, model::Unknown};
        let (model, sol) = (self.model, &self.solution);
        let muscle_force_n = (0..model.muscles.len())
            .map(|i| match sol.solved(model, Unknown::Muscle(MuscleId(i))) {
                true => sol.muscle_n[i],
                false => f64::NAN,
            })
            .collect();
        let joint_load_n = framed_steps(model)
            .map(|i| match sol.joint_load(model, i) {
                Some(j) => [j.compression_n, j.shear_ap_n, j.shear_lateral_n],
                None => [f64::NAN; 3],
            })
            .collect();
        let neutral = crate::core::capacity::neutral_lengths_mm(model, sol.options.paths);
        let muscle_capacity_n =
            crate::core::capacity::capacities(model, sol, neutral, sol.options.stress)
                .iter()
                .map(|c| c.map_or(f64::NAN, |c| c.capacity_n))
                .collect();
        super::SolutionNumbers {
            muscle_force_n,
            muscle_capacity_n,
            joint_load_n,
        }
    }
    #[cfg(not(target_arch = "wasm32"))]
    fn capacity_factor(&self) -> Option<f64> {
        crate::core::validity::assess(self.model, &self.solution)
            .ok()
            .and_then(|a| a.capacity_factor)
    }
    fn json(&self) -> Result<String, String> {
        serde_json::to_string_pretty(&report::to_json(self.model, &self.solution))
            .map_err(|e| e.to_string())
    }
    fn text(&self) -> String {
        report::to_text(self.model, &self.solution)
    }
    fn csv_row(&self) -> String {
        report::csv::csv_row(self.model, &self.solution)
    }
    fn is_ok(&self) -> bool {
        self.solution.is_ok()
    }
}

impl NeckModel for Snijders1991 {
    fn name(&self) -> &str {
        &self.name
    }
    fn label(&self) -> String {
        self.model.name.clone()
    }
    fn head_range_deg(&self, angle: Angle) -> (f64, f64) {
        let r = self.model.range(angle);
        (r.min_deg, r.max_deg)
    }
    fn coordinates(&self) -> Vec<CoordinateInfo> {
        Angle::ALL
            .iter()
            .map(|&a| {
                let (min_deg, max_deg) = self.head_range_deg(a);
                CoordinateInfo {
                    name: a.name().into(),
                    label: a.symbol().into(),
                    min_deg,
                    max_deg,
                }
            })
            .collect()
    }
    fn solve<'m>(&'m self, request: &Request) -> Result<Box<dyn ModelSolution + 'm>, String> {
        no_coordinates(request)?;
        let options = snijders_options(&self.model, &request.options)?;
        let loads = snijders_loads(&self.model, &request.loads)?;
        let [b, a, g] = request.head_deg;
        let solution = Solution::solve_with(
            &self.model,
            Pose::from_deg(b, a, g),
            loads,
            &options,
            &mut PathCache::default(),
        )
        .map_err(|e| e.to_string())?;
        Ok(Box::new(Solved {
            model: &self.model,
            solution,
        }))
    }
    #[cfg(not(target_arch = "wasm32"))]
    fn force_names(&self) -> super::ForceNames {
        let m = &self.model;
        super::ForceNames {
            muscles: m.muscles.iter().map(|x| x.name.clone()).collect(),
            joints: framed_steps(m)
                .map(|i| m.steps[i].reaction.name.clone())
                .collect(),
        }
    }
    fn csv_header(&self) -> String {
        report::csv::csv_header(&self.model)
    }
    /// The core's sweep (one path cache for the whole sweep; a pose beyond
    /// the muscles is an infeasible row).
    fn sweep(
        &self,
        request: &Request,
        angle: Angle,
        (from, to): (Option<f64>, Option<f64>),
        step_deg: f64,
    ) -> Result<SweepTable, String> {
        no_coordinates(request)?;
        let options = snijders_options(&self.model, &request.options)?;
        let loads = snijders_loads(&self.model, &request.loads)?;
        let (lo, hi) = self.head_range_deg(angle);
        let spec = SweepSpec {
            angle,
            from_deg: from.unwrap_or(lo),
            to_deg: to.unwrap_or(hi),
            step_deg,
        };
        let [b, a, g] = request.head_deg;
        let sols = sweep::run(&self.model, &options, Pose::from_deg(b, a, g), loads, spec)
            .map_err(|e| e.to_string())?;
        Ok(SweepTable {
            csv: report::csv::sweep_csv(&self.model, &sols),
            poses: sols.len(),
            failed: sols.iter().filter(|s| !s.is_ok()).count(),
            failed_means: "infeasible",
        })
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}
