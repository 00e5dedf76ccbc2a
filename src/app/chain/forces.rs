//! The chain model's forces panel: the status, the joint reactions, and a
//! bar per muscle — grouped by muscle group, left and right side by side,
//! each group collapsible — drawn as the share of the muscle's force at
//! full activation.

use egui::{Color32, RichText};

use super::{ChainSolved, ChainState};
use crate::app::panels::forces::joint_load_text;
use crate::app::widgets::{palette, warning};
use crate::core::chain::reactions::joint_load;
use crate::core::report::chain::{is_welded, joint_label};
use crate::scene::chain::activation_rgba;

/// One muscle bar: `activation` of the bar's width, the force in N.
struct ActivationBar<'a> {
    name: &'a str,
    force_n: f64,
    activation: f64,
    full_n: f64,
    passive_n: f64,
    minimum: f64,
    width: f32,
}

/// A bar `width` wide filled to `fraction` (0…1) in `fill`, with the
/// first of `texts` that fits on it (as the 1991 model's bars: the
/// widgets' `fitted_text`); the first is its accessible name.
fn labelled_bar(
    ui: &mut egui::Ui,
    width: f32,
    fraction: f64,
    fill: Color32,
    texts: &[String],
) -> egui::Response {
    let (rect, resp) = ui.allocate_exact_size(
        egui::vec2(width, crate::app::widgets::BAR_PT),
        egui::Sense::hover(),
    );
    let p = ui.painter();
    p.rect_filled(rect, 2.0, Color32::from_gray(38));
    let w = rect.width() * fraction.clamp(0.0, 1.0) as f32;
    p.rect_filled(
        egui::Rect::from_min_size(rect.min, egui::vec2(w, rect.height())),
        2.0,
        fill,
    );
    crate::app::widgets::fitted_text(p, rect, texts.iter().cloned(), Color32::WHITE);
    let name = texts.first().cloned().unwrap_or_default();
    resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &name));
    resp
}

impl ActivationBar<'_> {
    fn show(self, ui: &mut egui::Ui) {
        let a = self.activation.clamp(0.0, 1.0);
        let c = activation_rgba(a, self.minimum);
        let fill = Color32::from_rgb(
            (c[0] * 255.0) as u8,
            (c[1] * 255.0) as u8,
            (c[2] * 255.0) as u8,
        );
        let texts = [
            format!("{} {:.1} N · {:.0} %", self.name, self.force_n, a * 100.0),
            format!("{} {:.1} N", self.name, self.force_n),
            format!("{:.1} N", self.force_n),
        ];
        let resp = labelled_bar(ui, self.width, a, fill, &texts);
        let passive = if self.passive_n > 0.0 {
            format!(" + {:.2} N passive", self.passive_n)
        } else {
            String::new()
        };
        resp.on_hover_text(format!(
            "{}: {:.2} N = activation {:.3} × {:.1} N at full activation in this pose (maximum isometric force × active force–length){passive}",
            self.name, self.force_n, a, self.full_n
        ));
    }
}

/// "sternocleidomastoid, sternal head (left)" → ("sternocleidomastoid, sternal head", "left").
fn split_side(label: &str) -> (&str, &str) {
    for side in ["left", "right"] {
        if let Some(stem) = label.strip_suffix(&format!(" ({side})")) {
            return (stem, side);
        }
    }
    (label, "")
}

impl ChainState {
    /// The forces panel.
    pub fn forces_panel(&self, ui: &mut egui::Ui) {
        ui.heading(format!("Forces ({})", self.model.short_name()));
        let s = match &self.solved {
            Ok(s) => s,
            Err(e) => {
                warning(ui, &format!("no solution: {e}"));
                return;
            }
        };
        let passive = if s.solution.passive_force_n.iter().any(|p| *p > 0.0) {
            ", plus its passive force"
        } else {
            ""
        };
        let along =
            if self.options.fibre_force == crate::core::chain::statics::FibreForce::AlongTendon {
                " (its force along the tendon, × cos pennation)"
            } else {
                ""
            };
        let caption = self.motion_caption().unwrap_or_else(|| match self.model.muscles.is_empty() {
            true => "no muscles: every joint held by its static torque (seed 001's Ts, eqs. 4.33–4.41)".into(),
            false => format!(
                "every coordinate in balance: {}, each muscle between its minimum activation and 1{passive}{along}",
                s.solution.options.criterion.label()
            ),
        });
        ui.label(RichText::new(caption).color(Color32::from_rgb(120, 220, 140)));
        self.reaction_bars(ui, s);
        ui.add_space(8.0);
        if self.model.muscles.is_empty() {
            self.static_torque_bars(ui, s);
            return;
        }
        ui.label(RichText::new("Muscles: force, and % of full activation").strong());
        self.muscle_groups(ui, s);
    }

    /// A model without muscles: the static torque each joint needs, and
    /// its dampers.
    fn static_torque_bars(&self, ui: &mut egui::Ui, s: &ChainSolved) {
        let sol = &s.solution;
        if !self.motion.open {
            ui.label(RichText::new("Static torque: what muscles must supply (+ extends)").strong());
            let torque: Vec<f64> = (0..self.model.coordinates.len())
                .map(|k| -(sol.gravity_nm[k] + sol.bushing_nm[k]))
                .collect();
            let scale = torque.iter().map(|t| t.abs()).fold(0.1, f64::max);
            let full = ui.available_width().min(340.0);
            for (c, t) in self.model.coordinates.iter().zip(&torque).rev() {
                let text = format!("{} {t:.2} N·m", c.name);
                let resp = labelled_bar(ui, full, t.abs() / scale, palette::reaction(2), &[text]);
                resp.on_hover_text(format!(
                    "{}: the torque that holds it against gravity and its spring (seed 001's Ts)",
                    c.label
                ));
            }
        }
        ui.add_space(8.0);
        ui.label(RichText::new("Dampers (seed 001's muscles: F = c·v, pulling)").strong());
        for d in &self.model.dampers {
            ui.label(format!(
                "{} · c = {:.0} N·s/m",
                d.label, d.damping_n_s_per_m
            ));
        }
    }

    /// A bar per joint, to the largest reaction, with compression and shear.
    fn reaction_bars(&self, ui: &mut egui::Ui, s: &ChainSolved) {
        ui.label(RichText::new("Joint loads (the body above on the one below)").strong());
        let scale = s
            .reactions
            .iter()
            .map(|r| r.force_n.length())
            .fold(1.0, f64::max);
        let full = ui.available_width().min(340.0);
        for r in &s.reactions {
            if is_welded(&self.model, r.child) {
                continue;
            }
            let name = joint_label(&self.model, r.child);
            let f = r.force_n.length();
            let l = joint_load(&self.model, &s.solution.kinematics, r);
            // No "-0" for what rounds to zero.
            let z = |v: f64| crate::core::report::clean(v, 0);
            let texts = [
                format!(
                    "{name} {f:.0} N · compression {:.0} · shear {:.0}",
                    z(l.compression_n),
                    z(l.shear_ap_n)
                ),
                format!("{name} {f:.0} N"),
            ];
            let resp = labelled_bar(ui, full, f / scale, palette::reaction(2), &texts);
            resp.on_hover_text(format!(
                "{name}: {f:.1} N between the bodies; {} (the load of the body above on the one below, along the disc's axis: + compression squeezes, anterior shear: the body above pushes the one below forward); moment {:.2} N·m",
                joint_load_text(&l),
                r.moment_nm.length()
            ));
        }
    }

    /// The muscles by group, each group collapsible with its total.
    fn muscle_groups(&self, ui: &mut egui::Ui, s: &ChainSolved) {
        let sol = &s.solution;
        let mut groups: Vec<(&str, Vec<usize>)> = Vec::new();
        for (i, m) in self.model.muscles.iter().enumerate() {
            match groups.iter_mut().find(|g| g.0 == m.group) {
                Some(g) => g.1.push(i),
                None => groups.push((&m.group, vec![i])),
            }
        }
        let full = ui.available_width().min(340.0);
        for (group, muscles) in &groups {
            let total: f64 = muscles.iter().map(|&i| sol.force_n[i]).sum();
            let peak = muscles
                .iter()
                .map(|&i| sol.activation[i])
                .fold(0.0, f64::max);
            let title = format!(
                "{group} · {} muscles · {total:.0} N, up to {:.0} %",
                muscles.len(),
                peak * 100.0
            );
            egui::CollapsingHeader::new(RichText::new(title).strong())
                .id_salt(("hyoid group", *group))
                .default_open(false)
                .show(ui, |ui| {
                    // Left and right of one muscle side by side.
                    let mut rows: Vec<(&str, [Option<usize>; 2])> = Vec::new();
                    for &i in muscles {
                        let (stem, side) = split_side(&self.model.muscles[i].label);
                        let slot = usize::from(side == "right");
                        match rows.iter_mut().find(|r| r.0 == stem) {
                            Some(r) => r.1[slot] = Some(i),
                            None => {
                                let mut pair = [None, None];
                                pair[slot] = Some(i);
                                rows.push((stem, pair));
                            }
                        }
                    }
                    for (stem, pair) in rows {
                        ui.label(RichText::new(stem).small());
                        let n = pair.iter().flatten().count().max(1) as f32;
                        let width = (full - 4.0 * (n - 1.0)) / n;
                        ui.horizontal(|ui| {
                            ui.spacing_mut().item_spacing.x = 4.0;
                            for (i, side) in pair.iter().zip(["L", "R"]) {
                                if let Some(&i) = i.as_ref() {
                                    ActivationBar {
                                        name: side,
                                        force_n: sol.force_n[i],
                                        activation: sol.activation[i],
                                        full_n: sol.full_force_n[i],
                                        passive_n: sol.passive_force_n[i],
                                        minimum: self.model.muscles[i].minimum_activation,
                                        width,
                                    }
                                    .show(ui);
                                }
                            }
                        });
                    }
                });
        }
    }
}
