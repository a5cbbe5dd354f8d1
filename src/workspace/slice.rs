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
//! elimination, equal to `elim::discriminant_variety`'s result; tests/elim_dv_exact.rs checks that).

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
