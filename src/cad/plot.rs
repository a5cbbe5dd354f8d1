//! SVG figure of a slice decomposition: open cells filled by pose count (4 red, 8 green,
//! 0 light grey, undecided black), the DV curve as the cell boundaries, singular-point
//! candidates marked (cusp candidates as blue triangles, nodes as circles).
//! Drawn in lengths rho (not squared); cell outlines are sampled from exact fibre roots.

use super::cusps::singular_candidates;
use super::slice::{at_x, roots_inside, SliceCad};
use plotters::prelude::*;
use rug::Rational;
use std::path::Path;

fn colour(count: Option<usize>) -> RGBColor {
    match count {
        Some(4) => RGBColor(230, 60, 50),
        Some(8) => RGBColor(60, 170, 80),
        Some(0) => RGBColor(235, 235, 235),
        Some(_) => RGBColor(60, 60, 200),
        None => RGBColor(0, 0, 0),
    }
}

/// Writes the figure to `path`.
pub fn plot_slice(cad: &SliceCad, path: &Path) -> Result<(), String> {
    let [i, j] = cad.spec.free();
    let b: Vec<f64> = cad.spec.bbox.iter().map(|r| r.to_f64()).collect();
    let [_, _, yl, yh] = cad.spec.ubox();
    let root = SVGBackend::new(path, (800, 800)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let title = format!("OM{}: slice rho{} = {} (4 red, 8 green, 0 grey)", cad.spec.om.number(), cad.spec.fixed + 1, cad.spec.rho);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(40)
        .build_cartesian_2d(b[0]..b[1], b[2]..b[3])
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(format!("rho{}", i + 1))
        .y_desc(format!("rho{}", j + 1))
        .draw()
        .map_err(|e| e.to_string())?;
    const STEPS: usize = 24;
    for (c, col) in cad.columns.iter().enumerate() {
        // x samples strictly inside the sector: between the rational separators
        let xs: Vec<Rational> = (0..=STEPS)
            .map(|k| Rational::from(&col.sep_lo + Rational::from(Rational::from(&col.sep_hi - &col.sep_lo) * Rational::from((k as i64, STEPS as i64)))))
            .collect();
        let mut fibres: Vec<(f64, Vec<f64>)> = Vec::new();
        for (k, x) in xs.iter().enumerate() {
            // the separators are inside the sector except at the box edges (k = 0 or STEPS there)
            let x = if k == 0 && c == 0 || k == STEPS && c + 1 == cad.columns.len() {
                Rational::from(&col.sep_lo + Rational::from(Rational::from(&col.sep_hi - &col.sep_lo) * Rational::from((if k == 0 { 1 } else { 4 * STEPS as i64 - 1 }, 4 * STEPS as i64))))
            } else {
                x.clone()
            };
            let roots = roots_inside(&at_x(&cad.poly, &x), &yl, &yh);
            if roots.len() != col.sections.len() {
                continue;
            }
            fibres.push((x.to_f64().sqrt(), roots.iter().map(|r| r.to_f64().max(0.0).sqrt()).collect()));
        }
        for (k, &cell) in col.cells.iter().enumerate() {
            let lower = |f: &(f64, Vec<f64>)| if k == 0 { b[2] } else { f.1[k - 1] };
            let upper = |f: &(f64, Vec<f64>)| if k == col.sections.len() { b[3] } else { f.1[k] };
            let mut poly: Vec<(f64, f64)> = fibres.iter().map(|f| (f.0, lower(f))).collect();
            poly.extend(fibres.iter().rev().map(|f| (f.0, upper(f))));
            let fill = colour(cad.cells[cell].count);
            chart.draw_series(std::iter::once(Polygon::new(poly, fill.filled()))).map_err(|e| e.to_string())?;
        }
        for k in 0..col.sections.len() {
            let line: Vec<(f64, f64)> = fibres.iter().map(|f| (f.0, f.1[k])).collect();
            chart.draw_series(LineSeries::new(line, BLACK.stroke_width(1))).map_err(|e| e.to_string())?;
        }
    }
    for s in singular_candidates(cad) {
        let p = (((s.x.0.to_f64() + s.x.1.to_f64()) / 2.0).sqrt(), ((s.y.0.to_f64() + s.y.1.to_f64()) / 2.0).sqrt());
        if s.kind == "cusp candidate" {
            chart.draw_series(std::iter::once(TriangleMarker::new(p, 7, BLUE.filled()))).map_err(|e| e.to_string())?;
        } else {
            chart.draw_series(std::iter::once(Circle::new(p, 4, BLACK.filled()))).map_err(|e| e.to_string())?;
        }
    }
    root.present().map_err(|e| e.to_string())
}
