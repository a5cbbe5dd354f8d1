//! The Krawczyk existence and uniqueness test on f64 interval boxes.
//!
//! K(X) = y - Y f(y) + (I - Y J(X)) (X - y), with y in X and Y any real matrix (here the f64
//! inverse of J(y)). If K(X) lies in the interior of X, X holds exactly one zero of f (Krawczyk
//! 1969, Moore 1977; uniqueness needs the interior inclusion, which also makes every J in J(X)
//! nonsingular). Y and y are plain floats: only the interval evaluation decides.

use super::compiled::{Box4, PointPowers, PowerTable, NV};
use super::linalg::{inverse, Mat4};
use super::system::SearchSystem;
use crate::interval::F64I;

/// What a successful test used, written into certificates so that a checker can redo it.
#[derive(Clone, Debug, PartialEq)]
pub struct KrawczykData {
    pub center: [f64; NV],
    pub precond: Mat4,
}

/// The f64 Jacobian of the square system at a point.
pub fn jacobian_at(sys: &SearchSystem, x: &[f64; NV]) -> Mat4 {
    let pp = PointPowers::new(x);
    let mut m = [[0.0; NV]; NV];
    for i in 0..NV {
        for j in 0..NV {
            m[i][j] = sys.jac[sys.kraw[i]][j].eval_f64_with(&pp);
        }
    }
    m
}

/// The f64 residual of the square system at a point.
pub fn residual_at(sys: &SearchSystem, x: &[f64; NV]) -> [f64; NV] {
    let pp = PointPowers::new(x);
    let mut r = [0.0; NV];
    for i in 0..NV {
        r[i] = sys.eqs[sys.kraw[i]].eval_f64_with(&pp);
    }
    r
}

/// The Krawczyk operator K(X) for the given center and preconditioner.
pub fn krawczyk_image(sys: &SearchSystem, bx: &Box4, data: &KrawczykData) -> Box4 {
    let pt_x = PowerTable::new(bx, &sys.maxdeg);
    krawczyk_image_with(sys, bx, data, &interval_jacobian(sys, &pt_x))
}

/// The interval Jacobian of the square system over the box whose powers are `pt`.
pub fn interval_jacobian(sys: &SearchSystem, pt: &PowerTable) -> [[F64I; NV]; NV] {
    let mut jx = [[F64I::ZERO; NV]; NV];
    for i in 0..NV {
        for j in 0..NV {
            jx[i][j] = sys.jac[sys.kraw[i]][j].eval(pt);
        }
    }
    jx
}

/// K(X) given the interval Jacobian J(X).
pub fn krawczyk_image_with(sys: &SearchSystem, bx: &Box4, data: &KrawczykData, jx: &[[F64I; NV]; NV]) -> Box4 {
    image_from(bx, data, jx, &values_at(sys, &data.center))
}

/// K(X) = y - Y f(y) + (I - Y J(X)) (X - y) from f(y) and J(X).
fn image_from(bx: &Box4, data: &KrawczykData, jx: &[[F64I; NV]; NV], fy: &[F64I; NV]) -> Box4 {
    let y = data.center;
    let yy = &data.precond;
    let mut k = [F64I::ZERO; NV];
    for i in 0..NV {
        // y_i - sum_k Y_ik f_k(y)
        let mut acc = F64I::point(y[i]);
        for kk in 0..NV {
            acc = acc.sub(fy[kk].scale(yy[i][kk]));
        }
        // + sum_j (delta_ij - sum_k Y_ik J_kj(X)) (X_j - y_j)
        for j in 0..NV {
            let mut m = if i == j { F64I::ONE } else { F64I::ZERO };
            for kk in 0..NV {
                m = m.sub(jx[kk][j].scale(yy[i][kk]));
            }
            acc = acc.add(m.mul(bx[j].sub(F64I::point(y[j]))));
        }
        k[i] = acc;
    }
    k
}

/// What the Krawczyk operator says about a box.
#[derive(Clone, Debug, PartialEq)]
pub enum KrawczykVerdict {
    /// K(X) lies in the interior of X: exactly one solution in X.
    Unique,
    /// K(X) misses X in coordinate `row`: no solution in X.
    Empty { row: usize },
    Unknown,
}

/// The preconditioner rounded to 12 significant bits: short exact dyadic rationals in
/// certificates (any matrix is a valid preconditioner; 12 bits keep I - Y J(y) near 2^-12, far
/// below the spread of J over the boxes where it is used).
pub fn short_preconditioner(y: &Mat4) -> Mat4 {
    std::array::from_fn(|i| std::array::from_fn(|j| round_bits(y[i][j], 12)))
}

/// `x` rounded to `bits` significant bits (exact dyadic result).
fn round_bits(x: f64, bits: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let e = x.abs().log2().floor() as i32;
    let scale = 2f64.powi(bits - 1 - e);
    (x * scale).round() / scale
}

/// The values of the Krawczyk system at a point, as thin intervals (outward rounded).
pub fn values_at(sys: &SearchSystem, y: &[f64; NV]) -> [F64I; NV] {
    let ybox: Box4 = std::array::from_fn(|d| F64I::point(y[d]));
    let pt_y = PowerTable::new(&ybox, &sys.maxdeg);
    std::array::from_fn(|i| sys.eqs[sys.kraw[i]].eval(&pt_y))
}

/// Classifies `bx` with center y (a point of the box), f(y) enclosed by `fy`, J(X) = `jx`, and
/// Y = mid(J(X))^-1 rounded to 12 bits (the midpoint-radius choice: no point Jacobian needed).
pub fn classify_at(bx: &Box4, jx: &[[F64I; NV]; NV], center: [f64; NV], fy: &[F64I; NV]) -> Option<(KrawczykData, KrawczykVerdict)> {
    let mid: Mat4 = std::array::from_fn(|i| std::array::from_fn(|j| jx[i][j].mid()));
    let precond = short_preconditioner(&inverse(&mid)?);
    let data = KrawczykData { center, precond };
    let k = image_from(bx, &data, jx, fy);
    let verdict = if (0..NV).all(|i| k[i].interior_of(bx[i])) {
        KrawczykVerdict::Unique
    } else if let Some(row) = (0..NV).find(|&i| k[i].hi < bx[i].lo || k[i].lo > bx[i].hi) {
        KrawczykVerdict::Empty { row }
    } else {
        KrawczykVerdict::Unknown
    };
    Some((data, verdict))
}

/// Runs the test with y = mid(X) and Y = J(y)^-1; `Some` when X provably holds exactly one zero.
pub fn krawczyk_test(sys: &SearchSystem, bx: &Box4) -> Option<KrawczykData> {
    let center = [bx[0].mid(), bx[1].mid(), bx[2].mid(), bx[3].mid()];
    let precond = inverse(&jacobian_at(sys, &center))?;
    let data = KrawczykData { center, precond };
    let k = krawczyk_image(sys, bx, &data);
    if (0..NV).all(|i| k[i].interior_of(bx[i])) { Some(data) } else { None }
}

/// A few Newton steps in plain f64 from `x0`; the end point if the steps converged.
pub fn newton(sys: &SearchSystem, x0: [f64; NV], steps: usize) -> Option<[f64; NV]> {
    let mut x = x0;
    for _ in 0..steps {
        let inv = inverse(&jacobian_at(sys, &x))?;
        let r = residual_at(sys, &x);
        let dx = super::linalg::mat_vec(&inv, &r);
        let mut n = 0.0f64;
        for i in 0..NV {
            x[i] -= dx[i];
            n = n.max(dx[i].abs());
        }
        if !x.iter().all(|v| v.is_finite()) || x.iter().any(|v| v.abs() > 1e6) {
            return None;
        }
        if n < 1e-13 {
            return Some(x);
        }
    }
    let r = residual_at(sys, &x);
    if r.iter().all(|v| v.abs() < 1e-9) { Some(x) } else { None }
}
