//! `window.neckload`: the page's handle on the app, the JS API the
//! browser test and a page's own script use (pose, solution, exports,
//! models, lessons, compare mode, the camera and the notice).
//!
//! Every parameter is a `JsValue`, checked here: a caller may pass
//! anything, and a value of the wrong type is a `TypeError` that names
//! the function, the parameter and what it takes — never a string handed
//! to wasm-bindgen's glue unchecked (which traps with "memory access out
//! of bounds" on a number, an object or null).

use wasm_bindgen::prelude::*;

/// A `TypeError` for `neckload.function`'s `param`, which takes `takes`.
fn type_error(function: &str, param: &str, takes: &str, got: &JsValue) -> JsValue {
    let got = if got.is_null() {
        "null".to_string()
    } else if got.is_undefined() {
        "undefined".to_string()
    } else if js_sys::Array::is_array(got) {
        "an array".to_string()
    } else {
        match got.js_typeof().as_string().as_deref() {
            Some("string") => "a string".to_string(),
            Some("number") => format!("the number {}", got.as_f64().unwrap_or(f64::NAN)),
            Some(t) => format!("a {t}"),
            None => "something else".to_string(),
        }
    };
    js_sys::TypeError::new(&format!(
        "neckload.{function}: {param} must be {takes}, not {got}"
    ))
    .into()
}

/// A string argument.
pub(super) fn text(
    v: &JsValue,
    function: &str,
    param: &str,
    takes: &str,
) -> Result<String, JsValue> {
    v.as_string()
        .ok_or_else(|| type_error(function, param, takes, v))
}

/// A finite number argument.
pub(super) fn number(v: &JsValue, function: &str, param: &str) -> Result<f64, JsValue> {
    v.as_f64()
        .filter(|x| x.is_finite())
        .ok_or_else(|| type_error(function, param, "a finite number", v))
}

/// A boolean argument.
fn boolean(v: &JsValue, function: &str, param: &str) -> Result<bool, JsValue> {
    v.as_bool()
        .ok_or_else(|| type_error(function, param, "true or false", v))
}

use super::{WebApp, CONTEXT};
use crate::app::NeckloadApp;

/// The page's handle on the app: `window.neckload`.
#[wasm_bindgen]
pub struct WebHandle {
    pub(super) runner: eframe::WebRunner,
}

impl WebHandle {
    /// The JSON text `f` gives of the app, as a JS value (`null` before
    /// the app runs or if it is not JSON).
    pub(super) fn json_of(&self, f: impl FnOnce(&NeckloadApp) -> String) -> JsValue {
        let text = self
            .runner
            .app_mut::<WebApp>()
            .map(|w| f(&w.app))
            .unwrap_or_else(|| "null".into());
        js_sys::JSON::parse(&text).unwrap_or(JsValue::NULL)
    }

    /// Runs `f` on the app and the egui context, then asks for a frame;
    /// false if the app is not running yet.
    pub(super) fn with_app(&self, f: impl FnOnce(&mut NeckloadApp, &egui::Context)) -> bool {
        let Some(mut w) = self.runner.app_mut::<WebApp>() else {
            return false;
        };
        CONTEXT.with(|c| match c.borrow().as_ref() {
            Some(ctx) => {
                f(&mut w.app, ctx);
                super::repaint_once(ctx);
                true
            }
            None => false,
        })
    }
}

#[wasm_bindgen]
impl WebHandle {
    /// Sets the pose in degrees (clamped to the model's ranges); returns
    /// false if the app is not running yet.
    #[wasm_bindgen(js_name = setPose)]
    pub fn set_pose(&self, beta: JsValue, alpha: JsValue, gamma: JsValue) -> Result<bool, JsValue> {
        let f = "setPose";
        let (b, a, g) = (
            number(&beta, f, "beta (degrees)")?,
            number(&alpha, f, "alpha (degrees)")?,
            number(&gamma, f, "gamma (degrees)")?,
        );
        Ok(self.with_app(|app, _| app.set_head_deg(b, a, g)))
    }

    /// The current solution, the same JSON as `neckload solve --json`, as a
    /// JS object (`null` before the app runs).
    pub fn solution(&self) -> JsValue {
        let text = self.solution_json();
        if text.is_empty() {
            return JsValue::NULL;
        }
        js_sys::JSON::parse(&text).unwrap_or(JsValue::NULL)
    }

    /// The current solution as JSON text.
    #[wasm_bindgen(js_name = solutionJson)]
    pub fn solution_json(&self) -> String {
        self.runner
            .app_mut::<WebApp>()
            .map(|w| w.app.shown_json())
            .unwrap_or_default()
    }

    /// Opens or closes the plot panel (Figs. 7, 8, 10).
    #[wasm_bindgen(js_name = showPlots)]
    pub fn show_plots(&self, open: JsValue) -> Result<bool, JsValue> {
        let open = boolean(&open, "showPlots", "open")?;
        Ok(self.with_app(|app, _| match app.shown_view_mut() {
            Some(v) => {
                if let Some(o) = v.plot_open() {
                    *o = open;
                }
            }
            None => app.plots.open = open,
        }))
    }

    /// Shows a model of the registry: `"snijders1991"` or `"hyoid12"`;
    /// false if it holds none of that name (or the app is not running yet).
    #[wasm_bindgen(js_name = setModel)]
    pub fn set_model(&self, name: JsValue) -> Result<bool, JsValue> {
        let name = text(
            &name,
            "setModel",
            "name",
            "a model's name, \"snijders1991\" or \"hyoid12\"",
        )?;
        let mut ok = false;
        Ok(self.with_app(|app, _| ok = app.set_model(&name).is_ok()) && ok)
    }

    /// Starts built-in lesson `id` at step `step` (from 1); false if there
    /// is no such lesson (the notice names them).
    #[wasm_bindgen(js_name = startLesson)]
    pub fn start_lesson(&self, id: JsValue, step: JsValue) -> Result<bool, JsValue> {
        let id = text(&id, "startLesson", "id", "a lesson's id, e.g. \"pilot\"")?;
        let step = if step.is_undefined() {
            1.0
        } else {
            number(&step, "startLesson", "step (from 1)")?
        };
        let step = step.clamp(1.0, 1000.0) as usize;
        let mut ok = false;
        Ok(self.with_app(|app, _| ok = app.start_lesson(&id, step).is_ok()) && ok)
    }

    /// Answers the lesson step's question and reveals the model's answer:
    /// `"higher"`, `"lower"`, `"same"`, a choice's index or a number.
    pub fn answer(&self, value: JsValue) -> Result<bool, JsValue> {
        let value = match (value.as_string(), value.as_f64()) {
            (Some(t), _) => t,
            (None, Some(x)) if x.is_finite() => format!("{x}"),
            _ => {
                return Err(type_error(
                    "answer",
                    "value",
                    "a choice's text (\"higher\", \"lower\", \"same\"), its index or a number",
                    &value,
                ))
            }
        };
        let mut ok = false;
        Ok(self.with_app(|app, _| ok = app.answer_lesson(&value)) && ok)
    }

    /// The lesson's state (`null` without one): lesson, step, steps,
    /// question, answered, revealed, correct, model_answer, text.
    #[wasm_bindgen(js_name = lessonState)]
    pub fn lesson_state(&self) -> JsValue {
        self.json_of(NeckloadApp::lesson_state_json)
    }

    /// Compare mode: pins what is set now as A (the paper's model).
    #[wasm_bindgen(js_name = pinA)]
    pub fn pin_a(&self) -> bool {
        self.with_app(|app, _| app.pin_a())
    }

    /// Ends compare mode.
    pub fn unpin(&self) -> bool {
        self.with_app(|app, _| app.unpin())
    }

    /// Compare mode's state (`null` when nothing is pinned): `a` (A's
    /// link value), `differences`, and `forces` with each force's `b_n`,
    /// `a_n`, `diff_n` and `ratio`.
    #[wasm_bindgen(js_name = compareState)]
    pub fn compare_state(&self) -> JsValue {
        self.json_of(NeckloadApp::compare_state_json)
    }

    /// The UI's zoom (1 = 100 %).
    pub fn zoom(&self) -> f64 {
        self.runner
            .app_mut::<WebApp>()
            .map_or(f64::NAN, |w| f64::from(w.app.zoom))
    }

    /// The 3D view's camera: `{distance_mm, target_mm: [x, y, z], yaw_deg,
    /// pitch_deg}` (`null` before the app runs).
    pub fn camera(&self) -> JsValue {
        self.json_of(|app| {
            let c = app.camera;
            serde_json::json!({
                "distance_mm": c.distance_mm,
                "target_mm": c.target_mm.to_array(),
                "yaw_deg": c.yaw_rad.to_degrees(),
                "pitch_deg": c.pitch_rad.to_degrees(),
            })
            .to_string()
        })
    }

    /// The notice line's text ("" without one): what a link ignored, a
    /// dropped file's error, a saved export.
    pub fn notice(&self) -> String {
        self.runner
            .app_mut::<WebApp>()
            .and_then(|w| w.app.notice.clone())
            .unwrap_or_default()
    }

    /// The name of the model shown (`"snijders1991"` or `"hyoid12"`).
    pub fn model(&self) -> String {
        self.runner
            .app_mut::<WebApp>()
            .map(|w| w.app.shown_name().to_string())
            .unwrap_or_default()
    }

    /// HYOID 1.2: sets one coordinate (`"pitch1"` …) in degrees, clamped to
    /// its range; false if HYOID is not shown or has no such coordinate.
    #[wasm_bindgen(js_name = setCoordinate)]
    pub fn set_coordinate(&self, name: JsValue, deg: JsValue) -> Result<bool, JsValue> {
        let f = "setCoordinate";
        let name = text(&name, f, "name", "a coordinate's name, e.g. \"pitch1\"")?;
        let deg = number(&deg, f, "deg (degrees)")?;
        let mut ok = false;
        Ok(self.with_app(|app, _| ok = app.set_coordinate_deg(&name, deg)) && ok)
    }

    /// Saves (downloads) the current solution as JSON, as the JSON button.
    #[wasm_bindgen(js_name = exportJson)]
    pub fn export_json(&self) -> bool {
        self.with_app(|app, _| app.export_shown_json())
    }

    /// Saves (downloads) figure `figure`'s sweep (0 β, 1 γ, 2 α) as CSV, as
    /// its CSV button.
    #[wasm_bindgen(js_name = exportCsv)]
    pub fn export_csv(&self, figure: JsValue) -> Result<bool, JsValue> {
        let figure = number(&figure, "exportCsv", "figure (0 β, 1 γ, 2 α)")?;
        if !(0.0..=2.0).contains(&figure) || figure.fract() != 0.0 {
            return Err(type_error(
                "exportCsv",
                "figure",
                "0 (β), 1 (γ) or 2 (α)",
                &JsValue::from_f64(figure),
            ));
        }
        let figure = figure as usize;
        Ok(self.with_app(|app, ctx| {
            if let Some(v) = app.shown_view_mut() {
                if v.ask_csv() {
                    app.save_view_csv();
                }
                return;
            }
            app.plots.update(&app.model, &app.inputs);
            app.plot_action(ctx, crate::app::plots::Action::Csv(figure));
        }))
    }

    /// Saves (downloads) the plot panel as PNG, as its PNG button (the
    /// panel must be open and drawn).
    #[wasm_bindgen(js_name = exportPlotPng)]
    pub fn export_plot_png(&self) -> bool {
        self.with_app(|app, ctx| app.plot_action(ctx, crate::app::plots::Action::Png))
    }

    /// Starts the sensitivity window's random study of `samples` samples at
    /// the current pose, run in chunks between frames like its button.
    #[wasm_bindgen(js_name = runSensitivity)]
    pub fn run_sensitivity(&self, samples: JsValue) -> Result<bool, JsValue> {
        let samples = number(&samples, "runSensitivity", "samples (10 … 100000)")?;
        Ok(self.with_app(|app, _| {
            app.study.open = true;
            app.study.samples = samples.clamp(10.0, 100_000.0) as u64;
            let (model, inputs) = (app.model.clone(), app.inputs);
            app.study.start_random(&model, &inputs);
        }))
    }

    /// Runs `samples` random sensitivity samples at the current pose at
    /// once (blocking, no frames drawn) and returns the seconds taken: the
    /// browser's compute speed, for comparison with the chunked run.
    #[wasm_bindgen(js_name = sensitivityComputeSeconds)]
    pub fn sensitivity_compute_seconds(&self, samples: JsValue) -> Result<f64, JsValue> {
        let samples = number(
            &samples,
            "sensitivityComputeSeconds",
            "samples (1 … 100000)",
        )?;
        Ok(self.compute_seconds(samples))
    }
}

impl WebHandle {
    /// [`WebHandle::sensitivity_compute_seconds`] of a checked number.
    fn compute_seconds(&self, samples: f64) -> f64 {
        let Some(w) = self.runner.app_mut::<WebApp>() else {
            return f64::NAN;
        };
        let Some(draft) = crate::core::model::ModelDraft::builtin().ok() else {
            return f64::NAN;
        };
        let inputs = w.app.inputs;
        let setup = match crate::core::sensitivity::StudySetup::new(
            &draft,
            inputs.options,
            inputs.loads(),
            vec![("this pose".into(), inputs.pose())],
        ) {
            Ok(s) => s,
            Err(_) => return f64::NAN,
        };
        let study = crate::core::sensitivity::RandomStudy::new(setup, 1);
        let t0 = crate::app::study::now_s();
        let n = study.samples(0..samples.clamp(1.0, 100_000.0) as u64).len();
        std::hint::black_box(n);
        crate::app::study::now_s() - t0
    }
}

#[wasm_bindgen]
impl WebHandle {
    /// The random study's progress: `{ "done", "samples", "total",
    /// "elapsed_s" }` (`null` if none was started).
    #[wasm_bindgen(js_name = sensitivityStatus)]
    pub fn sensitivity_status(&self) -> JsValue {
        self.json_of(|app| {
            app.study.random.as_ref().map_or("null".into(), |r| {
                serde_json::json!({
                    "done": r.done(),
                    "samples": r.samples.len(),
                    "total": r.total,
                    "elapsed_s": r.elapsed_s,
                })
                .to_string()
            })
        })
    }

    /// The CPU time of the last frame drawn, ms (the app's update and
    /// egui's tessellation; the GPU's drawing is not in it); NaN before.
    #[wasm_bindgen(js_name = lastFrameCpuMs)]
    pub fn last_frame_cpu_ms(&self) -> f64 {
        self.runner
            .app_mut::<WebApp>()
            .and_then(|w| w.web.last_cpu_s)
            .map_or(f64::NAN, |s| f64::from(s) * 1e3)
    }

    /// The GPU adapter the app runs on, its backend and the 3D view's
    /// quality there (empty before the app runs).
    #[wasm_bindgen(js_name = adapterInfo)]
    pub fn adapter_info(&self) -> String {
        self.runner
            .app_mut::<WebApp>()
            .map(|w| w.web.adapter.clone())
            .unwrap_or_default()
    }

    /// How many frames the app has drawn (for the frame-time report: how
    /// many paints one change costs).
    #[wasm_bindgen(js_name = framesDrawn)]
    pub fn frames_drawn(&self) -> f64 {
        self.runner
            .app_mut::<WebApp>()
            .map_or(0.0, |w| w.web.frames as f64)
    }

    /// Whether the app has drawn its first frame.
    pub fn ready(&self) -> bool {
        self.runner
            .app_mut::<WebApp>()
            .is_some_and(|w| w.web.first_frame_done)
    }
}
