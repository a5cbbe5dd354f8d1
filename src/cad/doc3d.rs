//! The 3D decomposition as JSON, schema `rps3/cad/2` (written by `rps3 cad --json/--out`, read by
//! `rps3 locate --decomposition`). A description with exact data, not a certificate: the
//! sample slices are embedded as `rps3/slice/1` documents without their DKP certificates
//! (`rps3 slice --rho1 R --out` writes the checkable certificate of any of them).

use super::cad3d::{Adjacency3, Cad3};
use super::doc::{algebraic_json, slice_document};
use serde_json::{json, Value};

pub const CAD3_SCHEMA: &str = "rps3/cad/2";

/// What the document proves and what it does not (also in docs/cad.md).
pub const CLAIMS: &str = "Open 3D cells: over each open rho1-interval between consecutive critical values (real roots of the level-1 projection), each open cell of the sample slice sweeps one open 3D cell avoiding the DV; its count is the sample cell's certified count. Section planes rho1 = alpha: described by the isolating interval of alpha, not decomposed and not counted as cells (that needs arithmetic in Q(alpha)); the listed proven points on them have the count of the segment that crosses them. Segment adjacencies are DV-free paths (proven); regions are connected, maximality not claimed.";

pub fn cad3_document(cad: &Cad3) -> Value {
    let q = |r: &rug::Rational| Value::String(r.to_string());
    let level2: Vec<Value> = cad.projection.level2.iter().map(|p| json!(p.to_string_with(&["u1", "u2"]))).collect();
    let level1: Vec<Value> = cad.projection.level1.iter().map(|p| json!(p.to_string_with("u1"))).collect();
    let critical: Vec<Value> = cad
        .critical
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let mut v = algebraic_json(c);
            v["rho1_approx"] = json!(c.to_f64().max(0.0).sqrt());
            let points: Vec<Value> = cad
                .section_points
                .iter()
                .filter(|p| p.0 == k)
                .map(|p| json!({"u2": q(&p.1), "u3": q(&p.2), "count": p.3}))
                .collect();
            v["proven_points"] = json!(points);
            v
        })
        .collect();
    let sectors: Vec<Value> = cad
        .sectors
        .iter()
        .enumerate()
        .map(|(s, sec)| {
            json!({
                "id": s,
                "sep_u1": [q(&sec.sep_lo), q(&sec.sep_hi)],
                "sample_rho1": q(&sec.sample_rho1),
                "first_cell": sec.first_cell,
                "slice": slice_document(&sec.slice, &cad.dv, &json!([]), false),
            })
        })
        .collect();
    let cells: Vec<Value> = cad
        .cells
        .iter()
        .map(|c| {
            let sc = &cad.sectors[c.sector].slice.cells[c.slice_cell];
            json!({"id": c.id, "sector": c.sector, "slice_cell": c.slice_cell, "count": c.count,
                   "sample": [q(&cad.sectors[c.sector].sample_rho1), q(&sc.sample[0]), q(&sc.sample[1])]})
        })
        .collect();
    let adjacencies: Vec<Value> = cad
        .adjacencies
        .iter()
        .map(|a| match a {
            Adjacency3::InSector { a, b, sector, kind, index } => {
                json!({"kind": format!("slice {kind}"), "cells": [a, b], "sector": sector, "slice_adjacency": index})
            }
            Adjacency3::Segment { a, b, critical, t_lo, t_hi, x, y } => {
                json!({"kind": "segment", "cells": [a, b], "critical": critical, "u1": [q(t_lo), q(t_hi)], "u2": q(x), "u3": q(y)})
            }
        })
        .collect();
    let regions: Vec<Value> = cad.regions.iter().map(|r| json!({"id": r.id, "count": r.count, "cells": r.cells})).collect();
    let timings: Vec<Value> = cad.timings.iter().map(|(n, s)| json!({"step": n, "seconds": s})).collect();
    let steps: Vec<Value> = cad.projection.steps.iter().map(|(n, s)| json!({"step": n, "seconds": s})).collect();
    json!({
        "schema": CAD3_SCHEMA,
        "om": cad.spec.om.number(),
        "g": "1", "h": "1",
        "box": cad.spec.bbox.iter().map(q).collect::<Vec<_>>(),
        "vars": ["u1", "u2", "u3"],
        "dv": cad.dv.to_string_with(&["u1", "u2", "u3"]),
        "projection": {"level2": level2, "level1": level1, "combined": cad.projection.combined.to_string_with("u1"), "steps": steps},
        "critical": critical,
        "sectors": sectors,
        "cells": cells,
        "adjacencies": adjacencies,
        "regions": regions,
        "inconsistencies": cad.inconsistencies,
        "claims": CLAIMS,
        "timings": timings,
    })
}
