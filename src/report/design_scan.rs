//! `rps3 design-scan`: how the answers change with the design. Only h/g matters up to scale
//! (docs/math.md), so the scan takes g = 1 and a list of ratios h/g; per design and mode it gives
//!
//! - the DV P(u1, u2, u3) with its proof (`cad::dvcache::proven_dv`: computed, and proven in this
//!   run, or the reason it is not), its degrees and factors, and which other scanned (design,
//!   mode) has the same DV up to the scaling u -> k u (an exact identity);
//! - slice decompositions rho1 = r (the `rps3 slice` pipeline: every open cell's count certified
//!   by a DKP certificate at its sample): the largest certified count over those cells, a proven
//!   lower bound on the largest count over the joint box;
//! - the cusps of those DV slices with a real pose above: `certified` when a Krawczyk test proves
//!   a real triple point isolating the cusp (`elim::slice::cusp_cert`), `float` when only an f64 search
//!   found one. A cusp of the DV is the necessary condition for a non-singular change of
//!   assembly mode (the paper's section 6).
//!
//! What is proven and what is not is written into the JSON (`claims`).

use crate::cad::dvcache::{proven_dv, slice_poly, ProvenDv};
use crate::cad::slice::{decompose, SliceSpec};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rayon::prelude::*;
use rug::Rational;
use serde::Serialize;
use std::collections::BTreeMap;

/// What a scan covers.
#[derive(Clone, Debug)]
pub struct ScanSpec {
    /// The ratios h/g (g = 1).
    pub ratios: Vec<Rational>,
    /// The slices: rho1 = t (1 + h/g) / 2 for each t (t = 2, 3, 4 by default: rho1 = 2, 3, 4 for
    /// the paper's robot), so the slices scale with the robot's size.
    pub slice_factors: Vec<Rational>,
}

impl Default for ScanSpec {
    fn default() -> Self {
        let q = |n: i64, d: i64| Rational::from((n, d));
        ScanSpec { ratios: vec![q(1, 4), q(1, 2), q(3, 4), q(1, 1), q(3, 2), q(2, 1), q(3, 1)], slice_factors: vec![q(2, 1), q(3, 1), q(4, 1)] }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct DvSummary {
    pub proven: bool,
    /// Why there is no proven DV (then nothing else is claimed for the mode).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    pub total_degree: u32,
    /// Degrees in u1, u2, u3.
    pub degrees: [u32; 3],
    pub terms: usize,
    /// Total degree of each irreducible factor over Q.
    pub factor_degrees: Vec<u32>,
    /// For a design with fractions: the integer design the proof is about.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub proven_through: Option<[String; 2]>,
    /// Other scanned (h/g, mode) whose DV is this one at u -> k u: "h/g = 1/2, OM1, k = 4".
    pub same_as: Vec<String>,
}

#[derive(Clone, Debug, Serialize)]
pub struct SliceSummary {
    pub rho1: String,
    pub cells: usize,
    pub undecided: usize,
    /// Regions of the slice by certified count.
    pub regions_by_count: BTreeMap<usize, usize>,
    pub max_poses: Option<usize>,
    pub cusps_certified: usize,
    pub cusps_float: usize,
    /// Cusp candidates of the curve with no real pose found (not proven absent).
    pub cusps_without_pose: usize,
}

#[derive(Clone, Debug, Serialize)]
pub struct ModeRow {
    pub om: u8,
    pub dv: DvSummary,
    pub slices: Vec<SliceSummary>,
    /// Largest certified count over the slices' open cells (a lower bound for the box).
    pub max_poses: Option<usize>,
    pub cusps_certified: usize,
    pub cusps_float: usize,
}

#[derive(Clone, Debug, Serialize)]
pub struct DesignRow {
    pub g: String,
    pub h: String,
    pub ratio: String,
    pub modes: Vec<ModeRow>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Scan {
    pub schema: &'static str,
    pub claims: BTreeMap<&'static str, &'static str>,
    pub slices: String,
    pub designs: Vec<DesignRow>,
    pub seconds: f64,
}

/// `Some(k)` when q(u) = c p(k u) for a nonzero rational c and k > 0: the DVs of two designs
/// that differ by the scaling law, or a coincidence the scan reports. Exact.
pub fn same_up_to_scaling(p: &MPoly, q: &MPoly) -> Option<Rational> {
    if p.num_terms() != q.num_terms() || p.degree() != q.degree() {
        return None;
    }
    // k from two terms whose total degrees differ by one: q_a / p_a = c k^da, q_b / p_b = c k^db
    let deg = |e: &[u32]| e.iter().sum::<u32>();
    let terms: Vec<(Vec<u32>, Rational)> = p.terms().map(|(e, c)| (e.to_vec(), c.clone())).collect();
    let coeff_q = |e: &[u32]| q.terms().find(|(f, _)| *f == e).map(|(_, c)| c.clone());
    let (a, b) = terms.iter().find_map(|a| terms.iter().find(|b| deg(&b.0) + 1 == deg(&a.0)).map(|b| (a, b)))?;
    let (qa, qb) = (coeff_q(&a.0)?, coeff_q(&b.0)?);
    let k = Rational::from(&qa * &b.1) / Rational::from(&a.1 * &qb);
    if k <= 0 {
        return None;
    }
    let n = p.nvars();
    let images: Vec<MPoly> = (0..n).map(|i| MPoly::var(n, i).scale(&k)).collect();
    let pk = p.compose(&images).primitive_part();
    let qp = q.primitive_part();
    (pk == qp || pk == -qp).then_some(k)
}

fn dv_summary(proven: &Result<std::sync::Arc<ProvenDv>, String>, design: &Design) -> DvSummary {
    match proven {
        Err(e) => DvSummary { proven: false, reason: Some(e.clone()), total_degree: 0, degrees: [0; 3], terms: 0, factor_degrees: Vec::new(), proven_through: None, same_as: Vec::new() },
        Ok(p) => {
            let poly = &p.dv.poly;
            DvSummary {
                proven: true,
                reason: None,
                total_degree: poly.degree().unwrap_or(0),
                degrees: std::array::from_fn(|i| poly.degree_in(i).unwrap_or(0)),
                terms: poly.num_terms(),
                factor_degrees: p.dv.factors.iter().map(|f| f.degree().unwrap_or(0)).collect(),
                proven_through: (p.certificate_design != *design).then(|| [p.certificate_design.g.to_string(), p.certificate_design.h.to_string()]),
                same_as: Vec::new(),
            }
        }
    }
}

fn slice_summary(design: &Design, om: Om, dv: &crate::cad::dvcache::DvPoly, rho1: &Rational, hi: &Rational) -> Result<SliceSummary, String> {
    let spec = SliceSpec { om, design: design.clone(), fixed: 0, rho: rho1.clone(), bbox: [Rational::from((1, 100)), hi.clone(), Rational::from((1, 100)), hi.clone()] };
    let mut cad = decompose(&spec, &slice_poly(dv, 0, rho1))?;
    cad.count(&dkp_system(design, om), &crate::solve::SolveOptions::default(), 3);
    let mut regions_by_count = BTreeMap::new();
    for r in &cad.regions {
        *regions_by_count.entry(r.count).or_insert(0usize) += 1;
    }
    let (with_pose, all) = crate::elim::slice::cusps::slice_cusps_of(design, om, &dv.poly, rho1, 40);
    let certified = with_pose.iter().filter(|c| c.certified.as_ref().is_some_and(|k| k.inside_cusp_box)).count();
    let cusp_candidates = all.iter().filter(|p| p.kind == crate::elim::slice::cusps::SingularKind::Cusp).count();
    Ok(SliceSummary {
        rho1: rho1.to_string(),
        cells: cad.cells.len(),
        undecided: cad.undecided().len(),
        regions_by_count,
        max_poses: cad.cells.iter().filter_map(|c| c.count).max(),
        cusps_certified: certified,
        cusps_float: with_pose.len() - certified,
        cusps_without_pose: cusp_candidates - with_pose.len(),
    })
}

fn mode_row(design: &Design, om: Om, spec: &ScanSpec) -> (ModeRow, Option<MPoly>) {
    let proven = proven_dv(design, om);
    let dv = dv_summary(&proven, design);
    let mut slices = Vec::new();
    if let Ok(p) = &proven {
        let size = Rational::from(&design.g + &design.h) / Rational::from(2 * &design.g);
        let hi = Rational::from(&size * 6);
        for t in &spec.slice_factors {
            let rho1 = Rational::from(t * &size) * &design.g;
            if let Ok(s) = slice_summary(design, om, &p.dv, &rho1, &Rational::from(&hi * &design.g)) {
                slices.push(s);
            }
        }
    }
    let max_poses = slices.iter().filter_map(|s| s.max_poses).max();
    let cusps_certified = slices.iter().map(|s| s.cusps_certified).sum();
    let cusps_float = slices.iter().map(|s| s.cusps_float).sum();
    let poly = proven.ok().map(|p| p.dv.poly.clone());
    (ModeRow { om: om.number(), dv, slices, max_poses, cusps_certified, cusps_float }, poly)
}

/// Runs the scan (designs in parallel).
pub fn design_scan(spec: &ScanSpec) -> Result<Scan, String> {
    let t0 = std::time::Instant::now();
    let designs: Vec<Design> = spec.ratios.iter().map(|r| Design::new(Rational::from(1), r.clone())).collect::<Result<_, _>>()?;
    let rows: Vec<(Design, Vec<(ModeRow, Option<MPoly>)>)> =
        designs.par_iter().map(|d| (d.clone(), Om::ALL.iter().map(|&om| mode_row(d, om, spec)).collect())).collect();
    // exact DV identities between the scanned (design, mode) pairs
    let label = |d: &Design, om: u8| format!("h/g = {}, OM{om}", d.ratio());
    let polys: Vec<(String, &MPoly)> =
        rows.iter().flat_map(|(d, ms)| ms.iter().filter_map(move |(m, p)| p.as_ref().map(|p| (label(d, m.om), p)))).collect();
    let mut out = Vec::new();
    for (d, ms) in &rows {
        let mut modes = Vec::new();
        for (m, p) in ms {
            let mut m = m.clone();
            if let Some(p) = p {
                let me = label(d, m.om);
                m.dv.same_as = polys.iter().filter(|(l, _)| *l != me).filter_map(|(l, q)| same_up_to_scaling(p, q).map(|k| format!("{l} at u -> {k} u"))).collect();
            }
            modes.push(m);
        }
        out.push(DesignRow { g: d.g.to_string(), h: d.h.to_string(), ratio: d.ratio().to_string(), modes });
    }
    let mut claims = BTreeMap::new();
    claims.insert("dv", "proven: the DV polynomial and its factors, with the proof of rps3 dv (membership in (N, D), irreducibility, minimality) run in this scan; not proven: nothing is claimed for a mode whose DV was not computed");
    claims.insert("same_as", "exact identity of the primitive DV polynomials after u -> k u");
    claims.insert("max_poses", "the largest certified DKP count over the open cells of the slices rho1 = t (1 + h/g) g / 2 in the box [1/100, 3 (1 + h/g) g]^2 (each cell's count certified at its sample; the cell structure exact): a proven lower bound on the largest count over the joint box, not its maximum");
    claims.insert("cusps_certified", "cusps of the DV slices with a real triple point proven by a Krawczyk test whose u2/u3 enclosure isolates the cusp (elim::slice::cusp_cert); a cusp is the necessary condition for a non-singular assembly-mode change");
    claims.insert("cusps_float", "cusps with a real pose found by an f64 search only (evidence, not proof); cusps_without_pose: none found (not proven absent)");
    Ok(Scan {
        schema: "rps3/design-scan/1",
        claims,
        slices: format!("rho1 = t (1 + h/g) g / 2, t in {{{}}}", spec.slice_factors.iter().map(|t| t.to_string()).collect::<Vec<_>>().join(", ")),
        designs: out,
        seconds: t0.elapsed().as_secs_f64(),
    })
}

/// The scan as a text table, one line per design and mode.
pub fn scan_table(scan: &Scan) -> String {
    let mut s = format!("design scan (g = 1), slices {}:\n", scan.slices);
    s += "  h/g   OM  DV (degree; factor degrees)          max poses  cusps (certified + float)  same DV as\n";
    for d in &scan.designs {
        for m in &d.modes {
            let dv = if m.dv.proven {
                format!("{}; {:?}{}", m.dv.total_degree, m.dv.factor_degrees, m.dv.proven_through.as_ref().map(|p| format!(" via ({}, {})", p[0], p[1])).unwrap_or_default())
            } else {
                "not computed (nothing claimed)".to_string()
            };
            let max = m.max_poses.map_or("-".to_string(), |n| format!(">= {n}"));
            let same = if m.dv.same_as.is_empty() { "-".to_string() } else { m.dv.same_as.join("; ") };
            s += &format!("  {:<5} {:<3} {:<36} {:<10} {:<26} {}\n", d.ratio, m.om, dv, max, format!("{} + {}", m.cusps_certified, m.cusps_float), same);
        }
    }
    s
}

/// The scan's figure, two panels against h/g: per mode the largest certified count on the
/// scan's slices (filled where a certified cusp was found, a cross where the DV is not computed),
/// and the number of certified cusps on those slices.
pub fn plot_scan(scan: &Scan, path: &std::path::Path) -> Result<(), String> {
    use plotters::prelude::*;
    let e = |x: &dyn std::fmt::Display| format!("plot {}: {x}", path.display());
    let root = SVGBackend::new(path, (760, 640)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (top, bottom) = root.split_vertically(320);
    let n = scan.designs.len();
    let labels: Vec<String> = scan.designs.iter().map(|d| d.ratio.clone()).collect();
    let ymax_cusps = scan.designs.iter().flat_map(|d| &d.modes).map(|m| m.cusps_certified).max().unwrap_or(1).max(1) as f64 + 1.0;
    let panels: [(&DrawingArea<SVGBackend, plotters::coord::Shift>, &str, &str, f64, fn(&ModeRow) -> f64); 2] = [
        (&top, "Largest certified DKP count on the scan's slices (g = 1)", "poses (lower bound)", 9.0, |m| m.max_poses.unwrap_or(0) as f64),
        (&bottom, "Cusps of the DV slices with a certified real pose", "certified cusps", ymax_cusps, |m| m.cusps_certified as f64),
    ];
    for (area, caption, ydesc, ymax, value) in panels {
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(45)
            .build_cartesian_2d(-0.5f64..(n as f64 - 0.5), -0.5f64..ymax)
            .map_err(|x| e(&x))?;
        chart
            .configure_mesh()
            .x_desc("h/g")
            .y_desc(ydesc)
            .x_labels(n)
            .x_label_formatter(&|x| labels.get(x.round() as usize).cloned().filter(|_| (x - x.round()).abs() < 0.01).unwrap_or_default())
            .draw()
            .map_err(|x| e(&x))?;
        for (k, color, dx) in [(0usize, BLUE, -0.08), (1, RED, 0.08)] {
            let pts: Vec<(f64, f64, bool, bool)> = scan
                .designs
                .iter()
                .enumerate()
                .filter_map(|(i, d)| d.modes.get(k).map(|m| (i as f64 + dx, value(m), m.cusps_certified > 0, m.dv.proven)))
                .collect();
            chart
                .draw_series(pts.iter().filter(|p| p.3).map(|&(x, y, cusp, _)| Circle::new((x, y), 6, if cusp { color.filled() } else { color.stroke_width(2) })))
                .map_err(|x| e(&x))?
                .label(format!("OM{} (a cross: DV not computed)", k + 1))
                .legend(move |(x, y)| Circle::new((x, y), 5, color.filled()));
            chart.draw_series(pts.iter().filter(|p| !p.3).map(|&(x, y, _, _)| Cross::new((x, y), 6, color.stroke_width(2)))).map_err(|x| e(&x))?;
        }
        chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).position(SeriesLabelPosition::LowerRight).draw().map_err(|x| e(&x))?;
    }
    root.present().map_err(|x| e(&x))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::parse_poly;

    #[test]
    fn scaling_identity_is_found_and_refused_when_false() {
        let p = parse_poly("u1^2 + 3*u1*u2 - 5*u3 + 7", &["u1", "u2", "u3"]).unwrap();
        let images: Vec<MPoly> = (0..3).map(|i| MPoly::var(3, i).scale(&Rational::from(4))).collect();
        let q = p.compose(&images).scale(&Rational::from(-2));
        assert_eq!(same_up_to_scaling(&p, &q), Some(Rational::from(4)));
        let r = parse_poly("u1^2 + 3*u1*u2 - 5*u3 + 8", &["u1", "u2", "u3"]).unwrap();
        assert_eq!(same_up_to_scaling(&p, &r), None);
    }
}
