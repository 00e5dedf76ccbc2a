//! Reading bone meshes: VTK PolyData XML (`.vtp`, ASCII data arrays, as
//! HYOID's `Geometry/` ships them) and STL (binary or ASCII, as the PyPI
//! package `myo-sim` ships them), into one welded triangle mesh.

use std::collections::BTreeMap;
use std::path::Path;

use glam::DVec3;

use super::ImportError;

/// A triangle mesh in the file's own units and frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RawMesh {
    pub positions: Vec<DVec3>,
    pub triangles: Vec<[u32; 3]>,
}

/// Reads a `.vtp` or `.stl` file (by its extension).
///
/// Behavior: polygons are split into fans; vertices at the same position
/// are welded; triangles with a repeated vertex are dropped.
///
/// Returns: an [`ImportError`] naming the file for an unreadable file, an
/// unknown extension or malformed data.
pub fn read_mesh(path: &Path) -> Result<RawMesh, ImportError> {
    let bytes =
        std::fs::read(path).map_err(|e| ImportError::at(path, format!("cannot read: {e}")))?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    let soup = match ext.to_ascii_lowercase().as_str() {
        "vtp" => read_vtp(&bytes).map_err(|m| ImportError::at(path, m))?,
        "stl" => read_stl(&bytes).map_err(|m| ImportError::at(path, m))?,
        _ => return Err(ImportError::at(path, "expected a .vtp or .stl mesh".into())),
    };
    Ok(weld(&soup))
}

/// Positions and polygons (each a list of position indices).
struct Soup {
    positions: Vec<DVec3>,
    polygons: Vec<Vec<u32>>,
}

/// VTK PolyData XML with ASCII arrays: `Points`, `connectivity`, `offsets`.
fn read_vtp(bytes: &[u8]) -> Result<Soup, String> {
    let text = std::str::from_utf8(bytes).map_err(|_| "not UTF-8 text".to_string())?;
    let doc = roxmltree::Document::parse(text).map_err(|e| format!("XML: {e}"))?;
    let piece = doc
        .descendants()
        .find(|n| n.has_tag_name("Piece"))
        .ok_or("no <Piece> in the PolyData")?;
    let array = |parent: &str, name: Option<&str>| -> Result<Vec<f64>, String> {
        let p = piece
            .children()
            .find(|n| n.has_tag_name(parent))
            .ok_or(format!("no <{parent}>"))?;
        let a = p
            .children()
            .filter(|n| n.has_tag_name("DataArray"))
            .find(|n| name.is_none() || n.attribute("Name") == name)
            .ok_or(format!("no DataArray {} in <{parent}>", name.unwrap_or("")))?;
        if a.attribute("format") != Some("ascii") {
            return Err("only ASCII DataArrays are read".into());
        }
        a.text()
            .unwrap_or("")
            .split_ascii_whitespace()
            .map(|t| t.parse::<f64>().map_err(|_| format!("bad number {t:?}")))
            .collect()
    };
    let pts = array("Points", None)?;
    let conn = array("Polys", Some("connectivity"))?;
    let offs = array("Polys", Some("offsets"))?;
    if pts.len() % 3 != 0 {
        return Err("Points is not a list of triples".into());
    }
    let positions: Vec<DVec3> = pts
        .chunks_exact(3)
        .map(|c| DVec3::new(c[0], c[1], c[2]))
        .collect();
    let mut polygons = Vec::with_capacity(offs.len());
    let mut start = 0usize;
    for &o in &offs {
        let end = o as usize;
        if end < start || end > conn.len() {
            return Err(format!(
                "polygon offset {end} out of order or past the connectivity"
            ));
        }
        let poly: Vec<u32> = conn[start..end].iter().map(|&i| i as u32).collect();
        if poly.iter().any(|&i| i as usize >= positions.len()) {
            return Err("a polygon names a point that does not exist".into());
        }
        polygons.push(poly);
        start = end;
    }
    Ok(Soup {
        positions,
        polygons,
    })
}

/// STL, binary (80-byte header, count, 50 bytes per facet) or ASCII.
fn read_stl(bytes: &[u8]) -> Result<Soup, String> {
    let mut positions = Vec::new();
    let mut polygons = Vec::new();
    let binary_len = |n: usize| 84 + 50 * n;
    let count = bytes
        .get(80..84)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize);
    if let Some(n) = count.filter(|&n| binary_len(n) == bytes.len()) {
        for f in 0..n {
            let at = 84 + 50 * f + 12;
            for v in 0..3 {
                let c = |k: usize| {
                    let o = at + 12 * v + 4 * k;
                    f32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]]) as f64
                };
                positions.push(DVec3::new(c(0), c(1), c(2)));
            }
            let b = 3 * f as u32;
            polygons.push(vec![b, b + 1, b + 2]);
        }
        return Ok(Soup {
            positions,
            polygons,
        });
    }
    let text =
        std::str::from_utf8(bytes).map_err(|_| "neither binary nor ASCII STL".to_string())?;
    if !text.trim_start().starts_with("solid") {
        return Err("neither binary nor ASCII STL".into());
    }
    let mut words = text.split_ascii_whitespace();
    let mut loop_start = 0u32;
    while let Some(w) = words.next() {
        if w == "outer" {
            loop_start = positions.len() as u32;
        } else if w == "vertex" {
            let mut c = [0.0; 3];
            for x in &mut c {
                let t = words.next().ok_or("a vertex with fewer than 3 numbers")?;
                *x = t.parse().map_err(|_| format!("bad number {t:?}"))?;
            }
            positions.push(DVec3::from_array(c));
        } else if w == "endloop" {
            polygons.push((loop_start..positions.len() as u32).collect());
        }
    }
    Ok(Soup {
        positions,
        polygons,
    })
}

/// Welds equal positions (to 1e-9 of the file's unit), fans the polygons
/// and drops degenerate triangles.
fn weld(s: &Soup) -> RawMesh {
    let key = |p: DVec3| {
        let q = |x: f64| (x * 1e9).round() as i64;
        (q(p.x), q(p.y), q(p.z))
    };
    let mut index: BTreeMap<(i64, i64, i64), u32> = BTreeMap::new();
    let mut m = RawMesh::default();
    let remap: Vec<u32> = s
        .positions
        .iter()
        .map(|&p| {
            *index.entry(key(p)).or_insert_with(|| {
                m.positions.push(p);
                m.positions.len() as u32 - 1
            })
        })
        .collect();
    for poly in &s.polygons {
        for k in 1..poly.len().saturating_sub(1) {
            let t = [
                remap[poly[0] as usize],
                remap[poly[k] as usize],
                remap[poly[k + 1] as usize],
            ];
            if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
                m.triangles.push(t);
            }
        }
    }
    m
}

/// Writes `m` as a binary STL (for tests and for exporting).
pub fn write_stl(m: &RawMesh) -> Vec<u8> {
    let mut out = vec![0u8; 80];
    out.extend_from_slice(&(m.triangles.len() as u32).to_le_bytes());
    for t in &m.triangles {
        let p = t.map(|i| m.positions[i as usize]);
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
        for v in std::iter::once(n).chain(p) {
            for c in v.to_array() {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}
