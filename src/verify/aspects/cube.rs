//! rps3/aspects/2: the paper's chart (z in R, open hemisphere w > 0) in cube charts.
//!
//! Why a second schema: the stereographic E of schema 1 has degree 21 (large cancelling
//! coefficients), its chart boundary m = 1 is curved (monotone leaves along A or B cannot touch
//! it), and its C/A leaves use |E|, which is not the same function in two charts, so they must
//! stay away from every chart seam, while OM2's singular circle crosses the equator. Here:
//! - D is homogenised in q (D is odd in q: every term has odd degree, checked) to D_h, positively
//!   homogeneous of degree dq (9) in q. On the cube face q_c = s (|other coordinates| <= 1) the
//!   chart polynomial F(z, u, v) = D_h(z, q(u, v)) has the sign of D at the pose q/|q|: degree
//!   dq in (u, v), 3 in z, no cancellation blow-up.
//! - Faces: top (w = 1, (u, v) = (qa, qb) in [-1, 1]^2) and the four sides q_c = s, c in {qa, qb},
//!   (u, v) = (the other of qa, qb, w) in [-1, 1] x [0, 1]: the chart boundary w = 0 is the plane
//!   v = 0 of a side face. Each face has the slab |z| <= 8 and the tails z = +-1/tau, tau in
//!   (0, 1/8], T = tau^3 F(+-1/tau, u, v): 15 trees.
//! - C and A leaves test the chart-independent function g = D on the pose manifold, in chart
//!   coordinates g = F / P^(dq/2), P = 1 + u^2 + v^2 = |q|^2: V = 2 P grad F - dq F grad P is a
//!   positive multiple (2 P^(dq/2+1)) of grad g and W = 4 P^2 Hess F - 2 dq P (grad F grad P^T +
//!   grad P grad F^T) - 2 dq F P Hess P + dq (dq + 2) F grad P grad P^T one (4 P^(dq/2+2)) of
//!   Hess g, everywhere. So the C/A checks exclude local extrema of D itself, in any chart.

use super::triple::*;
use super::*;

/// Schema of the cube-chart certificate (chart space).
pub const SCHEMA2: &str = crate::cert::aspects::ASPECTS_SCHEMA_V2;
/// The five faces of the cube chart of the open hemisphere: (fixed coordinate in (qa, qb, w),
/// its value). Face 0 is the top w = 1; faces 1..=4 are the sides, with v = w >= 0.
pub const CUBE_FACES: [(usize, i8); 5] = [(2, 1), (0, 1), (0, -1), (1, 1), (1, -1)];
/// Number of trees: 5 faces x (slab, tail z = +1/tau, tail z = -1/tau); tree = 3 face + part.
pub const CUBE_TREES: usize = 15;
/// q = (qa, qb, w) of the point (u, v) of a face.
pub fn face_point(face: usize, u: f64, v: f64) -> [f64; 3] {
    let (c, s) = CUBE_FACES[face];
    match c {
        2 => [u, v, 1.0],
        0 => [s as f64, u, v],
        _ => [u, s as f64, v],
    }
}

/// Root box of tree t (coordinates (x0, u, v), x0 = z on the slab, tau on the tails).
pub fn cube_root(t: usize) -> ([f64; 3], [f64; 3]) {
    let (face, part) = (t / 3, t % 3);
    let vlo = if face == 0 { -1.0 } else { 0.0 };
    if part == 0 {
        ([-Z_SLAB, -1.0, vlo], [Z_SLAB, 1.0, 1.0])
    } else {
        ([0.0, -1.0, vlo], [1.0 / Z_SLAB, 1.0, 1.0])
    }
}

/// Centre and half-widths of a box, both exact (None if the f64 midpoint is not exact, which
/// never happens for the dyadic boxes of the trees).
pub(super) fn exact_centre(lo: &[f64; 3], hi: &[f64; 3]) -> Option<([f64; 3], [f64; 3])> {
    let c: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
    let r: [f64; 3] = std::array::from_fn(|k| 0.5 * (hi[k] - lo[k]));
    if (0..3).all(|k| c[k] - r[k] == lo[k] && c[k] + r[k] == hi[k] && r[k] >= 0.0) {
        Some((c, r))
    } else {
        None
    }
}

/// Whether the polynomial `s` (expanded at the centre of a box of half-widths r) has sign `want`
/// on the whole closed box: its range, or certified monotonicity along an axis and the sign on
/// both end faces, or both halves of a bisection (the halves re-expanded from s).
pub fn sign_shifted(s: &Poly3, r: &[f64; 3], want: i8, depth: u32) -> bool {
    if sign_of(s.range(r, [0, 0, 0])) == Some(want) {
        return true;
    }
    if depth == 0 || work_exhausted() {
        return false;
    }
    for k in 0..3 {
        if r[k] == 0.0 || s.n[k] < 2 {
            continue;
        }
        let mut d = [0usize; 3];
        d[k] = 1;
        if sign_of(s.range(r, d)).is_some() {
            let mut rf = *r;
            rf[k] = 0.0;
            return sign_shifted(&s.face(k, r[k]), &rf, want, depth - 1) && sign_shifted(&s.face(k, -r[k]), &rf, want, depth - 1);
        }
    }
    let k = (0..3).filter(|&k| s.n[k] > 1).max_by(|&a, &b| r[a].partial_cmp(&r[b]).unwrap_or(std::cmp::Ordering::Equal));
    let Some(k) = k else { return false };
    if r[k] == 0.0 {
        return false;
    }
    let mut rh = *r;
    rh[k] = 0.5 * r[k];
    [-1.0, 1.0].iter().all(|&sg| {
        let mut c = [0.0; 3];
        c[k] = sg * rh[k];
        sign_shifted(&s.shift(&c), &rh, want, depth - 1)
    })
}

/// The boundary of the chart inside a tree's boxes: axis 0 (tau = 0, tails) and axis 2 (v = 0,
/// side faces) are excluded planes; `vanish[m]` (m a mask of bits 0, 1 and 2 with at least one
/// excluded bit; bit 1 stands for the plane u = 0) says whether the tree's polynomial vanishes
/// identically on {x_j = 0 for j in m} (exact, from its terms).
#[derive(Clone, Copy, Debug, Default)]
pub struct OpenFaces {
    pub excluded: [bool; 3],
    pub vanish: [bool; 8],
}

/// The excluded planes of tree t and the exact vanishing of its polynomial p on them.
pub fn open_faces(t: usize, p: &MPoly) -> OpenFaces {
    let excluded = [t % 3 > 0, false, t / 3 > 0];
    let mut vanish = [false; 8];
    for m in 1usize..8 {
        let bits_ok = (0..3).all(|j| m >> j & 1 == 0 || excluded[j] || j == 1);
        let has_excluded = (0..3).any(|j| m >> j & 1 == 1 && excluded[j]);
        if bits_ok && has_excluded {
            vanish[m] = !p.terms().any(|(e, c)| *c != 0 && (0..3).all(|j| m >> j & 1 == 0 || e[j] == 0));
        }
    }
    OpenFaces { excluded, vanish }
}

/// What the open-part sign proofs may use: the excluded planes and exact vanishing of the
/// polynomial (`of`); the same for its partial derivatives (`dof`: a derivative's sign may then
/// itself be proven on the open part, one level deep); and `null_u` (-1 / +1: the low / high
/// face along u of the *original* box lies on the plane u = 0; only faces of the original box
/// qualify, bisection never creates one).
#[derive(Clone, Copy)]
pub struct OpenCtx<'a> {
    pub of: &'a OpenFaces,
    pub dof: Option<&'a [OpenFaces; 3]>,
    pub null_u: i8,
}

/// Sign `want` on the box minus its faces on excluded planes (`at_zero[k]`: the low face along k
/// lies on the excluded plane x_k = 0; `mask`: the axes already fixed to 0): the range, or, for an
/// excluded low face, dp/dx_k of sign `want` on the box and want p >= 0 on that face minus its own
/// excluded parts (p vanishes identically there, or recursively), or bisection. Why: a point
/// with x_k > 0 has p(x) - p(x with x_k = 0) of sign want. This proves the sign on every point of
/// the box that is in the chart (tau > 0, v > 0), which is all a piece needs.
pub fn sign_open(s: &Poly3, r: &[f64; 3], at_zero: [bool; 3], of: &OpenFaces, mask: usize, want: i8, depth: u32) -> bool {
    sign_open_ctx(s, r, at_zero, OpenCtx { of, dof: None, null_u: 0 }, mask, want, depth)
}

/// [`sign_open`] with more tools (see [`OpenCtx`]):
/// - the derivative dp/dx_k of an excluded low face may have its sign proven on the box minus
///   excluded faces (by this same proof, with `dof[k]`): the segment from a point of the chart
///   to its foot on the face has all its points but the foot in that set;
/// - on an excluded face (mask has an excluded bit), when the original box's face along u lies
///   on u = 0 and p vanishes identically on {u = 0} there (exact, `vanish[mask | 2]`), and dp/du
///   has sign want (low face; -want for a high face) as above, p has sign want on the face minus
///   that edge. The claim then excludes this edge of the excluded face; the set where the sign
///   is proven is still the face minus some of its own edges (convex), and p = 0 >= 0 on the
///   edge, which is what the callers need (the connectivity of a face's sign set, or want p >= 0
///   at the feet of the segments).
pub fn sign_open_ctx(s: &Poly3, r: &[f64; 3], at_zero: [bool; 3], ctx: OpenCtx, mask: usize, want: i8, depth: u32) -> bool {
    if sign_of(s.range(r, [0, 0, 0])) == Some(want) {
        return true;
    }
    if depth == 0 || work_exhausted() {
        return false;
    }
    let of = ctx.of;
    let deriv_sign = |k: usize, w: i8| -> bool {
        let mut d = [0usize; 3];
        d[k] = 1;
        if sign_of(s.range(r, d)) == Some(w) {
            return true;
        }
        match ctx.dof {
            Some(dd) if at_zero.iter().any(|&b| b) || mask != 0 => {
                sign_open_ctx(&s.derivative(k), r, at_zero, OpenCtx { of: &dd[k], dof: None, null_u: 0 }, mask, w, depth - 1)
            }
            _ => false,
        }
    };
    for k in 0..3 {
        if !at_zero[k] || r[k] == 0.0 {
            continue;
        }
        if !deriv_sign(k, want) {
            continue;
        }
        let m2 = mask | 1 << k;
        if of.vanish[m2] {
            return true;
        }
        let mut rf = *r;
        rf[k] = 0.0;
        let mut az = at_zero;
        az[k] = false;
        if sign_open_ctx(&s.face(k, -r[k]), &rf, az, ctx, m2, want, depth - 1) {
            return true;
        }
    }
    let on_excluded = (0..3).any(|j| mask >> j & 1 == 1 && of.excluded[j]);
    if ctx.null_u != 0 && on_excluded && r[1] > 0.0 && mask & 2 == 0 && of.vanish[mask | 2] && deriv_sign(1, if ctx.null_u < 0 { want } else { -want }) {
        return true;
    }
    if !at_zero.iter().any(|&b| b) && !(ctx.null_u != 0 && mask != 0) {
        return sign_shifted(s, r, want, depth);
    }
    let k = (0..3).filter(|&k| s.n[k] > 1 && r[k] > 0.0).max_by(|&a, &b| r[a].partial_cmp(&r[b]).unwrap_or(std::cmp::Ordering::Equal));
    let Some(k) = k else { return false };
    let mut rh = *r;
    rh[k] = 0.5 * r[k];
    [-1.0, 1.0].iter().all(|&sg| {
        let mut c = [0.0; 3];
        c[k] = sg * rh[k];
        let mut az = at_zero;
        if sg > 0.0 {
            az[k] = false;
        }
        let mut cx = ctx;
        if k == 1 && (ctx.null_u as f64) * sg < 0.0 {
            cx.null_u = 0;
        }
        sign_open_ctx(&s.shift(&c), &rh, az, cx, mask, want, depth - 1)
    })
}

/// Which low faces of a box lie on excluded planes.
pub(super) fn at_zero_of(of: &OpenFaces, lo: &[f64; 3]) -> [bool; 3] {
    std::array::from_fn(|k| of.excluded[k] && lo[k] == 0.0)
}

/// The u-faces of a box on the plane u = 0 (see [`OpenCtx::null_u`]).
pub(super) fn null_u_of(lo: &[f64; 3], hi: &[f64; 3]) -> i8 {
    if lo[1] == 0.0 {
        -1
    } else if hi[1] == 0.0 {
        1
    } else {
        0
    }
}

/// The context of the open-part proofs of a box of tree t.
pub fn open_ctx<'a>(cp: &'a CubePolys, t: usize, lo: &[f64; 3], hi: &[f64; 3]) -> OpenCtx<'a> {
    OpenCtx { of: &cp.open[t], dof: Some(&cp.deriv_open[t]), null_u: null_u_of(lo, hi) }
}

/// The cube-chart sign proof on the part of a box in the chart.
pub fn cube_sign_open(p: &Poly3, of: &OpenFaces, lo: &[f64; 3], hi: &[f64; 3], want: i8, depth: u32) -> bool {
    cube_sign_open_ctx(p, OpenCtx { of, dof: None, null_u: 0 }, lo, hi, want, depth)
}

/// [`cube_sign_open`] with the tools of [`OpenCtx`].
pub fn cube_sign_open_ctx(p: &Poly3, ctx: OpenCtx, lo: &[f64; 3], hi: &[f64; 3], want: i8, depth: u32) -> bool {
    let Some((c, r)) = exact_centre(lo, hi) else { return false };
    let s = p.shift(&c);
    let az = at_zero_of(ctx.of, lo);
    if az.iter().any(|&b| b) {
        sign_open_ctx(&s, &r, az, ctx, 0, want, depth)
    } else {
        sign_shifted(&s, &r, want, depth)
    }
}

/// The monotone test with the face signs proven on the faces' parts in the chart (see
/// [`sign_open`]): Some(d) when dp/dx_k has sign d on the box, p has sign d on the high face and
/// -d on the low face, each minus its excluded parts.
pub fn cube_monotone_open(p: &Poly3, of: &OpenFaces, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<i8> {
    cube_monotone_open_ctx(p, OpenCtx { of, dof: None, null_u: 0 }, lo, hi, k)
}

/// [`cube_monotone_open`] with the tools of [`OpenCtx`].
pub fn cube_monotone_open_ctx(p: &Poly3, ctx: OpenCtx, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<i8> {
    let m = AlongAxis::new(p, ctx, lo, hi, k)?;
    let (s, r, rf, az, cx, d) = (&m.s, m.r, m.rf, m.az, m.cx, m.d);
    (sign_open_ctx(&s.face(k, r[k]), &rf, az, cx, 0, d, FACE_DEPTH) && sign_open_ctx(&s.face(k, -r[k]), &rf, az, cx, m.low_mask, -d, FACE_DEPTH)).then_some(d)
}

/// The expansion of p at the box's exact centre, its half-widths, those of the end faces along
/// k (0 along k), and the sign of dp/dx_k on the closed box (None when it is not certified).
pub(super) fn axis_expansion(p: &Poly3, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<(Poly3, [f64; 3], [f64; 3], i8)> {
    let (c, r) = exact_centre(lo, hi)?;
    let s = p.shift(&c);
    let mut der = [0usize; 3];
    der[k] = 1;
    let d = sign_of(s.range(&r, der))?;
    let mut rf = r;
    rf[k] = 0.0;
    Some((s, r, rf, d))
}

/// What the two monotone tests along axis k share: the expansion at the box's exact centre,
/// the sign d of dp/dx_k on the box, the end faces' half-widths and excluded planes (the low
/// face's own plane goes into `low_mask`), and the context for the faces (u = 0 edges are not
/// dropped on faces normal to u).
pub(super) struct AlongAxis<'a> {
    s: Poly3,
    r: [f64; 3],
    rf: [f64; 3],
    az: [bool; 3],
    low_mask: usize,
    cx: OpenCtx<'a>,
    d: i8,
}

impl<'a> AlongAxis<'a> {
    fn new(p: &Poly3, ctx: OpenCtx<'a>, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<AlongAxis<'a>> {
        let (s, r, rf, d) = axis_expansion(p, lo, hi, k)?;
        let mut az = at_zero_of(ctx.of, lo);
        let low_mask = if az[k] { 1 << k } else { 0 };
        az[k] = false;
        let mut cx = ctx;
        if k == 1 {
            cx.null_u = 0;
        }
        Some(AlongAxis { s, r, rf, az, low_mask, cx, d })
    }
}

/// Whether a face of a box (centred expansion `fs`, half-widths `rf` with 0 along the face's
/// normal, excluded low faces `az`, excluded axes already fixed `mask`) is monotone along j
/// within the face: dp/dx_j has one sign d2 on the face's part in the chart (proven with the
/// excluded planes of dp/dx_j), p has sign d2 on the edge x_j = hi_j and -d2 on the edge
/// x_j = lo_j (each on its part in the chart). Then for each sign s the s-set of the face's part
/// in the chart is connected: a point moves along x_j (j is not excluded at 0, so it stays in
/// that part) with s p increasing to the edge of sign s, whose part in the chart is convex.
pub(super) fn face_monotone_within(fs: &Poly3, rf: &[f64; 3], az: [bool; 3], ctx: OpenCtx, mask: usize, j: usize) -> bool {
    let Some(dof) = ctx.dof else { return false };
    if rf[j] == 0.0 || az[j] || fs.n[j] < 2 || mask >> j & 1 == 1 {
        return false;
    }
    let dj = fs.derivative(j);
    let first: i8 = if dj.val[0] < 0.0 { -1 } else { 1 };
    let dctx = OpenCtx { of: &dof[j], dof: None, null_u: 0 };
    let Some(d2) = [first, -first].into_iter().find(|&w| sign_open_ctx(&dj, rf, az, dctx, mask, w, FACE_DEPTH)) else { return false };
    let mut re = *rf;
    re[j] = 0.0;
    let mut ex = ctx;
    if j == 1 {
        ex.null_u = 0;
    }
    sign_open_ctx(&fs.face(j, rf[j]), &re, az, ex, mask, d2, FACE_DEPTH) && sign_open_ctx(&fs.face(j, -rf[j]), &re, az, ex, mask, -d2, FACE_DEPTH)
}

/// The face-monotone test (leaf `f k j`): Some(d) when dp/dx_k has sign d on the closed box and
/// each end face along k either has the sign of the monotone test (d on the high face, -d on the
/// low face, on their parts in the chart) or is monotone along j within the face
/// ([`face_monotone_within`]). Each sign set of the box (in the chart) is then connected: a point
/// of sign s moves along x_k, keeping its sign, to the end face where p has sign s there (high
/// face for s = d), and lands in that face's s-set, which is connected; on an excluded face the
/// point lands near it, inside the half-neighbourhoods of the face's s-set, which overlap in a
/// chain because that s-set is connected and open in the face.
pub fn cube_face_monotone(p: &Poly3, ctx: OpenCtx, lo: &[f64; 3], hi: &[f64; 3], k: usize, j: usize) -> Option<i8> {
    if k > 2 || j > 2 || j == k {
        return None;
    }
    let m = AlongAxis::new(p, ctx, lo, hi, k)?;
    let (s, r, rf, az, cx, d, low_mask) = (&m.s, m.r, m.rf, m.az, m.cx, m.d, m.low_mask);
    let side = |x: f64, mask: usize, want: i8| {
        let fs = s.face(k, x);
        sign_open_ctx(&fs, &rf, az, cx, mask, want, FACE_DEPTH) || face_monotone_within(&fs, &rf, az, cx, mask, j)
    };
    (side(r[k], 0, d) && side(-r[k], low_mask, -d)).then_some(d)
}

/// The cube-chart sign proof of a closed box.
pub fn cube_sign(p: &Poly3, lo: &[f64; 3], hi: &[f64; 3], want: i8, depth: u32) -> bool {
    let Some((c, r)) = exact_centre(lo, hi) else { return false };
    sign_shifted(&p.shift(&c), &r, want, depth)
}

/// Some(d) when dp/dx_k has sign d on the closed box and p has sign d on its whole high face and
/// -d on its whole low face.
pub fn cube_monotone(p: &Poly3, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<i8> {
    let (s, r, rf, d) = axis_expansion(p, lo, hi, k)?;
    if sign_shifted(&s.face(k, r[k]), &rf, d, FACE_DEPTH) && sign_shifted(&s.face(k, -r[k]), &rf, -d, FACE_DEPTH) {
        Some(d)
    } else {
        None
    }
}

/// The polynomials of the critical-point tests for g = D in one chart: V (3) and W (3 x 3).
pub struct CritPolys {
    pub v: Vec<Poly3>,
    pub w: Vec<Vec<Poly3>>,
    /// Boundary plane only: when G = z^m K on v = 0 (m >= 1), the critical points of g there with
    /// z != 0 are the common zeros of m K + z K_z and 2 P K_u - dq K P_u (g = z^m K / P^(dq/2)):
    /// a cell where one of them excludes 0 has no extremum of g with g != 0 (g = 0 at z = 0).
    pub off_zero: Vec<Poly3>,
}

/// V = 2 P grad F - dq F grad P and W (see the section comment) for F in (z, u, v).
pub fn crit_mpolys(f: &MPoly, dq: u32) -> (Vec<MPoly>, Vec<Vec<MPoly>>) {
    let n = 3;
    let (u, v) = (MPoly::var(n, 1), MPoly::var(n, 2));
    let p = &(&MPoly::one(n) + &(&u * &u)) + &(&v * &v);
    let c = |x: i64| MPoly::constant(n, Rational::from(x));
    let dqi = dq as i64;
    let gf: Vec<MPoly> = (0..3).map(|k| f.derivative(k)).collect();
    let gp: Vec<MPoly> = (0..3).map(|k| p.derivative(k)).collect();
    let vv: Vec<MPoly> = (0..3).map(|i| &(&(&c(2) * &p) * &gf[i]) - &(&(&c(dqi) * f) * &gp[i])).collect();
    let p2 = &p * &p;
    let ww: Vec<Vec<MPoly>> = (0..3)
        .map(|i| {
            (0..3)
                .map(|j| {
                    let fij = gf[i].derivative(j);
                    let pij = gp[i].derivative(j);
                    let t1 = &(&c(4) * &p2) * &fij;
                    let t2 = &(&c(2 * dqi) * &p) * &(&(&gf[i] * &gp[j]) + &(&gf[j] * &gp[i]));
                    let t3 = &(&(&c(2 * dqi) * f) * &p) * &pij;
                    let t4 = &(&c(dqi * (dqi + 2)) * f) * &(&gp[i] * &gp[j]);
                    &(&(&t1 - &t2) - &t3) + &t4
                })
                .collect()
        })
        .collect();
    (vv, ww)
}

impl CritPolys {
    pub fn from_mpolys(v: &[MPoly], w: &[Vec<MPoly>]) -> CritPolys {
        CritPolys { v: v.iter().map(Poly3::from_mpoly).collect(), w: w.iter().map(|row| row.iter().map(Poly3::from_mpoly).collect()).collect(), off_zero: Vec::new() }
    }
}

/// No point of the closed box where the gradient V vanishes and W is semidefinite: by
/// bisection, every cell has a component of V excluding 0 or W certified indefinite. With
/// `face2d`, the same for the restriction to the plane x_2 = lo_2 (2 x 2 block; indefinite means
/// a negative determinant).
pub(super) fn cube_no_extremum(cp: &CritPolys, lo: [f64; 3], hi: [f64; 3], depth: u32, face2d: bool) -> bool {
    let axes: &[usize] = if face2d { &[0, 1] } else { &[0, 1, 2] };
    let mut stack = vec![(lo, hi, 0u32)];
    let mut cells = 0usize;
    while let Some((l, u, d)) = stack.pop() {
        cells += 1;
        if cells > LOCAL_CELLS || work_exhausted() {
            return false;
        }
        let Some((c, r)) = exact_centre(&l, &u) else { return false };
        let range = |p: &Poly3| p.range_at(&c, &r);
        if axes.iter().any(|&i| !range(&cp.v[i]).contains_zero()) {
            continue;
        }
        if face2d && cp.off_zero.iter().any(|p| !range(p).contains_zero()) {
            continue;
        }
        let mut hm = [[F64I::ZERO; 3]; 3];
        for &i in axes {
            for &j in axes {
                if j >= i {
                    hm[i][j] = range(&cp.w[i][j]);
                    hm[j][i] = hm[i][j];
                }
            }
        }
        let ok = if face2d { hm[0][0].mul(hm[1][1]).sub(hm[0][1].mul(hm[1][0])).hi < 0.0 } else { hessian_indefinite(&hm) };
        if ok {
            continue;
        }
        if d >= depth {
            return false;
        }
        let mids: [f64; 3] = std::array::from_fn(|k| 0.5 * (l[k] + u[k]));
        let nsplit = axes.len();
        for ch in 0..(1usize << nsplit) {
            let (mut nl, mut nu) = (l, u);
            for (bit, &k) in axes.iter().enumerate() {
                if ch >> bit & 1 == 0 {
                    nu[k] = mids[k];
                } else {
                    nl[k] = mids[k];
                }
            }
            stack.push((nl, nu, d + 1));
        }
    }
    true
}

/// For G0 = G(z, u, 0) = z^m K (m >= 1, the largest such power, exact): m K + z K_z and
/// 2 P K_u - dq K P_u, P = 1 + u^2 (see [`CritPolys::off_zero`]); empty when m = 0.
pub fn off_zero_polys(g0: &MPoly, dq: u32) -> Vec<MPoly> {
    let n = 3;
    let zv = MPoly::var(n, 0);
    let mut k = g0.clone();
    let mut m = 0i64;
    while !k.is_zero() && k.eval_var(0, &Rational::new()).is_zero() {
        match k.div_exact(&zv) {
            Some(q) => {
                k = q;
                m += 1;
            }
            None => return Vec::new(),
        }
    }
    if m == 0 || k.is_zero() {
        return Vec::new();
    }
    let c = |x: i64| MPoly::constant(n, Rational::from(x));
    let u = MPoly::var(n, 1);
    let p = &MPoly::one(n) + &(&u * &u);
    let a = &(&c(m) * &k) + &(&zv * &k.derivative(0));
    let b = &(&(&c(2) * &p) * &k.derivative(1)) - &(&(&c(dq as i64) * &k) * &p.derivative(1));
    vec![a, b]
}

/// The chart polynomials of the 15 trees and the critical-point polynomials.
pub struct CubePolys {
    pub om: Om,
    /// Degree of G = D_h / w^w_power in q.
    pub dq: u32,
    /// Power of the chart coordinate w divided out of D_h (1 for OM2, 0 for OM1).
    pub w_power: u32,
    /// F per face (z, u, v).
    pub f: Vec<MPoly>,
    /// Per tree: F (slab) or T (tails).
    pub trees: Vec<Poly3>,
    /// The same, nonzero coefficients only (point values in the joins).
    pub points: Vec<SparsePoly3>,
    /// Per face: V, W of g in (z, u, v) (slab trees only).
    pub crit: Vec<CritPolys>,
    /// Per face: V, W restricted to v = 0 (the chart boundary; side faces).
    pub crit_v0: Vec<CritPolys>,
    /// The apex blow-up (top face) per chart j: G = V / r^2, H = W / r.
    pub apex: Option<Vec<CritPolys>>,
    /// Per face: the triple points (0, +-1/sqrt3, 0) where G vanishes to order 3 (side faces).
    pub triple: Vec<Vec<Option<TriplePoint>>>,
    /// Per tree: its excluded planes and where its polynomial vanishes on them.
    pub open: Vec<OpenFaces>,
    /// Per tree and axis k: the same for the partial derivative along k (face-monotone leaves).
    pub deriv_open: Vec<[OpenFaces; 3]>,
}

/// D homogenised in q: every term times |q|^(dq - deg), dq the largest q-degree (D must be odd
/// in q: all q-degrees odd). Unknown order of `om`.
pub fn homogenise(d: &MPoly, om: Om) -> Result<(MPoly, u32), String> {
    let (idx, wi) = proj_indices(om);
    let qdeg = |e: &[u32]| e[idx[1]] + e[idx[2]] + e[wi];
    let dq = d.terms().map(|(e, _)| qdeg(e)).max().unwrap_or(0);
    if d.terms().any(|(e, _)| (dq - qdeg(e)) % 2 == 1) {
        return Err("D has q-degrees of both parities: not odd in q".into());
    }
    let n = d.nvars();
    let s = &(&(&MPoly::var(n, idx[1]) * &MPoly::var(n, idx[1])) + &(&MPoly::var(n, idx[2]) * &MPoly::var(n, idx[2]))) + &(&MPoly::var(n, wi) * &MPoly::var(n, wi));
    let mut out = MPoly::zero(n);
    for (e, c) in d.terms() {
        let mono = MPoly::monomial(e.clone(), c.clone());
        out += &(&mono * &s.pow((dq - qdeg(e)) / 2));
    }
    Ok((out, dq))
}

/// F of a face: D_h(z, q(u, v)) in (z, u, v).
pub fn face_poly(dh: &MPoly, om: Om, face: usize) -> MPoly {
    let (idx, wi) = proj_indices(om);
    let (c, s) = CUBE_FACES[face];
    let (u, v) = (MPoly::var(3, 1), MPoly::var(3, 2));
    let sc = MPoly::constant(3, Rational::from(s as i32));
    let q: [MPoly; 3] = match c {
        2 => [u, v, MPoly::one(3)],
        0 => [sc, u, v],
        _ => [u, sc, v],
    };
    let mut images = vec![MPoly::zero(3); dh.nvars()];
    images[idx[0]] = MPoly::var(3, 0);
    images[idx[1]] = q[0].clone();
    images[idx[2]] = q[1].clone();
    images[wi] = q[2].clone();
    dh.compose(&images)
}

impl CubePolys {
    pub fn new(design: &Design, om: Om) -> Result<CubePolys, String> {
        let d = dkp_system(design, om).jac_det;
        let (mut dh, mut dq) = homogenise(&d, om)?;
        // OM2: w divides D_h (det A = 0 on the whole equator w = 0). In the chart w > 0 the sign
        // of D is that of G = D_h / w^k, and G (homogeneous of degree dq - k) is the function the
        // leaves test; it is nonzero on most of the equator, so the boundary v = 0 is not singular.
        let (_, wi) = proj_indices(om);
        let mut w_power = 0;
        while dq > 0 && dh.eval_var(wi, &Rational::new()).is_zero() {
            dh = dh.div_exact(&MPoly::var(dh.nvars(), wi)).ok_or("D_h vanishes at w = 0 but w does not divide it")?;
            dq -= 1;
            w_power += 1;
        }
        let f: Vec<MPoly> = (0..5).map(|face| face_poly(&dh, om, face)).collect();
        if f.iter().any(|p| p.degree_in(0) != Some(3)) {
            return Err("deg_z F is not 3".into());
        }
        let mut trees = Vec::new();
        let mut open = Vec::new();
        let mut deriv_open = Vec::new();
        for (face, fp) in f.iter().enumerate() {
            for (part, tp) in [fp.clone(), tail(fp, 1), tail(fp, -1)].iter().enumerate() {
                let t = 3 * face + part;
                trees.push(Poly3::from_mpoly(tp));
                open.push(open_faces(t, tp));
                deriv_open.push(std::array::from_fn(|k| open_faces(t, &tp.derivative(k))));
            }
        }
        let mut crit = Vec::new();
        let mut crit_v0 = Vec::new();
        let mut apex = None;
        for (face, fp) in f.iter().enumerate() {
            let (v, w) = crit_mpolys(fp, dq);
            crit.push(CritPolys::from_mpolys(&v, &w));
            let at0 = |p: &MPoly| p.eval_var(2, &Rational::new());
            let mut cv0 = CritPolys::from_mpolys(&v.iter().map(at0).collect::<Vec<_>>(), &w.iter().map(|r| r.iter().map(at0).collect()).collect::<Vec<_>>());
            if face > 0 {
                cv0.off_zero = off_zero_polys(&at0(fp), dq).iter().map(Poly3::from_mpoly).collect();
            }
            crit_v0.push(cv0);
            if face == 0 {
                let mut charts = Vec::new();
                for j in 0..3 {
                    let g: Option<Vec<MPoly>> = v.iter().map(|p| blow_up(p, j, 2)).collect();
                    let h: Option<Vec<Vec<MPoly>>> = w.iter().map(|row| row.iter().map(|p| blow_up(p, j, 1)).collect()).collect();
                    match (g, h) {
                        (Some(g), Some(h)) => charts.push(CritPolys::from_mpolys(&g, &h)),
                        _ => break,
                    }
                }
                if charts.len() == 3 && blow_up(fp, 0, 3).is_some() {
                    apex = Some(charts);
                }
            }
        }
        let triple = f.iter().enumerate().map(|(face, fp)| if face == 0 { vec![] } else { vec![triple_point(fp, dq, 0), triple_point(fp, dq, 1), triple_point(fp, dq, -1)] }).collect();
        let points = trees.iter().map(SparsePoly3::new).collect();
        let cp = CubePolys { om, dq, w_power, f, trees, points, crit, crit_v0, apex, triple, open, deriv_open };
        cp.check_shapes()?;
        Ok(cp)
    }
}

impl CubePolys {
    /// The certified sign of tree t's polynomial at the point p (None when its enclosure
    /// holds 0).
    pub fn point_sign(&self, t: usize, p: &[f64; 3]) -> Option<i8> {
        sign_of(self.points[t].value_at(p))
    }

    /// The error models of [`Poly3`] need the shapes within [`MAX_POLY3_LEN_SUM`] and
    /// [`MAX_POLY3_TERMS`]; the design decides the degrees, so they are checked, not assumed.
    fn check_shapes(&self) -> Result<(), String> {
        let crit = |c: &CritPolys| c.v.iter().chain(c.w.iter().flatten()).chain(c.off_zero.iter()).map(|p| p.n).collect::<Vec<_>>();
        let mut shapes: Vec<[usize; 3]> = self.trees.iter().map(|p| p.n).collect();
        for c in self.crit.iter().chain(&self.crit_v0).chain(self.apex.iter().flatten()) {
            shapes.extend(crit(c));
        }
        for tp in self.triple.iter().flatten().flatten() {
            for c in tp.charts3.iter().chain(&tp.charts2).chain(tp.weighted.iter().map(|w| &w.2)) {
                shapes.extend(crit(c));
            }
        }
        match shapes.iter().find(|n| n.iter().sum::<usize>() > MAX_POLY3_LEN_SUM || n.iter().product::<usize>() > MAX_POLY3_TERMS) {
            Some(n) => Err(format!("a chart polynomial of shape {n:?}: above the limits of the f64 error model (n0 + n1 + n2 <= {MAX_POLY3_LEN_SUM}, n0 n1 n2 <= {MAX_POLY3_TERMS})")),
            None => Ok(()),
        }
    }
}

/// The enlarged box of a cube-chart monotone leaf: e widths both ways along k, clipped at the
/// chart boundary v >= 0 (side faces) and at tau >= 0 (tails).
pub fn cube_enlarged(t: usize, lo: &[f64; 3], hi: &[f64; 3], k: usize, e: u32) -> ([f64; 3], [f64; 3]) {
    let (mut l, mut h) = (*lo, *hi);
    let w = hi[k] - lo[k];
    l[k] = lo[k] - e as f64 * w;
    h[k] = hi[k] + e as f64 * w;
    let floor = if k == 0 && t % 3 > 0 { Some(0.0) } else if k == 2 && t / 3 > 0 { Some(0.0) } else { None };
    if let Some(f) = floor {
        if l[k] < f {
            l[k] = f;
        }
    }
    (l, h)
}

/// Checks one leaf of a cube-chart tree; Err with the reason. Ok carries, for a monotone leaf,
/// the sign d of its derivative (the high face of the enlarged box has sign d).
pub fn check_cube_leaf(cp: &CubePolys, t: usize, lo: &[f64; 3], hi: &[f64; 3], kind: LeafKind) -> Result<Option<i8>, String> {
    let p = &cp.trees[t];
    match kind {
        LeafKind::Outside => Err("no O leaves in the cube chart (every box meets the chart)".into()),
        LeafKind::Sign(s) => {
            if cube_sign(p, lo, hi, s, SIGN_DEPTH) || cube_sign_open_ctx(p, open_ctx(cp, t, lo, hi), lo, hi, s, SIGN_DEPTH) {
                Ok(None)
            } else {
                Err("sign not proven on a P/N leaf".into())
            }
        }
        LeafKind::Monotone { axis, enlarge } => {
            if enlarge > 3 {
                return Err("enlargement > 3".into());
            }
            let (l, h) = cube_enlarged(t, lo, hi, axis, enlarge);
            match cube_monotone(p, &l, &h, axis).or_else(|| cube_monotone_open_ctx(p, open_ctx(cp, t, &l, &h), &l, &h, axis)) {
                Some(d) => Ok(Some(d)),
                None => Err("monotone test fails".into()),
            }
        }
        LeafKind::CriticalFree => {
            if t % 3 != 0 {
                return Err("C leaves only on the slab trees (bounded z)".into());
            }
            let face = t / 3;
            if !cube_no_extremum(&cp.crit[face], *lo, *hi, LOCAL_DEPTH, false) {
                return Err("critical-free check fails".into());
            }
            // A side-face box on the chart boundary: no extremum of D on the boundary plane either.
            if face > 0 && lo[2] <= 0.0 {
                let (mut h0, l0) = (*hi, *lo);
                h0[2] = l0[2];
                if !cube_no_extremum(&cp.crit_v0[face], l0, h0, LOCAL_DEPTH, true) {
                    return Err("critical-free check fails on the chart boundary v = 0".into());
                }
            }
            Ok(None)
        }
        LeafKind::Triple => {
            if t % 3 != 0 || t / 3 == 0 || !check_triple_bounded(&cp.triple[t / 3], Some(&cp.crit_v0[t / 3]), lo, hi) {
                return Err("triple-point check fails".into());
            }
            Ok(None)
        }
        LeafKind::FaceMonotone { axis, face_axis } => match cube_face_monotone(p, open_ctx(cp, t, lo, hi), lo, hi, axis, face_axis) {
            Some(d) => Ok(Some(d)),
            None => Err("face-monotone test fails".into()),
        },
        LeafKind::Apex => {
            let ap = cp.apex.as_ref().ok_or("F has terms of degree < 3 at the apex: no blow-up")?;
            if t != 0 || (0..3).any(|k| !(lo[k] <= 0.0 && hi[k] >= 0.0)) {
                return Err("an A leaf must be a top-face slab box containing the apex (0, 0, 0)".into());
            }
            let ok = (0..3).all(|j| {
                let (mut l, mut h) = ([-1.0; 3], [1.0; 3]);
                l[0] = lo[j];
                h[0] = hi[j];
                cube_no_extremum(&ap[j], l, h, LOCAL_DEPTH + 2, false)
            });
            if ok {
                Ok(None)
            } else {
                Err("apex check fails".into())
            }
        }
    }
}

/// Whether a point of tree t is a pose of the chart space (tau > 0 on tails, v > 0 on sides).
pub(super) fn cube_in_space(t: usize, p: &[f64; 3]) -> bool {
    !(t % 3 > 0 && p[0] <= 0.0) && !(t / 3 > 0 && p[2] <= 0.0)
}

/// Every (tree, leaf) whose closed box holds the pose of point p of tree t: in t (ties on split
/// planes by `pref`) and, for p on the boundary of its root box, in the trees across (the
/// slab z = +-8 and the tails tau = 1/8 share their faces; cube faces share their edges, where
/// q is the same vector, so F takes the same value).
pub fn cube_locate_all(trees: &[Tree], t: usize, p: &[f64; 3], pref: &[i8; 3]) -> Vec<(usize, usize)> {
    if !cube_in_space(t, p) {
        return Vec::new();
    }
    locate_across(trees, t, p, pref, true)
}

/// [`cube_locate_all`] for a point of the closed root box that may lie on an excluded plane
/// (tau = 0, v = 0): the leaves of the closed boxes holding it, in t and across.
pub fn cube_locate_closed(trees: &[Tree], t: usize, p: &[f64; 3], pref: &[i8; 3]) -> Vec<(usize, usize)> {
    locate_across(trees, t, p, pref, false)
}

pub(super) fn locate_across(trees: &[Tree], t: usize, p: &[f64; 3], pref: &[i8; 3], in_space: bool) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    if let Some(j) = trees[t].locate(p, pref) {
        out.push((t, j));
    } else if in_space {
        return cube_locate_outside(trees, t, p);
    } else {
        return out;
    }
    let (face, part) = (t / 3, t % 3);
    let mut across: Vec<(usize, [f64; 3])> = Vec::new();
    match part {
        0 if p[0] == Z_SLAB => across.push((3 * face + 1, [1.0 / Z_SLAB, p[1], p[2]])),
        0 if p[0] == -Z_SLAB => across.push((3 * face + 2, [1.0 / Z_SLAB, p[1], p[2]])),
        1 | 2 if p[0] == 1.0 / Z_SLAB => across.push((3 * face, [if part == 1 { Z_SLAB } else { -Z_SLAB }, p[1], p[2]])),
        _ => {}
    }
    let q = face_point(face, p[1], p[2]);
    for (f2, &(c, s)) in CUBE_FACES.iter().enumerate() {
        if f2 == face || q[c] != s as f64 {
            continue;
        }
        let others: Vec<f64> = (0..3).filter(|&i| i != c).map(|i| q[i]).collect();
        across.push((3 * f2 + part, [p[0], others[0], others[1]]));
    }
    for (t2, p2) in across {
        if in_space && !cube_in_space(t2, &p2) {
            continue;
        }
        if let Some(j) = trees[t2].locate(&p2, &[0, 0, 0]) {
            out.push((t2, j));
        }
    }
    out
}

/// a / b for b > 0 or b < 0 (outward: each quotient is correctly rounded, one ulp out).
pub(super) fn idiv(a: F64I, b: F64I) -> F64I {
    a.div_or_entire(b)
}

/// The leaves holding the pose of a point p outside the root box of its tree t (an enlarged
/// face of a monotone leaf): its coordinates in every other tree are enclosed in intervals (the
/// representative q / (s q_c) of face (c, s), a positive multiple of q, so F keeps its sign), and
/// a leaf counts only when its closed box holds the whole enclosure.
pub(super) fn cube_locate_outside(trees: &[Tree], t: usize, p: &[f64; 3]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let z = match t % 3 {
        0 => F64I::point(p[0]),
        1 => idiv(F64I::ONE, F64I::point(p[0])),
        _ => idiv(F64I::ONE, F64I::point(p[0])).neg(),
    };
    let q = face_point(t / 3, p[1], p[2]);
    for (f2, &(c, s)) in CUBE_FACES.iter().enumerate() {
        let qc = q[c] * s as f64;
        if !(qc > 0.0) {
            continue;
        }
        let oth: Vec<F64I> = (0..3).filter(|&i| i != c).map(|i| idiv(F64I::point(q[i]), F64I::point(qc))).collect();
        let parts: Vec<(usize, F64I)> = if z.hi <= Z_SLAB && z.lo >= -Z_SLAB {
            vec![(0, z)]
        } else if z.lo >= Z_SLAB {
            vec![(1, idiv(F64I::ONE, z))]
        } else if z.hi <= -Z_SLAB {
            vec![(2, idiv(F64I::ONE, z.neg()))]
        } else {
            vec![]
        };
        for (part, x0) in parts {
            let t2 = 3 * f2 + part;
            if t2 == t {
                continue;
            }
            let enc = [x0, oth[0], oth[1]];
            let mid: [f64; 3] = std::array::from_fn(|k| 0.5 * (enc[k].lo + enc[k].hi));
            if (part > 0 && enc[0].lo <= 0.0) || (f2 > 0 && enc[2].lo <= 0.0) {
                continue;
            }
            if let Some(j) = trees[t2].locate(&mid, &[0, 0, 0]) {
                let (l, h, _) = &trees[t2].leaves[j];
                if (0..3).all(|k| enc[k].lo >= l[k] && enc[k].hi <= h[k]) {
                    out.push((t2, j));
                }
            }
        }
    }
    out
}

/// The pose (z, q normalised) of a point of tree t (for samples).
pub fn cube_pose(t: usize, p: &[f64; 3]) -> [f64; 4] {
    let z = match t % 3 {
        0 => p[0],
        1 => 1.0 / p[0],
        _ => -1.0 / p[0],
    };
    let q = face_point(t / 3, p[1], p[2]);
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    [z, q[0] / n, q[1] / n, q[2] / n]
}

/// One class of joined pieces of a cube-chart cover (the certificate's row type).
pub use crate::cert::aspects::CubeClass;

/// What a cube-chart cover proves.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CubeReport {
    pub leaves: usize,
    pub pieces: usize,
    pub joins: usize,
    /// Leaves per kind: P/N, monotone, C, A.
    pub kinds: [usize; 4],
    pub classes: Vec<CubeClass>,
    /// Per tree and leaf: the index in `classes` of its (sign -1, sign +1) pieces.
    #[serde(skip)]
    pub leaf_class: Vec<Vec<[Option<usize>; 2]>>,
    /// Work units of the leaf checks: in all, and of the most expensive leaf (0 when the leaves
    /// were not checked here).
    #[serde(skip)]
    pub work: [u64; 2],
}

/// The joins found at one point of certified sign s, in the s-piece `mine` of leaf `own`, that
/// lies in (or on the closure of, as `place` says) the leaves `hits`: their s-pieces are
/// joined to it (pairs pushed to `out`); a leaf of certified sign -s there is an error.
#[allow(clippy::too_many_arguments)]
pub(super) fn joins_at(trees: &[Tree], piece_of: &[Vec<[Option<usize>; 2]>], own: (usize, usize), hits: Vec<(usize, usize)>, s: i8, mine: usize, place: &str, out: &mut Vec<(usize, usize)>) -> Result<(), String> {
    for (t2, j) in hits {
        if (t2, j) == own {
            continue;
        }
        if let LeafKind::Sign(s2) = trees[t2].leaves[j].2 {
            if s2 != s {
                return Err(format!("a point of certified sign {s} lies {place} a box of certified sign {s2}"));
            }
        }
        if let Some(theirs) = piece_of[t2][j][(s > 0) as usize] {
            if out.last() != Some(&(mine, theirs)) {
                out.push((mine, theirs));
            }
        }
    }
    Ok(())
}

/// Joins the pieces of checked leaves (`mono[t][i]`: the derivative sign of a monotone leaf).
/// Every join is at a point whose sign is certified by a leaf check, so no evaluation is needed:
/// a point of a closed P/N box has that box's sign; a point of the high (low) face of a monotone
/// leaf's enlarged box has sign d (-d). Such a point, of sign s, lies in the s-piece of every
/// other leaf whose closed box holds it (a P/N box of sign s, or a monotone leaf: the point is
/// in its enlarged box); a P/N box of sign -s there is a contradiction (error).
///
/// A monotone leaf's own faces are also sampled: there the sign is computed (certified point
/// enclosure, skipped when it contains 0) and the point joins the pieces of that sign of every
/// leaf holding it (both enlarged boxes hold it).
/// The joins are found per leaf in parallel ([`leaf_joins`]) and applied in leaf order.
pub fn join_cube(cp: &CubePolys, trees: &[Tree], mono: &[Vec<Option<i8>>]) -> Result<CubeReport, String> {
    let mut kinds = [0usize; 4];
    let mut piece_of: Vec<Vec<[Option<usize>; 2]>> = Vec::new();
    let mut sample: Vec<(usize, [f64; 3], i8, usize)> = Vec::new();
    for (t, tr) in trees.iter().enumerate() {
        let mut v = Vec::with_capacity(tr.leaves.len());
        for (li, (lo, hi, kind)) in tr.leaves.iter().enumerate() {
            let c: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
            let mut slots = [None, None];
            let signs: &[i8] = match kind {
                LeafKind::Sign(s) => {
                    kinds[0] += 1;
                    if *s > 0 { &[1] } else { &[-1] }
                }
                LeafKind::Monotone { .. } | LeafKind::FaceMonotone { .. } => {
                    kinds[1] += 1;
                    &[-1, 1]
                }
                LeafKind::CriticalFree => {
                    kinds[2] += 1;
                    &[]
                }
                LeafKind::Apex | LeafKind::Triple => {
                    kinds[3] += 1;
                    &[]
                }
                LeafKind::Outside => return Err("no O leaves in the cube chart".into()),
            };
            for &s in signs {
                slots[(s > 0) as usize] = Some(sample.len());
                sample.push((t, c, s, li));
            }
            v.push(slots);
        }
        piece_of.push(v);
    }
    // The joins of each leaf, found in parallel (chunks bound the memory) and applied in leaf
    // order, so the classes do not depend on the threads.
    let mut parent: Vec<usize> = (0..sample.len()).collect();
    let mut joins = 0usize;
    let all: Vec<(usize, usize)> = trees.iter().enumerate().flat_map(|(t, tr)| (0..tr.leaves.len()).map(move |i| (t, i))).collect();
    for chunk in all.chunks(JOIN_CHUNK) {
        use rayon::prelude::*;
        let found: Result<Vec<Vec<(usize, usize)>>, String> = chunk.par_iter().map(|&(t, i)| leaf_joins(cp, trees, mono, &piece_of, t, i)).collect();
        for (a, b) in found?.into_iter().flatten() {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            if ra != rb {
                parent[ra] = rb;
                joins += 1;
            }
        }
    }
    let mut roots: std::collections::BTreeMap<usize, CubeClass> = Default::default();
    for pid in 0..sample.len() {
        let r = find(&mut parent, pid);
        let (t, c, s, li) = sample[pid];
        let e = roots.entry(r).or_insert(CubeClass { sign: s, pieces: 0, sample: cube_pose(t, &c), leaf: [t, li] });
        e.pieces += 1;
    }
    let mut order: Vec<(usize, CubeClass)> = roots.into_iter().collect();
    order.sort_by(|a, b| b.1.pieces.cmp(&a.1.pieces).then(a.0.cmp(&b.0)));
    let index: std::collections::HashMap<usize, usize> = order.iter().enumerate().map(|(i, (r, _))| (*r, i)).collect();
    let classes: Vec<CubeClass> = order.into_iter().map(|(_, c)| c).collect();
    let leaf_class = piece_of.iter().map(|v| v.iter().map(|sl| [sl[0].map(|p| index[&find(&mut parent, p)]), sl[1].map(|p| index[&find(&mut parent, p)])]).collect()).collect();
    Ok(CubeReport { leaves: trees.iter().map(|t| t.leaves.len()).sum(), pieces: sample.len(), joins, kinds, classes, leaf_class, work: [0, 0] })
}

/// Leaves per parallel batch of [`join_cube`] (the pairs of a batch are kept until applied).
pub(super) const JOIN_CHUNK: usize = 4096;

/// The pairs of pieces joined at the sample points of leaf i of tree t (see [`join_cube`]).
pub(super) fn leaf_joins(cp: &CubePolys, trees: &[Tree], mono: &[Vec<Option<i8>>], piece_of: &[Vec<[Option<usize>; 2]>], t: usize, i: usize) -> Result<Vec<(usize, usize)>, String> {
    let (lo, hi, kind) = &trees[t].leaves[i];
    let fr = [0.25, 0.5, 0.75];
    let mut out = Vec::new();
    // (axis, face coordinate, outward direction, sign there (0: evaluate), box spanned in
    // the others)
    let mut faces: Vec<(usize, f64, i8, i8, [f64; 3], [f64; 3])> = Vec::new();
    match kind {
        LeafKind::Sign(s) => {
            for k in 0..3 {
                faces.push((k, lo[k], -1, *s, *lo, *hi));
                faces.push((k, hi[k], 1, *s, *lo, *hi));
            }
        }
        LeafKind::Monotone { axis, enlarge } => {
            let d = mono[t][i].ok_or("a monotone leaf without its checked derivative sign")?;
            let (l, h) = cube_enlarged(t, lo, hi, *axis, *enlarge);
            faces.push((*axis, h[*axis], 1, d, l, h));
            faces.push((*axis, l[*axis], -1, -d, l, h));
            for k in 0..3 {
                faces.push((k, lo[k], -1, 0, *lo, *hi));
                faces.push((k, hi[k], 1, 0, *lo, *hi));
            }
        }
        LeafKind::FaceMonotone { .. } => {
            for k in 0..3 {
                faces.push((k, lo[k], -1, 0, *lo, *hi));
                faces.push((k, hi[k], 1, 0, *lo, *hi));
            }
        }
        _ => return Ok(out),
    }
    // Points of the box's edges on an excluded plane (tau = 0 or v = 0; not poses of the
    // chart): where the sign s of the polynomial there is certified nonzero, a
    // neighbourhood of the point has sign s, and its part in the chart is a half-ball
    // (connected) meeting the interior of every box that holds the point; so the
    // s-pieces of all leaves holding it are joined.
    let of = &cp.open[t];
    for a in (0..3).filter(|&a| of.excluded[a] && lo[a] == 0.0) {
        for k in (0..3).filter(|&k| k != a) {
            let b = 3 - a - k;
            for (x, dir) in [(lo[k], -1i8), (hi[k], 1)] {
                for fb in fr {
                    let mut p = [0.0; 3];
                    p[a] = 0.0;
                    p[k] = x;
                    p[b] = lo[b] + fb * (hi[b] - lo[b]);
                    let Some(s) = cp.point_sign(t, &p) else { continue };
                    let mine = piece_of[t][i][(s > 0) as usize].ok_or("a point of certified sign on the closure of a box of the other sign")?;
                    let mut pref = [0i8; 3];
                    pref[k] = dir;
                    let hits = cube_locate_closed(trees, t, &p, &pref);
                    joins_at(trees, piece_of, (t, i), hits, s, mine, "on the closure of", &mut out)?;
                }
            }
        }
    }
    // A monotone leaf's sign sets on its own side faces lie towards the ends of its axis:
    // sample those faces also near both ends (thin sign regions would be missed).
    let mono_axis = match kind {
        LeafKind::Monotone { axis, .. } | LeafKind::FaceMonotone { axis, .. } => Some(*axis),
        _ => None,
    };
    const NEAR_ENDS: [f64; 7] = [1.0 / 1024.0, 1.0 / 64.0, 0.25, 0.5, 0.75, 63.0 / 64.0, 1023.0 / 1024.0];
    for (k, x, dir, s0, l, h) in faces {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        let fra: &[f64] = if s0 == 0 && mono_axis == Some(a) { &NEAR_ENDS } else { &fr };
        let frb: &[f64] = if s0 == 0 && mono_axis == Some(b) { &NEAR_ENDS } else { &fr };
        for &fa in fra {
            for &fb in frb {
                let mut p = [0.0; 3];
                p[k] = x;
                p[a] = l[a] + fa * (h[a] - l[a]);
                p[b] = l[b] + fb * (h[b] - l[b]);
                let s = if s0 != 0 {
                    s0
                } else {
                    match cp.point_sign(t, &p) {
                        Some(s) => s,
                        None => continue,
                    }
                };
                let mine = piece_of[t][i][(s > 0) as usize].ok_or("missing piece")?;
                let mut pref = [0i8; 3];
                pref[k] = dir;
                let hits = cube_locate_all(trees, t, &p, &pref);
                joins_at(trees, piece_of, (t, i), hits, s, mine, "in", &mut out)?;
            }
        }
    }
    Ok(out)
}

/// Checks every leaf (in parallel, within the work limits) and joins the pieces.
pub fn check_cube_cover(cp: &CubePolys, trees: &[Tree]) -> Result<CubeReport, LeafError> {
    check_cube_cover_within(cp, trees, &WorkBudget::default())
}

/// [`check_cube_cover`] within the limits of `budget`.
pub fn check_cube_cover_within(cp: &CubePolys, trees: &[Tree], budget: &WorkBudget) -> Result<CubeReport, LeafError> {
    use rayon::prelude::*;
    let mut mono = Vec::new();
    for (t, tr) in trees.iter().enumerate() {
        let res: Result<Vec<Option<i8>>, LeafError> = tr
            .leaves
            .par_iter()
            .enumerate()
            .map(|(i, (lo, hi, kind))| budget.run(|| format!("tree {t} leaf {i} [{lo:?}, {hi:?}]"), || check_cube_leaf(cp, t, lo, hi, *kind)))
            .collect();
        mono.push(res?);
    }
    let mut rep = join_cube(cp, trees, &mono)?;
    let (all, most) = budget.used();
    rep.work = [all, most];
    Ok(rep)
}

impl From<LeafError> for String {
    fn from(e: LeafError) -> String {
        e.to_string()
    }
}

/// What schema 2's trees mean (the `coordinates` text of its certificates).
pub const COORDINATES2: &str = "cube charts of the open hemisphere w > 0 (w = q4 in OM1, q1 in OM2; (qa, qb) = (q2, q3)): tree 3 f + p, face f: 0 top w = 1 with (u, v) = (qa, qb) in [-1, 1]^2; 1, 2: qa = +1, -1 with (u, v) = (qb, w) in [-1, 1] x [0, 1]; 3, 4: qb = +1, -1 with (u, v) = (qa, w); part p: 0 slab z in [-8, 8], 1 tail z = 1/tau, 2 tail z = -1/tau, tau in [0, 1/8]";

/// Checks a `rps3/aspects/2` certificate; Ok carries the summary and the report.
pub fn verify_cube_report(v: &Value) -> Result<(String, CubeReport), VerifyError> {
    let (h, cert) = read_typed::<CubeClass>(v, SCHEMA2, COORDINATES2)?;
    if cert.space != Space::Chart {
        return Err(mal("schema 2 covers the chart space only (space: \"chart\")"));
    }
    let roots: Vec<_> = (0..CUBE_TREES).map(cube_root).collect();
    let trees = read_trees(&cert.trees, &roots, true)?;
    let cp = CubePolys::new(&h.design, h.om).map_err(inv)?;
    let rep = check_cube_cover(&cp, &trees)?;
    check_claim(&h, cert.classes.as_ref(), &rep.classes)?;
    let text = format!(
        "aspects OM{} ({}): {{det A != 0}} in the paper's chart (z in R, open hemisphere) has at most {} connected components (cube charts: {} leaves, {} pieces, {} joins)",
        h.om.number(),
        crate::verify::input::design_text(&h.design),
        h.at_most,
        rep.leaves,
        rep.pieces,
        rep.joins
    );
    Ok((text, rep))
}

/// The class of a pose (z, q = (qa, qb, w), w > 0) in a checked cube cover: the pose is moved to
/// a point of a face (f64 coordinates: the statement is about that exact point, within rounding
/// of the given pose), its leaf found, and the sign there certified (the leaf's, or a certified
/// point enclosure for a monotone leaf). None when the point is in a C/A/B leaf or its sign is
/// undecided.
pub fn cube_class_of(cp: &CubePolys, trees: &[Tree], rep: &CubeReport, z: f64, q: [f64; 3]) -> Option<(usize, i8)> {
    if !(q[2] > 0.0) {
        return None;
    }
    let (face, c) = if q[2] >= q[0].abs() && q[2] >= q[1].abs() {
        (0usize, 2usize)
    } else if q[0].abs() >= q[1].abs() {
        (if q[0] > 0.0 { 1 } else { 2 }, 0)
    } else {
        (if q[1] > 0.0 { 3 } else { 4 }, 1)
    };
    let sc = q[c].abs();
    let oth: Vec<f64> = (0..3).filter(|&i| i != c).map(|i| q[i] / sc).collect();
    let (part, x0) = if z.abs() <= Z_SLAB { (0, z) } else if z > 0.0 { (1, 1.0 / z) } else { (2, -1.0 / z) };
    let t = 3 * face + part;
    let p = [x0, oth[0], oth[1]];
    let j = trees[t].locate(&p, &[0, 0, 0])?;
    let s = match trees[t].leaves[j].2 {
        LeafKind::Sign(s) => s,
        LeafKind::Monotone { .. } => cp.point_sign(t, &p)?,
        _ => return None,
    };
    rep.leaf_class[t][j][(s > 0) as usize].map(|k| (k, s))
}
