//! Raising the precision where f64 cannot decide.
//!
//! A box the f64 search leaves unresolved (typically two solutions closer than f64 can separate,
//! next to the discriminant variety) is searched again with MPFR intervals at 128 bits, then
//! 256, up to `MAX_PREC_BITS`; only if that fails too is the answer undecided. The sub-search
//! uses the same tests as the f64 one (narrowing by N and E, exclusion by G3 and G1 over the
//! narrowed box, a Krawczyk row, solution boxes proven by the full Krawczyk test), so its leaves
//! are ordinary schema-2 certificate leaves, with exact dyadic endpoints of any length.
//! The preconditioner is a Gauss-Jordan inverse at the working precision: near a fold the
//! Jacobian's condition number exceeds what an f64 inverse can precondition.

use crate::solve::compiled::{Box4, NV};
use crate::interval::eval::CompiledPoly;
use crate::interval::{MpfrI, Prec};
use crate::poly::MPoly;
use rug::float::Round;
use rug::{Float, Rational};

/// Precisions tried, in order, after f64.
pub const PREC_STEPS: [u32; 3] = [128, 256, 512];
pub const MAX_PREC_BITS: u32 = 512;

/// One equation: compiled polynomial minus an interval constant.
struct Eq {
    p: CompiledPoly<MpfrI>,
    minus: MpfrI,
}

impl Eq {
    fn new(p: &MPoly, minus_lo: &Rational, minus_hi: &Rational, prec: u32) -> Eq {
        Eq { p: CompiledPoly::new(p, &Prec(prec)), minus: MpfrI::from_rational_bounds(minus_lo, minus_hi, prec) }
    }
    fn eval(&self, b: &[MpfrI]) -> MpfrI {
        self.p.eval(b).sub(&self.minus)
    }
}

/// The instance at one precision: the square system (G1 - a, E, G3 - c, N), its Jacobian,
/// G1 - a and G3 - c for exclusion, and Q(q) - (a + 2b) for the narrowing of z.
pub struct HpSystem {
    prec: u32,
    square: Vec<Eq>,
    jac: Vec<Vec<Eq>>,
    g1: Eq,
    g3: Eq,
    sum_rest: Eq,
}

/// The polynomials of one instance (rational form), as the f64 search system was built from.
pub struct HpSpec<'a> {
    pub f: [&'a MPoly; 3],
    pub n: &'a MPoly,
    pub g: [&'a MPoly; 3],
    pub sum_q: &'a MPoly,
    pub a: &'a Rational,
    pub b: &'a Rational,
    pub c_lo: &'a Rational,
    pub c_hi: &'a Rational,
}

impl HpSystem {
    pub fn new(s: &HpSpec, prec: u32) -> HpSystem {
        let zero = Rational::new();
        let ab2 = Rational::from(s.a + Rational::from(s.b * 2u32));
        // the Krawczyk system of certificate schema 3: (G1 - a, E, G3 - c, N)
        let mut e = s.sum_q.clone();
        let mut z2 = vec![0u32; NV];
        z2[0] = 2;
        e.add_term(z2, Rational::from(3));
        let params: [(&Rational, &Rational); 4] = [(s.a, s.a), (&ab2, &ab2), (s.c_lo, s.c_hi), (&zero, &zero)];
        let polys = [s.g[0], &e, s.g[2], s.n];
        let square: Vec<Eq> = (0..4).map(|i| Eq::new(polys[i], params[i].0, params[i].1, prec)).collect();
        let jac = (0..4)
            .map(|i| {
                (0..NV)
                    .map(|j| Eq { p: CompiledPoly::partial(polys[i], j, &Prec(prec)), minus: MpfrI::zero(prec) })
                    .collect()
            })
            .collect();
        HpSystem {
            prec,
            square,
            jac,
            g1: Eq::new(s.g[0], s.a, s.a, prec),
            g3: Eq::new(s.g[2], s.c_lo, s.c_hi, prec),
            sum_rest: Eq::new(s.sum_q, &ab2, &ab2, prec),
        }
    }
}

/// A node of a high-precision subtree (preorder), the same leaf kinds as `bnb::Node`.
#[derive(Clone, Debug)]
pub enum HpNode {
    Split { dim: u8, at: Rational },
    NarrowEmpty,
    NarrowExcluded(u8),
    /// Index of the solution box in the whole solution list (earlier boxes, then this result's).
    NarrowCovered(u32),
    NarrowKrawczyk { row: u8, center: [Rational; NV], y: [Rational; NV] },
}

/// A solution box found at high precision (exact data for the certificate).
#[derive(Clone, Debug)]
pub struct HpSolution {
    pub bx: [(Rational, Rational); NV],
    pub center: [Rational; NV],
    pub precond: [[Rational; NV]; NV],
}

/// The subtree that tiles one box, and the solution boxes it found (in mirror pairs:
/// solutions 2k and 2k + 1 are images of each other under q -> -q), numbered after the
/// `known` boxes passed to `resolve`.
pub struct HpResult {
    pub prec: u32,
    pub tree: Vec<HpNode>,
    pub solutions: Vec<HpSolution>,
    pub boxes: usize,
}

type HBox = [MpfrI; NV];

fn hbox(b: &Box4, prec: u32) -> HBox {
    std::array::from_fn(|d| MpfrI::from_f64i(b[d], prec))
}

fn rat(x: &Float) -> Rational {
    x.to_rational().expect("finite endpoint")
}

fn width(x: &MpfrI) -> Float {
    Float::with_val_round(x.prec(), &x.hi - &x.lo, Round::Up).0
}

/// x intersected with {v : v^2 in t}, hull of both signed pieces; None when empty.
fn signed_sqrt_cut(x: &MpfrI, t: &MpfrI) -> Option<(MpfrI, bool)> {
    let s = t.sqrt()?;
    let r = match (x.intersect(&s), x.intersect(&s.neg())) {
        (Some(p), Some(n)) => p.hull(&n),
        (Some(p), None) => p,
        (None, Some(n)) => n,
        (None, None) => return None,
    };
    Some((r, s.is_positive()))
}

/// The narrowing of `crate::solve::narrow`, at high precision (same fixed procedure).
fn narrow(sys: &HpSystem, b: &HBox) -> Option<(HBox, [bool; NV])> {
    let mut b = b.clone();
    let mut gap = [false; NV];
    let three = MpfrI::from_rational(&Rational::from(3), sys.prec);
    for _ in 0..crate::solve::narrow::NARROW_PASSES {
        let t = sys.sum_rest.eval(&b).neg().div(&three)?;
        let (z, g) = signed_sqrt_cut(&b[0], &t)?;
        b[0] = z;
        gap[0] = g;
        for i in 1..NV {
            let mut t = MpfrI::one(sys.prec);
            for j in 1..NV {
                if j != i {
                    t = t.sub(&b[j].sqr());
                }
            }
            let (q, g) = signed_sqrt_cut(&b[i], &t)?;
            b[i] = q;
            gap[i] = g;
        }
    }
    Some((b, gap))
}

fn subset(a: &HBox, b: &HBox) -> bool {
    (0..NV).all(|d| a[d].subset_of(&b[d]))
}

fn interiors_meet(a: &HBox, b: &HBox) -> bool {
    (0..NV).all(|d| a[d].lo < b[d].hi && b[d].lo < a[d].hi)
}

fn mirror(b: &HBox) -> HBox {
    std::array::from_fn(|d| if d == 0 { b[0].clone() } else { b[d].neg() })
}

/// Gauss-Jordan inverse at the working precision (a preconditioner: any matrix is sound).
fn inverse(m: &[[Float; NV]; NV], prec: u32) -> Option<[[Float; NV]; NV]> {
    let mut a: Vec<Vec<Float>> = (0..NV)
        .map(|i| (0..2 * NV).map(|j| if j < NV { m[i][j].clone() } else { Float::with_val(prec, (i == j - NV) as u32) }).collect())
        .collect();
    for c in 0..NV {
        let p = (c..NV).max_by(|&i, &j| a[i][c].clone().abs().partial_cmp(&a[j][c].clone().abs()).unwrap_or(std::cmp::Ordering::Equal))?;
        if a[p][c].is_zero() || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        let piv = a[c][c].clone();
        for j in 0..2 * NV {
            a[c][j] = Float::with_val(prec, &a[c][j] / &piv);
        }
        for i in 0..NV {
            if i != c {
                let f = a[i][c].clone();
                for j in 0..2 * NV {
                    let v = Float::with_val(prec, &f * &a[c][j]);
                    a[i][j] -= v;
                }
            }
        }
    }
    Some(std::array::from_fn(|i| std::array::from_fn(|j| a[i][NV + j].clone())))
}

fn dbg_hp(why: &str) {
    if std::env::var_os("RPS3_DEBUG_HIGHPREC").is_some() {
        eprintln!("highprec: gave up: {why}");
    }
}

struct Search<'a> {
    sys: &'a HpSystem,
    /// Solution boxes found before (outward enclosures): new ones must not meet them, and they
    /// may cover leaves.
    known: Vec<HBox>,
    tree: Vec<HpNode>,
    sols: Vec<(HBox, HpSolution)>,
    boxes: usize,
    max_boxes: usize,
    min_width: Float,
    /// Whether `known[j]` is exactly the solution box (not an outward rounding).
    known_exact: Vec<bool>,
    /// The search stopped on its box budget (more precision would not help).
    out_of_budget: bool,
}

impl<'a> Search<'a> {
    fn point(&self, x: &[Float; NV]) -> HBox {
        std::array::from_fn(|d| MpfrI::point(x[d].clone()))
    }

    fn jacobian_mid(&self, x: &[Float; NV]) -> [[Float; NV]; NV] {
        let p = self.point(x);
        std::array::from_fn(|i| std::array::from_fn(|j| self.sys.jac[i][j].eval(&p).mid()))
    }

    /// K(X) for the square system, center y, preconditioner yy.
    fn krawczyk_image(&self, b: &HBox, y: &[Float; NV], yy: &[[Float; NV]; NV]) -> HBox {
        let prec = self.sys.prec;
        let yp = self.point(y);
        let fy: Vec<MpfrI> = self.sys.square.iter().map(|e| e.eval(&yp)).collect();
        let jx: Vec<Vec<MpfrI>> = self.sys.jac.iter().map(|row| row.iter().map(|e| e.eval(b)).collect()).collect();
        std::array::from_fn(|i| {
            let yi: Vec<MpfrI> = (0..NV).map(|k| MpfrI::point(yy[i][k].clone())).collect();
            let mut acc = yp[i].clone();
            for k in 0..NV {
                acc = acc.sub(&yi[k].mul(&fy[k]));
            }
            for j in 0..NV {
                let mut m = if i == j { MpfrI::one(prec) } else { MpfrI::zero(prec) };
                for k in 0..NV {
                    m = m.sub(&yi[k].mul(&jx[k][j]));
                }
                acc = acc.add(&m.mul(&b[j].sub(&yp[j])));
            }
            acc
        })
    }

    fn process(&mut self, bx: HBox) -> Result<(), ()> {
        self.boxes += 1;
        if self.boxes > self.max_boxes {
            dbg_hp("budget");
            self.out_of_budget = true;
            return Err(());
        }
        let Some((nb, gap)) = narrow(self.sys, &bx) else {
            self.tree.push(HpNode::NarrowEmpty);
            return Ok(());
        };
        let n0 = self.known.len();
        for (j, s) in self.known.iter().chain(self.sols.iter().map(|(b, _)| b)).enumerate() {
            if subset(&nb, s) {
                // an outward enclosure of a known box only covers if the exact box does: known
                // boxes from f64 are exact, earlier high-precision ones are checked exactly
                if j >= n0 || self.known_exact[j] {
                    self.tree.push(HpNode::NarrowCovered(j as u32));
                    return Ok(());
                }
            }
        }
        if let Some((d, at)) = self.cutting_face(&nb) {
            return self.split(bx, d, at);
        }
        if !self.sys.g3.eval(&nb).contains_zero() {
            self.tree.push(HpNode::NarrowExcluded(crate::solve::system::EQ_G3 as u8));
            return Ok(());
        }
        if !self.sys.g1.eval(&nb).contains_zero() {
            self.tree.push(HpNode::NarrowExcluded(crate::solve::system::EQ_G1 as u8));
            return Ok(());
        }
        let y: [Float; NV] = std::array::from_fn(|d| nb[d].mid());
        if let Some(yy) = inverse(&self.jacobian_mid(&y), self.sys.prec) {
            let k = self.krawczyk_image(&nb, &y, &yy);
            if let Some(row) = (0..NV).find(|&i| k[i].hi < nb[i].lo || k[i].lo > nb[i].hi) {
                self.tree.push(HpNode::NarrowKrawczyk {
                    row: row as u8,
                    center: std::array::from_fn(|d| rat(&y[d])),
                    y: std::array::from_fn(|d| rat(&yy[row][d])),
                });
                return Ok(());
            }
            if (0..NV).all(|i| k[i].interior_of(&nb[i])) && self.register(&nb, &y, &yy) {
                self.boxes -= 1;
                return self.process(bx);
            }
        }
        let widths: Vec<Float> = nb.iter().map(width).collect();
        let dim = (0..NV).max_by(|&i, &j| widths[i].partial_cmp(&widths[j]).unwrap_or(std::cmp::Ordering::Equal)).unwrap_or(0);
        if widths[dim] < self.min_width {
            dbg_hp("min width");
            return Err(());
        }
        if self.try_newton(&nb) {
            self.boxes -= 1;
            return self.process(bx);
        }
        for d in 0..NV {
            if gap[d] && nb[d].lo.is_sign_negative() && nb[d].hi.is_sign_positive() && !nb[d].lo.is_zero() && !nb[d].hi.is_zero() {
                return self.split(bx, d, Float::with_val(self.sys.prec, 0));
            }
        }
        let at = nb[dim].mid();
        if !(nb[dim].lo < at && at < nb[dim].hi) {
            dbg_hp("mid not inside");
            return Err(());
        }
        self.split(bx, dim, at)
    }

    fn split(&mut self, bx: HBox, dim: usize, at: Float) -> Result<(), ()> {
        if !(bx[dim].lo < at && at < bx[dim].hi) {
            dbg_hp("split point outside");
            return Err(());
        }
        let mut lo = bx.clone();
        let mut hi = bx;
        lo[dim] = MpfrI::new(lo[dim].lo.clone(), at.clone());
        hi[dim] = MpfrI::new(at.clone(), hi[dim].hi.clone());
        self.tree.push(HpNode::Split { dim: dim as u8, at: rat(&at) });
        self.process(lo)?;
        self.process(hi)
    }

    fn cutting_face(&self, nb: &HBox) -> Option<(usize, Float)> {
        for s in self.known.iter().chain(self.sols.iter().map(|(b, _)| b)) {
            if !interiors_meet(nb, s) {
                continue;
            }
            for d in 0..NV {
                if nb[d].lo < s[d].lo && s[d].lo < nb[d].hi {
                    return Some((d, s[d].lo.clone()));
                }
                if nb[d].lo < s[d].hi && s[d].hi < nb[d].hi {
                    return Some((d, s[d].hi.clone()));
                }
            }
        }
        None
    }

    /// Registers a box proven (Krawczyk) to hold one solution, with its mirror, if it lies in
    /// the narrowed root box and meets no known solution box nor its own mirror.
    fn register(&mut self, b: &HBox, y: &[Float; NV], yy: &[[Float; NV]; NV]) -> bool {
        let mb = mirror(b);
        if interiors_meet(b, &mb) {
            return false;
        }
        if self.known.iter().chain(self.sols.iter().map(|(b, _)| b)).any(|s| interiors_meet(b, s) || interiors_meet(&mb, s)) {
            return false;
        }
        // the mirror: center S y, preconditioner S Y (S = diag(1, -1, -1, -1)); re-checked
        let my: [Float; NV] = std::array::from_fn(|d| if d == 0 { y[0].clone() } else { Float::with_val(self.sys.prec, -&y[d]) });
        let myy: [[Float; NV]; NV] =
            std::array::from_fn(|i| std::array::from_fn(|k| if i == 0 { yy[i][k].clone() } else { Float::with_val(self.sys.prec, -&yy[i][k]) }));
        let mk = self.krawczyk_image(&mb, &my, &myy);
        if !(0..NV).all(|i| mk[i].interior_of(&mb[i])) {
            return false;
        }
        let sol = |bb: &HBox, c: &[Float; NV], p: &[[Float; NV]; NV]| HpSolution {
            bx: std::array::from_fn(|d| (rat(&bb[d].lo), rat(&bb[d].hi))),
            center: std::array::from_fn(|d| rat(&c[d])),
            precond: std::array::from_fn(|i| std::array::from_fn(|k| rat(&p[i][k]))),
        };
        self.sols.push((b.clone(), sol(b, y, yy)));
        self.sols.push((mb.clone(), sol(&mb, &my, &myy)));
        true
    }

    /// Newton at the working precision from the box's midpoint; on convergence, Krawczyk boxes
    /// of shrinking radius around the point.
    fn try_newton(&mut self, nb: &HBox) -> bool {
        let prec = self.sys.prec;
        let mut x: [Float; NV] = std::array::from_fn(|d| nb[d].mid());
        let tol = Float::with_val(prec, Float::i_exp(1, -(prec as i32) + 16));
        let mut converged = false;
        for _ in 0..60 {
            let Some(inv) = inverse(&self.jacobian_mid(&x), prec) else { return false };
            let p = self.point(&x);
            let f: Vec<Float> = self.sys.square.iter().map(|e| e.eval(&p).mid()).collect();
            let mut step = Float::with_val(prec, 0);
            for i in 0..NV {
                let mut dx = Float::with_val(prec, 0);
                for k in 0..NV {
                    dx += Float::with_val(prec, &inv[i][k] * &f[k]);
                }
                x[i] -= &dx;
                let a = dx.abs();
                if a > step {
                    step = a;
                }
            }
            if !x.iter().all(|v| v.is_finite()) {
                return false;
            }
            if step < tol {
                converged = true;
                break;
            }
        }
        // only points in (or right next to) this box: others are found from their own
        let near = (0..NV).all(|d| {
            let w = width(&nb[d]);
            let lo = Float::with_val(prec, &nb[d].lo - &w);
            let hi = Float::with_val(prec, &nb[d].hi + &w);
            lo <= x[d] && x[d] <= hi
        });
        if !converged || !near {
            return false;
        }
        if self.known.iter().chain(self.sols.iter().map(|(b, _)| b)).any(|s| (0..NV).all(|d| s[d].lo <= x[d] && x[d] <= s[d].hi)) {
            return false;
        }
        let w0 = nb.iter().map(width).fold(Float::with_val(prec, 0), |a, b| if b > a { b } else { a });
        let mut r = w0;
        let yy = match inverse(&self.jacobian_mid(&x), prec) {
            Some(v) => v,
            None => return false,
        };
        for _ in 0..(prec as usize / 2) {
            let cand: HBox = std::array::from_fn(|d| {
                MpfrI::new(Float::with_val_round(prec, &x[d] - &r, Round::Down).0, Float::with_val_round(prec, &x[d] + &r, Round::Up).0)
            });
            let k = self.krawczyk_image(&cand, &x, &yy);
            if (0..NV).all(|i| k[i].interior_of(&cand[i])) && self.register(&cand, &x, &yy) {
                return true;
            }
            r /= 4;
            if r < self.min_width {
                break;
            }
        }
        false
    }
}

/// A solution box found before the high-precision stage runs.
pub enum KnownBox<'a> {
    F64(&'a Box4),
    Exact(&'a [(Rational, Rational); NV]),
}

/// Searches `bx` (a box the f64 search left unresolved, in the half q_last >= 0) at increasing
/// precision; the first complete result, or None when even `MAX_PREC_BITS` does not decide.
/// `known` are the solution boxes found so far (global indices 0..known.len()).
pub fn resolve(spec: &HpSpec, bx: &Box4, max_boxes: usize, known: &[KnownBox]) -> Option<HpResult> {
    for &prec in &PREC_STEPS {
        let sys = HpSystem::new(spec, prec);
        let root = hbox(bx, prec);
        let min_width = Float::with_val(prec, Float::i_exp(1, -(prec as i32) + 24));
        let mut kb = Vec::new();
        let mut known_exact = Vec::new();
        for k in known {
            match k {
                KnownBox::F64(b) => {
                    kb.push(hbox(b, prec));
                    known_exact.push(true);
                }
                KnownBox::Exact(b) => {
                    let h: HBox = std::array::from_fn(|d| MpfrI::from_rational_bounds(&b[d].0, &b[d].1, prec));
                    let exact = (0..NV).all(|d| h[d].lo == b[d].0 && h[d].hi == b[d].1);
                    kb.push(h);
                    known_exact.push(exact);
                }
            }
        }
        let mut s = Search { sys: &sys, known: kb, tree: Vec::new(), sols: Vec::new(), boxes: 0, max_boxes, min_width, known_exact, out_of_budget: false };
        if s.process(root).is_ok() {
            return Some(HpResult { prec, tree: s.tree, solutions: s.sols.into_iter().map(|(_, h)| h).collect(), boxes: s.boxes });
        }
        if s.out_of_budget {
            // a box budget, not the precision, stopped it: more bits would not help
            return None;
        }
    }
    None
}
