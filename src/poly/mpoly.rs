//! Sparse multivariate polynomials over Q with a fixed number of variables.
//!
//! A polynomial does not know the names of its variables: names live with the caller (the robot
//! model, a parsed system) and are passed to the parser and printer.

use rug::Rational;
use std::collections::BTreeMap;

/// Exponent vector, one entry per variable (length = `nvars`).
pub type Monomial = Vec<u32>;

/// A polynomial in `nvars` variables with rational coefficients; no zero coefficient is stored.
///
/// # Examples
///
/// ```
/// use rps3::poly::MPoly;
/// use rug::Rational;
///
/// // 3 variables (x, y, z); p = x^2 y - 2 z + 1/3.
/// let (x, y, z) = (MPoly::var(3, 0), MPoly::var(3, 1), MPoly::var(3, 2));
/// let p = &(&x.pow(2) * &y) - &z.scale(&Rational::from(2)) + MPoly::constant(3, Rational::from((1, 3)));
/// assert_eq!((p.num_terms(), p.degree(), p.degree_in(0)), (3, Some(3), Some(2)));
/// assert_eq!(p.to_string_with(&["x", "y", "z"]), "x^2*y - 2*z + 1/3");
/// assert_eq!(p.derivative(0), (&x * &y).scale(&Rational::from(2)));
/// // Exact evaluation at (1/2, 4, 1): 1 - 2 + 1/3 = -2/3.
/// let at = [Rational::from((1, 2)), Rational::from(4), Rational::from(1)];
/// assert_eq!(p.eval(&at), Rational::from((-2, 3)));
/// ```
#[derive(Clone, PartialEq, Eq, Debug, Hash)]
pub struct MPoly {
    pub(super) nvars: usize,
    pub(super) terms: BTreeMap<Monomial, Rational>,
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
    pub fn coeff(&self, e: &[u32]) -> Rational {
        self.terms.get(e).cloned().unwrap_or_default()
    }
    /// Total degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<u32> {
        self.terms.keys().map(|e| e.iter().sum::<u32>()).max()
    }
    /// Degree in variable `var`; `None` for the zero polynomial.
    pub fn degree_in(&self, var: usize) -> Option<u32> {
        assert!(var < self.nvars, "variable index out of range");
        self.terms.keys().map(|e| e[var]).max()
    }
    pub fn scale(&self, c: &Rational) -> MPoly {
        if *c == 0 {
            return MPoly::zero(self.nvars);
        }
        let terms = self.terms.iter().map(|(e, a)| (e.clone(), Rational::from(a * c))).collect();
        MPoly { nvars: self.nvars, terms }
    }
    /// `self^n` by repeated squaring (`self^0` is one, also for the zero polynomial).
    pub fn pow(&self, n: u32) -> MPoly {
        let mut result = MPoly::one(self.nvars);
        if n == 0 {
            return result;
        }
        if self.terms.len() == 1 {
            // A monomial: no squaring needed.
            let (e, c) = self.terms.iter().next().unwrap();
            let e: Monomial = e.iter().map(|k| k.checked_mul(n).expect("exponent overflow")).collect();
            let c = Rational::from(rug::ops::Pow::pow(c, n));
            return MPoly::from_terms(self.nvars, [(e, c)]);
        }
        let mut base = self.clone();
        let mut k = n;
        loop {
            if k & 1 == 1 {
                result = &result * &base;
            }
            k >>= 1;
            if k == 0 {
                break;
            }
            base = &base * &base;
        }
        result
    }
    /// Partial derivative with respect to `var`.
    pub fn derivative(&self, var: usize) -> MPoly {
        assert!(var < self.nvars, "variable index out of range");
        let mut terms = BTreeMap::new();
        for (e, c) in &self.terms {
            if e[var] > 0 {
                let mut f = e.clone();
                f[var] -= 1;
                terms.insert(f, Rational::from(c * e[var]));
            }
        }
        MPoly { nvars: self.nvars, terms }
    }
    /// Replaces `var` by the polynomial `p` (same number of variables).
    pub fn substitute(&self, var: usize, p: &MPoly) -> MPoly {
        assert_eq!(p.nvars, self.nvars, "substitute: nvars differ");
        if let Some(c) = p.as_constant() {
            return self.eval_var(var, &c);
        }
        let coeffs = self.coeffs_in(var);
        horner(&coeffs, p, self.nvars)
    }
    /// Replaces every variable i by `images[i]` (all images have the same nvars, which the result
    /// gets).
    pub fn compose(&self, images: &[MPoly]) -> MPoly {
        assert_eq!(images.len(), self.nvars, "compose: one image per variable");
        let target = match images.first() {
            Some(q) => q.nvars,
            // No variables: self is a constant, and so is the result, in zero variables.
            None => return self.clone(),
        };
        assert!(images.iter().all(|q| q.nvars == target), "compose: images differ in nvars");
        compose_from(self, 0, images, target)
    }
    /// The restriction to the straight segment from `a` to `b`: P(a + t (b - a)) as a
    /// polynomial in the one variable t (t = 0 at a, t = 1 at b).
    pub fn along_segment(&self, a: &[Rational], b: &[Rational]) -> MPoly {
        assert!(a.len() == self.nvars && b.len() == self.nvars, "along_segment: point length differs from nvars");
        let images: Vec<MPoly> = a
            .iter()
            .zip(b)
            .map(|(x, y)| {
                let mut l = MPoly::constant(1, x.clone());
                l.add_term(vec![1], Rational::from(y - x));
                l
            })
            .collect();
        self.compose(&images)
    }
    /// Exact value at a rational point.
    pub fn eval(&self, point: &[Rational]) -> Rational {
        assert_eq!(point.len(), self.nvars, "eval: point length differs from nvars");
        let mut powers = PowerCache::new(point);
        let mut sum = Rational::new();
        for (e, c) in &self.terms {
            let mut t = c.clone();
            for (i, &k) in e.iter().enumerate() {
                if k > 0 {
                    t *= powers.get(i, k);
                }
            }
            sum += t;
        }
        sum
    }
    /// Fixes `var` to `value`; the variable stays (with degree 0) so nvars is unchanged.
    pub fn eval_var(&self, var: usize, value: &Rational) -> MPoly {
        assert!(var < self.nvars, "variable index out of range");
        let values = vec![value.clone()];
        let mut powers = PowerCache::new(&values);
        let mut out = MPoly::zero(self.nvars);
        for (e, c) in &self.terms {
            let k = e[var];
            let mut f = e.clone();
            f[var] = 0;
            if k == 0 {
                out.add_term(f, c.clone());
            } else {
                out.add_term(f, Rational::from(c * powers.get(0, k)));
            }
        }
        out
    }
    /// Positive rational c with self = ±c * primitive_part() (the sign is that of the leading
    /// coefficient, see `leading_coeff`): c = gcd(numerators) / lcm(denominators). Zero for the
    /// zero polynomial.
    pub fn content(&self) -> Rational {
        if self.is_zero() {
            return Rational::new();
        }
        let mut g = rug::Integer::new();
        let mut l = rug::Integer::from(1);
        for c in self.terms.values() {
            g.gcd_mut(c.numer());
            l.lcm_mut(c.denom());
        }
        Rational::from((g, l))
    }
    /// Integer coefficients with gcd 1 and a positive leading coefficient (largest monomial in
    /// lex order).
    pub fn primitive_part(&self) -> MPoly {
        if self.is_zero() {
            return self.clone();
        }
        let mut c = self.content();
        if *self.terms.values().next_back().unwrap() < 0 {
            c = -c;
        }
        let inv = c.recip();
        self.scale(&inv)
    }
    /// Coefficients of self as a polynomial in `var`: out[k] is the coefficient of var^k
    /// (polynomials in the same nvars, free of var). The vector has deg_var(self) + 1 entries
    /// (the last one nonzero), and is empty for the zero polynomial.
    pub fn coeffs_in(&self, var: usize) -> Vec<MPoly> {
        assert!(var < self.nvars, "variable index out of range");
        let deg = match self.degree_in(var) {
            Some(d) => d as usize,
            None => return Vec::new(),
        };
        let mut out = vec![MPoly::zero(self.nvars); deg + 1];
        for (e, c) in &self.terms {
            let mut f = e.clone();
            let k = std::mem::replace(&mut f[var], 0) as usize;
            // Distinct monomials with the same exponent of var differ elsewhere: plain insert.
            out[k].terms.insert(f, c.clone());
        }
        out
    }
    /// Moves variable i to position map[i] in a ring of `nvars` variables. (Two variables mapped
    /// to the same position multiply: their exponents add up.)
    pub fn remap(&self, nvars: usize, map: &[usize]) -> MPoly {
        assert_eq!(map.len(), self.nvars, "remap: one target per variable");
        assert!(map.iter().all(|&j| j < nvars), "remap: target out of range");
        let mut out = MPoly::zero(nvars);
        for (e, c) in &self.terms {
            let mut f = vec![0u32; nvars];
            for (i, &k) in e.iter().enumerate() {
                f[map[i]] = f[map[i]].checked_add(k).expect("exponent overflow in remap");
            }
            out.add_term(f, c.clone());
        }
        out
    }
}

// ---- further helpers (not part of the fixed API block, but public) ----
impl MPoly {
    /// The monomial `c * x^e`.
    pub fn monomial(e: Monomial, c: Rational) -> MPoly {
        let n = e.len();
        MPoly::from_terms(n, [(e, c)])
    }
    /// Largest monomial in lex order of the exponent vectors (variable 0 most significant).
    pub fn leading_monomial(&self) -> Option<&Monomial> {
        self.terms.keys().next_back()
    }
    /// Coefficient of the largest monomial in lex order; zero for the zero polynomial.
    pub fn leading_coeff(&self) -> Rational {
        self.terms.values().next_back().cloned().unwrap_or_default()
    }
    /// True for the zero polynomial and for nonzero constants.
    pub fn is_constant(&self) -> bool {
        self.terms.keys().all(|e| e.iter().all(|&k| k == 0))
    }
    /// The value of a constant polynomial (zero included), `None` otherwise.
    pub fn as_constant(&self) -> Option<Rational> {
        if self.is_constant() {
            Some(self.terms.values().next().cloned().unwrap_or_default())
        } else {
            None
        }
    }
    /// True when every coefficient is an integer.
    pub fn has_integer_coeffs(&self) -> bool {
        self.terms.values().all(|c| *c.denom() == 1)
    }
    /// Inverse of `coeffs_in`: sum of coeffs[k] * x_var^k.
    pub fn from_coeffs_in(nvars: usize, var: usize, coeffs: &[MPoly]) -> MPoly {
        assert!(var < nvars, "variable index out of range");
        let mut out = MPoly::zero(nvars);
        for (k, c) in coeffs.iter().enumerate() {
            assert_eq!(c.nvars, nvars, "from_coeffs_in: nvars differ");
            for (e, a) in &c.terms {
                let mut f = e.clone();
                f[var] = u32::try_from(k).ok().and_then(|k| f[var].checked_add(k)).expect("exponent overflow");
                out.add_term(f, a.clone());
            }
        }
        out
    }
    /// `self * c * x^e`.
    pub fn mul_term(&self, e: &[u32], c: &Rational) -> MPoly {
        assert_eq!(e.len(), self.nvars, "monomial length differs from nvars");
        if *c == 0 {
            return MPoly::zero(self.nvars);
        }
        let terms = self
            .terms
            .iter()
            .map(|(f, a)| {
                let g = f.iter().zip(e).map(|(x, y)| x.checked_add(*y).expect("exponent overflow in a product")).collect();
                (g, Rational::from(a * c))
            })
            .collect();
        MPoly { nvars: self.nvars, terms }
    }
    /// Indices of the variables that occur in self.
    pub fn vars_used(&self) -> Vec<usize> {
        (0..self.nvars).filter(|&i| self.terms.keys().any(|e| e[i] > 0)).collect()
    }
    /// Keeps the first `nvars` variables (panics if a dropped variable occurs).
    pub fn truncate_vars(&self, nvars: usize) -> MPoly {
        assert!(nvars <= self.nvars);
        let mut out = MPoly::zero(nvars);
        for (e, c) in &self.terms {
            assert!(e[nvars..].iter().all(|&k| k == 0), "truncate_vars: dropped variable occurs");
            out.terms.insert(e[..nvars].to_vec(), c.clone());
        }
        out
    }
}

/// Horner evaluation of sum coeffs[k] * p^k.
fn horner(coeffs: &[MPoly], p: &MPoly, nvars: usize) -> MPoly {
    let mut acc = MPoly::zero(nvars);
    for c in coeffs.iter().rev() {
        acc = &acc * p;
        acc += c;
    }
    acc
}

/// Composition for a polynomial in which only the variables >= `first` occur: recursive Horner
/// in variable `first`, so that each power of an image is built once per coefficient level.
fn compose_from(p: &MPoly, first: usize, images: &[MPoly], target: usize) -> MPoly {
    if p.is_zero() {
        return MPoly::zero(target);
    }
    if first == p.nvars {
        return MPoly::constant(target, p.terms.values().next().unwrap().clone());
    }
    let coeffs = p.coeffs_in(first);
    let composed: Vec<MPoly> = coeffs.iter().map(|c| compose_from(c, first + 1, images, target)).collect();
    horner(&composed, &images[first], target)
}

/// Powers x_i^k of the coordinates of a point, computed on demand and kept: small exponents
/// by successive products, large ones (sparse, e.g. x^3000000) by GMP's repeated squaring.
struct PowerCache<'a> {
    point: &'a [Rational],
    powers: Vec<Vec<Rational>>,
    large: std::collections::HashMap<(usize, u32), Rational>,
}

/// Exponents below this are kept in a dense table per variable.
const DENSE_POWERS: u32 = 64;

impl<'a> PowerCache<'a> {
    fn new(point: &'a [Rational]) -> Self {
        PowerCache {
            point,
            powers: point.iter().map(|_| vec![Rational::from(1)]).collect(),
            large: std::collections::HashMap::new(),
        }
    }
    fn get(&mut self, i: usize, k: u32) -> &Rational {
        if k >= DENSE_POWERS {
            let x = &self.point[i];
            return self
                .large
                .entry((i, k))
                .or_insert_with(|| Rational::from(rug::ops::Pow::pow(x, k)));
        }
        let list = &mut self.powers[i];
        while list.len() <= k as usize {
            let next = Rational::from(list.last().unwrap() * &self.point[i]);
            list.push(next);
        }
        &list[k as usize]
    }
}
