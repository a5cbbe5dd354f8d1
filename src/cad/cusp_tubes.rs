//! Certified cusp tubes (`rps3/cusp-tubes/1`, issue 15 item 4): the cusp curves of the DV in
//! joint space followed between the slices by interval continuation.
//!
//! Starts: the slice cusps whose real triple point is certified (`elim::slice::cusp_cert`,
//! Krawczyk on the cusp system). From each start not yet covered, the branch of the cusp system
//! is followed in u1 both ways: an f64 Newton step predicts the zero at the next u1, a box
//! around the zeros at both ends and the middle is tested by the checker's own parametric
//! Krawczyk test (`verify::cusp_tubes`, which the producer calls: a box is kept only when the
//! checker accepts it), the step grows on success and halves on failure. A branch stops at the
//! box's u1 ends, when its (u2, u3) leave the box, or when the step falls below `MIN_STEP`
//! (near a point where branches meet, or the cusp system is singular).

use crate::cert::cusp_tubes::{CuspTube, CuspTubesCertificate, CuspTubesClaim, TubeBox, TubeClaim, CUSP_TUBES_SCHEMA};
use crate::interval::F64I;
use crate::robot::algebra::eval_f64;
use crate::robot::{Design, Om};
use crate::solve::exact;
use crate::verify::cusp_tubes::{invert, CuspSystem};
use rayon::prelude::*;
use rug::Rational;

/// Smallest u1 step tried before a branch is given up.
pub const MIN_STEP: f64 = 1.0 / 65536.0;
/// Largest u1 step.
pub const MAX_STEP: f64 = 0.25;
/// Most boxes per branch direction.
pub const MAX_BOXES: usize = 4000;

/// A start: u1, a point near the zero of G, and the kernel column.
#[derive(Clone, Debug)]
pub struct TubeStart {
    pub u1: f64,
    pub x: [f64; 4],
    pub column: usize,
}

/// A u1 value on the dyadic grid 2^-30 (exact in f64 and short in text).
fn on_grid(a: f64) -> f64 {
    (a * (1u64 << 30) as f64).round() / (1u64 << 30) as f64
}

fn g_at(cs: &CuspSystem, x: &[f64; 4], u1: f64) -> [f64; 4] {
    let mut g: [f64; 4] = std::array::from_fn(|i| eval_f64(&cs.g[i], x));
    g[0] -= u1;
    g
}

fn jac_at(cs: &CuspSystem, x: &[f64; 4]) -> [[f64; 4]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|v| eval_f64(&cs.jac[i][v], x)))
}

/// Newton's method on G(., u1) from `x` (f64; guides only).
fn newton(cs: &CuspSystem, mut x: [f64; 4], u1: f64) -> Option<[f64; 4]> {
    for _ in 0..40 {
        let g = g_at(cs, &x, u1);
        let y = invert(jac_at(cs, &x))?;
        let dx: [f64; 4] = std::array::from_fn(|i| (0..4).map(|j| y[i][j] * g[j]).sum());
        for i in 0..4 {
            x[i] -= dx[i];
        }
        let step = dx.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        if !step.is_finite() {
            return None;
        }
        if step < 1e-15 * (1.0 + x.iter().fold(0.0f64, |m, v| m.max(v.abs()))) {
            return Some(x);
        }
    }
    let g = g_at(cs, &x, u1);
    (g.iter().fold(0.0f64, |m, v| m.max(v.abs())) < 1e-9).then_some(x)
}

/// One box for u1 in [a, b] (a < b) between the zeros xa (at a) and xb (at b), or None when no
/// inflation of their hull passes the checker's test.
fn tube_box(cs: &CuspSystem, a: f64, b: f64, xa: &[f64; 4], xb: &[f64; 4]) -> Option<([F64I; 4], [f64; 4])> {
    let mid = on_grid(0.5 * (a + b));
    let xm = newton(cs, *xa, mid)?;
    let u1 = F64I::new(a, b);
    // a coordinate that hardly moves along the branch still needs room for the others' errors:
    // every margin has a share of the largest spread
    let spread: [f64; 4] = std::array::from_fn(|i| xa[i].max(xb[i]).max(xm[i]) - xa[i].min(xb[i]).min(xm[i]));
    let widest = spread.iter().fold(0.0f64, |m, &v| m.max(v));
    for grow in [0.25, 1.0, 4.0] {
        let x: [F64I; 4] = std::array::from_fn(|i| {
            let lo = xa[i].min(xb[i]).min(xm[i]);
            let hi = xa[i].max(xb[i]).max(xm[i]);
            let r = grow * (spread[i] + 0.25 * widest) + 1e-10 * (1.0 + xm[i].abs());
            F64I::new(lo - r, hi + r)
        });
        if cs.krawczyk(&x, u1, &xm) && cs.kernel_nonzero(&x) {
            return Some((x, xm));
        }
    }
    None
}

/// A box of a branch before it is written: u1 range, x-box, centre, and the zero at its start.
#[derive(Clone, Debug)]
struct RawBox {
    a: f64,
    b: f64,
    x: [F64I; 4],
    centre: [f64; 4],
    xa: [f64; 4],
}

/// Follows the branch from (u1, x) in direction `dir` (+1 or -1) while u1 stays in
/// [u1_lo, u1_hi] and (u2, u3) meets the u-box.
fn follow(cs: &CuspSystem, start: &TubeStart, dir: f64, ubox: &[f64; 6]) -> Vec<RawBox> {
    let mut out: Vec<RawBox> = Vec::new();
    let (mut a, mut x) = (start.u1, start.x);
    let mut prev: Option<(f64, [f64; 4])> = None;
    let mut h = 1.0 / 64.0;
    while out.len() < MAX_BOXES && h >= MIN_STEP {
        let limit = if dir > 0.0 { ubox[1] } else { ubox[0] };
        if (limit - a) * dir <= 0.0 {
            break;
        }
        let b = if (limit - a) * dir <= h { limit } else { on_grid(a + dir * h) };
        // linear predictor from the previous zero
        let guess: [f64; 4] = match prev {
            Some((ap, p)) if ap != a => std::array::from_fn(|i| x[i] + (x[i] - p[i]) * ((b - a) / (a - ap))),
            _ => x,
        };
        let Some(xb) = newton(cs, guess, b).or_else(|| newton(cs, x, b)) else {
            h *= 0.5;
            continue;
        };
        let (lo, hi, xlo, xhi) = if dir > 0.0 { (a, b, x, xb) } else { (b, a, xb, x) };
        match tube_box(cs, lo, hi, &xlo, &xhi) {
            Some((bx, centre)) => {
                let (u2, u3) = cs.u23(&bx);
                out.push(RawBox { a: lo, b: hi, x: bx, centre, xa: xlo });
                prev = Some((a, x));
                a = b;
                x = xb;
                h = (h * 1.5).min(MAX_STEP);
                if u2.hi < ubox[2] || u2.lo > ubox[3] || u3.hi < ubox[4] || u3.lo > ubox[5] {
                    break;
                }
            }
            None => h *= 0.5,
        }
    }
    out
}

/// Whether a raw branch covers the start's point of joint space: its u1 inside a box whose
/// (u2, u3) enclosure holds the start's image (within 1e-9). Several real cusp poses lie above
/// one point of a cusp curve ((z, q) and (z, -q) are one pose; mirror poses are others): one
/// tube per curve of joint space is kept.
fn covers(cs: &CuspSystem, boxes: &[RawBox], s: &TubeStart) -> bool {
    let s3 = 3f64.sqrt();
    let (f2, f3) = (eval_f64(&cs.f2, &s.x), eval_f64(&cs.f3, &s.x));
    let (u2, u3) = (f2 + s3 * f3, f2 - s3 * f3);
    boxes.iter().any(|b| {
        let (e2, e3) = cs.u23(&b.x);
        b.a <= s.u1 && s.u1 <= b.b && e2.lo - 1e-9 <= u2 && u2 <= e2.hi + 1e-9 && e3.lo - 1e-9 <= u3 && u3 <= e3.hi + 1e-9
    })
}

/// The certified slice cusp poses of the slices `rho1s`, as starts (u1 inside the box only).
pub fn starts(design: &Design, om: Om, rho1s: &[Rational]) -> Result<Vec<TubeStart>, String> {
    let proven = super::dvcache::proven_dv(design, om)?;
    let mut out: Vec<TubeStart> = rho1s
        .par_iter()
        .flat_map_iter(|r| {
            let (cusps, _) = crate::elim::slice::cusps::slice_cusps_of(design, om, &proven.dv.poly, r, 40);
            let u1 = Rational::from(r * r).to_f64();
            cusps
                .into_iter()
                .filter_map(|c| c.certified)
                .map(|k| TubeStart { u1, x: std::array::from_fn(|i| 0.5 * (k.x_box[i][0] + k.x_box[i][1])), column: k.kernel_column })
                .collect::<Vec<_>>()
        })
        .collect();
    out.sort_by(|p, q| p.u1.total_cmp(&q.u1));
    Ok(out)
}

/// The tubes through `starts`, in the u-box `ubox` (u1, u2, u3 lo/hi), as a certificate.
pub fn cusp_tubes(design: &Design, om: Om, starts: &[TubeStart], ubox: &[f64; 6]) -> CuspTubesCertificate {
    let systems: Vec<CuspSystem> = (0..4).map(|j| CuspSystem::new(design, om, j)).collect();
    let mut branches: Vec<(usize, Vec<RawBox>)> = Vec::new();
    for s in starts {
        if branches.iter().any(|(j, b)| covers(&systems[*j], b, s)) {
            continue;
        }
        let cs = &systems[s.column];
        let Some(x0) = newton(cs, s.x, on_grid(s.u1)) else { continue };
        let s0 = TubeStart { u1: on_grid(s.u1), x: x0, column: s.column };
        let (down, up) = rayon::join(|| follow(cs, &s0, -1.0, ubox), || follow(cs, &s0, 1.0, ubox));
        let mut boxes: Vec<RawBox> = down.into_iter().rev().collect();
        boxes.extend(up);
        if !boxes.is_empty() {
            branches.push((s.column, boxes));
        }
    }
    let mut tubes = Vec::new();
    let mut claims = Vec::new();
    for (column, boxes) in branches {
        let cs = &systems[column];
        let text = |v: f64| exact(v);
        let pair = |i: F64I| [text(i.lo), text(i.hi)];
        let mut out = Vec::new();
        let (mut h2, mut h3) = (None::<F64I>, None::<F64I>);
        for (k, b) in boxes.iter().enumerate() {
            let (u2, u3) = cs.u23(&b.x);
            let hull = |h: Option<F64I>, u: F64I| Some(h.map_or(u, |h| F64I::new(h.lo.min(u.lo), h.hi.max(u.hi))));
            h2 = hull(h2, u2);
            h3 = hull(h3, u3);
            out.push(TubeBox {
                u1: [text(b.a), text(b.b)],
                x: std::array::from_fn(|i| pair(b.x[i])),
                centre: std::array::from_fn(|i| text(b.centre[i])),
                link: (k > 0).then(|| std::array::from_fn(|i| text(b.xa[i]))),
            });
        }
        let (h2, h3) = (h2.unwrap_or(F64I::ZERO), h3.unwrap_or(F64I::ZERO));
        claims.push(TubeClaim { u1: [text(boxes[0].a), text(boxes[boxes.len() - 1].b)], boxes: boxes.len(), u2: pair(h2), u3: pair(h3) });
        tubes.push(CuspTube { kernel_column: column, boxes: out });
    }
    CuspTubesCertificate {
        schema: CUSP_TUBES_SCHEMA.to_string(),
        g: design.g.to_string(),
        h: design.h.to_string(),
        om: om.number(),
        tubes,
        claim: CuspTubesClaim { tubes: claims },
    }
}

/// Centre lines of the tubes in joint space (rho1, rho2, rho3): one point per box end, from the
/// zero of G there (for plots; the boxes are the proof).
pub fn centre_lines(cert: &CuspTubesCertificate, design: &Design, om: Om) -> Vec<Vec<[f64; 3]>> {
    let systems: Vec<CuspSystem> = (0..4).map(|j| CuspSystem::new(design, om, j)).collect();
    let s3 = 3f64.sqrt();
    cert.tubes
        .iter()
        .map(|t| {
            let cs = &systems[t.kernel_column.min(3)];
            t.boxes
                .iter()
                .filter_map(|b| {
                    let c: [f64; 4] = std::array::from_fn(|i| b.centre[i].parse::<Rational>().map(|q| q.to_f64()).unwrap_or(f64::NAN));
                    let u1: f64 = 0.5 * (b.u1[0].parse::<Rational>().ok()?.to_f64() + b.u1[1].parse::<Rational>().ok()?.to_f64());
                    let (f2, f3) = (eval_f64(&cs.f2, &c), eval_f64(&cs.f3, &c));
                    let (u2, u3) = (f2 + s3 * f3, f2 - s3 * f3);
                    (u1 >= 0.0 && u2 >= 0.0 && u3 >= 0.0).then(|| [u1.sqrt(), u2.sqrt(), u3.sqrt()])
                })
                .collect()
        })
        .collect()
}
