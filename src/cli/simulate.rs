//! `neckload simulate`: a chain model's forward dynamics under a pulse on
//! T1 (docs/model.md §HYOID dynamics), one CSV row per output time.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::{io_error, Context};
use crate::core::chain::simulate::{parse_pulse_csv, simulate, Pulse, Simulation};
use crate::core::report::motion::{leaves_range, trajectory_csv};

/// The arguments of `neckload simulate`.
#[derive(Args, Debug)]
pub struct SimulateCommand {
    /// T1's forward acceleration as a half-sine, PEAK_G,DURATION_S (a rear
    /// impact; a negative peak is a frontal one), e.g. 3.6,0.1 (Δv 8.1
    /// km/h). Without it: gravity alone.
    #[arg(
        long,
        value_name = "PEAK_G,DURATION_S",
        allow_hyphen_values = true,
        conflicts_with = "pulse"
    )]
    pub half_sine: Option<String>,
    /// T1's forward acceleration from a CSV file: a header `t_s,forward_g`,
    /// then TIME_S,FORWARD_G per line (linear between samples, 0 outside).
    #[arg(long, value_name = "FILE")]
    pub pulse: Option<PathBuf>,
    /// How long to simulate, s.
    #[arg(long, default_value_t = 0.3)]
    pub duration: f64,
    /// The output step, s.
    #[arg(long, default_value_t = 0.001)]
    pub dt_out: f64,
    /// Leave out the bushings' damping (the file's: 10 % of the stiffness).
    #[arg(long)]
    pub no_damping: bool,
    /// Write the CSV to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

impl SimulateCommand {
    /// The samples of `--pulse FILE`, if given.
    fn pulse_samples(&self) -> Result<Option<Vec<(f64, f64)>>, String> {
        let Some(p) = &self.pulse else {
            return Ok(None);
        };
        let text = std::fs::read_to_string(p)
            .map_err(|e| format!("cannot read the pulse file {}: {e}", p.display()))?;
        parse_pulse_csv(&text, &p.display().to_string()).map(Some)
    }

    fn pulse<'a>(&self, samples: Option<&'a [(f64, f64)]>) -> Result<Pulse<'a>, String> {
        if let Some(samples) = samples {
            return Ok(Pulse::Table(samples));
        }
        let Some(s) = &self.half_sine else {
            return Ok(Pulse::None);
        };
        let bad = || {
            format!("--half-sine '{s}': write PEAK_G,DURATION_S, e.g. 3.6,0.1 (a peak within ±30 G, a duration from 1 ms to 1 s)")
        };
        let (p, d) = s.split_once(',').ok_or_else(bad)?;
        let (peak_g, duration_s): (f64, f64) = (
            p.trim().parse().map_err(|_| bad())?,
            d.trim().parse().map_err(|_| bad())?,
        );
        if !(peak_g.is_finite()
            && peak_g.abs() <= crate::core::chain::simulate::MAX_PULSE_G
            && (0.001..=1.0).contains(&duration_s))
        {
            return Err(bad());
        }
        Ok(Pulse::HalfSine { peak_g, duration_s })
    }

    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        let Some(model) = ctx.chain() else {
            return Err("simulate takes a chain model, for now: --model-name hyoid12".into());
        };
        let samples = self.pulse_samples()?;
        let pulse = self.pulse(samples.as_deref())?;
        let sim = Simulation {
            bushing_damping: !self.no_damping,
            ..Simulation::passive(model, pulse)
        };
        let rest = vec![0.0; model.coordinates.len()];
        let t =
            simulate(sim, (&rest, &rest), self.duration, self.dt_out).map_err(|e| e.to_string())?;
        let text = trajectory_csv(model, &t, pulse);
        match &self.csv {
            Some(path) => {
                std::fs::write(path, text)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                writeln!(
                    out,
                    "wrote {} times ({} s, muscles off, from neutral at rest) to {} ({} evaluations)",
                    t.time_s.len(),
                    self.duration,
                    path.display(),
                    t.evaluations
                )
                .map_err(io_error)?;
                if let Some((nic, at)) = crate::core::chain::injury::nic_max(model, &t) {
                    writeln!(
                        out,
                        "NIC max {nic:.1} m²/s² at t = {at:.3} s (first 150 ms; {} m²/s² is Boström 1996's threshold)",
                        crate::core::chain::injury::NIC_THRESHOLD_M2_S2
                    )
                    .map_err(io_error)?;
                }
                if let Some((time, name)) = leaves_range(model, &t) {
                    writeln!(
                        out,
                        "{name} leaves its range at t = {time:.3} s: the model has no range limits yet, so the motion after (in_range = 0) is no longer a neck's"
                    )
                    .map_err(io_error)?;
                }
                Ok(())
            }
            None => write!(out, "{text}").map_err(io_error),
        }
    }
}
