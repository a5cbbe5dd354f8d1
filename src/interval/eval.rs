//! Evaluation of polynomials over boxes: the natural extension in the canonical monomial form,
//! a compiled form of it for speed, gradients, and the centred (mean-value) form.
//!
//! # The canonical form (the verifier relies on it)
//! For `p = sum_t c_t x^{e_t}` with the terms in the order of `MPoly::terms()` (increasing lex
//! order of the exponent vectors), the natural extension over a box `X` is computed as
//!
//! ```text
//! T_t   = C_t * P(0, e_t0) * P(1, e_t1) * ...   (left to right, only variables with e_ti > 0)
//! C_t   = I::from_rational(c_t)                   (tightest enclosure of the coefficient)
//! P(i,k)= X_i.powi(k)
//! F(X)  = T_1 + T_2 + ... + T_m                   (left to right; the zero polynomial gives [0,0])
//! ```
//!
//! Each step encloses, so `F(X)` holds `p(x)` for every real `x` in `X`. `eval_natural` and
//! `CompiledPoly::eval` perform exactly these operations in this order, so for a given interval
//! type and precision they return identical intervals (tested). An independent checker that
//! follows the same recipe gets the same bounds bit for bit.
//!
//! The gradient component `G_j` is the natural extension, in the same form, of `dp/dx_j`
//! computed term by term: `c_t e_tj x^{e_t - u_j}` for the terms with `e_tj > 0`, in the order of
//! `terms()` (subtracting `u_j` keeps the lex order, and no two such terms merge).

use super::traits::Interval;
use crate::poly::MPoly;
use rug::Rational;

/// One term's enclosure `C * prod_i X_i^{e_i}` in the canonical order.
fn term_natural<I: Interval>(c: I, e: &[u32], bx: &[I]) -> I {
    let mut t = c;
    for (i, &k) in e.iter().enumerate() {
        if k > 0 {
            t = t.mul(&bx[i].powi(k));
        }
    }
    t
}

/// Sums enclosures left to right (`T_1 + T_2 + ...`); `[0, 0]` for no terms.
fn sum_left_to_right<I: Interval>(mut terms: impl Iterator<Item = I>, ctx: &I::Ctx) -> I {
    match terms.next() {
        None => I::zero(ctx),
        Some(first) => terms.fold(first, |acc, t| acc.add(&t)),
    }
}

/// The natural extension of `p` over the box `bx` in the canonical monomial form (module docs).
/// `bx.len()` must equal `p.nvars()`.
pub fn eval_natural<I: Interval>(p: &MPoly, bx: &[I], ctx: &I::Ctx) -> I {
    assert_eq!(bx.len(), p.nvars(), "box dimension differs from the number of variables");
    sum_left_to_right(p.terms().map(|(e, c)| term_natural(I::from_rational(c, ctx), e, bx)), ctx)
}

/// The terms of `dp/dx_j`, computed from `p`'s terms (in `terms()` order).
pub fn derivative_terms(p: &MPoly, j: usize) -> Vec<(Vec<u32>, Rational)> {
    p.terms()
        .filter(|(e, _)| e[j] > 0)
        .map(|(e, c)| {
            let mut d = e.clone();
            d[j] -= 1;
            (d, Rational::from(c * e[j]))
        })
        .collect()
}

/// The natural extension of `dp/dx_j` over `bx` (same canonical form).
pub fn eval_partial_natural<I: Interval>(p: &MPoly, j: usize, bx: &[I], ctx: &I::Ctx) -> I {
    assert_eq!(bx.len(), p.nvars(), "box dimension differs from the number of variables");
    let d = derivative_terms(p, j);
    sum_left_to_right(d.iter().map(|(e, c)| term_natural(I::from_rational(c, ctx), e, bx)), ctx)
}

/// The interval gradient `(G_1(X), ..., G_n(X))`, each in the canonical form.
pub fn gradient_natural<I: Interval>(p: &MPoly, bx: &[I], ctx: &I::Ctx) -> Vec<I> {
    (0..p.nvars()).map(|j| eval_partial_natural(p, j, bx, ctx)).collect()
}

/// The centred (mean-value) form `F(M) + sum_i G_i(X) (X_i - M_i)` with `M = mid_point(X)`
/// componentwise. Encloses p over X because for x in X, p(x) = p(m) + grad p(xi).(x - m) with
/// xi on the segment [m, x], which lies in the box. Not intersected with the natural form; see
/// `eval_best`.
pub fn eval_centered<I: Interval>(p: &MPoly, bx: &[I], ctx: &I::Ctx) -> I {
    let m: Vec<I> = bx.iter().map(|x| x.mid_point()).collect();
    eval_centered_at(p, bx, &m, ctx)
}

/// The centred form around a given centre box `m`, which must lie inside `bx` (each `m_i` a
/// subset of `X_i`; a degenerate `m_i` is the usual case).
pub fn eval_centered_at<I: Interval>(p: &MPoly, bx: &[I], m: &[I], ctx: &I::Ctx) -> I {
    assert_eq!(m.len(), bx.len(), "centre and box differ in dimension");
    debug_assert!(m.iter().zip(bx).all(|(mi, xi)| mi.subset_of(xi)), "centre outside the box");
    let g = gradient_natural(p, bx, ctx);
    let mut acc = eval_natural(p, m, ctx);
    for i in 0..bx.len() {
        acc = acc.add(&g[i].mul(&bx[i].sub(&m[i])));
    }
    acc
}

/// The intersection of the natural and the centred forms (both enclose, so does the
/// intersection; it is never empty when both are correct, and falls back to the natural form
/// if it were).
pub fn eval_best<I: Interval>(p: &MPoly, bx: &[I], ctx: &I::Ctx) -> I {
    let n = eval_natural(p, bx, ctx);
    let c = eval_centered(p, bx, ctx);
    n.intersect(&c).unwrap_or(n)
}

/// An enclosure of p at a rational point (each coordinate enclosed by `from_rational`, then the
/// natural extension; exact-width 0 only when everything is representable).
pub fn eval_at_rational_point<I: Interval>(p: &MPoly, x: &[Rational], ctx: &I::Ctx) -> I {
    let bx: Vec<I> = x.iter().map(|v| I::from_rational(v, ctx)).collect();
    eval_natural(p, &bx, ctx)
}

/// The sign of p on the whole box when `eval_best` proves it: `Some(Greater)` if p > 0 on the
/// box, `Some(Less)` if p < 0, `None` when the enclosure contains 0 (undecided, or p vanishes).
///
/// # Examples
///
/// x^2 - x + 1 > 0 on [0, 1] (its minimum is 3/4): the natural extension alone gives [0, 2] and
/// cannot tell, the centred form proves it.
///
/// ```
/// use rps3::interval::{certified_sign, eval_natural, F64I};
/// use rps3::poly::parse_poly;
/// use std::cmp::Ordering;
///
/// let q = parse_poly("x^2 - x + 1", &["x"]).unwrap();
/// let bx = [F64I::new(0.0, 1.0)];
/// assert!(eval_natural(&q, &bx, &()).contains_zero());
/// assert_eq!(certified_sign(&q, &bx, &()), Some(Ordering::Greater));
/// // x^2 - x has range [-1/4, 0] there: enclosed, sign undecided.
/// let p = parse_poly("x^2 - x", &["x"]).unwrap();
/// let v = eval_natural(&p, &bx, &());
/// assert!(v.contains(-0.25) && v.contains(0.0));
/// assert_eq!(certified_sign(&p, &bx, &()), None);
/// ```
pub fn certified_sign<I: Interval>(p: &MPoly, bx: &[I], ctx: &I::Ctx) -> Option<std::cmp::Ordering> {
    let v = eval_best(p, bx, ctx);
    if v.is_positive() {
        Some(std::cmp::Ordering::Greater)
    } else if v.is_negative() {
        Some(std::cmp::Ordering::Less)
    } else {
        None
    }
}

/// A polynomial prepared for repeated evaluation: coefficients converted to intervals once,
/// exponents as (variable, power) lists, and each distinct power `X_i^k` computed once per
/// evaluation. Same operations in the same order as `eval_natural`, so the same result.
#[derive(Clone, Debug)]
pub struct CompiledPoly<I: Interval> {
    nvars: usize,
    ctx: I::Ctx,
    /// Distinct (variable, power >= 1) pairs, sorted.
    powers: Vec<(usize, u32)>,
    /// Per term: its coefficient enclosure and indices into `powers`, by increasing variable.
    terms: Vec<(I, Vec<usize>)>,
}

impl<I: Interval> CompiledPoly<I> {
    /// Compiles the terms of `p` in `terms()` order.
    pub fn new(p: &MPoly, ctx: &I::Ctx) -> Self {
        Self::from_terms(p.nvars(), p.terms().map(|(e, c)| (e.as_slice(), c)), ctx)
    }

    /// Compiles `dp/dx_j` (term by term, as in `derivative_terms`).
    pub fn partial(p: &MPoly, j: usize, ctx: &I::Ctx) -> Self {
        let d = derivative_terms(p, j);
        Self::from_terms(p.nvars(), d.iter().map(|(e, c)| (e.as_slice(), c)), ctx)
    }

    /// Compiles an explicit list of terms, evaluated in the given order.
    pub fn from_terms<'a>(nvars: usize, terms: impl Iterator<Item = (&'a [u32], &'a Rational)>, ctx: &I::Ctx) -> Self {
        let raw: Vec<(Vec<u32>, I)> = terms
            .map(|(e, c)| {
                assert_eq!(e.len(), nvars, "monomial length differs from nvars");
                (e.to_vec(), I::from_rational(c, ctx))
            })
            .collect();
        let mut powers: Vec<(usize, u32)> =
            raw.iter().flat_map(|(e, _)| e.iter().enumerate().filter(|(_, &k)| k > 0).map(|(i, &k)| (i, k))).collect();
        powers.sort_unstable();
        powers.dedup();
        let terms = raw
            .into_iter()
            .map(|(e, c)| {
                let idx = e
                    .iter()
                    .enumerate()
                    .filter(|(_, &k)| k > 0)
                    .map(|(i, &k)| powers.binary_search(&(i, k)).expect("power was collected"))
                    .collect();
                (c, idx)
            })
            .collect();
        CompiledPoly { nvars, ctx: ctx.clone(), powers, terms }
    }

    pub fn nvars(&self) -> usize {
        self.nvars
    }
    pub fn num_terms(&self) -> usize {
        self.terms.len()
    }

    /// The natural extension over `bx`, identical to `eval_natural`.
    pub fn eval(&self, bx: &[I]) -> I {
        assert_eq!(bx.len(), self.nvars, "box dimension differs from the number of variables");
        let pw: Vec<I> = self.powers.iter().map(|&(i, k)| bx[i].powi(k)).collect();
        sum_left_to_right(
            self.terms.iter().map(|(c, idx)| match idx.split_first() {
                // c * P1 * P2 * ... left to right; the first product reads c in place.
                None => c.clone(),
                Some((&first, rest)) => {
                    let mut t = c.mul(&pw[first]);
                    for &j in rest {
                        t = t.mul(&pw[j]);
                    }
                    t
                }
            }),
            &self.ctx,
        )
    }
}

/// A polynomial with its compiled gradient, for repeated natural / centred evaluation.
#[derive(Clone, Debug)]
pub struct CompiledWithGradient<I: Interval> {
    pub f: CompiledPoly<I>,
    pub grad: Vec<CompiledPoly<I>>,
}

impl<I: Interval> CompiledWithGradient<I> {
    pub fn new(p: &MPoly, ctx: &I::Ctx) -> Self {
        CompiledWithGradient {
            f: CompiledPoly::new(p, ctx),
            grad: (0..p.nvars()).map(|j| CompiledPoly::partial(p, j, ctx)).collect(),
        }
    }
    /// Natural extension of p over `bx`.
    pub fn eval(&self, bx: &[I]) -> I {
        self.f.eval(bx)
    }
    /// Interval gradient over `bx` (identical to `gradient_natural`).
    pub fn gradient(&self, bx: &[I]) -> Vec<I> {
        self.grad.iter().map(|g| g.eval(bx)).collect()
    }
    /// Centred form at the componentwise `mid_point` (identical to `eval_centered`).
    pub fn eval_centered(&self, bx: &[I]) -> I {
        let m: Vec<I> = bx.iter().map(|x| x.mid_point()).collect();
        self.eval_centered_at(bx, &m)
    }
    /// Centred form around a centre box `m` inside `bx` (identical to `eval_centered_at`).
    pub fn eval_centered_at(&self, bx: &[I], m: &[I]) -> I {
        let g = self.gradient(bx);
        let mut acc = self.f.eval(m);
        for i in 0..bx.len() {
            acc = acc.add(&g[i].mul(&bx[i].sub(&m[i])));
        }
        acc
    }
    /// Natural and centred forms intersected (identical to `eval_best`).
    pub fn eval_best(&self, bx: &[I]) -> I {
        let n = self.eval(bx);
        let c = self.eval_centered(bx);
        n.intersect(&c).unwrap_or(n)
    }
}
