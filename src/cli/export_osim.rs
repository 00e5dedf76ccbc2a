//! `neckload export-osim OUT.osim`: the 1991 model as an OpenSim 4 model
//! (docs/model.md §OpenSim export); `--paths paper` leaves out the wrap
//! surfaces.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::{io_error, Context};
use crate::core::models::Snijders1991;
use crate::core::report::osim::to_osim;

/// The arguments of `neckload export-osim`.
#[derive(Args, Debug)]
pub struct ExportOsimCommand {
    /// Where to write the OpenSim model (.osim).
    #[arg(value_name = "OUT.osim")]
    pub out: PathBuf,
}

impl ExportOsimCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        if !ctx.shown.as_any().is::<Snijders1991>() {
            return Err(format!(
                "export-osim writes the 1991 model (--model-name snijders1991, or a model file of its kind); {} came from OpenSim: its .osim is the source (../shared/models/hyoid-1.2/)",
                ctx.shown.name()
            ));
        }
        let name = ctx.shown.name().replace(':', "_");
        let text = to_osim(&ctx.model, &name, ctx.options.paths);
        std::fs::write(&self.out, text)
            .map_err(|e| format!("cannot write {}: {e}", self.out.display()))?;
        writeln!(
            out,
            "wrote {} ({} muscles, {} paths; open it in OpenSim 4)",
            self.out.display(),
            ctx.model.muscles.len(),
            ctx.options.paths.name()
        )
        .map_err(io_error)
    }
}
