//! Checks that the DV vanishes on the critical variety V = {N = 0, D = 0}, and what they prove.
//!
//! 1. Exact, at algebraic points of V: for a rational point q0 of the unit sphere (stereographic
//!    parametrisation), the three points (z, q0) with D(z, q0) = 0 form the number field
//!    K = Q[z]/(D(z, q0)) (a cubic). P_dom(F1, F2, F3^2) is computed in K with exact rationals and
//!    must be 0 in K, i.e. P_dom vanishes at the image of all three points. This is a proof of
//!    vanishing at those points, not on all of V.
//! 2. Modular, at fresh points and primes (disjoint from the ones used by the lift): points of
//!    the dominant and of the vertical components over F_p must be zeros of their factor.
//!    Evidence (Schwartz-Zippel style), not a proof.
//! 3. Minimality is exact *given* vanishing: each factor is certified irreducible over Q
//!    (`factor`), so a factor vanishing on an irreducible component's image W (a surface) is W's
//!    defining polynomial, and nothing of lower degree vanishes on W.
//!
//! 4. The exact membership proof (`membership`): d3^e f_dom(F) in (N, D) for the dominant
//!    factor, the vertical components located exactly and covered, and a surface witness per
//!    factor. This is the proof; 1 and 2 are kept as cheap independent cross-checks.

pub use crate::cert::dv::{ProofReport, MembershipProof};
use super::{CriticalSampler, Dv};
use super::membership::{
    dominant_witness, grid_check_mod_p, plane_witness, prove_dominant, prove_vertical, u_to_abc,
};
use crate::poly::modp::{ModPoly, PrimeStream, SplitMix, Zp};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, DkpSystem};
use rug::Rational;



/// Builds and checks the exact membership proof for the factors of a DV.
pub fn prove_membership(sys: &DkpSystem, factors: &[MPoly]) -> Result<MembershipProof, String> {
    let t = std::time::Instant::now();
    let names = sys.om.unknowns();
    // The dominant factor: the one vanishing at a first grid point (cheap), then proven.
    let probe = (1u64 << 62) - 57;
    let mut dom = None;
    for (i, f) in factors.iter().enumerate() {
        let Some(p_abc) = u_to_abc(f) else { continue };
        if grid_check_mod_p(probe, &p_abc, &sys.f, &sys.jac_det, 1, 2, 3, 0).is_ok() {
            dom = Some(i);
            break;
        }
    }
    let dom = dom.ok_or("no factor vanishes on the dominant part of V")?;
    let dominant = prove_dominant(sys, &factors[dom], dom, &names)?;
    let vertical = prove_vertical(sys, factors, &names)?;
    let mut surfaces = vec![dominant_witness(sys, dom).ok_or("no dominant surface witness found")?];
    for pl in &vertical.planes {
        let k = (1..4).find(|&k| names[k] == pl.variable).ok_or("plane variable")?;
        surfaces.push(plane_witness(sys, pl.factor, k).ok_or("no plane surface witness found")?);
    }
    for i in 0..factors.len() {
        if !surfaces.iter().any(|w| w.factor == i) {
            return Err(format!("factor {i} is not shown to be the image of a component of V"));
        }
    }
    Ok(MembershipProof { dominant, vertical, surfaces, seconds: t.elapsed().as_secs_f64() })
}

/// Arithmetic in Q[z]/(m(z)), m monic.
struct NumberField {
    m: Vec<Rational>, // monic, low to high, degree n
}

impl NumberField {
    fn n(&self) -> usize {
        self.m.len() - 1
    }
    fn reduce(&self, mut a: Vec<Rational>) -> Vec<Rational> {
        let n = self.n();
        while a.len() > n {
            let Some(top) = a.pop() else { break };
            if top == 0 {
                continue;
            }
            let shift = a.len() - n;
            for i in 0..n {
                a[shift + i] -= Rational::from(&top * &self.m[i]);
            }
        }
        a.resize(n, Rational::new());
        a
    }
    fn mul(&self, a: &[Rational], b: &[Rational]) -> Vec<Rational> {
        let mut out = vec![Rational::new(); a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            if *x == 0 {
                continue;
            }
            for (j, y) in b.iter().enumerate() {
                out[i + j] += Rational::from(x * y);
            }
        }
        self.reduce(out)
    }
    fn one(&self) -> Vec<Rational> {
        let mut v = vec![Rational::new(); self.n()];
        v[0] = Rational::from(1);
        v
    }
}

/// p(z, q0) as a polynomial in z.
fn in_z(p: &MPoly, q0: &[Rational; 3]) -> Vec<Rational> {
    let deg = p.degree_in(0).unwrap_or(0) as usize;
    let mut out = vec![Rational::new(); deg + 1];
    for (e, c) in p.terms() {
        let mut t = c.clone();
        for i in 1..4 {
            for _ in 0..e[i] {
                t *= &q0[i - 1];
            }
        }
        out[e[0] as usize] += t;
    }
    while out.len() > 1 && out.last().map(|c| *c == 0).unwrap_or(false) {
        out.pop();
    }
    out
}

/// P(a, b, C) at (a, b, C) in K.
fn eval_in_field(k: &NumberField, p: &MPoly, args: &[Vec<Rational>; 3]) -> Vec<Rational> {
    let maxe: Vec<usize> = (0..3).map(|i| p.degree_in(i).unwrap_or(0) as usize).collect();
    let pw: Vec<Vec<Vec<Rational>>> = (0..3)
        .map(|i| {
            let mut t = vec![k.one()];
            for j in 1..=maxe[i] {
                let next = k.mul(&t[j - 1], &args[i]);
                t.push(next);
            }
            t
        })
        .collect();
    let mut acc = vec![Rational::new(); k.n()];
    for (e, c) in p.terms() {
        let mut m = pw[0][e[0] as usize].clone();
        m = k.mul(&m, &pw[1][e[1] as usize]);
        m = k.mul(&m, &pw[2][e[2] as usize]);
        for (a, x) in acc.iter_mut().zip(m) {
            *a += x * c;
        }
    }
    acc
}

/// Exact check at the cubic field over the sphere point with stereographic parameters (s, t).
/// `Ok(true)` vanishes, `Ok(false)` does not, `Err` the point is degenerate (skipped).
fn exact_check_at(sys: &DkpSystem, p_dom: &MPoly, s: &Rational, t: &Rational) -> Result<bool, ()> {
    let den = Rational::from(1) + Rational::from(s * s) + Rational::from(t * t);
    let q0 = [
        Rational::from(2 * s.clone()) / &den,
        Rational::from(2 * t.clone()) / &den,
        (Rational::from(1) - Rational::from(s * s) - Rational::from(t * t)) / &den,
    ];
    // sanity: on the sphere (N = 0 exactly)
    let nval = sys.n.eval(&[Rational::new(), q0[0].clone(), q0[1].clone(), q0[2].clone()]);
    if nval != 0 {
        return Err(());
    }
    let dz = in_z(&sys.jac_det, &q0);
    if dz.len() != 4 {
        return Err(());
    }
    let lc = dz[3].clone();
    let m: Vec<Rational> = dz.iter().map(|c| Rational::from(c / &lc)).collect();
    let k = NumberField { m };
    let lift = |p: &MPoly| -> Vec<Rational> { k.reduce(in_z(p, &q0)) };
    let f1 = lift(&sys.f[0]);
    let f2 = lift(&sys.f[1]);
    let f3 = lift(&sys.f[2]);
    let cc = k.mul(&f3, &f3);
    let val = eval_in_field(&k, p_dom, &[f1, f2, cc]);
    Ok(val.iter().all(|c| *c == 0))
}

/// Runs all checks on a DV (for the unit design).
pub fn check_dv(dv: &Dv) -> ProofReport {
    check_dv_for(&Design::unit(), dv)
}

pub fn check_dv_for(design: &Design, dv: &Dv) -> ProofReport {
    let sys = dkp_system(design, dv.om);
    let p_dom = &dv.lift.poly;
    let mut failures = Vec::new();
    // 1. exact
    let mut fields = 0usize;
    let mut params = Vec::new();
    let mut rng = SplitMix(0xe4ac_7000 + dv.om.number() as u64);
    let mut tries = 0;
    while fields < 8 && tries < 100 {
        tries += 1;
        let s = Rational::from((rng.below(19) as i64 - 9, 1 + rng.below(7) as i64));
        let t = Rational::from((rng.below(19) as i64 - 9, 1 + rng.below(7) as i64));
        match exact_check_at(&sys, p_dom, &s, &t) {
            Ok(true) => {
                fields += 1;
                params.push(format!("({s}, {t})"));
            }
            Ok(false) => {
                failures.push(format!("dominant factor does not vanish on the cubic field over sphere parameters ({s}, {t})"));
                fields += 1;
            }
            Err(()) => {}
        }
    }
    // 2. modular, fresh primes
    let sampler = CriticalSampler::new(&sys);
    let mut primes = Vec::new();
    let (mut nd, mut nv) = (0usize, 0usize);
    for p in PrimeStream::below((1u64 << 61) - 12345).take(3) {
        let f = Zp::new(p);
        let (Some(pd), Some(pdom)) = (ModPoly::from_mpoly(&f, p_dom), sampler.sample_part(&f, &mut rng, 200, false)) else {
            continue;
        };
        primes.push(p);
        for pt in &pdom {
            nd += 1;
            if pd.eval(&f, pt) != 0 {
                failures.push(format!("dominant factor nonzero at a point of V mod {p}"));
                break;
            }
        }
        if let Some(vl) = &dv.vertical_lift {
            let pv = ModPoly::from_mpoly(&f, &vl.poly);
            match (pv, sampler.sample_part(&f, &mut rng, 60, true)) {
                (Some(pv), Some(pts)) => {
                    for pt in &pts {
                        nv += 1;
                        if pv.eval(&f, pt) != 0 {
                            failures.push(format!("vertical factor nonzero at a point of V mod {p}"));
                            break;
                        }
                    }
                }
                _ => failures.push(format!("no vertical points found mod {p}")),
            }
        }
    }
    let membership = match prove_membership(&sys, &dv.factors) {
        Ok(m) => Some(m),
        Err(e) => {
            failures.push(format!("exact membership proof: {e}"));
            None
        }
    };
    let membership_ok = membership.is_some();
    ProofReport {
        membership,
        exact_cubic_fields: fields,
        exact_points: 3 * fields,
        exact_sphere_parameters: params,
        modular_primes: primes,
        modular_points_dominant: nd,
        modular_points_vertical: nv,
        ok: failures.is_empty() && fields > 0 && membership_ok,
        failures,
    }
}
