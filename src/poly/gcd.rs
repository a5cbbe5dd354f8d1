//! Multivariate gcd over Q by the recursive subresultant algorithm (Brown 1971; Knuth TAOCP 2,
//! 4.6.1 Algorithm C in recursive form): split off the content in one variable (a gcd of
//! polynomials in fewer variables), run the subresultant PRS on the primitive parts, and take
//! the primitive part of its last nonzero element.
//!
//! Exact and simple, but NOT fast: without a modular or interpolation method the coefficients
//! of the PRS swell with the degrees in the other variables. Coprime inputs are recognized
//! quickly (a univariate gcd at a point bounds the degree); a nontrivial gcd of two 3-variable
//! polynomials of degree 9 per variable and ~70 terms can take seconds to tens of seconds
//! (measured for square-free parts). Meant for small inputs.

use super::mpoly::MPoly;
use super::resultant::pseudo_remainder;
use rug::Rational;

/// gcd normalized like `MPoly::primitive_part` (integer coefficients with gcd 1, positive
/// leading coefficient); gcd(0, 0) = 0, and 1 when one of them is a nonzero constant.
///
/// # Examples
///
/// ```
/// use rps3::poly::parse_poly;
///
/// let v = ["x", "y"];
/// let a = parse_poly("(x - 1)*(x + y)^2", &v).unwrap();
/// let b = parse_poly("(2*x - 2)*(x + y)*(x - y)", &v).unwrap();
/// // Normalized: integer coefficients with gcd 1, positive leading coefficient.
/// assert_eq!(a.gcd(&b), parse_poly("(x - 1)*(x + y)", &v).unwrap());
/// assert_eq!(a.squarefree_part(), parse_poly("(x - 1)*(x + y)", &v).unwrap());
/// assert!(parse_poly("x^2 + 1", &v).unwrap().gcd(&parse_poly("x - 1", &v).unwrap()).is_constant());
/// ```
pub fn gcd_subresultant(a: &MPoly, b: &MPoly) -> MPoly {
    assert_eq!(a.nvars(), b.nvars(), "gcd: nvars differ");
    if a.is_zero() {
        return b.primitive_part();
    }
    if b.is_zero() {
        return a.primitive_part();
    }
    let n = a.nvars();
    let mut vars = a.vars_used();
    for v in b.vars_used() {
        if !vars.contains(&v) {
            vars.push(v);
        }
    }
    // Main variable: the lowest degree keeps the PRS short (a variable occurring in only one
    // of them is handled by the content step).
    let deg = |v: usize| a.degree_in(v).unwrap_or(0).max(b.degree_in(v).unwrap_or(0));
    let v = match vars.iter().copied().min_by_key(|&v| (deg(v), v)) {
        None => return MPoly::one(n),
        Some(v) => v,
    };
    let ca = content_in(a, v);
    let cb = content_in(b, v);
    let pa = a.div_exact(&ca).expect("content divides (bug)");
    let pb = b.div_exact(&cb).expect("content divides (bug)");
    let c = gcd_subresultant(&ca, &cb);
    let g = primitive_prs_gcd(&pa, &pb, v);
    (&c * &g).primitive_part()
}

/// The gcd of the coefficients of p in `var` (a polynomial free of var), normalized.
pub fn content_in(p: &MPoly, var: usize) -> MPoly {
    let mut coeffs = p.coeffs_in(var);
    // Fewest terms first: small gcds come out early and end the loop sooner.
    coeffs.sort_by_key(|c| c.num_terms());
    let mut g = MPoly::zero(p.nvars());
    for c in coeffs.iter().filter(|c| !c.is_zero()) {
        g = gcd_subresultant(&g, c);
        if g.is_constant() {
            break;
        }
    }
    g
}

/// gcd of two polynomials primitive in `var` (content 1 in var).
fn primitive_prs_gcd(p: &MPoly, q: &MPoly, var: usize) -> MPoly {
    let n = p.nvars();
    let mut a = p.coeffs_in(var);
    let mut b = q.coeffs_in(var);
    if a.len() < b.len() {
        std::mem::swap(&mut a, &mut b);
    }
    if b.len() == 1 {
        // b is free of var and primitive in var: a constant.
        return MPoly::one(n);
    }
    if coprime_at_a_point(&a, &b) {
        return MPoly::one(n);
    }
    let mut g = MPoly::one(n);
    let mut h = MPoly::one(n);
    loop {
        let delta = (a.len() - b.len()) as u32;
        let r = pseudo_remainder(&a, &b);
        if r.is_empty() {
            break;
        }
        if r.len() == 1 {
            return MPoly::one(n);
        }
        a = std::mem::take(&mut b);
        let divisor = &g * &h.pow(delta);
        b = r.iter().map(|c| c.div_exact(&divisor).expect("subresultant PRS (bug)")).collect();
        g = a.last().unwrap().clone();
        h = match delta {
            0 => h,
            1 => g.clone(),
            _ => g.pow(delta).div_exact(&h.pow(delta - 1)).expect("subresultant PRS (bug)"),
        };
    }
    let last = MPoly::from_coeffs_in(n, var, &b);
    let c = content_in(&last, var);
    last.div_exact(&c).expect("content divides (bug)").primitive_part()
}

/// A cheap proof of coprimality: at a point of the other variables where neither leading
/// coefficient vanishes, gcd(a, b) specializes to a divisor of the gcd of the specializations, of
/// the same degree in var. So if the univariate gcd over Q is constant, so is gcd(a, b) (a and b
/// primitive in var). `false` means "not proved", never "not coprime".
fn coprime_at_a_point(a: &[MPoly], b: &[MPoly]) -> bool {
    let n = a[0].nvars();
    // Small distinct integers, deterministic; a few tries against unlucky points.
    for attempt in 0..3i64 {
        let point: Vec<Rational> = (0..n).map(|i| Rational::from(2 + 3 * i as i64 + 7 * attempt)).collect();
        let at = |c: &MPoly| c.eval(&point);
        let ua: Vec<Rational> = a.iter().map(at).collect();
        let ub: Vec<Rational> = b.iter().map(at).collect();
        if *ua.last().unwrap() == 0 || *ub.last().unwrap() == 0 {
            continue;
        }
        return univariate_gcd_degree(ua, ub) == 0;
    }
    false
}

/// Degree of the gcd of two nonzero dense univariate polynomials over Q (Euclid; the numbers
/// stay small enough at the sizes where this is used).
fn univariate_gcd_degree(mut a: Vec<Rational>, mut b: Vec<Rational>) -> usize {
    let trim = |v: &mut Vec<Rational>| {
        while v.last().is_some_and(|c| *c == 0) {
            v.pop();
        }
    };
    trim(&mut a);
    trim(&mut b);
    if a.len() < b.len() {
        std::mem::swap(&mut a, &mut b);
    }
    while !b.is_empty() {
        // a <- a mod b
        let db = b.len() - 1;
        let lb = b[db].clone();
        while a.len() > db {
            let k = a.len() - 1 - db;
            let t = Rational::from(a.last().unwrap() / &lb);
            for j in 0..=db {
                a[k + j] -= Rational::from(&t * &b[j]);
            }
            a.pop();
            trim(&mut a);
        }
        std::mem::swap(&mut a, &mut b);
    }
    a.len() - 1
}

/// Square-free part over Q: p / gcd(p, dp/dx_0, ..., dp/dx_{n-1}) (characteristic zero),
/// normalized like `primitive_part`; zero for zero.
pub fn squarefree_part(p: &MPoly) -> MPoly {
    if p.is_zero() {
        return p.clone();
    }
    let mut g = p.clone();
    for v in p.vars_used() {
        g = gcd_subresultant(&g, &p.derivative(v));
        if g.is_constant() {
            break;
        }
    }
    p.div_exact(&g).expect("gcd divides (bug)").primitive_part()
}

impl MPoly {
    /// Greatest common divisor over Q, normalized like `primitive_part` (see `gcd.rs`).
    pub fn gcd(&self, other: &MPoly) -> MPoly {
        gcd_subresultant(self, other)
    }
    /// Square-free part, normalized like `primitive_part`.
    pub fn squarefree_part(&self) -> MPoly {
        squarefree_part(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(v: &[i64]) -> Vec<Rational> {
        v.iter().map(|&x| Rational::from(x)).collect()
    }

    #[test]
    fn univariate_gcd_degrees() {
        // (x - 1)(x - 2) and (x - 1)(x + 3): gcd x - 1.
        assert_eq!(univariate_gcd_degree(q(&[2, -3, 1]), q(&[-3, 2, 1])), 1);
        // x^2 + 1 and x - 1: coprime.
        assert_eq!(univariate_gcd_degree(q(&[1, 0, 1]), q(&[-1, 1])), 0);
        // equal polynomials
        assert_eq!(univariate_gcd_degree(q(&[1, 0, 1]), q(&[2, 0, 2])), 2);
    }
}
