//! Checker of certified workspace slices (`rps3/workspace/slice/1`): certified basic regions of
//! the slice z = z0 with their DKP counts, a lower bound on the number of distinct basic regions
//! they lie in, and the aspects they are joined into. Nothing of the file is taken on trust:
//!
//! 1. D_s: the certificate's polynomial equals det A(z0, q(s, t)) (1 + m)^dq (dq the degree of
//!    det A in q; det A from `robot`), checked exactly on the principal lattice of total degree
//!    2 dq (unisolvent for polynomials of that total degree, which both sides are);
//! 2. K_s: DV(rho^2(z0, q(s, t))) (1 + m)^(4d) = c D_s^2 K_s for one rational c > 0, checked
//!    exactly on the principal lattice of total degree 8d (the left side is a polynomial of
//!    total degree <= 8d since the squared lengths have degree <= 4 in q, checked; the DV from
//!    its embedded certificate, verified by the DV checker). So sign K_s = sign DV(rho^2) where
//!    D_s != 0;
//! 3. every closed cell of the grid gets the signs of D_s and K_s that outward-rounded interval
//!    evaluation proves on it (or none);
//! 4. each region is re-grown from its sample cell: the 4-connected cells wholly inside the open
//!    disk with its two signs. It is connected, D_s K_s != 0 on it, so it lies in one basic
//!    region (component of {D_s K_s != 0} in the open disk), whose joint image avoids the DV;
//! 5. its count: the sample pose's squared lengths (exact in Q(sqrt3), enclosed) and rho^2 of the
//!    region's rational rho span a box on which the DV has the region's K_s sign (intervals),
//!    so the segment between them avoids the DV; the DKP certificate at rho (DKP checker) gives
//!    the count of every pose of the basic region;
//! 6. distinct basic regions: a path inside a basic region of signs (a, b) never enters a cell
//!    where D_s has sign -a or K_s sign -b, nor one outside the open disk, nor a cell across the
//!    circle whose parts inside the disk all have such a sign (quadtree); every such path lies
//!    in one 4-connected component of the other cells (a path through a corner point lies in
//!    all four cells there). And when D_s and K_s are invariant under the rotation R by 120
//!    degrees (exactly, over Q(sqrt3), on a lattice) and no point of a half-axis (s = 0 or t = 0,
//!    from the origin to the circle) in the open disk has the signs (a, b) (exact restrictions,
//!    Sturm sequences), no such path crosses that ray or its images under R: it stays in one
//!    open sector of the star. Regions of other signs,
//!    other counts, other components or other sectors are in different basic regions;
//! 7. joins: polylines of the open disk from sample to sample with D_s of one sign (interval
//!    bisection of the exact restriction to each segment): the two regions lie in one aspect.

use super::VerifyError;
use crate::cert::workspace_slice::{RayStar, WorkspaceSliceCertificate, WORKSPACE_SLICE_SCHEMA};
use crate::interval::{CompiledWithGradient, Interval, F64I};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Om};
use rug::Rational;
use serde_json::Value;

/// Largest grid (cells per axis).
pub const MAX_GRID: usize = 1024;
/// Most regions and joins one certificate may list.
pub const MAX_REGIONS: usize = 4096;
/// Most points of one join.
pub const MAX_JOIN_POINTS: usize = 64;
/// Deepest bisection of a join segment.
const MAX_SEGMENT_DEPTH: u32 = 24;

fn mal(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn inv(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

/// The unit quaternion part of the chart point (s, t), (2s, 2t, 1 - m) / (1 + m), in the mode's
/// unknown order (OM1: z, q2, q3, q4; OM2: z, q1, q2, q3). The checker's own copy: the producer's
/// (`workspace::characteristic::pose_at`) must not vouch for itself.
pub fn chart_pose(om: Om, z: &Rational, s: &Rational, t: &Rational) -> [Rational; 4] {
    let m = Rational::from(s * s) + Rational::from(t * t);
    let den = Rational::from(&m + 1u32);
    let (a, b) = (Rational::from(s * 2u32) / &den, Rational::from(t * 2u32) / &den);
    let w = Rational::from(1 - m) / &den;
    match om {
        Om::One => [z.clone(), a, b, w],
        Om::Two => [z.clone(), w, a, b],
    }
}

/// (1 + s^2 + t^2)^k.
fn lift(s: &Rational, t: &Rational, k: u32) -> Rational {
    let m = Rational::from(s * s) + Rational::from(t * t) + 1u32;
    let mut p = Rational::from(1);
    for _ in 0..k {
        p *= &m;
    }
    p
}

/// Degree in the quaternion unknowns (1, 2, 3) of a polynomial in (z, q, q, q).
fn q_degree(p: &MPoly) -> u32 {
    p.terms().map(|(e, _)| e[1] + e[2] + e[3]).max().unwrap_or(0)
}

/// The principal lattice of total degree n, centred: (i - n/2, j - n/2) with i, j >= 0 and
/// i + j <= n. A polynomial of total degree <= n vanishing on it is zero.
fn lattice(n: u32) -> Vec<[Rational; 2]> {
    let c = (n / 2) as i64;
    (0..=n as i64).flat_map(|i| (0..=n as i64 - i).map(move |j| [Rational::from(i - c), Rational::from(j - c)])).collect()
}

/// DV at the squared lengths (a, b + sqrt3 c, b - sqrt3 c) of the pose x, exactly in Q(sqrt3);
/// Err when the sqrt3 part does not vanish.
fn dv_at_pose(dv: &MPoly, f: &[MPoly; 3], x: &[Rational]) -> Result<Rational, VerifyError> {
    let (a, b, c) = (f[0].eval(x), f[1].eval(x), f[2].eval(x));
    // powers of p + q sqrt3 as pairs (p, q)
    let mul = |x: &(Rational, Rational), y: &(Rational, Rational)| {
        (Rational::from(&x.0 * &y.0) + Rational::from(&x.1 * &y.1) * 3u32, Rational::from(&x.0 * &y.1) + Rational::from(&x.1 * &y.0))
    };
    let deg = dv.degree().unwrap_or(0) as usize;
    let u = [(a, Rational::new()), (b.clone(), c.clone()), (b, -c)];
    let pows: Vec<Vec<(Rational, Rational)>> = u
        .iter()
        .map(|x| {
            let mut v = vec![(Rational::from(1), Rational::new())];
            for k in 1..=deg {
                let next = mul(&v[k - 1], x);
                v.push(next);
            }
            v
        })
        .collect();
    let (mut p, mut q) = (Rational::new(), Rational::new());
    for (e, coef) in dv.terms() {
        let m = mul(&mul(&pows[0][e[0] as usize], &pows[1][e[1] as usize]), &pows[2][e[2] as usize]);
        p += Rational::from(&m.0 * coef);
        q += Rational::from(&m.1 * coef);
    }
    if q != 0 {
        return Err(inv("the DV is not symmetric in u2, u3 (its value at a pose has a sqrt3 part)"));
    }
    Ok(p)
}

/// Step 1: `ds` is det A on the slice times (1 + m)^dq.
fn check_singular(jac_det: &MPoly, om: Om, z: &Rational, ds: &MPoly) -> Result<usize, VerifyError> {
    let dq = q_degree(jac_det);
    if ds.degree().unwrap_or(0) > 2 * dq {
        return Err(inv(format!("singular: degree above 2 x {dq}, not det A on the slice")));
    }
    let nodes = lattice(2 * dq);
    for p in &nodes {
        if ds.eval(p) != Rational::from(jac_det.eval(&chart_pose(om, z, &p[0], &p[1])) * lift(&p[0], &p[1], dq)) {
            return Err(inv(format!("singular: not det A (1 + s^2 + t^2)^{dq} at (s, t) = ({}, {})", p[0], p[1])));
        }
    }
    Ok(nodes.len())
}

/// Step 2: DV(rho^2) (1 + m)^(4d) = c D_s^2 K_s with c > 0; the number of nodes checked.
fn check_characteristic(dv: &MPoly, f: &[MPoly; 3], om: Om, z: &Rational, ds: &MPoly, ks: &MPoly) -> Result<usize, VerifyError> {
    use rayon::prelude::*;
    if f.iter().any(|p| q_degree(p) > 4) {
        return Err(inv("the squared lengths have degree above 4 in q: the bound of the identity does not hold"));
    }
    let d = dv.degree().ok_or_else(|| inv("the DV is zero"))?;
    let n = 8 * d;
    if 2 * ds.degree().unwrap_or(0) + ks.degree().unwrap_or(0) > n {
        return Err(inv(format!("characteristic: D_s^2 K_s has total degree above 8 x {d}")));
    }
    if ks.is_zero() {
        return Err(inv("characteristic: K_s is zero"));
    }
    let nodes = lattice(n);
    let side = |p: &[Rational; 2]| -> Result<(Rational, Rational), VerifyError> {
        let c = dv_at_pose(dv, f, &chart_pose(om, z, &p[0], &p[1]))? * lift(&p[0], &p[1], 4 * d);
        let dsv = ds.eval(p);
        Ok((c, Rational::from(&dsv * &dsv) * ks.eval(p)))
    };
    // the constant c from the first node where D_s^2 K_s != 0
    let mut c = None;
    for p in &nodes {
        let (l, r) = side(p)?;
        if r != 0 {
            c = Some(l / r);
            break;
        }
    }
    let c = c.ok_or_else(|| inv("characteristic: D_s^2 K_s vanishes at every node"))?;
    if c <= 0 {
        return Err(inv("characteristic: DV(rho^2) (1 + m)^(4d) is a negative multiple of D_s^2 K_s (the sign of K_s would not be the DV's)"));
    }
    let bad = nodes.par_iter().find_map_any(|p| match side(p) {
        Ok((l, r)) if l == Rational::from(&c * &r) => None,
        Ok(_) => Some(inv(format!("characteristic: DV(rho^2) (1 + m)^(4d) != c D_s^2 K_s at (s, t) = ({}, {})", p[0], p[1]))),
        Err(e) => Some(e),
    });
    match bad {
        Some(e) => Err(e),
        None => Ok(nodes.len()),
    }
}

/// The grid of closed cells of [-1, 1]^2: edges -1 + 2 j / n (exact in f64, n a power of two).
pub struct ChartGrid {
    pub n: usize,
}

impl ChartGrid {
    pub fn edge(&self, j: usize) -> f64 {
        -1.0 + 2.0 * j as f64 / self.n as f64
    }
    /// The cell's centre, exactly.
    pub fn centre(&self, j: usize) -> Rational {
        Rational::from((2 * j as i64 + 1 - self.n as i64, self.n as i64))
    }
    /// [s lo, s hi] and [t lo, t hi] of cell (j, k).
    pub fn cell_box(&self, j: usize, k: usize) -> [F64I; 2] {
        [F64I::new(self.edge(j), self.edge(j + 1)), F64I::new(self.edge(k), self.edge(k + 1))]
    }
    /// The closed cell lies in the open unit disk (squares and sums of these dyadic edges are
    /// exact in f64).
    pub fn inside(&self, j: usize, k: usize) -> bool {
        let far = |a: f64, b: f64| a.abs().max(b.abs());
        far(self.edge(j), self.edge(j + 1)).powi(2) + far(self.edge(k), self.edge(k + 1)).powi(2) < 1.0
    }
    /// The closed cell has no point of the open disk.
    pub fn outside(&self, j: usize, k: usize) -> bool {
        let near = |a: f64, b: f64| if a <= 0.0 && b >= 0.0 { 0.0 } else { a.abs().min(b.abs()) };
        near(self.edge(j), self.edge(j + 1)).powi(2) + near(self.edge(k), self.edge(k + 1)).powi(2) >= 1.0
    }
    /// The 4-neighbours of cell c = j n + k.
    pub fn neighbours(&self, c: usize) -> impl Iterator<Item = usize> {
        let n = self.n;
        let (j, k) = (c / n, c % n);
        [(j > 0).then(|| c - n), (j + 1 < n).then(|| c + n), (k > 0).then(|| c - 1), (k + 1 < n).then(|| c + 1)].into_iter().flatten()
    }
    /// A label per cell: cells with `pass` get the number of their 4-connected component of
    /// such cells, the others usize::MAX.
    pub fn components(&self, pass: impl Fn(usize) -> bool) -> Vec<usize> {
        let mut label = vec![usize::MAX; self.n * self.n];
        let mut next = 0;
        for s in 0..self.n * self.n {
            if label[s] != usize::MAX || !pass(s) {
                continue;
            }
            label[s] = next;
            let mut stack = vec![s];
            while let Some(c) = stack.pop() {
                for m in self.neighbours(c) {
                    if label[m] == usize::MAX && pass(m) {
                        label[m] = next;
                        stack.push(m);
                    }
                }
            }
            next += 1;
        }
        label
    }
    /// The cells reachable from `start` through cells with `pass`, 4-connected (with `start`).
    pub fn flood(&self, start: usize, pass: impl Fn(usize) -> bool) -> Vec<usize> {
        let mut seen = vec![false; self.n * self.n];
        seen[start] = true;
        let (mut stack, mut out) = (vec![start], Vec::new());
        while let Some(c) = stack.pop() {
            out.push(c);
            for m in self.neighbours(c) {
                if !seen[m] && pass(m) {
                    seen[m] = true;
                    stack.push(m);
                }
            }
        }
        out
    }
}

fn sign_of(v: F64I) -> Option<i8> {
    v.certified_sign()
}

/// Certified signs of D_s and K_s on every closed cell (row-major, c = j n + k).
pub fn cell_signs(grid: &ChartGrid, ds: &MPoly, ks: &MPoly) -> Vec<(Option<i8>, Option<i8>)> {
    use rayon::prelude::*;
    let (dc, kc) = (CompiledWithGradient::<F64I>::new(ds, &()), CompiledWithGradient::<F64I>::new(ks, &()));
    let n = grid.n;
    (0..n * n)
        .into_par_iter()
        .map(|c| {
            let bx = grid.cell_box(c / n, c % n);
            (sign_of(dc.eval_best(&bx)), sign_of(kc.eval_best(&bx)))
        })
        .collect()
}

/// What step 6 needs of a region.
pub struct RegionKey {
    pub sample_cell: [usize; 2],
    pub det_a_sign: i8,
    pub characteristic_sign: i8,
    pub poses: usize,
}

/// Step 6's result.
pub struct Separation {
    pub basic_regions_at_least: usize,
    pub stars: Vec<RayStar>,
}

/// Step 6: regions whose keys differ lie in different basic regions. The key of a region is its
/// signs, its count, its component of unblocked cells (`blocked_cells`) and, for each star of
/// rays its class cannot cross, its sector.
pub fn separation(grid: &ChartGrid, ds: &MPoly, ks: &MPoly, signs: &[(Option<i8>, Option<i8>)], inside: &[bool], regions: &[RegionKey]) -> Separation {
    let n = grid.n;
    let (dc, kc) = (CompiledWithGradient::<F64I>::new(ds, &()), CompiledWithGradient::<F64I>::new(ks, &()));
    let symmetric = rotation_invariant(ds) && rotation_invariant(ks);
    let mut labels: std::collections::HashMap<(i8, i8), Vec<usize>> = Default::default();
    let mut stars: Vec<RayStar> = Vec::new();
    let mut keys: Vec<(i8, i8, usize, usize, Vec<usize>)> = Vec::new();
    for r in regions {
        let (a, b) = (r.det_a_sign, r.characteristic_sign);
        if !labels.contains_key(&(a, b)) {
            let blocked = blocked_cells(grid, signs, inside, &dc, &kc, a, b);
            labels.insert((a, b), grid.components(|m| !blocked[m]));
            if symmetric {
                for ray in HALF_AXES {
                    if ray_excludes(ds, ks, ray, a, b) {
                        stars.push(RayStar { class: [a, b], ray });
                    }
                }
            }
        }
        let [j, k] = r.sample_cell;
        let (s, t) = (grid.centre(j), grid.centre(k));
        let sectors: Vec<usize> = stars.iter().filter(|st| st.class == [a, b]).map(|st| sector(&s, &t, st.ray).unwrap_or(usize::MAX)).collect();
        keys.push((a, b, r.poses, labels[&(a, b)][j * n + k], sectors));
    }
    keys.sort();
    keys.dedup();
    stars.sort_by_key(|s| (s.class, s.ray));
    Separation { basic_regions_at_least: keys.len(), stars }
}

/// Exact p + q sqrt3.
#[derive(Clone, Debug, PartialEq)]
struct Q3(Rational, Rational);

impl Q3 {
    fn mul(&self, o: &Q3) -> Q3 {
        Q3(Rational::from(&self.0 * &o.0) + Rational::from(&self.1 * &o.1) * 3u32, Rational::from(&self.0 * &o.1) + Rational::from(&self.1 * &o.0))
    }
}

/// p(x) for x in Q(sqrt3)^2, exactly.
fn eval_q3(p: &MPoly, x: &[Q3; 2]) -> Q3 {
    let deg = p.degree().unwrap_or(0) as usize;
    let pows: Vec<Vec<Q3>> = x
        .iter()
        .map(|v| {
            let mut out = vec![Q3(Rational::from(1), Rational::new())];
            for k in 1..=deg {
                let next = out[k - 1].mul(v);
                out.push(next);
            }
            out
        })
        .collect();
    let mut sum = Q3(Rational::new(), Rational::new());
    for (e, c) in p.terms() {
        let m = pows[0][e[0] as usize].mul(&pows[1][e[1] as usize]);
        sum.0 += Rational::from(&m.0 * c);
        sum.1 += Rational::from(&m.1 * c);
    }
    sum
}

/// p(R x) = p(x) for the rotation R by 120 degrees of (s, t): both sides are polynomials over
/// Q(sqrt3) of the total degree of p, compared exactly on the principal lattice of that degree.
pub fn rotation_invariant(p: &MPoly) -> bool {
    use rayon::prelude::*;
    let half = Rational::from((1, 2));
    lattice(p.degree().unwrap_or(0)).par_iter().all(|x| {
        let (s, t) = (&x[0], &x[1]);
        // R (s, t) = (-s/2 - sqrt3 t/2, sqrt3 s/2 - t/2)
        let rs = Q3(-Rational::from(s * &half), -Rational::from(t * &half));
        let rt = Q3(-Rational::from(t * &half), Rational::from(s * &half));
        eval_q3(p, &[rs, rt]) == Q3(p.eval(x), Rational::new())
    })
}

/// The four half-axes from the origin to the circle, by their end points (s, t).
pub const HALF_AXES: [[i8; 2]; 4] = [[0, -1], [0, 1], [-1, 0], [1, 0]];

/// The open sector of (s, t) between the rays of the star of the half-axis `ray` (its end
/// point) and its rotations by 120 and 240 degrees, numbered counterclockwise from the one
/// after `ray`; None on a ray. Exact: the point is turned by a multiple of 90 degrees so that
/// the ray is [0, -1], whose star has the rays at -90, 30 and 150 degrees (slopes +-1/sqrt3).
pub fn sector(s: &Rational, t: &Rational, ray: [i8; 2]) -> Option<usize> {
    let (s, t) = match ray {
        [0, -1] => (s.clone(), t.clone()),
        [0, _] => (-s.clone(), -t.clone()),
        [1, _] => (t.clone(), -s.clone()),
        _ => (-t.clone(), s.clone()),
    };
    let (s2, t2) = (Rational::from(&s * &s), Rational::from(&t * &t) * 3u32);
    if s > 0 && (t <= 0 || s2 > t2) {
        Some(0)
    } else if t > 0 && t2 > s2 {
        Some(1)
    } else if s < 0 && (t <= 0 || s2 > t2) {
        Some(2)
    } else {
        None
    }
}

/// Coefficients (low to high) of p on the axis `ray` runs along: p(0, x) or p(x, 0).
fn on_axis(p: &MPoly, ray: [i8; 2]) -> Vec<Rational> {
    let (fixed, free) = if ray[0] == 0 { (0, 1) } else { (1, 0) };
    let deg = p.degree_in(free).unwrap_or(0) as usize;
    let mut c = vec![Rational::new(); deg + 1];
    for (e, v) in p.terms() {
        if e[fixed] == 0 {
            c[e[free] as usize] += v;
        }
    }
    c
}

/// No point of the half-axis `ray` (from the origin to its end point on the circle) inside the
/// open disk has D_s of sign a and K_s of sign b, exactly: the real roots of the square-free
/// part P of the product of the two restrictions (where a point is in no basic region) are
/// counted by Sturm sequences; on a closed piece with no root of P inside, the signs are those
/// at its midpoint; with one root inside and none at the ends, those at its two ends (one on
/// each side of the root); other pieces are bisected.
pub fn ray_excludes(ds: &MPoly, ks: &MPoly, ray: [i8; 2], a: i8, b: i8) -> bool {
    use crate::poly::upoly::UPoly;
    use std::cmp::Ordering;
    let end = if ray[0] == 0 { ray[1] } else { ray[0] };
    let (d, k) = (UPoly::from_rationals(&on_axis(ds, ray)), UPoly::from_rationals(&on_axis(ks, ray)));
    if d.is_zero() || k.is_zero() {
        return true; // every point of the ray is on D_s = 0 or K_s = 0
    }
    let p = super::slice::sqfree_upoly(&(&d * &k));
    let sturm = super::slice::Sturm::new(&p);
    let sign = |q: &UPoly, x: &Rational| match q.sign_at(x) {
        Ordering::Greater => 1i8,
        Ordering::Less => -1,
        Ordering::Equal => 0,
    };
    let excluded = |x: &Rational| !(sign(&d, x) == a && sign(&k, x) == b);
    let (lo, hi) = if end < 0 { (Rational::from(-1), Rational::new()) } else { (Rational::new(), Rational::from(1)) };
    let mut stack = vec![(lo, hi, 0u32)];
    while let Some((x, y, depth)) = stack.pop() {
        let roots = sturm.count_open(&x, &y);
        let mid = Rational::from(&x + &y) / 2u32;
        let ok = match roots {
            0 => Some(excluded(&mid)),
            1 if p.sign_at(&x) != Ordering::Equal && p.sign_at(&y) != Ordering::Equal => Some(excluded(&x) && excluded(&y)),
            _ => None,
        };
        match ok {
            Some(true) => {}
            Some(false) => return false,
            None if depth >= 4 * MAX_SEGMENT_DEPTH => return false,
            None => {
                stack.push((x, mid.clone(), depth + 1));
                stack.push((mid, y, depth + 1));
            }
        }
    }
    true
}

/// Sub-cells per axis, at most, of a cell that meets the unit circle (`blocked_cells`).
const BOUNDARY_DEPTH: u32 = 5;

/// The cells no path of the open disk inside a basic region of signs (a, b) of (D_s, K_s) can
/// enter: wholly outside the open disk, or with D_s of sign -a or K_s of sign -b certified on the
/// whole cell. A cell that meets the circle is also blocked when every part of it inside the
/// disk is (quadtree of at most 2^BOUNDARY_DEPTH sub-cells per axis, parts wholly outside
/// dropped): the part of the cell outside the disk, where the signs may differ, carries no path.
pub fn blocked_cells(grid: &ChartGrid, signs: &[(Option<i8>, Option<i8>)], inside: &[bool], dc: &CompiledWithGradient<F64I>, kc: &CompiledWithGradient<F64I>, a: i8, b: i8) -> Vec<bool> {
    use rayon::prelude::*;
    let n = grid.n;
    let opposite = |sd: Option<i8>, sk: Option<i8>| sd == Some(-a) || sk == Some(-b);
    // a sub-box [s0, s1] x [t0, t1]: wholly outside, or blocked by its signs, or all its quarters
    fn sub_blocked(dc: &CompiledWithGradient<F64I>, kc: &CompiledWithGradient<F64I>, bx: [f64; 4], depth: u32, opposite: &dyn Fn(Option<i8>, Option<i8>) -> bool) -> bool {
        let near = |lo: f64, hi: f64| if lo <= 0.0 && hi >= 0.0 { 0.0 } else { lo.abs().min(hi.abs()) };
        // dyadic edges of at most 16 bits: squares and their sum are exact in f64
        if near(bx[0], bx[1]).powi(2) + near(bx[2], bx[3]).powi(2) >= 1.0 {
            return true;
        }
        let ib = [F64I::new(bx[0], bx[1]), F64I::new(bx[2], bx[3])];
        if opposite(sign_of(dc.eval_best(&ib)), sign_of(kc.eval_best(&ib))) {
            return true;
        }
        if depth == 0 {
            return false;
        }
        let (sm, tm) = (0.5 * (bx[0] + bx[1]), 0.5 * (bx[2] + bx[3]));
        [[bx[0], sm, bx[2], tm], [sm, bx[1], bx[2], tm], [bx[0], sm, tm, bx[3]], [sm, bx[1], tm, bx[3]]].into_iter().all(|q| sub_blocked(dc, kc, q, depth - 1, opposite))
    }
    (0..n * n)
        .into_par_iter()
        .map(|c| {
            let (j, k) = (c / n, c % n);
            if grid.outside(j, k) || opposite(signs[c].0, signs[c].1) {
                return true;
            }
            if inside[c] {
                return false;
            }
            sub_blocked(dc, kc, [grid.edge(j), grid.edge(j + 1), grid.edge(k), grid.edge(k + 1)], BOUNDARY_DEPTH, &opposite)
        })
        .collect()
}

/// `p` (two variables) has sign `sign` on the whole segment a -> b: its exact restriction, by
/// interval bisection of [0, 1].
pub fn segment_has_sign(p: &MPoly, a: &[Rational; 2], b: &[Rational; 2], sign: i8) -> bool {
    let line = p.along_segment(a, b);
    let c = CompiledWithGradient::<F64I>::new(&line, &());
    let mut stack = vec![(0.0f64, 1.0f64, 0u32)];
    while let Some((lo, hi, depth)) = stack.pop() {
        if sign_of(c.eval_best(&[F64I::new(lo, hi)])) == Some(sign) {
            continue;
        }
        if depth >= MAX_SEGMENT_DEPTH {
            return false;
        }
        let mid = 0.5 * (lo + hi);
        stack.push((lo, mid, depth + 1));
        stack.push((mid, hi, depth + 1));
    }
    true
}

/// The sample pose's squared lengths, enclosed (u2, u3 = b +- sqrt3 c).
fn sample_lengths(f: &[MPoly; 3], x: &[Rational]) -> Option<[F64I; 3]> {
    let (a, b, c) = (f[0].eval(x), f[1].eval(x), f[2].eval(x));
    let s3 = F64I::point(3.0).sqrt()?;
    let (ai, bi, ci) = (F64I::from_rational(&a), F64I::from_rational(&b), F64I::from_rational(&c));
    Some([ai, bi.add(s3.mul(ci)), bi.sub(s3.mul(ci))])
}

fn read_rational(s: &str, what: &str) -> Result<Rational, VerifyError> {
    let r = super::input::parse_rational(s, what)?;
    if r.numer().significant_bits() + r.denom().significant_bits() > 512 {
        return Err(mal(format!("{what}: a number of more than 512 bits")));
    }
    Ok(r)
}

/// Checks a workspace slice certificate; Ok carries a one-line summary.
pub fn verify(v: &Value) -> Result<String, VerifyError> {
    if v.get("schema").and_then(|s| s.as_str()) != Some(WORKSPACE_SLICE_SCHEMA) {
        return Err(mal(format!("schema is not {WORKSPACE_SLICE_SCHEMA:?}")));
    }
    let c: WorkspaceSliceCertificate = super::input::typed(v, "workspace slice certificate")?;
    let design = super::input::read_design(v)?;
    let om = super::input::read_om(v, "om")?;
    let z = read_rational(&c.z, "z")?;
    let n = c.grid;
    if !(8..=MAX_GRID).contains(&n) || !n.is_power_of_two() {
        return Err(mal(format!("grid: {n} is not a power of two from 8 to {MAX_GRID}")));
    }
    if c.regions.len() > MAX_REGIONS || c.joins.len() > MAX_REGIONS {
        return Err(mal(format!("more than {MAX_REGIONS} regions or joins")));
    }
    let ds = super::input::parse_poly_bounded(&c.singular, &["s", "t"], "singular")?;
    let ks = super::input::parse_poly_bounded(&c.characteristic, &["s", "t"], "characteristic")?;
    // 1, 2: the polynomials
    let dv = super::slice::verified_dv(v, om, &design)?;
    let sys = dkp_system(&design, om);
    let singular_nodes = check_singular(&sys.jac_det, om, &z, &ds)?;
    let characteristic_nodes = check_characteristic(&dv, &sys.f, om, &z, &ds, &ks)?;
    // 3: cell signs
    let grid = ChartGrid { n };
    let signs = cell_signs(&grid, &ds, &ks);
    let inside: Vec<bool> = (0..n * n).map(|cl| grid.inside(cl / n, cl % n)).collect();
    let disk_cells = inside.iter().filter(|&&b| b).count();
    let certified_cells = (0..n * n).filter(|&cl| inside[cl] && signs[cl].0.is_some() && signs[cl].1.is_some()).count();
    // 4: regions
    let mut owner = vec![usize::MAX; n * n];
    let dvc = CompiledWithGradient::<F64I>::new(&dv, &());
    let mut region_cells = 0usize;
    for (i, r) in c.regions.iter().enumerate() {
        let what = format!("region {i}");
        if r.id != i {
            return Err(mal(format!("{what}: id {} (ids are 0, 1, ...)", r.id)));
        }
        let [j, k] = r.sample_cell;
        if j >= n || k >= n {
            return Err(mal(format!("{what}: sample cell outside the grid")));
        }
        let start = j * n + k;
        let want = (Some(r.det_a_sign), Some(r.characteristic_sign));
        if r.det_a_sign.abs() != 1 || r.characteristic_sign.abs() != 1 || !inside[start] || signs[start] != want {
            return Err(inv(format!("{what}: the sample cell is not inside the disk with the claimed certified signs")));
        }
        if owner[start] != usize::MAX {
            return Err(inv(format!("{what}: its sample cell lies in region {}", owner[start])));
        }
        let cells = grid.flood(start, |m| inside[m] && signs[m] == want);
        if cells.len() != r.cells {
            return Err(inv(format!("{what}: {} cells, not the claimed {}", cells.len(), r.cells)));
        }
        for &m in &cells {
            owner[m] = i;
        }
        region_cells += cells.len();
        // 5: the count
        let x = chart_pose(om, &z, &grid.centre(j), &grid.centre(k));
        let u = sample_lengths(&sys.f, &x).ok_or_else(|| inv(format!("{what}: sqrt3 not enclosed")))?;
        let rho: Vec<Rational> = r.rho.iter().map(|s| read_rational(s, "rho")).collect::<Result<_, _>>()?;
        if rho.iter().any(|x| *x <= 0) {
            return Err(inv(format!("{what}: rho must be positive")));
        }
        let span: Vec<F64I> = (0..3).map(|i| u[i].hull(F64I::from_rational(&Rational::from(&rho[i] * &rho[i])))).collect();
        if sign_of(dvc.eval_best(&span)) != Some(r.characteristic_sign) {
            return Err(inv(format!("{what}: the DV's sign is not proven on the box between the sample pose's squared lengths and rho^2")));
        }
        let joint = [rho[0].clone(), rho[1].clone(), rho[2].clone()];
        super::slice::check_dkp_at(&r.certificate, &joint, om, &design, r.poses).map_err(|e| inv(format!("{what}: {e}")))?;
    }
    // 6: distinct basic regions
    let keys: Vec<RegionKey> = c.regions.iter().map(|r| RegionKey { sample_cell: r.sample_cell, det_a_sign: r.det_a_sign, characteristic_sign: r.characteristic_sign, poses: r.poses }).collect();
    let sep = separation(&grid, &ds, &ks, &signs, &inside, &keys);
    // 7: joins
    let mut parent: Vec<usize> = (0..c.regions.len()).collect();
    fn root(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    for (k, jn) in c.joins.iter().enumerate() {
        let what = format!("join {k}");
        let [ra, rb] = jn.regions;
        let (Some(a), Some(b)) = (c.regions.get(ra), c.regions.get(rb)) else {
            return Err(mal(format!("{what}: no such region")));
        };
        if a.det_a_sign != b.det_a_sign {
            return Err(inv(format!("{what}: regions of opposite det A signs are never in one aspect")));
        }
        if !(2..=MAX_JOIN_POINTS).contains(&jn.points.len()) {
            return Err(mal(format!("{what}: from 2 to {MAX_JOIN_POINTS} points")));
        }
        let pts: Vec<[Rational; 2]> = jn.points.iter().map(|p| Ok([read_rational(&p[0], "join point")?, read_rational(&p[1], "join point")?])).collect::<Result<_, VerifyError>>()?;
        let centre = |r: &crate::cert::workspace_slice::SliceRegionProof| [grid.centre(r.sample_cell[0]), grid.centre(r.sample_cell[1])];
        if pts[0] != centre(a) || pts[pts.len() - 1] != centre(b) {
            return Err(inv(format!("{what}: does not run from sample to sample")));
        }
        if pts.iter().any(|p| Rational::from(&p[0] * &p[0]) + Rational::from(&p[1] * &p[1]) >= 1) {
            return Err(inv(format!("{what}: a point outside the open disk (the chart)")));
        }
        for w in pts.windows(2) {
            if !segment_has_sign(&ds, &w[0], &w[1], a.det_a_sign) {
                return Err(inv(format!("{what}: det A's sign is not proven along the segment from ({}, {}) to ({}, {})", w[0][0], w[0][1], w[1][0], w[1][1])));
            }
        }
        let (x, y) = (root(&mut parent, ra), root(&mut parent, rb));
        parent[x.max(y)] = x.min(y);
    }
    let mut groups: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    for i in 0..c.regions.len() {
        let r = root(&mut parent, i);
        groups.entry(r).or_default().push(i);
    }
    let aspect_groups: Vec<Vec<usize>> = groups.into_values().collect();
    let claim = &c.claim;
    let found = (disk_cells, certified_cells, region_cells, sep.basic_regions_at_least, &aspect_groups, &sep.stars);
    if (claim.disk_cells, claim.certified_cells, claim.region_cells, claim.basic_regions_at_least, &claim.aspect_groups, &claim.separating_stars) != found {
        return Err(inv(format!(
            "claim: the checks give disk_cells {disk_cells}, certified_cells {certified_cells}, region_cells {region_cells}, basic_regions_at_least {}, aspect_groups {aspect_groups:?}, separating_stars {:?}, not what is claimed",
            sep.basic_regions_at_least, sep.stars
        )));
    }
    let describe: Vec<String> = aspect_groups
        .iter()
        .map(|g| {
            let mut counts: Vec<usize> = g.iter().map(|&i| c.regions[i].poses).collect();
            counts.sort_unstable_by(|a, b| b.cmp(a));
            let sign = if c.regions[g[0]].det_a_sign > 0 { ">" } else { "<" };
            format!("det A {sign} 0: {counts:?}")
        })
        .collect();
    Ok(format!(
        "OM{} slice z = {} (g = {}, h = {}): {} certified regions ({region_cells} of {disk_cells} cells of a {n}x{n} grid of the chart; {certified_cells} cells with certified signs) lying in at least {} distinct basic regions ({} star(s) of three rays that regions of one class of signs cannot cross), with their DKP counts; aspects joined: {}; D_s and K_s (degree {}) proven by exact identities at {singular_nodes} and {characteristic_nodes} nodes",
        om.number(),
        z,
        design.g,
        design.h,
        c.regions.len(),
        sep.basic_regions_at_least,
        sep.stars.len(),
        describe.join("; "),
        ks.degree().unwrap_or(0)
    ))
}
