//! Producer of `rps3/aspects/1` certificates: adaptive subdivision trees of the three sub-charts
//! (slab |z| <= 8, tails z = +-1/tau) whose leaves pass the checks of `verify::aspects` (sign,
//! monotone with enlargement, critical-free, apex blow-up). The number of classes of joined
//! pieces is an upper bound on the number of components of {det A != 0}; the checker recomputes
//! everything from the trees alone.

use crate::robot::{Design, Om};
use crate::verify::aspects::{chart_root, check_cover, check_leaf, split_axes, ChartPolys, CoverReport, LeafKind, Tree, SCHEMA};
use serde_json::{json, Value};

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
    let cert = json!({
        "schema": SCHEMA,
        "g": g,
        "h": h,
        "om": om.number(),
        "space": if p.chart_space { "chart" } else { "pose" },
        "coordinates": "stereographic chart (qa, qb, w) = (2A, 2B, 1 - m)/(1 + m), m = A^2 + B^2, w the chart coordinate (q4 in OM1, q1 in OM2), (qa, qb) = (q2, q3); trees: slab z in [-8, 8] x [-1, 1]^2 in (z, A, B); tails z = +1/tau and z = -1/tau, tau in [0, 1/8]",
        "trees": built.iter().map(|b| b.code.clone()).collect::<Vec<_>>(),
        "classes": rep.classes,
        "claim": {"at_most": rep.classes.len()},
    });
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
