//! Basic regions of a workspace slice z = z0 (the paper's figure "slice of an aspect for z = 3,
//! det A > 0"): in the chart disk q2^2 + q3^2 < 1 the singularity curve D = 0 and the
//! characteristic curves (poses whose joint image lies on the discriminant variety:
//! DV(rho1^2, rho2^2, rho3^2) = 0) cut the slice into regions; each region is labelled by the
//! number of DKP poses (of this mode) of the joint image of one sample pose, by the certified
//! solver.
//!
//! What is certified: the DKP count at each region's sample (the solver's certificate), and the
//! sign of D and of DV at every grid point marked decided (f64 interval enclosures). What is not:
//! the region boundaries are grid approximations (sign changes between neighbouring grid points),
//! so thin regions narrower than the grid step may be missed or merged.
//!
//! The DV polynomial is the stored exact reference `tests/data/dv_om*_u.txt` (the msolve
//! elimination, equal to `elim::discriminant_variety`'s result; tests/elim/dv_exact.rs checks that).

use super::lift::lift_f64;
use super::segment::DetA;
use crate::interval::{CompiledPoly, Interval, F64I};
use crate::poly::{parse_poly, MPoly};
use crate::robot::{inverse_kinematics, DkpSystem, Om};
use crate::solve::{solve_with_system, SolveOptions, Status};
use rug::Rational;

const DV_OM1: &str = include_str!("../../tests/data/dv_om1_u.txt");
const DV_OM2: &str = include_str!("../../tests/data/dv_om2_u.txt");

/// The discriminant variety of a mode as a polynomial in u_i = rho_i^2.
pub fn dv_polynomial(om: Om) -> MPoly {
    let text = if om == Om::One { DV_OM1 } else { DV_OM2 };
    parse_poly(text.trim(), &["u1", "u2", "u3"]).expect("stored DV parses")
}

/// One grid point of the slice.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct SlicePoint {
    pub q2: f64,
    pub q3: f64,
    /// Certified sign of det A at the point (0 = undecided).
    pub det_a: i8,
    /// Certified sign of DV at the joint image (0 = undecided).
    pub dv: i8,
    /// Region id, or usize::MAX outside the chart / undecided.
    pub region: usize,
}

/// A basic region of the slice.
#[derive(Clone, Debug, serde::Serialize)]
pub struct BasicRegion {
    pub id: usize,
    pub det_a_sign: i8,
    pub dv_sign: i8,
    pub grid_points: usize,
    /// The sample pose (z, q2, q3) and its joint image.
    pub sample: [f64; 3],
    pub rho: [f64; 3],
    /// Certified number of poses of this mode at `rho` (None when the solver was undecided).
    pub dkp_poses: Option<usize>,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct WorkspaceSlice {
    pub om: u8,
    pub z: f64,
    pub n: usize,
    pub points: Vec<SlicePoint>,
    pub regions: Vec<BasicRegion>,
    /// Grid points where D changes sign to a neighbour (the singularity curve, approximately).
    pub singular_edges: Vec<[f64; 2]>,
    /// Grid points where DV changes sign (characteristic curves, approximately).
    pub characteristic_edges: Vec<[f64; 2]>,
}

/// Computes the slice on an n x n grid of the square [-1, 1]^2 (points in the open disk only);
/// regions smaller than `min_points` grid points are not solved (reported with no count).
/// The unit robot's DV; [`workspace_slice_with`] for any design.
pub fn workspace_slice(sys: &DkpSystem, z: f64, n: usize, min_points: usize) -> WorkspaceSlice {
    workspace_slice_with(sys, &dv_polynomial(sys.om), z, n, min_points)
}

/// [`workspace_slice`] with the DV P(u1, u2, u3) of the system's design (`cad::dvcache::proven_dv`).
pub fn workspace_slice_with(sys: &DkpSystem, dv: &MPoly, z: f64, n: usize, min_points: usize) -> WorkspaceSlice {
    let om = sys.om;
    let det = DetA::new(sys);
    let dv = CompiledPoly::<F64I>::new(dv, &());
    let q = |j: usize| -1.0 + 2.0 * (j as f64 + 0.5) / n as f64;
    let mut pts = Vec::with_capacity(n * n);
    for j in 0..n {
        for k in 0..n {
            let (q2, q3) = (q(j), q(k));
            let mut sp = SlicePoint { q2, q3, det_a: 0, dv: 0, region: usize::MAX };
            if q2 * q2 + q3 * q3 < 0.999 {
                let p = [z, q2, q3];
                sp.det_a = det.sign_at(&p).unwrap_or(0);
                // The squared leg lengths, enclosed: F over the lifted point box, then
                // f1 = F1, f2 = F2 + sqrt3 F3, f3 = F2 - sqrt3 F3.
                if let Some(u) = super::lift::lift_box(om, &p.map(F64I::point), &()) {
                    let f: Vec<F64I> = sys.f.iter().map(|fi| CompiledPoly::<F64I>::new(fi, &()).eval(&u)).collect();
                    let s3 = F64I::point(3.0).sqrt().expect("3 > 0");
                    let uu = [f[0], f[1].add(s3.mul(f[2])), f[1].sub(s3.mul(f[2]))];
                    let v = dv.eval(&uu);
                    sp.dv = if v.is_positive() { 1 } else if v.is_negative() { -1 } else { 0 };
                }
            } else {
                sp.det_a = 2; // outside the chart
            }
            pts.push(sp);
        }
    }
    // Flood fill of equal (det_a, dv) labels, 4-neighbourhood.
    let mut regions: Vec<BasicRegion> = Vec::new();
    let mut members: Vec<Vec<usize>> = Vec::new();
    for start in 0..pts.len() {
        let s = pts[start];
        if s.region != usize::MAX || s.det_a == 2 || s.det_a == 0 || s.dv == 0 {
            continue;
        }
        let id = regions.len();
        let mut stack = vec![start];
        pts[start].region = id;
        let mut list = Vec::new();
        while let Some(c) = stack.pop() {
            list.push(c);
            let (j, k) = (c / n, c % n);
            let mut nb = Vec::new();
            if j > 0 { nb.push(c - n) }
            if j + 1 < n { nb.push(c + n) }
            if k > 0 { nb.push(c - 1) }
            if k + 1 < n { nb.push(c + 1) }
            for m in nb {
                if pts[m].region == usize::MAX && pts[m].det_a == s.det_a && pts[m].dv == s.dv {
                    pts[m].region = id;
                    stack.push(m);
                }
            }
        }
        regions.push(BasicRegion { id, det_a_sign: s.det_a, dv_sign: s.dv, grid_points: list.len(), sample: [z, s.q2, s.q3], rho: [0.0; 3], dkp_poses: None });
        members.push(list);
    }
    // Sample: the member farthest (in grid steps) from any point of another label, approximated
    // by the member nearest the region's centroid that is a member.
    for (r, list) in regions.iter_mut().zip(&members) {
        let (cx, cy) = list.iter().fold((0.0, 0.0), |(a, b), &c| (a + pts[c].q2, b + pts[c].q3));
        let (cx, cy) = (cx / list.len() as f64, cy / list.len() as f64);
        let best = list.iter().min_by(|&&a, &&b| {
            let da = (pts[a].q2 - cx).powi(2) + (pts[a].q3 - cy).powi(2);
            let db = (pts[b].q2 - cx).powi(2) + (pts[b].q3 - cy).powi(2);
            da.total_cmp(&db)
        });
        if let Some(&b) = best {
            r.sample = [z, pts[b].q2, pts[b].q3];
        }
        let Some(u) = lift_f64(om, &r.sample) else { continue };
        r.rho = inverse_kinematics(&sys.design, om, &u);
        if r.grid_points < min_points {
            continue;
        }
        let rho: Option<Vec<Rational>> = r.rho.iter().map(|&x| Rational::from_f64(x)).collect();
        let Some(rho) = rho else { continue };
        let rho = [rho[0].clone(), rho[1].clone(), rho[2].clone()];
        let out = solve_with_system(sys, &rho, &SolveOptions::default());
        if out.status == Status::Certified {
            r.dkp_poses = Some(out.real_solutions / 2);
        }
    }
    let mut singular_edges = Vec::new();
    let mut characteristic_edges = Vec::new();
    for j in 0..n {
        for k in 0..n {
            let c = j * n + k;
            for m in [(j + 1 < n).then(|| c + n), (k + 1 < n).then(|| c + 1)].into_iter().flatten() {
                let (a, b) = (pts[c], pts[m]);
                if a.det_a == 2 || b.det_a == 2 {
                    continue;
                }
                let mid = [0.5 * (a.q2 + b.q2), 0.5 * (a.q3 + b.q3)];
                if a.det_a * b.det_a < 0 {
                    singular_edges.push(mid);
                }
                if a.dv * b.dv < 0 {
                    characteristic_edges.push(mid);
                }
            }
        }
    }
    WorkspaceSlice { om: om.number(), z, n, points: pts, regions, singular_edges, characteristic_edges }
}

/// A region of certified cells of the slice: a connected union of grid cells of the
/// stereographic chart (s, t) (boxes inside the open unit disk) on each of which the exact
/// singular polynomial D_s and characteristic polynomial K_s (`workspace::characteristic`) have
/// one certified sign (interval enclosures on the whole box). So it lies in one basic region
/// (uniqueness domain of one aspect): DV(rho^2) = D_s^2 K_s / (1 + m)^(4d) != 0 on it, its joint
/// images avoid the DV, and the DKP count is the same at all its poses.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CertifiedRegion {
    pub id: usize,
    pub det_a_sign: i8,
    /// Sign of K_s, which is that of DV(rho^2) on the region.
    pub characteristic_sign: i8,
    pub cells: usize,
    /// The sample pose: the exact rational chart point (s, t) of one cell centre, and its
    /// (z, q2, q3).
    pub sample_st: [String; 2],
    pub sample: [f64; 3],
    /// The exact rational rho' the solver certified (the binary value of the f64 square roots of
    /// the sample's squared lengths).
    pub rho: [f64; 3],
    /// Certified pose count at rho', which equals the region's: DV has one sign on the box
    /// spanned by the sample's squared lengths (exact, enclosed with sqrt3) and rho'^2 (proven by
    /// intervals), so the segment between them avoids the DV. None: not certified.
    pub dkp_poses: Option<usize>,
    /// [s lo, s hi, t lo, t hi] of its cells.
    pub bbox_st: [f64; 4],
    /// The sample cell (j along s, k along t).
    pub sample_cell: [usize; 2],
    /// The exact rho and the DKP certificate behind `dkp_poses` (for `workspace::slice_cert`).
    #[serde(skip)]
    pub proof: Option<([Rational; 3], crate::cert::DkpCert)>,
}

/// Certified regions of the slice: an n x n grid of cells of [-1, 1]^2 in the chart (s, t)
/// (cells wholly inside the open disk), `singular` = D_s and `characteristic` = K_s of the slice
/// z0 (`workspace::characteristic::characteristic_slice`), `dv` the mode's DV; cells with
/// certified signs of both on the whole cell, joined through shared edges; each region's count
/// certified at one cell centre (regions of fewer than `min_cells` cells are not solved). Thin
/// basic regions may be missed (their cells stay uncertified) and two regions may be one basic
/// region joined through uncertified cells; what is proven is per region: connected, inside one
/// basic region, with that count.
pub fn certified_regions(sys: &DkpSystem, dv: &MPoly, z0: &Rational, singular: &MPoly, characteristic: &MPoly, n: usize, min_cells: usize) -> (Vec<CertifiedRegion>, Vec<usize>) {
    use crate::interval::CompiledWithGradient;
    use rayon::prelude::*;
    let om = sys.om;
    let dc = CompiledWithGradient::<F64I>::new(singular, &());
    let kc = CompiledWithGradient::<F64I>::new(characteristic, &());
    let dvc = CompiledWithGradient::<F64I>::new(dv, &());
    let h = 2.0 / n as f64;
    let edge = |j: usize| -1.0 + h * j as f64;
    let sign = |v: F64I| v.certified_sign();
    let cell = |j: usize, k: usize| -> Option<(i8, i8)> {
        let (a0, a1, b0, b1) = (edge(j), edge(j + 1), edge(k), edge(k + 1));
        // exact for dyadic edges (n a power of two): the checker's test
        if a0.abs().max(a1.abs()).powi(2) + b0.abs().max(b1.abs()).powi(2) >= 1.0 {
            return None;
        }
        let bx = [F64I::new(a0, a1), F64I::new(b0, b1)];
        Some((sign(dc.eval_best(&bx))?, sign(kc.eval_best(&bx))?))
    };
    let cells: Vec<Option<(i8, i8)>> = (0..n * n).into_par_iter().map(|c| cell(c / n, c % n)).collect();
    let mut region = vec![usize::MAX; n * n];
    let mut out = Vec::new();
    let mut best_cell = Vec::new();
    for start in 0..n * n {
        let Some((sd, sk)) = cells[start] else { continue };
        if region[start] != usize::MAX {
            continue;
        }
        let id = out.len();
        region[start] = id;
        let (mut stack, mut list) = (vec![start], Vec::new());
        while let Some(c) = stack.pop() {
            list.push(c);
            let (j, k) = (c / n, c % n);
            for m in [(j > 0).then(|| c - n), (j + 1 < n).then(|| c + n), (k > 0).then(|| c - 1), (k + 1 < n).then(|| c + 1)].into_iter().flatten() {
                if region[m] == usize::MAX && cells[m] == Some((sd, sk)) {
                    region[m] = id;
                    stack.push(m);
                }
            }
        }
        let centre = |c: usize| (edge(c / n) + h / 2.0, edge(c % n) + h / 2.0);
        let mut bb = [f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY];
        for &c in &list {
            let (j, k) = (c / n, c % n);
            bb = [bb[0].min(edge(j)), bb[1].max(edge(j + 1)), bb[2].min(edge(k)), bb[3].max(edge(k + 1))];
        }
        let (cx, cy) = list.iter().fold((0.0, 0.0), |(a, b), &c| (a + centre(c).0, b + centre(c).1));
        let (cx, cy) = (cx / list.len() as f64, cy / list.len() as f64);
        let d2 = |c: usize| (centre(c).0 - cx).powi(2) + (centre(c).1 - cy).powi(2);
        let best = *list.iter().min_by(|&&a, &&b| d2(a).total_cmp(&d2(b))).unwrap_or(&start);
        let (s, t) = centre(best);
        let (sr, tr) = (Rational::from_f64(s).unwrap_or_default(), Rational::from_f64(t).unwrap_or_default());
        let x = super::characteristic::pose_at(om, z0, &sr, &tr);
        let xf = [x[0].to_f64(), x[1].to_f64(), x[2].to_f64(), x[3].to_f64()];
        let proj = super::lift::project(om, &xf);
        out.push(CertifiedRegion {
            id,
            det_a_sign: sd,
            characteristic_sign: sk,
            cells: list.len(),
            sample_st: [sr.to_string(), tr.to_string()],
            sample: proj,
            rho: [0.0; 3],
            dkp_poses: None,
            bbox_st: bb,
            sample_cell: [best / n, best % n],
            proof: None,
        });
        best_cell.push(x);
    }
    type Solved = (usize, [f64; 3], Option<usize>, Option<([Rational; 3], crate::cert::DkpCert)>);
    let solved: Vec<Solved> = out
        .par_iter()
        .zip(best_cell.par_iter())
        .filter(|(r, _)| r.cells >= min_cells)
        .filter_map(|(r, x)| {
            // The sample's squared lengths, exactly in (a, b, c), enclosed with sqrt3.
            let (a, b, c) = (sys.f[0].eval(x), sys.f[1].eval(x), sys.f[2].eval(x));
            let s3 = F64I::point(3.0).sqrt()?;
            let (ai, bi, ci) = (F64I::from_rational(&a), F64I::from_rational(&b), F64I::from_rational(&c));
            let u = [ai, bi.add(s3.mul(ci)), bi.sub(s3.mul(ci))];
            let mid = |v: F64I| 0.5 * (v.lo + v.hi);
            let rho_f = [mid(u[0]).sqrt(), mid(u[1]).sqrt(), mid(u[2]).sqrt()];
            let rho: Vec<Rational> = rho_f.iter().map(|&v| Rational::from_f64(v)).collect::<Option<_>>()?;
            let rho = [rho[0].clone(), rho[1].clone(), rho[2].clone()];
            // The box spanned by u and rho'^2: DV of the region's sign on it.
            let span: Vec<F64I> = (0..3)
                .map(|i| {
                    let w = F64I::from_rational(&Rational::from(&rho[i] * &rho[i]));
                    F64I::new(u[i].lo.min(w.lo), u[i].hi.max(w.hi))
                })
                .collect();
            let bridged = sign(dvc.eval_best(&span)) == Some(r.characteristic_sign);
            let res = solve_with_system(sys, &rho, &SolveOptions::default());
            let checkable = res.certificate.as_ref().is_some_and(|c| !matches!(c, crate::cert::DkpCert::Search(s) if s.tree.len() > crate::verify::dkp::MAX_TREE_TOKENS));
            let count = (bridged && res.status == Status::Certified && checkable).then_some(res.real_solutions / 2);
            let proof = count.and(res.certificate).map(|c| (rho, c));
            Some((r.id, rho_f, count, proof))
        })
        .collect();
    for (id, rho, count, proof) in solved {
        out[id].rho = rho;
        out[id].dkp_poses = count;
        out[id].proof = proof;
    }
    (out, region)
}

/// Draws the certified regions (cells of the chart (s, t), `region` as returned by
/// [`certified_regions`]): 8 poses red, 4 blue, 0 light grey, counted but other or uncounted
/// regions yellow, uncertified cells (the curves D_s = 0, K_s = 0 and their neighbourhoods)
/// dark grey; det A < 0 regions lighter.
pub fn plot_certified_regions(file: &std::path::Path, om: Om, z0: &Rational, regions: &[CertifiedRegion], region: &[usize], n: usize) -> Result<(), String> {
    use plotters::prelude::*;
    let e = |x: &dyn std::fmt::Display| format!("plot {}: {x}", file.display());
    let root = SVGBackend::new(file, (620, 660)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (head, body) = root.split_vertically(40);
    head.draw(&Text::new(format!("{om} slice z = {z0}: certified basic regions (red 8 poses, blue 4; light: det A < 0; dark grey: uncertified)"), (8, 12), ("sans-serif", 12))).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&body).margin(8).x_label_area_size(28).y_label_area_size(36).build_cartesian_2d(-1.0f64..1.0f64, -1.0f64..1.0f64).map_err(|x| e(&x))?;
    chart.configure_mesh().disable_mesh().x_desc("s (stereographic)").y_desc("t").draw().map_err(|x| e(&x))?;
    let h = 2.0 / n as f64;
    let colour = |c: usize| -> Option<RGBColor> {
        let (j, k) = (c / n, c % n);
        let (s, t) = (-1.0 + h * (j as f64 + 0.5), -1.0 + h * (k as f64 + 0.5));
        if s * s + t * t >= 1.0 {
            return None;
        }
        let Some(r) = regions.get(region[c]) else { return Some(RGBColor(110, 110, 110)) };
        let pos = r.det_a_sign > 0;
        Some(match (r.dkp_poses, pos) {
            (Some(8), true) => RGBColor(215, 40, 40),
            (Some(8), false) => RGBColor(245, 160, 160),
            (Some(4), true) => RGBColor(40, 90, 210),
            (Some(4), false) => RGBColor(160, 185, 245),
            (Some(0), _) => RGBColor(225, 225, 225),
            _ => RGBColor(235, 200, 40),
        })
    };
    let mut rects = Vec::new();
    for j in 0..n {
        let mut k = 0;
        while k < n {
            let c0 = colour(j * n + k);
            let mut k1 = k + 1;
            while k1 < n && colour(j * n + k1) == c0 {
                k1 += 1;
            }
            if let Some(c) = c0 {
                rects.push(Rectangle::new([(-1.0 + h * j as f64, -1.0 + h * k as f64), (-1.0 + h * (j + 1) as f64, -1.0 + h * k1 as f64)], c.filled()));
            }
            k = k1;
        }
    }
    chart.draw_series(rects).map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    Ok(())
}
