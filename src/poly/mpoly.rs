//! Sparse multivariate polynomials over Q with a fixed number of variables.
//!
//! A polynomial does not know the names of its variables: names live with the caller (the robot
//! model, a parsed system) and are passed to the parser and printer.

use rug::Rational;
use std::collections::BTreeMap;

/// Exponent vector, one entry per variable (length = `nvars`).
pub type Monomial = Vec<u32>;

/// A polynomial in `nvars` variables with rational coefficients; no zero coefficient is stored.
#[derive(Clone, PartialEq, Eq, Debug, Hash)]
pub struct MPoly {
    nvars: usize,
    terms: BTreeMap<Monomial, Rational>,
}

impl MPoly {
    pub fn zero(nvars: usize) -> Self {
        MPoly { nvars, terms: BTreeMap::new() }
    }
    pub fn one(nvars: usize) -> Self {
        Self::constant(nvars, Rational::from(1))
    }
    pub fn constant(nvars: usize, c: Rational) -> Self {
        let mut p = Self::zero(nvars);
        if c != 0 {
            p.terms.insert(vec![0; nvars], c);
        }
        p
    }
    /// The variable `x_i`.
    pub fn var(nvars: usize, i: usize) -> Self {
        assert!(i < nvars, "variable index out of range");
        let mut e = vec![0; nvars];
        e[i] = 1;
        let mut p = Self::zero(nvars);
        p.terms.insert(e, Rational::from(1));
        p
    }
    /// Builds a polynomial from (exponents, coefficient) pairs; equal monomials are added up.
    pub fn from_terms<I: IntoIterator<Item = (Monomial, Rational)>>(nvars: usize, terms: I) -> Self {
        let mut p = Self::zero(nvars);
        for (e, c) in terms {
            assert_eq!(e.len(), nvars, "monomial length differs from nvars");
            p.add_term(e, c);
        }
        p
    }
    /// Adds `c * x^e` in place.
    pub fn add_term(&mut self, e: Monomial, c: Rational) {
        if c == 0 {
            return;
        }
        use std::collections::btree_map::Entry;
        match self.terms.entry(e) {
            Entry::Vacant(v) => {
                v.insert(c);
            }
            Entry::Occupied(mut o) => {
                *o.get_mut() += c;
                if *o.get() == 0 {
                    o.remove();
                }
            }
        }
    }
    pub fn nvars(&self) -> usize {
        self.nvars
    }
    /// Terms in increasing lexicographic order of the exponent vectors.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &Rational)> {
        self.terms.iter()
    }
    pub fn num_terms(&self) -> usize {
        self.terms.len()
    }
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
}

// ---- API to be filled in by the poly owner (signatures are fixed; other modules call them) ----
impl MPoly {
    /// Coefficient of `x^e` (zero if absent).
    pub fn coeff(&self, e: &[u32]) -> Rational { let _ = e; todo!() }
    /// Total degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<u32> { todo!() }
    /// Degree in variable `var`; `None` for the zero polynomial.
    pub fn degree_in(&self, var: usize) -> Option<u32> { let _ = var; todo!() }
    pub fn scale(&self, c: &Rational) -> MPoly { let _ = c; todo!() }
    pub fn pow(&self, n: u32) -> MPoly { let _ = n; todo!() }
    /// Partial derivative with respect to `var`.
    pub fn derivative(&self, var: usize) -> MPoly { let _ = var; todo!() }
    /// Replaces `var` by the polynomial `p` (same number of variables).
    pub fn substitute(&self, var: usize, p: &MPoly) -> MPoly { let _ = (var, p); todo!() }
    /// Replaces every variable i by `images[i]` (all images have the same nvars, which the result
    /// gets).
    pub fn compose(&self, images: &[MPoly]) -> MPoly { let _ = images; todo!() }
    /// Exact value at a rational point.
    pub fn eval(&self, point: &[Rational]) -> Rational { let _ = point; todo!() }
    /// Fixes `var` to `value`; the variable stays (with degree 0) so nvars is unchanged.
    pub fn eval_var(&self, var: usize, value: &Rational) -> MPoly { let _ = (var, value); todo!() }
    /// Positive rational c with self = c * primitive_part(); zero for the zero polynomial.
    pub fn content(&self) -> Rational { todo!() }
    /// Integer coefficients with gcd 1 and a positive leading coefficient (largest monomial in
    /// lex order).
    pub fn primitive_part(&self) -> MPoly { todo!() }
    /// `Some(q)` with self = q * d exactly, or `None` when d does not divide self.
    pub fn div_exact(&self, d: &MPoly) -> Option<MPoly> { let _ = d; todo!() }
    /// Remainder of self modulo `m`, where m is monic in `var` (leading coefficient 1 as a
    /// polynomial in var): the result has degree in var below deg_var(m). Used for N and s^2 - 3.
    pub fn rem_monic(&self, m: &MPoly, var: usize) -> MPoly { let _ = (m, var); todo!() }
    /// Coefficients of self as a polynomial in `var`: out[k] is the coefficient of var^k
    /// (polynomials in the same nvars, free of var).
    pub fn coeffs_in(&self, var: usize) -> Vec<MPoly> { let _ = var; todo!() }
    /// Moves variable i to position map[i] in a ring of `nvars` variables.
    pub fn remap(&self, nvars: usize, map: &[usize]) -> MPoly { let _ = (nvars, map); todo!() }
    /// Resultant with respect to `var` (subresultant PRS, exact).
    pub fn resultant(&self, other: &MPoly, var: usize) -> MPoly { let _ = (other, var); todo!() }
    /// Discriminant with respect to `var`.
    pub fn discriminant(&self, var: usize) -> MPoly { let _ = var; todo!() }
    /// Prints with the given variable names in the parser's syntax.
    pub fn to_string_with(&self, names: &[&str]) -> String { let _ = names; todo!() }
}
