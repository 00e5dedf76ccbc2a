//! `neckload sensitivity`: the paper's §4 study, one parameter at a time
//! and all at once at random, as Markdown with timings.

use std::io::Write;

use clap::Args;

use super::args::{parse_vec3, LoadArgs};
use super::{io_error, Context};
use crate::core::model::ModelDraft;
use crate::core::report::markdown;
use crate::core::sensitivity::{
    one_at_a_time, spread, Effect, RandomStudy, StudySetup, PHI0_E_ALONE, PHI0_JOINT,
};
use crate::core::{Loads, Pose};

/// The arguments of `neckload sensitivity`.
#[derive(Args, Debug)]
pub struct SensitivityCommand {
    /// Random samples of all parameters at once (0: only one at a time).
    #[arg(long, default_value_t = 10_000)]
    pub samples: u64,
    /// Seed of the random samples.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Study this one pose instead of neutral and Table 1's extremes,
    /// as BETA,ALPHA,GAMMA in degrees (e.g. 30,0,10).
    #[arg(long, value_name = "B,A,G", allow_hyphen_values = true)]
    pub at: Option<String>,
    #[command(flatten)]
    pub loads: LoadArgs,
}

impl SensitivityCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        let loads = self.loads.loads(&ctx.model)?;
        let draft = ctx.draft()?;
        let poses = match &self.at {
            None => crate::core::sensitivity::study_poses(),
            Some(s) => {
                let v = parse_vec3(s).ok_or_else(|| {
                    format!("--at '{s}' is not three angles: write it as BETA,ALPHA,GAMMA in degrees, e.g. 30,0,10")
                })?;
                let pose = Pose::from_deg(v.x, v.y, v.z);
                pose.check(&ctx.model).map_err(|e| e.to_string())?;
                vec![(format!("β {}°, α {}°, γ {}°", v.x, v.y, v.z), pose)]
            }
        };
        sensitivity_report(&draft, ctx, loads, poses, self.samples, self.seed, out)
            .map_err(io_error)
    }
}

/// `neckload sensitivity`: both studies as Markdown, with timings.
fn sensitivity_report(
    draft: &ModelDraft,
    ctx: &Context,
    loads: Loads,
    poses: Vec<(String, Pose)>,
    samples: u64,
    seed: u64,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    let model = &ctx.model;
    let setup = match StudySetup::new(draft, ctx.options, loads, poses) {
        Ok(s) => s,
        Err(e) => return writeln!(out, "cannot set up the study: {e}"),
    };
    writeln!(
        out,
        "Sensitivity (Snijders et al. 1991, §4) of {}: {} parameters, lines of action {}, criterion {}, head weight {:.1} N, G = ({:.2}, {:.2}, {:.2}).",
        model.name,
        setup.params.len(),
        setup.options.paths.name(),
        setup.options.criterion.name(),
        loads.head_weight_n,
        loads.acceleration_g.x,
        loads.acceleration_g.y,
        loads.acceleration_g.z
    )?;
    if !setup.skipped.is_empty() {
        writeln!(
            out,
            "Poses without an equilibrium in the base model, left out: {}.",
            setup.skipped.join(", ")
        )?;
    }
    let fr = one_at_a_time_section(&setup, out)?;
    if samples == 0 {
        return Ok(());
    }
    random_section(&setup, fr, samples, seed, out)
}

/// The one-at-a-time study as Markdown, and the index of FR among the
/// outputs.
fn one_at_a_time_section(
    setup: &StudySetup,
    out: &mut dyn Write,
) -> std::io::Result<Option<usize>> {
    let t = std::time::Instant::now();
    let effects = one_at_a_time(setup);
    writeln!(
        out,
        "\n## One at a time: each parameter −10 % and +10 % ({} models × {} poses, {:.2} s)\n\nResults that move more than 10 %:\n",
        2 * setup.params.len(),
        setup.poses.len(),
        t.elapsed().as_secs_f64()
    )?;
    write!(out, "{}", markdown::one_at_a_time(setup, &effects))?;
    let fr = setup.outputs.iter().position(|o| o == "FR");
    if let Some(fr) = fr {
        let parts: Vec<String> = [
            (
                PHI0_JOINT,
                "as a joint angle (E, C2, C1 and the head turned about O)",
            ),
            (PHI0_E_ALONE, "with E alone turned about O"),
        ]
        .iter()
        .filter_map(|(name, how)| {
            phi0_effect(setup, &effects, fr, name).map(|t| format!("{how}, {t}"))
        })
        .collect();
        if !parts.is_empty() {
            writeln!(
                out,
                "\nThe paper: varying φ₀ moved FR by up to 25 %. Here, φ₀ ±10 %: {}.",
                parts.join("; ")
            )?;
        }
    }
    Ok(fr)
}

/// "FR moves by up to X % (pose)" for parameter `name`, noting the poses
/// where a variant has no equilibrium.
fn phi0_effect(setup: &StudySetup, effects: &[Effect], fr: usize, name: &str) -> Option<String> {
    let phi = setup.params.iter().position(|p| p.name == name)?;
    let e = effects
        .iter()
        .filter(|e| e.param == phi)
        .max_by(|a, b| a.finite_size(fr).total_cmp(&b.finite_size(fr)))?;
    let missing: Vec<&str> = effects
        .iter()
        .filter(|e| e.param == phi && !e.size(fr).is_finite())
        .map(|e| setup.poses[e.pose].0.as_str())
        .collect();
    Some(format!(
        "FR moves by up to {:.1} % ({}){}",
        100.0 * e.finite_size(fr),
        setup.poses[e.pose].0,
        if missing.is_empty() {
            String::new()
        } else {
            format!(
                ", and at {} one of the two variants has no equilibrium",
                missing.join(", ")
            )
        }
    ))
}

/// The random study (all parameters at once) as Markdown, with its time.
fn random_section(
    setup: &StudySetup,
    fr: Option<usize>,
    samples: u64,
    seed: u64,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    let study = RandomStudy::new(setup.clone(), seed);
    let t = std::time::Instant::now();
    let all = study.samples(0..samples);
    let secs = t.elapsed().as_secs_f64();
    let (spreads, invalid) = spread(setup, &all);
    writeln!(
        out,
        "\n## All at once: {samples} samples, every parameter × U(0.9, 1.1), seed {seed} ({secs:.2} s on {} threads)\n",
        rayon::current_num_threads()
    )?;
    write!(
        out,
        "{}",
        markdown::spread(setup, &spreads, samples as usize, invalid)
    )?;
    if let Some(fr) = fr {
        if let Some(r) = spreads
            .iter()
            .filter(|r| r.output == fr)
            .max_by(|a, b| a.max_dev.total_cmp(&b.max_dev))
        {
            writeln!(
                out,
                "\nThe paper: with all parameters varied by 10 %, FR deviated by up to 60 %. Here: FR's largest deviation is {:.1} % ({}), and 95 % of samples lie within {:.1} %.",
                100.0 * r.max_dev,
                setup.poses[r.pose].0,
                100.0 * r.p95_dev
            )?;
        }
    }
    Ok(())
}
