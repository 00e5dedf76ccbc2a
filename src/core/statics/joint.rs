//! Compression and shear at each joint: the joint reaction in the joint's
//! own frame (docs/model.md §Joint frames).
//!
//! Behavior: the compression axis n comes from the model's points in the
//! pose (`JointNormal`), the anterior–posterior axis is the x-axis of the
//! body above the joint made perpendicular to n, and the lateral axis is
//! n × AP (to the left). The load is what the body above presses on the
//! one below, minus the reaction on the free body: compression is + when
//! it presses along −n (the joint squeezed), anterior shear + when it
//! pushes forward, lateral shear + when it pushes to the left.

use glam::DVec3;

use super::Solution;
use crate::core::model::{JointFrame, JointNormal, Model};

/// One joint's load in its own frame (N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLoad {
    pub compression_n: f64,
    pub shear_ap_n: f64,
    pub shear_lateral_n: f64,
    /// The frame in the pose: compression axis (cranial), anterior, left.
    pub normal: DVec3,
    pub anterior: DVec3,
    pub left: DVec3,
}

impl JointLoad {
    /// `load` (what the body above presses on the one below) in the frame
    /// (normal, anterior, left): compression + along −normal.
    pub fn of(load: DVec3, normal: DVec3, anterior: DVec3, left: DVec3) -> JointLoad {
        JointLoad {
            compression_n: -load.dot(normal),
            shear_ap_n: load.dot(anterior),
            shear_lateral_n: load.dot(left),
            normal,
            anterior,
            left,
        }
    }

    /// |shear| in the joint's plane (N).
    pub fn shear_n(&self) -> f64 {
        self.shear_ap_n.hypot(self.shear_lateral_n)
    }
}

impl Solution {
    /// The joint frame of `frame` in this pose: (normal, anterior, left).
    pub fn joint_axes(&self, frame: &JointFrame) -> (DVec3, DVec3, DVec3) {
        let p = |i| self.kin.points_mm[i];
        let n = match frame.normal {
            JointNormal::Along([a, b]) => p(b) - p(a),
            JointNormal::Plane([a, b, c]) => (p(b) - p(a)).cross(p(c) - p(a)),
        }
        .normalize_or_zero();
        let x = self.kin.world_from_body[frame.body].transform_vector3(DVec3::X);
        let ap = (x - n * x.dot(n)).normalize_or_zero();
        (n, ap, n.cross(ap))
    }

    /// Step `si`'s joint load in its frame; `None` if the step is not
    /// solved or the model gives the joint no frame.
    pub fn joint_load(&self, model: &Model, si: usize) -> Option<JointLoad> {
        let frame = model.steps.get(si)?.reaction.frame.as_ref()?;
        let reaction = self.steps.get(si)?.as_ref()?.reaction_n;
        let (n, ap, left) = self.joint_axes(frame);
        // What the body above presses on the one below.
        Some(JointLoad::of(-reaction, n, ap, left))
    }
}
