use neckload::core::wrap::path::{muscle_path, PathCache};
use neckload::core::wrap::PathMode;
use neckload::core::{Angle, Kinematics, Model, Pose};
fn main() {
    let model = Model::builtin().unwrap();
    for angle in Angle::ALL {
        let r = model.range(angle);
        let mut cache = PathCache::default();
        let n = ((r.max_deg - r.min_deg) / 0.5) as usize;
        let mut state: Vec<(bool, f64)> = vec![(false, 0.0); model.muscles.len()];
        for k in 0..=n {
            let d = r.min_deg + k as f64 * 0.5;
            let mut deg = [0.0; 3];
            deg[angle.index()] = d;
            let pose = Pose::from_deg(deg[0], deg[1], deg[2]);
            let kin = Kinematics::new(&model, pose).unwrap();
            for mi in 0..model.muscles.len() {
                match muscle_path(&model, &kin, mi, PathMode::Wrapped, &mut cache) {
                    Ok(p) => {
                        let straight = (kin.points_mm[model.muscles[mi].points[0]] - kin.points_mm[model.muscles[mi].points[1]]).length();
                        let w = p.is_wrapped();
                        if w != state[mi].0 || k == n && w {
                            println!("{} {}: {} {} at {d}° (extra {:.2} mm){}", angle.name(), model.muscles[mi].name, if w {"wraps"} else {"free"}, model.surfaces.get(p.contacts.first().map_or(0, |c| c.surface)).map_or("", |s| &s.name), p.length_mm - straight, if p.contacts.iter().any(|c| c.contact.on_edge) {" EDGE"} else {""});
                        }
                        state[mi] = (w, p.length_mm - straight);
                        if w && k % 20 == 0 { println!("   {d}: {} extra {:.3} contact len {:.2} edge {}", model.muscles[mi].name, p.length_mm - straight, p.contacts[0].contact.length_mm, p.contacts[0].contact.on_edge); }
                    }
                    Err(e) => println!("{} {} {d}: {:?}", angle.name(), model.muscles[mi].name, e),
                }
            }
        }
    }
}
