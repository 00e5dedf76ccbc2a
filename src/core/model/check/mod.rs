//! Checking and resolving a model file: one function per section of the
//! file, in the order the sections depend on each other (ranges, bodies,
//! points, couplings, joints, loads, muscles, ligaments, steps, surfaces,
//! defaults, segments). Every error names the file, the line and what is
//! wrong; the first one found is returned.

mod bodies;
mod couplings;
mod forces;
mod joints;
mod ranges;
mod steps;
mod surfaces;

use std::collections::HashMap;

use glam::DVec3;

use super::file::RawModel;
use super::{BodyId, Model, PointId};
use crate::core::error::{line_col, ModelError};

/// Where in the file an item starts.
pub(crate) type Span = std::ops::Range<usize>;

/// Checks one model file's text.
pub(crate) struct Checker<'a> {
    pub(crate) text: &'a str,
    pub(crate) file: &'a str,
}

/// The names resolved so far: bodies and points by name.
pub(crate) struct Names<'r> {
    pub(crate) bodies: HashMap<&'r str, BodyId>,
    pub(crate) points: HashMap<&'r str, PointId>,
}

impl Checker<'_> {
    fn err(&self, span: &Span, message: impl Into<String>) -> ModelError {
        let (line, column) = line_col(self.text, span.start);
        ModelError {
            file: self.file.to_string(),
            line: Some(line),
            column: Some(column),
            message: message.into(),
        }
    }

    fn finite(&self, span: &Span, what: &str, values: &[f64]) -> Result<(), ModelError> {
        if values.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(self.err(
                span,
                format!("{what} must be finite numbers (found NaN or infinity)"),
            ))
        }
    }

    /// A point by name, or an error naming `context`.
    fn point(
        &self,
        names: &Names,
        span: &Span,
        name: &str,
        context: &str,
    ) -> Result<PointId, ModelError> {
        names
            .points
            .get(name)
            .copied()
            .ok_or_else(|| self.err(span, format!("{context}: unknown point '{name}'")))
    }

    /// A body by name, or an error naming `context`.
    fn body(
        &self,
        names: &Names,
        span: &Span,
        name: &str,
        context: &str,
    ) -> Result<BodyId, ModelError> {
        names
            .bodies
            .get(name)
            .copied()
            .ok_or_else(|| self.err(span, format!("{context}: unknown body '{name}'")))
    }

    /// Checks every section and builds the model.
    pub(crate) fn build(&self, raw: RawModel) -> Result<Model, ModelError> {
        if *raw.schema.get_ref() != 1 {
            return Err(self.err(
                &raw.schema.span(),
                format!(
                    "unsupported schema {} (this neckload reads schema 1)",
                    raw.schema.get_ref()
                ),
            ));
        }
        let ranges = self.ranges(&raw.ranges)?;
        let body_ids = self.body_names(&raw.body)?;
        let (points, point_ids) = self.points(&raw.points, &body_ids)?;
        let names = Names {
            bodies: body_ids,
            points: point_ids,
        };
        let (couplings, coupling_spans) = self.couplings(&raw.coupling, &ranges)?;
        let bodies = self.joints(&raw.body, &names, &points, &couplings, &coupling_spans)?;
        let loads = self.loads(&raw.loads, &names, &points)?;
        let mut seen = HashMap::new();
        let mut muscles = self.muscles(&raw.muscle, &names, &points, &bodies, &mut seen)?;
        let ligaments = self.ligaments(&raw.contact, &names, &points, &mut seen)?;
        let (mut steps, step_of_body) =
            self.steps(&raw.step, &names, &bodies, &muscles, &ligaments, &mut seen)?;
        self.joint_frames(&raw.step, &names, &points, &mut steps)?;
        self.owners(
            &raw.step,
            &points,
            &muscles,
            &ligaments,
            &steps,
            &step_of_body,
        )?;
        if step_of_body[points[loads.point].body].is_none() {
            return Err(self.err(
                &raw.loads.head_load_point.span(),
                "head_load_point is on a body that no step solves",
            ));
        }
        let surfaces =
            self.surfaces(&raw, &bodies, &points, &mut muscles, &steps, &step_of_body)?;
        let defaults = self.defaults(&raw)?;
        let segments = self.segments(&raw.segment, &names, &step_of_body)?;
        let unrepresented = self.unrepresented(&raw.unrepresented)?;
        Ok(Model {
            name: raw.name,
            source: raw.source,
            ranges,
            head_weight_n: loads.head_weight_n,
            head_load_point: loads.point,
            acceleration_g: loads.acceleration_g,
            bodies,
            points,
            muscles,
            ligaments,
            couplings,
            steps,
            surfaces,
            defaults,
            segments,
            unrepresented,
            constants: Default::default(),
        })
    }
}

/// The unit vector along `v`, or the error from `err` if `v` has no usable
/// length.
fn unit_or<E>(v: DVec3, err: impl FnOnce() -> E) -> Result<DVec3, E> {
    v.try_normalize().ok_or_else(err)
}
