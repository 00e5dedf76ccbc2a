//! Small widgets shared by the panels: the force bar, warnings, drag
//! values, labels and the colours (one palette, [`palette`]).

use egui::{Color32, RichText};

use crate::core::capacity::MuscleCapacity;
use crate::scene::View;

/// The UI's colours of the forces, from the one palette
/// ([`crate::scene::palette`]).
pub mod palette {
    use crate::scene::palette::{
        LIGAMENT_UI_SRGB, REACTIONS_UI_SRGB, STRENGTH_GRID_UI_SRGB, STRENGTH_MEAN_UI_SRGB,
        STRENGTH_MEASURED_UI_SRGB, STRENGTH_MODEL_UI_SRGB, WARNING_UI_SRGB,
    };
    use egui::Color32;

    /// Step `si`'s reaction colour (grey past the third).
    pub fn reaction(si: usize) -> Color32 {
        REACTIONS_UI_SRGB
            .get(si)
            .map_or(Color32::GRAY, |c| Color32::from_rgb(c[0], c[1], c[2]))
    }

    /// The ligament's colour.
    pub fn ligament() -> Color32 {
        let c = LIGAMENT_UI_SRGB;
        Color32::from_rgb(c[0], c[1], c[2])
    }

    const fn rgb(c: [u8; 3]) -> Color32 {
        Color32::from_rgb(c[0], c[1], c[2])
    }
    pub const MODEL: Color32 = rgb(STRENGTH_MODEL_UI_SRGB);
    pub const MEASURED: Color32 = rgb(STRENGTH_MEASURED_UI_SRGB);
    pub const MEASURED_MEAN: Color32 = rgb(STRENGTH_MEAN_UI_SRGB);
    pub const GRID: Color32 = rgb(STRENGTH_GRID_UI_SRGB);
    pub const GRID_LABEL: Color32 = Color32::from_gray(150);
    pub const WARNING: Color32 = rgb(WARNING_UI_SRGB);
}

/// A horizontal bar: name, a bar to `scale_n`, and the value in N and in
/// multiples of the head weight. Greyed when its step was not solved.
pub(super) struct ForceBar<'a> {
    pub name: &'a str,
    pub value_n: f64,
    pub head_weight_n: f64,
    pub scale_n: f64,
    pub solved: bool,
    pub color: Color32,
    pub width: f32,
    /// The muscle's capacity, for the % used and the over-capacity frame.
    pub capacity: Option<MuscleCapacity>,
}

impl ForceBar<'_> {
    pub fn show(self, ui: &mut egui::Ui) {
        let (name, w) = (self.name, self.head_weight_n);
        let (rect, resp) =
            ui.allocate_exact_size(egui::vec2(self.width, 18.0), egui::Sense::hover());
        let p = ui.painter();
        p.rect_filled(rect, 2.0, Color32::from_gray(38));
        let v = if self.solved && self.value_n.is_finite() {
            self.value_n.max(0.0)
        } else {
            0.0
        };
        let frac = (v / self.scale_n.max(1e-9)).clamp(0.0, 1.0) as f32;
        let bar =
            egui::Rect::from_min_size(rect.min, egui::vec2(rect.width() * frac, rect.height()));
        let fill = if !self.solved {
            Color32::from_gray(70)
        } else if v < 1e-6 {
            Color32::from_gray(60)
        } else {
            self.color
        };
        p.rect_filled(bar, 2.0, fill);
        let used = self.capacity.filter(|_| self.solved).map(|c| c.used(v));
        if used.is_some_and(|u| u > 1.0) {
            p.rect_stroke(
                rect,
                2.0,
                egui::Stroke::new(1.5, Color32::from_rgb(255, 80, 80)),
                egui::StrokeKind::Inside,
            );
        }
        let pct = used.map_or(String::new(), |u| format!(" · {:.0} %", u * 100.0));
        let text = if !self.solved {
            format!("{name}  —")
        } else if w > 0.0 {
            format!("{name} {v:.1} N · {:.2} W{pct}", v / w)
        } else {
            format!("{name} {v:.1} N{pct}")
        };
        p.text(
            rect.left_center() + egui::vec2(4.0, 0.0),
            egui::Align2::LEFT_CENTER,
            text,
            egui::FontId::proportional(11.5),
            if self.solved {
                Color32::WHITE
            } else {
                Color32::from_gray(150)
            },
        );
        resp.on_hover_text(if self.solved {
            match self.capacity {
                Some(c) => format!(
                    "{name}: {v:.2} N = {:.0} % of its capacity {:.0} N ({:.0} N isometric × force–length {:.2} at {:.0} % of its neutral length)",
                    c.used(v) * 100.0,
                    c.capacity_n,
                    c.isometric_n,
                    c.force_length,
                    c.length_norm * 100.0
                ),
                None => format!("{name}: {v:.2} N"),
            }
        } else {
            format!("{name}: not solved in this pose")
        });
    }
}

/// Three drag values for x, y, z within ±`limit`.
pub(super) fn xyz_drag(ui: &mut egui::Ui, v: &mut [f64; 3], limit: f64, speed: f64) {
    ui.horizontal(|ui| {
        for (c, axis) in v.iter_mut().zip(["x", "y", "z"]) {
            ui.add(
                egui::DragValue::new(c)
                    .range(-limit..=limit)
                    .speed(speed)
                    .prefix(format!("{axis} ")),
            );
        }
    });
}

pub(super) fn view_hint(v: View) -> &'static str {
    match v {
        View::Oblique => "from the front left",
        View::Lateral => "from the right side, face to the right (the paper's Fig. 1)",
        View::Frontal => "from the front",
        View::Dorsal => "from behind",
    }
}

/// "m. trapezius left" → "m. trapezius".
pub(super) fn base_label(label: &str) -> String {
    label.replace(" left", "").replace(" right", "")
}

pub(super) fn muscle_color(f: f64, w: f64) -> Color32 {
    let c = crate::scene::muscle_rgba(f.max(1e-3), w);
    Color32::from_rgb(
        (c[0] * 255.0) as u8,
        (c[1] * 255.0) as u8,
        (c[2] * 255.0) as u8,
    )
}

pub(super) fn warning(ui: &mut egui::Ui, text: &str) {
    egui::Frame::new()
        .fill(Color32::from_rgb(110, 30, 30))
        .inner_margin(6.0)
        .corner_radius(4.0)
        .show(ui, |ui| {
            ui.label(RichText::new(text).color(Color32::WHITE).strong());
        });
}

pub(super) fn style(ctx: &egui::Context) {
    // Dark everywhere: in the browser egui would follow the system's light
    // theme, where the 3D view's dark frame, the bars' white labels and the
    // tornado's labels were drawn for a dark background.
    ctx.set_theme(egui::ThemePreference::Dark);
    ctx.set_visuals(egui::Visuals::dark());
    ctx.set_fonts(fonts());
}

/// Ubuntu-Light cut to Latin, Greek, punctuation and the mathematical
/// symbols (assets/fonts/README.md): 157 KB of the 362 KB font.
const UBUNTU_LIGHT_SUBSET: &[u8] = include_bytes!("../../assets/fonts/Ubuntu-Light-subset.ttf");

/// The UI's fonts: Ubuntu-Light for all text (it has the Greek letters,
/// degrees, ±, ², ≤ and the dashes the panels use) and egui's icons, tuned
/// as egui's defaults tune them; the monospace family falls back to the
/// same (no panel uses it), so Hack is not embedded.
pub fn fonts() -> egui::FontDefinitions {
    use egui::{FontData, FontFamily, FontTweak};
    use std::sync::Arc;
    let mut fonts = egui::FontDefinitions::empty();
    fonts.font_data.insert(
        "Ubuntu-Light".to_owned(),
        Arc::new(FontData::from_static(UBUNTU_LIGHT_SUBSET)),
    );
    fonts.font_data.insert(
        "egui-icons".to_owned(),
        Arc::new(
            FontData::from_static(epaint_default_fonts::EGUI_ICONS).tweak(FontTweak {
                scale: 0.90,
                ..Default::default()
            }),
        ),
    );
    let family = vec!["Ubuntu-Light".to_owned(), "egui-icons".to_owned()];
    fonts
        .families
        .insert(FontFamily::Proportional, family.clone());
    fonts.families.insert(FontFamily::Monospace, family);
    fonts
}
