//! The bones: anatomical meshes of the HYOID 1.2 model (Mortensen et al.
//! 2018, MIT licence; `assets/bones/`), registered to this model's points
//! by `neckload import-bones` (docs/model.md §Bones) and embedded in the
//! binary. Loading decodes them, subdivides the coarse ones (Loop) and
//! computes smooth normals: no meshing at start-up.

pub mod asset;

use crate::core::error::ModelError;
use crate::core::model::{BodyId, Model};
use crate::scene::mesh::Mesh;
use glam::{Mat4, Quat, Vec3};

/// The embedded manifest and its name in messages.
pub const BONES_TOML: &str = include_str!("../../../assets/bones/bones.toml");
pub const BONES_TOML_NAME: &str = "assets/bones/bones.toml";
/// The embedded meshes.
pub const BONES_BIN: &[u8] = include_bytes!("../../../assets/bones/bones.bin");

/// A bone fixed in one body, meshed for drawing.
#[derive(Debug, Clone)]
pub struct Bone {
    /// Short name shown on hover.
    pub name: String,
    /// Anatomical label.
    pub label: String,
    pub body: BodyId,
    /// The HYOID 1.2 body the mesh belongs to (for the chain model).
    pub osim_body: String,
    /// The mesh's vertices (this model's neutral frame, mm) back in HYOID
    /// 1.2's neutral pose, model axes, mm from HYOID's ground: the inverse
    /// of the bone's registration.
    pub hyoid_from_mesh: Mat4,
    /// Mesh in neutral model coordinates (mm), subdivided for drawing.
    pub mesh: Mesh,
    /// The same before subdivision (a quarter or a sixteenth of the
    /// triangles), for software renderers.
    pub coarse: Mesh,
}

/// The built-in bones for `model`.
///
/// Returns: no bones if the model lacks a body they are fixed in (another
/// model file: the physics does not depend on them), or an error if the
/// embedded assets are broken (a build defect, reported with its place).
pub fn load_bones(model: &Model) -> Result<Vec<Bone>, ModelError> {
    load_from(model, BONES_TOML, BONES_TOML_NAME, BONES_BIN)
}

/// [`load_bones`] from a given manifest and blob.
pub fn load_from(
    model: &Model,
    toml: &str,
    file: &str,
    blob: &[u8],
) -> Result<Vec<Bone>, ModelError> {
    let manifest = asset::parse_manifest(toml, file)?;
    let mut bones = Vec::with_capacity(manifest.bones.len());
    for e in &manifest.bones {
        let Some(body) = model.body_id(&e.body) else {
            return Ok(Vec::new());
        };
        let mut mesh = asset::decode(e, blob).map_err(|message| ModelError {
            file: file.to_string(),
            line: None,
            column: None,
            message,
        })?;
        let coarse = mesh.clone();
        for _ in 0..e.subdivide.min(3) {
            mesh = mesh.loop_subdivide();
        }
        bones.push(Bone {
            name: e.name.clone(),
            label: e.label.clone(),
            body,
            osim_body: e.osim_body.clone(),
            hyoid_from_mesh: unregister(&e.registration),
            mesh,
            coarse,
        });
    }
    Ok(bones)
}

/// The inverse of a registration `model = s · R · mesh + t`:
/// `mesh = Rᵀ (model − t) / s`.
fn unregister(r: &asset::Registration) -> Mat4 {
    let [x, y, z, w] = r.rotation_xyzw.map(|v| v as f32);
    let rotation = Quat::from_xyzw(x, y, z, w);
    let t = Vec3::from_array(r.translation_mm.map(|v| v as f32));
    Mat4::from_scale(Vec3::splat(1.0 / r.scale as f32))
        * Mat4::from_quat(rotation.inverse())
        * Mat4::from_translation(-t)
}

/// The built-in bones, or none (with the reason logged once) if the
/// embedded assets cannot be read.
pub fn build_bones(model: &Model) -> Vec<Bone> {
    match load_bones(model) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("neckload: no bones drawn: {e}");
            Vec::new()
        }
    }
}
