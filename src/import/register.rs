//! Each bone's similarity, by its group's rule (docs/model.md §Bones).

use glam::{DMat3, DVec3};

use super::fit::{fit, fit_scaled, Similarity, Surface, Target};
use super::meshfile::RawMesh;
use super::osim::OsimPlacement;
use super::table::{Group, C7_T1, POINT_ROLES};
use super::{model_from_osim, ImportError, BONES};
use crate::core::model::Model;

/// The landmark of the C2–C3 disc (see [`Registrar::disc_c2_c3`]).
pub const DISC_C2_C3: &str = "disc:C2-C3";
/// The weight of a landmark pair against a point on the surface.
const PAIR_WEIGHT: f64 = 4.0;

/// What the registration reads: the placed meshes (one per [`BONES`]
/// entry, model axes, mm), HYOID's joint centres and the model's points.
pub struct Registrar<'a> {
    pub meshes: &'a [RawMesh],
    pub osim: &'a OsimPlacement,
    pub model: &'a Model,
}

fn missing(what: String) -> ImportError {
    ImportError::at(std::path::Path::new("<import>"), what)
}

impl Registrar<'_> {
    fn point(&self, n: &str) -> Result<DVec3, ImportError> {
        self.model
            .point(n)
            .map(|p| p.neutral_mm)
            .ok_or_else(|| missing(format!("the model has no point {n}")))
    }

    fn joint(&self, j: &str) -> Result<DVec3, ImportError> {
        self.osim
            .joint_centre_m
            .get(j)
            .map(|&p| model_from_osim(p))
            .ok_or_else(|| missing(format!("the .osim file has no joint {j}")))
    }

    fn mesh_of(&self, osim_body: &str) -> Result<&RawMesh, ImportError> {
        BONES
            .iter()
            .position(|b| b.osim_body == osim_body)
            .and_then(|i| self.meshes.get(i))
            .ok_or_else(|| missing(format!("no mesh for {osim_body}")))
    }

    /// A HYOID landmark by name: a joint centre, or [`DISC_C2_C3`].
    fn landmark(&self, name: &str) -> Result<DVec3, ImportError> {
        if name == DISC_C2_C3 {
            self.disc_c2_c3()
        } else {
            self.joint(name)
        }
    }

    /// The middle of HYOID's C2–C3 disc: halfway between the lowest point
    /// of C2's body and the highest of C3's (vertices within 8 mm of the
    /// mid-sagittal plane and ventral of 8 mm behind the joint centre).
    /// HYOID's C2–C3 centre of rotation lies 11 mm lower, in C3's body; the
    /// model's E lies at the disc (4 mm above the C2V points).
    pub fn disc_c2_c3(&self) -> Result<DVec3, ImportError> {
        let j = self.joint(super::table::C2_C3)?;
        let body = |m: &RawMesh| -> Vec<DVec3> {
            m.positions
                .iter()
                .copied()
                .filter(|p| p.y.abs() < 8.0 && p.x > j.x - 8.0)
                .collect()
        };
        let lowest = body(self.mesh_of("cerv2")?)
            .into_iter()
            .min_by(|a, b| a.z.total_cmp(&b.z));
        let highest = body(self.mesh_of("cerv3")?)
            .into_iter()
            .max_by(|a, b| a.z.total_cmp(&b.z));
        match (lowest, highest) {
            (Some(a), Some(b)) => Ok((a + b) * 0.5),
            _ => Err(missing("C2 or C3 has no vertebral body".into())),
        }
    }

    fn surface_of(&self, g: Group) -> Surface {
        Surface {
            triangles: BONES
                .iter()
                .zip(self.meshes)
                .filter(|(s, _)| s.group == g)
                .flat_map(|(_, m)| {
                    m.triangles
                        .iter()
                        .map(|t| t.map(|i| m.positions[i as usize]))
                })
                .collect(),
        }
    }

    /// The fit targets of the points of `body`, plus the points `extra`.
    fn targets(&self, body: &str, extra: &[&str]) -> Result<Vec<(DVec3, Target)>, ImportError> {
        let in_body = |n: &str| {
            self.model
                .point(n)
                .is_some_and(|p| self.model.bodies[p.body].name == body)
        };
        let mut out = Vec::new();
        for (n, role) in POINT_ROLES
            .iter()
            .filter(|(n, _)| in_body(n) || extra.contains(n))
        {
            let t = match *role {
                "surface" => Target::OnSurface,
                "inside" => Target::Inside,
                r => match r.strip_prefix("pair:") {
                    Some(l) => Target::Pair {
                        mesh: self.landmark(l)?,
                        weight: PAIR_WEIGHT,
                    },
                    None => continue,
                },
            };
            out.push((self.point(n)?, t));
        }
        Ok(out)
    }

    /// C3–C7's positions: HYOID's C7–T1 centre onto O and its C2–C3 disc
    /// onto E, by a sagittal rotation and a length scale.
    fn column(&self) -> Result<Similarity, ImportError> {
        let (jt1, disc) = (self.joint(C7_T1)?, self.disc_c2_c3()?);
        let (o, e) = (self.point("O")?, self.point("E")?);
        let (dh, dm) = (disc - jt1, e - o);
        let tilt = dm.x.atan2(dm.z) - dh.x.atan2(dh.z);
        let s = Similarity {
            scale: dm.length() / dh.length(),
            rotation: DMat3::from_rotation_y(tilt),
            translation_mm: DVec3::ZERO,
        };
        Ok(Similarity {
            translation_mm: o - s.apply(jt1),
            ..s
        })
    }

    /// Every bone's similarity, in [`BONES`] order, with the column's.
    pub fn all(&self) -> Result<(Vec<Similarity>, Similarity), ImportError> {
        let skull = fit(&self.surface_of(Group::Skull), &self.targets("C0", &[])?);
        // One person: the skull's scale for every bone (fitted alone the
        // atlas would take 0.84 and the axis 1.78).
        let size = Some(skull.scale);
        let atlas = fit_scaled(
            &self.surface_of(Group::Atlas),
            &self.targets("C1", &["B", "C"])?,
            size,
        );
        let axis = fit_scaled(
            &self.surface_of(Group::Axis),
            &self.targets("C2", &["E"])?,
            size,
        );
        let column = self.column()?;
        let o = self.point("O")?;
        let jt1 = self.joint(C7_T1)?;
        let sims = BONES
            .iter()
            .map(|spec| {
                Ok(match spec.group {
                    Group::Skull => skull,
                    Group::Atlas => atlas,
                    Group::Axis => axis,
                    Group::Column => {
                        let j = self.joint(spec.lower_joint)?;
                        Similarity {
                            scale: skull.scale,
                            rotation: column.rotation,
                            translation_mm: column.apply(j) - skull.scale * (column.rotation * j),
                        }
                    }
                    Group::Thorax => Similarity {
                        scale: skull.scale,
                        rotation: DMat3::IDENTITY,
                        translation_mm: o - skull.scale * jt1,
                    },
                })
            })
            .collect::<Result<Vec<_>, ImportError>>()?;
        Ok((sims, column))
    }
}
