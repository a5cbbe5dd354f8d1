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
        for i in (0..n).rev() {
            let da = self.terms.keys().map(|e| e[i]).max().unwrap() as u64;
            let db = other.terms.keys().map(|e| e[i]).max().unwrap() as u64;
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
            let mut acc: HashMap<u64, Integer> = HashMap::with_capacity(pa.len().max(pb.len()) * 4);
            for &(ea, ca) in &pa {
                for &(eb, cb) in &pb {
                    *acc.entry(ea + eb).or_default() += ca * cb;
                }
            }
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
