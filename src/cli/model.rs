//! `rps3 model`: prints the DKP system of an operation mode (rational form), det A (the Jacobian
//! determinant D) and the singularity polynomial in the paper's chart form, all derived from the
//! geometry by `robot::dkp_system`.
use super::{CliError, CliResult};
use crate::robot::{self, DkpSystem, Om};

#[derive(clap::Args, Debug)]
pub struct ModelArgs {
    /// Operation mode: 1 (q1 = 0) or 2 (q4 = 0).
    #[arg(long)]
    pub om: u8,
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// What `--json` prints (field order is the output order).
#[derive(serde::Serialize)]
struct ModelJson {
    om: u8,
    design: DesignJson,
    unknowns: [&'static str; 4],
    /// Left-hand sides of F1 = a, F2 = b, F3 = c, N = 0.
    equations: Vec<String>,
    rhs: [&'static str; 4],
    params: &'static str,
    det_a: String,
    singularity: String,
    chart: String,
    sign_convention: &'static str,
}

#[derive(serde::Serialize)]
struct DesignJson {
    g: String,
    h: String,
}

const PARAMS: &str = "a = rho1^2, b = (rho2^2 + rho3^2)/2, c = (rho2^2 - rho3^2)/(2*sqrt3)";
const SIGN: &str =
    "det A of a pose = sign of det_a at the chart representative; where the chart coordinate is > 0, det A > 0 <=> singularity < 0";

fn chart_text(om: Om) -> String {
    match om {
        Om::One => "q4 > 0 (q4 = 0: first nonzero of q2, q3 positive)".into(),
        Om::Two => "q1 > 0 (q1 = 0: first nonzero of q2, q3 positive)".into(),
    }
}

fn singularity_text(om: Om) -> &'static str {
    match om {
        Om::One => "S = -(q4*det_a mod N)/48",
        Om::Two => "S = -(q1*det_a mod N)/48",
    }
}

pub fn run(a: &ModelArgs) -> CliResult {
    let om = Om::from_number(a.om).ok_or_else(|| CliError::usage(format!("--om must be 1 or 2, got {}", a.om)))?;
    let design = a.design.design()?;
    let sys = robot::dkp_system(&design, om);
    if a.json {
        println!("{}", to_json(&sys));
    } else {
        print!("{}", to_text(&sys));
    }
    Ok(super::exit::OK)
}

fn to_json(sys: &DkpSystem) -> String {
    let names = sys.names();
    let out = ModelJson {
        om: sys.om.number(),
        design: DesignJson { g: sys.design.g.to_string(), h: sys.design.h.to_string() },
        unknowns: names,
        equations: sys.equations().iter().map(|p| p.to_string_with(&names)).collect(),
        rhs: ["a", "b", "c", "0"],
        params: PARAMS,
        det_a: sys.jac_det.to_string_with(&names),
        singularity: sys.singularity_chart().to_string_with(&names),
        chart: chart_text(sys.om),
        sign_convention: SIGN,
    };
    serde_json::to_string_pretty(&out).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
}

fn to_text(sys: &DkpSystem) -> String {
    let names = sys.names();
    let om = sys.om;
    let mut s = String::new();
    s += &format!(
        "3-RPS, operation mode {} ({}), design g = {}, h = {}\n",
        om.number(),
        if om == Om::One { "q1 = 0" } else { "q4 = 0" },
        sys.design.g,
        sys.design.h
    );
    s += &format!("unknowns: {}\n", names.join(", "));
    s += &format!("parameters: {PARAMS}\n");
    for (i, (p, r)) in sys.equations().iter().zip(["a", "b", "c", "0"]).enumerate() {
        let lhs = if i < 3 { format!("F{}", i + 1) } else { "N".to_string() };
        s += &format!("{lhs} = {r}:  {}\n", p.to_string_with(&names));
    }
    s += &format!(
        "det_a (D = det of the Jacobian of F1, F2, F3, N; {} terms, degree {}):\n  {}\n",
        sys.jac_det.num_terms(),
        sys.jac_det.degree().unwrap_or(0),
        sys.jac_det.to_string_with(&names)
    );
    s += &format!("singularity ({}, normal form modulo N in q2):\n  {}\n", singularity_text(om), sys.singularity_chart().to_string_with(&names));
    s += &format!("chart: {}\n", chart_text(om));
    s += &format!("sign convention: {SIGN}\n");
    s
}
