//! The 3D decomposition as a certificate, schema `rps3/cad/3` (`crate::cert::cad3`): written by
//! `rps3 cad --out/--json`, checked by `rps3 verify` (src/verify/cad3.rs), read by
//! `rps3 locate --decomposition` once verified. The sample slices are embedded as
//! `rps3/slice/1` certificates (with their cells' DKP certificates) without their own DV.

use super::cad3d::{Adjacency3, Cad3};
use super::doc::slice_certificate;
use crate::cert::cad3::{Adjacency3 as Adj, Cad3Certificate, Cell3, CriticalValue, Projection3, Region3, Sector3, Timing};
use crate::cert::dv::DvCertificate;
use serde_json::{json, Value};

pub use crate::cert::cad3::CAD3_SCHEMA;

/// What the certificate proves and what it does not (also in docs/cad.md).
pub const CLAIMS: &str = "Open 3D cells: the level-1 projection's real roots in the open u1-range are the critical values (isolated); over each open u1-interval between consecutive ones, each open cell of the sample slice sweeps one open 3D cell avoiding the DV, whose count is the sample cell's certified count. Adjacencies are proven (slice adjacencies swept over a sector; DV-free segments in u1 across a critical value); regions are connected unions of cells of one count. Not claimed: the cells of the planes u1 = critical value (arithmetic in Q(alpha), not built), maximality of the regions.";

/// The certificate of a decomposition.
pub fn cad3_certificate(cad: &Cad3) -> Result<Cad3Certificate, String> {
    let q = |r: &rug::Rational| r.to_string();
    let dv_certificate: DvCertificate = serde_json::from_value(super::dvcache::proven_dv(&cad.spec.design, cad.spec.om)?.certificate.clone())
        .map_err(|e| format!("embedded DV certificate: {e}"))?;
    let level2: Vec<String> = cad.projection.level2.iter().map(|p| p.to_string_with(&["u1", "u2"])).collect();
    let mut level1_degrees: Vec<usize> = cad.projection.level1.iter().map(|p| p.degree().unwrap_or(0)).collect();
    level1_degrees.sort_unstable();
    let critical = cad
        .critical
        .iter()
        .zip(&cad.critical_basis_of)
        .map(|(c, &basis)| {
            let (lo, hi) = c.enclosure();
            CriticalValue { basis, lo: q(&lo), hi: q(&hi), rho1_approx: Some(c.to_f64().max(0.0).sqrt()) }
        })
        .collect();
    let sectors = cad
        .sectors
        .iter()
        .map(|sec| {
            let mut slice = slice_certificate(&sec.slice, &cad.dv, &json!([]), true);
            slice.dv_certificate = None;
            slice.dv = None;
            slice.cusps = None;
            Sector3 { sample_rho1: q(&sec.sample_rho1), first_cell: sec.first_cell, slice }
        })
        .collect();
    let cells = cad
        .cells
        .iter()
        .map(|c| {
            let sc = &cad.sectors[c.sector].slice.cells[c.slice_cell];
            Cell3 {
                id: c.id,
                sector: c.sector,
                slice_cell: c.slice_cell,
                count: c.count,
                count_via: c.count_via,
                sample: [q(&cad.sectors[c.sector].sample_rho1), q(&sc.sample[0]), q(&sc.sample[1])],
            }
        })
        .collect();
    let adjacencies = cad
        .adjacencies
        .iter()
        .map(|a| match a {
            Adjacency3::InSector { a, b, sector, index, .. } => Adj::Slice { cells: [*a, *b], sector: *sector, slice_adjacency: *index },
            Adjacency3::Segment { a, b, critical, t_lo, t_hi, x, y } => {
                Adj::Segment { cells: [*a, *b], critical: *critical, u1: [q(t_lo), q(t_hi)], u2: q(x), u3: q(y) }
            }
            Adjacency3::Line { a, b, critical, t_lo, t_hi, from, to } => {
                Adj::Line { cells: [*a, *b], critical: *critical, u1: [q(t_lo), q(t_hi)], from: [q(&from[0]), q(&from[1])], to: [q(&to[0]), q(&to[1])] }
            }
        })
        .collect();
    let regions = cad
        .regions
        .iter()
        .map(|r| {
            let mut bb = [f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY];
            for &id in &r.cells {
                let c = &cad.cells[id];
                let sc = &cad.sectors[c.sector].slice.cells[c.slice_cell];
                let rho = [cad.sectors[c.sector].sample_rho1.to_f64(), sc.sample[0].to_f64(), sc.sample[1].to_f64()];
                for k in 0..3 {
                    bb[2 * k] = bb[2 * k].min(rho[k]);
                    bb[2 * k + 1] = bb[2 * k + 1].max(rho[k]);
                }
            }
            Region3 { id: r.id, count: r.count, cells: r.cells.clone(), sample_box: Some(bb) }
        })
        .collect();
    Ok(Cad3Certificate {
        schema: CAD3_SCHEMA.into(),
        om: cad.spec.om.number(),
        g: cad.spec.design.g.to_string(),
        h: cad.spec.design.h.to_string(),
        bbox: cad.spec.bbox.clone().map(|x| x.to_string()),
        vars: ["u1", "u2", "u3"].map(String::from),
        dv_certificate,
        projection: Projection3 { level2, level1_degrees },
        critical_basis: cad.critical_basis.iter().map(|b| b.coeffs().iter().map(|c| c.to_string()).collect()).collect(),
        critical,
        sectors,
        cells,
        adjacencies,
        regions,
        claims: Some(CLAIMS.into()),
        timings: Some(cad.timings.iter().map(|(n, s)| Timing { step: n.clone(), seconds: *s }).collect()),
    })
}

/// The certificate as JSON.
pub fn cad3_document(cad: &Cad3) -> Result<Value, String> {
    serde_json::to_value(cad3_certificate(cad)?).map_err(|e| e.to_string())
}
