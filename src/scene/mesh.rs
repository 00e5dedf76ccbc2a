//! Triangle meshes for drawing: positions, smooth normals and per-vertex
//! ambient occlusion, with Loop subdivision for the coarse bone meshes.

use std::collections::BTreeMap;

use glam::Vec3;

/// A triangle mesh with per-vertex normals (model frame, mm).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    /// Ambient occlusion per vertex, 0 (dark) to 1 (open); empty means 1.
    pub ao: Vec<f32>,
    pub indices: Vec<u32>,
}

impl Mesh {
    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The positions as vectors (for parry3d's triangle meshes).
    pub fn points(&self) -> Vec<Vec3> {
        self.positions
            .iter()
            .map(|p| Vec3::from_array(*p))
            .collect()
    }

    /// The triangles as index triples.
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        self.indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect()
    }

    /// Area-weighted vertex normals of the welded mesh (smooth shading).
    pub fn compute_normals(&mut self) {
        let mut n = vec![Vec3::ZERO; self.positions.len()];
        for t in self.indices.chunks_exact(3) {
            let [a, b, c] =
                [t[0], t[1], t[2]].map(|i| Vec3::from_array(self.positions[i as usize]));
            // The cross product's length is twice the area: area weighting.
            let f = (b - a).cross(c - a);
            for &i in t {
                n[i as usize] += f;
            }
        }
        self.normals = n
            .into_iter()
            .map(|v| v.normalize_or(Vec3::Z).to_array())
            .collect();
    }

    /// One step of Loop subdivision (Loop 1987): each triangle into four;
    /// new edge points 3/8 of the edge's ends and 1/8 of the opposite
    /// corners, old points moved by Warren's weights. Boundary and
    /// non-manifold edges take their midpoint and keep their end points, so
    /// open meshes keep their outline. Ambient occlusion is subdivided with
    /// the positions; normals are recomputed.
    pub fn loop_subdivide(&self) -> Mesh {
        let attrs = self.attrs();
        let (edges, ring) = self.topology();
        let mut out = vertex_points(&attrs, &edges, &ring);
        let edge_vertex = edge_points(&attrs, &edges, &mut out);
        let mid = |a: u32, b: u32| edge_vertex.get(&(a.min(b), a.max(b))).copied().unwrap_or(a);
        let mut indices = Vec::with_capacity(self.indices.len() * 4);
        for t in self.indices.chunks_exact(3) {
            let (a, b, c) = (t[0], t[1], t[2]);
            let (ab, bc, ca) = (mid(a, b), mid(b, c), mid(c, a));
            indices.extend_from_slice(&[a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca]);
        }
        let mut m = Mesh {
            positions: out.iter().map(|v| [v[0], v[1], v[2]]).collect(),
            normals: Vec::new(),
            ao: out.iter().map(|v| v[3]).collect(),
            indices,
        };
        m.compute_normals();
        m
    }

    /// Position and occlusion of each vertex, as one 4-vector.
    fn attrs(&self) -> Vec<Attr> {
        (0..self.positions.len())
            .map(|i| {
                let p = self.positions[i];
                [p[0], p[1], p[2], self.ao.get(i).copied().unwrap_or(1.0)]
            })
            .collect()
    }

    /// Each edge (low, high) with its opposite corners, and each vertex's
    /// neighbours.
    fn topology(&self) -> (Edges, Vec<Vec<u32>>) {
        let mut edges = Edges::new();
        let mut ring: Vec<Vec<u32>> = vec![Vec::new(); self.positions.len()];
        for t in self.indices.chunks_exact(3) {
            for k in 0..3 {
                let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
                edges.entry((a.min(b), a.max(b))).or_default().push(c);
                for (x, y) in [(a, b), (b, a)] {
                    if !ring[x as usize].contains(&y) {
                        ring[x as usize].push(y);
                    }
                }
            }
        }
        (edges, ring)
    }
}

/// A vertex's position and occlusion.
type Attr = [f32; 4];
/// Each edge (low, high) with the corners opposite it.
type Edges = BTreeMap<(u32, u32), Vec<u32>>;

/// The old vertices moved by Warren's weights; boundary and non-manifold
/// ones (and those with fewer than 3 neighbours) stay.
fn vertex_points(attrs: &[Attr], edges: &Edges, ring: &[Vec<u32>]) -> Vec<Attr> {
    let on_boundary = |i: u32| {
        ring[i as usize].iter().any(|&j| {
            edges
                .get(&(i.min(j), i.max(j)))
                .is_none_or(|o| o.len() != 2)
        })
    };
    (0..attrs.len() as u32)
        .map(|i| {
            let n = ring[i as usize].len();
            if n < 3 || on_boundary(i) {
                return attrs[i as usize];
            }
            let beta = if n == 3 {
                3.0 / 16.0
            } else {
                3.0 / (8.0 * n as f32)
            };
            let mut v = attrs[i as usize].map(|x| x * (1.0 - n as f32 * beta));
            for &j in &ring[i as usize] {
                for (vk, ak) in v.iter_mut().zip(attrs[j as usize]) {
                    *vk += beta * ak;
                }
            }
            v
        })
        .collect()
}

/// One new vertex per edge, appended to `out`: 3/8 of the ends and 1/8 of
/// the opposite corners, or the midpoint of a boundary edge.
fn edge_points(attrs: &[Attr], edges: &Edges, out: &mut Vec<Attr>) -> BTreeMap<(u32, u32), u32> {
    let mut edge_vertex = BTreeMap::new();
    for (&(a, b), opp) in edges {
        let (pa, pb) = (attrs[a as usize], attrs[b as usize]);
        let v: Attr = if let [c, d] = opp[..] {
            let (pc, pd) = (attrs[c as usize], attrs[d as usize]);
            std::array::from_fn(|k| 0.375 * (pa[k] + pb[k]) + 0.125 * (pc[k] + pd[k]))
        } else {
            std::array::from_fn(|k| 0.5 * (pa[k] + pb[k]))
        };
        edge_vertex.insert((a, b), out.len() as u32);
        out.push(v);
    }
    edge_vertex
}
