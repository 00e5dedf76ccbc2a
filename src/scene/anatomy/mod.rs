//! Procedural bones: each bone a smooth union of ellipsoids, capsules and
//! rounded boxes, placed from the model's own points (so a model file with
//! other coordinates moves the bones with them) and meshed once.
//!
//! Dimensions are those of an average adult (vertebral bodies about 15 mm
//! deep and 20 mm wide, the atlas ring about 45 mm across, a skull about
//! 190 mm long); they are drawing aids, not model data.

use glam::{Mat3, Vec3};

use super::mesher::{mesh_shape, Mesh};
use super::sdf::Shape;
use crate::core::model::{BodyId, Model};

/// A meshed bone (or bone group) fixed in one body.
#[derive(Debug, Clone)]
pub struct Bone {
    /// Short name shown on hover.
    pub name: &'static str,
    /// Anatomical label.
    pub label: &'static str,
    pub body: BodyId,
    pub shape: Shape,
    /// Mesh in neutral model coordinates (mm).
    pub mesh: Mesh,
}

/// Grid cell of the bone meshes, mm.
pub const BONE_CELL_MM: f32 = 1.6;
/// Grid cell for the large skull, mm.
pub const SKULL_CELL_MM: f32 = 2.6;

fn v(p: glam::DVec3) -> Vec3 {
    p.as_vec3()
}

/// A rotation whose z-axis is `up` and whose x-axis is as close to `fwd` as
/// possible.
fn frame(up: Vec3, fwd: Vec3) -> Mat3 {
    let z = up.try_normalize().unwrap_or(Vec3::Z);
    let y = z.cross(fwd).try_normalize().unwrap_or(Vec3::Y);
    let x = y.cross(z);
    Mat3::from_cols(x, y, z)
}

mod atlas;
mod axis;
mod skull;
mod thorax;
mod vertebra;

/// Builds every bone of the built-in anatomy from the model's points.
///
/// Returns: an empty list if the model lacks the points the anatomy is
/// placed by (a different model file); the physics does not depend on it.
pub fn build_bones(model: &Model) -> Vec<Bone> {
    let pt = |n: &str| model.point(n).map(|p| v(p.neutral_mm));
    let body = |n: &str| model.body_id(n);
    let needed = [
        "O", "E", "D", "C", "B", "A", "TC", "PB", "PO", "SL", "SR", "C1V", "C1DL", "C2VM", "C2VL",
        "C2VR", "C2DL", "ATRL", "ASCL", "ALC", "ASPL", "ASL",
    ];
    let (Some(thorax), Some(oe), Some(c2b), Some(c1b), Some(c0b)) = (
        Some(BodyId::GROUND),
        body("OE"),
        body("C2"),
        body("C1"),
        body("C0"),
    ) else {
        return Vec::new();
    };
    if needed.iter().any(|n| pt(n).is_none()) {
        return Vec::new();
    }
    let p = |n: &str| pt(n).unwrap_or(Vec3::ZERO);
    let mut bones = Vec::new();
    let mut push = |name, label, body, shape: Shape, cell| {
        let mesh = mesh_shape(&shape, cell);
        bones.push(Bone {
            name,
            label,
            body,
            shape,
            mesh,
        });
    };

    for (name, label, shape) in vertebra::lower_cervical(&p) {
        push(name, label, oe, shape, BONE_CELL_MM);
    }
    push(
        "C2",
        "axis C2 with the dens",
        c2b,
        axis::axis(&p),
        BONE_CELL_MM,
    );
    push("C1", "atlas C1", c1b, atlas::atlas(&p), BONE_CELL_MM);
    push(
        "skull",
        "skull C0 (cranium and mandible)",
        c0b,
        skull::skull(&p),
        SKULL_CELL_MM,
    );
    for (name, label, shape) in thorax::thorax(&p) {
        push(name, label, thorax, shape, BONE_CELL_MM);
    }
    bones
}
