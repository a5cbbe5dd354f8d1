//! The aspect wall certificate of OM1 (`rps3/aspects/walls/1`, checked by
//! `verify::aspect_walls`): the blob wall of the P1 | P4 separation and exact witness poses, one
//! with z > 0, one inside the blob, one in each strip W along the positive arcs of the chart
//! boundary (z < 0). With the chart certificate's upper bound of 10 this makes OM1's count in
//! the chart exact, and it proves 4 components in the pose space from below.
//!
//! Why the strips are aspects of their own: near the chart boundary q4 = 0, D ~ 192 z^2 c3
//! (c3 = Re (q2 + i q3)^3), so {det A > 0} hugs the three arcs c3 > 0 on both sides of z = 0.
//! On z = 0 itself D = -96 q4^4 c3 (...) < 0 over those arcs' sectors, on the rays c3 = 0 D < 0
//! outside the blob, and towards the disk centre the blob wall (D <= 0) closes them off: the
//! strips with z < 0 touch the rest of {det A > 0} only at the conical points, the apex and the
//! chart boundary. The witnesses are picked by an exact scan of a few small rational poses.

use crate::cert::aspect_walls::{AspectWallsCertificate, AspectWallsClaim, WallWitnesses, ASPECT_WALLS_SCHEMA};
use crate::cert::path::RevolutionWall;
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;
use serde_json::Value;

fn r(s: &str) -> Rational {
    s.parse().expect("a literal rational")
}

/// The first candidate (Z, A, B) with E > 0 that `ok` accepts, as strings.
fn first(e: &MPoly, cands: &[(&str, &str, &str)], ok: &dyn Fn(&[Rational; 3]) -> bool) -> Result<[String; 3], String> {
    for (z, a, b) in cands {
        let p = [r(z), r(a), r(b)];
        if e.eval(&p) > 0 && ok(&p) {
            return Ok([z.to_string(), a.to_string(), b.to_string()]);
        }
    }
    Err("no witness pose among the candidates".into())
}

/// The certificate (unit design; unchecked: run `verify::aspect_walls::verify` on it).
pub fn om1_aspect_walls_certificate() -> Result<Value, String> {
    let design = Design::unit();
    let sys = dkp_system(&design, Om::One);
    let e = crate::verify::path::om1_scaled_stereographic(&sys.jac_det);
    let wall: RevolutionWall = serde_json::from_value(super::separation::om1_wall_json()).map_err(|e| e.to_string())?;
    let m = |p: &[Rational; 3]| Rational::from(&p[1] * &p[1]) + Rational::from(&p[2] * &p[2]);
    let knots: Vec<(Rational, Rational)> = wall.knots.iter().map(|k| (r(&k[0]), r(&k[1]))).collect();
    let sigma = crate::verify::path::Wall { knots };
    let outside_blob = |p: &[Rational; 3]| {
        let s = sigma.sigma(&p[0]);
        m(p) > Rational::from(&s * &s) && m(p) < 5
    };
    let outside = first(&e, &[("1", "2", "0"), ("1", "3/2", "0"), ("1/2", "2", "0")], &|p| m(p) < 5)?;
    let inside = first(&e, &[("-1", "0", "0"), ("-1/2", "0", "0")], &|p| {
        let s = sigma.sigma(&p[0]);
        m(p) < Rational::from(&s * &s)
    })?;
    // Sectors around 0, 120 and 240 degrees: radius ~ 3/2 (q4 ~ 0.38), z ~ -1.1 and -0.56.
    let s0 = first(&e, &[("-1/2", "3/2", "0"), ("-1/4", "3/2", "0")], &|p| outside_blob(p))?;
    let s1 = first(&e, &[("-1/2", "-3/4", "13/10"), ("-1/4", "-3/4", "13/10")], &|p| outside_blob(p))?;
    let s2 = first(&e, &[("-1/2", "-3/4", "-13/10"), ("-1/4", "-3/4", "-13/10")], &|p| outside_blob(p))?;
    let cert = AspectWallsCertificate {
        schema: ASPECT_WALLS_SCHEMA.into(),
        g: design.g.to_string(),
        h: design.h.to_string(),
        om: 1,
        wall,
        witnesses: WallWitnesses { outside, inside, sectors: [s0, s1, s2] },
        claim: AspectWallsClaim {
            chart_at_least: crate::verify::aspect_walls::CHART_AT_LEAST,
            pose_at_least: crate::verify::aspect_walls::POSE_AT_LEAST,
        },
    };
    serde_json::to_value(&cert).map_err(|e| e.to_string())
}
