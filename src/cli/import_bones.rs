//! `neckload import-bones`: regenerates `assets/bones/` from HYOID 1.2's
//! meshes (docs/model.md §Bones).

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::Context;

/// The arguments of `neckload import-bones`.
#[derive(Args, Debug)]
pub struct ImportBonesCommand {
    /// The HYOID 1.2 folder (its .osim file and Geometry/).
    #[arg(long, value_name = "DIR", default_value = "../shared/models/hyoid-1.2")]
    pub hyoid: PathBuf,
    /// Where to write bones.toml and bones.bin.
    #[arg(long, value_name = "DIR", default_value = "assets/bones")]
    pub out: PathBuf,
}

impl ImportBonesCommand {
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
        run_import(self, ctx, out)
    }
}

#[cfg(feature = "app")]
fn run_import(cmd: &ImportBonesCommand, ctx: &Context, out: &mut dyn Write) -> Result<(), String> {
    use super::io_error;
    let imported =
        crate::import::write::import_hyoid(&cmd.hyoid, &ctx.model).map_err(|e| e.to_string())?;
    std::fs::create_dir_all(&cmd.out).map_err(io_error)?;
    let write = |name: &str, bytes: &[u8]| {
        let p = cmd.out.join(name);
        std::fs::write(&p, bytes).map_err(|e| format!("cannot write {}: {e}", p.display()))
    };
    write("bones.toml", imported.manifest_toml.as_bytes())?;
    write("bones.bin", &imported.blob)?;
    let m = &imported.manifest;
    writeln!(
        out,
        "wrote {} bones ({} bytes of meshes) to {}",
        m.bones.len(),
        imported.blob.len(),
        cmd.out.display()
    )
    .map_err(io_error)?;
    for b in &m.bones {
        let r = &b.registration;
        writeln!(
            out,
            "  {:15} {:6} triangles, scale {:.3}, rotated {:.1}°",
            b.name, b.triangles, r.scale, r.rotation_deg
        )
        .map_err(io_error)?;
    }
    for p in &m.points {
        let at = if p.inside {
            "inside".to_string()
        } else {
            format!("{:.2} mm", p.distance_mm)
        };
        writeln!(
            out,
            "  point {:5} ({:7}, {:8}) {:>9} from {}",
            p.name, p.body, p.role, at, p.nearest_bone
        )
        .map_err(io_error)?;
    }
    Ok(())
}

#[cfg(not(feature = "app"))]
fn run_import(_: &ImportBonesCommand, _: &Context, _: &mut dyn Write) -> Result<(), String> {
    Err("this neckload was built without the `app` feature, which the bone importer needs: build with default features".into())
}
