//! `neckload solve`: one pose, every muscle and joint force (text or JSON).

use std::io::Write;

use clap::Args;

use super::args::{LoadArgs, PoseArgs};
use super::{io_error, Context};
use crate::core::report;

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
        if let Some(chain) = &ctx.chain {
            return super::chain::solve(
                chain,
                ctx.chain_criterion,
                &self.pose,
                &self.loads,
                &self.coordinates,
                self.json,
                out,
            );
        }
        if !self.coordinates.is_empty() {
            return Err("--coordinate sets a chain model's coordinate: use it with --model-name hyoid12 (the 1991 model takes --beta, --alpha and --gamma)".into());
        }
        let model = &ctx.model;
        let sol = ctx.solve(&self.pose, &self.loads)?;
        if self.json {
            let doc = report::to_json(model, &sol);
            let text = serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?;
            writeln!(out, "{text}").map_err(io_error)
        } else {
            write!(out, "{}", report::to_text(model, &sol)).map_err(io_error)
        }
    }
}
