//! The physics core imports nothing of the GUI stack (wgpu, egui, winit,
//! eframe), so it builds and tests on its own. `.ci/run` also checks
//! `cargo tree --no-default-features` for them.

use std::path::Path;

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir)
        .expect("readable source dir")
        .flatten()
    {
        let p = e.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn core_sources_do_not_use_the_gui_stack() {
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src/core"),
        &mut files,
    );
    assert!(files.len() >= 5, "found the core sources");
    for f in files {
        let text = std::fs::read_to_string(&f).expect("readable");
        for (i, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for banned in ["wgpu", "egui", "winit", "eframe"] {
                assert!(
                    !code.contains(banned),
                    "{}:{}: the core must not use {banned}: {line}",
                    f.display(),
                    i + 1
                );
            }
        }
    }
}
