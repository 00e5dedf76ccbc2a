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
    /// Frames of the window's animation to time (β with the plots open at
    /// 1280×720, drawn off-screen on this machine's adapter); 0 leaves
    /// them out.
    #[arg(long, default_value_t = 120)]
    pub frames: usize,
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
        if let Some(chain) = ctx.chain() {
            let r = crate::bench_chain::run(chain, self.repeats)?;
            return writeln!(out, "{}", r.summary()).map_err(io_error);
        }
        let r =
            crate::bench::run(&ctx.model, &ctx.options, self.repeats).map_err(|e| e.to_string())?;
        writeln!(out, "{}", r.summary()).map_err(io_error)?;
        if self.frames > 0 {
            writeln!(out, "{}", animation_line(&ctx.model, self.frames)?).map_err(io_error)?;
        }
        Ok(())
    }
}

/// The window's animation timed: "animation of β with the plots open …".
#[cfg(feature = "app")]
pub fn animation_line(model: &crate::core::Model, frames: usize) -> Result<String, String> {
    let t = crate::app::headless::time_animation(model.clone(), frames, 1280, 720)?;
    let median = |v: &[f64]| {
        let mut v = v.to_vec();
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
    };
    let (update, frame) = (median(&t.update_ms), median(&t.frame_ms));
    Ok(format!(
        "animation of β with the plots open at 1280×720 ({frames} frames): the app's update median {update:.2} ms ({:.0} frames a second possible); the whole frame drawn off-screen and read back median {frame:.1} ms ({:.1} frames a second) on {}",
        1e3 / update,
        1e3 / frame,
        t.adapter
    ))
}

#[cfg(not(feature = "app"))]
pub fn animation_line(_: &crate::core::Model, _: usize) -> Result<String, String> {
    Ok("animation: not timed (a build without the `app` feature has no window)".into())
}
