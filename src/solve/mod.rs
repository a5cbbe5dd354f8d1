//! The certified direct kinematic problem: a complete interval search over a domain that holds
//! every real solution, with exclusion boxes and Krawczyk boxes that a certificate records.
//!
//! Entry point: [`solve_om`] for one operation mode at one joint position. Two searches, each
//! in its own folder with its certificate writer:
//! - [`reduced`]: two unknowns (W, U) over [0, 1]^2, lifted back to poses ([`reduced::lift`],
//!   schema `rps3/dkp/5`); used whenever it decides;
//! - [`four`]: the four unknowns (z, q) with its MPFR stage ([`four::highprec`]) and writer
//!   (schema `rps3/dkp/3`); the fallback, and the only one for rho2 = rho3.
//!
//! Shared by both: the search system ([`system`], [`unit_system`]), compiled evaluation
//! ([`compiled`]), Krawczyk tests, narrowing, the lengths out of range ([`range`]) and the
//! exact text of f64 values ([`exact`]).

pub mod compiled;
pub mod four;
mod exact_text;
pub(crate) mod krawczyk;
pub(crate) mod linalg;
pub(crate) mod narrow;
pub mod range;
pub mod reduced;
pub mod system;
pub mod unit_system;
mod unit_tables;

use crate::cert::DkpCert;
use crate::interval::F64I;
use crate::robot::{chart_orientation, z_abs_bound, Design, DkpSystem, Om};
pub use exact_text::{exact, exact_into};
use four::{SearchLimits, SearchResult, SearchStats};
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
    let form = reduced::form::form_for(sys)?;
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
    let real = reduced::lift::real_count(&res, line.as_ref())?;
    let poses = reduced::lift::poses(sys, &form, &rs, &res, line.as_ref());
    let certificate = if opts.skip_certificate { None } else { Some(DkpCert::Reduced(reduced::lift::certificate(sys, &form, rho, &res, line.as_ref()))) };
    let stats = SearchStats { boxes: res.boxes + line.as_ref().map(|l| l.boxes).unwrap_or(0), ..SearchStats::default() };
    Some(OmOutcome { om: sys.om, status: Status::Certified, real_solutions: real, poses, certificate, reach: None, unresolved: Vec::new(), stats })
}

/// The search in all four unknowns (schema 3), for every joint position.
pub fn solve_four_unknowns(sys: &DkpSystem, rho: &[Rational; 3], opts: &SolveOptions) -> OmOutcome {
    let ss = search_system(sys, rho);
    let p = ParamEnclosure::from_rho(rho);
    let spec = four::highprec::HpSpec {
        f: [&sys.f[0], &sys.f[1], &sys.f[2]],
        n: &sys.n,
        g: [&ss.g_polys[0], &ss.g_polys[1], &ss.g_polys[2]],
        sum_q: &sys.sum_q,
        a: &p.a,
        b: &p.b,
        c_lo: &p.c_lo,
        c_hi: &p.c_hi,
    };
    let res = four::search_with_highprec(&ss, &opts.limits, Some(&spec));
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
        four::highprec::MAX_PREC_BITS,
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
    let cert = four::cert::certificate(sys, rho, res);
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

