//! The certified direct kinematic problem: a complete interval search over a domain that holds
//! every real solution, with exclusion boxes and Krawczyk boxes that a certificate records.
//!
//! Entry point: [`solve_om`] for one operation mode at one joint position.

pub mod bnb;
pub mod compiled;
pub mod highprec;
pub mod krawczyk;
pub mod lift;
pub mod linalg;
pub mod narrow;
pub mod range;
pub mod reduced;
pub mod reduced_form;
pub mod system;
pub mod unit_system;
mod unit_tables;

use crate::cert::{DkpCert, DkpCertificate, DkpClaim, DkpSolutionBox, TreeToken, DKP_SCHEMA};
use crate::interval::F64I;
use crate::robot::{chart_orientation, z_abs_bound, Design, DkpSystem, Om};
use bnb::{Node, SearchLimits, SearchResult, SearchStats, SolutionBox};
use compiled::{Box4, CompiledPoly, PowerTable};
use rug::Rational;
use system::{ParamEnclosure, SearchSystem, SystemSpec};

/// Whether the answer is proven.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    Certified,
    /// The search could not decide some boxes (near a singular solution, on or very near the
    /// discriminant variety, or a limit); `reason` says which, `unresolved` are the witnesses.
    Undecided { reason: String },
}

/// One pose (a pair q, -q of real solutions), reported in the chart representative.
#[derive(Clone, Debug)]
pub struct PoseSolution {
    /// The unknowns (z, three quaternion coordinates) at the Krawczyk center, chart representative.
    pub unknowns: [f64; 4],
    /// The full unit quaternion (q1, q2, q3, q4).
    pub quaternion: [f64; 4],
    pub x: f64,
    pub y: f64,
    /// Sign of det A (see `robot::chart`), certified by interval evaluation of D over the box
    /// and of the chart coordinate; `None` when the box does not decide it.
    pub det_a_sign: Option<i8>,
    /// The isolating box (chart representative), f64 endpoints (exact dyadic rationals).
    pub bx: Box4,
}

/// The answer for one operation mode.
pub struct OmOutcome {
    pub om: Om,
    pub status: Status,
    /// Number of real solutions (2 per pose) when certified.
    pub real_solutions: usize,
    pub poses: Vec<PoseSolution>,
    /// Schema rps3/dkp/5 (reduced search) when rho2 != rho3 and it decides, else rps3/dkp/3.
    pub certificate: Option<DkpCert>,
    /// Lengths beyond the search's range at which two legs cannot close: the exact proof of
    /// "no pose" (schema rps3/reach/1), written instead of a DKP certificate.
    pub reach: Option<range::ReachCertificate>,
    pub unresolved: Vec<Box4>,
    pub stats: SearchStats,
}

/// Options of a solve.
#[derive(Clone, Debug, Default)]
pub struct SolveOptions {
    pub limits: SearchLimits,
    /// Do not write the certificate's tokens when nobody asked for them (`rps3 solve` without
    /// `--cert`). The count is proven by the same search either way; the MPFR stage's
    /// self-check still builds and checks one.
    pub skip_certificate: bool,
    /// Always use the four-unknown search (schema 3), never the reduced one.
    pub four_unknowns: bool,
}

/// The search system of `sys` at joint lengths `rho`.
pub fn search_system(sys: &DkpSystem, rho: &[Rational; 3]) -> SearchSystem {
    let spec = SystemSpec { om: sys.om, f: [&sys.f[0], &sys.f[1], &sys.f[2]], n: &sys.n, sum_q: &sys.sum_q };
    let p = ParamEnclosure::from_rho(rho);
    SearchSystem::new(&spec, &p, &z_abs_bound(&sys.design, rho))
}

/// Certified DKP of one operation mode; `sys` is `dkp_system(design, om)` (pass it in to reuse it
/// across many joint positions).
pub fn solve_with_system(sys: &DkpSystem, rho: &[Rational; 3], opts: &SolveOptions) -> OmOutcome {
    if let Some(why) = range::out_of_range(&sys.design, rho) {
        return beyond_range(sys, rho, why);
    }
    if !opts.four_unknowns {
        if let Some(o) = solve_reduced(sys, rho, opts) {
            return o;
        }
    }
    solve_four_unknowns(sys, rho, opts)
}

/// Lengths above the search's range: no pose when two legs cannot close (exact), else undecided
/// with the range as the reason (`rps3 solve` refuses such input before solving).
fn beyond_range(sys: &DkpSystem, rho: &[Rational; 3], why: String) -> OmOutcome {
    let reach = range::reach_certificate(&sys.design, sys.om, rho);
    let status = if reach.is_some() { Status::Certified } else { Status::Undecided { reason: why } };
    OmOutcome { om: sys.om, status, real_solutions: 0, poses: Vec::new(), certificate: None, reach, unresolved: Vec::new(), stats: SearchStats::default() }
}

/// The reduced search in (W, U) (`reduced`, schema 5): None when it does not apply (rho2 = rho3,
/// or a design without the structure) or does not decide (then the four-unknown search runs).
fn solve_reduced(sys: &DkpSystem, rho: &[Rational; 3], opts: &SolveOptions) -> Option<OmOutcome> {
    let d = Rational::from(&rho[1] * &rho[1]) - Rational::from(&rho[2] * &rho[2]);
    let form = reduced_form::form_for(sys)?;
    let p = ParamEnclosure::from_rho(rho);
    let c2 = Rational::from(&d * &d) / 12u32;
    let c = F64I::from_rational(&p.c_lo).hull(F64I::from_rational(&p.c_hi));
    let rs = reduced::ReducedSystem::new(&form, &p.a, &p.b, &c2, c);
    let lim = reduced::Limits2::default();
    let res = reduced::search(&rs, lim);
    if res.unresolved > 0 {
        return None;
    }
    let line = if rs.c_zero { Some(reduced::search_line(&rs, lim)) } else { None };
    if line.as_ref().is_some_and(|l| l.unresolved > 0) {
        return None;
    }
    let real = lift::real_count(&res, line.as_ref())?;
    let poses = lift::poses(sys, &form, &rs, &res, line.as_ref());
    let certificate = if opts.skip_certificate { None } else { Some(DkpCert::Reduced(lift::certificate(sys, &form, rho, &res, line.as_ref()))) };
    let stats = SearchStats { boxes: res.boxes + line.as_ref().map(|l| l.boxes).unwrap_or(0), ..SearchStats::default() };
    Some(OmOutcome { om: sys.om, status: Status::Certified, real_solutions: real, poses, certificate, reach: None, unresolved: Vec::new(), stats })
}

/// The search in all four unknowns (schema 3), for every joint position.
pub fn solve_four_unknowns(sys: &DkpSystem, rho: &[Rational; 3], opts: &SolveOptions) -> OmOutcome {
    let ss = search_system(sys, rho);
    let p = ParamEnclosure::from_rho(rho);
    let spec = highprec::HpSpec {
        f: [&sys.f[0], &sys.f[1], &sys.f[2]],
        n: &sys.n,
        g: [&ss.g_polys[0], &ss.g_polys[1], &ss.g_polys[2]],
        sum_q: &sys.sum_q,
        a: &p.a,
        b: &p.b,
        c_lo: &p.c_lo,
        c_hi: &p.c_hi,
    };
    let res = bnb::search_with_highprec(&ss, &opts.limits, Some(&spec));
    outcome(sys, rho, &res, opts)
}

/// Certified DKP of one operation mode.
pub fn solve_om(design: &Design, om: Om, rho: &[Rational; 3], opts: &SolveOptions) -> OmOutcome {
    solve_with_system(&unit_system::system(design, om), rho, opts)
}

/// Why a search ended with unresolved boxes, in words that are true: what ran out, then whether
/// a singular solution can be in those boxes. D (the Jacobian determinant of the system) is
/// evaluated over each unresolved box; where its enclosure excludes 0 no solution in the box is
/// singular, so the discriminant variety is blamed only for boxes where it does not.
fn undecided_reason(sys: &DkpSystem, res: &SearchResult, lim: &SearchLimits) -> String {
    let hp = format!(
        "; the MPFR stage (up to {} bits, at most {} boxes, given up after 2 failures) did not resolve them",
        highprec::MAX_PREC_BITS,
        lim.max_highprec_boxes
    );
    let n = res.unresolved.len();
    let what = if res.stats.boxes > lim.max_boxes {
        format!("box budget of {} exhausted with {n} box(es) unresolved{hp}", lim.max_boxes)
    } else {
        format!("{n} box(es) neither excluded nor isolated down to width {:e} in f64{hp}", lim.min_width)
    };
    let d = CompiledPoly::new(&sys.jac_det, F64I::ZERO);
    let maybe_singular = res
        .unresolved
        .iter()
        .filter(|b| {
            let v = d.eval(&PowerTable::new(b, &d.maxdeg()));
            !(v.lo > 0.0 || v.hi < 0.0)
        })
        .count();
    if maybe_singular == 0 {
        format!("{what}: the Jacobian determinant is nonzero on every one of them, so none holds a singular solution: the search's interval arithmetic could not decide them at these lengths")
    } else {
        format!("{what}: on {maybe_singular} of them the Jacobian determinant's enclosure contains 0, so a singular or nearly singular solution there (joint position on or very near the discriminant variety) is not ruled out")
    }
}

fn outcome(sys: &DkpSystem, rho: &[Rational; 3], res: &SearchResult, opts: &SolveOptions) -> OmOutcome {
    let skip_certificate = opts.skip_certificate;
    if !res.unresolved.is_empty() {
        let reason = undecided_reason(sys, res, &opts.limits);
        return OmOutcome {
            om: sys.om,
            status: Status::Undecided { reason },
            real_solutions: 0,
            poses: Vec::new(),
            certificate: None,
            reach: None,
            unresolved: res.unresolved.clone(),
            stats: res.stats.clone(),
        };
    }
    let poses = report_poses(sys, res);
    if skip_certificate && res.highprec.is_empty() {
        return OmOutcome {
            om: sys.om,
            status: Status::Certified,
            real_solutions: res.solutions.len(),
            poses,
            certificate: None,
            reach: None,
            unresolved: Vec::new(),
            stats: res.stats.clone(),
        };
    }
    let cert = certificate(sys, rho, res);
    // The MPFR stage is young: whenever it contributed, the independent checker must accept the
    // certificate before the count is called certified (otherwise: undecided, never a guess).
    if !res.highprec.is_empty() {
        if let Err(e) = crate::verify::dkp::verify_certificate(&cert) {
            return OmOutcome {
                om: sys.om,
                status: Status::Undecided {
                    reason: format!("the MPFR stage resolved the f64-unresolved boxes, but its certificate failed the independent check ({e}); not claimed"),
                },
                real_solutions: 0,
                poses: Vec::new(),
                certificate: None,
                reach: None,
                unresolved: res.highprec.iter().map(|_| res.domain).take(1).collect(),
                stats: res.stats.clone(),
            };
        }
    }
    OmOutcome {
        om: sys.om,
        status: Status::Certified,
        real_solutions: res.solutions.len(),
        poses,
        certificate: Some(DkpCert::Search(cert)),
        reach: None,
        unresolved: Vec::new(),
        stats: res.stats.clone(),
    }
}

/// One pose per mirror pair, in the chart representative, with x, y and a certified det A sign.
fn report_poses(sys: &DkpSystem, res: &SearchResult) -> Vec<PoseSolution> {
    let d = CompiledPoly::new(&sys.jac_det, F64I::ZERO);
    let ord = crate::robot::chart_order(sys.om);
    let mut out = Vec::new();
    for s in &res.solutions {
        let c = s.approx;
        // Keep the member of the pair that is the chart representative (orientation +1).
        let Some(orient) = chart_orientation(sys.om, &c) else { continue };
        if orient < 0 {
            continue;
        }
        // Certified sign: D over the box, times the chart coordinate's sign over the box.
        let pt = PowerTable::new(&s.bx, &d.maxdeg());
        let dv = d.eval(&pt);
        let dsign = if dv.lo > 0.0 { Some(1i8) } else if dv.hi < 0.0 { Some(-1) } else { None };
        let first = ord[0];
        let csign = if s.bx[first].lo > 0.0 { Some(1i8) } else if s.bx[first].hi < 0.0 { Some(-1) } else { None };
        let det_a_sign = match (dsign, csign) {
            (Some(a), Some(b)) => Some(a * b),
            _ => None,
        };
        let x = crate::robot::algebra::eval_f64(&sys.x, &c);
        let y = crate::robot::algebra::eval_f64(&sys.y, &c);
        out.push(PoseSolution { unknowns: c, quaternion: sys.om.quaternion(&c), x, y, det_a_sign, bx: s.bx });
    }
    out.sort_by(|a, b| b.unknowns[0].total_cmp(&a.unknowns[0]).then(a.unknowns[1].total_cmp(&b.unknowns[1])));
    out
}

/// The exact rational value of an f64, as a string "p" or "p/q" in lowest terms.
/// A hand-written fast path for the dyadic values of moderate exponent that fill certificates
/// (formatting through rug took half of a solve); rug for the rest.
pub fn exact(x: f64) -> String {
    let mut s = String::new();
    exact_into(&mut s, x);
    s
}

/// Appends the decimal digits of `v`.
fn push_u128(out: &mut String, v: u128) {
    // u128 division is a library call per digit: most values fit in 64 bits
    if let Ok(v) = u64::try_from(v) {
        return push_u64(out, v);
    }
    push_u128_slow(out, v)
}

/// Appends the decimal digits of `v`.
fn push_u64(out: &mut String, mut v: u64) {
    let mut buf = [0u8; 20];
    let mut i = buf.len();
    loop {
        i -= 1;
        buf[i] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    out.extend(buf[i..].iter().map(|&d| d as char));
}

/// Above 64 bits: the high part, then the low 19 digits zero-padded (10^19 < 2^64).
fn push_u128_slow(out: &mut String, v: u128) {
    const TEN19: u128 = 10_000_000_000_000_000_000;
    let (hi, lo) = (v / TEN19, (v % TEN19) as u64);
    push_u128(out, hi);
    let start = out.len();
    push_u64(out, lo);
    let pad = 19 - (out.len() - start);
    out.insert_str(start, &"0".repeat(pad));
}

/// Appends `exact(x)` to `out`.
pub fn exact_into(out: &mut String, x: f64) {
    if x == 0.0 {
        out.push('0');
        return;
    }
    if x.is_finite() {
        let bits = x.abs().to_bits();
        let exp = ((bits >> 52) & 0x7ff) as i32;
        if exp != 0 {
            let mut m: u64 = (bits & ((1u64 << 52) - 1)) | (1u64 << 52);
            let mut e = exp - 1075; // x = m * 2^e
            let tz = m.trailing_zeros().min(if e < 0 { (-e) as u32 } else { 0 });
            m >>= tz;
            e += tz as i32;
            if (0..=60).contains(&e) || (-127..0).contains(&e) {
                if x < 0.0 {
                    out.push('-');
                }
                if e >= 0 {
                    push_u128(out, (m as u128) << e);
                } else {
                    push_u128(out, m as u128);
                    out.push('/');
                    push_u128(out, 1u128 << (-e));
                }
                return;
            }
        }
    }
    out.push_str(&Rational::from_f64(x).map(|r| r.to_string()).unwrap_or_else(|| "nan".into()));
}

fn exact_pair(i: F64I) -> [String; 2] {
    [exact(i.lo), exact(i.hi)]
}

fn certificate(sys: &DkpSystem, rho: &[Rational; 3], res: &SearchResult) -> DkpCertificate {
    let mut tree = Vec::with_capacity(2 * res.upper_tree.len() + 1);
    tree.push(TreeToken::Split(compiled::NV - 1, "0".into()).encode());
    let ends = subtree_ends(&res.upper_tree);
    if !res.upper_tree.is_empty() {
        let hp: Vec<(usize, &[highprec::HpNode], Vec<usize>)> =
            res.highprec.iter().map(|(first, r)| (*first, r.tree.as_slice(), hp_subtree_ends(&r.tree))).collect();
        let ctx = EncodeCtx { nodes: &res.upper_tree, ends: &ends, sols: &res.solutions, hp: &hp };
        encode_tree(&ctx, 0, true, &mut tree);
        encode_tree(&ctx, 0, false, &mut tree);
    }
    let solutions = res
        .solutions
        .iter()
        .map(|s| match &s.exact {
            Some(h) => DkpSolutionBox {
                bx: std::array::from_fn(|i| [h.bx[i].0.to_string(), h.bx[i].1.to_string()]),
                center: std::array::from_fn(|i| h.center[i].to_string()),
                precond: std::array::from_fn(|i| std::array::from_fn(|j| h.precond[i][j].to_string())),
                mirror: s.mirror,
            },
            None => DkpSolutionBox {
                bx: std::array::from_fn(|i| exact_pair(s.bx[i])),
                center: std::array::from_fn(|i| exact(s.data.center[i])),
                precond: std::array::from_fn(|i| std::array::from_fn(|j| exact(s.data.precond[i][j]))),
                mirror: s.mirror,
            },
        })
        .collect();
    DkpCertificate {
        schema: DKP_SCHEMA.to_string(),
        g: sys.design.g.to_string(),
        h: sys.design.h.to_string(),
        rho: std::array::from_fn(|i| rho[i].to_string()),
        om: sys.om.number(),
        unknowns: std::array::from_fn(|i| sys.om.unknowns()[i].to_string()),
        domain: std::array::from_fn(|i| exact_pair(res.domain[i])),
        equations: crate::cert::dkp::DKP_EQUATIONS.iter().map(|s| s.to_string()).collect(),
        solutions,
        tree,
        claim: DkpClaim { real_solutions: res.solutions.len(), poses: res.solutions.len() / 2 },
    }
}

/// For a preorder binary tree of `len` nodes (`is_split(i)`: node i has two subtrees following
/// it), the index just past the subtree that starts at each node.
fn preorder_subtree_ends(len: usize, is_split: &dyn Fn(usize) -> bool) -> Vec<usize> {
    fn fill(i: usize, is_split: &dyn Fn(usize) -> bool, ends: &mut [usize]) -> usize {
        let e = if is_split(i) {
            let m = fill(i + 1, is_split, ends);
            fill(m, is_split, ends)
        } else {
            i + 1
        };
        ends[i] = e;
        e
    }
    let mut ends = vec![0; len + 1];
    if len > 0 {
        fill(0, is_split, &mut ends);
    }
    ends
}

fn subtree_ends(nodes: &[Node]) -> Vec<usize> {
    preorder_subtree_ends(nodes.len(), &|i| matches!(nodes[i], Node::Split { .. }))
}

/// Preorder tokens of the subtree at `nodes[i]`, or of its mirror image under q -> -q when `mirrored`: quaternion
/// splits change sign and swap sides, covered leaves point to the mirror box, Krawczyk
/// preconditioners become S Y with S = diag(1, -1, -1, -1) (J(z, -q) = J(z, q) S).
struct EncodeCtx<'a> {
    nodes: &'a [Node],
    ends: &'a [usize],
    sols: &'a [SolutionBox],
    hp: &'a [(usize, &'a [highprec::HpNode], Vec<usize>)],
}

/// `subtree_ends` for a high-precision subtree.
fn hp_subtree_ends(nodes: &[highprec::HpNode]) -> Vec<usize> {
    preorder_subtree_ends(nodes.len(), &|i| matches!(nodes[i], highprec::HpNode::Split { .. }))
}

/// Tokens of a high-precision subtree (or its mirror image), as in `encode_tree`.
fn encode_hp(ctx: &EncodeCtx, k: usize, i: usize, mirrored: bool, out: &mut Vec<String>) {
    use highprec::HpNode;
    let (nodes, ends) = (ctx.hp[k].1, &ctx.hp[k].2);
    let neg = |q: &Rational| Rational::from(-q);
    match &nodes[i] {
        HpNode::Split { dim, at } => {
            let (lo, hi) = (i + 1, ends[i + 1]);
            if mirrored && *dim != 0 {
                out.push(format!("s{dim}:{}", neg(at)));
                encode_hp(ctx, k, hi, mirrored, out);
                encode_hp(ctx, k, lo, mirrored, out);
            } else {
                out.push(format!("s{dim}:{at}"));
                encode_hp(ctx, k, lo, mirrored, out);
                encode_hp(ctx, k, hi, mirrored, out);
            }
        }
        HpNode::NarrowEmpty => out.push("me".into()),
        HpNode::NarrowExcluded(e) => out.push(format!("m{e}")),
        HpNode::NarrowCovered(j) => {
            let g = *j as usize;
            let g = if mirrored { ctx.sols[g].mirror } else { g };
            out.push(format!("l{g}"))
        }
        HpNode::NarrowKrawczyk { row, center, y } => {
            let c: Vec<String> = center.iter().enumerate().map(|(d, v)| if mirrored && d > 0 { neg(v).to_string() } else { v.to_string() }).collect();
            let r: Vec<String> = y.iter().map(|v| if mirrored && *row > 0 { neg(v).to_string() } else { v.to_string() }).collect();
            out.push(format!("p{row}:{},{}", c.join(","), r.join(",")))
        }
    }
}

fn encode_tree(ctx: &EncodeCtx, i: usize, mirrored: bool, out: &mut Vec<String>) {
    let (nodes, ends, sols) = (ctx.nodes, ctx.ends, ctx.sols);
    match &nodes[i] {
        Node::Split { dim, at } => {
            let (lo, hi) = (i + 1, ends[i + 1]);
            let mut t = String::with_capacity(24);
            t.push('s');
            push_u128(&mut t, *dim as u128);
            t.push(':');
            if mirrored && *dim != 0 {
                exact_into(&mut t, -*at);
                out.push(t);
                encode_tree(ctx, hi, mirrored, out);
                encode_tree(ctx, lo, mirrored, out);
            } else {
                exact_into(&mut t, *at);
                out.push(t);
                encode_tree(ctx, lo, mirrored, out);
                encode_tree(ctx, hi, mirrored, out);
            }
        }
        Node::Excluded(e) => out.push(TreeToken::Excluded(*e as usize).encode()),
        Node::ExcludedCentred(e) => out.push(TreeToken::ExcludedCentred(*e as usize).encode()),
        Node::Covered(j) => {
            let j = if mirrored { sols[*j as usize].mirror } else { *j as usize };
            out.push(TreeToken::Covered(j).encode())
        }
        Node::ExcludedKrawczyk(y) => {
            // written straight into one string: the `n:<16 rationals>` token of TreeToken
            let mut t = String::with_capacity(160);
            t.push_str("n:");
            for (i, row) in y.iter().enumerate() {
                for (j, v) in row.iter().enumerate() {
                    if i + j > 0 {
                        t.push(',');
                    }
                    exact_into(&mut t, if mirrored && i > 0 { -*v } else { *v });
                }
            }
            out.push(t)
        }
        Node::NarrowEmpty => out.push("me".into()),
        Node::NarrowExcluded(e) => out.push(TreeToken::NarrowExcluded(*e as usize).encode()),
        Node::NarrowCovered(j) => {
            let j = if mirrored { sols[*j as usize].mirror } else { *j as usize };
            out.push(TreeToken::NarrowCovered(j).encode())
        }
        Node::NarrowKrawczyk { row, center, y } => {
            // mirror: center S y, row s_i Y_i with S = diag(1, -1, -1, -1) (see above)
            let mut t = String::with_capacity(96);
            t.push('p');
            push_u128(&mut t, *row as u128);
            t.push(':');
            let row_sign = if mirrored && *row > 0 { -1.0 } else { 1.0 };
            for (d, v) in center.iter().enumerate() {
                if d > 0 {
                    t.push(',');
                }
                exact_into(&mut t, if mirrored && d > 0 { -*v } else { *v });
            }
            for v in y.iter() {
                t.push(',');
                exact_into(&mut t, row_sign * *v);
            }
            out.push(t)
        }
        Node::NarrowCentred { eq, center } => {
            // mirror: the center's quaternion coordinates change sign (the G_k are even in q)
            let mut t = String::with_capacity(64);
            t.push('q');
            push_u128(&mut t, *eq as u128);
            t.push(':');
            for (d, v) in center.iter().enumerate() {
                if d > 0 {
                    t.push(',');
                }
                exact_into(&mut t, if mirrored && d > 0 { -*v } else { *v });
            }
            out.push(t)
        }
        Node::Unresolved => out.push("u".into()),
        Node::HighPrec(k) => encode_hp(ctx, *k as usize, 0, mirrored, out),
    }
}

#[cfg(test)]
mod tests {
    use super::exact;
    use rug::Rational;
    #[test]
    fn exact_formatting_agrees_with_rug() {
        let xs = [1.0, -1.0, 0.5, -0.375, 3.011376889728769, 1e-30, 5e-324, 1e300, 17.0 / 4.0, -0.055115910282295344, 2f64.powi(60), 2f64.powi(61), 3.0 * 2f64.powi(-100), -2f64.powi(-126), 2f64.powi(60) * 11.0, 0.1 * 2f64.powi(-70)];
        for &x in &xs {
            let r: Rational = exact(x).parse().unwrap();
            assert_eq!(r, Rational::from_f64(x).unwrap(), "{x}");
            assert_eq!(exact(x), Rational::from_f64(x).unwrap().to_string(), "{x}");
        }
    }
}
