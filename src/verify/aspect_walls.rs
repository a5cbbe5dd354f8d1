//! Checker of aspect wall certificates (`rps3/aspects/walls/1`, OM1): at least 10 aspects in the
//! paper's chart and at least 4 connected components of the non-singular poses in the pose space.
//! Everything is re-derived from the geometry (det A, its scaled stereographic form E); the
//! certificate supplies the blob wall's knots and the witness poses only.
//!
//! The mathematics (docs/workspace.md, "OM1 exactly"), with c3 = Re (q2 + i q3)^3 and
//! w = q4 > 0 the chart coordinate:
//! - K = inside the blob wall (closed, away from q4 = 0), D <= 0 on its boundary
//!   (`path::check_wall`, as in the P1 | P4 separation).
//! - W = {z <= 0, c3 >= 0, outside the blob wall}: three closed sectors (around 0, 120 and 240
//!   degrees) meeting only at the apex z = 0 on the axis. Its boundary in the chart lies in
//!   {D <= 0}: (a) on z = 0, D = -96 q4^4 c3 (4 q2^2 + 4 q3^2 + 3 q4^2) modulo N (exact), <= 0
//!   where c3 >= 0; (b) on the blob wall (checked); (c) on the six rays c3 = 0 (images of the ray
//!   q2 = 0 under the rotation by 120 degrees and q3 -> -q3, both symmetries of D, checked), where
//!   D = z w (z^2 alpha(w) + beta(w)) with beta = w^2 (1 - w^2) gamma, gamma > 0 on [0, 1] and
//!   alpha > 0 on [0, w_tail] (w_tail the blob wall's q4 at its last knot): where alpha(w) >= 0,
//!   z^2 alpha + beta >= 0; where alpha(w) < 0, w > w_tail, so the wall meets the ray at some
//!   z' with |z'| >= |z| (sigma is monotone), where D <= 0 (the wall check) gives
//!   z'^2 alpha + beta >= 0, hence z^2 alpha + beta >= 0 as well: D <= 0 on the ray.
//! - So each of K and the three sectors of W holds whole components of {D > 0}; with witnesses
//!   of D > 0 inside K, in each sector, and one with z > 0 (outside all): at least 5 components
//!   of {D > 0}, and by the mirror (z, q2, q3) -> (-z, -q2, q3) (D -> -D, term parities) at
//!   least 5 of {D < 0}: at least 10 in the chart.
//! - Pose space (lift to q in the sphere, where D is a function): on the equator q4 = 0,
//!   D = 192 z^2 c3 modulo N (exact). Y = W  U  -(chart minus M), M the mirror image of W, plus
//!   the equator points with c3 > 0 and z < 0, has its boundary in {D <= 0} (on the equator the
//!   two sides disagree only where c3 <= 0). The outside witness x is not in Y, the antipode of
//!   its mirror is, and both have D > 0: no non-singular pose path joins x to its mirror. With
//!   the blob (K) and its mirror: at least 4 components in the pose space.
//! - Pose space from above, given exactly 10 components in the chart (the 10 witnesses then lie
//!   in the 10 components, one each; a component lies wholly inside or outside each of K, W and
//!   their mirror images, whose boundaries have D of one sign): every point of W_0 with D > 0 is
//!   in the component of the sector-0 witness, every chart point with D < 0 and z < 0 (outside
//!   the mirror sets, which lie in z >= 0) in that of the mirror of `outside`. The join is a
//!   path of z x S^2 with D > 0 from the former to the antipode of the latter (chords of R^4,
//!   D_h the homogenisation of D in q, of degree 9, positive on every chord: exact polynomial in
//!   t, interval bisection). Rotating it by 120 and 240 degrees (D invariant, W_0 -> W_120 ->
//!   W_240) joins the other two strips to the same component; the mirror joins the strips of
//!   det A < 0 to the component of `outside`. So the 10 chart components form at most 4 pose
//!   components.

use super::path::{check_wall, om1_parities_hold, om1_rotation_invariant, om1_scaled_stereographic, read_wall_proof, Budget, TwoPass, WallProof, MAX_WALL_BITS};
use super::VerifyError;
use crate::cert::aspect_walls::{AspectWallsCertificate, ASPECT_WALLS_SCHEMA};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Om};
use rug::Rational;
use serde_json::Value;

/// Chart components proven: 2 x (outside + blob + 3 sectors).
pub const CHART_AT_LEAST: usize = 10;
/// Pose-space components proven: the outside witness, its mirror, the blob and its mirror.
pub const POSE_AT_LEAST: usize = 4;
/// Pose-space components at most, given exactly CHART_AT_LEAST in the chart and the join.
pub const POSE_AT_MOST_GIVEN_CHART_EXACT: usize = 4;
/// Most points of the pose join.
pub const MAX_JOIN_POINTS: usize = 64;
/// Deepest bisection of the one-variable sign checks.
const MAX_1D_DEPTH: u32 = 16;

fn mal(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn inv(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

fn q(n: i64) -> Rational {
    Rational::from(n)
}

/// An exact number of the certificate (at most MAX_WALL_BITS bits).
fn exact(s: &str, what: &str) -> Result<Rational, VerifyError> {
    let r: Rational = s.trim().parse().map_err(|_| mal(format!("{what}: {s:?} is not an exact rational")))?;
    let bits = r.numer().significant_bits() + r.denom().significant_bits();
    if bits > MAX_WALL_BITS {
        return Err(mal(format!("{what}: a number of {bits} bits, above the limit MAX_WALL_BITS = {MAX_WALL_BITS}")));
    }
    Ok(r)
}

/// An exact point (z, q2, q3, q4) of z x S^2 (q2^2 + q3^2 + q4^2 = 1 exactly).
fn sphere_point(p: &[String; 4], what: &str) -> Result<[Rational; 4], VerifyError> {
    let x = [exact(&p[0], what)?, exact(&p[1], what)?, exact(&p[2], what)?, exact(&p[3], what)?];
    let n2 = Rational::from(&x[1] * &x[1]) + Rational::from(&x[2] * &x[2]) + Rational::from(&x[3] * &x[3]);
    if n2 != 1 {
        return Err(inv(format!("{what}: q2^2 + q3^2 + q4^2 = {n2}, not 1")));
    }
    Ok(x)
}

/// Rational bounds of z / sqrt5 (for comparing a pose with the wall sigma(Z)).
fn scaled_z_bounds(z: &Rational) -> (Rational, Rational) {
    // sqrt5 in [lo, hi], checked by squaring.
    let (lo, hi) = (Rational::from((2_236_067_977i64, 1_000_000_000i64)), Rational::from((2_236_067_978i64, 1_000_000_000i64)));
    debug_assert!(Rational::from(&lo * &lo) < 5 && Rational::from(&hi * &hi) > 5);
    let (a, b) = (Rational::from(z / &hi), Rational::from(z / &lo));
    if a <= b { (a, b) } else { (b, a) }
}

/// m = A^2 + B^2 of a chart pose in the scaled stereographic chart: 5 (1 - q4) / (1 + q4).
fn stereo_m(q4: &Rational) -> Rational {
    Rational::from(Rational::from(1 - q4.clone()) * 5u32) / Rational::from(1 + q4.clone())
}

/// p > 0 on [lo, hi] (one variable), by interval bisection.
fn positive_on(p: &MPoly, lo: &Rational, hi: &Rational, budget: &Budget) -> bool {
    let neg = TwoPass::new(&p.scale(&q(-1)));
    let mut stack = vec![(lo.clone(), hi.clone(), 0u32)];
    while let Some((a, b, dep)) = stack.pop() {
        if neg.negative_on(&[(a.clone(), b.clone())], budget) {
            continue;
        }
        if dep >= MAX_1D_DEPTH || budget.check().is_err() {
            return false;
        }
        let m = Rational::from(&a + &b) / 2u32;
        stack.push((a, m.clone(), dep + 1));
        stack.push((m, b, dep + 1));
    }
    true
}

/// D at z = 0 is -96 q4^4 c3 (4 q2^2 + 4 q3^2 + 3 q4^2) modulo N (unknowns z, q2, q3, q4).
fn z0_face_holds(d: &MPoly) -> bool {
    let n = 4;
    let v = |i: usize| MPoly::var(n, i);
    let d0 = MPoly::from_terms(n, d.terms().filter(|(e, _)| e[0] == 0).map(|(e, c)| (e.clone(), c.clone())));
    let c3 = &(&v(1) * &(&v(1) * &v(1))) - &(&v(1) * &(&v(2) * &v(2))).scale(&q(3));
    let q4_4 = v(3).pow(4);
    let quad = &(&(&v(1) * &v(1)).scale(&q(4)) + &(&v(2) * &v(2)).scale(&q(4))) + &(&v(3) * &v(3)).scale(&q(3));
    let target = (&(&q4_4 * &c3) * &quad).scale(&q(-96));
    let nn = &(&(&(&v(1) * &v(1)) + &(&v(2) * &v(2))) + &(&v(3) * &v(3))) - &MPoly::one(n);
    (&d0 - &target).rem_monic(&nn, 3).is_zero()
}

/// On the equator q4 = 0, D = 192 z^2 c3 modulo q2^2 + q3^2 - 1.
fn equator_holds(d: &MPoly) -> bool {
    let n = 4;
    let v = |i: usize| MPoly::var(n, i);
    let de = MPoly::from_terms(n, d.terms().filter(|(e, _)| e[3] == 0).map(|(e, c)| (e.clone(), c.clone())));
    let c3 = &(&v(1) * &(&v(1) * &v(1))) - &(&v(1) * &(&v(2) * &v(2))).scale(&q(3));
    let target = (&(&v(0) * &v(0)) * &c3).scale(&q(192));
    let circle = &(&(&v(1) * &v(1)) + &(&v(2) * &v(2))) - &MPoly::one(n);
    (&de - &target).rem_monic(&circle, 2).is_zero()
}

/// What the ray check found: alpha and gamma of D = z w (z^2 alpha(w) + w^2 (1 - w^2) gamma(w^2)).
struct RayForm {
    alpha: MPoly,
    gamma: MPoly,
}

/// D on the ray q2 = 0 (q3^2 = 1 - w^2, w = q4), written as z w (z^2 alpha(w) + beta(w)) with
/// beta = w^2 (1 - w^2) gamma(w^2), exactly; None when D has another form there.
fn ray_form(d: &MPoly) -> Option<RayForm> {
    // P(z, w) = D(z, 0, q3, w) with q3^{2k} -> (1 - w^2)^k (D is even in q3: parities checked).
    let one_minus = &MPoly::one(2) - &(&MPoly::var(2, 1) * &MPoly::var(2, 1));
    let mut p = MPoly::zero(2);
    for (e, c) in d.terms().filter(|(e, _)| e[1] == 0) {
        if e[2] % 2 != 0 {
            return None;
        }
        p += &(&MPoly::monomial(vec![e[0], e[3]], c.clone()) * &one_minus.pow(e[2] / 2));
    }
    let (mut alpha, mut beta) = (MPoly::zero(1), MPoly::zero(1));
    for (e, c) in p.terms() {
        if e[1] % 2 == 0 {
            return None;
        }
        match e[0] {
            3 => alpha.add_term(vec![e[1] - 1], c.clone()),
            1 => beta.add_term(vec![e[1] - 1], c.clone()),
            _ => return None,
        }
    }
    // beta(w) = w^2 btil(s), s = w^2; btil = (1 - s) gamma(s) by synthetic division by s - 1.
    let mut btil: Vec<Rational> = Vec::new();
    for (e, c) in beta.terms() {
        if e[0] < 2 || e[0] % 2 != 0 {
            return None;
        }
        let k = ((e[0] - 2) / 2) as usize;
        if btil.len() <= k {
            btil.resize(k + 1, Rational::new());
        }
        btil[k] += c;
    }
    if btil.len() < 2 {
        return None;
    }
    // btil = (s - 1) quot + rem; quot_{k-1} = btil_k + quot_k from the top.
    let deg = btil.len() - 1;
    let mut quot = vec![Rational::new(); deg];
    let mut carry = Rational::new();
    for k in (1..=deg).rev() {
        carry = Rational::from(&btil[k] + &carry);
        quot[k - 1] = carry.clone();
    }
    if Rational::from(&btil[0] + &carry) != 0 {
        return None;
    }
    let mut gamma = MPoly::zero(1);
    for (k, c) in quot.into_iter().enumerate() {
        gamma.add_term(vec![k as u32], -c);
    }
    Some(RayForm { alpha, gamma })
}

/// q4 of the blob wall at sigma: (5 - sigma^2) / (5 + sigma^2).
fn wall_q4(sigma: &Rational) -> Rational {
    let m = Rational::from(sigma * sigma);
    Rational::from(q(5) - m.clone()) / Rational::from(q(5) + m)
}

/// D <= 0 on the six rays c3 = 0 of W (see the module comment).
fn check_rays(d: &MPoly, proof: &WallProof, budget: &Budget) -> Result<(), VerifyError> {
    let k = &proof.wall.knots;
    if k.windows(2).any(|w| w[1].1 < w[0].1) {
        return Err(inv("rays: sigma must not decrease along the wall (from the apex down)"));
    }
    let form = ray_form(d).ok_or_else(|| inv("rays: D on q2 = 0 is not z w (z^2 alpha(w) + w^2 (1 - w^2) gamma(w^2))"))?;
    if !positive_on(&form.gamma, &Rational::new(), &q(1), budget) {
        return Err(inv("rays: gamma > 0 on [0, 1] not proven"));
    }
    let w_tail = wall_q4(&k[k.len() - 1].1);
    if !positive_on(&form.alpha, &Rational::new(), &w_tail, budget) {
        return Err(inv(format!("rays: alpha > 0 on [0, w_tail = {w_tail}] not proven")));
    }
    Ok(())
}

/// D > 0 exactly at a chart pose (q4 > 0); its m and the sigma range of the wall at its z.
fn positive_pose(d: &MPoly, wall: &super::path::Wall, p: &[Rational; 4], what: &str) -> Result<(Rational, Rational, Rational), VerifyError> {
    if p[3] <= 0 {
        return Err(inv(format!("{what}: q4 <= 0 (not in the chart)")));
    }
    if d.eval(p) <= 0 {
        return Err(inv(format!("{what}: det A > 0 does not hold (exact)")));
    }
    let (smin, smax) = if p[0] < 0 {
        let (z0, z1) = scaled_z_bounds(&p[0]);
        wall.range(&z0, &z1)
    } else {
        (Rational::new(), Rational::new())
    };
    Ok((stereo_m(&p[3]), Rational::from(&smin * &smin), Rational::from(&smax * &smax)))
}

/// Checks the witnesses against the wall: the outside one above z = 0, the inside one inside
/// the blob wall, one in each sector of W.
fn check_witnesses(d: &MPoly, c: &AspectWallsCertificate, proof: &WallProof) -> Result<(), VerifyError> {
    let wall = &proof.wall;
    let out = sphere_point(&c.witnesses.outside, "witnesses.outside")?;
    positive_pose(d, wall, &out, "witnesses.outside")?;
    if out[0] <= 0 {
        return Err(inv("witnesses.outside: not above z = 0"));
    }
    // Its mirror image (-z, -q2, q3, q4) lies outside the blob wall (pose space: the mirror of
    // `outside` is not in the blob's component).
    let mirror = [Rational::from(-&out[0]), Rational::from(-&out[1]), out[2].clone(), out[3].clone()];
    let (z0, z1) = scaled_z_bounds(&mirror[0]);
    let (_, smax) = wall.range(&z0, &z1);
    if stereo_m(&mirror[3]) <= Rational::from(&smax * &smax) {
        return Err(inv("witnesses.outside: its mirror image is not outside the blob wall"));
    }
    let ins = sphere_point(&c.witnesses.inside, "witnesses.inside")?;
    let (m, s2min, _) = positive_pose(d, wall, &ins, "witnesses.inside")?;
    if ins[0] >= 0 || m >= s2min {
        return Err(inv("witnesses.inside: not inside the blob wall (z < 0, m < sigma(Z)^2)"));
    }
    for (i, p) in c.witnesses.sectors.iter().enumerate() {
        let what = format!("witnesses.sectors[{i}]");
        let p = sphere_point(p, &what)?;
        let (m, _, s2max) = positive_pose(d, wall, &p, &what)?;
        if p[0] >= 0 || m <= s2max {
            return Err(inv(format!("{what}: not in W (z < 0, outside the blob wall)")));
        }
        let (a, b) = (&p[1], &p[2]);
        let c3 = Rational::from(a * Rational::from(Rational::from(a * a) - Rational::from(b * b) * 3u32));
        let sector = match (a.cmp0(), b.cmp0()) {
            (std::cmp::Ordering::Greater, _) => Some(0),
            (std::cmp::Ordering::Less, std::cmp::Ordering::Greater) => Some(1),
            (std::cmp::Ordering::Less, std::cmp::Ordering::Less) => Some(2),
            _ => None,
        };
        if c3 <= 0 || sector != Some(i) {
            return Err(inv(format!("{what}: not in the sector of W around {} degrees (c3 > 0)", 120 * i)));
        }
    }
    Ok(())
}

/// D_h: D homogenised in q to its largest q-degree (every term has odd q-degree: D is odd in q),
/// so that D_h(z, lambda q) = lambda^dq D_h(z, q) and D_h = D on the sphere.
fn homogenised_in_q(d: &MPoly) -> Option<MPoly> {
    let dq = d.terms().map(|(e, _)| e[1] + e[2] + e[3]).max()?;
    let v = |i: usize| MPoly::var(4, i);
    let n2 = &(&(&v(1) * &v(1)) + &(&v(2) * &v(2))) + &(&v(3) * &v(3));
    let mut out = MPoly::zero(4);
    for (e, c) in d.terms() {
        let k = e[1] + e[2] + e[3];
        if k % 2 == 0 {
            return None;
        }
        out += &(&MPoly::monomial(e.clone(), c.clone()) * &n2.pow((dq - k) / 2));
    }
    Some(out)
}

/// The pose join: D_h > 0 along every chord, from the sector-0 witness to a point with q4 < 0
/// and z < 0. Returns the number of chords.
fn check_pose_join(d: &MPoly, c: &AspectWallsCertificate, budget: &Budget) -> Result<usize, VerifyError> {
    let pts = &c.pose_join.points;
    if pts.len() < 2 || pts.len() > MAX_JOIN_POINTS {
        return Err(mal(format!("pose_join.points: 2 to MAX_JOIN_POINTS = {MAX_JOIN_POINTS} points")));
    }
    let p: Vec<[Rational; 4]> = pts.iter().enumerate().map(|(i, x)| sphere_point(x, &format!("pose_join.points[{i}]"))).collect::<Result<_, _>>()?;
    if p[0] != sphere_point(&c.witnesses.sectors[0], "witnesses.sectors[0]")? {
        return Err(inv("pose_join: does not start at witnesses.sectors[0]"));
    }
    let last = &p[p.len() - 1];
    if !(last[3] < 0 && last[0] < 0) {
        return Err(inv("pose_join: does not end at a point with q4 < 0 and z < 0"));
    }
    let dh = homogenised_in_q(d).ok_or_else(|| inv("D is not odd in q"))?;
    for (i, w) in p.windows(2).enumerate() {
        let antipodal = (1..4).all(|k| w[0][k] == -w[1][k].clone());
        if antipodal {
            return Err(inv(format!("pose_join: chord {i} passes through q = 0")));
        }
        let along = dh.along_segment(&w[0], &w[1]);
        if !positive_on(&along, &Rational::new(), &q(1), budget) {
            return Err(inv(format!("pose_join: det A > 0 not proven along chord {i}")));
        }
    }
    Ok(p.len() - 1)
}

/// Verifies an `rps3/aspects/walls/1` certificate; Ok carries the summary of what it proves.
pub fn verify(v: &Value) -> Result<String, VerifyError> {
    if v.get("schema").and_then(|s| s.as_str()) != Some(ASPECT_WALLS_SCHEMA) {
        return Err(mal(format!("schema is not {ASPECT_WALLS_SCHEMA:?}")));
    }
    let c: AspectWallsCertificate = super::input::typed(v, "aspect walls certificate")?;
    let design = super::input::read_design(v)?;
    if super::input::read_om(v, "om")? != Om::One {
        return Err(mal("om: aspect wall certificates are of OM1"));
    }
    if c.wall.coordinates.as_deref().is_some_and(|t| t != super::path::OM1_WALL_COORDINATES) {
        return Err(mal("wall.coordinates: not OM1's text"));
    }
    if (c.claim.chart_at_least, c.claim.pose_at_least, c.claim.pose_at_most_given_chart_exact) != (CHART_AT_LEAST, POSE_AT_LEAST, POSE_AT_MOST_GIVEN_CHART_EXACT) {
        return Err(inv(format!("claim: the checks prove chart_at_least = {CHART_AT_LEAST}, pose_at_least = {POSE_AT_LEAST} and pose_at_most_given_chart_exact = {POSE_AT_MOST_GIVEN_CHART_EXACT}, not what is claimed")));
    }
    let sys = dkp_system(&design, Om::One);
    let d = &sys.jac_det;
    if !om1_parities_hold(d) {
        return Err(inv("D does not have the parities the mirror and the scaled chart need"));
    }
    if !om1_rotation_invariant(d) {
        return Err(inv("D is not invariant under the rotation by 120 degrees"));
    }
    if !z0_face_holds(d) {
        return Err(inv("D at z = 0 is not -96 q4^4 c3 (4 q2^2 + 4 q3^2 + 3 q4^2) modulo N"));
    }
    if !equator_holds(d) {
        return Err(inv("D on the equator q4 = 0 is not 192 z^2 c3"));
    }
    let e = om1_scaled_stereographic(d);
    let proof = read_wall_proof(&v["wall"])?;
    let budget = Budget::default();
    let rep = check_wall(&e, &proof, &budget).map_err(|e| match e {
        VerifyError::Invalid(m) => inv(format!("wall: {m}")),
        other => other,
    })?;
    check_rays(d, &proof, &budget)?;
    budget.check()?;
    check_witnesses(d, &c, &proof)?;
    let chords = check_pose_join(d, &c, &budget)?;
    Ok(format!(
        "OM1 (g = {}, h = {}): det A != 0 has at least {CHART_AT_LEAST} connected components in the paper's chart (5 of det A > 0: one with z > 0, the blob around the disk centre, three strips along the positive arcs of the chart boundary with z < 0; their mirror images of det A < 0) and at least {POSE_AT_LEAST} in the pose space (q ~ -q; the chart boundary glued antipodally), and at most {POSE_AT_MOST_GIVEN_CHART_EXACT} there if the chart has at most {CHART_AT_LEAST} (pose join of {chords} chord(s) across the chart boundary) (blob wall: {} cells, {} apex cells, {} tail cells; rays c3 = 0 and the face z = 0 with D <= 0 exactly; exact witnesses)",
        design.g,
        design.h,
        rep.cells,
        rep.apex_cells,
        rep.tail_cells
    ) + &budget.used_text())
}
