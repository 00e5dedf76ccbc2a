//! `[[step]]`: the free bodies of the sequential statics (§2.2), their
//! reactions and unknowns, and which step solves each muscle and contact.

use std::collections::HashMap;

use toml::Spanned;

use super::{Checker, Names, Span};
use crate::core::error::ModelError;
use crate::core::ids::MuscleId;
use crate::core::model::file::{RawJointFrame, RawStep};
use crate::core::model::{
    Body, BodyId, JointFrame, JointNormal, Ligament, Muscle, Point, PointId, Reaction, Step,
    Unknown, MAX_UNKNOWNS_PER_STEP, UNKNOWNS_PER_STEP,
};

impl Checker<'_> {
    /// Every step: its bodies (each moving body in exactly one step), its
    /// reaction (a unique name) and its unknowns (3 to 16 muscles and
    /// ligaments). Returns the steps and each body's step.
    #[allow(clippy::type_complexity)]
    pub(super) fn steps(
        &self,
        raw: &[Spanned<RawStep>],
        names: &Names,
        bodies: &[Body],
        muscles: &[Muscle],
        ligaments: &[Ligament],
        seen: &mut HashMap<String, Span>,
    ) -> Result<(Vec<Step>, Vec<Option<usize>>), ModelError> {
        let mut steps: Vec<Step> = Vec::with_capacity(raw.len());
        let mut step_of_body: Vec<Option<usize>> = vec![None; bodies.len()];
        for (si, s) in raw.iter().enumerate() {
            let span = s.span();
            let s = s.get_ref();
            let ctx = format!("step '{}'", s.name);
            if s.bodies.is_empty() {
                return Err(self.err(&span, format!("{ctx}: lists no bodies")));
            }
            let sb = self.step_bodies(names, &s.bodies, si, &mut step_of_body, &span, &ctx)?;
            if seen.insert(s.reaction.name.clone(), span.clone()).is_some() {
                return Err(self.err(
                    &span,
                    format!("{ctx}: the name '{}' is used twice", s.reaction.name),
                ));
            }
            let rp = self.point(names, &span, &s.reaction.point, &format!("{ctx}, reaction"))?;
            if s.choose != UNKNOWNS_PER_STEP {
                return Err(self.err(
                    &span,
                    format!("{ctx}: choose = {} but the 6×6 system of Appendix B takes exactly {UNKNOWNS_PER_STEP} unknowns", s.choose),
                ));
            }
            let unknowns = self.unknowns(&s.unknowns, muscles, ligaments, &span, &ctx)?;
            if unknowns.len() < s.choose {
                return Err(self.err(
                    &span,
                    format!(
                        "{ctx}: needs at least {} unknowns, has {}",
                        s.choose,
                        unknowns.len()
                    ),
                ));
            }
            if unknowns.len() > MAX_UNKNOWNS_PER_STEP {
                return Err(self.err(
                    &span,
                    format!(
                        "{ctx}: has {} unknowns; at most {MAX_UNKNOWNS_PER_STEP} are supported",
                        unknowns.len()
                    ),
                ));
            }
            steps.push(Step {
                name: s.name.clone(),
                label: s.label.clone(),
                bodies: sb,
                reaction: Reaction {
                    name: s.reaction.name.clone(),
                    label: s.reaction.label.clone(),
                    point: rp,
                    frame: None, // set by `joint_frames`
                },
                subsets: subsets3(unknowns.len()),
                unknowns,
                source: s.source.clone(),
            });
        }
        self.coverage(&steps, &step_of_body, bodies)?;
        Ok((steps, step_of_body))
    }

    /// Every reaction's joint frame (after `steps`, which they complete).
    pub(super) fn joint_frames(
        &self,
        raw: &[Spanned<RawStep>],
        names: &Names,
        points: &[Point],
        steps: &mut [Step],
    ) -> Result<(), ModelError> {
        for (s, step) in raw.iter().zip(steps.iter_mut()) {
            if let Some(f) = &s.get_ref().reaction.frame {
                let ctx = format!("step '{}'", s.get_ref().name);
                step.reaction.frame = Some(self.joint_frame(names, points, f, &s.span(), &ctx)?);
            }
        }
        Ok(())
    }

    /// A reaction's joint frame: two points (`along`) or three (`plane`),
    /// distinct, whose normal is not degenerate and points cranially (+z)
    /// in the neutral pose.
    fn joint_frame(
        &self,
        names: &Names,
        points: &[Point],
        f: &RawJointFrame,
        span: &Span,
        ctx: &str,
    ) -> Result<JointFrame, ModelError> {
        let ctx = format!("{ctx}, reaction frame");
        let body = self.body(names, span, &f.body, &ctx)?;
        let pts = |list: &[String]| -> Result<Vec<PointId>, ModelError> {
            list.iter()
                .map(|n| self.point(names, span, n, &ctx))
                .collect()
        };
        let neutral = |p: PointId| points[p].neutral_mm;
        let (normal, n) = match (&f.along, &f.plane) {
            (Some(a), None) if a.len() == 2 => {
                let p = pts(a)?;
                (
                    JointNormal::Along([p[0], p[1]]),
                    neutral(p[1]) - neutral(p[0]),
                )
            }
            (None, Some(pl)) if pl.len() == 3 => {
                let p = pts(pl)?;
                let n = (neutral(p[1]) - neutral(p[0])).cross(neutral(p[2]) - neutral(p[0]));
                (JointNormal::Plane([p[0], p[1], p[2]]), n)
            }
            _ => {
                return Err(self.err(
                    span,
                    format!("{ctx}: give either along = [two points] or plane = [three points]"),
                ))
            }
        };
        if n.length() < 1e-6 {
            return Err(self.err(
                span,
                format!("{ctx}: the points are not distinct (or lie on one line)"),
            ));
        }
        if n.z <= 0.0 {
            return Err(self.err(
                span,
                format!("{ctx}: the normal points caudally in the neutral pose; list the points in the other order"),
            ));
        }
        Ok(JointFrame {
            normal,
            body,
            source: f.source.clone(),
        })
    }

    /// At least one step, and every moving body in one.
    fn coverage(
        &self,
        steps: &[Step],
        step_of_body: &[Option<usize>],
        bodies: &[Body],
    ) -> Result<(), ModelError> {
        let end = self.text.len()..self.text.len();
        if steps.is_empty() {
            return Err(self.err(&end, "the model has no [[step]]"));
        }
        for (b, s) in step_of_body.iter().enumerate().skip(1) {
            if s.is_none() {
                return Err(self.err(
                    &end,
                    format!(
                        "body '{}' is in no [[step]]: every moving body must be solved",
                        bodies[b].name
                    ),
                ));
            }
        }
        Ok(())
    }

    /// A step's free bodies: moving, each in no earlier step; marks them
    /// in `step_of_body`.
    fn step_bodies(
        &self,
        names: &Names,
        raw: &[String],
        si: usize,
        step_of_body: &mut [Option<usize>],
        span: &Span,
        ctx: &str,
    ) -> Result<Vec<BodyId>, ModelError> {
        let mut sb = Vec::new();
        for n in raw {
            let b = self.body(names, span, n, ctx)?;
            if b == BodyId::GROUND {
                return Err(self.err(
                    span,
                    format!("{ctx}: the ground '{n}' cannot be a free body"),
                ));
            }
            if step_of_body[b].is_some() {
                return Err(self.err(
                    span,
                    format!("{ctx}: body '{n}' is already in an earlier step"),
                ));
            }
            step_of_body[b] = Some(si);
            sb.push(b);
        }
        Ok(sb)
    }

    /// A step's unknowns, each a muscle or a contact, listed once.
    fn unknowns(
        &self,
        raw: &[String],
        muscles: &[Muscle],
        ligaments: &[Ligament],
        span: &Span,
        ctx: &str,
    ) -> Result<Vec<Unknown>, ModelError> {
        let mut unknowns = Vec::new();
        for u in raw {
            let unknown = if let Some(i) = muscles.iter().position(|m| &m.name == u) {
                Unknown::Muscle(MuscleId(i))
            } else if let Some(i) = ligaments.iter().position(|c| &c.name == u) {
                Unknown::Ligament(i)
            } else {
                return Err(self.err(
                    span,
                    format!("{ctx}: unknown '{u}' is neither a muscle nor a contact"),
                ));
            };
            if unknowns.contains(&unknown) {
                return Err(self.err(span, format!("{ctx}: unknown '{u}' is listed twice")));
            }
            unknowns.push(unknown);
        }
        Ok(unknowns)
    }

    /// Each muscle and contact is solved in exactly one step, which holds
    /// one of its bodies; its other body is solved later or is the ground.
    pub(super) fn owners(
        &self,
        raw: &[Spanned<RawStep>],
        points: &[Point],
        muscles: &[Muscle],
        ligaments: &[Ligament],
        steps: &[Step],
        step_of_body: &[Option<usize>],
    ) -> Result<(), ModelError> {
        let later_or_ground =
            |b: BodyId, si: usize| b == BodyId::GROUND || step_of_body[b].is_some_and(|s| s > si);
        for (mi, m) in muscles.iter().enumerate() {
            let [a, b] = m.points.map(|p| points[p].body);
            self.owner(
                raw,
                steps,
                Unknown::Muscle(MuscleId(mi)),
                "muscle",
                &m.name,
                |si| {
                    let here = &steps[si].bodies;
                    (here.contains(&a) && later_or_ground(b, si))
                        || (here.contains(&b) && later_or_ground(a, si))
                },
                "must have one body in this step and the other in a later step or the ground",
            )?;
        }
        for (ci, c) in ligaments.iter().enumerate() {
            self.owner(
                raw,
                steps,
                Unknown::Ligament(ci),
                "contact",
                &c.name,
                |si| steps[si].bodies.contains(&c.body) && later_or_ground(c.other, si),
                "must act on a body of this step, its other body solved later",
            )?;
        }
        Ok(())
    }

    /// The one step that lists `unknown` (a `kind` called `name`), and
    /// there `fits(step)`, else the error `rule` names.
    #[allow(clippy::too_many_arguments)]
    fn owner(
        &self,
        raw: &[Spanned<RawStep>],
        steps: &[Step],
        unknown: Unknown,
        kind: &str,
        name: &str,
        fits: impl Fn(usize) -> bool,
        rule: &str,
    ) -> Result<(), ModelError> {
        let end = self.text.len()..self.text.len();
        let owners: Vec<usize> = steps
            .iter()
            .enumerate()
            .filter(|(_, s)| s.unknowns.contains(&unknown))
            .map(|(i, _)| i)
            .collect();
        match owners.as_slice() {
            [si] if fits(*si) => Ok(()),
            [si] => Err(self.err(
                &raw[*si].span(),
                format!("step '{}': {kind} '{name}' {rule}", steps[*si].name),
            )),
            [] => Err(self.err(
                &end,
                format!("{kind} '{name}' is an unknown of no [[step]]"),
            )),
            _ => Err(self.err(
                &raw[owners[1]].span(),
                format!("{kind} '{name}' is an unknown of more than one step"),
            )),
        }
    }
}

/// All 3-subsets of `0..n` in lexicographic order.
pub(crate) fn subsets3(n: usize) -> Vec<[usize; 3]> {
    let mut out = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                out.push([a, b, c]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subsets_of_five_are_ten() {
        let s = subsets3(5);
        assert_eq!(s.len(), 10);
        assert_eq!(s[0], [0, 1, 2]);
        assert_eq!(s[9], [2, 3, 4]);
    }
}
