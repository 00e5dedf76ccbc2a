//! `neckload strength`: the largest push the neck's muscles can exert on
//! the head, per direction, every joint in balance (docs/validation.md
//! §Strength).

use std::io::Write;

use clap::Args;

use super::args::{parse_vec3, LoadArgs};
use super::{io_error, Context};
use crate::core::options::Stress;
use crate::core::report::strength as report;
use crate::core::strength::{sphere, Push, StrengthSetup, Study};
use crate::core::Pose;

/// The arguments of `neckload strength`.
#[derive(Args, Debug)]
pub struct StrengthCommand {
    /// The pose, as β,α,γ in degrees (default: neutral).
    #[arg(long, value_name = "B,A,G", allow_hyphen_values = true)]
    pub at: Option<String>,
    /// How many directions over the sphere, besides the six principal ones.
    #[arg(long, default_value_t = 26, value_name = "N")]
    pub directions: usize,
    /// Push with a force at a pad at this point of the head (X,Y,Z in mm,
    /// head coordinates: the model frame in the neutral pose) instead of a
    /// pure moment; e.g. 71,0,162 (TC).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub pad: Option<String>,
    /// The maximum muscle stress: 50 (N/cm², 003 Table B2) or 46 (002 §4.2).
    #[arg(long, default_value_t = 50)]
    pub stress: u32,
    #[command(flatten)]
    pub loads: LoadArgs,
    /// Print the result as JSON (schema in docs/json.md §Strength).
    #[arg(long)]
    pub json: bool,
}

impl StrengthCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        let model = &ctx.model;
        let pose = match &self.at {
            None => Pose::NEUTRAL,
            Some(s) => {
                let v = parse_vec3(s).ok_or_else(|| {
                    format!("--at '{s}' is not three angles: write it as β,α,γ in degrees, e.g. 20,0,-30")
                })?;
                Pose::from_deg(v.x, v.y, v.z)
            }
        };
        if let Some(chain) = ctx.chain() {
            if self.json || self.stress != 50 {
                return Err("for HYOID, strength takes --at, --gz and --pad only, for now (the model's own muscle forces, text output)".into());
            }
            let deg = |r: f64| r.to_degrees();
            let at = super::args::PoseArgs {
                beta: deg(pose.beta_rad),
                alpha: deg(pose.alpha_rad),
                gamma: deg(pose.gamma_rad),
            };
            if self.directions > crate::core::strength::MAX_DIRECTIONS {
                return Err(format!(
                    "--directions {}: give at most 10000",
                    self.directions
                ));
            }
            let push = match &self.pad {
                None => crate::core::chain::strength::ChainPush::Moment,
                Some(s) => crate::core::chain::strength::ChainPush::Pad {
                    skull_mm: parse_vec3(s).ok_or_else(|| {
                        format!("--pad '{s}' is not three numbers: write it as X,Y,Z in mm of the model frame at neutral (origin T1–C7), e.g. 110,0,210")
                    })?,
                },
            };
            return super::chain::strength(chain, &at, &self.loads, push, self.directions, out);
        }
        let push = match &self.pad {
            None => Push::Moment,
            Some(s) => Push::Pad {
                head_mm: parse_vec3(s).ok_or_else(|| {
                    format!(
                        "--pad '{s}' is not three numbers: write it as X,Y,Z in mm, e.g. 71,0,162"
                    )
                })?,
            },
        };
        let stress = Stress::from_n_per_cm2(self.stress).ok_or_else(|| {
            format!(
                "--stress {}: give 50 (0.5 MPa, 003 Table B2) or 46 (002 §4.2) N/cm²",
                self.stress
            )
        })?;
        if self.directions > crate::core::strength::MAX_DIRECTIONS {
            return Err(format!(
                "--directions {}: give at most 10000",
                self.directions
            ));
        }
        let options = crate::core::SolveOptions {
            stress,
            ..ctx.options
        };
        let loads = self.loads.loads(model)?;
        let setup =
            StrengthSetup::new(model, pose, loads, &options, push).map_err(|e| e.to_string())?;
        let study = Study::run(&setup, &sphere(self.directions));
        if self.json {
            let text = serde_json::to_string_pretty(&report::to_json(&study))
                .map_err(|e| e.to_string())?;
            writeln!(out, "{text}").map_err(io_error)
        } else {
            write!(out, "{}", report::to_text(&study)).map_err(io_error)
        }
    }
}
