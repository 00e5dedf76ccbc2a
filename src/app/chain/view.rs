//! HYOID (and any chain file) as a view of the app: the shell draws its
//! panels, its scene and its link through [`ModelView`].

use super::ChainState;
use crate::app::hash::fmt as num;
use crate::app::views::ModelView;
use crate::scene::anatomy::Bone;
use crate::scene::{Pick, Scene, SceneStyle};

impl ModelView for ChainState {
    fn name(&self) -> &str {
        &self.name
    }
    fn update(&mut self) -> bool {
        ChainState::update(self)
    }
    fn solve_count(&self) -> u64 {
        self.solve_count
    }
    fn advance(&mut self, dt_s: f64) -> bool {
        self.motion.advance(dt_s)
    }
    fn posture_panel(&mut self, ui: &mut egui::Ui) -> Vec<String> {
        ChainState::posture_panel(self, ui)
    }
    fn forces_panel(&mut self, ui: &mut egui::Ui) {
        ChainState::forces_panel(self, ui);
    }
    fn plot_open(&mut self) -> Option<&mut bool> {
        Some(&mut self.plot.open)
    }
    fn plot_panel(&mut self, ui: &mut egui::Ui) {
        ChainState::plot_panel(self, ui);
    }
    fn ask_csv(&mut self) -> bool {
        self.plot.csv_wanted = true;
        true
    }
    fn take_csv(&mut self) -> Option<(String, String)> {
        if !self.plot.csv_wanted {
            return None;
        }
        self.plot.csv_wanted = false;
        if self.motion.open {
            let run = self.motion.ok_run()?;
            let text = crate::core::report::motion::motion_csv(&self.model, run);
            let name = format!(
                "neckload-{}-{}.csv",
                self.file_stem(),
                self.motion.scenario_name()
            );
            return Some((name, text));
        }
        let text = self.sweep_csv();
        let name = format!(
            "neckload-{}-sweep-{}.csv",
            self.file_stem(),
            self.swept_name()
        );
        Some((name, text))
    }
    fn draws_scene(&self) -> bool {
        true
    }
    fn has_scene(&self) -> bool {
        self.solved.is_ok()
    }
    fn scene(&self, style: SceneStyle, highlight: Option<Pick>) -> Option<Scene> {
        ChainState::scene(self, style, highlight)
    }
    fn describe(&self, pick: Pick, bones: &[Bone]) -> String {
        ChainState::describe(self, pick, bones)
    }
    fn shot_name(&self) -> String {
        ChainState::shot_name(self)
    }
    fn json(&self) -> String {
        ChainState::json(self)
    }
    fn link_parts(&self) -> Vec<String> {
        let c = self;
        let mut parts = Vec::new();
        if c.moved_alone {
            for (co, q) in c.model.coordinates.iter().zip(&c.q_deg) {
                parts.push(format!("{}={}", co.name, num(*q)));
            }
        } else {
            for (k, v) in ["beta", "alpha", "gamma"].iter().zip(c.head_deg) {
                if v != 0.0 {
                    parts.push(format!("{k}={}", num(v)));
                }
            }
        }
        let a = c.loads.acceleration_g;
        for (k, v, default) in [("gx", a.x, 0.0), ("gy", a.y, 0.0), ("gz", a.z, 1.0)] {
            if v != default {
                parts.push(format!("{k}={}", num(v)));
            }
        }
        if c.helmet_kg > 0.0 {
            parts.push(format!("helmet={}", num(c.helmet_kg)));
            if c.helmet_at_mm != super::default_helmet_at_mm(&c.model) {
                let [x, y, z] = c.helmet_at_mm.map(num);
                parts.push(format!("helmet_at={x},{y},{z}"));
            }
        }
        if c.options.passive_fibres {
            parts.push("passive=1".into());
        }
        if c.options.fibre_force != Default::default() {
            parts.push(format!("fibre_force={}", c.options.fibre_force.name()));
        }
        if c.options.criterion != Default::default() {
            parts.push(format!("criterion={}", c.options.criterion.name()));
        }
        if c.plot.open && !c.motion.open {
            parts.push("plots=1".into());
        }
        parts.extend(c.motion.link_parts());
        parts
    }
    fn apply_link(&mut self, parts: &[(&str, &str)]) -> Vec<String> {
        let mut notices = Vec::new();
        let c = self;
        // A link leaves out what equals the defaults.
        c.loads = Default::default();
        c.options = Default::default();
        c.helmet_kg = 0.0;
        c.helmet_at_mm = super::default_helmet_at_mm(&c.model);
        c.plot.open = false;
        c.motion = Default::default();
        let mut motion_t: Option<f64> = None;
        let mut head = [0.0; 3];
        let mut coords: Vec<(usize, f64)> = Vec::new();
        for (key, value) in parts.iter().filter(|(k, _)| *k != "model") {
            if text_setting(c, key, value, &mut notices) {
                continue;
            }
            let Ok(v) = value.parse::<f64>().map_err(|_| ()).and_then(|v: f64| {
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(())
                }
            }) else {
                notices.push(format!("{key}={value} is not a number: ignored"));
                continue;
            };
            match *key {
                "beta" => head[0] = v,
                "alpha" => head[1] = v,
                "gamma" => head[2] = v,
                "gx" => c.loads.acceleration_g.x = v.clamp(-9.0, 9.0),
                "gy" => c.loads.acceleration_g.y = v.clamp(-9.0, 9.0),
                "gz" => c.loads.acceleration_g.z = v.clamp(0.0, 9.0),
                "helmet" => c.helmet_kg = v.clamp(0.0, 2.0),
                "passive" => c.options.passive_fibres = v != 0.0,
                "plots" => c.plot.open = v != 0.0,
                "t" => motion_t = Some(v.max(0.0)),
                "speed" => set_speed(c, v, &mut notices),
                "limits" => c.motion.limits = v != 0.0,
                k => match c.model.coordinate(k) {
                    Some(i) => coords.push((i, v)),
                    None => notices.push(format!("{key} is not a setting of HYOID 1.2: ignored (it takes beta, alpha, gamma, gx, gy, gz, helmet, helmet_at, passive, fibre_force, criterion, plots, its coordinates, and scenario, start, limits, restraint, t and speed for motion)")),
                },
            }
        }
        notices.extend(c.set_head_deg(head));
        for (i, v) in coords {
            let (lo, hi) = c.coordinate_range_deg(i);
            let name = &c.model.coordinates[i].name;
            if v < lo || v > hi {
                notices.push(format!(
                    "{name} = {v}° is outside {lo:.1}° … {hi:.1}°: clamped"
                ));
            }
            c.q_deg[i] = v.clamp(lo, hi);
            c.moved_alone = true;
        }
        c.loads.helmet = (c.helmet_kg > 0.0).then(|| crate::core::chain::statics::ChainHelmet {
            mass_kg: c.helmet_kg,
            com_mm: glam::DVec3::from_array(c.helmet_at_mm),
        });
        open_linked_motion(c, motion_t, &mut notices);
        c.update();
        notices
    }

    fn set_head_deg(&mut self, deg: [f64; 3]) -> Vec<String> {
        let notes = ChainState::set_head_deg(self, deg);
        self.update();
        notes
    }
    fn set_coordinate_deg(&mut self, name: &str, deg: f64) -> bool {
        let Some(k) = self.model.coordinate(name) else {
            return false;
        };
        if !deg.is_finite() {
            return false;
        }
        let (lo, hi) = self.coordinate_range_deg(k);
        self.q_deg[k] = deg.clamp(lo, hi);
        self.moved_alone = true;
        self.update();
        true
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn std::any::Any {
        self
    }
}

/// A HYOID link setting whose value is text (`criterion`, `fibre_force`,
/// `helmet_at`): applied, or a notice; false for any other key.
fn text_setting(c: &mut ChainState, key: &str, value: &str, notices: &mut Vec<String>) -> bool {
    if key == "criterion" {
        use crate::core::chain::criterion::ChainCriterion;
        match ChainCriterion::parse(value) {
            Some(cr) => c.options.criterion = cr,
            None => notices.push(format!(
                "criterion={value} is not one of HYOID's: use {}",
                ChainCriterion::ALL.map(|c| c.name()).join(", ")
            )),
        }
        return true;
    }
    if key == "fibre_force" {
        use crate::core::chain::statics::FibreForce;
        match FibreForce::parse(value) {
            Some(f) => c.options.fibre_force = f,
            None => notices.push(format!(
                "fibre_force={value} is not one of {}: ignored",
                FibreForce::ALL.map(|f| f.name()).join(", ")
            )),
        }
        return true;
    }
    if key == "scenario" {
        match crate::core::chain::scenario::SCENARIOS
            .iter()
            .position(|s| s.name == value)
        {
            Some(i) => {
                c.motion.scenario = i;
                c.motion.scenario_wanted = true;
            }
            None => notices.push(
                crate::core::chain::scenario::scenario(value)
                    .err()
                    .unwrap_or_default()
                    + ": ignored",
            ),
        }
        return true;
    }
    if key == "restraint" {
        use crate::core::chain::restraint::HeadRestraint;
        let parsed = value.split_once(',').and_then(|(b, h)| {
            Some((b.trim().parse::<f64>().ok()?, h.trim().parse::<f64>().ok()?))
        });
        match parsed.map(|(b, h)| (b, h, HeadRestraint::new(b, h).check())) {
            Some((b, h, Ok(()))) => {
                c.motion.restraint = Some([b, h]);
                c.motion.restraint_edit = [b, h];
            }
            Some((_, _, Err(e))) => notices.push(format!("restraint={value}: {e}: ignored")),
            None => notices.push(format!(
                "restraint={value} is not BACKSET_MM,HEIGHT_MM (e.g. 40,50): ignored"
            )),
        }
        return true;
    }
    if key == "start" {
        match crate::core::chain::scenario::Start::parse(value) {
            Some(s) => c.motion.start = s,
            None => notices.push(format!(
                "start={value} is not excited, balanced or rest: ignored"
            )),
        }
        return true;
    }
    if key == "helmet_at" {
        match crate::core::ids::parse_vec3(value).filter(|v| v.is_finite()) {
            Some(v) => c.helmet_at_mm = v.to_array(),
            None => notices.push(format!(
                "helmet_at={value} is not three numbers x,y,z in mm: ignored"
            )),
        }
        return true;
    }
    false
}

/// A link's `speed=`: clamped to 0.01 … 1 of real time, named if it was not.
fn set_speed(c: &mut ChainState, v: f64, notices: &mut Vec<String>) {
    if !(0.01..=1.0).contains(&v) {
        notices.push(format!(
            "speed={v} is outside 0.01 … 1 (a share of real time): clamped"
        ));
    }
    c.motion.speed = v.clamp(0.01, 1.0);
}

/// Opens the motion a link named (paused at its `t=`, or playing), or
/// names a `t=` without a scenario.
fn open_linked_motion(c: &mut ChainState, motion_t: Option<f64>, notices: &mut Vec<String>) {
    if c.motion.scenario_wanted {
        c.motion.scenario_wanted = false;
        let speed = c.motion.speed;
        c.set_motion(true);
        c.motion.speed = speed;
        if let Some(t) = motion_t {
            c.motion.playing = false;
            c.motion.t_s = t;
        }
    } else if motion_t.is_some() {
        notices
            .push("t= applies to a motion: give scenario= too (e.g. scenario=rear8&t=0.12)".into());
    }
}
