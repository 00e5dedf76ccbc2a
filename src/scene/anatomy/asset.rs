//! The bone assets: `assets/bones/bones.toml` (what each bone is, its body,
//! where its mesh lies in the blob, how it was registered) and
//! `assets/bones/bones.bin` (the meshes), both written by
//! `neckload import-bones` and embedded in the binary.
//!
//! The blob holds, per bone at its `offset`: `vertices` positions as three
//! little-endian u16 each (0…65535 spanning `lo_mm`…`hi_mm` per axis),
//! `vertices` ambient-occlusion bytes (0…255 for 0…1), then `triangles`
//! index triples as little-endian u16.

use serde::{Deserialize, Serialize};

use crate::core::error::{toml_error, ModelError};
use crate::scene::mesh::Mesh;

/// The manifest's schema version.
pub const BONES_SCHEMA: u32 = 1;

/// `assets/bones/bones.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    pub schema: u32,
    /// Where the meshes come from, in words.
    pub source: String,
    /// The licence file beside the manifest.
    pub licence: String,
    #[serde(rename = "bone")]
    pub bones: Vec<BoneEntry>,
    /// Every model point against the bones of its body.
    #[serde(rename = "point", default)]
    pub points: Vec<PointResidual>,
}

/// One bone of the manifest.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoneEntry {
    pub name: String,
    pub label: String,
    /// The model body the bone is fixed in.
    pub body: String,
    /// The HYOID 1.2 body that carries the mesh (placed by the chain model).
    pub osim_body: String,
    /// The source mesh file.
    pub mesh_file: String,
    pub offset: usize,
    pub vertices: usize,
    pub triangles: usize,
    /// Loop subdivision steps applied when the mesh is loaded.
    pub subdivide: u32,
    pub lo_mm: [f32; 3],
    pub hi_mm: [f32; 3],
    /// How it was placed: the registration, in words and numbers.
    pub registration: Registration,
}

/// The similarity that placed a bone (model = scale · R · mesh + t).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Registration {
    pub method: String,
    pub scale: f64,
    pub rotation_deg: f64,
    /// The rotation R as a unit quaternion (x, y, z, w).
    pub rotation_xyzw: [f64; 4],
    pub translation_mm: [f64; 3],
}

/// One model point against the bones of its body, as loaded (subdivided).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointResidual {
    pub name: String,
    pub body: String,
    /// The bone whose surface is nearest.
    pub nearest_bone: String,
    /// How the fit used it: "pair" (a mesh landmark), "surface", "inside",
    /// or "none" (not a bony point: see docs/model.md §Bones).
    pub role: String,
    /// Distance from the nearest surface of the body's bones, mm.
    pub distance_mm: f64,
    /// Whether the point lies within one of the body's bones.
    pub inside: bool,
}

/// Reads the manifest; a bad one is a `FILE:LINE:COL` error.
pub fn parse_manifest(text: &str, file: &str) -> Result<Manifest, ModelError> {
    let m: Manifest = toml::from_str(text).map_err(|e| toml_error(text, file, &e))?;
    if m.schema != BONES_SCHEMA {
        return Err(ModelError {
            file: file.to_string(),
            line: Some(1),
            column: Some(1),
            message: format!("bones schema {} is not {BONES_SCHEMA}", m.schema),
        });
    }
    Ok(m)
}

/// The byte length of one bone's mesh in the blob.
pub fn encoded_len(vertices: usize, triangles: usize) -> usize {
    vertices * 7 + triangles * 6
}

/// Decodes one bone's base mesh (before subdivision) from the blob.
///
/// Returns: an error naming the bone when the blob is too short or an index
/// points past the vertices.
pub fn decode(entry: &BoneEntry, blob: &[u8]) -> Result<Mesh, String> {
    let (nv, nt) = (entry.vertices, entry.triangles);
    let end = entry.offset + encoded_len(nv, nt);
    let bytes = blob
        .get(entry.offset..end)
        .ok_or_else(|| format!("bone {}: the blob ends before byte {end}", entry.name))?;
    let u16_at = |i: usize| u16::from_le_bytes([bytes[2 * i], bytes[2 * i + 1]]);
    let (lo, hi) = (entry.lo_mm, entry.hi_mm);
    let positions = (0..nv)
        .map(|v| {
            std::array::from_fn(|k| lo[k] + (hi[k] - lo[k]) * u16_at(3 * v + k) as f32 / 65535.0)
        })
        .collect();
    let ao = bytes[6 * nv..7 * nv]
        .iter()
        .map(|&b| b as f32 / 255.0)
        .collect();
    let tri = &bytes[7 * nv..];
    let mut indices = Vec::with_capacity(3 * nt);
    for i in 0..3 * nt {
        let ix = u16::from_le_bytes([tri[2 * i], tri[2 * i + 1]]) as u32;
        if ix as usize >= nv {
            return Err(format!(
                "bone {}: triangle {} names vertex {ix} of {nv}",
                entry.name,
                i / 3
            ));
        }
        indices.push(ix);
    }
    let mut m = Mesh {
        positions,
        normals: Vec::new(),
        ao,
        indices,
    };
    m.compute_normals();
    Ok(m)
}

/// Encodes a base mesh for the blob (the inverse of [`decode`]).
pub fn encode(mesh: &Mesh, lo: [f32; 3], hi: [f32; 3]) -> Vec<u8> {
    let mut out = Vec::with_capacity(encoded_len(mesh.positions.len(), mesh.triangle_count()));
    for p in &mesh.positions {
        for k in 0..3 {
            let span = (hi[k] - lo[k]).max(f32::MIN_POSITIVE);
            let q = ((p[k] - lo[k]) / span * 65535.0)
                .round()
                .clamp(0.0, 65535.0) as u16;
            out.extend_from_slice(&q.to_le_bytes());
        }
    }
    for i in 0..mesh.positions.len() {
        let a = mesh.ao.get(i).copied().unwrap_or(1.0);
        out.push((a.clamp(0.0, 1.0) * 255.0).round() as u8);
    }
    for &i in &mesh.indices {
        out.extend_from_slice(&(i as u16).to_le_bytes());
    }
    out
}
