//! The few exact operations the derivation of the model needs, written against the primitive
//! `MPoly` API (`from_terms`, `add_term`, `terms`) only.
//!
//! Why here and not in `poly`: the model must be derivable (and the certified solver must get its
//! system) without waiting for the general polynomial algorithms, and the tests of the model check
//! these small routines against `poly`'s own (`poly::det`, `MPoly::rem_monic`, ...), so the two
//! implementations vouch for each other. Everything is exact over Q.
//!
//! sqrt3 is the variable `s` of a ring, kept reduced modulo `s^2 - 3` (see `reduce_sqrt3`);
//! [`Qs`] is an exact constant `a + b sqrt3` of Q(sqrt3).

use crate::poly::MPoly;
use rug::ops::Pow;
use rug::Rational;

/// An exact element `a + b sqrt3` of Q(sqrt3).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Qs {
    pub a: Rational,
    pub b: Rational,
}

impl Qs {
    pub fn rat(a: Rational) -> Qs {
        Qs { a, b: Rational::new() }
    }
    pub fn new(a: Rational, b: Rational) -> Qs {
        Qs { a, b }
    }
    pub fn zero() -> Qs {
        Qs::rat(Rational::new())
    }
    pub fn is_zero(&self) -> bool {
        self.a == 0 && self.b == 0
    }
    pub fn add(&self, o: &Qs) -> Qs {
        Qs::new(Rational::from(&self.a + &o.a), Rational::from(&self.b + &o.b))
    }
    pub fn sub(&self, o: &Qs) -> Qs {
        Qs::new(Rational::from(&self.a - &o.a), Rational::from(&self.b - &o.b))
    }
    pub fn neg(&self) -> Qs {
        Qs::new(Rational::from(-&self.a), Rational::from(-&self.b))
    }
    /// (a + b s)(c + d s) = (ac + 3bd) + (ad + bc) s.
    pub fn mul(&self, o: &Qs) -> Qs {
        let bd = Rational::from(&self.b * &o.b);
        let a = Rational::from(&self.a * &o.a) + bd * 3u32;
        let b = Rational::from(&self.a * &o.b) + Rational::from(&self.b * &o.a);
        Qs::new(a, b)
    }
    /// 1 / (a + b s) = (a - b s) / (a^2 - 3 b^2); `None` for zero (sqrt3 is irrational, so the
    /// norm vanishes only at zero).
    pub fn inv(&self) -> Option<Qs> {
        if self.is_zero() {
            return None;
        }
        let norm = Rational::from(&self.a * &self.a) - Rational::from(&self.b * &self.b) * 3u32;
        Some(Qs::new(Rational::from(&self.a / &norm), Rational::from(-&self.b) / norm))
    }
    /// The value as a polynomial `a + b s` in a ring whose variable `s_var` stands for sqrt3.
    pub fn to_poly(&self, nvars: usize, s_var: usize) -> MPoly {
        let mut p = MPoly::constant(nvars, self.a.clone());
        let mut e = vec![0; nvars];
        e[s_var] = 1;
        p.add_term(e, self.b.clone());
        p
    }
    pub fn to_f64(&self) -> f64 {
        self.a.to_f64() + self.b.to_f64() * 3f64.sqrt()
    }
}

pub fn add(p: &MPoly, q: &MPoly) -> MPoly {
    let mut r = p.clone();
    for (e, c) in q.terms() {
        r.add_term(e.clone(), c.clone());
    }
    r
}

pub fn sub(p: &MPoly, q: &MPoly) -> MPoly {
    let mut r = p.clone();
    for (e, c) in q.terms() {
        r.add_term(e.clone(), Rational::from(-c));
    }
    r
}

pub fn scale(p: &MPoly, c: &Rational) -> MPoly {
    MPoly::from_terms(p.nvars(), p.terms().map(|(e, k)| (e.clone(), Rational::from(k * c))))
}

pub fn mul(p: &MPoly, q: &MPoly) -> MPoly {
    let n = p.nvars();
    assert_eq!(n, q.nvars(), "mul: rings differ");
    let mut r = MPoly::zero(n);
    for (e1, c1) in p.terms() {
        for (e2, c2) in q.terms() {
            let e: Vec<u32> = e1.iter().zip(e2).map(|(a, b)| a + b).collect();
            r.add_term(e, Rational::from(c1 * c2));
        }
    }
    r
}

/// Sum of the products `p_i q_i` (a dot product of polynomial vectors).
pub fn dot(p: &[MPoly], q: &[MPoly]) -> MPoly {
    assert_eq!(p.len(), q.len());
    let mut r = MPoly::zero(p[0].nvars());
    for (a, b) in p.iter().zip(q) {
        r = add(&r, &mul(a, b));
    }
    r
}

pub fn derivative(p: &MPoly, var: usize) -> MPoly {
    MPoly::from_terms(
        p.nvars(),
        p.terms().filter(|(e, _)| e[var] > 0).map(|(e, c)| {
            let mut f = e.clone();
            f[var] -= 1;
            (f, Rational::from(c * e[var]))
        }),
    )
}

/// Sets variable `var` to zero (the variable stays in the ring).
pub fn set_zero(p: &MPoly, var: usize) -> MPoly {
    MPoly::from_terms(p.nvars(), p.terms().filter(|(e, _)| e[var] == 0).map(|(e, c)| (e.clone(), c.clone())))
}

/// Normal form modulo `s^2 - 3` (s = variable `s_var`): every power `s^k` becomes
/// `3^(k div 2) s^(k mod 2)`.
pub fn reduce_sqrt3(p: &MPoly, s_var: usize) -> MPoly {
    MPoly::from_terms(
        p.nvars(),
        p.terms().map(|(e, c)| {
            let k = e[s_var];
            let mut f = e.clone();
            f[s_var] = k % 2;
            let three_pow = rug::Integer::from(3u32).pow(k / 2);
            (f, Rational::from(c * three_pow))
        }),
    )
}

/// Normal form modulo `var^2 - rest`, where `rest` does not contain `var`: every `var^k`
/// becomes `rest^(k div 2) var^(k mod 2)`. For the unit-quaternion relation N this is the
/// remainder of the division by the monic (in `var`) polynomial `var^2 - rest`, which is unique:
/// `p` lies in the ideal (N) exactly when the result is zero.
pub fn reduce_square(p: &MPoly, var: usize, rest: &MPoly) -> MPoly {
    assert!(rest.terms().all(|(e, _)| e[var] == 0), "reduce_square: rest contains the variable");
    let n = p.nvars();
    let mut powers = vec![MPoly::one(n)];
    let mut r = MPoly::zero(n);
    for (e, c) in p.terms() {
        let k = (e[var] / 2) as usize;
        while powers.len() <= k {
            let next = mul(powers.last().unwrap(), rest);
            powers.push(next);
        }
        let mut f = e.clone();
        f[var] %= 2;
        let mono = MPoly::from_terms(n, [(f, c.clone())]);
        r = add(&r, &mul(&mono, &powers[k]));
    }
    r
}

/// Moves variable i of `p` to position `map[i]` in a ring of `nvars` variables; `None` (for an
/// entry of `map`) means the variable must be absent from `p` (asserted).
pub fn project(p: &MPoly, nvars: usize, map: &[Option<usize>]) -> MPoly {
    assert_eq!(map.len(), p.nvars());
    MPoly::from_terms(
        nvars,
        p.terms().map(|(e, c)| {
            let mut f = vec![0; nvars];
            for (i, &k) in e.iter().enumerate() {
                match map[i] {
                    Some(j) => f[j] += k,
                    None => assert_eq!(k, 0, "project: a dropped variable is present"),
                }
            }
            (f, c.clone())
        }),
    )
}

/// Determinant by Laplace expansion along the first row: slow and obviously right, fine for the
/// 4x4 Jacobians of the model.
pub fn det_laplace(m: &[Vec<MPoly>]) -> MPoly {
    let n = m.len();
    assert!(n > 0 && m.iter().all(|r| r.len() == n), "det_laplace: not square");
    if n == 1 {
        return m[0][0].clone();
    }
    let mut r = MPoly::zero(m[0][0].nvars());
    for j in 0..n {
        if m[0][j].is_zero() {
            continue;
        }
        let minor: Vec<Vec<MPoly>> = m[1..]
            .iter()
            .map(|row| row.iter().enumerate().filter(|(k, _)| *k != j).map(|(_, p)| p.clone()).collect())
            .collect();
        let t = mul(&m[0][j], &det_laplace(&minor));
        r = if j % 2 == 0 { add(&r, &t) } else { sub(&r, &t) };
    }
    r
}

/// f64 value at a point (plain Horner-free evaluation: term by term).
pub fn eval_f64(p: &MPoly, x: &[f64]) -> f64 {
    assert_eq!(x.len(), p.nvars());
    p.terms()
        .map(|(e, c)| e.iter().zip(x).fold(c.to_f64(), |acc, (&k, &v)| acc * v.powi(k as i32)))
        .sum()
}

/// f64 value together with an upper bound of its rounding error, assuming the point is exact:
/// each term is a product of at most `deg + 1` roundings and the sum adds `#terms` more, so
/// |computed - exact| <= gamma * sum |term| with gamma = (deg + 2 + #terms) u / (1 - ...),
/// bounded generously here by 2 (deg + 2 + #terms) eps.
pub fn eval_f64_with_error(p: &MPoly, x: &[f64]) -> (f64, f64) {
    let mut sum = 0.0;
    let mut abs = 0.0;
    let mut deg = 0u32;
    for (e, c) in p.terms() {
        let t = e.iter().zip(x).fold(c.to_f64(), |acc, (&k, &v)| acc * v.powi(k as i32));
        deg = deg.max(e.iter().sum());
        sum += t;
        abs += t.abs();
    }
    // powi(k) itself is at most k roundings: counted in deg; the coefficient conversion is one
    // more rounding.
    let steps = (2 * deg + 3) as f64 + p.num_terms() as f64;
    (sum, 2.0 * steps * f64::EPSILON * abs + f64::MIN_POSITIVE)
}

/// Exact value at a rational point.
pub fn eval_exact(p: &MPoly, x: &[Rational]) -> Rational {
    assert_eq!(x.len(), p.nvars());
    let mut sum = Rational::new();
    for (e, c) in p.terms() {
        let mut t = c.clone();
        for (&k, v) in e.iter().zip(x) {
            if k > 0 {
                t *= Rational::from(v.pow(k as i32));
            }
        }
        sum += t;
    }
    sum
}
