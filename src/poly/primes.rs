//! Word-size prime fields and primality: the producers' one home for them (the independent
//! checker keeps its own copy on purpose, `verify::dv`).
//!
//! Two representations of F_p, each where it pays: [`Fp`] reduces products by Barrett's method
//! (modular gcds and resultants, `poly::modgcd`, `poly::modres`), [`Zp`] with [`Mont`] keeps
//! residues in Montgomery form (the Gaussian elimination of modular implicitization, `elim`).
//! [`is_prime_u64`] is a deterministic Miller-Rabin test for every u64 (the first 12 prime
//! bases suffice below 3.3e24).

use rug::{Integer, Rational};

/// The field F_p (p < 2^62, so sums stay below 2^63); public as a building block of other
/// modular algorithms (`poly::modres`). Products are reduced by Barrett's method with a
/// precomputed reciprocal (the generic `u128 %` was more than half of the run time).
#[derive(Clone, Copy, Debug)]
pub struct Fp {
    pub p: u64,
    /// floor(2^(2k) / p) with k the bit length of p.
    m: u64,
    k: u32,
}

impl Fp {
    /// F_p for 2 <= p < 2^62 (p prime for `inv` to be an inverse).
    pub fn new(p: u64) -> Fp {
        assert!((2..1u64 << 62).contains(&p), "Fp: modulus out of range");
        let k = 64 - p.leading_zeros();
        let m = ((1u128 << (2 * k)) / p as u128) as u64;
        Fp { p, m, k }
    }
    #[inline]
    pub fn add(self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p {
            s - self.p
        } else {
            s
        }
    }
    #[inline]
    pub fn sub(self, a: u64, b: u64) -> u64 {
        if a >= b {
            a - b
        } else {
            a + self.p - b
        }
    }
    /// a b mod p for a, b < p: Barrett, x = ab < 2^(2k), q = ((x >> (k-1)) m) >> (k+1) is at
    /// most 2 below floor(x / p), so x - q p < 3p needs at most two subtractions.
    #[inline]
    pub fn mul(self, a: u64, b: u64) -> u64 {
        let x = a as u128 * b as u128;
        let q = (((x >> (self.k - 1)) * self.m as u128) >> (self.k + 1)) as u64;
        let mut r = (x as u64).wrapping_sub(q.wrapping_mul(self.p));
        if r >= self.p {
            r -= self.p;
        }
        if r >= self.p {
            r -= self.p;
        }
        r
    }
    pub fn pow(self, mut a: u64, mut e: u64) -> u64 {
        let mut r = 1;
        while e > 0 {
            if e & 1 == 1 {
                r = self.mul(r, a);
            }
            a = self.mul(a, a);
            e >>= 1;
        }
        r
    }
    pub fn inv(self, a: u64) -> u64 {
        debug_assert!(a != 0);
        self.pow(a, self.p - 2)
    }
    /// n mod p in [0, p).
    pub fn of(self, n: &Integer) -> u64 {
        if let Some(v) = n.to_i64() {
            return v.rem_euclid(self.p as i64) as u64;
        }
        let pz = Integer::from(self.p);
        let mut r = Integer::from(n % &pz);
        if r < 0 {
            r += &pz;
        }
        r.to_u64_wrapping()
    }
}


/// Deterministic Miller-Rabin for 64-bit integers.
pub fn is_prime_u64(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    for sp in [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        if n % sp == 0 {
            return n == sp;
        }
    }
    let mut d = n - 1;
    let mut s = 0;
    while d % 2 == 0 {
        d /= 2;
        s += 1;
    }
    let f = Zp::new(n);
    'witness: for a in [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        let mut x = f.pow(a, d);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..s {
            x = f.mul(x, x);
            if x == n - 1 {
                continue 'witness;
            }
        }
        return false;
    }
    true
}


/// The prime field F_p.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Zp {
    pub p: u64,
    mo: Mont,
}

impl Zp {
    pub fn new(p: u64) -> Zp {
        assert!(p > 2 && p < (1u64 << 63) && p % 2 == 1, "prime out of range");
        Zp { p, mo: Mont::new(p) }
    }
    #[inline]
    pub fn add(&self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p {
            s - self.p
        } else {
            s
        }
    }
    #[inline]
    pub fn sub(&self, a: u64, b: u64) -> u64 {
        if a >= b {
            a - b
        } else {
            a + self.p - b
        }
    }
    #[inline]
    pub fn neg(&self, a: u64) -> u64 {
        if a == 0 {
            0
        } else {
            self.p - a
        }
    }
    /// a b mod p by two Montgomery reductions (a b R^-1, then times R^2 R^-1): no division.
    #[inline]
    pub fn mul(&self, a: u64, b: u64) -> u64 {
        self.mo.mul(self.mo.mul(a, b), self.mo.r2)
    }
    pub fn pow(&self, mut a: u64, mut e: u64) -> u64 {
        let mut r = 1u64;
        while e > 0 {
            if e & 1 == 1 {
                r = self.mul(r, a);
            }
            a = self.mul(a, a);
            e >>= 1;
        }
        r
    }
    /// Inverse of a nonzero element (Fermat).
    pub fn inv(&self, a: u64) -> u64 {
        assert!(a != 0, "inverse of zero mod p");
        self.pow(a, self.p - 2)
    }
    /// Reduces an integer mod p.
    pub fn from_integer(&self, n: &Integer) -> u64 {
        let r = Integer::from(n % self.p);
        let r = if r < 0 { r + self.p } else { r };
        r.to_u64().unwrap_or(0)
    }
    /// Reduces a rational mod p; `None` when p divides the denominator.
    pub fn from_rational(&self, q: &Rational) -> Option<u64> {
        let d = self.from_integer(q.denom());
        if d == 0 {
            return None;
        }
        Some(self.mul(self.from_integer(q.numer()), self.inv(d)))
    }
    pub fn from_i64(&self, v: i64) -> u64 {
        let r = v.rem_euclid(self.p as i64);
        r as u64
    }
    /// A square root of `a` if it is a square (Tonelli-Shanks).
    pub fn sqrt(&self, a: u64) -> Option<u64> {
        if a == 0 {
            return Some(0);
        }
        let p = self.p;
        if self.pow(a, (p - 1) / 2) != 1 {
            return None;
        }
        if p % 4 == 3 {
            return Some(self.pow(a, (p + 1) / 4));
        }
        let mut q = p - 1;
        let mut s = 0u32;
        while q % 2 == 0 {
            q /= 2;
            s += 1;
        }
        let mut zn = 2u64;
        while self.pow(zn, (p - 1) / 2) != p - 1 {
            zn += 1;
        }
        let mut m = s;
        let mut c = self.pow(zn, q);
        let mut t = self.pow(a, q);
        let mut r = self.pow(a, (q + 1) / 2);
        while t != 1 {
            let mut i = 0u32;
            let mut t2 = t;
            while t2 != 1 {
                t2 = self.mul(t2, t2);
                i += 1;
            }
            let b = self.pow(c, 1u64 << (m - i - 1));
            m = i;
            c = self.mul(b, b);
            t = self.mul(t, c);
            r = self.mul(r, b);
        }
        Some(r)
    }
}


/// Montgomery arithmetic mod an odd p < 2^63: products reduced without a division, which makes
/// the Gaussian elimination below about five times faster than `u128 % p`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mont {
    p: u64,
    /// -p^-1 mod 2^64
    pinv_neg: u64,
    /// 2^128 mod p
    r2: u64,
}

impl Mont {
    pub fn new(p: u64) -> Mont {
        let mut inv: u64 = 1;
        for _ in 0..6 {
            inv = inv.wrapping_mul(2u64.wrapping_sub(p.wrapping_mul(inv)));
        }
        let r = ((1u128 << 64) % p as u128) as u64;
        let r2 = ((r as u128 * r as u128) % p as u128) as u64;
        Mont { p, pinv_neg: inv.wrapping_neg(), r2 }
    }
    #[inline]
    pub fn redc(&self, t: u128) -> u64 {
        let m = (t as u64).wrapping_mul(self.pinv_neg);
        let u = ((t + m as u128 * self.p as u128) >> 64) as u64;
        if u >= self.p {
            u - self.p
        } else {
            u
        }
    }
    #[inline]
    pub fn mul(&self, a: u64, b: u64) -> u64 {
        self.redc(a as u128 * b as u128)
    }
    pub fn to_mont(&self, a: u64) -> u64 {
        self.mul(a, self.r2)
    }
    pub fn from_mont(&self, a: u64) -> u64 {
        self.redc(a as u128)
    }
}

/// The primes below 2^62, in decreasing order (an endless supply for CRT).
pub struct PrimeStream {
    next: u64,
}

impl PrimeStream {
    pub fn new() -> Self {
        PrimeStream { next: (1u64 << 62) - 1 }
    }
    /// The primes below `start` (odd start), decreasing: a supply disjoint from `new()`'s first
    /// primes, for independent checks.
    pub fn below(start: u64) -> Self {
        PrimeStream { next: start | 1 }
    }
}

impl PrimeStream {
    /// The next prime of the supply; the supplies used are far larger than any computation's
    /// need, so running out is a bug, not an input error.
    pub fn next_prime(&mut self) -> u64 {
        self.next().expect("ran out of primes")
    }
}

impl Default for PrimeStream {
    fn default() -> Self {
        Self::new()
    }
}

impl Iterator for PrimeStream {
    type Item = u64;
    fn next(&mut self) -> Option<u64> {
        while self.next > 3 {
            let c = self.next;
            self.next -= 2;
            if is_prime_u64(c) {
                return Some(c);
            }
        }
        None
    }
}

// ---------------------------------------------------------------------------------------------
// The dense F_p[x] operations the exact side needs too (gcds and evaluations of `poly::upoly`
// and `roots::rational`); the rest of F_p[x] is `poly::modp`.

pub fn upoly_trim(a: &mut Vec<u64>) {
    while a.last() == Some(&0) {
        a.pop();
    }
}

/// Remainder of a modulo b (b nonzero).
pub fn upoly_rem(f: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let mut r = a.to_vec();
    upoly_trim(&mut r);
    let db = b.len() - 1;
    let inv = if b[db] == 1 { 1 } else { f.inv(b[db]) };
    while r.len() > db {
        let k = r.len() - 1;
        let q = f.mul(r[k], inv);
        let shift = k - db;
        for i in 0..=db {
            r[shift + i] = f.sub(r[shift + i], f.mul(q, b[i]));
        }
        upoly_trim(&mut r);
    }
    r
}

pub fn upoly_gcd(f: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let mut x = a.to_vec();
    let mut y = b.to_vec();
    upoly_trim(&mut x);
    upoly_trim(&mut y);
    while !y.is_empty() {
        let r = upoly_rem(f, &x, &y);
        x = y;
        y = r;
    }
    if let Some(&l) = x.last() {
        let inv = f.inv(l);
        for c in x.iter_mut() {
            *c = f.mul(*c, inv);
        }
    }
    x
}

/// Evaluates a dense univariate polynomial.
pub fn upoly_eval(f: &Zp, a: &[u64], x: u64) -> u64 {
    a.iter().rev().fold(0u64, |acc, &c| f.add(f.mul(acc, x), c))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primes_are_prime() {
        let mut ps = PrimeStream::new();
        let p = ps.next_prime();
        assert!(p < 1 << 62 && p > (1 << 62) - 1000);
        // trial division up to 2^31 would be slow; check against small composites instead
        assert!(!is_prime_u64(3_215_031_751)); // strong pseudoprime to bases 2, 3, 5, 7
        assert!(is_prime_u64(1_000_000_007));
        assert!(!is_prime_u64(1_000_000_007u64 * 998_244_353));
    }
}
