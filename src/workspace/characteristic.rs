//! Characteristic curves of a workspace slice z = z0 (the paper's section 2.4), exactly: the
//! poses whose joint image lies on the discriminant variety, other than the singular ones.
//!
//! In the stereographic chart of the slice, (s, t) in the unit disk, the unit quaternion part is
//! q(s, t) = (2s, 2t, 1 - m) / (1 + m), m = s^2 + t^2 (OM1: (q2, q3, q4); OM2: (q2, q3, q1)), so
//! the chart coordinate is positive exactly on the open disk. Both
//!   D_s = D(z0, q(s, t)) (1 + m)^9          (the singularity curve, degree <= 18) and
//!   C_s = DV(rho^2(z0, q(s, t))) (1 + m)^(4d)  (d = deg DV; degree <= 8d)
//! are polynomials with rational coefficients (the DV is symmetric in u2, u3, so its value at
//! u2, u3 = F2 +- sqrt3 F3 is rational: it is computed in Q(sqrt3) and its sqrt3 part checked to
//! vanish). Over a fold of the singular surface the composite vanishes to second order, so
//! C_s = D_s^2 K_s: K_s is the characteristic curve. It is found by interpolating C_s / D_s^2 at
//! integer nodes (degree <= 8d - 36 in each variable) and the identity C_s = D_s^2 K_s is then
//! checked exactly at (8d + 1)^2 integer nodes, which proves it (both sides have degree <= 8d in
//! each variable). The poses of {K_s = 0} minus {D_s = 0} are those whose joint image is on the
//! DV while they themselves are regular: the curves that cut aspects into uniqueness domains.
//!
//! Why by hand: no crate composes a rational polynomial with rational maps and divides exactly;
//! the evaluation and interpolation below need only exact rationals (rug).

use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;

/// The exact characteristic curve of one slice.
#[derive(Clone, Debug)]
pub struct CharacteristicSlice {
    pub om: Om,
    pub z0: Rational,
    /// D_s(s, t): det A on the slice, times (1 + m)^9.
    pub singular: MPoly,
    /// K_s(s, t) = C_s / D_s^2, primitive with integer coefficients.
    pub characteristic: MPoly,
    /// The DV's degree d and the bound 8d on the degree of C_s.
    pub dv_degree: u32,
    /// Number of nodes at which C_s = D_s^2 K_s was checked exactly ((8d + 1)^2).
    pub identity_nodes: usize,
}

/// p + q sqrt3, exact.
#[derive(Clone, Debug)]
struct Q3(Rational, Rational);

impl Q3 {
    fn mul(&self, o: &Q3) -> Q3 {
        let a = Rational::from(&self.0 * &o.0) + Rational::from(&self.1 * &o.1) * 3u32;
        let b = Rational::from(&self.0 * &o.1) + Rational::from(&self.1 * &o.0);
        Q3(a, b)
    }
}

/// The unit quaternion part of the chart point (s, t) in the mode's unknown order.
pub fn pose_at(om: Om, z0: &Rational, s: &Rational, t: &Rational) -> [Rational; 4] {
    let m = Rational::from(s * s) + Rational::from(t * t);
    let den = Rational::from(&m + 1u32);
    let a = Rational::from(s * 2u32) / &den;
    let b = Rational::from(t * 2u32) / &den;
    let w = Rational::from(1 - m) / &den;
    match om {
        Om::One => [z0.clone(), a, b, w],
        Om::Two => [z0.clone(), w, a, b],
    }
}

/// DV at the joint image of the pose x (exact; the sqrt3 part must vanish).
fn dv_at(dv: &MPoly, f: &[MPoly; 3], x: &[Rational; 4]) -> Result<Rational, String> {
    let (a, b, c) = (f[0].eval(x), f[1].eval(x), f[2].eval(x));
    let u = [Q3(a, Rational::new()), Q3(b.clone(), c.clone()), Q3(b, -c)];
    let deg = dv.degree().unwrap_or(0) as usize;
    let pows: Vec<Vec<Q3>> = u
        .iter()
        .map(|x| {
            let mut v = vec![Q3(Rational::from(1), Rational::new())];
            for k in 1..=deg {
                let next = v[k - 1].mul(x);
                v.push(next);
            }
            v
        })
        .collect();
    let mut sum = Q3(Rational::new(), Rational::new());
    for (e, coef) in dv.terms() {
        let t = pows[0][e[0] as usize].mul(&pows[1][e[1] as usize]).mul(&pows[2][e[2] as usize]);
        sum = Q3(sum.0 + Rational::from(&t.0 * coef), sum.1 + Rational::from(&t.1 * coef));
    }
    if sum.1 != 0 {
        return Err("the DV is not symmetric in u2, u3 (its value has a sqrt3 part)".into());
    }
    Ok(sum.0)
}

/// Newton interpolation at nodes x_0..x_n of values y: the coefficients in the monomial basis.
fn interpolate_1d(x: &[Rational], y: &[Rational]) -> Vec<Rational> {
    let n = x.len();
    let mut dd: Vec<Rational> = y.to_vec();
    for j in 1..n {
        for i in (j..n).rev() {
            dd[i] = Rational::from(&dd[i] - &dd[i - 1]) / Rational::from(&x[i] - &x[i - j]);
        }
    }
    // Horner from the top: p = dd[n-1]; p = p (X - x_i) + dd[i].
    let mut p = vec![dd[n - 1].clone()];
    for i in (0..n - 1).rev() {
        let mut q = vec![Rational::new(); p.len() + 1];
        for (k, c) in p.iter().enumerate() {
            q[k + 1] += c;
            q[k] -= Rational::from(c * &x[i]);
        }
        q[0] += &dd[i];
        p = q;
    }
    p
}

/// Integer nodes -n/2 .. n - n/2 (n + 1 of them).
fn nodes(n: usize) -> Vec<Rational> {
    (0..=n).map(|i| Rational::from(i as i64 - (n / 2) as i64)).collect()
}

/// The characteristic curve of the slice z = z0 of `om` for `design`, exactly (see the module
/// comment). Takes a few seconds (OM2) to about a minute (OM1).
pub fn characteristic_slice(design: &Design, om: Om, z0: &Rational) -> Result<CharacteristicSlice, String> {
    let sys = dkp_system(design, om);
    let dv = crate::cad::dvcache::proven_dv(design, om)?.dv.poly.clone();
    let d = dv.degree().ok_or("the DV is zero")?;
    let dq = sys.jac_det.terms().map(|(e, _)| e[1] + e[2] + e[3]).max().unwrap_or(0);
    let scale = |s: &Rational, t: &Rational, k: u32| {
        let m = Rational::from(s * s) + Rational::from(t * t) + 1u32;
        let mut p = Rational::from(1);
        for _ in 0..k {
            p *= &m;
        }
        p
    };
    let d_s = |s: &Rational, t: &Rational| Rational::from(sys.jac_det.eval(&pose_at(om, z0, s, t)) * scale(s, t, dq));
    let c_s = |s: &Rational, t: &Rational| -> Result<Rational, String> { Ok(dv_at(&dv, &sys.f, &pose_at(om, z0, s, t))? * scale(s, t, 4 * d)) };
    // D_s and K_s by interpolation (per-variable degrees 2 dq and 8d - 4 dq) on square grids.
    let grid_values = |xs: &[Rational], val: &dyn Fn(&Rational, &Rational) -> Result<Rational, String>| -> Result<Vec<Rational>, String> {
        xs.iter().flat_map(|s| xs.iter().map(move |t| val(s, t))).collect()
    };
    let deg_d = 2 * dq as usize;
    let deg_c = 8 * d as usize;
    if deg_c < 2 * deg_d {
        return Err("the DV's degree is too small for a characteristic factor".into());
    }
    let xd = nodes(deg_d);
    let singular = interpolate_tensor(&[xd.clone(), xd.clone()], grid_values(&xd, &|s, t| Ok(d_s(s, t)))?);
    // Nodes where D_s = 0 cannot give C_s / D_s^2: shift the grid until none vanishes.
    let deg_k = deg_c - 2 * deg_d;
    let mut shift = Rational::from((1, 3));
    let kpoly = loop {
        let xs: Vec<Rational> = nodes(deg_k).into_iter().map(|x| x + &shift).collect();
        if xs.iter().all(|s| xs.iter().all(|t| d_s(s, t) != 0)) {
            let vals = grid_values(&xs, &|s, t| {
                let dv = d_s(s, t);
                Ok(c_s(s, t)? / Rational::from(&dv * &dv))
            })?;
            let out = interpolate_tensor(&[xs.clone(), xs.clone()], vals);
            break out;
        }
        shift += Rational::from((1, 7));
        if shift > 3 {
            return Err("no interpolation grid avoids D = 0".into());
        }
    };
    // The identity C_s = D_s^2 K_s at (deg_c + 1)^2 nodes proves it (degrees <= deg_c per variable).
    let xs = nodes(deg_c);
    {
        use rayon::prelude::*;
        let bad = xs.par_iter().find_map_any(|s| {
            for t in &xs {
                let p = [s.clone(), t.clone()];
                let dv = singular.eval(&p);
                match c_s(s, t) {
                    Ok(c) if c == Rational::from(&dv * &dv) * kpoly.eval(&p) => {}
                    Ok(_) => return Some(format!("C_s != D_s^2 K_s at ({s}, {t}): the composite is not D^2 times a polynomial of degree {deg_k}")),
                    Err(e) => return Some(e),
                }
            }
            None
        });
        if let Some(e) = bad {
            return Err(e);
        }
    }
    // Integer primitive form.
    let characteristic = positive_multiple(&kpoly);
    Ok(CharacteristicSlice { om, z0: z0.clone(), singular, characteristic, dv_degree: d, identity_nodes: xs.len() * xs.len() })
}

/// The characteristic surface of a mode in 3D (z free), exactly: K(z, s, t) with
/// DV(rho^2(z, q(s, t))) (1 + m)^(4d) = D(z, s, t)^2 K(z, s, t), D = D(z, q(s, t)) (1 + m)^9.
#[derive(Clone, Debug)]
pub struct CharacteristicSurface {
    pub om: Om,
    /// D(z, s, t) (variables z, s, t).
    pub singular: MPoly,
    /// K(z, s, t), primitive with integer coefficients.
    pub characteristic: MPoly,
    pub dv_degree: u32,
    /// Nodes of the exact identity check ((2d dz_F + 1) (8d + 1)^2).
    pub identity_nodes: usize,
}

/// Tensor-product interpolation: `vals` on the grid xs[0] x xs[1] x ... (row-major, last axis
/// fastest) to the coefficients of the polynomial of those per-variable degrees.
fn interpolate_tensor(xs: &[Vec<Rational>], mut vals: Vec<Rational>) -> MPoly {
    let dims: Vec<usize> = xs.iter().map(|x| x.len()).collect();
    let n = dims.len();
    let stride = |a: usize| dims[a + 1..].iter().product::<usize>();
    for a in 0..n {
        let (len, st) = (dims[a], stride(a));
        let total: usize = dims.iter().product();
        for start in 0..total {
            // lines along axis a start where the axis-a index is 0
            if (start / st) % len != 0 {
                continue;
            }
            let line: Vec<Rational> = (0..len).map(|i| vals[start + i * st].clone()).collect();
            for (i, c) in interpolate_1d(&xs[a], &line).into_iter().enumerate() {
                vals[start + i * st] = c;
            }
        }
    }
    let mut out = MPoly::zero(n);
    for (idx, c) in vals.into_iter().enumerate() {
        if c != 0 {
            let e: Vec<u32> = (0..n).map(|a| ((idx / stride(a)) % dims[a]) as u32).collect();
            out.add_term(e, c);
        }
    }
    out
}

/// The coefficients (low to high) of a polynomial in the last variable only.
fn univariate(p: &MPoly, var: usize, deg: usize) -> Vec<Rational> {
    let mut c = vec![Rational::new(); deg + 1];
    for (e, v) in p.terms() {
        c[e[var] as usize] += v;
    }
    c
}

fn horner(c: &[Rational], x: &Rational) -> Rational {
    c.iter().rev().fold(Rational::new(), |acc, v| acc * x + v)
}

/// The characteristic surface of `om` for `design` (see [`CharacteristicSurface`]): K by tensor
/// interpolation of C / D^2, the identity C = D^2 K checked exactly on a tensor grid of the
/// degree bounds of C (which proves it). OM2 takes about a minute, OM1 about a quarter of an hour.
pub fn characteristic_surface(design: &Design, om: Om) -> Result<CharacteristicSurface, String> {
    use rayon::prelude::*;
    let sys = dkp_system(design, om);
    let dv = crate::cad::dvcache::proven_dv(design, om)?.dv.poly.clone();
    let d = dv.degree().ok_or("the DV is zero")?;
    let dq = sys.jac_det.terms().map(|(e, _)| e[1] + e[2] + e[3]).max().unwrap_or(0);
    let dz_d = sys.jac_det.degree_in(0).unwrap_or(0) as usize;
    let dz_f = sys.f.iter().map(|f| f.degree_in(0).unwrap_or(0)).max().unwrap_or(0) as usize;
    let powm = |s: &Rational, t: &Rational, k: u32| {
        let m = Rational::from(s * s) + Rational::from(t * t) + 1u32;
        let mut p = Rational::from(1);
        for _ in 0..k {
            p *= &m;
        }
        p
    };
    let d_at = |z: &Rational, s: &Rational, t: &Rational| Rational::from(sys.jac_det.eval(&pose_at(om, z, s, t)) * powm(s, t, dq));
    let c_at = |z: &Rational, s: &Rational, t: &Rational| -> Result<Rational, String> { Ok(dv_at(&dv, &sys.f, &pose_at(om, z, s, t))? * powm(s, t, 4 * d)) };
    let (cz, cst) = (dz_f * d as usize, 8 * d as usize);
    let (dz, dst) = (dz_d, 2 * dq as usize);
    if cz < 2 * dz || cst < 2 * dst {
        return Err("the DV's degree is too small for a characteristic factor".into());
    }
    let grid3 = |nz: usize, nst: usize, shift: &Rational| -> Vec<Vec<Rational>> {
        vec![nodes(nz).into_iter().map(|x| x + shift).collect(), nodes(nst).into_iter().map(|x| x + shift).collect(), nodes(nst).into_iter().map(|x| x + shift).collect()]
    };
    let eval_grid = |xs: &[Vec<Rational>], f: &(dyn Fn(&Rational, &Rational, &Rational) -> Result<Rational, String> + Sync)| -> Result<Vec<Rational>, String> {
        let pts: Vec<(usize, usize, usize)> = (0..xs[0].len()).flat_map(|i| (0..xs[1].len()).flat_map(move |j| (0..xs[2].len()).map(move |k| (i, j, k)))).collect();
        pts.par_iter().map(|&(i, j, k)| f(&xs[0][i], &xs[1][j], &xs[2][k])).collect()
    };
    let zero = Rational::new();
    let singular = interpolate_tensor(&grid3(dz, dst, &zero), eval_grid(&grid3(dz, dst, &zero), &|z, s, t| Ok(d_at(z, s, t)))?);
    let (kz, kst) = (cz - 2 * dz, cst - 2 * dst);
    let mut shift = Rational::from((1, 3));
    let characteristic = loop {
        let xs = grid3(kz, kst, &shift);
        let dvals = eval_grid(&xs, &|z, s, t| Ok(d_at(z, s, t)))?;
        if dvals.iter().all(|v| *v != 0) {
            let mut vals = eval_grid(&xs, &|z, s, t| c_at(z, s, t))?;
            for (v, dv) in vals.iter_mut().zip(&dvals) {
                *v /= Rational::from(dv * dv);
            }
            break interpolate_tensor(&xs, vals);
        }
        shift += Rational::from((1, 7));
        if shift > 3 {
            return Err("no interpolation grid avoids D = 0".into());
        }
    };
    // Identity on the degree grid of C: per z node, substitute z; per s node, s; Horner in t.
    let xs = grid3(cz, cst, &zero);
    let bad = xs[0].par_iter().find_map_any(|z| {
        let (kz_, dz_) = (characteristic.eval_var(0, z), singular.eval_var(0, z));
        for s in &xs[1] {
            let (ku, du) = (univariate(&kz_.eval_var(1, s), 2, kst), univariate(&dz_.eval_var(1, s), 2, dst));
            for t in &xs[2] {
                let dv = horner(&du, t);
                match c_at(z, s, t) {
                    Ok(c) if c == Rational::from(&dv * &dv) * horner(&ku, t) => {}
                    Ok(_) => return Some(format!("C != D^2 K at ({z}, {s}, {t})")),
                    Err(e) => return Some(e),
                }
            }
        }
        None
    });
    if let Some(e) = bad {
        return Err(e);
    }
    let n = xs.iter().map(|x| x.len()).product();
    Ok(CharacteristicSurface { om, singular, characteristic: positive_multiple(&characteristic), dv_degree: d, identity_nodes: n })
}

/// The primitive integer form of p as a *positive* multiple of p (so its sign is that of
/// DV(rho^2) where D != 0; `primitive_part` follows the leading coefficient's sign instead).
fn positive_multiple(p: &MPoly) -> MPoly {
    let pp = p.primitive_part();
    match p.terms().next() {
        Some((e, c)) if (pp.coeff(e) > 0) != (*c > 0) => pp.scale(&Rational::from(-1)),
        _ => pp,
    }
}
