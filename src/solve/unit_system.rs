//! The systems the solver works on, built once per process; the unit design's (g = h = 1, every
//! command's default) from precomputed tables instead of the derivation.
//!
//! Why: deriving a DKP system from the geometry (`robot::dkp_system`, exact polynomial algebra in
//! six variables) and its reduced form (`reduced_form::derive`) costs about 6.7 M instructions per
//! operation mode, three times a whole solve. Scripts call `rps3 solve` once per point, as they
//! call msolve, and paid it every time. `unit_tables.rs` holds the derivation's output for
//! g = h = 1, written by [`tables_source`]; the test `tables_are_the_derivation` derives both
//! again and compares them exactly, so the tables cannot drift from the geometry. Other designs
//! are derived at first use and kept for the process. The verifier never uses any of this: it
//! derives its own system from the certificate's g and h.

use super::reduced::form::{BiTerms, ReducedForm};
use super::unit_tables;
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, DkpSystem, Om};
use rug::Rational;
use std::sync::{Arc, Mutex, OnceLock};

/// One term c z^e0 u1^e1 u2^e2 u3^e3 of a polynomial in the unknowns, c = num / den.
pub type Term = ([u8; 4], i64, u64);
/// One term c W^i U^j of the reduced form.
pub type BiTerm = ((u32, u32), i64, u64);

/// The unit design's system and reduced form of one operation mode, as integer tables.
pub struct Tables {
    pub f: [&'static [Term]; 3],
    pub n: &'static [Term],
    pub jac_det: &'static [Term],
    pub x: &'static [Term],
    pub y: &'static [Term],
    pub sum_q: &'static [Term],
    pub roles: [usize; 3],
    pub alpha: (i64, u64),
    pub beta: (i64, u64),
    pub r1: &'static [BiTerm],
    pub e1: (i64, u64),
    pub m: &'static [BiTerm],
    pub t: &'static [(u32, i64, u64)],
}

fn q((num, den): (i64, u64)) -> Rational {
    Rational::from((num, den))
}

fn poly(terms: &[Term]) -> MPoly {
    MPoly::from_terms(4, terms.iter().map(|(e, num, den)| (e.iter().map(|&k| k as u32).collect(), q((*num, *den)))))
}

fn biterms(terms: &[BiTerm]) -> BiTerms {
    terms.iter().map(|(e, num, den)| (*e, q((*num, *den)))).collect()
}

fn tables(om: Om) -> &'static Tables {
    match om {
        Om::One => &unit_tables::OM1,
        Om::Two => &unit_tables::OM2,
    }
}

fn unit_system_from_tables(om: Om) -> DkpSystem {
    let t = tables(om);
    DkpSystem {
        om,
        design: Design::unit(),
        f: t.f.map(poly),
        n: poly(t.n),
        jac_det: poly(t.jac_det),
        x: poly(t.x),
        y: poly(t.y),
        sum_q: poly(t.sum_q),
    }
}

fn unit_form_from_tables(om: Om) -> ReducedForm {
    let t = tables(om);
    ReducedForm {
        om,
        roles: t.roles,
        alpha: q(t.alpha),
        beta: q(t.beta),
        r1: biterms(t.r1),
        e1: q(t.e1),
        m: biterms(t.m),
        t: t.t.iter().map(|(k, num, den)| (*k, q((*num, *den)))).collect(),
    }
}

fn slot(om: Om) -> usize {
    (om.number() - 1) as usize
}

/// The DKP system of (design, om), built once per process: from the tables for g = h = 1,
/// derived from the geometry otherwise.
pub fn system(design: &Design, om: Om) -> Arc<DkpSystem> {
    static UNIT: [OnceLock<Arc<DkpSystem>>; 2] = [OnceLock::new(), OnceLock::new()];
    static DERIVED: Mutex<Vec<(Design, Om, Arc<DkpSystem>)>> = Mutex::new(Vec::new());
    if *design == Design::unit() {
        return UNIT[slot(om)].get_or_init(|| Arc::new(unit_system_from_tables(om))).clone();
    }
    if let Ok(list) = DERIVED.lock() {
        if let Some((_, _, s)) = list.iter().find(|(d, o, _)| d == design && *o == om) {
            return s.clone();
        }
    }
    let s = Arc::new(dkp_system(design, om));
    if let Ok(mut list) = DERIVED.lock() {
        if list.len() >= 8 {
            list.remove(0);
        }
        list.push((design.clone(), om, s.clone()));
    }
    s
}

/// The reduced form of `sys` from the tables, when `sys` is exactly the unit design's system
/// (its equations are compared, not assumed).
pub fn unit_form(sys: &DkpSystem) -> Option<ReducedForm> {
    if sys.design != Design::unit() {
        return None;
    }
    let unit = system(&Design::unit(), sys.om);
    if unit.f != sys.f {
        return None;
    }
    Some(unit_form_from_tables(sys.om))
}

fn term_source(e: &[u32], c: &Rational) -> Option<String> {
    let num = c.numer().to_i64()?;
    let den = c.denom().to_u64()?;
    let e: Vec<String> = e.iter().map(|k| k.to_string()).collect();
    Some(format!("([{}], {num}, {den})", e.join(", ")))
}

fn poly_source(p: &MPoly) -> String {
    let terms: Vec<String> = p.terms().map(|(e, c)| term_source(e, c).expect("unit design: small coefficients")).collect();
    format!("&[{}]", terms.join(", "))
}

fn rational_source(c: &Rational) -> String {
    format!("({}, {})", c.numer().to_i64().expect("small"), c.denom().to_u64().expect("small"))
}

fn biterms_source(b: &BiTerms) -> String {
    let t: Vec<String> = b.iter().map(|((i, j), c)| format!("(({i}, {j}), {}, {})", c.numer().to_i64().expect("small"), c.denom().to_u64().expect("small"))).collect();
    format!("&[{}]", t.join(", "))
}

/// The text of `unit_tables.rs`, from the derivation (`robot::dkp_system`, `reduced_form::derive`).
pub fn tables_source() -> String {
    let mut out = String::from(
        "//! GENERATED by `solve::unit_system::tables_source` from the derivation (robot::dkp_system and\n\
         //! solve::reduced::form::derive, g = h = 1); do not edit. Regenerate with\n\
         //! `RPS3_WRITE_UNIT_TABLES=1 cargo test --release --lib tables_are_the_derivation`.\n\n\
         use super::unit_system::Tables;\n",
    );
    for om in [Om::One, Om::Two] {
        let s = dkp_system(&Design::unit(), om);
        let f = super::reduced::form::derive(&s).expect("the unit design has the reduced form");
        let t: Vec<String> = f.t.iter().map(|(k, c)| format!("({k}, {}, {})", c.numer().to_i64().expect("small"), c.denom().to_u64().expect("small"))).collect();
        out.push_str(&format!(
            "\npub const OM{}: Tables = Tables {{\n    f: [\n        {},\n        {},\n        {},\n    ],\n    n: {},\n    jac_det: {},\n    x: {},\n    y: {},\n    sum_q: {},\n    roles: [{}, {}, {}],\n    alpha: {},\n    beta: {},\n    r1: {},\n    e1: {},\n    m: {},\n    t: &[{}],\n}};\n",
            om.number(),
            poly_source(&s.f[0]),
            poly_source(&s.f[1]),
            poly_source(&s.f[2]),
            poly_source(&s.n),
            poly_source(&s.jac_det),
            poly_source(&s.x),
            poly_source(&s.y),
            poly_source(&s.sum_q),
            f.roles[0],
            f.roles[1],
            f.roles[2],
            rational_source(&f.alpha),
            rational_source(&f.beta),
            biterms_source(&f.r1),
            rational_source(&f.e1),
            biterms_source(&f.m),
            t.join(", "),
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_the_derivation() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/solve/unit_tables.rs");
        let fresh = tables_source();
        if std::env::var_os("RPS3_WRITE_UNIT_TABLES").is_some() {
            std::fs::write(path, &fresh).unwrap();
        }
        assert_eq!(std::fs::read_to_string(path).unwrap(), fresh, "unit_tables.rs is stale: RPS3_WRITE_UNIT_TABLES=1 cargo test --release --lib tables_are_the_derivation");
        for om in [Om::One, Om::Two] {
            let derived = dkp_system(&Design::unit(), om);
            let built = system(&Design::unit(), om);
            assert_eq!((&built.f, &built.n, &built.jac_det), (&derived.f, &derived.n, &derived.jac_det), "OM{}", om.number());
            assert_eq!((&built.x, &built.y, &built.sum_q), (&derived.x, &derived.y, &derived.sum_q), "OM{}", om.number());
            assert_eq!(unit_form(&derived), super::super::reduced::form::derive(&derived), "OM{}", om.number());
        }
    }

    #[test]
    fn other_designs_are_derived_and_never_read_from_the_tables() {
        let d = Design::new(Rational::from(2), Rational::from((1, 2))).unwrap();
        let s = system(&d, Om::One);
        assert_eq!(s.f, dkp_system(&d, Om::One).f);
        assert!(unit_form(&s).is_none());
        assert!(Arc::ptr_eq(&s, &system(&d, Om::One)), "kept for the process");
    }
}
