//! How finely the 3D view is drawn: full quality on a GPU, lighter on a
//! software rasteriser (SwiftShader in a browser without a GPU driver,
//! Mesa's llvmpipe on a virtual desktop), where every pixel and every
//! sample costs CPU time.
//!
//! # Example
//! ```
//! use neckload::render::Quality;
//! let swiftshader = "ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero)))";
//! assert_eq!(Quality::for_names(swiftshader, "", false), Quality::Software);
//! assert_eq!(Quality::for_names("llvmpipe (LLVM 15.0.6, 256 bits)", "", true), Quality::Software);
//! assert_eq!(Quality::for_names("NVIDIA GeForce RTX 4070", "NVIDIA", false), Quality::Full);
//! ```

/// The 3D view's quality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Quality {
    /// 4× MSAA where supported, full resolution, fine tubes and spheres.
    #[default]
    Full,
    /// For a software rasteriser: no MSAA, the view rendered at half its
    /// size in each direction and scaled up, coarser tubes and spheres.
    Software,
}

/// Names of software rasterisers in an adapter's name or driver.
const SOFTWARE_NAMES: [&str; 5] = [
    "swiftshader",
    "llvmpipe",
    "softpipe",
    "lavapipe",
    "microsoft basic render",
];

impl Quality {
    /// Software for a CPU adapter or one named like a software rasteriser
    /// (the browser's WebGL names SwiftShader), full otherwise.
    pub fn for_adapter(info: &wgpu::AdapterInfo) -> Quality {
        Quality::for_names(
            &info.name,
            &info.driver,
            info.device_type == wgpu::DeviceType::Cpu,
        )
    }

    /// As [`Quality::for_adapter`], from the adapter's name, its driver and
    /// whether it says it is a CPU.
    pub fn for_names(name: &str, driver: &str, cpu: bool) -> Quality {
        let text = format!("{name} {driver}").to_lowercase();
        if cpu || SOFTWARE_NAMES.iter().any(|n| text.contains(n)) {
            Quality::Software
        } else {
            Quality::Full
        }
    }

    /// The fraction of the view's pixels (per direction) the 3D scene is
    /// rendered at.
    pub fn render_scale(self) -> f32 {
        match self {
            Quality::Full => 1.0,
            Quality::Software => 0.5,
        }
    }

    /// The MSAA sample count on `adapter`.
    pub fn sample_count(self, adapter: &wgpu::Adapter) -> u32 {
        match self {
            Quality::Full => super::offscreen::sample_count(adapter),
            Quality::Software => 1,
        }
    }

    /// Segments round a tube and a cone, and (segments, rings) of a sphere.
    pub fn segments(self) -> (usize, (usize, usize)) {
        match self {
            Quality::Full => (20, (18, 12)),
            Quality::Software => (10, (10, 6)),
        }
    }

    /// A short note for the status bar (empty at full quality).
    pub fn note(self) -> &'static str {
        match self {
            Quality::Full => "",
            Quality::Software => "software renderer: 3D view at half resolution",
        }
    }
}
