//! Small widgets shared by the panels: the force bar, warnings, drag
//! values, labels and the colours (one palette, [`palette`]).

use egui::{Color32, RichText};

use crate::core::capacity::MuscleCapacity;
use crate::scene::View;

/// The UI's colours of the forces, from the one palette
/// ([`crate::scene::palette`]).
pub mod palette {
    use crate::scene::palette::{
        LIGAMENT_UI_SRGB, PINNED_MARK_UI_SRGB, PINNED_UI_SRGB, REACTIONS_UI_SRGB,
        STRENGTH_GRID_UI_SRGB, STRENGTH_MEAN_UI_SRGB, STRENGTH_MEASURED_UI_SRGB,
        STRENGTH_MODEL_UI_SRGB, WARNING_UI_SRGB,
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
    /// Compare mode's A: its bars, and its marker on the plots.
    pub const PINNED: Color32 = rgb(PINNED_UI_SRGB);
    pub const PINNED_MARK: Color32 = rgb(PINNED_MARK_UI_SRGB);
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
    /// In compare mode, A's value under B's bar (`Some(None)`: A did not
    /// solve it); `None` outside compare mode.
    pub pinned: Option<Option<f64>>,
}

impl ForceBar<'_> {
    pub fn show(self, ui: &mut egui::Ui) {
        let (name, w) = (self.name, self.head_weight_n);
        let height = if self.pinned.is_some() {
            2.0 * BAR_PT + 1.0
        } else {
            BAR_PT
        };
        let (full, resp) =
            ui.allocate_exact_size(egui::vec2(self.width, height), egui::Sense::hover());
        let rect = egui::Rect::from_min_size(full.min, egui::vec2(full.width(), BAR_PT));
        let p = ui.painter();
        p.rect_filled(rect, 2.0, Color32::from_gray(38));
        // A muscle only pulls: nothing below zero, and no "−0.0".
        let v = if self.solved && self.value_n.is_finite() && self.value_n > 0.0 {
            self.value_n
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
        let (text, shorter) = bar_texts(name, self.solved, v, w, used);
        let spoken = match self.pinned {
            Some(a) => format!("{text} · {}", against_text(v, a)),
            None => text.clone(),
        };
        resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &spoken));
        let color = if self.solved {
            Color32::WHITE
        } else {
            Color32::from_gray(150)
        };
        // Bars side by side (left and right) leave out the head weights
        // alike, so that a pair reads the same.
        let side_by_side = self.width < 220.0;
        let fitting = std::iter::once(text)
            .filter(|_| !side_by_side)
            .chain(shorter);
        fitted_text(p, rect, fitting, color);
        if let Some(a) = self.pinned {
            let row = egui::Rect::from_min_size(
                rect.left_bottom() + egui::vec2(0.0, 1.0),
                egui::vec2(rect.width(), BAR_PT),
            );
            pinned_row(p, row, v, a, self.scale_n);
        }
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

/// A force bar's text, and shorter ones for a narrow bar: without the
/// head weights, then the force alone.
fn bar_texts(name: &str, solved: bool, v: f64, w: f64, used: Option<f64>) -> (String, [String; 2]) {
    let pct = used.map_or(String::new(), |u| format!(" · {:.0} %", u * 100.0));
    let text = if !solved {
        format!("{name}  —")
    } else if w > 0.0 {
        format!("{name} {v:.1} N · {:.2} W{pct}", v / w)
    } else {
        format!("{name} {v:.1} N{pct}")
    };
    let shorter = if solved {
        [format!("{name} {v:.1} N{pct}"), format!("{name} {v:.1} N")]
    } else {
        [text.clone(), text.clone()]
    };
    (text, shorter)
}

/// A force bar's height, points (its text is [`BAR_TEXT_PT`]).
pub const BAR_PT: f32 = 20.0;
/// The text on a force bar, points: a label that carries a number.
pub const BAR_TEXT_PT: f32 = SMALL_PT;

/// The first of `texts` that fits in `rect` (the last one if none does,
/// clipped to it), painted at its left: every force bar's text, both
/// models'.
pub(in crate::app) fn fitted_text(
    p: &egui::Painter,
    rect: egui::Rect,
    texts: impl Iterator<Item = String>,
    color: Color32,
) {
    let font = egui::FontId::proportional(BAR_TEXT_PT);
    let mut galley = None;
    let mut fits = false;
    for t in texts {
        let g = p.layout_no_wrap(t, font.clone(), color);
        fits = g.size().x <= rect.width() - 8.0;
        galley = Some(g);
        if fits {
            break;
        }
    }
    if let Some(g) = galley {
        let pos = rect.left_center() + egui::vec2(4.0, -g.size().y / 2.0);
        // Clipped to the bar only when even the shortest text overflows: a
        // clip rectangle of its own makes each bar a separate draw, which
        // a software rasteriser pays for (docs/ci.md §Software rendering).
        if fits {
            p.galley(pos, g, color);
        } else {
            p.with_clip_rect(rect).galley(pos, g, color);
        }
    }
}

/// A's bar and "A 130.0 N · +46.0 N · ×1.35" under B's bar (shorter if
/// that does not fit).
fn pinned_row(p: &egui::Painter, row: egui::Rect, b_n: f64, a_n: Option<f64>, scale_n: f64) {
    p.rect_filled(row, 2.0, Color32::from_gray(30));
    if let Some(a) = a_n {
        let frac = (a.max(0.0) / scale_n.max(1e-9)).clamp(0.0, 1.0) as f32;
        let bar = egui::Rect::from_min_size(row.min, egui::vec2(row.width() * frac, row.height()));
        p.rect_filled(bar, 2.0, super::palette::PINNED);
    }
    let full = against_text(b_n, a_n);
    let ratio = full.rsplit(" · ").next().unwrap_or_default().to_string();
    let short = match a_n {
        Some(a) if full.contains('×') || full.ends_with("new in B") => {
            format!("A {a:.1} N · {ratio}")
        }
        _ => full.clone(),
    };
    let value = a_n.map_or(full.clone(), |a| format!("A {a:.1} N"));
    let texts = [full, short, value].into_iter();
    fitted_text(p, row, texts, Color32::from_gray(225));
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
    ctx.all_styles_mut(|style| style.text_styles = text_styles());
}

/// On a software rasteriser the panels draw no background of their own:
/// the frame's clear colour ([`CLEAR_SRGB`], the dark theme's panel
/// colour) shows through, the same picture without filling every pixel a
/// second time (SwiftShader fills egui's panels at about 15 megapixels a
/// second: docs/ci.md §Software rendering).
pub(super) fn software_style(ctx: &egui::Context) {
    ctx.all_styles_mut(|style| style.visuals.panel_fill = Color32::TRANSPARENT);
}

/// The colour the window is cleared to before egui draws: the dark
/// theme's panel colour.
pub const CLEAR_SRGB: Color32 = Color32::from_gray(27);

/// Text sizes, points: every label that carries a number is at least
/// 14 px at 100 % (readable at 3 m on a 1024×768 projector), small text
/// included; headings stand out above the body.
pub const SMALL_PT: f32 = 14.0;
pub const BODY_PT: f32 = 15.0;
pub const HEADING_PT: f32 = 20.0;

fn text_styles() -> std::collections::BTreeMap<egui::TextStyle, egui::FontId> {
    use egui::{FontFamily, FontId, TextStyle};
    [
        (
            TextStyle::Small,
            FontId::new(SMALL_PT, FontFamily::Proportional),
        ),
        (
            TextStyle::Body,
            FontId::new(BODY_PT, FontFamily::Proportional),
        ),
        (
            TextStyle::Button,
            FontId::new(BODY_PT, FontFamily::Proportional),
        ),
        (
            TextStyle::Heading,
            FontId::new(HEADING_PT, FontFamily::Proportional),
        ),
        (
            TextStyle::Monospace,
            FontId::new(SMALL_PT, FontFamily::Monospace),
        ),
    ]
    .into()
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

/// A value of B against A: "A 130.0 N · +46.0 N · ×1.35".
pub fn against_text(b_n: f64, a_n: Option<f64>) -> String {
    let Some(a) = a_n else {
        return "A not solved".into();
    };
    // What prints as 0.0 is 0 (no "−0.0"); 0.0 on both sides is the same.
    let zero = |v: f64| if v.abs() < 0.05 { 0.0 } else { v };
    let (a, b_n) = (zero(a), zero(b_n));
    let d = b_n - a;
    if a == 0.0 && b_n == 0.0 {
        return "A 0.0 N · same".into();
    }
    let ratio = if a.abs() < 1e-6 {
        "new in B".to_string()
    } else {
        format!("×{:.2}", b_n / a)
    };
    let d = if d.abs() < 0.05 { 0.0 } else { d };
    format!("A {a:.1} N · {d:+.1} N · {ratio}")
}
