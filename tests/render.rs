//! The renderer on its own: WGSL validated by naga; the 3D view is not
//! blank and follows β (off-screen, on the Vulkan software rasteriser in CI).

use neckload::core::{Loads, Model, Pose, Solution};
use neckload::render::offscreen::{self, Gpu};
use neckload::render::{Renderer, COLOR_FORMAT, SHADER_WGSL};
use neckload::scene::anatomy::{build_bones, Bone};
use neckload::scene::{build_scene, Camera, SceneStyle, View};

/// The headless GPU (Vulkan's software rasteriser in CI), the model's
/// bones and a renderer of them.
fn headless_renderer(m: &Model) -> (Gpu, Vec<Bone>, Renderer) {
    let gpu = Gpu::headless().expect("a GPU adapter (CI installs mesa-vulkan-drivers)");
    let bones = build_bones(m);
    let r = Renderer::new(
        &gpu.device,
        COLOR_FORMAT,
        offscreen::sample_count(&gpu.adapter),
        &bones,
    );
    (gpu, bones, r)
}

/// A pixel's red, green and blue.
fn rgb_at(img: &offscreen::Image, x: u32, y: u32) -> [u8; 3] {
    let i = ((y * img.width + x) * 4) as usize;
    [img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]]
}

#[test]
fn wgsl_is_valid() {
    let module = naga::front::wgsl::parse_str(SHADER_WGSL).expect("WGSL parses");
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .expect("WGSL validates");
}

#[test]
fn the_3d_view_is_not_blank_and_changing_beta_changes_it() {
    let m = Model::builtin().expect("model");
    let (gpu, bones, mut r) = headless_renderer(&m);
    println!("adapter: {}", gpu.describe());
    let cam = Camera::preset(View::Lateral);
    let mut shot = |beta: f64| {
        let s = Solution::solve(&m, Pose::from_deg(beta, 0.0, 0.0), Loads::default_for(&m))
            .expect("solves");
        let scene = build_scene(&m, &bones, &s, SceneStyle::default());
        offscreen::render_image(&gpu, &mut r, &scene, &cam, 320, 240).expect("renders")
    };
    let a = shot(0.0);
    let b = shot(40.0);
    let total = (a.width * a.height) as usize;
    let drawn = a.non_background_pixels(8);
    assert!(drawn > total / 10, "only {drawn} of {total} pixels drawn");
    assert!(
        drawn < total * 9 / 10,
        "the picture is filled: {drawn} of {total}"
    );
    let changed = a.differing_pixels(&b, 16);
    assert!(
        changed > total / 50,
        "β = 40° changed only {changed} pixels"
    );
    // The same pose twice gives the same picture.
    let c = shot(0.0);
    assert!(a.differing_pixels(&c, 2) < 20);
}

/// The 3D view saved on its own (the screenshot button's and `neckload
/// render`'s path) has the colours the window shows it in: the view's
/// background is the same pixel in both.
#[test]
fn the_saved_3d_view_has_the_windows_colours() {
    let m = Model::builtin().expect("model");
    let (gpu, bones, mut r) = headless_renderer(&m);
    let s =
        Solution::solve(&m, Pose::from_deg(0.0, 0.0, 0.0), Loads::default_for(&m)).expect("solves");
    let scene = build_scene(&m, &bones, &s, SceneStyle::default());
    let cam = Camera::preset(View::Oblique);
    let view = offscreen::render_image(&gpu, &mut r, &scene, &cam, 320, 240).expect("renders");
    let window = neckload::app::headless::render_ui(
        m.clone(),
        neckload::app::Inputs::defaults(&m),
        None,
        1280,
        720,
    )
    .expect("renders");
    let bg = neckload::render::BACKGROUND;
    let expected = [bg.r, bg.g, bg.b].map(|c| (c * 255.0).round() as u8);
    assert_eq!(rgb_at(&view, 2, 2), expected, "the saved view's background");
    // A corner of the window's 3D view (right of the left panel, below the top bar).
    assert_eq!(
        rgb_at(&window, 320, 50),
        expected,
        "the window's view background"
    );
}

#[test]
fn the_full_ui_renders_off_screen() {
    let m = Model::builtin().expect("model");
    let mut inputs = neckload::app::Inputs::defaults(&m);
    inputs.angles_deg = [30.0, 0.0, 10.0];
    let img = neckload::app::headless::render_ui(m, inputs, None, 1280, 720).expect("renders");
    assert_eq!((img.width, img.height), (1280, 720));
    let drawn = img.non_background_pixels(8);
    assert!(drawn > 1280 * 720 / 4, "only {drawn} pixels drawn");
    // The panels are there: the left panel's background differs from the 3D view's.
    assert_ne!(
        rgb_at(&img, 150, 700),
        rgb_at(&img, 600, 680),
        "panel and 3D view look the same"
    );
}
