//! Lengths outside what the f64 search can represent: answered exactly when two legs cannot
//! close (`robot::reach`), otherwise not attempted.
//!
//! Why: the search evaluates polynomials of degree up to 8 in the lengths in f64; at lengths of
//! 10^40 they overflow and the search only burns its box budget (`rps3 solve --rho 1e300,3,3`
//! used to run 400,000 boxes for 2 s and end undecided). Such inputs are decided before any
//! search: either two legs differ by more than the triangles' sides between them (no pose, a
//! certificate of schema [`REACH_SCHEMA`] that `rps3 verify` re-checks exactly), or the input is
//! outside the supported range and `rps3 solve` refuses it (exit 2) with [`out_of_range`]'s line.

use crate::cert::DkpClaim;
use crate::robot::reach::separated_legs;
use crate::robot::{Design, Om};
use rug::{Integer, Rational};

/// Schema of the exact "no pose: two legs cannot close" certificate (checked by `verify::range`).
pub use crate::cert::reach::REACH_SCHEMA;

/// Decimal exponent of the largest length (g, h or rho_i) the search takes: 10^30. Up to there
/// the search's f64 polynomials stay far below f64::MAX (degree 8: 10^240); at 10^40 the unit
/// robot's Table 1 point scaled up no longer decides.
pub const MAX_LENGTH_EXP10: u32 = 30;

pub use crate::cert::reach::ReachCertificate;


/// An exact rational in the shortest form `robot::parse_positive_rational` reads back:
/// `m e k` for integers with many trailing zeros and for m / 10^k, else `p` or `p/q`. Keeps
/// 10^300 at five characters (a certificate's numbers are limited to 400 digits).
pub fn compact_exact(r: &Rational) -> String {
    let (n, d) = (r.numer(), r.denom());
    let ten = Integer::from(10);
    if *d == 1 {
        let mut m = n.clone();
        let mut k = 0u32;
        while m != 0 && m.is_divisible(&ten) {
            m /= 10;
            k += 1;
        }
        return if k >= 4 { format!("{m}e{k}") } else { n.to_string() };
    }
    let mut rest = d.clone();
    let mut k = 0u32;
    while rest.is_divisible(&ten) {
        rest /= 10;
        k += 1;
    }
    if rest == 1 && k >= 4 {
        format!("{n}e-{k}")
    } else {
        r.to_string()
    }
}

/// The line `rps3 solve` refuses with when a length is above 10^[`MAX_LENGTH_EXP10`] (and no
/// two legs are too different to close); None when every length is in range.
pub fn out_of_range(design: &Design, rho: &[Rational; 3]) -> Option<String> {
    let max = Rational::from(Integer::from(Integer::u_pow_u(10, MAX_LENGTH_EXP10)));
    let named = [("g", &design.g), ("h", &design.h), ("rho1", &rho[0]), ("rho2", &rho[1]), ("rho3", &rho[2])];
    let (name, v) = named.into_iter().find(|(_, v)| **v > max)?;
    Some(format!(
        "{name} = {} is outside the supported range: the search takes lengths g, h, rho_i up to 1e{MAX_LENGTH_EXP10}; \
         larger ones are answered only when two legs cannot close (|rho_i - rho_j| > sqrt3 (g + h))",
        compact_exact(v)
    ))
}

/// The reach certificate of one mode, when two legs cannot close.
pub fn reach_certificate(design: &Design, om: Om, rho: &[Rational; 3]) -> Option<ReachCertificate> {
    let (i, j) = separated_legs(design, rho)?;
    Some(ReachCertificate {
        schema: REACH_SCHEMA.to_string(),
        g: compact_exact(&design.g),
        h: compact_exact(&design.h),
        rho: std::array::from_fn(|k| compact_exact(&rho[k])),
        om: om.number(),
        legs: [i + 1, j + 1],
        claim: DkpClaim { real_solutions: 0, poses: 0 },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::parse_positive_rational;

    #[test]
    fn compact_forms_read_back_exactly() {
        for s in ["1e300", "3", "81/25", "1e-400", "12345e67", "1000", "7/3000000"] {
            let r = parse_positive_rational(s).unwrap();
            let c = compact_exact(&r);
            assert_eq!(parse_positive_rational(&c).unwrap(), r, "{s} -> {c}");
            assert!(c.len() <= 12, "{s} -> {c}");
        }
        assert_eq!(compact_exact(&parse_positive_rational("1e300").unwrap()), "1e300");
    }

    #[test]
    fn range_names_the_first_length_above_it() {
        let p = |s: &str| parse_positive_rational(s).unwrap();
        let d = Design::unit();
        assert_eq!(out_of_range(&d, &[p("1e30"), p("3"), p("3")]), None);
        let msg = out_of_range(&d, &[p("3"), p("1e31"), p("3")]).unwrap();
        assert!(msg.starts_with("rho2 = 1e31 is outside the supported range"), "{msg}");
        assert!(reach_certificate(&d, Om::One, &[p("3"), p("1e31"), p("3")]).is_some());
        assert!(reach_certificate(&d, Om::One, &[p("1e31"), p("1e31"), p("1e31")]).is_none());
    }
}
