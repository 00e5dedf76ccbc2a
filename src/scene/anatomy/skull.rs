//! The skull C0 with the mandible: cranium, occipital bulge and protuberance
//! at PO, mastoids at SL/SR, condyles at B, clivus up to TC, face forward.

use glam::Vec3;

use crate::scene::sdf::{Prim, Shape};

/// The skull and mandible, placed from the model's points.
pub(super) fn skull(p: &dyn Fn(&str) -> Vec3) -> Shape {
    let mut sh = Shape::default();
    cranium(&mut sh, p);
    face(&mut sh, p);
    mandible(&mut sh, p);
    sh
}

/// The cranium, the occiput and the skull base over the condyles to the
/// clivus, with the mastoids and zygomatic arches.
fn cranium(sh: &mut Shape, p: &dyn Fn(&str) -> Vec3) {
    let (b, po, sl, sr, tc, a, pb) = (p("B"), p("PO"), p("SL"), p("SR"), p("TC"), p("A"), p("PB"));
    let cranium = Vec3::new(po.x + 88.0, 0.0, tc.z + 53.0);
    sh.add(Prim::ellipsoid(cranium, Vec3::new(94.0, 74.0, 75.0)), 0.0);
    sh.add(
        Prim::ellipsoid(
            Vec3::new(po.x + 20.0, 0.0, po.z + 14.0),
            Vec3::new(26.0, 48.0, 30.0),
        ),
        12.0,
    );
    sh.add(Prim::ellipsoid(po, Vec3::new(5.0, 9.0, 5.0)), 4.0);
    // Skull base from the occiput over the condyles to the clivus.
    sh.add(
        Prim::ellipsoid(
            Vec3::new((b.x + tc.x) * 0.5, 0.0, a.z - 4.0),
            Vec3::new(40.0, 46.0, 16.0),
        ),
        10.0,
    );
    sh.add(Prim::capsule(b + Vec3::new(0.0, 0.0, 6.0), pb, 6.0), 6.0);
    for (m, side) in [(sl, 1.0f32), (sr, -1.0)] {
        sh.add(
            Prim::Capsule {
                a: m + Vec3::new(2.0, -6.0 * side, 16.0),
                b: m + Vec3::new(0.0, 0.0, 2.0),
                ra: 7.0,
                rb: 3.0,
            },
            6.0,
        );
        // Occipital condyles beside B, resting on the atlas.
        sh.add(
            Prim::ellipsoid(
                Vec3::new(b.x, 14.0 * side, b.z + 1.5),
                Vec3::new(9.0, 4.5, 4.0),
            ),
            4.0,
        );
        // Zygomatic arch.
        sh.add(
            Prim::capsule(
                Vec3::new(tc.x - 10.0, 58.0 * side, tc.z + 16.0),
                Vec3::new(tc.x + 32.0, 52.0 * side, tc.z + 18.0),
                4.0,
            ),
            5.0,
        );
    }
}

/// The face: brow, cheek bones, maxilla; orbits and nasal opening cut.
fn face(sh: &mut Shape, p: &dyn Fn(&str) -> Vec3) {
    let tc = p("TC");
    // Face: brow, cheek bones, maxilla; orbits and nasal opening cut.
    let face = Vec3::new(tc.x + 48.0, 0.0, tc.z + 22.0);
    sh.add(Prim::ellipsoid(face, Vec3::new(30.0, 46.0, 40.0)), 14.0);
    sh.add(
        Prim::capsule(
            face + Vec3::new(26.0, 30.0, 30.0),
            face + Vec3::new(26.0, -30.0, 30.0),
            6.0,
        ),
        6.0,
    );
    let maxilla = Vec3::new(tc.x + 52.0, 0.0, tc.z - 18.0);
    sh.add(Prim::ellipsoid(maxilla, Vec3::new(24.0, 31.0, 20.0)), 12.0);
    sh.add(
        Prim::Capsule {
            a: face + Vec3::new(26.0, 0.0, 10.0),
            b: face + Vec3::new(34.0, 0.0, -14.0),
            ra: 5.0,
            rb: 6.5,
        },
        4.0,
    );
    for side in [1.0f32, -1.0] {
        sh.cut(
            Prim::ellipsoid(
                face + Vec3::new(28.0, 20.0 * side, 16.0),
                Vec3::new(13.0, 13.0, 12.0),
            ),
            4.0,
        );
        sh.add(
            Prim::ellipsoid(
                face + Vec3::new(16.0, 40.0 * side, -4.0),
                Vec3::new(14.0, 9.0, 11.0),
            ),
            8.0,
        );
    }
    sh.cut(
        Prim::ellipsoid(
            face + Vec3::new(34.0, 0.0, -12.0),
            Vec3::new(6.0, 7.0, 10.0),
        ),
        2.0,
    );
}

/// The mandible: rami from below the ears, a deep body to the chin, and
/// the teeth rows.
fn mandible(sh: &mut Shape, p: &dyn Fn(&str) -> Vec3) {
    let tc = p("TC");
    // Mandible: rami from below the ears, a deep body to the chin, and
    // the teeth rows between it and the maxilla.
    let arch = |side: f32, x: f32, y: f32, z: f32| Vec3::new(tc.x + x, y * side, tc.z + z);
    for side in [1.0f32, -1.0] {
        let condyle = arch(side, -16.0, 50.0, 0.0);
        let angle = arch(side, -20.0, 47.0, -48.0);
        let molar = arch(side, 22.0, 38.0, -50.0);
        let front = arch(side, 50.0, 18.0, -56.0);
        sh.add(
            Prim::Capsule {
                a: condyle,
                b: angle,
                ra: 5.0,
                rb: 7.0,
            },
            5.0,
        );
        sh.add(
            Prim::Capsule {
                a: arch(side, -10.0, 49.0, -8.0),
                b: arch(side, 4.0, 44.0, -40.0),
                ra: 3.5,
                rb: 6.0,
            },
            6.0,
        );
        sh.add(
            Prim::Capsule {
                a: angle,
                b: molar,
                ra: 7.0,
                rb: 8.5,
            },
            6.0,
        );
        sh.add(
            Prim::Capsule {
                a: molar,
                b: front,
                ra: 8.5,
                rb: 8.5,
            },
            6.0,
        );
        sh.add(Prim::capsule(front, arch(side, 56.0, 0.0, -58.0), 8.5), 6.0);
        // Teeth.
        sh.add(
            Prim::capsule(
                arch(side, 12.0, 34.0, -34.0),
                arch(side, 48.0, 16.0, -38.0),
                5.0,
            ),
            4.0,
        );
        sh.add(
            Prim::capsule(
                arch(side, 48.0, 16.0, -38.0),
                arch(side, 54.0, 0.0, -39.0),
                5.0,
            ),
            4.0,
        );
    }
    sh.add(
        Prim::ellipsoid(arch(1.0, 58.0, 0.0, -66.0), Vec3::new(7.0, 12.0, 7.0)),
        6.0,
    );
}
