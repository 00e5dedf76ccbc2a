//! The patched egui-wgpu (vendor/egui-wgpu/NECKLOAD.md): with its two
//! options as pipeline constants, the WebGL shader that egui's panels are
//! drawn with has no trace of the options that are off, so a software
//! rasteriser cannot run their branches (docs/ci.md §Software rendering).

use naga::back::glsl;

const EGUI_WGSL: &str = include_str!("../vendor/egui-wgpu/src/egui.wgsl");

/// The GLSL ES 3.00 that wgpu's WebGL backend gets for egui's fragment
/// shader, the pipeline constants set as egui-wgpu sets them.
fn webgl_fragment_shader(dithering: bool, predictable_filtering: bool) -> String {
    let module = naga::front::wgsl::parse_str(EGUI_WGSL).expect("egui.wgsl parses");
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .expect("egui.wgsl validates");
    let mut constants = naga::back::PipelineConstants::default();
    constants.insert("DITHERING".into(), f64::from(u8::from(dithering)));
    constants.insert(
        "PREDICTABLE_TEXTURE_FILTERING".into(),
        f64::from(u8::from(predictable_filtering)),
    );
    let entry = "fs_main_gamma_framebuffer";
    let (module, info) = naga::back::pipeline_constants::process_overrides(
        &module,
        &info,
        Some((naga::ShaderStage::Fragment, entry)),
        &constants,
    )
    .expect("the constants apply");
    let options = glsl::Options {
        version: glsl::Version::new_gles(300),
        ..Default::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: naga::ShaderStage::Fragment,
        entry_point: entry.to_string(),
        multiview: None,
    };
    let mut out = String::new();
    glsl::Writer::new(
        &mut out,
        &module,
        &info,
        &options,
        &pipeline,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .expect("a GLSL writer")
    .write()
    .expect("GLSL is written");
    out
}

#[test]
fn the_egui_shaders_options_are_constants_of_its_webgl_shader() {
    // The browser: no dithering, the GPU's own texture filtering;
    // egui_kittest's snapshots: manual filtering; natively: dithering.
    for (dithering, filtering) in [(false, false), (false, true), (true, false)] {
        let shader = webgl_fragment_shader(dithering, filtering);
        // Each option is a constant the shader compiler folds (SwiftShader
        // then drops the branch not taken: docs/ci.md §Software rendering)…
        for (name, on) in [
            ("DITHERING", dithering),
            ("PREDICTABLE_TEXTURE_FILTERING", filtering),
        ] {
            let decl = format!("const bool {name} = {on};");
            assert!(shader.contains(&decl), "no `{decl}` in\n{shader}");
        }
        // …and the fragment shader reads nothing of egui's `Locals` uniform
        // (group 0), where the options were before the patch.
        assert!(!shader.contains("_group_0_binding_0_fs"), "{shader}");
        // The filtering's branch is on a literal: the GPU's sampler or
        // egui's own four taps.
        let branch = format!("if ({}) {{", !filtering);
        assert!(shader.contains(&branch), "no `{branch}` in\n{shader}");
    }
}
