//! What `neckload import-osim` accepts in an OpenSim model, as an
//! allow-list: every element under `<Model>` must be one it reads, one it
//! knows carries no mechanics (appearance, markers, credits), or a force or
//! constraint switched off (`appliesForce` / `isEnforced` false). Anything
//! else is an error naming the element at its `FILE:LINE:COL`, so nothing
//! is dropped silently.
//!
//! Behavior: [`nesting_depth`] runs on the text before it is parsed (a
//! document nested deeper than [`MAX_DEPTH`] is refused there, so that the
//! parser never recurses that deep); [`check_model`] walks `<Model>`.
//!
//! Example: a `<Thelen2003Muscle>` in the ForceSet, a `<WeldConstraint>`
//! in the ConstraintSet, or a `<fiber_damping>` inside a Millard muscle
//! each give `FILE:LINE:COL: <…> is not read by this importer …`.

use roxmltree::Node;

use super::osim_model::Located;

/// The deepest nesting of elements the importer reads (HYOID's is 11).
pub const MAX_DEPTH: usize = 64;

/// A ForceVelocityCurve's properties, in the order of the chain file's
/// `force_velocity`.
pub const FORCE_VELOCITY: [&str; 8] = [
    "concentric_slope_at_vmax",
    "concentric_slope_near_vmax",
    "isometric_slope",
    "eccentric_slope_at_vmax",
    "eccentric_slope_near_vmax",
    "max_eccentric_velocity_force_multiplier",
    "concentric_curviness",
    "eccentric_curviness",
];

/// The children `<Model>` may have.
const MODEL: &[&str] = &[
    "Ground",
    "gravity",
    "credits",
    "publications",
    "length_units",
    "force_units",
    "assembly_accuracy",
    "defaults",
    "BodySet",
    "JointSet",
    "ControllerSet",
    "ConstraintSet",
    "ForceSet",
    "MarkerSet",
    "ContactGeometrySet",
    "ProbeSet",
    "ComponentSet",
];

/// Element → the children it may have (`*` any, for what only names or
/// draws things).
const CHILDREN: &[(&str, &[&str])] = &[
    (
        "Body",
        &[
            "mass",
            "mass_center",
            "inertia",
            "attached_geometry",
            "FrameGeometry",
            "WrapObjectSet",
            "components",
        ],
    ),
    (
        "CustomJoint",
        &[
            "socket_parent_frame",
            "socket_child_frame",
            "coordinates",
            "frames",
            "SpatialTransform",
        ],
    ),
    (
        "WeldJoint",
        &["socket_parent_frame", "socket_child_frame", "frames"],
    ),
    ("coordinates", &["Coordinate"]),
    (
        "Coordinate",
        &[
            "default_value",
            "default_speed_value",
            "range",
            "clamped",
            "locked",
            "prescribed_function",
            "prescribed",
            "is_free_to_satisfy_constraints",
        ],
    ),
    ("frames", &["PhysicalOffsetFrame"]),
    (
        "PhysicalOffsetFrame",
        &[
            "socket_parent",
            "translation",
            "orientation",
            "FrameGeometry",
            "attached_geometry",
        ],
    ),
    ("SpatialTransform", &["TransformAxis"]),
    (
        "CoordinateCouplerConstraint",
        &[
            "isEnforced",
            "coupled_coordinates_function",
            "independent_coordinate_names",
            "dependent_coordinate_name",
            "scale_factor",
        ],
    ),
    (
        "Millard2012EquilibriumMuscle",
        &[
            "appliesForce",
            "GeometryPath",
            "max_isometric_force",
            "optimal_fiber_length",
            "tendon_slack_length",
            "pennation_angle_at_optimal",
            "max_contraction_velocity",
            "ignore_tendon_compliance",
            "ignore_activation_dynamics",
            "fiber_damping",
            "default_activation",
            "default_fiber_length",
            "activation_time_constant",
            "deactivation_time_constant",
            "minimum_activation",
            "maximum_pennation_angle",
            "ActiveForceLengthCurve",
            "ForceVelocityCurve",
            "FiberForceLengthCurve",
            "TendonForceLengthCurve",
        ],
    ),
    (
        "GeometryPath",
        &["PathPointSet", "PathWrapSet", "Appearance", "default_color"],
    ),
    ("PathPoint", &["socket_parent_frame", "location"]),
    (
        "ActiveForceLengthCurve",
        &[
            "min_norm_active_fiber_length",
            "transition_norm_fiber_length",
            "max_norm_active_fiber_length",
            "shallow_ascending_slope",
            "minimum_value",
        ],
    ),
    ("ForceVelocityCurve", &FORCE_VELOCITY),
    (
        "TendonForceLengthCurve",
        &[
            "strain_at_one_norm_force",
            "stiffness_at_one_norm_force",
            "norm_force_at_toe_end",
            "curviness",
        ],
    ),
    // Read only with its default properties (chain_muscles.rs refuses any).
    ("FiberForceLengthCurve", &[]),
    (
        "BushingForce",
        &[
            "appliesForce",
            "socket_frame1",
            "socket_frame2",
            "rotational_stiffness",
            "translational_stiffness",
            "rotational_damping",
            "translational_damping",
        ],
    ),
    ("Marker", &["*"]),
    ("attached_geometry", &["*"]),
    ("FrameGeometry", &["*"]),
    ("Appearance", &["*"]),
    ("Ground", &["*"]),
    ("credits", &["*"]),
    ("publications", &["*"]),
    ("defaults", &["*"]),
];

/// Each set: which objects it may hold (empty: none) and whether an object
/// of another kind may stand there switched off (its `appliesForce` or
/// `isEnforced` false).
const SETS: &[(&str, &[&str], Option<&str>)] = &[
    ("BodySet", &["Body"], None),
    ("JointSet", &["CustomJoint", "WeldJoint"], None),
    (
        "ForceSet",
        &["Millard2012EquilibriumMuscle", "BushingForce"],
        Some("appliesForce"),
    ),
    (
        "ConstraintSet",
        &["CoordinateCouplerConstraint"],
        Some("isEnforced"),
    ),
    ("MarkerSet", &["Marker"], None),
    ("PathPointSet", &["PathPoint"], None),
    ("ControllerSet", &[], None),
    ("ContactGeometrySet", &[], None),
    ("ProbeSet", &[], None),
    ("ComponentSet", &[], None),
    ("WrapObjectSet", &[], None),
    ("PathWrapSet", &[], None),
    ("components", &[], None),
];

/// Whether `n`'s child `flag` says `false` (a force that applies no force,
/// a constraint that is not enforced).
pub fn switched_off(n: Node, flag: &str) -> bool {
    n.children()
        .find(|c| c.has_tag_name(flag))
        .and_then(|c| c.text())
        .is_some_and(|t| t.trim() == "false")
}

/// Checks every element under `model` against the allow-list.
///
/// Returns: the first element it does not read, located.
pub fn check_model(model: Node, at: &dyn Fn(Node, String) -> Located) -> Result<(), Located> {
    for c in model.children().filter(Node::is_element) {
        let name = c.tag_name().name();
        if !MODEL.contains(&name) {
            return Err(at(c, not_read(name, "in <Model>")));
        }
        check_element(c, at)?;
    }
    Ok(())
}

fn not_read(name: &str, place: &str) -> String {
    format!(
        "<{name}> {place} is not read by this importer (docs/model.md §HYOID lists what it reads)"
    )
}

/// One element and everything in it.
fn check_element(n: Node, at: &dyn Fn(Node, String) -> Located) -> Result<(), Located> {
    let name = n.tag_name().name();
    if let Some((_, kinds, flag)) = SETS.iter().find(|s| s.0 == name) {
        return check_set(n, kinds, *flag, at);
    }
    let Some((_, allowed)) = CHILDREN.iter().find(|c| c.0 == name) else {
        // A leaf property or a function (a TransformAxis, a spline):
        // its readers check it where they read it.
        return Ok(());
    };
    if allowed.contains(&"*") {
        return Ok(());
    }
    for c in n.children().filter(Node::is_element) {
        let child = c.tag_name().name();
        if !allowed.contains(&child) {
            return Err(at(c, not_read(child, &format!("in <{name}>"))));
        }
        check_element(c, at)?;
    }
    Ok(())
}

fn check_set(
    set: Node,
    kinds: &[&str],
    flag: Option<&str>,
    at: &dyn Fn(Node, String) -> Located,
) -> Result<(), Located> {
    let set_name = set.tag_name().name();
    for c in set.children().filter(Node::is_element) {
        match c.tag_name().name() {
            "groups" => continue,
            "objects" => {}
            other => return Err(at(c, not_read(other, &format!("in <{set_name}>")))),
        }
        for o in c.children().filter(Node::is_element) {
            let kind = o.tag_name().name();
            if kinds.contains(&kind) {
                check_element(o, at)?;
            } else if flag.is_some_and(|f| switched_off(o, f)) {
                continue;
            } else {
                let hint = match flag {
                    Some(f) => format!(" (or set its <{f}> false to leave it out)"),
                    None => String::new(),
                };
                return Err(at(
                    o,
                    format!("{}{hint}", not_read(kind, &format!("in <{set_name}>"))),
                ));
            }
        }
    }
    Ok(())
}

/// The line and column (1-based) of the first element nested deeper than
/// `limit`, found by a scan of the text that does not recurse.
///
/// Returns: `None` when no element is that deep.
pub fn nesting_depth(text: &str, limit: usize) -> Option<(u32, u32)> {
    let b = text.as_bytes();
    let (mut i, mut depth) = (0usize, 0usize);
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &text[i..];
        let skip_to = |end: &str| rest.find(end).map_or(b.len(), |k| i + k + end.len());
        if rest.starts_with("<!--") {
            i = skip_to("-->");
        } else if rest.starts_with("<![CDATA[") {
            i = skip_to("]]>");
        } else if rest.starts_with("<?") || rest.starts_with("<!") {
            i = skip_to(">");
        } else if rest.starts_with("</") {
            depth = depth.saturating_sub(1);
            i = skip_to(">");
        } else {
            let end = skip_to(">");
            if !text[i..end].ends_with("/>") {
                depth += 1;
                if depth > limit {
                    return Some(line_col(text, i));
                }
            }
            i = end;
        }
    }
    None
}

fn line_col(text: &str, at: usize) -> (u32, u32) {
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let col = before.rfind('\n').map_or(at, |k| at - k - 1) + 1;
    (line as u32, col as u32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_is_found_without_recursion() {
        let deep = "<a>".repeat(100) + &"</a>".repeat(100);
        assert_eq!(nesting_depth(&deep, 64), Some((1, 64 * 3 + 1)));
        let flat = "<a><!-- <b><c> --><b/><c></c></a>";
        assert_eq!(nesting_depth(flat, 2), None);
    }
}
