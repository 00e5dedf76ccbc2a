//! `neckload sweep`: one angle stepped over an interval, one CSV row per pose.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::args::{LoadArgs, PoseArgs};
use super::{io_error, Context};
use crate::core::sweep::{self, SweepSpec};
use crate::core::Angle;

/// The arguments of `neckload sweep`.
#[derive(Args, Debug)]
pub struct SweepCommand {
    /// The angle to step.
    #[arg(long, value_enum, default_value = "beta")]
    pub angle: Angle,
    /// First value, degrees (default: the start of the angle's range).
    #[arg(long, allow_negative_numbers = true)]
    pub from: Option<f64>,
    /// Last value, degrees (default: the end of the angle's range).
    #[arg(long, allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// Step, degrees.
    #[arg(long, default_value_t = 0.5)]
    pub step: f64,
    /// The angles held fixed (the swept one is ignored).
    #[command(flatten)]
    pub pose: PoseArgs,
    #[command(flatten)]
    pub loads: LoadArgs,
    /// Write the CSV to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

impl SweepCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        if let Some(chain) = &ctx.chain {
            let text = super::chain::sweep(chain, ctx.chain_criterion, self)?;
            let rows = text.lines().count().saturating_sub(1);
            let beyond = text
                .lines()
                .filter(|l| l.contains(",beyond-strength,"))
                .count();
            return match &self.csv {
                Some(path) => {
                    std::fs::write(path, text)
                        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                    writeln!(
                        out,
                        "wrote {rows} poses ({beyond} beyond the model's strength) to {}",
                        path.display()
                    )
                    .map_err(io_error)
                }
                None => write!(out, "{text}").map_err(io_error),
            };
        }
        let model = &ctx.model;
        let r = model.range(self.angle);
        let spec = SweepSpec {
            angle: self.angle,
            from_deg: self.from.unwrap_or(r.min_deg),
            to_deg: self.to.unwrap_or(r.max_deg),
            step_deg: self.step,
        };
        let loads = self.loads.loads(model)?;
        let sols = sweep::run(model, &ctx.options, self.pose.pose(), loads, spec)
            .map_err(|e| e.to_string())?;
        let text = crate::core::report::csv::sweep_csv(model, &sols);
        match &self.csv {
            Some(path) => {
                std::fs::write(path, text)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                let infeasible = sols.iter().filter(|s| !s.is_ok()).count();
                writeln!(
                    out,
                    "wrote {} poses ({} infeasible) to {}",
                    sols.len(),
                    infeasible,
                    path.display()
                )
                .map_err(io_error)
            }
            None => write!(out, "{text}").map_err(io_error),
        }
    }
}
