//! The atlas C1: a ring around the dens from the anterior arch (C1V) to the
//! posterior arch (C1DL/R), lateral masses and transverse processes.

use glam::Vec3;

use crate::scene::sdf::{Prim, Shape};

/// The atlas C1, placed from the model's points.
pub(super) fn atlas(p: &dyn Fn(&str) -> Vec3) -> Shape {
    let (front, back, d) = (p("C1V"), p("C1DL"), p("D"));
    let centre = Vec3::new(
        (front.x + back.x) * 0.5,
        0.0,
        (front.z + back.z) * 0.5 + 1.0,
    );
    let ax = (front.x - back.x) * 0.5;
    let ay = 23.0;
    let mut sh = Shape::default();
    let n = 20;
    let ring = |i: usize| {
        let a = std::f32::consts::TAU * i as f32 / n as f32;
        let x = centre.x + ax * a.cos();
        let z = centre.z + (front.z - back.z) * 0.5 * a.cos() + 2.0 * (1.0 - a.sin().abs());
        Vec3::new(x, ay * a.sin(), z)
    };
    for i in 0..n {
        sh.add(Prim::capsule(ring(i), ring(i + 1), 3.6), 1.5);
    }
    sh.add(
        Prim::ellipsoid(front + Vec3::new(-1.0, 0.0, 0.0), Vec3::new(3.5, 5.5, 5.0)),
        2.0,
    );
    sh.add(
        Prim::ellipsoid(
            back + Vec3::new(0.0, -back.y, 0.0),
            Vec3::new(3.5, 6.0, 4.0),
        ),
        2.0,
    );
    for side in [1.0f32, -1.0] {
        sh.add(
            Prim::ellipsoid(
                Vec3::new(d.x - 2.0, 19.0 * side, centre.z),
                Vec3::new(9.0, 6.0, 7.5),
            ),
            3.0,
        );
        sh.add(
            Prim::capsule(
                Vec3::new(d.x - 3.0, 24.0 * side, centre.z),
                Vec3::new(d.x - 5.0, 37.0 * side, centre.z - 1.0),
                4.0,
            ),
            2.5,
        );
    }
    // Room for the dens.
    sh.cut(
        Prim::capsule(
            Vec3::new(d.x, 0.0, d.z),
            Vec3::new(d.x, 0.0, d.z + 25.0),
            6.0,
        ),
        1.0,
    );
    sh
}
