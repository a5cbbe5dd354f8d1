//! Narrowing a box with the two equations that fix one coordinate from the others: N (a unit
//! quaternion, q_i^2 = 1 - sum of the other squares) and the leg-sum identity E
//! (3 z^2 = (a + 2b) - Q(q)).
//!
//! Every real solution in a box X lies in `narrow(X)`, so a test that holds on the narrowed box
//! holds for the solutions in X. Certificates record such leaves without the cut slabs (the
//! checker redoes the same fixed procedure, see docs/certificates.md), which removes most of the
//! leaves a search would otherwise write: on {N = 0, E = 0} the search is really a search in two
//! coordinates. The procedure is fixed by the schema: `NARROW_PASSES` passes of
//! (z by E, then q_1, q_2, q_3 by N, each with the coordinates already narrowed).

use super::compiled::{Box4, NV};
use super::system::SearchSystem;
use crate::interval::F64I;

/// Number of passes of the narrowing (part of the certificate schema rps3/dkp/3).
pub const NARROW_PASSES: usize = 2;

/// The narrowed box, and for each coordinate whether its solutions avoid a neighbourhood of 0
/// (the square's lower bound is positive), in which case splitting at 0 separates two branches.
pub struct Narrowed {
    pub bx: Box4,
    pub gap_at_zero: [bool; NV],
}

/// X_d intersected with {x : x^2 in t}; None when empty. Also says whether t's lower bound is
/// positive (0 is not a possible value).
fn intersect_signed_sqrt(x: F64I, t: F64I) -> Option<(F64I, bool)> {
    let s = t.sqrt()?;
    let pos = x.intersect(s);
    let neg = x.intersect(s.neg());
    let r = match (pos, neg) {
        (Some(p), Some(n)) => p.hull(n),
        (Some(p), None) => p,
        (None, Some(n)) => n,
        (None, None) => return None,
    };
    Some((r, s.lo > 0.0))
}

/// The narrowing of `bx` (None: no solution of N = E = 0 in the box).
pub fn narrow(sys: &SearchSystem, bx: &Box4) -> Option<Narrowed> {
    let mut b = *bx;
    let mut gap = [false; NV];
    for _ in 0..NARROW_PASSES {
        // z by E: 3 z^2 = -(Q(q) - (a + 2b)).
        // powers of the one or two unknowns Q depends on only
        let t = sys.sum_rest.eval(&super::compiled::PowerTable::new(&b, &sys.sum_rest.maxdeg())).neg().div_pos(3.0);
        let (z, g) = intersect_signed_sqrt(b[0], t)?;
        b[0] = z;
        gap[0] = g;
        // each quaternion coordinate by N (squares kept up to date: the same values as
        // squaring again, computed once per coordinate change).
        let mut sq = [F64I::ZERO; NV];
        for j in 1..NV {
            sq[j] = b[j].sqr();
        }
        for i in 1..NV {
            let mut t = F64I::ONE;
            for j in 1..NV {
                if j != i {
                    t = t.sub(sq[j]);
                }
            }
            let (q, g) = intersect_signed_sqrt(b[i], t)?;
            b[i] = q;
            sq[i] = q.sqr();
            gap[i] = g;
        }
    }
    Some(Narrowed { bx: b, gap_at_zero: gap })
}

/// A short dyadic rational strictly inside (lo, hi), as close to the midpoint as a few bits allow
/// (short split points keep certificates small and fast to write and to check).
pub fn short_point_inside(lo: f64, hi: f64) -> Option<f64> {
    if !(lo < hi) || !lo.is_finite() || !hi.is_finite() {
        return None;
    }
    let w = hi - lo;
    let mid = 0.5 * lo + 0.5 * hi;
    // step 2^k with about 1/8 of the width: the rounded midpoint stays within (lo, hi).
    // 2^floor(log2(w / 8)) from the exponent bits (w / 8 is a positive normal number here)
    let w8 = w / 8.0;
    let mut step = if w8.is_normal() { f64::from_bits(w8.to_bits() & 0xfff0_0000_0000_0000) } else { 2f64.powi(w8.log2().floor() as i32) };
    for _ in 0..4 {
        if step > 0.0 && step.is_finite() {
            let p = (mid / step).round() * step;
            if lo < p && p < hi {
                return Some(p);
            }
        }
        step *= 0.5;
    }
    if lo < mid && mid < hi { Some(mid) } else { None }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn short_points_are_inside_and_short() {
        for &(lo, hi) in &[(0.1, 0.3), (-1.0, 1.0), (2.8123456, 2.8123459), (-3.0, -2.999), (0.0, 1e-9)] {
            let p = short_point_inside(lo, hi).unwrap();
            assert!(lo < p && p < hi, "{lo} {hi} {p}");
            // a multiple of a power of two at most a sixteenth of the width: a short dyadic
            let step = 2f64.powi(((hi - lo) / 16.0).log2().floor() as i32);
            assert_eq!((p / step).fract(), 0.0, "{lo} {hi} {p}");
        }
        assert_eq!(short_point_inside(-1.0, 1.0), Some(0.0));
        assert!(short_point_inside(1.0, 1.0).is_none());
    }
    #[test]
    fn signed_sqrt_keeps_both_branches_and_drops_the_impossible() {
        let (r, g) = intersect_signed_sqrt(F64I::new(-1.0, 1.0), F64I::new(0.25, 0.36)).unwrap();
        assert!(r.lo <= -0.5 && r.hi >= 0.6 - 1e-12 && r.lo >= -0.61 && g);
        let (r, _) = intersect_signed_sqrt(F64I::new(0.0, 1.0), F64I::new(0.25, 0.36)).unwrap();
        assert!(r.lo <= 0.5 && r.lo >= 0.49 && r.hi >= 0.6 - 1e-12);
        assert!(intersect_signed_sqrt(F64I::new(0.7, 1.0), F64I::new(0.25, 0.36)).is_none());
        assert!(intersect_signed_sqrt(F64I::new(-1.0, 1.0), F64I::new(-2.0, -1.0)).is_none());
    }
}
