//! A model file read but not yet checked.

use super::check::Checker;
use super::file::RawModel;
use super::{Model, BUILTIN_MODEL_NAME, BUILTIN_MODEL_TOML};
use crate::core::error::{toml_error, ModelError};

/// A model file read but not yet checked: the base from which varied
/// models are built (the sensitivity analysis changes its numbers and builds
/// each variant with every check of [`Model::from_toml`]).
#[derive(Clone)]
pub struct ModelDraft {
    raw: RawModel,
    text: std::sync::Arc<str>,
    file: String,
}

impl ModelDraft {
    /// Parses `text` (TOML) without checking it.
    pub fn parse(text: &str, file_name: &str) -> Result<ModelDraft, ModelError> {
        let raw: RawModel = toml::from_str(text).map_err(|e| toml_error(text, file_name, &e))?;
        Ok(ModelDraft {
            raw,
            text: text.into(),
            file: file_name.to_string(),
        })
    }

    /// The built-in model's file.
    pub fn builtin() -> Result<ModelDraft, ModelError> {
        ModelDraft::parse(BUILTIN_MODEL_TOML, BUILTIN_MODEL_NAME)
    }

    /// Checks and builds the model.
    pub fn build(&self) -> Result<Model, ModelError> {
        Checker {
            text: &self.text,
            file: &self.file,
        }
        .build(self.raw.clone())
    }

    /// The names of the points, in file order.
    pub fn point_names(&self) -> Vec<String> {
        self.raw
            .points
            .iter()
            .map(|p| p.get_ref().name.clone())
            .collect()
    }

    /// A point's neutral coordinates (mm) as in the file.
    pub fn point_mm(&self, name: &str) -> Option<[f64; 3]> {
        self.raw
            .points
            .iter()
            .find(|p| p.get_ref().name == name)
            .map(|p| p.get_ref().xyz_mm)
    }

    /// Sets a point's neutral coordinates; false if there is no such point.
    pub fn set_point_mm(&mut self, name: &str, xyz_mm: [f64; 3]) -> bool {
        match self
            .raw
            .points
            .iter_mut()
            .find(|p| p.get_ref().name == name)
        {
            Some(p) => {
                p.get_mut().xyz_mm = xyz_mm;
                true
            }
            None => false,
        }
    }

    /// Turns everything the moving bodies carry — their points, wrap
    /// surfaces and segment centres of mass — by `angle_rad` about the
    /// y-axis through `pivot_mm`, in the sense that raises a point ventral
    /// of the pivot (x → z). The ground body's points stay. This is a
    /// change of the neutral posture at the joint at `pivot_mm`: the
    /// sensitivity study's "φ₀ (joint)".
    pub fn turn_moving_bodies(&mut self, pivot_mm: [f64; 3], angle_rad: f64) {
        let ground: Vec<String> = self
            .raw
            .body
            .iter()
            .filter(|b| b.get_ref().parent.is_none())
            .map(|b| b.get_ref().name.clone())
            .collect();
        let (s, c) = angle_rad.sin_cos();
        let turn = |v: [f64; 3], about: [f64; 3]| {
            let (dx, dz) = (v[0] - about[0], v[2] - about[2]);
            [about[0] + c * dx - s * dz, v[1], about[2] + s * dx + c * dz]
        };
        let moving = |body: &str| !ground.iter().any(|g| g == body);
        for p in self.raw.points.iter_mut().map(|p| p.get_mut()) {
            if moving(&p.body) {
                p.xyz_mm = turn(p.xyz_mm, pivot_mm);
            }
        }
        for sf in self.raw.surface.iter_mut().map(|x| x.get_mut()) {
            if moving(&sf.body) {
                sf.centre_mm = turn(sf.centre_mm, pivot_mm);
                sf.axis = turn(sf.axis, [0.0; 3]);
                sf.x_axis = sf.x_axis.map(|x| turn(x, [0.0; 3]));
            }
        }
        for m in self.raw.segment.iter_mut().map(|x| x.get_mut()) {
            if moving(&m.body) {
                m.com_mm = turn(m.com_mm, pivot_mm);
            }
        }
    }

    /// This draft without its wrap surfaces (for straight lines of action,
    /// where they are not used and need not be checked).
    pub fn without_surfaces(mut self) -> ModelDraft {
        self.raw.surface.clear();
        self
    }

    /// The head weight (N) as in the file.
    pub fn head_weight_n(&self) -> f64 {
        self.raw.loads.head_weight_n.get_ref().value
    }

    /// Sets the head weight (N).
    pub fn set_head_weight_n(&mut self, value: f64) {
        self.raw.loads.head_weight_n.get_mut().value = value;
    }
}
