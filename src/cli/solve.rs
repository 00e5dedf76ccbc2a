//! `neckload solve`: one pose, every muscle and joint force (text or JSON).

use std::io::Write;

use clap::Args;

use super::args::{LoadArgs, PoseArgs};
use super::{io_error, Context};

/// The arguments of `neckload solve`.
#[derive(Args, Debug)]
pub struct SolveCommand {
    #[command(flatten)]
    pub pose: PoseArgs,
    #[command(flatten)]
    pub loads: LoadArgs,
    /// Print the solution as JSON (schema in docs/json.md).
    #[arg(long)]
    pub json: bool,
    /// For a chain model (--model-name hyoid12): set one of its own
    /// coordinates, in degrees, after β, α and γ are split over them; e.g.
    /// --coordinate pitch1=10. May be repeated.
    #[arg(
        long = "coordinate",
        value_name = "NAME=DEG",
        allow_hyphen_values = true
    )]
    pub coordinates: Vec<String>,
}

impl SolveCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        let request = ctx.request(&self.pose, &self.loads, &self.coordinates)?;
        let solution = ctx.shown.solve(&request)?;
        if self.json {
            writeln!(out, "{}", solution.json()?).map_err(io_error)
        } else {
            write!(out, "{}", solution.text()).map_err(io_error)
        }
    }
}
