//! The DV polynomials P(u1, u2, u3) the decompositions are taken from, without recomputing
//! them in every run.
//!
//! `crate::elim::discriminant_variety` takes about 1 s for OM1 (modular implicitization and an
//! irreducibility proof), several times the CAD itself. Its output is committed as the DV
//! certificates `certs/dv_om{1,2}.json` (checked by `rps3 verify`, see docs/dv.md); those are
//! embedded at compile time and parsed here. `tests/cad/dvcache.rs` asserts that the embedded
//! polynomials and factors are exactly what `crate::elim` computes now, so a stale file fails
//! the tests instead of silently changing the decompositions. The slice checker treats `dv` as
//! the claim of the DV certificate either way.

use crate::poly::{parse_poly, MPoly};
use crate::robot::Om;
use std::sync::OnceLock;

/// A DV polynomial and its irreducible factors over Q (primitive, integer coefficients).
#[derive(Clone, Debug)]
pub struct DvPoly {
    pub om: Om,
    pub poly: MPoly,
    pub factors: Vec<MPoly>,
}

const U: [&str; 3] = ["u1", "u2", "u3"];
const OM1: &str = include_str!("../../certs/dv_om1.json");
const OM2: &str = include_str!("../../certs/dv_om2.json");

fn parse_certificate(om: Om, text: &str) -> Result<DvPoly, String> {
    let v: serde_json::Value = serde_json::from_str(text).map_err(|e| format!("embedded DV certificate: {e}"))?;
    if v.get("om").and_then(|o| o.as_u64()) != Some(om.number() as u64) {
        return Err("embedded DV certificate: wrong OM".into());
    }
    let poly_text = v.get("poly").and_then(|p| p.as_str()).ok_or("embedded DV certificate: no poly")?;
    let poly = parse_poly(poly_text, &U).map_err(|e| format!("embedded DV: {e}"))?;
    let factors = v
        .get("factors")
        .and_then(|f| f.as_array())
        .ok_or("embedded DV certificate: no factors")?
        .iter()
        .map(|f| {
            let s = f.as_str().ok_or("embedded DV certificate: bad factor")?;
            parse_poly(s, &U).map_err(|e| format!("embedded DV factor: {e}"))
        })
        .collect::<Result<Vec<_>, String>>()?;
    let mut product = MPoly::one(3);
    for f in &factors {
        product = &product * f;
    }
    if product.primitive_part() != poly.primitive_part() {
        return Err("embedded DV certificate: the factors do not multiply to the polynomial".into());
    }
    Ok(DvPoly { om, poly, factors })
}

/// The committed DV certificate of the unit robot's OM as JSON: slice certificates embed it, so
/// that their checker verifies the DV it uses instead of reading a polynomial on trust.
pub fn dv_certificate_value(om: Om) -> Result<serde_json::Value, String> {
    let text = if om == Om::One { OM1 } else { OM2 };
    serde_json::from_str(text).map_err(|e| format!("embedded DV certificate: {e}"))
}

/// The DV of the unit robot's OM, from the committed DV certificate (parsed once per process).
pub fn dv_poly(om: Om) -> Result<&'static DvPoly, String> {
    static CACHE: [OnceLock<Result<DvPoly, String>>; 2] = [OnceLock::new(), OnceLock::new()];
    let (k, text) = if om == Om::One { (0, OM1) } else { (1, OM2) };
    CACHE[k].get_or_init(|| parse_certificate(om, text)).as_ref().map_err(|e| e.clone())
}

/// The DV restricted to rho_{fixed+1} = rho, primitive (as `crate::elim::slice::slice`).
pub fn slice_poly(dv: &DvPoly, fixed: usize, rho: &rug::Rational) -> MPoly {
    let u = rug::Rational::from(rho * rho);
    let p = crate::elim::slice::restrict(&dv.poly, fixed, &u);
    if p.is_zero() {
        p
    } else {
        p.primitive_part()
    }
}

/// The DV of a design with its proof: the polynomial the decompositions use and the certificate
/// they embed (the checker verifies it and derives the polynomial from it).
#[derive(Clone, Debug)]
pub struct ProvenDv {
    pub dv: DvPoly,
    /// The DV certificate (schema rps3/dv/1) of `certificate_design`.
    pub certificate: serde_json::Value,
    /// The design the certificate proves: the given one, or its integer multiple lambda (g, h)
    /// when g or h has a denominator (the membership proof reduces modulo primes); then `dv` is
    /// the certificate's polynomial at u -> lambda^2 u (`robot::geometry::dv_of_submultiple`).
    pub certificate_design: crate::robot::Design,
}

impl ProvenDv {
    /// lambda with certificate_design = lambda design (1 when they are the same).
    pub fn lambda(&self, design: &crate::robot::Design) -> rug::Rational {
        design.scale_to(&self.certificate_design).unwrap_or_else(|| rug::Rational::from(1))
    }
}

/// The proven DV of `om` for `design`: the committed certificate for g = h = 1; for any other
/// design computed (`crate::elim::dv`), proven (`crate::elim::dv::proof::check_dv_for`, about 1 s)
/// and kept for the rest of the process. An Err means nothing is proven for this design (the
/// CLI reports it as undecided, exit 3).
pub fn proven_dv(design: &crate::robot::Design, om: Om) -> Result<std::sync::Arc<ProvenDv>, String> {
    use std::collections::HashMap;
    use std::sync::{Arc, Mutex};
    type Cache = Mutex<HashMap<(crate::robot::Design, Om), Arc<ProvenDv>>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let key = (design.clone(), om);
    if let Some(hit) = cache.lock().map_err(|_| "DV cache poisoned")?.get(&key) {
        return Ok(hit.clone());
    }
    let entry = Arc::new(compute_proven_dv(design, om)?);
    cache.lock().map_err(|_| "DV cache poisoned")?.insert(key, entry.clone());
    Ok(entry)
}

fn compute_proven_dv(design: &crate::robot::Design, om: Om) -> Result<ProvenDv, String> {
    if design.is_unit() {
        return Ok(ProvenDv { dv: dv_poly(om)?.clone(), certificate: dv_certificate_value(om)?, certificate_design: design.clone() });
    }
    let lambda = design.integer_multiple();
    let proof_design = design.scaled(&lambda);
    let dv = crate::elim::dv::discriminant_variety_for(&proof_design, om)
        .map_err(|e| format!("the DV of {om} for g = {}, h = {} was not computed: {e}", proof_design.g, proof_design.h))?;
    let rep = crate::elim::dv::proof::check_dv_for(&proof_design, &dv);
    if !rep.ok {
        return Err(format!(
            "the DV of {om} for g = {}, h = {} was computed but its proof does not hold ({})",
            proof_design.g,
            proof_design.h,
            rep.failures.join("; ")
        ));
    }
    let certificate = serde_json::to_value(crate::elim::dv::cert::dv_certificate(&dv, &proof_design, &rep)).map_err(|e| e.to_string())?;
    let rescale = |p: &MPoly| if lambda == 1 { p.clone() } else { crate::robot::geometry::dv_of_submultiple(p, &lambda) };
    let poly = DvPoly { om, poly: rescale(&dv.poly), factors: dv.factors.iter().map(rescale).collect() };
    Ok(ProvenDv { dv: poly, certificate, certificate_design: proof_design })
}
