//! Branch and bound over the search domain: every box ends as excluded (one equation's interval
//! misses 0), covered by a Krawczyk box that holds exactly one solution, or unresolved.
//!
//! The result is a binary split tree whose leaves tile the domain exactly, which is what a
//! certificate records. The quaternion sign symmetry (q and -q are the same pose and solve the
//! same equations) halves the work: the half {q_last >= 0} is searched and the other half is its
//! mirror image, leaf for leaf.

pub mod highprec;
pub(crate) mod cert;

use crate::solve::compiled::{Box4, PowerTable, NV};
use crate::solve::krawczyk::{self, interval_jacobian, krawczyk_test, newton, KrawczykData, KrawczykVerdict};
use crate::solve::narrow::{narrow, short_point_inside};
use crate::solve::system::{SearchSystem, EQ_G1, EQ_G3};
use crate::interval::F64I;
use rug::Rational;

/// A node of the split tree, stored in preorder (a flat list: no allocation per node).
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// Split `dim` at `at`; followed by the subtree of the part with x_dim <= at, then the
    /// subtree of the part with x_dim >= at.
    Split { dim: u8, at: f64 },
    /// The interval value of equation `eq` over the box misses 0 (natural extension).
    Excluded(u8),
    /// The centred form of equation `eq` at the box's exact midpoint misses 0.
    ExcludedCentred(u8),
    /// The Krawczyk operator at the box midpoint with this preconditioner misses the box.
    ExcludedKrawczyk(Box<crate::solve::linalg::Mat4>),
    /// The box lies inside solution box number `sol`.
    Covered(u32),
    /// The narrowing by N and E (`crate::solve::narrow`) leaves nothing of the box.
    NarrowEmpty,
    /// Equation `eq`'s natural extension over the narrowed box misses 0.
    NarrowExcluded(u8),
    /// The narrowed box lies inside solution box number `sol`.
    NarrowCovered(u32),
    /// Row `row` of the Krawczyk operator over the narrowed box, with this center (a point of the
    /// narrowed box) and this preconditioner row, misses the narrowed box.
    NarrowKrawczyk { row: u8, center: [f64; NV], y: [f64; NV] },
    /// The centred form of equation `eq` at `center` (a point of the narrowed box) over the
    /// narrowed box misses 0.
    NarrowCentred { eq: u8, center: [f64; NV] },
    /// Neither could be shown before the width or budget limit.
    Unresolved,
    /// Unresolved at f64, tiled by the high-precision subtree `SearchResult::highprec[k]`.
    HighPrec(u32),
}

/// A box with exactly one solution, and the index of its mirror image in the solution list.
#[derive(Clone, Debug)]
pub struct SolutionBox {
    /// The box (for a high-precision solution: its outward f64 rounding, for reports only).
    pub bx: Box4,
    pub data: KrawczykData,
    pub mirror: usize,
    /// The exact box, center and preconditioner of a solution found at high precision (what
    /// its certificate records).
    pub exact: Option<Box<self::highprec::HpSolution>>,
    /// A Newton-refined point of the box (plain f64, for reports: the certified object is the
    /// box; the Krawczyk center is a short dyadic and can be far from the solution).
    pub approx: [f64; NV],
}

impl SolutionBox {
    /// An f64 box inside the solution box, for "leaf inside solution box" claims: the box itself
    /// for f64 solutions; for high-precision ones the inward rounding of the exact box (None when
    /// it is thinner than f64 resolution). `bx` is the outward one, for overlap tests.
    pub fn cover_box(&self) -> Option<Box4> {
        let Some(h) = &self.exact else { return Some(self.bx) };
        let mut b = self.bx;
        for d in 0..NV {
            let lo = F64I::from_rational(&h.bx[d].0).hi;
            let hi = F64I::from_rational(&h.bx[d].1).lo;
            if !(lo < hi) {
                return None;
            }
            b[d] = F64I::new(lo, hi);
        }
        Some(b)
    }
}

/// Limits of one search.
#[derive(Clone, Debug)]
pub struct SearchLimits {
    /// Boxes narrower than this in every coordinate are given up on (unresolved).
    pub min_width: f64,
    /// Largest number of boxes visited in the searched half.
    pub max_boxes: usize,
    /// Newton and Krawczyk are tried on boxes at most this wide.
    pub newton_width: f64,
    /// The centred form is tried on (narrowed) boxes at most this wide.
    pub centred_width: f64,
    /// The Krawczyk classification is tried on boxes at most this wide.
    pub krawczyk_width: f64,
    /// First radius tried for a new Krawczyk box around a Newton point.
    pub krawczyk_radius: f64,
    /// Choose the split coordinate by smear on small boxes.
    pub smear: bool,
    /// At most this many boxes are handed to the high-precision stage in one search.
    pub max_highprec_boxes: usize,
    /// Box budget of the high-precision search of one unresolved box, per precision.
    pub highprec_box_budget: usize,
}

impl Default for SearchLimits {
    fn default() -> Self {
        SearchLimits { min_width: 1e-7, max_boxes: 400_000, newton_width: 0.03, centred_width: 0.5, krawczyk_width: 0.12, krawczyk_radius: 0.1, smear: true, max_highprec_boxes: 400, highprec_box_budget: 3_000 }
    }
}

#[derive(Clone, Debug, Default)]
pub struct SearchStats {
    pub boxes: usize,
    pub krawczyk_tries: usize,
    pub newton_tries: usize,
    /// Boxes on which the Krawczyk operator was evaluated (exclusion or proof).
    pub krawczyk_classifications: usize,
}

pub struct SearchResult {
    pub domain: Box4,
    /// The tree of the searched half {q_last >= 0}, in preorder. The whole domain's tree is
    /// `Split(q_last, 0, mirror(upper_tree), upper_tree)`; the mirror image is never
    /// materialised (see `solve::encode_tree`).
    pub upper_tree: Vec<Node>,
    pub solutions: Vec<SolutionBox>,
    pub unresolved: Vec<Box4>,
    pub stats: SearchStats,
    /// High-precision subtrees (see `Node::HighPrec`), with the index of their first solution in
    /// `solutions`.
    pub highprec: Vec<(usize, self::highprec::HpResult)>,
}

/// Image of a box under q -> -q (z is kept).
pub fn mirror_box(b: &Box4) -> Box4 {
    [b[0], b[1].neg(), b[2].neg(), b[3].neg()]
}

fn inside(inner: &Box4, outer: &Box4) -> bool {
    (0..NV).all(|d| outer[d].lo <= inner[d].lo && inner[d].hi <= outer[d].hi)
}

/// True when the interiors of the two boxes meet.
pub fn interiors_meet(a: &Box4, b: &Box4) -> bool {
    (0..NV).all(|d| a[d].lo < b[d].hi && b[d].lo < a[d].hi)
}


struct Search<'a> {
    sys: &'a SearchSystem,
    lim: &'a SearchLimits,
    sols: Vec<SolutionBox>,
    unresolved: Vec<Box4>,
    stats: SearchStats,
    tree: Vec<Node>,
    hp: Option<&'a self::highprec::HpSpec<'a>>,
    highprec: Vec<(usize, self::highprec::HpResult)>,
    /// Boxes handed to the MPFR stage, and how many of them it could not decide.
    hp_attempts: usize,
    hp_failures: usize,
}

impl<'a> Search<'a> {
    fn process(&mut self, bx: Box4) {
        self.stats.boxes += 1;
        // 1. Narrow with N and E: every solution in bx lies in nb.
        let Some(narrowed) = narrow(self.sys, &bx) else { return self.leaf(Node::NarrowEmpty) };
        let nb = narrowed.bx;
        // 2. Solution boxes: covered, or split along the face of one that cuts the narrowed box.
        for (j, s) in self.sols.iter().enumerate() {
            if s.cover_box().is_some_and(|cb| inside(&nb, &cb)) {
                return self.leaf(Node::NarrowCovered(j as u32));
            }
        }
        if let Some((dim, at)) = self.cutting_face(&nb) {
            return self.split(bx, dim, at);
        }
        // 3. Exclusion by the three leg equations over the narrowed box.
        let pt = PowerTable::new(&nb, &self.sys.maxdeg);
        for &e in &[EQ_G3, EQ_G1] {
            if !self.sys.eqs[e].eval(&pt).contains_zero() {
                return self.leaf(Node::NarrowExcluded(e as u8));
            }
        }
        let widths = [nb[0].width(), nb[1].width(), nb[2].width(), nb[3].width()];
        let wmax = widths.iter().cloned().fold(0.0, f64::max);
        // 3b. The centred form (second order in the width) where the natural extension is too
        //     wide, at a short point m of the narrowed box, with the gradient over the box; then
        // 4. the Krawczyk operator over the narrowed box, with center m: one row missing the box
        //    excludes it (near, but not at, solutions of the whole system); contraction proves a
        //    unique solution, which becomes a solution box. Both share J(X) and f(m).
        let jx = if wmax <= self.lim.centred_width.max(self.lim.krawczyk_width) { Some(interval_jacobian(self.sys, &pt)) } else { None };
        if let (Some(jx), Some(m)) = (&jx, short_center(&nb)) {
            let fm = krawczyk::values_at(self.sys, &m);
            if wmax <= self.lim.centred_width {
                // rows of the Krawczyk system (G1 - a, E, G3 - c, N): G3 is row 2, G1 row 0
                for (row, e) in [(2usize, EQ_G3), (0, EQ_G1)] {
                    let mut v = fm[row];
                    for d in 0..NV {
                        v = v.add(jx[row][d].mul(nb[d].sub(F64I::point(m[d]))));
                    }
                    if !v.contains_zero() {
                        return self.leaf(Node::NarrowCentred { eq: e as u8, center: m });
                    }
                }
            }
            if wmax <= self.lim.krawczyk_width {
                self.stats.krawczyk_classifications += 1;
                if let Some((data, verdict)) = krawczyk::classify_at(&nb, jx, m, &fm) {
                    match verdict {
                        KrawczykVerdict::Empty { row } => {
                            return self.leaf(Node::NarrowKrawczyk { row: row as u8, center: data.center, y: data.precond[row] });
                        }
                        KrawczykVerdict::Unique => {
                            if self.register(nb, data) {
                                return self.process_again(bx);
                            }
                        }
                        KrawczykVerdict::Unknown => {}
                    }
                }
            }
        }
        if wmax < self.lim.min_width && self.stats.boxes <= self.lim.max_boxes && self.try_highprec(&bx) {
            return;
        }
        if wmax < self.lim.min_width || self.stats.boxes > self.lim.max_boxes {
            self.unresolved.push(bx);
            return self.leaf(Node::Unresolved);
        }
        // 5. A new solution box around a Newton point.
        if wmax <= self.lim.newton_width && self.try_new_solution(&nb, &widths) {
            return self.process_again(bx);
        }
        // 6. Bisect: at 0 where that separates two branches of a square root, else the widest
        //    coordinate on large boxes, the one with the largest smear on small ones; the split
        //    point is a short dyadic inside the narrowed interval.
        for d in 0..NV {
            if narrowed.gap_at_zero[d] && nb[d].lo < 0.0 && 0.0 < nb[d].hi {
                return self.split(bx, d, 0.0);
            }
        }
        let dim = if let (true, Some(jx)) = (self.lim.smear, &jx) {
            let mut smear = [0.0f64; NV];
            for row in jx.iter() {
                for i in 0..NV {
                    smear[i] += row[i].mag() * widths[i];
                }
            }
            (0..NV).max_by(|&i, &j| smear[i].total_cmp(&smear[j])).unwrap_or(0)
        } else {
            (0..NV).max_by(|&i, &j| widths[i].total_cmp(&widths[j])).unwrap_or(0)
        };
        let Some(at) = short_point_inside(nb[dim].lo, nb[dim].hi) else {
            self.unresolved.push(bx);
            return self.leaf(Node::Unresolved);
        };
        self.split(bx, dim, at);
    }

    /// Registers `bx` (proven to hold one solution) and its mirror, if the mirror also passes and
    /// neither meets a known solution box.
    fn register(&mut self, bx: Box4, data: KrawczykData) -> bool {
        if self.clashes(&bx) {
            return false;
        }
        let mir = mirror_box(&bx);
        let Some(mdata) = krawczyk_test(self.sys, &mir) else { return false };
        let j = self.sols.len();
        let approx = refined_point(self.sys, &bx, data.center);
        let mapprox = [approx[0], -approx[1], -approx[2], -approx[3]];
        self.sols.push(SolutionBox { bx, data, mirror: j + 1, exact: None, approx });
        self.sols.push(SolutionBox { bx: mir, data: mdata, mirror: j, exact: None, approx: mapprox });
        true
    }

    /// True when `bx` or its mirror meets a known solution box, or `bx` meets its own mirror.
    fn clashes(&self, bx: &Box4) -> bool {
        let mir = mirror_box(bx);
        interiors_meet(bx, &mir) || self.sols.iter().any(|s| interiors_meet(bx, &s.bx) || interiors_meet(&mir, &s.bx))
    }

    /// Hands a box f64 cannot decide to the MPFR stage; on success its subtree and solution
    /// boxes are recorded (leaf `HighPrec`).
    fn try_highprec(&mut self, bx: &Box4) -> bool {
        let Some(spec) = self.hp else { return false };
        // bounded effort: on the discriminant variety itself no precision helps
        if self.hp_attempts >= self.lim.max_highprec_boxes || self.hp_failures >= 2 {
            return false;
        }
        self.hp_attempts += 1;
        let known: Vec<self::highprec::KnownBox> = self
            .sols
            .iter()
            .map(|b| match &b.exact {
                Some(h) => self::highprec::KnownBox::Exact(&h.bx),
                None => self::highprec::KnownBox::F64(&b.bx),
            })
            .collect();
        let first = self.sols.len();
        let Some(r) = self::highprec::resolve(spec, bx, self.lim.highprec_box_budget, &known) else {
            self.hp_failures += 1;
            return false;
        };
        for (i, h) in r.solutions.iter().enumerate() {
            let f = |a: &Rational, b: &Rational| F64I::from_rational(a).hull(F64I::from_rational(b));
            let hb: Box4 = std::array::from_fn(|d| f(&h.bx[d].0, &h.bx[d].1));
            let center = std::array::from_fn(|d| h.center[d].to_f64());
            let precond = std::array::from_fn(|a| std::array::from_fn(|b| h.precond[a][b].to_f64()));
            self.sols.push(SolutionBox { bx: hb, data: KrawczykData { center, precond }, mirror: first + (i ^ 1), exact: Some(Box::new(h.clone())), approx: center });
        }
        self.stats.boxes += r.boxes;
        let k = self.highprec.len() as u32;
        self.highprec.push((first, r));
        self.leaf(Node::HighPrec(k));
        true
    }

    fn process_again(&mut self, bx: Box4) {
        self.stats.boxes -= 1;
        self.process(bx)
    }

    fn leaf(&mut self, n: Node) {
        self.tree.push(n);
    }

    fn split(&mut self, bx: Box4, dim: usize, at: f64) {
        let mut lo = bx;
        let mut hi = bx;
        lo[dim] = F64I::new(bx[dim].lo, at);
        hi[dim] = F64I::new(at, bx[dim].hi);
        self.tree.push(Node::Split { dim: dim as u8, at });
        self.process(lo);
        self.process(hi);
    }

    /// A face of a solution box that lies strictly inside `bx` while the interiors meet.
    fn cutting_face(&self, bx: &Box4) -> Option<(usize, f64)> {
        for s in &self.sols {
            if !interiors_meet(bx, &s.bx) {
                continue;
            }
            for d in 0..NV {
                if bx[d].lo < s.bx[d].lo && s.bx[d].lo < bx[d].hi {
                    return Some((d, s.bx[d].lo));
                }
                if bx[d].lo < s.bx[d].hi && s.bx[d].hi < bx[d].hi {
                    return Some((d, s.bx[d].hi));
                }
            }
        }
        None
    }

    /// Newton from the box centre; on convergence a Krawczyk box x~ +- widths is tried and, if it
    /// holds a unique solution and meets no known solution box, it is registered with its mirror.
    fn try_new_solution(&mut self, bx: &Box4, widths: &[f64; NV]) -> bool {
        self.stats.newton_tries += 1;
        let x0 = [bx[0].mid(), bx[1].mid(), bx[2].mid(), bx[3].mid()];
        let Some(x) = newton(self.sys, x0, 12) else { return false };
        // Only accept points in (or right next to) this box: others are found from their own.
        let near = (0..NV).all(|d| bx[d].lo - 0.5 * widths[d] <= x[d] && x[d] <= bx[d].hi + 0.5 * widths[d]);
        if !near || self.sols.iter().any(|s| (0..NV).all(|d| s.bx[d].contains(x[d]))) {
            return false;
        }
        // Isotropic radius: the contracted box can be far thinner in z than in q, while the
        // solution's uncertainty is not.
        let wmax = widths.iter().cloned().fold(0.0, f64::max);
        let mut r = [wmax.max(self.lim.krawczyk_radius); NV];
        for _ in 0..20 {
            let cand: Box4 = std::array::from_fn(|d| {
                let rd = r[d].max(1e-12 * (1.0 + x[d].abs()));
                F64I::new((x[d] - rd).next_down(), (x[d] + rd).next_up())
            });
            self.stats.krawczyk_tries += 1;
            if !self.clashes(&cand) {
                if let Some(data) = krawczyk_test(self.sys, &cand) {
                    if self.register(cand, data) {
                        return true;
                    }
                }
            }
            for d in 0..NV {
                r[d] *= 0.25;
            }
        }
        false
    }
}

/// Newton from `start` (plain f64): the end point when it converges inside `bx`, else `start`.
fn refined_point(sys: &SearchSystem, bx: &Box4, start: [f64; NV]) -> [f64; NV] {
    match newton(sys, start, 20) {
        Some(x) if (0..NV).all(|d| bx[d].contains(x[d])) => x,
        _ => start,
    }
}

/// A short dyadic point inside the box near its midpoint (Krawczyk centers in certificates).
fn short_center(b: &Box4) -> Option<[f64; NV]> {
    let mut c = [0.0; NV];
    for d in 0..NV {
        c[d] = if b[d].lo == b[d].hi { b[d].lo } else { short_point_inside(b[d].lo, b[d].hi)? };
    }
    Some(c)
}


/// Searches the whole domain of `sys` in f64 only.
pub fn search(sys: &SearchSystem, lim: &SearchLimits) -> SearchResult {
    search_with_highprec(sys, lim, None)
}

/// Searches the whole domain of `sys`; with `hp`, boxes f64 leaves unresolved are searched again
/// at increasing MPFR precision (`self::highprec`).
pub fn search_with_highprec(sys: &SearchSystem, lim: &SearchLimits, hp: Option<&self::highprec::HpSpec>) -> SearchResult {
    let mut s = Search { sys, lim, sols: Vec::new(), unresolved: Vec::new(), stats: SearchStats::default(), tree: Vec::new(), hp, highprec: Vec::new(), hp_attempts: 0, hp_failures: 0 };
    let mut upper = sys.domain;
    upper[NV - 1] = F64I::new(0.0, sys.domain[NV - 1].hi);
    s.process(upper);
    let hi_tree = std::mem::take(&mut s.tree);
    let highprec = std::mem::take(&mut s.highprec);
    let unresolved_mirrors: Vec<Box4> = s.unresolved.iter().map(mirror_box).collect();
    s.unresolved.extend(unresolved_mirrors);
    SearchResult { domain: sys.domain, upper_tree: hi_tree, solutions: s.sols, unresolved: s.unresolved, stats: s.stats, highprec }
}
