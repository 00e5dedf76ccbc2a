//! The command line for chain models (HYOID 1.2): loading one
//! (`--model-name hyoid12`, or a `--model` file with `kind = "chain"`),
//! and what `solve` and `strength` print for it.

use std::io::Write;
use std::path::Path;

use super::args::{LoadArgs, PoseArgs};
use super::{io_error, Cli, Command};
use crate::core::chain::criterion::ChainCriterion;
use crate::core::chain::kinematics::ChainKinematics;
use crate::core::chain::model::{ChainModel, HYOID12_NAME, HYOID12_TOML};
use crate::core::chain::pose::HeadAngles;
use crate::core::chain::reactions::joint_reactions;
use crate::core::chain::statics::{solve_chain_with, ChainHelmet, ChainLoads};
use crate::core::chain::strength::{ChainPush, ChainStrength};
use crate::core::report::chain::{chain_json, chain_text};
use crate::core::strength::Principal;

/// The built-in models by name.
pub const MODEL_NAMES: &str = "snijders1991, hyoid12";

/// The chain model the command line names, if it names one.
pub fn load_chain(path: Option<&Path>, name: Option<&str>) -> Result<Option<ChainModel>, String> {
    match (path, name) {
        (Some(_), Some(_)) => Err("give --model FILE or --model-name NAME, not both".into()),
        (None, Some("hyoid12" | "hyoid12.toml")) => {
            ChainModel::from_toml(HYOID12_TOML, HYOID12_NAME)
                .map(Some)
                .map_err(|e| e.to_string())
        }
        (None, Some("snijders1991" | "snijders1991.toml")) | (None, None) => Ok(None),
        (None, Some(other)) => Err(format!(
            "no built-in model named {other:?}: choose one of {MODEL_NAMES}"
        )),
        (Some(p), None) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| format!("cannot read the model file {}: {e}", p.display()))?;
            if !says_chain(&text) {
                return Ok(None);
            }
            ChainModel::from_toml(&text, &p.display().to_string())
                .map(Some)
                .map_err(|e| format!("{e}\n  (fix the model file, or leave out --model to use the built-in model)"))
        }
    }
}

/// Does a model file say `kind = "chain"` at its top level?
fn says_chain(text: &str) -> bool {
    #[derive(serde::Deserialize)]
    struct Kind {
        kind: Option<String>,
    }
    toml::from_str::<Kind>(text).is_ok_and(|k| k.kind.as_deref() == Some("chain"))
}

/// The flags and commands a chain model does not take yet, refused with
/// what to do instead.
pub fn check_flags(cli: &Cli) -> Result<(), String> {
    if cli.paths.is_some() || cli.muscle_curve.is_some() || cli.bounded {
        return Err("--paths, --muscle-curve and --bounded apply to the 1991 model; HYOID is solved as OpenSim's static optimisation does (straight paths through its via points, every activation within its bounds): leave them out".into());
    }
    match &cli.command {
        None
        | Some(
            Command::Solve(_)
            | Command::Sweep(_)
            | Command::Strength(_)
            | Command::Bench(_)
            | Command::Render(_)
            | Command::ImportOsim(_),
        ) => Ok(()),
        Some(_) => Err("this command takes the 1991 model only, for now: solve, sweep, strength, render and bench take --model-name hyoid12".into()),
    }
}

/// The chain criterion `--criterion` names: `min-stress2` and
/// `min-max-activation` as for the 1991 model; none given, Σ activation²
/// (OpenSim's).
pub fn chain_criterion(
    c: Option<crate::core::options::Criterion>,
) -> Result<ChainCriterion, String> {
    use crate::core::options::Criterion;
    match c {
        None => Ok(ChainCriterion::Activation2),
        Some(Criterion::MinStress2) => Ok(ChainCriterion::Stress2),
        Some(Criterion::MinMaxActivation) => Ok(ChainCriterion::MinMaxActivation),
        Some(other) => Err(format!(
            "--criterion {} is the 1991 model's body-by-body rule; HYOID takes min-stress2 or min-max-activation (leave it out for Σ activation², OpenSim's static optimisation)",
            other.name()
        )),
    }
}

/// The loads of the command line that a chain model takes: the
/// acceleration (`--gx`, `--gy`, `--gz`), a helmet (`--helmet-mass`,
/// `--helmet-com` in HYOID's model frame at neutral, mm; the skull's centre
/// of mass if left out) and `--passive`.
pub fn chain_loads(model: &ChainModel, loads: &LoadArgs) -> Result<ChainLoads, String> {
    if loads.head_weight.is_some() || loads.segment_weights {
        return Err("HYOID's bodies carry their own masses: leave out --head-weight and --segment-weights (a helmet is --helmet-mass and --helmet-com)".into());
    }
    let com = match &loads.helmet_com {
        None => None,
        Some(s) => Some(super::args::parse_vec3(s).ok_or_else(|| {
            format!("--helmet-com '{s}' is not three numbers: write it as X,Y,Z in mm (HYOID's frame: origin the T1–C7 joint centre, x forward, y left, z up), e.g. 60,0,190")
        })?),
    };
    let helmet = match (loads.helmet_mass, com) {
        (None, None) => None,
        (None, Some(_)) => return Err("--helmet-com needs --helmet-mass".into()),
        (Some(mass_kg), com) => Some(ChainHelmet {
            mass_kg,
            com_mm: match com {
                Some(c) => c,
                None => model
                    .body("skull")
                    .map(|b| model.bodies[b].com_mm)
                    .ok_or("this model has no skull to carry a helmet")?,
            },
        }),
    };
    let l = ChainLoads {
        acceleration_g: glam::DVec3::new(loads.gx, loads.gy, loads.gz),
        helmet,
        passive_fibres: loads.passive,
        fibre_force: loads.fibre_force,
    };
    l.check()
        .map_err(|e| format!("{e}: give --gx, --gy, --gz, --helmet-mass within range"))?;
    Ok(l)
}

/// The coordinates of the command line: β, α, γ split over the model's
/// coordinates (docs/model.md §HYOID posture), then any `NAME=DEG` given.
pub fn chain_coordinates(
    model: &ChainModel,
    pose: &PoseArgs,
    coords: &[String],
) -> Result<Vec<f64>, String> {
    let split = HeadAngles::new(model).ok_or("the model has no body named skull")?;
    let mut q = split
        .coordinates(pose.beta, pose.alpha, pose.gamma)
        .map_err(|e| e.to_string())?;
    for c in coords {
        let (name, value) = c
            .split_once('=')
            .ok_or_else(|| format!("--coordinate {c:?}: write NAME=DEGREES, e.g. pitch1=10"))?;
        let k = model.coordinate(name.trim()).ok_or_else(|| {
            let names: Vec<&str> = model.coordinates.iter().map(|c| c.name.as_str()).collect();
            format!(
                "--coordinate {name:?}: the model's coordinates are {}",
                names.join(", ")
            )
        })?;
        let deg: f64 = value
            .trim()
            .parse()
            .map_err(|_| format!("--coordinate {c:?}: {value:?} is not a number of degrees"))?;
        q[k] = deg.to_radians();
    }
    Ok(q)
}

/// `neckload solve` for a chain model.
pub fn solve(
    model: &ChainModel,
    criterion: ChainCriterion,
    pose: &PoseArgs,
    loads: &LoadArgs,
    coords: &[String],
    json: bool,
    out: &mut dyn Write,
) -> Result<(), String> {
    let loads = chain_loads(model, loads)?;
    let q = chain_coordinates(model, pose, coords)?;
    let kin = ChainKinematics::new(model, &q).map_err(|e| e.to_string())?;
    let s = solve_chain_with(model, kin, &loads, criterion).map_err(|e| e.to_string())?;
    let reactions = joint_reactions(model, &s, &loads);
    if json {
        let doc = chain_json(model, &s, &reactions, &loads);
        let text = serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?;
        writeln!(out, "{text}").map_err(io_error)
    } else {
        write!(out, "{}", chain_text(model, &s, &reactions)).map_err(io_error)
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
    let loads = chain_loads(model, loads)?;
    let q = chain_coordinates(model, pose, &[])?;
    let kin = ChainKinematics::new(model, &q).map_err(|e| e.to_string())?;
    let st = ChainStrength::new(model, &kin, &loads).ok_or("the model has no body named skull")?;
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
