//! Which model the app shows: the paper's or HYOID 1.2.

/// Which model the app shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelChoice {
    /// The paper's model: 14 lines of action, body by body.
    Snijders1991,
    /// HYOID 1.2 (Mortensen et al. 2018): 72 muscles on a chain of bodies.
    Hyoid12,
}

impl ModelChoice {
    pub const ALL: [ModelChoice; 2] = [ModelChoice::Snijders1991, ModelChoice::Hyoid12];

    /// The name in links and on the command line (`--model-name`).
    pub fn name(self) -> &'static str {
        match self {
            ModelChoice::Snijders1991 => "snijders1991",
            ModelChoice::Hyoid12 => "hyoid12",
        }
    }

    /// The name in the model switch.
    pub fn label(self) -> &'static str {
        match self {
            ModelChoice::Snijders1991 => "Snijders 1991 · 14 lines",
            ModelChoice::Hyoid12 => "HYOID 1.2 · 72 muscles",
        }
    }

    pub fn parse(s: &str) -> Option<ModelChoice> {
        ModelChoice::ALL.into_iter().find(|m| m.name() == s)
    }
}
