//! Dense univariate polynomials over Z.
//!
//! `UPoly` is the work horse of root isolation (`crate::roots`): coefficients are
//! `rug::Integer`, low degree first, never with a trailing (leading-degree) zero, so the zero
//! polynomial is the empty vector and `degree()` is `None` for it.
//!
//! Everything here is exact. The transformations used by Descartes' method (Taylor shift,
//! reversal, scaling by powers of two) work in place and use only integer additions, shifts and
//! multiply-adds, so no rational arithmetic appears in the inner loop of the isolation.
//!
//! The gcd is modular (images modulo 32-bit primes, Chinese remaindering) and *certified* by
//! exact trial division, so a wrong answer is impossible; `gcd_prs` (primitive PRS) is the slow
//! obvious method it is tested against.

use crate::poly::MPoly;
use rug::ops::Pow;
use rug::{Integer, Rational};
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// A univariate polynomial with integer coefficients, `coeffs[i]` is the coefficient of `x^i`.
///
/// # Examples
///
/// ```
/// use rps3::poly::upoly::UPoly;
/// use rug::{Integer, Rational};
///
/// // Coefficients low degree first: x^3 - 2x.
/// let f = UPoly::from_i64s(&[0, -2, 0, 1]);
/// assert_eq!(f.degree(), Some(3));
/// assert_eq!(f.derivative(), UPoly::from_i64s(&[-2, 0, 3]));
/// assert_eq!(f.eval(&Rational::from((1, 2))), Rational::from((-7, 8)));
/// assert_eq!(f.eval_integer(&Integer::from(2)), 4);
/// let g = UPoly::from_integer_roots(&[0, 1, 1]); // x (x - 1)^2
/// assert_eq!(f.gcd(&g), UPoly::x());
/// ```
#[derive(Clone, PartialEq, Eq, Hash, Debug, Default)]
pub struct UPoly {
    coeffs: Vec<Integer>,
}

/// Errors of the conversions and parsers of `UPoly`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum UPolyError {
    /// The multivariate polynomial involves a variable other than the requested one.
    NotUnivariate { var: usize },
    /// The requested variable index is not below `nvars`.
    VarOutOfRange { var: usize, nvars: usize },
    /// Text that is not a polynomial in the accepted syntax.
    Parse(String),
}

impl fmt::Display for UPolyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UPolyError::NotUnivariate { var } => {
                write!(f, "polynomial involves variables other than x{var}")
            }
            UPolyError::VarOutOfRange { var, nvars } => {
                write!(f, "variable index {var} out of range (nvars = {nvars})")
            }
            UPolyError::Parse(s) => write!(f, "cannot parse polynomial: {s}"),
        }
    }
}

impl std::error::Error for UPolyError {}

// ------------------------------------------------------------------------------------------
// Construction and inspection
// ------------------------------------------------------------------------------------------

impl UPoly {
    pub fn zero() -> Self {
        UPoly { coeffs: Vec::new() }
    }
    pub fn one() -> Self {
        Self::constant(Integer::from(1))
    }
    /// The polynomial `x`.
    pub fn x() -> Self {
        Self::monomial(Integer::from(1), 1)
    }
    pub fn constant(c: Integer) -> Self {
        Self::from_coeffs(vec![c])
    }
    /// `c * x^k`.
    pub fn monomial(c: Integer, k: usize) -> Self {
        let mut v = vec![Integer::new(); k + 1];
        v[k] = c;
        Self::from_coeffs(v)
    }
    /// From coefficients, low degree first; trailing zeros are removed.
    pub fn from_coeffs(coeffs: Vec<Integer>) -> Self {
        let mut p = UPoly { coeffs };
        p.normalize();
        p
    }
    /// From small coefficients, low degree first.
    pub fn from_i64s(coeffs: &[i64]) -> Self {
        Self::from_coeffs(coeffs.iter().map(|&c| Integer::from(c)).collect())
    }
    /// `prod (x - r)` over the given integer roots (with repetition).
    pub fn from_integer_roots(roots: &[i64]) -> Self {
        roots
            .iter()
            .fold(Self::one(), |acc, &r| &acc * &Self::from_i64s(&[-r, 1]))
    }
    /// The linear polynomial `den * x - num` vanishing at the rational `r = num/den`.
    pub fn linear_vanishing_at(r: &Rational) -> Self {
        Self::from_coeffs(vec![Integer::from(-r.numer()), r.denom().clone()])
    }
    fn normalize(&mut self) {
        while self.coeffs.last().map_or(false, |c| *c == 0) {
            self.coeffs.pop();
        }
    }
    /// Coefficients, low degree first (empty for zero).
    pub fn coeffs(&self) -> &[Integer] {
        &self.coeffs
    }
    pub fn into_coeffs(self) -> Vec<Integer> {
        self.coeffs
    }
    /// Coefficient of `x^k` (zero above the degree).
    pub fn coeff(&self, k: usize) -> Integer {
        self.coeffs.get(k).cloned().unwrap_or_default()
    }
    /// Degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.coeffs.len().checked_sub(1)
    }
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }
    /// True for the zero polynomial and nonzero constants.
    pub fn is_constant(&self) -> bool {
        self.coeffs.len() <= 1
    }
    pub fn leading_coeff(&self) -> Option<&Integer> {
        self.coeffs.last()
    }
    /// Largest bit length of a coefficient (0 for zero).
    pub fn max_coeff_bits(&self) -> u32 {
        self.coeffs.iter().map(|c| c.significant_bits()).max().unwrap_or(0)
    }
    /// Number of sign changes in the coefficient sequence, zeros skipped (Descartes' bound on
    /// the number of positive roots).
    pub fn sign_variations(&self) -> usize {
        sign_variations(&self.coeffs)
    }
    /// Multiplicity of the root 0 (the number of low zero coefficients); 0 for the zero
    /// polynomial.
    pub fn zero_root_multiplicity(&self) -> usize {
        self.coeffs.iter().take_while(|c| **c == 0).count().min(self.coeffs.len())
    }
    /// Divides by `x^k` where `k` is the multiplicity of the root 0.
    pub fn remove_zero_roots(&self) -> UPoly {
        let k = self.zero_root_multiplicity();
        UPoly { coeffs: self.coeffs[k..].to_vec() }
    }
}

/// Sign changes in a sequence of integers, zeros skipped.
pub(crate) fn sign_variations(c: &[Integer]) -> usize {
    let mut last = Ordering::Equal;
    let mut v = 0;
    for x in c {
        let s = x.cmp0();
        if s != Ordering::Equal {
            if last != Ordering::Equal && s != last {
                v += 1;
            }
            last = s;
        }
    }
    v
}

// ------------------------------------------------------------------------------------------
// Ring arithmetic
// ------------------------------------------------------------------------------------------

impl UPoly {
    fn add_ref(&self, other: &UPoly) -> UPoly {
        let (long, short) =
            if self.coeffs.len() >= other.coeffs.len() { (self, other) } else { (other, self) };
        let mut v = long.coeffs.clone();
        for (a, b) in v.iter_mut().zip(short.coeffs.iter()) {
            *a += b;
        }
        UPoly::from_coeffs(v)
    }
    fn sub_ref(&self, other: &UPoly) -> UPoly {
        let n = self.coeffs.len().max(other.coeffs.len());
        let mut v = self.coeffs.clone();
        v.resize(n, Integer::new());
        for (a, b) in v.iter_mut().zip(other.coeffs.iter()) {
            *a -= b;
        }
        UPoly::from_coeffs(v)
    }
    fn mul_ref(&self, other: &UPoly) -> UPoly {
        if self.is_zero() || other.is_zero() {
            return UPoly::zero();
        }
        let mut v = vec![Integer::new(); self.coeffs.len() + other.coeffs.len() - 1];
        for (i, a) in self.coeffs.iter().enumerate() {
            if *a == 0 {
                continue;
            }
            for (j, b) in other.coeffs.iter().enumerate() {
                v[i + j] += a * b;
            }
        }
        UPoly::from_coeffs(v)
    }
    /// `k * self`.
    pub fn scale(&self, k: &Integer) -> UPoly {
        if *k == 0 {
            return UPoly::zero();
        }
        UPoly { coeffs: self.coeffs.iter().map(|c| Integer::from(c * k)).collect() }
    }
    /// `self^e` by repeated squaring.
    pub fn pow(&self, mut e: u32) -> UPoly {
        let mut base = self.clone();
        let mut acc = UPoly::one();
        while e > 0 {
            if e & 1 == 1 {
                acc = &acc * &base;
            }
            e >>= 1;
            if e > 0 {
                base = &base * &base;
            }
        }
        acc
    }
    pub fn derivative(&self) -> UPoly {
        UPoly::from_coeffs(
            self.coeffs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, c)| Integer::from(c * i as u64))
                .collect(),
        )
    }
}

macro_rules! binop {
    ($tr:ident, $m:ident, $f:ident) => {
        impl $tr<&UPoly> for &UPoly {
            type Output = UPoly;
            fn $m(self, rhs: &UPoly) -> UPoly {
                self.$f(rhs)
            }
        }
        impl $tr<UPoly> for UPoly {
            type Output = UPoly;
            fn $m(self, rhs: UPoly) -> UPoly {
                (&self).$f(&rhs)
            }
        }
        impl $tr<&UPoly> for UPoly {
            type Output = UPoly;
            fn $m(self, rhs: &UPoly) -> UPoly {
                (&self).$f(rhs)
            }
        }
        impl $tr<UPoly> for &UPoly {
            type Output = UPoly;
            fn $m(self, rhs: UPoly) -> UPoly {
                self.$f(&rhs)
            }
        }
    };
}
binop!(Add, add, add_ref);
binop!(Sub, sub, sub_ref);
binop!(Mul, mul, mul_ref);

impl Neg for &UPoly {
    type Output = UPoly;
    fn neg(self) -> UPoly {
        UPoly { coeffs: self.coeffs.iter().map(|c| Integer::from(-c)).collect() }
    }
}
impl Neg for UPoly {
    type Output = UPoly;
    fn neg(mut self) -> UPoly {
        for c in self.coeffs.iter_mut() {
            *c = -std::mem::take(c);
        }
        self
    }
}

// ------------------------------------------------------------------------------------------
// Evaluation and signs
// ------------------------------------------------------------------------------------------

impl UPoly {
    /// Exact value at an integer.
    pub fn eval_integer(&self, x: &Integer) -> Integer {
        let mut acc = Integer::new();
        for c in self.coeffs.iter().rev() {
            acc *= x;
            acc += c;
        }
        acc
    }
    /// `den^d * self(num/den)` where `d = deg self` (homogeneous Horner, integers only).
    /// For `den > 0` its sign is the sign of `self(num/den)`. Zero polynomial gives 0.
    pub fn eval_homogeneous(&self, num: &Integer, den: &Integer) -> Integer {
        let n = match self.degree() {
            None => return Integer::new(),
            Some(n) => n,
        };
        let mut acc = self.coeffs[n].clone();
        let mut dpow = Integer::from(1);
        for i in (0..n).rev() {
            acc *= num;
            dpow *= den;
            if self.coeffs[i] != 0 {
                acc += &self.coeffs[i] * &dpow;
            }
        }
        acc
    }
    /// Exact value at a rational.
    pub fn eval(&self, x: &Rational) -> Rational {
        match self.degree() {
            None => Rational::new(),
            Some(n) => {
                let num = self.eval_homogeneous(x.numer(), x.denom());
                let den = Integer::from(x.denom().pow(n as u32));
                Rational::from((num, den))
            }
        }
    }
    /// Sign of the value at a rational (exact).
    pub fn sign_at(&self, x: &Rational) -> Ordering {
        let d = x.denom();
        if *d != 1 && d.is_power_of_two() {
            return self.sign_at_dyadic(x.numer(), d.significant_bits() - 1);
        }
        self.eval_homogeneous(x.numer(), d).cmp0()
    }
    /// Sign of the value at the dyadic `m / 2^k` (exact, shifts instead of multiplications).
    pub fn sign_at_dyadic(&self, m: &Integer, k: u32) -> Ordering {
        self.eval_dyadic_scaled(m, k).cmp0()
    }
    /// `2^(k d) * self(m / 2^k)` with `d = deg self` (exact; zero polynomial gives 0).
    pub fn eval_dyadic_scaled(&self, m: &Integer, k: u32) -> Integer {
        let n = match self.degree() {
            None => return Integer::new(),
            Some(n) => n,
        };
        // sum a_i m^i 2^{k(n-i)}, Horner in m with shifted coefficients.
        let mut acc = self.coeffs[n].clone();
        for i in (0..n).rev() {
            acc *= m;
            if self.coeffs[i] != 0 {
                let t = Integer::from(&self.coeffs[i] << (k * (n - i) as u32));
                acc += t;
            }
        }
        acc
    }
}

// ------------------------------------------------------------------------------------------
// Division, content, gcd, square-free part
// ------------------------------------------------------------------------------------------

impl UPoly {
    /// Pseudo-division: returns `(q, r)` with `lc(d)^(deg self - deg d + 1) * self = q*d + r`
    /// and `deg r < deg d`. When `deg self < deg d`, returns `(0, self)`.
    ///
    /// # Panics
    /// If `d` is zero.
    pub fn pseudo_div_rem(&self, d: &UPoly) -> (UPoly, UPoly) {
        let n = d.degree().expect("pseudo-division by the zero polynomial");
        let m = match self.degree() {
            Some(m) if m >= n => m,
            _ => return (UPoly::zero(), self.clone()),
        };
        let b = &d.coeffs[n];
        let mut r = self.coeffs.clone();
        let mut q = vec![Integer::new(); m - n + 1];
        let mut e = m - n + 1;
        for k in (0..=m - n).rev() {
            let top = k + n;
            if r[top] == 0 {
                continue;
            }
            let lead = std::mem::take(&mut r[top]);
            for c in q.iter_mut() {
                *c *= b;
            }
            q[k] += &lead;
            for c in r[..top].iter_mut() {
                *c *= b;
            }
            for (j, dc) in d.coeffs[..n].iter().enumerate() {
                if *dc != 0 {
                    r[j + k] -= &lead * dc;
                }
            }
            e -= 1;
        }
        if e > 0 {
            let be = Integer::from(b.pow(e as u32));
            for c in r.iter_mut() {
                *c *= &be;
            }
            for c in q.iter_mut() {
                *c *= &be;
            }
        }
        (UPoly::from_coeffs(q), UPoly::from_coeffs(r))
    }
    /// Pseudo-remainder `prem(self, d)`, see `pseudo_div_rem`.
    pub fn pseudo_rem(&self, d: &UPoly) -> UPoly {
        let n = d.degree().expect("pseudo-division by the zero polynomial");
        let m = match self.degree() {
            Some(m) if m >= n => m,
            _ => return self.clone(),
        };
        let b = &d.coeffs[n];
        let mut r = self.coeffs.clone();
        let mut e = m - n + 1;
        for k in (0..=m - n).rev() {
            let top = k + n;
            if r[top] == 0 {
                continue;
            }
            let lead = std::mem::take(&mut r[top]);
            for c in r[..top].iter_mut() {
                *c *= b;
            }
            for (j, dc) in d.coeffs[..n].iter().enumerate() {
                if *dc != 0 {
                    r[j + k] -= &lead * dc;
                }
            }
            e -= 1;
        }
        r.truncate(n.max(1));
        if e > 0 {
            let be = Integer::from(b.pow(e as u32));
            for c in r.iter_mut() {
                *c *= &be;
            }
        }
        UPoly::from_coeffs(r)
    }
    /// `Some(q)` with `self = q * d` in Z[x], or `None` when `d` does not divide `self`.
    ///
    /// # Panics
    /// If `d` is zero.
    pub fn div_exact(&self, d: &UPoly) -> Option<UPoly> {
        let n = d.degree().expect("division by the zero polynomial");
        let m = match self.degree() {
            None => return Some(UPoly::zero()),
            Some(m) => m,
        };
        if m < n {
            return None;
        }
        let b = &d.coeffs[n];
        let mut r = self.coeffs.clone();
        let mut q = vec![Integer::new(); m - n + 1];
        for k in (0..=m - n).rev() {
            let top = k + n;
            if r[top] == 0 {
                continue;
            }
            if !r[top].is_divisible(b) {
                return None;
            }
            let qk = Integer::from(r[top].div_exact_ref(b));
            for (j, dc) in d.coeffs.iter().enumerate() {
                if *dc != 0 {
                    r[j + k] -= &qk * dc;
                }
            }
            q[k] = qk;
        }
        if r.iter().any(|c| *c != 0) {
            return None;
        }
        Some(UPoly::from_coeffs(q))
    }
    /// Divides every coefficient by the integer `k`, which must divide them all exactly.
    fn div_exact_scalar(&self, k: &Integer) -> UPoly {
        UPoly { coeffs: self.coeffs.iter().map(|c| Integer::from(c.div_exact_ref(k))).collect() }
    }
    /// Nonnegative gcd of the coefficients (0 for the zero polynomial).
    pub fn content(&self) -> Integer {
        let mut g = Integer::new();
        for c in &self.coeffs {
            g.gcd_mut(c);
            if g == 1 {
                break;
            }
        }
        g
    }
    /// `self / content`, with the sign chosen so the leading coefficient is positive.
    /// Zero stays zero.
    pub fn primitive_part(&self) -> UPoly {
        if self.is_zero() {
            return UPoly::zero();
        }
        let mut g = self.content();
        if self.coeffs.last().map_or(false, |c| *c < 0) {
            g = -g;
        }
        if g == 1 {
            return self.clone();
        }
        self.div_exact_scalar(&g)
    }
    /// True when the coefficients have gcd 1 and the leading coefficient is positive.
    pub fn is_primitive(&self) -> bool {
        !self.is_zero() && self.content() == 1 && self.coeffs.last().map_or(false, |c| *c > 0)
    }
    /// Greatest common divisor in Z[x], normalized with positive leading coefficient
    /// (content included: gcd(6x, 4x) = 2x). gcd(0, 0) = 0.
    ///
    /// Modular algorithm (32-bit primes, CRT), certified by exact trial division: the result
    /// divides both inputs and has the degree of the gcd modulo a prime not dividing the leading
    /// coefficients, which bounds the true gcd's degree from above.
    pub fn gcd(&self, other: &UPoly) -> UPoly {
        if self.is_zero() {
            return other.primitive_part().scale(&other.content());
        }
        if other.is_zero() {
            return self.primitive_part().scale(&self.content());
        }
        let c = Integer::from(self.content().gcd_ref(&other.content()));
        let a = self.primitive_part();
        let b = other.primitive_part();
        let g = gcd_modular_primitive(&a, &b);
        g.scale(&c)
    }
    /// Same result as `gcd`, by the primitive polynomial remainder sequence: the slow obvious
    /// method the modular gcd is tested against.
    pub fn gcd_prs(&self, other: &UPoly) -> UPoly {
        if self.is_zero() {
            return other.primitive_part().scale(&other.content());
        }
        if other.is_zero() {
            return self.primitive_part().scale(&self.content());
        }
        let c = Integer::from(self.content().gcd_ref(&other.content()));
        let (mut a, mut b) = (self.primitive_part(), other.primitive_part());
        if a.degree() < b.degree() {
            std::mem::swap(&mut a, &mut b);
        }
        while !b.is_zero() {
            let r = a.pseudo_rem(&b).primitive_part();
            a = b;
            b = r;
        }
        a.primitive_part().scale(&c)
    }
    /// Square-free part `self / gcd(self, self')`, primitive with positive leading coefficient.
    /// Same real roots as `self`, all simple. Constants give 1, zero gives zero.
    pub fn square_free_part(&self) -> UPoly {
        if self.is_zero() {
            return UPoly::zero();
        }
        if self.is_constant() {
            return UPoly::one();
        }
        let p = self.primitive_part();
        let g = p.gcd(&p.derivative());
        if g.is_constant() {
            return p;
        }
        p.div_exact(&g).expect("gcd divides the polynomial").primitive_part()
    }
    /// True when `gcd(self, self') = 1` (no repeated complex root). Zero is not square-free.
    pub fn is_square_free(&self) -> bool {
        if self.is_zero() {
            return false;
        }
        self.is_constant() || self.gcd(&self.derivative()).is_constant()
    }
}

/// Modular gcd of two nonzero primitive polynomials; result primitive, positive leading coeff.
fn gcd_modular_primitive(a: &UPoly, b: &UPoly) -> UPoly {
    let (da, db) = (a.degree().unwrap_or(0), b.degree().unwrap_or(0));
    if da == 0 || db == 0 {
        return UPoly::one();
    }
    let lcg = Integer::from(a.coeffs[da].gcd_ref(&b.coeffs[db]));
    let mut primes = modp::primes_below_2_32();
    // Chinese-remainder state: image degree, modulus, coefficients in [0, M).
    let mut cur_deg: Option<usize> = None;
    let mut modulus = Integer::from(1);
    let mut h: Vec<Integer> = Vec::new();
    let mut last_sym: Option<Vec<Integer>> = None;
    loop {
        let p = primes.next_prime() as u32;
        if lcg.mod_u(p) == 0 {
            continue;
        }
        let fp = modp::Zp::new(p as u64);
        let g = modp::upoly_gcd(&fp, &modp::reduce(a, &fp), &modp::reduce(b, &fp));
        let dg = g.len() - 1;
        if dg == 0 {
            return UPoly::one();
        }
        match cur_deg {
            Some(d) if dg > d => continue, // unlucky prime
            Some(d) if dg == d => {}
            _ => {
                cur_deg = Some(dg);
                modulus = Integer::from(1);
                h = vec![Integer::new(); dg + 1];
                last_sym = None;
            }
        }
        // image of (lcg / lc(G)) * G: the monic gcd times lcg mod p
        let l = lcg.mod_u(p) as u64;
        let img: Vec<u64> = g.iter().map(|&c| c * l % p as u64).collect();
        // CRT: h <- h + M * ((img - h) * M^{-1} mod p)
        let minv = fp.inv(modulus.mod_u(p) as u64);
        for (hi, &gi) in h.iter_mut().zip(img.iter()) {
            let hm = hi.mod_u(p) as u64;
            let t = (gi + p as u64 - hm) % p as u64 * minv % p as u64;
            if t != 0 {
                *hi += Integer::from(&modulus * t);
            }
        }
        modulus *= p;
        let half = Integer::from(&modulus >> 1);
        let sym: Vec<Integer> = h
            .iter()
            .map(|c| if *c > half { Integer::from(c - &modulus) } else { c.clone() })
            .collect();
        if last_sym.as_ref() == Some(&sym) {
            let cand = UPoly::from_coeffs(sym.clone()).primitive_part();
            if cand.degree() == cur_deg && a.div_exact(&cand).is_some() && b.div_exact(&cand).is_some()
            {
                return cand;
            }
        }
        last_sym = Some(sym);
    }
}

/// Reduction of integer polynomials into F_p[x] for the modular gcd and the rational roots; the
/// field and its polynomial arithmetic are `poly::primes` and `poly::modp` (one home).
pub(crate) mod modp {
    use super::UPoly;
    pub use crate::poly::primes::{upoly_gcd, PrimeStream, Zp};

    /// The primes below 2^32, descending (so that residues and `Integer::mod_u` fit in 32 bits).
    pub fn primes_below_2_32() -> PrimeStream {
        PrimeStream::below((1u64 << 32) - 1)
    }
    /// f mod p, low to high, no trailing zeros.
    pub fn reduce(f: &UPoly, fp: &Zp) -> Vec<u64> {
        let mut v: Vec<u64> = f.coeffs().iter().map(|c| fp.from_integer(c)).collect();
        crate::poly::primes::upoly_trim(&mut v);
        v
    }
}

// ------------------------------------------------------------------------------------------
// Substitutions used by Descartes' method
// ------------------------------------------------------------------------------------------

impl UPoly {
    /// Taylor shift `x -> x + 1` in place, O(n^2) integer additions.
    pub fn taylor_shift_one_in_place(&mut self) {
        let n = self.coeffs.len();
        if n < 2 {
            return;
        }
        let a = &mut self.coeffs;
        for i in 0..n - 1 {
            for j in (i..n - 1).rev() {
                let (lo, hi) = a.split_at_mut(j + 1);
                if hi[0] != 0 {
                    lo[j] += &hi[0];
                }
            }
        }
    }
    /// Taylor shift `x -> x + c` in place (multiply-adds; `c = ±1` uses additions only).
    pub fn taylor_shift_in_place(&mut self, c: &Integer) {
        if *c == 0 {
            return;
        }
        if *c == 1 {
            return self.taylor_shift_one_in_place();
        }
        let n = self.coeffs.len();
        if n < 2 {
            return;
        }
        let minus_one = *c == -1;
        let a = &mut self.coeffs;
        for i in 0..n - 1 {
            for j in (i..n - 1).rev() {
                let (lo, hi) = a.split_at_mut(j + 1);
                if hi[0] == 0 {
                    continue;
                }
                if minus_one {
                    lo[j] -= &hi[0];
                } else {
                    lo[j] += &hi[0] * c;
                }
            }
        }
    }
    /// `self(x + c)`.
    pub fn taylor_shift(&self, c: &Integer) -> UPoly {
        let mut p = self.clone();
        p.taylor_shift_in_place(c);
        p
    }
    /// Reversal `x^n self(1/x)` with `n = deg self` (low zero coefficients become a lower degree).
    pub fn reverse(&self) -> UPoly {
        let mut v = self.coeffs.clone();
        v.reverse();
        UPoly::from_coeffs(v)
    }
    /// Reversal in place.
    pub fn reverse_in_place(&mut self) {
        self.coeffs.reverse();
        self.normalize();
    }
    /// `self(a*x)`.
    pub fn compose_scale(&self, a: &Integer) -> UPoly {
        let mut v = self.coeffs.clone();
        let mut pw = Integer::from(1);
        for c in v.iter_mut().skip(1) {
            pw *= a;
            *c *= &pw;
        }
        UPoly::from_coeffs(v)
    }
    /// `self(-x)`.
    pub fn negate_var(&self) -> UPoly {
        let mut v = self.coeffs.clone();
        for c in v.iter_mut().skip(1).step_by(2) {
            *c = -std::mem::take(c);
        }
        UPoly::from_coeffs(v)
    }
    /// `self(2^k x)` for `k >= 0`, and `2^(-k n) self(2^k x)` for `k < 0` (`n = deg`), so the
    /// result stays integral: scaling by a power of two, shifts only, in place.
    pub fn scale_var_pow2_in_place(&mut self, k: i64) {
        let n = self.coeffs.len();
        if n == 0 || k == 0 {
            return;
        }
        if k > 0 {
            for (i, c) in self.coeffs.iter_mut().enumerate() {
                *c <<= (k as u64 * i as u64) as u32;
            }
        } else {
            let m = (-k) as u64;
            for (i, c) in self.coeffs.iter_mut().enumerate() {
                *c <<= (m * (n - 1 - i) as u64) as u32;
            }
        }
    }
    /// Divides all coefficients by their largest common power of two, in place (a positive
    /// factor: signs and roots are unchanged).
    pub fn remove_pow2_content_in_place(&mut self) {
        let tz = self.coeffs.iter().filter(|c| **c != 0).filter_map(|c| c.find_one(0)).min();
        if let Some(t) = tz {
            if t > 0 {
                for c in self.coeffs.iter_mut() {
                    *c >>= t;
                }
            }
        }
    }
    /// `gamma^n self((alpha x + beta) / gamma)` with `n = deg self`, `gamma != 0`: the image of
    /// the polynomial under an affine change of variable, kept integral.
    pub fn compose_affine(&self, alpha: &Integer, beta: &Integer, gamma: &Integer) -> UPoly {
        let n = match self.degree() {
            None => return UPoly::zero(),
            Some(n) => n,
        };
        // H(y) = gamma^n f(y / gamma): a_i gamma^(n-i)
        let mut v = self.coeffs.clone();
        if *gamma != 1 {
            let mut pw = Integer::from(1);
            for i in (0..n).rev() {
                pw *= gamma;
                v[i] *= &pw;
            }
        }
        let mut h = UPoly::from_coeffs(v);
        h.taylor_shift_in_place(beta);
        h.compose_scale(alpha)
    }
}

// ------------------------------------------------------------------------------------------
// Conversions, printing, parsing
// ------------------------------------------------------------------------------------------

impl UPoly {
    /// From rational coefficients (low degree first), multiplied by the positive lcm of the
    /// denominators: same roots and signs, integer coefficients.
    pub fn from_rationals(coeffs: &[Rational]) -> UPoly {
        let mut l = Integer::from(1);
        for c in coeffs {
            l.lcm_mut(c.denom());
        }
        UPoly::from_coeffs(
            coeffs
                .iter()
                .map(|c| Integer::from(c.numer() * Integer::from(l.div_exact_ref(c.denom()))))
                .collect(),
        )
    }
    pub fn to_rationals(&self) -> Vec<Rational> {
        self.coeffs.iter().map(|c| Rational::from(c)).collect()
    }
    /// From a multivariate polynomial that involves only variable `var` (uses `nvars()` and
    /// `terms()` only). Rational coefficients are cleared by the positive lcm of their
    /// denominators, so the result has the same roots and signs.
    pub fn from_mpoly(p: &MPoly, var: usize) -> Result<UPoly, UPolyError> {
        let nvars = p.nvars();
        if var >= nvars {
            return Err(UPolyError::VarOutOfRange { var, nvars });
        }
        let mut v: Vec<Rational> = Vec::new();
        for (e, c) in p.terms() {
            if e.iter().enumerate().any(|(i, &k)| i != var && k != 0) {
                return Err(UPolyError::NotUnivariate { var });
            }
            let k = e[var] as usize;
            if v.len() <= k {
                v.resize(k + 1, Rational::new());
            }
            v[k] += c;
        }
        Ok(UPoly::from_rationals(&v))
    }
    /// As a polynomial in variable `var` of a ring with `nvars` variables.
    pub fn to_mpoly(&self, nvars: usize, var: usize) -> MPoly {
        MPoly::from_terms(
            nvars,
            self.coeffs.iter().enumerate().filter(|(_, c)| **c != 0).map(|(i, c)| {
                let mut e = vec![0u32; nvars];
                e[var] = i as u32;
                (e, Rational::from(c))
            }),
        )
    }
    /// Prints like `3*x^2 - x + 1` with the given variable name ("0" for zero).
    pub fn to_string_with(&self, var: &str) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        let mut s = String::new();
        for (i, c) in self.coeffs.iter().enumerate().rev() {
            if *c == 0 {
                continue;
            }
            let neg = *c < 0;
            let abs = Integer::from(c.abs_ref());
            if s.is_empty() {
                if neg {
                    s.push('-');
                }
            } else {
                s.push_str(if neg { " - " } else { " + " });
            }
            let mon = match i {
                0 => String::new(),
                1 => var.to_string(),
                _ => format!("{var}^{i}"),
            };
            if i == 0 {
                s.push_str(&abs.to_string());
            } else if abs == 1 {
                s.push_str(&mon);
            } else {
                s.push_str(&format!("{abs}*{mon}"));
            }
        }
        s
    }
    /// Parses a coefficient list, low degree first: `"[-1, 0, 3]"` or `"-1 0 3"` is `3*x^2 - 1`.
    pub fn parse_coeff_list(s: &str) -> Result<UPoly, UPolyError> {
        let t = s.trim();
        let t = t.strip_prefix('[').unwrap_or(t);
        let t = t.strip_suffix(']').unwrap_or(t);
        let mut v = Vec::new();
        for tok in t.split(|ch: char| ch == ',' || ch.is_whitespace()).filter(|x| !x.is_empty()) {
            let c: Integer = tok
                .parse()
                .map_err(|_| UPolyError::Parse(format!("bad integer coefficient {tok:?}")))?;
            v.push(c);
        }
        Ok(UPoly::from_coeffs(v))
    }
    /// Parses the printed syntax: a sum of terms `c`, `c*x`, `x^k`, `c*x^k` (`**` accepted for
    /// `^`), integer coefficients, in any order, with the given variable name.
    pub fn parse(s: &str, var: &str) -> Result<UPoly, UPolyError> {
        let err = |m: String| UPolyError::Parse(m);
        let t: String = s.chars().filter(|c| !c.is_whitespace()).collect();
        let t = t.replace("**", "^");
        if t.is_empty() {
            return Err(err("empty input".into()));
        }
        // split into signed terms
        let mut terms: Vec<(bool, String)> = Vec::new();
        let mut cur = String::new();
        let mut neg = false;
        for (i, ch) in t.chars().enumerate() {
            if (ch == '+' || ch == '-') && !(cur.ends_with('^')) {
                if i > 0 {
                    if cur.is_empty() {
                        return Err(err(format!("misplaced sign in {s:?}")));
                    }
                    terms.push((neg, std::mem::take(&mut cur)));
                }
                neg = ch == '-';
            } else {
                cur.push(ch);
            }
        }
        if cur.is_empty() {
            return Err(err(format!("dangling sign in {s:?}")));
        }
        terms.push((neg, cur));
        let mut out = UPoly::zero();
        for (neg, term) in terms {
            let (coef, exp) = match term.find(var) {
                None => (term.as_str(), 0usize),
                Some(pos) => {
                    let before = &term[..pos];
                    let after = &term[pos + var.len()..];
                    let coef = before.strip_suffix('*').unwrap_or(before);
                    if !before.is_empty() && !before.ends_with('*') {
                        return Err(err(format!("expected '*' before {var} in {term:?}")));
                    }
                    let exp = if after.is_empty() {
                        1
                    } else if let Some(e) = after.strip_prefix('^') {
                        e.parse::<usize>()
                            .map_err(|_| err(format!("bad exponent in {term:?}")))?
                    } else {
                        return Err(err(format!("unexpected text after {var} in {term:?}")));
                    };
                    (coef, exp)
                }
            };
            let mut c: Integer = if coef.is_empty() {
                if exp == 0 {
                    return Err(err(format!("empty term in {s:?}")));
                }
                Integer::from(1)
            } else {
                coef.parse().map_err(|_| err(format!("bad coefficient {coef:?}")))?
            };
            if neg {
                c = -c;
            }
            out = out + UPoly::monomial(c, exp);
        }
        Ok(out)
    }
}

impl fmt::Display for UPoly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_string_with("x"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(v: &[i64]) -> UPoly {
        UPoly::from_i64s(v)
    }

    #[test]
    fn print_and_parse_round_trip() {
        let f = p(&[-1, 0, 3]);
        assert_eq!(f.to_string(), "3*x^2 - 1");
        assert_eq!(p(&[1, -1, 0, -2]).to_string_with("t"), "-2*t^3 - t + 1");
        assert_eq!(UPoly::parse("3*x^2 - 1", "x").unwrap(), f);
        assert_eq!(UPoly::parse("-2*t^3 - t + 1", "t").unwrap(), p(&[1, -1, 0, -2]));
        assert_eq!(UPoly::parse_coeff_list("[-1, 0, 3]").unwrap(), f);
        assert!(UPoly::parse("3*y", "x").is_err());
        assert_eq!(UPoly::zero().to_string(), "0");
    }

    #[test]
    fn pseudo_division_identity() {
        let a = p(&[3, -2, 0, 5, 7, 1]);
        let d = p(&[1, 0, 3]);
        let (q, r) = a.pseudo_div_rem(&d);
        let lc = Integer::from(3).pow(4u32);
        assert_eq!(a.scale(&lc), &(&q * &d) + &r);
        assert_eq!(a.pseudo_rem(&d), r);
        let (_, r2) = d.pseudo_div_rem(&p(&[1, 1]));
        assert_eq!(d.pseudo_rem(&p(&[1, 1])), r2);
        assert!(r.degree().unwrap() < 2);
        let prod = &a * &d;
        assert_eq!(prod.div_exact(&d), Some(a.clone()));
        assert_eq!(a.div_exact(&d), None);
    }

    #[test]
    fn gcd_modular_matches_prs() {
        let f = p(&[1, 2, 3, 4]);
        let g = p(&[-5, 0, 7]);
        let h = p(&[2, -3, 1, 9]);
        let a = &(&f * &g) * &p(&[6]);
        let b = &(&f * &h) * &p(&[4]);
        let g1 = a.gcd(&b);
        assert_eq!(g1, b.gcd_prs(&a));
        assert_eq!(g1, f.scale(&Integer::from(2)));
        assert_eq!(g.gcd(&h), UPoly::one());
    }

    #[test]
    fn square_free_part_removes_repeats() {
        let f = UPoly::from_integer_roots(&[1, 1, 2, 3, 3, 3]);
        assert_eq!(f.square_free_part(), UPoly::from_integer_roots(&[1, 2, 3]));
        assert!(!f.is_square_free());
        assert!(f.square_free_part().is_square_free());
    }

    #[test]
    fn substitutions_agree_with_evaluation() {
        let f = p(&[5, -3, 0, 2, -1]);
        for c in -3i64..=3 {
            let g = f.taylor_shift(&Integer::from(c));
            for x in -4i64..=4 {
                assert_eq!(
                    g.eval_integer(&Integer::from(x)),
                    f.eval_integer(&Integer::from(x + c))
                );
            }
        }
        // compose_affine: 3^4 f((2x - 1)/3)
        let h = f.compose_affine(&Integer::from(2), &Integer::from(-1), &Integer::from(3));
        for x in -4i64..=4 {
            let lhs = Rational::from(h.eval_integer(&Integer::from(x)));
            let rhs = f.eval(&Rational::from((2 * x - 1, 3))) * Rational::from(81);
            assert_eq!(lhs, rhs);
        }
        let mut s = f.clone();
        s.scale_var_pow2_in_place(-1); // 2^4 f(x/2)
        assert_eq!(
            Rational::from(s.eval_integer(&Integer::from(3))),
            f.eval(&Rational::from((3, 2))) * Rational::from(16)
        );
        assert_eq!(f.sign_at_dyadic(&Integer::from(3), 1), f.sign_at(&Rational::from((3, 2))));
        assert_eq!(f.reverse().reverse(), f);
        assert_eq!(f.negate_var().eval_integer(&Integer::from(2)), f.eval_integer(&Integer::from(-2)));
    }

    #[test]
    fn rational_conversion_clears_denominators() {
        let v = [Rational::from((1, 2)), Rational::from((-2, 3)), Rational::from(1)];
        let f = UPoly::from_rationals(&v);
        assert_eq!(f, p(&[3, -4, 6]));
    }
}
