//! `neckload inverse`: a chain model's inverse dynamics over a motion —
//! the generalised forces the muscles must supply and the muscle forces by
//! static optimisation with the inertia in the balance (docs/model.md
//! §HYOID dynamics, "Inverse dynamics"), as CSV or an OpenSim `.sto`.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::{io_error, Context};
use crate::core::chain::inverse::{inverse_dynamics, parse_motion};
use crate::core::chain::run::MotionRequest;
use crate::core::chain::scenario::scenario;
use crate::core::chain::simulate::{Pulse, Simulation};
use crate::core::chain::statics::ChainOptions;
use crate::core::report::inverse::{inverse_csv, inverse_sto};

/// The arguments of `neckload inverse`.
#[derive(Args, Debug)]
pub struct InverseCommand {
    /// The motion: a CSV with `t_s` and `{coordinate}_deg` columns (as
    /// `neckload simulate` writes) or an OpenSim `.mot`.
    #[arg(value_name = "MOTION")]
    pub motion: PathBuf,
    /// The scenario the motion was made under (its pulse on T1, its helmet
    /// and the range limits); without it, gravity alone and no limits.
    #[arg(long, value_name = "NAME")]
    pub scenario: Option<String>,
    /// The pulse file the motion was made under (as `simulate --pulse`:
    /// T1's acceleration, and its turning if the file has it), in place of
    /// a scenario's pulse.
    #[arg(long, value_name = "FILE", conflicts_with = "scenario")]
    pub pulse: Option<PathBuf>,
    /// Leave out the bushings' damping.
    #[arg(long)]
    pub no_damping: bool,
    /// Leave out the scenario's range limits (as `simulate --no-limits`).
    #[arg(long)]
    pub no_limits: bool,
    /// Write to this file (`.sto`: an OpenSim storage file; else CSV)
    /// instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

impl InverseCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        let Some(model) = ctx.chain() else {
            return Err("inverse takes a chain model, for now: --model-name hyoid12".into());
        };
        let text = std::fs::read_to_string(&self.motion)
            .map_err(|e| format!("cannot read the motion {}: {e}", self.motion.display()))?;
        let motion = parse_motion(&text, &self.motion.display().to_string(), model)?;
        let request = match &self.scenario {
            Some(name) => Some(MotionRequest::of(scenario(name)?)),
            None => None,
        };
        let samples = self
            .pulse
            .as_deref()
            .map(super::simulate::read_pulse_file)
            .transpose()?;
        let pulse = match &samples {
            Some(s) => Pulse::Table(s),
            None => request.as_ref().map_or(Pulse::None, |r| r.pulse.pulse()),
        };
        let sim = Simulation {
            loads: request.as_ref().map(|r| r.loads(model)).unwrap_or_default(),
            pulse,
            bushing_damping: !self.no_damping,
            limits: request
                .as_ref()
                .and_then(|r| r.limits)
                .filter(|_| !self.no_limits),
            ..Simulation::passive(model, Pulse::None)
        };
        let rows = inverse_dynamics(&sim, &motion, &ChainOptions::default());
        let sto = self
            .out
            .as_ref()
            .is_some_and(|p| p.extension().is_some_and(|e| e == "sto" || e == "mot"));
        let text = if sto {
            inverse_sto(model, &rows)
        } else {
            inverse_csv(model, &rows)
        };
        match &self.out {
            Some(path) => {
                std::fs::write(path, text)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                let beyond = rows.iter().filter(|r| r.solution.is_err()).count();
                writeln!(
                    out,
                    "wrote {} times to {} ({beyond} beyond the model's strength)",
                    rows.len(),
                    path.display()
                )
                .map_err(io_error)
            }
            None => write!(out, "{text}").map_err(io_error),
        }
    }
}
