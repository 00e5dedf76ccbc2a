//! The app's logic, apart from drawing: the pose a link or the JS API
//! sets, solving when an input changed, the capacities, the JSON.

use super::NeckloadApp;
use crate::core::capacity::{capacities, neutral_lengths_mm};
use crate::core::report;
use crate::core::wrap::path::PathCache;
use crate::core::{Angle, Loads, Solution};

impl NeckloadApp {
    /// Sets the pose (degrees), clamped to the model's ranges; non-finite
    /// values are ignored with a notice.
    pub fn set_pose_deg(&mut self, beta: f64, alpha: f64, gamma: f64) {
        let mut notes = Vec::new();
        for (a, v) in Angle::ALL.into_iter().zip([beta, alpha, gamma]) {
            if !v.is_finite() {
                notes.push(format!(
                    "{} = {v} is not a number: kept {:.1}°",
                    a.symbol(),
                    self.inputs.angles_deg[a.index()]
                ));
                continue;
            }
            let r = self.model.range(a);
            let c = v.clamp(r.min_deg, r.max_deg);
            if c != v {
                notes.push(format!(
                    "{} = {v}° is outside {}° … {}°: set to {c}°",
                    a.symbol(),
                    r.min_deg,
                    r.max_deg
                ));
            }
            self.inputs.angles_deg[a.index()] = c;
        }
        if !notes.is_empty() {
            self.notice = Some(notes.join("; "));
        }
    }

    /// Re-solves if the inputs changed since the last solve.
    pub fn update_solution(&mut self) {
        if self.solved_for == Some(self.inputs) {
            return;
        }
        self.solution = self.inputs.solve(&self.model, &mut self.path_cache);
        self.without_segments = self.inputs.segment_weights.then(|| {
            let loads = Loads {
                segment_weights: false,
                ..self.inputs.loads()
            };
            let options = &self.inputs.options;
            match Solution::solve_with(
                &self.model,
                self.inputs.pose(),
                loads,
                options,
                &mut PathCache::default(),
            ) {
                Ok(s) => s
                    .steps
                    .iter()
                    .map(|r| r.map(|r| r.reaction_n.length()))
                    .collect(),
                Err(_) => Vec::new(),
            }
        });
        self.update_capacity();
        self.solved_for = Some(self.inputs);
        self.solve_count += 1;
        self.view.mark_dirty();
    }

    pub(super) fn update_capacity(&mut self) {
        self.capacity = match &self.solution {
            Ok(s) => capacities(
                &self.model,
                s,
                neutral_lengths_mm(&self.model, s.options.paths),
                self.inputs.options.stress,
            ),
            Err(_) => Vec::new(),
        };
        self.validity = self
            .solution
            .as_ref()
            .ok()
            .and_then(|s| crate::core::validity::assess(&self.model, s).ok());
    }

    /// The current solution as the JSON of `neckload solve --json`.
    pub fn solution_json(&self) -> String {
        match &self.solution {
            Ok(s) => serde_json::to_string_pretty(&report::to_json_with_stress(&self.model, s, self.inputs.options.stress)).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}")),
            Err(e) => serde_json::json!({ "schema": report::JSON_SCHEMA, "status": "error", "message": e }).to_string(),
        }
    }
}
