//! The discriminant variety (DV) of the 3-RPS DKP, per operation mode, exact.
//!
//! The DV is the image of the critical variety V = {N = 0, D = 0} (D = det of the Jacobian of
//! (F1, F2, F3, N)) under (F1, F2, F3), a surface in (a, b, c) (model.md). It is even in c, so we
//! look for P(a, b, C) with C = c^2, weights (1, 1, 2), by modular implicitization from points
//! of V over F_p (`implicit`): fix the two last quaternion unknowns at random, take the roots of
//! N in the remaining one and then the roots of D (a cubic) in z. Then P is rewritten in the
//! squared leg lengths u1 = rho1^2, u2 = rho2^2, u3 = rho3^2 through a = u1, b = (u2 + u3)/2,
//! c^2 = (u2 - u3)^2 / 12, made primitive over Z, and its irreducibility over Q is certified
//! (`factor`). That P vanishes on V is checked by `proof`.
//!
//! Everything comes from the geometry: the system is `robot::dkp_system(design, om)`.

pub mod proof;
pub mod membership;
pub mod cert;

use super::implicit::{implicitize, Implicit};
use crate::poly::modp::{upoly_gcd, upoly_interpolate, upoly_resultant, upoly_roots, ModPoly, SplitMix, Zp};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, DkpSystem, Om};
use rug::Rational;

/// Names of the variables of [`Dv::poly`].
pub const U_NAMES: [&str; 3] = ["u1", "u2", "u3"];
/// Names of the variables of [`Dv::poly_abc`] (C = c^2).
pub const ABC_NAMES: [&str; 3] = ["a", "b", "C"];

/// The DV of one operation mode.
#[derive(Clone, Debug)]
pub struct Dv {
    pub om: Om,
    /// P(u1, u2, u3): primitive, integer coefficients, positive leading coefficient; square-free.
    pub poly: MPoly,
    /// The same surface as P(a, b, C) with C = c^2 (primitive over Z).
    pub poly_abc: MPoly,
    /// Irreducible factors over Q of `poly` (primitive), each with a certificate of
    /// irreducibility in `irreducibility`.
    pub factors: Vec<MPoly>,
    /// How each factor was shown irreducible (one line each).
    pub irreducibility: Vec<String>,
    /// Facts of the modular lift (dominant components).
    pub lift: Implicit,
    /// The lift of the vertical components' image, when V has such components (OM2).
    pub vertical_lift: Option<Implicit>,
}

/// The critical variety V = {N = 0, D = 0} of a DKP system, as a sampler (over F_p) of its image
/// under (F1, F2, F3^2).
///
/// Every irreducible component of V (a surface) either projects onto the quaternion sphere
/// ("dominant": above a general point q of the sphere, z is one of the roots of the cubic
/// D(., q)), or lies over a curve Gamma of the sphere where D(., q) vanishes for every z
/// ("vertical": Gamma x z-line; OM2 has one, q1 = 0, the poses shared with OM1). Both kinds are
/// sampled: dominant points from random points of the sphere and the roots of D in z, vertical
/// points from the intersections of Gamma with random planes of q-space (a univariate resultant
/// in F_p, interpolated) and random z.
pub struct CriticalSampler {
    f: [MPoly; 3],
    n: MPoly,
    d: MPoly,
    /// index of the quaternion unknown solved from N
    k: usize,
}

/// The image (F1, F2, F3^2)(x) of a point of V(F_p).
fn image_point(f: &Zp, fm: &[ModPoly], x: &[u64; 4]) -> Vec<u64> {
    let f3 = fm[2].eval(f, x);
    vec![fm[0].eval(f, x), fm[1].eval(f, x), f.mul(f3, f3)]
}

impl CriticalSampler {
    pub fn new(sys: &DkpSystem) -> Self {
        CriticalSampler { f: sys.f.clone(), n: sys.n.clone(), d: sys.jac_det.clone(), k: sys.om.q2_index() }
    }
    /// F1, F2, F3, N and D reduced modulo p; `None` if p divides a denominator.
    fn mod_p(&self, f: &Zp) -> Option<(Vec<ModPoly>, ModPoly, ModPoly)> {
        let fm: Vec<ModPoly> = self.f.iter().map(|p| ModPoly::from_mpoly(f, p)).collect::<Option<_>>()?;
        Some((fm, ModPoly::from_mpoly(f, &self.n)?, ModPoly::from_mpoly(f, &self.d)?))
    }

    /// Up to `count` image points of the dominant (`vertical = false`) or vertical components;
    /// `None` if p is unusable or (vertical) no point was found.
    pub fn sample_part(&self, f: &Zp, rng: &mut SplitMix, count: usize, vertical: bool) -> Option<Vec<Vec<u64>>> {
        let (fm, nm, dm) = self.mod_p(f)?;
        let image = |x: &[u64; 4]| image_point(f, &fm, x);
        if vertical {
            let v = self.vertical_points(f, rng, &nm, &dm, count, &image);
            return if v.len() == count { Some(v) } else { None };
        }
        let mut out = Vec::new();
        self.dominant_points(f, rng, &nm, &dm, count, &image, &mut out)?;
        Some(out)
    }

    /// Up to `count` points (F1, F2, F3^2)(x) with x in V(F_p), half of them on vertical
    /// components when there are any; `None` if p is unusable.
    pub fn sample(&self, f: &Zp, rng: &mut SplitMix, count: usize) -> Option<Vec<Vec<u64>>> {
        let (fm, nm, dm) = self.mod_p(f)?;
        let image = |x: &[u64; 4]| image_point(f, &fm, x);
        // Vertical part first: half of the points if Gamma is not empty.
        let mut out = self.vertical_points(f, rng, &nm, &dm, count / 2, &image);
        self.dominant_points(f, rng, &nm, &dm, count, &image, &mut out)?;
        Some(out)
    }

    #[allow(clippy::too_many_arguments)]
    fn dominant_points(
        &self,
        f: &Zp,
        rng: &mut SplitMix,
        nm: &ModPoly,
        dm: &ModPoly,
        count: usize,
        image: &dyn Fn(&[u64; 4]) -> Vec<u64>,
        out: &mut Vec<Vec<u64>>,
    ) -> Option<()> {
        let mut tries = 0usize;
        while out.len() < count {
            tries += 1;
            if tries > 100 * count + 1000 {
                return None;
            }
            let mut x = [0u64; 4];
            for (i, xi) in x.iter_mut().enumerate() {
                if i != 0 && i != self.k {
                    *xi = rng.below(f.p);
                }
            }
            let nq = nm.univariate_in(f, self.k, &x);
            // Either root of N: both give random points of the sphere.
            let roots_q = upoly_roots(f, &nq, rng);
            let Some(&qk) = roots_q.first() else { continue };
            x[self.k] = qk;
            let dz = dm.univariate_in(f, 0, &x);
            if dz.len() < 2 {
                continue;
            }
            for zr in upoly_roots(f, &dz, rng) {
                x[0] = zr;
                out.push(image(&x));
            }
        }
        out.truncate(count);
        Some(())
    }

    /// Whether V has vertical components (points of Gamma found over one prime).
    pub fn has_vertical(&self, seed: u64) -> bool {
        let f = Zp::new((1u64 << 61) - 1);
        let mut rng = SplitMix(seed ^ 0xabcdef);
        self.sample_part(&f, &mut rng, 4, true).is_some()
    }

    /// Points of the vertical components: q on Gamma = {N = 0, all z-coefficients of D = 0},
    /// found on random planes of q-space, each with four random z. Empty when Gamma is empty
    /// (24 planes without a hit).
    fn vertical_points(
        &self,
        f: &Zp,
        rng: &mut SplitMix,
        nm: &ModPoly,
        dm: &ModPoly,
        want: usize,
        image: &dyn Fn(&[u64; 4]) -> Vec<u64>,
    ) -> Vec<Vec<u64>> {
        let dz: Vec<ModPoly> = z_coefficients(dm);
        let deg_n = nm.terms.iter().map(|(e, _)| e.iter().sum::<u32>()).max().unwrap_or(0) as usize;
        let deg_d = dz.iter().flat_map(|p| p.terms.iter().map(|(e, _)| e.iter().sum::<u32>())).max().unwrap_or(0) as usize;
        let bez = deg_n * deg_d;
        let mut out = Vec::new();
        let mut planes = 0usize;
        let mut hits = 0usize;
        while out.len() < want {
            planes += 1;
            if (hits == 0 && planes > 24) || planes > 24 + 4 * want {
                break;
            }
            let q0: Vec<u64> = (0..4).map(|_| rng.below(f.p)).collect();
            let w1: Vec<u64> = (0..4).map(|_| rng.below(f.p)).collect();
            let w2: Vec<u64> = (0..4).map(|_| rng.below(f.p)).collect();
            let lambda: Vec<u64> = dz.iter().map(|_| rng.below(f.p)).collect();
            let point = |s: u64, t: u64| -> [u64; 4] {
                let mut x = [0u64; 4];
                for i in 1..4 {
                    x[i] = f.add(q0[i], f.add(f.mul(s, w1[i]), f.mul(t, w2[i])));
                }
                x
            };
            let comb = |x: &[u64; 4]| -> u64 {
                dz.iter().zip(&lambda).fold(0u64, |acc, (p, &l)| f.add(acc, f.mul(l, p.eval(f, x))))
            };
            let restrict = |s: u64, g: &dyn Fn(&[u64; 4]) -> u64, deg: usize| -> Vec<u64> {
                let ts: Vec<u64> = (0..=deg as u64).collect();
                let ys: Vec<u64> = ts.iter().map(|&t| g(&point(s, t))).collect();
                upoly_interpolate(f, &ts, &ys)
            };
            let nfun = |x: &[u64; 4]| nm.eval(f, x);
            let ss: Vec<u64> = (0..=bez as u64).map(|j| j + 1).collect();
            let rs: Vec<u64> = ss
                .iter()
                .map(|&s| upoly_resultant(f, &restrict(s, &nfun, deg_n), &restrict(s, &comb, deg_d)))
                .collect();
            let r = upoly_interpolate(f, &ss, &rs);
            if r.len() < 2 {
                continue;
            }
            for s in upoly_roots(f, &r, rng) {
                let g = upoly_gcd(f, &restrict(s, &nfun, deg_n), &restrict(s, &comb, deg_d));
                for t in upoly_roots(f, &g, rng) {
                    let x = point(s, t);
                    if dz.iter().all(|p| p.eval(f, &x) == 0) && nm.eval(f, &x) == 0 {
                        hits += 1;
                        for _ in 0..4 {
                            let mut xz = x;
                            xz[0] = rng.below(f.p);
                            out.push(image(&xz));
                        }
                    }
                }
            }
        }
        out.truncate(want);
        out
    }
}

/// The coefficients of a polynomial in variable 0 (z), as polynomials free of z.
fn z_coefficients(p: &ModPoly) -> Vec<ModPoly> {
    let deg = p.terms.iter().map(|(e, _)| e[0]).max().unwrap_or(0) as usize;
    let mut out: Vec<ModPoly> = (0..=deg).map(|_| ModPoly { nvars: p.nvars, terms: Vec::new() }).collect();
    for (e, c) in &p.terms {
        let mut e2 = e.clone();
        e2[0] = 0;
        out[e[0] as usize].terms.push((e2, *c));
    }
    out
}

/// P(a, b, C) -> P(u1, (u2 + u3)/2, (u2 - u3)^2 / 12), primitive over Z.
pub fn abc_to_u(p_abc: &MPoly) -> MPoly {
    let u1 = MPoly::var(3, 0);
    let u2 = MPoly::var(3, 1);
    let u3 = MPoly::var(3, 2);
    let half = Rational::from((1, 2));
    let b = (&u2 + &u3).scale(&half);
    let diff = &u2 - &u3;
    let cc = (&diff * &diff).scale(&Rational::from((1, 12)));
    p_abc.compose(&[u1, b, cc]).primitive_part()
}

/// P(u1, u2, u3) -> P(a, b + sqrt3 c, b - sqrt3 c) is not rational; the inverse map used in tests
/// is u2 + u3 = 2b, (u2 - u3)^2 = 12 C, realised by evaluating at points (see `proof`).
///
/// The DV of `om` for the unit design (g = h = 1).
pub fn discriminant_variety(om: Om) -> Result<Dv, String> {
    discriminant_variety_for(&Design::unit(), om)
}

/// The DV of `om` for any design.
pub fn discriminant_variety_for(design: &Design, om: Om) -> Result<Dv, String> {
    let sys = dkp_system(design, om);
    let sampler = CriticalSampler::new(&sys);
    let seed = 0x5eed_0000 + om.number() as u64;
    // Dominant components.
    let sd = |f: &Zp, rng: &mut SplitMix, n: usize| sampler.sample_part(f, rng, n, false);
    let lift = implicitize(&[1, 1, 2], 40, &sd, seed)?;
    let mut parts = vec![lift.poly.clone()];
    let mut lifts = vec![lift];
    // Vertical components, if any (detected at one prime).
    if sampler.has_vertical(seed) {
        let sv = |f: &Zp, rng: &mut SplitMix, n: usize| sampler.sample_part(f, rng, n, true);
        let lv = implicitize(&[1, 1, 2], 40, &sv, seed + 1)?;
        if !parts.contains(&lv.poly) {
            parts.push(lv.poly.clone());
        }
        lifts.push(lv);
    }
    let mut poly_abc = MPoly::one(3);
    for q in &parts {
        poly_abc = &poly_abc * q;
    }
    let poly_abc = poly_abc.primitive_part();
    let poly = abc_to_u(&poly_abc);
    let mut factors = Vec::new();
    let mut irreducibility = Vec::new();
    for q in &parts {
        let fu = abc_to_u(q);
        let (fs, why) = super::factor::irreducible_factors(&fu)?;
        factors.extend(fs);
        irreducibility.extend(why);
    }
    let lift = lifts.remove(0);
    let vertical_lift = lifts.pop();
    Ok(Dv { om, poly, poly_abc, factors, irreducibility, lift, vertical_lift })
}
