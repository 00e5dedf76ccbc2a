//! The command line: `neckload solve | sweep | table1 | render | sensitivity | strength | bench | simulate | inverse | import-bones | import-osim`,
//! one file per command (each a `struct …Command` with `run`), the shared
//! arguments in `args.rs`.
//!
//! Errors are printed once, here, to stderr with exit code 2.

mod args;
pub mod bench;
mod chain;
mod export_osim;
mod import_bones;
mod import_osim;
mod inverse;
mod output;
mod render;
mod sensitivity;
mod simulate;
mod solve;
mod strength;
mod sweep;
mod table1;

use std::ffi::OsString;
use std::io::Write;
use std::path::PathBuf;

use clap::{Parser, Subcommand};

pub use args::{LoadArgs, PoseArgs};
pub use bench::BenchCommand;
pub use export_osim::ExportOsimCommand;
pub use import_bones::ImportBonesCommand;
pub use import_osim::ImportOsimCommand;
pub use inverse::InverseCommand;
pub use render::RenderCommand;
pub use sensitivity::SensitivityCommand;
pub use simulate::SimulateCommand;
pub use solve::SolveCommand;
pub use strength::StrengthCommand;
pub use sweep::SweepCommand;
pub use table1::Table1Command;

use crate::core::model::ModelDraft;
use crate::core::models::{
    snijders_options, NeckModel, Registry, Request, RequestOptions, Snijders1991,
};
use crate::core::wrap::path::PathCache;
use crate::core::wrap::PathMode;
use crate::core::{Criterion, Model, Solution, SolveOptions};

/// Exit code for bad input (a wrong angle, a broken model file).
pub const EXIT_BAD_INPUT: i32 = 2;

#[derive(Parser, Debug)]
#[command(
    name = "neckload",
    version,
    about = "The forces in the human neck: the static cervical spine model of Snijders et al. (1991).",
    long_about = "The forces in the human neck: the static cervical spine model of Snijders et al. (1991).\n\nAngles in degrees: β flexion (+) / extension (−), α lateral flexion (+ left), γ axial rotation (+ left). Forces in newtons, lengths in millimetres."
)]
pub struct Cli {
    /// Use this model file instead of the built-in one (TOML, see assets/models/).
    #[arg(long, global = true, value_name = "PATH")]
    pub model: Option<PathBuf>,
    /// A built-in model by name: snijders1991 (the paper's, the default) or
    /// hyoid12 (HYOID 1.2, Mortensen et al. 2018: 72 muscles; solve, sweep,
    /// strength and bench take it). A file given with --model that says
    /// `kind = "chain"` is read as such a model.
    #[arg(long, global = true, value_name = "NAME")]
    pub model_name: Option<String>,
    /// Lines of action: straight as in the paper, or wrapped over the model's
    /// wrap surfaces (default: the model file's `paths`, wrapped for the
    /// built-in model).
    #[arg(long, global = true, value_enum)]
    pub paths: Option<PathMode>,
    /// How each body's load is shared among its muscles (default: the model
    /// file's `criterion`, paper for the built-in model): paper (every
    /// 3-subset, tension only, smallest joint reaction), min-joint-force,
    /// min-stress2 (smallest Σ (F/PCSA)², as OpenSim) or min-max-activation
    /// (smallest largest F/capacity, as AnyBody).
    #[arg(long, global = true, value_enum)]
    pub criterion: Option<Criterion>,
    /// The muscle's force–length curve of the capacities: thelen (002 eq.
    /// 3.1, optimal at the neutral length; the default) or 003 (003 Table
    /// B2: optimal at 1.05 × the neutral length, plus the passive force).
    #[arg(long, global = true, value_enum)]
    pub muscle_curve: Option<crate::core::options::ForceLength>,
    /// Keep every muscle between 0 and its capacity, whatever the criterion;
    /// a pose that needs more is "beyond the model's muscles" instead of a
    /// solution (docs/model.md §Validity).
    #[arg(long, global = true)]
    pub bounded: bool,
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Solve one pose and print every muscle and joint force.
    Solve(SolveCommand),
    /// Step one angle over an interval and write one CSV row per pose.
    Sweep(SweepCommand),
    /// Compare FK and FR with the paper's Table 1.
    Table1(Table1Command),
    /// Render the 3D view of a pose to a PNG file, without a window.
    Render(RenderCommand),
    /// The paper's §4 sensitivity analysis: every parameter (point
    /// coordinates, φ₀, head weight) ±10 % alone at neutral and Table 1's
    /// extreme poses, then all at once at random within ±10 %.
    Sensitivity(SensitivityCommand),
    /// Neck strength as a dynamometer measures it: the largest moment (or
    /// pad force) the muscles can exert on the head in each direction, with
    /// every joint in balance, against measured values.
    Strength(StrengthCommand),
    /// Time one pose and a 1341-pose β sweep (build with --release).
    Bench(BenchCommand),
    /// A chain model's motion under a scenario or a pulse on T1 (a rear or
    /// frontal impact, a G onset, an ejection): one CSV row per output time,
    /// or JSON (docs/model.md §HYOID dynamics).
    Simulate(SimulateCommand),
    /// A chain model's inverse dynamics over a motion: the generalised
    /// forces the muscles must supply and the muscle forces by static
    /// optimisation with the inertia (CSV or an OpenSim .sto).
    Inverse(InverseCommand),
    /// Regenerate assets/bones/ from the HYOID 1.2 meshes (docs/model.md §Bones).
    ImportBones(ImportBonesCommand),
    /// Regenerate a chain model file (assets/models/hyoid12.toml) from an
    /// OpenSim model (docs/model.md §HYOID).
    ImportOsim(ImportOsimCommand),
    /// Write the 1991 model as an OpenSim 4 model (.osim): its bodies, its
    /// coupling laws as coordinate coupler constraints, its wrap surfaces
    /// and muscles (docs/model.md §OpenSim export).
    ExportOsim(ExportOsimCommand),
}

/// What every command gets: the model the command line names (through the
/// registry), the 1991 model for the commands only it takes, the solve
/// options the global flags chose, and where the model came from.
pub struct Context {
    /// The model `--model-name` or `--model` names (the 1991 model where
    /// neither is given).
    pub shown: Box<dyn NeckModel>,
    /// The 1991 model: the shown one, or the built-in one when another is
    /// shown (for the commands that take only it).
    pub model: Model,
    pub options: SolveOptions,
    /// The global flags as a request's options (what `--criterion`,
    /// `--paths`, `--muscle-curve` and `--bounded` set).
    pub request_options: RequestOptions,
    pub model_path: Option<PathBuf>,
}

impl Context {
    /// Solves the pose and loads of the command line with the global
    /// options; the error is the message for the user.
    pub fn solve(&self, pose: &PoseArgs, loads: &LoadArgs) -> Result<Solution, String> {
        let loads = loads.loads(&self.model)?;
        Solution::solve_with(
            &self.model,
            pose.pose(),
            loads,
            &self.options,
            &mut PathCache::default(),
        )
        .map_err(|e| e.to_string())
    }

    /// The shown model, if it is a chain (HYOID).
    pub fn chain(&self) -> Option<&crate::core::chain::model::ChainModel> {
        self.shown
            .as_any()
            .downcast_ref::<crate::core::models::Chain>()
            .map(|c| &c.model)
    }

    /// The request of a command: its pose, loads and coordinates with the
    /// global options.
    pub fn request(
        &self,
        pose: &PoseArgs,
        loads: &LoadArgs,
        coordinates: &[String],
    ) -> Result<Request, String> {
        loads.request(&self.request_options, pose, coordinates)
    }

    /// The model file named on the command line, or the built-in one,
    /// read but not built (for the sensitivity study's variants).
    pub fn draft(&self) -> Result<ModelDraft, String> {
        match &self.model_path {
            Some(p) => {
                let text = std::fs::read_to_string(p)
                    .map_err(|e| format!("cannot read the model file {}: {e}", p.display()))?;
                ModelDraft::parse(&text, &p.display().to_string()).map_err(|e| e.to_string())
            }
            None => ModelDraft::builtin().map_err(|e| e.to_string()),
        }
    }
}

/// The error of a failed write to the output.
pub(crate) fn io_error(e: std::io::Error) -> String {
    format!("cannot write the output: {e}")
}

/// Runs the command line with `args` (the first is the program name),
/// writing results to `out` and messages to `err`. Returns the exit code.
pub fn run(
    args: impl IntoIterator<Item = OsString>,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> i32 {
    run_with(&Registry::builtin(), args, out, err)
}

/// [`run`] with the models of `registry` (`--model-name` lists and takes
/// what it holds; a `--model` file is read by its `kind`).
pub fn run_with(
    registry: &Registry,
    args: impl IntoIterator<Item = OsString>,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> i32 {
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let code = e.exit_code();
            if code == 0 {
                let _ = write!(out, "{}", e.render());
            } else {
                let _ = write!(err, "{}", e.render());
            }
            return if code == 0 { 0 } else { EXIT_BAD_INPUT };
        }
    };
    match execute(registry, &cli, out) {
        Ok(()) => 0,
        Err(msg) => {
            let _ = writeln!(err, "neckload: {msg}");
            EXIT_BAD_INPUT
        }
    }
}

/// The model the command line names: `--model FILE` read by its kind,
/// `--model-name NAME` from the registry, else the 1991 model.
fn shown_model(registry: &Registry, cli: &Cli) -> Result<Box<dyn NeckModel>, String> {
    match (cli.model.as_deref(), cli.model_name.as_deref()) {
        (Some(_), Some(_)) => Err("give --model FILE or --model-name NAME, not both".into()),
        (None, name) => registry.build(name.unwrap_or("snijders1991")),
        (Some(p), None) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| format!("cannot read the model file {}: {e}", p.display()))?;
            registry.load(&text, &p.display().to_string()).map_err(|e| {
                format!(
                    "{e}\n  (fix the model file, or leave out --model to use the built-in model)"
                )
            })
        }
    }
}

fn execute(registry: &Registry, cli: &Cli, out: &mut dyn Write) -> Result<(), String> {
    let shown = shown_model(registry, cli)?;
    let request_options = RequestOptions {
        criterion: cli.criterion,
        paths: cli.paths,
        muscle_curve: cli.muscle_curve,
        bounded: cli.bounded,
        ..RequestOptions::default()
    };
    let model = match shown.as_any().downcast_ref::<Snijders1991>() {
        Some(s) => s.model.clone(),
        None => Model::builtin().map_err(|e| e.to_string())?,
    };
    let options = snijders_options(&model, &request_options)?;
    let is_chain = shown.as_any().is::<crate::core::models::Chain>();
    if is_chain {
        // A criterion HYOID does not take is refused before any command.
        crate::core::models::chain_criterion(cli.criterion)?;
    }
    if !shown.as_any().is::<Snijders1991>() {
        chain::check_flags(cli, shown.name(), is_chain)?;
    }
    let ctx = Context {
        shown,
        model,
        options,
        request_options,
        model_path: cli.model.clone(),
    };
    match &cli.command {
        None => {
            let _ = writeln!(
                out,
                "neckload: give a command, e.g. `neckload solve --beta 30` or `neckload table1`; `neckload --help` lists them."
            );
            Ok(())
        }
        Some(Command::Solve(cmd)) => cmd.run(&ctx, out),
        Some(Command::Sweep(cmd)) => cmd.run(&ctx, out),
        Some(Command::Table1(cmd)) => cmd.run(&ctx, out),
        Some(Command::Render(cmd)) => cmd.run(&ctx, out),
        Some(Command::Sensitivity(cmd)) => cmd.run(&ctx, out),
        Some(Command::Strength(cmd)) => cmd.run(&ctx, out),
        Some(Command::Bench(cmd)) => cmd.run(&ctx, out),
        Some(Command::Simulate(cmd)) => cmd.run(&ctx, out),
        Some(Command::Inverse(cmd)) => cmd.run(&ctx, out),
        Some(Command::ImportBones(cmd)) => cmd.run(&ctx, out),
        Some(Command::ImportOsim(cmd)) => cmd.run(&ctx, out),
        Some(Command::ExportOsim(cmd)) => cmd.run(&ctx, out),
    }
}
