//! Meshing a signed distance field by naive surface nets: one vertex in each
//! grid cell the surface crosses (the mean of the edge crossings), one quad
//! across each crossed grid edge. Smooth, watertight, and table-free.

use glam::Vec3;

use super::sdf::Shape;

/// A triangle mesh with per-vertex normals (model frame, mm).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub indices: Vec<u32>,
}

impl Mesh {
    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }
}

/// Meshes `shape` on a grid of cell size `cell_mm`.
///
/// Behavior: samples the field on a grid covering the shape's bounds,
/// places a vertex in every cell with a sign change and joins them with
/// quads; normals are the field's gradient.
///
/// Returns: an empty mesh if the shape is empty.
pub fn mesh_shape(shape: &Shape, cell_mm: f32) -> Mesh {
    let (lo, hi) = shape.bounds(2.0 * cell_mm);
    if !lo.is_finite() || !hi.is_finite() || cell_mm <= 0.0 {
        return Mesh::default();
    }
    let dims = ((hi - lo) / cell_mm).ceil() + Vec3::ONE;
    let (nx, ny, nz) = (dims.x as usize, dims.y as usize, dims.z as usize);
    if nx < 3 || ny < 3 || nz < 3 || nx * ny * nz > 50_000_000 {
        return Mesh::default();
    }
    let g = Grid {
        lo,
        cell_mm,
        n: [nx, ny, nz],
    };
    let field = sample_field(shape, &g);
    let mut mesh = Mesh::default();
    let cell_vertex = place_vertices(shape, &g, &field, &mut mesh);
    join_quads(&g, &field, &cell_vertex, &mut mesh);
    mesh
}

/// The sampling grid: `n` points per axis from `lo`, `cell_mm` apart.
struct Grid {
    lo: Vec3,
    cell_mm: f32,
    n: [usize; 3],
}

/// The signed distance at every grid point, sampled in a narrow band.
fn sample_field(shape: &Shape, g: &Grid) -> Vec<f32> {
    let (lo, cell_mm, [nx, ny, nz]) = (g.lo, g.cell_mm, g.n);
    let idx = |i: usize, j: usize, k: usize| (k * ny + j) * nx + i;
    let at = |i: usize, j: usize, k: usize| lo + Vec3::new(i as f32, j as f32, k as f32) * cell_mm;
    // Narrow band: one sample per block of BLOCK³ points; a block whose
    // centre is farther from the surface than its half-diagonal (with a
    // safety factor, the field being approximate) has one sign throughout
    // and is filled with that value; only blocks near the surface are
    // sampled point by point.
    const BLOCK: usize = 4;
    let half_diag = (BLOCK as f32) * cell_mm * 0.5 * 3f32.sqrt();
    let mut field = vec![0f32; nx * ny * nz];
    for bk in (0..nz).step_by(BLOCK) {
        for bj in (0..ny).step_by(BLOCK) {
            for bi in (0..nx).step_by(BLOCK) {
                let centre =
                    lo + Vec3::new(bi as f32 + 1.5, bj as f32 + 1.5, bk as f32 + 1.5) * cell_mm;
                let dc = shape.distance(centre);
                let far = dc.abs() > 1.5 * half_diag + cell_mm;
                for k in bk..(bk + BLOCK).min(nz) {
                    for j in bj..(bj + BLOCK).min(ny) {
                        for i in bi..(bi + BLOCK).min(nx) {
                            field[idx(i, j, k)] =
                                if far { dc } else { shape.distance(at(i, j, k)) };
                        }
                    }
                }
            }
        }
    }
    field
}

/// One vertex per crossed cell, at the mean of its edges' crossings;
/// returns each cell's vertex (u32::MAX where none).
fn place_vertices(shape: &Shape, g: &Grid, field: &[f32], mesh: &mut Mesh) -> Vec<u32> {
    let (lo, cell_mm, [nx, ny, nz]) = (g.lo, g.cell_mm, g.n);
    let idx = |i: usize, j: usize, k: usize| (k * ny + j) * nx + i;
    let at = |i: usize, j: usize, k: usize| lo + Vec3::new(i as f32, j as f32, k as f32) * cell_mm;
    // One vertex per crossed cell.
    let mut cell_vertex = vec![u32::MAX; nx * ny * nz];
    const CORNERS: [(usize, usize, usize); 8] = [
        (0, 0, 0),
        (1, 0, 0),
        (0, 1, 0),
        (1, 1, 0),
        (0, 0, 1),
        (1, 0, 1),
        (0, 1, 1),
        (1, 1, 1),
    ];
    const EDGES: [(usize, usize); 12] = [
        (0, 1),
        (2, 3),
        (4, 5),
        (6, 7),
        (0, 2),
        (1, 3),
        (4, 6),
        (5, 7),
        (0, 4),
        (1, 5),
        (2, 6),
        (3, 7),
    ];
    for k in 0..nz - 1 {
        for j in 0..ny - 1 {
            for i in 0..nx - 1 {
                let v: [f32; 8] = CORNERS.map(|(a, b, c)| field[idx(i + a, j + b, k + c)]);
                let inside = v.iter().filter(|d| **d < 0.0).count();
                if inside == 0 || inside == 8 {
                    continue;
                }
                let mut sum = Vec3::ZERO;
                let mut n = 0.0;
                for (a, b) in EDGES {
                    if (v[a] < 0.0) != (v[b] < 0.0) {
                        let t = v[a] / (v[a] - v[b]);
                        let pa = Vec3::new(
                            CORNERS[a].0 as f32,
                            CORNERS[a].1 as f32,
                            CORNERS[a].2 as f32,
                        );
                        let pb = Vec3::new(
                            CORNERS[b].0 as f32,
                            CORNERS[b].1 as f32,
                            CORNERS[b].2 as f32,
                        );
                        sum += pa + (pb - pa) * t;
                        n += 1.0;
                    }
                }
                let p = at(i, j, k) + sum / n * cell_mm;
                cell_vertex[idx(i, j, k)] = mesh.positions.len() as u32;
                mesh.positions.push(p.to_array());
                mesh.normals
                    .push(gradient(shape, p, cell_mm * 0.5).to_array());
            }
        }
    }
    cell_vertex
}

/// One quad per crossed edge, joining the four cells around it.
fn join_quads(g: &Grid, field: &[f32], cell_vertex: &[u32], mesh: &mut Mesh) {
    let [nx, ny, nz] = g.n;
    let idx = |i: usize, j: usize, k: usize| (k * ny + j) * nx + i;
    let quad = |cells: [usize; 4], flip: bool, mesh: &mut Mesh| {
        let q = cells.map(|c| cell_vertex[c]);
        if q.contains(&u32::MAX) {
            return;
        }
        let (a, b, c, d) = if flip {
            (q[0], q[3], q[2], q[1])
        } else {
            (q[0], q[1], q[2], q[3])
        };
        mesh.indices.extend_from_slice(&[a, b, c, a, c, d]);
    };
    for k in 1..nz - 1 {
        for j in 1..ny - 1 {
            for i in 1..nx - 1 {
                let here = field[idx(i, j, k)] < 0.0;
                if i + 1 < nx && here != (field[idx(i + 1, j, k)] < 0.0) {
                    quad(
                        [
                            idx(i, j - 1, k - 1),
                            idx(i, j, k - 1),
                            idx(i, j, k),
                            idx(i, j - 1, k),
                        ],
                        !here,
                        mesh,
                    );
                }
                if j + 1 < ny && here != (field[idx(i, j + 1, k)] < 0.0) {
                    quad(
                        [
                            idx(i - 1, j, k - 1),
                            idx(i - 1, j, k),
                            idx(i, j, k),
                            idx(i, j, k - 1),
                        ],
                        !here,
                        mesh,
                    );
                }
                if k + 1 < nz && here != (field[idx(i, j, k + 1)] < 0.0) {
                    quad(
                        [
                            idx(i - 1, j - 1, k),
                            idx(i, j - 1, k),
                            idx(i, j, k),
                            idx(i - 1, j, k),
                        ],
                        !here,
                        mesh,
                    );
                }
            }
        }
    }
}

/// The unit gradient of the field (outward normal) by central differences.
fn gradient(shape: &Shape, p: Vec3, h: f32) -> Vec3 {
    let dx = shape.distance(p + Vec3::X * h) - shape.distance(p - Vec3::X * h);
    let dy = shape.distance(p + Vec3::Y * h) - shape.distance(p - Vec3::Y * h);
    let dz = shape.distance(p + Vec3::Z * h) - shape.distance(p - Vec3::Z * h);
    Vec3::new(dx, dy, dz).try_normalize().unwrap_or(Vec3::Z)
}

#[cfg(test)]
mod tests {
    use super::super::sdf::Prim;
    use super::*;

    #[test]
    fn a_sphere_meshes_closed_with_outward_faces() {
        let mut s = Shape::default();
        s.add(
            Prim::ellipsoid(Vec3::new(1.0, 2.0, 3.0), Vec3::splat(10.0)),
            0.0,
        );
        let m = mesh_shape(&s, 1.0);
        assert!(m.triangle_count() > 500);
        let c = Vec3::new(1.0, 2.0, 3.0);
        for (p, n) in m.positions.iter().zip(&m.normals) {
            let p = Vec3::from_array(*p);
            assert!(
                ((p - c).length() - 10.0).abs() < 0.15,
                "vertex off the sphere: {p}"
            );
            assert!(Vec3::from_array(*n).dot((p - c) / 10.0) > 0.95);
        }
        // Every triangle faces outward (counter-clockwise seen from outside).
        for t in m.indices.chunks(3) {
            let [a, b, cc] = [t[0], t[1], t[2]].map(|i| Vec3::from_array(m.positions[i as usize]));
            let face = (b - a).cross(cc - a);
            assert!(face.dot((a + b + cc) / 3.0 - c) > 0.0, "inward triangle");
        }
        // Closed: every edge is shared by exactly two triangles.
        let mut edges = std::collections::HashMap::new();
        for t in m.indices.chunks(3) {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        assert!(edges.values().all(|n| *n == 2));
    }
}
