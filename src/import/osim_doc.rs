//! Reading an OpenSim model document into [`OsimModel`] (`neckload
//! import-osim`): the allow-list first (`osim_schema.rs`), then each set's
//! objects, every number checked where it stands (`osim_read.rs`) and
//! every name a coupler, path point or bushing refers to looked up, each
//! error at the `.osim`'s own line and column.

use glam::{DAffine3, DVec3};
use roxmltree::{Document, Node};

use super::osim::{child_text, linear_function, xyz_body_fixed};
use super::osim_model::{
    Located, OsimAxis, OsimBody, OsimBushing, OsimCoordinate, OsimCoupler, OsimJoint, OsimModel,
    OsimMuscle, OsimMuscleDynamics,
};
use super::osim_read::{child, flag, number_at, numbers_at, vec3_at, vec3_in, Range};
use super::osim_schema::{check_model, switched_off, FORCE_VELOCITY};

type At<'a> = &'a dyn Fn(Node, String) -> Located;

/// Reads the mechanics of an OpenSim model document.
///
/// Returns: the model, or the first element it cannot represent or whose
/// value is out of range, with its position.
pub fn read_model(doc: &Document) -> Result<OsimModel, Located> {
    let at = |n: Node, m: String| (doc.text_pos_at(n.range().start), m);
    let model = doc
        .root_element()
        .descendants()
        .find(|n| n.has_tag_name("Model"))
        .ok_or_else(|| (doc.text_pos_at(0), "no <Model>".to_string()))?;
    check_model(model, &at)?;
    let mut out = OsimModel {
        name: model.attribute("name").unwrap_or_default().to_string(),
        gravity: vec3_at(model, "gravity", &at)?.unwrap_or(DVec3::ZERO),
        ..OsimModel::default()
    };
    for b in objects(model, "BodySet") {
        out.bodies.push(read_body(b, &at)?);
    }
    unique(objects(model, "BodySet"), "body", &at)?;
    for j in objects(model, "JointSet") {
        out.joints.push(read_joint(j, &at)?);
    }
    let frames = frame_names(&out);
    for c in objects(model, "ConstraintSet").filter(|c| !switched_off(*c, "isEnforced")) {
        out.couplers
            .push(read_coupler(c, &frames.coordinates, &at)?);
    }
    let forces = || objects(model, "ForceSet").filter(|f| !switched_off(*f, "appliesForce"));
    for m in forces().filter(|n| n.has_tag_name("Millard2012EquilibriumMuscle")) {
        out.muscles.push(read_muscle(m, &frames.bodies, &at)?);
    }
    unique(
        forces().filter(|n| n.has_tag_name("Millard2012EquilibriumMuscle")),
        "muscle",
        &at,
    )?;
    for b in forces().filter(|n| n.has_tag_name("BushingForce")) {
        out.bushings.push(read_bushing(b, &frames.bodies, &at)?);
    }
    Ok(out)
}

/// The element children of `model`'s `<set><objects>`.
fn objects<'a, 'i: 'a>(model: Node<'a, 'i>, set: &str) -> impl Iterator<Item = Node<'a, 'i>> {
    let set = model.children().find(|n| n.has_tag_name(set));
    set.into_iter()
        .flat_map(|s| s.children().filter(|n| n.has_tag_name("objects")))
        .flat_map(|o| o.children().filter(Node::is_element))
}

/// No two of `nodes` share a name.
fn unique<'a, 'i: 'a>(
    nodes: impl Iterator<Item = Node<'a, 'i>>,
    what: &str,
    at: &dyn Fn(Node, String) -> Located,
) -> Result<(), Located> {
    let mut seen = std::collections::BTreeSet::new();
    for n in nodes {
        if !seen.insert(name_of(n)) {
            return Err(at(n, format!("a second {what} named {:?}", name_of(n))));
        }
    }
    Ok(())
}

/// The names a coupler, a path point or a bushing may refer to.
struct Names {
    coordinates: Vec<String>,
    bodies: Vec<String>,
}

fn frame_names(m: &OsimModel) -> Names {
    Names {
        coordinates: m
            .joints
            .iter()
            .flat_map(|j| j.coordinates.iter().map(|c| c.name.clone()))
            .collect(),
        bodies: std::iter::once("ground".to_string())
            .chain(m.bodies.iter().map(|b| b.name.clone()))
            .collect(),
    }
}

fn name_of(n: Node) -> String {
    n.attribute("name").unwrap_or_default().to_string()
}

fn last_segment(path: &str) -> String {
    path.rsplit('/').next().unwrap_or_default().to_string()
}

/// The body a socket names (its last path segment), which must exist.
fn socket_body(n: Node, tag: &str, bodies: &[String], at: At) -> Result<String, Located> {
    let c = child(n, tag).ok_or_else(|| at(n, format!("no <{tag}>")))?;
    let body = last_segment(c.text().unwrap_or_default().trim());
    if bodies.contains(&body) {
        Ok(body)
    } else {
        Err(at(
            c,
            format!("<{tag}>: no body named {body:?} in the model"),
        ))
    }
}

fn read_body(b: Node, at: At) -> Result<OsimBody, Located> {
    let inertia = numbers_at(b, "inertia", Range::Finite, at)?.unwrap_or_default();
    let inertia: [f64; 6] = inertia.try_into().map_err(|_| {
        at(
            child(b, "inertia").unwrap_or(b),
            "<inertia> needs 6 numbers".into(),
        )
    })?;
    Ok(OsimBody {
        name: name_of(b),
        mass_kg: number_at(b, "mass", Range::NonNegative, None, at)?,
        com_m: vec3_at(b, "mass_center", at)?.unwrap_or(DVec3::ZERO),
        inertia,
    })
}

fn read_joint(j: Node, at: At) -> Result<OsimJoint, Located> {
    let name = name_of(j);
    let mut frames = Vec::new();
    for f in j
        .descendants()
        .filter(|n| n.has_tag_name("PhysicalOffsetFrame"))
    {
        let body = last_segment(&child_text(f, "socket_parent").unwrap_or_default());
        let t = vec3_at(f, "translation", at)?;
        let o = vec3_at(f, "orientation", at)?;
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
    let (child_body, child_from_frame) = pick("socket_child_frame")?;
    let coordinates: Vec<OsimCoordinate> = j
        .descendants()
        .filter(|n| n.has_tag_name("Coordinate"))
        .map(|c| read_coordinate(c, at))
        .collect::<Result<_, _>>()?;
    let mut axes = Vec::new();
    for ax in j.descendants().filter(|n| n.has_tag_name("TransformAxis")) {
        let a = read_axis(ax, at).map_err(|(p, e)| (p, format!("joint {name}: {e}")))?;
        // An axis driven by a coordinate names one of this joint's own.
        if let Some(c) = a.coordinate.as_ref() {
            if !coordinates.iter().any(|k| &k.name == c) {
                let place = child(ax, "coordinates").unwrap_or(ax);
                return Err(at(
                    place,
                    format!("joint {name}: no coordinate named {c:?} in its <coordinates>"),
                ));
            }
        }
        axes.push(a);
    }
    Ok(OsimJoint {
        name,
        kind: j.tag_name().name().to_string(),
        parent,
        parent_from_frame,
        child: child_body,
        child_from_frame,
        axes,
        coordinates,
    })
}

fn read_axis(ax: Node, at: At) -> Result<OsimAxis, Located> {
    let axis =
        vec3_at(ax, "axis", at)?.ok_or_else(|| at(ax, "a TransformAxis without an axis".into()))?;
    let coordinate = child_text(ax, "coordinates").and_then(|c| {
        let mut names = c.split_whitespace();
        names.next().map(str::to_string)
    });
    let f = ax
        .children()
        .find(|n| n.is_element() && n.attribute("name") == Some("function"))
        .ok_or_else(|| at(ax, "a TransformAxis without a function".into()))?;
    let (slope, offset) = linear_function(f).map_err(|e| at(f, e))?;
    Ok(OsimAxis {
        rotation: name_of(ax).starts_with("rotation"),
        axis,
        coordinate: if slope == 0.0 { None } else { coordinate },
        slope,
        offset,
    })
}

fn read_coordinate(c: Node, at: At) -> Result<OsimCoordinate, Located> {
    let range = numbers_at(c, "range", Range::Finite, at)?.unwrap_or_default();
    let place = child(c, "range").unwrap_or(c);
    let range: [f64; 2] = range
        .try_into()
        .map_err(|_| at(place, "<range> needs 2 numbers".into()))?;
    if range[0] >= range[1] {
        return Err(at(place, "<range> must be min < max".into()));
    }
    if flag(c, "prescribed", false, at)? {
        return Err(at(
            c,
            format!(
                "coordinate {}: a prescribed coordinate is not read by this importer",
                name_of(c)
            ),
        ));
    }
    Ok(OsimCoordinate {
        name: name_of(c),
        range,
        locked: flag(c, "locked", false, at)?,
    })
}

fn read_coupler(c: Node, coordinates: &[String], at: At) -> Result<OsimCoupler, Located> {
    let names = child(c, "independent_coordinate_names")
        .ok_or_else(|| at(c, "no <independent_coordinate_names>".into()))?;
    let mut list = names.text().unwrap_or_default().split_whitespace();
    let (Some(independent), None) = (list.next(), list.next()) else {
        return Err(at(
            names,
            "a coupler of other than one independent coordinate is not read".into(),
        ));
    };
    let known = |n: Node, name: &str| {
        if coordinates.iter().any(|k| k == name) {
            Ok(())
        } else {
            Err(at(
                n,
                format!("no coordinate named {name:?} in the model's joints"),
            ))
        }
    };
    known(names, independent)?;
    let dep = child(c, "dependent_coordinate_name")
        .ok_or_else(|| at(c, "no <dependent_coordinate_name>".into()))?;
    let dependent = dep.text().unwrap_or_default().trim().to_string();
    known(dep, &dependent)?;
    let f = c
        .children()
        .find(|n| n.has_tag_name("coupled_coordinates_function"))
        .and_then(|n| n.children().find(Node::is_element))
        .ok_or_else(|| at(c, "a coupler without a function".into()))?;
    let (slope, offset) = linear_function(f).map_err(|e| at(f, e))?;
    // OpenSim: dependent = scale_factor · f(independent).
    let scale = number_at(c, "scale_factor", Range::Finite, Some(1.0), at)?;
    let text = |tag: &str| child_text(f, tag).unwrap_or_default().trim().to_string();
    let scaled = if scale == 1.0 {
        String::new()
    } else {
        format!(", scale_factor {scale:?}")
    };
    Ok(OsimCoupler {
        name: name_of(c),
        dependent,
        independent: independent.to_string(),
        slope: scale * slope,
        offset: scale * offset,
        function_text: format!(
            "{} x = [{}], y = [{}]{scaled}",
            f.tag_name().name(),
            text("x"),
            text("y")
        ),
    })
}

fn read_muscle(m: Node, bodies: &[String], at: At) -> Result<OsimMuscle, Located> {
    let mut path = Vec::new();
    for p in m.descendants().filter(|n| n.has_tag_name("PathPoint")) {
        let body = socket_body(p, "socket_parent_frame", bodies, at)?;
        let loc = vec3_at(p, "location", at)?
            .ok_or_else(|| at(p, "a PathPoint without a location".into()))?;
        path.push((body, loc));
    }
    if path.len() < 2 {
        return Err(at(m, "a muscle path needs at least two points".into()));
    }
    let afl = child(m, "ActiveForceLengthCurve")
        .ok_or_else(|| at(m, "no <ActiveForceLengthCurve>".into()))?;
    // The chain model's passive curve is OpenSim's default one (every
    // HYOID muscle has it): a curve with its own properties would be read
    // wrongly, so it is refused.
    if let Some(ffl) = child(m, "FiberForceLengthCurve") {
        if let Some(p) = ffl.children().find(|c| c.is_element()) {
            return Err(at(p, format!(
                "<FiberForceLengthCurve> sets <{}>: this importer reads only OpenSim's default passive curve",
                p.tag_name().name()
            )));
        }
    }
    let num = |n: Node, tag: &str, range: Range, default: Option<f64>| {
        number_at(n, tag, range, default, at)
    };
    Ok(OsimMuscle {
        name: name_of(m),
        path,
        max_isometric_force_n: num(m, "max_isometric_force", Range::Positive, Some(1000.0))?,
        optimal_fiber_length_m: num(m, "optimal_fiber_length", Range::Positive, Some(0.1))?,
        tendon_slack_length_m: num(m, "tendon_slack_length", Range::Positive, Some(0.2))?,
        // Below π/2, as the chain file's check asks.
        pennation_at_optimal_rad: num(
            m,
            "pennation_angle_at_optimal",
            Range::Within(0.0, 1.5),
            Some(0.0),
        )?,
        minimum_activation: num(
            m,
            "minimum_activation",
            Range::Within(0.0, 0.99),
            Some(crate::core::chain::file::defaults::minimum_activation()),
        )?,
        active_force_length: read_active_curve(afl, at)?,
        dynamics: read_dynamics(m, at)?,
    })
}

/// An ActiveForceLengthCurve's five properties (OpenSim's defaults where
/// absent), checked as Millard 2012's curve needs them.
fn read_active_curve(afl: Node, at: At) -> Result<[f64; 5], Located> {
    let num = |tag: &str, d: f64| number_at(afl, tag, Range::Finite, Some(d), at);
    let v = [
        num("min_norm_active_fiber_length", 0.4441)?,
        num("transition_norm_fiber_length", 0.73)?,
        num("max_norm_active_fiber_length", 1.8123)?,
        num("shallow_ascending_slope", 0.8616)?,
        num("minimum_value", 0.1)?,
    ];
    if crate::core::chain::millard::ActiveForceLength::valid_parameters(v) {
        Ok(v)
    } else {
        Err(at(afl, "an ActiveForceLengthCurve needs 0 ≤ min_norm_active_fiber_length < transition_norm_fiber_length < 0.95, max_norm_active_fiber_length > 1.05, shallow_ascending_slope ≥ 0 and 0 ≤ minimum_value < 1 (Millard 2012's curve)".into()))
    }
}

/// A muscle's dynamic properties, OpenSim 4.6's defaults where absent
/// (Muscle.cpp, Millard2012EquilibriumMuscle.cpp, ForceVelocityCurve.cpp,
/// TendonForceLengthCurve.cpp).
fn read_dynamics(m: Node, at: At) -> Result<OsimMuscleDynamics, Located> {
    use crate::core::chain::file::defaults;
    let d = defaults::force_velocity();
    let mut force_velocity = d;
    if let Some(fv) = child(m, "ForceVelocityCurve") {
        for (k, tag) in FORCE_VELOCITY.iter().enumerate() {
            force_velocity[k] = number_at(fv, tag, Range::Finite, Some(d[k]), at)?;
        }
        if !crate::core::chain::millard::ForceVelocity::valid_parameters(force_velocity) {
            return Err(at(fv, "a ForceVelocityCurve needs 0 ≤ concentric_slope_at_vmax < concentric_slope_near_vmax ≤ 1 < isometric_slope, 0 ≤ eccentric_slope_at_vmax ≤ eccentric_slope_near_vmax < max_eccentric_velocity_force_multiplier − 1, that multiplier > 1 and both curvinesses within 0 … 1 (OpenSim's own checks)".into()));
        }
    }
    let tendon_strain = match child(m, "TendonForceLengthCurve") {
        Some(t) => number_at(
            t,
            "strain_at_one_norm_force",
            Range::Positive,
            Some(0.049),
            at,
        )?,
        None => 0.049,
    };
    let num = |tag: &str, range: Range, default: f64| number_at(m, tag, range, Some(default), at);
    Ok(OsimMuscleDynamics {
        ignore_tendon_compliance: flag(m, "ignore_tendon_compliance", false, at)?,
        max_contraction_velocity: num(
            "max_contraction_velocity",
            Range::Positive,
            defaults::max_contraction_velocity(),
        )?,
        activation_time_constant: num(
            "activation_time_constant",
            Range::Positive,
            defaults::activation_time_constant(),
        )?,
        deactivation_time_constant: num(
            "deactivation_time_constant",
            Range::Positive,
            defaults::deactivation_time_constant(),
        )?,
        ignore_activation_dynamics: flag(m, "ignore_activation_dynamics", false, at)?,
        default_activation: num(
            "default_activation",
            Range::Within(0.0, 1.0),
            defaults::default_activation(),
        )?,
        fiber_damping: num(
            "fiber_damping",
            Range::NonNegative,
            defaults::fibre_damping(),
        )?,
        maximum_pennation_angle: num(
            "maximum_pennation_angle",
            Range::Within(1e-9, std::f64::consts::FRAC_PI_2 - 1e-9),
            defaults::maximum_pennation(),
        )?,
        force_velocity,
        tendon_strain_at_one_norm_force: tendon_strain,
    })
}

fn read_bushing(b: Node, bodies: &[String], at: At) -> Result<OsimBushing, Located> {
    let v = |tag: &str| -> Result<DVec3, Located> {
        Ok(vec3_in(b, tag, Range::NonNegative, at)?.unwrap_or(DVec3::ZERO))
    };
    Ok(OsimBushing {
        name: name_of(b),
        frame1: socket_body(b, "socket_frame1", bodies, at)?,
        frame2: socket_body(b, "socket_frame2", bodies, at)?,
        rotational_stiffness: v("rotational_stiffness")?,
        translational_stiffness: v("translational_stiffness")?,
        rotational_damping: v("rotational_damping")?,
        translational_damping: v("translational_damping")?,
    })
}
