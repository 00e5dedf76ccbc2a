//! The panels of the window, one file each: the top bar, posture, model,
//! loads and forces. Each is an `impl NeckloadApp` block that draws its
//! panel and changes only the app's inputs, style or camera.

pub(in crate::app) mod forces;
mod loads;
mod model;
pub(in crate::app) mod posture;
mod top_bar;
