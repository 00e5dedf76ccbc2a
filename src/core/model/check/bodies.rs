//! `[[body]]` names and parents, and `[[points]]`.

use std::collections::HashMap;

use glam::DVec3;
use toml::Spanned;

use super::Checker;
use crate::core::error::ModelError;
use crate::core::model::file::{RawBody, RawPoint};
use crate::core::model::{BodyId, Point, PointId};

impl Checker<'_> {
    /// Body names, each defined once, the first the ground and every other
    /// with a parent defined before it. (Joints need points and couplings
    /// first: see `joints`.)
    pub(super) fn body_names<'r>(
        &self,
        raw: &'r [Spanned<RawBody>],
    ) -> Result<HashMap<&'r str, BodyId>, ModelError> {
        let mut body_ids: HashMap<&str, BodyId> = HashMap::new();
        for (i, b) in raw.iter().enumerate() {
            let span = b.span();
            let b = b.get_ref();
            if b.name.is_empty() {
                return Err(self.err(&span, "a body needs a non-empty name"));
            }
            if body_ids.insert(b.name.as_str(), BodyId(i)).is_some() {
                return Err(self.err(&span, format!("body '{}' is defined twice", b.name)));
            }
            match (&b.parent, i) {
                (None, 0) => {
                    if !b.joint.is_empty() {
                        return Err(self.err(&span, format!("the ground body '{}' cannot have a joint", b.name)));
                    }
                }
                (None, _) => {
                    return Err(self.err(
                        &span,
                        format!(
                            "body '{}' has no parent; only the first body (the fixed ground) may have none",
                            b.name
                        ),
                    ))
                }
                (Some(_), 0) => {
                    return Err(self.err(&span, "the first body is the fixed ground and must have no parent"))
                }
                (Some(p), _) => {
                    if !body_ids.contains_key(p.as_str()) || p == &b.name {
                        return Err(self.err(
                            &span,
                            format!(
                                "body '{}': parent '{}' must be a body defined before it",
                                b.name, p
                            ),
                        ));
                    }
                }
            }
        }
        if raw.is_empty() {
            return Err(self.err(&(0..0), "the model has no [[body]]"));
        }

        Ok(body_ids)
    }

    /// Every point on a known body, finite, within 10 m, named once.
    #[allow(clippy::type_complexity)]
    pub(super) fn points<'r>(
        &self,
        raw: &'r [Spanned<RawPoint>],
        body_ids: &HashMap<&str, BodyId>,
    ) -> Result<(Vec<Point>, HashMap<&'r str, PointId>), ModelError> {
        let mut point_ids: HashMap<&str, PointId> = HashMap::new();
        let mut points = Vec::with_capacity(raw.len());
        for p in raw {
            let span = p.span();
            let p = p.get_ref();
            if p.name.is_empty() {
                return Err(self.err(&span, "a point needs a non-empty name"));
            }
            let Some(&body) = body_ids.get(p.body.as_str()) else {
                return Err(self.err(
                    &span,
                    format!("point '{}' is on unknown body '{}'", p.name, p.body),
                ));
            };
            self.finite(
                &span,
                &format!("coordinates of point '{}'", p.name),
                &p.xyz_mm,
            )?;
            if p.xyz_mm.iter().any(|v| v.abs() > 10_000.0) {
                return Err(self.err(
                    &span,
                    format!(
                        "point '{}' lies more than 10 m from the origin: coordinates are in mm",
                        p.name
                    ),
                ));
            }
            if point_ids
                .insert(p.name.as_str(), PointId(points.len()))
                .is_some()
            {
                return Err(self.err(&span, format!("point '{}' is defined twice", p.name)));
            }
            points.push(Point {
                name: p.name.clone(),
                body,
                neutral_mm: DVec3::from_array(p.xyz_mm),
                label: p.label.clone(),
                source: p.source.clone(),
            });
        }
        Ok((points, point_ids))
    }
}
