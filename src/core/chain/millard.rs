//! Millard et al. (2013)'s active and passive force–length curves, as
//! OpenSim's `ActiveForceLengthCurve` and `FiberForceLengthCurve` build
//! them: quintic Bézier "corners" joined with matching slopes (Millard M,
//! Uchida T, Seth A, Delp SL, J Biomech Eng 135(2): 021005, 2013,
//! appendix). The active curve has five, from the muscle's minimum,
//! transition and maximum normalised fibre lengths, the shallow ascending
//! slope and the minimum value; the passive curve two, from the strains at
//! zero and at one normalised force, the stiffness at low force and at one
//! normalised force. Built once per muscle; evaluated by solving x(u) = l̃
//! for the Bézier parameter u (Newton, bisection-guarded).
//! tests/hyoid_statics.rs checks both against OpenSim's own curves.
//!
//! Layer: model (tests/layers.rs reads this line).

/// The curviness OpenSim's ActiveForceLengthCurve uses (not a property
/// of the file), scaled as OpenSim scales every curviness: 0.1 + 0.8 c.
const CURVINESS: f64 = 0.1 + 0.8 * 1.0;

/// One quintic Bézier segment: its control points in x, and both x and y
/// as power-basis coefficients (c0 + c1 u + … + c5 u⁵), computed once.
#[derive(Debug, Clone, Copy)]
struct Segment {
    x: [f64; 6],
    xc: [f64; 6],
    yc: [f64; 6],
}

/// The power-basis coefficients of a quintic Bézier with control points p.
fn power_basis(p: &[f64; 6]) -> [f64; 6] {
    // Row i: the coefficient of u^i from each control point (binomial
    // expansion of the Bernstein polynomials).
    const M: [[f64; 6]; 6] = [
        [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [-5.0, 5.0, 0.0, 0.0, 0.0, 0.0],
        [10.0, -20.0, 10.0, 0.0, 0.0, 0.0],
        [-10.0, 30.0, -30.0, 10.0, 0.0, 0.0],
        [5.0, -20.0, 30.0, -20.0, 5.0, 0.0],
        [-1.0, 5.0, -10.0, 10.0, -5.0, 1.0],
    ];
    let mut c = [0.0; 6];
    for (ci, row) in c.iter_mut().zip(&M) {
        *ci = row.iter().zip(p).map(|(m, p)| m * p).sum();
    }
    c
}

/// A polynomial and its derivative at u (Horner).
fn horner(c: &[f64; 6], u: f64) -> (f64, f64) {
    let mut v = c[5];
    let mut d = 0.0;
    for &ci in c[..5].iter().rev() {
        d = d * u + v;
        v = v * u + ci;
    }
    (v, d)
}

/// An active force–length curve: f(l̃), l̃ the fibre length over the
/// optimal fibre length.
#[derive(Debug, Clone)]
pub struct ActiveForceLength {
    segments: Vec<Segment>,
    x_min: f64,
    x_max: f64,
    y_low: f64,
}

/// The corner from (x0, y0) with slope dydx0 to (x1, y1) with slope
/// dydx1: both ends' control points on their tangent lines, towards where
/// the two lines meet (zero curvature at the ends).
fn corner(p0: (f64, f64, f64), p1: (f64, f64, f64), c: f64) -> Segment {
    let ((x0, y0, d0), (x1, y1, d1)) = (p0, p1);
    let xc = if (d0 - d1).abs() > 1e-12 {
        (y1 - y0 - x1 * d1 + x0 * d0) / (d0 - d1)
    } else {
        0.5 * (x0 + x1)
    };
    let yc = (xc - x1) * d1 + y1;
    let (xm0, ym0) = (x0 + c * (xc - x0), y0 + c * (yc - y0));
    let (xm1, ym1) = (x1 + c * (xc - x1), y1 + c * (yc - y1));
    let (x, y) = ([x0, xm0, xm0, xm1, xm1, x1], [y0, ym0, ym0, ym1, ym1, y1]);
    Segment {
        x,
        xc: power_basis(&x),
        yc: power_basis(&y),
    }
}

impl ActiveForceLength {
    /// Whether `[min, transition, max, shallow_slope, minimum]` make a
    /// curve: 0 ≤ min < transition < 0.95, max > 1.05, slope ≥ 0 and
    /// 0 ≤ minimum < 1, all finite (the loader and the importer both ask).
    pub fn valid_parameters(p: [f64; 5]) -> bool {
        let [x0, x1, x3, slope, low] = p;
        p.iter().all(|v| v.is_finite())
            && 0.0 <= x0
            && x0 < x1
            && x1 < 0.95
            && 1.05 < x3
            && slope >= 0.0
            && (0.0..1.0).contains(&low)
    }

    /// The curve of `[min, transition, max, shallow_slope, minimum]`
    /// (the file's `active_force_length`); optimal length 1.
    pub fn new(p: [f64; 5]) -> ActiveForceLength {
        let [x0, x1, x3, dydx, ylow] = p;
        let x2 = 1.0;
        let c = CURVINESS;
        // The half-width of the plateau, and the joins of the five
        // corners (OpenSim 4.6's construction, matched to its curve to
        // 1e-14 in tests/hyoid_statics.rs).
        let dx = 0.05 * x2;
        let xs = x2 - dx;
        let y1 = 1.0 - dydx * (xs - x1);
        let dydx01 = 1.25 * y1 / (x1 - x0);
        let (x01, y01) = (x0 + 0.5 * (x1 - x0), 0.5 * y1);
        let (x1s, y1s) = (x1 + 0.5 * (xs - x1), y1 + 0.5 * (1.0 - y1));
        let x23 = (x2 + dx) + 0.5 * (x3 - (x2 + dx));
        let dydx23 = -1.0 / ((x3 - dx) - (x2 + dx));
        let segments = vec![
            corner((x0, ylow, 0.0), (x01, y01, dydx01), c),
            corner((x01, y01, dydx01), (x1s, y1s, dydx), c),
            corner((x1s, y1s, dydx), (x2, 1.0, 0.0), c),
            corner((x2, 1.0, 0.0), (x23, 0.5, dydx23), c),
            corner((x23, 0.5, dydx23), (x3, ylow, 0.0), c),
        ];
        ActiveForceLength {
            segments,
            x_min: x0,
            x_max: x3,
            y_low: ylow,
        }
    }

    /// f at the normalised fibre length `l`: `minimum` outside the
    /// curve's span, 1 at l = 1.
    pub fn value(&self, l: f64) -> f64 {
        if !(l > self.x_min && l < self.x_max) {
            return self.y_low;
        }
        on_segments(&self.segments, l).unwrap_or(self.y_low)
    }
}

/// The curves' value at `l` on the segment whose x-span holds it (`None`
/// outside every segment).
fn on_segments(segments: &[Segment], l: f64) -> Option<f64> {
    let s = segments.iter().find(|s| l >= s.x[0] && l <= s.x[5])?;
    let (mut lo, mut hi) = (0.0, 1.0);
    let mut u = (l - s.x[0]) / (s.x[5] - s.x[0]);
    for _ in 0..40 {
        let (x, dx) = horner(&s.xc, u);
        let f = x - l;
        if f.abs() <= 4.0 * f64::EPSILON * l.abs().max(1.0) {
            break;
        }
        if f > 0.0 {
            hi = u;
        } else {
            lo = u;
        }
        let next = u - f / dx;
        u = if dx > 0.0 && next > lo && next < hi {
            next
        } else {
            0.5 * (lo + hi)
        };
    }
    Some(horner(&s.yc, u).0)
}

/// A passive fibre force–length curve: f(l̃), 0 up to the slack fibre
/// length, 1 at the strain of one normalised force, linear beyond.
#[derive(Debug, Clone)]
pub struct FiberForceLength {
    segments: Vec<Segment>,
    x_zero: f64,
    x_iso: f64,
    k_iso: f64,
}

impl FiberForceLength {
    /// OpenSim's default curve, which every HYOID 1.2 muscle has (its
    /// `FiberForceLengthCurve`s have "all properties at their default
    /// values"): strain 0 at zero force and 0.7 at one normalised force,
    /// stiffness 0.2 at low force and 2 / 0.7 at one normalised force,
    /// curviness 0.75 (OpenSim 4.6's values "in use").
    pub fn opensim_default() -> FiberForceLength {
        FiberForceLength::new(0.0, 0.7, 0.2, 2.0 / 0.7, 0.75)
    }

    /// The curve of the strains at zero and at one normalised force, the
    /// stiffness at low force and at one normalised force, and the
    /// curviness (0…1), as OpenSim's SmoothSegmentedFunctionFactory
    /// builds it.
    pub fn new(
        e_zero: f64,
        e_iso: f64,
        k_low: f64,
        k_iso: f64,
        curviness: f64,
    ) -> FiberForceLength {
        let c = 0.1 + 0.8 * curviness;
        let (x_zero, x_iso) = (1.0 + e_zero, 1.0 + e_iso);
        let dx = (0.1 / k_iso).min(0.1 * (x_iso - x_zero));
        let x_low = x_zero + dx;
        let x_foot = x_zero + 0.5 * (x_low - x_zero);
        let y_low = k_low * (x_low - x_foot);
        FiberForceLength {
            segments: vec![
                corner((x_zero, 0.0, 0.0), (x_low, y_low, k_low), c),
                corner((x_low, y_low, k_low), (x_iso, 1.0, k_iso), c),
            ],
            x_zero,
            x_iso,
            k_iso,
        }
    }

    /// f at the normalised fibre length `l`.
    pub fn value(&self, l: f64) -> f64 {
        if l <= self.x_zero {
            0.0
        } else if l >= self.x_iso {
            1.0 + self.k_iso * (l - self.x_iso)
        } else {
            on_segments(&self.segments, l).unwrap_or(0.0)
        }
    }
}

/// A force–velocity curve: f(ṽ), ṽ the fibre's lengthening velocity over
/// its maximum contraction velocity (−1 shortening at v_max, 0 isometric,
/// +1 lengthening at v_max), as OpenSim's `ForceVelocityCurve` builds it
/// (SmoothSegmentedFunctionFactory::createFiberForceVelocityCurve): four
/// corners through (−1, 0), (−0.9, ·), (0, 1), (0.9, ·) and (1, f_max E),
/// linear with the end slopes beyond ±1.
#[derive(Debug, Clone)]
pub struct ForceVelocity {
    segments: Vec<Segment>,
    slope_concentric: f64,
    slope_eccentric: f64,
    eccentric_max: f64,
}

impl ForceVelocity {
    /// Whether the file's eight `force_velocity` values make a curve, by
    /// OpenSim's own checks (0 ≤ dydxC < 1, dydxC < dydxNearC ≤ 1,
    /// dydxIso > 1, 0 ≤ dydxE ≤ dydxNearE < fmaxE − 1, fmaxE > 1, both
    /// curvinesses within 0…1).
    pub fn valid_parameters(p: [f64; 8]) -> bool {
        let [c, near_c, iso, e, near_e, fmax, cc, ce] = p;
        p.iter().all(|v| v.is_finite())
            && fmax > 1.0
            && (0.0..1.0).contains(&c)
            && near_c > c
            && near_c <= 1.0
            && iso > 1.0
            && e >= 0.0
            && e < fmax - 1.0
            && near_e >= e
            && near_e < fmax - 1.0
            && (0.0..=1.0).contains(&cc)
            && (0.0..=1.0).contains(&ce)
    }

    /// The curve of `[dydxC, dydxNearC, dydxIso, dydxE, dydxNearE, fmaxE,
    /// concentric curviness, eccentric curviness]` (the file's
    /// `force_velocity`).
    pub fn new(p: [f64; 8]) -> ForceVelocity {
        let [dc, dnc, diso, de, dne, fmax, cc, ce] = p;
        let (cc, ce) = (0.1 + 0.8 * cc, 0.1 + 0.8 * ce);
        let (xc, yc) = (-1.0, 0.0);
        let xnc = -0.9;
        let ync = yc + 0.5 * dnc * (xnc - xc) + 0.5 * dc * (xnc - xc);
        let (xe, ye) = (1.0, fmax);
        let xne = 0.9;
        let yne = ye + 0.5 * dne * (xne - xe) + 0.5 * de * (xne - xe);
        ForceVelocity {
            segments: vec![
                corner((xc, yc, dc), (xnc, ync, dnc), cc),
                corner((xnc, ync, dnc), (0.0, 1.0, diso), cc),
                corner((0.0, 1.0, diso), (xne, yne, dne), ce),
                corner((xne, yne, dne), (xe, ye, de), ce),
            ],
            slope_concentric: dc,
            slope_eccentric: de,
            eccentric_max: fmax,
        }
    }

    /// f at the normalised fibre velocity `v`.
    pub fn value(&self, v: f64) -> f64 {
        if v <= -1.0 {
            self.slope_concentric * (v + 1.0)
        } else if v >= 1.0 {
            self.eccentric_max + self.slope_eccentric * (v - 1.0)
        } else {
            on_segments(&self.segments, v).unwrap_or(1.0)
        }
    }
}
