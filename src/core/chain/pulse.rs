//! T1's pulse: its acceleration against time on top of gravity, in the
//! thorax's frame — a half-sine, an onset, or samples from a CSV file.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use glam::DVec3;

/// The longest simulation one call runs, and the latest time a pulse file
/// may have (s).
pub const MAX_DURATION_S: f64 = 10.0;

/// The largest pulse a simulation takes (G), either way.
pub const MAX_PULSE_G: f64 = 30.0;

/// The direction of a pulse on T1 in the thorax's frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PulseAxis {
    /// +x: T1 driven forward (a rear impact; a negative peak is a frontal
    /// one).
    Forward,
    /// +z: T1 driven up along the trunk (a pilot's +Gz, an ejection seat).
    Up,
}

impl PulseAxis {
    fn unit(self) -> DVec3 {
        match self {
            PulseAxis::Forward => DVec3::X,
            PulseAxis::Up => DVec3::Z,
        }
    }
}

/// One sample of a pulse table: T1's acceleration at a time (G, on top
/// of gravity's 1 G).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PulseSample {
    pub t_s: f64,
    pub forward_g: f64,
    pub up_g: f64,
    /// T1's angular acceleration in extension (rad/s², + the head's way
    /// back; about −y), linear between samples (`base_motion`).
    pub extension_rad_s2: f64,
}

/// T1's acceleration against time (G, in the thorax's frame, on top of
/// gravity's 1 G: the simulation's field is their sum).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pulse<'a> {
    /// No pulse: gravity only.
    None,
    /// `peak_g · sin(π t / duration)` for `0 ≤ t ≤ duration`, then 0 (a
    /// sled's half-sine: 3.6 G for 100 ms is Δv = 8.1 km/h).
    HalfSine {
        peak_g: f64,
        duration_s: f64,
        axis: PulseAxis,
    },
    /// A ramp from 0 at t = 0 to `to_g` at `rise_s`, held after (a pilot's
    /// G onset: `to_g` 8 along `Up` takes 1 G to 9 G).
    Onset {
        to_g: f64,
        rise_s: f64,
        axis: PulseAxis,
    },
    /// Samples, times increasing: linear between them, 0 before the first
    /// and after the last (a pulse from a CSV file, [`parse_pulse_csv`]).
    Table(&'a [PulseSample]),
}

/// The JARI volunteers' rear impact: a 3.6 G, 100 ms half-sine on T1
/// (Δv 8.1 km/h).
pub const REAR_8_KM_H: Pulse<'static> = Pulse::HalfSine {
    peak_g: 3.6,
    duration_s: 0.1,
    axis: PulseAxis::Forward,
};

/// A pulse file's header: without and with the upward column, and with
/// T1's rotation too.
pub const PULSE_HEADERS: [&str; 3] = [
    "t_s,forward_g",
    "t_s,forward_g,up_g",
    "t_s,forward_g,up_g,t1_extension_rad_s2",
];

/// The largest angular acceleration of T1 a pulse file may give (rad/s²;
/// the JARI volunteers' T1 peaks near 150 rad/s² at 8 km/h).
pub const MAX_T1_RAD_S2: f64 = 5000.0;

/// A pulse file's samples: a header `t_s,forward_g` (or
/// `t_s,forward_g,up_g`, or `t_s,forward_g,up_g,t1_extension_rad_s2`),
/// then a line per sample, times strictly increasing from 0 or later, at
/// most [`MAX_DURATION_S`], accelerations within ±[`MAX_PULSE_G`] G and
/// T1's angular one within ±[`MAX_T1_RAD_S2`] rad/s².
///
/// Returns: the samples, or the first problem as `ORIGIN:LINE: what to
/// change`.
pub fn parse_pulse_csv(text: &str, origin: &str) -> Result<Vec<PulseSample>, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let at = |i: usize| format!("{origin}:{}", i + 1);
    let columns = match lines.next() {
        Some((i, h)) => {
            let h = h.trim().replace(' ', "");
            match PULSE_HEADERS.iter().position(|x| *x == h) {
                Some(p) => p + 2,
                None => return Err(format!(
                    "{}: the header is {h:?}: write `t_s,forward_g`, `t_s,forward_g,up_g` or `t_s,forward_g,up_g,t1_extension_rad_s2` (T1's acceleration in G, on top of gravity, and its angular acceleration in extension, against time in s)",
                    at(i),
                )),
            }
        }
        None => {
            return Err(format!(
                "{origin}: the pulse file is empty: write `t_s,forward_g` and a line per sample"
            ))
        }
    };
    let mut out: Vec<PulseSample> = Vec::new();
    for (i, l) in lines {
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        if cells.len() != columns {
            return Err(format!(
                "{}: {} values: write {} per line, as the header",
                at(i),
                cells.len(),
                [
                    "TIME_S,FORWARD_G",
                    "TIME_S,FORWARD_G,UP_G",
                    "TIME_S,FORWARD_G,UP_G,T1_EXTENSION_RAD_S2"
                ][columns - 2]
            ));
        }
        let values: Vec<f64> = cells.iter().filter_map(|c| c.parse::<f64>().ok()).collect();
        if values.len() != columns {
            return Err(format!("{}: {l:?} is not {columns} numbers", at(i)));
        }
        let sample = sample_of(&values, &at(i))?;
        let t = sample.t_s;
        if out.last().is_some_and(|last| t <= last.t_s) {
            return Err(format!(
                "{}: the time {t} s does not come after the line before's",
                at(i)
            ));
        }
        out.push(sample);
    }
    if out.len() < 2 {
        return Err(format!(
            "{origin}: {} samples: give at least two",
            out.len()
        ));
    }
    Ok(out)
}

/// One line's numbers as a sample, each within its range; `at` the line's
/// place for the message.
fn sample_of(values: &[f64], at: &str) -> Result<PulseSample, String> {
    let t = values[0];
    if !(t.is_finite() && (0.0..=MAX_DURATION_S).contains(&t)) {
        return Err(format!(
            "{at}: a time of {t} s: give one from 0 to {MAX_DURATION_S} s"
        ));
    }
    let rotation = values.get(3).copied().unwrap_or(0.0);
    if !(rotation.is_finite() && rotation.abs() <= MAX_T1_RAD_S2) {
        return Err(format!(
            "{at}: T1's angular acceleration {rotation} rad/s²: give one within ±{MAX_T1_RAD_S2} rad/s²"
        ));
    }
    if let Some(g) = values[1..values.len().min(3)]
        .iter()
        .find(|g| !(g.is_finite() && g.abs() <= MAX_PULSE_G))
    {
        return Err(format!("{at}: {g} G: give one within ±{MAX_PULSE_G} G"));
    }
    Ok(PulseSample {
        t_s: t,
        forward_g: values[1],
        up_g: values.get(2).copied().unwrap_or(0.0),
        extension_rad_s2: rotation,
    })
}

impl Pulse<'_> {
    /// T1's acceleration at `t_s` (G, x forward, z up; on top of gravity).
    pub fn acceleration_g(&self, t_s: f64) -> DVec3 {
        match *self {
            Pulse::None => DVec3::ZERO,
            Pulse::HalfSine {
                peak_g,
                duration_s,
                axis,
            } => {
                if (0.0..=duration_s).contains(&t_s) {
                    axis.unit() * peak_g * (std::f64::consts::PI * t_s / duration_s).sin()
                } else {
                    DVec3::ZERO
                }
            }
            Pulse::Onset { to_g, rise_s, axis } => {
                axis.unit() * to_g * (t_s / rise_s).clamp(0.0, 1.0)
            }
            Pulse::Table(samples) => {
                let i = samples.partition_point(|s| s.t_s <= t_s);
                let g = |s: &PulseSample| DVec3::new(s.forward_g, 0.0, s.up_g);
                match (
                    i.checked_sub(1).and_then(|j| samples.get(j)),
                    samples.get(i),
                ) {
                    (Some(a), Some(b)) => g(a) + (g(b) - g(a)) * ((t_s - a.t_s) / (b.t_s - a.t_s)),
                    (Some(a), None) if t_s == a.t_s => g(a),
                    _ => DVec3::ZERO,
                }
            }
        }
    }

    /// T1's forward acceleration at `t_s` (G).
    pub fn forward_g(&self, t_s: f64) -> f64 {
        self.acceleration_g(t_s).x
    }

    /// The change of T1's velocity over the pulse, up to `until_s` (m/s,
    /// x forward, z up): a half-sine's `2 peak g T / π`.
    pub fn delta_v_m_s(&self, g_m_s2: f64, until_s: f64) -> DVec3 {
        match *self {
            Pulse::None => DVec3::ZERO,
            Pulse::HalfSine {
                peak_g,
                duration_s,
                axis,
            } => {
                let t = until_s.clamp(0.0, duration_s);
                let area = peak_g * duration_s / std::f64::consts::PI
                    * (1.0 - (std::f64::consts::PI * t / duration_s).cos());
                axis.unit() * area * g_m_s2
            }
            Pulse::Onset { to_g, rise_s, axis } => {
                let t = until_s.max(0.0);
                let area = if t <= rise_s {
                    0.5 * to_g * t * t / rise_s
                } else {
                    to_g * (t - 0.5 * rise_s)
                };
                axis.unit() * area * g_m_s2
            }
            Pulse::Table(samples) => {
                let area: DVec3 = samples
                    .windows(2)
                    .filter(|w| w[0].t_s < until_s)
                    .map(|w| {
                        let g = |s: &PulseSample| DVec3::new(s.forward_g, 0.0, s.up_g);
                        let end = w[1].t_s.min(until_s);
                        let at_end = g(&w[0])
                            + (g(&w[1]) - g(&w[0])) * ((end - w[0].t_s) / (w[1].t_s - w[0].t_s));
                        0.5 * (g(&w[0]) + at_end) * (end - w[0].t_s)
                    })
                    .sum();
                area * g_m_s2
            }
        }
    }
}
