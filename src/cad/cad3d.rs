//! A 3D decomposition of a box of joint space: the exact projection (`project3d`) gives the
//! critical rho1 values; over each open rho1-interval between them the slice CAD at one
//! rational sample (`cad::slice`, with certified counts) describes every open 3D cell (each
//! open 2D cell of the sample slice sweeps one, see `project3d`), so a 3D open cell's count is
//! its sample cell's certified count.
//!
//! - **Sections** (the planes u1 = alpha over the critical values): described by the isolating
//!   interval of alpha, *not* decomposed nor counted as cells (that needs arithmetic in Q(alpha),
//!   not built). What is proven on them: every segment adjacency below crosses the plane at a
//!   rational point (alpha, x0, y0) off the DV, whose count is therefore the count of the two
//!   joined cells (`section_points`).
//! - **Adjacency across a section** (proven): a segment {(t, x0, y0) : t in [t_L, t_R]} between
//!   the samples t_L < alpha < t_R of the two neighbouring intervals, with P(t, x0, y0) free of
//!   roots on [t_L, t_R] (exact), joins the cell of (x0, y0) in the left sample slice to the cell
//!   of (x0, y0) in the right one (found by exact point location in each slice). Candidate
//!   points (x0, y0) are the samples of the cells of both slices. A pair not found is not
//!   claimed either way.
//! - **Adjacency inside an interval**: the slice adjacencies (across a section of the DV slice
//!   inside a column, or a DV-free path across a critical line of the slice) hold in the 3D
//!   cells swept by the two 2D cells.
//! - **Regions**: union-find over equal-count adjacencies; a segment adjacency between
//!   different counts is an inconsistency (it is a DV-free path).

use super::dvcache::{proven_dv, slice_poly};
use super::project3d::{project3d_logged, Projection3d, ProjectionAborted};
use super::sample::rational_sqrt_simplest;
use super::slice::{at_x, decompose, root_free_closed, roots_inside, Adjacency, SliceCad, SliceSpec};
use crate::poly::upoly::UPoly;
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use crate::roots::AlgebraicReal;
use crate::solve::SolveOptions;
use rug::Rational;
use std::cmp::Ordering;
use std::time::{Duration, Instant};

/// The box of the three lengths [lo1, hi1, lo2, hi2, lo3, hi3] (all > 0).
#[derive(Clone, Debug)]
pub struct Cad3Spec {
    pub om: Om,
    /// The robot (g, h).
    pub design: Design,
    pub bbox: [Rational; 6],
    /// Time allowed for the exact projection.
    pub budget: Duration,
    pub tries: usize,
    /// Print the projection steps to stderr as they run.
    pub progress: bool,
}

/// One open rho1-interval (between two critical values or box faces) and its sample slice.
#[derive(Clone, Debug)]
pub struct Sector {
    /// Rational u1 separators: the whole (sep_lo, sep_hi) is inside the interval.
    pub sep_lo: Rational,
    pub sep_hi: Rational,
    pub sample_rho1: Rational,
    pub slice: SliceCad,
    /// Id of the first 3D cell of this sector (cells are numbered sector by sector, in the
    /// order of the slice's cells).
    pub first_cell: usize,
}

/// A 3D open cell: the sweep of slice cell `slice_cell` of sector `sector`.
#[derive(Clone, Debug)]
pub struct Cell3 {
    pub id: usize,
    pub sector: usize,
    pub slice_cell: usize,
    pub count: Option<usize>,
    /// When the sample's own DKP solve was undecided: the index of the DV-free adjacency (a
    /// segment or a slice path) to a cell with a count, which this cell shares (the count is
    /// constant on a connected set avoiding the DV).
    pub count_via: Option<usize>,
}

/// Why two 3D cells are adjacent.
#[derive(Clone, Debug)]
pub enum Adjacency3 {
    /// A slice adjacency of sector `sector` (`kind` "section" or "path", `index` in the slice).
    InSector { a: usize, b: usize, sector: usize, kind: &'static str, index: usize },
    /// The segment (t, x0, y0), t in [t_lo, t_hi] (u1), free of the DV, across critical value
    /// `critical` (x0, y0: squared lengths rho2^2, rho3^2).
    Segment { a: usize, b: usize, critical: usize, t_lo: Rational, t_hi: Rational, x: Rational, y: Rational },
    /// The straight segment from (t_lo, from) to (t_hi, to) (squared lengths; t_lo, t_hi the
    /// squared samples of sectors `critical` and `critical + 1`), free of the DV: for cells
    /// thinner than their drift across a critical value, where no segment parallel to the
    /// rho1 axis stays inside.
    Line { a: usize, b: usize, critical: usize, t_lo: Rational, t_hi: Rational, from: [Rational; 2], to: [Rational; 2] },
}

/// A 3D region: the same record as a slice region (cells of one count joined by adjacencies).
pub type Region3 = super::slice::Region;

/// The decomposition.
#[derive(Clone, Debug)]
pub struct Cad3 {
    pub spec: Cad3Spec,
    pub dv: MPoly,
    pub projection: Projection3d,
    pub critical: Vec<AlgebraicReal>,
    /// The coprime basis of level 1 and, per critical value, its basis polynomial.
    pub critical_basis: Vec<UPoly>,
    pub critical_basis_of: Vec<usize>,
    pub sectors: Vec<Sector>,
    pub cells: Vec<Cell3>,
    pub adjacencies: Vec<Adjacency3>,
    pub regions: Vec<Region3>,
    /// Points (critical index, u2, u3) of the section planes with a proven count.
    pub section_points: Vec<(usize, Rational, Rational, usize)>,
    pub inconsistencies: Vec<String>,
    /// Seconds: projection, slices (CAD + counts), segment adjacencies.
    pub timings: Vec<(String, f64)>,
}

fn sq(r: &Rational) -> Rational {
    Rational::from(r * r)
}

/// The box in squared lengths.
pub fn ubox(b: &[Rational; 6]) -> [Rational; 6] {
    std::array::from_fn(|i| sq(&b[i]))
}

/// Exact location of (ux, uy) (squared lengths) in a slice CAD: the cell id, or None on a
/// critical line, on the curve or outside the open box.
pub fn locate_in_slice(cad: &SliceCad, ux: &Rational, uy: &Rational) -> Option<usize> {
    let [xl, xh, yl, yh] = cad.spec.ubox();
    if !(xl < *ux && *ux < xh && yl < *uy && *uy < yh) {
        return None;
    }
    // column: exact comparisons with the critical values (cheap outside their enclosures)
    let mut column = 0;
    for c in &cad.critical {
        match c.clone().cmp_rational(ux) {
            Ordering::Less => column += 1,
            Ordering::Equal => return None,
            Ordering::Greater => break,
        }
    }
    let g = at_x(&cad.poly, ux);
    if g.sign_at(uy) == Ordering::Equal {
        return None;
    }
    let col = cad.columns.get(column)?;
    let roots = if g.is_constant() { Vec::new() } else { roots_inside(&g, &yl, &yh) };
    if roots.len() != col.sections.len() {
        return None;
    }
    let k = roots.into_iter().filter(|r| r.clone().cmp_rational(uy) == Ordering::Less).count();
    col.cells.get(k).copied()
}

/// P(t, x, y) as a polynomial in t.
fn along_u1(p: &MPoly, x: &Rational, y: &Rational) -> UPoly {
    let q = p.eval_var(2, y).eval_var(1, x);
    UPoly::from_mpoly(&q, 0).unwrap_or_else(|_| UPoly::zero())
}

/// Builds the decomposition: projection, sample slices with certified counts, adjacencies,
/// regions. `Err` with the measured steps when the projection does not fit the budget.
pub fn decompose3(spec: &Cad3Spec) -> Result<Cad3, Result<ProjectionAborted, String>> {
    for (i, b) in spec.bbox.iter().enumerate() {
        if *b <= 0 {
            return Err(Err(format!("box bound {i} must be positive")));
        }
    }
    if (0..3).any(|k| spec.bbox[2 * k] >= spec.bbox[2 * k + 1]) {
        return Err(Err("empty box: need lo < hi on every axis".into()));
    }
    let proven = proven_dv(&spec.design, spec.om).map_err(Err)?;
    let dv = &proven.dv;
    let u = ubox(&spec.bbox);
    let mut timings = Vec::new();
    let clock = Instant::now();
    let projection = project3d_logged(&dv.factors, &u, spec.budget, spec.progress).map_err(Ok)?;
    let cv = projection.critical_with_basis(&u[0], &u[1], 40);
    let critical = cv.values;
    timings.push(("projection and critical values".to_string(), clock.elapsed().as_secs_f64()));
    // sectors and their sample slices
    let clock = Instant::now();
    let sys = dkp_system(&spec.design, spec.om);
    let m = critical.len();
    let mut sectors: Vec<Sector> = Vec::new();
    let mut cells = Vec::new();
    for i in 0..=m {
        let lo = if i == 0 { u[0].clone() } else { critical[i - 1].enclosure().1 };
        let hi = if i == m { u[1].clone() } else { critical[i].enclosure().0 };
        if lo >= hi {
            return Err(Err(format!("critical values {i} not separated (internal)")));
        }
        // the simplest rational rho1 with rho1^2 in the middle half of the gap: short samples
        // keep the slice polynomial's coefficients (and every later step) small
        let r1 = rational_sqrt_simplest(&lo, &hi);
        let sspec = SliceSpec {
            om: spec.om,
            design: spec.design.clone(),
            fixed: 0,
            rho: r1.clone(),
            bbox: [spec.bbox[2].clone(), spec.bbox[3].clone(), spec.bbox[4].clone(), spec.bbox[5].clone()],
        };
        let f = slice_poly(dv, 0, &r1);
        let mut slice = decompose(&sspec, &f).map_err(Err)?;
        slice.count(&sys, &SolveOptions::default(), spec.tries);
        let first = cells.len();
        for c in &slice.cells {
            cells.push(Cell3 { id: first + c.id, sector: i, slice_cell: c.id, count: c.count, count_via: None });
        }
        sectors.push(Sector { sep_lo: lo, sep_hi: hi, sample_rho1: r1, slice, first_cell: first });
    }
    timings.push(("sample slices (CAD and certified counts)".to_string(), clock.elapsed().as_secs_f64()));
    // adjacencies
    let clock = Instant::now();
    let mut adjacencies = Vec::new();
    for (s, sec) in sectors.iter().enumerate() {
        for (k, a) in sec.slice.adjacencies.iter().enumerate() {
            let (x, y) = a.cells();
            let kind = if matches!(a, Adjacency::Section { .. }) { "section" } else { "path" };
            adjacencies.push(Adjacency3::InSector { a: sec.first_cell + x, b: sec.first_cell + y, sector: s, kind, index: k });
        }
    }
    let mut section_points = Vec::new();
    for i in 0..m {
        let (l, r) = (&sectors[i], &sectors[i + 1]);
        let (tl, tr) = (sq(&l.sample_rho1), sq(&r.sample_rho1));
        let mut found: Vec<(usize, usize)> = Vec::new();
        let candidates: Vec<[Rational; 2]> =
            l.slice.cells.iter().chain(r.slice.cells.iter()).map(|c| [sq(&c.sample[0]), sq(&c.sample[1])]).collect();
        for [x0, y0] in candidates {
            if !root_free_closed(&along_u1(&dv.poly, &x0, &y0), &tl, &tr) {
                continue;
            }
            let (Some(ca), Some(cb)) = (locate_in_slice(&l.slice, &x0, &y0), locate_in_slice(&r.slice, &x0, &y0)) else {
                continue;
            };
            let (a, b) = (l.first_cell + ca, r.first_cell + cb);
            if found.contains(&(a, b)) {
                continue;
            }
            found.push((a, b));
            if let (Some(n), Some(_)) = (cells[a].count, cells[b].count) {
                section_points.push((i, x0.clone(), y0.clone(), n));
            }
            adjacencies.push(Adjacency3::Segment { a, b, critical: i, t_lo: tl.clone(), t_hi: tr.clone(), x: x0, y: y0 });
        }
    }
    propagate_counts(&mut cells, &adjacencies);
    // cells still without a count: straight segments to nearby cells of the next sectors
    let lines = line_adjacencies(&dv.poly, &sectors, &cells);
    adjacencies.extend(lines);
    propagate_counts(&mut cells, &adjacencies);
    timings.push(("segment adjacencies across the critical values".to_string(), clock.elapsed().as_secs_f64()));
    let mut cad = Cad3 {
        spec: spec.clone(),
        dv: dv.poly.clone(),
        projection,
        critical,
        critical_basis: cv.basis,
        critical_basis_of: cv.basis_of,
        sectors,
        cells,
        adjacencies,
        regions: Vec::new(),
        section_points,
        inconsistencies: Vec::new(),
        timings,
    };
    cad.build_regions();
    Ok(cad)
}

/// Candidate cells per neighbouring sector tried for a line from an undecided cell.
const LINE_CANDIDATES: usize = 6;

/// Straight DV-free segments from each cell without a count to the nearest cells (by their
/// samples' squared lengths) of the two neighbouring sectors, with or without a count: chains of
/// them carry a count into cells whose samples are too close to the DV for the solver (OM1: a
/// wedge of width ~1e-11 ending at rho = (3, sqrt 24, sqrt 24)).
fn line_adjacencies(dv: &MPoly, sectors: &[Sector], cells: &[Cell3]) -> Vec<Adjacency3> {
    use rayon::prelude::*;
    let point = |c: &Cell3| -> [Rational; 3] {
        let sec = &sectors[c.sector];
        let s = &sec.slice.cells[c.slice_cell].sample;
        [sq(&sec.sample_rho1), sq(&s[0]), sq(&s[1])]
    };
    let undecided: Vec<&Cell3> = cells.iter().filter(|c| c.count.is_none()).collect();
    let found: Vec<Vec<Adjacency3>> = undecided
        .par_iter()
        .map(|c| {
            let p = point(c);
            let mut out = Vec::new();
            for s in [c.sector.wrapping_sub(1), c.sector + 1] {
                let Some(sec) = sectors.get(s) else { continue };
                let mut near: Vec<(f64, usize)> = sec
                    .slice
                    .cells
                    .iter()
                    .map(|o| {
                        let q = point(&cells[sec.first_cell + o.id]);
                        let d = (Rational::from(&q[1] - &p[1]).to_f64()).powi(2) + (Rational::from(&q[2] - &p[2]).to_f64()).powi(2);
                        (d, sec.first_cell + o.id)
                    })
                    .collect();
                near.sort_by(|x, y| x.0.total_cmp(&y.0));
                for &(_, o) in near.iter().take(LINE_CANDIDATES) {
                    let q = point(&cells[o]);
                    let along = UPoly::from_mpoly(&dv.along_segment(&p, &q), 0).unwrap_or_else(|_| UPoly::zero());
                    if along.is_zero() || !root_free_closed(&along, &Rational::from(0), &Rational::from(1)) {
                        continue;
                    }
                    let (lo, hi) = if s < c.sector { ((o, q), (c.id, p.clone())) } else { ((c.id, p.clone()), (o, q)) };
                    out.push(Adjacency3::Line {
                        a: lo.0,
                        b: hi.0,
                        critical: s.min(c.sector),
                        t_lo: lo.1[0].clone(),
                        t_hi: hi.1[0].clone(),
                        from: [lo.1[1].clone(), lo.1[2].clone()],
                        to: [hi.1[1].clone(), hi.1[2].clone()],
                    });
                    break;
                }
            }
            out
        })
        .collect();
    // a pair found from both of its ends is kept once
    let mut seen = std::collections::BTreeSet::new();
    found.into_iter().flatten().filter(|l| seen.insert(adjacency_ends(l))).collect()
}

/// The two cells of an adjacency and whether it is a DV-free path (a segment, or a path across a
/// critical line of a slice; a slice section adjacency crosses the DV).
fn adjacency_ends(adj: &Adjacency3) -> (usize, usize, bool) {
    match adj {
        Adjacency3::InSector { a, b, kind, .. } => (*a, *b, *kind == "path"),
        Adjacency3::Segment { a, b, .. } | Adjacency3::Line { a, b, .. } => (*a, *b, true),
    }
}

/// Cells whose own sample was undecided take the count of a cell joined to them by a DV-free
/// adjacency (repeated until nothing changes); `count_via` records the adjacency.
fn propagate_counts(cells: &mut [Cell3], adjacencies: &[Adjacency3]) {
    loop {
        let mut changed = false;
        for (k, adj) in adjacencies.iter().enumerate() {
            let (a, b, free) = adjacency_ends(adj);
            if !free {
                continue;
            }
            match (cells[a].count, cells[b].count) {
                (Some(n), None) => {
                    cells[b].count = Some(n);
                    cells[b].count_via = Some(k);
                    changed = true;
                }
                (None, Some(n)) => {
                    cells[a].count = Some(n);
                    cells[a].count_via = Some(k);
                    changed = true;
                }
                _ => {}
            }
        }
        if !changed {
            return;
        }
    }
}

impl Cad3 {
    fn build_regions(&mut self) {
        let counts: Vec<Option<usize>> = self.cells.iter().map(|c| c.count).collect();
        let joins: Vec<(usize, usize, bool)> = self
            .adjacencies
            .iter()
            .map(adjacency_ends)
            .collect();
        let (regions, conflicts) = super::slice::regions_by_count(&counts, &joins);
        self.inconsistencies.extend(
            conflicts
                .into_iter()
                .map(|(a, x, b, y)| format!("cells {a} ({x} poses) and {b} ({y} poses) are joined by a DV-free path")),
        );
        self.regions = regions;
    }

    pub fn undecided(&self) -> Vec<usize> {
        self.cells.iter().filter(|c| c.count.is_none()).map(|c| c.id).collect()
    }

    /// Exact point location of the joint position `rho` without a DKP solve: the sector of
    /// rho1^2 (comparison with the critical values), then the columns and sections of the DV
    /// slice at rho1 itself (exact projection and root counts), which are those of the
    /// sector's sample slice (delineability, see `project3d`). Returns the 3D cell and the
    /// proof lines, or `Err` with what the point is on.
    pub fn locate(&self, rho: &[Rational; 3]) -> Result<(usize, Vec<String>), String> {
        let u: Vec<Rational> = rho.iter().map(sq).collect();
        let b = ubox(&self.spec.bbox);
        if (0..3).any(|k| !(b[2 * k] < u[k] && u[k] < b[2 * k + 1])) {
            return Err("the point is not in the open box".into());
        }
        let mut proof = vec![format!("u = ({}, {}, {}) (exact squares)", u[0], u[1], u[2])];
        let mut sector = 0;
        for (k, c) in self.critical.iter().enumerate() {
            let mut c = c.clone();
            match c.cmp_rational(&u[0]) {
                Ordering::Less => sector = k + 1,
                Ordering::Equal => return Err(format!("u1 is critical value {k}: on a section plane (not a counted cell)")),
                Ordering::Greater => break,
            }
        }
        proof.push(format!("u1 is in open rho1-interval {sector} (exact comparison with the {} critical values)", self.critical.len()));
        let sec = &self.sectors[sector];
        let proven = proven_dv(&self.spec.design, self.spec.om)?;
        let dv = &proven.dv;
        let sspec = SliceSpec { rho: rho[0].clone(), ..sec.slice.spec.clone() };
        let here = decompose(&sspec, &slice_poly(dv, 0, &rho[0]))?;
        if here.columns.len() != sec.slice.columns.len()
            || here.columns.iter().zip(&sec.slice.columns).any(|(a, b)| a.sections.len() != b.sections.len())
        {
            return Err("the slice at the point does not have the sample slice's structure (would contradict the projection)".into());
        }
        let c = locate_in_slice(&here, &u[1], &u[2]).ok_or("the point is on a critical line or on the DV of its slice")?;
        let (col, idx) = (here.cells[c].column, here.cells[c].index);
        proof.push(format!(
            "in the slice rho1 = {}: column {col} (roots of its projection below u2), {idx} section(s) below u3, f != 0 (exact)",
            rho[0]
        ));
        let cell = sec.first_cell + sec.slice.columns[col].cells[idx];
        proof.push(format!("column {col}, index {idx} of the sample slice rho1 = {} is 3D cell {cell}", sec.sample_rho1));
        Ok((cell, proof))
    }
}
