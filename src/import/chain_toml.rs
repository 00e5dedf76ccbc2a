//! `neckload import-osim`: an OpenSim model (as `osim_model.rs` reads it)
//! written as a neckload chain model file (docs/model.md §HYOID), in this
//! model's frame (x ventral, y left, z cranial; mm) with its origin at the
//! centre of the lowest joint that moves. Deterministic: the same `.osim`
//! gives the same bytes (numbers in Rust's shortest round-trip form).

use std::collections::BTreeMap;
use std::fmt::Write as _;

use glam::{DAffine3, DMat3, DVec3};

use super::osim_model::{OsimJoint, OsimModel};
use super::toml_text::arr;
use super::{model_from_osim, MODEL_FROM_OSIM_AXES};

/// Each body's place in ground at the zero of every coordinate.
fn neutral_placements(m: &OsimModel) -> Result<BTreeMap<String, DAffine3>, String> {
    let mut placed = BTreeMap::from([("ground".to_string(), DAffine3::IDENTITY)]);
    let mut grew = true;
    while grew {
        grew = false;
        for j in &m.joints {
            if let (Some(&g), false) = (placed.get(&j.parent), placed.contains_key(&j.child)) {
                let motion = zero_motion(j);
                let frame = g * j.parent_from_frame * motion * j.child_from_frame.inverse();
                placed.insert(j.child.clone(), frame);
                grew = true;
            }
        }
    }
    match m.bodies.iter().find(|b| !placed.contains_key(&b.name)) {
        Some(b) => Err(format!(
            "body {} is not reached by a joint from ground",
            b.name
        )),
        None => Ok(placed),
    }
}

/// A CustomJoint's motion with every coordinate at zero (its constant
/// offsets only).
fn zero_motion(j: &OsimJoint) -> DAffine3 {
    let mut rot = DMat3::IDENTITY;
    let mut shift = DVec3::ZERO;
    for a in &j.axes {
        if a.rotation {
            rot *= DMat3::from_axis_angle(a.axis.normalize_or_zero(), a.offset);
        } else {
            shift += a.axis * a.offset;
        }
    }
    DAffine3::from_mat3_translation(rot, shift)
}

/// Does this joint move (a coordinate that is neither locked nor absent)?
fn moves(j: &OsimJoint) -> bool {
    j.axes.iter().any(|a| {
        a.coordinate
            .as_ref()
            .is_some_and(|c| !j.coordinates.iter().any(|k| &k.name == c && k.locked))
    })
}

/// Is `body` fixed in ground: reached from it only through joints that do
/// not move?
fn fixed(m: &OsimModel, body: &str) -> bool {
    if body == "ground" {
        return true;
    }
    m.joints
        .iter()
        .find(|j| j.child == body)
        .is_some_and(|j| !moves(j) && fixed(m, &j.parent))
}

/// Each moving joint's centre at neutral (model frame, mm), by its child.
fn joint_centres(
    m: &OsimModel,
    placed: &BTreeMap<String, DAffine3>,
    to_model: &dyn Fn(DVec3) -> DVec3,
) -> BTreeMap<String, DVec3> {
    m.joints
        .iter()
        .filter(|j| moves(j))
        .map(|j| {
            let at = (placed[&j.parent] * j.parent_from_frame).translation;
            (j.child.clone(), to_model(at))
        })
        .collect()
}

/// The compression axis of each moving joint (by its child body): the
/// normalised sum of the centre lines of the body below and the body above
/// (each from its own joint's centre to the next joint's centre up the
/// chain), or the one of them that exists — the mid-plane normal of the
/// disc between two end plates each normal to its body's centre line.
fn compression_axes(
    m: &OsimModel,
    placed: &BTreeMap<String, DAffine3>,
    to_model: &dyn Fn(DVec3) -> DVec3,
) -> BTreeMap<String, DVec3> {
    let centres = joint_centres(m, placed, to_model);
    let line = |body: &str| -> Option<DVec3> {
        let own = centres.get(body)?;
        let above = m
            .joints
            .iter()
            .find(|j| j.parent == body && centres.contains_key(&j.child))?;
        (centres[&above.child] - *own).try_normalize()
    };
    let mut out = BTreeMap::new();
    for j in m.joints.iter().filter(|j| moves(j)) {
        let sum = [line(&j.parent), line(&j.child)]
            .into_iter()
            .flatten()
            .fold(DVec3::ZERO, |a, b| a + b);
        if let Some(n) = sum.try_normalize() {
            out.insert(j.child.clone(), n);
        }
    }
    out
}

/// The model file's text for `m`, read from `file_name`.
///
/// Returns: the text, or what the chain format cannot hold (a
/// translation driven by a coordinate, a bushing with translational
/// stiffness, bushing frames not parallel at neutral).
pub fn chain_toml(m: &OsimModel, file_name: &str) -> Result<String, String> {
    let placed = neutral_placements(m)?;
    let base = m
        .joints
        .iter()
        .find(|j| moves(j) && !m.joints.iter().any(|k| k.child == j.parent && moves(k)))
        .ok_or("no joint moves")?;
    let origin_m = (placed[&base.parent] * base.parent_from_frame).translation;
    let to_model = |p_ground_m: DVec3| model_from_osim(p_ground_m - origin_m);
    let mut s = String::new();
    header(&mut s, m, file_name, origin_m);
    coordinates(&mut s, m)?;
    let axes = compression_axes(m, &placed, &to_model);
    for body in &m.bodies {
        body_table(&mut s, m, body, &placed, &to_model)?;
        if let Some(n) = axes.get(&body.name) {
            let _ = writeln!(
                s,
                "# The compression axis of its joint with its parent at neutral: the mean of\n\
                 # the two bodies' centre lines (joint centre to joint centre), the normal of\n\
                 # the disc's mid-plane as the 1991 model takes C2's and C7's from their axes\n\
                 # (docs/model.md §Joint frames).\ncompression_axis = {}",
                arr(*n)
            );
        }
    }
    for mu in &m.muscles {
        super::chain_muscles::muscle_table(&mut s, mu, &placed, &to_model)?;
    }
    for b in &m.bushings {
        bushing_table(&mut s, b, &placed)?;
    }
    Ok(s)
}

fn header(s: &mut String, m: &OsimModel, file_name: &str, origin_m: DVec3) {
    let g = MODEL_FROM_OSIM_AXES * m.gravity;
    let _ = write!(
        s,
        "# neckload model file (chain kind), written by `neckload import-osim {file_name}`:\n\
         # do not edit; edit the importer (src/import/) and regenerate.\n\
         # Units: mm, radians, kg, N. Frame: x ventral, y left, z cranial, origin\n\
         # the centre of the lowest joint that moves; every position is the\n\
         # neutral one (every coordinate zero). docs/model.md §HYOID.\n\
         # HYOID 1.2: Mortensen J, Vasavada A, Merryweather A (2018) PLOS ONE\n\
         # 13(6): e0199912. MIT licence, credit Jonathan Mortensen, University\n\
         # of Utah: assets/models/LICENSE-hyoid12.\n\n\
         schema = 1\n\
         kind = \"chain\"\n\
         name = \"HYOID 1.2 (Mortensen, Vasavada and Merryweather 2018)\"\n\
         source = \"OpenSim model {}, file {file_name}\"\n\
         # Where this file's origin lies in OpenSim's ground (x forward, y up,\n\
         # z right; m): p_model_mm = 1000 (x, -z, y) of (p_ground_m - this).\n\
         opensim_origin_m = {}\n\
         gravity_m_s2 = {}\n",
        m.name,
        arr(origin_m),
        arr(g),
    );
}

fn coordinates(s: &mut String, m: &OsimModel) -> Result<(), String> {
    let dependent: Vec<&str> = m.couplers.iter().map(|c| c.dependent.as_str()).collect();
    s.push_str("\n# The independent coordinates (OpenSim's names and ranges).\n");
    for j in &m.joints {
        for c in &j.coordinates {
            if c.locked || dependent.contains(&c.name.as_str()) {
                continue;
            }
            let _ = write!(
                s,
                "\n[[coordinate]]\nname = \"{}\"\nlabel = \"{}\"\nrange_rad = [{:?}, {:?}]\nsource = \"Coordinate {} of {} {}\"\n",
                c.name,
                coordinate_label(&c.name),
                c.range[0],
                c.range[1],
                c.name,
                j.kind,
                j.name
            );
        }
    }
    s.push_str(
        "\n# Dependent coordinates: each a linear function of one independent\n\
         # coordinate (a CoordinateCouplerConstraint's two-point spline).\n",
    );
    for c in &m.couplers {
        let _ = write!(
            s,
            "\n[[coupler]]\nname = \"{}\"\nindependent = \"{}\"\nslope = {:?}\noffset = {:?}\nsource = \"CoordinateCouplerConstraint {}: {}\"\n",
            c.dependent, c.independent, c.slope, c.offset, c.name, c.function_text
        );
    }
    Ok(())
}

/// What each of HYOID's independent coordinates does, in this model's
/// words (OpenSim: pitch about +z right, roll about +x forward, yaw about
/// +y up; the signs follow).
fn coordinate_label(name: &str) -> String {
    let (what, part) = match name.trim_end_matches(['1', '2']) {
        "pitch" => ("extension (+) / flexion (−)", ""),
        "roll" => ("lateral bending to the right (+)", ""),
        "yaw" => ("axial rotation to the left (+)", ""),
        _ => ("", ""),
    };
    let level = if name.ends_with('1') {
        "upper neck (C2–C1–skull)"
    } else {
        "lower neck (T1–C7 … C3–C2)"
    };
    format!("{level}: {what}{part}")
}

fn body_label(name: &str) -> String {
    match name {
        "spine" => "thoracic and lumbar spine (fixed)".into(),
        "ribcage" => "ribcage (fixed)".into(),
        "rscapula" => "right scapula (fixed)".into(),
        "lscapula" => "left scapula (fixed)".into(),
        "rclavicle" => "right clavicle (fixed)".into(),
        "lclavicle" => "left clavicle (fixed)".into(),
        "skull" => "skull".into(),
        "jaw" => "mandible (welded to the skull)".into(),
        n => match n.strip_prefix("cerv") {
            Some(k) => format!("C{k}"),
            None => n.to_string(),
        },
    }
}

fn body_table(
    s: &mut String,
    m: &OsimModel,
    body: &super::osim_model::OsimBody,
    placed: &BTreeMap<String, DAffine3>,
    to_model: &dyn Fn(DVec3) -> DVec3,
) -> Result<(), String> {
    let g = placed[&body.name];
    let axes = MODEL_FROM_OSIM_AXES * g.matrix3;
    let i = body.inertia;
    let inertia = DMat3::from_cols(
        DVec3::new(i[0], i[3], i[4]),
        DVec3::new(i[3], i[1], i[5]),
        DVec3::new(i[4], i[5], i[2]),
    );
    let im = axes * inertia * axes.transpose() * 1e6;
    let _ = write!(
        s,
        "\n[[body]]\nname = \"{}\"\nlabel = \"{}\"\n",
        body.name,
        body_label(&body.name)
    );
    let joint = m.joints.iter().find(|j| j.child == body.name);
    let mut source = format!("Body {}", body.name);
    if let Some(j) = joint.filter(|_| !fixed(m, &body.name)) {
        let _ = writeln!(s, "parent = \"{}\"", j.parent);
        let how = if moves(j) { "" } else { " (welded)" };
        source += &format!("; {} {}{how}", j.kind, j.name);
    } else if let Some(j) = joint {
        source += &format!(
            "; {} {} (fixed: welded or locked to ground)",
            j.kind, j.name
        );
    }
    let _ = write!(
        s,
        "mass_kg = {:?}\ncom_mm = {}\ninertia_kg_mm2 = [{:?}, {:?}, {:?}, {:?}, {:?}, {:?}]\n",
        body.mass_kg,
        arr(to_model(g.transform_point3(body.com_m))),
        im.x_axis.x,
        im.y_axis.y,
        im.z_axis.z,
        im.y_axis.x,
        im.z_axis.x,
        im.z_axis.y,
    );
    let _ = writeln!(
        s,
        "# OpenSim's frame of this body at neutral (its meshes and path points are in it).\nframe = {{ origin_mm = {}, x = {}, y = {}, z = {} }}",
        arr(to_model(g.translation)),
        arr(axes.x_axis),
        arr(axes.y_axis),
        arr(axes.z_axis)
    );
    if let Some(j) = joint.filter(|j| moves(j)) {
        joint_motions(s, j, placed, to_model)?;
    }
    let _ = writeln!(s, "source = \"{source}\"");
    Ok(())
}

fn joint_motions(
    s: &mut String,
    j: &OsimJoint,
    placed: &BTreeMap<String, DAffine3>,
    to_model: &dyn Fn(DVec3) -> DVec3,
) -> Result<(), String> {
    let frame = placed[&j.parent] * j.parent_from_frame;
    let centre = to_model(frame.translation);
    s.push_str("joint = [\n");
    for (k, a) in j.axes.iter().enumerate() {
        let Some(c) = &a.coordinate else {
            if a.offset != 0.0 {
                return Err(format!("joint {}: a constant offset is not read", j.name));
            }
            continue;
        };
        if !a.rotation {
            return Err(format!(
                "joint {}: a translation driven by {c} is not read",
                j.name
            ));
        }
        let dir = (MODEL_FROM_OSIM_AXES * frame.matrix3 * a.axis).normalize_or_zero();
        let _ = writeln!(
            s,
            "  {{ coordinate = \"{c}\", rotation = {{ through_mm = {}, direction = {} }}, scale = {:?}, offset = {:?}, source = \"{} axis {}\" }},",
            arr(centre),
            arr(dir),
            a.slope,
            a.offset,
            j.name,
            k + 1
        );
    }
    s.push_str("]\n");
    Ok(())
}

fn bushing_table(
    s: &mut String,
    b: &super::osim_model::OsimBushing,
    placed: &BTreeMap<String, DAffine3>,
) -> Result<(), String> {
    if b.translational_stiffness != DVec3::ZERO || b.translational_damping != DVec3::ZERO {
        return Err(format!(
            "bushing {}: translational stiffness and damping are not read",
            b.name
        ));
    }
    let (Some(f1), Some(f2)) = (placed.get(&b.frame1), placed.get(&b.frame2)) else {
        return Err(format!("bushing {}: its frames are not bodies", b.name));
    };
    if !f1.matrix3.abs_diff_eq(f2.matrix3, 1e-12) {
        return Err(format!(
            "bushing {}: its frames are not parallel at neutral",
            b.name
        ));
    }
    let axes = MODEL_FROM_OSIM_AXES * f1.matrix3;
    let _ = write!(
        s,
        "\n[[bushing]]\nname = \"{}\"\nparent = \"{}\"\nchild = \"{}\"\n# The bushing frame's x, y and z in this model's frame; its rotation is read\n# as body-fixed x-y-z angles of the child's frame in the parent's.\naxes = [{}, {}, {}]\nrotational_stiffness_nm_per_rad = {}\nrotational_damping_nm_s_per_rad = {}\nsource = \"BushingForce {}\"\n",
        b.name,
        b.frame1,
        b.frame2,
        arr(axes.x_axis),
        arr(axes.y_axis),
        arr(axes.z_axis),
        arr(b.rotational_stiffness),
        arr(b.rotational_damping),
        b.name
    );
    Ok(())
}
