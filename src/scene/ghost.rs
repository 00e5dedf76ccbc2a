//! Compare mode's ghosts: A's muscles and force arrows drawn as
//! translucent tubes in B's scene, so both states show in one view.

use super::{tube_matrix, Scene, SurfaceInstance, Unit, PINNED_GHOST_RGBA};

/// A muscle tube thinner than this carries no force (an inactive muscle is
/// drawn at 1 mm, [`super::muscle_radius_mm`]); it gets no ghost.
const INACTIVE_RADIUS_MM: f32 = 1.01;
/// A ghost is this much wider than what it stands for, so that where A and
/// B coincide A shows as a halo round B.
const HALO_MM: f32 = 0.8;

/// Adds `pinned`'s pulling muscles and its arrows to `scene` as
/// translucent ghosts (the translucent layer, drawn after the opaque one).
///
/// Behavior: `scene`'s own content is unchanged; A's bones are not drawn.
pub fn add_ghosts(scene: &mut Scene, pinned: &Scene) {
    let ghost = |a, b, r| SurfaceInstance {
        unit: Unit::Cylinder,
        world_from_unit: tube_matrix(a, b, r),
        color: PINNED_GHOST_RGBA,
    };
    for t in pinned
        .tubes
        .iter()
        .filter(|t| t.radius_mm > INACTIVE_RADIUS_MM)
    {
        scene
            .surfaces
            .push(ghost(t.a_mm, t.b_mm, t.radius_mm + HALO_MM));
    }
    for a in &pinned.arrows {
        scene
            .surfaces
            .push(ghost(a.tail_mm, a.tip_mm, a.radius_mm + HALO_MM));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Arrow, Tube};
    use glam::Vec3;

    #[test]
    fn pulling_muscles_and_arrows_get_a_ghost_each() {
        let tube = |r| Tube {
            a_mm: Vec3::ZERO,
            b_mm: Vec3::Z,
            radius_mm: r,
            color: [1.0; 4],
            muscle: 0,
        };
        let pinned = Scene {
            tubes: vec![tube(1.0), tube(3.0)],
            arrows: vec![Arrow {
                tail_mm: Vec3::ZERO,
                tip_mm: Vec3::X,
                radius_mm: 2.0,
                color: [1.0; 4],
            }],
            ..Default::default()
        };
        let mut scene = Scene {
            tubes: vec![tube(2.0)],
            ..Default::default()
        };
        let before = scene.clone();
        add_ghosts(&mut scene, &pinned);
        assert_eq!(scene.tubes, before.tubes);
        assert_eq!(scene.surfaces.len(), 2);
        assert!(scene.surfaces.iter().all(|s| s.color == PINNED_GHOST_RGBA));
    }
}
