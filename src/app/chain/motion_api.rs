//! Motion mode from outside the UI (the JS API, the tests): run a
//! scenario of the chain model shown and get its series, open motion mode
//! at an instant, read where it is.

use crate::app::NeckloadApp;
use crate::core::chain::run::{run_motion, MotionRequest};
use crate::core::chain::scenario::{scenario, Start, SCENARIOS};
use crate::core::report::motion::motion_json;

impl NeckloadApp {
    /// Runs scenario `name` on the chain model shown, from `start`
    /// (`"excited"`, `"balanced"` or `"rest"`; none: excited), without
    /// showing it.
    ///
    /// Returns: the JSON of `neckload simulate --scenario NAME --json`, or
    /// what is wrong (no chain model shown, no such scenario or start).
    pub fn simulate_json(&self, name: &str, start: Option<&str>) -> Result<String, String> {
        let c = self
            .active_chain()
            .ok_or("simulate takes a chain model: show HYOID 1.2 first (setModel(\"hyoid12\"))")?;
        let mut request = MotionRequest::of(scenario(name)?);
        if let Some(s) = start {
            request.start = Start::parse(s).ok_or_else(|| {
                format!("start {s:?}: give \"excited\", \"balanced\" or \"rest\"")
            })?;
        }
        let run = run_motion(&c.model, request)?;
        Ok(motion_json(&c.model, &run))
    }

    /// Opens motion mode on scenario `name` of the chain model shown —
    /// paused at `t_s`, or playing from the start — or closes it (`None`).
    ///
    /// Returns: what is wrong, if anything.
    pub fn show_motion(&mut self, name: Option<&str>, t_s: Option<f64>) -> Result<(), String> {
        let c = self
            .shown_view_mut()
            .and_then(|v| v.as_any_mut().downcast_mut::<super::ChainState>())
            .ok_or("motion mode takes a chain model: show HYOID 1.2 first")?;
        let Some(name) = name else {
            c.set_motion(false);
            return Ok(());
        };
        let i = SCENARIOS
            .iter()
            .position(|s| s.name == name)
            .ok_or_else(|| scenario(name).err().unwrap_or_default())?;
        c.motion.scenario = i;
        c.set_motion(true);
        if let Some(t) = t_s {
            c.motion.playing = false;
            c.motion.t_s = t.max(0.0);
        }
        c.update();
        self.view.mark_dirty();
        Ok(())
    }

    /// Motion mode's state as JSON: `{open, scenario, t_s, duration_s,
    /// playing, speed}`, or `null` without a chain model shown.
    pub fn motion_state_json(&self) -> String {
        let Some(c) = self.active_chain() else {
            return "null".into();
        };
        let m = &c.motion;
        serde_json::json!({
            "open": m.open,
            "scenario": m.scenario_name(),
            "t_s": m.t_s,
            "duration_s": m.duration_s(),
            "playing": m.playing,
            "speed": m.speed,
        })
        .to_string()
    }
}
