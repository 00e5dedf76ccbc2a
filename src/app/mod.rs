//! The interactive application (eframe + egui + wgpu): posture and load
//! panels, the 3D view, live force bars. One code path for the native window
//! and the browser.
//!
//! Per frame: read the panels' inputs → re-solve only if an input changed →
//! rebuild the scene only if the solution, the camera, the hover or the view
//! size changed → draw. egui repaints only on input, so an idle window costs
//! nothing.

mod actions;
pub mod chain;
pub mod compare;
pub mod export;
pub mod hash;
#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
pub mod inputs;
pub mod lesson;
pub mod link;
mod logic;
mod narrow;
mod panels;
pub mod pick;
pub mod play;
pub mod plots;
pub mod strength;
pub mod study;
pub mod view3d;
pub mod views;
mod widgets;

pub use inputs::{Inputs, Pilot, Preset, PRESETS};
pub use narrow::{narrow, NarrowTab, NARROW_BELOW_PX};
pub use widgets::{fonts, palette};

use crate::core::capacity::MuscleCapacity;
use crate::core::wrap::path::PathCache;
use crate::core::{Model, Solution};
use crate::render::Quality;
use crate::scene::anatomy::{build_bones, Bone};
use crate::scene::{build_scene, Camera, Pick, Scene, SceneStyle, View};

/// The 1991 model's name in the registry: the shell's own view.
pub const SNIJDERS1991: &str = "snijders1991";

/// The neckload application.
pub struct NeckloadApp {
    /// The models the switch, links and the JS API offer.
    pub registry: crate::core::models::Registry,
    /// The views of the models other than the 1991 one, each built the
    /// first time it is shown and kept.
    views: Vec<Box<dyn views::ModelView>>,
    /// Which view is shown: `None` the 1991 model (the shell's own).
    shown: Option<usize>,
    /// The built-in lessons, read the first time they are needed.
    pub lessons: Option<Vec<lesson::Lesson>>,
    /// The language a lesson opens in where its file has it (`#lang=`,
    /// the browser's language, a click on the lesson's switch); none:
    /// the file's first (English).
    pub lang: Option<String>,
    /// The lesson in progress.
    pub lesson: Option<lesson::LessonRun>,
    /// In a lesson: the expert panels shown too.
    pub all_controls: bool,
    /// The page's address without its hash, in the browser (for "copy
    /// link"); `None` natively.
    pub page_url: Option<String>,
    /// The path typed in the Lessons menu's "open a lesson file" (native).
    pub lesson_path: String,
    /// The state pinned as A in compare mode.
    pub compare: Option<compare::Pinned>,
    /// The tab a narrow screen shows under the 3D view.
    pub narrow_tab: NarrowTab,
    /// A dropped file's name and text once the browser has read it.
    dropped_text: lesson::DroppedSlot,
    /// The animation, if one plays.
    pub play: Option<play::Play>,
    /// The UI's zoom (1 = 100 %), and one asked for by a link or the
    /// setting, applied on the next frame.
    pub zoom: f32,
    pub zoom_wanted: Option<f32>,
    pub model: Model,
    bones: Vec<Bone>,
    pub inputs: Inputs,
    /// The inputs the app started with (links leave out what equals them).
    pub default_inputs: Inputs,
    solved_for: Option<Inputs>,
    /// The current solution, or the input error that prevented one.
    pub solution: Result<Solution, String>,
    /// How many times the model was solved (a test checks idle frames do not solve).
    pub solve_count: u64,
    pub camera: Camera,
    pub style: SceneStyle,
    /// Last pose's wrapped paths, to warm-start the next.
    path_cache: PathCache,
    /// Each muscle's capacity in the current pose (empty if not solved).
    pub capacity: Vec<Option<MuscleCapacity>>,
    /// What the current forces can be trusted as (docs/model.md §Validity).
    pub validity: Option<crate::core::validity::Assessment>,
    view: view3d::View3d,
    /// A message shown at the top of the window (bad link, screenshot saved, …).
    pub notice: Option<String>,
    /// The plot panel (Figs. 7, 8, 10).
    pub plots: plots::PlotPanel,
    /// The sensitivity window.
    pub study: study::StudyPanel,
    /// The strength window.
    pub strength: strength::StrengthPanel,
    /// Where exports are saved.
    pub exports: export::Exports,
    /// The pilot preset's values.
    pub pilot: Pilot,
    /// With segment weights on: the reactions without them (N), to show
    /// the difference.
    pub without_segments: Option<Vec<Option<f64>>>,
    /// A screenshot of the window for the plot panel's PNG, once it arrives.
    plot_png: std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>,
    /// The plot panel's rectangle when its PNG was asked for.
    plot_png_rect: Option<egui::Rect>,
    hover_text: Option<String>,
}

impl NeckloadApp {
    /// Creates the app: loads the built-in model, meshes the bones, and sets
    /// up the 3D view on the wgpu device if there is one.
    ///
    /// Returns: the model error if the embedded model is broken (a test rules
    /// that out).
    pub fn new(cc: &eframe::CreationContext<'_>) -> Result<NeckloadApp, crate::core::ModelError> {
        Self::new_at_quality(cc, None)
    }

    /// As [`NeckloadApp::new`], the 3D view at `quality` (`None`: as the
    /// adapter suits, lighter on a software rasteriser).
    pub fn new_at_quality(
        cc: &eframe::CreationContext<'_>,
        quality: Option<Quality>,
    ) -> Result<NeckloadApp, crate::core::ModelError> {
        let mut app = Self::build(
            &cc.egui_ctx,
            cc.wgpu_render_state.as_ref(),
            Model::builtin()?,
            quality,
        );
        app.study = study::StudyPanel::new(Some(crate::core::model::ModelDraft::builtin()?));
        Ok(app)
    }

    /// Creates the app for a given model.
    pub fn with_model(cc: &eframe::CreationContext<'_>, model: Model) -> NeckloadApp {
        Self::build(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), model, None)
    }

    /// Creates the app on an egui context and (optionally) a wgpu render
    /// state, without eframe: the off-screen `neckload render --ui` path.
    pub fn build(
        ctx: &egui::Context,
        render_state: Option<&egui_wgpu::RenderState>,
        model: Model,
        quality: Option<Quality>,
    ) -> NeckloadApp {
        widgets::style(ctx);
        let bones = build_bones(&model);
        let quality = quality.unwrap_or_else(|| {
            render_state.map_or(Quality::Full, |rs| {
                Quality::for_adapter(&rs.adapter.get_info())
            })
        });
        if quality == Quality::Software {
            widgets::software_style(ctx);
        }
        let view = view3d::View3d::new(render_state, &bones, quality);
        let inputs = Inputs::defaults(&model);
        let solution = inputs.solve(&model, &mut PathCache::default());
        let model_for_panels = model.clone();
        #[allow(unused_mut)]
        let mut app = NeckloadApp {
            registry: crate::core::models::Registry::builtin(),
            views: Vec::new(),
            shown: None,
            lessons: None,
            lang: None,
            lesson: None,
            all_controls: false,
            compare: None,
            page_url: None,
            lesson_path: String::new(),
            narrow_tab: NarrowTab::Main,
            dropped_text: Default::default(),
            play: None,
            zoom: 1.0,
            zoom_wanted: None,
            model,
            bones,
            inputs,
            default_inputs: inputs,
            solved_for: Some(inputs),
            solution,
            solve_count: 1,
            camera: Camera::preset(View::Oblique),
            style: SceneStyle::default(),
            path_cache: PathCache::default(),
            capacity: Vec::new(),
            validity: None,
            view,
            notice: None,
            plots: plots::PlotPanel::new(&model_for_panels),
            study: study::StudyPanel::new(None),
            strength: strength::StrengthPanel::default(),
            exports: export::Exports::default(),
            pilot: Pilot {
                gz: 1.0,
                helmet_kg: 0.0,
                forward_mm: 20.0,
            },
            without_segments: None,
            plot_png: Default::default(),
            plot_png_rect: None,
            hover_text: None,
        };
        app.update_capacity();
        app
    }

    /// How finely the 3D view is drawn.
    pub fn quality(&self) -> Quality {
        self.view.quality()
    }

    /// How many times the 3D view was rendered.
    pub fn renders(&self) -> u64 {
        self.view.renders
    }

    /// The whole UI, drawn into `ui`.
    pub fn draw(&mut self, ui: &mut egui::Ui, render_state: Option<&egui_wgpu::RenderState>) {
        if let Some(z) = self.zoom_wanted.take() {
            ui.ctx().set_zoom_factor(z.clamp(0.5, 3.0));
        }
        self.zoom = ui.ctx().zoom_factor();
        self.top_bar(ui);
        if self.shown.is_some() {
            self.draw_view(ui, render_state);
            return;
        }
        self.take_dropped_lesson(ui.ctx());
        self.lesson_tick(ui.ctx());
        self.play_tick(ui.ctx());
        self.update_solution();
        if narrow(ui.ctx()) {
            self.draw_narrow(ui, render_state);
            return;
        }
        if self.lesson.is_some() && !self.all_controls {
            self.draw_lesson(ui, render_state);
            return;
        }
        // The plot panel spans the whole width, under the other panels.
        if self.plots.open {
            self.plot_panel(ui);
        }
        egui::Panel::left("posture")
            .resizable(false)
            .exact_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    self.posture_panel(ui);
                    ui.separator();
                    self.model_panel(ui);
                    ui.separator();
                    self.load_panel(ui);
                    // Solve here, after the inputs and before anything shows
                    // results, so that every number is of this frame's inputs.
                    self.update_solution();
                    ui.separator();
                    self.coupling_table(ui);
                });
            });
        egui::Panel::right("forces")
            .resizable(false)
            .exact_size(360.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.forces_panel(ui));
            });
        egui::Panel::bottom("status").show(ui, |ui| {
            let mut text = self.hover_text.clone().unwrap_or_else(|| "Drag to orbit · right-drag or Shift-drag to pan · scroll or pinch to zoom · hover a bone or muscle to name it".into());
            if let Some(a) = &self.validity {
                text = format!("{} · {text}", a.validity.label());
            }
            let note = self.view.quality().note();
            if !note.is_empty() {
                text = format!("{text} · {note}");
            }
            self.status_line(ui, text);
        });
        self.receive_plot_png(ui.ctx());
        if self.study.open {
            self.study_window(ui.ctx());
        }
        if self.strength.open {
            self.strength_window(ui.ctx());
        }
        self.lesson_window(ui.ctx());
        self.central_view(ui, render_state);
    }

    /// The plot panel (Figs. 7, 8, 10) at the bottom, a fixed share of the
    /// window.
    fn plot_panel(&mut self, ui: &mut egui::Ui) {
        self.update_plots(ui.ctx());
        let mut action = None;
        // A fixed share of the window: the plots fill the panel, so a
        // panel sized to its content would shrink frame by frame.
        let height = (ui.ctx().content_rect().height() * 0.42).clamp(240.0, 560.0);
        egui::Panel::bottom("plots")
            .resizable(false)
            .exact_size(height)
            .show(ui, |ui| {
                action = self.plots_ui(ui);
            });
        if let Some(a) = action {
            self.plot_action(ui.ctx(), a);
        }
    }

    /// The plot panel's figures, with compare mode's A if pinned.
    pub(in crate::app) fn plots_ui(&mut self, ui: &mut egui::Ui) -> Option<plots::Action> {
        if self.lesson_hides_any() {
            // The curves would show the answer to the lesson's question.
            ui.label("The plots return once you have predicted and revealed the lesson's answer.");
            return None;
        }
        let pinned = self
            .compare
            .as_ref()
            .and_then(|p| Some((&p.inputs, p.solution.as_ref().ok()?)));
        let current = self.solution.as_ref().ok();
        self.plots
            .show(ui, &self.model, &self.inputs, current, pinned)
    }

    /// Brings the plots' sweeps up to date; while the body moves (an
    /// animation, a lesson's step) one sweep a frame, the rest on the
    /// frames after, so that a frame stays short.
    pub(in crate::app) fn update_plots(&mut self, ctx: &egui::Context) {
        let moving = self.play.is_some_and(|p| !p.paused)
            || self.lesson.as_ref().is_some_and(|l| l.animating());
        let budget = if moving { 1 } else { usize::MAX };
        if self.plots.update_within(&self.model, &self.inputs, budget) {
            ctx.request_repaint();
        }
    }

    /// The sensitivity window, and the next chunk of its random study.
    fn study_window(&mut self, ctx: &egui::Context) {
        let mut open = true;
        egui::Window::new("Sensitivity (§4)")
            .open(&mut open)
            .default_width(480.0)
            .default_pos(egui::pos2(320.0, 60.0))
            .show(ctx, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    self.study.show(ui, &self.model, &self.inputs);
                });
            });
        self.study.open = open;
        self.study.tick(ctx);
    }

    /// The strength window.
    fn strength_window(&mut self, ctx: &egui::Context) {
        let mut open = true;
        egui::Window::new("Neck strength")
            .open(&mut open)
            .default_width(760.0)
            .default_height(600.0)
            .default_pos(egui::pos2(310.0, 40.0))
            .show(ctx, |ui| {
                egui::ScrollArea::vertical()
                    .auto_shrink([false, true])
                    .show(ui, |ui| {
                        self.strength.show(ui, &self.model, &self.inputs);
                    });
            });
        self.strength.open = open;
    }

    /// The 3D view in the centre, and the name of what the mouse is over.
    fn central_view(&mut self, ui: &mut egui::Ui, render_state: Option<&egui_wgpu::RenderState>) {
        egui::CentralPanel::default().show(ui, |ui| {
            let shown = self.shown.and_then(|i| self.views.get(i));
            let hover = match shown {
                Some(c) if !c.draws_scene() => {
                    ui.centered_and_justified(|ui| {
                        ui.label(format!(
                            "{} draws no 3D view: its posture is on the left, its forces on the right",
                            c.name()
                        ));
                    });
                    None
                }
                Some(c) => {
                    let style = self.style;
                    let build = |h| c.scene(style, h).unwrap_or_default();
                    let content: Option<&dyn Fn(Option<Pick>) -> Scene> =
                        c.has_scene().then_some(&build);
                    let hover =
                        self.view
                            .show(ui, render_state, content, &c.shot_name(), &mut self.camera);
                    hover.map(|p| c.describe(p, &self.bones))
                }
                None => {
                    let (model, bones, style) = (&self.model, &self.bones, self.style);
                    let sol = self.solution.as_ref().ok();
                    let pinned = self.compare.as_ref().and_then(|p| p.solution.as_ref().ok());
                    let build = |h| {
                        sol.map(|s| {
                            let style = SceneStyle {
                                highlight: h,
                                ..style
                            };
                            let mut scene = build_scene(model, bones, s, style);
                            if let Some(a) = pinned {
                                let a = build_scene(model, bones, a, style);
                                crate::scene::ghost::add_ghosts(&mut scene, &a);
                            }
                            scene
                        })
                        .unwrap_or_default()
                    };
                    let content: Option<&dyn Fn(Option<Pick>) -> Scene> =
                        sol.is_some().then_some(&build);
                    let name = sol.map(view3d::screenshot_name).unwrap_or_default();
                    let hover = self
                        .view
                        .show(ui, render_state, content, &name, &mut self.camera);
                    hover.map(|p| self.describe_pick(p))
                }
            };
            self.hover_text = hover;
            if let Some(text) = &self.hover_text {
                // Name what is under the mouse right there, too (or where
                // a finger tapped it, once the finger has lifted).
                if let Some(pos) = self.view.label_pos() {
                    egui::Area::new(egui::Id::unique("neckload pick label"))
                        .fixed_pos(pos + egui::vec2(14.0, 10.0))
                        .order(egui::Order::Tooltip)
                        .interactable(false)
                        .show(ui.ctx(), |ui| {
                            egui::Frame::popup(ui.style()).show(ui, |ui| {
                                ui.label(text.as_str());
                            });
                        });
                }
            }
        });
    }
}

impl eframe::App for NeckloadApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let rs = frame.wgpu_render_state().cloned();
        self.draw(ui, rs.as_ref());
    }

    /// The panels' colour, opaque: on a software rasteriser the panels
    /// leave their background to it.
    fn clear_color(&self, _visuals: &egui::Visuals) -> [f32; 4] {
        widgets::CLEAR_SRGB.to_normalized_gamma_f32()
    }
}
