//! The DV certificate (certs/dv_om*.json): the polynomial, its factors, and what was checked.
use super::dv::{Dv, ABC_NAMES, U_NAMES};
use super::proof::ProofReport;
use serde::Serialize;

#[derive(Serialize)]
pub struct DvCertificate {
    pub kind: &'static str,
    pub om: u8,
    pub vars: [&'static str; 3],
    pub variables_meaning: &'static str,
    pub poly: String,
    pub degree: u32,
    pub terms: usize,
    pub factors: Vec<String>,
    pub irreducibility: Vec<String>,
    pub poly_abc: String,
    pub abc_meaning: &'static str,
    pub method: &'static str,
    pub lift: LiftJson,
    pub checks: ProofReport,
    pub proven: &'static str,
    pub not_proven: &'static str,
}

#[derive(Serialize)]
pub struct LiftJson {
    pub weighted_degree: u32,
    pub ansatz_monomials: usize,
    pub primes_dominant: usize,
    pub primes_vertical: Option<usize>,
}

pub fn dv_certificate(dv: &Dv, rep: &ProofReport) -> DvCertificate {
    DvCertificate {
        kind: "rps3-dv",
        om: dv.om.number(),
        vars: U_NAMES,
        variables_meaning: "u_i = rho_i^2 (squared leg lengths), design g = h = 1",
        poly: dv.poly.to_string_with(&U_NAMES),
        degree: dv.poly.degree().unwrap_or(0),
        terms: dv.poly.num_terms(),
        factors: dv.factors.iter().map(|f| f.to_string_with(&U_NAMES)).collect(),
        irreducibility: dv.irreducibility.clone(),
        poly_abc: dv.poly_abc.to_string_with(&ABC_NAMES),
        abc_meaning: "a = u1, b = (u2 + u3)/2, C = c^2 = (u2 - u3)^2/12",
        method: "modular implicitization: points of V = {N = 0, D = 0} over F_p (dominant components: random sphere point, roots of the cubic D in z; vertical components q in Gamma = {all z-coefficients of D vanish} from random planes), null space of the evaluation matrix over monomials of weighted degree <= d in (a, b, C) with weights (1, 1, 2), least d, CRT over 62-bit primes and rational reconstruction until stable",
        lift: LiftJson {
            weighted_degree: dv.lift.weighted_degree,
            ansatz_monomials: dv.lift.ansatz_size,
            primes_dominant: dv.lift.primes,
            primes_vertical: dv.vertical_lift.as_ref().map(|l| l.primes),
        },
        checks: rep.clone(),
        proven: "exactly: each factor is irreducible over Q (specialisation + Rabin test, see irreducibility); the dominant factor vanishes at the image of every point of V over the listed rational sphere points (exact arithmetic in the cubic field Q[z]/(D(z, q0))); hence, given vanishing on V, no polynomial of lower degree defines the same surface",
        not_proven: "the ideal membership P(F) in (N, D) on all of V: supported by the modular checks at fresh primes (probabilistic) and by equality with the independent msolve/Singular elimination (tests/dv_exact.rs), not by an exact proof inside rps3",
    }
}
