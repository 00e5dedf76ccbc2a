//! Which HYOID mesh becomes which bone of which body, and how each group
//! of bones is registered (docs/model.md §Bones gives the reasons).

/// How a group of bones is placed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    /// Skull and mandible (body C0): B on HYOID's C0–C1 joint centre; PO,
    /// SL, SR and PB on the surface; TC and A within.
    Skull,
    /// The atlas C1: B and C on HYOID's C0–C1 and C1–C2 joint centres; C1V,
    /// C1M, C1DL and C1DR on the surface.
    Atlas,
    /// The axis C2: C on HYOID's C1–C2 joint centre, E on its C2–C3 disc;
    /// the C2V and C2D points on the surface; D within.
    Axis,
    /// C3–C7 on the link OE: HYOID's C7–T1 centre and C2–C3 disc onto O
    /// and E (a sagittal rotation and a length scale for the positions),
    /// each vertebra at the skull's scale about its lower joint centre.
    Column,
    /// The thorax (T1 and below, ribs, shoulder girdle): HYOID's C7–T1
    /// joint centre onto O, at the skull's scale, unrotated.
    Thorax,
}

/// One bone to import.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BoneSpec {
    pub name: &'static str,
    pub label: &'static str,
    /// The model body it is fixed in.
    pub body: &'static str,
    /// The HYOID body that carries the mesh.
    pub osim_body: &'static str,
    pub mesh_file: &'static str,
    pub group: Group,
    /// The HYOID joint below the bone (Column: the centre it is sized about).
    pub lower_joint: &'static str,
    /// Loop subdivision steps when loaded (the coarse vertebrae twice).
    pub subdivide: u32,
}

// Eight fields, each named at the call by its position in the table below:
// a constructor keeps the table one line per bone.
#[allow(clippy::too_many_arguments)]
const fn bone(
    name: &'static str,
    label: &'static str,
    body: &'static str,
    osim_body: &'static str,
    mesh_file: &'static str,
    group: Group,
    lower_joint: &'static str,
    subdivide: u32,
) -> BoneSpec {
    BoneSpec {
        name,
        label,
        body,
        osim_body,
        mesh_file,
        group,
        lower_joint,
        subdivide,
    }
}

/// Every bone, from the head down.
pub const BONES: [BoneSpec; 15] = [
    bone(
        "skull",
        "skull C0 (cranium)",
        "C0",
        "skull",
        "skull.vtp",
        Group::Skull,
        "aux1jnt",
        1,
    ),
    bone(
        "mandible",
        "mandible (fixed to the skull)",
        "C0",
        "jaw",
        "jaw.vtp",
        Group::Skull,
        "aux1jnt",
        1,
    ),
    bone(
        "C1",
        "atlas C1",
        "C1",
        "cerv1",
        "cerv1.vtp",
        Group::Atlas,
        "aux2jnt",
        2,
    ),
    bone(
        "C2",
        "axis C2 with the dens",
        "C2",
        "cerv2",
        "cerv2.vtp",
        Group::Axis,
        "aux3jnt",
        2,
    ),
    bone(
        "C3",
        "C3 (link OE)",
        "OE",
        "cerv3",
        "cerv3.vtp",
        Group::Column,
        "aux4jnt",
        2,
    ),
    bone(
        "C4",
        "C4 (link OE)",
        "OE",
        "cerv4",
        "cerv4.vtp",
        Group::Column,
        "aux5jnt",
        2,
    ),
    bone(
        "C5",
        "C5 (link OE)",
        "OE",
        "cerv5",
        "cerv5.vtp",
        Group::Column,
        "aux6jnt",
        2,
    ),
    bone(
        "C6",
        "C6 (link OE)",
        "OE",
        "cerv6",
        "cerv6.vtp",
        Group::Column,
        "aux7jnt",
        2,
    ),
    bone(
        "C7",
        "C7 (link OE)",
        "OE",
        "cerv7",
        "rotatedcerv7.vtp",
        Group::Column,
        "auxt1jnt",
        2,
    ),
    bone(
        "thoracic spine",
        "thoracic spine T1–T12",
        "thorax",
        "spine",
        "tlspine.vtp",
        Group::Thorax,
        "auxt1jnt",
        0,
    ),
    bone(
        "ribcage",
        "ribs and sternum",
        "thorax",
        "ribcage",
        "ribcage.vtp",
        Group::Thorax,
        "auxt1jnt",
        0,
    ),
    bone(
        "left clavicle",
        "left clavicle",
        "thorax",
        "lclavicle",
        "lclavicle.vtp",
        Group::Thorax,
        "auxt1jnt",
        2,
    ),
    bone(
        "right clavicle",
        "right clavicle",
        "thorax",
        "rclavicle",
        "rclavicle.vtp",
        Group::Thorax,
        "auxt1jnt",
        2,
    ),
    bone(
        "left scapula",
        "left scapula",
        "thorax",
        "lscapula",
        "lscapula.vtp",
        Group::Thorax,
        "auxt1jnt",
        1,
    ),
    bone(
        "right scapula",
        "right scapula",
        "thorax",
        "rscapula",
        "rscapula.vtp",
        Group::Thorax,
        "auxt1jnt",
        1,
    ),
];

/// HYOID's joint centres the groups are registered by.
pub const C2_C3: &str = "aux3jnt";
pub const C7_T1: &str = "auxt1jnt";

/// What each model point asks of its body's fit: (point, role), role one of
/// "pair:LANDMARK" (a HYOID joint centre, or the C2–C3 disc of
/// `register::DISC_C2_C3`), "surface", "inside", "none" (not a bony point).
pub const POINT_ROLES: [(&str, &str); 29] = [
    ("O", "pair:auxt1jnt"),
    ("ATRL", "none"),
    ("ATRR", "none"),
    ("ASCL", "none"),
    ("ASCR", "none"),
    ("ALC", "none"),
    ("ASPL", "none"),
    ("ASPR", "none"),
    ("ASL", "none"),
    ("ASR", "none"),
    ("E", "pair:disc:C2-C3"),
    ("D", "inside"),
    ("C", "pair:aux2jnt"),
    ("C2VL", "surface"),
    ("C2VR", "surface"),
    ("C2VM", "surface"),
    ("C2DL", "surface"),
    ("C2DR", "surface"),
    ("C1V", "surface"),
    ("C1M", "surface"),
    ("C1DL", "surface"),
    ("C1DR", "surface"),
    ("B", "pair:aux1jnt"),
    ("A", "inside"),
    ("TC", "inside"),
    ("PB", "surface"),
    ("PO", "surface"),
    ("SL", "surface"),
    ("SR", "surface"),
];
