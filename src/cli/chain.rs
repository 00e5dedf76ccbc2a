//! The command line for models other than the 1991 one: the commands and
//! flags they take, and what `strength` prints for a chain (HYOID 1.2).

use std::io::Write;

use super::args::{LoadArgs, PoseArgs};
use super::{io_error, Cli, Command};
use crate::core::chain::kinematics::ChainKinematics;
use crate::core::chain::model::ChainModel;
use crate::core::chain::strength::{ChainPush, ChainStrength};
use crate::core::models::{chain_coordinates, chain_loads, chain_options, RequestOptions};
use crate::core::strength::Principal;

/// The flags and commands a model other than the 1991 one does not take
/// yet, refused with what to do instead (a chain's own refusal of
/// `--paths` and the like is its solve's, `core::models::chain`).
pub fn check_flags(cli: &Cli, name: &str, is_chain: bool) -> Result<(), String> {
    if is_chain && (cli.paths.is_some() || cli.muscle_curve.is_some() || cli.bounded) {
        return Err("--paths, --muscle-curve and --bounded apply to the 1991 model; HYOID is solved as OpenSim's static optimisation does (straight paths through its via points, every activation within its bounds): leave them out".into());
    }
    match &cli.command {
        None | Some(Command::Solve(_) | Command::Sweep(_) | Command::ImportOsim(_)) => Ok(()),
        Some(
            Command::Strength(_)
            | Command::Bench(_)
            | Command::Render(_)
            | Command::Simulate(_)
            | Command::Inverse(_),
        ) if is_chain => Ok(()),
        Some(_) if is_chain => Err("this command takes the 1991 model only, for now: solve, sweep, strength, render, bench, simulate and inverse take --model-name hyoid12".into()),
        Some(_) => Err(format!("this command does not take the model {name:?}: solve and sweep take every model")),
    }
}

/// `neckload strength` for a chain model: the six principal directions
/// (the programme over every coordinate, then each coordinate's own
/// bound), then the weakest and strongest of `directions` over the sphere.
pub fn strength(
    model: &ChainModel,
    pose: &PoseArgs,
    loads: &LoadArgs,
    push: ChainPush,
    directions: usize,
    out: &mut dyn Write,
) -> Result<(), String> {
    let request = loads.request(&RequestOptions::default(), pose, &[])?;
    let loads = chain_loads(model, &request.loads)?;
    let options = chain_options(&request.options)?;
    let q = chain_coordinates(model, &request)?;
    let kin = ChainKinematics::new(model, &q).map_err(|e| e.to_string())?;
    let st = ChainStrength::new(model, &kin, &loads, &options)
        .ok_or("the model has no body named skull")?;
    let unit = match push {
        ChainPush::Moment => "N·m",
        ChainPush::Pad { .. } => "N",
    };
    let what = match push {
        ChainPush::Moment => "the largest moment the muscles exert on the skull".to_string(),
        ChainPush::Pad { skull_mm } => format!(
            "the largest force the muscles push with on a pad at ({:.0}, {:.0}, {:.0}) mm of the skull",
            skull_mm.x, skull_mm.y, skull_mm.z
        ),
    };
    writeln!(
        out,
        "{}: {what}, every coordinate in balance ({unit})",
        model.name
    )
    .map_err(io_error)?;
    writeln!(
        out,
        "  then each coordinate alone: the push its own balance allows (helping muscles at full activation, the others at their minimum, the loads acting) / the muscles' moment about it alone, Σ arm × force (with F_max), N·m"
    )
    .map_err(io_error)?;
    for p in Principal::ALL {
        let u = p.moment_dir();
        let text = match st.along_push(push, u) {
            None => "the pad cannot push this way (its lever is along the direction)".to_string(),
            Some(Ok((t, _))) => format!("{t:.1}"),
            Some(Err(e)) => e.to_string(),
        };
        let ceilings = st
            .ceilings(push, u)
            .unwrap_or_default()
            .iter()
            .map(|c| {
                format!(
                    "{} {:.1} / {:.1} ({:.1})",
                    model.coordinates[c.coordinate].name, c.balance, c.muscles_nm, c.muscles_max_nm
                )
            })
            .collect::<Vec<_>>()
            .join(" · ");
        writeln!(out, "  {:24} {text:>8}   {ceilings}", p.label()).map_err(io_error)?;
    }
    sphere_summary(&st, push, directions, unit, out)
}

/// The weakest, strongest and mean push over `directions` of the sphere.
fn sphere_summary(
    st: &ChainStrength,
    push: ChainPush,
    directions: usize,
    unit: &str,
    out: &mut dyn Write,
) -> Result<(), String> {
    let over: Vec<(glam::DVec3, f64)> = crate::core::strength::sphere(directions)
        .into_iter()
        .filter_map(|u| match st.along_push(push, u) {
            Some(Ok((t, _))) => Some((u, t)),
            _ => None,
        })
        .collect();
    let pick = |better: fn(f64, f64) -> bool| {
        over.iter()
            .copied()
            .reduce(|a, b| if better(b.1, a.1) { b } else { a })
    };
    if let (Some(weak), Some(strong)) = (pick(|a, b| a < b), pick(|a, b| a > b)) {
        let mean = over.iter().map(|o| o.1).sum::<f64>() / over.len() as f64;
        let dir = |u: glam::DVec3| format!("({:+.2}, {:+.2}, {:+.2})", u.x, u.y, u.z);
        writeln!(
            out,
            "over {} directions of the sphere (the muscles' moment's unit axis, x ventral, y left, z cranial): weakest {:.1} {unit} about {}, strongest {:.1} {unit} about {}, mean {mean:.1} {unit}",
            over.len(),
            weak.1,
            dir(weak.0),
            strong.1,
            dir(strong.0)
        )
        .map_err(io_error)?;
    }
    Ok(())
}
