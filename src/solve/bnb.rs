//! Branch and bound over the search domain: every box ends as excluded (one equation's interval
//! misses 0), covered by a Krawczyk box that holds exactly one solution, or unresolved.
//!
//! The result is a binary split tree whose leaves tile the domain exactly, which is what a
//! certificate records. The quaternion sign symmetry (q and -q are the same pose and solve the
//! same equations) halves the work: the half {q_last >= 0} is searched and the other half is its
//! mirror image, leaf for leaf.

use super::compiled::{eval_centred, exact_midpoint, Box4, PowerTable, NV};
use super::krawczyk::{interval_jacobian, krawczyk_classify, krawczyk_test, newton, KrawczykData, KrawczykVerdict};
use super::system::{SearchSystem, EQ_F1, EQ_F2, EQ_F3, EQ_N, EQ_SUM};
use crate::interval::F64I;

/// A node of the split tree.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// Split `dim` at `at`: `lo` is the part with x_dim <= at, `hi` the part with x_dim >= at.
    Split { dim: u8, at: f64, lo: Box<Node>, hi: Box<Node> },
    /// The interval value of equation `eq` over the box misses 0 (natural extension).
    Excluded(u8),
    /// The centred form of equation `eq` at the box's exact midpoint misses 0.
    ExcludedCentred(u8),
    /// The Krawczyk operator at the box midpoint with this preconditioner misses the box.
    ExcludedKrawczyk(Box<super::linalg::Mat4>),
    /// The box lies inside solution box number `sol`.
    Covered(u32),
    /// Neither could be shown before the width or budget limit.
    Unresolved,
}

/// A box with exactly one solution, and the index of its mirror image in the solution list.
#[derive(Clone, Debug)]
pub struct SolutionBox {
    pub bx: Box4,
    pub data: KrawczykData,
    pub mirror: usize,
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
    /// The centred form is tried on boxes at most this wide.
    pub centred_width: f64,
    /// The Krawczyk classification is tried on boxes at most this wide.
    pub krawczyk_width: f64,
    /// First radius tried for a new Krawczyk box around a Newton point.
    pub krawczyk_radius: f64,
    /// Choose the split coordinate by smear on small boxes.
    pub smear: bool,
}

impl Default for SearchLimits {
    fn default() -> Self {
        SearchLimits { min_width: 1e-11, max_boxes: 400_000, newton_width: 0.03, centred_width: 0.25, krawczyk_width: 0.5, krawczyk_radius: 0.1, smear: true }
    }
}

#[derive(Clone, Debug, Default)]
pub struct SearchStats {
    pub boxes: usize,
    pub krawczyk_tries: usize,
    pub newton_tries: usize,
}

pub struct SearchResult {
    pub domain: Box4,
    /// The tree of the searched half {q_last >= 0}. The whole domain's tree is
    /// `Split(q_last, 0, mirror(upper_tree), upper_tree)`; the mirror image is never
    /// materialised (see `solve::encode_tree`).
    pub upper_tree: Node,
    pub solutions: Vec<SolutionBox>,
    pub unresolved: Vec<Box4>,
    pub stats: SearchStats,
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

/// The order in which exclusion is tried: the cheap and strong ones first.
const EXCLUSION_ORDER: [usize; 5] = [EQ_SUM, EQ_N, EQ_F3, EQ_F1, EQ_F2];

struct Search<'a> {
    sys: &'a SearchSystem,
    lim: &'a SearchLimits,
    sols: Vec<SolutionBox>,
    unresolved: Vec<Box4>,
    stats: SearchStats,
}

impl<'a> Search<'a> {
    fn process(&mut self, bx: Box4) -> Node {
        self.stats.boxes += 1;
        // 1. Solution boxes: covered, or split along the face of one that cuts the box.
        for (j, s) in self.sols.iter().enumerate() {
            if inside(&bx, &s.bx) {
                return Node::Covered(j as u32);
            }
        }
        if let Some((dim, at)) = self.cutting_face(&bx) {
            return self.split(bx, dim, at);
        }
        // 2. Exclusion.
        let pt = PowerTable::new(&bx, &self.sys.maxdeg);
        for &e in &EXCLUSION_ORDER {
            if !self.sys.eqs[e].eval(&pt).contains_zero() {
                return Node::Excluded(e as u8);
            }
        }
        // 2b. Narrowing with N (each quaternion coordinate) and E (z), written as cuts whose
        //     removed side is an excluded leaf.
        if let Some((dim, at, eq, removed_low)) = self.find_cut(&bx, &pt) {
            let mut lo = bx;
            let mut hi = bx;
            lo[dim] = F64I::new(bx[dim].lo, at);
            hi[dim] = F64I::new(at, bx[dim].hi);
            let (lo_node, hi_node) = if removed_low {
                (Node::Excluded(eq as u8), self.process(hi))
            } else {
                (self.process(lo), Node::Excluded(eq as u8))
            };
            return Node::Split { dim: dim as u8, at, lo: Box::new(lo_node), hi: Box::new(hi_node) };
        }
        let widths = [bx[0].width(), bx[1].width(), bx[2].width(), bx[3].width()];
        let wmax = widths.iter().cloned().fold(0.0, f64::max);
        // 2b'. The Krawczyk operator: excludes boxes near, but not at, solutions of the whole
        //      system, and proves a unique solution where it contracts.
        let jx = if wmax <= self.lim.krawczyk_width { Some(interval_jacobian(self.sys, &pt)) } else { None };
        if let Some(jx) = &jx {
            if let Some((data, verdict)) = krawczyk_classify(self.sys, &bx, jx) {
                match verdict {
                    KrawczykVerdict::Empty => return Node::ExcludedKrawczyk(Box::new(data.precond)),
                    KrawczykVerdict::Unique => {
                        if self.register(bx, data) {
                            return self.process_again(bx);
                        }
                    }
                    KrawczykVerdict::Unknown => {}
                }
            }
        }
        // 2c. The centred form, much tighter on small boxes near solutions.
        if wmax <= self.lim.centred_width {
            if let Some(m) = exact_midpoint(&bx) {
                for &e in &EXCLUSION_ORDER {
                    let v = eval_centred(&self.sys.eqs[e], &self.sys.jac[e], &bx, &m, &self.sys.maxdeg, &pt);
                    if !v.contains_zero() {
                        return Node::ExcludedCentred(e as u8);
                    }
                }
            }
        }
        if wmax < self.lim.min_width || self.stats.boxes > self.lim.max_boxes {
            self.unresolved.push(bx);
            return Node::Unresolved;
        }
        // 3. A new solution box around a Newton point.
        if wmax <= self.lim.newton_width && self.try_new_solution(&bx, &widths) {
            return self.process_again(bx);
        }
        // 4. Bisect: the widest coordinate on large boxes, the one with the largest smear
        //    (sum over the square system of |df_k/dx_i| w_i) on small ones.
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
        let at = bx[dim].mid();
        if !(bx[dim].lo < at && at < bx[dim].hi) {
            self.unresolved.push(bx);
            return Node::Unresolved;
        }
        self.split(bx, dim, at)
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
        self.sols.push(SolutionBox { bx, data, mirror: j + 1 });
        self.sols.push(SolutionBox { bx: mir, data: mdata, mirror: j });
        true
    }

    /// True when `bx` or its mirror meets a known solution box, or `bx` meets its own mirror.
    fn clashes(&self, bx: &Box4) -> bool {
        let mir = mirror_box(bx);
        interiors_meet(bx, &mir) || self.sols.iter().any(|s| interiors_meet(bx, &s.bx) || interiors_meet(&mir, &s.bx))
    }

    /// A cut of `bx` at x_dim = at whose low (removed_low) or high side provably misses equation
    /// `eq`, removing at least a tenth of the width. Candidates come from |x_dim| in sqrt(T) with
    /// T = 1 - (sum of the other squared quaternion coordinates) for N, and
    /// T = -(Q(q) - (a + 2b)) / 3 for z with E; each is checked by evaluating `eq` on the removed
    /// slab, so the cut is sound whatever the candidate.
    fn find_cut(&self, bx: &Box4, pt: &PowerTable) -> Option<(usize, f64, usize, bool)> {
        for d in 0..NV {
            let (t, eq) = if d == 0 {
                (self.sys.sum_rest.eval(pt).neg().div_pos(3.0), EQ_SUM)
            } else {
                let mut t = F64I::ONE;
                for j in 1..NV {
                    if j != d {
                        t = t.sub(bx[j].sqr());
                    }
                }
                (t, EQ_N)
            };
            let Some(r) = t.sqrt() else { continue };
            let (sl, sh) = (r.lo, r.hi);
            let b = bx[d];
            let w = b.hi - b.lo;
            let margin = 1e-10 * (1.0 + sh);
            let mut cands: [(f64, bool); 4] = [(f64::NAN, false); 4];
            cands[0] = (sh + margin, false); // remove x >= sh
            cands[1] = (-sh - margin, true); // remove x <= -sh
            if sl > 2.0 * margin {
                cands[2] = (sl - margin, true); // remove [lo, sl) when the box starts in the gap
                cands[3] = (-sl + margin, false); // remove (-sl, hi] when it ends in the gap
            }
            for &(at, removed_low) in &cands {
                if !(b.lo < at && at < b.hi) {
                    continue;
                }
                let removed = if removed_low { at - b.lo } else { b.hi - at };
                if removed < 0.1 * w {
                    continue;
                }
                // The gap cuts only apply when the removed side lies inside (-sl, sl).
                let in_gap_ok = match (removed_low, at) {
                    (true, a) if a > 0.0 && a < sh => b.lo > -sl + margin,
                    (false, a) if a < 0.0 && a > -sh => b.hi < sl - margin,
                    _ => true,
                };
                if !in_gap_ok {
                    continue;
                }
                let mut slab = *bx;
                slab[d] = if removed_low { F64I::new(b.lo, at) } else { F64I::new(at, b.hi) };
                let spt = PowerTable::new(&slab, &self.sys.maxdeg);
                if !self.sys.eqs[eq].eval(&spt).contains_zero() {
                    return Some((d, at, eq, removed_low));
                }
            }
        }
        None
    }

    fn process_again(&mut self, bx: Box4) -> Node {
        self.stats.boxes -= 1;
        self.process(bx)
    }

    fn split(&mut self, bx: Box4, dim: usize, at: f64) -> Node {
        let mut lo = bx;
        let mut hi = bx;
        lo[dim] = F64I::new(bx[dim].lo, at);
        hi[dim] = F64I::new(at, bx[dim].hi);
        let lo_node = self.process(lo);
        let hi_node = self.process(hi);
        Node::Split { dim: dim as u8, at, lo: Box::new(lo_node), hi: Box::new(hi_node) }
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
        for _ in 0..10 {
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
                r[d] *= 0.5;
            }
        }
        false
    }
}

/// Searches the whole domain of `sys`.
pub fn search(sys: &SearchSystem, lim: &SearchLimits) -> SearchResult {
    let mut s = Search { sys, lim, sols: Vec::new(), unresolved: Vec::new(), stats: SearchStats::default() };
    let mut upper = sys.domain;
    upper[NV - 1] = F64I::new(0.0, sys.domain[NV - 1].hi);
    let hi_tree = s.process(upper);
    let unresolved_mirrors: Vec<Box4> = s.unresolved.iter().map(mirror_box).collect();
    s.unresolved.extend(unresolved_mirrors);
    SearchResult { domain: sys.domain, upper_tree: hi_tree, solutions: s.sols, unresolved: s.unresolved, stats: s.stats }
}
