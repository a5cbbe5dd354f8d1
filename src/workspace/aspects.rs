//! Aspects: the connected components of the non-singular part (det A != 0) of an operation mode,
//! in the paper's projection (z, q2, q3) with the chart fixed (q4 > 0 in OM1, q1 > 0 in OM2).
//!
//! Domain: the open chart cylinder C = [-Z, Z] x {q2^2 + q3^2 < 1}. Z = rho_max + h covers every
//! pose whose legs are at most rho_max long (|z| <= min rho_i + h, see `robot::z_abs_bound`); the
//! joint limits are otherwise *not* imposed: the components are those of C minus {D = 0}.
//!
//! The chart boundary q2^2 + q3^2 = 1 (chart coordinate 0) is excluded, as in the paper. It is not
//! a singularity: there the representative flips (q -> -q) and, D being odd in q, so does the
//! sign of D. On the pose manifold itself the det A sign is therefore not globally defined, and
//! regions of opposite chart sign may meet across the chart boundary.
//!
//! Method (a certified cover, roadmap style):
//! - the box [-Z, Z] x [-1, 1]^2 is cut into a uniform grid of cells; cells that miss the closed
//!   disk are dropped; on each remaining cell D is enclosed over the lifted cell (natural form
//!   intersected with the centred form, outward-rounded f64 intervals, w = sqrt(1 - q2^2 - q3^2)
//!   enclosed outward) and the cell is *certified* when the enclosure excludes 0;
//! - certified cells of one sign that share a face whose (q2, q3) rectangle meets the open disk
//!   are joined (union-find): each cell's part in the disk is convex, and the common face part in
//!   the open disk lies in both, so every class is a connected subset of one sign region.
//! Proven: (a) both signs occur (a certified cell of each sign), so there are at least two
//! aspects (a path in the chart between opposite signs meets D = 0 by continuity); (b) the
//! certified cells of each sign form `components[sign]` connected sets. Not proven: that no
//! further (small) component hides in the undecided cells, and that two classes of one sign are
//! not joined through undecided cells; the undecided volume is reported. For OM1 a stronger lower
//! bound (4) comes from the wall certificate of [`super::separation`].

use super::segment::DetA;
use crate::interval::F64I;
use crate::robot::DkpSystem;

/// Grid of the cover: `nz x nq x nq` coarse cells, each refined adaptively up to `depth`
/// bisections per axis; connectivity is computed on the finest grid.
#[derive(Clone, Copy, Debug)]
pub struct AspectGrid {
    pub z_max: f64,
    pub nz: usize,
    pub nq: usize,
    pub depth: u32,
}

impl Default for AspectGrid {
    fn default() -> Self {
        AspectGrid { z_max: 7.0, nz: 56, nq: 16, depth: 3 }
    }
}

/// One certified connected class of cells.
#[derive(Clone, Debug, serde::Serialize)]
pub struct AspectClass {
    pub id: usize,
    pub det_a_sign: i8,
    /// Number of finest-grid cells.
    pub cells: usize,
    /// Centre of one of its cells inside the disk (projection coordinates), a sample pose.
    pub sample: [f64; 3],
    pub z_range: [f64; 2],
}

/// The result of the cover (counts in finest-grid cells).
#[derive(Clone, Debug, serde::Serialize)]
pub struct AspectCover {
    pub classes: Vec<AspectClass>,
    pub cells_total: usize,
    pub cells_certified: usize,
    pub cells_undecided: usize,
    /// Fraction of the chart cells left undecided.
    pub undecided_fraction: f64,
    /// Classes per sign: [sign -1, sign +1].
    pub components: [usize; 2],
    /// Interval evaluations of D made.
    pub evaluations: usize,
    /// Class id per finest cell (u32::MAX: not certified or outside the chart), and the grid.
    #[serde(skip)]
    pub cell_class: Vec<u32>,
    #[serde(skip)]
    pub grid: AspectGrid,
}

impl AspectCover {
    /// The certified class whose cells hold the projection point `p` (None when the point lies
    /// in an undecided cell, on a cell face, or outside the domain).
    pub fn locate(&self, p: &[f64; 3]) -> Option<usize> {
        let f = 1usize << self.grid.depth;
        let (nz, nq) = (self.grid.nz.max(1) * f, self.grid.nq.max(2) * f);
        let fz = (p[0] + self.grid.z_max) / (2.0 * self.grid.z_max) * nz as f64;
        let f2 = (p[1] + 1.0) / 2.0 * nq as f64;
        let f3 = (p[2] + 1.0) / 2.0 * nq as f64;
        let inside = |x: f64, n: usize| x > 0.0 && x < n as f64 && x.fract() != 0.0;
        if !(inside(fz, nz) && inside(f2, nq) && inside(f3, nq)) {
            return None;
        }
        let c = self.cell_class[((fz as usize) * nq + f2 as usize) * nq + f3 as usize];
        (c != u32::MAX).then_some(c as usize)
    }
}

fn find(p: &mut [usize], mut x: usize) -> usize {
    while p[x] != x {
        p[x] = p[p[x]];
        x = p[x];
    }
    x
}

/// min of q2^2 + q3^2 over a rectangle.
fn min_norm2(j0: f64, j1: f64, k0: f64, k1: f64) -> f64 {
    let m = |a: f64, b: f64| if a <= 0.0 && b >= 0.0 { 0.0 } else { a.abs().min(b.abs()) };
    m(j0, j1).powi(2) + m(k0, k1).powi(2)
}

/// Certified cover of the chart cylinder and the connected classes of its certified cells.
pub fn aspect_cover(sys: &DkpSystem, g: &AspectGrid) -> AspectCover {
    let det = DetA::new(sys);
    let f = 1usize << g.depth;
    let (nz, nq) = (g.nz.max(1) * f, g.nq.max(2) * f);
    // Fine-grid coordinates: exact dyadic steps when z_max is, else f64 (the cover is over the
    // cells as computed, which is what is certified).
    let zc = |i: usize| -g.z_max + 2.0 * g.z_max * i as f64 / nz as f64;
    let qc = |j: usize| -1.0 + 2.0 * j as f64 / nq as f64;
    let idx = |i: usize, j: usize, k: usize| (i * nq + j) * nq + k;
    // sign per fine cell: 0 = outside the chart, 2 = undecided, +-1 certified.
    let mut sign = vec![0i8; nz * nq * nq];
    let mut evaluations = 0usize;
    // Adaptive refinement of each coarse cell: a stack of fine-index ranges.
    let mut stack: Vec<(usize, usize, usize, usize)> = Vec::new(); // (i0, j0, k0, size)
    for i in 0..g.nz.max(1) {
        for j in 0..g.nq.max(2) {
            for k in 0..g.nq.max(2) {
                stack.push((i * f, j * f, k * f, f));
            }
        }
    }
    while let Some((i0, j0, k0, sz)) = stack.pop() {
        let (j1, k1) = (j0 + sz, k0 + sz);
        if min_norm2(qc(j0), qc(j1), qc(k0), qc(k1)) >= 1.0 - 1e-12 {
            continue;
        }
        let bx = [F64I::new(zc(i0), zc(i0 + sz)), F64I::new(qc(j0), qc(j1)), F64I::new(qc(k0), qc(k1))];
        evaluations += 1;
        let s = match det.sign_on_proj_box(&bx) {
            Some(s) => s,
            None if sz > 1 => {
                let h = sz / 2;
                for (a, b, c) in [(0, 0, 0), (0, 0, 1), (0, 1, 0), (0, 1, 1), (1, 0, 0), (1, 0, 1), (1, 1, 0), (1, 1, 1)] {
                    stack.push((i0 + a * h, j0 + b * h, k0 + c * h, h));
                }
                continue;
            }
            None => 2,
        };
        for i in i0..i0 + sz {
            for j in j0..j1 {
                for k in k0..k1 {
                    if min_norm2(qc(j), qc(j + 1), qc(k), qc(k + 1)) < 1.0 - 1e-12 {
                        sign[idx(i, j, k)] = s;
                    }
                }
            }
        }
    }
    let total = sign.iter().filter(|&&s| s != 0).count();
    let cert = sign.iter().filter(|&&s| s == 1 || s == -1).count();
    let mut parent: Vec<usize> = (0..sign.len()).collect();
    for i in 0..nz {
        for j in 0..nq {
            for k in 0..nq {
                let s = sign[idx(i, j, k)];
                if s != 1 && s != -1 {
                    continue;
                }
                // Face neighbours in +z, +q2, +q3; the common face's (q2, q3) rectangle must meet
                // the open disk.
                let nbrs = [
                    (i + 1 < nz).then(|| (idx(i + 1, j, k), min_norm2(qc(j), qc(j + 1), qc(k), qc(k + 1)))),
                    (j + 1 < nq).then(|| (idx(i, j + 1, k), min_norm2(qc(j + 1), qc(j + 1), qc(k), qc(k + 1)))),
                    (k + 1 < nq).then(|| (idx(i, j, k + 1), min_norm2(qc(j), qc(j + 1), qc(k + 1), qc(k + 1)))),
                ];
                for (n, m2) in nbrs.into_iter().flatten() {
                    if sign[n] == s && m2 < 1.0 - 1e-12 {
                        let (a, b) = (find(&mut parent, idx(i, j, k)), find(&mut parent, n));
                        if a != b {
                            parent[a] = b;
                        }
                    }
                }
            }
        }
    }
    let mut classes: Vec<AspectClass> = Vec::new();
    let mut root_of: std::collections::HashMap<usize, usize> = Default::default();
    for i in 0..nz {
        for j in 0..nq {
            for k in 0..nq {
                let c = idx(i, j, k);
                let s = sign[c];
                if s != 1 && s != -1 {
                    continue;
                }
                let r = find(&mut parent, c);
                let mut centre = [0.5 * (zc(i) + zc(i + 1)), 0.5 * (qc(j) + qc(j + 1)), 0.5 * (qc(k) + qc(k + 1))];
                if centre[1].powi(2) + centre[2].powi(2) >= 0.999 {
                    // The cell's point nearest the axis: in the cell, and in the open disk.
                    let near = |a: f64, b: f64| if a <= 0.0 && b >= 0.0 { 0.0 } else if a > 0.0 { a } else { b };
                    centre[1] = near(qc(j), qc(j + 1));
                    centre[2] = near(qc(k), qc(k + 1));
                }
                let id = *root_of.entry(r).or_insert_with(|| {
                    classes.push(AspectClass { id: classes.len(), det_a_sign: s, cells: 0, sample: [f64::NAN; 3], z_range: [zc(i), zc(i + 1)] });
                    classes.len() - 1
                });
                let cl = &mut classes[id];
                cl.cells += 1;
                cl.z_range[0] = cl.z_range[0].min(zc(i));
                cl.z_range[1] = cl.z_range[1].max(zc(i + 1));
                // Sample: a cell centre inside the disk, nearest to |z| = 3 and then to the axis.
                let n2 = centre[1].powi(2) + centre[2].powi(2);
                if n2 < 1.0 {
                    let key = |p: &[f64; 3]| ((p[0].abs() - 3.0).abs(), p[1].powi(2) + p[2].powi(2));
                    if cl.sample[0].is_nan() || key(&centre) < key(&cl.sample) {
                        cl.sample = centre;
                    }
                }
            }
        }
    }
    let mut order: Vec<usize> = (0..classes.len()).collect();
    order.sort_by(|&a, &b| classes[b].cells.cmp(&classes[a].cells).then(a.cmp(&b)));
    let mut new_id = vec![0u32; classes.len()];
    for (n, &o) in order.iter().enumerate() {
        new_id[o] = n as u32;
    }
    let mut cell_class = vec![u32::MAX; sign.len()];
    for c in 0..sign.len() {
        if sign[c] == 1 || sign[c] == -1 {
            let r = find(&mut parent, c);
            cell_class[c] = new_id[root_of[&r]];
        }
    }
    let mut classes: Vec<AspectClass> = order.iter().map(|&o| classes[o].clone()).collect();
    for (n, c) in classes.iter_mut().enumerate() {
        c.id = n;
    }
    let components = [classes.iter().filter(|c| c.det_a_sign < 0).count(), classes.iter().filter(|c| c.det_a_sign > 0).count()];
    AspectCover {
        cells_total: total,
        cells_certified: cert,
        cells_undecided: total - cert,
        undecided_fraction: (total - cert) as f64 / total.max(1) as f64,
        classes,
        components,
        evaluations,
        cell_class,
        grid: *g,
    }
}

/// Joins certified classes of one sign by certified paths between their samples (roadmap detours,
/// every segment certified by `segment::certify_segment`): a certified path of constant sign from
/// a point of class A to a point of class B puts both in one aspect. Tries the `max_classes`
/// largest classes of each sign; returns the groups (class ids) after joining and the joined pairs.
pub fn join_classes_by_paths(sys: &DkpSystem, cover: &AspectCover, max_classes: usize) -> (Vec<Vec<usize>>, Vec<(usize, usize)>) {
    use super::roadmap::{find_detour, RoadmapParams};
    use super::segment::{certify_segment, in_open_disk, SegmentLimits, SegmentOutcome};
    let det = DetA::new(sys);
    let lim = SegmentLimits::default();
    let n = cover.classes.len();
    let mut parent: Vec<usize> = (0..n).collect();
    let mut joined = Vec::new();
    for sign in [-1i8, 1] {
        let ids: Vec<usize> = cover.classes.iter().filter(|c| c.det_a_sign == sign).map(|c| c.id).take(max_classes).collect();
        for a in 0..ids.len() {
            for b in a + 1..ids.len() {
                let (ra, rb) = (find(&mut parent, ids[a]), find(&mut parent, ids[b]));
                if ra == rb {
                    continue;
                }
                let (pa, pb) = (cover.classes[ids[a]].sample, cover.classes[ids[b]].sample);
                if !(in_open_disk(&pa) && in_open_disk(&pb)) {
                    continue;
                }
                let direct = matches!(certify_segment(&det, &pa, &pb, &lim), SegmentOutcome::Certified(_));
                let ok = direct || {
                    let rp = RoadmapParams { nz: 15, nq: 33, radius: 0.97, z_margin: 0.5, z_range: None };
                    find_detour(&det, &pa, &pb, sign, &rp, &lim).is_some()
                };
                if ok {
                    parent[ra] = rb;
                    joined.push((ids[a], ids[b]));
                }
            }
        }
    }
    let mut groups: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    for c in 0..n {
        let r = find(&mut parent, c);
        groups.entry(r).or_default().push(c);
    }
    let mut g: Vec<Vec<usize>> = groups.into_values().collect();
    g.sort();
    (g, joined)
}
