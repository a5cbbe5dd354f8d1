//! The certified search in two unknowns (W, U) over [0, 1]^2 (schema rps3/dkp/5; the reduction
//! and why it counts the solutions: `reduced_form`).
//!
//! Leaves: outside the closed region (V = 1 - U - W < 0, or Zsq(U) < 0, on the whole box),
//! excluded by C1 or C3 (natural extension, or centred form at a recorded point), excluded by a
//! Krawczyk operator, or inside a solution box. A solution box passes the Krawczyk test and lies
//! in the open region W, U, V, Zsq > 0. Every test is an outward-rounded f64 interval evaluation
//! of the expanded polynomials; the verifier redoes each with exact coefficients (tighter).

pub mod form;
pub mod lift;

use self::form::{BiTerms, ReducedForm};
use crate::solve::narrow::short_point_inside;
use crate::interval::F64I;
use rug::Rational;

/// Highest power of W or U in the search polynomials (quartics) plus room.
const MAXP: usize = 6;
/// Rounding bound of one evaluation relative to the sum of the term magnitudes (see `IPoly::eval`).
const ROUNDING_GAMMA: f64 = 1.0 / (1u64 << 44) as f64;
const UNDERFLOW_ALLOWANCE: f64 = 1e-300;

/// Number of monomial slots W^i U^j (flat index i MAXP + j, with i + j < MAXP).
const SLOTS: usize = MAXP * MAXP;

/// A polynomial in (W, U) with interval coefficients (enclosures of exact ones), dense: the
/// builder of the search polynomials (sums and products without allocation).
#[derive(Clone, Copy, Debug)]
pub struct IPoly {
    coef: [F64I; SLOTS],
    present: [bool; SLOTS],
    /// The flat indices of the present terms, in the order they appeared.
    order: [u8; SLOTS],
    len: usize,
}

impl Default for IPoly {
    fn default() -> Self {
        IPoly { coef: [F64I::ZERO; SLOTS], present: [false; SLOTS], order: [0; SLOTS], len: 0 }
    }
}

impl IPoly {
    fn from_terms(t: impl IntoIterator<Item = (usize, usize, F64I)>) -> IPoly {
        let mut p = IPoly::default();
        for (i, j, c) in t {
            p.add_term(i, j, c);
        }
        p
    }
    fn add_term(&mut self, i: usize, j: usize, c: F64I) {
        assert!(i + j < MAXP, "degree {} beyond the tables of powers", i + j);
        let k = i * MAXP + j;
        if self.present[k] {
            self.coef[k] = self.coef[k].add(c);
        } else {
            self.coef[k] = c;
            self.present[k] = true;
            self.order[self.len] = k as u8;
            self.len += 1;
        }
    }
    fn from_exact(t: &BiTerms) -> IPoly {
        IPoly::from_terms(t.iter().map(|((i, j), c)| (*i as usize, *j as usize, F64I::from_rational(c))))
    }
    fn constant(c: F64I) -> IPoly {
        IPoly::from_terms([(0, 0, c)])
    }
    /// (i, j, coefficient) of the present terms.
    fn terms(&self) -> impl Iterator<Item = (usize, usize, F64I)> + '_ {
        self.order[..self.len].iter().map(|&k| (k as usize / MAXP, k as usize % MAXP, self.coef[k as usize]))
    }
    fn add(&self, o: &IPoly) -> IPoly {
        let mut r = *self;
        for (i, j, c) in o.terms() {
            r.add_term(i, j, c);
        }
        r
    }
    fn scale(&self, k: F64I) -> IPoly {
        IPoly::from_terms(self.terms().map(|(i, j, c)| (i, j, c.mul(k))))
    }
    fn mul(&self, o: &IPoly) -> IPoly {
        let mut r = IPoly::default();
        for (i, j, c) in self.terms() {
            for (k, l, d) in o.terms() {
                r.add_term(i + k, j + l, c.mul(d));
            }
        }
        r
    }
    fn derivative(&self, var: usize) -> IPoly {
        IPoly::from_terms(self.terms().filter_map(|(i, j, c)| {
            let k = if var == 0 { i } else { j };
            (k > 0).then(|| if var == 0 { (i - 1, j, c.scale(k as f64)) } else { (i, j - 1, c.scale(k as f64)) })
        }))
    }
    /// The terms free of W (the restriction to the line W = 0).
    fn on_line_w0(&self) -> IPoly {
        IPoly::from_terms(self.terms().filter(|t| t.0 == 0))
    }
}

/// A polynomial ready for evaluation over boxes of the non-negative quadrant: terms split by
/// the sign of their coefficient, so that each term's bounds take two products and no test.
#[derive(Clone, Debug, Default)]
pub struct EvalPoly {
    /// (i, j, coefficient), for plain f64 guides.
    pub terms: Vec<(u8, u8, F64I)>,
    /// Coefficients >= 0 and <= 0: (flat index, lo, hi).
    pos: Vec<(usize, f64, f64)>,
    neg: Vec<(usize, f64, f64)>,
    /// Coefficients whose enclosure holds 0 in its interior (none in practice).
    mixed: Vec<(usize, f64, f64)>,
}

impl From<&IPoly> for EvalPoly {
    fn from(p: &IPoly) -> EvalPoly {
        let mut e = EvalPoly::default();
        for (i, j, c) in p.terms() {
            e.terms.push((i as u8, j as u8, c));
            let t = (i * MAXP + j, c.lo, c.hi);
            if c.lo >= 0.0 {
                e.pos.push(t);
            } else if c.hi <= 0.0 {
                e.neg.push(t);
            } else {
                e.mixed.push(t);
            }
        }
        e
    }
}

impl EvalPoly {
    /// Natural interval extension over a box of [0, 1]^2, from tables of powers. W and U are
    /// never negative, so each monomial is a non-negative interval [pl, ph] and c times it is
    /// formed from two products: [c.lo pl, c.hi ph] for c >= 0, [c.lo ph, c.hi pl] for c <= 0.
    /// As in `compiled::CompiledPoly::eval`, the products and sums run in round-to-nearest and
    /// the result is widened once by 2^-44 times the sum of the terms' magnitudes (far above the
    /// (k + 1) 2^-53 that k <= 48 roundings per endpoint can cost, even with that sum itself
    /// rounded) plus an underflow allowance; non-finite results widen to the whole line. The sum
    /// of magnitudes is hi of the non-negative terms minus lo of the non-positive ones.
    #[inline]
    pub fn eval(&self, pw: &Powers) -> F64I {
        debug_assert!(self.terms.len() <= 48);
        let (mut plo, mut phi, mut nlo, mut nhi) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for &(k, cl, ch) in &self.pos {
            plo += cl * pw.lo[k];
            phi += ch * pw.hi[k];
        }
        for &(k, cl, ch) in &self.neg {
            nlo += cl * pw.hi[k];
            nhi += ch * pw.lo[k];
        }
        let mut mag = phi - nlo;
        for &(k, cl, ch) in &self.mixed {
            let (a, b) = (cl * pw.hi[k], ch * pw.hi[k]);
            nlo += a;
            phi += b;
            mag += b - a;
        }
        let e = mag * ROUNDING_GAMMA + UNDERFLOW_ALLOWANCE;
        let (l, h) = (plo + nlo - e, phi + nhi + e);
        if l.is_finite() && h.is_finite() { F64I::new(l, h) } else { F64I::ENTIRE }
    }
}

/// Bounds of the monomials W^i U^j (i + j < MAXP) over a box of the non-negative quadrant, at
/// flat index i MAXP + j. The products of the endpoints run in round-to-nearest (at most 2 MAXP
/// roundings, each relative 2^-53, on non-negative numbers), then lo shrinks and hi grows by
/// the relative factor 2^-48, which covers them, plus an underflow allowance for hi.
pub struct Powers {
    lo: [f64; SLOTS],
    hi: [f64; SLOTS],
}

/// Relative widening of a power chain (see `Powers`).
const POWER_GAMMA: f64 = 1.0 / (1u64 << 48) as f64;

impl Powers {
    pub fn new(b: &Box2) -> Powers {
        debug_assert!(b[0].lo >= 0.0 && b[1].lo >= 0.0);
        let mut lo = [0.0; SLOTS];
        let mut hi = [0.0; SLOTS];
        lo[0] = 1.0;
        hi[0] = 1.0;
        for i in 0..MAXP {
            let row = i * MAXP;
            if i > 0 {
                lo[row] = lo[row - MAXP] * b[0].lo;
                hi[row] = hi[row - MAXP] * b[0].hi;
            }
            for j in 1..MAXP - i {
                lo[row + j] = lo[row + j - 1] * b[1].lo;
                hi[row + j] = hi[row + j - 1] * b[1].hi;
            }
        }
        for i in 0..MAXP {
            for j in 0..MAXP - i {
                if i + j > 0 {
                    let k = i * MAXP + j;
                    lo[k] = (lo[k] * (1.0 - POWER_GAMMA)).max(0.0);
                    hi[k] = hi[k] * (1.0 + POWER_GAMMA) + UNDERFLOW_ALLOWANCE;
                }
            }
        }
        Powers { lo, hi }
    }
}

pub type Box2 = [F64I; 2];

/// The two equations, their gradients, and the region functions at one joint position.
pub struct ReducedSystem {
    /// C1, C3.
    pub eqs: [EvalPoly; 2],
    pub grads: [[EvalPoly; 2]; 2],
    /// Second derivatives of each equation, the diagonal halved: (d/dW d/dW) / 2, d/dW d/dU,
    /// (d/dU d/dU) / 2, the coefficients of d0^2, d0 d1, d1^2 in the Taylor form.
    pub hess: [[EvalPoly; 3]; 2],
    /// Zsq(U) as a polynomial in U (stored with W-degree 0).
    pub zsq: EvalPoly,
    /// Pieces for lifting solutions back to (z, u, v, w).
    pub r1: EvalPoly,
    pub m: EvalPoly,
    pub alpha: f64,
    pub beta: f64,
    pub c: F64I,
    /// Enclosures of alpha and beta.
    pub alpha_i: F64I,
    pub beta_i: F64I,
    pub alpha_sq: F64I,
    pub beta_sq: F64I,
    pub two_beta_over_alpha: F64I,
    pub c2: F64I,
    /// rho2 = rho3: the equations are (L, K) and the line W = 0 is searched separately.
    pub c_zero: bool,
    /// C1(0, U) and its derivative (the line W = 0, used when c = 0).
    pub line: EvalPoly,
    pub line_d: EvalPoly,
}

impl ReducedSystem {
    /// The system at joint lengths with parameters a, b (exact) and c enclosed in `c`;
    /// `c2` = c^2 exactly.
    pub fn new(form: &ReducedForm, a: &Rational, b: &Rational, c2: &Rational, c: F64I) -> ReducedSystem {
        let ab2 = Rational::from(a + Rational::from(b * 2u32));
        let kappa = Rational::from(&form.e1 * &ab2) - a;
        let r1 = IPoly::from_exact(&form.r1).add(&IPoly::constant(F64I::from_rational(&kappa)));
        let m = IPoly::from_exact(&form.m);
        // Zsq = (ab2 - T(U)) / 3
        let zsq = IPoly::from_terms(form.t.iter().map(|(j, c)| (0, *j as usize, F64I::from_rational(&(Rational::from(-c) / 3u32)))))
            .add(&IPoly::constant(F64I::from_rational(&Rational::from(&ab2 / 3u32))));
        let u = IPoly::from_terms([(0, 1, F64I::ONE)]);
        let pq = u.mul(&zsq);
        let v = IPoly::from_terms([(0, 0, F64I::ONE), (1, 0, F64I::point(-1.0)), (0, 1, F64I::point(-1.0))]);
        let alpha = F64I::from_rational(&form.alpha);
        let beta = F64I::from_rational(&form.beta);
        let c1 = pq.mul(&v).scale(alpha.sqr()).add(&r1.mul(&r1).scale(F64I::point(-1.0)));
        let two_b_over_a = F64I::from_rational(&(Rational::from(&form.beta * 2u32) / &form.alpha));
        let k3 = pq.scale(beta.sqr()).add(&r1.mul(&m).scale(two_b_over_a.neg())).add(&v.mul(&m).mul(&m));
        let wpoly = IPoly::from_terms([(1, 0, F64I::ONE)]);
        let c_zero = c2.cmp0().is_eq();
        // c = 0: the pair (L, K) with L = beta R1 - alpha V M, K = beta^2 U Zsq - V M^2 (see
        // `reduced_form`); otherwise (C1, C3).
        let (e0, e1) = if c_zero {
            let l = r1.scale(beta).add(&v.mul(&m).scale(alpha.neg()));
            let k = pq.scale(beta.sqr()).add(&v.mul(&m).mul(&m).scale(F64I::point(-1.0)));
            (l, k)
        } else {
            (c1, wpoly.mul(&k3).add(&IPoly::constant(F64I::from_rational(c2).neg())))
        };
        let grads = [[e0.derivative(0), e0.derivative(1)], [e1.derivative(0), e1.derivative(1)]];
        let half = F64I::point(0.5);
        let hess = [0, 1].map(|k| [grads[k][0].derivative(0).scale(half), grads[k][0].derivative(1), grads[k][1].derivative(1).scale(half)]);
        // C1 on the line W = 0 (its terms free of W), and its derivative in U
        let line = c1.on_line_w0();
        let line_d = line.derivative(1);
        let ev = |p: &IPoly| EvalPoly::from(p);
        ReducedSystem {
            eqs: [ev(&e0), ev(&e1)],
            grads: grads.map(|g| g.map(|p| ev(&p))),
            hess: hess.map(|h| h.map(|p| ev(&p))),
            zsq: ev(&zsq),
            r1: ev(&r1),
            m: ev(&m),
            line: ev(&line),
            line_d: ev(&line_d), alpha: form.alpha.to_f64(), beta: form.beta.to_f64(), c, alpha_i: alpha, beta_i: beta, alpha_sq: alpha.sqr(), beta_sq: beta.sqr(), two_beta_over_alpha: two_b_over_a, c2: F64I::from_rational(c2), c_zero,
        }
    }
}

/// A node of the split tree (preorder).
#[derive(Clone, Debug)]
pub enum Node2 {
    Split { dim: u8, at: f64 },
    /// V < 0 on the box.
    OutsideV,
    /// Zsq < 0 on the box.
    OutsideZ,
    /// Natural extension of equation k (0: C1, 1: C3) misses 0.
    Excluded(u8),
    /// The structured form of equation k misses 0 (see `structured`).
    Structured(u8),
    /// Centred form of equation k at `center` misses 0 (the checker accepts it; the search now
    /// uses the Taylor form instead).
    Centred { eq: u8, center: [f64; 2] },
    /// The Taylor form of equation k at `center` misses 0 (see `taylor`).
    Taylor { eq: u8, center: [f64; 2] },
    /// Krawczyk operator with center and preconditioner misses the box.
    Krawczyk { center: [f64; 2], y: [[f64; 2]; 2] },
    /// Inside solution box j.
    Covered(u32),
    Unresolved,
}

/// A solution box: Krawczyk center and preconditioner, and a Newton-refined point.
#[derive(Clone, Debug)]
pub struct Sol2 {
    pub bx: Box2,
    pub center: [f64; 2],
    pub y: [[f64; 2]; 2],
    pub approx: [f64; 2],
}

pub struct Reduced2Result {
    pub tree: Vec<Node2>,
    pub sols: Vec<Sol2>,
    pub unresolved: usize,
    pub boxes: usize,
}

/// Limits of the reduced search (beyond them the caller falls back to the 4-unknown search).
#[derive(Clone, Copy, Debug)]
pub struct Limits2 {
    pub min_width: f64,
    pub max_boxes: usize,
    pub centred_width: f64,
    pub krawczyk_width: f64,
    pub newton_width: f64,
}

impl Default for Limits2 {
    fn default() -> Self {
        Limits2 { min_width: 1e-9, max_boxes: 20_000, centred_width: 0.5, krawczyk_width: 0.06, newton_width: 0.06 }
    }
}

fn inside(a: &Box2, b: &Box2) -> bool {
    (0..2).all(|d| b[d].lo <= a[d].lo && a[d].hi <= b[d].hi)
}
fn interiors_meet(a: &Box2, b: &Box2) -> bool {
    (0..2).all(|d| a[d].lo < b[d].hi && b[d].lo < a[d].hi)
}

/// The Krawczyk image of `x` with center m and preconditioner y: m - Y f(m) + (I - Y J(X))(X - m).
/// `fm` encloses f(m), `jx` the interval Jacobian over X.
pub fn krawczyk_image(x: &Box2, m: [f64; 2], y: &[[f64; 2]; 2], fm: &[F64I; 2], jx: &[[F64I; 2]; 2]) -> Box2 {
    let d = [x[0].sub(F64I::point(m[0])), x[1].sub(F64I::point(m[1]))];
    std::array::from_fn(|i| {
        let mut k = F64I::point(m[i]);
        for r in 0..2 {
            k = k.sub(F64I::point(y[i][r]).mul(fm[r]));
        }
        for j in 0..2 {
            let mut e = if i == j { F64I::ONE } else { F64I::ZERO };
            for r in 0..2 {
                e = e.sub(F64I::point(y[i][r]).mul(jx[r][j]));
            }
            k = k.add(e.mul(d[j]));
        }
        k
    })
}

/// True when the box lies in the open region W > 0, U > 0, V > 0, Zsq > 0.
fn in_open_region(sys: &ReducedSystem, b: &Box2) -> bool {
    let v = F64I::ONE.sub(b[0]).sub(b[1]);
    b[0].lo > 0.0 && b[1].lo > 0.0 && v.lo > 0.0 && sys.zsq.eval(&Powers::new(b)).lo > 0.0
}

/// C1 and C3 evaluated from their pieces, which cancels far less than the expanded form:
/// C1 = alpha^2 (U Zsq) V - R1^2, C3 = W (beta^2 (U Zsq) - (2 beta / alpha) R1 M + V M^2) - c^2,
/// with V = 1 - U - W and each piece by its natural extension.
pub fn structured(sys: &ReducedSystem, pw: &Powers, b: &Box2, zsq: F64I) -> [F64I; 2] {
    let v = F64I::ONE.sub(b[0]).sub(b[1]);
    let pq = b[1].mul(zsq);
    let r1 = sys.r1.eval(pw);
    let m = sys.m.eval(pw);
    if sys.c_zero {
        // L = beta R1 - alpha V M, K = beta^2 (U Zsq) - V M^2
        let l = sys.beta_i.mul(r1).sub(sys.alpha_i.mul(v).mul(m));
        let k = sys.beta_sq.mul(pq).sub(v.mul(m.sqr()));
        return [l, k];
    }
    let c1 = sys.alpha_sq.mul(pq).mul(v).sub(r1.sqr());
    let k3 = sys.beta_sq.mul(pq).sub(sys.two_beta_over_alpha.mul(r1).mul(m)).add(v.mul(m.sqr()));
    let c3 = b[0].mul(k3).sub(sys.c2);
    [c1, c3]
}

/// A node of the tree of the line W = 0 (c = 0 only), over U in [0, 1].
#[derive(Clone, Debug)]
pub enum Node1 {
    Split(f64),
    /// Zsq < 0 on the interval.
    OutsideZ,
    /// The structured form alpha^2 U Zsq (1 - U) - R1(0, U)^2 misses 0.
    Structured,
    /// The centred form at `m` misses 0.
    Centred(f64),
    /// The Krawczyk operator with center m and preconditioner y misses the interval.
    Krawczyk(f64, f64),
    Covered(u32),
    Unresolved,
}

/// A root interval of C1(0, U) in the open region 0 < U < 1, Zsq > 0.
#[derive(Clone, Debug)]
pub struct Sol1 {
    pub iv: F64I,
    pub center: f64,
    pub y: f64,
    pub approx: f64,
}

pub struct LineResult {
    pub tree: Vec<Node1>,
    pub sols: Vec<Sol1>,
    pub unresolved: usize,
    pub boxes: usize,
}

fn line_box(u: F64I) -> Box2 {
    [F64I::ZERO, u]
}

/// The structured form of C1 on the line W = 0.
pub fn line_structured(sys: &ReducedSystem, u: F64I) -> F64I {
    let b = line_box(u);
    let pw = Powers::new(&b);
    let pq = u.mul(sys.zsq.eval(&pw));
    sys.alpha_sq.mul(pq).mul(F64I::ONE.sub(u)).sub(sys.r1.eval(&pw).sqr())
}

/// 1D Krawczyk image m - y f(m) + (1 - y f'(X)) (X - m).
pub fn line_krawczyk(sys: &ReducedSystem, u: F64I, m: f64, y: f64) -> F64I {
    let fm = sys.line.eval(&Powers::new(&line_box(F64I::point(m))));
    let d = sys.line_d.eval(&Powers::new(&line_box(u)));
    F64I::point(m).sub(F64I::point(y).mul(fm)).add(F64I::ONE.sub(F64I::point(y).mul(d)).mul(u.sub(F64I::point(m))))
}

/// Searches the line W = 0, U in [0, 1], for the roots of C1(0, U) (c = 0).
pub fn search_line(sys: &ReducedSystem, lim: Limits2) -> LineResult {
    let mut r = LineResult { tree: Vec::new(), sols: Vec::new(), unresolved: 0, boxes: 0 };
    line_process(sys, &lim, F64I::new(0.0, 1.0), &mut r);
    r
}

fn line_process(sys: &ReducedSystem, lim: &Limits2, u: F64I, r: &mut LineResult) {
    r.boxes += 1;
    if let Some(j) = r.sols.iter().position(|s| s.iv.lo <= u.lo && u.hi <= s.iv.hi) {
        return r.tree.push(Node1::Covered(j as u32));
    }
    for s in &r.sols {
        for face in [s.iv.lo, s.iv.hi] {
            if u.lo < face && face < u.hi {
                r.tree.push(Node1::Split(face));
                line_process(sys, lim, F64I::new(u.lo, face), r);
                line_process(sys, lim, F64I::new(face, u.hi), r);
                return;
            }
        }
    }
    let zsq = sys.zsq.eval(&Powers::new(&line_box(u)));
    if zsq.hi < 0.0 {
        return r.tree.push(Node1::OutsideZ);
    }
    if !line_structured(sys, u).contains_zero() {
        return r.tree.push(Node1::Structured);
    }
    let Some(m) = short_point_inside(u.lo, u.hi) else {
        r.unresolved += 1;
        return r.tree.push(Node1::Unresolved);
    };
    let fm = sys.line.eval(&Powers::new(&line_box(F64I::point(m))));
    let d = sys.line_d.eval(&Powers::new(&line_box(u)));
    if !fm.add(d.mul(u.sub(F64I::point(m)))).contains_zero() {
        return r.tree.push(Node1::Centred(m));
    }
    if u.width() <= lim.krawczyk_width && d.mid() != 0.0 {
        let y = round_bits(1.0 / d.mid(), 12);
        let k = line_krawczyk(sys, u, m, y);
        if k.intersect(u).is_none() {
            return r.tree.push(Node1::Krawczyk(m, y));
        }
        if k.interior_of(u) && u.lo > 0.0 && u.hi < 1.0 && zsq.lo > 0.0 && !r.sols.iter().any(|s| s.iv.lo < u.hi && u.lo < s.iv.hi) {
            // Newton-refined point for reports
            let mut x = m;
            for _ in 0..30 {
                let (f, df) = line_f64(sys, x);
                if df == 0.0 {
                    break;
                }
                let nx = x - f / df;
                if !u.contains(nx) {
                    break;
                }
                x = nx;
            }
            r.sols.push(Sol1 { iv: u, center: m, y, approx: x });
            r.boxes -= 1;
            return line_process(sys, lim, u, r);
        }
    }
    if u.width() < lim.min_width || r.boxes > lim.max_boxes {
        r.unresolved += 1;
        return r.tree.push(Node1::Unresolved);
    }
    r.tree.push(Node1::Split(m));
    line_process(sys, lim, F64I::new(u.lo, m), r);
    line_process(sys, lim, F64I::new(m, u.hi), r);
}

/// f64 value and derivative of C1(0, U) (guides Newton only).
fn line_f64(sys: &ReducedSystem, u: f64) -> (f64, f64) {
    let ev = |p: &EvalPoly| p.terms.iter().map(|&(_, j, c)| c.mid() * u.powi(j as i32)).sum::<f64>();
    (ev(&sys.line), ev(&sys.line_d))
}

/// The steps d = X - m of a Taylor form and their products (shared by both equations).
pub struct TaylorSteps {
    pub d0: F64I,
    pub d1: F64I,
    pub sq0: F64I,
    pub prod: F64I,
    pub sq1: F64I,
}

impl TaylorSteps {
    pub fn new(b: &Box2, m: [f64; 2]) -> TaylorSteps {
        let d0 = b[0].sub(F64I::point(m[0]));
        let d1 = b[1].sub(F64I::point(m[1]));
        TaylorSteps { d0, d1, sq0: d0.sqr(), prod: d0.mul(d1), sq1: d1.sqr() }
    }
}

/// Second-order Taylor form of equation k over the box with powers `pw`, at the point m with
/// value `fm` and gradient `g` (enclosures), d = X - m:
/// C(m) + g0 d0 + g1 d1 + (H00 / 2) d0^2 + H01 d0 d1 + (H11 / 2) d1^2, H over the box (the
/// system stores the halved diagonal).
pub fn taylor(sys: &ReducedSystem, k: usize, pw: &Powers, fm: F64I, g: [F64I; 2], d: &TaylorSteps) -> F64I {
    let h = &sys.hess[k];
    let quad = h[0].eval(pw).mul(d.sq0).add(h[1].eval(pw).mul(d.prod)).add(h[2].eval(pw).mul(d.sq1));
    fm.add(g[0].mul(d.d0)).add(g[1].mul(d.d1)).add(quad)
}

fn point_values(sys: &ReducedSystem, m: [f64; 2]) -> [F64I; 2] {
    let pw = Powers::new(&[F64I::point(m[0]), F64I::point(m[1])]);
    [sys.eqs[0].eval(&pw), sys.eqs[1].eval(&pw)]
}

fn jacobian(sys: &ReducedSystem, pw: &Powers) -> [[F64I; 2]; 2] {
    std::array::from_fn(|i| std::array::from_fn(|j| sys.grads[i][j].eval(pw)))
}

/// Inverse of the midpoint matrix (None when singular).
fn mid_inverse(j: &[[F64I; 2]; 2]) -> Option<[[f64; 2]; 2]> {
    mid_inverse_bits(j, 12)
}

/// Inverse of the midpoint matrix rounded to `bits` significant bits (53: unrounded).
fn mid_inverse_bits(j: &[[F64I; 2]; 2], bits: i32) -> Option<[[f64; 2]; 2]> {
    let (a, b, c, d) = (j[0][0].mid(), j[0][1].mid(), j[1][0].mid(), j[1][1].mid());
    let det = a * d - b * c;
    if !(det.abs() > 0.0) || !det.is_finite() {
        return None;
    }
    // rounded to 12 significant bits: any preconditioner is valid, short ones keep
    // certificates small and cheap to write and check
    let r = |x: f64| if bits >= 53 { x } else { round_bits(x, bits) };
    Some([[r(d / det), r(-b / det)], [r(-c / det), r(a / det)]])
}

/// `x` rounded to `bits` significant bits (0 and non-finite values unchanged).
fn round_bits(x: f64, bits: i32) -> f64 {
    if x == 0.0 || !x.is_normal() {
        return x;
    }
    let e = f64::from_bits(x.abs().to_bits() & 0xfff0_0000_0000_0000);
    let q = e / (1u64 << (bits - 1)) as f64;
    (x / q).round() * q
}

/// Below this width the structured form is skipped: the Taylor form is tighter there.
const STRUCTURED_MIN_WIDTH: f64 = 0.125;
const NEWTON_CONTRACTION: f64 = 0.75;

struct Search2<'a> {
    sys: &'a ReducedSystem,
    lim: Limits2,
    tree: Vec<Node2>,
    sols: Vec<Sol2>,
    unresolved: usize,
    boxes: usize,
}

impl Search2<'_> {
    fn process(&mut self, b: Box2) {
        self.boxes += 1;
        for (j, s) in self.sols.iter().enumerate() {
            if inside(&b, &s.bx) {
                return self.tree.push(Node2::Covered(j as u32));
            }
        }
        if let Some((d, at)) = self.cutting_face(&b) {
            return self.split(b, d, at);
        }
        let v = F64I::ONE.sub(b[0]).sub(b[1]);
        if v.hi < 0.0 {
            return self.tree.push(Node2::OutsideV);
        }
        let pw = Powers::new(&b);
        let zsq = self.sys.zsq.eval(&pw);
        if zsq.hi < 0.0 {
            return self.tree.push(Node2::OutsideZ);
        }
        let wmax = b[0].width().max(b[1].width());
        let mut promising = false;
        if wmax > STRUCTURED_MIN_WIDTH {
            let st = structured(self.sys, &pw, &b, zsq);
            for k in 0..2 {
                if !st[k].contains_zero() {
                    return self.tree.push(Node2::Structured(k as u8));
                }
            }
        }
        let mut jx = None;
        if wmax <= self.lim.centred_width {
            if let (Some(m0), Some(m1)) = (short_point_inside(b[0].lo, b[0].hi), short_point_inside(b[1].lo, b[1].hi)) {
                let m = [m0, m1];
                // The Taylor form, second order with the gradient at m:
                // C(m) + grad C(m) . d + (1/2) d^T H(X) d, d = X - m (Taylor's theorem on the
                // segment from m, which stays in the box). Far tighter than the centred form.
                let pm = Powers::new(&[F64I::point(m[0]), F64I::point(m[1])]);
                let fm = [self.sys.eqs[0].eval(&pm), self.sys.eqs[1].eval(&pm)];
                let steps = TaylorSteps::new(&b, m);
                let mut gm = [[F64I::ZERO; 2]; 2];
                for k in 0..2 {
                    gm[k] = [self.sys.grads[k][0].eval(&pm), self.sys.grads[k][1].eval(&pm)];
                    if !taylor(self.sys, k, &pw, fm[k], gm[k], &steps).contains_zero() {
                        return self.tree.push(Node2::Taylor { eq: k as u8, center: m });
                    }
                }
                let mut j = gm;
                if wmax <= self.lim.krawczyk_width {
                    j = jacobian(self.sys, &pw);
                    if let Some(y) = mid_inverse(&j) {
                        let k = krawczyk_image(&b, m, &y, &fm, &j);
                        if (0..2).any(|d| k[d].intersect(b[d]).is_none()) {
                            return self.tree.push(Node2::Krawczyk { center: m, y });
                        }
                        // Newton is worth a try only where the operator contracts somewhat
                        // (near a regular zero); elsewhere the box is split
                        promising = (0..2).all(|d| k[d].intersect(b[d]).is_some_and(|i| i.width() < NEWTON_CONTRACTION * b[d].width()));
                        if (0..2).all(|d| k[d].interior_of(b[d])) && b[0].lo > 0.0 && b[1].lo > 0.0 && v.lo > 0.0 && zsq.lo > 0.0 && !self.clashes(&b) {
                            let approx = refine(self.sys, m, &b);
                            self.sols.push(Sol2 { bx: b, center: m, y, approx });
                            return self.process_again(b);
                        }
                    }
                }
                jx = Some(j);
            }
        }
        if wmax < self.lim.min_width || self.boxes > self.lim.max_boxes {
            self.unresolved += 1;
            return self.tree.push(Node2::Unresolved);
        }
        if wmax <= self.lim.newton_width && promising && self.try_new_solution(&b) {
            return self.process_again(b);
        }
        // split the coordinate with the larger smear (|dC/dx| times width) on small boxes
        let dim = match jx {
            Some(j) => {
                let s = |d: usize| (j[0][d].mag() / (1e-300 + j[0][0].mag().max(j[0][1].mag())) + j[1][d].mag() / (1e-300 + j[1][0].mag().max(j[1][1].mag()))) * b[d].width();
                if s(0) >= s(1) { 0 } else { 1 }
            }
            None => if b[0].width() >= b[1].width() { 0 } else { 1 },
        };
        let Some(at) = short_point_inside(b[dim].lo, b[dim].hi) else {
            self.unresolved += 1;
            return self.tree.push(Node2::Unresolved);
        };
        self.split(b, dim, at)
    }

    fn process_again(&mut self, b: Box2) {
        self.boxes -= 1;
        self.process(b)
    }

    fn split(&mut self, b: Box2, d: usize, at: f64) {
        let (mut lo, mut hi) = (b, b);
        lo[d] = F64I::new(b[d].lo, at);
        hi[d] = F64I::new(at, b[d].hi);
        self.tree.push(Node2::Split { dim: d as u8, at });
        self.process(lo);
        self.process(hi);
    }

    fn clashes(&self, b: &Box2) -> bool {
        self.sols.iter().any(|s| interiors_meet(b, &s.bx))
    }

    fn cutting_face(&self, b: &Box2) -> Option<(usize, f64)> {
        for s in &self.sols {
            if !interiors_meet(b, &s.bx) {
                continue;
            }
            for d in 0..2 {
                if b[d].lo < s.bx[d].lo && s.bx[d].lo < b[d].hi {
                    return Some((d, s.bx[d].lo));
                }
                if b[d].lo < s.bx[d].hi && s.bx[d].hi < b[d].hi {
                    return Some((d, s.bx[d].hi));
                }
            }
        }
        None
    }

    /// Newton from the box centre; on convergence near the box, a Krawczyk box around the point
    /// (radii from the Newton step's scale, shrinking) is tried and registered.
    fn try_new_solution(&mut self, b: &Box2) -> bool {
        let x0 = [b[0].mid(), b[1].mid()];
        let wd = [b[0].width(), b[1].width()];
        let Some(x) = newton_near(self.sys, x0, wd[0].max(wd[1])) else { return false };
        if !(0..2).all(|d| b[d].lo - 0.5 * wd[d] <= x[d] && x[d] <= b[d].hi + 0.5 * wd[d]) {
            return false;
        }
        if self.sols.iter().any(|s| (0..2).all(|d| s.bx[d].contains(x[d]))) {
            return false;
        }
        let mut r = wd[0].max(wd[1]).max(1e-6);
        for _ in 0..12 {
            let cand: Box2 = std::array::from_fn(|d| {
                let rd = r.max(1e-13 * (1.0 + x[d].abs()));
                let lo = short_point_inside((x[d] - 2.0 * rd).next_down(), (x[d] - rd).next_down()).unwrap_or((x[d] - rd).next_down());
                let hi = short_point_inside((x[d] + rd).next_up(), (x[d] + 2.0 * rd).next_up()).unwrap_or((x[d] + rd).next_up());
                F64I::new(lo, hi)
            });
            if !self.clashes(&cand) && in_open_region(self.sys, &cand) {
                if let Some((m, y)) = krawczyk_proves(self.sys, &cand) {
                    let approx = refine(self.sys, x, &cand);
                    self.sols.push(Sol2 { bx: cand, center: m, y, approx });
                    return true;
                }
            }
            r *= 0.25;
        }
        false
    }
}

/// Krawczyk test on `b` at its short midpoint: Some((center, preconditioner)) when K(b) lies in
/// the interior of b (exactly one zero of (C1, C3) in b).
pub fn krawczyk_proves(sys: &ReducedSystem, b: &Box2) -> Option<([f64; 2], [[f64; 2]; 2])> {
    krawczyk_proves_bits(sys, b, 12)
}

/// `krawczyk_proves` with the preconditioner rounded to `bits` bits (53: the plain inverse, for
/// the tight report boxes around refined points).
pub fn krawczyk_proves_bits(sys: &ReducedSystem, b: &Box2, bits: i32) -> Option<([f64; 2], [[f64; 2]; 2])> {
    let m = [short_point_inside(b[0].lo, b[0].hi)?, short_point_inside(b[1].lo, b[1].hi)?];
    let j = jacobian(sys, &Powers::new(b));
    let y = mid_inverse_bits(&j, bits)?;
    let k = krawczyk_image(b, m, &y, &point_values(sys, m), &j);
    (0..2).all(|d| k[d].interior_of(b[d])).then_some((m, y))
}

/// Newton from `x0` that gives up when an iterate moves farther than `reach` (max norm) from
/// the start or has not converged after 8 steps.
fn newton_near(sys: &ReducedSystem, x0: [f64; 2], reach: f64) -> Option<[f64; 2]> {
    newton_steps(sys, x0, 8, reach, 1e-14, false)
}

/// Plain f64 Newton on the pair of equations: at most `steps` steps, each iterate within
/// `reach` of the start; Some(x) once a step is below `tol` relative to x, or (with
/// `accept_last`) the last iterate when the steps run out.
fn newton_steps(sys: &ReducedSystem, x0: [f64; 2], steps: usize, reach: f64, tol: f64, accept_last: bool) -> Option<[f64; 2]> {
    let mut x = x0;
    for _ in 0..steps {
        let (f, j) = f64_values(sys, x);
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if !(det.abs() > 0.0) {
            return None;
        }
        let dx = [(f[0] * j[1][1] - f[1] * j[0][1]) / det, (j[0][0] * f[1] - j[1][0] * f[0]) / det];
        x = [x[0] - dx[0], x[1] - dx[1]];
        if !((x[0] - x0[0]).abs() <= reach && (x[1] - x0[1]).abs() <= reach) {
            return None;
        }
        if dx[0].abs().max(dx[1].abs()) <= tol * (1.0 + x[0].abs().max(x[1].abs())) {
            return Some(x);
        }
    }
    accept_last.then_some(x)
}

/// f64 values and Jacobian of (C1, C3) at a point (plain floating point: guides Newton only).
fn f64_values(sys: &ReducedSystem, x: [f64; 2]) -> ([f64; 2], [[f64; 2]; 2]) {
    let mut pw = [1.0f64; MAXP];
    let mut pu = [1.0f64; MAXP];
    for k in 1..MAXP {
        pw[k] = pw[k - 1] * x[0];
        pu[k] = pu[k - 1] * x[1];
    }
    let ev = |p: &EvalPoly| p.terms.iter().map(|&(i, j, c)| c.lo * pw[i as usize] * pu[j as usize]).sum::<f64>();
    ([ev(&sys.eqs[0]), ev(&sys.eqs[1])], std::array::from_fn(|i| std::array::from_fn(|k| ev(&sys.grads[i][k]))))
}

/// Plain f64 Newton on the pair of equations, up to 30 steps (for the reported points).
fn newton(sys: &ReducedSystem, x: [f64; 2]) -> Option<[f64; 2]> {
    newton_steps(sys, x, 30, f64::INFINITY, 1e-15, true)
}

/// Newton-refined point of a solution box (for reports), or its start.
fn refine(sys: &ReducedSystem, start: [f64; 2], b: &Box2) -> [f64; 2] {
    match newton(sys, start) {
        Some(x) if (0..2).all(|d| b[d].contains(x[d])) => x,
        _ => start,
    }
}

/// Searches [0, 1]^2.
pub fn search(sys: &ReducedSystem, lim: Limits2) -> Reduced2Result {
    let mut s = Search2 { sys, lim, tree: Vec::new(), sols: Vec::new(), unresolved: 0, boxes: 0 };
    s.process([F64I::new(0.0, 1.0), F64I::new(0.0, 1.0)]);
    Reduced2Result { tree: s.tree, sols: s.sols, unresolved: s.unresolved, boxes: s.boxes }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{dkp_system, Design, Om};
    use crate::solve::system::ParamEnclosure;

    /// The exact range of sum c_k p^k over the coefficient enclosures at an exact point p.
    fn exact_range(e: &EvalPoly, p: [&Rational; 2]) -> (Rational, Rational) {
        let (mut lo, mut hi) = (Rational::new(), Rational::new());
        for &(i, j, c) in &e.terms {
            let mut m = Rational::from(1);
            for _ in 0..i {
                m *= p[0];
            }
            for _ in 0..j {
                m *= p[1];
            }
            let (a, b) = (m.clone() * Rational::from_f64(c.lo).unwrap(), m * Rational::from_f64(c.hi).unwrap());
            lo += a.clone().min(b.clone());
            hi += a.max(b);
        }
        (lo, hi)
    }

    /// `EvalPoly::eval` over a box holds the exact value of every polynomial of the search (its
    /// coefficients anywhere in their enclosures) at the corners and at inner points of the box,
    /// for boxes of several sizes, in both modes and with c = 0 and c != 0.
    #[test]
    fn box_evaluation_encloses_exact_values_at_points_of_the_box() {
        let mut seed: u64 = 7;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut checked = 0;
        for om in [Om::One, Om::Two] {
            let sys = dkp_system(&Design::unit(), om);
            let form = crate::solve::reduced::form::form_for(&sys).expect("unit design");
            for rho in [["37/10", "31/10", "7/2"], ["39/10", "81/25", "81/25"], ["3", "27/10", "13/5"]] {
                let rho: [Rational; 3] = std::array::from_fn(|i| rho[i].parse().unwrap());
                let p = ParamEnclosure::from_rho(&rho);
                let d = Rational::from(&rho[1] * &rho[1]) - Rational::from(&rho[2] * &rho[2]);
                let c2 = Rational::from(&d * &d) / 12u32;
                let rs = ReducedSystem::new(&form, &p.a, &p.b, &c2, F64I::from_rational(&p.c_lo).hull(F64I::from_rational(&p.c_hi)));
                let polys: Vec<&EvalPoly> = rs.eqs.iter().chain(rs.grads.iter().flatten()).chain(rs.hess.iter().flatten()).chain([&rs.zsq, &rs.r1, &rs.m, &rs.line]).collect();
                for _ in 0..40 {
                    let w = [next() * next(), next() * next()];
                    let lo = [next() * (1.0 - w[0]), next() * (1.0 - w[1])];
                    let b: Box2 = [F64I::new(lo[0], lo[0] + w[0]), F64I::new(lo[1], lo[1] + w[1])];
                    let pw = Powers::new(&b);
                    let corners = [(b[0].lo, b[1].lo), (b[0].hi, b[1].hi), (b[0].lo, b[1].hi), (b[0].hi, b[1].lo)];
                    let inner = (b[0].lo + next() * w[0], b[1].lo + next() * w[1]);
                    for e in &polys {
                        let r = e.eval(&pw);
                        for (x, y) in corners.iter().copied().chain([inner]) {
                            let (x, y) = (Rational::from_f64(x.clamp(b[0].lo, b[0].hi)).unwrap(), Rational::from_f64(y.clamp(b[1].lo, b[1].hi)).unwrap());
                            let (l, h) = exact_range(e, [&x, &y]);
                            assert!(Rational::from_f64(r.lo).unwrap() <= l && h <= Rational::from_f64(r.hi).unwrap(), "box {b:?}: {r:?} misses [{l}, {h}]");
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked > 10_000, "{checked}");
    }
}
