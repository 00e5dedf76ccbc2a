//! `window.neckload`'s motion functions: run a scenario of the chain
//! model shown and get its series (`simulate`), open motion mode at an
//! instant (`showMotion`), read where it is (`motionState`). A scenario
//! the model lacks is no exception: the call returns `null` or false and
//! the notice names the scenarios (a wrong type is a `TypeError`, as for
//! every function).

use wasm_bindgen::prelude::*;

use super::api::{number, text, WebHandle};
use super::WebApp;

#[wasm_bindgen]
impl WebHandle {
    /// Runs scenario `scenario` (`"rear8"`, `"gz9"` …) on the chain model
    /// shown from `start` (`"excited"`, the default, `"balanced"` or
    /// `"rest"`) and
    /// returns `neckload simulate --scenario NAME --json`'s series as an
    /// object; `null` (and the notice says why) when it cannot.
    pub fn simulate(&self, scenario: JsValue, start: JsValue) -> Result<JsValue, JsValue> {
        let f = "simulate";
        let name = text(
            &scenario,
            f,
            "scenario",
            "a scenario's name, e.g. \"rear8\"",
        )?;
        let start = if start.is_undefined() {
            None
        } else {
            Some(text(
                &start,
                f,
                "start",
                "\"excited\", \"balanced\" or \"rest\"",
            )?)
        };
        let Some(mut w) = self.runner.app_mut::<WebApp>() else {
            return Ok(JsValue::NULL);
        };
        match w.app.simulate_json(&name, start.as_deref()) {
            Ok(json) => Ok(js_sys::JSON::parse(&json).unwrap_or(JsValue::NULL)),
            Err(e) => {
                w.app.notice = Some(e);
                Ok(JsValue::NULL)
            }
        }
    }

    /// Opens motion mode on `scenario` of the chain model shown, paused at
    /// `t` seconds (or playing from the start when `t` is left out), or
    /// closes it (`null`); false (and the notice says why) when it cannot.
    #[wasm_bindgen(js_name = showMotion)]
    pub fn show_motion(&self, scenario: JsValue, t: JsValue) -> Result<bool, JsValue> {
        let f = "showMotion";
        let name = if scenario.is_null() {
            None
        } else {
            Some(text(
                &scenario,
                f,
                "scenario",
                "a scenario's name, e.g. \"rear8\", or null",
            )?)
        };
        let t = if t.is_undefined() {
            None
        } else {
            Some(number(&t, f, "t (seconds)")?)
        };
        let mut ok = false;
        let ran = self.with_app(|app, _| match app.show_motion(name.as_deref(), t) {
            Ok(()) => ok = true,
            Err(e) => app.notice = Some(e),
        });
        Ok(ran && ok)
    }

    /// Motion mode's state: `{open, scenario, t_s, duration_s, playing,
    /// speed}`; `null` without a chain model shown.
    #[wasm_bindgen(js_name = motionState)]
    pub fn motion_state(&self) -> JsValue {
        self.json_of(crate::app::NeckloadApp::motion_state_json)
    }
}
