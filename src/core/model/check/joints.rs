//! The joints of `[[body]]`: each elementary motion, driven by a coupled
//! coordinate.

use glam::DVec3;
use toml::Spanned;

use super::{unit_or, Checker, Names, Span};
use crate::core::coupling::{Coupling, CouplingUnit};
use crate::core::error::ModelError;
use crate::core::model::file::{RawAxis, RawBody, RawDir, RawMotion, RawTranslation};
use crate::core::model::{Body, Motion, MotionKind, Point};

impl Checker<'_> {
    /// Every body with its joint's motions resolved; every coupling drives
    /// at least one motion.
    pub(super) fn joints(
        &self,
        raw: &[Spanned<RawBody>],
        names: &Names,
        points: &[Point],
        couplings: &[Coupling],
        coupling_spans: &[Span],
    ) -> Result<Vec<Body>, ModelError> {
        let mut bodies = Vec::with_capacity(raw.len());
        let mut used_coordinate = vec![false; couplings.len()];
        for b in raw {
            let b = b.get_ref();
            let mut joint = Vec::with_capacity(b.joint.len());
            for m in &b.joint {
                joint.push(self.motion(
                    names,
                    points,
                    couplings,
                    &b.name,
                    m,
                    &mut used_coordinate,
                )?);
            }
            bodies.push(Body {
                name: b.name.clone(),
                label: b.label.clone(),
                parent: b
                    .parent
                    .as_ref()
                    .and_then(|p| names.bodies.get(p.as_str()).copied()),
                joint,
                source: b.source.clone(),
            });
        }
        if let Some(i) = used_coordinate.iter().position(|u| !u) {
            return Err(self.err(
                &coupling_spans[i],
                format!("coupling '{}' drives no joint motion", couplings[i].name),
            ));
        }
        Ok(bodies)
    }

    /// One motion of body `body`'s joint: a rotation (coordinate in deg) or
    /// a translation (in mm); marks its coordinate used.
    fn motion(
        &self,
        names: &Names,
        points: &[Point],
        couplings: &[Coupling],
        body: &str,
        m: &Spanned<RawMotion>,
        used: &mut [bool],
    ) -> Result<Motion, ModelError> {
        let span = m.span();
        let m = m.get_ref();
        let ctx = format!("body '{}', motion '{}'", body, m.coordinate);
        let Some(ci) = couplings.iter().position(|c| c.name == m.coordinate) else {
            return Err(self.err(
                &span,
                format!(
                    "{ctx}: no [[coupling]] defines coordinate '{}'",
                    m.coordinate
                ),
            ));
        };
        used[ci] = true;
        let unit = couplings[ci].unit;
        let kind = match (&m.rotation, &m.translation) {
            (Some(r), None) => self.rotation(names, points, unit, r, &span, &ctx)?,
            (None, Some(t)) => self.translation(names, points, unit, t, &span, &ctx)?,
            _ => {
                return Err(self.err(
                    &span,
                    format!("{ctx}: give exactly one of rotation or translation"),
                ))
            }
        };
        Ok(Motion {
            coordinate: ci,
            kind,
            source: m.source.clone(),
        })
    }

    /// A rotation about an axis through a point: the axis a direction, the
    /// way to a point, or the bisector of two of those.
    fn rotation(
        &self,
        names: &Names,
        points: &[Point],
        unit: CouplingUnit,
        r: &RawAxis,
        span: &Span,
        ctx: &str,
    ) -> Result<MotionKind, ModelError> {
        if unit != CouplingUnit::Degrees {
            return Err(self.err(span, format!("{ctx}: a rotation needs a coordinate in deg")));
        }
        let through = points[self.point(names, span, &r.through, ctx)?].neutral_mm;
        let at = Place {
            names,
            points,
            through,
            span,
            ctx,
        };
        let raw_axis = match (&r.direction, &r.toward, &r.bisector) {
            (Some(d), None, None) => self.direction(&at, &RawDir::Vector(*d))?,
            (None, Some(t), None) => self.direction(&at, &RawDir::Point(t.clone()))?,
            (None, None, Some([a, b])) => self.bisector(&at, a, b)?,
            _ => {
                let m = format!("{ctx}: give exactly one of direction, toward or bisector");
                return Err(self.err(span, m));
            }
        };
        let axis = unit_or(raw_axis, || {
            self.err(span, format!("{ctx}: the rotation axis has zero length"))
        })?;
        Ok(MotionKind::Rotation {
            through_mm: through,
            axis: if r.flip { -axis } else { axis },
        })
    }

    /// A direction: a vector as given, or the way from the axis point to a
    /// named point.
    fn direction(&self, at: &Place, d: &RawDir) -> Result<DVec3, ModelError> {
        match d {
            RawDir::Point(n) => {
                Ok(at.points[self.point(at.names, at.span, n, at.ctx)?].neutral_mm - at.through)
            }
            RawDir::Vector(v) => {
                self.finite(at.span, &format!("{}: direction", at.ctx), v)?;
                Ok(DVec3::from_array(*v))
            }
        }
    }

    /// The bisector of two directions (each made a unit vector first).
    fn bisector(&self, at: &Place, a: &RawDir, b: &RawDir) -> Result<DVec3, ModelError> {
        let unit = |d: &RawDir| {
            unit_or(self.direction(at, d)?, || {
                self.err(
                    at.span,
                    format!("{}: bisector direction has zero length", at.ctx),
                )
            })
        };
        Ok(unit(a)? + unit(b)?)
    }

    /// A translation from one point toward another.
    fn translation(
        &self,
        names: &Names,
        points: &[Point],
        unit: CouplingUnit,
        t: &RawTranslation,
        span: &Span,
        ctx: &str,
    ) -> Result<MotionKind, ModelError> {
        let span = span.clone();
        if unit != CouplingUnit::Millimetres {
            return Err(self.err(
                &span,
                format!("{ctx}: a translation needs a coordinate in mm"),
            ));
        }
        self.finite(&span, &format!("{ctx}: reference_mm"), &[t.reference_mm])?;
        if t.reference_mm.abs() > crate::core::coupling::MAX_ABS_MM {
            return Err(self.err(&span, format!("{ctx}: reference_mm is more than 10 m")));
        }
        let from = points[self.point(names, &span, &t.from, ctx)?].neutral_mm;
        let toward = points[self.point(names, &span, &t.toward, ctx)?].neutral_mm;
        let direction = unit_or(toward - from, || {
            self.err(
                &span,
                format!("{ctx}: translation from and toward are the same place"),
            )
        })?;
        Ok(MotionKind::Translation {
            direction,
            reference_mm: t.reference_mm,
        })
    }
}

/// Where a rotation's directions are read: the names, the points, the
/// axis point, and the place in the file for errors.
struct Place<'a> {
    names: &'a Names<'a>,
    points: &'a [Point],
    through: DVec3,
    span: &'a Span,
    ctx: &'a str,
}
