//! The paper's Figure "Singularity curves for z = 3": the curve D = 0 (det A = 0) in the plane
//! (q2, q3) with the chart coordinate taken from N (q4 = +sqrt(1 - q2^2 - q3^2) in OM1,
//! q1 = +sqrt(1 - q2^2 - q3^2) in OM2).
//!
//! This is a *plot*, not a certified curve: D is evaluated at the nodes of a grid (the sign at
//! each node is certified for that f64 node by `DkpSystem::det_a_sign_chart`, which carries a
//! rigorous rounding-error bound), and the curve is drawn by marching squares with linear
//! interpolation between nodes of opposite sign. Certified statements about det A live in the
//! solver's boxes, the aspects and the path certificates.

use crate::robot::{DkpSystem, Om};
use plotters::prelude::*;
use std::path::Path;

/// The unknowns at (z, q2, q3) with the chart coordinate from N; `None` outside the unit disk.
pub fn unknowns_at(om: Om, z: f64, q2: f64, q3: f64) -> Option<[f64; 4]> {
    let r = 1.0 - q2 * q2 - q3 * q3;
    if r < 0.0 {
        return None;
    }
    let c = r.sqrt();
    Some(match om {
        Om::One => [z, q2, q3, c],
        Om::Two => [z, c, q2, q3],
    })
}

/// Marching-squares result on the square [-1, 1]^2.
#[derive(Clone, Debug)]
pub struct SingularityCurves {
    pub om: Om,
    pub z: f64,
    pub n: usize,
    /// Segments of D = 0 in (q2, q3).
    pub segments: Vec<[(f64, f64); 2]>,
    /// Grid nodes in the disk with a certified sign of det A: (positive, negative, undecided).
    pub signs: (usize, usize, usize),
    /// Coarse cells coloured by the sign of det A at their centre (q2, q3, sign).
    pub cells: Vec<(f64, f64, i8)>,
}

/// Samples D on an (n+1) x (n+1) grid and extracts the zero contour.
pub fn singularity_curves(sys: &DkpSystem, z: f64, n: usize) -> SingularityCurves {
    let n = n.max(4);
    let h = 2.0 / n as f64;
    let coord = |i: usize| -1.0 + h * i as f64;
    let mut val = vec![f64::NAN; (n + 1) * (n + 1)];
    let mut signs = (0, 0, 0);
    for i in 0..=n {
        for j in 0..=n {
            if let Some(u) = unknowns_at(sys.om, z, coord(i), coord(j)) {
                val[i * (n + 1) + j] = sys.det_a_chart(&u).unwrap_or(f64::NAN);
                match sys.det_a_sign_chart(&u) {
                    Some(1) => signs.0 += 1,
                    Some(_) => signs.1 += 1,
                    None => signs.2 += 1,
                }
            }
        }
    }
    let at = |i: usize, j: usize| val[i * (n + 1) + j];
    let mut segments = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let c = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let v: Vec<f64> = c.iter().map(|&(a, b)| at(a, b)).collect();
            if v.iter().any(|x| !x.is_finite()) {
                continue;
            }
            let mut pts = Vec::new();
            for k in 0..4 {
                let (a, b) = (k, (k + 1) % 4);
                if (v[a] > 0.0) != (v[b] > 0.0) {
                    let t = v[a] / (v[a] - v[b]);
                    let (xa, ya) = (coord(c[a].0), coord(c[a].1));
                    let (xb, yb) = (coord(c[b].0), coord(c[b].1));
                    pts.push((xa + t * (xb - xa), ya + t * (yb - ya)));
                }
            }
            if pts.len() == 2 {
                segments.push([pts[0], pts[1]]);
            } else if pts.len() == 4 {
                segments.push([pts[0], pts[1]]);
                segments.push([pts[2], pts[3]]);
            }
        }
    }
    let m = 60;
    let hc = 2.0 / m as f64;
    let mut cells = Vec::new();
    for i in 0..m {
        for j in 0..m {
            let (x, y) = (-1.0 + hc * (i as f64 + 0.5), -1.0 + hc * (j as f64 + 0.5));
            if let Some(s) = unknowns_at(sys.om, z, x, y).and_then(|u| sys.det_a_sign_chart(&u)) {
                cells.push((x, y, s));
            }
        }
    }
    SingularityCurves { om: sys.om, z, n, segments, signs, cells }
}

/// Writes the figure: sign of det A shaded, D = 0 in black, optional labelled marks (poses).
pub fn plot_singularity_svg(path: &Path, c: &SingularityCurves, marks: &[(String, f64, f64)]) -> Result<(), String> {
    let e = |x: &dyn std::fmt::Display| format!("plot {}: {x}", path.display());
    let root = SVGBackend::new(path, (620, 620)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let chart_name = if c.om == Om::One { "q4" } else { "q1" };
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("OM{}: det A = 0 at z = {} ({chart_name} = +sqrt(1 - q2^2 - q3^2)); plot, not certified", c.om.number(), c.z),
            ("sans-serif", 15),
        )
        .margin(12)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(-1.0f64..1.0f64, -1.0f64..1.0f64)
        .map_err(|x| e(&x))?;
    chart.configure_mesh().x_desc("q2").y_desc("q3").draw().map_err(|x| e(&x))?;
    let hc = 2.0 / 60.0 / 2.0;
    let pos = RGBColor(200, 230, 200);
    let neg = RGBColor(235, 205, 205);
    chart
        .draw_series(c.cells.iter().map(|&(x, y, s)| {
            Rectangle::new([(x - hc, y - hc), (x + hc, y + hc)], if s > 0 { pos.filled() } else { neg.filled() })
        }))
        .map_err(|x| e(&x))?
        .label("det A > 0")
        .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 10, y + 5)], pos.filled()));
    chart
        .draw_series(std::iter::once(Rectangle::new([(2.0, 2.0), (2.0, 2.0)], neg.filled())))
        .map_err(|x| e(&x))?
        .label("det A < 0")
        .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 10, y + 5)], neg.filled()));
    chart
        .draw_series(c.segments.iter().map(|s| PathElement::new(vec![s[0], s[1]], BLACK.stroke_width(2))))
        .map_err(|x| e(&x))?
        .label("det A = 0")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 10, y)], BLACK.stroke_width(2)));
    let circle: Vec<(f64, f64)> = (0..=200).map(|k| {
        let t = k as f64 * std::f64::consts::TAU / 200.0;
        (t.cos(), t.sin())
    }).collect();
    chart.draw_series(LineSeries::new(circle, BLUE)).map_err(|x| e(&x))?;
    for (name, x, y) in marks {
        chart
            .draw_series(std::iter::once(Circle::new((*x, *y), 5, BLUE.filled())))
            .map_err(|x| e(&x))?;
        chart
            .draw_series(std::iter::once(Text::new(name.clone(), (*x + 0.03, *y + 0.03), ("sans-serif", 14))))
            .map_err(|x| e(&x))?;
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    Ok(())
}
