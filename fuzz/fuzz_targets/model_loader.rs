//! Fuzzes the model loader: any bytes must give a model or a ModelError,
//! never a panic; a model that loads must solve without panicking or NaN.
//!
//! Run: `cargo +nightly fuzz run model_loader -- -max_total_time=300`
//! (seed corpus: `mkdir -p fuzz/corpus/model_loader && cp assets/models/*.toml fuzz/corpus/model_loader/`).
#![no_main]

use libfuzzer_sys::fuzz_target;
use neckload::core::{Loads, Model, Pose, Solution};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(model) = Model::from_toml(text, "fuzz.toml") else {
        return;
    };
    for (b, a, g) in [(0.0, 0.0, 0.0), (30.0, 10.0, -20.0), (-40.0, -5.0, 50.0)] {
        if let Ok(s) = Solution::solve(&model, Pose::from_deg(b, a, g), Loads::default_for(&model)) {
            assert!(s.muscle_n.iter().chain(&s.contact_n).all(|v| v.is_finite()));
            assert!(s.steps.iter().flatten().all(|r| r.reaction_n.is_finite()));
        }
    }
});
