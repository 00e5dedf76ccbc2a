//! Reading and checking a chain model file (`ChainModel::from_toml`):
//! serde, then each table checked and built, every problem at its
//! `FILE:LINE:COL`; the constants the kinematics needs are computed here.
//!
//! Layer: model (tests/layers.rs reads this line).

use glam::{DMat3, DVec3};
use toml::Spanned;

use super::check::{damper, finite_all, muscle, At};
use super::file::{RawBody, RawChain};
use super::model::{body_index, Body, Bushing, ChainModel, Coordinate, Coupler, Rotation};
use crate::core::error::{toml_error, ModelError};

impl ChainModel {
    /// Reads and checks a chain model file.
    ///
    /// Returns: the model, or the first problem with its `FILE:LINE:COL`.
    pub fn from_toml(text: &str, file: &str) -> Result<ChainModel, ModelError> {
        let raw: RawChain = toml::from_str(text).map_err(|e| toml_error(text, file, &e))?;
        let at = At { text, file };
        if *raw.schema.get_ref() != 1 {
            return Err(at.err(raw.schema.span(), "schema must be 1".into()));
        }
        if raw.kind.get_ref() != "chain" {
            return Err(at.err(raw.kind.span(), "kind must be \"chain\" here".into()));
        }
        let coordinates = coordinates(&raw, &at)?;
        let couplers = couplers(&raw, &coordinates, &at)?;
        let bodies = bodies(&raw, &coordinates, &couplers, &at)?;
        let muscles = raw
            .muscle
            .iter()
            .map(|m| muscle(m, &bodies, &at))
            .collect::<Result<Vec<_>, _>>()?;
        let mut bushings = Vec::new();
        for b in &raw.bushing {
            let span = b.span();
            let b = b.get_ref();
            let find = |n: &Spanned<String>| {
                body_index(&bodies, n.get_ref())
                    .ok_or_else(|| at.err(n.span(), format!("unknown body {:?}", n.get_ref())))
            };
            let k = b.rotational_stiffness_nm_per_rad;
            let c = b.rotational_damping_nm_s_per_rad;
            if !finite_all(&k) || !finite_all(&c) || k.iter().chain(&c).any(|v| *v < 0.0) {
                return Err(at.err(
                    span,
                    format!(
                        "bushing {}: stiffness and damping must be finite and ≥ 0",
                        b.name
                    ),
                ));
            }
            bushings.push(Bushing {
                name: b.name.clone(),
                parent: find(&b.parent)?,
                child: find(&b.child)?,
                axes: orthonormal(b.axes, &at, span)?,
                stiffness_nm_per_rad: DVec3::from(k),
                damping_nm_s_per_rad: DVec3::from(c),
            });
        }
        unique(
            raw.muscle
                .iter()
                .map(|m| (m.get_ref().name.as_str(), m.span())),
            &at,
            "muscle",
        )?;
        let dampers = raw
            .damper
            .iter()
            .map(|d| damper(d, &bodies, &at))
            .collect::<Result<Vec<_>, _>>()?;
        unique(
            raw.damper
                .iter()
                .map(|d| (d.get_ref().name.as_str(), d.span())),
            &at,
            "damper",
        )?;
        Ok(ChainModel {
            name: raw.name,
            source: raw.source,
            opensim_origin_m: DVec3::from(raw.opensim_origin_m),
            gravity_m_s2: DVec3::from(raw.gravity_m_s2),
            coordinates,
            couplers,
            bodies,
            muscles,
            bushings,
            dampers,
        })
    }
}

fn unique<'a>(
    names: impl Iterator<Item = (&'a str, std::ops::Range<usize>)>,
    at: &At,
    what: &str,
) -> Result<(), ModelError> {
    let mut seen = std::collections::BTreeSet::new();
    for (n, span) in names {
        if !seen.insert(n) {
            return Err(at.err(span, format!("a second {what} named {n:?}")));
        }
    }
    Ok(())
}

fn orthonormal(
    axes: [[f64; 3]; 3],
    at: &At,
    span: std::ops::Range<usize>,
) -> Result<DMat3, ModelError> {
    let m = DMat3::from_cols_array_2d(&axes);
    if !(m.transpose() * m).abs_diff_eq(DMat3::IDENTITY, 1e-9) || m.determinant() < 0.0 {
        return Err(at.err(span, "the axes must be orthonormal and right-handed".into()));
    }
    Ok(m)
}

fn coordinates(raw: &RawChain, at: &At) -> Result<Vec<Coordinate>, ModelError> {
    unique(
        raw.coordinate
            .iter()
            .map(|c| (c.get_ref().name.as_str(), c.span())),
        at,
        "coordinate",
    )?;
    raw.coordinate
        .iter()
        .map(|c| {
            let [min_rad, max_rad] = c.get_ref().range_rad;
            if !(min_rad.is_finite() && max_rad.is_finite() && min_rad < max_rad) {
                return Err(at.err(
                    c.span(),
                    "range_rad must be [min, max] with min < max".into(),
                ));
            }
            Ok(Coordinate {
                name: c.get_ref().name.clone(),
                label: c.get_ref().label.clone(),
                min_rad,
                max_rad,
            })
        })
        .collect()
}

fn couplers(raw: &RawChain, coords: &[Coordinate], at: &At) -> Result<Vec<Coupler>, ModelError> {
    let names = raw
        .coupler
        .iter()
        .map(|c| (c.get_ref().name.as_str(), c.span()))
        .chain(
            raw.coordinate
                .iter()
                .map(|c| (c.get_ref().name.as_str(), c.span())),
        );
    unique(names, at, "coordinate or coupler")?;
    raw.coupler
        .iter()
        .map(|c| {
            let c = c.get_ref();
            let independent = coords
                .iter()
                .position(|k| &k.name == c.independent.get_ref())
                .ok_or_else(|| {
                    at.err(
                        c.independent.span(),
                        format!(
                            "unknown independent coordinate {:?}",
                            c.independent.get_ref()
                        ),
                    )
                })?;
            if !(c.slope.is_finite() && c.offset.is_finite()) {
                return Err(at.err(
                    c.independent.span(),
                    format!("coupler {}: slope and offset must be finite", c.name),
                ));
            }
            Ok(Coupler {
                name: c.name.clone(),
                independent,
                slope: c.slope,
                offset: c.offset,
            })
        })
        .collect()
}

fn bodies(
    raw: &RawChain,
    coords: &[Coordinate],
    couplers: &[Coupler],
    at: &At,
) -> Result<Vec<Body>, ModelError> {
    unique(
        raw.body
            .iter()
            .map(|b| (b.get_ref().name.as_str(), b.span())),
        at,
        "body",
    )?;
    let mut out: Vec<Body> = Vec::new();
    for b in &raw.body {
        let span = b.span();
        out.push(body(b.get_ref(), span, &out, coords, couplers, at)?);
    }
    Ok(out)
}

fn body(
    b: &RawBody,
    span: std::ops::Range<usize>,
    earlier: &[Body],
    coords: &[Coordinate],
    couplers: &[Coupler],
    at: &At,
) -> Result<Body, ModelError> {
    let parent = match &b.parent {
        None if !b.joint.is_empty() => {
            return Err(at.err(span, format!("body {}: a joint needs a parent", b.name)))
        }
        None => None,
        Some(p) => Some(body_index(earlier, p.get_ref()).ok_or_else(|| {
            at.err(
                p.span(),
                format!(
                    "parent {:?} is not a body listed before {}",
                    p.get_ref(),
                    b.name
                ),
            )
        })?),
    };
    let joint = rotations(b, coords, couplers, at)?;
    let f = &b.frame;
    let numbers: Vec<f64> = [b.mass_kg]
        .into_iter()
        .chain(b.com_mm)
        .chain(b.inertia_kg_mm2)
        .chain(f.origin_mm)
        .collect();
    if !finite_all(&numbers) || b.mass_kg < 0.0 {
        return Err(at.err(
            span,
            format!(
                "body {}: mass, centre of mass, inertia and frame must be finite, the mass ≥ 0",
                b.name
            ),
        ));
    }
    let compression_axis = match &b.compression_axis {
        None => None,
        Some(a) => Some(
            DVec3::from(*a.get_ref())
                .try_normalize()
                .filter(|_| parent.is_some())
                .ok_or_else(|| {
                    at.err(
                        a.span(),
                        format!(
                            "body {}: a compression axis needs a parent and a finite direction",
                            b.name
                        ),
                    )
                })?,
        ),
    };
    Ok(Body {
        name: b.name.clone(),
        label: b.label.clone(),
        parent,
        mass_kg: b.mass_kg,
        com_mm: DVec3::from(b.com_mm),
        inertia_kg_mm2: b.inertia_kg_mm2,
        frame_axes: orthonormal([f.x, f.y, f.z], at, span)?,
        frame_origin_mm: DVec3::from(f.origin_mm),
        joint,
        compression_axis,
    })
}

/// A body's joint: each rotation's independent coordinate, slope, offset
/// and unit axis, through couplers where it names one.
fn rotations(
    b: &RawBody,
    coords: &[Coordinate],
    couplers: &[Coupler],
    at: &At,
) -> Result<Vec<Rotation>, ModelError> {
    let mut joint = Vec::new();
    for m in &b.joint {
        let mm = m.get_ref();
        let name = mm.coordinate.get_ref();
        let (independent, slope, offset) =
            if let Some(i) = coords.iter().position(|c| &c.name == name) {
                (i, mm.scale, mm.offset)
            } else if let Some(c) = couplers.iter().find(|c| &c.name == name) {
                (
                    c.independent,
                    mm.scale * c.slope,
                    mm.scale * c.offset + mm.offset,
                )
            } else {
                return Err(at.err(mm.coordinate.span(), format!("unknown coordinate {name:?}")));
            };
        let axis = DVec3::from(mm.rotation.direction)
            .try_normalize()
            .ok_or_else(|| at.err(m.span(), "a rotation needs a direction".into()))?;
        if !(finite_all(&mm.rotation.through_mm) && mm.scale.is_finite() && mm.offset.is_finite()) {
            return Err(at.err(
                m.span(),
                "a rotation's centre, scale and offset must be finite".into(),
            ));
        }
        joint.push(Rotation {
            independent,
            slope,
            offset,
            axis,
            through_mm: DVec3::from(mm.rotation.through_mm),
        });
    }
    Ok(joint)
}
