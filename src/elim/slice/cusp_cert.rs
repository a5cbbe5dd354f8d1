//! Interval certification of the real triple point above a slice cusp (Krawczyk test).
//!
//! At the triple point x* of the fibre over a cusp the square DKP system {F = p, N = 0} is
//! singular, so a Krawczyk test on it cannot succeed. Instead we certify a regular root of the
//! *cusp system* in the unknowns x = (z, y1, y2, y3), with rho1^2 = a fixed:
//!   G = (F1 - a, N, D, kappa),   kappa = grad D . k,   k = column j of adj(J),
//! J the Jacobian of (F1, F2, F3, N). On V (D = det J = 0) J adj(J) = 0, so k spans ker J where
//! J has rank 3; kappa = 0 says that k is tangent to the curve C_a = V n {F1 = a}, i.e. that the
//! map (F2, F3) restricted to C_a has zero differential at x*: the fibre over F(x*) has a
//! solution of multiplicity >= 3 (the cusp condition of model.md).
//!
//! Krawczyk: for a box X, midpoint m, Y ~ J_G(m)^-1 (f64), if
//!   K = m - Y G(m) + (I - Y J_G(X)) (X - m)  lies in the interior of X
//! then G has exactly one zero in X and J_G is nonsingular there (so dN, dD, dF1 are
//! independent: C_a is smooth at x*). All evaluations are MPFR intervals (128 bits, outward).
//! We also check that some entry of k excludes 0 on X (the kernel vector is not zero) and
//! enclose u2 = F2 + sqrt3 F3, u3 = F2 - sqrt3 F3 on X.
//!
//! Proven when `inside_cusp_box`: a real pose x* of V (a real singular pose) exists with
//! rho1^2 = a, the fibre over F(x*) has a solution of multiplicity >= 3 at x*, and (u2, u3)(x*)
//! lies in a box I2 x I3 in which the cusp (alpha, beta) is the only pair of roots of gx, gy
//! (the polynomials whose roots contain the coordinates of every singular point of the slice;
//! checked exactly by root isolation). Not proven: that F(x*) equals (alpha, beta), i.e. that
//! the image of this degenerate pose is a singular point of the slice curve (F(x*) is on the
//! curve by the membership proof; a smooth point of the curve in the box with a degenerate
//! preimage is not excluded by this test alone).

use crate::interval::{eval_natural, MpfrI, Prec};
use crate::interval::Interval;
use crate::poly::MPoly;
use crate::robot::DkpSystem;
use crate::roots::algebraic::{real_roots_in, AlgebraicReal};
use crate::verify::cusp_tubes::invert as invert4;
use rug::Rational;
use std::cmp::Ordering;

/// [lo, hi] contains the algebraic number and no other root of its defining polynomial.
fn isolates(lo: f64, hi: f64, r: &AlgebraicReal) -> bool {
    let (Some(l), Some(h)) = (Rational::from_f64(lo), Rational::from_f64(hi)) else { return false };
    let mut r = r.clone();
    real_roots_in(&r.defining_poly(), &l, &h).len() == 1 && r.cmp_rational(&l) == Ordering::Greater && r.cmp_rational(&h) == Ordering::Less
}

/// A certified real triple point above a cusp.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CertifiedCuspPose {
    /// Krawczyk box in (z, y1, y2, y3): [lo, hi] per coordinate (decimal f64 bounds).
    pub x_box: Vec<[f64; 2]>,
    /// Enclosures of u2 and u3 = F2 +- sqrt3 F3 over the box.
    pub u2: [f64; 2],
    pub u3: [f64; 2],
    /// Column of adj(J) used as the kernel vector.
    pub kernel_column: usize,
    /// The u2 (u3) enclosure contains the cusp's coordinate and no other root of its defining
    /// polynomial gx (gy), whose roots include the coordinates of all singular points: exact.
    pub inside_cusp_box: bool,
}

const CTX: Prec = Prec(128);

/// Column j of adj(J), the kernel vector on D = 0 (the checker's construction, shared).
pub use crate::verify::cusp_tubes::kernel_column;

fn eval_f64(p: &MPoly, x: &[f64; 4]) -> f64 {
    p.terms().map(|(e, c)| c.to_f64() * e.iter().zip(x).map(|(&k, &v)| v.powi(k as i32)).product::<f64>()).sum()
}

fn solve4(a: [[f64; 4]; 4], b: [f64; 4]) -> Option<[f64; 4]> {
    let inv = invert4(a)?;
    Some(std::array::from_fn(|i| (0..4).map(|j| inv[i][j] * b[j]).sum()))
}


/// Certifies the triple point near `start` (a real point of V above the cusp, e.g. from
/// `preimage`), for rho1^2 = `a`; `cusp_box` is the cusp's isolating box in (u2, u3).
pub fn certify_cusp_pose(
    sys: &DkpSystem,
    a: &Rational,
    start: [f64; 4],
    cusp: (&AlgebraicReal, &AlgebraicReal),
) -> Option<CertifiedCuspPose> {
    // kernel columns, largest at the start point first
    let cols: Vec<Vec<MPoly>> = (0..4).map(|j| kernel_column(sys, j)).collect();
    let norm = |c: &Vec<MPoly>| c.iter().map(|p| eval_f64(p, &start).abs()).fold(0.0, f64::max);
    let mut order: Vec<usize> = (0..4).collect();
    order.sort_by(|&x, &y| norm(&cols[y]).total_cmp(&norm(&cols[x])));
    order.into_iter().find_map(|j| certify_with_column(sys, a, start, cusp, j, &cols[j]))
}

fn certify_with_column(
    sys: &DkpSystem,
    a: &Rational,
    start: [f64; 4],
    cusp: (&AlgebraicReal, &AlgebraicReal),
    j: usize,
    k: &[MPoly],
) -> Option<CertifiedCuspPose> {
    if std::env::var("RPS3_DEBUG_CUSPS").is_ok() {
        eprintln!("cusp_cert: column {j}, start {start:?}");
    }
    let grad_d: Vec<MPoly> = (0..4).map(|v| sys.jac_det.derivative(v)).collect();
    let kappa = grad_d.iter().zip(k).fold(MPoly::zero(4), |acc, (g, kv)| &acc + &(g * kv));
    let g = [&sys.f[0] - &MPoly::constant(4, a.clone()), sys.n.clone(), sys.jac_det.clone(), kappa];
    let jg: Vec<Vec<MPoly>> = g.iter().map(|p| (0..4).map(|v| p.derivative(v)).collect()).collect();
    // Newton in f64
    let mut x = start;
    for _ in 0..30 {
        let gv: [f64; 4] = std::array::from_fn(|i| eval_f64(&g[i], &x));
        let jm: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|v| eval_f64(&jg[i][v], &x)));
        let dx = solve4(jm, gv)?;
        for i in 0..4 {
            x[i] -= dx[i];
        }
        if dx.iter().map(|d| d.abs()).fold(0.0, f64::max) < 1e-15 {
            break;
        }
    }
    let jm: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|v| eval_f64(&jg[i][v], &x)));
    let y = invert4(jm)?;
    let m: Vec<Rational> = x.iter().map(|&v| Rational::from_f64(v)).collect::<Option<_>>()?;
    let mi: Vec<MpfrI> = m.iter().map(|r| <MpfrI as Interval>::from_rational(r, &CTX)).collect();
    let gm: Vec<MpfrI> = g.iter().map(|p| eval_natural(p, &mi, &CTX)).collect();
    for r in [1e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10] {
        let xb: Vec<MpfrI> = m
            .iter()
            .map(|c| {
                let rad = Rational::from_f64(r * (1.0 + c.to_f64().abs())).unwrap_or_default();
                <MpfrI as Interval>::from_rational_bounds(&Rational::from(c - &rad), &Rational::from(c + &rad), &CTX)
            })
            .collect();
        let jx: Vec<Vec<MpfrI>> = jg.iter().map(|row| row.iter().map(|p| eval_natural(p, &xb, &CTX)).collect()).collect();
        let yi: Vec<Vec<MpfrI>> =
            y.iter().map(|row| row.iter().map(|&v| <MpfrI as Interval>::from_rational(&Rational::from_f64(v).unwrap_or_default(), &CTX)).collect()).collect();
        let dxb: Vec<MpfrI> = xb.iter().zip(&mi).map(|(b, c)| b.sub(c)).collect();
        let mut inside = true;
        for i in 0..4 {
            let mut ki = mi[i].clone();
            for l in 0..4 {
                ki = ki.sub(&yi[i][l].mul(&gm[l]));
            }
            for l in 0..4 {
                // (I - Y J)_{il}
                let mut c = if i == l { <MpfrI as Interval>::one(&CTX) } else { <MpfrI as Interval>::zero(&CTX) };
                for t in 0..4 {
                    c = c.sub(&yi[i][t].mul(&jx[t][l]));
                }
                ki = ki.add(&c.mul(&dxb[l]));
            }
            let (kl, kh) = (ki.to_f64i().lo, ki.to_f64i().hi);
            let (xl, xh) = (xb[i].to_f64i().lo, xb[i].to_f64i().hi);
            // interior, conservatively through f64 outward enclosures
            if !(kl > xl && kh < xh) {
                inside = false;
                break;
            }
        }
        if !inside {
            continue;
        }
        let kernel_nonzero = k.iter().any(|p| {
            let v = eval_natural(p, &xb, &CTX).to_f64i();
            v.lo > 0.0 || v.hi < 0.0
        });
        if !kernel_nonzero {
            return None;
        }
        // sqrt3 enclosure, checked exactly
        let (s_lo, s_hi) = (Rational::from_f64(1.7320508075688772).unwrap_or_default(), Rational::from_f64(1.7320508075688774).unwrap_or_default());
        let s_lo = if Rational::from(&s_lo * &s_lo) < 3 { s_lo } else { Rational::from((17, 10)) };
        let s_hi = if Rational::from(&s_hi * &s_hi) > 3 { s_hi } else { Rational::from((7, 4)) };
        let s3 = <MpfrI as Interval>::from_rational_bounds(&s_lo, &s_hi, &CTX);
        let f2 = eval_natural(&sys.f[1], &xb, &CTX);
        let f3 = eval_natural(&sys.f[2], &xb, &CTX);
        let u2 = f2.add(&s3.mul(&f3)).to_f64i();
        let u3 = f2.sub(&s3.mul(&f3)).to_f64i();
        let inside_cusp_box = isolates(u2.lo, u2.hi, cusp.0) && isolates(u3.lo, u3.hi, cusp.1);
        return Some(CertifiedCuspPose {
            x_box: xb.iter().map(|b| [b.to_f64i().lo, b.to_f64i().hi]).collect(),
            u2: [u2.lo, u2.hi],
            u3: [u3.lo, u3.hi],
            kernel_column: j,
            inside_cusp_box,
        });
    }
    None
}
