//! Producer of `rps3/aspects/1` certificates: adaptive subdivision trees of the three sub-charts
//! (slab |z| <= 8, tails z = +-1/tau) whose leaves pass the checks of `verify::aspects` (sign,
//! monotone with enlargement, critical-free, apex blow-up). The number of classes of joined
//! pieces is an upper bound on the number of components of {det A != 0}; the checker recomputes
//! everything from the trees alone. [`cube_certificate`] builds the cube-chart certificates of
//! schema `rps3/aspects/2` (the paper's chart; OM2: at most 4, `certs/aspects_om2_chart.json`).

use crate::robot::{Design, Om};
use crate::verify::aspects::{chart_root, check_cover, check_leaf, split_axes, ChartPolys, CoverReport, LeafKind, Tree, SCHEMA};
use serde_json::Value;

/// Search limits of the producer.
#[derive(Clone, Copy, Debug)]
pub struct CoverParams {
    /// Deepest subdivision level.
    pub max_depth: usize,
    /// C (critical-free) leaves only from this level on (they carry no pieces, so they are used
    /// only where nothing else works, near the singular points of {D = 0}).
    pub c_min_depth: usize,
    /// Apex leaves from this level on.
    pub a_min_depth: usize,
    /// Give up after this many leaves in one tree.
    pub leaf_budget: usize,
    /// The paper's chart (open hemisphere) instead of the pose space.
    pub chart_space: bool,
}

impl Default for CoverParams {
    fn default() -> Self {
        CoverParams { max_depth: 22, c_min_depth: 10, a_min_depth: 8, leaf_budget: 3_000_000, chart_space: false }
    }
}

/// A built tree: its code and the boxes no check could decide (a certificate needs none).
#[derive(Clone, Debug, Default)]
pub struct BuiltTree {
    pub code: String,
    pub leaves: usize,
    pub undecided: Vec<([f64; 3], [f64; 3])>,
}

fn classify(cp: &ChartPolys, chart: usize, lo: &[f64; 3], hi: &[f64; 3], depth: usize, p: &CoverParams) -> Option<LeafKind> {
    let ok = |k: LeafKind| check_leaf(cp, chart, lo, hi, k, p.chart_space).is_ok();
    for k in [LeafKind::Outside, LeafKind::Sign(1), LeafKind::Sign(-1)] {
        if ok(k) {
            return Some(k);
        }
    }
    // Monotone: axes by the size of the partial derivative at the centre (scaled by the width).
    let c = &cp.charts[chart];
    let mid: [crate::interval::F64I; 3] = std::array::from_fn(|k| crate::interval::F64I::point(0.5 * (lo[k] + hi[k])));
    let mut axes: Vec<(f64, usize)> = (0..3).map(|k| (c.d1[k].eval(&mid).mag() * (hi[k] - lo[k]), k)).collect();
    axes.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap_or(std::cmp::Ordering::Equal));
    for &(_, axis) in axes.iter().take(2) {
        for enlarge in 0..=2 {
            let k = LeafKind::Monotone { axis, enlarge };
            if ok(k) {
                return Some(k);
            }
        }
    }
    let has_origin = (0..3).all(|k| lo[k] <= 0.0 && hi[k] >= 0.0);
    if chart == 0 && has_origin && depth >= p.a_min_depth && ok(LeafKind::Apex) {
        return Some(LeafKind::Apex);
    }
    if chart == 0 && !has_origin && depth >= p.c_min_depth && ok(LeafKind::CriticalFree) {
        return Some(LeafKind::CriticalFree);
    }
    None
}

fn split_code(lo: &[f64; 3], hi: &[f64; 3]) -> u8 {
    let (w0, w1) = (hi[0] - lo[0], hi[1] - lo[1]);
    if w0 > 1.5 * w1 {
        b'Z'
    } else if w1 > 1.5 * w0 {
        b'Q'
    } else {
        b'S'
    }
}

fn build_rec(cp: &ChartPolys, chart: usize, lo: [f64; 3], hi: [f64; 3], depth: usize, p: &CoverParams, out: &mut BuiltTree) {
    if out.leaves > p.leaf_budget {
        out.code.push('U');
        out.undecided.push((lo, hi));
        return;
    }
    if let Some(k) = classify(cp, chart, &lo, &hi, depth, p) {
        out.code.push_str(&k.code());
        out.leaves += 1;
        return;
    }
    if depth >= p.max_depth {
        out.code.push('U');
        out.leaves += 1;
        out.undecided.push((lo, hi));
        return;
    }
    let code = split_code(&lo, &hi);
    out.code.push(code as char);
    let axes = split_axes(code).unwrap_or(&[0, 1, 2]);
    for ch in 0..(1usize << axes.len()) {
        let (mut cl, mut chh) = (lo, hi);
        for (bit, &k) in axes.iter().enumerate() {
            let mid = 0.5 * (lo[k] + hi[k]);
            if ch >> bit & 1 == 0 {
                chh[k] = mid;
            } else {
                cl[k] = mid;
            }
        }
        build_rec(cp, chart, cl, chh, depth + 1, p, out);
    }
}

/// Builds the tree of one sub-chart (0 slab, 1 tail +, 2 tail -).
pub fn build_tree(cp: &ChartPolys, chart: usize, p: &CoverParams) -> BuiltTree {
    let (lo, hi) = chart_root(chart);
    let mut out = BuiltTree::default();
    build_rec(cp, chart, lo, hi, 0, p, &mut out);
    out
}

/// The result of a cover attempt.
pub struct AspectCertificate {
    /// The certificate (None when a box stayed undecided).
    pub certificate: Option<Value>,
    pub report: Option<CoverReport>,
    pub undecided: Vec<(usize, [f64; 3], [f64; 3])>,
    pub leaves: [usize; 3],
}

/// Builds the three trees and, if every leaf was decided, the certificate with its class count
/// (computed by the checker's own `check_cover`).
pub fn aspect_certificate(design: &Design, g: &str, h: &str, om: Om, p: &CoverParams) -> Result<AspectCertificate, String> {
    let cp = ChartPolys::new(design, om)?;
    let built: Vec<BuiltTree> = (0..3).map(|ch| build_tree(&cp, ch, p)).collect();
    let undecided: Vec<(usize, [f64; 3], [f64; 3])> =
        built.iter().enumerate().flat_map(|(ch, b)| b.undecided.iter().map(move |(l, u)| (ch, *l, *u))).collect();
    let leaves = [built[0].leaves, built[1].leaves, built[2].leaves];
    if !undecided.is_empty() {
        return Ok(AspectCertificate { certificate: None, report: None, undecided, leaves });
    }
    let trees: Vec<Tree> = built
        .iter()
        .enumerate()
        .map(|(ch, b)| {
            let (lo, hi) = chart_root(ch);
            Tree::parse(&b.code, lo, hi)
        })
        .collect::<Result<_, _>>()?;
    let trees: [Tree; 3] = trees.try_into().map_err(|_| "three trees".to_string())?;
    let rep = check_cover(&cp, &trees, p.chart_space)?;
    let cert = crate::cert::aspects::AspectsCertificate {
        schema: SCHEMA.into(),
        g: g.to_string(),
        h: h.to_string(),
        om: om.number(),
        space: if p.chart_space { crate::cert::aspects::Space::Chart } else { crate::cert::aspects::Space::Pose },
        coordinates: Some(crate::verify::aspects::COORDINATES1.into()),
        trees: built.iter().map(|b| b.code.clone()).collect(),
        claim: crate::cert::aspects::AspectsClaim { at_most: rep.classes.len() as u64 },
        classes: Some(rep.classes.clone()),
    };
    let cert = serde_json::to_value(&cert).map_err(|e| e.to_string())?;
    Ok(AspectCertificate { certificate: Some(cert), report: Some(rep), undecided, leaves })
}

/// OM2: D and all four partial derivatives of D vanish on the circle {q2 = 0, z = -q1 q3} of the
/// pose manifold (q1^2 + q3^2 = 1), decided exactly (substitution, then the remainder modulo
/// q1^2 + q3^2 - 1). So {D = 0} is singular along a whole curve through the apex (z, q) =
/// (0, (1, 0, 0)): two sheets of {D = 0} cross there, and the det A > 0 regions on either side
/// touch along it. This is why P5 -> P8 resists both a path and a wall (a wall would have to
/// contain the circle). `d` in the OM2 unknowns (z, q1, q2, q3).
pub fn om2_singular_circle_vanishes(d: &crate::poly::MPoly) -> bool {
    use crate::poly::MPoly;
    let v = |i: usize| MPoly::var(4, i);
    let images = [&(-&v(1)) * &v(3), v(1), MPoly::zero(4), v(3)];
    let circle = &(&(&v(1) * &v(1)) + &(&v(3) * &v(3))) - &MPoly::one(4);
    let vanishes = |p: &MPoly| p.compose(&images).rem_monic(&circle, 1).is_zero();
    vanishes(d) && (0..4).all(|k| vanishes(&d.derivative(k)))
}

// ---------------------------------------------------------------------------------------------
// Cube charts (schema rps3/aspects/2, the paper's chart space).
// ---------------------------------------------------------------------------------------------

use crate::verify::aspects::{check_cube_cover, check_cube_leaf, cube_root, CubePolys, CubeReport, SCHEMA2};

/// Search limits of the cube-chart producer.
#[derive(Clone, Copy, Debug)]
pub struct CubeParams {
    pub max_depth: usize,
    /// C leaves from this level on.
    pub c_min_depth: usize,
    /// A leaves from this level on.
    pub a_min_depth: usize,
    /// Give up after this many leaves in all.
    pub leaf_budget: usize,
    /// Largest enlargement tried for monotone leaves (<= 3).
    pub max_enlarge: u32,
    /// Refinement rounds for the leaves of small classes, and what counts as small.
    pub refine_rounds: usize,
    pub stray: usize,
}

impl Default for CubeParams {
    fn default() -> Self {
        CubeParams { max_depth: 18, c_min_depth: 6, a_min_depth: 4, leaf_budget: 4_000_000, max_enlarge: 3, refine_rounds: 0, stray: 8 }
    }
}

fn classify_cube(cp: &CubePolys, t: usize, lo: &[f64; 3], hi: &[f64; 3], depth: usize, p: &CubeParams) -> Option<LeafKind> {
    let ok = |k: LeafKind| check_cube_leaf(cp, t, lo, hi, k).is_ok();
    for k in [LeafKind::Sign(1), LeafKind::Sign(-1)] {
        if ok(k) {
            return Some(k);
        }
    }
    // Axes by the size of the partial derivative at the centre times the width.
    let c: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
    let s = cp.trees[t].shift(&c);
    let mut axes: Vec<(f64, usize)> = (0..3)
        .map(|k| {
            let mut d = [0usize; 3];
            d[k] = 1;
            (s.range(&[0.0; 3], d).mag() * (hi[k] - lo[k]), k)
        })
        .collect();
    axes.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap_or(std::cmp::Ordering::Equal));
    for &(_, axis) in axes.iter() {
        for enlarge in 0..=p.max_enlarge {
            let k = LeafKind::Monotone { axis, enlarge };
            if ok(k) {
                return Some(k);
            }
        }
    }
    // Monotone with end faces that are themselves monotone within the face (the corner lines of
    // the side tails, where T vanishes on the excluded face v = 0 only at tau = 0).
    for &(_, axis) in axes.iter() {
        for face_axis in (0..3).filter(|&j| j != axis) {
            let k = LeafKind::FaceMonotone { axis, face_axis };
            if ok(k) {
                return Some(k);
            }
        }
    }
    let has_origin = (0..3).all(|k| lo[k] <= 0.0 && hi[k] >= 0.0);
    if t == 0 && has_origin {
        if depth >= p.a_min_depth && ok(LeafKind::Apex) {
            return Some(LeafKind::Apex);
        }
        return None;
    }
    if t % 3 == 0 && depth >= p.c_min_depth && ok(LeafKind::CriticalFree) {
        return Some(LeafKind::CriticalFree);
    }
    if t % 3 == 0 && t / 3 > 0 && depth >= p.a_min_depth && ok(LeafKind::Triple) {
        return Some(LeafKind::Triple);
    }
    None
}

/// The split of a box: the axes whose (scaled) width is at least 0.7 of the largest (tails: tau
/// counted 8 times, so the root tail box is split like a unit cube).
fn cube_split(t: usize, lo: &[f64; 3], hi: &[f64; 3]) -> u8 {
    let scale = [if t % 3 == 0 { 0.25 } else { 8.0 }, 1.0, 1.0];
    let w: [f64; 3] = std::array::from_fn(|k| (hi[k] - lo[k]) * scale[k]);
    let mx = w[0].max(w[1]).max(w[2]);
    let big: [bool; 3] = std::array::from_fn(|k| w[k] >= 0.7 * mx);
    match big {
        [true, true, true] => b'S',
        [true, _, _] => b'Z',
        [false, true, true] => b'Q',
        [false, true, false] => b'U',
        _ => b'V',
    }
}

/// A built cube tree (leaves listed for the undecided report).
#[derive(Clone, Debug, Default)]
pub struct BuiltCubeTree {
    pub code: String,
    pub leaves: usize,
    pub undecided: Vec<([f64; 3], [f64; 3])>,
    /// Leaves per depth that stayed undecided at max_depth are in `undecided`; this counts the
    /// boxes examined per depth.
    pub per_depth: Vec<usize>,
}

/// Whether the box holds one of the boxes that must be split (leaves whose pieces stayed
/// unjoined in an earlier round).
fn must_split(force: &[([f64; 3], [f64; 3])], lo: &[f64; 3], hi: &[f64; 3]) -> bool {
    force.iter().any(|(l, h)| (0..3).all(|k| lo[k] <= l[k] && h[k] <= hi[k]))
}

fn build_cube_rec(cp: &CubePolys, t: usize, lo: [f64; 3], hi: [f64; 3], depth: usize, p: &CubeParams, force: &[([f64; 3], [f64; 3])], out: &mut BuiltCubeTree) {
    if out.per_depth.len() <= depth {
        out.per_depth.resize(depth + 1, 0);
    }
    out.per_depth[depth] += 1;
    if out.leaves > p.leaf_budget {
        out.code.push('U');
        out.undecided.push((lo, hi));
        return;
    }
    let forced = depth < p.max_depth && must_split(force, &lo, &hi);
    if let Some(k) = if forced { None } else { classify_cube(cp, t, &lo, &hi, depth, p) } {
        out.code.push_str(&k.code());
        out.leaves += 1;
        return;
    }
    if depth >= p.max_depth {
        out.code.push('U');
        out.leaves += 1;
        out.undecided.push((lo, hi));
        return;
    }
    let code = cube_split(t, &lo, &hi);
    out.code.push(code as char);
    let axes = crate::verify::aspects::split_axes_cube(code).unwrap_or(&[0, 1, 2]);
    for ch in 0..(1usize << axes.len()) {
        let (mut cl, mut chh) = (lo, hi);
        for (bit, &k) in axes.iter().enumerate() {
            let mid = 0.5 * (lo[k] + hi[k]);
            if ch >> bit & 1 == 0 {
                chh[k] = mid;
            } else {
                cl[k] = mid;
            }
        }
        build_cube_rec(cp, t, cl, chh, depth + 1, p, force, out);
    }
}

/// Builds cube tree t; the top levels are split in parallel (rayon) and the codes concatenated
/// in preorder.
pub fn build_cube_tree(cp: &CubePolys, t: usize, p: &CubeParams, force: &[([f64; 3], [f64; 3])]) -> BuiltCubeTree {
    use rayon::prelude::*;
    let (lo, hi) = cube_root(t);
    // Expand the first two levels sequentially into jobs.
    fn expand(t: usize, lo: [f64; 3], hi: [f64; 3], depth: usize, jobs: &mut Vec<([f64; 3], [f64; 3], usize)>, code: &mut Vec<Option<usize>>, prefix: &mut String) {
        if depth == 2 {
            code.push(Some(jobs.len()));
            jobs.push((lo, hi, depth));
            return;
        }
        let c = cube_split(t, &lo, &hi);
        prefix.push(c as char);
        code.push(None);
        let axes = crate::verify::aspects::split_axes_cube(c).unwrap_or(&[0, 1, 2]);
        for ch in 0..(1usize << axes.len()) {
            let (mut cl, mut chh) = (lo, hi);
            for (bit, &k) in axes.iter().enumerate() {
                let mid = 0.5 * (lo[k] + hi[k]);
                if ch >> bit & 1 == 0 {
                    chh[k] = mid;
                } else {
                    cl[k] = mid;
                }
            }
            expand(t, cl, chh, depth + 1, jobs, code, prefix);
        }
    }
    // Record the skeleton as a sequence of split characters and job slots.
    let mut jobs = Vec::new();
    let mut skeleton: Vec<Result<char, usize>> = Vec::new();
    {
        let mut code = Vec::new();
        let mut prefix = String::new();
        expand(t, lo, hi, 0, &mut jobs, &mut code, &mut prefix);
        let mut chars = prefix.chars();
        for c in code {
            match c {
                None => skeleton.push(Ok(chars.next().unwrap_or('S'))),
                Some(j) => skeleton.push(Err(j)),
            }
        }
    }
    let parts: Vec<BuiltCubeTree> = jobs
        .par_iter()
        .map(|&(l, h, d)| {
            let mut out = BuiltCubeTree::default();
            build_cube_rec(cp, t, l, h, d, p, force, &mut out);
            out
        })
        .collect();
    let mut out = BuiltCubeTree::default();
    for s in skeleton {
        match s {
            Ok(c) => out.code.push(c),
            Err(j) => {
                let part = &parts[j];
                out.code.push_str(&part.code);
                out.leaves += part.leaves;
                out.undecided.extend(part.undecided.iter().cloned());
                if out.per_depth.len() < part.per_depth.len() {
                    out.per_depth.resize(part.per_depth.len(), 0);
                }
                for (d, n) in part.per_depth.iter().enumerate() {
                    out.per_depth[d] += n;
                }
            }
        }
    }
    out
}

/// The result of a cube-chart cover attempt.
pub struct CubeCertificate {
    pub certificate: Option<Value>,
    pub report: Option<CubeReport>,
    /// (tree, lo, hi) of the boxes no check decided.
    pub undecided: Vec<(usize, [f64; 3], [f64; 3])>,
    pub leaves: usize,
    /// Boxes examined per depth (all trees).
    pub per_depth: Vec<usize>,
}

/// Builds the 15 cube trees and, if every leaf was decided, the certificate (classes computed by
/// the checker's own `check_cube_cover`).
///
/// Refinement: after a complete cover, the leaves of small classes (at most `p.stray` pieces)
/// are split one level further and the cover rebuilt, up to `p.refine_rounds` times, keeping the
/// cover with the fewest classes (their pieces were unjoined, often monotone leaves whose
/// surface barely meets the box, which become P/N leaves when split).
pub fn cube_certificate(design: &Design, g: &str, h: &str, om: Om, p: &CubeParams) -> Result<CubeCertificate, String> {
    let cp = CubePolys::new(design, om)?;
    let mut force: Vec<Vec<([f64; 3], [f64; 3])>> = vec![Vec::new(); crate::verify::aspects::CUBE_TREES];
    // Refinement continues from the latest cover even when a round has more classes (splitting
    // the C leaves around a large stray class first creates small ones); the best is returned.
    let classes = |c: &CubeCertificate| c.report.as_ref().map_or(usize::MAX, |r| r.classes.len());
    let mut cur = cube_round(&cp, g, h, om, p, &force)?;
    let mut best: Option<CubeCertificate> = None;
    for _ in 0..p.refine_rounds {
        let Some(rep) = &cur.report else { break };
        let trees = best_trees(&cur)?;
        let mut added = 0;
        // Every leaf with a piece in a small class: its C neighbours (where its faces and
        // enlarged faces lead) are split, and the leaf itself when its class is tiny (its pieces
        // were unjoined, often monotone leaves whose surface barely meets the box, which become
        // P/N leaves when split). A C leaf carries no piece, so a class walled in by C leaves
        // stays alone however large it is.
        let small: Vec<bool> = rep.classes.iter().map(|c| c.pieces <= p.stray).collect();
        for t in 0..trees.len() {
            for (i, &(l, hh, kind)) in trees[t].leaves.iter().enumerate() {
                let cls: Vec<usize> = rep.leaf_class[t][i].iter().flatten().copied().collect();
                if !cls.iter().any(|&c| small[c]) {
                    continue;
                }
                if cls.iter().any(|&c| rep.classes[c].pieces <= 8) && !force[t].contains(&(l, hh)) {
                    force[t].push((l, hh));
                    added += 1;
                }
                let (el, eh) = match kind {
                    LeafKind::Monotone { axis, enlarge } => crate::verify::aspects::cube_enlarged(t, &l, &hh, axis, enlarge),
                    _ => (l, hh),
                };
                for k in 0..3 {
                    for (x, bl, bh) in [(el[k], el, eh), (eh[k], el, eh), (l[k], l, hh), (hh[k], l, hh)] {
                        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
                        for fa in [0.25, 0.5, 0.75] {
                            for fb in [0.25, 0.5, 0.75] {
                                let mut pt = [0.0; 3];
                                pt[k] = x;
                                pt[a] = bl[a] + fa * (bh[a] - bl[a]);
                                pt[b] = bl[b] + fb * (bh[b] - bl[b]);
                                for (t2, j) in crate::verify::aspects::cube_locate_all(&trees, t, &pt, &[0, 0, 0]) {
                                    let (l2, h2, k2) = trees[t2].leaves[j];
                                    if k2 == LeafKind::CriticalFree && !force[t2].contains(&(l2, h2)) {
                                        force[t2].push((l2, h2));
                                        added += 1;
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        if added == 0 {
            break;
        }
        let next = cube_round(&cp, g, h, om, p, &force)?;
        if next.report.is_none() {
            break;
        }
        let prev = std::mem::replace(&mut cur, next);
        if best.as_ref().is_none_or(|b| classes(&prev) < classes(b)) {
            best = Some(prev);
        }
        eprintln!("refinement round: {} classes (best before it {})", classes(&cur), best.as_ref().map_or(usize::MAX, classes));
    }
    match best {
        Some(b) if classes(&b) < classes(&cur) => Ok(b),
        _ => Ok(cur),
    }
}

fn best_trees(c: &CubeCertificate) -> Result<Vec<Tree>, String> {
    let cert = c.certificate.as_ref().ok_or("no certificate")?;
    (0..crate::verify::aspects::CUBE_TREES)
        .map(|t| {
            let (lo, hi) = cube_root(t);
            Tree::parse_cube(cert["trees"][t].as_str().unwrap_or(""), lo, hi)
        })
        .collect()
}

fn cube_round(cp: &CubePolys, g: &str, h: &str, om: Om, p: &CubeParams, force: &[Vec<([f64; 3], [f64; 3])>]) -> Result<CubeCertificate, String> {
    let cp = cp;
    let built: Vec<BuiltCubeTree> = (0..crate::verify::aspects::CUBE_TREES).map(|t| build_cube_tree(cp, t, p, &force[t])).collect();
    let undecided: Vec<(usize, [f64; 3], [f64; 3])> = built.iter().enumerate().flat_map(|(t, b)| b.undecided.iter().map(move |(l, u)| (t, *l, *u))).collect();
    let leaves = built.iter().map(|b| b.leaves).sum();
    let mut per_depth = Vec::new();
    for b in &built {
        if per_depth.len() < b.per_depth.len() {
            per_depth.resize(b.per_depth.len(), 0);
        }
        for (d, n) in b.per_depth.iter().enumerate() {
            per_depth[d] += n;
        }
    }
    if !undecided.is_empty() {
        return Ok(CubeCertificate { certificate: None, report: None, undecided, leaves, per_depth });
    }
    let trees: Vec<Tree> = built
        .iter()
        .enumerate()
        .map(|(t, b)| {
            let (lo, hi) = cube_root(t);
            Tree::parse_cube(&b.code, lo, hi)
        })
        .collect::<Result<_, _>>()?;
    let rep = check_cube_cover(cp, &trees)?;
    let cert = crate::cert::aspects::AspectsCertificate {
        schema: SCHEMA2.into(),
        g: g.to_string(),
        h: h.to_string(),
        om: om.number(),
        space: crate::cert::aspects::Space::Chart,
        coordinates: Some(crate::verify::aspects::COORDINATES2.into()),
        trees: built.iter().map(|b| b.code.clone()).collect(),
        claim: crate::cert::aspects::AspectsClaim { at_most: rep.classes.len() as u64 },
        classes: Some(rep.classes.clone()),
    };
    let cert = serde_json::to_value(&cert).map_err(|e| e.to_string())?;
    Ok(CubeCertificate { certificate: Some(cert), report: Some(rep), undecided, leaves, per_depth })
}
