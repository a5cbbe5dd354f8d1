//! Exact division and reduction modulo a polynomial monic in one variable.

use super::mpoly::MPoly;
use rug::{Integer, Rational};
use std::collections::BTreeMap;

/// Exact division by multivariate division with lex leading terms (variable 0 most significant).
///
/// If d divides p, every partial remainder is a multiple of d, so its leading monomial is a
/// multiple of lm(d): the loop either ends with remainder zero or meets a leading monomial that
/// lm(d) does not divide (then d does not divide p). Since deg_i(q d) = deg_i(q) + deg_i(d), a
/// quotient term above deg_i(p) - deg_i(d) in some variable also proves non-divisibility and
/// keeps the loop short in that case.
///
/// # Examples
///
/// ```
/// use rps3::poly::parse_poly;
///
/// let v = ["x", "y"];
/// let p = parse_poly("x^3 - y^3", &v).unwrap();
/// let d = parse_poly("x - y", &v).unwrap();
/// assert_eq!(p.div_exact(&d), Some(parse_poly("x^2 + x*y + y^2", &v).unwrap()));
/// // x - y does not divide x^3 + y^3 over Q.
/// assert_eq!(parse_poly("x^3 + y^3", &v).unwrap().div_exact(&d), None);
/// ```
pub fn div_exact_lex(p: &MPoly, d: &MPoly) -> Option<MPoly> {
    assert_eq!(p.nvars, d.nvars, "div_exact: nvars differ");
    let n = p.nvars;
    if d.is_zero() {
        return None;
    }
    if p.is_zero() {
        return Some(MPoly::zero(n));
    }
    let (ld, lc) = {
        let (e, c) = d.terms.iter().next_back().unwrap();
        (e.clone(), c.clone())
    };
    let mut bound = vec![0u32; n];
    for (i, b) in bound.iter_mut().enumerate() {
        let dp = p.degree_in(i).unwrap_or(0);
        let dd = d.degree_in(i).unwrap_or(0);
        if dd > dp {
            return None;
        }
        *b = dp - dd;
    }
    if d.terms.len() == 1 {
        // Division by a monomial: term by term.
        let inv = lc.recip();
        let mut q = MPoly::zero(n);
        for (e, c) in &p.terms {
            if e.iter().zip(&ld).any(|(a, b)| a < b) {
                return None;
            }
            let f: Vec<u32> = e.iter().zip(&ld).map(|(a, b)| a - b).collect();
            q.terms.insert(f, Rational::from(c * &inv));
        }
        return Some(q);
    }
    // Every term met (of p, of the remainders, of t * d) has degree <= deg_i(p) in variable i,
    // so the exponents fit fields sized for p: pack them into one u64 when they fit.
    let (shifts, masks, total) = pack_layout(p);
    if total <= 64 {
        let layout = Layout { shifts: &shifts, masks: &masks, lead: &ld, bound: &bound };
        // Clear denominators: p = P/cp, d = c*D'/cd with P, D' integral and D' primitive. By
        // Gauss's lemma, if D' divides P in Q[x] the quotient has integer coefficients, so the
        // division runs in Z (no gcd per operation): p/d = (P/D') * cd/(cp*c).
        let cp = denominator_lcm(p);
        let cd = denominator_lcm(d);
        let big_p: Vec<(&Vec<u32>, Integer)> = p.terms.iter().map(|(e, a)| (e, scaled_numerator(a, &cp))).collect();
        let big_d: Vec<(&Vec<u32>, Integer)> = d.terms.iter().map(|(e, a)| (e, scaled_numerator(a, &cd))).collect();
        let mut c = Integer::new();
        for (_, a) in &big_d {
            c.gcd_mut(a);
        }
        let prim: Vec<(&Vec<u32>, Integer)> =
            big_d.into_iter().map(|(e, a)| (e, Integer::from(a.div_exact_ref(&c)))).collect();
        let q = divide_packed_integer(p.nvars, &big_p, &prim, &layout)?;
        let factor = Rational::from((cd, cp * c));
        return Some(if factor == 1 { q } else { q.scale(&factor) });
    }
    let inv = lc.recip();
    let mut r = p.clone();
    let mut q = MPoly::zero(n);
    let mut shift = vec![0u32; n];
    while let Some((e, c)) = r.terms.pop_last() {
        for i in 0..n {
            if e[i] < ld[i] || e[i] - ld[i] > bound[i] {
                return None;
            }
            shift[i] = e[i] - ld[i];
        }
        let t = Rational::from(&c * &inv);
        // r -= t * x^shift * (d - lt(d)); the leading term has already been removed.
        for (f, a) in d.terms.iter().rev().skip(1) {
            let g: Vec<u32> = f.iter().zip(&shift).map(|(x, y)| x + y).collect();
            r.add_term(g, -Rational::from(a * &t));
        }
        q.terms.insert(shift.clone(), t);
    }
    Some(q)
}

/// Bit fields for the exponents of p (variable 0 in the most significant field, so that the
/// order of the packed keys is the lex order): shifts, masks and the total width.
fn pack_layout(p: &MPoly) -> (Vec<u32>, Vec<u64>, u32) {
    let n = p.nvars;
    let mut shifts = vec![0u32; n];
    let mut masks = vec![0u64; n];
    let mut total = 0u32;
    for i in (0..n).rev() {
        let deg = p.degree_in(i).unwrap_or(0) as u64;
        let w = 64 - deg.leading_zeros();
        shifts[i] = total;
        masks[i] = if w == 0 { 0 } else { u64::MAX >> (64 - w) };
        total += w;
    }
    (shifts, masks, total)
}

struct Layout<'a> {
    shifts: &'a [u32],
    masks: &'a [u64],
    lead: &'a [u32],
    bound: &'a [u32],
}

impl Layout<'_> {
    fn pack(&self, e: &[u32]) -> u64 {
        e.iter().zip(self.shifts).map(|(&k, &s)| (k as u64) << s).sum()
    }
    fn unpack(&self, key: u64) -> Vec<u32> {
        self.shifts.iter().zip(self.masks).map(|(&s, &m)| ((key >> s) & m) as u32).collect()
    }
    /// Whether lm(d) divides x^key within the degree bounds of a possible quotient.
    fn divisible(&self, key: u64) -> bool {
        (0..self.shifts.len()).all(|i| {
            let e = ((key >> self.shifts[i]) & self.masks[i]) as u32;
            e >= self.lead[i] && e - self.lead[i] <= self.bound[i]
        })
    }
}

fn denominator_lcm(p: &MPoly) -> Integer {
    let mut l = Integer::from(1);
    for a in p.terms.values() {
        if *a.denom() != 1 {
            l.lcm_mut(a.denom());
        }
    }
    l
}

/// a * l as an integer, for l a multiple of a's denominator.
fn scaled_numerator(a: &Rational, l: &Integer) -> Integer {
    if *a.denom() == 1 {
        Integer::from(a.numer() * l)
    } else {
        Integer::from(l.div_exact_ref(a.denom())) * a.numer()
    }
}

/// The division loop in Z on packed exponents; p and d are given in increasing lex order (as
/// stored), d primitive. `None` as soon as a leading monomial or coefficient does not divide.
fn divide_packed_integer(
    nvars: usize,
    p: &[(&Vec<u32>, Integer)],
    d: &[(&Vec<u32>, Integer)],
    layout: &Layout,
) -> Option<MPoly> {
    use std::collections::btree_map::Entry;
    let mut r: BTreeMap<u64, Integer> = p.iter().map(|(e, c)| (layout.pack(e), c.clone())).collect();
    let (lead, tail) = d.split_last().expect("divisor is nonzero");
    let lead_key = layout.pack(lead.0);
    let tail: Vec<(u64, &Integer)> = tail.iter().rev().map(|(e, a)| (layout.pack(e), a)).collect();
    let mut q: Vec<(u64, Integer)> = Vec::new();
    while let Some((key, c)) = r.pop_last() {
        if !layout.divisible(key) || !c.is_divisible(&lead.1) {
            return None;
        }
        // Fieldwise >= holds, so the subtraction borrows from no field.
        let shift = key - lead_key;
        let t = Integer::from(c.div_exact_ref(&lead.1));
        for &(f, a) in &tail {
            match r.entry(f + shift) {
                Entry::Occupied(mut o) => {
                    *o.get_mut() -= a * &t;
                    if *o.get() == 0 {
                        o.remove();
                    }
                }
                Entry::Vacant(v) => {
                    v.insert(-Integer::from(a * &t));
                }
            }
        }
        q.push((shift, t));
    }
    let terms = q.into_iter().map(|(k, t)| (layout.unpack(k), Rational::from(t))).collect();
    Some(MPoly { nvars, terms })
}

/// Remainder of p modulo m, m monic in `var`: working on the coefficients in var from the top,
/// x^k with k >= deg m is replaced by -x^(k - deg m) * (m - x^deg m).
///
/// # Examples
///
/// The reduction the model uses: modulo the unit quaternion relation, solved for q2^2.
///
/// ```
/// use rps3::poly::parse_poly;
///
/// let v = ["q2", "q3", "q4"];
/// let n = parse_poly("q2^2 + q3^2 + q4^2 - 1", &v).unwrap();
/// let p = parse_poly("q2^4 + q2*q3", &v).unwrap();
/// let r = p.rem_monic(&n, 0);
/// assert_eq!(r, parse_poly("(1 - q3^2 - q4^2)^2 + q2*q3", &v).unwrap());
/// // p - r is a multiple of n.
/// assert!((&p - &r).div_exact(&n).is_some());
/// ```
pub fn rem_monic_in(p: &MPoly, m: &MPoly, var: usize) -> MPoly {
    assert_eq!(p.nvars, m.nvars, "rem_monic: nvars differ");
    let n = p.nvars;
    let mc = m.coeffs_in(var);
    assert!(!mc.is_empty(), "rem_monic: modulus is zero");
    let dm = mc.len() - 1;
    assert!(mc[dm] == MPoly::one(n), "rem_monic: modulus is not monic in the variable");
    if dm == 0 {
        return MPoly::zero(n);
    }
    let mut c = p.coeffs_in(var);
    for k in (dm..c.len()).rev() {
        if c[k].is_zero() {
            continue;
        }
        let ck = std::mem::replace(&mut c[k], MPoly::zero(n));
        for (j, mj) in mc.iter().enumerate().take(dm) {
            if !mj.is_zero() {
                c[k - dm + j] -= &ck * mj;
            }
        }
    }
    c.truncate(dm);
    MPoly::from_coeffs_in(n, var, &c)
}

/// The methods of [`MPoly`] for exact division and remainders live here, beside their algorithms, so that
/// `mpoly.rs` (the type) does not import the modules built on it.
impl MPoly {
    /// `Some(q)` with self = q * d exactly, or `None` when d does not divide self.
    pub fn div_exact(&self, d: &MPoly) -> Option<MPoly> {
        div_exact_lex(self, d)
    }
    /// Remainder of self modulo `m`, where m is monic in `var` (leading coefficient 1 as a
    /// polynomial in var): the result has degree in var below deg_var(m). Used for N and s^2 - 3.
    /// Panics when m is not monic in var.
    pub fn rem_monic(&self, m: &MPoly, var: usize) -> MPoly {
        rem_monic_in(self, m, var)
    }
}
