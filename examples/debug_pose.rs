use neckload::core::wrap::path::{muscle_path, PathCache};
use neckload::core::wrap::PathMode;
use neckload::core::{Kinematics, Model, Pose};
fn main() {
    let m = Model::builtin().unwrap();
    for g in [50.0, 75.0] {
        let kin = Kinematics::new(&m, Pose::from_deg(0.0, 0.0, g)).unwrap();
        for name in ["FSCML", "FSCMR"] {
            let mi = m.muscle_id(name).unwrap();
            let a = muscle_path(&m, &kin, mi, PathMode::Paper, &mut PathCache::default()).unwrap();
            let b = muscle_path(&m, &kin, mi, PathMode::Wrapped, &mut PathCache::default()).unwrap();
            println!("γ={g} {name}: turn at mastoid {:.2}°, extra length {:.2} mm, wrapped {}", a.pulls[0].dir.angle_between(b.pulls[0].dir).to_degrees(), b.length_mm - a.length_mm, b.is_wrapped());
        }
    }
}
