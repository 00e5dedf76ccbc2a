//! The browser entry point (wasm32): starts the app on the page's canvas,
//! keeps the pose in the URL hash both ways, exposes a small JS API
//! (`window.neckload.setPose(β, α, γ)`, `window.neckload.solution()`), and
//! downloads screenshots.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::app::NeckloadApp;

mod api;
mod motion_api;
pub use api::WebHandle;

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
        self.web.frames += 1;
        before_frame(self);
        self.app.ui(ui, frame);
        after_frame(self);
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        self.app.clear_color(visuals)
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
    /// Frames drawn so far.
    frames: u64,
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

/// Asks for one frame, not egui's two: `request_repaint` (a zero delay)
/// paints the frame after as well, to let layouts settle, which a change
/// from outside (the JS API, a link) does not need; on a software
/// rasteriser that second paint is a whole frame's time (docs/ci.md
/// §Software rendering).
pub(crate) fn repaint_once(ctx: &egui::Context) {
    ctx.request_repaint_after(std::time::Duration::from_millis(1));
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
    // A lesson opens in the browser's language where its file has it
    // (`#lang=` in the link overrides it).
    w.app.lang = window()
        .and_then(|w| w.navigator().language())
        .and_then(|l| l.split('-').next().map(str::to_lowercase));
    let start = location_hash();
    apply_hash(&mut w.app, &start);
    w.web.last_hash = start;
    let flag = w.web.hash_changed.clone();
    let ctx2 = ctx.clone();
    let listener = Closure::<dyn FnMut()>::new(move || {
        flag.set(true);
        repaint_once(&ctx2);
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
            w.web.last_hash = h;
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
    // A link set since this app last read or wrote the hash (its
    // hashchange event may not have arrived yet) is not overwritten: the
    // next frame applies it.
    let current = location_hash();
    if current != wa.web.last_hash && current != h {
        wa.web.hash_changed.set(true);
        CONTEXT.with(|c| {
            if let Some(ctx) = c.borrow().as_ref() {
                ctx.request_repaint();
            }
        });
    } else if h != wa.web.last_hash && !moving {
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
                // No dithering: egui draws no gradients, and on a software
                // rasteriser every fragment's noise costs.
                eframe::WebOptions {
                    dithering: false,
                    ..Default::default()
                },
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
