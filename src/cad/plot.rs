//! SVG figure of a slice decomposition, drawn from its cells: every open cell is filled with the
//! colour of its certified pose count (0, 4, 8; undecided cells in their own colour and ringed),
//! over the DV curve (the cells' boundaries) and the cusps, with a legend.
//!
//! Why from the cells and not from a grid of solves: the figure then shows exactly what is
//! proven. For each sector (column) of the decomposition the fibre x = const is taken at the
//! sector's separators and at every other pixel column inside it; its sections (exact real roots
//! of the slice polynomial, as in the decomposition) bound the cells of the cylinder, and the
//! k-th gap is filled with the count of the column's k-th cell. A fibre whose number of sections
//! differs from the column's is skipped (it cannot happen inside a sector, by delineability).
//! `tests/cad/slice_figure.rs` parses the SVG and checks every filled polygon against the cell that
//! contains it. Drawn in lengths rho (not squared).

use super::slice::{at_x, roots_inside, SliceCad};
use plotters::prelude::*;
use rug::Rational;
use std::path::Path;

/// Fill colour of a cell with this certified count (None: undecided).
pub fn count_colour(count: Option<usize>) -> RGBColor {
    match count {
        Some(0) => RGBColor(225, 225, 225),
        Some(4) => RGBColor(90, 130, 230),
        Some(8) => RGBColor(225, 70, 60),
        // totals of both modes (`overlay`)
        Some(12) => RGBColor(245, 160, 40),
        Some(16) => RGBColor(120, 20, 30),
        Some(_) => RGBColor(150, 90, 200),
        None => RGBColor(255, 190, 0),
    }
}

fn count_label(count: Option<usize>) -> String {
    match count {
        Some(n) => format!("{n} poses"),
        None => "undecided".to_string(),
    }
}

/// Side of the square figure in pixels.
pub const FIGURE_PX: u32 = 720;
/// Pixels between two fibres inside a sector.
const FIBRE_STEP_PX: f64 = 2.0;

/// Where the plotting area sits in the SVG: pixel corners (left, top, right, bottom) and the
/// ranges of rho_x (left to right) and rho_y (bottom to top) it shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    pub px: [i32; 4],
    pub x: (f64, f64),
    pub y: (f64, f64),
}

impl Frame {
    /// The point (rho_x, rho_y) at pixel (px, py) (affine, as plotters maps it).
    pub fn data_at(&self, px: f64, py: f64) -> (f64, f64) {
        let [l, t, r, b] = self.px.map(f64::from);
        (self.x.0 + (px - l) / (r - l) * (self.x.1 - self.x.0), self.y.0 + (b - py) / (b - t) * (self.y.1 - self.y.0))
    }
    /// Data units per pixel along y.
    pub fn y_per_px(&self) -> f64 {
        (self.y.1 - self.y.0) / f64::from(self.px[3] - self.px[1])
    }
}

/// One fibre of a column: rho_x and the sections' rho_y, bottom to top.
struct Fibre {
    x: f64,
    ys: Vec<f64>,
}

/// The fibre at u_x = `u` (rational, inside the column's sector), or None when its number of
/// sections is not the column's.
fn fibre(cad: &SliceCad, sections: usize, u: &Rational) -> Option<Fibre> {
    let [_, _, yl, yh] = cad.spec.ubox();
    let width = Rational::from(Rational::from(&yh - &yl) >> 24u32);
    let mut roots = roots_inside(&at_x(&cad.poly, u), &yl, &yh);
    if roots.len() != sections {
        return None;
    }
    let ys = roots
        .iter_mut()
        .map(|r| {
            r.refine_to_width(&width);
            r.to_f64().max(0.0).sqrt()
        })
        .collect();
    Some(Fibre { x: u.to_f64().sqrt(), ys })
}

/// The fibre at a boundary of column `c`: at the separator `sep` itself, else moved towards
/// `other` by 2^-24, 2^-12, 2^-6 of the sector's width (a separator is the critical value
/// itself when that is rational, and the box edges are not in the open box).
fn boundary_fibre(cad: &SliceCad, sections: usize, sep: &Rational, other: &Rational) -> Option<Fibre> {
    let w = Rational::from(other - sep);
    std::iter::once(sep.clone())
        .chain([24u32, 12, 6].map(|k| Rational::from(sep + Rational::from(&w >> k))))
        .find_map(|u| fibre(cad, sections, &u))
}

/// The fibres of column `c`, left to right: at both boundaries and at every pixel column
/// (`rho_per_fibre` apart in rho_x) strictly between them.
fn column_fibres(cad: &SliceCad, c: usize, rho_per_fibre: f64) -> Vec<Fibre> {
    let col = &cad.columns[c];
    let n = col.sections.len();
    let (Some(first), Some(last)) = (boundary_fibre(cad, n, &col.sep_lo, &col.sep_hi), boundary_fibre(cad, n, &col.sep_hi, &col.sep_lo)) else {
        return Vec::new();
    };
    let (a, b) = (first.x, last.x);
    let mut out = vec![first];
    let mut k = (a / rho_per_fibre).floor() as i64 + 1;
    while (k as f64) * rho_per_fibre < b {
        if let Some(r) = Rational::from_f64(k as f64 * rho_per_fibre) {
            let u = Rational::from(&r * &r);
            if u > col.sep_lo && u < col.sep_hi {
                out.extend(fibre(cad, n, &u));
            }
        }
        k += 1;
    }
    out.push(last);
    out
}

/// Writes the figure with the slice curve's cusps (certified isolating boxes, `crate::elim`).
pub fn plot_slice(cad: &SliceCad, path: &Path) -> Result<Frame, String> {
    let cusps = certified_cusps(cad);
    let caption = format!(
        "OM{}: slice rho{} = {}, CAD cells by certified pose count, DV curve, cusps",
        cad.spec.om.number(),
        cad.spec.fixed + 1,
        cad.spec.rho
    );
    plot_slice_marked(cad, path, &cusps, &caption)
}

/// The cusps of the slice curve in (rho_x, rho_y): centres of certified isolating boxes.
pub fn certified_cusps(cad: &SliceCad) -> Vec<(f64, f64)> {
    use crate::elim::slice::cusps::{singular_points, sqrt_box, SingularKind};
    let mid = |b: (Rational, Rational)| (b.0.to_f64() + b.1.to_f64()) / 2.0;
    singular_points(&cad.poly, 40)
        .into_iter()
        .filter(|p| p.kind == SingularKind::Cusp)
        .map(|p| (mid(sqrt_box(&p.x, 20)), mid(sqrt_box(&p.y, 20))))
        .collect()
}

/// Writes the figure with the given cusps (rho coordinates) and caption; returns its frame.
pub fn plot_slice_marked(cad: &SliceCad, path: &Path, cusps: &[(f64, f64)], caption: &str) -> Result<Frame, String> {
    let e = |x: &dyn std::fmt::Display| format!("plot {}: {x}", path.display());
    let root = SVGBackend::new(path, (FIGURE_PX, FIGURE_PX)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let frame = draw_slice(&root, cad, cusps, caption, (15, 14, 40, 45), true).map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    Ok(frame)
}

/// The 3D decomposition as a grid of its sample slices (at most `panels`, spread over the rho1
/// sectors): every open 3D cell crosses its sector's sample slice, so each panel shows exactly
/// the 3D cells over that rho1, filled by certified count.
pub fn plot_sector_slices(cad: &super::cad3d::Cad3, path: &Path, panels: usize) -> Result<(), String> {
    let e = |x: &dyn std::fmt::Display| format!("plot {}: {x}", path.display());
    let n = cad.sectors.len();
    // sectors crowd where critical values do (OM1 and OM2 near rho1 = 3): pick the sector
    // nearest to each of `panels` rho1 values evenly spread over the box
    let (lo, hi) = (cad.spec.bbox[0].to_f64(), cad.spec.bbox[1].to_f64());
    let mut picked: Vec<usize> = (0..panels.max(1))
        .filter_map(|i| {
            let t = lo + (i as f64 + 0.5) * (hi - lo) / panels.max(1) as f64;
            (0..n).min_by(|&a, &b| (cad.sectors[a].sample_rho1.to_f64() - t).abs().total_cmp(&(cad.sectors[b].sample_rho1.to_f64() - t).abs()))
        })
        .collect();
    picked.dedup();
    let k = picked.len().max(1);
    let cols = (k as f64).sqrt().ceil() as usize;
    let rows = k.div_ceil(cols);
    let side = 300u32;
    let root = SVGBackend::new(path, (side * cols as u32, side * rows as u32 + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (title, body) = root.split_vertically(40);
    let total: usize = cad.cells.len();
    title
        .titled(
            &format!(
                "OM{}: the 3D decomposition, {k} of its {n} sample slices rho1 = const ({total} open cells; 0 poses grey, 4 blue, 8 red)",
                cad.spec.om.number()
            ),
            ("sans-serif", 16),
        )
        .map_err(|x| e(&x))?;
    for (area, &s) in body.split_evenly((rows, cols)).iter().zip(&picked) {
        let sec = &cad.sectors[s];
        let exact = sec.sample_rho1.to_string();
        let caption = if exact.len() <= 9 { format!("sector {s}: rho1 = {exact}") } else { format!("sector {s}: rho1 ~ {:.6}", sec.sample_rho1.to_f64()) };
        draw_slice(area, &sec.slice, &[], &caption, (12, 6, 22, 30), false).map_err(|x| e(&x))?;
    }
    root.present().map_err(|x| e(&x))
}

/// Draws a slice decomposition on `area`: cells filled by count, the DV curve, cusps;
/// `sizes` = (caption font, margin, x label area, y label area).
fn draw_slice<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    cad: &SliceCad,
    cusps: &[(f64, f64)],
    caption: &str,
    sizes: (u32, u32, u32, u32),
    legend: bool,
) -> Result<Frame, String> {
    let e = |x: &dyn std::fmt::Debug| format!("{x:?}");
    let [i, j] = cad.spec.free();
    let b: Vec<f64> = cad.spec.bbox.iter().map(|r| r.to_f64()).collect();
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", sizes.0))
        .margin(sizes.1)
        .x_label_area_size(sizes.2)
        .y_label_area_size(sizes.3)
        .build_cartesian_2d(b[0]..b[1], b[2]..b[3])
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(format!("rho{}", i + 1))
        .y_desc(format!("rho{}", j + 1))
        .draw()
        .map_err(|x| e(&x))?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let frame = Frame { px: [xr.start, yr.start, xr.end, yr.end], x: (b[0], b[1]), y: (b[2], b[3]) };
    let rho_per_fibre = (b[1] - b[0]) * FIBRE_STEP_PX / f64::from(xr.end - xr.start);
    let mut curves: Vec<Vec<(f64, f64)>> = Vec::new();
    for (c, col) in cad.columns.iter().enumerate() {
        let n = col.sections.len();
        let fibres = column_fibres(cad, c, rho_per_fibre);
        if fibres.len() < 2 {
            continue;
        }
        for (k, &cell) in col.cells.iter().enumerate() {
            let lower = |f: &Fibre| if k == 0 { b[2] } else { f.ys[k - 1] };
            let upper = |f: &Fibre| if k == n { b[3] } else { f.ys[k] };
            let mut outline: Vec<(f64, f64)> = fibres.iter().map(|f| (f.x, lower(f))).collect();
            outline.extend(fibres.iter().rev().map(|f| (f.x, upper(f))));
            let fill = count_colour(cad.cells[cell].count);
            // the outline in the same colour closes the hairline seams between neighbours
            let mut closed = outline.clone();
            closed.push(outline[0]);
            chart.draw_series(std::iter::once(Polygon::new(outline, fill.filled()))).map_err(|x| e(&x))?;
            chart.draw_series(std::iter::once(PathElement::new(closed, fill.stroke_width(1)))).map_err(|x| e(&x))?;
        }
        curves.extend((0..n).map(|k| fibres.iter().map(|f| (f.x, f.ys[k])).collect()));
    }
    let mut counts: Vec<Option<usize>> = cad.cells.iter().map(|c| c.count).collect();
    counts.sort_by_key(|c| c.map_or(usize::MAX, |n| n));
    counts.dedup();
    if !legend {
        counts.clear();
    }
    for count in counts {
        let col = count_colour(count);
        let cells = cad.cells.iter().filter(|c| c.count == count).count();
        let label = if count.is_some() { count_label(count) } else { format!("undecided ({cells} cells, ringed)") };
        chart
            .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())
            .map_err(|x| e(&x))?
            .label(label)
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], col.filled()));
    }
    chart
        .draw_series(curves.into_iter().map(|line| PathElement::new(line, BLACK.stroke_width(if legend { 2 } else { 1 }))))
        .map_err(|x| e(&x))?
        .label("DV slice curve")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], BLACK.stroke_width(2)));
    let undecided: Vec<(f64, f64)> = cad.cells.iter().filter(|c| c.count.is_none()).map(|c| (c.sample[0].to_f64(), c.sample[1].to_f64())).collect();
    chart.draw_series(undecided.into_iter().map(|p| Circle::new(p, 7, BLACK.stroke_width(2)))).map_err(|x| e(&x))?;
    if !cusps.is_empty() {
        chart
            .draw_series(cusps.iter().map(|&p| Cross::new(p, 7, RGBColor(0, 0, 160).stroke_width(3))))
            .map_err(|x| e(&x))?
            .label("cusp (certified box)")
            .legend(|(x, y)| Cross::new((x + 7, y), 5, RGBColor(0, 0, 160).stroke_width(2)));
    }
    if legend {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()
            .map_err(|x| e(&x))?;
    }
    Ok(frame)
}
