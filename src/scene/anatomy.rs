//! Procedural bones: each bone a smooth union of ellipsoids, capsules and
//! rounded boxes, placed from the model's own points (so a model file with
//! other coordinates moves the bones with them) and meshed once.
//!
//! Dimensions are those of an average adult (vertebral bodies about 15 mm
//! deep and 20 mm wide, the atlas ring about 45 mm across, a skull about
//! 190 mm long); they are drawing aids, not model data.

use glam::{Mat3, Vec3};

use super::mesher::{mesh_shape, Mesh};
use super::sdf::{Prim, Shape};
use crate::core::model::{BodyId, Model};

/// A meshed bone (or bone group) fixed in one body.
#[derive(Debug, Clone)]
pub struct Bone {
    /// Short name shown on hover.
    pub name: &'static str,
    /// Anatomical label.
    pub label: &'static str,
    pub body: BodyId,
    pub shape: Shape,
    /// Mesh in neutral model coordinates (mm).
    pub mesh: Mesh,
}

/// Grid cell of the bone meshes, mm.
pub const BONE_CELL_MM: f32 = 1.6;
/// Grid cell for the large skull, mm.
pub const SKULL_CELL_MM: f32 = 2.6;

fn v(p: glam::DVec3) -> Vec3 {
    p.as_vec3()
}

/// A rotation whose z-axis is `up` and whose x-axis is as close to `fwd` as
/// possible.
fn frame(up: Vec3, fwd: Vec3) -> Mat3 {
    let z = up.try_normalize().unwrap_or(Vec3::Z);
    let y = z.cross(fwd).try_normalize().unwrap_or(Vec3::Y);
    let x = y.cross(z);
    Mat3::from_cols(x, y, z)
}

/// A typical lower cervical vertebra: body centre `c`, local frame `f`
/// (x ventral, y left, z along the column), scale `s` (1 for C3–C6).
fn cervical_vertebra(c: Vec3, f: Mat3, s: f32, spinous_len: f32) -> Shape {
    let p = |x: f32, y: f32, z: f32| c + f * Vec3::new(x, y, z) * s;
    let mut sh = Shape::default();
    // Vertebral body: a flattened, rounded cylinder.
    sh.add(
        Prim::RoundBox {
            centre: c,
            half: Vec3::new(8.0, 10.5, 7.0) * s,
            round: 4.5 * s,
            rot: f,
        },
        0.0,
    );
    // Uncinate lips.
    sh.add(
        Prim::capsule(p(-2.0, 9.0, 5.5), p(4.0, 9.0, 6.5), 1.6 * s),
        1.5,
    );
    sh.add(
        Prim::capsule(p(-2.0, -9.0, 5.5), p(4.0, -9.0, 6.5), 1.6 * s),
        1.5,
    );
    for side in [1.0f32, -1.0] {
        // Pedicle to the articular pillar.
        sh.add(
            Prim::capsule(
                p(-7.0, 7.5 * side, 1.0),
                p(-13.0, 12.0 * side, 1.0),
                2.8 * s,
            ),
            2.0,
        );
        // Articular pillar (lateral mass), tilted facets.
        sh.add(
            Prim::Ellipsoid {
                centre: p(-14.0, 13.5 * side, 0.5),
                radii: Vec3::new(5.0, 4.0, 6.5) * s,
                rot: f * Mat3::from_rotation_y(-0.6),
            },
            2.0,
        );
        // Lamina to the midline.
        sh.add(
            Prim::capsule(
                p(-16.0, 11.0 * side, -1.0),
                p(-24.0, 2.0 * side, -2.5),
                2.3 * s,
            ),
            2.0,
        );
        // Transverse process with its anterior and posterior tubercles.
        sh.add(
            Prim::capsule(
                p(-3.0, 9.0 * side, 0.5),
                p(-2.0, 21.0 * side, -0.5),
                2.2 * s,
            ),
            1.5,
        );
        sh.add(
            Prim::ellipsoid(p(0.0, 21.5 * side, -0.5), Vec3::new(2.6, 2.2, 2.2) * s),
            1.0,
        );
    }
    // Spinous process, sloping down, bifid tip.
    let root = p(-24.0, 0.0, -2.5);
    let tip = p(-24.0 - spinous_len, 0.0, -2.5 - 0.35 * spinous_len);
    sh.add(
        Prim::Capsule {
            a: root,
            b: tip,
            ra: 2.8 * s,
            rb: 2.0 * s,
        },
        2.0,
    );
    sh.add(
        Prim::ellipsoid(
            tip + f * Vec3::new(-0.5, 2.2, 0.0) * s,
            Vec3::new(2.5, 2.0, 2.2) * s,
        ),
        1.2,
    );
    sh.add(
        Prim::ellipsoid(
            tip + f * Vec3::new(-0.5, -2.2, 0.0) * s,
            Vec3::new(2.5, 2.0, 2.2) * s,
        ),
        1.2,
    );
    // Vertebral canal and foramina transversaria.
    sh.cut(
        Prim::capsule(p(-15.0, 0.0, -15.0), p(-15.0, 0.0, 15.0), 6.5 * s),
        1.0,
    );
    sh.cut(
        Prim::capsule(p(-4.5, 15.0, -6.0), p(-4.5, 15.0, 6.0), 2.2 * s),
        0.5,
    );
    sh.cut(
        Prim::capsule(p(-4.5, -15.0, -6.0), p(-4.5, -15.0, 6.0), 2.2 * s),
        0.5,
    );
    sh
}

/// Builds every bone of the built-in anatomy from the model's points.
///
/// Returns: an empty list if the model lacks the points the anatomy is
/// placed by (a different model file); the physics does not depend on it.
pub fn build_bones(model: &Model) -> Vec<Bone> {
    let pt = |n: &str| model.point(n).map(|p| v(p.neutral_mm));
    let body = |n: &str| model.body_id(n);
    let needed = [
        "O", "E", "D", "C", "B", "A", "TC", "PB", "PO", "SL", "SR", "C1V", "C1DL", "C2VM", "C2VL",
        "C2VR", "C2DL", "ATRL", "ASCL", "ALC", "ASPL", "ASL",
    ];
    let (Some(thorax), Some(oe), Some(c2b), Some(c1b), Some(c0b)) =
        (Some(0), body("OE"), body("C2"), body("C1"), body("C0"))
    else {
        return Vec::new();
    };
    if needed.iter().any(|n| pt(n).is_none()) {
        return Vec::new();
    }
    let p = |n: &str| pt(n).unwrap_or(Vec3::ZERO);
    let mut bones = Vec::new();
    let mut push = |name, label, body, shape: Shape, cell| {
        let mesh = mesh_shape(&shape, cell);
        bones.push(Bone {
            name,
            label,
            body,
            shape,
            mesh,
        });
    };

    // --- C3–C7 along the link OE (body OE). O is the caudal-dorsal corner of
    // C7's body, E the C2–C3 centre: bodies sit ventral of the line O→E at
    // the bottom and on it at the top (the lordosis).
    let (o, e) = (p("O"), p("E"));
    let along = (e - o).try_normalize().unwrap_or(Vec3::Z);
    let fwd = Vec3::new(along.z, 0.0, -along.x);
    let names = [
        ("C7", "vertebra prominens C7"),
        ("C6", "cervical vertebra C6"),
        ("C5", "cervical vertebra C5"),
        ("C4", "cervical vertebra C4"),
        ("C3", "cervical vertebra C3"),
    ];
    let oe_len = (e - o).length();
    for (k, (name, label)) in names.iter().enumerate() {
        let t = k as f32;
        let s = 1.0 + 0.04 * (2.0 - t).max(0.0);
        let c = o + along * (7.5 + t * (oe_len - 17.5) / 4.0) + fwd * (8.5 - 1.6 * t);
        // Lordosis: the lower vertebrae tilt forward a little less than OE.
        let up = (along + fwd * (0.08 * (2.0 - t)))
            .try_normalize()
            .unwrap_or(along);
        let spinous = if k == 0 { 26.0 } else { 14.0 + (4.0 - t) * 1.0 };
        push(
            *name,
            *label,
            oe,
            cervical_vertebra(c, frame(up, Vec3::X), s, spinous),
            BONE_CELL_MM,
        );
    }

    // --- Axis C2: body above E with the ventral lip at C2VM, the dens from D
    // up past C, the laminae from C2DL/R, a large bifid spinous process.
    {
        let (d, c, vm, dl) = (p("D"), p("C"), p("C2VM"), p("C2DL"));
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
        push("C2", "axis C2 with the dens", c2b, sh, BONE_CELL_MM);
    }

    // --- Atlas C1: a ring around the dens from the anterior arch (C1V) to
    // the posterior arch (C1DL/R), lateral masses and transverse processes.
    {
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
        push("C1", "atlas C1", c1b, sh, BONE_CELL_MM);
    }

    // --- Skull C0 with the mandible: cranium, occipital bulge and
    // protuberance at PO, mastoids at SL/SR, condyles at B, clivus up to TC,
    // face forward.
    {
        let (b, po, sl, sr, tc, a, pb) =
            (p("B"), p("PO"), p("SL"), p("SR"), p("TC"), p("A"), p("PB"));
        let mut sh = Shape::default();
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
        push(
            "skull",
            "skull C0 (cranium and mandible)",
            c0b,
            sh,
            SKULL_CELL_MM,
        );
    }

    // --- Thorax: T1, first ribs, manubrium, clavicles, scapulae.
    {
        let (alc, aspl, asl, ascl, atrl) = (p("ALC"), p("ASPL"), p("ASL"), p("ASCL"), p("ATRL"));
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
        push("T1", "T1 and the first ribs", thorax, t1s, BONE_CELL_MM);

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
        push(
            "manubrium",
            "manubrium of the sternum",
            thorax,
            st,
            BONE_CELL_MM,
        );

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
        push("clavicles", "clavicles", thorax, cl, BONE_CELL_MM);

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
        push(
            "scapulae",
            "scapulae (spine and upper blade)",
            thorax,
            sc,
            BONE_CELL_MM,
        );
    }
    bones
}
