//! Detours around det A = 0: when the straight segment between two waypoints of the same aspect
//! crosses (or cannot be certified away from) the singularity, intermediate waypoints are
//! searched on a grid roadmap of the projection space.
//!
//! The roadmap: grid points (z, q2, q3) in a z-range around the two waypoints and in the disk
//! q2^2 + q3^2 <= r^2 (r < 1, so the chart coordinate stays away from 0), kept when det A (f64)
//! has the wanted sign; edges join grid neighbours (26-neighbourhood) whose segment looks clean in
//! f64 sampling. Dijkstra (Euclidean lengths) gives a grid path, which is then shortened greedily:
//! from each kept waypoint, jump to the farthest later one whose straight segment is *certified*
//! by [`certify_segment`]. So every segment the search returns is certified; f64 is used only to
//! decide where to look.

use super::lift::Proj;
use super::segment::{certify_segment, looks_clean, DetA, SegmentLimits, SegmentOutcome};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Grid of the roadmap.
#[derive(Clone, Copy, Debug)]
pub struct RoadmapParams {
    /// Number of z levels.
    pub nz: usize,
    /// Grid points per axis in q2 and q3.
    pub nq: usize,
    /// Radius of the disk used (< 1).
    pub radius: f64,
    /// Extra z range beyond the two waypoints, on both sides.
    pub z_margin: f64,
    /// Optional absolute z range (overrides the margin), e.g. to cross from z = 3 to z = -3.
    pub z_range: Option<(f64, f64)>,
}

impl Default for RoadmapParams {
    fn default() -> Self {
        RoadmapParams { nz: 11, nq: 41, radius: 0.97, z_margin: 0.5, z_range: None }
    }
}

#[derive(PartialEq)]
struct Item(f64, usize);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

fn dist(a: &Proj, b: &Proj) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// A detour from `a` to `b` through the region where det A has sign `sign`: the full list of
/// waypoints `a, m1, ..., b`, every consecutive segment certified. `None` if the roadmap finds no
/// connection (which proves nothing: the grid may be too coarse).
pub fn find_detour(det: &DetA, a: &Proj, b: &Proj, sign: i8, p: &RoadmapParams, lim: &SegmentLimits) -> Option<Vec<Proj>> {
    let (z0, z1) = p.z_range.unwrap_or((a[0].min(b[0]) - p.z_margin, a[0].max(b[0]) + p.z_margin));
    let nz = p.nz.max(2);
    let nq = p.nq.max(3);
    let zs: Vec<f64> = (0..nz).map(|k| z0 + (z1 - z0) * k as f64 / (nz - 1) as f64).collect();
    let qs: Vec<f64> = (0..nq).map(|k| -p.radius + 2.0 * p.radius * k as f64 / (nq - 1) as f64).collect();
    // Node 0 = a, node 1 = b, then grid nodes; grid index -> node id.
    let mut nodes: Vec<Proj> = vec![*a, *b];
    let mut grid_id = vec![usize::MAX; nz * nq * nq];
    let gidx = |i: usize, j: usize, k: usize| (i * nq + j) * nq + k;
    let mut grid_of = vec![(0usize, 0usize, 0usize); 2];
    for (i, &z) in zs.iter().enumerate() {
        for (j, &q2) in qs.iter().enumerate() {
            for (k, &q3) in qs.iter().enumerate() {
                if q2 * q2 + q3 * q3 > p.radius * p.radius {
                    continue;
                }
                let pt = [z, q2, q3];
                if det.value_f64(&pt).map_or(false, |v| v * sign as f64 > 0.0) {
                    grid_id[gidx(i, j, k)] = nodes.len();
                    nodes.push(pt);
                    grid_of.push((i, j, k));
                }
            }
        }
    }
    // Edges of a and b: the nearest grid nodes whose segment looks clean.
    let attach = |x: &Proj, nodes: &Vec<Proj>| -> Vec<usize> {
        let mut cand: Vec<(f64, usize)> = (2..nodes.len()).map(|n| (dist(x, &nodes[n]), n)).collect();
        cand.sort_by(|u, v| u.0.total_cmp(&v.0));
        cand.into_iter().take(60).filter(|&(_, n)| looks_clean(det, x, &nodes[n], sign, 64)).map(|(_, n)| n).take(8).collect()
    };
    let a_edges = attach(a, &nodes);
    let b_edges: std::collections::HashSet<usize> = attach(b, &nodes).into_iter().collect();
    if a_edges.is_empty() || b_edges.is_empty() {
        return None;
    }
    // Dijkstra from a (node 0) to b (node 1), edges checked lazily.
    let mut best = vec![f64::INFINITY; nodes.len()];
    let mut prev = vec![usize::MAX; nodes.len()];
    let mut heap = BinaryHeap::new();
    best[0] = 0.0;
    heap.push(Item(0.0, 0));
    while let Some(Item(d, u)) = heap.pop() {
        if d > best[u] {
            continue;
        }
        if u == 1 {
            break;
        }
        let mut nbrs: Vec<usize> = Vec::new();
        if u == 0 {
            nbrs.extend(a_edges.iter().copied());
        } else {
            let (i, j, k) = grid_of[u];
            for di in -1i64..=1 {
                for dj in -1i64..=1 {
                    for dk in -1i64..=1 {
                        let (ii, jj, kk) = (i as i64 + di, j as i64 + dj, k as i64 + dk);
                        if (di, dj, dk) == (0, 0, 0) || ii < 0 || jj < 0 || kk < 0 {
                            continue;
                        }
                        let (ii, jj, kk) = (ii as usize, jj as usize, kk as usize);
                        if ii >= nz || jj >= nq || kk >= nq {
                            continue;
                        }
                        let v = grid_id[gidx(ii, jj, kk)];
                        if v != usize::MAX {
                            nbrs.push(v);
                        }
                    }
                }
            }
            if b_edges.contains(&u) {
                nbrs.push(1);
            }
        }
        for v in nbrs {
            let nd = d + dist(&nodes[u], &nodes[v]);
            if nd < best[v] && (v == 1 || u == 0 || looks_clean(det, &nodes[u], &nodes[v], sign, 16)) {
                best[v] = nd;
                prev[v] = u;
                heap.push(Item(nd, v));
            }
        }
    }
    if !best[1].is_finite() {
        return None;
    }
    let mut chain = vec![1usize];
    while *chain.last().unwrap() != 0 {
        chain.push(prev[*chain.last().unwrap()]);
    }
    chain.reverse();
    let pts: Vec<Proj> = chain.iter().map(|&n| nodes[n]).collect();
    shortcut(det, &pts, lim)
}

/// Greedy shortening: from each kept point, the farthest later point reachable by a certified
/// segment. `None` if some consecutive pair cannot be certified at all.
pub fn shortcut(det: &DetA, pts: &[Proj], lim: &SegmentLimits) -> Option<Vec<Proj>> {
    let mut out = vec![pts[0]];
    let mut i = 0;
    while i + 1 < pts.len() {
        let mut next = None;
        for j in (i + 1..pts.len()).rev() {
            if matches!(certify_segment(det, &pts[i], &pts[j], lim), SegmentOutcome::Certified(_)) {
                next = Some(j);
                break;
            }
        }
        let j = next?;
        out.push(pts[j]);
        i = j;
    }
    Some(out)
}
