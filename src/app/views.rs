//! One view per model behind one trait, as egui_demo_app's `Demo` trait
//! and rerun's view classes: the shell holds the views built so far and
//! which is shown, and draws the shown one's panels around the 3D view
//! without knowing its model.
//!
//! The 1991 model is the shell's own view (its posture, forces, plots,
//! lessons, compare mode and strength live in `NeckloadApp`); every other
//! model of the registry is a [`ModelView`]: HYOID (and any chain file) by
//! `chain::ChainState`, any other model by [`GenericView`].

mod generic;

pub use generic::GenericView;

use crate::core::models::{Chain, NeckModel};
use crate::scene::anatomy::Bone;
use crate::scene::{Pick, Scene, SceneStyle};

/// What the Lessons menu says while another model is shown.
pub const NO_LESSONS: &str = "lessons and compare mode take the 1991 model, for now";

/// A model's part of the app.
pub trait ModelView {
    /// Its name in the registry and in `#model=` (a file's is
    /// `file:NAME`).
    fn name(&self) -> &str;
    /// Re-solves if an input changed. Returns: whether it solved.
    fn update(&mut self) -> bool;
    /// How many times it solved (a test checks idle frames do not).
    fn solve_count(&self) -> u64;
    /// Moves an animation of its own on by `dt_s` seconds of real time.
    /// Returns: whether it animates (the shell asks for the next frame).
    fn advance(&mut self, dt_s: f64) -> bool {
        let _ = dt_s;
        false
    }
    /// The posture and load controls. Returns: a notice per value it
    /// clamped or refused.
    fn posture_panel(&mut self, ui: &mut egui::Ui) -> Vec<String>;
    /// The forces of the current solution.
    fn forces_panel(&mut self, ui: &mut egui::Ui);
    /// Whether it has a plot panel, and whether that is open.
    fn plot_open(&mut self) -> Option<&mut bool>;
    /// The plot panel.
    fn plot_panel(&mut self, ui: &mut egui::Ui);
    /// Asks for the plot's CSV as its button does. Returns: false if the
    /// view has no plot.
    fn ask_csv(&mut self) -> bool;
    /// A CSV the plot asked to save: (file name, text).
    fn take_csv(&mut self) -> Option<(String, String)>;
    /// Whether the model has a 3D view at all (the centre says so where
    /// it has none).
    fn draws_scene(&self) -> bool;
    /// Whether [`Self::scene`] has a scene to draw now.
    fn has_scene(&self) -> bool;
    /// The scene of the current solution (`None` when it has none, or the
    /// model draws none).
    fn scene(&self, style: SceneStyle, highlight: Option<Pick>) -> Option<Scene>;
    /// What the mouse is over, in words.
    fn describe(&self, pick: Pick, bones: &[Bone]) -> String;
    /// The screenshot's file name.
    fn shot_name(&self) -> String;
    /// The current solution as `neckload solve --json` prints it, or a
    /// document that says why there is none.
    fn json(&self) -> String;
    /// The link's settings after `#model=NAME&` (none: the defaults).
    fn link_parts(&self) -> Vec<String>;
    /// Applies a link's settings (`model` excluded), the rest default.
    /// Returns: a notice per setting it could not use.
    fn apply_link(&mut self, parts: &[(&str, &str)]) -> Vec<String>;
    /// Sets β, α, γ, clamped to the model's ranges. Returns: the notices.
    fn set_head_deg(&mut self, deg: [f64; 3]) -> Vec<String>;
    /// Sets one of the model's own coordinates. Returns: false if it has
    /// none of that name or the value is not a number.
    fn set_coordinate_deg(&mut self, name: &str, deg: f64) -> bool;
    /// For the views' own tests and the JS API: the view itself.
    fn as_any(&self) -> &dyn std::any::Any;
    fn as_any_mut(&mut self) -> &mut dyn std::any::Any;
}

/// The view of a model built from the registry: a chain's own, or the
/// generic one.
pub fn view_for(model: Box<dyn NeckModel>, bones: &[Bone]) -> Box<dyn ModelView> {
    match model.as_any().downcast_ref::<Chain>() {
        Some(c) => Box::new(super::chain::ChainState::new(
            c.name.clone(),
            c.model.clone(),
            bones,
        )),
        None => Box::new(GenericView::new(model)),
    }
}

/// The shell's side: which view is shown, and building one on first use.
impl super::NeckloadApp {
    /// Shows the model `name` of the registry; its view is built the
    /// first time.
    ///
    /// Returns: the error if no model has that name or it cannot be
    /// built; the app keeps the model it showed.
    pub fn set_model(&mut self, name: &str) -> Result<(), String> {
        if name == super::SNIJDERS1991 {
            self.shown = None;
        } else if let Some(i) = self.views.iter().position(|v| v.name() == name) {
            self.shown = Some(i);
        } else {
            let model = self.registry.build(name)?;
            self.views.push(view_for(model, &self.bones));
            self.shown = Some(self.views.len() - 1);
        }
        self.view.mark_dirty();
        Ok(())
    }

    /// Shows a chain model (HYOID 1.2 or a file of that kind) in place of
    /// the built-in one, under `name` (a file's: `file:NAME`).
    pub fn show_chain(&mut self, name: &str, model: crate::core::chain::model::ChainModel) {
        let view = Box::new(super::chain::ChainState::new(
            name.into(),
            model,
            &self.bones,
        ));
        self.views.retain(|v| v.name() != name);
        self.views.push(view);
        self.shown = Some(self.views.len() - 1);
        self.view.mark_dirty();
    }

    /// The name of the model shown (`snijders1991`, `hyoid12`, …).
    pub fn shown_name(&self) -> &str {
        self.shown_view().map_or(super::SNIJDERS1991, |v| v.name())
    }

    /// The view shown, unless it is the 1991 model's.
    pub fn shown_view(&self) -> Option<&dyn ModelView> {
        self.views.get(self.shown?).map(|v| &**v)
    }

    pub fn shown_view_mut(&mut self) -> Option<&mut (dyn ModelView + 'static)> {
        self.views.get_mut(self.shown?).map(|v| &mut **v)
    }

    /// The chain model's state when it is the model shown.
    pub fn active_chain(&self) -> Option<&super::chain::ChainState> {
        self.shown_view()?.as_any().downcast_ref()
    }

    /// The first chain model's state built, shown or not (for tests that
    /// switch away and back).
    pub fn chain_state(&self) -> Option<&super::chain::ChainState> {
        self.views.iter().find_map(|v| v.as_any().downcast_ref())
    }

    pub fn chain_state_mut(&mut self) -> Option<&mut super::chain::ChainState> {
        self.views
            .iter_mut()
            .find_map(|v| v.as_any_mut().downcast_mut())
    }
}
