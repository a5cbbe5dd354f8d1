//! Singular points of the DV slice curve f(x, y) = 0 (x, y = squared free lengths), the cusp
//! candidates on region boundaries. `crate::elim` has no cusp API yet, so they are found here:
//! x-coordinates are real roots of gcd(disc_y f, res_y(f, f_x)), y-coordinates real roots of
//! gcd(disc_x f, res_x(f, f_y)); a pair (x, y) is kept unless exact interval evaluation over
//! the product of their isolating intervals excludes f = 0, f_x = 0 or f_y = 0. What is kept is
//! therefore a *candidate* (not proven to be a singular point), classified by the sign of the
//! Hessian f_xx f_yy - f_xy^2 over the box: < 0 "node" (two real branches), > 0 "acnode"
//! (isolated point), 0 not excluded: "cusp candidate" (degenerate Hessian, as at a cusp).

use super::bivariate;
use super::slice::{roots_inside, SliceCad};
use crate::poly::MPoly;
use rug::Rational;
use serde_json::{json, Value};

/// Exact range of `p` over the box [x0, x1] x [y0, y1] with 0 <= x0, 0 <= y0: every monomial is
/// nondecreasing there, so its range is [m(x0, y0), m(x1, y1)].
pub fn range_on_positive_box(p: &MPoly, x: (&Rational, &Rational), y: (&Rational, &Rational)) -> (Rational, Rational) {
    let (dx, dy) = (p.degree_in(0).unwrap_or(0) as usize, p.degree_in(1).unwrap_or(0) as usize);
    let (x0, x1, y0, y1) = (powers(x.0, dx), powers(x.1, dx), powers(y.0, dy), powers(y.1, dy));
    let (mut lo, mut hi) = (Rational::new(), Rational::new());
    for (e, c) in p.terms() {
        let (i, j) = (e[0] as usize, e[1] as usize);
        let a = Rational::from(&x0[i] * &y0[j]);
        let b = Rational::from(&x1[i] * &y1[j]);
        if *c > 0 {
            lo += Rational::from(c * &a);
            hi += Rational::from(c * &b);
        } else {
            lo += Rational::from(c * &b);
            hi += Rational::from(c * &a);
        }
    }
    (lo, hi)
}

/// 1, x, ..., x^n.
fn powers(x: &Rational, n: usize) -> Vec<Rational> {
    let mut v = Vec::with_capacity(n + 1);
    v.push(Rational::from(1));
    for k in 0..n {
        let next = Rational::from(&v[k] * x);
        v.push(next);
    }
    v
}

fn excludes_zero(r: &(Rational, Rational)) -> bool {
    r.0 > 0 || r.1 < 0
}

/// A singular-point candidate in (u_x, u_y), enclosed in a box.
#[derive(Clone, Debug)]
pub struct SingularCandidate {
    pub x: (Rational, Rational),
    pub y: (Rational, Rational),
    pub kind: &'static str,
}

/// True when f(x, y) = f(y, x) exactly.
pub fn is_symmetric(f: &MPoly) -> bool {
    f.nvars() == 2 && *f == MPoly::from_terms(2, f.terms().map(|(e, c)| (vec![e[1], e[0]], c.clone())))
}

/// The candidates inside the open box.
pub fn singular_candidates(cad: &SliceCad) -> Vec<SingularCandidate> {
    let f = &cad.poly;
    let (fx, fy) = (f.derivative(0), f.derivative(1));
    let [xl, xh, yl, yh] = cad.spec.ubox();
    let gx = cad.projection.disc.gcd(&bivariate::resultant(f, &fx, 1));
    // f(x, y) = f(y, x) (the slices rho1 = r of the symmetric robot, checked exactly): the
    // y-coordinates are the roots of the same polynomial; else two more resultants.
    let gy = if is_symmetric(f) { gx.clone() } else { bivariate::discriminant(f, 0).gcd(&bivariate::resultant(f, &fy, 0)) };
    let mut xs = roots_inside(&gx, &xl, &xh);
    let mut ys = roots_inside(&gy, &yl, &yh);
    let w = Rational::from(Rational::from(&xh - &xl) >> 50u32);
    xs.iter_mut().chain(ys.iter_mut()).for_each(|r| r.refine_to_width(&w));
    let hess = &(&f.derivative(0).derivative(0) * &f.derivative(1).derivative(1)) - &(&fx.derivative(1) * &fx.derivative(1));
    let mut out = Vec::new();
    for a in &xs {
        let xa = a.enclosure();
        for b in &ys {
            let yb = b.enclosure();
            let bx = (&xa.0, &xa.1);
            let by = (&yb.0, &yb.1);
            if [f, &fx, &fy].iter().any(|p| excludes_zero(&range_on_positive_box(p, bx, by))) {
                continue;
            }
            let h = range_on_positive_box(&hess, bx, by);
            let kind = if h.1 < 0 { "node" } else if h.0 > 0 { "acnode" } else { "cusp candidate" };
            out.push(SingularCandidate { x: xa.clone(), y: yb.clone(), kind });
        }
    }
    out
}

/// The candidates as JSON, in lengths (decimal) and exact u-boxes.
pub fn cusps_json(cad: &SliceCad) -> Value {
    let [i, j] = cad.spec.free();
    let names = super::doc::RHO_NAMES;
    Value::Array(
        singular_candidates(cad)
            .iter()
            .map(|c| {
                json!({
                    "kind": c.kind,
                    names[i]: ((c.x.0.to_f64() + c.x.1.to_f64()) / 2.0).sqrt(),
                    names[j]: ((c.y.0.to_f64() + c.y.1.to_f64()) / 2.0).sqrt(),
                    "u_box": [[c.x.0.to_string(), c.x.1.to_string()], [c.y.0.to_string(), c.y.1.to_string()]],
                })
            })
            .collect(),
    )
}
