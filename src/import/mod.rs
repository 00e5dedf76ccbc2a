//! `neckload import-bones`: HYOID 1.2's bone meshes (`Geometry/*.vtp`,
//! placed by its `.osim` file) converted to this model's frame, registered
//! to its Table 2 points, with ambient occlusion baked, written to
//! `assets/bones/` (docs/model.md §Bones). Deterministic: the same input
//! gives the same bytes.

pub mod ao;
pub mod fit;
pub mod meshfile;
pub mod osim;
pub mod register;
pub mod table;
pub mod write;

use std::fmt;
use std::path::{Path, PathBuf};

use glam::{DMat3, DVec3};

pub use table::{BoneSpec, Group, BONES};

/// A file the importer could not use, with the reason.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ImportError {
    pub file: PathBuf,
    pub message: String,
}

impl ImportError {
    pub fn at(file: &Path, message: String) -> ImportError {
        ImportError {
            file: file.to_path_buf(),
            message,
        }
    }
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.file.display(), self.message)
    }
}

impl std::error::Error for ImportError {}

/// OpenSim's ground frame (x forward, y up, z right; metres) to this
/// model's (x ventral, y left, z cranial; mm).
pub fn model_from_osim(p_m: DVec3) -> DVec3 {
    DVec3::new(p_m.x, -p_m.z, p_m.y) * 1000.0
}

/// The rotation part of [`model_from_osim`].
pub const MODEL_FROM_OSIM_AXES: DMat3 = DMat3::from_cols(
    DVec3::new(1.0, 0.0, 0.0),
    DVec3::new(0.0, 0.0, 1.0),
    DVec3::new(0.0, -1.0, 0.0),
);
