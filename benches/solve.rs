//! `cargo bench`: median time of one pose and of 1341-pose β and γ sweeps.

fn main() {
    let model = match neckload::core::Model::builtin() {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    match neckload::bench::run(&model, 31) {
        Ok(r) => println!("{}", r.summary(&model)),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
