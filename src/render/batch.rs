//! A frame's instances, grouped into draws by layer and mesh: bones, muscle
//! tubes, markers, translucent wrap surfaces, and the overlay (arrows and
//! their markers).

use glam::{Mat4, Vec3};

use super::{Draw, Instance, Layer, Units};
use crate::scene::{tube_matrix, Marker, Scene, Unit};

/// Instances and the draws that cover them, in drawing order.
#[derive(Default)]
struct Batch {
    inst: Vec<Instance>,
    draws: Vec<Draw>,
}

impl Batch {
    /// Adds `items` as one draw of `mesh` in `layer` (none if empty).
    fn group(&mut self, layer: Layer, mesh: usize, items: impl Iterator<Item = Instance>) {
        let start = self.inst.len() as u32;
        self.inst.extend(items);
        if self.inst.len() as u32 > start {
            self.draws.push(Draw {
                layer,
                mesh,
                instances: start..self.inst.len() as u32,
            });
        }
    }
}

/// Every instance of `scene` and the draws that cover them.
pub(super) fn instances(scene: &Scene, units: &Units) -> (Vec<Instance>, Vec<Draw>) {
    let mut b = Batch::default();
    for bone in &scene.bones {
        if bone.mesh < units.cylinder {
            b.group(
                Layer::Opaque,
                bone.mesh,
                std::iter::once(Instance {
                    m: bone.world_from_mesh.to_cols_array_2d(),
                    color: bone.color,
                }),
            );
        }
    }
    b.group(
        Layer::Opaque,
        units.cylinder,
        scene.tubes.iter().map(|t| Instance {
            m: tube_matrix(t.a_mm, t.b_mm, t.radius_mm).to_cols_array_2d(),
            color: t.color,
        }),
    );
    b.group(
        Layer::Opaque,
        units.sphere,
        scene.markers.iter().map(marker),
    );
    for unit in [Unit::Sphere, Unit::Cylinder] {
        let mesh = match unit {
            Unit::Sphere => units.sphere,
            Unit::Cylinder => units.cylinder,
        };
        b.group(
            Layer::Translucent,
            mesh,
            scene
                .surfaces
                .iter()
                .filter(|s| s.unit == unit)
                .map(|s| Instance {
                    m: s.world_from_unit.to_cols_array_2d(),
                    color: s.color,
                }),
        );
    }
    // Arrows: a cylinder shaft and a cone head each.
    let parts: Vec<[Instance; 2]> = scene.arrows.iter().map(arrow_parts).collect();
    for (k, mesh) in [units.cylinder, units.cone].into_iter().enumerate() {
        b.group(Layer::Overlay, mesh, parts.iter().map(|p| p[k]));
    }
    b.group(
        Layer::Overlay,
        units.sphere,
        scene.overlay_markers.iter().map(marker),
    );
    (b.inst, b.draws)
}

/// A marker as a unit sphere's instance.
fn marker(m: &Marker) -> Instance {
    Instance {
        m: sphere_matrix(m.centre_mm, m.radius_mm),
        color: m.color,
    }
}

/// An arrow's shaft (unit cylinder) and head (unit cone) instances.
fn arrow_parts(a: &crate::scene::Arrow) -> [Instance; 2] {
    let len = (a.tip_mm - a.tail_mm).length();
    let head = (len * 0.28).clamp(6.0, 16.0).min(len);
    let dir = (a.tip_mm - a.tail_mm).try_normalize().unwrap_or(Vec3::Z);
    let neck = a.tip_mm - dir * head;
    [
        Instance {
            m: tube_matrix(a.tail_mm, neck, a.radius_mm).to_cols_array_2d(),
            color: a.color,
        },
        Instance {
            m: tube_matrix(neck, a.tip_mm, a.radius_mm * 2.6).to_cols_array_2d(),
            color: a.color,
        },
    ]
}

fn sphere_matrix(c: Vec3, r: f32) -> [[f32; 4]; 4] {
    Mat4::from_scale_rotation_translation(Vec3::splat(r), glam::Quat::IDENTITY, c)
        .to_cols_array_2d()
}
