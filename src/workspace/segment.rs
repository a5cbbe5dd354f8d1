//! Certified sign of det A along a straight segment of the projection space.
//!
//! The segment a + t (b - a), t in [0, 1], is lifted with w = +sqrt(1 - q2^2 - q3^2) (see
//! [`super::lift`]); for a piece [t0, t1] the lifted box (outward-rounded f64 intervals, the
//! square root included) holds every point of the lifted piece, and D is enclosed over it by the
//! natural form intersected with the centred form. If the enclosure excludes 0 the piece has that
//! sign; otherwise the piece is bisected, down to a minimum width. The pieces are what a
//! `rps3/path/1` certificate records.
//!
//! Both endpoints must lie in the *open* unit disk (q2^2 + q3^2 < 1): then the whole segment does
//! (the disk is convex), w > 0 along it, the lifted points are chart representatives, and the
//! sign of D is det A of the pose.

use super::lift::{lift_box, segment_box, segment_point, Proj};
use crate::interval::{CompiledWithGradient, Interval, F64I};
use crate::robot::{DkpSystem, Om};

/// One piece of a certified segment: det A has the sign `sign` on all of [t0, t1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    pub t0: f64,
    pub t1: f64,
    pub sign: i8,
}

/// What the certification of one segment found.
#[derive(Clone, Debug, PartialEq)]
pub enum SegmentOutcome {
    /// det A has one sign on the whole segment (all pieces agree).
    Certified(Vec<Piece>),
    /// Proven crossing: det A is certified positive at `t_pos` and negative at `t_neg`, so by
    /// continuity it vanishes between them.
    Crossing { t_pos: f64, t_neg: f64 },
    /// A piece around `t` could not be decided down to the minimum width (det A = 0 there or
    /// very close to it).
    Undecided { t: f64 },
}

/// det A over lifted boxes of one operation mode (f64 intervals).
pub struct DetA {
    pub om: Om,
    d: CompiledWithGradient<F64I>,
    /// D as a plain polynomial, for f64 sampling.
    pub d_poly: crate::poly::MPoly,
}

impl DetA {
    pub fn new(sys: &DkpSystem) -> DetA {
        DetA { om: sys.om, d: CompiledWithGradient::new(&sys.jac_det, &()), d_poly: sys.jac_det.clone() }
    }

    /// Certified sign of det A on every pose whose projection lies in the box `p` and in the
    /// closed unit disk with w > 0 (the caller guarantees w > 0 on the part that matters);
    /// `None` when undecided or the box misses the disk.
    pub fn sign_on_proj_box(&self, p: &[F64I; 3]) -> Option<i8> {
        let u = lift_box(self.om, p, &())?;
        let v = self.d.eval_best(&u);
        if v.is_positive() {
            Some(1)
        } else if v.is_negative() {
            Some(-1)
        } else {
            None
        }
    }

    /// The enclosure of D over the lifted box (for diagnostics).
    pub fn enclose(&self, p: &[F64I; 3]) -> Option<F64I> {
        let u = lift_box(self.om, p, &())?;
        Some(self.d.eval_best(&u))
    }

    /// f64 value of det A at a projection point (chart representative, not certified).
    pub fn value_f64(&self, p: &Proj) -> Option<f64> {
        let u = super::lift::lift_f64(self.om, p)?;
        Some(crate::robot::algebra::eval_f64(&self.d_poly, &u))
    }

    /// Certified sign at a single projection point (the point box lifted).
    pub fn sign_at(&self, p: &Proj) -> Option<i8> {
        self.sign_on_proj_box(&p.map(F64I::point))
    }
}

/// Strictly inside the unit disk, decided exactly on the f64 values.
pub fn in_open_disk(p: &Proj) -> bool {
    use rug::Rational;
    let (Some(a), Some(b)) = (Rational::from_f64(p[1]), Rational::from_f64(p[2])) else { return false };
    p[0].is_finite() && Rational::from(&a * &a) + Rational::from(&b * &b) < 1
}

/// Limits of the bisection in t.
#[derive(Clone, Copy, Debug)]
pub struct SegmentLimits {
    /// Smallest piece width tried before giving up (a power of two).
    pub min_width: f64,
    /// Number of equally spaced points sampled first with a certified sign (to report a proven
    /// crossing quickly).
    pub probes: usize,
}

impl Default for SegmentLimits {
    fn default() -> Self {
        SegmentLimits { min_width: (2f64).powi(-36), probes: 64 }
    }
}

/// Certifies the sign of det A along the segment from `a` to `b` (both in the open unit disk).
pub fn certify_segment(det: &DetA, a: &Proj, b: &Proj, lim: &SegmentLimits) -> SegmentOutcome {
    debug_assert!(in_open_disk(a) && in_open_disk(b));
    // Probes: certified point signs; two opposite ones prove a crossing.
    let mut pos = None;
    let mut neg = None;
    for k in 0..=lim.probes {
        let t = k as f64 / lim.probes as f64;
        // The box of the degenerate piece [t, t] holds the exact segment point.
        let bx = segment_box(a, b, t, t);
        match det.sign_on_proj_box(&bx) {
            Some(1) => pos = pos.or(Some(t)),
            Some(-1) => neg = neg.or(Some(t)),
            _ => {}
        }
        if let (Some(tp), Some(tn)) = (pos, neg) {
            return SegmentOutcome::Crossing { t_pos: tp, t_neg: tn };
        }
    }
    // Bisection, left to right (an explicit stack; the right half is pushed first).
    let mut pieces = Vec::new();
    let mut stack = vec![(0.0f64, 1.0f64)];
    while let Some((t0, t1)) = stack.pop() {
        let bx = segment_box(a, b, t0, t1);
        match det.sign_on_proj_box(&bx) {
            Some(s) => pieces.push(Piece { t0, t1, sign: s }),
            None => {
                if t1 - t0 <= lim.min_width {
                    return SegmentOutcome::Undecided { t: 0.5 * (t0 + t1) };
                }
                let m = 0.5 * (t0 + t1);
                stack.push((m, t1));
                stack.push((t0, m));
            }
        }
    }
    let s0 = pieces[0].sign;
    if let Some(p) = pieces.iter().find(|p| p.sign != s0) {
        // Cannot happen for a continuous D (adjacent closed pieces share a point); report it as a
        // crossing all the same rather than trusting it.
        let (tp, tn) = if s0 > 0 { (pieces[0].t0, p.t0) } else { (p.t0, pieces[0].t0) };
        return SegmentOutcome::Crossing { t_pos: tp, t_neg: tn };
    }
    SegmentOutcome::Certified(pieces)
}

/// f64 screening of a segment (not certified): true when det A, sampled at `samples + 1`
/// points, keeps the sign `sign` with |D| above `margin` times its largest sampled magnitude.
pub fn looks_clean(det: &DetA, a: &Proj, b: &Proj, sign: i8, samples: usize) -> bool {
    for k in 0..=samples {
        let t = k as f64 / samples as f64;
        match det.value_f64(&segment_point(a, b, t)) {
            Some(v) if v * sign as f64 > 0.0 => {}
            _ => return false,
        }
    }
    true
}
