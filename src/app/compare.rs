//! Compare mode (the paper's model): "pin as A" keeps the current state;
//! what is set afterwards is B, shown against A — the bars in pairs with
//! the difference and the ratio B/A, A's muscles and arrows ghosted in the
//! 3D view, A's marker on the plots — and the link carries A as
//! `compare=beta:0,gz:1` (the link's own keys, `:` for `=`, `,` between
//! them, relative to the defaults as the link itself is).

use super::hash::{fmt, parse_hash, to_hash};
pub use super::widgets::against_text;
use super::{Inputs, NeckloadApp};
use crate::core::wrap::path::PathCache;
use crate::core::{Model, Solution};

/// The state pinned as A, and its solution.
#[derive(Debug, Clone)]
pub struct Pinned {
    pub inputs: Inputs,
    /// A's solution, or the input error that prevented one.
    pub solution: Result<Solution, String>,
}

impl Pinned {
    /// Pins `inputs`, solving them on `model`.
    pub fn new(model: &Model, inputs: Inputs) -> Pinned {
        let solution = inputs.solve(model, &mut PathCache::default());
        Pinned { inputs, solution }
    }
}

/// A's part of a link: `beta:0,alpha:0,gamma:0,gz:1`.
pub fn compare_value(a: &Inputs, defaults: &Inputs) -> String {
    to_hash(a, defaults, false)
        .trim_start_matches('#')
        .replace('&', ",")
        .replace('=', ":")
}

/// Reads A from a link's `compare=` value: the defaults with what it sets.
/// A piece without `:` continues the previous value (`helmet_at:1,2,3`).
///
/// Returns: A's inputs and a notice for each value ignored.
pub fn parse_compare(model: &Model, defaults: &Inputs, value: &str) -> (Inputs, Vec<String>) {
    let mut pairs: Vec<String> = Vec::new();
    for piece in value.split(',').filter(|p| !p.is_empty()) {
        match (piece.split_once(':'), pairs.last_mut()) {
            (Some((k, v)), _) => pairs.push(format!("{k}={v}")),
            (None, Some(last)) => {
                last.push(',');
                last.push_str(piece);
            }
            (None, None) => pairs.push(piece.to_string()),
        }
    }
    let (st, notices) = parse_hash(model, &pairs.join("&"));
    let mut a = *defaults;
    super::hash::apply(&st, &mut a, &mut false);
    let notices = notices
        .into_iter()
        .map(|n| format!("compare (A): {n}"))
        .collect();
    (a, notices)
}

/// What differs between A and B, in words: "β° A 0, B 40; +Gz A 1, B 3".
pub fn differences(a: &Inputs, b: &Inputs, defaults: &Inputs) -> String {
    let pairs = |i: &Inputs| -> Vec<(String, String)> {
        to_hash(i, defaults, false)
            .trim_start_matches('#')
            .split('&')
            .filter_map(|p| p.split_once('='))
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect()
    };
    let (pa, pb) = (pairs(a), pairs(b));
    let mut keys: Vec<&String> = pa.iter().map(|p| &p.0).collect();
    for (k, _) in &pb {
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    let value = |p: &[(String, String)], k: &str| {
        p.iter()
            .find(|q| q.0 == k)
            .map(|q| q.1.clone())
            .unwrap_or_else(|| match k {
                "helmet" | "helmet_at" => "none".into(),
                "criterion" => defaults.options.criterion.name().into(),
                "gx" => fmt(defaults.g[0]),
                "gy" => fmt(defaults.g[1]),
                "gz" => fmt(defaults.g[2]),
                "head" => fmt(defaults.head_weight_n),
                "paths" => defaults.options.paths.name().into(),
                "stress" => fmt(defaults.options.stress.n_per_cm2()),
                "curve" => defaults.options.force_length.name().into(),
                _ => "0".into(),
            })
    };
    let changed: Vec<String> = keys
        .into_iter()
        .filter_map(|k| {
            let (va, vb) = (value(&pa, k), value(&pb, k));
            (va != vb).then(|| format!("{} A {va}, B {vb}", key_label(k)))
        })
        .collect();
    if changed.is_empty() {
        "A and B are the same so far: change anything".into()
    } else {
        changed.join("; ")
    }
}

/// A link key as the panels name it.
fn key_label(k: &str) -> &str {
    match k {
        "beta" => "β°",
        "alpha" => "α°",
        "gamma" => "γ°",
        "gz" => "+Gz",
        "gx" => "Gx",
        "gy" => "Gy",
        "helmet" => "helmet kg",
        "helmet_at" => "helmet at mm",
        "head" => "head N",
        "segments" => "segment weights",
        other => other,
    }
}

impl NeckloadApp {
    /// Keeps what is set now as A.
    pub fn pin_a(&mut self) {
        self.compare = Some(Pinned::new(&self.model, self.inputs));
        self.view.mark_dirty();
    }

    /// Ends compare mode.
    pub fn unpin(&mut self) {
        self.compare = None;
        self.view.mark_dirty();
    }

    /// Swaps A and B: what was pinned is set, and what was set is pinned.
    pub fn swap_a_b(&mut self) {
        if let Some(p) = self.compare.take() {
            self.compare = Some(Pinned::new(&self.model, self.inputs));
            self.inputs = p.inputs;
            self.update_solution();
            self.view.mark_dirty();
        }
    }

    /// The forces panel's compare row: "Pin as A", or what A is and
    /// what differs, with "swap" and "unpin".
    pub(in crate::app) fn compare_row(&mut self, ui: &mut egui::Ui) {
        let Some(p) = &self.compare else {
            if ui
                .button("Pin as A (compare)")
                .on_hover_text("keep what is set now as A; then change anything and each bar shows B (now) against A, with B − A and B/A; A's muscles and arrows stay as ghosts in the 3D view")
                .clicked()
            {
                self.pin_a();
            }
            return;
        };
        let text = differences(&p.inputs, &self.inputs, &self.default_inputs);
        let error = p.solution.as_ref().err().cloned();
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.label(
                egui::RichText::new("Comparing B (now) with A (pinned)")
                    .strong()
                    .color(super::palette::PINNED_MARK),
            );
            ui.label(text);
            if let Some(e) = error {
                super::widgets::warning(ui, &format!("A cannot be solved: {e}"));
            }
            ui.horizontal(|ui| {
                if ui.button("swap A and B").clicked() {
                    self.swap_a_b();
                }
                if ui.button("unpin A").clicked() {
                    self.unpin();
                }
            });
        });
    }

    /// A's solution, when A is pinned and solved.
    pub fn pinned_solution(&self) -> Option<&Solution> {
        self.compare.as_ref().and_then(|p| p.solution.as_ref().ok())
    }

    /// Compare mode as JSON for the JS API (`null` when nothing is pinned):
    /// A's link value, what differs, and per force B, A, B − A and B/A.
    pub fn compare_state_json(&self) -> String {
        let (Some(p), Ok(b)) = (&self.compare, &self.solution) else {
            return "null".into();
        };
        let a = p.solution.as_ref().ok();
        let mut forces = Vec::new();
        for (name, bv, av) in self.force_pairs(b, a) {
            forces.push(serde_json::json!({
                "name": name,
                "b_n": bv,
                "a_n": av,
                "diff_n": av.map(|a| bv - a),
                "ratio": av.filter(|a| a.abs() > 1e-6).map(|a| bv / a),
            }));
        }
        serde_json::json!({
            "a": compare_value(&p.inputs, &self.default_inputs),
            "differences": differences(&p.inputs, &self.inputs, &self.default_inputs),
            "forces": forces,
        })
        .to_string()
    }

    /// Every muscle, joint reaction and ligament: its name, B's force and
    /// A's (N; `None` where that side did not solve it).
    fn force_pairs(&self, b: &Solution, a: Option<&Solution>) -> Vec<(String, f64, Option<f64>)> {
        let model = &self.model;
        let muscle =
            |s: &Solution, i| crate::scene::muscle_solved(model, s, i).then(|| s.muscle_n[i]);
        let mut out = Vec::new();
        for (i, m) in model.muscles.iter().enumerate() {
            let bv = muscle(b, i).unwrap_or(0.0);
            out.push((m.name.clone(), bv, a.and_then(|a| muscle(a, i))));
        }
        for (si, st) in model.steps.iter().enumerate() {
            let r = |s: &Solution| s.steps[si].map(|r| r.reaction_n.length());
            out.push((st.reaction.name.clone(), r(b).unwrap_or(0.0), a.and_then(r)));
        }
        for (ci, l) in model.ligaments.iter().enumerate() {
            out.push((
                l.name.clone(),
                b.ligament_n[ci].abs(),
                a.map(|a| a.ligament_n[ci].abs()),
            ));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_link_value_reads_back_with_the_helmet_point() {
        let m = Model::builtin().expect("model");
        let d = Inputs::defaults(&m);
        let mut a = d;
        a.angles_deg = [40.0, 0.0, -10.0];
        a.g = [0.0, 0.0, 5.0];
        a.helmet_on = true;
        a.helmet_mass_kg = 2.0;
        a.helmet_com_mm = [20.0, 0.0, 30.0];
        let v = compare_value(&a, &d);
        assert_eq!(
            v,
            "beta:40,alpha:0,gamma:-10,gz:5,helmet:2,helmet_at:20,0,30"
        );
        let (back, notes) = parse_compare(&m, &d, &v);
        assert!(notes.is_empty(), "{notes:?}");
        assert_eq!(back, a);
        let (bad, notes) = parse_compare(&m, &d, "beta:400,gz:x");
        assert_eq!(bad, d);
        assert_eq!(notes.len(), 2, "{notes:?}");
        assert!(
            notes.iter().all(|n| n.starts_with("compare (A): ")),
            "{notes:?}"
        );
    }

    #[test]
    fn differences_and_ratios_in_words() {
        let m = Model::builtin().expect("model");
        let d = Inputs::defaults(&m);
        let mut b = d;
        b.angles_deg[0] = 40.0;
        b.g[2] = 3.0;
        assert_eq!(differences(&d, &b, &d), "β° A 0, B 40; +Gz A 1, B 3");
        assert!(differences(&d, &d, &d).starts_with("A and B are the same"));
        assert_eq!(
            against_text(176.0, Some(130.0)),
            "A 130.0 N · +46.0 N · ×1.35"
        );
        assert_eq!(against_text(5.0, Some(0.0)), "A 0.0 N · +5.0 N · new in B");
        assert_eq!(against_text(0.0, Some(0.0)), "A 0.0 N · same");
        assert_eq!(against_text(-0.01, Some(0.01)), "A 0.0 N · same");
        assert_eq!(against_text(10.0, Some(10.01)), "A 10.0 N · +0.0 N · ×1.00");
        assert_eq!(against_text(1.0, None), "A not solved");
        assert_eq!(against_text(5.0, Some(-0.0)), "A 0.0 N · +5.0 N · new in B");
    }
}
