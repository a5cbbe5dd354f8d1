//! The names P1..P8 (the paper's Table 1) in path and separation certificates: checked against
//! what the certificate proves, never taken from the file.
//!
//! # What a name means
//! Table 1 prints, for OM1 at rho = (3.90, 3.24, 3.24) (P1..P4) and OM2 at rho = (3.79, 3.24,
//! 3.24) (P5..P8), rounded coordinates of DKP solutions with det A > 0 (design g = h = 1, the
//! chart representative: q4 > 0 in OM1, q1 > 0 in OM2). Here **Pk is the unique real DKP solution
//! of its mode at Table 1's rho (exactly), with chart coordinate > 0 and D > 0 (det A > 0), within
//! max-norm distance [`NAME_TOLERANCE`] = 1/20 of Pk's printed row**. Every printed number but two
//! is within half a unit of its last digit of the solution; P4's q2 is -0.3565 (printed -0.35)
//! and P6's q2 is 0.5782 (printed 0.586, a misprint: P6 is P5 = (3.04, 0.35, -0.58, -0.74)
//! mirrored in q2), so the rounding alone cannot name P4 and P6 and the tolerance is 1/20
//! (`workspace::named::resolve` picks the same poses with the same tolerance). Every other
//! solution is proven either of det A < 0 or farther than 1/20 from the row, so the name is
//! unambiguous (tests/verify/adversarial_path.rs checks the distances).
//!
//! # How the checker establishes Table 1 (once per process and mode)
//! It embeds the committed schema-3 DKP certificates `certs/dkp_table1_om{1,2}.json` (compiled
//! into the binary, never read from the certificate being checked) and verifies them with
//! `verify::dkp`: at g = h = 1 and Table 1's rho (compared exactly with the constants below)
//! every real solution lies in one of 16 boxes, each holding exactly one. Each box X is shrunk by
//! Krawczyk contraction X <- K(X) ∩ X for the full system (F1 - a, F2 - b, F3 - c, N): every
//! zero of the system in X lies in K(X), whatever the preconditioner, so the shrunk box still
//! holds the box's unique solution. On the shrunk boxes the chart coordinate's sign, the sign of
//! D and the distances to the printed rows are decided in interval arithmetic; the index of Pk's
//! box follows from the definition above (an undecided case refuses every label of that mode).
//!
//! # Why a labelled box then holds Pk
//! A path or separation certificate labels a box B of (z, q2, q3) (lift w = +sqrt(1 - q2^2 -
//! q3^2)) in which its own Krawczyk test proves exactly one solution x of the reduced system; the
//! lift X of x is a DKP solution with chart coordinate > 0, inside the lifted box L(B). The label
//! Pk is accepted only if the certificate's design is g = h = 1, its om is Pk's mode, its rho is
//! exactly Table 1's, L(B) meets Pk's shrunk box and is disjoint from the other 15. X lies in some
//! shrunk box (all solutions do), not in the other 15, so in Pk's: X is Pk.
//!
//! # Other labels
//! A label is free text of at most [`MAX_LABEL_CHARS`] characters; one that contains `P` or `p`
//! followed by a digit reads as a pose name and must be exactly one of P1..P8 and proven as above
//! (`P9`, `p1`, `P1'` are refused). Other text ("M1", "W2", a detour point) is descriptive only:
//! the summaries never print it.

use super::path::{approx_inverse, dkp_rhs, krawczyk_image, proj_indices, CTX, PREC};
use super::VerifyError;
use crate::cert::dkp::{DkpCertificate, DKP_SCHEMA};
use crate::interval::{eval_best, eval_natural, eval_partial_natural, MpfrI};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;
use serde_json::Value;
use std::sync::OnceLock;

/// One row of Table 1 exactly as printed in the paper (unknowns (z, q2, q3, q4) in OM1,
/// (z, q1, q2, q3) in OM2).
pub struct PrintedPose {
    pub name: &'static str,
    pub om: Om,
    pub unknowns: [&'static str; 4],
}

/// Table 1 of the paper, as printed.
pub const TABLE1: [PrintedPose; 8] = [
    PrintedPose { name: "P1", om: Om::One, unknowns: ["3.01", "-0.34", "-0.94", "0.06"] },
    PrintedPose { name: "P2", om: Om::One, unknowns: ["3.01", "-0.34", "0.94", "0.06"] },
    PrintedPose { name: "P3", om: Om::One, unknowns: ["3", "0.85", "0.0", "0.53"] },
    PrintedPose { name: "P4", om: Om::One, unknowns: ["-2.88", "-0.35", "0.0", "0.93"] },
    PrintedPose { name: "P5", om: Om::Two, unknowns: ["3.04", "0.35", "-0.58", "-0.74"] },
    PrintedPose { name: "P6", om: Om::Two, unknowns: ["3.04", "0.35", "0.586", "-0.74"] },
    PrintedPose { name: "P7", om: Om::Two, unknowns: ["3", "0.24", "0.0", "0.97"] },
    PrintedPose { name: "P8", om: Om::Two, unknowns: ["-3.42", "0.98", "0.0", "0.19"] },
];

/// Table 1's joint lengths of a mode, as printed.
pub fn table1_rho_text(om: Om) -> [&'static str; 3] {
    match om {
        Om::One => ["3.90", "3.24", "3.24"],
        Om::Two => ["3.79", "3.24", "3.24"],
    }
}

/// Table 1's joint lengths of a mode, exactly (3.90 = 39/10).
pub fn table1_rho(om: Om) -> [Rational; 3] {
    table1_rho_text(om).map(decimal)
}

/// Max-norm distance (over the four unknowns) within which a printed row names its solution.
pub fn name_tolerance() -> Rational {
    Rational::from((1, 20))
}
/// The tolerance as printed in messages.
pub const NAME_TOLERANCE: &str = "1/20";

/// Longest label accepted (characters).
pub const MAX_LABEL_CHARS: usize = 40;

/// Contraction steps per box when shrinking the Table 1 boxes (each step at least halves the
/// width near a regular solution; 128-bit precision ends the gain after about 60).
const MAX_REFINE_STEPS: usize = 80;

/// A printed decimal ("-0.34", "3") as an exact rational. Only for the constants above.
fn decimal(s: &str) -> Rational {
    let (neg, body) = s.strip_prefix('-').map_or((false, s), |b| (true, b));
    let (int, frac) = body.split_once('.').unwrap_or((body, ""));
    let digits: rug::Integer = format!("{int}{frac}").parse().expect("a printed decimal");
    let r = Rational::from((digits, rug::Integer::from(rug::Integer::u_pow_u(10, frac.len() as u32))));
    if neg { -r } else { r }
}

/// What a label says.
#[derive(Clone, Debug, PartialEq)]
pub enum Label {
    /// No label (absent, null or empty).
    None,
    /// Descriptive text, never printed as a pose name.
    Text,
    /// A Table 1 name, still to be proven (`check_named_box`).
    Pose(&'static str),
}

/// Classifies the label in `v` (absent, null, or a string); `what` names it in errors.
pub fn classify_label(v: Option<&Value>, what: &str) -> Result<Label, VerifyError> {
    let s = match v {
        None | Some(Value::Null) => return Ok(Label::None),
        Some(Value::String(s)) => s,
        Some(_) => return Err(VerifyError::Malformed(format!("{what}: a label must be a string"))),
    };
    if s.is_empty() {
        return Ok(Label::None);
    }
    if s.chars().count() > MAX_LABEL_CHARS {
        return Err(VerifyError::Malformed(format!("{what}: a label of more than {MAX_LABEL_CHARS} characters (limit MAX_LABEL_CHARS)")));
    }
    let b = s.as_bytes();
    let pose_like = b.windows(2).any(|w| (w[0] == b'P' || w[0] == b'p') && w[1].is_ascii_digit());
    if !pose_like {
        return Ok(Label::Text);
    }
    match TABLE1.iter().find(|p| p.name == s) {
        Some(p) => Ok(Label::Pose(p.name)),
        None => Err(VerifyError::Malformed(format!(
            "{what}: label {s:?} reads as a pose name but is none of Table 1's P1..P8 (other labels must not contain P followed by a digit)"
        ))),
    }
}

/// Table 1 of one mode as the checker established it.
struct ModeTable {
    /// Shrunk boxes of all real DKP solutions at Table 1's rho (unknowns of the mode).
    solutions: Vec<[MpfrI; 4]>,
    /// Pk -> index of its box.
    names: Vec<(&'static str, usize)>,
}

fn embedded_dkp(om: Om) -> &'static str {
    match om {
        Om::One => include_str!("../../certs/dkp_table1_om1.json"),
        Om::Two => include_str!("../../certs/dkp_table1_om2.json"),
    }
}

/// Verifies the embedded DKP certificate of `om` and returns its solution boxes, after checking
/// that it is about g = h = 1, this mode and Table 1's rho.
fn table1_dkp_boxes(om: Om) -> Result<Vec<[(Rational, Rational); 4]>, String> {
    let v = super::input::parse_strict(embedded_dkp(om)).map_err(|e| e.to_string())?;
    let cert: DkpCertificate = serde_json::from_value(v).map_err(|e| format!("not a DKP certificate: {e}"))?;
    super::dkp::verify_certificate(&cert).map_err(|e| e.to_string())?;
    let q = |s: &str| super::input::parse_rational(s, "the Table 1 DKP certificate").map_err(|e| e.to_string());
    let design = Design::new(q(&cert.g)?, q(&cert.h)?)?;
    let rho = [q(&cert.rho[0])?, q(&cert.rho[1])?, q(&cert.rho[2])?];
    if cert.schema != DKP_SCHEMA || design != Design::unit() || cert.om != om.number() || rho != table1_rho(om) {
        return Err("the embedded DKP certificate is not of schema 3, g = h = 1, this mode and Table 1's rho".into());
    }
    cert.solutions
        .iter()
        .map(|s| {
            let mut b: [(Rational, Rational); 4] = Default::default();
            for (k, row) in s.bx.iter().enumerate() {
                b[k] = (q(&row[0])?, q(&row[1])?);
            }
            Ok(b)
        })
        .collect()
}

/// Shrinks a box holding exactly one zero of g - rhs by Krawczyk contraction (module docs).
fn contract(g: &[MPoly; 4], rhs: &[MpfrI; 4], b: &[(Rational, Rational); 4]) -> Result<[MpfrI; 4], String> {
    let mut x: [MpfrI; 4] = std::array::from_fn(|k| MpfrI::from_rational_bounds(&b[k].0, &b[k].1, PREC));
    for _ in 0..MAX_REFINE_STEPS {
        let m: [MpfrI; 4] = std::array::from_fn(|k| MpfrI::from_rational(&x[k].mid_rational(), PREC));
        let gm: Vec<MpfrI> = (0..4).map(|i| eval_natural(&g[i], &m, &CTX).sub(&rhs[i])).collect();
        let jac = |at: &[MpfrI; 4]| -> Vec<Vec<MpfrI>> { (0..4).map(|i| (0..4).map(|j| eval_partial_natural(&g[i], j, at, &CTX)).collect()).collect() };
        let jm: Vec<Vec<f64>> = jac(&m).iter().map(|r| r.iter().map(|e| e.mid_rational().to_f64()).collect()).collect();
        let Some(y) = approx_inverse(&jm) else { break };
        let k = krawczyk_image(&x, &m, &gm, &jac(&x), &y);
        let next: Vec<MpfrI> = (0..4).map(|i| k[i].intersect(&x[i])).collect::<Option<_>>().ok_or("the contraction emptied a box holding a solution")?;
        let shrunk = (0..4).any(|i| next[i].width() < 0.75 * x[i].width());
        x = std::array::from_fn(|i| next[i].clone());
        if !shrunk {
            break;
        }
    }
    Ok(x)
}

/// Max-norm distance bounds (lower, upper) from the printed row p to the box x.
fn distance_bounds(x: &[MpfrI; 4], p: &[Rational; 4]) -> Option<(Rational, Rational)> {
    let (mut lower, mut upper) = (Rational::new(), Rational::new());
    for k in 0..4 {
        let (lo, hi) = (x[k].lo_rational()?, x[k].hi_rational()?);
        let below = Rational::from(&lo - &p[k]);
        let above = Rational::from(&p[k] - &hi);
        lower = lower.max(below.clone()).max(above.clone());
        upper = upper.max(Rational::from(&hi - &p[k])).max(Rational::from(&p[k] - &lo));
    }
    Some((lower, upper))
}

/// Builds the table of `om` (module docs): verifies, shrinks, and names the boxes.
fn build_mode_table(om: Om) -> Result<ModeTable, String> {
    let boxes = table1_dkp_boxes(om)?;
    let sys = dkp_system(&Design::unit(), om);
    let [a, b, c] = dkp_rhs(&table1_rho(om)).ok_or("no enclosure of sqrt3")?;
    let rhs = [a, b, c, MpfrI::zero(PREC)];
    let g = [sys.f[0].clone(), sys.f[1].clone(), sys.f[2].clone(), sys.n.clone()];
    let solutions: Vec<[MpfrI; 4]> = boxes.iter().map(|b| contract(&g, &rhs, b)).collect::<Result<_, _>>()?;
    let (_, wi) = proj_indices(om);
    let tol = name_tolerance();
    let mut names = Vec::new();
    for row in TABLE1.iter().filter(|r| r.om == om) {
        let p = row.unknowns.map(decimal);
        let mut found = None;
        for (i, x) in solutions.iter().enumerate() {
            if x[wi].is_negative() {
                continue; // -x is a solution with chart coordinate > 0, examined as that one
            }
            if !x[wi].is_positive() {
                return Err(format!("solution {i}: the sign of the chart coordinate is not decided"));
            }
            let d = eval_best(&sys.jac_det, x, &CTX);
            let (lower, upper) = distance_bounds(x, &p).ok_or("an unbounded box")?;
            if d.is_positive() && upper <= tol {
                if found.replace(i).is_some() {
                    return Err(format!("two det A > 0 solutions within {NAME_TOLERANCE} of {}'s printed row", row.name));
                }
            } else if !d.is_negative() && lower <= tol {
                return Err(format!("solution {i} is neither excluded nor proven to be {} ({NAME_TOLERANCE} of its printed row)", row.name));
            }
        }
        names.push((row.name, found.ok_or_else(|| format!("no det A > 0 solution within {NAME_TOLERANCE} of {}'s printed row", row.name))?));
    }
    Ok(ModeTable { solutions, names })
}

fn mode_table(om: Om) -> Result<&'static ModeTable, VerifyError> {
    static TABLES: [OnceLock<Result<ModeTable, String>>; 2] = [OnceLock::new(), OnceLock::new()];
    let slot = &TABLES[om.number() as usize - 1];
    slot.get_or_init(|| build_mode_table(om))
        .as_ref()
        .map_err(|m| VerifyError::Invalid(format!("the Table 1 poses of OM{} could not be established: {m}", om.number())))
}

/// The Table 1 names of a mode with their solution boxes as the checker proved them (for tests
/// and reports): (name, box in the mode's unknowns).
pub fn table1_solution_boxes(om: Om) -> Result<Vec<(&'static str, [MpfrI; 4])>, VerifyError> {
    let t = mode_table(om)?;
    Ok(t.names.iter().map(|(n, i)| (*n, t.solutions[*i].clone())).collect())
}

fn boxes_meet(a: &[MpfrI; 4], b: &[MpfrI; 4]) -> bool {
    (0..4).all(|k| a[k].intersect(&b[k]).is_some())
}

/// Proves that the lifted box `lifted` (a box of the mode's unknowns around the lift of a box
/// in which the certificate proved exactly one solution at `rho`) holds Table 1's `name`
/// (module docs); Invalid otherwise.
pub fn check_named_box(name: &'static str, design: &Design, om: Om, rho: &[Rational; 3], lifted: &[MpfrI; 4]) -> Result<(), VerifyError> {
    let inv = |m: String| Err(VerifyError::Invalid(format!("label {name}: {m}")));
    let row = TABLE1.iter().find(|p| p.name == name).ok_or_else(|| VerifyError::Malformed(format!("{name} is not a Table 1 name")))?;
    if row.om != om {
        return inv(format!("a Table 1 pose of OM{}, but the certificate is about OM{}", row.om.number(), om.number()));
    }
    if *design != Design::unit() {
        return inv(format!("Table 1's poses are of the design g = 1, h = 1, the certificate's is {}", super::input::design_text(design)));
    }
    let t1 = table1_rho(om);
    if *rho != t1 {
        return inv(format!("Table 1's {name} is at rho = ({}, {}, {}), the certificate's rho is ({}, {}, {})", t1[0], t1[1], t1[2], rho[0], rho[1], rho[2]));
    }
    let t = mode_table(om)?;
    let j = t.names.iter().find(|(n, _)| *n == name).map(|(_, i)| *i).ok_or_else(|| VerifyError::Invalid(format!("{name} is not in the table")))?;
    if let Some(i) = (0..t.solutions.len()).find(|&i| i != j && boxes_meet(lifted, &t.solutions[i])) {
        return inv(format!("its box is not proven to hold {name}: it meets the box of another DKP solution (number {i} of the Table 1 certificate)"));
    }
    if !boxes_meet(lifted, &t.solutions[j]) {
        return inv(format!("its box does not hold {name} (it misses {name}'s solution box)"));
    }
    Ok(())
}
