//! Animation: one angle (β, α, γ) or +Gz swept back and forth over its
//! range in a loop, the body, the bars and the plot marker moving
//! together; pause, speed, and `#play=beta` in a link.

use super::NeckloadApp;
use crate::core::Angle;

/// What an animation sweeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Played {
    Angle(Angle),
    Gz,
}

impl Played {
    pub const ALL: [Played; 4] = [
        Played::Angle(Angle::Beta),
        Played::Angle(Angle::Alpha),
        Played::Angle(Angle::Gamma),
        Played::Gz,
    ];

    /// The name in links (`play=beta`) and on its button.
    pub fn name(self) -> &'static str {
        match self {
            Played::Angle(a) => a.name(),
            Played::Gz => "gz",
        }
    }

    pub fn parse(s: &str) -> Option<Played> {
        Played::ALL.into_iter().find(|p| p.name() == s)
    }
}

/// An animation in progress.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Play {
    pub what: Played,
    pub paused: bool,
    /// Degrees (or G) per second.
    pub speed: f64,
    /// +1 or −1.
    direction: f64,
}

impl Play {
    pub fn new(what: Played) -> Play {
        Play {
            what,
            paused: false,
            speed: if what == Played::Gz { 2.0 } else { 20.0 },
            direction: 1.0,
        }
    }
}

impl NeckloadApp {
    /// The range an animation sweeps.
    fn play_range(&self, what: Played) -> (f64, f64) {
        match what {
            Played::Angle(a) => {
                let r = self.model.range(a);
                (r.min_deg, r.max_deg)
            }
            Played::Gz => (1.0, 9.0),
        }
    }

    /// Starts (or restarts) sweeping `what`.
    pub fn start_play(&mut self, what: Played) {
        self.play = Some(Play::new(what));
    }

    /// While paused: moves what is animated one step (1°, or 0.25 G) up
    /// (`sign` > 0) or down, within its range.
    pub fn play_step(&mut self, sign: f64) {
        let Some(p) = self.play else {
            return;
        };
        let (lo, hi) = self.play_range(p.what);
        let (v, step) = match p.what {
            Played::Angle(a) => (&mut self.inputs.angles_deg[a.index()], 1.0),
            Played::Gz => (&mut self.inputs.g[2], 0.25),
        };
        *v = (*v + sign.signum() * step).clamp(lo, hi);
        if p.what == Played::Gz {
            self.pilot.gz = *v;
        }
    }

    /// Advances the animation by `dt_s` seconds, turning at the range's
    /// ends; asks for the next frame while it plays.
    pub(in crate::app) fn play_tick(&mut self, ctx: &egui::Context) {
        let Some(mut p) = self.play else {
            return;
        };
        if p.paused {
            return;
        }
        let dt = f64::from(ctx.input(|i| i.stable_dt)).min(0.1);
        let (lo, hi) = self.play_range(p.what);
        let v = match p.what {
            Played::Angle(a) => &mut self.inputs.angles_deg[a.index()],
            Played::Gz => &mut self.inputs.g[2],
        };
        let mut next = *v + p.direction * p.speed * dt;
        if next > hi {
            next = hi - (next - hi);
            p.direction = -1.0;
        } else if next < lo {
            next = lo + (lo - next);
            p.direction = 1.0;
        }
        *v = next.clamp(lo, hi);
        if p.what == Played::Gz {
            self.pilot.gz = *v;
        }
        self.play = Some(p);
        ctx.request_repaint();
    }

    /// The animation's controls: a button per angle and for +Gz, pause,
    /// stop and the speed.
    pub(in crate::app) fn play_controls(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label(egui::RichText::new("Animate").strong())
                .on_hover_text(
                    "sweep an angle (or +Gz) back and forth over its range; Space pauses",
                );
            for what in Played::ALL {
                let on = self.play.is_some_and(|p| p.what == what);
                let label = match what {
                    Played::Angle(a) => a.symbol().to_string(),
                    Played::Gz => "+Gz".into(),
                };
                if ui.selectable_label(on, label).clicked() {
                    if on {
                        self.play = None;
                    } else {
                        self.start_play(what);
                    }
                }
            }
            let mut step = 0.0;
            if let Some(p) = self.play.as_mut() {
                let text = if p.paused { "resume" } else { "pause" };
                if ui.button(text).clicked() {
                    p.paused = !p.paused;
                }
                if p.paused {
                    for (label, sign) in [("step −", -1.0), ("step +", 1.0)] {
                        if ui
                            .button(label)
                            .on_hover_text("paused: one step (1°, or 0.25 G)")
                            .clicked()
                        {
                            step = sign;
                        }
                    }
                }
                let unit = if p.what == Played::Gz {
                    " G/s"
                } else {
                    " °/s"
                };
                ui.add(
                    egui::DragValue::new(&mut p.speed)
                        .range(0.5..=90.0)
                        .speed(0.5)
                        .suffix(unit),
                )
                .on_hover_text("speed");
            }
            if step != 0.0 {
                self.play_step(step);
            }
        });
        if ui.input(|i| i.key_pressed(egui::Key::Space))
            && ui.ctx().memory(|m| m.focused().is_none())
        {
            if let Some(p) = self.play.as_mut() {
                p.paused = !p.paused;
            }
        }
    }
}
