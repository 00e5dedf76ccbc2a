//! The lower cervical vertebrae C3–C7 along the link OE, and the typical
//! vertebra they (and T1) are made of.

use glam::{Mat3, Vec3};

use super::frame;
use crate::scene::sdf::{Prim, Shape};

/// A typical lower cervical vertebra: body centre `c`, local frame `f`
/// (x ventral, y left, z along the column), scale `s` (1 for C3–C6).
pub(super) fn cervical_vertebra(c: Vec3, f: Mat3, s: f32, spinous_len: f32) -> Shape {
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
    spinous_and_canal(&mut sh, c, f, s, spinous_len);
    sh
}

/// The spinous process (sloping down, bifid tip) and the vertebral canal and
/// foramina transversaria of [`cervical_vertebra`].
fn spinous_and_canal(sh: &mut Shape, c: Vec3, f: Mat3, s: f32, spinous_len: f32) {
    let p = |x: f32, y: f32, z: f32| c + f * Vec3::new(x, y, z) * s;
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
}

/// C7 … C3 along O→E (the link OE): bodies ventral of the line at the
/// bottom and on it at the top (the lordosis). Name, label and shape each.
pub(super) fn lower_cervical(p: &dyn Fn(&str) -> Vec3) -> Vec<(&'static str, &'static str, Shape)> {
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
    let mut out = Vec::new();
    for (k, (name, label)) in names.iter().enumerate() {
        let t = k as f32;
        let s = 1.0 + 0.04 * (2.0 - t).max(0.0);
        let c = o + along * (7.5 + t * (oe_len - 17.5) / 4.0) + fwd * (8.5 - 1.6 * t);
        // Lordosis: the lower vertebrae tilt forward a little less than OE.
        let up = (along + fwd * (0.08 * (2.0 - t)))
            .try_normalize()
            .unwrap_or(along);
        let spinous = if k == 0 { 26.0 } else { 14.0 + (4.0 - t) * 1.0 };
        out.push((
            *name,
            *label,
            cervical_vertebra(c, frame(up, Vec3::X), s, spinous),
        ));
    }
    out
}
