//! No input makes the core panic: mutated model files, random poses and
//! loads, absurd numbers. Seeded, so a failure reproduces.

mod common;

use common::Rng;
use neckload::core::model::BUILTIN_MODEL_TOML;
use neckload::core::{Helmet, Loads, Model, Pose, Solution};

const NUMBERS: [&str; 12] = [
    "nan", "inf", "-inf", "0.0", "-1.0", "1e300", "-1e300", "1e-300", "12345.0", "0", "-89.0", "3",
];
const NAMES: [&str; 10] = [
    "\"C0\"",
    "\"thorax\"",
    "\"TC\"",
    "\"FT\"",
    "\"beta\"",
    "\"mm\"",
    "\"\"",
    "\"FTRL\"",
    "\"O\"",
    "\"E\"",
];

/// One random edit of a model text.
fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len();
    match rng.below(8) {
        0 => {
            lines.remove(rng.below(n));
        }
        1 => {
            let i = rng.below(n);
            let l = lines[i].clone();
            lines.insert(rng.below(n), l);
        }
        2 | 3 => {
            // Replace one number on a line.
            let i = rng.below(n);
            let l = &lines[i];
            let starts: Vec<usize> = l
                .char_indices()
                .filter(|(j, c)| {
                    (c.is_ascii_digit() || *c == '-')
                        && (*j == 0 || !l.as_bytes()[j - 1].is_ascii_alphanumeric())
                })
                .map(|(j, _)| j)
                .collect();
            if !starts.is_empty() {
                let s = starts[rng.below(starts.len())];
                let e = l[s..]
                    .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
                    .map_or(l.len(), |k| s + k);
                let mut nl = l[..s].to_string();
                nl.push_str(NUMBERS[rng.below(NUMBERS.len())]);
                nl.push_str(&l[e..]);
                lines[i] = nl;
            }
        }
        4 | 5 => {
            // Replace one quoted name.
            let i = rng.below(n);
            let l = lines[i].clone();
            let quotes: Vec<usize> = l.match_indices('"').map(|(j, _)| j).collect();
            if quotes.len() >= 2 {
                let k = rng.below(quotes.len() / 2) * 2;
                let (a, b) = (quotes[k], quotes[k + 1]);
                lines[i] = format!(
                    "{}{}{}",
                    &l[..a],
                    NAMES[rng.below(NAMES.len())],
                    &l[b + 1..]
                );
            }
        }
        6 => {
            // Swap two lines.
            let (a, b) = (rng.below(n), rng.below(n));
            lines.swap(a, b);
        }
        _ => {
            // Corrupt one byte.
            let i = rng.below(n);
            let mut bytes = lines[i].clone().into_bytes();
            if !bytes.is_empty() {
                let j = rng.below(bytes.len());
                bytes[j] = b"[]{}=,\"#x0."[rng.below(11)];
            }
            lines[i] = String::from_utf8_lossy(&bytes).into_owned();
        }
    }
    lines.join("\n")
}

#[test]
fn mutated_model_files_never_panic_and_valid_ones_solve_finitely() {
    let mut rng = Rng::new(31337);
    let (mut ok, mut rejected) = (0, 0);
    for _ in 0..3000 {
        let mut text = BUILTIN_MODEL_TOML.to_string();
        for _ in 0..1 + rng.below(3) {
            text = mutate(&mut rng, &text);
        }
        match Model::from_toml(&text, "mutated.toml") {
            Err(e) => {
                rejected += 1;
                assert!(!e.message.is_empty());
                assert!(e.to_string().starts_with("mutated.toml"));
            }
            Ok(m) => {
                ok += 1;
                for _ in 0..5 {
                    let pose = rng.pose(&m);
                    if let Ok(s) = Solution::solve(&m, pose, rng.loads()) {
                        assert!(s
                            .muscle_n
                            .iter()
                            .chain(&s.ligament_n)
                            .all(|v| v.is_finite()));
                        assert!(s.steps.iter().flatten().all(|r| r.reaction_n.is_finite()));
                        let j = serde_json::to_string(&neckload::core::report::to_json(&m, &s))
                            .expect("serialises");
                        assert!(!j.contains("NaN") && !j.contains("null,null"));
                    }
                }
            }
        }
    }
    assert!(ok > 100 && rejected > 1000, "ok {ok}, rejected {rejected}");
}

#[test]
fn random_and_absurd_inputs_never_panic() {
    let m = common::straight();
    let mut rng = Rng::new(8);
    let wild = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        -1e300,
        1e300,
        -0.0,
        1e-320,
        45.000000001,
        -89.0000001,
    ];
    for _ in 0..20_000 {
        let pick = |rng: &mut Rng, lo: f64, hi: f64| {
            if rng.below(4) == 0 {
                wild[rng.below(wild.len())]
            } else {
                rng.range(lo, hi)
            }
        };
        let pose = Pose::from_deg(
            pick(&mut rng, -100.0, 50.0),
            pick(&mut rng, -60.0, 60.0),
            pick(&mut rng, -100.0, 100.0),
        );
        let loads = Loads {
            head_weight_n: pick(&mut rng, -10.0, 600.0),
            acceleration_g: glam::DVec3::new(
                pick(&mut rng, -25.0, 25.0),
                pick(&mut rng, -25.0, 25.0),
                pick(&mut rng, -25.0, 25.0),
            ),
            helmet: (rng.below(2) == 0).then(|| Helmet {
                mass_kg: pick(&mut rng, -1.0, 25.0),
                com_head_mm: glam::DVec3::new(pick(&mut rng, -1200.0, 1200.0), 0.0, 200.0),
            }),
            segment_weights: rng.below(2) == 0,
        };
        match Solution::solve(&m, pose, loads) {
            Ok(s) => {
                assert!(s
                    .muscle_n
                    .iter()
                    .chain(&s.ligament_n)
                    .all(|v| v.is_finite()));
                assert!(s.steps.iter().flatten().all(|r| r.reaction_n.is_finite()));
            }
            Err(e) => assert!(!e.to_string().is_empty()),
        }
    }
}
