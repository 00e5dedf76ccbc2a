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
}

impl SolveCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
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
