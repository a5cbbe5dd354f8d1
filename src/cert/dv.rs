//! The DV certificate (`rps3/dv/1`, certs/dv_om*.json): the discriminant variety of the DKP of
//! one operation mode and design in joint space (u_i = rho_i^2), its irreducible factors, and
//! the exact proof that `verify::dv` re-checks: irreducibility witnesses, membership of each
//! factor's pull-back in the ideal (N, D) by coefficient bounds and modular grids, the vertical
//! components, and a smooth surface witness per factor. The other counts are descriptive.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Schema of the certificate. `rps3/dv/1` adds to the earlier unversioned `rps3-dv` files (all
/// of whose fields are kept) the re-checkable proof: `checks.membership` and
/// `irreducibility_witnesses`.
pub const DV_SCHEMA: &str = "rps3/dv/1";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DvCertificate {
    pub schema: String,
    pub kind: String,
    pub om: u8,
    /// The design (circumradii of base and platform) whose DV this is: the checker rebuilds the
    /// model from these, exact rationals written as strings.
    pub g: String,
    pub h: String,
    pub vars: [String; 3],
    pub variables_meaning: String,
    pub poly: String,
    pub degree: u32,
    pub terms: usize,
    pub factors: Vec<String>,
    pub irreducibility: Vec<String>,
    /// One per factor, same order: the data of the irreducibility certificate.
    pub irreducibility_witnesses: Vec<IrreducibilityWitness>,
    pub poly_abc: String,
    pub abc_meaning: String,
    pub method: String,
    pub lift: LiftJson,
    pub checks: ProofReport,
    pub proven: String,
    pub not_proven: String,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LiftJson {
    pub weighted_degree: u32,
    pub ansatz_monomials: usize,
    pub primes_dominant: usize,
    pub primes_vertical: Option<usize>,
}

/// What was checked, with counts; `ok` is the conjunction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ProofReport {
    /// Exact algebraic points (z in a cubic field over a rational point of the sphere) at which
    /// the dominant factor vanishes exactly: number of cubic fields, points = 3 x fields.
    pub exact_cubic_fields: usize,
    pub exact_points: usize,
    /// Rational sphere points used, as strings "(s, t)" of the stereographic parameters.
    pub exact_sphere_parameters: Vec<String>,
    /// Modular checks: primes and points per component.
    pub modular_primes: Vec<u64>,
    pub modular_points_dominant: usize,
    pub modular_points_vertical: usize,
    /// The exact proof (see `membership`); `None` only if it could not be built (then `ok` is
    /// false).
    pub membership: Option<MembershipProof>,
    pub ok: bool,
    /// Failures, if any (one line each).
    pub failures: Vec<String>,
}

/// The exact proof that the DV vanishes on V (all components) and is minimal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MembershipProof {
    pub dominant: DominantProof,
    pub vertical: VerticalProof,
    pub surfaces: Vec<SurfaceWitness>,
    /// Wall time of building and checking this proof.
    pub seconds: f64,
}

/// The data of an irreducibility certificate, enough to re-check it (`verify::dv`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct IrreducibilityWitness {
    /// Index of the main variable x.
    pub main_var: usize,
    /// Integer values of all variables (the entry of x is 0 and unused).
    pub point: Vec<i64>,
    /// P(x, point) has degree `degree` = deg_x P and is irreducible mod `prime` (Rabin).
    pub prime: u64,
    pub degree: u32,
    /// Content 1 in x: `Some(j)` if the coefficient of x^j is a nonzero constant, else one step
    /// per other variable.
    pub constant_coefficient: Option<usize>,
    pub content_steps: Vec<ContentStep>,
}

/// For variable `var`: at `point` (other variables; x and var entries unused) the coefficient of
/// x^`keeper` keeps its leading coefficient in var mod `prime`, and the gcd mod `prime` of all
/// specialised x-coefficients is 1. Hence no polynomial of positive degree in var divides all
/// x-coefficients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ContentStep {
    pub var: usize,
    pub point: Vec<i64>,
    pub prime: u64,
    pub keeper: usize,
}

/// The degree and coefficient bounds of the remainder R (see the module doc).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RemainderBounds {
    /// e in d3^e g.
    pub lc_exponent: u32,
    /// Degree bound of R_0, R_1, R_2 in the sphere variables.
    pub degrees: [u32; 3],
    /// Bound on |coefficient| of NF(R_i), all i (decimal).
    pub coefficient_bound: String,
    pub coefficient_bound_bits: u32,
}

/// The dominant-component part of the proof.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DominantProof {
    /// Index into the certificate's `factors`.
    pub factor: usize,
    pub statement: String,
    pub elimination_variable: String,
    pub symmetries: Vec<String>,
    pub bounds: RemainderBounds,
    /// Total degree bound of the H_i in (Y, W) = squares of the other two sphere variables.
    pub grid_degree: u32,
    pub grid_points_per_prime: usize,
    pub primes: Vec<u64>,
    pub ok: bool,
}

/// One plane {y_k = 0} whose circle on the sphere carries a vertical component of V.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlaneProof {
    pub variable: String,
    /// Index into the certificate's `factors` of the factor vanishing on F(plane component).
    pub factor: usize,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VerticalProof {
    pub elimination_variable: String,
    pub planes: Vec<PlaneProof>,
    pub statement: String,
    pub ok: bool,
}

/// A point of V where F maps the component through it onto a surface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SurfaceWitness {
    pub factor: usize,
    /// "dominant": z ranges over the roots of D(z, q0) (the minor is nonzero modulo D(z, q0));
    /// "plane": the exact point (z0, q0).
    pub kind: String,
    /// Sphere point (y1, y2, y3) and, for "plane", z0.
    pub q0: [String; 3],
    pub z0: Option<String>,
    /// Rows F_i, F_j of the nonzero minor det[grad N; grad D; grad F_i; grad F_j].
    pub minor_rows: [usize; 2],
}
