//! Dense trivariate polynomials with f64 coefficients, each carried with an a priori bound on
//! its rounding error: Taylor shifts, face restrictions and range bounds whose error models are
//! proven in the doc comments below (gamma_K bounds for K roundings, underflow slack). The
//! checker of `rps3/aspects/2` runs its leaf proofs on them (`verify::aspects`): f64 speed
//! without rounding-mode changes, with every result enclosing the exact one.
//!
//! Work accounting: every operation adds its coefficient updates to a per-thread count
//! ([`work_spent`]), so that a checker can stop a proof that runs past its allowance.

use crate::interval::F64I;
use crate::poly::MPoly;

thread_local! {
    /// Work units spent on this thread (never reset; differences are what count).
    static WORK: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// Adds `n` work units to this thread's count.
pub fn add_work(n: u64) {
    WORK.with(|w| w.set(w.get().saturating_add(n)));
}

/// The work units spent on this thread so far.
pub fn work_spent() -> u64 {
    WORK.with(|w| w.get())
}

/// Relative error bound of one Taylor shift or face restriction (>= gamma_K for the at most
/// K = 2 (n0 + n1 + n2) <= 240 roundings along any path of the triangular schemes used, see
/// [`MAX_POLY3_LEN_SUM`]).
pub const REL: f64 = 1e-13;
/// Relative slack for the sums of a range bound (<= MAX_POLY3_TERMS terms, products of at most
/// 4 rounded factors and powers: gamma_5100 < 5.7e-13).
pub const REL_SUM: f64 = 1e-12;
/// Absolute slack per coefficient (underflow: every rounding adds at most 2^-1074).
pub const TINY: f64 = 1e-280;
/// Largest n0 + n1 + n2 (degree + 1 per axis) and n0 n1 n2 of a dense chart polynomial: the
/// error model of [`Poly3::shift`] counts on at most K = 2 (n0 + n1 + n2) <= 240 roundings per
/// path (gamma_240 < 2.7e-14 < REL), that of [`Poly3::range`] on at most 5000 terms per sum
/// (gamma_5100 < 5.7e-13 < REL_SUM). The design decides the shapes, so
/// `verify::aspects::CubePolys::new` checks them; the committed chart polynomials reach 15 + 13 + 14 = 42 and
/// 15 * 13 * 14 = 2730.
pub const MAX_POLY3_LEN_SUM: usize = 120;
pub const MAX_POLY3_TERMS: usize = 5000;
/// Absolute slack per step of a Taylor shift (two underflowing products, 2^-1075 each; see
/// [`Poly3::shift`]).
pub const ETA: f64 = f64::from_bits(4); // 4 * 2^-1074 = 2^-1072

/// A polynomial in 3 variables with dense f64 coefficients, each known up to an error bound:
/// the exact coefficient lies in [val - err, val + err].
#[derive(Clone, Debug)]
pub struct Poly3 {
    pub n: [usize; 3],
    pub val: Vec<f64>,
    pub err: Vec<f64>,
}

/// One axis of [`Poly3::shift`] on `len` consecutive rows of `row` coefficients starting at
/// `base` (row t holds the coefficients of degree t along the axis): the synthetic division
/// `row_j += c row_(j+1)` for the values `a` and, with `BOUNDS`, `|c|` for the bounds `b` plus
/// ETA per step; trailing zero rows are trimmed first. Returns the coefficient updates done.
#[inline]
fn shift_rows<const BOUNDS: bool>(a: &mut [f64], b: &mut [f64], base: usize, len: usize, row: usize, cv: f64, ca: f64) -> u64 {
    let zero_row = |t: usize| (base + t * row..base + (t + 1) * row).all(|x| a[x] == 0.0 && (!BOUNDS || b[x] == 0.0));
    let mut len = len;
    while len > 0 && zero_row(len - 1) {
        len -= 1;
    }
    if len < 2 {
        return 0;
    }
    if row == 1 {
        let a = &mut a[base..base + len];
        for i in 0..len - 1 {
            for j in (i..len - 1).rev() {
                a[j] += cv * a[j + 1];
            }
        }
        if BOUNDS {
            let b = &mut b[base..base + len];
            for i in 0..len - 1 {
                for j in (i..len - 1).rev() {
                    b[j] += ca * b[j + 1] + ETA;
                }
            }
        }
    } else {
        for i in 0..len - 1 {
            for j in (i..len - 1).rev() {
                let at = base + j * row;
                let (lo_a, hi_a) = a[at..at + 2 * row].split_at_mut(row);
                for (x, y) in lo_a.iter_mut().zip(hi_a.iter()) {
                    *x += cv * y;
                }
                if BOUNDS {
                    let (lo_b, hi_b) = b[at..at + 2 * row].split_at_mut(row);
                    for (x, y) in lo_b.iter_mut().zip(hi_b.iter()) {
                        *x += ca * y + ETA;
                    }
                }
            }
        }
    }
    (len * (len - 1) / 2 * row) as u64
}

impl Poly3 {
    pub fn from_mpoly(p: &MPoly) -> Poly3 {
        let n: [usize; 3] = std::array::from_fn(|k| p.degree_in(k).unwrap_or(0) as usize + 1);
        let mut val = vec![0.0; n[0] * n[1] * n[2]];
        let mut err = vec![0.0; val.len()];
        for (e, c) in p.terms() {
            let i = (e[0] as usize * n[1] + e[1] as usize) * n[2] + e[2] as usize;
            let iv = F64I::from_rational(c);
            val[i] = iv.lo;
            err[i] = (iv.hi - iv.lo).next_up();
        }
        Poly3 { n, val, err }
    }
    #[inline(always)]
    fn at(&self, i: usize, j: usize, k: usize) -> usize {
        (i * self.n[1] + j) * self.n[2] + k
    }
    /// Coefficients of p(c + h) in h (Taylor shift by repeated synthetic division along each
    /// axis, `a[j] += c a[j + 1]`, lines trimmed after their last nonzero entry: the skipped
    /// steps add exact zeros, so the result is the same).
    ///
    /// Error model (why the result is an enclosure). Let L be the same scheme run on
    /// nonnegative numbers with |c| in place of c: linear, positive, monotone.
    /// - Rounding: on any path from an input coefficient to an output one, an elementary term
    ///   is rounded at most twice per pass (the product that moves it, the sum at the position
    ///   it sits in; each pass writes a position once), so at most K = 2 (n0 + n1 + n2 - 3)
    ///   times; K <= 2 MAX_POLY3_LEN_SUM (checked by `verify::aspects::CubePolys::new`) keeps gamma_K below
    ///   1e-13 = REL. With normal results the computed coefficient is sum_t t (1 + theta_t), |theta_t|
    ///   <= gamma_K, so its error is at most REL L(|a0|), a0 the input values. A product that
    ///   underflows has instead an absolute error <= 2^-1075 (a sum that underflows is exact).
    /// - Input errors: the exact coefficients lie within e0 of a0; the shift moves those
    ///   errors by at most L(e0).
    /// - So `b` runs L on b0 = e0 + REL |a0| + ETA and adds ETA = 2^-1072 at every step: that
    ///   covers the absolute error of this step's product in `a` and of the product in `b`
    ///   itself (each <= 2^-1075, then carried on by L like an input error). Every other
    ///   rounding of `b` is relative (at most 3 per pass and 2 at the start: 2K + 2 in all), so the
    ///   computed b is at least (1 - gamma_(2K+2)) times the exact bound; the factor 1 + REL_SUM
    ///   (1e-12 > gamma_(2K+2) for K <= 2000) and one ulp up restore it.
    /// Overflow gives inf (then no sign is certified); a NaN makes every later range entire.
    pub fn shift(&self, c: &[f64; 3]) -> Poly3 {
        let n = self.n;
        let moved: Vec<usize> = (0..3).filter(|&ax| c[ax] != 0.0 && n[ax] >= 2).collect();
        if moved.is_empty() {
            return self.clone();
        }
        let mut a = self.val.clone();
        let mut b: Vec<f64> = a
            .iter()
            .zip(&self.err)
            .map(|(x, e)| if *x == 0.0 && *e == 0.0 { 0.0 } else { e + REL * x.abs() + ETA })
            .collect();
        let work = self.synthetic::<true>(c, &mut a, &mut b);
        let e = b.iter().map(|x| if *x == 0.0 { 0.0 } else { (x * (1.0 + REL_SUM)).next_up() }).collect();
        add_work(work + a.len() as u64);
        Poly3 { n, val: a, err: e }
    }
    /// The synthetic divisions of [`Poly3::shift`] on the values `a` (and with `BOUNDS` the
    /// bounds `b`): axis 2 first, line by line (its lines are contiguous and, on the sparse
    /// chart polynomials, mostly short), then axes 1 and 0, whose steps add whole contiguous rows
    /// (of n2, resp. n1 n2 coefficients) at once. Returns the coefficient updates done.
    fn synthetic<const BOUNDS: bool>(&self, c: &[f64; 3], a: &mut [f64], b: &mut [f64]) -> u64 {
        let n = self.n;
        let mut work = 0u64;
        for ax in [2, 1, 0] {
            if c[ax] == 0.0 || n[ax] < 2 {
                continue;
            }
            let (cv, ca) = (c[ax], c[ax].abs());
            match ax {
                2 => {
                    for line in 0..n[0] * n[1] {
                        work += shift_rows::<BOUNDS>(a, b, line * n[2], n[2], 1, cv, ca);
                    }
                }
                1 => {
                    for i in 0..n[0] {
                        work += shift_rows::<BOUNDS>(a, b, i * n[1] * n[2], n[1], n[2], cv, ca);
                    }
                }
                _ => work += shift_rows::<BOUNDS>(a, b, 0, n[0], n[1] * n[2], cv, ca),
            }
        }
        work
    }

    /// The range of the polynomial over the box c + [-r, r] (c, r as from `exact_centre` (in `verify::aspects::cube`)),
    /// as `self.shift(c).range(r, [0, 0, 0])` bounds it but at half the cost: only the values
    /// are shifted, and their error is bounded at once over the box instead of per coefficient.
    ///
    /// Why that bound holds. With L the positive scheme of [`Poly3::shift`] (|c| for c), the
    /// computed shifted values err by at most REL L(|a0|) + L(e0) + U coefficientwise (same
    /// rounding and input-error analysis; U the carried underflow errors). Over |h_k| <= r_k,
    /// sum_alpha L(x)_alpha r^alpha = sum_beta x_beta (|c| + r)^beta (binomial theorem, per axis),
    /// so the values' error moves the range by at most B(|c| + r), B = REL |a0| + e0 >= 0,
    /// evaluated upwards at x = |c| + r rounded up (B increases with x >= 0): powers by
    /// repeated products, each (and each product of powers) raised to at least 2^-999 (one
    /// below that may have underflowed and is at most 2^-999 exactly), then a sum of nonnegative terms: all of it at most
    /// gamma_(N + 2 n) low (hence the factor 1 + REL_SUM), plus 2^-1075 per underflowing
    /// product of a coefficient (within TINY). U: each of the S steps may lose
    /// 2^-1075 to underflow, carried by L to at most 2^-1075 max(1, x)^(n - 1) per axis at the
    /// range (x = |c| + r again), so U <= S 2^-1074 prod_k max(1, x_k)^(n_k - 1).
    pub fn range_at(&self, c: &[f64; 3], r: &[f64; 3]) -> F64I {
        let n = self.n;
        let mut a = self.val.clone();
        let steps = self.synthetic::<false>(c, &mut a, &mut []);
        add_work(steps + a.len() as u64);
        let x: [f64; 3] = std::array::from_fn(|k| (c[k].abs() + r[k]).next_up());
        // Powers of x rounded to nearest, each kept >= 2^-999: an upper bound of the exact power
        // within a relative gamma_t (2^-999 is one when the power underflows).
        let floor = f64::from_bits(0x018 << 52); // 2^-999
        let pw: Vec<Vec<f64>> = (0..3)
            .map(|k| {
                let mut v = vec![1.0f64; n[k]];
                for t in 1..n[k] {
                    v[t] = (v[t - 1] * x[k]).max(floor);
                }
                v
            })
            .collect();
        let mut bound = 0.0f64;
        for i in 0..n[0] {
            for j in 0..n[1] {
                let pij = (pw[0][i] * pw[1][j]).max(floor);
                let row = self.at(i, j, 0);
                for (k, (v, e)) in self.val[row..row + n[2]].iter().zip(&self.err[row..row + n[2]]).enumerate() {
                    if *v != 0.0 || *e != 0.0 {
                        bound += (REL * v.abs() + e) * (pij * pw[2][k]).max(floor);
                    }
                }
            }
        }
        let grow: f64 = (0..3).map(|k| x[k].max(1.0).powi(n[k] as i32 - 1)).product();
        let under = steps as f64 * f64::from_bits(2) * grow * 2.0;
        let values = Poly3 { n, val: a, err: Vec::new() };
        let rv = values.range_values(r);
        let slack = ((bound * (1.0 + REL_SUM) + TINY) * (1.0 + REL_SUM) + under).next_up();
        rv.add(F64I::new(-slack, slack))
    }

    /// The value at the point x (exact f64 coordinates), enclosed ([`SparsePoly3::value_at`]).
    pub fn value_at(&self, x: &[f64; 3]) -> F64I {
        SparsePoly3::new(self).value_at(x)
    }
    /// The partial derivative along axis k: each coefficient times its exponent (at most 13,
    /// one rounding, covered by REL relative), moved down one degree.
    pub fn derivative(&self, k: usize) -> Poly3 {
        let n = self.n;
        add_work(self.val.len() as u64);
        let mut nn = n;
        nn[k] = (n[k] - 1).max(1);
        let len = nn[0] * nn[1] * nn[2];
        let mut out = Poly3 { n: nn, val: vec![0.0; len], err: vec![0.0; len] };
        for i in 0..n[0] {
            for j in 0..n[1] {
                for l in 0..n[2] {
                    let e = [i, j, l];
                    if e[k] == 0 {
                        continue;
                    }
                    let mut d = e;
                    d[k] -= 1;
                    let (src, dst) = (self.at(i, j, l), out.at(d[0], d[1], d[2]));
                    let m = e[k] as f64;
                    let x = self.val[src] * m;
                    out.val[dst] = x;
                    out.err[dst] = (self.err[src] * m * (1.0 + REL) + REL * x.abs() + TINY).next_up();
                }
            }
        }
        out
    }
    /// The polynomial with h_k fixed to t (degree 0 in axis k afterwards).
    pub fn face(&self, k: usize, t: f64) -> Poly3 {
        let n = self.n;
        add_work(self.val.len() as u64);
        let mut nn = n;
        nn[k] = 1;
        let pw: Vec<f64> = (0..n[k]).map(|i| t.powi(i as i32)).collect();
        let mut out = Poly3 { n: nn, val: vec![0.0; nn[0] * nn[1] * nn[2]], err: vec![0.0; nn[0] * nn[1] * nn[2]] };
        for i in 0..n[0] {
            for j in 0..n[1] {
                for l in 0..n[2] {
                    let src = self.at(i, j, l);
                    let ijk = [i, j, l];
                    let mut d = ijk;
                    d[k] = 0;
                    let dst = out.at(d[0], d[1], d[2]);
                    let p = pw[ijk[k]];
                    if t != 0.0 && p.abs() < f64::MIN_POSITIVE {
                        // t^i may have underflowed (lost its relative accuracy): the term is
                        // only bounded, by an outward power.
                        let p_hi = F64I::point(t.abs()).powi(ijk[k] as u32).hi;
                        out.err[dst] += (self.val[src].abs() + self.err[src]) * p_hi;
                        continue;
                    }
                    out.val[dst] += self.val[src] * p;
                    // |p| error <= REL relative; the magnitude term covers the sums' rounding.
                    out.err[dst] += self.err[src] * p.abs() + REL * (self.val[src] * p).abs();
                }
            }
        }
        for x in out.err.iter_mut() {
            *x = (*x * (1.0 + REL_SUM) + TINY).next_up();
        }
        out
    }
    /// Range of the partial derivative of order `der` of the polynomial over h in [-r, r]
    /// (componentwise, r >= 0). Each term s_alpha d^der h^alpha is bounded by |s| ff r^(alpha -
    /// der), with sign information when every exponent of alpha - der is even; rounding of the
    /// sums and products is covered by REL_SUM relative slack (all factors and partial products
    /// normal: relative errors only). A term whose factors may have underflowed is only bounded,
    /// by (|s| + err) times an outward-rounded power (`uf`); an underflowing product s p or
    /// err p errs by at most 2^-1075 each, within TINY.
    pub fn range(&self, r: &[f64; 3], der: [usize; 3]) -> F64I {
        let n = self.n;
        if (0..3).any(|k| der[k] >= n[k]) {
            return F64I::ZERO;
        }
        add_work(self.val.len() as u64);
        let pw: Vec<Vec<f64>> = (0..3).map(|k| (0..n[k]).map(|t| r[k].powi(t as i32)).collect()).collect();
        // No factor or partial product can underflow when the product of the smallest powers
        // per axis (each <= 1) is far above 2^-1022 (computed to within a few ulps).
        let smallest: f64 = (0..3).map(|k| if r[k] == 0.0 { 1.0 } else { pw[k][n[k] - 1 - der[k]].min(1.0) }).product();
        match (smallest >= 1e-290, self.err.is_empty()) {
            (true, false) => self.range_terms::<false, true>(r, der, &pw),
            (false, false) => self.range_terms::<true, true>(r, der, &pw),
            (true, true) => self.range_terms::<false, false>(r, der, &pw),
            (false, true) => self.range_terms::<true, false>(r, der, &pw),
        }
    }

    /// [`Poly3::range`] of a polynomial whose coefficients are exactly its values (`err`
    /// empty: the caller accounts for their errors).
    fn range_values(&self, r: &[f64; 3]) -> F64I {
        debug_assert!(self.err.is_empty());
        self.range(r, [0, 0, 0])
    }

    /// The sums of [`Poly3::range`]; with `CHECK`, terms whose factors may have underflowed are
    /// only bounded (`uf`); without `ERR`, the coefficients are exact (no `err`).
    fn range_terms<const CHECK: bool, const ERR: bool>(&self, r: &[f64; 3], der: [usize; 3], pw: &[Vec<f64>]) -> F64I {
        let n = self.n;
        let ff = |a: usize, d: usize| -> f64 { (0..d).map(|t| (a - t) as f64).product() };
        let fk: Vec<f64> = (0..n[2]).map(|k| if k >= der[2] { ff(k, der[2]) * pw[2][k - der[2]] } else { 0.0 }).collect();
        // pos / neg: sums of the positive / negative even terms (h^alpha >= 0); sym: of |t| for
        // the others (h^alpha takes both signs).
        let (mut pos, mut neg, mut sym, mut er, mut mag, mut uf) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
        let mut centre = 0.0;
        // h_k^e vanishes exactly on [-0, 0] for e > 0.
        let zero = |k: usize, e: usize| e > 0 && r[k] == 0.0;
        let low = |x: f64| x < f64::MIN_POSITIVE;
        let k_end = if r[2] == 0.0 { der[2] + 1 } else { n[2] };
        for i in der[0]..n[0] {
            let (ei, fi) = (i - der[0], ff(i, der[0]));
            if zero(0, ei) {
                continue;
            }
            for j in der[1]..n[1] {
                let (ej, fj) = (j - der[1], ff(j, der[1]));
                if zero(1, ej) {
                    continue;
                }
                let pa = pw[0][ei] * pw[1][ej];
                let pij = pa * fi * fj;
                let row = self.at(i, j, 0);
                let vals = &self.val[row..row + n[2]];
                let errs = if ERR { &self.err[row..row + n[2]] } else { vals };
                let err_of = |k: usize| if ERR { errs[k] } else { 0.0 };
                if CHECK && (low(pw[0][ei]) || low(pw[1][ej]) || low(pa)) {
                    for k in der[2]..k_end {
                        uf += self.underflow_term(r, [ei, ej, k - der[2]], fi * fj * ff(k, der[2]), vals[k], err_of(k));
                    }
                    continue;
                }
                let even_ij = ei % 2 == 0 && ej % 2 == 0;
                for k in der[2]..k_end {
                    let ek = k - der[2];
                    let (s, se) = (vals[k], err_of(k));
                    if CHECK && (low(pw[2][ek]) || low(pij * pw[2][ek])) {
                        uf += self.underflow_term(r, [ei, ej, ek], fi * fj * ff(k, der[2]), s, se);
                        continue;
                    }
                    let p = pij * fk[k];
                    if ERR {
                        er += se * p;
                    }
                    let t = s * p;
                    mag += t.abs();
                    if even_ij && ek % 2 == 0 {
                        if ei == 0 && ej == 0 && ek == 0 {
                            centre = t;
                        } else {
                            pos += t.max(0.0);
                            neg += t.min(0.0);
                        }
                    } else {
                        sym += t.abs();
                    }
                }
            }
        }
        let (lo, hi) = (neg - sym, pos + sym);
        let slack = ((er + REL_SUM * mag + uf) * (1.0 + REL_SUM) + TINY).next_up();
        F64I::point(centre).add(F64I::new(lo.next_down(), hi.next_up())).add(F64I::new(-slack, slack))
    }

    /// A bound of |term| for a term of [`Poly3::range`] whose power of r may have underflowed:
    /// (|s| + err) times the outward-rounded power.
    fn underflow_term(&self, r: &[f64; 3], e: [usize; 3], factor: f64, s: f64, se: f64) -> f64 {
        let pow = |k: usize| F64I::point(r[k]).powi(e[k] as u32);
        (s.abs() + se) * pow(0).mul(pow(1)).mul(pow(2)).scale(factor).hi
    }
}

/// The nonzero coefficients of a [`Poly3`] (value, error, exponents), for point values: the
/// joins evaluate the tree polynomials (a tenth of their dense coefficients are nonzero) at
/// about a hundred points per leaf.
#[derive(Clone, Debug)]
pub struct SparsePoly3 {
    n: [usize; 3],
    terms: Vec<([usize; 3], f64, f64)>,
}

impl SparsePoly3 {
    pub fn new(p: &Poly3) -> SparsePoly3 {
        let mut terms = Vec::new();
        for i in 0..p.n[0] {
            for j in 0..p.n[1] {
                for k in 0..p.n[2] {
                    let idx = p.at(i, j, k);
                    if p.val[idx] != 0.0 || p.err[idx] != 0.0 {
                        terms.push(([i, j, k], p.val[idx], p.err[idx]));
                    }
                }
            }
        }
        SparsePoly3 { n: p.n, terms }
    }

    /// The value at the point x (exact f64 coordinates), enclosed. Error model: with every
    /// power and product of powers normal (`smallest` far above 2^-1022), each term v x^beta is
    /// computed with at most n0 + n1 + n2 + 1 roundings and the sum adds at most N (terms)
    /// more, so the computed sum errs by at most gamma_(N + 121) sum |v x^beta| < REL_SUM `mag`
    /// (N <= MAX_POLY3_TERMS); the coefficients' own errors (exact value within err of v) add
    /// at most sum err |x^beta|; an underflowing product v p errs by at most 2^-1075 (within
    /// TINY). Otherwise (a tiny coordinate) the value is computed in outward-rounded intervals.
    pub fn value_at(&self, x: &[f64; 3]) -> F64I {
        let n = self.n;
        add_work(self.terms.len() as u64);
        let smallest: f64 = (0..3).map(|k| if x[k] == 0.0 { 1.0 } else { x[k].abs().min(1.0).powi(n[k] as i32 - 1) }).product();
        if !(smallest >= 1e-290) {
            let pw = |k: usize, t: usize| F64I::point(x[k]).powi(t as u32);
            return self.terms.iter().fold(F64I::ZERO, |acc, (e, v, err)| acc.add(F64I::point(*v).add(F64I::new(-*err, *err)).mul(pw(0, e[0])).mul(pw(1, e[1])).mul(pw(2, e[2]))));
        }
        // Powers x_k^t at off[k] + t of one buffer (on the stack for the chart polynomials).
        let off = [0, n[0], n[0] + n[1]];
        let mut stack = [1.0f64; MAX_POLY3_LEN_SUM];
        let mut heap = Vec::new();
        let pw: &mut [f64] = if off[2] + n[2] <= MAX_POLY3_LEN_SUM {
            &mut stack
        } else {
            heap.resize(off[2] + n[2], 1.0);
            &mut heap
        };
        for k in 0..3 {
            pw[off[k]] = 1.0;
            for t in 1..n[k] {
                pw[off[k] + t] = pw[off[k] + t - 1] * x[k];
            }
        }
        let (mut sum, mut mag, mut er) = (0.0f64, 0.0f64, 0.0f64);
        for (e, v, err) in &self.terms {
            let p = pw[e[0]] * pw[off[1] + e[1]] * pw[off[2] + e[2]];
            let t = v * p;
            sum += t;
            mag += t.abs();
            er += err * p.abs();
        }
        let slack = ((er + REL_SUM * mag) * (1.0 + REL_SUM) + TINY).next_up();
        F64I::point(sum).add(F64I::new(-slack, slack))
    }
}

