//! `neckload simulate`: a chain model's forward dynamics under a scenario
//! or a pulse on T1 (docs/model.md §HYOID dynamics): CSV, a row per output
//! time, or JSON, a series per quantity (docs/json.md §Simulation).

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::{io_error, Context};
use crate::core::chain::excitation::parse_excitation_csv;
use crate::core::chain::motion_spec::{half_sine_pulse, MotionSpec};
use crate::core::chain::run::{run_motion, MotionRequest};
use crate::core::chain::simulate::{parse_pulse_csv, PulseSample};
use crate::core::report::motion::{motion_csv, motion_json, motion_summary};

/// The arguments of `neckload simulate`.
#[derive(Args, Debug)]
pub struct SimulateCommand {
    /// A named motion: rear8, rear6, rear4, frontal8, gz9, gz9-helmet,
    /// ejection (its pulse, duration and helmet; `--duration` still
    /// overrides).
    #[arg(long, value_name = "NAME", conflicts_with_all = ["half_sine", "pulse"])]
    pub scenario: Option<String>,
    /// T1's forward acceleration as a half-sine, PEAK_G,DURATION_S (a rear
    /// impact; a negative peak is a frontal one), e.g. 3.6,0.1 (Δv 8.1
    /// km/h). Without it, a scenario or a pulse file: gravity alone.
    #[arg(
        long,
        value_name = "PEAK_G,DURATION_S",
        allow_hyphen_values = true,
        conflicts_with = "pulse"
    )]
    pub half_sine: Option<String>,
    /// T1's acceleration from a CSV file: a header `t_s,forward_g` (or
    /// `t_s,forward_g,up_g`, or `t_s,forward_g,up_g,t1_extension_rad_s2`
    /// with T1's angular acceleration), then a line per sample (linear
    /// between samples, 0 outside; G on top of gravity's 1 G).
    #[arg(long, value_name = "FILE")]
    pub pulse: Option<PathBuf>,
    /// How the motion starts: `excited` (neutral, balanced by the statics,
    /// the muscles then held at the excitations that balance it: their
    /// force follows their length and speed, rigid tendons), `balanced`
    /// (the muscles holding the tensions that balance it) or `rest`
    /// (neutral, muscles off).
    #[arg(long, default_value = "excited", value_name = "excited|balanced|rest")]
    pub start: String,
    /// Every muscle held at this excitation (0…1) from neutral at rest, a
    /// Millard muscle with a rigid tendon and its activation dynamics
    /// (`--start` then does not apply; 0 is the muscles' minimum activation).
    #[arg(long, value_name = "U", conflicts_with = "start")]
    pub excitation: Option<f64>,
    /// Every muscle's excitation against time from a CSV: a header `t_s`
    /// and `all` (every muscle the same) or every muscle's name, then a
    /// line per sample (linear between them, held outside), from neutral at
    /// rest.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["start", "excitation"])]
    pub excitation_file: Option<PathBuf>,
    /// A helmet at the skull's centre of mass, kg (a scenario's own if
    /// left out).
    #[arg(long, value_name = "KG")]
    pub helmet_mass: Option<f64>,
    /// How long to simulate, s (a scenario's own, else 0.3).
    #[arg(long)]
    pub duration: Option<f64>,
    /// The output step, s.
    #[arg(long, default_value_t = 0.001)]
    pub dt_out: f64,
    /// Leave out the bushings' damping (the file's: 10 % of the stiffness).
    #[arg(long)]
    pub no_damping: bool,
    /// Leave out the range limits (on by default: a CoordinateLimitForce on
    /// every coordinate, docs/model.md §HYOID dynamics; HYOID's file has
    /// none, and OpenSim's comparison runs without).
    #[arg(long)]
    pub no_limits: bool,
    /// The range limits' stiffness beyond each end, N·m per degree (10 by
    /// default; docs/model.md §HYOID dynamics, "Range limits").
    #[arg(long, value_name = "NM_PER_DEG", conflicts_with = "no_limits")]
    pub limit_stiffness: Option<f64>,
    /// A head restraint, BACKSET_MM,HEIGHT_MM: the gap from the back of the
    /// head to the pad at neutral, and the pad's top above the head's
    /// centre of mass (below is negative), e.g. 40,50.
    #[arg(long, value_name = "BACKSET_MM,HEIGHT_MM", allow_hyphen_values = true)]
    pub restraint: Option<String>,
    /// Write JSON (a series per quantity) instead of CSV.
    #[arg(long)]
    pub json: bool,
    /// Write the CSV (or JSON) to this file instead of stdout, and a
    /// summary to stdout (`--out` is the same); a `.sto` file is an OpenSim
    /// storage file of every numeric column, a `.mot` the coordinates as an
    /// OpenSim motion (radians).
    #[arg(long, value_name = "FILE", visible_alias = "out")]
    pub csv: Option<PathBuf>,
}

/// A pulse file's samples (`--pulse FILE` of `simulate` and `inverse`).
///
/// Returns: them, or what is wrong at its `FILE:LINE`.
pub(super) fn read_pulse_file(p: &std::path::Path) -> Result<Vec<PulseSample>, String> {
    let text = std::fs::read_to_string(p)
        .map_err(|e| format!("cannot read the pulse file {}: {e}", p.display()))?;
    parse_pulse_csv(&text, &p.display().to_string())
}

/// `A,B` as two numbers (`--half-sine`, `--restraint`).
fn two_numbers(s: &str) -> Option<(f64, f64)> {
    let (a, b) = s.split_once(',')?;
    Some((a.trim().parse().ok()?, b.trim().parse().ok()?))
}

impl SimulateCommand {
    /// The samples of `--pulse FILE`, if given.
    fn pulse_samples(&self) -> Result<Option<Vec<PulseSample>>, String> {
        self.pulse.as_deref().map(read_pulse_file).transpose()
    }

    /// `--half-sine PEAK_G,DURATION_S` read.
    fn half_sine(&self) -> Result<Option<(f64, f64)>, String> {
        let Some(s) = &self.half_sine else {
            return Ok(None);
        };
        let bad = || {
            format!("--half-sine '{s}': write PEAK_G,DURATION_S, e.g. 3.6,0.1 (a peak within ±30 G, a duration from 1 ms to 1 s)")
        };
        let (peak_g, duration_s) = two_numbers(s).ok_or_else(bad)?;
        half_sine_pulse(peak_g, duration_s).map_err(|_| bad())?;
        Ok(Some((peak_g, duration_s)))
    }

    /// `--restraint BACKSET_MM,HEIGHT_MM` read.
    fn restraint(&self) -> Result<Option<(f64, f64)>, String> {
        let Some(text) = &self.restraint else {
            return Ok(None);
        };
        let bad = || {
            format!("--restraint '{text}': write BACKSET_MM,HEIGHT_MM, e.g. 40,50 (the pad 40 mm behind the head, its top 50 mm above the head's centre of mass)")
        };
        two_numbers(text).map(Some).ok_or_else(bad)
    }

    /// The request the arguments make (checked by the core's
    /// [`MotionSpec`]).
    fn request(&self) -> Result<MotionRequest, String> {
        MotionSpec {
            scenario: self.scenario.clone(),
            half_sine: self.half_sine()?,
            pulse: self.pulse_samples()?,
            start: Some(self.start.clone()),
            excitation: self.excitation,
            helmet_kg: self.helmet_mass,
            duration_s: self.duration,
            dt_out_s: self.dt_out,
            damping: !self.no_damping,
            limits: !self.no_limits,
            limit_stiffness_nm_per_deg: self.limit_stiffness,
            restraint_mm: self.restraint()?,
        }
        .request()
    }

    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        let Some(model) = ctx.chain() else {
            return Err("simulate takes a chain model, for now: --model-name hyoid12".into());
        };
        let mut request = self.request()?;
        if let Some(p) = &self.excitation_file {
            let text = std::fs::read_to_string(p)
                .map_err(|e| format!("cannot read the excitation file {}: {e}", p.display()))?;
            request.excitation_series = Some(parse_excitation_csv(
                &text,
                &p.display().to_string(),
                model,
            )?);
        }
        let run = run_motion(model, request)?;
        let text = if self.json {
            motion_json(model, &run) + "\n"
        } else {
            motion_csv(model, &run)
        };
        match &self.csv {
            Some(path) => {
                let text = match self.json {
                    true => text,
                    false => {
                        let title = format!("neckload simulate ({})", model.name);
                        let names: Vec<String> =
                            model.coordinates.iter().map(|c| c.name.clone()).collect();
                        super::output::table_for(path, &title, &text, "t_s", &names)?
                    }
                };
                std::fs::write(path, text)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                writeln!(out, "wrote {}", path.display()).map_err(io_error)?;
                write!(out, "{}", motion_summary(&run)).map_err(io_error)
            }
            None => write!(out, "{text}").map_err(io_error),
        }
    }
}
