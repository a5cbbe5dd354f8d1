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

use crate::cert::aspect_walls::{AspectWallsCertificate, AspectWallsClaim, PoseJoin, WallWitnesses, ASPECT_WALLS_SCHEMA};
use crate::cert::path::RevolutionWall;
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;
use serde_json::Value;

fn r(s: &str) -> Rational {
    s.parse().expect("a literal rational")
}

/// The first candidate (z, q2, q3, q4) (exact unit quaternion part, q4 > 0) with D > 0 that
/// `ok` accepts, as strings.
fn first(d: &MPoly, cands: &[[&str; 4]], ok: &dyn Fn(&[Rational; 4]) -> bool) -> Result<[String; 4], String> {
    for c in cands {
        let p = c.map(r);
        let unit = Rational::from(&p[1] * &p[1]) + Rational::from(&p[2] * &p[2]) + Rational::from(&p[3] * &p[3]) == 1;
        if unit && p[3] > 0 && d.eval(&p) > 0 && ok(&p) {
            return Ok(c.map(|x| x.to_string()));
        }
    }
    Err("no witness pose among the candidates".into())
}

/// The certificate (unit design; unchecked: run `verify::aspect_walls::verify` on it).
/// Witnesses: rational points of the sphere (stereographic images of small rationals) near
/// the targets found in f64 (docs/workspace.md): the strips at q4 ~ 0.39, z = -1.
pub fn om1_aspect_walls_certificate() -> Result<Value, String> {
    let design = Design::unit();
    let sys = dkp_system(&design, Om::One);
    let d = &sys.jac_det;
    let wall: RevolutionWall = serde_json::from_value(super::separation::om1_wall_json()).map_err(|e| e.to_string())?;
    let knots: Vec<(Rational, Rational)> = wall.knots.iter().map(|k| (r(&k[0]), r(&k[1]))).collect();
    let sigma = crate::verify::path::Wall { knots };
    // m = 5 (1 - q4) / (1 + q4) against sigma(z / sqrt5)^2, in f64 with a wide margin (the
    // checker decides with exact bounds).
    let side = |p: &[Rational; 4]| {
        let m = 5.0 * (1.0 - p[3].to_f64()) / (1.0 + p[3].to_f64());
        let zz = p[0].to_f64() / 5f64.sqrt();
        let s = sigma.sigma(&Rational::from_f64(zz.min(0.0)).unwrap_or_default()).to_f64();
        m - s * s
    };
    let outside = first(d, &[["2", "12/13", "0", "5/13"], ["1", "12/13", "0", "5/13"]], &|p| p[0] > 0)?;
    let inside = first(d, &[["-2", "0", "0", "1"], ["-1", "0", "0", "1"]], &|p| p[0] < 0 && side(p) < -0.1)?;
    let in_w = |p: &[Rational; 4]| p[0] < 0 && side(p) > 0.1;
    let s0 = first(d, &[["-1", "12/13", "0", "5/13"]], &in_w)?;
    let s1 = first(d, &[["-1", "-147/317", "252/317", "124/317"]], &in_w)?;
    let s2 = first(d, &[["-1", "-147/317", "-252/317", "124/317"]], &in_w)?;
    // The pose join: one chord from the sector-0 strip across the chart boundary (q = (1, 0, 0)
    // at q4 = 0, where D = 192 z^2) to the antipode of the mirror image of `outside`.
    let end = [-r(&outside[0]), r(&outside[1]), r(&outside[2]), -r(&outside[3])];
    let pose_join = PoseJoin { points: vec![s0.clone(), end.map(|x| x.to_string())] };
    let cert = AspectWallsCertificate {
        schema: ASPECT_WALLS_SCHEMA.into(),
        g: design.g.to_string(),
        h: design.h.to_string(),
        om: 1,
        wall,
        witnesses: WallWitnesses { outside, inside, sectors: [s0, s1, s2] },
        pose_join,
        claim: AspectWallsClaim {
            chart_at_least: crate::verify::aspect_walls::CHART_AT_LEAST,
            pose_at_least: crate::verify::aspect_walls::POSE_AT_LEAST,
            pose_at_most_given_chart_exact: crate::verify::aspect_walls::POSE_AT_MOST_GIVEN_CHART_EXACT,
        },
    };
    serde_json::to_value(&cert).map_err(|e| e.to_string())
}
