//! `[[surface]]`: the wrap surfaces, each fixed in a body, and the
//! muscles that may wrap over them.

use glam::{DAffine3, DVec3};

use super::{unit_or, Checker, Span};
use crate::core::error::ModelError;
use crate::core::model::file::{RawModel, RawSurface};
use crate::core::model::{
    Body, BodyId, Muscle, MuscleId, Point, Step, Surface, SurfaceId, Unknown, WrapRef,
};
use crate::core::wrap::geometry::Shape;

impl Checker<'_> {
    /// Reads the `[[surface]]` tables and attaches them to their muscles.
    pub(super) fn surfaces(
        &self,
        raw: &RawModel,
        bodies: &[Body],
        points: &[Point],
        muscles: &mut [Muscle],
        steps: &[Step],
        step_of_body: &[Option<usize>],
    ) -> Result<Vec<Surface>, ModelError> {
        let mut out: Vec<Surface> = Vec::with_capacity(raw.surface.len());
        for sp in &raw.surface {
            let span = sp.span();
            let s = sp.get_ref();
            let ctx = format!("surface '{}'", s.name);
            if s.name.is_empty() {
                return Err(self.err(&span, "a surface needs a non-empty name"));
            }
            if out.iter().any(|o| o.name == s.name) {
                return Err(self.err(&span, format!("surface '{}' is defined twice", s.name)));
            }
            let Some(body) = bodies.iter().position(|b| b.name == s.body).map(BodyId) else {
                return Err(self.err(&span, format!("{ctx}: unknown body '{}'", s.body)));
            };
            let shape = self.shape(s, &span, &ctx)?;
            let body_from_surface = self.frame(s, &span, &ctx)?;
            let placed = Placed {
                index: out.len(),
                body,
                shape,
                body_from_surface,
            };
            let ids = self.attach(
                s,
                &placed,
                points,
                muscles,
                steps,
                step_of_body,
                &span,
                &ctx,
            )?;
            out.push(Surface {
                name: s.name.clone(),
                label: s.label.clone(),
                body,
                shape,
                body_from_surface,
                muscles: ids,
                source: s.source.clone(),
            });
        }
        Ok(out)
    }

    /// The shape and its sizes (positive, finite; none that it has not).
    fn shape(&self, s: &RawSurface, span: &Span, ctx: &str) -> Result<Shape, ModelError> {
        let span = span.clone();
        let positive = |what: &str, v: Option<f64>| -> Result<f64, ModelError> {
            match v {
                Some(x) if x.is_finite() && x > 0.0 => Ok(x),
                Some(x) => Err(self.err(
                    &span,
                    format!("{ctx}: {what} must be a positive finite number of mm (got {x})"),
                )),
                None => Err(self.err(&span, format!("{ctx}: a {} needs {what}", s.shape))),
            }
        };
        let unused = |what: &str, present: bool| -> Result<(), ModelError> {
            if present {
                Err(self.err(&span, format!("{ctx}: a {} has no {what}", s.shape)))
            } else {
                Ok(())
            }
        };
        let shape = match s.shape.as_str() {
            "sphere" => {
                unused("half_length_mm", s.half_length_mm.is_some())?;
                unused("radii_mm", s.radii_mm.is_some())?;
                Shape::Sphere {
                    radius_mm: positive("radius_mm", s.radius_mm)?,
                }
            }
            "cylinder" => {
                unused("radii_mm", s.radii_mm.is_some())?;
                Shape::Cylinder {
                    radius_mm: positive("radius_mm", s.radius_mm)?,
                    half_length_mm: positive("half_length_mm", s.half_length_mm)?,
                }
            }
            "ellipsoid" => {
                unused("radius_mm", s.radius_mm.is_some())?;
                unused("half_length_mm", s.half_length_mm.is_some())?;
                let r = s.radii_mm.ok_or_else(|| {
                    self.err(
                        &span,
                        format!("{ctx}: an ellipsoid needs radii_mm = [a, b, c]"),
                    )
                })?;
                for x in r {
                    positive("each of radii_mm", Some(x))?;
                }
                Shape::Ellipsoid {
                    radii_mm: DVec3::from_array(r),
                }
            }
            other => {
                return Err(self.err(
                    &span,
                    format!("{ctx}: shape '{other}' must be sphere, cylinder or ellipsoid"),
                ))
            }
        };
        Ok(shape)
    }

    /// The surface's frame in its body: centre, axis (its z) and x_axis.
    fn frame(&self, s: &RawSurface, span: &Span, ctx: &str) -> Result<DAffine3, ModelError> {
        let span = span.clone();
        self.finite(&span, &format!("{ctx}: centre_mm"), &s.centre_mm)?;
        self.finite(&span, &format!("{ctx}: axis"), &s.axis)?;
        let z = unit_or(DVec3::from_array(s.axis), || {
            self.err(&span, format!("{ctx}: axis has zero length"))
        })?;
        let x_hint = match s.x_axis {
            Some(x) => {
                self.finite(&span, &format!("{ctx}: x_axis"), &x)?;
                DVec3::from_array(x)
            }
            None => z.any_orthonormal_vector(),
        };
        let x = unit_or(x_hint - z * x_hint.dot(z), || {
            self.err(&span, format!("{ctx}: x_axis is parallel to axis"))
        })?;
        let y = z.cross(x);
        let body_from_surface = glam::DAffine3::from_cols(x, y, z, DVec3::from_array(s.centre_mm));
        Ok(body_from_surface)
    }

    /// Attaches the surface to each muscle it names: the muscle's force on
    /// the surface's body must be known when that body is solved, and
    /// neither of its points may lie inside the surface in neutral.
    #[allow(clippy::too_many_arguments)]
    fn attach(
        &self,
        s: &RawSurface,
        placed: &Placed,
        points: &[Point],
        muscles: &mut [Muscle],
        steps: &[Step],
        step_of_body: &[Option<usize>],
        span: &Span,
        ctx: &str,
    ) -> Result<Vec<MuscleId>, ModelError> {
        let span = span.clone();
        let Placed {
            index,
            body,
            shape,
            body_from_surface,
        } = *placed;
        let surface_from_body = body_from_surface.inverse();
        let mut ids = Vec::new();
        for mname in &s.muscles {
            let Some(mi) = muscles.iter().position(|m| &m.name == mname) else {
                return Err(self.err(&span, format!("{ctx}: unknown muscle '{mname}'")));
            };
            if ids.contains(&MuscleId(mi)) {
                return Err(self.err(&span, format!("{ctx}: muscle '{mname}' is listed twice")));
            }
            // The force on the surface's body must be known when that
            // body is solved: it is the ground or solved in the
            // muscle's step or later.
            let owner = steps
                .iter()
                .position(|st| st.unknowns.contains(&Unknown::Muscle(MuscleId(mi))));
            let ok = body == BodyId::GROUND
                || matches!((owner, step_of_body[body]), (Some(o), Some(b)) if b >= o);
            if !ok {
                return Err(self.err(
                    &span,
                    format!("{ctx}: is on body '{}', which is solved before muscle '{mname}'; a wrap surface must be on the ground or on a body solved in the muscle's step or later", s.body),
                ));
            }
            let ends = muscles[mi].points.map(|p| points[p].neutral_mm);
            for (k, e) in ends.iter().enumerate() {
                let l = surface_from_body.transform_point3(*e);
                if shape.level(l) < 0.0 && l.z.abs() < shape.half_length_mm() {
                    return Err(self.err(
                        &span,
                        format!(
                            "{ctx}: point '{}' of muscle '{mname}' lies inside the surface in the neutral pose; make the surface smaller or move it",
                            points[muscles[mi].points[k]].name
                        ),
                    ));
                }
            }
            let mid = surface_from_body.transform_point3((ends[0] + ends[1]) * 0.5);
            let side = mid.try_normalize().unwrap_or(DVec3::X);
            muscles[mi].wraps.push(WrapRef {
                surface: SurfaceId(index),
                side,
            });
            ids.push(MuscleId(mi));
        }
        Ok(ids)
    }
}

/// A surface being attached: its index, body, shape and frame.
struct Placed {
    index: usize,
    body: BodyId,
    shape: Shape,
    body_from_surface: DAffine3,
}
