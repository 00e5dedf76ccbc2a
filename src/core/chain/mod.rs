//! Chain models: HYOID 1.2 (Mortensen, Vasavada and Merryweather 2018) and
//! any OpenSim neck of its kind, imported by `neckload import-osim`
//! (docs/model.md §HYOID). Bodies in a chain, rotations driven by a few
//! independent coordinates through linear couplers, muscles along path
//! points that may cross several joints.
//!
//! Layers, as the lumped model's: `file` and `model` (3) → `kinematics`
//! (4) → `paths` (5) → `statics` (6) → `strength` (7). Each file says its
//! own in a `//! Layer: …` line, which tests/layers.rs reads: a new model's
//! folder needs no edit of the test.

pub mod base_motion;
pub mod boxqp;
pub mod bushings;
mod check;
pub mod criterion;
pub mod dampers;
pub mod dynamics;
pub mod excitation;
pub mod file;
pub mod injury;
pub mod inverse;
pub mod kinematics;
pub mod limits;
mod load;
pub mod millard;
pub mod model;
pub mod motion;
pub mod motion_spec;
pub mod muscle_dynamics;
pub mod paths;
pub mod pose;
pub mod pulse;
pub mod reactions;
pub mod restraint;
pub mod run;
pub mod scenario;
pub mod simulate;
pub mod statics;
pub mod strength;
