//! An OpenSim model's mechanics as `neckload import-osim` reads them:
//! coordinates, coordinate couplers, bodies (mass, centre of mass,
//! inertia), CustomJoints and WeldJoints, muscles with their path points
//! and Millard2012 parameters, bushings and gravity. OpenSim's own frame
//! and units (metres, radians); `chain_toml.rs` converts.
//!
//! What it reads is what HYOID 1.2 uses; anything else it meets (a
//! conditional path point, a wrap object, a spline of more than two
//! points, a coupler of several coordinates) is an error naming its line,
//! never silently dropped.

use roxmltree::{Document, Node};

use glam::{DAffine3, DVec3};

use super::osim::{child_text, linear_function, vec3, xyz_body_fixed};

/// A coordinate of a joint.
#[derive(Debug, Clone)]
pub struct OsimCoordinate {
    pub name: String,
    pub range: [f64; 2],
    pub locked: bool,
}

/// A CoordinateCouplerConstraint `dependent = slope · independent + offset`
/// (a two-point SimmSpline or a LinearFunction).
#[derive(Debug, Clone)]
pub struct OsimCoupler {
    pub name: String,
    pub dependent: String,
    pub independent: String,
    pub slope: f64,
    pub offset: f64,
    pub function_text: String,
}

/// One TransformAxis of a CustomJoint: `value = slope · coordinate + offset`
/// (a Constant has no coordinate and slope 0).
#[derive(Debug, Clone)]
pub struct OsimAxis {
    pub rotation: bool,
    pub axis: DVec3,
    pub coordinate: Option<String>,
    pub slope: f64,
    pub offset: f64,
}

/// A joint: parent and child body with the offset frames, and its axes
/// (empty for a WeldJoint).
#[derive(Debug, Clone)]
pub struct OsimJoint {
    pub name: String,
    pub kind: String,
    pub parent: String,
    pub parent_from_frame: DAffine3,
    pub child: String,
    pub child_from_frame: DAffine3,
    pub axes: Vec<OsimAxis>,
    pub coordinates: Vec<OsimCoordinate>,
}

#[derive(Debug, Clone)]
pub struct OsimBody {
    pub name: String,
    pub mass_kg: f64,
    pub com_m: DVec3,
    /// Ixx Iyy Izz Ixy Ixz Iyz about the centre of mass, body axes.
    pub inertia: [f64; 6],
}

#[derive(Debug, Clone)]
pub struct OsimMuscle {
    pub name: String,
    /// (body, location in the body frame, metres).
    pub path: Vec<(String, DVec3)>,
    pub max_isometric_force_n: f64,
    pub optimal_fiber_length_m: f64,
    pub tendon_slack_length_m: f64,
    pub pennation_at_optimal_rad: f64,
    /// The lowest activation (OpenSim's static optimisation bound).
    pub minimum_activation: f64,
    /// min, transition, max normalised active fibre length, shallow
    /// ascending slope, minimum value (ActiveForceLengthCurve).
    pub active_force_length: [f64; 5],
}

#[derive(Debug, Clone)]
pub struct OsimBushing {
    pub name: String,
    pub frame1: String,
    pub frame2: String,
    pub rotational_stiffness: DVec3,
    pub translational_stiffness: DVec3,
}

#[derive(Debug, Clone, Default)]
pub struct OsimModel {
    pub name: String,
    pub gravity: DVec3,
    pub bodies: Vec<OsimBody>,
    pub joints: Vec<OsimJoint>,
    pub couplers: Vec<OsimCoupler>,
    pub muscles: Vec<OsimMuscle>,
    pub bushings: Vec<OsimBushing>,
}

/// A problem at a line and column of the `.osim` text.
pub type Located = (roxmltree::TextPos, String);

/// Reads the mechanics of an OpenSim model document.
///
/// Returns: the model, or the first element it cannot represent, with
/// its position.
pub fn read_model(doc: &Document) -> Result<OsimModel, Located> {
    let at = |n: Node, m: String| (doc.text_pos_at(n.range().start), m);
    let model = doc
        .descendants()
        .find(|n| n.has_tag_name("Model"))
        .ok_or_else(|| (doc.text_pos_at(0), "no <Model>".to_string()))?;
    refuse_unsupported(doc, &at)?;
    let mut out = OsimModel {
        name: model.attribute("name").unwrap_or_default().to_string(),
        gravity: vec3(model, "gravity")
            .map_err(|e| at(model, e))?
            .unwrap_or(DVec3::ZERO),
        ..OsimModel::default()
    };
    for b in doc.descendants().filter(|n| n.has_tag_name("Body")) {
        out.bodies.push(read_body(b).map_err(|e| at(b, e))?);
    }
    for j in doc
        .descendants()
        .filter(|n| n.has_tag_name("CustomJoint") || n.has_tag_name("WeldJoint"))
    {
        out.joints.push(read_joint(j, &at)?);
    }
    for c in doc
        .descendants()
        .filter(|n| n.has_tag_name("CoordinateCouplerConstraint"))
    {
        out.couplers.push(read_coupler(c).map_err(|e| at(c, e))?);
    }
    for m in doc
        .descendants()
        .filter(|n| n.has_tag_name("Millard2012EquilibriumMuscle"))
    {
        out.muscles.push(read_muscle(m).map_err(|e| at(m, e))?);
    }
    for b in doc.descendants().filter(|n| n.has_tag_name("BushingForce")) {
        out.bushings.push(OsimBushing {
            name: name_of(b),
            frame1: last_segment(&child_text(b, "socket_frame1").unwrap_or_default()),
            frame2: last_segment(&child_text(b, "socket_frame2").unwrap_or_default()),
            rotational_stiffness: vec3(b, "rotational_stiffness")
                .map_err(|e| at(b, e))?
                .unwrap_or(DVec3::ZERO),
            translational_stiffness: vec3(b, "translational_stiffness")
                .map_err(|e| at(b, e))?
                .unwrap_or(DVec3::ZERO),
        });
    }
    Ok(out)
}

/// Elements whose mechanics the chain format cannot hold.
const UNSUPPORTED: &[&str] = &[
    "ConditionalPathPoint",
    "MovingPathPoint",
    "WrapCylinder",
    "WrapSphere",
    "WrapEllipsoid",
    "WrapTorus",
    "PathWrap",
    "PinJoint",
    "BallJoint",
    "FreeJoint",
    "UniversalJoint",
    "EllipsoidJoint",
    "PlanarJoint",
    "SliderJoint",
    "GimbalJoint",
];

/// The first element of [`UNSUPPORTED`] in the document, as an error.
fn refuse_unsupported(doc: &Document, at: &dyn Fn(Node, String) -> Located) -> Result<(), Located> {
    match doc
        .descendants()
        .find(|n| n.is_element() && UNSUPPORTED.contains(&n.tag_name().name()))
    {
        Some(n) => Err(at(
            n,
            format!("<{}> is not read by this importer", n.tag_name().name()),
        )),
        None => Ok(()),
    }
}

fn name_of(n: Node) -> String {
    n.attribute("name").unwrap_or_default().to_string()
}

fn last_segment(path: &str) -> String {
    path.rsplit('/').next().unwrap_or_default().to_string()
}

fn number(n: Node, tag: &str) -> Result<f64, String> {
    let t = child_text(n, tag).ok_or_else(|| format!("no <{tag}>"))?;
    t.trim()
        .parse()
        .map_err(|_| format!("bad number {t:?} in <{tag}>"))
}

fn read_body(b: Node) -> Result<OsimBody, String> {
    let inertia: Vec<f64> = child_text(b, "inertia")
        .unwrap_or_default()
        .split_whitespace()
        .map(|t| {
            t.parse()
                .map_err(|_| format!("bad number {t:?} in <inertia>"))
        })
        .collect::<Result<_, _>>()?;
    let inertia: [f64; 6] = inertia
        .try_into()
        .map_err(|_| "<inertia> needs 6 numbers".to_string())?;
    Ok(OsimBody {
        name: name_of(b),
        mass_kg: number(b, "mass")?,
        com_m: vec3(b, "mass_center")?.unwrap_or(DVec3::ZERO),
        inertia,
    })
}

fn read_joint(j: Node, at: &dyn Fn(Node, String) -> Located) -> Result<OsimJoint, Located> {
    let name = name_of(j);
    let mut frames = Vec::new();
    for f in j
        .descendants()
        .filter(|n| n.has_tag_name("PhysicalOffsetFrame"))
    {
        let body = last_segment(&child_text(f, "socket_parent").unwrap_or_default());
        let t = vec3(f, "translation").map_err(|e| at(f, e))?;
        let o = vec3(f, "orientation").map_err(|e| at(f, e))?;
        let frame = DAffine3::from_mat3_translation(
            xyz_body_fixed(o.unwrap_or(DVec3::ZERO)),
            t.unwrap_or(DVec3::ZERO),
        );
        frames.push((name_of(f), body, frame));
    }
    let pick = |tag: &str| {
        let n = child_text(j, tag).unwrap_or_default();
        frames
            .iter()
            .find(|f| f.0 == n)
            .map(|f| (f.1.clone(), f.2))
            .ok_or_else(|| at(j, format!("joint {name}: no frame {n:?} for {tag}")))
    };
    let (parent, parent_from_frame) = pick("socket_parent_frame")?;
    let (child, child_from_frame) = pick("socket_child_frame")?;
    let mut axes = Vec::new();
    for ax in j.descendants().filter(|n| n.has_tag_name("TransformAxis")) {
        axes.push(read_axis(ax).map_err(|e| at(ax, format!("joint {name}: {e}")))?);
    }
    let coordinates = j
        .descendants()
        .filter(|n| n.has_tag_name("Coordinate"))
        .map(|c| read_coordinate(c).map_err(|e| at(c, e)))
        .collect::<Result<_, _>>()?;
    Ok(OsimJoint {
        name,
        kind: j.tag_name().name().to_string(),
        parent,
        parent_from_frame,
        child,
        child_from_frame,
        axes,
        coordinates,
    })
}

fn read_axis(ax: Node) -> Result<OsimAxis, String> {
    let axis = vec3(ax, "axis")?.ok_or("a TransformAxis without an axis")?;
    let coordinate = child_text(ax, "coordinates").and_then(|c| {
        let mut names = c.split_whitespace();
        names.next().map(str::to_string)
    });
    let f = ax
        .children()
        .find(|n| n.is_element() && n.attribute("name") == Some("function"))
        .ok_or("a TransformAxis without a function")?;
    let (slope, offset) = linear_function(f)?;
    Ok(OsimAxis {
        rotation: name_of(ax).starts_with("rotation"),
        axis,
        coordinate: if slope == 0.0 { None } else { coordinate },
        slope,
        offset,
    })
}

fn read_coordinate(c: Node) -> Result<OsimCoordinate, String> {
    let range: Vec<f64> = child_text(c, "range")
        .unwrap_or_default()
        .split_whitespace()
        .map(|t| {
            t.parse()
                .map_err(|_| format!("bad number {t:?} in <range>"))
        })
        .collect::<Result<_, _>>()?;
    let range: [f64; 2] = range
        .try_into()
        .map_err(|_| "<range> needs 2 numbers".to_string())?;
    Ok(OsimCoordinate {
        name: name_of(c),
        range,
        locked: child_text(c, "locked").is_some_and(|t| t.trim() == "true"),
    })
}

fn read_coupler(c: Node) -> Result<OsimCoupler, String> {
    let independent = child_text(c, "independent_coordinate_names").unwrap_or_default();
    let mut names = independent.split_whitespace();
    let (Some(independent), None) = (names.next(), names.next()) else {
        return Err("a coupler of other than one independent coordinate is not read".into());
    };
    let f = c
        .children()
        .find(|n| n.has_tag_name("coupled_coordinates_function"))
        .and_then(|n| n.children().find(Node::is_element))
        .ok_or("a coupler without a function")?;
    let (slope, offset) = linear_function(f)?;
    let text = |tag: &str| child_text(f, tag).unwrap_or_default().trim().to_string();
    Ok(OsimCoupler {
        name: name_of(c),
        dependent: child_text(c, "dependent_coordinate_name")
            .unwrap_or_default()
            .trim()
            .to_string(),
        independent: independent.to_string(),
        slope,
        offset,
        function_text: format!(
            "{} x = [{}], y = [{}]",
            f.tag_name().name(),
            text("x"),
            text("y")
        ),
    })
}

fn read_muscle(m: Node) -> Result<OsimMuscle, String> {
    let mut path = Vec::new();
    for p in m.descendants().filter(|n| n.has_tag_name("PathPoint")) {
        let body = last_segment(&child_text(p, "socket_parent_frame").unwrap_or_default());
        let loc = vec3(p, "location")?.ok_or("a PathPoint without a location")?;
        path.push((body, loc));
    }
    if path.len() < 2 {
        return Err("a muscle path needs at least two points".into());
    }
    let afl = m
        .descendants()
        .find(|n| n.has_tag_name("ActiveForceLengthCurve"))
        .ok_or("no <ActiveForceLengthCurve>")?;
    // The chain model's passive curve is OpenSim's default one (every
    // HYOID muscle has it): a curve with its own properties would be read
    // wrongly, so it is refused.
    if let Some(ffl) = m
        .descendants()
        .find(|n| n.has_tag_name("FiberForceLengthCurve"))
    {
        if let Some(p) = ffl.children().find(|c| c.is_element()) {
            return Err(format!(
                "<FiberForceLengthCurve> sets <{}>: this importer reads only OpenSim's default passive curve",
                p.tag_name().name()
            ));
        }
    }
    Ok(OsimMuscle {
        name: name_of(m),
        path,
        max_isometric_force_n: number(m, "max_isometric_force")?,
        optimal_fiber_length_m: number(m, "optimal_fiber_length")?,
        tendon_slack_length_m: number(m, "tendon_slack_length")?,
        pennation_at_optimal_rad: number(m, "pennation_angle_at_optimal")?,
        minimum_activation: number(m, "minimum_activation").unwrap_or(0.0),
        active_force_length: [
            number(afl, "min_norm_active_fiber_length")?,
            number(afl, "transition_norm_fiber_length")?,
            number(afl, "max_norm_active_fiber_length")?,
            number(afl, "shallow_ascending_slope")?,
            number(afl, "minimum_value")?,
        ],
    })
}
