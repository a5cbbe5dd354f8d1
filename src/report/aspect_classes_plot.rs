//! The proven aspects drawn (issue 17 item 5): slices z = const of the paper's chart, each point
//! coloured by the class of a *checked* chart certificate (`rps3/aspects/2`) that holds it. When
//! the certificate's upper bound meets the walls' lower bound (OM1: 10, OM2: 4), every class is
//! exactly one aspect, so each colour is one aspect. Points in leaves that carry no piece (C, A,
//! B leaves, which prove the absence of critical points, not a class) stay grey; so do the few
//! whose sign is not certified. Classes are named by the witnesses they hold (P1, P4, the strips
//! of the aspect wall certificate, P5, P8, and their mirror images).

use crate::robot::{Design, Om};
use crate::verify::aspects::{cube_class_of, cube_root, verify_cube_report, CubePolys, CubeReport, Tree, CUBE_TREES};
use serde_json::Value;
use std::path::Path;

/// The checked chart certificate, ready to locate points in.
pub struct ClassLocator {
    pub om: Om,
    cp: CubePolys,
    trees: Vec<Tree>,
    pub report: CubeReport,
}

impl ClassLocator {
    /// Verifies `cert` (an `rps3/aspects/2` certificate of `om`, unit design) and keeps its trees.
    pub fn new(cert: &Value, om: Om) -> Result<ClassLocator, String> {
        let (_, report) = verify_cube_report(cert).map_err(|e| format!("the chart certificate does not verify: {e}"))?;
        let cp = CubePolys::new(&Design::unit(), om)?;
        let trees = (0..CUBE_TREES)
            .map(|t| {
                let (l, h) = cube_root(t);
                Tree::parse_cube(cert["trees"][t].as_str().unwrap_or(""), l, h).map_err(|e| format!("tree {t}: {e}"))
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(ClassLocator { om, cp, trees, report })
    }
    /// The class (index, det A sign) of the chart pose at z over (q2, q3), None when the point is
    /// outside the open disk or in a leaf without pieces.
    pub fn class_at(&self, z: f64, q2: f64, q3: f64) -> Option<(usize, i8)> {
        let r2 = q2 * q2 + q3 * q3;
        if r2 >= 1.0 {
            return None;
        }
        cube_class_of(&self.cp, &self.trees, &self.report, z, [q2, q3, (1.0 - r2).sqrt()])
    }
}

/// A named point to mark and to name its class by: (name, z, q2, q3).
pub type Marker = (String, f64, f64, f64);

/// Class names from the markers they hold ("" for a class no marker is in).
pub fn class_names(loc: &ClassLocator, markers: &[Marker]) -> Vec<String> {
    let mut names = vec![String::new(); loc.report.classes.len()];
    for (name, z, q2, q3) in markers {
        if let Some((c, _)) = loc.class_at(*z, *q2, *q3) {
            if names[c].is_empty() {
                names[c] = name.clone();
            }
        }
    }
    names
}

/// The markers of a mode (unit design): its Table 1 poses (recomputed) and, for OM1, the strip
/// witnesses of the aspect wall certificate, each with its mirror image.
pub fn named_markers(om: Om) -> Vec<Marker> {
    let design = Design::unit();
    let mirror = |p: [f64; 3]| if om == Om::One { [-p[0], -p[1], p[2]] } else { [-p[0], p[1], -p[2]] };
    let mut markers: Vec<Marker> = Vec::new();
    for p in crate::workspace::named::TABLE1.iter().filter(|p| p.om == om) {
        if let Ok(np) = crate::workspace::named::resolve(&design, om, p.name) {
            let x = np.proj();
            markers.push((p.name.to_string(), x[0], x[1], x[2]));
            let m = mirror(x);
            markers.push((format!("mirror of {}", p.name), m[0], m[1], m[2]));
        }
    }
    if om == Om::One {
        if let Ok(c) = crate::workspace::aspect_walls::om1_aspect_walls_certificate() {
            let num = |x: &serde_json::Value| x.as_str().and_then(|t| t.parse::<rug::Rational>().ok()).map_or(f64::NAN, |r| r.to_f64());
            for (k, p) in c["witnesses"]["sectors"].as_array().into_iter().flatten().enumerate() {
                let x = [num(&p[0]), num(&p[1]), num(&p[2])];
                markers.push((format!("strip at {} degrees", 120 * k), x[0], x[1], x[2]));
                let m = mirror(x);
                markers.push((format!("mirror of the strip at {} degrees", 120 * k), m[0], m[1], m[2]));
            }
        }
    }
    markers
}

const POSITIVE: [(u8, u8, u8); 5] = [(40, 160, 60), (30, 110, 200), (0, 170, 170), (130, 200, 70), (110, 70, 200)];
const NEGATIVE: [(u8, u8, u8); 5] = [(220, 60, 60), (240, 150, 30), (200, 60, 160), (160, 90, 40), (225, 195, 40)];

/// A colour per class: greens and blues for det A > 0, reds and oranges for det A < 0.
fn palette(report: &CubeReport) -> Vec<(u8, u8, u8)> {
    let (mut p, mut n) = (0usize, 0usize);
    report
        .classes
        .iter()
        .map(|c| {
            if c.sign > 0 {
                p += 1;
                POSITIVE[(p - 1) % POSITIVE.len()]
            } else {
                n += 1;
                NEGATIVE[(n - 1) % NEGATIVE.len()]
            }
        })
        .collect()
}

/// Writes the figure: one panel per z in `zs`, `n` x `n` pixels of the disk each, markers drawn
/// on the panel nearest their z (within 0.5), a legend of the classes with their names.
pub fn plot_class_slices_svg(file: &Path, loc: &ClassLocator, zs: &[f64], n: usize, markers: &[Marker]) -> Result<(), String> {
    use plotters::prelude::*;
    let e = |x: &dyn std::fmt::Display| format!("plot {}: {x}", file.display());
    if zs.is_empty() || n < 8 {
        return Err(format!("plot {}: need at least one slice and 8 pixels", file.display()));
    }
    let colours = palette(&loc.report);
    let names = class_names(loc, markers);
    let cols = zs.len().min(4);
    let rows = zs.len().div_ceil(cols);
    let legend_rows = loc.report.classes.len().div_ceil(2);
    let top = 34 + 16 * legend_rows as u32;
    let root = SVGBackend::new(file, (260 * cols as u32, top + 260 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (head, body) = root.split_vertically(top);
    head.draw(&Text::new(
        format!("{}: the {} proven aspects in the chart, slices z = const (one colour per aspect; grey: leaf without class)", loc.om, loc.report.classes.len()),
        (10, 10),
        ("sans-serif", 15),
    ))
    .map_err(|x| e(&x))?;
    for (k, c) in loc.report.classes.iter().enumerate() {
        let (x, y) = (10 + 420 * (k % 2) as i32, 32 + 16 * (k / 2) as i32);
        let (r, g, b) = colours[k];
        head.draw(&Rectangle::new([(x, y), (x + 12, y + 12)], RGBColor(r, g, b).filled())).map_err(|x| e(&x))?;
        let label = format!("class {k}: det A {} 0, {} pieces{}", if c.sign > 0 { ">" } else { "<" }, c.pieces, if names[k].is_empty() { String::new() } else { format!(", holds {}", names[k]) });
        head.draw(&Text::new(label, (x + 18, y), ("sans-serif", 12))).map_err(|x| e(&x))?;
    }
    let panels = body.split_evenly((rows, cols));
    let h = 2.0 / n as f64;
    for (p, area) in panels.iter().enumerate().take(zs.len()) {
        let z = zs[p];
        let mut chart = ChartBuilder::on(area)
            .caption(format!("z = {z}"), ("sans-serif", 12))
            .margin(6)
            .x_label_area_size(26)
            .y_label_area_size(38)
            .build_cartesian_2d(-1.0f64..1.0f64, -1.0f64..1.0f64)
            .map_err(|x| e(&x))?;
        chart.configure_mesh().disable_mesh().x_labels(3).y_labels(3).x_desc("q2").y_desc("q3").draw().map_err(|x| e(&x))?;
        let mut rects = Vec::new();
        for j in 0..n {
            let q2 = -1.0 + h * (j as f64 + 0.5);
            let shade = |k: usize| -> Option<(u8, u8, u8)> {
                let q3 = -1.0 + h * (k as f64 + 0.5);
                if q2 * q2 + q3 * q3 >= 1.0 {
                    return None;
                }
                Some(loc.class_at(z, q2, q3).map_or((190, 190, 190), |(c, _)| colours[c]))
            };
            let mut k = 0;
            while k < n {
                let s = shade(k);
                let mut k1 = k + 1;
                while k1 < n && shade(k1) == s {
                    k1 += 1;
                }
                if let Some((r, g, b)) = s {
                    let (x0, x1) = (-1.0 + h * j as f64, -1.0 + h * (j + 1) as f64);
                    let (y0, y1) = (-1.0 + h * k as f64, -1.0 + h * k1 as f64);
                    rects.push(Rectangle::new([(x0, y0), (x1, y1)], RGBColor(r, g, b).filled()));
                }
                k = k1;
            }
        }
        chart.draw_series(rects).map_err(|x| e(&x))?;
        let nearest = |mz: f64| zs.iter().enumerate().min_by(|a, b| (a.1 - mz).abs().total_cmp(&(b.1 - mz).abs())).map(|(i, _)| i);
        for (name, mz, q2, q3) in markers.iter().filter(|m| !m.0.starts_with("mirror") && !m.0.starts_with("strip")) {
            if nearest(*mz) == Some(p) && (mz - z).abs() <= 0.5 {
                chart.draw_series([Circle::new((*q2, *q3), 4, BLACK.filled())]).map_err(|x| e(&x))?;
                chart.draw_series([Text::new(name.clone(), (*q2 + 0.05, *q3 + 0.05), ("sans-serif", 12))]).map_err(|x| e(&x))?;
            }
        }
    }
    root.present().map_err(|x| e(&x))?;
    Ok(())
}
