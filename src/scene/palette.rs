//! One palette for the whole picture: the 3D view's colours (RGBA 0–1,
//! lit by the shader and shown as it writes them: `render::COLOR_FORMAT`) and the UI's flat colours for the same forces (sRGB
//! bytes, used by the force bars and the plots through
//! `app::widgets::palette`). The two sets name the same forces with
//! different numbers on purpose: a lit arrow and a flat bar of one colour
//! do not look alike, and these are the values the snapshots hold.

/// RGBA, 0–1, as the shader writes it.
pub type Rgba = [f32; 4];

/// Bone colour (ivory), RGB.
pub const BONE_RGBA: Rgba = [0.78, 0.72, 0.58, 1.0];
/// An inactive muscle.
pub const INACTIVE_RGBA: Rgba = [0.28, 0.29, 0.31, 1.0];
/// Colours of the joint reactions and FT.
pub const FN_RGBA: Rgba = [0.10, 0.35, 1.0, 1.0];
pub const FK_RGBA: Rgba = [0.0, 0.75, 0.85, 1.0];
pub const FR_RGBA: Rgba = [0.60, 0.20, 0.95, 1.0];
pub const FT_RGBA: Rgba = [0.10, 0.80, 0.20, 1.0];
/// Fixed thorax attachment points.
pub const ANCHOR_RGBA: Rgba = [0.95, 0.95, 0.95, 1.0];

/// Colour of the wrap surfaces (translucent blue).
pub const SURFACE_RGBA: Rgba = [0.35, 0.62, 0.95, 0.28];
/// Colour of the tangent points where a path meets or leaves a surface.
pub const TANGENT_RGBA: Rgba = [0.10, 0.45, 0.95, 1.0];

/// Compare mode's A: its muscles and arrows as translucent ghosts (RGBA),
/// and its bars and plot markers in the UI (sRGB).
pub const PINNED_GHOST_RGBA: Rgba = [0.55, 0.75, 1.0, 0.30];
pub const PINNED_UI_SRGB: [u8; 3] = [70, 105, 150];
pub const PINNED_MARK_UI_SRGB: [u8; 3] = [140, 190, 255];

/// FN, FK, FR in the UI (sRGB), in step order.
pub const REACTIONS_UI_SRGB: [[u8; 3]; 3] = [[70, 130, 255], [40, 200, 220], [170, 90, 250]];
/// FT, the ligament force, in the UI (sRGB).
pub const LIGAMENT_UI_SRGB: [u8; 3] = [60, 200, 80];

/// The strength charts (sRGB): the model's envelope, the measured bands and
/// their means, the rings.
pub const STRENGTH_MODEL_UI_SRGB: [u8; 3] = [90, 160, 255];
pub const STRENGTH_MEASURED_UI_SRGB: [u8; 3] = [150, 150, 150];
pub const STRENGTH_MEAN_UI_SRGB: [u8; 3] = [230, 230, 230];
pub const STRENGTH_GRID_UI_SRGB: [u8; 3] = [70, 70, 70];
/// A warning's text in the UI (sRGB).
pub const WARNING_UI_SRGB: [u8; 3] = [255, 120, 120];
