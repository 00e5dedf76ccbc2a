//! The scene: what the 3D view shows for one solution, as plain data — bone
//! instances with their placements, muscle tubes, force arrows, markers —
//! and the orbit camera. No GPU here; the renderer draws a [`Scene`].

pub mod anatomy;
pub mod chain;
pub mod emphasis;
pub mod ghost;

use emphasis::dim;
pub use emphasis::Emphasis;
pub mod mesh;
pub mod palette;

use glam::{DVec3, Mat3, Mat4, Quat, Vec2, Vec3};

use crate::core::ids::MuscleId;
use crate::core::model::{BodyId, Model, PointId, Unknown};
use crate::core::Solution;
use anatomy::Bone;

pub use palette::*;

/// Arrow length per newton, mm/N.
pub const ARROW_MM_PER_N: f32 = 0.45;
/// Longest arrow drawn, mm (longer forces are capped; the bars give values).
pub const ARROW_MAX_MM: f32 = 170.0;

/// One placed copy of a mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshInstance {
    /// Index into the bone list (see [`anatomy::build_bones`]).
    pub mesh: usize,
    pub world_from_mesh: Mat4,
    pub color: Rgba,
}

/// A cylinder between two points: one straight piece of a muscle's path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tube {
    pub a_mm: Vec3,
    pub b_mm: Vec3,
    pub radius_mm: f32,
    pub color: Rgba,
    /// Index into the model's muscles.
    pub muscle: usize,
}

/// A unit mesh of the renderer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// Radius 1 about the origin.
    Sphere,
    /// Radius 1 about the z-axis, z from 0 to 1.
    Cylinder,
}

/// A translucent wrap surface: a unit mesh placed (and scaled) in the world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceInstance {
    pub unit: Unit,
    pub world_from_unit: Mat4,
    pub color: Rgba,
}

/// An arrow from tail to tip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arrow {
    pub tail_mm: Vec3,
    pub tip_mm: Vec3,
    pub radius_mm: f32,
    pub color: Rgba,
}

/// A small sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Marker {
    pub centre_mm: Vec3,
    pub radius_mm: f32,
    pub color: Rgba,
}

/// What is drawn in one frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scene {
    pub bones: Vec<MeshInstance>,
    /// Wrap surfaces, drawn translucent after the opaque meshes.
    pub surfaces: Vec<SurfaceInstance>,
    pub tubes: Vec<Tube>,
    /// Drawn on top of everything, so forces inside bones stay visible.
    pub arrows: Vec<Arrow>,
    pub markers: Vec<Marker>,
    /// Markers drawn on top (joint centres).
    pub overlay_markers: Vec<Marker>,
}

/// Something under the mouse.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pick {
    Bone(usize),
    Muscle(usize),
}

/// Options of the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneStyle {
    pub show_forces: bool,
    pub show_muscles: bool,
    /// Draw the wrap surfaces (translucent) and the tangent points.
    pub show_surfaces: bool,
    pub highlight: Option<Pick>,
    /// What a lesson step points at: those glow, the rest dims.
    pub emphasis: Option<Emphasis>,
}

impl Default for SceneStyle {
    fn default() -> Self {
        SceneStyle {
            show_forces: true,
            show_muscles: true,
            show_surfaces: true,
            highlight: None,
            emphasis: None,
        }
    }
}

/// Segments per wrapped arc when a path is drawn.
const ARC_SEGMENTS: usize = 12;
/// A muscle's tube radius for a force.
pub fn muscle_radius_mm(force_n: f64) -> f32 {
    if force_n <= 1e-6 {
        1.0
    } else {
        (1.6 + 1.1 * (force_n as f32 / 10.0).sqrt()).min(6.5)
    }
}

/// A muscle's colour for a force, relative to the head weight: orange for
/// small, red for large, grey for inactive.
pub fn muscle_rgba(force_n: f64, head_weight_n: f64) -> Rgba {
    if force_n <= 1e-6 {
        return INACTIVE_RGBA;
    }
    let t = (force_n / head_weight_n.max(1.0)).clamp(0.0, 2.0) as f32 / 2.0;
    let lerp = |a: f32, b: f32| a + (b - a) * t;
    [lerp(1.0, 0.75), lerp(0.55, 0.02), lerp(0.10, 0.02), 1.0]
}

pub(crate) fn brighten(c: Rgba) -> Rgba {
    [c[0] * 0.5 + 0.5, c[1] * 0.5 + 0.5, c[2] * 0.5 + 0.45, c[3]]
}

pub(crate) fn mat4(a: &glam::DAffine3) -> Mat4 {
    Mat4::from(a.as_affine3a())
}

/// Whether muscle `i`'s step was solved.
pub fn muscle_solved(model: &Model, sol: &Solution, i: usize) -> bool {
    sol.solved(model, Unknown::Muscle(MuscleId(i)))
}

/// Builds the scene of a solution.
pub fn build_scene(model: &Model, bones: &[Bone], sol: &Solution, style: SceneStyle) -> Scene {
    let mut scene = Scene::default();
    push_bones(&mut scene, bones, sol, style);
    if style.show_muscles {
        push_muscles(&mut scene, model, sol, style);
    }
    if style.show_surfaces && sol.options.paths == crate::core::wrap::PathMode::Wrapped {
        push_surfaces(&mut scene, model, sol);
    }
    push_anchors(&mut scene, model, sol);
    if style.show_forces {
        push_forces(&mut scene, model, sol, style.emphasis);
    }
    scene
}

/// Each bone placed by its body, the one under the mouse brightened.
fn push_bones(scene: &mut Scene, bones: &[Bone], sol: &Solution, style: SceneStyle) {
    for (i, b) in bones.iter().enumerate() {
        scene.bones.push(bone_instance(
            i,
            mat4(&sol.kin.world_from_body[b.body]),
            style,
        ));
    }
}

/// Bone `i` placed at `world_from_mesh`, brightened under the mouse.
pub(crate) fn bone_instance(i: usize, world_from_mesh: Mat4, style: SceneStyle) -> MeshInstance {
    let color = if style.highlight == Some(Pick::Bone(i)) {
        brighten(BONE_RGBA)
    } else {
        BONE_RGBA
    };
    MeshInstance {
        mesh: i,
        world_from_mesh,
        color,
    }
}

/// Each muscle as tubes along its path, coloured by its force; the points
/// where it meets and leaves a wrap surface if those are shown.
fn push_muscles(scene: &mut Scene, model: &Model, sol: &Solution, style: SceneStyle) {
    let w = sol.loads.head_weight_n;
    for i in 0..model.muscles.len() {
        let f = if muscle_solved(model, sol, i) {
            sol.muscle_n[i]
        } else {
            0.0
        };
        let mut color = muscle_rgba(f, w);
        if style.highlight == Some(Pick::Muscle(i)) {
            color = brighten(color);
        }
        if let Some(e) = style.emphasis {
            color = if e.muscles & (1u64 << (i % 64)) != 0 {
                brighten(color)
            } else {
                dim(color)
            };
        }
        let path = &sol.paths[i];
        let line = path.polyline(model, &sol.kin, ARC_SEGMENTS);
        for ab in line.windows(2) {
            scene.tubes.push(Tube {
                a_mm: ab[0].as_vec3(),
                b_mm: ab[1].as_vec3(),
                radius_mm: muscle_radius_mm(f),
                color,
                muscle: i,
            });
        }
        if style.show_surfaces {
            for w in &path.wraps {
                for at in [w.start_world_mm, w.end_world_mm] {
                    scene.markers.push(Marker {
                        centre_mm: at.as_vec3(),
                        radius_mm: muscle_radius_mm(f) + 0.8,
                        color: TANGENT_RGBA,
                    });
                }
            }
        }
    }
}

/// The wrap surfaces, translucent.
fn push_surfaces(scene: &mut Scene, model: &Model, sol: &Solution) {
    for s in &model.surfaces {
        let world = crate::core::wrap::world_from_surface(&sol.kin.world_from_body[s.body], s);
        let (unit, local) = match s.shape {
            crate::core::wrap::Shape::Sphere { radius_mm } => (
                Unit::Sphere,
                Mat4::from_scale(Vec3::splat(radius_mm as f32)),
            ),
            crate::core::wrap::Shape::Ellipsoid { radii_mm } => {
                (Unit::Sphere, Mat4::from_scale(radii_mm.as_vec3()))
            }
            crate::core::wrap::Shape::Cylinder {
                radius_mm,
                half_length_mm,
            } => (
                Unit::Cylinder,
                Mat4::from_translation(Vec3::new(0.0, 0.0, -half_length_mm as f32))
                    * Mat4::from_scale(Vec3::new(
                        radius_mm as f32,
                        radius_mm as f32,
                        2.0 * half_length_mm as f32,
                    )),
            ),
        };
        scene.surfaces.push(SurfaceInstance {
            unit,
            world_from_unit: mat4(&world) * local,
            color: SURFACE_RGBA,
        });
    }
}

/// The muscles' fixed attachment points on the thorax.
fn push_anchors(scene: &mut Scene, model: &Model, sol: &Solution) {
    for (i, p) in model.points.iter().enumerate() {
        if p.body == BodyId::GROUND && model.muscles.iter().any(|m| m.points.contains(&PointId(i)))
        {
            scene.markers.push(Marker {
                centre_mm: sol.kin.points_mm[i].as_vec3(),
                radius_mm: 2.6,
                color: ANCHOR_RGBA,
            });
        }
    }
}

/// The joint reactions and the ligament force as arrows.
fn push_forces(scene: &mut Scene, model: &Model, sol: &Solution, emphasis: Option<Emphasis>) {
    let colors = [FN_RGBA, FK_RGBA, FR_RGBA];
    let shade = |c: Rgba, on: bool| match emphasis {
        Some(_) if !on => dim(c),
        _ => c,
    };
    for (si, step) in model.steps.iter().enumerate() {
        if let Some(r) = sol.steps[si] {
            let at = sol.kin.points_mm[step.reaction.point];
            let on = emphasis.is_some_and(|e| e.reactions & (1u8 << (si % 8)) != 0);
            let c = shade(colors.get(si).copied().unwrap_or(FR_RGBA), on);
            push_arrow(scene, at, r.reaction_n, c);
            scene.overlay_markers.push(Marker {
                centre_mm: at.as_vec3(),
                radius_mm: 2.4,
                color: c,
            });
        }
    }
    for (ci, c) in model.ligaments.iter().enumerate() {
        if sol.solved(model, Unknown::Ligament(ci)) {
            let dir = sol.ligament_direction(model, ci);
            let on = emphasis.is_some_and(|e| e.ligaments & (1u8 << (ci % 8)) != 0);
            push_arrow(
                scene,
                sol.kin.points_mm[c.point],
                dir * sol.ligament_n[ci],
                shade(FT_RGBA, on),
            );
        }
    }
}

/// An arrow whose tip is at the point of application: the force pushes on
/// that point (as in the paper's Fig. 6, from the caudal on the cranial
/// structure).
pub(crate) fn push_arrow(scene: &mut Scene, at: DVec3, force_n: DVec3, color: Rgba) {
    let f = force_n.as_vec3();
    let len = (f.length() * ARROW_MM_PER_N).min(ARROW_MAX_MM);
    let Some(dir) = f.try_normalize() else {
        return;
    };
    if len < 1.0 {
        return;
    }
    let tip = at.as_vec3();
    scene.arrows.push(Arrow {
        tail_mm: tip - dir * len,
        tip_mm: tip,
        radius_mm: 2.2,
        color,
    });
}

/// The placement of a unit cylinder (z from 0 to 1, radius 1) as the tube
/// from `a` to `b` with radius `r`.
pub fn tube_matrix(a: Vec3, b: Vec3, r: f32) -> Mat4 {
    let d = b - a;
    let len = d.length();
    let rot = match d.try_normalize() {
        Some(dir) => Quat::from_rotation_arc(Vec3::Z, dir),
        None => Quat::IDENTITY,
    };
    Mat4::from_scale_rotation_translation(Vec3::new(r, r, len.max(1e-3)), rot, a)
}

/// The standard views.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// Oblique from the front left, the default.
    Oblique,
    /// From the right side, ventral to the right (the paper's Fig. 1).
    Lateral,
    /// From the front.
    Frontal,
    /// From behind.
    Dorsal,
}

impl View {
    pub const ALL: [View; 4] = [View::Oblique, View::Lateral, View::Frontal, View::Dorsal];

    pub fn name(self) -> &'static str {
        match self {
            View::Oblique => "oblique",
            View::Lateral => "lateral",
            View::Frontal => "frontal",
            View::Dorsal => "dorsal",
        }
    }

    pub fn parse(s: &str) -> Option<View> {
        View::ALL.into_iter().find(|v| v.name() == s)
    }
}

/// An orbit camera around a target point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub target_mm: Vec3,
    /// Azimuth of the eye about +z from +x.
    pub yaw_rad: f32,
    /// Elevation of the eye above the x–y plane.
    pub pitch_rad: f32,
    pub distance_mm: f32,
    pub fov_y_rad: f32,
}

impl Camera {
    /// The camera of a standard view.
    pub fn preset(view: View) -> Camera {
        let (yaw_deg, pitch_deg): (f32, f32) = match view {
            View::Oblique => (-55.0, 14.0),
            View::Lateral => (-90.0, 0.0),
            View::Frontal => (0.0, 4.0),
            View::Dorsal => (180.0, 4.0),
        };
        Camera {
            // Framed for the HYOID bones: the skull's crown (z ≈ 320 mm) to the
            // upper ribs, with a margin above.
            target_mm: Vec3::new(25.0, 0.0, 130.0),
            yaw_rad: yaw_deg.to_radians(),
            pitch_rad: pitch_deg.to_radians(),
            distance_mm: 860.0,
            fov_y_rad: 30f32.to_radians(),
        }
    }

    /// Eye position.
    pub fn eye_mm(&self) -> Vec3 {
        let (sy, cy) = self.yaw_rad.sin_cos();
        let (sp, cp) = self.pitch_rad.sin_cos();
        self.target_mm + Vec3::new(cp * cy, cp * sy, sp) * self.distance_mm
    }

    pub fn view_from_world(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.eye_mm(), self.target_mm, Vec3::Z)
    }

    /// Projection × view, depth 0…1 (wgpu).
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        let near = (self.distance_mm * 0.1).max(1.0);
        let far = self.distance_mm * 4.0 + 1000.0;
        glam::camera::rh::proj::directx::perspective(self.fov_y_rad, aspect.max(0.05), near, far)
            * self.view_from_world()
    }

    /// Drags the orbit: `delta` in pixels of a view `height_px` tall.
    pub fn orbit(&mut self, delta: Vec2, height_px: f32) {
        let k = std::f32::consts::PI / height_px.max(1.0);
        self.yaw_rad -= delta.x * k;
        self.pitch_rad = (self.pitch_rad + delta.y * k).clamp(-1.45, 1.45);
    }

    /// Moves the target in the view plane by `delta` pixels.
    pub fn pan(&mut self, delta: Vec2, height_px: f32) {
        let view = self.view_from_world();
        let right = Vec3::new(view.x_axis.x, view.y_axis.x, view.z_axis.x);
        let up = Vec3::new(view.x_axis.y, view.y_axis.y, view.z_axis.y);
        let mm_per_px = 2.0 * self.distance_mm * (self.fov_y_rad * 0.5).tan() / height_px.max(1.0);
        self.target_mm += (-right * delta.x + up * delta.y) * mm_per_px;
    }

    /// Zooms by a factor (> 1 moves closer).
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance_mm = (self.distance_mm / factor).clamp(150.0, 3000.0);
        }
    }

    /// The ray through a point of the view given in normalised device
    /// coordinates (x right, y up, −1…1): origin and unit direction.
    pub fn ray(&self, ndc: Vec2, aspect: f32) -> (Vec3, Vec3) {
        let inv = self.clip_from_world(aspect).inverse();
        let near = inv.project_point3(Vec3::new(ndc.x, ndc.y, 0.0));
        let far = inv.project_point3(Vec3::new(ndc.x, ndc.y, 1.0));
        let dir = (far - near).try_normalize().unwrap_or(Vec3::NEG_Z);
        (near, dir)
    }
}

/// The rotation part of a mesh placement.
pub fn rotation_of(m: &Mat4) -> Mat3 {
    Mat3::from_mat4(*m)
}
