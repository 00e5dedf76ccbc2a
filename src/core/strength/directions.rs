//! The directions a strength is asked for: the six principal ones, a
//! sphere of directions, and the directions in one plane (for the polar
//! charts).
//!
//! A direction is the moment the muscles exert on the head, as a unit
//! vector in the thorax frame (x ventral, y left, z cranial): +y is
//! flexion (face down, docs/model.md §Signs), −x bending to the left (α +),
//! +z rotation to the left (γ +).

use glam::DVec3;

/// One of the six directions a dynamometer measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Principal {
    Flexion,
    Extension,
    LeftBending,
    RightBending,
    LeftRotation,
    RightRotation,
}

impl Principal {
    /// All six, in the order of the reports.
    pub const ALL: [Principal; 6] = [
        Principal::Flexion,
        Principal::Extension,
        Principal::LeftBending,
        Principal::RightBending,
        Principal::LeftRotation,
        Principal::RightRotation,
    ];

    /// The muscles' moment on the head, a unit vector.
    pub fn moment_dir(self) -> DVec3 {
        match self {
            Principal::Flexion => DVec3::Y,
            Principal::Extension => -DVec3::Y,
            Principal::LeftBending => -DVec3::X,
            Principal::RightBending => DVec3::X,
            Principal::LeftRotation => DVec3::Z,
            Principal::RightRotation => -DVec3::Z,
        }
    }

    /// A word or two, for a chart's axis.
    pub fn short_label(self) -> &'static str {
        match self {
            Principal::Flexion => "flexion",
            Principal::Extension => "extension",
            Principal::LeftBending => "left bend",
            Principal::RightBending => "right bend",
            Principal::LeftRotation => "left turn",
            Principal::RightRotation => "right turn",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Principal::Flexion => "flexion",
            Principal::Extension => "extension",
            Principal::LeftBending => "left lateral bending",
            Principal::RightBending => "right lateral bending",
            Principal::LeftRotation => "left axial rotation",
            Principal::RightRotation => "right axial rotation",
        }
    }
}

/// A plane of moment directions, for one polar chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Plane {
    /// Flexion–extension and lateral bending (moments about horizontal axes).
    Bending,
    /// Flexion–extension and axial rotation.
    SagittalRotation,
    /// Lateral bending and axial rotation.
    FrontalRotation,
}

impl Plane {
    pub const ALL: [Plane; 3] = [
        Plane::Bending,
        Plane::SagittalRotation,
        Plane::FrontalRotation,
    ];

    /// The plane's two axes: the direction at 0° and at 90° of the chart.
    pub fn axes(self) -> (Principal, Principal) {
        match self {
            Plane::Bending => (Principal::Flexion, Principal::LeftBending),
            Plane::SagittalRotation => (Principal::Flexion, Principal::LeftRotation),
            Plane::FrontalRotation => (Principal::LeftBending, Principal::LeftRotation),
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Plane::Bending => "flexion–extension × lateral bending",
            Plane::SagittalRotation => "flexion–extension × axial rotation",
            Plane::FrontalRotation => "lateral bending × axial rotation",
        }
    }

    /// `n` directions evenly around the plane, the first along its 0° axis.
    pub fn directions(self, n: usize) -> Vec<DVec3> {
        let (a, b) = self.axes();
        (0..n)
            .map(|i| {
                let th = std::f64::consts::TAU * i as f64 / n as f64;
                a.moment_dir() * th.cos() + b.moment_dir() * th.sin()
            })
            .collect()
    }
}

/// The most directions a study spreads over the sphere.
pub const MAX_DIRECTIONS: usize = 10_000;

/// `n` directions spread evenly over the sphere (a Fibonacci lattice;
/// `n` ≥ 1), deterministic.
pub fn sphere(n: usize) -> Vec<DVec3> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let th = golden * i as f64;
            DVec3::new(r * th.cos(), r * th.sin(), z)
        })
        .collect()
}
