//! `neckload sweep`: one angle stepped over an interval, one CSV row per pose.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::args::{LoadArgs, PoseArgs};
use super::{io_error, Context};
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
    /// Write the CSV to this file instead of stdout (`.sto`: an OpenSim
    /// storage file, its `time` the swept angle in degrees; `.mot`: the
    /// three head angles as a motion).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

impl SweepCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        let request = ctx.request(&self.pose, &self.loads, &[])?;
        let table = ctx
            .shown
            .sweep(&request, self.angle, (self.from, self.to), self.step)?;
        match &self.csv {
            Some(path) => {
                let title = format!(
                    "neckload sweep of {} ({}; time is {} in degrees)",
                    self.angle.name(),
                    ctx.shown.name(),
                    self.angle.name()
                );
                let angles = Angle::ALL.map(|a| a.name().to_string());
                let time = format!("{}_deg", self.angle.name());
                let text = super::output::table_for(path, &title, &table.csv, &time, &angles)?;
                std::fs::write(path, text)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                writeln!(
                    out,
                    "wrote {} poses ({} {}) to {}",
                    table.poses,
                    table.failed,
                    table.failed_means,
                    path.display()
                )
                .map_err(io_error)
            }
            None => write!(out, "{}", table.csv).map_err(io_error),
        }
    }
}
