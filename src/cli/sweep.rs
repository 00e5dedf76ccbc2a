//! `neckload sweep`: one angle stepped over an interval, one CSV row per pose.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::args::{LoadArgs, PoseArgs};
use super::{io_error, Context};
use crate::core::chain::criterion::ChainCriterion;
use crate::core::chain::kinematics::ChainKinematics;
use crate::core::chain::model::ChainModel;
use crate::core::chain::pose::HeadAngles;
use crate::core::chain::reactions::joint_reactions;
use crate::core::chain::statics::solve_chain_with;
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
            let text = chain_sweep(chain, ctx.chain_criterion, self)?;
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

/// `neckload sweep` for a chain model (here, so that `chain.rs` needs
/// nothing of this command): one head angle stepped (split over
/// the coordinates as `solve` splits it), one CSV row per pose.
fn chain_sweep(
    model: &ChainModel,
    criterion: ChainCriterion,
    cmd: &SweepCommand,
) -> Result<String, String> {
    use crate::core::report::chain::{chain_csv_header, chain_csv_row, csv_joint_names};
    let loads = super::chain::chain_loads(model, &cmd.loads)?;
    let split = HeadAngles::new(model).ok_or("the model has no body named skull")?;
    let ai = crate::core::Angle::ALL
        .iter()
        .position(|a| *a == cmd.angle)
        .unwrap_or(0);
    let (lo, hi) = split.ranges_deg[ai];
    let spec = SweepSpec {
        angle: cmd.angle,
        from_deg: cmd.from.unwrap_or(lo),
        to_deg: cmd.to.unwrap_or(hi),
        step_deg: cmd.step,
    };
    let values = spec.values_deg().map_err(|e| e.to_string())?;
    let joints = csv_joint_names(model);
    let mut text = chain_csv_header(model, &joints);
    for v in &values {
        let mut angles = [cmd.pose.beta, cmd.pose.alpha, cmd.pose.gamma];
        angles[ai] = *v;
        let q = split
            .coordinates(angles[0], angles[1], angles[2])
            .map_err(|e| e.to_string())?;
        let kin = ChainKinematics::new(model, &q).map_err(|e| e.to_string())?;
        match solve_chain_with(model, kin, &loads, criterion) {
            Ok(s) => {
                let r = joint_reactions(model, &s, &loads);
                text += &chain_csv_row(model, angles, &q, Some((&s, &r)), joints.len());
            }
            Err(_) => {
                text += &chain_csv_row(model, angles, &q, None, joints.len());
            }
        }
    }
    Ok(text)
}
