//! `cargo bench --bench solve`: median time of one pose and of 1341-pose β
//! and γ sweeps, with straight (paper) and wrapped lines of action.

use neckload::core::wrap::PathMode;

fn main() {
    let model = match neckload::core::Model::builtin() {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    for paths in PathMode::ALL {
        let options = model.defaults.with_paths(paths);
        match neckload::bench::run(&model, &options, 31) {
            Ok(r) => println!("{}\n", r.summary()),
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(1);
            }
        }
    }
}
