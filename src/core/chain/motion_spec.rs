//! A simulation asked for in plain values — a scenario's name or a pulse,
//! the start, the helmet, the limits, a head restraint — checked and made
//! into a [`MotionRequest`]: what `neckload simulate`'s flags and the
//! Python package's `Model.simulate` both give.
//!
//! # Example
//! ```
//! use neckload::core::chain::motion_spec::MotionSpec;
//! let spec = MotionSpec { half_sine: Some((3.6, 0.1)), ..MotionSpec::default() };
//! let request = spec.request().expect("a valid pulse");
//! assert_eq!(request.duration_s, 0.3);
//! assert!(MotionSpec { half_sine: Some((99.0, 0.1)), ..MotionSpec::default() }.request().is_err());
//! ```
//!
//! Layer: analyses (tests/layers.rs reads this line).

use super::restraint::HeadRestraint;
use super::run::{MotionRequest, PulseSource};
use super::scenario::{Start, SCENARIOS};
use super::simulate::{Pulse, PulseAxis, PulseSample, MAX_PULSE_G};
use super::statics::MAX_CHAIN_HELMET_KG;

/// How long a run without a scenario lasts, s.
pub const DEFAULT_DURATION_S: f64 = 0.3;

/// A simulation in plain values; each `None` is the default.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionSpec {
    /// A named motion (`rear8` …): its pulse, duration and helmet.
    pub scenario: Option<String>,
    /// T1's forward acceleration as a half-sine (peak in G, duration in s;
    /// a negative peak is a frontal impact).
    pub half_sine: Option<(f64, f64)>,
    /// T1's acceleration as samples (a pulse file's).
    pub pulse: Option<Vec<PulseSample>>,
    /// `excited` (the default), `balanced` or `rest`.
    pub start: Option<String>,
    /// Every muscle held at this excitation (0…1) from neutral at rest.
    pub excitation: Option<f64>,
    /// A helmet at the skull's centre of mass, kg (a scenario's own, else
    /// none).
    pub helmet_kg: Option<f64>,
    /// s (a scenario's own, else [`DEFAULT_DURATION_S`]).
    pub duration_s: Option<f64>,
    /// The output step, s.
    pub dt_out_s: f64,
    /// The bushings' damping (the file's, 10 % of the stiffness in HYOID).
    pub damping: bool,
    /// The range limits (a CoordinateLimitForce on every coordinate).
    pub limits: bool,
    /// The limits' stiffness beyond each end, N·m per degree.
    pub limit_stiffness_nm_per_deg: Option<f64>,
    /// A head restraint: its backset and height, mm.
    pub restraint_mm: Option<(f64, f64)>,
}

impl Default for MotionSpec {
    fn default() -> MotionSpec {
        MotionSpec {
            scenario: None,
            half_sine: None,
            pulse: None,
            start: None,
            excitation: None,
            helmet_kg: None,
            duration_s: None,
            dt_out_s: 0.001,
            damping: true,
            limits: true,
            limit_stiffness_nm_per_deg: None,
            restraint_mm: None,
        }
    }
}

/// A half-sine pulse forward, checked.
///
/// Returns: it, or what is out of range.
pub fn half_sine_pulse(peak_g: f64, duration_s: f64) -> Result<Pulse<'static>, String> {
    if !(peak_g.is_finite() && peak_g.abs() <= MAX_PULSE_G && (0.001..=1.0).contains(&duration_s)) {
        return Err(format!(
            "a half-sine of {peak_g} G for {duration_s} s: give a peak within ±{MAX_PULSE_G} G and a duration from 1 ms to 1 s"
        ));
    }
    Ok(Pulse::HalfSine {
        peak_g,
        duration_s,
        axis: PulseAxis::Forward,
    })
}

impl MotionSpec {
    /// The pulse's request: a scenario's, or the first scenario's settings
    /// with this pulse, 0.3 s and no helmet.
    fn base(&self) -> Result<MotionRequest, String> {
        let pulse = match (&self.scenario, &self.pulse, self.half_sine) {
            (Some(name), None, None) => return MotionRequest::named(name),
            (Some(_), _, _) | (None, Some(_), Some(_)) => {
                return Err(
                    "give one of a scenario, a pulse table and a half-sine, not several".into(),
                )
            }
            (None, Some(samples), None) => PulseSource::Table(samples.clone()),
            (None, None, Some((p, d))) => PulseSource::Fixed(half_sine_pulse(p, d)?),
            (None, None, None) => PulseSource::Fixed(Pulse::None),
        };
        Ok(MotionRequest {
            scenario: None,
            pulse,
            duration_s: DEFAULT_DURATION_S,
            helmet_kg: 0.0,
            ..MotionRequest::of(&SCENARIOS[0])
        })
    }

    /// The request, every value checked.
    ///
    /// Returns: it, or an error naming the value to change.
    pub fn request(&self) -> Result<MotionRequest, String> {
        let mut r = self.base()?;
        if let Some(d) = self.duration_s {
            r.duration_s = d;
        }
        if let Some(h) = self.helmet_kg {
            if !(h.is_finite() && (0.0..=MAX_CHAIN_HELMET_KG).contains(&h)) {
                return Err(format!(
                    "a helmet of {h} kg: give one from 0 to {MAX_CHAIN_HELMET_KG} kg"
                ));
            }
            r.helmet_kg = h;
        }
        if let Some(s) = &self.start {
            r.start = Start::parse(s)
                .ok_or_else(|| format!("start {s:?}: write excited, balanced or rest"))?;
        }
        r.excitation = self.excitation;
        r.dt_out_s = self.dt_out_s;
        r.bushing_damping = self.damping;
        if let Some((backset_mm, height_mm)) = self.restraint_mm {
            let pad = HeadRestraint::new(backset_mm, height_mm);
            pad.check()
                .map_err(|e| format!("the head restraint: {e}"))?;
            r.restraint = Some(pad);
        }
        if !self.limits {
            r.limits = None;
        }
        if let (Some(k), Some(l)) = (self.limit_stiffness_nm_per_deg, r.limits.as_mut()) {
            if !(k.is_finite() && (0.0..=1000.0).contains(&k)) {
                return Err(format!(
                    "a limit stiffness of {k} N·m per degree: give one from 0 to 1000"
                ));
            }
            l.stiffness_nm_per_deg = k;
        }
        Ok(r)
    }
}
