//! `neckload bench`: timings of the solver (build with --release).

use std::io::Write;

use clap::Args;

use super::{io_error, Context};

/// The arguments of `neckload bench`.
#[derive(Args, Debug)]
pub struct BenchCommand {
    /// Timed repeats of each measurement.
    #[arg(long, default_value_t = 21)]
    pub repeats: usize,
}

impl BenchCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        if cfg!(debug_assertions) {
            writeln!(
                out,
                "note: this is a debug build; time with `cargo run --release -- bench`"
            )
            .map_err(io_error)?;
        }
        if let Some(chain) = &ctx.chain {
            let r = crate::bench_chain::run(chain, self.repeats)?;
            return writeln!(out, "{}", r.summary()).map_err(io_error);
        }
        let r =
            crate::bench::run(&ctx.model, &ctx.options, self.repeats).map_err(|e| e.to_string())?;
        writeln!(out, "{}", r.summary()).map_err(io_error)
    }
}
