//! The pose and loads in the URL hash: `#beta=30&alpha=0&gamma=10&gz=3`.
//! Both ways: [`to_hash`] writes it, [`parse_hash`] reads it and says what
//! it ignored.

use crate::core::{Angle, Model};

/// What a link can set. `None` leaves the current value.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HashState {
    /// β, α, γ in degrees.
    pub angles_deg: [Option<f64>; 3],
    pub head_weight_n: Option<f64>,
    /// Acceleration in G.
    pub g: [Option<f64>; 3],
    pub helmet_mass_kg: Option<f64>,
}

const G_KEYS: [&str; 3] = ["gx", "gy", "gz"];

/// Reads a hash (with or without the leading `#`). Values that are not
/// finite numbers, or angles outside the model's range, are ignored and
/// listed in the returned notices.
pub fn parse_hash(model: &Model, hash: &str) -> (HashState, Vec<String>) {
    let mut st = HashState::default();
    let mut notices = Vec::new();
    let hash = hash.trim_start_matches('#');
    for part in hash.split('&').filter(|p| !p.is_empty()) {
        let (key, value) = part.split_once('=').unwrap_or((part, ""));
        let num = value.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        let Some(v) = num else {
            notices.push(format!(
                "ignored '{part}' in the link: '{value}' is not a number"
            ));
            continue;
        };
        if let Some(a) = Angle::parse(key) {
            let r = model.range(a);
            if v < r.min_deg || v > r.max_deg {
                notices.push(format!(
                    "ignored {key}={value} in the link: {} must be {}° … {}°",
                    a.symbol(),
                    r.min_deg,
                    r.max_deg
                ));
            } else {
                st.angles_deg[a.index()] = Some(v);
            }
        } else if let Some(i) = G_KEYS.iter().position(|k| *k == key) {
            if v.abs() > crate::core::statics::MAX_ACCELERATION_G {
                notices.push(format!("ignored {key}={value} in the link: at most ±20 G"));
            } else {
                st.g[i] = Some(v);
            }
        } else if key == "head" {
            if (0.0..=crate::core::statics::MAX_HEAD_WEIGHT_N).contains(&v) {
                st.head_weight_n = Some(v);
            } else {
                notices.push(format!("ignored head={value} in the link: 0 … 500 N"));
            }
        } else if key == "helmet" {
            if (0.0..=crate::core::statics::MAX_HELMET_MASS_KG).contains(&v) {
                st.helmet_mass_kg = Some(v);
            } else {
                notices.push(format!("ignored helmet={value} in the link: 0 … 20 kg"));
            }
        } else {
            notices.push(format!(
                "ignored '{key}' in the link: not a neckload setting"
            ));
        }
    }
    (st, notices)
}

fn fmt(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    let s = format!("{r}");
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// Writes the hash for a pose (degrees) and loads: angles always; loads only
/// where they differ from the defaults (45 N, 1 G along z, no helmet).
pub fn to_hash(
    angles_deg: [f64; 3],
    head_weight_n: f64,
    default_head_n: f64,
    g: [f64; 3],
    helmet_mass_kg: Option<f64>,
) -> String {
    let mut s = format!(
        "#beta={}&alpha={}&gamma={}",
        fmt(angles_deg[0]),
        fmt(angles_deg[1]),
        fmt(angles_deg[2])
    );
    if (head_weight_n - default_head_n).abs() > 1e-9 {
        s.push_str(&format!("&head={}", fmt(head_weight_n)));
    }
    for (i, (k, v)) in G_KEYS.iter().zip(g).enumerate() {
        let default = if i == 2 { 1.0 } else { 0.0 };
        if (v - default).abs() > 1e-9 {
            s.push_str(&format!("&{k}={}", fmt(v)));
        }
    }
    if let Some(m) = helmet_mass_kg {
        s.push_str(&format!("&helmet={}", fmt(m)));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_bad_values() {
        let m = Model::builtin().expect("model");
        let h = to_hash([30.0, -5.5, 10.0], 45.0, 45.0, [0.0, 0.0, 3.0], Some(1.5));
        assert_eq!(h, "#beta=30&alpha=-5.5&gamma=10&gz=3&helmet=1.5");
        let (st, notes) = parse_hash(&m, &h);
        assert!(notes.is_empty(), "{notes:?}");
        assert_eq!(st.angles_deg, [Some(30.0), Some(-5.5), Some(10.0)]);
        assert_eq!(st.g, [None, None, Some(3.0)]);
        assert_eq!(st.helmet_mass_kg, Some(1.5));
        let (st, notes) = parse_hash(&m, "#beta=abc&alpha=99&gamma=nan&zap=1&gamma2");
        assert_eq!(st, HashState::default());
        assert_eq!(notes.len(), 5, "{notes:?}");
        assert!(notes[1].contains("α must be -55° … 55°"), "{notes:?}");
        assert_eq!(parse_hash(&m, "").1.len(), 0);
    }
}
