//! The discriminant variety of a user's own parametric square system, read from text:
//!
//! ```text
//! # comments start with '#'
//! unknowns: x
//! parameters: a, b
//! equations:
//! x^3 - a*x + b
//! ```
//!
//! The DV is the closure of the projection onto parameter space of the critical variety
//! W = {f = 0, det(df/dx) = 0}, plus the parameters where solutions go to infinity.
//!
//! - One unknown: exact, the resultant Res_x(f, df/dx) (discriminant times leading coefficient
//!   in x), square-free part over Z; the zeros of the leading coefficient (solutions going to
//!   infinity) are included.
//! - Several unknowns (n equations, n unknowns, k parameters, n + 1 <= 8): modular
//!   implicitization over random lines of parameter space (`user_sample`: a Groebner basis mod p
//!   of the system on the line, the minimal polynomial of the line parameter, CRT + rational
//!   reconstruction), factorization (`user_factor`), then the exact checks of `user_proof`
//!   (vanishing on W over Q, a Hensel-liftable witness per factor, irreducibility). `proven` is
//!   true only when all pass; otherwise the result is *probabilistic* and says so.
//!   Solutions at infinity: excluded exactly when the leading forms in x allow it; otherwise the
//!   escape set is searched on random lines (probabilistic) and reported apart (`infinity`).
//!
//! See docs/dv.md ("A user's own system").

pub mod gb;
pub mod sample;
pub mod proof;
pub mod factor;

use super::factor::certify_irreducible;
use self::gb::Budget;
use self::proof::{leading_forms_proper, prove_minimality, prove_vanishing, Check};
use self::sample::{lift_by_lines, nonproperness_set, CriticalSystem};
use crate::poly::{parse_poly, MPoly};

/// A parsed parametric system: unknowns first, then parameters, in one ring.
#[derive(Clone, Debug)]
pub struct UserSystem {
    pub unknowns: Vec<String>,
    pub parameters: Vec<String>,
    pub equations: Vec<MPoly>,
}

/// The DV of a user system, as a polynomial in the parameters, with what is proven about it.
#[derive(Clone, Debug)]
pub struct UserDv {
    pub parameters: Vec<String>,
    /// Primitive, square-free, integer coefficients (the constant 1: no critical values).
    pub poly: MPoly,
    /// Its factors (product = `poly`); each certified irreducible over Q when `irreducible`.
    pub factors: Vec<MPoly>,
    /// Everything below holds exactly: V(poly) = closure of the critical values, factors
    /// irreducible (see `user_proof`). When false the result is only *probabilistic*.
    pub proven: bool,
    /// How it was found ("resultant", "modular implicitization over random lines ...").
    pub method: String,
    /// One line per check (vanishing, minimality, irreducibility), saying what was shown.
    pub checks: Vec<String>,
    /// Whether the parameters where solutions go to infinity are known to be empty (or
    /// included, n = 1), and one line saying which.
    pub complete: bool,
    pub properness: String,
    /// When the leading forms do not exclude escaping solutions: the implicit equation of the
    /// parameters over which solutions of f = 0 go to infinity, found on random lines
    /// (*probabilistic*, never proven; the constant 1 when none were found), and its factors.
    /// Not a factor of `poly`: the full DV is `poly * infinity`.
    pub infinity: Option<MPoly>,
    pub infinity_factors: Vec<MPoly>,
}

/// Knobs of the multi-unknown computation.
#[derive(Clone, Debug)]
pub struct UserDvOptions {
    pub seed: u64,
    /// Largest DV degree tried.
    pub max_degree: u32,
    /// Wall-clock budget of the exact proofs over Q (the modular sampling has none).
    pub proof_seconds: f64,
    /// Wall-clock budget of the search for escaping solutions (only run when the leading forms
    /// do not exclude them; slow for large fibres, e.g. 3-RPS's 16 solutions).
    pub infinity_seconds: f64,
}

impl Default for UserDvOptions {
    fn default() -> Self {
        UserDvOptions { seed: 0x05e7_d5ee_d000_0001, max_degree: 60, proof_seconds: 30.0, infinity_seconds: 5.0 }
    }
}

fn names_after(line: &str, key: &str) -> Option<Vec<String>> {
    let rest = line.strip_prefix(key)?.trim_start().strip_prefix(':')?;
    Some(rest.split(',').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect())
}

/// Reads the text format above.
pub fn parse_system(text: &str) -> Result<UserSystem, String> {
    let mut unknowns = None;
    let mut parameters = None;
    let mut eq_lines: Vec<String> = Vec::new();
    let mut in_eqs = false;
    for raw in text.lines() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        if let Some(v) = names_after(line, "unknowns") {
            unknowns = Some(v);
            in_eqs = false;
        } else if let Some(v) = names_after(line, "parameters") {
            parameters = Some(v);
            in_eqs = false;
        } else if let Some(rest) = line.strip_prefix("equations") {
            in_eqs = true;
            let rest = rest.trim_start().trim_start_matches(':').trim();
            if !rest.is_empty() {
                eq_lines.push(rest.to_string());
            }
        } else if in_eqs {
            eq_lines.push(line.to_string());
        } else {
            return Err(format!("unexpected line: {line}"));
        }
    }
    let unknowns = unknowns.ok_or("missing 'unknowns:' line")?;
    let parameters = parameters.ok_or("missing 'parameters:' line")?;
    if unknowns.is_empty() {
        return Err("no unknowns".into());
    }
    let all: Vec<&str> = unknowns.iter().chain(parameters.iter()).map(|s| s.as_str()).collect();
    let mut seen = std::collections::HashSet::new();
    for n in &all {
        if !seen.insert(*n) {
            return Err(format!("name '{n}' given twice"));
        }
    }
    let equations: Vec<MPoly> = eq_lines
        .iter()
        .map(|l| {
            let l = l.split_once('=').map(|(lhs, rhs)| format!("({lhs}) - ({rhs})")).unwrap_or_else(|| l.clone());
            parse_poly(&l, &all).map_err(|e| format!("equation '{l}': {}", e.msg))
        })
        .collect::<Result<_, _>>()?;
    if equations.len() != unknowns.len() {
        return Err(format!("{} equations for {} unknowns: the system must be square", equations.len(), unknowns.len()));
    }
    Ok(UserSystem { unknowns, parameters, equations })
}

/// Input problems found before any computation (the CLI's exit 2): too many unknowns, no
/// parameters, a one-unknown equation of degree < 2.
pub fn validate_system(sys: &UserSystem) -> Result<(), String> {
    let (n, k) = (sys.unknowns.len(), sys.parameters.len());
    if k == 0 {
        return Err("no parameters: the DV of a system without parameters is not defined".into());
    }
    if n + 1 > self::gb::MAX_VARS {
        return Err(format!("at most {} unknowns are supported (the Groebner engine packs monomials in 8 variables)", self::gb::MAX_VARS - 1));
    }
    if n == 1 && sys.equations[0].degree_in(0).unwrap_or(0) < 2 {
        return Err("the equation must have degree >= 2 in the unknown".into());
    }
    for (i, f) in sys.equations.iter().enumerate() {
        if f.degree().unwrap_or(0) > 255 {
            return Err(format!("equation {} has degree above 255", i + 1));
        }
    }
    Ok(())
}

/// The DV of a square system (see the module doc), with default options.
pub fn user_dv(sys: &UserSystem) -> Result<UserDv, String> {
    user_dv_with(sys, &UserDvOptions::default())
}

/// The DV of a square system (see the module doc).
pub fn user_dv_with(sys: &UserSystem, opts: &UserDvOptions) -> Result<UserDv, String> {
    validate_system(sys)?;
    if sys.unknowns.len() == 1 {
        return one_unknown(sys);
    }
    several_unknowns(sys, opts)
}

fn factor_checks(poly: &MPoly) -> (Vec<MPoly>, bool, String) {
    if poly.is_constant() {
        return (Vec::new(), true, "irreducibility: no factors".into());
    }
    let (factors, how) = self::factor::factor_squarefree(poly);
    let mut all = true;
    let mut lines = Vec::new();
    for f in &factors {
        match certify_irreducible(f) {
            Ok(_) => lines.push("irreducible".to_string()),
            Err(_) => {
                all = false;
                lines.push("not certified".to_string())
            }
        }
    }
    let text = format!("irreducibility ({how}): {}", if all { "every factor certified irreducible over Q (specialisation + Rabin test)".to_string() } else { format!("per factor: {}", lines.join(", ")) });
    (factors, all, text)
}

fn one_unknown(sys: &UserSystem) -> Result<UserDv, String> {
    let f = &sys.equations[0];
    let deg = f.degree_in(0).unwrap_or(0);
    if deg < 2 {
        return Err("the equation must have degree >= 2 in the unknown".into());
    }
    let d = f.resultant(&f.derivative(0), 0);
    if d.is_zero() {
        return Err("the equation has a repeated factor in the unknown (zero discriminant)".into());
    }
    // drop the eliminated unknown (variable 0) from the ring
    let m = sys.parameters.len();
    let poly = MPoly::from_terms(m, d.terms().map(|(e, c)| (e[1..].to_vec(), c.clone()))).primitive_part();
    let poly = if poly.is_constant() { MPoly::one(m) } else { poly.squarefree_part().primitive_part() };
    let (factors, irreducible, irr) = factor_checks(&poly);
    let lc_const = f.coeffs_in(0).last().map(|c| c.is_constant()).unwrap_or(true);
    Ok(UserDv {
        parameters: sys.parameters.clone(),
        poly,
        factors,
        proven: irreducible,
        method: "resultant Res_x(f, df/dx), square-free part".into(),
        checks: vec![
            "vanishing and minimality: exact (Res_x(f, f') vanishes exactly where f and f' have a common root or the leading coefficient in x vanishes)".into(),
            irr,
        ],
        complete: true,
        properness: if lc_const {
            "proper (the leading coefficient in x is constant)".into()
        } else {
            "the zeros of the leading coefficient in x (solutions going to infinity) are included".into()
        },
        infinity: None,
        infinity_factors: Vec::new(),
    })
}

fn several_unknowns(sys: &UserSystem, opts: &UserDvOptions) -> Result<UserDv, String> {
    let (n, k) = (sys.unknowns.len(), sys.parameters.len());
    let jac: Vec<Vec<MPoly>> = sys.equations.iter().map(|f| (0..n).map(|v| f.derivative(v)).collect()).collect();
    let j = crate::poly::det(&jac);
    if j.is_zero() {
        return Err("det(df/dx) is identically zero: the system is degenerate (every solution is singular)".into());
    }
    let mut polys = sys.equations.clone();
    polys.push(j.clone());
    let crit = CriticalSystem { n, k, polys };
    let budget = Budget::default();
    let lift = lift_by_lines(&crit, opts.max_degree, opts.seed, &budget)?;
    let poly = lift.poly.clone();
    let method = format!(
        "modular implicitization over random lines of parameter space (Groebner bases mod p): degree {}, {} monomials, {} primes, {} lines",
        lift.degree, lift.ansatz_size, lift.primes, lift.lines
    );
    let (factors, irreducible, irr) = factor_checks(&poly);
    let proof_budget = Budget::with_seconds(opts.proof_seconds);
    let vanishing = if poly.is_constant() {
        Check { proven: false, how: "no critical values found on random lines (the critical part of the DV is probably empty); not proven".into() }
    } else {
        prove_vanishing(&sys.equations, &j, n, k, &poly, &proof_budget)
    };
    let (minimality, _w) = if poly.is_constant() {
        (Check { proven: false, how: "minimality: nothing to show".into() }, Vec::new())
    } else {
        prove_minimality(&crit, &factors, opts.seed ^ 0x5a5a, &budget)
    };
    let proven = vanishing.proven && minimality.proven && irreducible;
    let proper = leading_forms_proper(&sys.equations, n);
    let mut infinity = None;
    let mut infinity_factors = Vec::new();
    let (complete, properness) = match proper {
        Ok(true) => (true, "proper: the top-degree forms in the unknowns have no common zero at infinity, so no solution escapes; the DV is complete".to_string()),
        other => {
            let why = match other {
                Err(e) => format!("properness not decided ({e})"),
                _ => "the top-degree forms in the unknowns have common zeros at infinity (or involve the parameters), so solutions may escape to infinity".to_string(),
            };
            let nb = Budget::with_seconds(opts.infinity_seconds);
            match nonproperness_set(&sys.equations, n, k, opts.max_degree, opts.seed ^ 0x1f, &nb) {
                Ok(l) if l.poly.is_constant() => {
                    infinity = Some(MPoly::one(k));
                    (false, format!("{why}; NOT PROVEN: no escaping solutions found on {} random lines (probabilistic), so the DV is probably complete", l.lines))
                }
                Ok(l) => {
                    let names: Vec<&str> = sys.parameters.iter().map(|s| s.as_str()).collect();
                    let text = l.poly.to_string_with(&names);
                    infinity_factors = self::factor::factor_squarefree(&l.poly).0;
                    infinity = Some(l.poly);
                    (false, format!("{why}; solutions go to infinity over {text} = 0 (probabilistic, found on random lines; NOT included in the DV polynomial: the full DV is the product)"))
                }
                Err(e) => (false, format!("{why}; NOT CHECKED ({e}): the parameters where solutions go to infinity are NOT included in this DV")),
            }
        }
    };
    Ok(UserDv {
        parameters: sys.parameters.clone(),
        poly,
        factors,
        proven,
        method,
        checks: vec![format!("vanishing: {}", vanishing.how), format!("minimality: {}", minimality.how), irr],
        complete,
        properness,
        infinity,
        infinity_factors,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubic_golden_test() {
        let sys = parse_system("# golden\nunknowns: x\nparameters: a, b\nequations:\nx^3 - a*x + b\n").unwrap();
        let dv = user_dv(&sys).unwrap();
        let expect = parse_poly("4*a^3 - 27*b^2", &["a", "b"]).unwrap().primitive_part();
        assert_eq!(dv.poly, expect);
    }

    #[test]
    fn quadratic_and_bad_inputs() {
        let sys = parse_system("unknowns: x\nparameters: p, q\nequations: x^2 + p*x = -q").unwrap();
        let dv = user_dv(&sys).unwrap();
        assert_eq!(dv.poly, parse_poly("p^2 - 4*q", &["p", "q"]).unwrap().primitive_part());
        assert!(parse_system("unknowns: x\nparameters: a\nequations:\nx^2 - a\nx - 1").is_err());
        assert!(parse_system("unknowns: x\nparameters: x\nequations:\nx^2").is_err());
        assert!(parse_system("parameters: a\nequations:\nx^2").is_err());
    }
}
