//! The plot panel: the paper's Figs. 7, 8 and 10 live — the joint
//! reactions and the chosen muscles against β, γ and α, each swept over its
//! whole range with the other two angles and the loads as set. A marker
//! shows the current pose; a click or drag on a plot sets its angle; a pose
//! without an equilibrium is a shaded gap. A second criterion can be
//! overlaid (dashed).

use egui::Color32;
use egui_plot::{PlotPoint, PlotTransform};

mod show;

use super::Inputs;
use crate::core::model::Model;
use crate::core::statics::ForceKind;
use crate::core::sweep::{self, JointReading, SweepSpec};
use crate::core::validity::{label, Validity};
use crate::core::{Angle, Criterion, Solution};

/// Sweep step, degrees: fine enough for smooth curves, coarse enough to
/// sweep all three angles within a frame.
pub const STEP_DEG: f64 = 1.0;

/// The figures, in the paper's order.
pub const FIGURES: [(Angle, &str, &str); 3] = [
    (Angle::Beta, "Fig. 7", "flexion (+) / extension (−) β"),
    (Angle::Gamma, "Fig. 8", "axial rotation γ (+ left)"),
    (Angle::Alpha, "Fig. 10", "lateral flexion α (+ left)"),
];

/// A plot's force axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisRange {
    pub lo_n: f64,
    pub hi_n: f64,
    /// Whether some values lie beyond it.
    pub clipped: bool,
    /// The largest |value|.
    pub largest_n: f64,
}

/// Poses this close (in sweep steps) to one without an equilibrium are
/// "near the limit": there the forces grow without bound (wrapped lines at
/// |γ| → 68°: several kN), and an axis reaching them would flatten every
/// other curve.
pub const NEAR_LIMIT_STEPS: usize = 5;
/// How far above the rest the near-limit curves may rise on the axis.
const NEAR_LIMIT_HEADROOM: f64 = 1.2;

impl AxisRange {
    /// The axis for `values`, each with whether its pose is near the limit
    /// of equilibrium: from the smallest to the largest value, except that
    /// near-limit values are clipped at 1.2 × the largest |value| of the
    /// other poses. Always includes 0 and 1 N.
    pub fn of(values: &[(f64, bool)]) -> AxisRange {
        let fold = |near: Option<bool>| {
            values
                .iter()
                .filter(|(_, n)| near.is_none_or(|w| w == *n))
                .fold((0.0f64, 1.0f64, 0usize), |(lo, hi, k), (v, _)| {
                    (lo.min(*v), hi.max(*v), k + 1)
                })
        };
        let (lo, hi, _) = fold(None);
        let (core_lo, core_hi, core_n) = fold(Some(false));
        let largest_n = lo.abs().max(hi);
        let limit = if core_n == 0 {
            f64::INFINITY
        } else {
            NEAR_LIMIT_HEADROOM * core_lo.abs().max(core_hi)
        };
        AxisRange {
            lo_n: lo.max(-limit),
            hi_n: hi.min(limit),
            clipped: largest_n > limit,
            largest_n,
        }
    }
}

/// For each pose of a sweep, whether it lies within [`NEAR_LIMIT_STEPS`]
/// of a pose without an equilibrium.
pub fn near_limit(sols: &[Solution]) -> Vec<bool> {
    let bad: Vec<usize> = (0..sols.len()).filter(|&i| !sols[i].is_ok()).collect();
    (0..sols.len())
        .map(|i| bad.iter().any(|&b| b.abs_diff(i) <= NEAR_LIMIT_STEPS))
        .collect()
}

/// Grid steps of a force axis, N, from the sequence 10, 25, 50, 100, 250, …:
/// the largest (the labelled one) about a quarter of the axis, so that a
/// plot has three to five labels (10, 50 and 250 N on the paper's ranges).
fn force_steps(base_step_n: f64, span_n: f64) -> [f64; 3] {
    let nice = |at_least: f64| {
        let mut s = 10.0;
        let mut k = 0i32;
        while s < at_least && k < 60 {
            k += 1;
            s = [10.0, 25.0, 50.0][(k % 3) as usize] * 10f64.powi(k / 3);
        }
        s
    };
    let s0 = nice(base_step_n);
    let s2 = nice(span_n / 4.0).max(s0);
    [s0, nice(s2 / 5.0).clamp(s0, s2), s2]
}

/// What a sweep depends on: every input but its own angle, and the criterion.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Key {
    inputs: Inputs,
    criterion: Criterion,
}

/// One computed sweep.
pub struct Computed {
    key: Key,
    pub angle: Angle,
    pub x_deg: Vec<f64>,
    pub sols: Vec<Solution>,
    /// Each pose's label (docs/model.md §Validity); `None` where it cannot
    /// be computed, or is not yet (the first `labelled` are done).
    pub validity: Vec<Option<Validity>>,
    labelled: usize,
}

impl Computed {
    /// Labels up to `budget` more poses; how many it labelled.
    fn label_more(&mut self, model: &Model, budget: usize) -> usize {
        let end = self.sols.len().min(self.labelled.saturating_add(budget));
        for k in self.labelled..end {
            self.validity[k] = label(model, &self.sols[k]).ok();
        }
        let n = end - self.labelled;
        self.labelled = end;
        n
    }

    /// Whether every pose is labelled.
    pub fn labelled(&self) -> bool {
        self.labelled == self.sols.len()
    }
}

/// While the body moves, how many poses a frame labels (each is a small
/// programme, about 0.13 ms: `neckload bench`'s "validity of one pose").
const LABELS_PER_MOVING_FRAME: usize = 30;

/// The panel's state.
pub struct PlotPanel {
    pub open: bool,
    /// Which muscles are drawn, indexed as the model's muscles.
    pub shown: Vec<bool>,
    /// A second criterion drawn dashed, if any.
    pub overlay: Option<Criterion>,
    /// How the joint reactions are read: magnitude, compression or shear.
    pub reading: JointReading,
    /// Per figure: the sweep with the app's criterion and the overlay's.
    main: [Option<Computed>; 3],
    second: [Option<Computed>; 3],
    /// An input error that stopped a sweep.
    pub error: Option<String>,
    /// How many sweeps were computed (a test checks they are cached).
    pub sweeps_computed: u64,
    /// The figure whose stale sweep goes first when a frame computes only
    /// some (round robin, so that none waits behind another).
    next_figure: usize,
    /// The panel's rectangle last frame (for its PNG).
    pub rect: Option<egui::Rect>,
    /// Per figure, the reactions plot's transform last frame (tests click
    /// through it).
    pub transforms: [Option<PlotTransform>; 3],
}

/// What the user asked of the panel this frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Action {
    /// Set an angle (degrees) by clicking or dragging on its plot.
    SetAngle(Angle, f64),
    /// Save figure `i`'s sweep as CSV.
    Csv(usize),
    /// Save the panel as PNG.
    Png,
}

impl PlotPanel {
    pub fn new(model: &Model) -> PlotPanel {
        // Fig. 7b/8b's muscles by default: those acting on the head.
        let head: Vec<usize> = model
            .steps
            .first()
            .map(|s| {
                s.unknowns
                    .iter()
                    .filter_map(|u| match u {
                        crate::core::model::Unknown::Muscle(i) => Some(i.index()),
                        _ => None,
                    })
                    .collect()
            })
            .unwrap_or_default();
        PlotPanel {
            open: false,
            shown: (0..model.muscles.len())
                .map(|i| head.contains(&i))
                .collect(),
            overlay: None,
            reading: JointReading::default(),
            main: [None, None, None],
            second: [None, None, None],
            error: None,
            sweeps_computed: 0,
            next_figure: 0,
            rect: None,
            transforms: [None; 3],
        }
    }

    /// Figure `i`'s sweep with the app's criterion, if computed.
    pub fn sweep(&self, i: usize) -> Option<&Computed> {
        self.main.get(i)?.as_ref()
    }

    /// Figure `i`'s sweep with the overlaid criterion, if any.
    pub fn overlay_sweep(&self, i: usize) -> Option<&Computed> {
        self.second.get(i)?.as_ref()
    }

    /// Recomputes the sweeps whose inputs changed.
    pub fn update(&mut self, model: &Model, inputs: &Inputs) {
        self.update_within(model, inputs, usize::MAX);
    }

    /// Recomputes at most `max_sweeps` of the sweeps whose inputs changed,
    /// the figures in turn (an animation computes one a frame, so that a
    /// frame stays short; the others show their last sweep meanwhile), and
    /// labels their poses, all of them or, with a budget, a few a frame.
    ///
    /// Returns: whether some are still out of date (for a later frame).
    pub fn update_within(&mut self, model: &Model, inputs: &Inputs, max_sweeps: usize) -> bool {
        self.error = None;
        let (mut done, mut stale) = (0, false);
        let n = FIGURES.len();
        let mut next = self.next_figure;
        for k in 0..n {
            let fi = (self.next_figure + k) % n;
            let angle = FIGURES[fi].0;
            let mut key_inputs = *inputs;
            key_inputs.angles_deg[angle.index()] = 0.0;
            let main_key = Key {
                inputs: key_inputs,
                criterion: inputs.options.criterion,
            };
            let second_key = self.overlay.map(|c| Key {
                inputs: key_inputs,
                criterion: c,
            });
            for (slot, key) in [
                (&mut self.main[fi], Some(main_key)),
                (&mut self.second[fi], second_key),
            ] {
                let Some(key) = key else {
                    *slot = None;
                    continue;
                };
                if slot.as_ref().is_some_and(|c| c.key == key) {
                    continue;
                }
                if done >= max_sweeps {
                    stale = true;
                    continue;
                }
                done += 1;
                next = (fi + 1) % n;
                match compute(model, inputs, angle, key) {
                    Ok(c) => {
                        *slot = Some(c);
                        self.sweeps_computed += 1;
                    }
                    Err(e) => {
                        *slot = None;
                        self.error = Some(e);
                    }
                }
            }
        }
        self.next_figure = next;
        // Then the poses' labels (the orange bands), the figures in order.
        let mut budget = if max_sweeps == usize::MAX {
            usize::MAX
        } else {
            LABELS_PER_MOVING_FRAME
        };
        for c in self.main.iter_mut().chain(self.second.iter_mut()).flatten() {
            budget -= c.label_more(model, budget);
            stale |= !c.labelled();
        }
        stale
    }
}

/// The sweep of `angle` for `key`.
fn compute(model: &Model, inputs: &Inputs, angle: Angle, key: Key) -> Result<Computed, String> {
    let options = inputs.options.with_criterion(key.criterion);
    let r = model.range(angle);
    let spec = SweepSpec {
        angle,
        from_deg: r.min_deg,
        to_deg: r.max_deg,
        step_deg: STEP_DEG,
    };
    let x_deg = spec.values_deg().map_err(|e| e.to_string())?;
    let base = inputs.pose().with(angle, 0.0);
    let sols =
        sweep::run(model, &options, base, inputs.loads(), spec).map_err(|e| e.to_string())?;
    Ok(Computed {
        key,
        angle,
        x_deg,
        validity: vec![None; sols.len()],
        sols,
        labelled: 0,
    })
}

/// The pointer's angle, rounded to 0.5° and kept in range.
fn snap(p: PlotPoint, model: &Model, angle: Angle) -> f64 {
    let r = model.range(angle);
    ((p.x * 2.0).round() / 2.0).clamp(r.min_deg, r.max_deg)
}

/// The current solution's values on plot `pi` (0 reactions, 1 muscles).
fn current_points(
    model: &Model,
    sol: &Solution,
    pi: usize,
    shown: &[bool],
    x: f64,
    reading: JointReading,
) -> Vec<[f64; 2]> {
    sweep::series_as(model, std::slice::from_ref(sol), reading)
        .into_iter()
        .filter(|s| match s.kind {
            ForceKind::Muscle => {
                pi == 1
                    && model
                        .muscle_id(&s.name)
                        .is_some_and(|i| shown.get(i.index()).copied().unwrap_or(false))
            }
            _ => pi == 0,
        })
        .filter_map(|s| s.values.first().copied().flatten().map(|y| [x, y]))
        .collect()
}

/// FN, FK, FR, FT: the colours of the force bars.
fn reaction_color(i: usize) -> Color32 {
    match i {
        0..=2 => super::palette::reaction(i),
        3 => super::palette::ligament(),
        _ => Color32::GRAY,
    }
}

/// A distinct colour per muscle.
pub fn muscle_color(i: usize) -> Color32 {
    const P: [Color32; 8] = [
        Color32::from_rgb(255, 120, 90),
        Color32::from_rgb(255, 190, 70),
        Color32::from_rgb(230, 90, 160),
        Color32::from_rgb(150, 220, 90),
        Color32::from_rgb(100, 180, 255),
        Color32::from_rgb(200, 150, 255),
        Color32::from_rgb(255, 150, 200),
        Color32::from_rgb(120, 230, 200),
    ];
    P[i % P.len()]
}

#[cfg(test)]
mod tests {
    use super::AxisRange;

    #[test]
    fn the_axis_clips_the_blow_up_at_the_limit_of_equilibrium_only() {
        // Ordinary curves, even with a few large values: the axis reaches
        // the largest value.
        let mut v: Vec<(f64, bool)> = (0..200)
            .map(|i| (-40.0 + 2.2 * f64::from(i), false))
            .collect();
        v.push((900.0, false));
        let a = AxisRange::of(&v);
        assert_eq!((a.lo_n, a.hi_n, a.clipped), (-40.0, 900.0, false));
        // Poses near the limit in the kN: clipped at 1.2 × the rest.
        v.extend([
            (965.0, true),
            (1583.0, true),
            (4704.0, true),
            (-1172.0, true),
        ]);
        let a = AxisRange::of(&v);
        assert!(a.clipped && a.largest_n == 4704.0, "{a:?}");
        assert_eq!((a.lo_n, a.hi_n), (-1080.0, 1080.0));
        // Only near-limit poses: nothing to compare with, nothing clipped.
        let a = AxisRange::of(&[(5000.0, true)]);
        assert_eq!((a.hi_n, a.clipped), (5000.0, false));
        // Nothing to show: 0 … 1 N.
        assert_eq!(super::force_steps(1.0, 470.0), [10.0, 50.0, 250.0]);
        assert_eq!(super::force_steps(30.0, 1400.0), [50.0, 100.0, 500.0]);
        assert_eq!(super::force_steps(1.0, 3.0), [10.0, 10.0, 10.0]);
        let a = AxisRange::of(&[]);
        assert_eq!((a.lo_n, a.hi_n, a.clipped), (0.0, 1.0, false));
    }
}
