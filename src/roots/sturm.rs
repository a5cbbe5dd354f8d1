//! Sturm sequences: counts of distinct real roots in an interval.
//!
//! The obvious, slower method: a remainder sequence whose members are the negated remainders
//! up to *positive* factors (so only contents, never signs, are divided out), then divided by
//! its last member (the gcd of `f` and `f'`) so repeated roots are handled. The sign-variation
//! count is Sturm's: `V(a) - V(b)` distinct real roots in `(a, b]`. Used in tests against
//! `isolate_descartes`.

use crate::poly::upoly::UPoly;
use rug::ops::Pow;
use rug::{Integer, Rational};
use std::cmp::Ordering;

/// Sturm sequence of a nonzero polynomial, with the gcd of `f` and `f'` divided out.
///
/// Computed from the subresultant PRS (exact divisions by known factors, no coefficient gcds)
/// with the sign of each member fixed so it is the negated remainder up to a positive factor.
/// `sturm_sequence_primitive` is the plainer version it is tested against.
pub fn sturm_sequence(f: &UPoly) -> Vec<UPoly> {
    assert!(!f.is_zero(), "sturm_sequence of the zero polynomial");
    let d = f.derivative();
    if d.is_zero() {
        return vec![f.clone()];
    }
    // r: subresultant PRS; sgn: +1/-1 with sgn[i] * r[i] the Sturm member.
    let mut r = vec![f.clone(), d];
    let mut sgn: Vec<i32> = vec![1, 1];
    let one = Integer::from(1);
    let mut psi = Integer::from(-1);
    let mut i = 1;
    loop {
        let (a, b) = (&r[i - 1], &r[i]);
        let di = a.degree().unwrap_or(0) - b.degree().unwrap_or(0);
        let beta = if i == 1 {
            if (di + 1) % 2 == 0 { one.clone() } else { Integer::from(-1) }
        } else {
            // psi_i = (-lc(r_{i-1}))^{d_{i-1}} / psi_{i-1}^{d_{i-1} - 1}
            let dprev = r[i - 2].degree().unwrap_or(0) - a.degree().unwrap_or(0);
            let g = Integer::from(-a.leading_coeff().cloned().unwrap_or_default());
            let num = Integer::from(Pow::pow(&g, dprev as u32));
            psi = if dprev == 0 {
                Integer::from(&num * &psi)
            } else {
                let den = Integer::from(Pow::pow(&psi, (dprev - 1) as u32));
                num.div_exact(&den)
            };
            // beta_i = -lc(r_{i-1}) * psi_i^{d_i}
            Integer::from(&g * Integer::from(Pow::pow(&psi, di as u32)))
        };
        let p = a.pseudo_rem(b);
        if p.is_zero() {
            break;
        }
        let next = UPoly::from_coeffs(
            p.coeffs().iter().map(|x| Integer::from(x.div_exact_ref(&beta))).collect(),
        );
        debug_assert!(p.coeffs().iter().all(|c| c.is_divisible(&beta)));
        let lc_b_neg = b.leading_coeff().map_or(false, |c| *c < 0);
        let mut s = -sgn[i - 1];
        if beta < 0 {
            s = -s;
        }
        if lc_b_neg && (di + 1) % 2 == 1 {
            s = -s;
        }
        r.push(next);
        sgn.push(s);
        i += 1;
    }
    let mut seq: Vec<UPoly> =
        r.into_iter().zip(sgn).map(|(p, s)| if s < 0 { -p } else { p }).collect();
    let last = seq.last().cloned().unwrap_or_else(UPoly::one).primitive_part();
    if !last.is_constant() {
        seq = seq
            .iter()
            .map(|s| s.div_exact(&last).expect("the last Sturm member divides every member"))
            .collect();
    }
    seq
}

/// Sturm sequence by the primitive remainder sequence (coefficient gcds after each step):
/// slower, obviously right; same sign pattern as `sturm_sequence` up to positive factors.
pub fn sturm_sequence_primitive(f: &UPoly) -> Vec<UPoly> {
    assert!(!f.is_zero(), "sturm_sequence of the zero polynomial");
    let mut seq = vec![f.clone()];
    let d = f.derivative();
    if d.is_zero() {
        return seq;
    }
    seq.push(d);
    loop {
        let n = seq.len();
        let (a, b) = (&seq[n - 2], &seq[n - 1]);
        let delta = a.degree().unwrap_or(0) - b.degree().unwrap_or(0);
        let r = a.pseudo_rem(b);
        if r.is_zero() {
            break;
        }
        // prem = lc(b)^(delta+1) * rem; the Sturm member is -rem times a positive factor.
        let lc_neg = b.leading_coeff().map_or(false, |c| *c < 0);
        let factor_negative = lc_neg && (delta + 1) % 2 == 1;
        let mut next = if factor_negative { r } else { -r };
        let c = next.content();
        if c > 1 {
            next = UPoly::from_coeffs(
                next.coeffs().iter().map(|x| Integer::from(x.div_exact_ref(&c))).collect(),
            );
        }
        seq.push(next);
    }
    let last = seq.last().cloned().unwrap_or_else(UPoly::one).primitive_part();
    if !last.is_constant() {
        seq = seq
            .iter()
            .map(|s| s.div_exact(&last).expect("the last Sturm member divides every member"))
            .collect();
    }
    seq
}

fn variations(signs: impl Iterator<Item = Ordering>) -> usize {
    let mut last = Ordering::Equal;
    let mut v = 0;
    for s in signs {
        if s != Ordering::Equal {
            if last != Ordering::Equal && s != last {
                v += 1;
            }
            last = s;
        }
    }
    v
}

/// Sign variations of the sequence at a rational point.
pub fn sturm_variations_at(seq: &[UPoly], x: &Rational) -> usize {
    variations(seq.iter().map(|s| s.sign_at(x)))
}

/// Sign variations at `+infinity` (`positive = true`) or `-infinity`.
pub fn sturm_variations_at_infinity(seq: &[UPoly], positive: bool) -> usize {
    variations(seq.iter().map(|s| {
        let lc = s.leading_coeff().map_or(Ordering::Equal, |c| c.cmp0());
        let odd = s.degree().unwrap_or(0) % 2 == 1;
        if !positive && odd {
            lc.reverse()
        } else {
            lc
        }
    }))
}

/// Number of distinct real roots of nonzero `f` in the half-open interval `(lo, hi]`.
///
/// # Examples
///
/// Chebyshev T_5 = 16x^5 - 20x^3 + 5x has its five roots cos((2k - 1) pi / 10) in (-1, 1),
/// two of them in (1/10, 1]:
///
/// ```
/// use rps3::poly::upoly::UPoly;
/// use rps3::roots::{count_real_roots_sturm, count_roots_sturm};
/// use rug::Rational;
///
/// let t5 = UPoly::from_i64s(&[0, 5, 0, -20, 0, 16]);
/// assert_eq!(count_real_roots_sturm(&t5), 5);
/// assert_eq!(count_roots_sturm(&t5, &Rational::from(-1), &Rational::from(1)), 5);
/// assert_eq!(count_roots_sturm(&t5, &Rational::from((1, 10)), &Rational::from(1)), 2);
/// ```
pub fn count_roots_sturm(f: &UPoly, lo: &Rational, hi: &Rational) -> usize {
    if lo >= hi {
        return 0;
    }
    let seq = sturm_sequence(f);
    sturm_variations_at(&seq, lo) - sturm_variations_at(&seq, hi)
}

/// Number of distinct real roots of nonzero `f`.
pub fn count_real_roots_sturm(f: &UPoly) -> usize {
    let seq = sturm_sequence(f);
    sturm_variations_at_infinity(&seq, false) - sturm_variations_at_infinity(&seq, true)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Subresultant and primitive Sturm sequences agree up to positive factors.
    #[test]
    fn subresultant_sturm_matches_primitive() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % 41) as i64 - 20
        };
        for trial in 0..300 {
            let deg = 1 + trial % 12;
            let mut c: Vec<i64> = (0..=deg).map(|_| rnd()).collect();
            if trial % 3 == 0 {
                c[1] = 0; // sparse cases give degree gaps
                if deg > 3 { c[2] = 0; }
            }
            let mut f = UPoly::from_i64s(&c);
            if trial % 5 == 0 {
                f = &f * &f; // repeated roots
            }
            if f.is_constant() {
                continue;
            }
            let a = sturm_sequence(&f);
            let b = sturm_sequence_primitive(&f);
            assert_eq!(a.len(), b.len(), "{f}");
            for (x, y) in a.iter().zip(b.iter()) {
                assert_eq!(x.primitive_part(), y.primitive_part(), "{f}");
                assert_eq!(x.leading_coeff().map(|c| c.cmp0()), y.leading_coeff().map(|c| c.cmp0()), "{f}");
            }
        }
    }
}
