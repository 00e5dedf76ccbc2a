//! Ids and units: the names every layer of the core shares.
//!
//! The bottom layer of the core (ARCHITECTURE.md §Layers): it imports
//! nothing of the core. Indices into the model's lists are named for what
//! they index, so that a signature says which list a number belongs to.

/// Declares an index type: a `usize` named for the list it indexes, so
/// that a signature says which list a number belongs to. Lists of the model
/// and of a solution are indexed by it directly (`points[id]`).
macro_rules! index_type {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
        pub struct $name(pub usize);

        impl $name {
            /// The index into its list.
            pub const fn index(self) -> usize {
                self.0
            }
        }

        impl<T> std::ops::Index<$name> for [T] {
            type Output = T;
            fn index(&self, i: $name) -> &T {
                &self[i.0]
            }
        }

        impl<T> std::ops::IndexMut<$name> for [T] {
            fn index_mut(&mut self, i: $name) -> &mut T {
                &mut self[i.0]
            }
        }

        impl<T> std::ops::Index<$name> for Vec<T> {
            type Output = T;
            fn index(&self, i: $name) -> &T {
                &self[i.0]
            }
        }

        impl<T> std::ops::IndexMut<$name> for Vec<T> {
            fn index_mut(&mut self, i: $name) -> &mut T {
                &mut self[i.0]
            }
        }
    };
}

index_type!(
    /// Index of a body in `Model::bodies` (0 is the fixed ground, the thorax).
    BodyId
);
index_type!(
    /// Index of a point in `Model::points`.
    PointId
);

impl BodyId {
    /// The fixed ground (the thorax), always the first body.
    pub const GROUND: BodyId = BodyId(0);
}

index_type!(
    /// Index of a muscle in `Model::muscles`.
    MuscleId
);
index_type!(
    /// Index of a wrap surface in `Model::surfaces`.
    SurfaceId
);
index_type!(
    /// Index of a static step in `Model::steps`.
    StepId
);

/// One of the three head angles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Angle {
    /// β, flexion (+, face down) and extension (−) in the sagittal plane.
    Beta,
    /// α, lateral flexion, + to the left.
    Alpha,
    /// γ, axial rotation, + to the left.
    Gamma,
}

impl Angle {
    /// All three, in the order β, α, γ.
    pub const ALL: [Angle; 3] = [Angle::Beta, Angle::Alpha, Angle::Gamma];

    /// The name used in the model file and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Angle::Beta => "beta",
            Angle::Alpha => "alpha",
            Angle::Gamma => "gamma",
        }
    }

    /// The Greek letter.
    pub fn symbol(self) -> &'static str {
        match self {
            Angle::Beta => "β",
            Angle::Alpha => "α",
            Angle::Gamma => "γ",
        }
    }

    /// Index into `[β, α, γ]`.
    pub fn index(self) -> usize {
        match self {
            Angle::Beta => 0,
            Angle::Alpha => 1,
            Angle::Gamma => 2,
        }
    }

    /// Parses `beta`, `alpha` or `gamma`.
    pub fn parse(s: &str) -> Option<Angle> {
        Angle::ALL.into_iter().find(|a| a.name() == s)
    }
}

/// The range of one head angle, degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleRange {
    pub min_deg: f64,
    pub max_deg: f64,
}

/// Three numbers `x,y,z` (a point or a vector, as the command line and the
/// links write one); `None` unless there are exactly three numbers.
pub fn parse_vec3(s: &str) -> Option<glam::DVec3> {
    let v: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .ok()?;
    match v.as_slice() {
        [x, y, z] => Some(glam::DVec3::new(*x, *y, *z)),
        _ => None,
    }
}
