//! The sensitivity window: the paper's §4 analysis at the current loads,
//! at the current pose or at the paper's poses (neutral and Table 1's
//! extremes). One at a time (every parameter ±10 %) as a tornado chart; all at
//! once (random within ±10 %) in chunks, a few per frame with a progress
//! bar, so the window stays responsive in the browser too (natively each
//! chunk also runs on every core).

use egui::{Color32, RichText};

use super::Inputs;
use crate::core::model::{Model, ModelDraft};
use crate::core::sensitivity::{
    one_at_a_time, spread, study_poses, Effect, RandomStudy, Sample, Spread, StudySetup, CRITICAL,
};

/// Where the window studies the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StudyPoses {
    /// The pose of the sliders.
    #[default]
    Current,
    /// Neutral and Table 1's extremes, as the paper's §4 (the sliders'
    /// angles are not used; the loads are).
    Paper,
}

/// Time spent on random samples per frame, seconds (longer in the browser,
/// where each frame costs more to draw).
const FRAME_BUDGET_S: f64 = if cfg!(target_arch = "wasm32") {
    0.1
} else {
    0.03
};
/// How many parameters the tornado shows.
const TORNADO_ROWS: usize = 12;

/// Seconds since some fixed start (`performance.now()` in the browser,
/// where `std::time::Instant` is not available).
pub fn now_s() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()
            .and_then(|w| w.performance())
            .map_or(0.0, |p| p.now() / 1000.0)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::OnceLock;
        static START: OnceLock<std::time::Instant> = OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
    }
}

/// A random study in progress or done.
pub struct RandomRun {
    study: RandomStudy,
    pub total: u64,
    pub samples: Vec<Sample>,
    started_s: f64,
    /// Seconds it took, once done.
    pub elapsed_s: Option<f64>,
}

impl RandomRun {
    pub fn done(&self) -> bool {
        self.samples.len() as u64 >= self.total
    }

    /// Runs samples for about `budget_s` seconds (at least one chunk).
    pub fn advance(&mut self, budget_s: f64) {
        let t0 = now_s();
        let chunk: u64 = if cfg!(target_arch = "wasm32") {
            16
        } else {
            128
        };
        while !self.done() {
            let a = self.samples.len() as u64;
            let b = (a + chunk).min(self.total);
            self.samples.extend(self.study.samples(a..b));
            if now_s() - t0 > budget_s {
                break;
            }
        }
        if self.done() && self.elapsed_s.is_none() {
            self.elapsed_s = Some(now_s() - self.started_s);
        }
    }

    /// The spread so far.
    pub fn spread(&self) -> (Vec<Spread>, usize) {
        spread(&self.study.setup, &self.samples)
    }
}

/// The window's state.
pub struct StudyPanel {
    pub open: bool,
    draft: Option<ModelDraft>,
    /// The poses studied.
    pub poses: StudyPoses,
    /// The pose (index into the setup's poses) and result (index into its
    /// outputs) shown in the tornado.
    pub pose: usize,
    pub output: usize,
    pub samples: u64,
    /// The one-at-a-time study and the inputs it was run for.
    pub oat: Option<(Inputs, StudySetup, Vec<Effect>)>,
    /// The poses the one-at-a-time study was run at.
    oat_poses: StudyPoses,
    pub random: Option<RandomRun>,
    pub error: Option<String>,
}

impl StudyPanel {
    pub fn new(draft: Option<ModelDraft>) -> StudyPanel {
        StudyPanel {
            open: false,
            draft,
            poses: StudyPoses::Current,
            pose: 0,
            output: 2,
            samples: 10_000,
            oat: None,
            oat_poses: StudyPoses::Current,
            random: None,
            error: None,
        }
    }

    fn setup(&self, model: &Model, inputs: &Inputs) -> Result<StudySetup, String> {
        let draft = self
            .draft
            .as_ref()
            .ok_or("this model has no model file to vary (it was built in code)")?;
        let poses = match self.poses {
            StudyPoses::Current => vec![("this pose".to_string(), inputs.pose())],
            StudyPoses::Paper => study_poses(),
        };
        StudySetup::new(
            draft,
            inputs.options,
            inputs.loads(),
            poses,
        )
        .and_then(|s| {
            if s.poses.is_empty() {
                Err(format!(
                    "{} no tension-only equilibrium in {} with these settings, so there is nothing to vary",
                    match self.poses {
                        StudyPoses::Current => "this pose has",
                        StudyPoses::Paper => "none of the paper's poses has",
                    },
                    model.name
                ))
            } else {
                Ok(s)
            }
        })
    }

    /// Runs the one-at-a-time study at the current inputs.
    pub fn run_one_at_a_time(&mut self, model: &Model, inputs: &Inputs) {
        match self.setup(model, inputs) {
            Ok(s) => {
                let e = one_at_a_time(&s);
                self.pose = self.pose.min(s.poses.len() - 1);
                self.oat = Some((*inputs, s, e));
                self.oat_poses = self.poses;
                self.error = None;
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// Starts the random study at the current inputs.
    pub fn start_random(&mut self, model: &Model, inputs: &Inputs) {
        match self.setup(model, inputs) {
            Ok(s) => {
                self.random = Some(RandomRun {
                    study: RandomStudy::new(s, 1),
                    total: self.samples,
                    samples: Vec::new(),
                    started_s: now_s(),
                    elapsed_s: None,
                });
                self.error = None;
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// Advances a running random study by one frame's work.
    pub fn tick(&mut self, ctx: &egui::Context) {
        if let Some(r) = &mut self.random {
            if !r.done() {
                r.advance(FRAME_BUDGET_S);
                ctx.request_repaint();
            }
        }
    }

    /// The window's contents.
    pub fn show(&mut self, ui: &mut egui::Ui, model: &Model, inputs: &Inputs) {
        ui.label(
            RichText::new(
                "The paper's §4: every geometric parameter (the Table 2 coordinates, φ₀) and the head weight varied by 10 %, at these loads.",
            )
            .small(),
        );
        ui.horizontal(|ui| {
            ui.label("poses");
            let before = self.poses;
            ui.selectable_value(&mut self.poses, StudyPoses::Current, "this pose");
            ui.selectable_value(
                &mut self.poses,
                StudyPoses::Paper,
                "neutral and Table 1's extremes",
            )
            .on_hover_text("as the paper's §4: neutral, β 40°, β −80°, α 50°, γ 75° (the sliders' angles are not used)");
            if self.poses != before {
                self.random = None;
                self.run_one_at_a_time(model, inputs);
            }
        });
        if let Some(e) = &self.error {
            ui.colored_label(Color32::from_rgb(255, 120, 120), e);
        }
        ui.separator();
        ui.horizontal(|ui| {
            ui.label(RichText::new("One at a time").strong());
            if ui.button("run again").clicked() {
                self.run_one_at_a_time(model, inputs);
            }
        });
        if self.oat.is_none() && self.error.is_none() {
            self.run_one_at_a_time(model, inputs);
        }
        self.one_at_a_time_results(ui, inputs);
        ui.separator();
        ui.horizontal(|ui| {
            let l = ui.label(RichText::new("All at once, random within ±10 %").strong());
            ui.add(
                egui::DragValue::new(&mut self.samples)
                    .range(10..=100_000)
                    .speed(100.0)
                    .suffix(" samples"),
            )
            .labelled_by(l.id);
            let running = self.random.as_ref().is_some_and(|r| !r.done());
            if running {
                if ui.button("cancel").clicked() {
                    self.random = None;
                }
            } else if ui.button("run").clicked() {
                self.start_random(model, inputs);
            }
        });
        if let Some(r) = &self.random {
            random_results(ui, r);
        }
    }

    /// The one-at-a-time study's choices (pose, result) and its tornado.
    fn one_at_a_time_results(&mut self, ui: &mut egui::Ui, inputs: &Inputs) {
        let Some((at, setup, effects)) = &self.oat else {
            return;
        };
        // At the paper's poses the sliders' angles do not matter.
        let stale = match self.oat_poses {
            StudyPoses::Current => at != inputs,
            StudyPoses::Paper => {
                let mut a = *at;
                a.angles_deg = inputs.angles_deg;
                a != *inputs
            }
        };
        if stale {
            ui.label(
                RichText::new("the pose or loads changed since: press run to update")
                    .small()
                    .italics(),
            );
        }
        if setup.poses.len() > 1 || !setup.skipped.is_empty() {
            ui.horizontal_wrapped(|ui| {
                ui.label("pose");
                for (i, (name, _)) in setup.poses.iter().enumerate() {
                    ui.selectable_value(&mut self.pose, i, name.as_str());
                }
                for name in &setup.skipped {
                    ui.label(
                        RichText::new(format!("{name}: no equilibrium"))
                            .small()
                            .italics(),
                    );
                }
            });
        }
        ui.horizontal(|ui| {
            ui.label("result");
            for (o, name) in setup.outputs.iter().enumerate() {
                ui.selectable_value(&mut self.output, o, name.as_str());
            }
        });
        let o = self.output.min(setup.outputs.len().saturating_sub(1));
        let pose = self.pose.min(setup.poses.len().saturating_sub(1));
        tornado(ui, setup, effects, pose, o);
    }
}

/// The random study's progress and the spread of each result.
fn random_results(ui: &mut egui::Ui, r: &RandomRun) {
    let frac = r.samples.len() as f32 / r.total.max(1) as f32;
    let text = match r.elapsed_s {
        Some(t) => format!("{} samples in {t:.2} s", r.total),
        None => format!("{} / {} samples", r.samples.len(), r.total),
    };
    ui.add(egui::ProgressBar::new(frac).text(text));
    let (spreads, invalid) = r.spread();
    let setup = &r.study.setup;
    egui::Grid::new("spread").striped(true).show(ui, |ui| {
        let several = setup.poses.len() > 1;
        if several {
            ui.label(RichText::new("pose").small().strong());
        }
        for h in [
            "result",
            "base",
            "5 % … 95 %",
            "min … max",
            "95 % within",
            "largest",
        ] {
            ui.label(RichText::new(h).small().strong());
        }
        ui.end_row();
        for s in &spreads {
            if several {
                ui.label(setup.poses[s.pose].0.as_str());
            }
            ui.label(setup.outputs[s.output].as_str());
            ui.label(format!("{:.1} N", s.base));
            ui.label(format!("{:.1} … {:.1} N", s.p5, s.p95));
            ui.label(format!("{:.1} … {:.1} N", s.min, s.max));
            ui.label(format!("±{:.1} %", 100.0 * s.p95_dev));
            ui.label(format!("{:.1} %", 100.0 * s.max_dev));
            ui.end_row();
        }
    });
    let unsolved = r
        .samples
        .iter()
        .filter(|s| !s.invalid_model && s.outputs.iter().any(|v| v.is_none()))
        .count();
    ui.label(
        RichText::new(format!(
            "{unsolved} samples without an equilibrium{}, {invalid} with an invalid model (a point inside a wrap surface). The paper: all parameters together moved FR by up to 60 %.",
            if setup.poses.len() > 1 { " at some pose" } else { "" }
        ))
        .small(),
    );
}

/// Horizontal bars, largest effect on top: the change at −10 % (blue) and
/// at +10 % (orange) of one result, for the parameters that move it most.
fn tornado(ui: &mut egui::Ui, setup: &StudySetup, effects: &[Effect], pose: usize, o: usize) {
    let mut rows: Vec<&Effect> = effects.iter().filter(|e| e.pose == pose).collect();
    rows.sort_by(|a, b| b.size(o).total_cmp(&a.size(o)));
    rows.truncate(TORNADO_ROWS);
    let scale = rows
        .iter()
        .map(|e| e.finite_size(o))
        .fold(CRITICAL, f64::max);
    let width = ui.available_width().min(460.0);
    let label_w = 110.0;
    let half = (width - label_w - 70.0) / 2.0;
    ui.label(
        RichText::new(format!(
            "{} at {}: {:.1} N; change when each parameter is −10 % (blue) or +10 % (orange); the dashed lines are ±10 %",
            setup.outputs[o], setup.poses[pose].0, setup.base[pose][o]
        ))
        .small(),
    );
    for e in rows {
        let (rect, resp) = ui.allocate_exact_size(egui::vec2(width, 16.0), egui::Sense::hover());
        let p = ui.painter();
        let param = &setup.params[e.param];
        p.text(
            rect.left_center(),
            egui::Align2::LEFT_CENTER,
            &param.name,
            egui::FontId::proportional(crate::app::widgets::SMALL_PT),
            Color32::WHITE,
        );
        let mid = rect.left() + label_w + half;
        let px = |v: f64| (v / scale).clamp(-1.0, 1.0) as f32 * half;
        for (c, color) in [
            (e.low[o], Color32::from_rgb(90, 150, 255)),
            (e.high[o], Color32::from_rgb(255, 160, 60)),
        ] {
            tornado_bar(
                p,
                rect,
                mid,
                px(c.relative().unwrap_or(0.0)),
                c.relative().is_some(),
                color,
            );
        }
        for s in [-1.0, 1.0] {
            let x = mid + px(s * CRITICAL);
            p.line_segment(
                [egui::pos2(x, rect.top()), egui::pos2(x, rect.bottom())],
                egui::Stroke::new(1.0, Color32::from_gray(120)),
            );
        }
        p.line_segment(
            [egui::pos2(mid, rect.top()), egui::pos2(mid, rect.bottom())],
            egui::Stroke::new(1.0, Color32::from_gray(200)),
        );
        p.text(
            egui::pos2(rect.right(), rect.center().y),
            egui::Align2::RIGHT_CENTER,
            format!("{:.0} %", 100.0 * e.finite_size(o)),
            egui::FontId::proportional(crate::app::widgets::SMALL_PT),
            Color32::from_gray(210),
        );
        resp.on_hover_text(format!(
            "{} ({:.1} {}): at −10 % {}, at +10 % {}",
            param.name,
            param.base,
            param.unit,
            e.low[o].text(),
            e.high[o].text()
        ));
    }
}

/// One half-bar of the tornado from `mid` by `dx` pixels, or a cross where
/// the variant has no result (`has_value` false).
fn tornado_bar(
    p: &egui::Painter,
    rect: egui::Rect,
    mid: f32,
    dx: f32,
    has_value: bool,
    color: Color32,
) {
    if has_value {
        let x = mid + dx;
        let bar = egui::Rect::from_x_y_ranges(
            mid.min(x)..=mid.max(x),
            rect.top() + 3.0..=rect.bottom() - 3.0,
        );
        p.rect_filled(bar, 1.0, color);
    } else {
        p.text(
            egui::pos2(mid, rect.center().y),
            egui::Align2::CENTER_CENTER,
            "×",
            egui::FontId::proportional(crate::app::widgets::SMALL_PT),
            color,
        );
    }
}
