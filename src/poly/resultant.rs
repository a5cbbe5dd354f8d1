//! Resultants and discriminants by the subresultant pseudo-remainder sequence
//! (Collins 1967, Brown and Traub 1971; the form of Cohen, *A Course in Computational Algebraic
//! Number Theory*, Algorithm 3.3.7, without the content step).
//!
//! The polynomials are viewed in `var` with coefficients in Q[other variables] (each an `MPoly`
//! in the same ring, free of `var`). Every division in the sequence is exact in that domain; a
//! failing one would be a bug and panics rather than returning a wrong resultant.

use super::mpoly::MPoly;

/// A polynomial in the chosen variable: entry k is the coefficient of var^k; no trailing zero.
type Dense = Vec<MPoly>;

fn trim(a: &mut Dense) {
    while a.last().is_some_and(|c| c.is_zero()) {
        a.pop();
    }
}

/// Pseudo-remainder: lc(b)^(deg a - deg b + 1) * a modulo b (b of positive degree or constant,
/// deg a >= deg b).
pub(super) fn pseudo_remainder(a: &Dense, b: &Dense) -> Dense {
    let db = b.len() - 1;
    let lb = &b[db];
    let mut r = a.clone();
    let mut e = (a.len() - 1 - db + 1) as u32;
    while r.len() > db {
        let t = r.pop().unwrap();
        let s = r.len() - db; // = old deg r - db
        for c in r.iter_mut() {
            if !c.is_zero() {
                *c = &*c * lb;
            }
        }
        for j in 0..db {
            if !b[j].is_zero() {
                r[s + j] -= &t * &b[j];
            }
        }
        trim(&mut r);
        e -= 1;
    }
    if e > 0 && !r.is_empty() {
        let f = lb.pow(e);
        for c in r.iter_mut() {
            *c = &*c * &f;
        }
    }
    r
}

fn exact(p: &MPoly, d: &MPoly) -> MPoly {
    p.div_exact(d).expect("subresultant PRS: a division that must be exact was not (bug)")
}

/// Res_var(p, q) (see `MPoly::resultant` for the convention).
///
/// # Examples
///
/// Eliminating x from x^2 = 2 and y = x leaves y^2 = 2; the subresultant PRS agrees with the
/// Sylvester determinant (the slow obvious method):
///
/// ```
/// use rps3::poly::{matrix::resultant_sylvester, parse_poly, resultant::resultant_subresultant_prs};
///
/// let v = ["x", "y"];
/// let p = parse_poly("x^2 - 2", &v).unwrap();
/// let q = parse_poly("x - y", &v).unwrap();
/// assert_eq!(resultant_subresultant_prs(&p, &q, 0), parse_poly("y^2 - 2", &v).unwrap());
///
/// let a = parse_poly("x^3*y - 2*x + y^2", &v).unwrap();
/// let b = parse_poly("3*x^2 + x*y - 5", &v).unwrap();
/// assert_eq!(resultant_subresultant_prs(&a, &b, 0), resultant_sylvester(&a, &b, 0));
/// // The discriminant of a x^2 + b x + c is b^2 - 4ac.
/// let w = ["x", "a", "b", "c"];
/// let quad = parse_poly("a*x^2 + b*x + c", &w).unwrap();
/// assert_eq!(quad.discriminant(0), parse_poly("b^2 - 4*a*c", &w).unwrap());
/// ```
pub fn resultant_subresultant_prs(p: &MPoly, q: &MPoly, var: usize) -> MPoly {
    assert_eq!(p.nvars(), q.nvars(), "resultant: nvars differ");
    let n = p.nvars();
    if p.is_zero() || q.is_zero() {
        return MPoly::zero(n);
    }
    let mut a = p.coeffs_in(var);
    let mut b = q.coeffs_in(var);
    let mut negative = false;
    if a.len() < b.len() {
        // res(p, q) = (-1)^(deg p deg q) res(q, p)
        if (a.len() - 1) % 2 == 1 && (b.len() - 1) % 2 == 1 {
            negative = true;
        }
        std::mem::swap(&mut a, &mut b);
    }
    let sign = |x: MPoly, negative: bool| if negative { -x } else { x };
    if b.len() == 1 {
        // res(a, constant b0) = b0^deg a (and 1 for two constants).
        return sign(b[0].pow((a.len() - 1) as u32), negative);
    }
    let mut g = MPoly::one(n);
    let mut h = MPoly::one(n);
    loop {
        let da = a.len() - 1;
        let db = b.len() - 1;
        let delta = (da - db) as u32;
        if da % 2 == 1 && db % 2 == 1 {
            negative = !negative;
        }
        let r = pseudo_remainder(&a, &b);
        a = b;
        if r.is_empty() {
            return MPoly::zero(n);
        }
        let divisor = &g * &h.pow(delta);
        b = r.iter().map(|c| exact(c, &divisor)).collect();
        g = a.last().unwrap().clone();
        h = match delta {
            0 => h,
            1 => g.clone(),
            _ => exact(&g.pow(delta), &h.pow(delta - 1)),
        };
        if b.len() == 1 {
            break;
        }
    }
    let da = (a.len() - 1) as u32;
    let lb = &b[0];
    let res = if da == 1 { lb.clone() } else { exact(&lb.pow(da), &h.pow(da - 1)) };
    sign(res, negative)
}

/// disc_var(p) = (-1)^(n(n-1)/2) res(p, p') / lc(p) (see `MPoly::discriminant`).
pub fn discriminant_via_resultant(p: &MPoly, var: usize) -> MPoly {
    let n = p.nvars();
    let coeffs = p.coeffs_in(var);
    if coeffs.is_empty() {
        return MPoly::zero(n);
    }
    let deg = coeffs.len() - 1;
    if deg == 0 {
        return MPoly::one(n);
    }
    let r = resultant_subresultant_prs(p, &p.derivative(var), var);
    let d = exact(&r, &coeffs[deg]);
    if (deg * (deg - 1) / 2) % 2 == 1 {
        -d
    } else {
        d
    }
}

/// The methods of [`MPoly`] for resultants and discriminants live here, beside their algorithms, so that
/// `mpoly.rs` (the type) does not import the modules built on it.
impl MPoly {
    /// Resultant with respect to `var` (subresultant PRS, exact). It equals the determinant of
    /// the Sylvester matrix of (self, other) in var (rows of self first), i.e.
    /// lc(self)^deg(other) * prod other(alpha) over the roots alpha of self. Zero when either
    /// polynomial is zero; 1 when both are free of var.
    pub fn resultant(&self, other: &MPoly, var: usize) -> MPoly {
        resultant_subresultant_prs(self, other, var)
    }
    /// Discriminant with respect to `var`: for p of degree n >= 1 in var with leading
    /// coefficient a_n, disc(p) = (-1)^(n(n-1)/2) * res(p, dp/dvar) / a_n, so that
    /// disc(a x^2 + b x + c) = b^2 - 4ac and disc = a_n^(2n-2) prod_{i<j} (alpha_i - alpha_j)^2.
    /// By convention the discriminant of a polynomial free of var is 1 and of zero is 0.
    pub fn discriminant(&self, var: usize) -> MPoly {
        discriminant_via_resultant(self, var)
    }
}
