//! The DV certificate (certs/dv_om*.json): the polynomial, its factors, and what was checked.
pub use crate::cert::dv::{DvCertificate, LiftJson};
use super::{Dv, ABC_NAMES, U_NAMES};
use crate::elim::factor::certify_irreducible_witness;
use super::proof::ProofReport;

pub use crate::cert::dv::DV_SCHEMA;

/// The certificate of `dv`, the DV of `design` (whose model `rep` checked it against).
pub fn dv_certificate(dv: &Dv, design: &crate::robot::Design, rep: &ProofReport) -> DvCertificate {
    let irreducibility_witnesses = dv.factors.iter().filter_map(|f| certify_irreducible_witness(f).ok().map(|(_, w)| w)).collect();
    DvCertificate {
        schema: DV_SCHEMA.into(),
        kind: "rps3-dv".into(),
        om: dv.om.number(),
        g: design.g.to_string(),
        h: design.h.to_string(),
        vars: U_NAMES.map(String::from),
        variables_meaning: format!("u_i = rho_i^2 (squared leg lengths), design g = {}, h = {}", design.g, design.h),
        poly: dv.poly.to_string_with(&U_NAMES),
        degree: dv.poly.degree().unwrap_or(0),
        terms: dv.poly.num_terms(),
        factors: dv.factors.iter().map(|f| f.to_string_with(&U_NAMES)).collect(),
        irreducibility: dv.irreducibility.clone(),
        irreducibility_witnesses,
        poly_abc: dv.poly_abc.to_string_with(&ABC_NAMES),
        abc_meaning: "a = u1, b = (u2 + u3)/2, C = c^2 = (u2 - u3)^2/12".into(),
        method: "modular implicitization: points of V = {N = 0, D = 0} over F_p (dominant components: random sphere point, roots of the cubic D in z; vertical components q in Gamma = {all z-coefficients of D vanish} from random planes), null space of the evaluation matrix over monomials of weighted degree <= d in (a, b, C) with weights (1, 1, 2), least d, CRT over 62-bit primes and rational reconstruction until stable".into(),
        lift: LiftJson {
            weighted_degree: dv.lift.weighted_degree,
            ansatz_monomials: dv.lift.ansatz_size,
            primes_dominant: dv.lift.primes,
            primes_vertical: dv.vertical_lift.as_ref().map(|l| l.primes),
        },
        checks: rep.clone(),
        proven: "exactly, and re-checked by `rps3 verify`: (1) each factor is irreducible over Q (content 1 and an irreducible specialisation mod a prime: irreducibility_witnesses); (2) checks.membership.dominant: d3^e f_dom(F1, F2 + sqrt3 F3, F2 - sqrt3 F3) lies in the ideal (N, D) (d3 = lc_z D), shown by exact coefficient bounds on the remainder modulo N and D and its vanishing modulo primes whose product exceeds the bound (triangular grids on the sphere over F_p); so f_dom vanishes on every non-vertical component of V = {N = 0, D = 0}; (3) checks.membership.vertical: the only curves of the sphere over which D vanishes for all z are the listed plane circles, and the listed factor vanishes exactly on each such component; (4) checks.membership.surfaces: per factor an exact smooth point of V where the map to joint space has rank 2 on the tangent plane. Hence the product of the factors vanishes on F(V), each factor defines the closure of the image of a component, and no polynomial of lower degree (no proper factor) vanishes on F(V)".into(),
        not_proven: "nothing about the DV polynomial itself is left unproven; the other entries of checks (exact vanishing at algebraic points, modular spot checks) are redundant cross-checks. Out of scope: the serial boundaries rho_i = 0, which are part of the discriminant variety but not of this polynomial".into(),
    }
}
