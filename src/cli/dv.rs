//! `rps3 dv`: the discriminant variety of an operation mode as an exact polynomial in
//! u_i = rho_i^2 (or its slice with one leg length fixed), with its irreducible factors.
//! `--cert PATH` also writes the JSON certificate (polynomial, factors, what was checked).
use super::{CliError, CliResult};
use rug::Rational;
use crate::elim::dv::{discriminant_variety_for, U_NAMES};
use crate::elim::dv::proof::check_dv_for;
use crate::elim::slice::slice;
use crate::robot::{parse_positive_rational, Design, Om};

#[derive(clap::Args, Debug)]
pub struct DvArgs {
    /// Operation mode: 1 (q1 = 0) or 2 (q4 = 0).
    #[arg(long, required_unless_present = "system")]
    pub om: Option<u8>,
    /// Instead of the robot: a parametric square system from a text file (unknowns:,
    /// parameters:, equations:; see docs/dv.md).
    #[arg(long, conflicts_with_all = ["om", "rho1", "rho2", "rho3", "cert"])]
    pub system: Option<String>,
    /// Slice rho1 = R (exact positive rational: 3, 2.5, 7/2).
    #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["rho2", "rho3"])]
    pub rho1: Option<String>,
    /// Slice rho2 = R.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "rho3")]
    pub rho2: Option<String>,
    /// Slice rho3 = R.
    #[arg(long, allow_hyphen_values = true)]
    pub rho3: Option<String>,
    /// Base circumradius g (exact positive rational; the paper's robot: 1).
    #[arg(long, default_value = "1", allow_hyphen_values = true, conflicts_with = "system")]
    pub g: String,
    /// Platform circumradius h (exact positive rational; the paper's robot: 1).
    #[arg(long, default_value = "1", allow_hyphen_values = true, conflicts_with = "system")]
    pub h: String,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Also run the checks and write the certificate JSON to this path (full DV only).
    #[arg(long)]
    pub cert: Option<String>,
    /// No spinner (it is never drawn when stderr is not a terminal).
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(serde::Serialize)]
struct DvJson {
    om: u8,
    /// The design (exact rationals).
    g: String,
    h: String,
    /// For a design with fractions: the integer design (g, h) whose proof carries it through
    /// the scaling law.
    #[serde(skip_serializing_if = "Option::is_none")]
    proven_through: Option<[String; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    rho1: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    rho2: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    rho3: Option<String>,
    vars: Vec<String>,
    poly: String,
    factors: Vec<String>,
}

#[derive(serde::Serialize)]
struct FixedJson {
    var: String,
    value: String,
}

pub fn parse_om(n: u8) -> Result<Om, CliError> {
    Om::from_number(n).ok_or_else(|| CliError::usage(format!("--om must be 1 or 2, not {n}")))
}

pub fn parse_rho(name: &str, text: &str) -> Result<rug::Rational, CliError> {
    let r = parse_positive_rational(text).map_err(|e| CliError::usage(format!("--{name} {text}: {e}")))?;
    if r <= 0 {
        return Err(CliError::usage(format!("--{name} must be > 0, not {text}")));
    }
    Ok(r)
}

/// `rps3 dv --system FILE`: input problems (unreadable file, syntax, unknown symbol, not
/// square) are usage errors (exit 2); a computation that does not finish is undecided (exit 3).
/// The status line says "proven" only when every check of `elim::user::proof` passed, else
/// "probabilistic".
fn run_system(path: &str, json: bool, quiet: bool) -> CliResult {
    use crate::elim::user::{parse_system, user_dv, validate_system};
    let one_line = |s: String| s.replace('\n', " ");
    let text = std::fs::read_to_string(path).map_err(|e| CliError::usage(one_line(format!("cannot read {path}: {e}"))))?;
    let sys = parse_system(&text).map_err(|e| CliError::usage(one_line(format!("{path}: {e}"))))?;
    validate_system(&sys).map_err(|e| CliError::usage(one_line(format!("{path}: {e}"))))?;
    let progress = super::progress::Progress::spinner(quiet);
    progress.step(format!("{path}: discriminant variety (elimination, factors, checks)"));
    let dv = user_dv(&sys);
    drop(progress);
    let dv = dv.map_err(|e| CliError::undecided(one_line(format!("{path}: DV not computed: {e}"))))?;
    let names: Vec<&str> = dv.parameters.iter().map(|s| s.as_str()).collect();
    let poly = dv.poly.to_string_with(&names);
    let factors: Vec<String> = dv.factors.iter().map(|f| f.to_string_with(&names)).collect();
    let status = if dv.proven { "proven" } else { "probabilistic" };
    if json {
        let v = serde_json::json!({
            "vars": dv.parameters,
            "poly": poly,
            "factors": factors,
            "proven": dv.proven,
            "status": status,
            "method": dv.method,
            "checks": dv.checks,
            "complete": dv.complete,
            "properness": dv.properness,
            "infinity_poly": dv.infinity.as_ref().map(|p| p.to_string_with(&names)),
            "infinity_factors": dv.infinity_factors.iter().map(|f| f.to_string_with(&names)).collect::<Vec<_>>(),
        });
        println!("{v}");
    } else {
        println!("DV in ({}):", names.join(", "));
        println!("{poly}");
        println!("{} factor(s):", factors.len());
        for f in &factors {
            println!("  {f}");
        }
        println!("status: {status}{}", if dv.proven { "" } else { " (not proven: see the checks)" });
        println!("method: {}", dv.method);
        for c in &dv.checks {
            println!("  {c}");
        }
        println!("solutions at infinity: {}", dv.properness);
    }
    Ok(super::exit::OK)
}

pub fn run(a: &DvArgs) -> CliResult {
    if let Some(path) = &a.system {
        return run_system(path, a.json, a.quiet);
    }
    let om = parse_om(a.om.ok_or_else(|| CliError::usage("give --om 1|2 or --system FILE"))?)?;
    let fixed = match (&a.rho1, &a.rho2, &a.rho3) {
        (Some(r), None, None) => Some((0usize, parse_rho("rho1", r)?)),
        (None, Some(r), None) => Some((1, parse_rho("rho2", r)?)),
        (None, None, Some(r)) => Some((2, parse_rho("rho3", r)?)),
        (None, None, None) => None,
        _ => return Err(CliError::usage("give at most one of --rho1, --rho2, --rho3")),
    };
    if fixed.is_some() && a.cert.is_some() {
        return Err(CliError::usage("--cert is for the full DV (no --rho*)"));
    }
    let progress = super::progress::Progress::spinner(a.quiet);
    progress.step(format!("{om}: discriminant variety (modular implicitization)"));
    let design = super::solve::parse_design(&a.g, &a.h)?;
    // The proof takes integer coefficients only (`elim::dv::membership`): a design with fractions is
    // proven through its integer multiple (lambda g, lambda h), lambda the lcm of the
    // denominators, by the scaling law (docs/math.md): DV_(g,h)(u) = DV_(lambda g, lambda h)(lambda^2 u).
    let lambda = Rational::from(rug::Integer::from(design.g.denom().lcm_ref(design.h.denom())));
    let proof_design = Design::new(Rational::from(&design.g * &lambda), Rational::from(&design.h * &lambda)).map_err(CliError::usage)?;
    let dv_proof = discriminant_variety_for(&proof_design, om).map_err(|e| CliError::undecided(format!("DV not computed: {e}")))?;
    let dv = if lambda == 1 { dv_proof.clone() } else { rescaled(&dv_proof, &Rational::from(&lambda * &lambda)) };
    let (vars, poly, factors, fixed_json): (Vec<String>, String, Vec<String>, Option<FixedJson>) = match &fixed {
        None => (
            U_NAMES.iter().map(|s| s.to_string()).collect(),
            dv.poly.to_string_with(&U_NAMES),
            dv.factors.iter().map(|f| f.to_string_with(&U_NAMES)).collect(),
            None,
        ),
        Some((i, r)) => {
            let s = slice(&dv, *i, r);
            (
                s.vars.iter().map(|v| v.to_string()).collect(),
                s.poly.to_string_with(&s.vars),
                s.factors.iter().map(|f| f.to_string_with(&s.vars)).collect(),
                Some(FixedJson { var: format!("rho{}", i + 1), value: r.to_string() }),
            )
        }
    };
    // The paper's design has its proof committed (certs/dv_om*.json, checked by the tests);
    // for any other design the DV is printed only once its proof holds here: the modular
    // implicitization alone is not a proof.
    if a.cert.is_some() || design != Design::unit() {
        progress.step(format!("{om}: the checks of the DV certificate"));
        let rep = check_dv_for(&proof_design, &dv_proof);
        if !rep.ok {
            return Err(CliError::undecided(format!(
                "the DV of {om} for g = {}, h = {} was computed but its proof does not hold ({}); nothing is claimed and no certificate is written",
                design.g,
                design.h,
                rep.failures.join("; ")
            )));
        }
        if let Some(path) = &a.cert {
            // The certificate is the proof's: of the integer design when the given one has
            // fractions (its summary names that design).
            let cert = crate::elim::dv::cert::dv_certificate(&dv_proof, &proof_design, &rep);
            crate::cert::write_json_atomic(std::path::Path::new(path), &cert).map_err(CliError::usage)?;
        }
    }
    drop(progress);
    if a.json {
        let val = |k: usize| fixed.as_ref().filter(|(i, _)| *i == k).map(|(_, r)| r.to_string());
        let proven_through = (lambda != 1).then(|| [proof_design.g.to_string(), proof_design.h.to_string()]);
        let j = DvJson { om: om.number(), g: design.g.to_string(), h: design.h.to_string(), proven_through, rho1: val(0), rho2: val(1), rho3: val(2), vars, poly, factors };
        println!("{}", serde_json::to_string(&j).map_err(|e| CliError::invalid(e.to_string()))?);
    } else {
        match &fixed_json {
            None => println!("DV of {om} (g = {}, h = {}) in (u1, u2, u3) = (rho1^2, rho2^2, rho3^2):", design.g, design.h),
            Some(f) => println!("DV of {om} (g = {}, h = {}), slice {} = {}, in ({}):", design.g, design.h, f.var, f.value, vars.join(", ")),
        }
        println!("{poly}");
        if lambda != 1 {
            println!("proven through the design g = {}, h = {} (rho -> {lambda} rho; the scaling law, docs/math.md)", proof_design.g, proof_design.h);
        }
        println!("{} irreducible factor(s) over Q{}:", factors.len(), if fixed.is_some() { " of the full DV, sliced" } else { "" });
        for f in &factors {
            println!("  {f}");
        }
    }
    Ok(super::exit::OK)
}

/// The DV of the design scaled by 1/lambda, from the DV `dv` of the scaled one: every
/// polynomial at u -> k u, k = lambda^2 (and C -> k^2 C in (a, b, C)), primitive.
fn rescaled(dv: &crate::elim::dv::Dv, k: &Rational) -> crate::elim::dv::Dv {
    use crate::poly::MPoly;
    let u: Vec<MPoly> = (0..3).map(|i| MPoly::var(3, i).scale(k)).collect();
    let k2 = Rational::from(k * k);
    let abc = [MPoly::var(3, 0).scale(k), MPoly::var(3, 1).scale(k), MPoly::var(3, 2).scale(&k2)];
    let mut out = dv.clone();
    out.poly = dv.poly.compose(&u).primitive_part();
    out.factors = dv.factors.iter().map(|f| f.compose(&u).primitive_part()).collect();
    out.poly_abc = dv.poly_abc.compose(&abc).primitive_part();
    out
}

