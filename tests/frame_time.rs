//! The CPU cost of one frame of the app when the pose changes: solve, scene
//! update and the whole egui UI at 1280×720, without the GPU (no renderer).
//! Budget: 4 ms in a release build
//! (`cargo test --release --test frame_time -- --nocapture`).

use neckload::app::NeckloadApp;

#[test]
fn a_frame_with_a_new_pose_fits_the_budget() {
    let mut h = egui_kittest::Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .build_eframe(|cc| NeckloadApp::new(cc).expect("model"));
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
    let median = times[times.len() / 2];
    let p95 = times[times.len() * 95 / 100];
    println!("frame with a new pose (solve + scene + UI, no GPU): median {median:.2} ms, 95th percentile {p95:.2} ms");
    let budget = if cfg!(debug_assertions) { 60.0 } else { 4.0 };
    assert!(
        median < budget,
        "median frame {median:.2} ms over {budget} ms"
    );
}
