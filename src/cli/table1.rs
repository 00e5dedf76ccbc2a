//! `neckload table1`: FK and FR against the paper's Table 1, straight and wrapped.

use std::io::Write;

use clap::Args;

use super::{io_error, Context};
use crate::core::report::markdown;
use crate::core::table1;
use crate::core::wrap::PathMode;

/// The arguments of `neckload table1`.
#[derive(Args, Debug)]
pub struct Table1Command {}

impl Table1Command {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        let model = &ctx.model;
        let rows = table1::compare(model, &ctx.options.with_paths(PathMode::Paper))
            .map_err(|e| e.to_string())?;
        writeln!(
            out,
            "Table 1 of Snijders et al. (1991) against neckload ({}), straight lines of action as in the paper:\n",
            model.name
        )
        .map_err(io_error)?;
        write!(out, "{}", markdown::table1(&rows)).map_err(io_error)?;
        if !model.surfaces.is_empty() {
            let wrapped = table1::compare(model, &ctx.options.with_paths(PathMode::Wrapped))
                .map_err(|e| e.to_string())?;
            writeln!(
                out,
                "\nThe same poses with muscles wrapped over the model's {} wrap surfaces:\n",
                model.surfaces.len()
            )
            .map_err(io_error)?;
            write!(out, "{}", markdown::table1_paths(&rows, &wrapped)).map_err(io_error)?;
        }
        Ok(())
    }
}
