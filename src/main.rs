//! The `neckload` binary. With no arguments it opens the interactive
//! window (feature `app`); with a command (`solve`, `sweep`, `table1`,
//! `render`, `bench`) it runs the command line. On the web (wasm32) the page
//! starts the app through `neckload::web`.

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    #[cfg(feature = "app")]
    if let Some(choice) = window_model(&args) {
        std::process::exit(run_window(choice));
    }
    let mut out = std::io::stdout().lock();
    let mut err = std::io::stderr().lock();
    let code = neckload::cli::run(args, &mut out, &mut err);
    std::process::exit(code);
}

/// The model the window opens with: no arguments, or only `--model-name
/// NAME` naming a built-in model; `None` for the command line.
#[cfg(all(feature = "app", not(target_arch = "wasm32")))]
fn window_model(args: &[std::ffi::OsString]) -> Option<String> {
    let registry = neckload::core::models::Registry::builtin();
    let known = |name: &str| registry.entry(name).map(|e| e.name.clone());
    let rest: Vec<&str> = args
        .get(1..)
        .unwrap_or(&[])
        .iter()
        .filter_map(|a| a.to_str())
        .collect();
    match rest.as_slice() {
        [] => Some(neckload::app::SNIJDERS1991.into()),
        ["--model-name", name] => known(name),
        [flag] => flag.strip_prefix("--model-name=").and_then(known),
        _ => None,
    }
}

#[cfg(all(feature = "app", not(target_arch = "wasm32")))]
fn run_window(choice: String) -> i32 {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("neckload — forces in the human neck")
            .with_inner_size([1280.0, 760.0])
            .with_min_inner_size([900.0, 560.0]),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    let result = eframe::run_native(
        "neckload",
        options,
        Box::new(move |cc| {
            let mut app = neckload::app::NeckloadApp::new(cc)?;
            app.set_model(&choice)?;
            // A lesson opens in the system's language where its file has it.
            app.lang = std::env::var("LANG")
                .ok()
                .and_then(|l| l.split(['_', '.']).next().map(str::to_lowercase))
                .filter(|l| l.len() >= 2 && l != "posix");
            Ok(Box::new(app) as Box<dyn eframe::App>)
        }),
    );
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("neckload: cannot open the window: {e}\n  (the command line works without one: `neckload --help`)");
            1
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {
    neckload::web::start();
}
