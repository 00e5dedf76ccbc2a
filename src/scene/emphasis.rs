//! What a lesson step points at: the muscles, joint reactions and
//! ligaments that glow in the 3D view while the rest dims.

use super::Rgba;
use crate::core::Model;

/// The muscles, joint reactions and ligaments a lesson highlights, as bit
/// sets by index (muscle i is bit i).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Emphasis {
    pub muscles: u64,
    pub reactions: u8,
    pub ligaments: u8,
}

impl Emphasis {
    /// The emphasis of a list of the model's force names.
    pub fn of_names(model: &Model, names: &[String]) -> Emphasis {
        let mut e = Emphasis::default();
        for n in names {
            if let Some(m) = model.muscle_id(n) {
                e.muscles |= 1u64 << (m.index() % 64);
            } else if let Some(si) = model.steps.iter().position(|s| &s.reaction.name == n) {
                e.reactions |= 1u8 << (si % 8);
            } else if let Some(ci) = model.ligaments.iter().position(|l| &l.name == n) {
                e.ligaments |= 1u8 << (ci % 8);
            }
        }
        e
    }
}

/// A colour faded towards the background (what a lesson does not point at).
pub(super) fn dim(c: Rgba) -> Rgba {
    [
        c[0] * 0.3 + 0.06,
        c[1] * 0.3 + 0.06,
        c[2] * 0.3 + 0.07,
        c[3],
    ]
}
