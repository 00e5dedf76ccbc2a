//! The importers. `neckload import-osim`: an OpenSim model's mechanics
//! (`osim_model.rs`) written as a chain model file (`chain_toml.rs`,
//! `chain_muscles.rs`; docs/model.md §HYOID).
//!
//! `neckload import-bones`: HYOID 1.2's bone meshes (`Geometry/*.vtp`,
//! placed by its `.osim` file) converted to this model's frame, registered
//! to its Table 2 points, with ambient occlusion baked, written to
//! `assets/bones/` (docs/model.md §Bones). Deterministic: the same input
//! gives the same bytes.

pub mod ao;
pub mod chain_muscles;
pub mod chain_toml;
pub mod fit;
pub mod meshfile;
pub mod osim;
pub mod osim_doc;
pub mod osim_model;
pub mod osim_read;
pub mod osim_schema;
pub mod register;
pub mod table;
mod toml_text;
pub mod write;

use std::fmt;
use std::path::{Path, PathBuf};

use glam::{DMat3, DVec3};

pub use table::{BoneSpec, Group, BONES};

/// A file the importer could not use, with the reason.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ImportError {
    pub file: PathBuf,
    /// Line and column (1-based) in the file, where the problem has a place.
    pub line_col: Option<(u32, u32)>,
    pub message: String,
}

impl ImportError {
    pub fn at(file: &Path, message: String) -> ImportError {
        ImportError {
            file: file.to_path_buf(),
            line_col: None,
            message,
        }
    }

    /// A problem at a place in an XML file (`FILE:LINE:COL: message`).
    pub fn at_pos(file: &Path, pos: roxmltree::TextPos, message: String) -> ImportError {
        ImportError {
            file: file.to_path_buf(),
            line_col: Some((pos.row, pos.col)),
            message,
        }
    }
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line_col {
            Some((l, c)) => write!(f, "{}:{l}:{c}: {}", self.file.display(), self.message),
            None => write!(f, "{}: {}", self.file.display(), self.message),
        }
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

/// The chain model file's text for the OpenSim model at `path`
/// (`neckload import-osim`).
///
/// Returns: the text, or an [`ImportError`] naming the file, and the line
/// and column where the `.osim` holds what the chain format cannot.
pub fn import_osim(path: &Path) -> Result<String, ImportError> {
    import_osim_model(path).map(|(text, _)| text)
}

/// [`import_osim`], with the model the text loads as (the loader's checks
/// run once, here).
pub fn import_osim_model(
    path: &Path,
) -> Result<(String, crate::core::chain::model::ChainModel), ImportError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| ImportError::at(path, format!("cannot read: {e}")))?;
    if let Some((row, col)) = osim_schema::nesting_depth(&text, osim_schema::MAX_DEPTH) {
        return Err(ImportError::at_pos(
            path,
            roxmltree::TextPos { row, col },
            format!(
                "elements nested deeper than {} levels: this is not an OpenSim model",
                osim_schema::MAX_DEPTH
            ),
        ));
    }
    let doc = roxmltree::Document::parse(&text)
        .map_err(|e| ImportError::at_pos(path, e.pos(), format!("XML: {e}")))?;
    let model = osim_doc::read_model(&doc).map_err(|(p, m)| ImportError::at_pos(path, p, m))?;
    let file_name = path
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default();
    let text = chain_toml::chain_toml(&model, &file_name).map_err(|m| ImportError::at(path, m))?;
    // The reader checks what it reads; the loader's checks are the last
    // line (a failure here is a check the reader lacks).
    let model = crate::core::chain::model::ChainModel::from_toml(&text, "the written model file").map_err(|e| {
        ImportError::at(
            path,
            format!("the importer's output is refused by the loader ({e}): this .osim holds something the importer does not check yet; please report it"),
        )
    })?;
    Ok((text, model))
}
