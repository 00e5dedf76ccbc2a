//! The `[[muscle]]` tables of a chain model file: each muscle's group,
//! side and label (from HYOID's naming), its Millard2012 parameters and its
//! path points in this model's frame.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use glam::{DAffine3, DVec3};

use super::osim_model::OsimMuscle;
use super::toml_text::arr;

/// HYOID's muscle names by prefix: (prefix, group, label).
const MUSCLES: &[(&str, &str, &str)] = &[
    ("digastric_post", "hyoid", "digastric, posterior belly"),
    ("digastric_ant", "hyoid", "digastric, anterior belly"),
    ("Geniohyoid", "hyoid", "geniohyoid"),
    ("Mylohyoid_Post", "hyoid", "mylohyoid, posterior"),
    ("Mylohyoid_Ant", "hyoid", "mylohyoid, anterior"),
    ("Stylohyoid_Lat", "hyoid", "stylohyoid, lateral"),
    ("Stylohyoid_Med", "hyoid", "stylohyoid, medial"),
    ("Sterno_hyoid", "hyoid", "sternohyoid"),
    ("SternoThyroid", "hyoid", "sternothyroid"),
    ("Omo_hyoid", "hyoid", "omohyoid"),
    (
        "stern_mast",
        "sternocleidomastoid",
        "sternocleidomastoid, sternal head",
    ),
    (
        "cleid_mast",
        "sternocleidomastoid",
        "sternocleidomastoid, clavicular head to the mastoid",
    ),
    (
        "cleid_occ",
        "sternocleidomastoid",
        "sternocleidomastoid, clavicular head to the occiput",
    ),
    ("scalenus_ant", "scalenes", "scalenus anterior"),
    ("scalenus_med", "scalenes", "scalenus medius"),
    ("scalenus_post", "scalenes", "scalenus posterior"),
    ("long_cap_sklc4", "longus", "longus capitis (skull–C4)"),
    ("long_col_c1thx", "longus", "longus colli (C1–thorax)"),
    ("long_col_c1c5", "longus", "longus colli (C1–C5)"),
    ("long_col_c5thx", "longus", "longus colli (C5–thorax)"),
    ("trap_cl", "trapezius", "trapezius, clavicular part"),
    ("trap_acr", "trapezius", "trapezius, acromial part"),
    ("splen_cap_sklc6", "splenius", "splenius capitis (skull–C6)"),
    (
        "splen_cap_sklthx",
        "splenius",
        "splenius capitis (skull–thorax)",
    ),
    (
        "splen_cerv_c3thx",
        "splenius",
        "splenius cervicis (C3–thorax)",
    ),
    (
        "semi_cap_sklc5",
        "semispinalis",
        "semispinalis capitis (skull–C5)",
    ),
    (
        "semi_cap_sklthx",
        "semispinalis",
        "semispinalis capitis (skull–thorax)",
    ),
    (
        "semi_cerv_c3thx",
        "semispinalis",
        "semispinalis cervicis (C3–thorax)",
    ),
    ("levator_scap", "levator scapulae", "levator scapulae"),
    (
        "longissi_cap_sklc6",
        "longissimus",
        "longissimus capitis (skull–C6)",
    ),
    (
        "longissi_cerv_c4thx",
        "longissimus",
        "longissimus cervicis (C4–thorax)",
    ),
    (
        "iliocost_cerv_c5rib",
        "iliocostalis",
        "iliocostalis cervicis (C5–ribs)",
    ),
    (
        "rectcap_post_maj",
        "suboccipital",
        "rectus capitis posterior major",
    ),
    (
        "rectcap_post_min",
        "suboccipital",
        "rectus capitis posterior minor",
    ),
    ("obl_cap_sup", "suboccipital", "obliquus capitis superior"),
    ("obl_cap_inf", "suboccipital", "obliquus capitis inferior"),
];

/// `(group, label, side)` of a HYOID muscle name: the `_L` suffix is the
/// left side, no suffix the right.
fn describe(name: &str) -> Result<(&'static str, String, &'static str), String> {
    let (base, side) = match name.strip_suffix("_L") {
        Some(b) => (b, "left"),
        None => (name, "right"),
    };
    MUSCLES
        .iter()
        .find(|m| m.0 == base)
        .map(|m| (m.1, format!("{} ({side})", m.2), side))
        .ok_or_else(|| {
            format!("muscle {name} is not in the importer's table (src/import/chain_muscles.rs)")
        })
}

pub(super) fn muscle_table(
    s: &mut String,
    mu: &OsimMuscle,
    placed: &BTreeMap<String, DAffine3>,
    to_model: &dyn Fn(DVec3) -> DVec3,
) -> Result<(), String> {
    let (group, label, side) = describe(&mu.name)?;
    let mut points = Vec::new();
    for (body, loc) in &mu.path {
        let g = placed
            .get(body)
            .ok_or_else(|| format!("muscle {}: a path point on unknown body {body}", mu.name))?;
        points.push((body, to_model(g.transform_point3(*loc))));
    }
    let mean_y = points.iter().map(|p| p.1.y).sum::<f64>() / points.len() as f64;
    if (side == "left") != (mean_y > 0.0) {
        return Err(format!(
            "muscle {}: named {side} but its path lies on the other side",
            mu.name
        ));
    }
    let a = mu.active_force_length;
    let _ = write!(
        s,
        "\n[[muscle]]\nname = \"{}\"\nlabel = \"{label}\"\ngroup = \"{group}\"\nside = \"{side}\"\n\
         max_isometric_force_n = {:?}\noptimal_fibre_length_mm = {:?}\ntendon_slack_length_mm = {:?}\n\
         pennation_at_optimal_rad = {:?}\nminimum_activation = {:?}\n\
         # ActiveForceLengthCurve: min, transition and max normalised fibre length,\n\
         # shallow ascending slope, minimum value.\n\
         active_force_length = [{:?}, {:?}, {:?}, {:?}, {:?}]\npath = [\n",
        mu.name,
        mu.max_isometric_force_n,
        mu.optimal_fiber_length_m * 1000.0,
        mu.tendon_slack_length_m * 1000.0,
        mu.pennation_at_optimal_rad,
        mu.minimum_activation,
        a[0],
        a[1],
        a[2],
        a[3],
        a[4],
    );
    for (body, p) in points {
        let _ = writeln!(s, "  {{ body = \"{body}\", xyz_mm = {} }},", arr(p));
    }
    s.push_str("]\n");
    dynamics_lines(s, &mu.dynamics);
    let _ = writeln!(s, "source = \"Millard2012EquilibriumMuscle {}\"", mu.name);
    Ok(())
}

/// The properties only a forward simulation uses, as the `.osim` gives
/// them (OpenSim's defaults where it leaves one out).
fn dynamics_lines(s: &mut String, d: &super::osim_model::OsimMuscleDynamics) {
    let f = d.force_velocity;
    let _ = write!(
        s,
        "# Dynamics only (the statics use none of these): the tendon, Millard2012's\n\
         # time constants, damping and ForceVelocityCurve (concentric slope at and near\n\
         # v_max, isometric slope, eccentric slope at and near v_max, eccentric force\n\
         # multiplier, concentric and eccentric curviness).\n\
         tendon = \"{}\"\ntendon_strain_at_one_norm_force = {:?}\n\
         max_contraction_velocity_per_s = {:?}\nactivation_time_constant_s = {:?}\n\
         deactivation_time_constant_s = {:?}\nactivation_dynamics = {}\ndefault_activation = {:?}\n\
         fibre_damping = {:?}\nmaximum_pennation_rad = {:?}\n\
         force_velocity = [{:?}, {:?}, {:?}, {:?}, {:?}, {:?}, {:?}, {:?}]\n",
        if d.ignore_tendon_compliance {
            "rigid"
        } else {
            "compliant"
        },
        d.tendon_strain_at_one_norm_force,
        d.max_contraction_velocity,
        d.activation_time_constant,
        d.deactivation_time_constant,
        !d.ignore_activation_dynamics,
        d.default_activation,
        d.fiber_damping,
        d.maximum_pennation_angle,
        f[0],
        f[1],
        f[2],
        f[3],
        f[4],
        f[5],
        f[6],
        f[7],
    );
}
