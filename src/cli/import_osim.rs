//! `neckload import-osim FILE`: regenerates a chain model file (e.g.
//! `assets/models/hyoid12.toml`) from an OpenSim model (docs/model.md
//! §HYOID). The same `.osim` gives the same bytes.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::Context;

/// The arguments of `neckload import-osim`.
#[derive(Args, Debug)]
pub struct ImportOsimCommand {
    /// The OpenSim model file (.osim).
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Where to write the model file.
    #[arg(
        long,
        value_name = "FILE",
        default_value = "assets/models/hyoid12.toml"
    )]
    pub out: PathBuf,
}

impl ImportOsimCommand {
    pub fn run(&self, _ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        run_import(self, out)
    }
}

#[cfg(feature = "app")]
fn run_import(cmd: &ImportOsimCommand, out: &mut dyn Write) -> Result<(), String> {
    use super::io_error;
    let (text, model) = crate::import::import_osim_model(&cmd.file).map_err(|e| e.to_string())?;
    let name = cmd.out.display().to_string();
    std::fs::write(&cmd.out, text.as_bytes()).map_err(|e| format!("cannot write {name}: {e}"))?;
    writeln!(
        out,
        "wrote {name}: {} bodies, {} independent coordinates, {} couplers, {} muscles, {} bushings ({} bytes)",
        model.bodies.len(),
        model.coordinates.len(),
        model.couplers.len(),
        model.muscles.len(),
        model.bushings.len(),
        text.len()
    )
    .map_err(io_error)
}

#[cfg(not(feature = "app"))]
fn run_import(_: &ImportOsimCommand, _: &mut dyn Write) -> Result<(), String> {
    Err("this neckload was built without the `app` feature, which the OpenSim importer needs: build with default features".into())
}
