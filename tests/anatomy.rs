//! The procedural bones: every model point lies on or in its own bone, and
//! the meshes are sound.

use neckload::core::Model;
use neckload::scene::anatomy::build_bones;

/// How far outside its bone's surface a point may lie, mm.
const ON_BONE_TOL_MM: f32 = 5.0;

#[test]
fn every_point_lies_on_or_in_its_bone() {
    let m = Model::builtin().expect("model");
    let t0 = std::time::Instant::now();
    let bones = build_bones(&m);
    println!("bones meshed in {:.0} ms", t0.elapsed().as_secs_f64() * 1e3);
    assert_eq!(
        bones.len(),
        12,
        "C3–C7, C2, C1, skull, T1, manubrium, clavicles, scapulae"
    );
    for p in &m.points {
        let d = bones
            .iter()
            .filter(|b| b.body == p.body)
            .map(|b| b.shape.distance(p.neutral_mm.as_vec3()))
            .fold(f32::INFINITY, f32::min);
        println!("{:>5}: {:+6.1} mm from its bone", p.name, d);
        assert!(
            d <= ON_BONE_TOL_MM,
            "{} is {d:.1} mm outside every bone of body {}",
            p.name,
            m.bodies[p.body].name
        );
    }
}

#[test]
fn meshes_are_non_empty_and_finite() {
    let m = Model::builtin().expect("model");
    for b in build_bones(&m) {
        assert!(
            b.mesh.triangle_count() > 200,
            "{} has {} triangles",
            b.name,
            b.mesh.triangle_count()
        );
        assert!(b.mesh.positions.iter().flatten().all(|v| v.is_finite()));
        assert!(b
            .mesh
            .indices
            .iter()
            .all(|i| (*i as usize) < b.mesh.positions.len()));
    }
}
