//! Existence and uniqueness of a DKP solution in a small box of the projection space
//! (Krawczyk test on the reduced 3x3 system), so that a path certificate can prove that its
//! named waypoints are (boxes around) true solutions of the same joint position.
//!
//! Reduced system: G(z, q2, q3) = F(lift(z, q2, q3)) - (a, b, c) with the chart coordinate
//! w = sqrt(1 - q2^2 - q3^2) > 0 and a = rho1^2, b = (rho2^2 + rho3^2)/2,
//! c = (rho2^2 - rho3^2) sqrt3 / 6. Its Jacobian is dF/dx_j + dF/dw dw/dx_j with dw/dz = 0,
//! dw/dq_k = -q_k / w. If K(X) = m - Y G(m) + (I - Y J(X))(X - m) lies in the interior of X,
//! X holds exactly one zero of G (Krawczyk), i.e. exactly one pose in the chart.
//! f64 intervals here; the checker (`verify::path`) redoes it with MPFR intervals.

use super::lift::{lift_box, proj_indices, Proj};
use crate::interval::{CompiledPoly, Interval, F64I};
use crate::robot::{params, DkpSystem};
use rug::Rational;

/// The reduced system with compiled F_i and their partial derivatives.
pub struct ReducedSystem {
    om: crate::robot::Om,
    f: Vec<CompiledPoly<F64I>>,
    /// df[i][v]: d F_i / d unknown v.
    df: Vec<Vec<CompiledPoly<F64I>>>,
    rhs: [F64I; 3],
}

impl ReducedSystem {
    pub fn new(sys: &DkpSystem, rho: &[Rational; 3]) -> ReducedSystem {
        let p = params(rho);
        let sqrt3 = F64I::point(3.0).sqrt().expect("3 > 0");
        let c = F64I::from_rational(&p.d).mul(sqrt3).div_pos(6.0);
        ReducedSystem {
            om: sys.om,
            f: sys.f.iter().map(|q| CompiledPoly::new(q, &())).collect(),
            df: sys.f.iter().map(|q| (0..4).map(|v| CompiledPoly::partial(q, v, &())).collect()).collect(),
            rhs: [F64I::from_rational(&p.a), F64I::from_rational(&p.b), c],
        }
    }

    /// G over a projection box.
    pub fn g(&self, x: &[F64I; 3]) -> Option<[F64I; 3]> {
        let u = lift_box(self.om, x, &())?;
        Some(std::array::from_fn(|i| self.f[i].eval(&u).sub(self.rhs[i])))
    }

    /// The interval Jacobian of G over a projection box (needs w > 0 on the box).
    pub fn jac(&self, x: &[F64I; 3]) -> Option<[[F64I; 3]; 3]> {
        let u = lift_box(self.om, x, &())?;
        let (idx, wi) = proj_indices(self.om);
        if !u[wi].is_positive() {
            return None;
        }
        let dw = [F64I::ZERO, x[1].neg().div(&u[wi])?, x[2].neg().div(&u[wi])?];
        Some(std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let direct = self.df[i][idx[j]].eval(&u);
                let through_w = self.df[i][wi].eval(&u).mul(dw[j]);
                direct.add(through_w)
            })
        }))
    }

    /// A few f64 Newton steps from `x` (not certified; only moves the centre of the box).
    pub fn newton(&self, x: &Proj, steps: usize) -> Proj {
        let mut x = *x;
        for _ in 0..steps {
            let pt = x.map(F64I::point);
            let (Some(g), Some(j)) = (self.g(&pt), self.jac(&pt)) else { break };
            let jm: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|k| j[i][k].mid()));
            let Some(y) = inverse3(&jm) else { break };
            let gm: [f64; 3] = std::array::from_fn(|i| g[i].mid());
            for i in 0..3 {
                x[i] -= (0..3).map(|k| y[i][k] * gm[k]).sum::<f64>();
            }
        }
        x
    }

    /// Krawczyk test on the box centre +- radius (per coordinate); true when it proves exactly
    /// one zero in the box.
    pub fn krawczyk(&self, center: &Proj, radius: f64) -> bool {
        let x: [F64I; 3] = std::array::from_fn(|k| F64I::new(center[k] - radius, center[k] + radius));
        // The box endpoints are rounded: recompute the exact box from them (they are what is
        // recorded), with its own midpoint.
        let m: [F64I; 3] = std::array::from_fn(|k| F64I::point(x[k].mid()));
        let (Some(gm), Some(jx), Some(jm)) = (self.g(&m), self.jac(&x), self.jac(&m)) else { return false };
        let jmm: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|k| jm[i][k].mid()));
        let Some(y) = inverse3(&jmm) else { return false };
        for i in 0..3 {
            let mut k = m[i];
            for l in 0..3 {
                k = k.sub(F64I::point(y[i][l]).mul(gm[l]));
            }
            for j in 0..3 {
                let mut e = if i == j { F64I::ONE } else { F64I::ZERO };
                for l in 0..3 {
                    e = e.sub(F64I::point(y[i][l]).mul(jx[l][j]));
                }
                k = k.add(e.mul(x[j].sub(m[j])));
            }
            if !k.interior_of(x[i]) {
                return false;
            }
        }
        true
    }

    /// A box around (a refinement of) `approx` that passes the Krawczyk test: (centre, radius).
    pub fn isolating_box(&self, approx: &Proj) -> Option<(Proj, f64)> {
        let c = self.newton(approx, 8);
        for e in [-40, -36, -32, -28, -24, -20, -16] {
            let r = (2f64).powi(e);
            if self.krawczyk(&c, r) {
                return Some((c, r));
            }
        }
        None
    }
}

/// Inverse of a 3x3 f64 matrix by cofactors; `None` when (nearly) singular.
pub fn inverse3(m: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let c = |i: usize, j: usize| {
        let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
        let (j1, j2) = ((j + 1) % 3, (j + 2) % 3);
        m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]
    };
    let det = m[0][0] * c(0, 0) + m[0][1] * c(0, 1) + m[0][2] * c(0, 2);
    if !(det.abs() > 1e-300) || !det.is_finite() {
        return None;
    }
    Some(std::array::from_fn(|i| std::array::from_fn(|j| c(j, i) / det)))
}
