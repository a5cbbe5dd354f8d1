//! Numerical search for a real point of the critical variety V = {N = 0, D = 0} above a joint
//! position (used to keep only cusps with a real pose above). f64 only: this is evidence, and
//! the result says so (residual reported), not a certificate.
//!
//! Search: a grid on the unit sphere (spherical angles), the real roots z of the cubic D(., q),
//! the residual |F(z, q) - (a, b, c)|, then a Nelder-Mead refinement in the two angles.

use crate::poly::MPoly;
use crate::robot::algebra::eval_f64;
use crate::robot::DkpSystem;

/// A real point x = (z, q) of V with |F(x) - target| = residual (relative to 1 + |target|).
#[derive(Clone, Debug)]
pub struct Preimage {
    pub x: [f64; 4],
    pub residual: f64,
}

fn z_coeffs(d: &MPoly) -> Vec<MPoly> {
    d.coeffs_in(0)
}

fn real_roots_cubic(c: &[f64]) -> Vec<f64> {
    // c[0] + c[1] z + c[2] z^2 + c[3] z^3: closed form (trigonometric / Cardano) on the monic
    // cubic, then two Newton steps on the original; lower degrees handled directly.
    let scale = c.iter().map(|v| v.abs()).fold(0.0, f64::max);
    if scale == 0.0 {
        return vec![];
    }
    let tiny = 1e-14 * scale;
    let p = |z: f64| c.iter().rev().fold(0.0, |acc, &v| acc * z + v);
    let dp = |z: f64| c.iter().enumerate().skip(1).rev().fold(0.0, |acc, (k, &v)| acc * z + k as f64 * v);
    let polish = |mut z: f64| {
        for _ in 0..3 {
            let d = dp(z);
            if d != 0.0 {
                z -= p(z) / d;
            }
        }
        z
    };
    let mut roots = Vec::new();
    if c.len() >= 4 && c[3].abs() > tiny {
        let (a, b, cc) = (c[2] / c[3], c[1] / c[3], c[0] / c[3]);
        let q = (a * a - 3.0 * b) / 9.0;
        let r = (2.0 * a * a * a - 9.0 * a * b + 27.0 * cc) / 54.0;
        if r * r < q * q * q {
            let th = (r / (q * q * q).sqrt()).clamp(-1.0, 1.0).acos();
            let sq = -2.0 * q.sqrt();
            for k in 0..3 {
                roots.push(sq * ((th + 2.0 * std::f64::consts::PI * k as f64) / 3.0).cos() - a / 3.0);
            }
        } else {
            let aa = -r.signum() * (r.abs() + (r * r - q * q * q).sqrt()).cbrt();
            let bb = if aa != 0.0 { q / aa } else { 0.0 };
            roots.push(aa + bb - a / 3.0);
            // near-double root: also the real part of the complex pair
            let re = -(aa + bb) / 2.0 - a / 3.0;
            if (aa - bb).abs() < 1e-6 * (1.0 + aa.abs()) {
                roots.push(re);
            }
        }
    } else if c.len() >= 3 && c[2].abs() > tiny {
        let disc = c[1] * c[1] - 4.0 * c[2] * c[0];
        if disc >= 0.0 {
            roots.push((-c[1] + disc.sqrt()) / (2.0 * c[2]));
            roots.push((-c[1] - disc.sqrt()) / (2.0 * c[2]));
        }
    } else if c.len() >= 2 && c[1].abs() > tiny {
        roots.push(-c[0] / c[1]);
    }
    roots.into_iter().map(polish).filter(|z| z.is_finite()).collect()
}

/// Best real point of V above target = (a, b, c) (c = F3 value, signed).
pub fn real_preimage(sys: &DkpSystem, target: [f64; 3]) -> Option<Preimage> {
    let dz = z_coeffs(&sys.jac_det);
    let scale = 1.0 + target.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let point = |th: f64, ph: f64| -> [f64; 3] { [th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()] };
    let resid = |x: &[f64; 4]| -> f64 {
        (0..3).map(|i| (eval_f64(&sys.f[i], x) - target[i]).powi(2)).sum::<f64>().sqrt() / scale
    };
    // For a sphere point, the best z among the real roots of D(., q); if `near` is given, the
    // root closest to it (keeps one branch during refinement).
    let best_z = |q: [f64; 3], near: Option<f64>| -> Option<([f64; 4], f64)> {
        let x0 = [0.0, q[0], q[1], q[2]];
        let c: Vec<f64> = dz.iter().map(|p| eval_f64(p, &x0)).collect();
        let roots = real_roots_cubic(&c);
        let mut best: Option<([f64; 4], f64)> = None;
        for z in roots {
            let x = [z, q[0], q[1], q[2]];
            let r = match near {
                Some(nz) => (z - nz).abs(),
                None => resid(&x),
            };
            if best.as_ref().map(|b| r < b.1).unwrap_or(true) {
                best = Some((x, r));
            }
        }
        best.map(|(x, _)| (x, resid(&x)))
    };
    let mut cands: Vec<(f64, f64, f64)> = Vec::new();
    let (nt, np) = (240, 480);
    for i in 0..=nt {
        let th = std::f64::consts::PI * i as f64 / nt as f64;
        for j in 0..np {
            let ph = 2.0 * std::f64::consts::PI * j as f64 / np as f64;
            if let Some((_, r)) = best_z(point(th, ph), None) {
                cands.push((r, th, ph));
            }
        }
    }
    cands.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap_or(std::cmp::Ordering::Equal));
    let mut best: Option<Preimage> = None;
    for &(_, th0, ph0) in cands.iter().take(24) {
        // Nelder-Mead in (theta, phi), z = the root nearest to the start's best root.
        let Some((x0, _)) = best_z(point(th0, ph0), None) else { continue };
        let zref = std::cell::Cell::new(x0[0]);
        let f = |v: [f64; 2]| -> f64 {
            match best_z(point(v[0], v[1]), Some(zref.get())) {
                Some((x, r)) => {
                    zref.set(x[0]);
                    r
                }
                None => f64::INFINITY,
            }
        };
        let h = std::f64::consts::PI / nt as f64;
        let (v, _) = nelder_mead::<2>(&f, [th0, ph0], h, 600);
        if let Some((x, r)) = best_z(point(v[0], v[1]), Some(zref.get())) {
            if best.as_ref().map(|bp| r < bp.residual).unwrap_or(true) {
                best = Some(Preimage { x, residual: r });
            }
        }
    }
    best
}

/// Nelder-Mead minimisation in n dimensions (n + 1 simplex vertices), fixed iteration count.
/// A shrink re-evaluates the vertices from the second best to the worst (the order matters to
/// objectives with state, such as the z-continuation of `preimage`).
fn nelder_mead<const N: usize>(f: &dyn Fn([f64; N]) -> f64, start: [f64; N], step: f64, iters: usize) -> ([f64; N], f64) {
    let mut simplex: Vec<[f64; N]> = vec![start; N + 1];
    for (i, v) in simplex.iter_mut().enumerate().skip(1) {
        v[i - 1] += step;
    }
    let mut vals: Vec<f64> = simplex.iter().map(|v| f(*v)).collect();
    for _ in 0..iters {
        let mut idx: Vec<usize> = (0..=N).collect();
        idx.sort_by(|&a, &b| vals[a].partial_cmp(&vals[b]).unwrap_or(std::cmp::Ordering::Equal));
        let (b, w, sw) = (idx[0], idx[N], idx[N - 1]);
        let mut cen = [0.0; N];
        for &k in &idx[..N] {
            for d in 0..N {
                cen[d] += simplex[k][d] / N as f64;
            }
        }
        let lerp = |t: f64| -> [f64; N] {
            let mut p = [0.0; N];
            for d in 0..N {
                p[d] = cen[d] + t * (simplex[w][d] - cen[d]);
            }
            p
        };
        let refl = lerp(-1.0);
        let fr = f(refl);
        if fr < vals[b] {
            let exp = lerp(-2.0);
            let fe = f(exp);
            if fe < fr {
                simplex[w] = exp;
                vals[w] = fe;
            } else {
                simplex[w] = refl;
                vals[w] = fr;
            }
        } else if fr < vals[sw] {
            simplex[w] = refl;
            vals[w] = fr;
        } else {
            let con = lerp(0.5);
            let fc = f(con);
            if fc < vals[w] {
                simplex[w] = con;
                vals[w] = fc;
            } else {
                let best = simplex[b];
                for &k in &idx[1..] {
                    for d in 0..N {
                        simplex[k][d] = (simplex[k][d] + best[d]) / 2.0;
                    }
                    vals[k] = f(simplex[k]);
                }
            }
        }
    }
    let k = (0..=N).min_by(|&a, &b| vals[a].partial_cmp(&vals[b]).unwrap_or(std::cmp::Ordering::Equal)).unwrap_or(0);
    (simplex[k], vals[k])
}

/// Search over all of V, including the vertical components (where D vanishes for every z and
/// the cubic in z is identically zero): minimise |F - target| / scale + |D| / |D|_scale over
/// (theta, phi, z). The reported residual is |F - target| / scale at a point with
/// |D| / |D|_scale below the same threshold.
pub fn real_preimage_any(sys: &DkpSystem, target: [f64; 3]) -> Option<Preimage> {
    if let Some(p) = real_preimage(sys, target) {
        if p.residual < 1e-7 {
            return Some(p);
        }
    }
    let scale = 1.0 + target.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let zmax = (target[0].abs().sqrt() + 1.0) * 1.5 + 1.0;
    let dscale: f64 = sys.jac_det.terms().map(|(_, c)| c.to_f64().abs()).sum::<f64>() * zmax.powi(3);
    let x_of = |v: [f64; 3]| -> [f64; 4] { [v[2], v[0].sin() * v[1].cos(), v[0].sin() * v[1].sin(), v[0].cos()] };
    let fres = |x: &[f64; 4]| -> f64 { (0..3).map(|i| (eval_f64(&sys.f[i], x) - target[i]).powi(2)).sum::<f64>().sqrt() / scale };
    let obj = |v: [f64; 3]| -> f64 {
        let x = x_of(v);
        fres(&x) + eval_f64(&sys.jac_det, &x).abs() / dscale
    };
    let mut cands: Vec<(f64, [f64; 3])> = Vec::new();
    let (nt, np, nz) = (40, 80, 40);
    for i in 0..=nt {
        for j in 0..np {
            for k in 0..=nz {
                let v = [
                    std::f64::consts::PI * i as f64 / nt as f64,
                    2.0 * std::f64::consts::PI * j as f64 / np as f64,
                    -zmax + 2.0 * zmax * k as f64 / nz as f64,
                ];
                cands.push((obj(v), v));
            }
        }
    }
    cands.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap_or(std::cmp::Ordering::Equal));
    let mut best: Option<Preimage> = None;
    for &(_, v0) in cands.iter().take(30) {
        let (v, _) = nelder_mead::<3>(&obj, v0, 0.05, 3000);
        let x = x_of(v);
        let dval = eval_f64(&sys.jac_det, &x).abs() / dscale;
        let r = fres(&x).max(dval);
        if best.as_ref().map(|b| r < b.residual).unwrap_or(true) {
            best = Some(Preimage { x, residual: r });
        }
    }
    best
}
