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
//! The DV is the projection onto parameter space of {f = 0, det(df/dx) = 0}. With one unknown
//! this is exact: the resultant Res_x(f, df/dx) (the discriminant times the leading coefficient
//! in x), made primitive over Z; the leading coefficient's zero set (solutions going to
//! infinity) is included when it is not constant, as it is part of the DV of a non-proper map.
//! Several unknowns are not supported yet (an error says so).

use crate::poly::{parse_poly, MPoly};

/// A parsed parametric system: unknowns first, then parameters, in one ring.
#[derive(Clone, Debug)]
pub struct UserSystem {
    pub unknowns: Vec<String>,
    pub parameters: Vec<String>,
    pub equations: Vec<MPoly>,
}

/// The DV of a user system, as a polynomial in the parameters.
#[derive(Clone, Debug)]
pub struct UserDv {
    pub parameters: Vec<String>,
    pub poly: MPoly,
}

fn names_after<'a>(line: &'a str, key: &str) -> Option<Vec<String>> {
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

/// The DV of a square system in one unknown (see the module doc).
pub fn user_dv(sys: &UserSystem) -> Result<UserDv, String> {
    if sys.unknowns.len() != 1 {
        return Err(format!("systems with {} unknowns are not supported yet (one unknown only)", sys.unknowns.len()));
    }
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
    Ok(UserDv { parameters: sys.parameters.clone(), poly })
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
