//! The exact two-unknown form of the DKP of one operation mode (certificate schema rps3/dkp/5).
//!
//! Why: the search system (G1 - a, E, G3 - c, N) has a structure that removes two dimensions and
//! all sign branches. Name the three quaternion unknowns by their role: `u` is the one the
//! leg-sum identity E involves (the chart coordinate: q4 in OM1, q1 in OM2), `v` and `w` the other
//! two, with N reduced by v^2 -> 1 - u^2 - w^2 and then z^2 -> ((a + 2b) - T(u^2)) / 3. Then, for
//! the 3-RPS model (checked here, exactly, for the design at hand):
//!
//!   G1 - a = alpha z u v + R1(w^2, u^2),   G3 = w (beta z u + v M(w^2, u^2)),
//!   E = 3 z^2 + T(u^2) - (a + 2b),          alpha, beta nonzero constants.
//!
//! With W = w^2, U = u^2, V = 1 - U - W, Zsq(U) = ((a + 2b) - T(U)) / 3 and p = z u (p^2 = U Zsq):
//!
//!   C1 = alpha^2 U Zsq V - R1^2,           (square of alpha p v = -R1)
//!   C3 = W (beta^2 U Zsq - (2 beta / alpha) R1 M + V M^2) - c^2   (square of w (beta p + v M) = c)
//!
//! Fibre theorem (docs/solver.md): for c != 0, the real solutions with W, U, V, Zsq all > 0 are
//! exactly 4 per common zero of (C1, C3) in that open region (u = +-sqrt U, z = +-sqrt Zsq, then
//! v = -R1 / (alpha p) and w = c / (beta p + v M) are forced), and a common zero on the region's
//! boundary never comes from a generic joint position. So the count is 4 times the number of
//! zeros of a system of two plane quartics, with c^2 = (rho2^2 - rho3^2)^2 / 12 rational.
//!
//! The solver derives the form here; the verifier derives it again with its own code.

use crate::poly::MPoly;
use crate::robot::{algebra, DkpSystem, Om};
use rug::Rational;

/// A polynomial in (W, U): terms ((i, j), c) for c W^i U^j, exact.
pub type BiTerms = Vec<((u32, u32), Rational)>;

/// The structure of one (design, OM), parameter-free.
#[derive(Clone, Debug, PartialEq)]
pub struct ReducedForm {
    pub om: Om,
    /// Indices (into the unknowns z, .., ..) of u, v, w.
    pub roles: [usize; 3],
    pub alpha: Rational,
    pub beta: Rational,
    /// R1 at a + 2b = 0 and a = 0; the full R1 is `r1 + e1 (a + 2b) - a`.
    pub r1: BiTerms,
    pub e1: Rational,
    pub m: BiTerms,
    /// T(U): E = 3 z^2 + T(u^2) - (a + 2b).
    pub t: Vec<(u32, Rational)>,
}

fn zsq_image(t_poly: &MPoly, ab2: &Rational) -> MPoly {
    let n = t_poly.nvars();
    algebra::scale(&algebra::sub(&MPoly::constant(n, ab2.clone()), t_poly), &Rational::from((1, 3)))
}

/// `p` modulo v^2 = 1 - u^2 - w^2 and z^2 = ((a + 2b) - T) / 3.
fn reduce(p: &MPoly, v: usize, unit_rest: &MPoly, t_poly: &MPoly, ab2: &Rational) -> MPoly {
    algebra::reduce_square(&algebra::reduce_square(p, v, unit_rest), 0, &zsq_image(t_poly, ab2))
}

/// Derives the form for `sys`, trying the role assignments; None when the structure does not hold
/// (then the four-unknown search is used).
pub fn derive(sys: &DkpSystem) -> Option<ReducedForm> {
    let n = 4;
    let perms = [[1, 2, 3], [1, 3, 2], [2, 1, 3], [2, 3, 1], [3, 1, 2], [3, 2, 1]];
    'roles: for roles in perms {
        let [u, v, w] = roles;
        let mut unit_rest = MPoly::one(n);
        for k in [u, w] {
            let mut e = vec![0u32; n];
            e[k] = 2;
            unit_rest.add_term(e, Rational::from(-1));
        }
        // T from the leg sum: F1 + 2 F2 - 3 z^2 modulo N, which must involve u only, evenly.
        let mut z2 = MPoly::zero(n);
        z2.add_term(vec![2, 0, 0, 0], Rational::from(3));
        let sum = algebra::sub(&algebra::add(&sys.f[0], &algebra::scale(&sys.f[1], &Rational::from(2))), &z2);
        let t_poly = algebra::reduce_square(&sum, v, &unit_rest);
        let mut t = Vec::new();
        for (e, c) in t_poly.terms() {
            if (0..n).any(|k| k != u && e[k] != 0) || e[u] % 2 != 0 {
                continue 'roles;
            }
            t.push((e[u] / 2, c.clone()));
        }
        let zero = Rational::new();
        let three = Rational::from(3);
        let g1_0 = reduce(&sys.f[0], v, &unit_rest, &t_poly, &zero);
        let g1_3 = reduce(&sys.f[0], v, &unit_rest, &t_poly, &three);
        let diff = algebra::sub(&g1_3, &g1_0);
        let e1 = if diff.is_zero() { Rational::new() } else { diff.as_constant()? / 3u32 };
        let g3_0 = reduce(&sys.f[2], v, &unit_rest, &t_poly, &zero);
        let g3_3 = reduce(&sys.f[2], v, &unit_rest, &t_poly, &three);
        if g3_0 != g3_3 {
            continue;
        }
        let mut alpha = None;
        let mut r1 = Vec::new();
        for (e, c) in g1_0.terms() {
            if e[0] == 1 && e[u] == 1 && e[v] == 1 && e[w] == 0 {
                alpha = Some(c.clone());
            } else if e[0] == 0 && e[v] == 0 && e[u] % 2 == 0 && e[w] % 2 == 0 {
                r1.push(((e[w] / 2, e[u] / 2), c.clone()));
            } else {
                continue 'roles;
            }
        }
        let mut beta = None;
        let mut m = Vec::new();
        for (e, c) in g3_0.terms() {
            if e[0] == 1 && e[u] == 1 && e[w] == 1 && e[v] == 0 {
                beta = Some(c.clone());
            } else if e[0] == 0 && e[v] == 1 && e[u] % 2 == 0 && e[w] % 2 == 1 {
                m.push((((e[w] - 1) / 2, e[u] / 2), c.clone()));
            } else {
                continue 'roles;
            }
        }
        let (Some(alpha), Some(beta)) = (alpha, beta) else { continue };
        if alpha.cmp0().is_eq() || beta.cmp0().is_eq() {
            continue;
        }
        let _ = Om::One;
        return Some(ReducedForm { om: sys.om, roles, alpha, beta, r1, e1, m, t });
    }
    None
}

/// Reduced forms of recent systems (a batch solves many joint positions of one or two systems).
static FORMS: std::sync::Mutex<Vec<(Om, [MPoly; 3], Option<std::sync::Arc<ReducedForm>>)>> = std::sync::Mutex::new(Vec::new());

/// `derive`, cached by the exact equations.
pub fn form_for(sys: &DkpSystem) -> Option<std::sync::Arc<ReducedForm>> {
    if let Ok(list) = FORMS.lock() {
        if let Some((_, _, f)) = list.iter().find(|(om, f, _)| *om == sys.om && f[0] == sys.f[0] && f[1] == sys.f[1] && f[2] == sys.f[2]) {
            return f.clone();
        }
    }
    let f = crate::solve::unit_system::unit_form(sys).or_else(|| derive(sys)).map(std::sync::Arc::new);
    if let Ok(mut list) = FORMS.lock() {
        if list.len() >= 8 {
            list.remove(0);
        }
        list.push((sys.om, [sys.f[0].clone(), sys.f[1].clone(), sys.f[2].clone()], f.clone()));
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{dkp_system, Design};

    #[test]
    fn the_unit_design_has_the_reduced_form_with_the_chart_coordinate_as_u() {
        for om in [Om::One, Om::Two] {
            let sys = dkp_system(&Design::unit(), om);
            let f = derive(&sys).expect("structure holds");
            assert_eq!(f.roles[0], om.chart_index(), "OM{}", om.number());
            assert_eq!(f.alpha.clone().abs(), 4);
            assert_eq!(f.beta, 2);
            assert_eq!(f.e1, Rational::from((1, 3)));
        }
    }
}
