//! The paper's projection coordinates (z, q2, q3) and the lift back to the unknowns of an
//! operation mode: the remaining quaternion coordinate is the chart coordinate
//! w = +sqrt(1 - q2^2 - q3^2) (q4 in OM1, q1 in OM2), so every point of the open unit disk
//! q2^2 + q3^2 < 1 is the chart representative of exactly one pose, and det A = sign D there.

use crate::interval::{Interval, F64I};
use crate::robot::Om;

/// A point of the projection space: (z, q2, q3).
pub type Proj = [f64; 3];

/// Indices, in the unknowns of `om`, of (z, q2, q3) and of the chart coordinate w.
pub fn proj_indices(om: Om) -> ([usize; 3], usize) {
    match om {
        Om::One => ([0, 1, 2], 3),
        Om::Two => ([0, 2, 3], 1),
    }
}

/// The unknowns of `om` at a projection point (f64, not certified); `None` outside the closed
/// unit disk.
pub fn lift_f64(om: Om, p: &Proj) -> Option<[f64; 4]> {
    let r = 1.0 - p[1] * p[1] - p[2] * p[2];
    if !(r >= 0.0) {
        return None;
    }
    let (idx, w) = proj_indices(om);
    let mut u = [0.0; 4];
    for k in 0..3 {
        u[idx[k]] = p[k];
    }
    u[w] = r.sqrt();
    Some(u)
}

/// The projection of unknowns (chart representative assumed).
pub fn project(om: Om, u: &[f64; 4]) -> Proj {
    let (idx, _) = proj_indices(om);
    [u[idx[0]], u[idx[1]], u[idx[2]]]
}

/// An interval box of the unknowns that holds the lift of every point of the projection box
/// `p` that lies in the closed unit disk: W = sqrt(1 - Q2^2 - Q3^2) with outward rounding.
/// `None` when the box misses the disk entirely.
pub fn lift_box<I: Interval>(om: Om, p: &[I; 3], ctx: &I::Ctx) -> Option<[I; 4]> {
    let r = I::one(ctx).sub(&p[1].sqr()).sub(&p[2].sqr());
    let w = r.sqrt()?;
    let (idx, wi) = proj_indices(om);
    let mut u: [I; 4] = std::array::from_fn(|_| I::zero(ctx));
    for k in 0..3 {
        u[idx[k]] = p[k].clone();
    }
    u[wi] = w;
    Some(u)
}

/// The f64-interval projection box of the straight segment a + t (b - a), t in [t0, t1]
/// (each coordinate enclosed with outward rounding; t0, t1 exact).
pub fn segment_box(a: &Proj, b: &Proj, t0: f64, t1: f64) -> [F64I; 3] {
    let t = F64I::new(t0, t1);
    std::array::from_fn(|k| {
        let ak = F64I::point(a[k]);
        ak.add(t.mul(F64I::point(b[k]).sub(ak)))
    })
}

/// The f64 point a + t (b - a) (not certified).
pub fn segment_point(a: &Proj, b: &Proj, t: f64) -> Proj {
    std::array::from_fn(|k| a[k] + t * (b[k] - a[k]))
}
