//! HYOID 1.2 in the app: the chain model's own posture controls (its six
//! coordinates, with β, α, γ as a combined control split by
//! [`HeadAngles`], docs/model.md §HYOID posture), its 72 muscles grouped,
//! its joint reactions, a sweep plot and the scene of its own bones.
//!
//! The state here is the chain model's; `NeckloadApp` holds one beside the
//! paper's model and shows whichever the model switch chose.

mod forces;
mod layout;
mod motion;
mod motion_api;
mod motion_frame;
mod motion_plot;
mod motion_ui;
mod plot;
mod posture;
mod view;

use crate::core::chain::kinematics::ChainKinematics;
use crate::core::chain::model::ChainModel;
use crate::core::chain::pose::HeadAngles;
use crate::core::chain::reactions::{joint_reactions, JointReaction};
use crate::core::chain::statics::{solve_chain_with, ChainLoads, ChainOptions, ChainSolution};
use crate::core::report::chain::chain_json;
use crate::scene::anatomy::Bone;
use crate::scene::chain::{build_chain_scene, chain_bones, ChainBone, ChainPose};
use crate::scene::{Pick, Scene, SceneStyle};

pub use motion::{MotionMode, Quantity, CUSTOM, SPEEDS};
pub use plot::{ChainPlot, Swept, SWEEP_POSES};

/// One pose of the chain model solved: the static optimum and the joint
/// reactions.
#[derive(Debug, Clone)]
pub struct ChainSolved {
    pub solution: ChainSolution,
    pub reactions: Vec<JointReaction>,
}

/// What is solved for: the coordinates (degrees) and the loads.
#[derive(Debug, Clone, PartialEq)]
struct Solved {
    q_deg: Vec<f64>,
    loads: ChainLoads,
    options: ChainOptions,
}

/// The chain model's part of the app.
pub struct ChainState {
    /// Its name in the registry and in links (`hyoid12`; a file's is
    /// `file:NAME`).
    pub name: String,
    pub model: ChainModel,
    head: Option<HeadAngles>,
    /// The six independent coordinates, degrees.
    pub q_deg: Vec<f64>,
    /// The combined control β, α, γ (degrees) that last set the coordinates.
    pub head_deg: [f64; 3],
    /// Whether a coordinate was moved on its own since.
    pub moved_alone: bool,
    /// The acceleration (+Gz …) and the helmet.
    pub loads: ChainLoads,
    /// How it is solved: the load sharing, the passive fibre force, the
    /// fibre force along the tendon.
    pub options: ChainOptions,
    /// The helmet's mass (0: none) and centre of mass at neutral (model
    /// frame, mm); `loads.helmet` follows them.
    pub helmet_kg: f64,
    pub helmet_at_mm: [f64; 3],
    solved_for: Option<Solved>,
    /// The current pose solved, or why it could not be.
    pub solved: Result<ChainSolved, String>,
    pub solve_count: u64,
    /// Each bone's place in the chain model (`None`: not drawn).
    bones: Vec<Option<ChainBone>>,
    pub plot: ChainPlot,
    /// Motion mode: a scenario run and played.
    pub motion: MotionMode,
}

impl ChainState {
    /// The chain model at neutral, its bones placed from `bones`.
    pub fn new(name: String, model: ChainModel, bones: &[Bone]) -> ChainState {
        let head = HeadAngles::new(&model);
        let n = model.coordinates.len();
        let bones = chain_bones(&model, bones);
        let plot = ChainPlot::new(&model);
        let helmet_at_mm = default_helmet_at_mm(&model);
        let mut s = ChainState {
            name,
            model,
            head,
            q_deg: vec![0.0; n],
            head_deg: [0.0; 3],
            moved_alone: false,
            loads: ChainLoads::default(),
            options: ChainOptions::default(),
            helmet_kg: 0.0,
            helmet_at_mm,
            solved_for: None,
            solved: Err("not solved yet".into()),
            solve_count: 0,
            bones,
            plot,
            motion: MotionMode::default(),
        };
        s.update();
        s
    }

    /// The range (min, max) in degrees of β, α or γ as a combined control.
    pub fn head_range_deg(&self, angle: usize) -> (f64, f64) {
        self.head
            .as_ref()
            .map_or((0.0, 0.0), |h| h.ranges_deg[angle])
    }

    /// Sets β, α, γ (degrees) as the combined control, clamped to its
    /// ranges: every coordinate follows by the split rule.
    ///
    /// Returns: a note for each value clamped or not a number.
    pub fn set_head_deg(&mut self, deg: [f64; 3]) -> Vec<String> {
        let mut notes = Vec::new();
        let Some(head) = &self.head else {
            return vec!["this model has no skull to pose".into()];
        };
        let mut set = self.head_deg;
        for (k, v) in deg.into_iter().enumerate() {
            let symbol = ["β", "α", "γ"][k];
            let (lo, hi) = head.ranges_deg[k];
            if !v.is_finite() {
                notes.push(format!(
                    "{symbol} = {v} is not a number: kept {:.1}°",
                    set[k]
                ));
                continue;
            }
            let c = v.clamp(lo, hi);
            if c != v {
                notes.push(format!(
                    "{symbol} = {v}° is outside {lo:.1}° … {hi:.1}° for HYOID: set to {c:.1}°"
                ));
            }
            set[k] = c;
        }
        if let Ok(q) = head.coordinates(set[0], set[1], set[2]) {
            // `+ 0.0`: no −0.0° on a slider.
            self.q_deg = q.iter().map(|r| r.to_degrees() + 0.0).collect();
            self.head_deg = set;
            self.moved_alone = false;
        }
        notes
    }

    /// The range (min, max) of coordinate `k` in degrees.
    pub fn coordinate_range_deg(&self, k: usize) -> (f64, f64) {
        let c = &self.model.coordinates[k];
        (c.min_rad.to_degrees(), c.max_rad.to_degrees())
    }

    /// Re-solves if the coordinates or the load changed.
    ///
    /// Returns: whether it solved.
    pub fn update(&mut self) -> bool {
        if self.motion.open {
            return self.update_motion();
        }
        let now = Solved {
            q_deg: self.q_deg.clone(),
            loads: self.loads,
            options: self.options,
        };
        if self.solved_for.as_ref() == Some(&now) {
            return false;
        }
        self.solved = solve_at(&self.model, &now.q_deg, &now.loads, &now.options);
        self.solved_for = Some(now);
        self.solve_count += 1;
        true
    }

    /// The scene of the current solution (`None` when it has none).
    pub fn scene(&self, style: SceneStyle, highlight: Option<Pick>) -> Option<Scene> {
        let s = self.solved.as_ref().ok()?;
        let pose = ChainPose {
            model: &self.model,
            solution: &s.solution,
            reactions: &s.reactions,
        };
        let mut scene = build_chain_scene(pose, &self.bones, SceneStyle { highlight, ..style });
        if self.motion.open {
            self.add_restraint(&mut scene, style.show_forces);
        }
        Some(scene)
    }

    /// What the mouse is over, in words.
    pub fn describe(&self, pick: Pick, bones: &[Bone]) -> String {
        match pick {
            Pick::Bone(i) => bones.get(i).map_or_else(String::new, |b| {
                let body = self
                    .bones
                    .get(i)
                    .copied()
                    .flatten()
                    .map_or("", |c| self.model.bodies[c.body].label.as_str());
                format!("{} · HYOID body {} ({body})", b.label, b.osim_body)
            }),
            Pick::Muscle(i) => {
                let Some(m) = self.model.muscles.get(i) else {
                    let n = self.model.muscles.len();
                    return self.model.dampers.get(i - n).map_or_else(String::new, |d| {
                        format!(
                            "{} · a damper (seed 001's muscle): F = {:.0} N·s/m × its lengthening speed",
                            d.label, d.damping_n_s_per_m
                        )
                    });
                };
                match &self.solved {
                    Ok(s) => format!(
                        "{} · {:.1} N, activation {:.2} (full {:.0} N)",
                        m.label,
                        s.solution.force_n[i],
                        s.solution.activation[i],
                        s.solution.full_force_n[i]
                    ),
                    Err(_) => m.label.clone(),
                }
            }
        }
    }

    /// The current solution as the JSON of `neckload --model-name hyoid12
    /// solve --json`, or an error document.
    pub fn json(&self) -> String {
        match &self.solved {
            Ok(s) => serde_json::to_string_pretty(&chain_json(
                &self.model,
                &s.solution,
                &s.reactions,
                &self.loads,
            ))
            .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}")),
            Err(e) => serde_json::json!({
                "schema": crate::core::report::JSON_SCHEMA, "model": self.model.name, "kind": "chain",
                "status": "beyond-strength", "message": e,
            })
            .to_string(),
        }
    }

    /// Its name in file names: `hyoid12`, or `file-NAME` for a file.
    pub fn file_stem(&self) -> String {
        self.name.replace([':', '/', '\\', ' '], "-")
    }

    /// The screenshot's file name, e.g. `neckload-hyoid12-b30-a0-g10.png`.
    pub fn shot_name(&self) -> String {
        let [b, a, g] = self.head_deg.map(|v| v.round() as i64);
        if self.moved_alone {
            format!("neckload-{}-coordinates.png", self.file_stem())
        } else {
            format!("neckload-{}-b{b}-a{a}-g{g}.png", self.file_stem())
        }
    }
}

/// Where a helmet sits unless placed: the skull's centre of mass, 20 mm
/// forward (the 1991 model's pilot preset puts it 20 mm forward of TC).
pub fn default_helmet_at_mm(model: &ChainModel) -> [f64; 3] {
    model.head().map_or([0.0; 3], |b| {
        (model.bodies[b].com_mm + glam::DVec3::X * 20.0).to_array()
    })
}

/// Solves the chain model at `q_deg` under `loads` with `options`.
///
/// Returns: the solution and reactions, or the reason in words (a pose
/// beyond the model's strength, or coordinates outside their ranges).
pub fn solve_at(
    model: &ChainModel,
    q_deg: &[f64],
    loads: &ChainLoads,
    options: &ChainOptions,
) -> Result<ChainSolved, String> {
    let q: Vec<f64> = q_deg.iter().map(|d| d.to_radians()).collect();
    let kin = ChainKinematics::new(model, &q).map_err(|e| e.to_string())?;
    let solution = solve_chain_with(model, kin, loads, options).map_err(|e| e.to_string())?;
    let reactions = joint_reactions(model, &solution, loads);
    Ok(ChainSolved {
        solution,
        reactions,
    })
}
