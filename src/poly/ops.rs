//! Ring operations on `MPoly` and the `std::ops` traits.
//!
//! Multiplication is the hot spot of the elimination code: it clears denominators, multiplies
//! integer coefficients into a hash-map accumulator (`mpz_addmul`, no gcd per term), packs the
//! exponent vectors into one `u64` when the degrees allow it, and divides by the common
//! denominator once per output term.

use super::mpoly::{MPoly, Monomial};
use rug::ops::NegAssign;
use rug::{Integer, Rational};
use std::collections::{BTreeMap, HashMap};
use std::hash::{BuildHasherDefault, Hasher};
use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

impl MPoly {
    /// self += sign * other, term by term.
    fn add_scaled_in_place(&mut self, other: &MPoly, negate: bool) {
        assert_eq!(self.nvars, other.nvars, "nvars differ");
        for (e, c) in &other.terms {
            if let Some(a) = self.terms.get_mut(e) {
                if negate {
                    *a -= c;
                } else {
                    *a += c;
                }
                if *a == 0 {
                    self.terms.remove(e);
                }
            } else {
                let c = if negate { Rational::from(-c) } else { c.clone() };
                self.terms.insert(e.clone(), c);
            }
        }
    }

    /// Coefficients times the lcm of their denominators (integers), and that lcm.
    fn integer_form(&self) -> (Vec<(&Monomial, Integer)>, Integer) {
        let mut den = Integer::from(1);
        for c in self.terms.values() {
            if *c.denom() != 1 {
                den.lcm_mut(c.denom());
            }
        }
        let ints = self
            .terms
            .iter()
            .map(|(e, c)| {
                if den == 1 {
                    (e, c.numer().clone())
                } else {
                    let f = Integer::from(&den / c.denom());
                    (e, f * c.numer())
                }
            })
            .collect();
        (ints, den)
    }

    /// Product (see the module doc for the method).
    pub fn mul_poly(&self, other: &MPoly) -> MPoly {
        assert_eq!(self.nvars, other.nvars, "nvars differ");
        let n = self.nvars;
        if self.is_zero() || other.is_zero() {
            return MPoly::zero(n);
        }
        if other.terms.len() == 1 {
            let (e, c) = other.terms.iter().next().unwrap();
            return self.mul_term(e, c);
        }
        if self.terms.len() == 1 {
            let (e, c) = self.terms.iter().next().unwrap();
            return other.mul_term(e, c);
        }
        let (a, da) = self.integer_form();
        let (b, db) = other.integer_form();
        let den = da * db;
        // Field width per variable, large enough for the product's degree in that variable.
        let mut shifts = vec![0u32; n];
        let mut widths = vec![0u32; n];
        let mut total = 0u32;
        let mut result_deg = vec![0u64; n];
        for i in (0..n).rev() {
            let da = self.terms.keys().map(|e| e[i]).max().unwrap() as u64;
            let db = other.terms.keys().map(|e| e[i]).max().unwrap() as u64;
            result_deg[i] = da + db;
            assert!(da + db <= u32::MAX as u64, "exponent overflow in a product (degree above u32::MAX)");
            widths[i] = 64 - (da + db).leading_zeros();
            shifts[i] = total;
            total += widths[i];
        }
        let finish = |acc: Vec<(Monomial, Integer)>| -> MPoly {
            let terms: BTreeMap<Monomial, Rational> = acc
                .into_iter()
                .filter(|(_, c)| *c != 0)
                .map(|(e, c)| (e, if den == 1 { Rational::from(c) } else { Rational::from((c, den.clone())) }))
                .collect();
            MPoly { nvars: n, terms }
        };
        if total <= 64 {
            let pack = |e: &Monomial| -> u64 { e.iter().zip(&shifts).map(|(&k, &s)| (k as u64) << s).sum() };
            let pa: Vec<(u64, &Integer)> = a.iter().map(|(e, c)| (pack(e), c)).collect();
            let pb: Vec<(u64, &Integer)> = b.iter().map(|(e, c)| (pack(e), c)).collect();
            let capacity = pa.len().max(pb.len()) * 4;
            // |sum of products| <= min(len) * max|a| * max|b|: if that fits in 126 bits the
            // accumulation runs in i128 without touching GMP.
            let max_bits = |v: &[(u64, &Integer)]| v.iter().map(|(_, c)| c.significant_bits()).max().unwrap_or(0);
            let count_bits = 64 - (pa.len().min(pb.len()) as u64).leading_zeros();
            let small = max_bits(&pa) <= 62 && max_bits(&pb) <= 62;
            let fits_i128 = small && max_bits(&pa) + max_bits(&pb) + count_bits <= 126;
            if fits_i128 {
                if let Some(out) = mul_dense_i128(&a, &b, &result_deg) {
                    return finish(out);
                }
            }
            let acc: Vec<(u64, Integer)> = if fits_i128 {
                let sa: Vec<(u64, i128)> = pa.iter().map(|&(e, c)| (e, c.to_i128().unwrap_or(0))).collect();
                let sb: Vec<(u64, i128)> = pb.iter().map(|&(e, c)| (e, c.to_i128().unwrap_or(0))).collect();
                let mut acc: HashMap<u64, i128, BuildHasherDefault<MixHasher>> =
                    HashMap::with_capacity_and_hasher(capacity, Default::default());
                for &(ea, ca) in &sa {
                    for &(eb, cb) in &sb {
                        *acc.entry(ea + eb).or_default() += ca * cb;
                    }
                }
                acc.into_iter().filter(|&(_, c)| c != 0).map(|(k, c)| (k, Integer::from(c))).collect()
            } else {
                let mut acc: HashMap<u64, Integer, BuildHasherDefault<MixHasher>> =
                    HashMap::with_capacity_and_hasher(capacity, Default::default());
                for &(ea, ca) in &pa {
                    for &(eb, cb) in &pb {
                        *acc.entry(ea + eb).or_default() += ca * cb;
                    }
                }
                acc.into_iter().collect()
            };
            let unpack = |key: u64| -> Monomial {
                (0..n)
                    .map(|i| {
                        let w = widths[i];
                        if w == 0 {
                            0
                        } else {
                            ((key >> shifts[i]) & (u64::MAX >> (64 - w))) as u32
                        }
                    })
                    .collect()
            };
            finish(acc.into_iter().map(|(k, c)| (unpack(k), c)).collect())
        } else {
            let mut acc: HashMap<Monomial, Integer> = HashMap::new();
            for (ea, ca) in &a {
                for (eb, cb) in &b {
                    let e: Monomial = ea.iter().zip(eb.iter()).map(|(x, y)| x + y).collect();
                    *acc.entry(e).or_default() += ca * cb;
                }
            }
            finish(acc.into_iter().collect())
        }
    }
}

/// A fast hasher for packed exponent keys (the splitmix64 finalizer: every key bit reaches the
/// low bits that pick the bucket). Not DoS-resistant, which does not matter for exponents.
#[derive(Default)]
struct MixHasher(u64);

impl Hasher for MixHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_u64(&mut self, x: u64) {
        let mut z = (self.0 ^ x).wrapping_add(0x9e37_79b9_7f4a_7c15);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        self.0 = z ^ (z >> 31);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

/// Largest dense accumulator (i128 slots) used by `mul_dense_i128`.
const DENSE_SLOTS_MAX: u64 = 1 << 22;

/// The product accumulated in a dense i128 array indexed by mixed-radix exponents, when the
/// box of result exponents is small compared with the number of term products (no hashing).
/// `None` when that box is too large. The caller has checked that every sum fits in i128.
fn mul_dense_i128(a: &[(&Monomial, Integer)], b: &[(&Monomial, Integer)], result_deg: &[u64]) -> Option<Vec<(Monomial, Integer)>> {
    let n = result_deg.len();
    let mut strides = vec![1u64; n];
    let mut slots = 1u64;
    for i in (0..n).rev() {
        strides[i] = slots;
        slots = slots.checked_mul(result_deg[i] + 1)?;
        if slots > DENSE_SLOTS_MAX {
            return None;
        }
    }
    let products = (a.len() as u64) * (b.len() as u64);
    if slots > 4 * products {
        return None;
    }
    let index = |e: &Monomial| -> usize { e.iter().zip(&strides).map(|(&k, &s)| k as u64 * s).sum::<u64>() as usize };
    let sa: Vec<(usize, i128)> = a.iter().map(|(e, c)| (index(e), c.to_i128().unwrap_or(0))).collect();
    let sb: Vec<(usize, i128)> = b.iter().map(|(e, c)| (index(e), c.to_i128().unwrap_or(0))).collect();
    let mut dense = vec![0i128; slots as usize];
    for &(ia, ca) in &sa {
        for &(ib, cb) in &sb {
            dense[ia + ib] += ca * cb;
        }
    }
    let out = dense
        .iter()
        .enumerate()
        .filter(|&(_, &c)| c != 0)
        .map(|(k, &c)| {
            let mut rest = k as u64;
            let e: Monomial = strides
                .iter()
                .map(|&s| {
                    let d = rest / s;
                    rest %= s;
                    d as u32
                })
                .collect();
            (e, Integer::from(c))
        })
        .collect();
    Some(out)
}

// ---- std::ops ----

impl AddAssign<&MPoly> for MPoly {
    fn add_assign(&mut self, rhs: &MPoly) {
        self.add_scaled_in_place(rhs, false);
    }
}
impl AddAssign<MPoly> for MPoly {
    fn add_assign(&mut self, rhs: MPoly) {
        if rhs.terms.len() > self.terms.len() {
            let lhs = std::mem::replace(self, rhs);
            self.add_scaled_in_place(&lhs, false);
        } else {
            self.add_scaled_in_place(&rhs, false);
        }
    }
}
impl SubAssign<&MPoly> for MPoly {
    fn sub_assign(&mut self, rhs: &MPoly) {
        self.add_scaled_in_place(rhs, true);
    }
}
impl SubAssign<MPoly> for MPoly {
    fn sub_assign(&mut self, rhs: MPoly) {
        self.add_scaled_in_place(&rhs, true);
    }
}
impl MulAssign<&MPoly> for MPoly {
    fn mul_assign(&mut self, rhs: &MPoly) {
        *self = self.mul_poly(rhs);
    }
}
impl MulAssign<MPoly> for MPoly {
    fn mul_assign(&mut self, rhs: MPoly) {
        *self = self.mul_poly(&rhs);
    }
}

impl Neg for MPoly {
    type Output = MPoly;
    fn neg(mut self) -> MPoly {
        for c in self.terms.values_mut() {
            c.neg_assign();
        }
        self
    }
}
impl Neg for &MPoly {
    type Output = MPoly;
    fn neg(self) -> MPoly {
        -self.clone()
    }
}

impl Add<&MPoly> for &MPoly {
    type Output = MPoly;
    fn add(self, rhs: &MPoly) -> MPoly {
        if self.terms.len() >= rhs.terms.len() {
            let mut out = self.clone();
            out += rhs;
            out
        } else {
            let mut out = rhs.clone();
            out += self;
            out
        }
    }
}
impl Add<MPoly> for MPoly {
    type Output = MPoly;
    fn add(mut self, rhs: MPoly) -> MPoly {
        self += rhs;
        self
    }
}
impl Add<&MPoly> for MPoly {
    type Output = MPoly;
    fn add(mut self, rhs: &MPoly) -> MPoly {
        self += rhs;
        self
    }
}
impl Add<MPoly> for &MPoly {
    type Output = MPoly;
    fn add(self, mut rhs: MPoly) -> MPoly {
        rhs += self;
        rhs
    }
}

impl Sub<&MPoly> for &MPoly {
    type Output = MPoly;
    fn sub(self, rhs: &MPoly) -> MPoly {
        let mut out = self.clone();
        out -= rhs;
        out
    }
}
impl Sub<MPoly> for MPoly {
    type Output = MPoly;
    fn sub(mut self, rhs: MPoly) -> MPoly {
        self -= &rhs;
        self
    }
}
impl Sub<&MPoly> for MPoly {
    type Output = MPoly;
    fn sub(mut self, rhs: &MPoly) -> MPoly {
        self -= rhs;
        self
    }
}
impl Sub<MPoly> for &MPoly {
    type Output = MPoly;
    fn sub(self, rhs: MPoly) -> MPoly {
        let mut out = -rhs;
        out += self;
        out
    }
}

impl Mul<&MPoly> for &MPoly {
    type Output = MPoly;
    fn mul(self, rhs: &MPoly) -> MPoly {
        self.mul_poly(rhs)
    }
}
impl Mul<MPoly> for MPoly {
    type Output = MPoly;
    fn mul(self, rhs: MPoly) -> MPoly {
        self.mul_poly(&rhs)
    }
}
impl Mul<&MPoly> for MPoly {
    type Output = MPoly;
    fn mul(self, rhs: &MPoly) -> MPoly {
        self.mul_poly(rhs)
    }
}
impl Mul<MPoly> for &MPoly {
    type Output = MPoly;
    fn mul(self, rhs: MPoly) -> MPoly {
        self.mul_poly(&rhs)
    }
}

/// Scaling by a rational constant.
impl Mul<&Rational> for &MPoly {
    type Output = MPoly;
    fn mul(self, rhs: &Rational) -> MPoly {
        self.scale(rhs)
    }
}
impl Mul<&Rational> for MPoly {
    type Output = MPoly;
    fn mul(mut self, rhs: &Rational) -> MPoly {
        if *rhs == 0 {
            return MPoly::zero(self.nvars);
        }
        for c in self.terms.values_mut() {
            *c *= rhs;
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The schoolbook product term by term through `add_term`: the reference for `mul_poly`.
    fn mul_naive(a: &MPoly, b: &MPoly) -> MPoly {
        let mut out = MPoly::zero(a.nvars());
        for (ea, ca) in a.terms() {
            for (eb, cb) in b.terms() {
                let e: Monomial = ea.iter().zip(eb).map(|(x, y)| x + y).collect();
                out.add_term(e, Rational::from(ca * cb));
            }
        }
        out
    }

    /// Deterministic pseudo-random polynomials (an LCG), with a given maximal exponent.
    fn sample(seed: u64, nvars: usize, terms: usize, maxexp: u32) -> MPoly {
        let mut s = seed;
        let mut next = move || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            s >> 33
        };
        let mut p = MPoly::zero(nvars);
        for _ in 0..terms {
            let e: Monomial = (0..nvars).map(|_| (next() % (maxexp as u64 + 1)) as u32).collect();
            let num = (next() % 41) as i64 - 20;
            let den = (next() % 6) as i64 + 1;
            p.add_term(e, Rational::from((num, den)));
        }
        p
    }

    #[test]
    #[should_panic(expected = "exponent overflow")]
    fn exponent_overflow_panics_instead_of_wrapping() {
        let big = MPoly::monomial(vec![u32::MAX - 1, 0], Rational::from(1)) + MPoly::var(2, 1);
        let _ = big.mul_poly(&(MPoly::var(2, 0) + MPoly::var(2, 1)).pow(2));
    }

    #[test]
    #[should_panic(expected = "exponent overflow")]
    fn exponent_overflow_panics_in_mul_term() {
        let big = MPoly::monomial(vec![u32::MAX, 0], Rational::from(1));
        let _ = big.mul_poly(&(MPoly::var(2, 0) + MPoly::var(2, 1)));
    }

    #[test]
    fn mul_poly_matches_schoolbook() {
        for seed in 0..40u64 {
            for &(nvars, maxexp) in &[(1usize, 9u32), (3, 4), (6, 2), (3, 5_000_000), (2, u32::MAX / 4)] {
                let a = sample(seed, nvars, 12, maxexp);
                let b = sample(seed + 1000, nvars, 9, maxexp);
                assert_eq!(a.mul_poly(&b), mul_naive(&a, &b), "seed {seed} nvars {nvars} maxexp {maxexp}");
                // Coefficients near and above the i128 accumulator's limit.
                for bits in [50u32, 58, 61, 62, 63, 64, 100] {
                    let big = Rational::from(Integer::from(1) << bits) - 1;
                    let (a, b) = (a.scale(&big), b.scale(&-Rational::from(&big + 2)));
                    assert_eq!(a.mul_poly(&b), mul_naive(&a, &b), "seed {seed} bits {bits}");
                }
            }
        }
    }
}
