//! The browser entry point (wasm32): starts the app on the page's canvas,
//! keeps the pose in the URL hash both ways, exposes a small JS API
//! (`window.neckload.setPose(β, α, γ)`, `window.neckload.solution()`), and
//! downloads screenshots.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::app::NeckloadApp;

/// The app as the browser runs it: the app, and beside it what only the
/// browser needs (the hash, the first-frame flag). The web shell knows the
/// app; the app knows nothing of the web shell.
pub struct WebApp {
    pub app: NeckloadApp,
    web: WebState,
}

impl eframe::App for WebApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        // eframe's CPU time of the previous frame (the app's update and
        // egui's tessellation, not the GPU's drawing).
        self.web.last_cpu_s = frame.info().cpu_usage;
        before_frame(self);
        self.app.ui(ui, frame);
        after_frame(self);
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}

/// The id of the page's canvas (index.html).
pub const CANVAS_ID: &str = "neckload_canvas";

/// The browser-side state of the app.
#[derive(Default)]
struct WebState {
    last_hash: String,
    hash_changed: Rc<Cell<bool>>,
    first_frame_done: bool,
    last_cpu_s: Option<f32>,
    /// The GPU adapter eframe runs on: name, backend, and the 3D view's
    /// quality on it.
    adapter: String,
    _listener: Option<Closure<dyn FnMut()>>,
}

thread_local! {
    static CONTEXT: RefCell<Option<egui::Context>> = const { RefCell::new(None) };
}

fn window() -> Option<web_sys::Window> {
    web_sys::window()
}

fn location_hash() -> String {
    window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default()
}

/// Shows a message in place of the app (no WebGL2, a failed start).
fn show_error(message: &str) {
    let Some(doc) = window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(el) = doc.get_element_by_id("loading") {
        el.set_inner_html(&format!("<p class=\"error\">{message}</p>"));
        el.set_class_name("error");
    }
    if let Some(c) = doc.get_element_by_id(CANVAS_ID) {
        let _ = c.set_attribute("style", "display:none");
    }
}

/// Applies the hash to the app; returns the notices about ignored parts.
fn apply_hash(app: &mut NeckloadApp, hash: &str) {
    app.apply_link(hash);
}

/// Called once when the app is created.
fn on_start(w: &mut WebApp, ctx: &egui::Context) {
    CONTEXT.with(|c| *c.borrow_mut() = Some(ctx.clone()));
    // The page's address without its hash, for "copy link".
    w.app.page_url = window().and_then(|w| {
        let l = w.location();
        Some(format!(
            "{}{}{}",
            l.origin().ok()?,
            l.pathname().ok()?,
            l.search().ok()?
        ))
    });
    apply_hash(&mut w.app, &location_hash());
    let flag = w.web.hash_changed.clone();
    let ctx2 = ctx.clone();
    let listener = Closure::<dyn FnMut()>::new(move || {
        flag.set(true);
        ctx2.request_repaint();
    });
    if let Some(w) = window() {
        let _ = w.add_event_listener_with_callback("hashchange", listener.as_ref().unchecked_ref());
    }
    w.web._listener = Some(listener);
}

/// Before each frame: a link opened in this tab (hash changed) sets the pose.
fn before_frame(w: &mut WebApp) {
    if w.web.hash_changed.replace(false) {
        let h = location_hash();
        if h != w.web.last_hash {
            apply_hash(&mut w.app, &h);
        }
    }
}

/// After each frame: the hash follows the sliders; the first frame removes
/// the loading text.
fn after_frame(wa: &mut WebApp) {
    let app = &wa.app;
    let h = app.link();
    // Not every frame of an animation: browsers throttle history updates.
    let moving =
        app.play.is_some_and(|p| !p.paused) || app.lesson.as_ref().is_some_and(|l| l.animating());
    if h != wa.web.last_hash && !moving {
        if let Some(hist) = window().and_then(|w| w.history().ok()) {
            let _ = hist.replace_state_with_url(&JsValue::NULL, "", Some(&h));
        }
        wa.web.last_hash = h;
    }
    if !wa.web.first_frame_done {
        wa.web.first_frame_done = true;
        if let Some(doc) = window().and_then(|w| w.document()) {
            if let Some(el) = doc.get_element_by_id("loading") {
                el.remove();
            }
            if let Some(body) = doc.body() {
                let _ = body.set_attribute("data-neckload-ready", "1");
            }
            if let Some(w) = window() {
                let now = w.performance().map(|p| p.now()).unwrap_or(0.0);
                let _ = js_sys::Reflect::set(
                    &w,
                    &JsValue::from_str("neckloadFirstFrameMs"),
                    &JsValue::from_f64(now),
                );
            }
        }
    }
}

/// The page's handle on the app: `window.neckload`.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
}

impl WebHandle {
    /// Runs `f` on the app and the egui context, then asks for a frame;
    /// false if the app is not running yet.
    fn with_app(&self, f: impl FnOnce(&mut NeckloadApp, &egui::Context)) -> bool {
        let Some(mut w) = self.runner.app_mut::<WebApp>() else {
            return false;
        };
        CONTEXT.with(|c| match c.borrow().as_ref() {
            Some(ctx) => {
                f(&mut w.app, ctx);
                ctx.request_repaint();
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
        let Some(mut w) = self.runner.app_mut::<WebApp>() else {
            return false;
        };
        w.app.set_head_deg(beta, alpha, gamma);
        CONTEXT.with(|c| {
            if let Some(ctx) = c.borrow().as_ref() {
                ctx.request_repaint();
            }
        });
        true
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
        let text = self
            .runner
            .app_mut::<WebApp>()
            .map(|w| w.app.lesson_state_json())
            .unwrap_or_else(|| "null".into());
        js_sys::JSON::parse(&text).unwrap_or(JsValue::NULL)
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
        let text = self
            .runner
            .app_mut::<WebApp>()
            .map(|w| w.app.compare_state_json())
            .unwrap_or_else(|| "null".into());
        js_sys::JSON::parse(&text).unwrap_or(JsValue::NULL)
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
        let Some(w) = self.runner.app_mut::<WebApp>() else {
            return JsValue::NULL;
        };
        let Some(r) = &w.app.study.random else {
            return JsValue::NULL;
        };
        let text = serde_json::json!({
            "done": r.done(),
            "samples": r.samples.len(),
            "total": r.total,
            "elapsed_s": r.elapsed_s,
        })
        .to_string();
        js_sys::JSON::parse(&text).unwrap_or(JsValue::NULL)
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

    /// Whether the app has drawn its first frame.
    pub fn ready(&self) -> bool {
        self.runner
            .app_mut::<WebApp>()
            .is_some_and(|w| w.web.first_frame_done)
    }
}

/// Starts the app on the page (called by `main` on wasm32).
pub fn start() {
    eframe::WebLogger::init(log::LevelFilter::Warn).ok();
    let handle = WebHandle {
        runner: eframe::WebRunner::new(),
    };
    wasm_bindgen_futures::spawn_local(async move {
        let Some(doc) = window().and_then(|w| w.document()) else {
            return;
        };
        let Some(canvas) = doc
            .get_element_by_id(CANVAS_ID)
            .and_then(|c| c.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_error("neckload: the page has no canvas with id neckload_canvas.");
            return;
        };
        let started = handle
            .runner
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| {
                    let mut w = WebApp {
                        app: NeckloadApp::new(cc)?,
                        web: WebState::default(),
                    };
                    w.web.adapter = cc.wgpu_render_state.as_ref().map_or(String::new(), |rs| {
                        let i = rs.adapter.get_info();
                        format!(
                            "{} ({:?}; 3D view {:?})",
                            i.name,
                            i.backend,
                            w.app.quality()
                        )
                    });
                    on_start(&mut w, &cc.egui_ctx);
                    Ok(Box::new(w) as Box<dyn eframe::App>)
                }),
            )
            .await;
        match started {
            Ok(()) => {
                if let Some(w) = window() {
                    let _ = js_sys::Reflect::set(
                        &w,
                        &JsValue::from_str("neckload"),
                        &JsValue::from(handle),
                    );
                }
            }
            Err(e) => {
                let text = e.as_string().unwrap_or_else(|| format!("{e:?}"));
                show_error(&format!(
                    "neckload needs WebGL2 to draw the neck, and could not start it in this browser. Use a current Chrome, Firefox, Safari or Edge, and check that hardware acceleration is switched on.<br><small>Details: {}</small>",
                    text.replace('<', "&lt;")
                ));
            }
        }
    });
}
