//! Independent checker of `rps3/cusp-tubes/1` certificates (see `cert::cusp_tubes` for what a
//! tube proves). Nothing is read on trust:
//! 1. the cusp system G = (F1 - u1, N, D, grad D . k) is rebuilt from (g, h, om) by the robot
//!    model, k the tube's column of adj(J) (3 x 3 minors computed here);
//! 2. every box: the Krawczyk test with u1 as an interval parameter, K(X, U1) in the interior of
//!    X, evaluated with outward f64 intervals at the file's point (inside X, checked) with the
//!    f64 inverse of J_G there as preconditioner (computed here; any matrix is sound, the test
//!    decides); some entry of k excludes 0 on X;
//! 3. every link: the u1-intervals of consecutive boxes share their end, and a point Krawczyk
//!    test at that u1 succeeds in the intersection of the two x-boxes;
//! 4. the claim: per tube, the u1 range and box count are the boxes', and the stated u2 and u3
//!    hulls contain the enclosures of F2 +- sqrt3 F3 over every box (sqrt3 enclosed by two
//!    f64 values whose squares are checked exactly).

use super::VerifyError;
use crate::cert::cusp_tubes::{CuspTube, CuspTubesCertificate, TubeBox, CUSP_TUBES_SCHEMA};
use crate::interval::{eval_best, eval_natural, Interval, F64I};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;
use serde_json::Value;

/// Most tubes and boxes in one certificate (the committed ones: a few hundred boxes).
pub const MAX_TUBES: usize = 64;
pub const MAX_BOXES: usize = 200_000;

fn mal(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn inv(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

/// The cusp system of one kernel column, with its Jacobian (u1 enters G only as F1 - u1).
pub struct CuspSystem {
    /// (F1, N, D, kappa): G = this minus (u1, 0, 0, 0).
    pub g: [MPoly; 4],
    pub jac: Vec<Vec<MPoly>>,
    /// The kernel vector k (column of adj(J)).
    pub k: Vec<MPoly>,
    /// F2 and F3, for u2, u3 = F2 +- sqrt3 F3.
    pub f2: MPoly,
    pub f3: MPoly,
}

fn det3(m: &[[MPoly; 3]; 3]) -> MPoly {
    let t = |a: &MPoly, b: &MPoly, c: &MPoly, d: &MPoly| &(a * b) - &(c * d);
    let c0 = &m[0][0] * &t(&m[1][1], &m[2][2], &m[1][2], &m[2][1]);
    let c1 = &m[0][1] * &t(&m[1][0], &m[2][2], &m[1][2], &m[2][0]);
    let c2 = &m[0][2] * &t(&m[1][0], &m[2][1], &m[1][1], &m[2][0]);
    &(&c0 - &c1) + &c2
}

/// Column `column` of adj(J), J the Jacobian of (F1, F2, F3, N): entry i is
/// (-1)^(i + column) det(J without row `column` and column i). On D = 0 it spans ker J where J
/// has rank 3.
pub fn kernel_column(sys: &crate::robot::DkpSystem, column: usize) -> Vec<MPoly> {
    let rows = [&sys.f[0], &sys.f[1], &sys.f[2], &sys.n];
    let jac: Vec<Vec<MPoly>> = rows.iter().map(|p| (0..4).map(|v| p.derivative(v)).collect()).collect();
    (0..4)
        .map(|i| {
            let rs: Vec<usize> = (0..4).filter(|&r| r != column).collect();
            let cs: Vec<usize> = (0..4).filter(|&c| c != i).collect();
            let m: [[MPoly; 3]; 3] = std::array::from_fn(|a| std::array::from_fn(|b| jac[rs[a]][cs[b]].clone()));
            let d = det3(&m);
            if (i + column) % 2 == 1 {
                -d
            } else {
                d
            }
        })
        .collect()
}

impl CuspSystem {
    /// G for the design and mode, with k = column `column` of adj(J) ([`kernel_column`]).
    pub fn new(design: &Design, om: Om, column: usize) -> CuspSystem {
        let sys = dkp_system(design, om);
        let k = kernel_column(&sys, column);
        let kappa = (0..4).fold(MPoly::zero(4), |acc, v| &acc + &(&sys.jac_det.derivative(v) * &k[v]));
        let g = [sys.f[0].clone(), sys.n.clone(), sys.jac_det.clone(), kappa];
        let jac_g: Vec<Vec<MPoly>> = g.iter().map(|p| (0..4).map(|v| p.derivative(v)).collect()).collect();
        CuspSystem { g, jac: jac_g, k, f2: sys.f[1].clone(), f3: sys.f[2].clone() }
    }

    /// The preconditioner at m: the inverse of J_G(m) in plain f64 (it only guides; None when
    /// the elimination meets a zero pivot).
    pub fn preconditioner(&self, m: &[f64; 4]) -> Option<[[f64; 4]; 4]> {
        let mi: Vec<F64I> = m.iter().map(|&v| F64I::point(v)).collect();
        let a: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| eval_natural(&self.jac[i][j], &mi, &()).mid()));
        invert(a)
    }

    /// The Krawczyk test K(X, U1) in the interior of X, at the point `m` (which must lie in X)
    /// with the preconditioner at m: proves that for every u1 in `u1` exactly one zero of G
    /// lies in X, and that J_G is nonsingular on X.
    pub fn krawczyk(&self, x: &[F64I; 4], u1: F64I, m: &[f64; 4]) -> bool {
        if (0..4).any(|i| !(x[i].lo <= m[i] && m[i] <= x[i].hi)) {
            return false;
        }
        let Some(y) = self.preconditioner(m) else { return false };
        let mi: Vec<F64I> = m.iter().map(|&v| F64I::point(v)).collect();
        let mut gm: Vec<F64I> = self.g.iter().map(|p| eval_natural(p, &mi, &())).collect();
        gm[0] = gm[0].sub(u1);
        // the intersection of the natural and centred forms: the centred one is what makes wide
        // boxes pass (its error is quadratic in the width)
        let jx: Vec<Vec<F64I>> = self.jac.iter().map(|row| row.iter().map(|p| eval_best(p, &x[..], &())).collect()).collect();
        (0..4).all(|i| {
            let mut ki = mi[i];
            for l in 0..4 {
                ki = ki.sub(F64I::point(y[i][l]).mul(gm[l]));
            }
            for l in 0..4 {
                let mut c = if i == l { F64I::ONE } else { F64I::ZERO };
                for t in 0..4 {
                    c = c.sub(F64I::point(y[i][t]).mul(jx[t][l]));
                }
                ki = ki.add(c.mul(x[l].sub(mi[l])));
            }
            ki.lo > x[i].lo && ki.hi < x[i].hi
        })
    }

    /// Whether some entry of the kernel vector excludes 0 on X.
    pub fn kernel_nonzero(&self, x: &[F64I; 4]) -> bool {
        self.k.iter().any(|p| eval_natural(p, &x[..], &()).certified_sign().is_some_and(|s| s != 0))
    }

    /// Enclosures of u2 = F2 + sqrt3 F3 and u3 = F2 - sqrt3 F3 over X.
    pub fn u23(&self, x: &[F64I; 4]) -> (F64I, F64I) {
        let (f2, f3) = (eval_natural(&self.f2, &x[..], &()), eval_natural(&self.f3, &x[..], &()));
        let s3 = sqrt3();
        (f2.add(s3.mul(f3)), f2.sub(s3.mul(f3)))
    }
}

/// Inverse of a 4 x 4 matrix by Gauss-Jordan with partial pivoting, plain f64 (a guide: the
/// Krawczyk test is sound for any matrix).
pub fn invert(mut a: [[f64; 4]; 4]) -> Option<[[f64; 4]; 4]> {
    let mut inv = [[0.0; 4]; 4];
    for (i, row) in inv.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for c in 0..4 {
        let p = (c..4).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if !(a[p][c].abs() > 1e-300) {
            return None;
        }
        a.swap(c, p);
        inv.swap(c, p);
        let d = a[c][c];
        for j in 0..4 {
            a[c][j] /= d;
            inv[c][j] /= d;
        }
        for r in 0..4 {
            if r != c {
                let f = a[r][c];
                for j in 0..4 {
                    a[r][j] -= f * a[c][j];
                    inv[r][j] -= f * inv[c][j];
                }
            }
        }
    }
    inv.iter().flatten().all(|v| v.is_finite()).then_some(inv)
}

/// [lo, hi] around sqrt3: two adjacent f64 values, the enclosure checked exactly.
pub fn sqrt3() -> F64I {
    let r = 3f64.sqrt();
    let (lo, hi) = (r.next_down(), r.next_up());
    let sq = |v: f64| Rational::from_f64(v).map(|q| Rational::from(&q * &q));
    debug_assert!(sq(lo).is_some_and(|s| s < 3) && sq(hi).is_some_and(|s| s > 3));
    if sq(lo).is_some_and(|s| s < 3) && sq(hi).is_some_and(|s| s > 3) {
        F64I::new(lo, hi)
    } else {
        F64I::new(1.7, 1.75)
    }
}

/// A number of the file: an exact rational that is an f64 value exactly.
fn exact_f64(s: &str, what: &str) -> Result<f64, VerifyError> {
    let r = super::input::parse_rational(s, what)?;
    let f = r.to_f64();
    if f.is_finite() && Rational::from_f64(f).is_some_and(|q| q == r) {
        Ok(f)
    } else {
        Err(mal(format!("{what}: {s} is not an f64 value exactly")))
    }
}

fn interval(p: &[String; 2], what: &str) -> Result<F64I, VerifyError> {
    let (lo, hi) = (exact_f64(&p[0], what)?, exact_f64(&p[1], what)?);
    if lo > hi {
        return Err(mal(format!("{what}: lo > hi")));
    }
    Ok(F64I::new(lo, hi))
}

fn point(p: &[String; 4], what: &str) -> Result<[f64; 4], VerifyError> {
    let mut out = [0.0; 4];
    for i in 0..4 {
        out[i] = exact_f64(&p[i], what)?;
    }
    Ok(out)
}

/// One box read: (u1, x, centre, link).
struct ReadBox {
    u1: F64I,
    x: [F64I; 4],
    centre: [f64; 4],
    link: Option<[f64; 4]>,
}

fn read_box(b: &TubeBox, what: &str) -> Result<ReadBox, VerifyError> {
    let u1 = interval(&b.u1, what)?;
    if !(u1.lo < u1.hi) {
        return Err(mal(format!("{what}: the u1-interval must have lo < hi")));
    }
    let mut x = [F64I::ZERO; 4];
    for i in 0..4 {
        x[i] = interval(&b.x[i], what)?;
    }
    let link = b.link.as_ref().map(|l| point(l, what)).transpose()?;
    Ok(ReadBox { u1, x, centre: point(&b.centre, what)?, link })
}

/// Checks one tube (steps 2 and 3); returns its u1 range and the hulls of u2 and u3.
fn check_tube(cs: &CuspSystem, tube: &CuspTube, t: usize) -> Result<(F64I, F64I, F64I), VerifyError> {
    if tube.boxes.is_empty() {
        return Err(mal(format!("tube {t}: no boxes")));
    }
    let boxes: Vec<ReadBox> = tube.boxes.iter().enumerate().map(|(k, b)| read_box(b, &format!("tube {t} box {k}"))).collect::<Result<_, _>>()?;
    let mut hull: Option<(F64I, F64I)> = None;
    for (k, b) in boxes.iter().enumerate() {
        if !cs.krawczyk(&b.x, b.u1, &b.centre) {
            return Err(inv(format!("tube {t} box {k}: the Krawczyk test with u1 in [{}, {}] fails", b.u1.lo, b.u1.hi)));
        }
        if !cs.kernel_nonzero(&b.x) {
            return Err(inv(format!("tube {t} box {k}: the kernel vector may vanish on the box")));
        }
        match (k, &b.link) {
            (0, None) => {}
            (0, Some(_)) => return Err(mal(format!("tube {t}: the first box has a link"))),
            (_, None) => return Err(mal(format!("tube {t} box {k}: no link to the previous box"))),
            (_, Some(l)) => {
                let p = &boxes[k - 1];
                if p.u1.hi != b.u1.lo {
                    return Err(inv(format!("tube {t} box {k}: its u1-interval does not start where the previous one ends")));
                }
                let mut meet = [F64I::ZERO; 4];
                for i in 0..4 {
                    let (lo, hi) = (p.x[i].lo.max(b.x[i].lo), p.x[i].hi.min(b.x[i].hi));
                    if lo > hi {
                        return Err(inv(format!("tube {t} box {k}: its x-box misses the previous one")));
                    }
                    meet[i] = F64I::new(lo, hi);
                }
                if !cs.krawczyk(&meet, F64I::point(b.u1.lo), l) {
                    return Err(inv(format!("tube {t} box {k}: the link test at u1 = {} fails (the boxes may hold different zeros)", b.u1.lo)));
                }
            }
        }
        let (u2, u3) = cs.u23(&b.x);
        hull = Some(match hull {
            None => (u2, u3),
            Some((h2, h3)) => (F64I::new(h2.lo.min(u2.lo), h2.hi.max(u2.hi)), F64I::new(h3.lo.min(u3.lo), h3.hi.max(u3.hi))),
        });
    }
    let (h2, h3) = hull.unwrap_or((F64I::ZERO, F64I::ZERO));
    Ok((F64I::new(boxes[0].u1.lo, boxes[boxes.len() - 1].u1.hi), h2, h3))
}

/// Checks a cusp tube certificate; Ok carries the summary.
pub fn verify(v: &Value) -> Result<String, VerifyError> {
    let cert: CuspTubesCertificate = super::input::typed(v, "cusp tube certificate")?;
    if cert.schema != CUSP_TUBES_SCHEMA {
        return Err(mal(format!("schema {:?} is not {CUSP_TUBES_SCHEMA}", cert.schema)));
    }
    let om = super::input::read_om(v, "om")?;
    let design = super::input::read_design(v)?;
    if cert.tubes.len() > MAX_TUBES || cert.tubes.iter().map(|t| t.boxes.len()).sum::<usize>() > MAX_BOXES {
        return Err(mal(format!("above the limits of {MAX_TUBES} tubes and {MAX_BOXES} boxes")));
    }
    if cert.claim.tubes.len() != cert.tubes.len() {
        return Err(inv("the claim must have one entry per tube"));
    }
    let mut systems: Vec<Option<CuspSystem>> = (0..4).map(|_| None).collect();
    let mut lines = Vec::new();
    for (t, (tube, claim)) in cert.tubes.iter().zip(&cert.claim.tubes).enumerate() {
        if tube.kernel_column > 3 {
            return Err(mal(format!("tube {t}: kernel_column must be 0..=3")));
        }
        let cs = systems[tube.kernel_column].get_or_insert_with(|| CuspSystem::new(&design, om, tube.kernel_column));
        let (range, h2, h3) = check_tube(cs, tube, t)?;
        let (c1, c2, c3) = (interval(&claim.u1, "claim u1")?, interval(&claim.u2, "claim u2")?, interval(&claim.u3, "claim u3")?);
        if c1 != range || claim.boxes != tube.boxes.len() {
            return Err(inv(format!("tube {t}: the claim's u1 range or box count is not the tube's")));
        }
        if !(c2.lo <= h2.lo && h2.hi <= c2.hi && c3.lo <= h3.lo && h3.hi <= c3.hi) {
            return Err(inv(format!("tube {t}: the claimed u2, u3 ranges do not contain the boxes' enclosures")));
        }
        lines.push(format!("u1 in [{:.4}, {:.4}] ({} boxes)", range.lo, range.hi, tube.boxes.len()));
    }
    Ok(format!(
        "cusp tubes OM{} ({}): {} tube(s) of real cusp poses (D = 0, a fibre solution of multiplicity >= 3), each one continuous branch over its u1 range: {}",
        om.number(),
        super::input::design_text(&design),
        cert.tubes.len(),
        lines.join("; ")
    ))
}
