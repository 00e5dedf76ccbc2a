//! A chain model's muscle paths: straight segments between path points
//! (HYOID has no wrap objects), each muscle's length and its moment arm
//! about each independent coordinate, `r = −dL/dq` through the couplers
//! (OpenSim's convention: a positive arm means that shortening the muscle
//! increases the coordinate).
//!
//! Layer: muscle paths (tests/layers.rs reads this line).

use glam::DVec3;

use super::kinematics::ChainKinematics;
use super::model::{ChainModel, PathPoint};

/// Every muscle's path in one pose.
#[derive(Debug, Clone)]
pub struct ChainPaths {
    /// The path points now (model frame, mm), per muscle.
    pub points_mm: Vec<Vec<DVec3>>,
    pub length_mm: Vec<f64>,
    /// `moment_arm_mm[muscle][coordinate]` (mm per radian).
    pub moment_arm_mm: Vec<Vec<f64>>,
}

/// The paths of every muscle of `model` placed by `kin`.
///
/// Behavior: each path point moves with its body; the length is the sum
/// of the segments, its derivative the sum of each segment's direction
/// times the difference of its ends' rates (from the bodies' twists).
/// Two path points at one place add nothing to either.
pub fn chain_paths(model: &ChainModel, kin: &ChainKinematics) -> ChainPaths {
    paths_of(model.muscles.iter().map(|m| &m.path[..]), kin)
}

/// The paths of `model`'s dampers placed by `kin` (as [`chain_paths`]).
pub fn damper_paths(model: &ChainModel, kin: &ChainKinematics) -> ChainPaths {
    paths_of(model.dampers.iter().map(|d| &d.path[..]), kin)
}

fn paths_of<'a>(
    paths: impl ExactSizeIterator<Item = &'a [PathPoint]>,
    kin: &ChainKinematics,
) -> ChainPaths {
    let n = kin.q_rad.len();
    let mut out = ChainPaths {
        points_mm: Vec::with_capacity(paths.len()),
        length_mm: Vec::with_capacity(paths.len()),
        moment_arm_mm: Vec::with_capacity(paths.len()),
    };
    for path in paths {
        let pts: Vec<DVec3> = path
            .iter()
            .map(|p| kin.point_mm(p.body, p.xyz_mm))
            .collect();
        let mut length = 0.0;
        let mut arms = vec![0.0; n];
        for (i, seg) in pts.windows(2).enumerate() {
            let d = seg[1] - seg[0];
            let l = d.length();
            length += l;
            let Some(u) = d.try_normalize() else {
                continue;
            };
            let (b0, b1) = (path[i].body, path[i + 1].body);
            if b0 == b1 {
                continue;
            }
            for (k, arm) in arms.iter_mut().enumerate() {
                let v =
                    kin.twists[b1][k].velocity_of(seg[1]) - kin.twists[b0][k].velocity_of(seg[0]);
                *arm -= u.dot(v);
            }
        }
        out.points_mm.push(pts);
        out.length_mm.push(length);
        out.moment_arm_mm.push(arms);
    }
    out
}
