//! `cargo bench --bench frame_time`: the CPU cost of one frame of the app
//! when the pose changes — solve, scene update and the whole egui UI at
//! 1280×720, without the GPU (no renderer). Budgets: 4 ms, and 16 ms with
//! the plot panel open, in a release build; reported, not asserted. Then an
//! animation of β with the plots open (issue 14): its CPU time a frame, and
//! the whole frame drawn by wgpu on this machine's adapter (Mesa's software
//! Vulkan without a GPU) and read back.

use neckload::app::NeckloadApp;

/// Median and 95th percentile (ms) of 200 frames, each with a new pose in
/// all three angles.
fn frame_times(plots: bool) -> (f64, f64) {
    let mut h = egui_kittest::Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .build_eframe(|cc| NeckloadApp::new(cc).expect("model"));
    h.state_mut().plots.open = plots;
    h.run();
    let mut times = Vec::new();
    for i in 0..200 {
        let beta = -80.0 + (i as f64 * 0.6) % 120.0;
        h.state_mut()
            .set_pose_deg(beta, (i % 40) as f64 - 20.0, (i % 60) as f64 - 30.0);
        let t0 = std::time::Instant::now();
        h.step();
        times.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], times[times.len() * 95 / 100])
}

/// Budgets (ms, median) in a release build: a frame with a new pose, and
/// one with the plot panel open (60 frames a second). Printed beside the
/// measurement, never asserted (timings belong in benchmarks).
const BUDGET_MS: f64 = 4.0;
const BUDGET_PLOTS_MS: f64 = 16.0;

fn main() {
    let (median, p95) = frame_times(false);
    println!(
        "frame with a new pose (solve + scene + UI, no GPU): median {median:.2} ms, 95th percentile {p95:.2} ms (budget {BUDGET_MS} ms: {})",
        verdict(median, BUDGET_MS)
    );
    // With the plot panel open a new pose in all three angles re-sweeps all
    // three figures (443 poses) and draws six plots.
    let (median, p95) = frame_times(true);
    println!(
        "frame with a new pose and the plots open (3 sweeps of 443 poses + UI, no GPU): median {median:.2} ms, 95th percentile {p95:.2} ms (budget {BUDGET_PLOTS_MS} ms: {})",
        verdict(median, BUDGET_PLOTS_MS)
    );
    // The same measurement as `neckload bench` (one implementation).
    let model = neckload::core::Model::builtin().expect("model");
    match neckload::cli::bench::animation_line(&model, 120) {
        Ok(line) => println!("{line}"),
        Err(e) => println!("animation: not timed ({e})"),
    }
    if cfg!(debug_assertions) {
        println!("note: a debug build; the budgets are for `cargo bench --bench frame_time`");
    }
}

fn verdict(median_ms: f64, budget_ms: f64) -> &'static str {
    if median_ms <= budget_ms {
        "within"
    } else {
        "over"
    }
}
