//! Rational sample points: a rational strictly between two rationals, and a rational length
//! rho whose square lies strictly between two rationals (cells are computed in u = rho^2, the
//! DKP is solved at rational rho).

use rug::Rational;

/// A simple rational strictly inside `(a, b)` (`a < b`): the one with the smallest denominator
/// among a few tries near the midpoint, else the midpoint.
pub fn rational_between(a: &Rational, b: &Rational) -> Rational {
    assert!(a < b, "rational_between: empty interval");
    let mid = Rational::from(a + b) / 2u32;
    for den in [1u32, 2, 4, 5, 8, 10, 16, 20, 25, 32, 50, 64, 100, 128, 200, 256, 500, 1000] {
        // the multiple of 1/den nearest to mid
        let scaled = Rational::from(&mid * den);
        let c = scaled.round() / den;
        if a < &c && &c < b {
            return c;
        }
    }
    mid
}

/// The rational of smallest denominator (then smallest numerator) in the closed `[x, y]`,
/// `0 <= x <= y`: the Stern-Brocot / continued-fraction descent. Why: a sample's height is what
/// every later step pays for (the DV slice at a sample rho1 has coefficients of that size), and
/// the simplest rational of an interval is far shorter than its midpoint.
pub fn simplest_in(x: &Rational, y: &Rational) -> Rational {
    assert!(*x >= 0 && x <= y, "simplest_in: need 0 <= x <= y");
    let n = x.clone().floor();
    if n == *x {
        return n;
    }
    let n1 = Rational::from(&n + 1u32);
    if n1 <= *y {
        return n1;
    }
    // x and y have the same integer part n: n + 1 / simplest(1 / (y - n), 1 / (x - n))
    let inner = simplest_in(&Rational::from(Rational::from(y - &n).recip()), &Rational::from(Rational::from(x - &n).recip()));
    n + inner.recip()
}

/// A short rational rho > 0 with `a < rho^2 < b` (`0 <= a < b`): the simplest rational between
/// rational bounds strictly inside (sqrt a, sqrt b), taken from the middle half of that range
/// so that the sample keeps away from both ends.
pub fn rational_sqrt_simplest(a: &Rational, b: &Rational) -> Rational {
    assert!(a < b && *a >= 0, "rational_sqrt_simplest: need 0 <= a < b");
    let quarter = Rational::from(Rational::from(b - a) / 4u32);
    let (a2, b2) = (Rational::from(a + &quarter), Rational::from(b - &quarter));
    // n / s > sqrt(a2) and m / s < sqrt(b2) by integer square roots, s = 2^k, k grown until
    // the two are well apart
    let mut k = 8u32;
    loop {
        let s2 = rug::Integer::from(1) << (2 * k);
        let floor_sqrt = |r: &Rational| -> rug::Integer { Rational::from(r * &s2).floor().numer().clone().sqrt() };
        let n = floor_sqrt(&a2) + 1u32;
        let mut m = floor_sqrt(&b2);
        if Rational::from(&m * &m) >= Rational::from(&b2 * &s2) {
            m -= 1u32;
        }
        // room for a short rational: at least 2^8 grid points between the bounds
        if m > rug::Integer::from(&n + 256u32) {
            let s = rug::Integer::from(1) << k;
            return simplest_in(&Rational::from((n, s.clone())), &Rational::from((m, s)));
        }
        k += 8;
    }
}

/// A rational rho > 0 with `a < rho^2 < b` (`0 <= a < b`), preferring short numbers near
/// sqrt((a + b) / 2).
pub fn rational_sqrt_between(a: &Rational, b: &Rational) -> Rational {
    assert!(a < b && *a >= 0, "rational_sqrt_between: need 0 <= a < b");
    let inside = |r: &Rational| {
        let s = Rational::from(r * r);
        a < &s && &s < b
    };
    let mid = Rational::from(a + b) / 2u32;
    let approx = mid.to_f64().sqrt();
    for den in [1u32, 2, 4, 5, 8, 10, 16, 20, 25, 32, 50, 64, 100, 128, 200, 256, 500, 1000, 1024, 4096, 10000] {
        let n = (approx * den as f64).round();
        if n.is_finite() && n > 0.0 {
            if let Some(c) = Rational::from_f64(n) {
                let c = c / den;
                if inside(&c) {
                    return c;
                }
            }
        }
    }
    // bisection on rho in [sqrt(a), sqrt(b)] (always ends: the target interval has interior)
    let mut lo = Rational::new();
    let mut hi = if *b > 1 { b.clone() } else { Rational::from(1) };
    loop {
        let m = Rational::from(&lo + &hi) / 2u32;
        let s = Rational::from(&m * &m);
        if s <= *a {
            lo = m;
        } else if s >= *b {
            hi = m;
        } else {
            return m;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::from((n, d))
    }

    #[test]
    fn between_is_strict_and_short() {
        assert_eq!(rational_between(&q(0, 1), &q(2, 1)), q(1, 1));
        let hi = q(1, 3) + q(1, 1_000_000_000);
        let r = rational_between(&q(1, 3), &hi);
        assert!(r > q(1, 3) && r < hi);
    }

    #[test]
    fn sqrt_between_squares_inside() {
        for (a, b) in [(q(0, 1), q(1, 1)), (q(8, 1), q(10, 1)), (q(2, 1), q(2, 1) + q(1, 1 << 40)), (q(35, 1), q(36, 1))] {
            let r = rational_sqrt_between(&a, &b);
            let s = Rational::from(&r * &r);
            assert!(a < s && s < b, "{r} for ({a}, {b})");
        }
        assert_eq!(rational_sqrt_between(&q(8, 1), &q(10, 1)), q(3, 1));
    }

    #[test]
    fn simplest_rationals() {
        assert_eq!(simplest_in(&q(1, 3), &q(1, 2)), q(1, 2));
        assert_eq!(simplest_in(&q(3, 10), &q(4, 10)), q(1, 3));
        assert_eq!(simplest_in(&q(7, 4), &q(7, 4)), q(7, 4));
        assert_eq!(simplest_in(&q(314, 100), &q(315, 100)), q(22, 7));
        for (a, b) in [(q(8, 1), q(10, 1)), (q(9, 1), q(9, 1) + q(1, 1 << 50)), (q(0, 1), q(1, 1 << 30))] {
            let r = rational_sqrt_simplest(&a, &b);
            let s = Rational::from(&r * &r);
            assert!(a < s && s < b, "{r} for ({a}, {b})");
        }
        // a tiny gap next to 9: far shorter than the bisection's dyadic sample
        let r = rational_sqrt_simplest(&q(9, 1), &(q(9, 1) + q(1, 1_000_000)));
        assert!(r.denom().significant_bits() <= 24, "{r}");
    }
}
