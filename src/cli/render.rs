//! `neckload render`: the 3D view of a pose (or the whole window) to a PNG
//! file, off-screen.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::args::{LoadArgs, PoseArgs};
use super::{io_error, Context};
use crate::core::{Model, Solution};

/// The arguments of `neckload render`.
#[derive(Args, Debug)]
pub struct RenderCommand {
    #[command(flatten)]
    pub pose: PoseArgs,
    #[command(flatten)]
    pub loads: LoadArgs,
    /// The PNG file to write.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Width in pixels.
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    /// Height in pixels.
    #[arg(long, default_value_t = 720)]
    pub height: u32,
    /// Camera: oblique, lateral (from the right, ventral to the right as in the paper's Fig. 1), frontal or dorsal.
    #[arg(long, default_value = "oblique")]
    pub view: String,
    /// Render the whole window (panels and force bars), not only the 3D view.
    #[arg(long)]
    pub ui: bool,
    /// With --ui: open the window as this link does, after the other
    /// options (e.g. '#lesson=phone&step=2', '#beta=40&compare=beta:0',
    /// '#model=hyoid12&plots=1'; the page's hash, docs/lessons.md).
    #[arg(long, value_name = "HASH", requires = "ui")]
    pub link: Option<String>,
}

impl RenderCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        let model = &ctx.model;
        let view = crate::scene::View::parse(&self.view).ok_or_else(|| {
            format!(
                "--view '{}' is not a view: use oblique, lateral, frontal or dorsal",
                self.view
            )
        })?;
        let (width, height) = (self.width, self.height);
        if !(16..=8192).contains(&width) || !(16..=8192).contains(&height) {
            return Err(format!(
                "--width and --height must be 16 to 8192 pixels (got {width}×{height})"
            ));
        }
        let job = RenderJob {
            view,
            width,
            height,
            path: &self.out,
            ui: self.ui,
        };
        if let Some(link) = &self.link {
            render_link_png(model, link, job)?;
            return writeln!(out, "wrote {width}×{height} px to {}", self.out.display())
                .map_err(io_error);
        }
        match ctx.chain() {
            Some(chain) => {
                let request = ctx.request(&self.pose, &self.loads, &[])?;
                let q = crate::core::models::chain_coordinates(chain, &request)?;
                let loads = crate::core::models::chain_loads(chain, &request.loads)?;
                let options = crate::core::models::chain_options(&request.options)?;
                render_chain_png(
                    model,
                    (ctx.shown.name(), chain),
                    options,
                    &q,
                    loads,
                    [self.pose.beta, self.pose.alpha, self.pose.gamma],
                    job,
                )?;
            }
            None => {
                let sol = ctx.solve(&self.pose, &self.loads)?;
                render_to_png(model, &self.pose, &sol, job)?;
            }
        }
        writeln!(
            out,
            "wrote {}×{} px to {}",
            width,
            height,
            self.out.display()
        )
        .map_err(io_error)
    }
}

/// Why a build without the GUI cannot render.
#[cfg(not(feature = "app"))]
const NO_APP: &str = "this neckload was built without the `app` feature, so it cannot render: build with default features";

/// What `neckload render` draws and where.
#[cfg_attr(not(feature = "app"), allow(dead_code))]
struct RenderJob<'a> {
    view: crate::scene::View,
    width: u32,
    height: u32,
    path: &'a std::path::Path,
    /// The whole window, not only the 3D view.
    ui: bool,
}

#[cfg(feature = "app")]
fn render_to_png(
    model: &Model,
    pose: &PoseArgs,
    sol: &Solution,
    job: RenderJob<'_>,
) -> Result<(), String> {
    let camera = crate::scene::Camera::preset(job.view);
    let img = if job.ui {
        let mut inputs = crate::app::Inputs::defaults(model);
        inputs.angles_deg = [pose.beta, pose.alpha, pose.gamma];
        inputs.set_loads(&sol.loads);
        crate::app::headless::render_ui(model.clone(), inputs, Some(camera), job.width, job.height)?
    } else {
        render_view(model, &camera, &job, |bones| {
            Ok(crate::scene::build_scene(
                model,
                bones,
                sol,
                crate::scene::SceneStyle::default(),
            ))
        })?
    };
    write_png(&img, job.path)
}

/// The whole window as a link opens it.
///
/// Returns: an error naming what the link could not set (its notice).
#[cfg(feature = "app")]
fn render_link_png(model: &Model, link: &str, job: RenderJob<'_>) -> Result<(), String> {
    let img = crate::app::headless::render_app(
        model.clone(),
        &|app| {
            app.apply_link(link);
            app.finish_step_animation();
            match app.notice.take() {
                Some(n) if !n.starts_with("lesson ") => Err(format!("--link: {n}")),
                _ => Ok(()),
            }
        },
        job.width,
        job.height,
    )?;
    write_png(&img, job.path)
}

#[cfg(not(feature = "app"))]
fn render_link_png(_: &Model, _: &str, _: RenderJob<'_>) -> Result<(), String> {
    Err(NO_APP.into())
}

/// The 3D view alone, off-screen: the bones loaded once, the scene built
/// on them by `scene_of`.
#[cfg(feature = "app")]
fn render_view(
    model: &Model,
    camera: &crate::scene::Camera,
    job: &RenderJob<'_>,
    scene_of: impl FnOnce(&[crate::scene::anatomy::Bone]) -> Result<crate::scene::Scene, String>,
) -> Result<crate::render::offscreen::Image, String> {
    use crate::render::offscreen::{self, Gpu};
    let gpu = Gpu::headless()?;
    let bones = crate::scene::anatomy::build_bones(model);
    let mut renderer = crate::render::Renderer::new(
        &gpu.device,
        crate::render::COLOR_FORMAT,
        offscreen::sample_count(&gpu.adapter),
        &bones,
    );
    let scene = scene_of(&bones)?;
    offscreen::render_image(&gpu, &mut renderer, &scene, camera, job.width, job.height)
}

/// An image to a PNG file.
#[cfg(feature = "app")]
fn write_png(img: &crate::render::offscreen::Image, path: &std::path::Path) -> Result<(), String> {
    let png = crate::render::offscreen::encode_png(img)?;
    std::fs::write(path, png).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// A chain model's pose to a PNG: its own bones and muscles, or the whole
/// window showing it.
#[cfg(feature = "app")]
fn render_chain_png(
    model: &Model,
    (name, chain): (&str, &crate::core::chain::model::ChainModel),
    options: crate::core::chain::statics::ChainOptions,
    q_rad: &[f64],
    loads: crate::core::chain::statics::ChainLoads,
    head_deg: [f64; 3],
    job: RenderJob<'_>,
) -> Result<(), String> {
    let camera = crate::scene::Camera::preset(job.view);
    // `+ 0.0`: no −0.0° on a slider.
    let q_deg: Vec<f64> = q_rad.iter().map(|r| r.to_degrees() + 0.0).collect();
    let img = if job.ui {
        let setup = |app: &mut crate::app::NeckloadApp| {
            app.show_chain(name, chain.clone());
            if let Some(c) = app.chain_state_mut() {
                c.set_head_deg(head_deg);
                c.q_deg = q_deg.clone();
                c.loads = loads;
                c.options = options;
            }
            app.camera = camera;
            Ok(())
        };
        crate::app::headless::render_app(model.clone(), &setup, job.width, job.height)?
    } else {
        let solved = crate::app::chain::solve_at(chain, &q_deg, &loads, &options)?;
        render_view(model, &camera, &job, |bones| {
            let pose = crate::scene::chain::ChainPose {
                model: chain,
                solution: &solved.solution,
                reactions: &solved.reactions,
            };
            Ok(crate::scene::chain::build_chain_scene(
                pose,
                &crate::scene::chain::chain_bones(chain, bones),
                crate::scene::SceneStyle::default(),
            ))
        })?
    };
    write_png(&img, job.path)
}

#[cfg(not(feature = "app"))]
fn render_chain_png(
    _: &Model,
    _: (&str, &crate::core::chain::model::ChainModel),
    _: crate::core::chain::statics::ChainOptions,
    _: &[f64],
    _: crate::core::chain::statics::ChainLoads,
    _: [f64; 3],
    _: RenderJob<'_>,
) -> Result<(), String> {
    Err(NO_APP.into())
}

#[cfg(not(feature = "app"))]
fn render_to_png(_: &Model, _: &PoseArgs, _: &Solution, _: RenderJob<'_>) -> Result<(), String> {
    Err(NO_APP.into())
}
