//! The producer of certified workspace slices (`rps3/workspace/slice/1`, `cert::workspace_slice`):
//! the exact characteristic curve of the slice, the certified regions of a grid of the chart with
//! their DKP certificates, and joins inside aspects (straight segments between region samples
//! along which det A keeps its sign, found greedily: nearest pairs first, one per pair of groups).

use super::characteristic::characteristic_slice;
use super::slice::{certified_regions, CertifiedRegion};
use crate::cert::workspace_slice::{RegionJoin, SliceRegionProof, WorkspaceSliceCertificate, WorkspaceSliceClaim, WORKSPACE_SLICE_SCHEMA};
use crate::robot::{dkp_system, Design, Om};
use crate::verify::workspace_slice::{cell_signs, segment_has_sign, separation, ChartGrid, RegionKey};
use rug::Rational;

/// The certificate of the slice z = z0 on a `grid` x `grid` chart grid (a power of two), with
/// the regions of at least `min_cells` cells whose count was certified; also the regions and the
/// cell-to-region map (for figures).
pub fn slice_certificate(design: &Design, om: Om, z0: &Rational, grid: usize, min_cells: usize) -> Result<(WorkspaceSliceCertificate, Vec<CertifiedRegion>, Vec<usize>), String> {
    if !grid.is_power_of_two() || !(8..=crate::verify::workspace_slice::MAX_GRID).contains(&grid) {
        return Err(format!("the grid must be a power of two from 8 to {} (dyadic cells)", crate::verify::workspace_slice::MAX_GRID));
    }
    let sys = dkp_system(design, om);
    let proven = crate::cad::dvcache::proven_dv(design, om)?;
    let ch = characteristic_slice(design, om, z0)?;
    let (regions, cell_region) = certified_regions(&sys, &proven.dv.poly, z0, &ch.singular, &ch.characteristic, grid, min_cells);
    let chart = ChartGrid { n: grid };
    let listed: Vec<&CertifiedRegion> = regions.iter().filter(|r| r.proof.is_some()).collect();
    let proofs: Vec<SliceRegionProof> = listed
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let (rho, cert) = r.proof.clone().expect("filtered");
            Ok(SliceRegionProof {
                id: i,
                sample_cell: r.sample_cell,
                det_a_sign: r.det_a_sign,
                characteristic_sign: r.characteristic_sign,
                cells: r.cells,
                rho: rho.map(|x| x.to_string()),
                poses: r.dkp_poses.expect("a proof has a count"),
                certificate: serde_json::to_value(cert).map_err(|e| e.to_string())?,
            })
        })
        .collect::<Result<_, String>>()?;
    // the claim's numbers, as the checker will recompute them
    let n = grid;
    let signs = cell_signs(&chart, &ch.singular, &ch.characteristic);
    let inside: Vec<bool> = (0..n * n).map(|c| chart.inside(c / n, c % n)).collect();
    let disk_cells = inside.iter().filter(|&&b| b).count();
    let certified_cells = (0..n * n).filter(|&c| inside[c] && signs[c].0.is_some() && signs[c].1.is_some()).count();
    // joins: nearest pairs of one det A sign first, while they join two groups
    let centre = |r: &SliceRegionProof| [chart.centre(r.sample_cell[0]), chart.centre(r.sample_cell[1])];
    let dist = |a: &SliceRegionProof, b: &SliceRegionProof| {
        let (p, q) = (centre(a), centre(b));
        (Rational::from(&p[0] - &q[0]).to_f64()).powi(2) + (Rational::from(&p[1] - &q[1]).to_f64()).powi(2)
    };
    let mut pairs: Vec<(usize, usize)> = (0..proofs.len()).flat_map(|i| (i + 1..proofs.len()).map(move |j| (i, j))).filter(|&(i, j)| proofs[i].det_a_sign == proofs[j].det_a_sign).collect();
    pairs.sort_by(|&(a, b), &(c, d)| dist(&proofs[a], &proofs[b]).total_cmp(&dist(&proofs[c], &proofs[d])));
    let mut group: Vec<usize> = (0..proofs.len()).collect();
    let mut joins = Vec::new();
    for (i, j) in pairs {
        let (gi, gj) = (group[i], group[j]);
        if gi == gj {
            continue;
        }
        let cell = |r: &SliceRegionProof| r.sample_cell[0] * n + r.sample_cell[1];
        if let Some(points) = join_path(&chart, &signs, &inside, &ch.singular, cell(&proofs[i]), cell(&proofs[j]), proofs[i].det_a_sign) {
            joins.push(RegionJoin { regions: [i, j], points: points.into_iter().map(|p| p.map(|x| x.to_string())).collect() });
            let (lo, hi) = (gi.min(gj), gi.max(gj));
            for g in group.iter_mut().filter(|g| **g == hi) {
                *g = lo;
            }
        }
    }
    let mut groups: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    for (i, g) in group.iter().enumerate() {
        groups.entry(*g).or_default().push(i);
    }
    let keys: Vec<RegionKey> = proofs.iter().map(|r| RegionKey { sample_cell: r.sample_cell, det_a_sign: r.det_a_sign, characteristic_sign: r.characteristic_sign, poses: r.poses }).collect();
    let sep = separation(&chart, &ch.singular, &ch.characteristic, &signs, &inside, &keys);
    let claim = WorkspaceSliceClaim {
        disk_cells,
        certified_cells,
        region_cells: proofs.iter().map(|r| r.cells).sum(),
        basic_regions_at_least: sep.basic_regions_at_least,
        separating_stars: sep.stars,
        aspect_groups: groups.into_values().collect(),
    };
    let cert = WorkspaceSliceCertificate {
        schema: WORKSPACE_SLICE_SCHEMA.into(),
        g: design.g.to_string(),
        h: design.h.to_string(),
        om: om.number(),
        z: z0.to_string(),
        grid,
        singular: ch.singular.to_string_with(&["s", "t"]),
        characteristic: ch.characteristic.to_string_with(&["s", "t"]),
        dv_certificate: serde_json::from_value(proven.certificate.clone()).map_err(|e| format!("the DV certificate does not read: {e}"))?,
        regions: proofs,
        joins,
        claim,
    };
    Ok((cert, regions, cell_region))
}

/// A polyline of cell centres from cell `from` to cell `to` through cells inside the disk with
/// D_s of certified sign `sign` (breadth first), shortened greedily to segments along which
/// `segment_has_sign` proves the sign; None when there is no such cell path or it needs more
/// than the checker's `MAX_JOIN_POINTS` points.
fn join_path(chart: &ChartGrid, signs: &[(Option<i8>, Option<i8>)], inside: &[bool], ds: &crate::poly::MPoly, from: usize, to: usize, sign: i8) -> Option<Vec<[Rational; 2]>> {
    let n = chart.n;
    let mut parent = vec![usize::MAX; n * n];
    parent[from] = from;
    let mut queue = std::collections::VecDeque::from([from]);
    while let Some(c) = queue.pop_front() {
        if c == to {
            break;
        }
        for m in chart.neighbours(c) {
            if parent[m] == usize::MAX && inside[m] && signs[m].0 == Some(sign) {
                parent[m] = c;
                queue.push_back(m);
            }
        }
    }
    if parent[to] == usize::MAX {
        return None;
    }
    let mut cells = vec![to];
    while *cells.last()? != from {
        cells.push(parent[*cells.last()?]);
    }
    cells.reverse();
    let point = |c: usize| [chart.centre(c / n), chart.centre(c % n)];
    let ok = |i: usize, j: usize| segment_has_sign(ds, &point(cells[i]), &point(cells[j]), sign);
    let mut points = vec![point(from)];
    let mut i = 0;
    while i + 1 < cells.len() {
        // the farthest j reachable by doubling, then back off by halving
        let mut step = 1;
        while i + 2 * step < cells.len() && ok(i, i + 2 * step) {
            step *= 2;
        }
        let mut j = i + step;
        let mut extra = step / 2;
        while extra > 0 {
            if j + extra < cells.len() && ok(i, j + extra) {
                j += extra;
            }
            extra /= 2;
        }
        if !ok(i, j) {
            return None;
        }
        points.push(point(cells[j]));
        i = j;
    }
    (points.len() <= crate::verify::workspace_slice::MAX_JOIN_POINTS).then_some(points)
}
