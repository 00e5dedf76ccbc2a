//! The forces of the file: `[loads]`, `[[muscle]]`, `[[contact]]` (FT),
//! `[[segment]]` masses, and the default solve options.

use std::collections::HashMap;

use glam::DVec3;
use toml::Spanned;

use super::{unit_or, Checker, Names, Span};
use crate::core::error::ModelError;
use crate::core::model::file::{RawContact, RawLoads, RawMass, RawModel, RawMuscle, RawPart};
use crate::core::model::{
    Body, BodyId, Ligament, Muscle, MusclePart, Point, PointId, SegmentMass, Side,
    MAX_SEGMENT_MASS_KG,
};
use crate::core::options::{Criterion, PathMode, SolveOptions};

/// The checked `[loads]`.
pub(super) struct HeadLoads {
    pub(super) head_weight_n: f64,
    pub(super) point: PointId,
    pub(super) acceleration_g: DVec3,
}

impl Checker<'_> {
    /// The head weight (finite, ≥ 0), its point (on a moving body) and the
    /// acceleration (finite).
    pub(super) fn loads(
        &self,
        raw: &RawLoads,
        names: &Names,
        points: &[Point],
    ) -> Result<HeadLoads, ModelError> {
        let lw = &raw.head_weight_n;
        self.finite(&lw.span(), "head_weight_n", &[lw.get_ref().value])?;
        if lw.get_ref().value < 0.0 {
            return Err(self.err(&lw.span(), "head_weight_n must not be negative"));
        }
        let lp = &raw.head_load_point;
        let point = self.point(names, &lp.span(), &lp.get_ref().point, "head_load_point")?;
        if points[point].body == BodyId::GROUND {
            return Err(self.err(
                &lp.span(),
                "head_load_point must be on a moving body, not the ground",
            ));
        }
        let la = &raw.acceleration_g;
        self.finite(&la.span(), "acceleration_g", &la.get_ref().value)?;

        Ok(HeadLoads {
            head_weight_n: lw.get_ref().value,
            point,
            acceleration_g: DVec3::from_array(la.get_ref().value),
        })
    }

    /// Every muscle: a unique name (in `seen`), two points on two bodies, a
    /// side, an optional positive cross-section.
    pub(super) fn muscles(
        &self,
        raw: &[Spanned<RawMuscle>],
        names: &Names,
        points: &[Point],
        bodies: &[Body],
        seen: &mut HashMap<String, Span>,
    ) -> Result<Vec<Muscle>, ModelError> {
        let mut muscles = Vec::with_capacity(raw.len());
        for m in raw {
            let span = m.span();
            let m = m.get_ref();
            let ctx = format!("muscle '{}'", m.name);
            if seen.insert(m.name.clone(), span.clone()).is_some() {
                return Err(self.err(&span, format!("the name '{}' is used twice", m.name)));
            }
            let a = self.point(names, &span, &m.points[0], &ctx)?;
            let b = self.point(names, &span, &m.points[1], &ctx)?;
            if points[a].body == points[b].body {
                return Err(self.err(
                    &span,
                    format!(
                        "{ctx}: both points are on body '{}'; a muscle must span two bodies",
                        bodies[points[a].body].name
                    ),
                ));
            }
            let side = match m.side.as_str() {
                "left" => Side::Left,
                "right" => Side::Right,
                "middle" => Side::Middle,
                s => {
                    return Err(self.err(
                        &span,
                        format!("{ctx}: side '{s}' must be left, right or middle"),
                    ))
                }
            };
            muscles.push(Muscle {
                name: m.name.clone(),
                label: m.label.clone(),
                points: [a, b],
                side,
                source: m.source.clone(),
                pcsa_cm2: match &m.pcsa {
                    None => None,
                    Some(pc) if pc.cm2.is_finite() && pc.cm2 > 0.0 => Some(pc.cm2),
                    Some(pc) => {
                        return Err(self.err(
                            &span,
                            format!("{ctx}: pcsa.cm2 must be a positive finite cross-section in cm² (got {})", pc.cm2),
                        ))
                    }
                },
                wraps: Vec::new(),
                represents: match &m.pcsa {
                    Some(pc) => self.parts(&pc.represents, Some(pc.cm2), &span, &ctx)?,
                    None => Vec::new(),
                },
            });
        }

        Ok(muscles)
    }

    /// The real muscles a line stands for (their cross-sections summing to
    /// the line's, to 0.015 cm² of rounding), or those no line stands for
    /// (`total` `None`; each with a reason).
    pub(super) fn parts(
        &self,
        raw: &[RawPart],
        total: Option<f64>,
        span: &Span,
        ctx: &str,
    ) -> Result<Vec<MusclePart>, ModelError> {
        let mut out = Vec::with_capacity(raw.len());
        for p in raw {
            if !(p.cm2.is_finite() && p.cm2 > 0.0) {
                return Err(self.err(
                    span,
                    format!(
                        "{ctx}: '{}' needs a positive cross-section (got {})",
                        p.muscle, p.cm2
                    ),
                ));
            }
            if total.is_none() && p.reason.as_deref().is_none_or(str::is_empty) {
                return Err(self.err(
                    span,
                    format!("{ctx}: '{}' is not represented: give the reason", p.muscle),
                ));
            }
            out.push(MusclePart {
                muscle: p.muscle.clone(),
                b3: p.b3.clone(),
                cm2: p.cm2,
                reason: p.reason.clone(),
            });
        }
        if let Some(t) = total.filter(|_| !out.is_empty()) {
            let sum: f64 = out.iter().map(|p| p.cm2).sum();
            if (sum - t).abs() > 0.015 {
                return Err(self.err(span, format!("{ctx}: the muscles it represents sum to {sum:.2} cm², not its pcsa {t:.2} cm²")));
            }
        }
        Ok(out)
    }

    /// `[[unrepresented]]`: the real muscles no line stands for.
    pub(super) fn unrepresented(
        &self,
        raw: &[Spanned<RawPart>],
    ) -> Result<Vec<MusclePart>, ModelError> {
        let mut out = Vec::with_capacity(raw.len());
        for r in raw {
            out.extend(self.parts(
                std::slice::from_ref(r.get_ref()),
                None,
                &r.span(),
                "[[unrepresented]]",
            )?);
        }
        Ok(out)
    }

    /// Every contact force (FT): a unique name, its bodies, a direction
    /// `along × axis` that is defined.
    pub(super) fn ligaments(
        &self,
        raw: &[Spanned<RawContact>],
        names: &Names,
        points: &[Point],
        seen: &mut HashMap<String, Span>,
    ) -> Result<Vec<Ligament>, ModelError> {
        let mut ligaments = Vec::with_capacity(raw.len());
        for c in raw {
            let span = c.span();
            let c = c.get_ref();
            let ctx = format!("contact '{}'", c.name);
            if seen.insert(c.name.clone(), span.clone()).is_some() {
                return Err(self.err(&span, format!("the name '{}' is used twice", c.name)));
            }
            let b = self.body(names, &span, &c.body, &ctx)?;
            let o = self.body(names, &span, &c.other, &ctx)?;
            if b == o || b == BodyId::GROUND {
                return Err(self.err(
                    &span,
                    format!("{ctx}: body and other must be two bodies, body not the ground"),
                ));
            }
            let along = [
                self.point(names, &span, &c.direction_cross.along[0], &ctx)?,
                self.point(names, &span, &c.direction_cross.along[1], &ctx)?,
            ];
            self.finite(&span, &format!("{ctx}: axis"), &c.direction_cross.axis)?;
            let axis = unit_or(DVec3::from_array(c.direction_cross.axis), || {
                self.err(&span, format!("{ctx}: axis has zero length"))
            })?;
            let axis_body = self.body(names, &span, &c.direction_cross.axis_body, &ctx)?;
            let d = points[along[1]].neutral_mm - points[along[0]].neutral_mm;
            if d.cross(axis).length() < 1e-9 * d.length().max(1.0) {
                return Err(self.err(
                    &span,
                    format!("{ctx}: 'along' is parallel to 'axis', so the direction is undefined"),
                ));
            }
            if points[along[0]].body != points[along[1]].body {
                return Err(self.err(
                    &span,
                    format!("{ctx}: the two 'along' points must be on one body"),
                ));
            }
            ligaments.push(Ligament {
                name: c.name.clone(),
                label: c.label.clone(),
                point: self.point(names, &span, &c.point, &ctx)?,
                body: b,
                other: o,
                along,
                axis,
                axis_body,
                source: c.source.clone(),
            });
        }

        Ok(ligaments)
    }

    /// The file's default solve options: `paths` and `criterion`, paper if
    /// not given.
    pub(super) fn defaults(&self, raw: &RawModel) -> Result<SolveOptions, ModelError> {
        let paths = match &raw.paths {
            None => PathMode::Paper,
            Some(sp) => PathMode::parse(sp.get_ref()).ok_or_else(|| {
                self.err(
                    &sp.span(),
                    format!("paths = '{}' must be 'paper' or 'wrapped'", sp.get_ref()),
                )
            })?,
        };

        let criterion = match &raw.criterion {
            None => Criterion::Paper,
            Some(sp) => Criterion::parse(sp.get_ref()).ok_or_else(|| {
                self.err(
                    &sp.span(),
                    format!(
                        "criterion = '{}' must be one of {}",
                        sp.get_ref(),
                        Criterion::ALL.map(|c| c.name()).join(", ")
                    ),
                )
            })?,
        };
        Ok(SolveOptions {
            paths,
            criterion,
            ..SolveOptions::default()
        })
    }

    /// The masses of the segments below the head (001 Table 4.1): on a body
    /// some step solves, 0 … 10 kg.
    pub(super) fn segments(
        &self,
        raw: &[Spanned<RawMass>],
        names: &Names,
        step_of_body: &[Option<usize>],
    ) -> Result<Vec<SegmentMass>, ModelError> {
        let mut segments = Vec::new();
        for sp in raw {
            let span = sp.span();
            let m = sp.get_ref();
            let Some(&body) = names.bodies.get(m.body.as_str()) else {
                return Err(self.err(
                    &span,
                    format!("segment '{}': unknown body '{}'", m.name, m.body),
                ));
            };
            self.finite(&span, &format!("segment '{}'", m.name), &[m.mass_kg])?;
            self.finite(&span, &format!("segment '{}' com_mm", m.name), &m.com_mm)?;
            if !(0.0..=MAX_SEGMENT_MASS_KG).contains(&m.mass_kg) {
                return Err(self.err(
                    &span,
                    format!(
                        "segment '{}': mass_kg = {} must be 0 … {MAX_SEGMENT_MASS_KG} kg",
                        m.name, m.mass_kg
                    ),
                ));
            }
            if step_of_body[body].is_none() {
                return Err(self.err(
                    &span,
                    format!(
                        "segment '{}' is on body '{}', which no step solves",
                        m.name, m.body
                    ),
                ));
            }
            segments.push(SegmentMass {
                name: m.name.clone(),
                body,
                mass_kg: m.mass_kg,
                com_mm: DVec3::from_array(m.com_mm),
                source: m.source.clone(),
            });
        }

        Ok(segments)
    }
}
