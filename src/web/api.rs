//! `window.neckload`: the page's handle on the app, the JS API the
//! browser test and a page's own script use (pose, solution, exports,
//! models, lessons, compare mode, the camera and the notice).

use wasm_bindgen::prelude::*;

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
    fn json_of(&self, f: impl FnOnce(&NeckloadApp) -> String) -> JsValue {
        let text = self
            .runner
            .app_mut::<WebApp>()
            .map(|w| f(&w.app))
            .unwrap_or_else(|| "null".into());
        js_sys::JSON::parse(&text).unwrap_or(JsValue::NULL)
    }

    /// Runs `f` on the app and the egui context, then asks for a frame;
    /// false if the app is not running yet.
    fn with_app(&self, f: impl FnOnce(&mut NeckloadApp, &egui::Context)) -> bool {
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
    pub fn set_pose(&self, beta: f64, alpha: f64, gamma: f64) -> bool {
        self.with_app(|app, _| app.set_head_deg(beta, alpha, gamma))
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
    pub fn show_plots(&self, open: bool) -> bool {
        self.with_app(|app, _| {
            match app
                .chain
                .as_mut()
                .filter(|_| app.model_choice == crate::app::ModelChoice::Hyoid12)
            {
                Some(c) => c.plot.open = open,
                None => app.plots.open = open,
            }
        })
    }

    /// Shows a built-in model: `"snijders1991"` or `"hyoid12"`; false if
    /// the name is neither (or the app is not running yet).
    #[wasm_bindgen(js_name = setModel)]
    pub fn set_model(&self, name: &str) -> bool {
        let Some(choice) = crate::app::ModelChoice::parse(name) else {
            return false;
        };
        let mut ok = false;
        self.with_app(|app, _| ok = app.set_model(choice).is_ok()) && ok
    }

    /// Starts built-in lesson `id` at step `step` (from 1); false if there
    /// is no such lesson (the notice names them).
    #[wasm_bindgen(js_name = startLesson)]
    pub fn start_lesson(&self, id: &str, step: f64) -> bool {
        let mut ok = false;
        let step = if step.is_finite() {
            step.max(1.0) as usize
        } else {
            1
        };
        self.with_app(|app, _| ok = app.start_lesson(id, step).is_ok()) && ok
    }

    /// Answers the lesson step's question and reveals the model's answer:
    /// `"higher"`, `"lower"`, `"same"`, a choice's index or a number.
    pub fn answer(&self, value: &str) -> bool {
        let mut ok = false;
        self.with_app(|app, _| ok = app.answer_lesson(value)) && ok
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
            .map(|w| w.app.model_choice.name().to_string())
            .unwrap_or_default()
    }

    /// HYOID 1.2: sets one coordinate (`"pitch1"` …) in degrees, clamped to
    /// its range; false if HYOID is not shown or has no such coordinate.
    #[wasm_bindgen(js_name = setCoordinate)]
    pub fn set_coordinate(&self, name: &str, deg: f64) -> bool {
        let mut ok = false;
        self.with_app(|app, _| ok = app.set_coordinate_deg(name, deg)) && ok
    }

    /// Saves (downloads) the current solution as JSON, as the JSON button.
    #[wasm_bindgen(js_name = exportJson)]
    pub fn export_json(&self) -> bool {
        self.with_app(|app, _| app.export_shown_json())
    }

    /// Saves (downloads) figure `figure`'s sweep (0 β, 1 γ, 2 α) as CSV, as
    /// its CSV button.
    #[wasm_bindgen(js_name = exportCsv)]
    pub fn export_csv(&self, figure: usize) -> bool {
        self.with_app(|app, ctx| {
            if app.active_chain().is_some() {
                app.export_chain_csv();
                return;
            }
            app.plots.update(&app.model, &app.inputs);
            app.plot_action(ctx, crate::app::plots::Action::Csv(figure));
        })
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
    pub fn run_sensitivity(&self, samples: f64) -> bool {
        self.with_app(|app, _| {
            app.study.open = true;
            app.study.samples = samples.clamp(10.0, 100_000.0) as u64;
            let (model, inputs) = (app.model.clone(), app.inputs);
            app.study.start_random(&model, &inputs);
        })
    }

    /// Runs `samples` random sensitivity samples at the current pose at
    /// once (blocking, no frames drawn) and returns the seconds taken: the
    /// browser's compute speed, for comparison with the chunked run.
    #[wasm_bindgen(js_name = sensitivityComputeSeconds)]
    pub fn sensitivity_compute_seconds(&self, samples: f64) -> f64 {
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
