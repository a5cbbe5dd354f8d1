//! The 2D CAD of a joint-space slice rho_fixed = r inside a box of positive lengths.
//!
//! Everything is computed in the squared lengths u = rho^2 of the two free legs (x = u of the
//! first free leg, y = u of the second): u -> rho = sqrt(u) is an increasing homeomorphism of
//! (0, oo), so a cylindrical decomposition in (u_x, u_y) *is* one in (rho_x, rho_y), with the
//! same cells and adjacencies, and the DV slice has half the degree there.
//!
//! - projection onto x: `lc_y(f)`, `disc_y(f)` (f square-free), and `f(x, ylo)`, `f(x, yhi)`
//!   for the box edges; their real roots in the open x-range are the critical values;
//! - over every open x-sector, a rational sample, the roots of `f(sample, y)` (exact isolation,
//!   refined), and the open 2D cells between them with rational samples (rational rho);
//! - a certified DKP count at every open cell's sample (`solve`); an undecided solve is retried
//!   at other rational points of the same cell, then reported as undecided, never guessed;
//! - adjacencies: across a section inside a cylinder (always, by delineability), and across a
//!   critical line by a *path certificate*: a horizontal segment `y = y0`, `x_L <= x <= x_R`,
//!   with `x_L`, `x_R` in the two sectors and `f(x, y0)` without root on `[x_L, x_R]` (exact
//!   isolation): the segment avoids the curve, so it joins two cells of the complement;
//! - regions: unions of cells with the same count joined by those adjacencies (union-find).
//!
//! The critical lines x = alpha themselves (1D cells on them and the 0D cells of the curve)
//! are kept as columns with their algebraic alpha, but their fibres are not split further: that
//! would need arithmetic over Q(alpha), see docs/cad.md.

use super::sample::{rational_between, rational_sqrt_between};
use crate::cert::DkpCert;
use crate::poly::upoly::UPoly;
use crate::poly::MPoly;
use crate::robot::{Design, DkpSystem, Om};
use crate::roots::{isolate_descartes_in, real_roots_in, AlgebraicReal};
use crate::solve::{solve_with_system, PoseSolution, SolveOptions, Status};
use rug::Rational;
use std::cmp::Ordering;

/// What to decompose: the slice rho_{fixed+1} = rho of one OM, in the box
/// `bbox = [lo_x, hi_x, lo_y, hi_y]` of the two free lengths (rho, not squared; all > 0).
#[derive(Clone, Debug)]
pub struct SliceSpec {
    pub om: Om,
    /// The robot (g, h): its DV and its DKP.
    pub design: Design,
    pub fixed: usize,
    pub rho: Rational,
    pub bbox: [Rational; 4],
}

impl SliceSpec {
    /// The paper's slice: rho1 = r in the default box [1/100, 6]^2.
    pub fn rho1(om: Om, r: Rational) -> SliceSpec {
        SliceSpec { om, design: Design::unit(), fixed: 0, rho: r, bbox: default_box() }
    }
    /// Indices (0..3) of the two free legs, x first.
    pub fn free(&self) -> [usize; 2] {
        let v: Vec<usize> = (0..3).filter(|&i| i != self.fixed).collect();
        [v[0], v[1]]
    }
    /// The joint vector (rho1, rho2, rho3) at free lengths (rx, ry).
    pub fn joint(&self, rx: &Rational, ry: &Rational) -> [Rational; 3] {
        let [i, j] = self.free();
        let mut r: [Rational; 3] = std::array::from_fn(|_| self.rho.clone());
        r[i] = rx.clone();
        r[j] = ry.clone();
        r
    }
    /// The box in u = rho^2.
    pub fn ubox(&self) -> [Rational; 4] {
        std::array::from_fn(|i| Rational::from(&self.bbox[i] * &self.bbox[i]))
    }
}

/// The default box of the free lengths: [1/100, 6]^2 (rho = 0 is a serial singularity, the
/// open quadrant is what the DKP lives on; 1/100 keeps samples away from it).
pub fn default_box() -> [Rational; 4] {
    let lo = Rational::from((1, 100));
    let hi = Rational::from(6);
    [lo.clone(), hi.clone(), lo, hi]
}

/// The projection of the slice polynomial f(x, y) onto x.
#[derive(Clone, Debug)]
pub struct Projection {
    /// Leading coefficient of f in y.
    pub lc: UPoly,
    /// Discriminant of f in y (subresultant PRS over Z[x]).
    pub disc: UPoly,
    /// f(x, ylo) and f(x, yhi): where the curve meets the box edges.
    pub edge_lo: UPoly,
    pub edge_hi: UPoly,
    /// The square-free product of the nonconstant ones: its roots are the critical values.
    pub combined: UPoly,
}

/// f with y fixed, as a polynomial in x (integer coefficients, same roots).
pub fn at_y(f: &MPoly, y: &Rational) -> UPoly {
    UPoly::from_mpoly(&f.eval_var(1, y), 0).expect("bivariate slice polynomial")
}

/// f with x fixed, as a polynomial in y.
pub fn at_x(f: &MPoly, x: &Rational) -> UPoly {
    UPoly::from_mpoly(&f.eval_var(0, x), 1).expect("bivariate slice polynomial")
}

/// The projection polynomials (exact).
pub fn project(f: &MPoly, ylo: &Rational, yhi: &Rational) -> Result<Projection, String> {
    let coeffs = f.coeffs_in(1);
    let lc_m = coeffs.last().cloned().ok_or("the slice polynomial is zero")?;
    if coeffs.len() < 2 {
        return Err("the slice polynomial does not involve the second free length".into());
    }
    let lc = UPoly::from_mpoly(&lc_m, 0).map_err(|e| e.to_string())?;
    let disc = super::bivariate::discriminant(f, 1);
    if disc.is_zero() {
        return Err("the slice polynomial is not square-free in y".into());
    }
    let edge_lo = at_y(f, ylo);
    let edge_hi = at_y(f, yhi);
    let mut combined = UPoly::one();
    for p in [&lc, &disc, &edge_lo, &edge_hi] {
        if !p.is_zero() && !p.is_constant() {
            combined = &combined * &p.square_free_part();
        }
    }
    let combined = combined.square_free_part();
    Ok(Projection { lc, disc, edge_lo, edge_hi, combined })
}

/// The real roots of `p` strictly inside `(lo, hi)`, sorted.
pub fn roots_inside(p: &UPoly, lo: &Rational, hi: &Rational) -> Vec<AlgebraicReal> {
    if p.is_zero() || p.is_constant() {
        return Vec::new();
    }
    real_roots_in(p, lo, hi).into_iter().filter(|r| r.as_rational().map_or(true, |q| q != lo && q != hi)).collect()
}

/// Number of real roots of `p` strictly inside `(lo, hi)`.
pub fn count_inside(p: &UPoly, lo: &Rational, hi: &Rational) -> usize {
    roots_inside(p, lo, hi).len()
}

/// True when `p` has no real root in the closed interval `[lo, hi]` (exact).
/// A certified sign of `p` on all of `[lo, hi]` by MPFR interval arithmetic (Taylor form) is
/// tried first; Descartes isolation decides when it is inconclusive.
pub fn root_free_closed(p: &UPoly, lo: &Rational, hi: &Rational) -> bool {
    if p.is_zero() {
        return false;
    }
    if p.is_constant() {
        return true;
    }
    let prec = 64 + p.max_coeff_bits().min(4000);
    if crate::roots::fastsign::IntervalPoly::new(p, prec).sign_on(lo, hi).is_some() {
        return true;
    }
    isolate_descartes_in(p, lo, hi).is_empty()
}

fn refine_to(a: &mut AlgebraicReal, w: &Rational) {
    if *w > 0 {
        a.refine_to_width(w);
    }
}

/// Refines sorted distinct roots until their enclosures are strictly ordered and strictly
/// inside (lo, hi) (isolating intervals may share an endpoint; very close roots need more bits
/// than the default width).
pub fn separate(roots: &mut [AlgebraicReal], lo: &Rational, hi: &Rational) {
    for _ in 0..200 {
        let mut ok = true;
        for k in 0..roots.len() {
            let (a, b) = roots[k].enclosure();
            let below = if k == 0 { lo.clone() } else { roots[k - 1].enclosure().1 };
            if a < below || (a == below && roots[k].as_rational().is_none()) || (k > 0 && a <= below) {
                ok = false;
            }
            if k + 1 == roots.len() && b >= *hi && roots[k].as_rational().is_none() {
                ok = false;
            }
        }
        if ok {
            return;
        }
        for r in roots.iter_mut() {
            let w = r.width();
            if w > 0 {
                r.refine_to_width(&Rational::from(&w >> 4u32));
            }
        }
    }
}

/// True when the DKP certificate has more tree tokens than `rps3 verify` accepts.
fn too_large_for_checker(cert: Option<&crate::cert::DkpCert>) -> bool {
    matches!(cert, Some(crate::cert::DkpCert::Search(c)) if c.tree.len() > crate::verify::dkp::MAX_TREE_TOKENS)
}

/// An open x-sector (between two consecutive critical values or box edges) and its cylinder.
#[derive(Clone, Debug)]
pub struct Column {
    /// Rational separators: every point of the sector's cells with x in [sep_lo, sep_hi] is
    /// in the sector; the sample lies strictly between them.
    pub sep_lo: Rational,
    pub sep_hi: Rational,
    /// The x sample as a length (rational) and its square.
    pub sample_rho: Rational,
    pub sample_u: Rational,
    /// The curve points over the sample (u_y values), sorted: the sections of the cylinder.
    pub sections: Vec<AlgebraicReal>,
    /// Open cells of the cylinder, bottom to top (sections.len() + 1 of them).
    pub cells: Vec<usize>,
}

/// How a cell's count was decided.
#[derive(Clone, Debug, PartialEq)]
pub enum CountStatus {
    Certified,
    Undecided(String),
    NotComputed,
}

/// An open 2D cell.
#[derive(Clone, Debug)]
pub struct Cell {
    pub id: usize,
    pub column: usize,
    /// Position in the column: the number of sections below the cell.
    pub index: usize,
    /// The y-gap at the column's sample, as rational u-bounds (sections' enclosures or box edges).
    pub gap: (Rational, Rational),
    /// The sample (rho_x, rho_y), rational.
    pub sample: [Rational; 2],
    /// Pose count (real solutions / 2) when certified.
    pub count: Option<usize>,
    pub status: CountStatus,
    pub certificate: Option<DkpCert>,
    /// Samples tried (1 when the first solve was certified).
    pub tries: usize,
    /// The certified poses at the sample (one per pair q, -q), when certified.
    pub poses: Vec<PoseSolution>,
}

/// Why two cells are adjacent.
#[derive(Clone, Debug, PartialEq)]
pub enum Adjacency {
    /// Consecutive cells of one cylinder share the section between them (`section` index).
    Section { a: usize, b: usize, column: usize, section: usize },
    /// The segment y = y0, x in [x_lo, x_hi] (u coordinates) has no curve point and joins
    /// a (left) and b (right) across critical value `critical`.
    Path { a: usize, b: usize, critical: usize, x_lo: Rational, x_hi: Rational, y: Rational },
}

impl Adjacency {
    pub fn cells(&self) -> (usize, usize) {
        match self {
            Adjacency::Section { a, b, .. } | Adjacency::Path { a, b, .. } => (*a, *b),
        }
    }
}

/// Regions: union-find over `joins` (cell a, cell b, whether the join is a path avoiding the DV)
/// between cells of equal certified count; regions in order of their first cell. Also the
/// DV-avoiding joins between cells of different counts (a, count a, b, count b): each would
/// contradict the DV, so callers report them.
pub fn regions_by_count(counts: &[Option<usize>], joins: &[(usize, usize, bool)]) -> (Vec<Region>, Vec<(usize, usize, usize, usize)>) {
    let mut parent: Vec<usize> = (0..counts.len()).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let mut conflicts = Vec::new();
    for &(a, b, dv_free) in joins {
        match (counts[a], counts[b]) {
            (Some(x), Some(y)) if x == y => {
                let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
                parent[ra] = rb;
            }
            (Some(x), Some(y)) if dv_free => conflicts.push((a, x, b, y)),
            _ => {}
        }
    }
    let mut regions: Vec<Region> = Vec::new();
    let mut root_to_region = std::collections::HashMap::new();
    for (c, count) in counts.iter().enumerate() {
        let Some(count) = *count else { continue };
        let r = find(&mut parent, c);
        let id = *root_to_region.entry(r).or_insert_with(|| {
            regions.push(Region { id: regions.len(), count, cells: Vec::new() });
            regions.len() - 1
        });
        regions[id].cells.push(c);
    }
    (regions, conflicts)
}

/// A region: cells of one count joined by adjacencies.
#[derive(Clone, Debug)]
pub struct Region {
    pub id: usize,
    pub count: usize,
    pub cells: Vec<usize>,
}

/// The decomposition.
#[derive(Clone, Debug)]
pub struct SliceCad {
    pub spec: SliceSpec,
    /// The DV slice polynomial in (u_x, u_y), primitive over Z, square-free.
    pub poly: MPoly,
    pub projection: Projection,
    /// Critical x values (u), sorted, strictly inside the box.
    pub critical: Vec<AlgebraicReal>,
    pub columns: Vec<Column>,
    pub cells: Vec<Cell>,
    pub adjacencies: Vec<Adjacency>,
    pub regions: Vec<Region>,
    /// Path adjacencies between cells of different certified counts (must be empty: a path
    /// avoiding the DV keeps the count; a non-empty list means a bug somewhere).
    pub inconsistencies: Vec<String>,
}

/// Builds the CAD (no DKP counts yet: see [`SliceCad::count`]). `poly` is the DV slice in
/// (u_x, u_y).
pub fn decompose(spec: &SliceSpec, poly: &MPoly) -> Result<SliceCad, String> {
    decompose_with(spec, poly, None)
}

/// [`decompose`] for a product of pairwise coprime polynomials (both modes' DV slices,
/// `cad::overlay`), projected factor by factor: disc(f1 f2) = disc(f1) disc(f2) res(f1, f2)^2
/// has the zero set of the product's discriminant at a fraction of the cost (rho1 = 5/2: 0.03 s
/// against 2.1 s for the discriminant of the product).
pub fn decompose_product(spec: &SliceSpec, factors: &[MPoly]) -> Result<SliceCad, String> {
    let mut product = MPoly::one(2);
    for f in factors {
        product = &product * f;
    }
    decompose_with(spec, &product, Some(factors))
}

/// The projection of a product of square-free, pairwise coprime polynomials from its factors;
/// None when two factors share a root curve (their resultant vanishes) or a factor is not
/// square-free: then the product is projected as one.
fn project_factors(factors: &[MPoly], ylo: &Rational, yhi: &Rational) -> Option<Projection> {
    let parts: Vec<Projection> = factors.iter().map(|f| project(f, ylo, yhi).ok()).collect::<Option<_>>()?;
    let mut lc = UPoly::one();
    let mut disc = UPoly::one();
    let (mut edge_lo, mut edge_hi) = (UPoly::one(), UPoly::one());
    let mut combined = UPoly::one();
    for (i, p) in parts.iter().enumerate() {
        lc = &lc * &p.lc;
        disc = &disc * &p.disc;
        edge_lo = &edge_lo * &p.edge_lo;
        edge_hi = &edge_hi * &p.edge_hi;
        if !p.combined.is_constant() {
            combined = &combined * &p.combined;
        }
        for q in factors.iter().skip(i + 1) {
            let r = super::bivariate::resultant(&factors[i], q, 1);
            if r.is_zero() {
                return None;
            }
            disc = &disc * &(&r * &r);
            if !r.is_constant() {
                combined = &combined * &r.square_free_part();
            }
        }
    }
    let combined = combined.square_free_part();
    Some(Projection { lc, disc, edge_lo, edge_hi, combined })
}

fn decompose_with(spec: &SliceSpec, poly: &MPoly, factors: Option<&[MPoly]>) -> Result<SliceCad, String> {
    for (i, b) in spec.bbox.iter().enumerate() {
        if *b <= 0 {
            return Err(format!("box bound {i} must be positive, got {b}"));
        }
    }
    if spec.bbox[0] >= spec.bbox[1] || spec.bbox[2] >= spec.bbox[3] {
        return Err("empty box: need lo < hi on both axes".into());
    }
    if spec.rho <= 0 {
        return Err("the fixed length must be positive".into());
    }
    let f = poly.squarefree_part();
    if f.nvars() != 2 {
        return Err("the slice polynomial must be bivariate".into());
    }
    let [xl, xh, yl, yh] = spec.ubox();
    let factored = factors.and_then(|fs| {
        let fs: Vec<MPoly> = fs.iter().map(|g| g.squarefree_part()).collect();
        project_factors(&fs, &yl, &yh)
    });
    let projection = match factored {
        Some(p) => p,
        None => project(&f, &yl, &yh)?,
    };
    let mut critical = roots_inside(&projection.combined, &xl, &xh);
    let xw = Rational::from(&xh - &xl);
    let tiny_x = Rational::from(&xw >> 30u32);
    for c in critical.iter_mut() {
        refine_to(c, &tiny_x);
    }
    separate(&mut critical, &xl, &xh);
    // sector columns
    let mut columns = Vec::new();
    let mut cells = Vec::new();
    let m = critical.len();
    let yw = Rational::from(&yh - &yl);
    let tiny_y = Rational::from(&yw >> 30u32);
    for i in 0..=m {
        let lo = if i == 0 { xl.clone() } else { critical[i - 1].enclosure().1 };
        let hi = if i == m { xh.clone() } else { critical[i].enclosure().0 };
        if lo >= hi {
            return Err(format!("critical values {i} not separated (internal)"));
        }
        let w = Rational::from(&hi - &lo);
        let a = Rational::from(&lo + Rational::from(&w * Rational::from((3, 8))));
        let b = Rational::from(&lo + Rational::from(&w * Rational::from((5, 8))));
        let sample_rho = rational_sqrt_between(&a, &b);
        let sample_u = Rational::from(&sample_rho * &sample_rho);
        let fibre = at_x(&f, &sample_u);
        let mut sections = roots_inside(&fibre, &yl, &yh);
        for s in sections.iter_mut() {
            refine_to(s, &tiny_y);
        }
        separate(&mut sections, &yl, &yh);
        let col = columns.len();
        let mut ids = Vec::new();
        for k in 0..=sections.len() {
            let glo = if k == 0 { yl.clone() } else { sections[k - 1].enclosure().1 };
            let ghi = if k == sections.len() { yh.clone() } else { sections[k].enclosure().0 };
            if glo >= ghi {
                return Err(format!("sections {k} of column {col} not separated (internal)"));
            }
            let ry = sample_in_gap(&glo, &ghi, 0);
            let id = cells.len();
            cells.push(Cell {
                id,
                column: col,
                index: k,
                gap: (glo, ghi),
                sample: [sample_rho.clone(), ry],
                count: None,
                status: CountStatus::NotComputed,
                certificate: None,
                tries: 0,
                poses: Vec::new(),
            });
            ids.push(id);
        }
        columns.push(Column { sep_lo: lo, sep_hi: hi, sample_rho, sample_u, sections, cells: ids });
    }
    let mut cad = SliceCad {
        spec: spec.clone(),
        poly: f,
        projection,
        critical,
        columns,
        cells,
        adjacencies: Vec::new(),
        regions: Vec::new(),
        inconsistencies: Vec::new(),
    };
    cad.adjacencies = cad.find_adjacencies()?;
    Ok(cad)
}

/// The `attempt`-th rational length sample whose square is in the gap (glo, ghi): the middle
/// first, then points at 1/4, 3/4, 1/8, 7/8 of the gap.
pub fn sample_in_gap(glo: &Rational, ghi: &Rational, attempt: usize) -> Rational {
    const POS: [(i64, i64); 5] = [(1, 2), (1, 4), (3, 4), (1, 8), (7, 8)];
    let (n, d) = POS[attempt % POS.len()];
    let w = Rational::from(ghi - glo);
    let c = Rational::from(glo + Rational::from(&w * Rational::from((n, d))));
    let half = Rational::from(&w / (8 * d));
    let a = Rational::from(&c - &half).max(glo.clone());
    let b = Rational::from(&c + &half).min(ghi.clone());
    rational_sqrt_between(&a, &b)
}

impl SliceCad {
    /// The path adjacencies across every critical line, plus the section adjacencies.
    fn find_adjacencies(&self) -> Result<Vec<Adjacency>, String> {
        let mut out = Vec::new();
        for (c, col) in self.columns.iter().enumerate() {
            for k in 0..col.sections.len() {
                out.push(Adjacency::Section { a: col.cells[k], b: col.cells[k + 1], column: c, section: k });
            }
        }
        let [_, _, yl, yh] = self.spec.ubox();
        for i in 0..self.critical.len() {
            let (left, right) = (&self.columns[i], &self.columns[i + 1]);
            let mut alpha = self.critical[i].clone();
            let mut found: Vec<(usize, usize)> = Vec::new();
            for level in 1..=5u32 {
                let found_before = if level == 1 { usize::MAX } else { found.len() };
                // x_L in (left.sep_lo, alpha), x_R in (alpha, right.sep_hi), both near alpha
                let shift = 6 * level;
                let (alo, ahi) = alpha.enclosure();
                let x_lo = Rational::from(&alo - Rational::from(Rational::from(&alo - &left.sep_lo) >> shift));
                let x_hi = Rational::from(&ahi + Rational::from(Rational::from(&right.sep_hi - &ahi) >> shift));
                if alpha.cmp_rational(&x_lo) != Ordering::Greater || alpha.cmp_rational(&x_hi) != Ordering::Less {
                    return Err("path endpoints not separated from the critical value (internal)".into());
                }
                let fl = at_x(&self.poly, &x_lo);
                let fr = at_x(&self.poly, &x_hi);
                let tiny = Rational::from(Rational::from(&yh - &yl) >> 40u32);
                let mut rl = roots_inside(&fl, &yl, &yh);
                let mut rr = roots_inside(&fr, &yl, &yh);
                if rl.len() != left.sections.len() || rr.len() != right.sections.len() {
                    return Err(format!("delineability check failed next to critical value {i} (internal)"));
                }
                rl.iter_mut().chain(rr.iter_mut()).for_each(|r| refine_to(r, &tiny));
                let encl: Vec<(Rational, Rational)> = rl.iter().chain(rr.iter()).map(|r| r.enclosure()).collect();
                let mut pts: Vec<Rational> = vec![yl.clone(), yh.clone()];
                for (a, b) in &encl {
                    pts.push(a.clone());
                    pts.push(b.clone());
                }
                pts.sort();
                pts.dedup();
                let mut all_ok = true;
                for w in pts.windows(2) {
                    let y0 = rational_between(&w[0], &w[1]);
                    if encl.iter().any(|(a, b)| *a <= y0 && y0 <= *b) {
                        continue;
                    }
                    let h = at_y(&self.poly, &y0);
                    if !root_free_closed(&h, &x_lo, &x_hi) {
                        all_ok = false;
                        continue;
                    }
                    let kl = rl.iter().filter(|r| r.enclosure().1 < y0).count();
                    let kr = rr.iter().filter(|r| r.enclosure().1 < y0).count();
                    let (a, b) = (left.cells[kl], right.cells[kr]);
                    if !found.contains(&(a, b)) {
                        found.push((a, b));
                        out.push(Adjacency::Path { a, b, critical: i, x_lo: x_lo.clone(), x_hi: x_hi.clone(), y: y0 });
                    }
                }
                // Stop when every candidate passed, or when every cell on both sides has a
                // neighbour across the line and moving the ends closer to alpha found nothing
                // new. A candidate between a left root and its continuation on the right (a
                // branch crossing the line) fails at every level, so waiting for `all_ok` alone
                // runs all five levels at almost every critical value.
                let matched = |cells: &[usize], side: usize| {
                    cells.iter().all(|c| found.iter().any(|p| if side == 0 { p.0 == *c } else { p.1 == *c }))
                };
                let settled = found.len() == found_before && matched(&left.cells, 0) && matched(&right.cells, 1);
                if all_ok || settled {
                    break;
                }
                let (alo, ahi) = alpha.enclosure();
                let w = Rational::from(&ahi - &alo);
                if w > 0 {
                    refine_to(&mut alpha, &Rational::from(&w >> 8u32));
                }
            }
        }
        Ok(out)
    }

    /// Certified DKP counts at every cell's sample (retrying other samples of the same cell
    /// when undecided), then regions and the consistency check.
    pub fn count(&mut self, sys: &DkpSystem, opts: &SolveOptions, max_tries: usize) {
        use rayon::prelude::*;
        let spec = self.spec.clone();
        type Solved = (Rational, CountStatus, Option<usize>, Option<DkpCert>, usize, Vec<PoseSolution>);
        let results: Vec<Solved> = self
            .cells
            .par_iter()
            .map(|cell| {
                let mut last = String::new();
                for t in 0..max_tries.max(1) {
                    let ry = if t == 0 { cell.sample[1].clone() } else { sample_in_gap(&cell.gap.0, &cell.gap.1, t) };
                    let rho = spec.joint(&cell.sample[0], &ry);
                    let out = solve_with_system(sys, &rho, opts);
                    match out.status {
                        // a certificate the checker would refuse for its size proves nothing to
                        // anyone else: try another sample
                        Status::Certified if too_large_for_checker(out.certificate.as_ref()) => {
                            last = format!("the certificate at {rho:?} is above the checker's limit of {} tree tokens", crate::verify::dkp::MAX_TREE_TOKENS);
                        }
                        Status::Certified => {
                            return (ry, CountStatus::Certified, Some(out.real_solutions / 2), out.certificate, t + 1, out.poses);
                        }
                        Status::Undecided { reason } => last = reason,
                    }
                }
                (cell.sample[1].clone(), CountStatus::Undecided(last), None, None, max_tries.max(1), Vec::new())
            })
            .collect();
        for (cell, (ry, st, n, cert, tries, poses)) in self.cells.iter_mut().zip(results) {
            cell.poses = poses;
            cell.sample[1] = ry;
            cell.status = st;
            cell.count = n;
            cell.certificate = cert;
            cell.tries = tries;
        }
        self.build_regions();
    }

    /// The adjacencies as (cell, cell, joined by a curve-free path) for [`regions_by_count`].
    pub fn joins(&self) -> Vec<(usize, usize, bool)> {
        self.adjacencies
            .iter()
            .map(|adj| {
                let (a, b) = adj.cells();
                (a, b, matches!(adj, Adjacency::Path { .. }))
            })
            .collect()
    }

    /// Regions by union-find over adjacencies between cells of equal certified count.
    pub fn build_regions(&mut self) {
        let counts: Vec<Option<usize>> = self.cells.iter().map(|c| c.count).collect();
        let (regions, conflicts) = regions_by_count(&counts, &self.joins());
        self.inconsistencies = conflicts
            .into_iter()
            .map(|(a, x, b, y)| format!("cells {a} ({x} poses) and {b} ({y} poses) are joined by a path avoiding the DV"))
            .collect();
        self.regions = regions;
    }

    /// Cells whose count could not be certified.
    pub fn undecided(&self) -> Vec<usize> {
        self.cells.iter().filter(|c| c.count.is_none()).map(|c| c.id).collect()
    }
}
