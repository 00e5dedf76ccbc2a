//! The 1991 model as an OpenSim 4 model file (`neckload export-osim`):
//! its bodies, its coupling laws, its wrap surfaces and its muscles, in
//! metres and radians (docs/model.md §OpenSim export).
//!
//! - **Frames.** Every body's frame is the model frame at neutral (x
//!   ventral, y left, z cranial, origin O), so a point's location on its
//!   body is its Table 2 coordinate in metres. Gravity is −z. The thorax is
//!   welded to ground.
//! - **Joints.** Each elementary motion of a body's joint (a rotation about
//!   an axis through a point, or the change of OE's length) is a
//!   CustomJoint with one coordinate, named as the model file's coupled
//!   coordinate (`phi`, `theta3`, …); a joint of several motions is a chain
//!   of massless bodies `{body}_{coordinate}`, composed in the model's order
//!   (docs/model.md §Composition).
//! - **Coupling laws.** β, α and γ are the coordinates of a massless
//!   `head_angles` body on ground; each coupled coordinate follows one of
//!   them through a CoordinateCouplerConstraint whose function is the
//!   law's PiecewiseLinearFunction (radians → radians, or metres for
//!   `oe_length`, which holds OE's length itself).
//! - **Muscles.** Millard2012EquilibriumMuscle with a rigid tendon: its
//!   path (two points, and its wrap surfaces as WrapSphere, WrapCylinder
//!   and WrapEllipsoid unless `--paths paper`), the force of its
//!   cross-section (× 50 N/cm²), optimal at its neutral path length.
//! - **Left out**: the statics (steps, FT, the criteria), which OpenSim
//!   has no element for; the head's mass is at TC (its weight / g) with
//!   the inertia of a uniform 8 cm sphere, the vertebrae massless.

use std::fmt::Write;

use glam::{DMat3, DVec3, EulerRot};

use crate::core::coupling::{Coupling, CouplingUnit};
use crate::core::model::{Model, MotionKind};
use crate::core::options::Stress;
use crate::core::wrap::geometry::Shape;
use crate::core::wrap::PathMode;

/// OpenSim's standard gravity, m/s².
const G_M_S2: f64 = 9.80665;
/// A muscle's tendon slack length, m (a rigid tendon: its fibre is the
/// path less this).
const TENDON_SLACK_M: f64 = 0.001;

fn m(v: DVec3) -> String {
    let v = v / 1000.0;
    format!("{:?} {:?} {:?}", v.x, v.y, v.z)
}

fn v3(v: DVec3) -> String {
    format!("{:?} {:?} {:?}", v.x, v.y, v.z)
}

/// Two unit vectors that make `u` a right-handed basis.
fn complement(u: DVec3) -> (DVec3, DVec3) {
    let a = u.any_orthonormal_vector();
    (a, u.cross(a))
}

/// One elementary motion as OpenSim will hold it.
struct Step<'m> {
    joint: String,
    parent: String,
    child: String,
    coordinate: String,
    coupling: &'m Coupling,
    kind: MotionKind,
}

/// Every elementary motion, in the order of the chain from the thorax.
fn steps(model: &Model) -> Vec<Step<'_>> {
    let mut out = Vec::new();
    for b in model.bodies.iter().filter(|b| b.parent.is_some()) {
        let mut parent = b
            .parent
            .map(|p| model.bodies[p.0].name.clone())
            .unwrap_or_default();
        for (i, motion) in b.joint.iter().enumerate() {
            let coupling = &model.couplings[motion.coordinate];
            let child = match i + 1 == b.joint.len() {
                true => b.name.clone(),
                false => format!("{}_{}", b.name, coupling.name),
            };
            out.push(Step {
                joint: format!("{}_{}", b.name, coupling.name),
                parent: std::mem::replace(&mut parent, child.clone()),
                child,
                coordinate: coupling.name.clone(),
                coupling,
                kind: motion.kind,
            });
        }
    }
    out
}

/// A TransformAxis: driven by `coordinate` as `slope · q + intercept`, or
/// constant 0.
fn axis(name: &str, axis: DVec3, drive: Option<(&str, f64)>) -> String {
    match drive {
        Some((c, intercept)) => format!(
            "<TransformAxis name=\"{name}\"><coordinates>{c}</coordinates><axis>{}</axis><LinearFunction><coefficients>1 {intercept:?}</coefficients></LinearFunction></TransformAxis>\n",
            v3(axis)
        ),
        None => format!(
            "<TransformAxis name=\"{name}\"><coordinates></coordinates><axis>{}</axis><Constant><value>0</value></Constant></TransformAxis>\n",
            v3(axis)
        ),
    }
}

/// A coupled coordinate's range and default in OpenSim's units.
fn coordinate_xml(name: &str, lo: f64, hi: f64, default: f64) -> String {
    format!(
        "<coordinates><Coordinate name=\"{name}\"><default_value>{default:?}</default_value><range>{lo:?} {hi:?}</range><clamped>false</clamped><locked>false</locked></Coordinate></coordinates>\n"
    )
}

/// The coupling's value in OpenSim's units (radians, or metres).
fn si(c: &Coupling, v: f64) -> f64 {
    match c.unit {
        CouplingUnit::Degrees => v.to_radians(),
        CouplingUnit::Millimetres => v / 1000.0,
    }
}

/// A joint with its two offset frames at `at_mm` on both bodies.
fn joint_xml(s: &Step<'_>, at_mm: DVec3, transform: &str, coordinate: &str) -> String {
    let frame = |name: &str, body: &str| {
        format!("<PhysicalOffsetFrame name=\"{name}\"><socket_parent>/bodyset/{body}</socket_parent><translation>{}</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>\n", m(at_mm))
    };
    format!(
        "<CustomJoint name=\"{j}\">\n<socket_parent_frame>{j}_in_parent</socket_parent_frame>\n<socket_child_frame>{j}_in_child</socket_child_frame>\n{coordinate}<frames>\n{}{}</frames>\n<SpatialTransform>\n{transform}</SpatialTransform>\n</CustomJoint>\n",
        frame(&format!("{}_in_parent", s.joint), &s.parent),
        frame(&format!("{}_in_child", s.joint), &s.child),
        j = s.joint,
    )
}

/// A motion's CustomJoint.
fn motion_joint(s: &Step<'_>, range_deg: (f64, f64)) -> String {
    let (lo, hi) = coupled_range(s.coupling, range_deg);
    match s.kind {
        MotionKind::Rotation {
            through_mm,
            axis: u,
        } => {
            let (a, b) = complement(u);
            let t = [
                axis("rotation1", u, Some((&s.coordinate, 0.0))),
                axis("rotation2", a, None),
                axis("rotation3", b, None),
                axis("translation1", DVec3::X, None),
                axis("translation2", DVec3::Y, None),
                axis("translation3", DVec3::Z, None),
            ]
            .concat();
            let c = coordinate_xml(&s.coordinate, lo, hi, si(s.coupling, s.coupling.eval(0.0)));
            joint_xml(s, through_mm, &t, &c)
        }
        MotionKind::Translation {
            direction,
            reference_mm,
        } => {
            let (a, b) = complement(direction);
            let t = [
                axis("rotation1", DVec3::X, None),
                axis("rotation2", DVec3::Y, None),
                axis("rotation3", DVec3::Z, None),
                axis(
                    "translation1",
                    direction,
                    Some((&s.coordinate, -reference_mm / 1000.0)),
                ),
                axis("translation2", a, None),
                axis("translation3", b, None),
            ]
            .concat();
            let c = coordinate_xml(&s.coordinate, lo, hi, si(s.coupling, s.coupling.eval(0.0)));
            joint_xml(s, DVec3::ZERO, &t, &c)
        }
    }
}

/// The coupled coordinate's values over its driver's range, widened by
/// 10 %, in OpenSim's units.
fn coupled_range(c: &Coupling, (lo_deg, hi_deg): (f64, f64)) -> (f64, f64) {
    let mut xs: Vec<f64> = c.pieces.iter().flat_map(|p| [p.from, p.to]).collect();
    xs.extend([lo_deg, hi_deg]);
    let vals: Vec<f64> = xs.iter().map(|&x| si(c, c.eval(x))).collect();
    let (lo, hi) = vals
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let pad = 0.1 * (hi - lo).max(1e-3);
    (lo - pad, hi + pad)
}

/// A law as a CoordinateCouplerConstraint.
fn coupler(c: &Coupling, coordinate: &str) -> String {
    let mut xs: Vec<f64> = c.pieces.iter().map(|p| p.from).collect();
    if let Some(last) = c.pieces.last() {
        xs.push(last.to);
    }
    let x: Vec<String> = xs.iter().map(|x| format!("{:?}", x.to_radians())).collect();
    let y: Vec<String> = xs
        .iter()
        .map(|&x| format!("{:?}", si(c, c.eval(x))))
        .collect();
    format!(
        "<CoordinateCouplerConstraint name=\"{coordinate}_of_{d}\">\n<isEnforced>true</isEnforced>\n<coupled_coordinates_function><PiecewiseLinearFunction><x>{}</x><y>{}</y></PiecewiseLinearFunction></coupled_coordinates_function>\n<independent_coordinate_names>{d}</independent_coordinate_names>\n<dependent_coordinate_name>{coordinate}</dependent_coordinate_name>\n<scale_factor>1</scale_factor>\n</CoordinateCouplerConstraint>\n",
        x.join(" "),
        y.join(" "),
        d = c.driver.name(),
    )
}

/// The `head_angles` body's joint: β about y, α about x, γ about z.
fn head_angles_joint(model: &Model) -> String {
    let mut coords = String::from("<coordinates>\n");
    for (a, r) in crate::core::Angle::ALL.iter().zip(&model.ranges) {
        let _ = writeln!(
            coords,
            "<Coordinate name=\"{}\"><default_value>0</default_value><range>{:?} {:?}</range><clamped>false</clamped><locked>false</locked></Coordinate>",
            a.name(),
            r.min_deg.to_radians(),
            r.max_deg.to_radians()
        );
    }
    coords += "</coordinates>\n";
    let t = [
        axis("rotation1", DVec3::Y, Some(("beta", 0.0))),
        axis("rotation2", DVec3::X, Some(("alpha", 0.0))),
        axis("rotation3", DVec3::Z, Some(("gamma", 0.0))),
        axis("translation1", DVec3::X, None),
        axis("translation2", DVec3::Y, None),
        axis("translation3", DVec3::Z, None),
    ]
    .concat();
    format!(
        "<CustomJoint name=\"head_angles\">\n<socket_parent_frame>/ground</socket_parent_frame>\n<socket_child_frame>/bodyset/head_angles</socket_child_frame>\n{coords}<SpatialTransform>\n{t}</SpatialTransform>\n</CustomJoint>\n"
    )
}

/// A body with its mass and wrap surfaces.
fn body_xml(name: &str, mass: Option<(f64, DVec3)>, wraps: &str) -> String {
    let (kg, com, inertia) = match mass {
        // A uniform sphere of 8 cm: 2/5 m r².
        Some((kg, com)) => (kg, com, 0.4 * kg * 0.08 * 0.08),
        None => (0.0, DVec3::ZERO, 0.0),
    };
    format!(
        "<Body name=\"{name}\">\n<mass>{kg:?}</mass>\n<mass_center>{}</mass_center>\n<inertia>{inertia:?} {inertia:?} {inertia:?} 0 0 0</inertia>\n<WrapObjectSet><objects>\n{wraps}</objects></WrapObjectSet>\n</Body>\n",
        m(com)
    )
}

/// The side a muscle keeps to over a surface (neckload's wrapping is
/// one-sided: docs/model.md §Wrap surfaces) as OpenSim's quadrant: the
/// surface frame's axis nearest the side (a cylinder's own axis aside).
fn side_quadrant(shape: &Shape, side: DVec3) -> &'static str {
    let v = match shape {
        Shape::Cylinder { .. } => side.truncate().extend(0.0),
        _ => side,
    };
    let k = (0..3)
        .max_by(|&a, &b| v[a].abs().total_cmp(&v[b].abs()))
        .unwrap_or(0);
    [["-x", "+x"], ["-y", "+y"], ["-z", "+z"]][k][usize::from(v[k] >= 0.0)]
}

/// The OpenSim wrap objects of surface `si`: one named as the surface
/// where every muscle over it keeps to one side, else one per muscle
/// (`{surface}_{muscle}`), each with its quadrant — OpenSim's quadrant
/// belongs to the wrap object, neckload's side to the muscle.
///
/// Returns: (object name, quadrant, the muscles that use it).
fn wrap_objects(model: &Model, si: usize) -> Vec<(String, &'static str, Vec<usize>)> {
    let s = &model.surfaces[si];
    let users: Vec<(usize, &'static str)> = model
        .muscles
        .iter()
        .enumerate()
        .flat_map(|(mi, m)| {
            m.wraps
                .iter()
                .filter(|w| w.surface.0 == si)
                .map(move |w| (mi, side_quadrant(&s.shape, w.side)))
        })
        .collect();
    match users.first() {
        Some(&(_, q)) if users.iter().all(|u| u.1 == q) => {
            vec![(s.name.clone(), q, users.iter().map(|u| u.0).collect())]
        }
        _ => users
            .iter()
            .map(|&(mi, q)| {
                (
                    format!("{}_{}", s.name, model.muscles[mi].name),
                    q,
                    vec![mi],
                )
            })
            .collect(),
    }
}

/// The wrap surfaces fixed in `body` as OpenSim wrap objects.
fn wraps_of(model: &Model, body: usize) -> String {
    let mut out = String::new();
    for (si, s) in model
        .surfaces
        .iter()
        .enumerate()
        .filter(|(_, s)| s.body.0 == body)
    {
        let r: DMat3 = s.body_from_surface.matrix3;
        let (a, b, c) = glam::DQuat::from_mat3(&r).to_euler(EulerRot::XYZ);
        for (name, quadrant, _) in wrap_objects(model, si) {
            let place = format!(
                "<xyz_body_rotation>{a:?} {b:?} {c:?}</xyz_body_rotation>\n<translation>{}</translation>\n<quadrant>{quadrant}</quadrant>\n",
                m(s.body_from_surface.translation),
            );
            out += &match s.shape {
                Shape::Sphere { radius_mm } => format!(
                    "<WrapSphere name=\"{name}\">\n{place}<radius>{:?}</radius>\n</WrapSphere>\n",
                    radius_mm / 1000.0
                ),
                Shape::Cylinder {
                    radius_mm,
                    half_length_mm,
                } => format!(
                    "<WrapCylinder name=\"{name}\">\n{place}<radius>{:?}</radius>\n<length>{:?}</length>\n</WrapCylinder>\n",
                    radius_mm / 1000.0,
                    2.0 * half_length_mm / 1000.0
                ),
                Shape::Ellipsoid { radii_mm } => format!(
                    "<WrapEllipsoid name=\"{name}\">\n{place}<dimensions>{}</dimensions>\n</WrapEllipsoid>\n",
                    m(radii_mm)
                ),
            };
        }
    }
    out
}

/// Every muscle as a Millard2012EquilibriumMuscle with a rigid tendon.
fn muscles_xml(model: &Model, paths: PathMode) -> String {
    let neutral = crate::core::wrap::path::neutral_lengths_mm(model, paths);
    let mut out = String::new();
    for (i, mu) in model.muscles.iter().enumerate() {
        let mut points = String::new();
        for (k, p) in mu.points.iter().enumerate() {
            let p = &model.points[p.0];
            let _ = writeln!(
                points,
                "<PathPoint name=\"{}-P{}\"><socket_parent_frame>/bodyset/{}</socket_parent_frame><location>{}</location></PathPoint>",
                mu.name,
                k + 1,
                model.bodies[p.body.0].name,
                m(p.neutral_mm)
            );
        }
        let mut wraps = String::new();
        if paths == PathMode::Wrapped {
            for w in &mu.wraps {
                let objects = wrap_objects(model, w.surface.0);
                let Some((object, _, _)) = objects.iter().find(|o| o.2.contains(&i)) else {
                    continue;
                };
                let _ = writeln!(wraps, "<PathWrap name=\"{}-{object}\"><wrap_object>{object}</wrap_object><method>hybrid</method><range>-1 -1</range></PathWrap>", mu.name);
            }
        }
        let force = mu.pcsa_cm2.unwrap_or(0.0) * Stress::Table003.n_per_cm2();
        let fibre = (neutral.get(i).copied().unwrap_or(0.0) / 1000.0 - TENDON_SLACK_M).max(1e-3);
        let _ = write!(
            out,
            "<Millard2012EquilibriumMuscle name=\"{}\">\n<GeometryPath name=\"path\">\n<PathPointSet><objects>\n{points}</objects></PathPointSet>\n<PathWrapSet><objects>\n{wraps}</objects></PathWrapSet>\n</GeometryPath>\n<max_isometric_force>{force:?}</max_isometric_force>\n<optimal_fiber_length>{fibre:?}</optimal_fiber_length>\n<tendon_slack_length>{TENDON_SLACK_M:?}</tendon_slack_length>\n<pennation_angle_at_optimal>0</pennation_angle_at_optimal>\n<ignore_tendon_compliance>true</ignore_tendon_compliance>\n</Millard2012EquilibriumMuscle>\n",
            mu.name
        );
    }
    out
}

/// The model as an OpenSim 4 `.osim` document.
///
/// Returns: the file's text (`name`: the OpenSim model's name).
pub fn to_osim(model: &Model, name: &str, paths: PathMode) -> String {
    let head = model.points[model.head_load_point.0].body.0;
    let steps = steps(model);
    let mut bodies = body_xml("head_angles", Some((1e-3, DVec3::ZERO)), "");
    for (b, body) in model.bodies.iter().enumerate() {
        let mass = (b == head).then(|| {
            (
                model.head_weight_n / G_M_S2,
                model.points[model.head_load_point.0].neutral_mm,
            )
        });
        bodies += &body_xml(&body.name, mass, &wraps_of(model, b));
    }
    // The massless bodies between a joint's motions.
    for s in steps
        .iter()
        .filter(|s| !model.bodies.iter().any(|b| b.name == s.child))
    {
        bodies += &body_xml(&s.child, None, "");
    }
    let mut joints = head_angles_joint(model);
    joints += "<WeldJoint name=\"thorax_on_ground\">\n<socket_parent_frame>/ground</socket_parent_frame>\n<socket_child_frame>/bodyset/thorax</socket_child_frame>\n</WeldJoint>\n";
    let mut constraints = String::new();
    for s in &steps {
        let range = model.ranges[s.coupling.driver.index()];
        joints += &motion_joint(s, (range.min_deg, range.max_deg));
        constraints += &coupler(s.coupling, &s.coordinate);
    }
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<!-- Written by neckload export-osim: {label} (docs/model.md §OpenSim export). Frame: x ventral, y left, z cranial, origin O (C7's caudal-dorsal corner); metres, radians. -->\n<OpenSimDocument Version=\"40000\">\n<Model name=\"{name}\">\n<gravity>0 0 {g:?}</gravity>\n<length_units>meters</length_units>\n<force_units>N</force_units>\n<Ground name=\"ground\"/>\n<BodySet name=\"bodyset\"><objects>\n{bodies}</objects></BodySet>\n<JointSet name=\"jointset\"><objects>\n{joints}</objects></JointSet>\n<ConstraintSet name=\"constraintset\"><objects>\n{constraints}</objects></ConstraintSet>\n<ForceSet name=\"forceset\"><objects>\n{muscles}</objects></ForceSet>\n</Model>\n</OpenSimDocument>\n",
        label = model.name,
        g = -G_M_S2,
        muscles = muscles_xml(model, paths),
    )
}
