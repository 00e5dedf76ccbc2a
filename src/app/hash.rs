//! The pose, loads and model settings in the URL hash:
//! `#beta=30&alpha=0&gamma=10&gz=3&helmet=1.5&helmet_at=127.4,0,181.2&criterion=min-stress2&paths=paper&stress=46&segments=1&plots=1`.
//! Both ways: [`to_hash`] writes it, [`parse_hash`] reads it and says what
//! it ignored.

use super::Inputs;
use crate::core::capacity::Stress;
use crate::core::statics::MAX_HELMET_OFFSET_MM;
use crate::core::wrap::PathMode;
use crate::core::{Angle, Criterion, Model};

/// What a link can set. `None` leaves the current value.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HashState {
    /// β, α, γ in degrees.
    pub angles_deg: [Option<f64>; 3],
    pub head_weight_n: Option<f64>,
    /// Acceleration in G.
    pub g: [Option<f64>; 3],
    pub helmet_mass_kg: Option<f64>,
    /// The helmet's centre of mass in the head frame, mm.
    pub helmet_com_mm: Option<[f64; 3]>,
    pub criterion: Option<Criterion>,
    pub paths: Option<PathMode>,
    /// The maximum muscle stress, by its N/cm² (`50` or `46`).
    pub stress: Option<Stress>,
    /// The muscles' force–length curve (`thelen` or `003`).
    pub curve: Option<crate::core::options::ForceLength>,
    /// Capacity-bounded (`bounded=1`).
    pub bounded: Option<bool>,
    /// Whether the weights of C1–C7 act.
    pub segment_weights: Option<bool>,
    /// Whether the plot panel is open.
    pub plots: Option<bool>,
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
        let read = match st.read_setting(key, value) {
            Ok(true) => Ok(()),
            Ok(false) => st.read_number(model, part),
            Err(e) => Err(e),
        };
        if let Err(n) = read {
            notices.push(n);
        }
    }
    (st, notices)
}

impl HashState {
    /// Reads one of the settings that are words or lists (criterion, lines
    /// of action, switches, stress, the helmet's place): `Ok(false)` if `key`
    /// is none of them. The error is the notice for the user.
    fn read_setting(&mut self, key: &str, value: &str) -> Result<bool, String> {
        let st = self;
        match key {
            "criterion" => match Criterion::parse(value) {
                Some(c) => st.criterion = Some(c),
                None => {
                    return Err(format!(
                        "ignored criterion={value} in the link: use one of {}",
                        Criterion::ALL.map(|c| c.name()).join(", ")
                    ))
                }
            },
            "paths" => match PathMode::parse(value) {
                Some(p) => st.paths = Some(p),
                None => {
                    return Err(format!(
                        "ignored paths={value} in the link: use paper or wrapped"
                    ))
                }
            },
            "plots" | "segments" | "bounded" => {
                let on = match value {
                    "1" => true,
                    "0" => false,
                    _ => {
                        return Err(format!("ignored {key}={value} in the link: use 1 or 0"));
                    }
                };
                match key {
                    "plots" => st.plots = Some(on),
                    "bounded" => st.bounded = Some(on),
                    _ => st.segment_weights = Some(on),
                }
            }
            "stress" => {
                match Stress::ALL.into_iter().find(|s| value == fmt(s.n_per_cm2())) {
                    Some(s) => st.stress = Some(s),
                    None => return Err(format!(
                        "ignored stress={value} in the link: give the maximum muscle stress in N/cm², one of {}",
                        Stress::ALL.map(|s| fmt(s.n_per_cm2())).join(", ")
                    )),
                }
            }
            "curve" => match crate::core::options::ForceLength::parse(value) {
                Some(c) => st.curve = Some(c),
                None => {
                    return Err(format!(
                        "ignored curve={value} in the link: give the muscles' force–length curve, one of {}",
                        crate::core::options::ForceLength::ALL.map(|c| c.name()).join(", ")
                    ))
                }
            },
            "helmet_at" => {
                let xyz: Vec<f64> = value
                    .split(',')
                    .filter_map(|v| v.trim().parse::<f64>().ok())
                    .filter(|v| v.is_finite())
                    .collect();
                match <[f64; 3]>::try_from(xyz) {
                    Ok(c) if glam::DVec3::from_array(c).length() <= MAX_HELMET_OFFSET_MM => {
                        st.helmet_com_mm = Some(c);
                    }
                    _ => return Err(format!(
                        "ignored helmet_at={value} in the link: give the helmet's centre of mass as x,y,z in mm (head frame), within {MAX_HELMET_OFFSET_MM} mm of the origin"
                    )),
                }
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// Reads a number: an angle (within the model's range), an acceleration,
    /// the head weight or the helmet mass. The error is the notice.
    fn read_number(&mut self, model: &Model, part: &str) -> Result<(), String> {
        let (key, value) = part.split_once('=').unwrap_or((part, ""));
        let st = self;
        let num = value.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        let Some(v) = num else {
            return Err(format!(
                "ignored '{part}' in the link: '{value}' is not a number"
            ));
        };
        if let Some(a) = Angle::parse(key) {
            let r = model.range(a);
            if v < r.min_deg || v > r.max_deg {
                return Err(format!(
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
                return Err(format!("ignored {key}={value} in the link: at most ±20 G"));
            } else {
                st.g[i] = Some(v);
            }
        } else if key == "head" {
            if (0.0..=crate::core::statics::MAX_HEAD_WEIGHT_N).contains(&v) {
                st.head_weight_n = Some(v);
            } else {
                return Err(format!("ignored head={value} in the link: 0 … 500 N"));
            }
        } else if key == "helmet" {
            if (0.0..=crate::core::statics::MAX_HELMET_MASS_KG).contains(&v) {
                st.helmet_mass_kg = Some(v);
            } else {
                return Err(format!("ignored helmet={value} in the link: 0 … 20 kg"));
            }
        } else {
            return Err(format!(
                "ignored '{key}' in the link: not a neckload setting"
            ));
        }
        Ok(())
    }
}

/// A number for a link: at most three decimals, no "-0".
pub(super) fn fmt(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    let s = format!("{r}");
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// Writes the hash: the angles always; loads and settings only where they
/// differ from `defaults` (so a plain link stays short).
pub fn to_hash(inputs: &Inputs, defaults: &Inputs, plots: bool) -> String {
    let a = inputs.angles_deg;
    let mut s = format!(
        "#beta={}&alpha={}&gamma={}",
        fmt(a[0]),
        fmt(a[1]),
        fmt(a[2])
    );
    if (inputs.head_weight_n - defaults.head_weight_n).abs() > 1e-9 {
        s.push_str(&format!("&head={}", fmt(inputs.head_weight_n)));
    }
    for ((k, v), d) in G_KEYS.iter().zip(inputs.g).zip(defaults.g) {
        if (v - d).abs() > 1e-9 {
            s.push_str(&format!("&{k}={}", fmt(v)));
        }
    }
    if inputs.helmet_on {
        s.push_str(&format!("&helmet={}", fmt(inputs.helmet_mass_kg)));
        let c = inputs.helmet_com_mm;
        if c.iter()
            .zip(defaults.helmet_com_mm)
            .any(|(v, d)| (v - d).abs() > 1e-9)
        {
            s.push_str(&format!(
                "&helmet_at={},{},{}",
                fmt(c[0]),
                fmt(c[1]),
                fmt(c[2])
            ));
        }
    }
    if inputs.options.criterion != defaults.options.criterion {
        s.push_str(&format!("&criterion={}", inputs.options.criterion.name()));
    }
    if inputs.options.paths != defaults.options.paths {
        s.push_str(&format!("&paths={}", inputs.options.paths.name()));
    }
    if inputs.options.stress != defaults.options.stress {
        s.push_str(&format!(
            "&stress={}",
            fmt(inputs.options.stress.n_per_cm2())
        ));
    }
    if inputs.options.force_length != defaults.options.force_length {
        s.push_str(&format!("&curve={}", inputs.options.force_length.name()));
    }
    if inputs.options.bounded != defaults.options.bounded {
        s.push_str(&format!("&bounded={}", u8::from(inputs.options.bounded)));
    }
    if inputs.segment_weights != defaults.segment_weights {
        s.push_str(&format!("&segments={}", u8::from(inputs.segment_weights)));
    }
    if plots {
        s.push_str("&plots=1");
    }
    s
}

/// Applies what a link sets to `inputs` (and the plot panel's `plots`).
pub fn apply(st: &HashState, inputs: &mut Inputs, plots: &mut bool) {
    for (i, v) in st.angles_deg.iter().enumerate() {
        if let Some(v) = v {
            inputs.angles_deg[i] = *v;
        }
    }
    for (i, v) in st.g.iter().enumerate() {
        if let Some(v) = v {
            inputs.g[i] = *v;
        }
    }
    if let Some(w) = st.head_weight_n {
        inputs.head_weight_n = w;
    }
    if let Some(m) = st.helmet_mass_kg {
        inputs.helmet_on = m > 0.0;
        inputs.helmet_mass_kg = m;
    }
    if let Some(c) = st.helmet_com_mm {
        inputs.helmet_com_mm = c;
    }
    if let Some(c) = st.criterion {
        inputs.options.criterion = c;
    }
    if let Some(p) = st.paths {
        inputs.options.paths = p;
    }
    if let Some(s) = st.stress {
        inputs.options.stress = s;
    }
    if let Some(c) = st.curve {
        inputs.options.force_length = c;
    }
    if let Some(b) = st.bounded {
        inputs.options.bounded = b;
    }
    if let Some(s) = st.segment_weights {
        inputs.segment_weights = s;
    }
    if let Some(p) = st.plots {
        *plots = p;
    }
}

#[cfg(test)]
mod tests {
    use super::super::Pilot;
    use super::*;

    #[test]
    fn round_trip_and_bad_values() {
        let m = Model::builtin().expect("model");
        let defaults = Inputs::defaults(&m);
        assert_eq!(
            to_hash(&defaults, &defaults, false),
            "#beta=0&alpha=0&gamma=0"
        );
        let mut i = defaults;
        i.angles_deg = [30.0, -5.5, 10.0];
        i.g = [0.0, 0.0, 3.0];
        i.helmet_on = true;
        i.helmet_mass_kg = 1.5;
        i.options.criterion = Criterion::MinStress2;
        i.options.paths = PathMode::Paper;
        let h = to_hash(&i, &defaults, true);
        assert_eq!(
            h,
            "#beta=30&alpha=-5.5&gamma=10&gz=3&helmet=1.5&criterion=min-stress2&paths=paper&plots=1"
        );
        // The pilot preset moves the helmet's centre of mass; the stress and
        // the segment weights are settings of their own.
        let mut j = i;
        Pilot {
            gz: 3.0,
            helmet_kg: 1.2,
            forward_mm: 60.0,
        }
        .apply(&m, &mut j);
        j.options.stress = Stress::Specific002;
        j.options.force_length = crate::core::options::ForceLength::Table003;
        j.options.bounded = true;
        j.segment_weights = true;
        let hj = to_hash(&j, &defaults, false);
        let c = j.helmet_com_mm;
        assert!(
            hj.contains(&format!(
                "&helmet=1.2&helmet_at={},{},{}&",
                fmt(c[0]),
                fmt(c[1]),
                fmt(c[2])
            )),
            "{hj}"
        );
        assert!(
            hj.ends_with("&stress=46&curve=003&bounded=1&segments=1"),
            "{hj}"
        );
        let (sj, notes) = parse_hash(&m, &hj);
        assert!(notes.is_empty(), "{notes:?}");
        let mut back = defaults;
        apply(&sj, &mut back, &mut false);
        assert_eq!(back, j);
        let (st, notes) = parse_hash(&m, &h);
        assert!(notes.is_empty(), "{notes:?}");
        assert_eq!(st.angles_deg, [Some(30.0), Some(-5.5), Some(10.0)]);
        assert_eq!(st.g, [None, None, Some(3.0)]);
        assert_eq!(st.helmet_mass_kg, Some(1.5));
        let mut back = defaults;
        let mut plots = false;
        apply(&st, &mut back, &mut plots);
        assert_eq!(back, i);
        assert!(plots);
    }

    #[test]
    fn bad_values_are_ignored_with_a_notice_each() {
        let m = Model::builtin().expect("model");
        let (st, notes) = parse_hash(
            &m,
            "#criterion=best&paths=curly&plots=yes&stress=0.5&segments=on&curve=hill&helmet_at=1,2&helmet_at=0,0,2000&helmet_at=1,nan,3",
        );
        assert_eq!(st, HashState::default());
        assert_eq!(notes.len(), 9, "{notes:?}");
        assert!(notes[0].contains("min-max-activation"), "{notes:?}");
        assert!(notes[3].contains("one of 50, 46"), "{notes:?}");
        assert!(notes[4].contains("segments=on"), "{notes:?}");
        assert!(notes[5].contains("one of thelen, 003"), "{notes:?}");
        assert!(
            notes[6..].iter().all(|n| n.contains("x,y,z in mm")),
            "{notes:?}"
        );
        let (st, notes) = parse_hash(&m, "#beta=abc&alpha=99&gamma=nan&zap=1&gamma2");
        assert_eq!(st, HashState::default());
        assert_eq!(notes.len(), 5, "{notes:?}");
        assert!(notes[1].contains("α must be -55° … 55°"), "{notes:?}");
        assert_eq!(parse_hash(&m, "").1.len(), 0);
    }
}
