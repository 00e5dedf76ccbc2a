//! The neutral placement of an OpenSim model's bodies and meshes: every
//! joint's offset frames composed from ground outwards with each
//! coordinate at its default value (HYOID's defaults are all zero, to
//! 1e-7 rad, so its joints then add no motion).
//!
//! Read: `<Body>` with `<Mesh><mesh_file>`; `<CustomJoint>` and
//! `<WeldJoint>` with their `<PhysicalOffsetFrame>`s (translation in
//! metres, orientation as a body-fixed x-y-z rotation sequence in radians)
//! and, for a CustomJoint, the `<SpatialTransform>` evaluated at the
//! defaults (Constant, LinearFunction and two-point SimmSpline functions).

use std::collections::BTreeMap;
use std::path::Path;

use glam::{DAffine3, DMat3, DVec3};
use roxmltree::Node;

use super::ImportError;

/// What the importer needs of a `.osim` file.
#[derive(Debug, Clone, Default)]
pub struct OsimPlacement {
    /// ground_from_body of each body at the default coordinates (metres).
    pub ground_from_body: BTreeMap<String, DAffine3>,
    /// The mesh files attached to each body, with their scale factors.
    pub meshes: BTreeMap<String, Vec<(String, DVec3)>>,
    /// Each joint's centre (its parent frame's origin) in ground, metres.
    pub joint_centre_m: BTreeMap<String, DVec3>,
}

/// Reads the placement of every body of `path`.
///
/// Returns: an [`ImportError`] naming the file for bad XML, a joint frame
/// on an unknown body, an unsupported transform function, or a body that
/// no chain of joints reaches from ground.
pub fn read_osim(path: &Path) -> Result<OsimPlacement, ImportError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| ImportError::at(path, format!("cannot read: {e}")))?;
    let doc = roxmltree::Document::parse(&text)
        .map_err(|e| ImportError::at(path, format!("XML: {e}")))?;
    let err = |n: Node, m: String| {
        let p = doc.text_pos_at(n.range().start);
        ImportError::at_pos(path, p, m)
    };
    let mut out = OsimPlacement::default();
    for b in doc.descendants().filter(|n| n.has_tag_name("Body")) {
        let name = b.attribute("name").unwrap_or("").to_string();
        let mut files = Vec::new();
        for m in b.descendants().filter(|n| n.has_tag_name("Mesh")) {
            let file = child_text(m, "mesh_file").unwrap_or_default();
            let scale = vec3(m, "scale_factors")
                .map_err(|e| err(m, e))?
                .unwrap_or(DVec3::ONE);
            files.push((file, scale));
        }
        out.meshes.insert(name, files);
    }
    let defaults = coordinate_defaults(&doc);
    let joints = doc
        .descendants()
        .filter(|n| n.has_tag_name("CustomJoint") || n.has_tag_name("WeldJoint"))
        .map(|j| read_joint(j, &defaults, &err))
        .collect::<Result<Vec<_>, _>>()?;
    place(&mut out, &joints);
    if let Some(b) = out
        .meshes
        .keys()
        .find(|b| !out.ground_from_body.contains_key(*b))
    {
        return Err(ImportError::at(
            path,
            format!("body {b} is not reached by any joint from ground"),
        ));
    }
    Ok(out)
}

/// One joint: its name, the parent body with parent_from_frame, the child
/// body with child_from_frame, and its motion at the default coordinates.
struct JointRead {
    name: String,
    parent: (String, DAffine3),
    child: (String, DAffine3),
    motion: DAffine3,
}

fn read_joint(
    j: Node,
    defaults: &BTreeMap<String, f64>,
    err: &dyn Fn(Node, String) -> ImportError,
) -> Result<JointRead, ImportError> {
    let name = j.attribute("name").unwrap_or("").to_string();
    let mut frames = BTreeMap::new();
    for f in j
        .descendants()
        .filter(|n| n.has_tag_name("PhysicalOffsetFrame"))
    {
        let body = child_text(f, "socket_parent").unwrap_or_default();
        let body = body.rsplit('/').next().unwrap_or("").to_string();
        let t = vec3(f, "translation")
            .map_err(|e| err(f, e))?
            .unwrap_or(DVec3::ZERO);
        let o = vec3(f, "orientation")
            .map_err(|e| err(f, e))?
            .unwrap_or(DVec3::ZERO);
        let frame = DAffine3::from_mat3_translation(xyz_body_fixed(o), t);
        frames.insert(f.attribute("name").unwrap_or("").to_string(), (body, frame));
    }
    let pick = |tag: &str| {
        let n = child_text(j, tag).unwrap_or_default();
        frames
            .get(&n)
            .cloned()
            .ok_or_else(|| err(j, format!("joint {name}: no frame {n:?} for {tag}")))
    };
    let (parent, child) = (pick("socket_parent_frame")?, pick("socket_child_frame")?);
    let motion = match j.children().find(|n| n.has_tag_name("SpatialTransform")) {
        Some(st) => {
            spatial_transform(st, defaults).map_err(|m| err(st, format!("joint {name}: {m}")))?
        }
        None => DAffine3::IDENTITY,
    };
    Ok(JointRead {
        name,
        parent,
        child,
        motion,
    })
}

/// Places every body reached from ground through `joints`, and each
/// joint's centre (its parent frame's origin).
fn place(out: &mut OsimPlacement, joints: &[JointRead]) {
    out.ground_from_body
        .insert("ground".into(), DAffine3::IDENTITY);
    let mut grew = true;
    while grew {
        grew = false;
        for j in joints {
            let (pb, pt) = &j.parent;
            let (cb, ct) = &j.child;
            if let (Some(&g), false) = (
                out.ground_from_body.get(pb),
                out.ground_from_body.contains_key(cb),
            ) {
                let frame = g * *pt;
                out.joint_centre_m.insert(j.name.clone(), frame.translation);
                out.ground_from_body
                    .insert(cb.clone(), frame * j.motion * ct.inverse());
                grew = true;
            }
        }
    }
}

/// Every `<Coordinate>`'s default value by name.
fn coordinate_defaults(doc: &roxmltree::Document) -> BTreeMap<String, f64> {
    doc.descendants()
        .filter(|n| n.has_tag_name("Coordinate"))
        .filter_map(|c| {
            let v = child_text(c, "default_value")?.trim().parse().ok()?;
            Some((c.attribute("name")?.to_string(), v))
        })
        .collect()
}

/// A CustomJoint's motion at the default coordinates: the three rotations
/// about their axes in order, then the translations (OpenSim's order).
fn spatial_transform(st: Node, defaults: &BTreeMap<String, f64>) -> Result<DAffine3, String> {
    let mut rot = DMat3::IDENTITY;
    let mut shift = DVec3::ZERO;
    for ax in st.children().filter(|n| n.has_tag_name("TransformAxis")) {
        let name = ax.attribute("name").unwrap_or("");
        let axis = vec3(ax, "axis")?.ok_or("a TransformAxis without an axis")?;
        let q = child_text(ax, "coordinates")
            .and_then(|c| c.split_whitespace().next().map(str::to_string))
            .map(|c| defaults.get(&c).copied().unwrap_or(0.0))
            .unwrap_or(0.0);
        let f = ax
            .children()
            .find(|n| n.is_element() && n.attribute("name") == Some("function"));
        let value = match f {
            None => 0.0,
            Some(f) => function_value(f, q)?,
        };
        if name.starts_with("rotation") {
            rot *= DMat3::from_axis_angle(axis.normalize_or_zero(), value);
        } else {
            shift += axis * value;
        }
    }
    Ok(DAffine3::from_mat3_translation(rot, shift))
}

/// The functions HYOID's joints use, evaluated at `q`.
fn function_value(f: Node, q: f64) -> Result<f64, String> {
    let (slope, offset) = linear_function(f)?;
    Ok(slope * q + offset)
}

/// A transform or coupler function that is linear, as `(slope, offset)`:
/// a Constant, a LinearFunction, or a spline through two points (OpenSim's
/// SimmSpline, NaturalCubicSpline and PiecewiseLinearFunction are straight
/// lines through two points).
pub(super) fn linear_function(f: Node) -> Result<(f64, f64), String> {
    let nums = |tag: &str| -> Result<Vec<f64>, String> {
        child_text(f, tag)
            .unwrap_or_default()
            .split_whitespace()
            .map(|t| match t.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!(
                    "<{tag}> of a {}: {t:?} is not a finite number",
                    f.tag_name().name()
                )),
            })
            .collect()
    };
    match f.tag_name().name() {
        "Constant" => Ok((0.0, nums("value")?.first().copied().unwrap_or(0.0))),
        "LinearFunction" => {
            let c = nums("coefficients")?;
            Ok((
                c.first().copied().unwrap_or(0.0),
                c.get(1).copied().unwrap_or(0.0),
            ))
        }
        "SimmSpline" | "NaturalCubicSpline" | "PiecewiseLinearFunction" => {
            let (x, y) = (nums("x")?, nums("y")?);
            match (x.as_slice(), y.as_slice()) {
                ([x0, x1], [y0, y1]) if x1 != x0 => {
                    // The offset as one quotient, so that a spline through
                    // (−a, −b) and (a, b) has offset 0 exactly.
                    Ok(((y1 - y0) / (x1 - x0), (y0 * x1 - y1 * x0) / (x1 - x0)))
                }
                _ => Err(format!(
                    "a {} with other than two points is not read",
                    f.tag_name().name()
                )),
            }
        }
        other => Err(format!("transform function {other} is not read")),
    }
}

/// A body-fixed x-y-z rotation sequence.
pub(super) fn xyz_body_fixed(o: DVec3) -> DMat3 {
    DMat3::from_rotation_x(o.x) * DMat3::from_rotation_y(o.y) * DMat3::from_rotation_z(o.z)
}

pub(super) fn child_text(n: Node, tag: &str) -> Option<String> {
    n.children()
        .find(|c| c.has_tag_name(tag))
        .and_then(|c| c.text())
        .map(str::to_string)
}

pub(super) fn vec3(n: Node, tag: &str) -> Result<Option<DVec3>, String> {
    let Some(t) = child_text(n, tag) else {
        return Ok(None);
    };
    let v: Vec<f64> = t
        .split_whitespace()
        .map(|x| {
            x.parse()
                .map_err(|_| format!("bad number {x:?} in <{tag}>"))
        })
        .collect::<Result<_, _>>()?;
    match v.as_slice() {
        [a, b, c] => Ok(Some(DVec3::new(*a, *b, *c))),
        _ => Err(format!("<{tag}> needs 3 numbers")),
    }
}
