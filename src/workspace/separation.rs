//! Proofs that *no* non-singular path joins two poses: a wall around one of them on which
//! det A <= 0 (see `verify::path`, "Separation certificates", for the argument and the checks).
//!
//! Found for OM1: P4 (z = -2.88, det A > 0) lies in a component of {det A > 0} that a wall
//! encloses: a surface of revolution about the z axis, from the apex (0, 0, 0) of a cone of
//! {D = 0} (D has a triple zero there: its lowest terms are the cubic
//! 6 Re(zeta^3) - 7 z |zeta|^2 + z^3, zeta = q2 + i q3, up to a constant) down to z = -infinity,
//! through the three conical
//! points (z, |q|) = (-16 sqrt5/9, sqrt5/3) of {D = 0}, where the blob of P4 touches the rest of
//! {det A > 0} in a single point (D = 0 there). So P1 -> P4 has no non-singular path, not even
//! across the chart boundary, and {det A > 0} has at least two components (P1's and P4's); by the
//! mirror symmetry (z, q2, q3) -> (-z, -q2, q3), which maps D to -D, so has {det A < 0}.
//!
//! OM2 (`om2_p5_p8_certificate`): P8 and P5 are separated by a wall that is a graph
//! z = r (-q1 + (w + 1) sigma(t)) over the whole disk (w = sin 3 phi), through the three singular
//! half-circles {w = -1, z = -r q1} where the two det A > 0 regions touch; OM2's equator q1 = 0
//! is singular, so no path leaves the chart. See docs/workspace-separation-om2.md.
//!
//! The wall's knots were chosen from an f64 scan (the midpoint of the band of radii where D < 0
//! on the whole circle); they are proof hints: the checker proves the claim from them.

use super::endpoint::ReducedSystem;
use super::named::resolve;
use crate::robot::{dkp_system, Design, Om};
use crate::solve::exact;
use rug::Rational;
use crate::cert::path::{Apex, GraphKind, GraphWall, NamedBox, RevolutionWall, SeparationCertificate, SingularPoint, Wall};
use serde_json::Value;

fn q(s: &str) -> String {
    s.to_string()
}

/// The wall of OM1 (unit design) in the scaled stereographic coordinates (Z, sigma).
pub fn om1_wall_json() -> Value {
    let knots: Vec<[String; 2]> = [
        ("0", "0"),
        ("-3/50", "1/10"),
        ("-1/10", "19/100"),
        ("-1/5", "21/50"),
        ("-3/10", "3/4"),
        ("-1/2", "17/20"),
        ("-1", "9/10"),
        ("-3/2", "24/25"),
        ("-311/180", "397/400"),
        ("-329/180", "403/400"),
        ("-2", "103/100"),
        ("-5/2", "109/100"),
        ("-3", "567/500"),
        ("-16/5", "23/20"),
    ]
    .iter()
    .map(|(a, b)| [q(a), q(b)])
    .collect();
    to_json(&Wall::Revolution(RevolutionWall {
        coordinates: Some(crate::verify::path::OM1_WALL_COORDINATES.into()),
        knots,
        apex: Apex { mu: q("3/5"), rho0: q("1/10") },
        singular_point: SingularPoint { point: [q("-16/9"), q("1"), q("0")], kappa: q("-3/20"), du: q("1/20"), dt: q("3/80") },
        t_max: q("3/5"),
        max_depth: 16,
    }))
}

fn to_json<T: serde::Serialize>(x: &T) -> Value {
    serde_json::to_value(x).expect("certificate types serialize")
}

/// A box holding exactly one DKP solution around a named pose, as certificate rows.
fn named_box(design: &Design, om: Om, name: &str) -> Result<(NamedBox, [Rational; 3]), String> {
    let sys = dkp_system(design, om);
    let np = resolve(design, om, name)?;
    let red = ReducedSystem::new(&sys, &np.rho);
    let (c, r) = red.isolating_box(&np.proj()).ok_or_else(|| format!("no isolating box around {name}"))?;
    let rows: [[String; 2]; 3] = std::array::from_fn(|i| [exact(c[i] - r), exact(c[i] + r)]);
    Ok((NamedBox { label: name.into(), point: c.map(exact), solution_box: rows }, np.rho))
}

/// The separation certificate P4 | P1 (OM1, unit design), unchecked: run
/// `verify::path::verify` on it.
pub fn om1_p1_p4_certificate() -> Result<Value, String> {
    let design = Design::unit();
    let (inside, rho) = named_box(&design, Om::One, "P4")?;
    let (outside, rho1) = named_box(&design, Om::One, "P1")?;
    if rho != rho1 {
        return Err("P1 and P4 are not of one joint position".into());
    }
    let wall = serde_json::from_value(om1_wall_json()).map_err(|e| e.to_string())?;
    Ok(to_json(&SeparationCertificate {
        schema: crate::verify::path::SEPARATION_SCHEMA.into(),
        g: design.g.to_string(),
        h: design.h.to_string(),
        om: Om::One.number(),
        rho: rho.map(|r| r.to_string()),
        inside,
        outside,
        wall,
        claim: Some(crate::verify::path::separation_claim_text(Om::One)),
    }))
}

/// The graph wall of OM2 (unit design): z = r (-q1 + (w + 1) sigma(t)), w = sin 3 phi,
/// t = r / (1 + q1), sigma linear from 1/2 at the apex to -1/10 at the equator. It contains
/// the three singular half-circles {w = -1, z = -r q1}; near the apex it is the cone
/// z = r (w - 1) / 2, inside the band of the cubic -z^3 + 3 z r^2 - 2 r^3 w where D < 0.
/// Found by an f64 scan of the negative z-intervals of D over (r, w) (see
/// docs/workspace-separation-om2.md); a hint: the checker proves it.
pub fn om2_wall_json() -> Value {
    to_json(&Wall::Graph(GraphWall {
        kind: GraphKind::Graph,
        coordinates: Some(crate::verify::path::OM2_WALL_COORDINATES.into()),
        delta: q("0"),
        knots: vec![[q("0"), q("1/2")], [q("1"), q("-1/10")]],
        max_depth: 14,
    }))
}

/// The separation certificate P8 | P5 (OM2, unit design), unchecked: run
/// `verify::path::verify` on it. P8 lies below the graph wall, P5 above it.
pub fn om2_p5_p8_certificate() -> Result<Value, String> {
    let design = Design::unit();
    let (inside, rho) = named_box(&design, Om::Two, "P8")?;
    let (outside, rho5) = named_box(&design, Om::Two, "P5")?;
    if rho != rho5 {
        return Err("P5 and P8 are not of one joint position".into());
    }
    let wall = serde_json::from_value(om2_wall_json()).map_err(|e| e.to_string())?;
    Ok(to_json(&SeparationCertificate {
        schema: crate::verify::path::SEPARATION_SCHEMA.into(),
        g: design.g.to_string(),
        h: design.h.to_string(),
        om: Om::Two.number(),
        rho: rho.map(|r| r.to_string()),
        inside,
        outside,
        wall,
        claim: Some(crate::verify::path::separation_claim_text(Om::Two)),
    }))
}
