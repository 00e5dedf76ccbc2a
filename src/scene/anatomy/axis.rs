//! The axis C2: body above E with the ventral lip at C2VM, the dens from D
//! up past C, the laminae from C2DL/R, a large bifid spinous process.

use glam::{Mat3, Vec3};

use crate::scene::sdf::{Prim, Shape};

/// The axis C2, placed from the model's points.
pub(super) fn axis(p: &dyn Fn(&str) -> Vec3) -> Shape {
    let (d, c, vm) = (p("D"), p("C"), p("C2VM"));
    let mut sh = Shape::default();
    let body_c = Vec3::new((d.x + vm.x) * 0.5 + 2.0, 0.0, (vm.z + d.z) * 0.5 + 0.5);
    sh.add(
        Prim::RoundBox {
            centre: body_c,
            half: Vec3::new(8.5, 9.5, 10.5),
            round: 5.0,
            rot: Mat3::from_rotation_y(-0.25),
        },
        0.0,
    );
    sh.add(
        Prim::ellipsoid(vm + Vec3::new(-3.0, 0.0, 2.5), Vec3::new(5.0, 8.0, 3.5)),
        3.0,
    );
    // Anterior tubercles (C2VL, C2VR) on the ventral-inferior lip.
    for t in [p("C2VL"), p("C2VR")] {
        sh.add(
            Prim::capsule(Vec3::new(t.x - 3.0, t.y * 0.45, t.z + 4.0), t, 2.6),
            3.0,
        );
    }
    sh.add(
        Prim::Capsule {
            a: d - Vec3::Z * 8.0,
            b: c + Vec3::Z * 6.0,
            ra: 5.5,
            rb: 4.0,
        },
        3.0,
    );
    arch(&mut sh, p);
    sh
}

/// The posterior arch of C2: superior facets and pedicles, laminae,
/// transverse processes, the bifid spinous process and the canal.
fn arch(sh: &mut Shape, p: &dyn Fn(&str) -> Vec3) {
    let (d, dl) = (p("D"), p("C2DL"));
    for side in [1.0f32, -1.0] {
        // Superior articular facets (carry the atlas) and pedicles.
        sh.add(
            Prim::ellipsoid(
                Vec3::new(d.x - 3.0, 17.0 * side, d.z - 4.0),
                Vec3::new(8.0, 6.0, 4.5),
            ),
            3.0,
        );
        sh.add(
            Prim::capsule(
                Vec3::new(d.x - 5.0, 13.0 * side, d.z - 8.0),
                Vec3::new(dl.x, dl.y.abs() * side, dl.z + 2.0),
                3.5,
            ),
            3.0,
        );
        // Lamina.
        sh.add(
            Prim::capsule(
                Vec3::new(dl.x, dl.y.abs() * side, dl.z + 1.0),
                Vec3::new(dl.x - 24.0, 4.0 * side, dl.z - 3.0),
                3.2,
            ),
            2.5,
        );
        // Transverse process.
        sh.add(
            Prim::capsule(
                Vec3::new(d.x - 5.0, 16.0 * side, d.z - 12.0),
                Vec3::new(d.x - 6.0, 27.0 * side, d.z - 14.0),
                2.5,
            ),
            2.0,
        );
    }
    let root = Vec3::new(dl.x - 24.0, 0.0, dl.z - 3.0);
    sh.add(
        Prim::Capsule {
            a: root,
            b: root + Vec3::new(-12.0, 0.0, -5.0),
            ra: 4.5,
            rb: 3.0,
        },
        2.5,
    );
    for side in [1.0f32, -1.0] {
        sh.add(
            Prim::ellipsoid(
                root + Vec3::new(-13.0, 3.5 * side, -5.5),
                Vec3::new(3.5, 3.0, 3.5),
            ),
            1.5,
        );
    }
    sh.cut(
        Prim::capsule(
            Vec3::new(dl.x - 12.0, 0.0, dl.z - 20.0),
            Vec3::new(dl.x - 12.0, 0.0, dl.z + 20.0),
            8.0,
        ),
        1.0,
    );
}
