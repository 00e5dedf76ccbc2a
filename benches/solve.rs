//! `cargo bench`: median time of one pose and of a 1341-pose β sweep.

fn main() {
    let model = match neckload::core::Model::builtin() {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    match neckload::bench::run(&model, 31) {
        Ok(r) => println!(
            "solve one pose: median {:.2} µs\nβ sweep of {} poses: median {:.3} ms\n(medians of {} repeats)",
            r.pose_median_us, r.sweep_poses, r.sweep_median_ms, r.repeats
        ),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
