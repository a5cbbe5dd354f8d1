//! The search system of one DKP instance: the square system (F1 - a, F2 - b, F3 - c, N) in the
//! unknowns (z, three quaternion coordinates), its Jacobian, and one derived exclusion equation
//! E = 3 z^2 + Q(q) - (a + 2b), which equals F1 + 2 F2 - (a + 2b) modulo N (the sum of the squared
//! leg lengths). The verifier rebuilds the same list from the geometry by itself.

use super::compiled::{max_degrees, Box4, CompiledPoly, NV};
use crate::interval::F64I;
use crate::poly::MPoly;
use rug::{Integer, Rational};

/// Index of each equation in certificates (exclusion leaves name one of these).
pub const EQ_F1: usize = 0;
pub const EQ_F2: usize = 1;
pub const EQ_F3: usize = 2;
pub const EQ_N: usize = 3;
pub const EQ_SUM: usize = 4;
/// G_k: F_k reduced modulo N (q2^2 -> 1 - the other squares) and E (z^2 -> ((a + 2b) - Q(q)) / 3),
/// minus its parameter. Equal to F_k - p_k on every solution, and far tighter in interval
/// evaluation (z and q2 appear at most linearly).
pub const EQ_G1: usize = 5;
pub const EQ_G2: usize = 6;
pub const EQ_G3: usize = 7;
pub const NUM_EQS: usize = 8;
/// The square system of the Krawczyk tests (certificate schema 3): G1 - a, E, G3 - c, N.
pub const KRAWCZYK_SYSTEM: [usize; NV] = [EQ_G1, EQ_SUM, EQ_G3, EQ_N];

/// The polynomials a DKP instance is made of (rational form, unknowns z first).
pub struct SystemSpec<'a> {
    pub om: crate::robot::Om,
    pub f: [&'a MPoly; 3],
    pub n: &'a MPoly,
    /// Q(q) with F1 + 2 F2 == 3 z^2 + Q(q) modulo N.
    pub sum_q: &'a MPoly,
}

/// Rational enclosures of the parameters: a, b exact, c in [c_lo, c_hi].
#[derive(Clone, Debug)]
pub struct ParamEnclosure {
    pub a: Rational,
    pub b: Rational,
    pub c_lo: Rational,
    pub c_hi: Rational,
}

impl ParamEnclosure {
    /// a = rho1^2, b = (rho2^2 + rho3^2)/2, c = d sqrt3 / 6 with d = rho2^2 - rho3^2,
    /// c enclosed using sqrt3 to about 2^-200.
    pub fn from_rho(rho: &[Rational; 3]) -> ParamEnclosure {
        let sq = |r: &Rational| Rational::from(r * r);
        let a = sq(&rho[0]);
        let b = Rational::from(sq(&rho[1]) + sq(&rho[2])) / 2u32;
        let d = Rational::from(sq(&rho[1]) - sq(&rho[2]));
        let (s_lo, s_hi) = sqrt3_enclosure(200);
        let (c_lo, c_hi) = if d >= 0 {
            (Rational::from(&d * &s_lo) / 6u32, Rational::from(&d * &s_hi) / 6u32)
        } else {
            (Rational::from(&d * &s_hi) / 6u32, Rational::from(&d * &s_lo) / 6u32)
        };
        ParamEnclosure { a, b, c_lo, c_hi }
    }
}

/// [isqrt(3 * 4^k) / 2^k, (isqrt(3 * 4^k) + 1) / 2^k], which holds sqrt3.
pub fn sqrt3_enclosure(bits: u32) -> (Rational, Rational) {
    let n = Integer::from(3) << (2 * bits);
    let r = n.sqrt();
    let den = Integer::from(1) << bits;
    (Rational::from((r.clone(), den.clone())), Rational::from((r + 1u32, den)))
}

/// `p` reduced modulo N (q2^2 -> 1 - the other squares) and then modulo the leg-sum identity
/// (z^2 -> ((a + 2b) - Q(q)) / 3, with Q free of z and q2): the G_k equations.
pub fn reduce_mod_n_and_e(p: &MPoly, om: crate::robot::Om, sum_q: &MPoly, ab2: &Rational) -> MPoly {
    use crate::robot::algebra;
    let pn = crate::robot::reduce_mod_unit(p, om);
    let qn = crate::robot::reduce_mod_unit(sum_q, om);
    let t = algebra::scale(&algebra::sub(&MPoly::constant(NV, ab2.clone()), &qn), &Rational::from((1, 3)));
    algebra::reduce_square(&pn, 0, &t)
}

/// Compiled equations and Jacobian of one instance, plus the search domain.
pub struct SearchSystem {
    /// EQ_F1..EQ_SUM.
    pub eqs: Vec<CompiledPoly>,
    /// jac[i][j] = d eqs[i] / d x_j for every equation (the first four rows are the Jacobian of
    /// the square system; the fifth serves the centred form of E).
    pub jac: Vec<Vec<CompiledPoly>>,
    pub maxdeg: [usize; NV],
    pub domain: Box4,
    /// Q(q) - (a + 2b), so that E = 3 z^2 + sum_rest; narrows z.
    pub sum_rest: CompiledPoly,
    /// G1, G2, G3 as exact polynomials (for the high-precision stage).
    pub g_polys: Vec<MPoly>,
    /// The equations (indices into `eqs`) of the square system the Krawczyk test uses
    /// (`KRAWCZYK_SYSTEM`).
    pub kraw: [usize; NV],
}

fn enclose(r: &Rational) -> F64I {
    F64I::from_rational(r)
}

/// The parts of a search system that do not depend on the joint lengths, derived once per
/// (design, OM): the equations without their parameter, their Jacobian, and the G polynomials at
/// a + 2b = 0 (a + 2b enters G_k only through the constant d_k (a + 2b), d_k = 1/3 times the
/// z^2 coefficient of F_k, which `template` checks is a constant).
struct Template {
    om: crate::robot::Om,
    key: [MPoly; 5],
    eqs: Vec<CompiledPoly>,
    jac: Vec<Vec<CompiledPoly>>,
    maxdeg: [usize; NV],
    sum_q: CompiledPoly,
    g_free: Vec<MPoly>,
    d: [Rational; 3],
}

/// Templates of recent systems, matched by exact equality of the polynomials (a batch solves
/// thousands of joint positions of one or two systems; the derivation costs about as much as
/// five percent of a solve).
static TEMPLATES: std::sync::Mutex<Vec<std::sync::Arc<Template>>> = std::sync::Mutex::new(Vec::new());

fn template(spec: &SystemSpec) -> std::sync::Arc<Template> {
    let key = [spec.f[0].clone(), spec.f[1].clone(), spec.f[2].clone(), spec.n.clone(), spec.sum_q.clone()];
    if let Ok(list) = TEMPLATES.lock() {
        if let Some(t) = list.iter().find(|t| t.om == spec.om && t.key == key) {
            return t.clone();
        }
    }
    let zero = Rational::new();
    let three = Rational::from(3);
    let g_free: Vec<MPoly> = spec.f.iter().map(|f| reduce_mod_n_and_e(f, spec.om, spec.sum_q, &zero)).collect();
    let g_three: Vec<MPoly> = spec.f.iter().map(|f| reduce_mod_n_and_e(f, spec.om, spec.sum_q, &three)).collect();
    // d_k: G_k(a + 2b = 3) - G_k(0) = 3 d_k must be a constant
    let d: [Rational; 3] = std::array::from_fn(|k| {
        let diff = crate::robot::algebra::sub(&g_three[k], &g_free[k]);
        let c = diff.as_constant().unwrap_or_else(|| if diff.is_zero() { Rational::new() } else { panic!("a + 2b enters G_{} beyond its constant term", k + 1) });
        c / 3u32
    });
    let mut e = spec.sum_q.clone();
    let mut z2 = vec![0u32; NV];
    z2[0] = 2;
    e.add_term(z2, Rational::from(3));
    let polys: [&MPoly; NUM_EQS] = [spec.f[0], spec.f[1], spec.f[2], spec.n, &e, &g_free[0], &g_free[1], &g_free[2]];
    let eqs: Vec<CompiledPoly> = polys.iter().map(|p| CompiledPoly::new(p, F64I::ZERO)).collect();
    let jac = (0..NUM_EQS).map(|i| (0..NV).map(|j| eqs[i].derivative(j)).collect()).collect();
    let maxdeg = max_degrees(eqs.iter());
    let t = std::sync::Arc::new(Template { om: spec.om, key, eqs, jac, maxdeg, sum_q: CompiledPoly::new(spec.sum_q, F64I::ZERO), g_free, d });
    if let Ok(mut list) = TEMPLATES.lock() {
        if list.len() >= 8 {
            list.remove(0);
        }
        list.push(t.clone());
    }
    t
}

impl SearchSystem {
    /// `z_bound` is a rational upper bound of |z| on every real solution (min rho_i + h).
    pub fn new(spec: &SystemSpec, p: &ParamEnclosure, z_bound: &Rational) -> SearchSystem {
        let t = template(spec);
        let ab2 = Rational::from(&p.a + Rational::from(&p.b * 2u32));
        // G_k - p_k = G_k(0) - (p_k - d_k (a + 2b)), with p_3 = c an interval
        let shift = |k: usize| Rational::from(&t.d[k] * &ab2);
        let minus_g = |k: usize, lo: &Rational, hi: &Rational| {
            let s = shift(k);
            enclose(&Rational::from(lo - &s)).hull(enclose(&Rational::from(hi - &s)))
        };
        let c = enclose(&p.c_lo).hull(enclose(&p.c_hi));
        let minus = [
            enclose(&p.a),
            enclose(&p.b),
            c,
            F64I::ZERO,
            enclose(&ab2),
            minus_g(0, &p.a, &p.a),
            minus_g(1, &p.b, &p.b),
            minus_g(2, &p.c_lo, &p.c_hi),
        ];
        let eqs: Vec<CompiledPoly> = (0..NUM_EQS).map(|i| t.eqs[i].minus_constant(minus[i])).collect();
        let sum_rest = t.sum_q.minus_constant(enclose(&ab2));
        let g: Vec<MPoly> = (0..3)
            .map(|k| {
                let mut g = t.g_free[k].clone();
                g.add_term(vec![0u32; NV], shift(k));
                g
            })
            .collect();
        // A short dyadic bound (a multiple of 1/16) keeps every split point short in certificates.
        let zb = (enclose(z_bound).hi * 16.0).ceil() / 16.0;
        let domain = [F64I::new(-zb, zb), F64I::new(-1.0, 1.0), F64I::new(-1.0, 1.0), F64I::new(-1.0, 1.0)];
        // Schema 3: the Krawczyk system is (G1 - a, E, G3 - c, N), which has the same real (and
        // complex) zeros as (F1 - a, F2 - b, F3 - c, N) and a far cheaper Jacobian.
        let kraw = KRAWCZYK_SYSTEM;
        SearchSystem { eqs, jac: t.jac.clone(), maxdeg: t.maxdeg, domain, sum_rest, g_polys: g, kraw }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{dkp_system, Design, Om};

    /// The template path gives the G polynomials of the direct reduction at the joint lengths.
    #[test]
    fn g_polynomials_from_the_template_equal_the_direct_reduction() {
        for om in [Om::One, Om::Two] {
            let sys = dkp_system(&Design::new(Rational::from((3, 2)), Rational::from((2, 3))).unwrap(), om);
            let rho: [Rational; 3] = [Rational::from((39, 10)), Rational::from((7, 2)), Rational::from((31, 10))];
            let ss = crate::solve::search_system(&sys, &rho);
            let p = ParamEnclosure::from_rho(&rho);
            let ab2 = Rational::from(&p.a + Rational::from(&p.b * 2u32));
            for k in 0..3 {
                assert_eq!(ss.g_polys[k], reduce_mod_n_and_e(&sys.f[k], om, &sys.sum_q, &ab2), "OM{} G{}", om.number(), k + 1);
            }
        }
    }
}
