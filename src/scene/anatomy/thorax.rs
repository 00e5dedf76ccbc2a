//! The thorax: T1 with the first ribs, the manubrium, the clavicles and the
//! scapulae.

use glam::{Mat3, Vec3};

use super::frame;
use super::vertebra::cervical_vertebra;
use crate::scene::sdf::{Prim, Shape};

/// The thorax's bones, name, label and shape each, placed from the model's
/// points.
pub(super) fn thorax(p: &dyn Fn(&str) -> Vec3) -> Vec<(&'static str, &'static str, Shape)> {
    vec![
        ("T1", "T1 and the first ribs", t1_and_ribs(p)),
        ("manubrium", "manubrium of the sternum", manubrium(p)),
        ("clavicles", "clavicles", clavicles(p)),
        ("scapulae", "scapulae (spine and upper blade)", scapulae(p)),
    ]
}

/// T1 under C7 (O is the caudal-dorsal corner of C7) with its long spinous
/// process to ASPL, and the first ribs past the scalene tubercle (ASL) to
/// the manubrium.
fn t1_and_ribs(p: &dyn Fn(&str) -> Vec3) -> Shape {
    let o = p("O");
    let (alc, aspl, asl, ascl) = (p("ALC"), p("ASPL"), p("ASL"), p("ASCL"));
    // T1 body under C7 (O is the caudal-dorsal corner of C7).
    let t1 = Vec3::new(o.x + (alc.x - o.x) * 0.55, 0.0, o.z - 10.0);
    let f = frame(Vec3::Z, Vec3::X);
    let mut t1s = cervical_vertebra(t1, f, 1.15, 0.0);
    // T1's spinous process is long and nearly horizontal, to ASPL.
    t1s.add(
        Prim::Capsule {
            a: Vec3::new(o.x - 24.0, 0.0, t1.z + 1.0),
            b: Vec3::new(aspl.x - 2.0, 0.0, aspl.z - 5.0),
            ra: 3.4,
            rb: 3.0,
        },
        2.5,
    );
    for side in [1.0f32, -1.0] {
        // Ribs: from the T1 transverse process out past the scalene
        // tubercle (ASL) and forward to the manubrium.
        let s = |q: Vec3| Vec3::new(q.x, q.y * side, q.z);
        let pts = [
            s(Vec3::new(t1.x - 6.0, 22.0, t1.z + 1.0)),
            s(Vec3::new(asl.x - 18.0, asl.y.abs() - 22.0, asl.z - 5.0)),
            s(Vec3::new(asl.x, asl.y.abs() + 2.5, asl.z - 3.0)),
            s(Vec3::new(asl.x + 28.0, asl.y.abs() - 6.0, asl.z - 16.0)),
            s(Vec3::new(ascl.x - 10.0, 38.0, ascl.z - 30.0)),
            s(Vec3::new(ascl.x - 3.0, 22.0, ascl.z - 32.0)),
        ];
        for w in pts.windows(2) {
            t1s.add(
                Prim::Capsule {
                    a: w[0],
                    b: w[1],
                    ra: 3.6,
                    rb: 3.6,
                },
                3.0,
            );
        }
    }
    t1s
}

/// The manubrium of the sternum below ASCL.
fn manubrium(p: &dyn Fn(&str) -> Vec3) -> Shape {
    let ascl = p("ASCL");
    let mut st = Shape::default();
    st.add(
        Prim::RoundBox {
            centre: Vec3::new(ascl.x + 2.0, 0.0, ascl.z - 30.0),
            half: Vec3::new(5.0, 24.0, 30.0),
            round: 4.0,
            rot: Mat3::from_rotation_y(0.25),
        },
        0.0,
    );
    st.cut(
        Prim::ellipsoid(
            Vec3::new(ascl.x + 4.0, 0.0, ascl.z + 3.0),
            Vec3::new(12.0, 7.0, 5.0),
        ),
        2.0,
    );
    st
}

/// Both clavicles from the manubrium to the acromion.
fn clavicles(p: &dyn Fn(&str) -> Vec3) -> Shape {
    let (ascl, atrl) = (p("ASCL"), p("ATRL"));
    let mut cl = Shape::default();
    for side in [1.0f32, -1.0] {
        let s = |q: Vec3| Vec3::new(q.x, q.y * side, q.z);
        let pts = [
            s(Vec3::new(ascl.x, 22.0, ascl.z - 4.0)),
            s(Vec3::new(ascl.x - 20.0, 80.0, ascl.z + 4.0)),
            s(Vec3::new(atrl.x + 30.0, 140.0, 12.0)),
            s(Vec3::new(atrl.x + 18.0, 162.0, 14.0)),
        ];
        for w in pts.windows(2) {
            cl.add(Prim::capsule(w[0], w[1], 5.0), 5.0);
        }
    }
    cl
}

/// The spine of each scapula from ATRL to the acromion, and the top of the
/// blade below it.
fn scapulae(p: &dyn Fn(&str) -> Vec3) -> Shape {
    let atrl = p("ATRL");
    let mut sc = Shape::default();
    for side in [1.0f32, -1.0] {
        let s = |q: Vec3| Vec3::new(q.x, q.y * side, q.z);
        // The spine of the scapula from ATRL to the acromion, and the top of
        // the blade below it.
        sc.add(
            Prim::Ellipsoid {
                centre: s(Vec3::new(atrl.x - 12.0, 92.0, -28.0)),
                radii: Vec3::new(4.0, 34.0, 24.0),
                rot: Mat3::from_rotation_z(-0.45 * side),
            },
            0.0,
        );
        sc.add(
            Prim::Capsule {
                a: s(Vec3::new(atrl.x, atrl.y.abs() + 3.0, atrl.z - 3.0)),
                b: s(Vec3::new(atrl.x + 22.0, 160.0, 10.0)),
                ra: 4.0,
                rb: 7.0,
            },
            6.0,
        );
    }
    sc
}
