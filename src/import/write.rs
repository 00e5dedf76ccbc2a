//! The import pipeline: read, place, register, bake, encode, and the
//! manifest's text.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use glam::DVec3;

use super::fit::{Similarity, Surface};
use super::meshfile::{read_mesh, RawMesh};
use super::osim::{read_osim, OsimPlacement};
use super::register::Registrar;
use super::table::{Group, POINT_ROLES};
use super::{model_from_osim, BoneSpec, ImportError, BONES};
use crate::core::model::{BodyId, Model};
use crate::scene::anatomy::asset::{
    self, BoneEntry, Manifest, PointResidual, Registration, BONES_SCHEMA,
};
use crate::scene::anatomy::{load_from, Bone};
use crate::scene::mesh::Mesh;

/// The OpenSim file of HYOID 1.2 in its folder.
pub const HYOID_OSIM: &str = "HYOID_1.2_ScaledStrenght_UpdatedInertia.osim";

/// What the importer writes.
#[derive(Debug, Clone)]
pub struct Imported {
    pub manifest_toml: String,
    pub blob: Vec<u8>,
    pub manifest: Manifest,
}

/// Imports the bones of the HYOID folder `dir` (its `.osim` file and
/// `Geometry/`) for `model`.
pub fn import_hyoid(dir: &Path, model: &Model) -> Result<Imported, ImportError> {
    let osim = read_osim(&dir.join(HYOID_OSIM))?;
    let mut meshes = Vec::new();
    for spec in &BONES {
        let path = dir.join("Geometry").join(spec.mesh_file);
        meshes.push(place_in_ground(&read_mesh(&path)?, &osim, spec, &path)?);
    }
    import_meshes(&osim, meshes, model)
}

/// A mesh moved by its HYOID body's neutral placement into this model's
/// axes (mm), oriented outward (positive volume).
fn place_in_ground(
    raw: &RawMesh,
    osim: &OsimPlacement,
    spec: &BoneSpec,
    path: &Path,
) -> Result<RawMesh, ImportError> {
    let g = osim.ground_from_body.get(spec.osim_body).ok_or_else(|| {
        ImportError::at(
            path,
            format!("the .osim file has no body {}", spec.osim_body),
        )
    })?;
    let scale = osim
        .meshes
        .get(spec.osim_body)
        .and_then(|m| m.iter().find(|(f, _)| f == spec.mesh_file))
        .map_or(DVec3::ONE, |(_, s)| *s);
    let mut m = RawMesh {
        positions: raw
            .positions
            .iter()
            .map(|p| model_from_osim(g.transform_point3(*p * scale)))
            .collect(),
        triangles: raw.triangles.clone(),
    };
    if signed_volume(&m) < 0.0 {
        for t in &mut m.triangles {
            t.swap(1, 2);
        }
    }
    Ok(m)
}

fn signed_volume(m: &RawMesh) -> f64 {
    m.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}

/// Registers already placed meshes (one per [`BONES`] entry, model axes,
/// mm), bakes their occlusion, encodes them and checks them by loading.
pub fn import_meshes(
    osim: &OsimPlacement,
    meshes: Vec<RawMesh>,
    model: &Model,
) -> Result<Imported, ImportError> {
    let here = Path::new("<import>");
    let (sims, column) = Registrar {
        meshes: &meshes,
        osim,
        model,
    }
    .all()?;
    let mut base: Vec<Mesh> = meshes
        .iter()
        .zip(&sims)
        .map(|(m, s)| to_mesh(m, s))
        .collect();
    bake_occlusion(&mut base);
    let (mut blob, mut entries) = (Vec::new(), Vec::new());
    for ((spec, mesh), sim) in BONES.iter().zip(&base).zip(&sims) {
        let (lo, hi) = bounds(mesh);
        entries.push(BoneEntry {
            name: spec.name.into(),
            label: spec.label.into(),
            body: spec.body.into(),
            osim_body: spec.osim_body.into(),
            mesh_file: spec.mesh_file.into(),
            offset: blob.len(),
            vertices: mesh.positions.len(),
            triangles: mesh.triangle_count(),
            subdivide: spec.subdivide,
            lo_mm: lo,
            hi_mm: hi,
            registration: registration(spec.group, sim, &column),
        });
        blob.extend(asset::encode(mesh, lo, hi));
    }
    let mut manifest = Manifest {
        schema: BONES_SCHEMA,
        source: "HYOID 1.2 (Mortensen, Vasavada and Merryweather 2018, PLOS ONE 13(6): e0199912), Geometry/*.vtp placed by HYOID_1.2_ScaledStrenght_UpdatedInertia.osim; MIT licence".into(),
        licence: "LICENSE-hyoid12".into(),
        bones: entries,
        points: Vec::new(),
    };
    let toml = manifest_text(&manifest);
    let bones = load_from(model, &toml, "bones.toml", &blob)
        .map_err(|e| ImportError::at(here, e.to_string()))?;
    manifest.points = residuals(model, &bones);
    let manifest_toml = manifest_text(&manifest);
    Ok(Imported {
        manifest_toml,
        blob,
        manifest,
    })
}

/// A placed mesh as a drawing mesh (f32, smooth normals).
fn to_mesh(m: &RawMesh, s: &Similarity) -> Mesh {
    let mut out = Mesh {
        positions: m
            .positions
            .iter()
            .map(|p| s.apply(*p).as_vec3().to_array())
            .collect(),
        normals: Vec::new(),
        ao: Vec::new(),
        indices: m.triangles.iter().flatten().copied().collect(),
    };
    out.compute_normals();
    out
}

/// Occlusion of each bone by the bones of its body.
fn bake_occlusion(meshes: &mut [Mesh]) {
    let tri: Vec<_> = meshes.iter().map(super::ao::trimesh).collect();
    for (i, spec) in BONES.iter().enumerate() {
        let occ: Vec<_> = BONES
            .iter()
            .zip(&tri)
            .filter(|(s, _)| s.body == spec.body)
            .filter_map(|(_, t)| t.clone())
            .collect();
        super::ao::bake(&mut meshes[i], &occ);
    }
}

fn bounds(m: &Mesh) -> ([f32; 3], [f32; 3]) {
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for p in &m.positions {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // Rounded outward to 0.01 mm, so the manifest's text is exact.
    (
        lo.map(|x| (x * 100.0).floor() / 100.0),
        hi.map(|x| (x * 100.0).ceil() / 100.0),
    )
}

fn registration(g: Group, s: &Similarity, column: &Similarity) -> Registration {
    let method = match g {
        Group::Skull => "closest points: B on HYOID's C0–C1 centre; PO, SL, SR, PB on the surface; TC, A within; scale free".to_string(),
        Group::Atlas => "closest points: B, C on HYOID's C0–C1, C1–C2 centres; C1V, C1M, C1DL, C1DR on the surface; the skull's scale".to_string(),
        Group::Axis => "closest points: C on HYOID's C1–C2 centre, E on its C2–C3 disc; C2VL, C2VR, C2VM, C2DL, C2DR on the surface; D within; the skull's scale".to_string(),
        Group::Column => format!(
            "along OE: HYOID's C7–T1 centre and C2–C3 disc onto O and E (positions scaled {:.4}), each vertebra at the skull's scale about its lower joint centre",
            column.scale
        ),
        Group::Thorax => "HYOID's C7–T1 centre onto O, the skull's scale, unrotated".to_string(),
    };
    let r4 = |x: f64| (x * 1e4).round() / 1e4;
    Registration {
        method,
        scale: r4(s.scale),
        rotation_deg: r4(s.angle_deg()),
        rotation_xyzw: canonical(glam::DQuat::from_mat3(&s.rotation))
            .to_array()
            .map(|x| (x * 1e8).round() / 1e8),
        translation_mm: s.translation_mm.to_array().map(r4),
    }
}

/// The quaternion with w ≥ 0 (q and −q are the same rotation).
fn canonical(q: glam::DQuat) -> glam::DQuat {
    if q.w < 0.0 {
        -q
    } else {
        q
    }
}

/// Every model point of [`POINT_ROLES`] against the loaded bones of its body.
pub fn residuals(model: &Model, bones: &[Bone]) -> Vec<PointResidual> {
    let surfaces: BTreeMap<&str, Surface> = bones
        .iter()
        .map(|b| {
            (
                b.name.as_str(),
                Surface::from_mesh(&b.mesh, &glam::DAffine3::IDENTITY),
            )
        })
        .collect();
    POINT_ROLES
        .iter()
        .filter_map(|(name, role)| {
            let p = model.point(name)?;
            let (mut best, mut inside): ((&str, f64), bool) =
                ((Default::default(), f64::INFINITY), false);
            // A centre of rotation lies between two bones: measured against
            // the bones of both bodies its joint joins.
            let joins = |b: BodyId| {
                b == p.body
                    || (role.starts_with("pair")
                        && (model.bodies[p.body].parent == Some(b)
                            || model.bodies[b.index()].parent == Some(p.body)))
            };
            for b in bones.iter().filter(|b| joins(b.body)) {
                let s = &surfaces[b.name.as_str()];
                let d = s.distance_mm(p.neutral_mm);
                if d < best.1 {
                    best = (b.name.as_str(), d);
                }
                inside |= s.contains(p.neutral_mm);
            }
            Some(PointResidual {
                name: name.to_string(),
                body: model.bodies[p.body].name.clone(),
                nearest_bone: best.0.to_string(),
                role: role.split(':').next().unwrap_or(role).to_string(),
                distance_mm: (best.1 * 1000.0).round() / 1000.0,
                inside,
            })
        })
        .collect()
}

/// The manifest as TOML (written by hand: fixed order and number formats,
/// so the same import gives the same bytes).
pub fn manifest_text(m: &Manifest) -> String {
    let q = |s: &str| format!("{s:?}");
    let v3 = |v: [f64; 3]| format!("[{}, {}, {}]", v[0], v[1], v[2]);
    let f3 = |v: [f32; 3]| format!("[{}, {}, {}]", v[0], v[1], v[2]);
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# neckload bones: written by `neckload import-bones` (src/import/); do not edit."
    );
    let _ = writeln!(
        t,
        "# The meshes are in bones.bin (format: src/scene/anatomy/asset.rs);"
    );
    let _ = writeln!(
        t,
        "# the registration and the residuals: docs/model.md §Bones.\n"
    );
    let _ = writeln!(
        t,
        "schema = {}\nsource = {}\nlicence = {}",
        m.schema,
        q(&m.source),
        q(&m.licence)
    );
    for b in &m.bones {
        let r = &b.registration;
        let _ = writeln!(
            t,
            "\n[[bone]]\nname = {}\nlabel = {}\nbody = {}\nosim_body = {}\nmesh_file = {}",
            q(&b.name),
            q(&b.label),
            q(&b.body),
            q(&b.osim_body),
            q(&b.mesh_file)
        );
        let _ = writeln!(
            t,
            "offset = {}\nvertices = {}\ntriangles = {}\nsubdivide = {}",
            b.offset, b.vertices, b.triangles, b.subdivide
        );
        let _ = writeln!(t, "lo_mm = {}\nhi_mm = {}", f3(b.lo_mm), f3(b.hi_mm));
        let _ = writeln!(
            t,
            "registration = {{ method = {}, scale = {}, rotation_deg = {}, rotation_xyzw = [{}], translation_mm = {} }}",
            q(&r.method),
            r.scale,
            r.rotation_deg,
            r.rotation_xyzw.map(|x| x.to_string()).join(", "),
            v3(r.translation_mm)
        );
    }
    for p in &m.points {
        let _ = writeln!(
            t,
            "\n[[point]]\nname = {}\nbody = {}\nnearest_bone = {}\nrole = {}\ndistance_mm = {}\ninside = {}",
            q(&p.name),
            q(&p.body),
            q(&p.nearest_bone),
            q(&p.role),
            p.distance_mm,
            p.inside
        );
    }
    t
}
