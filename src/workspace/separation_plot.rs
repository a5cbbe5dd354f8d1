//! The figure of the OM2 separation (P8 | P5): half-plane slices of the pose space at a fixed
//! angle phi of zeta = q2 + i q3 = r e^(i phi) (chart q1 = +sqrt(1 - r^2)), coloured by the sign
//! of det A, with the graph wall z = r (delta - q1 + (w + 1) sigma(t)) of the certificate
//! (w = sin 3 phi, t = r / (1 + q1)) and the poses P5, P8 on their own slices. Plain f64
//! sampling: the figure illustrates the certificate, `verify::path` proves it.

use super::named::resolve;
use crate::robot::{dkp_system, Design, Om};
use plotters::prelude::*;
use rug::Rational;
use serde_json::Value;
use std::path::Path;

/// D of OM2 as f64 terms over (z, q1, q2, q3).
struct DetTerms(Vec<([u32; 4], f64)>);

impl DetTerms {
    fn om2() -> DetTerms {
        let sys = dkp_system(&Design::unit(), Om::Two);
        DetTerms(sys.jac_det.terms().map(|(e, c)| ([e[0], e[1], e[2], e[3]], c.to_f64())).collect())
    }
    fn at(&self, x: [f64; 4]) -> f64 {
        self.0.iter().map(|(e, c)| c * (0..4).map(|i| x[i].powi(e[i] as i32)).product::<f64>()).sum()
    }
}

/// The wall's height over the disk, from the certificate's `wall` object (knots as rationals).
struct GraphWall {
    delta: f64,
    knots: Vec<(f64, f64)>,
}

impl GraphWall {
    fn from_json(w: &Value) -> Result<GraphWall, String> {
        let q = |v: &Value| -> Result<f64, String> {
            v.as_str().and_then(|s| s.parse::<Rational>().ok()).map(|r| r.to_f64()).ok_or_else(|| format!("bad rational {v}"))
        };
        let delta = q(&w["delta"])?;
        let knots = w["knots"].as_array().ok_or("no knots")?.iter().map(|k| Ok((q(&k[0])?, q(&k[1])?))).collect::<Result<Vec<_>, String>>()?;
        if knots.len() < 2 {
            return Err("fewer than two knots".into());
        }
        Ok(GraphWall { delta, knots })
    }
    fn sigma(&self, t: f64) -> f64 {
        let k = &self.knots;
        let i = k.windows(2).position(|p| t <= p[1].0).unwrap_or(k.len() - 2);
        let (a, b) = (k[i], k[i + 1]);
        a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)
    }
    fn height(&self, r: f64, phi: f64) -> f64 {
        let q1 = (1.0 - r * r).max(0.0).sqrt();
        let t = r / (1.0 + q1);
        r * (self.delta - q1 + ((3.0 * phi).sin() + 1.0) * self.sigma(t))
    }
}

/// Writes the figure (four slices: the fold plane q2 = 0 with a singular half-circle, the slices
/// of P8 and P5 (P8 lies on the fold plane), and w = 0 or w = +1) to `file`.
pub fn plot_om2_wall(wall: &Value, file: &Path) -> Result<(), String> {
    let e = |x: Box<dyn std::fmt::Display>| format!("plot: {x}");
    let d = DetTerms::om2();
    let g = GraphWall::from_json(wall)?;
    let design = Design::unit();
    let mut poses = Vec::new();
    for name in ["P5", "P8"] {
        let p = resolve(&design, Om::Two, name)?;
        let [z, _, q2, q3] = p.unknowns;
        poses.push((name, z, q2.hypot(q3), q3.atan2(q2)));
    }
    let mut panels: Vec<(String, f64)> = vec![("fold plane q2 = 0 (w = -1): a singular half-circle".into(), std::f64::consts::FRAC_PI_2)];
    for &(name, _, _, phi) in &poses {
        match panels.iter_mut().find(|p| (p.1 - phi).abs() < 1e-12) {
            Some(p) => p.0 = format!("{}, slice of {name}", p.0),
            None => panels.push((format!("slice of {name} (phi = {:.3}, w = {:.3})", phi, (3.0 * phi).sin()), phi)),
        }
    }
    for (title, phi) in [("w = 0 (phi = 0)", 0.0), ("w = +1 (phi = pi/6)", std::f64::consts::FRAC_PI_6)] {
        if panels.len() < 4 {
            panels.push((title.into(), phi));
        }
    }
    let root = SVGBackend::new(file, (1200, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(Box::new(x)))?;
    let (zlo, zhi) = (-4.0, 4.0);
    for (area, (title, phi)) in root.split_evenly((2, 2)).iter().zip(&panels) {
        let mut chart = ChartBuilder::on(area)
            .caption(title.as_str(), ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..1.0f64, zlo..zhi)
            .map_err(|x| e(Box::new(x)))?;
        chart.configure_mesh().x_desc("r = |q2 + i q3|").y_desc("z").draw().map_err(|x| e(Box::new(x)))?;
        // one rectangle per run of equal sign in each column (keeps the SVG small)
        let (nr, nz) = (240usize, 400usize);
        let (dr, dz) = (1.0 / nr as f64, (zhi - zlo) / nz as f64);
        let mut cells = Vec::new();
        for i in 0..nr {
            let r = (i as f64 + 0.5) * dr;
            let sign_at = |j: usize| d.at([zlo + (j as f64 + 0.5) * dz, (1.0 - r * r).sqrt(), r * phi.cos(), r * phi.sin()]) > 0.0;
            let mut start = 0;
            for j in 1..=nz {
                if j == nz || sign_at(j) != sign_at(start) {
                    let colour = if sign_at(start) { RGBColor(190, 215, 245) } else { RGBColor(245, 200, 190) };
                    cells.push(Rectangle::new([(i as f64 * dr, zlo + start as f64 * dz), ((i + 1) as f64 * dr, zlo + j as f64 * dz)], colour.filled()));
                    start = j;
                }
            }
        }
        chart.draw_series(cells).map_err(|x| e(Box::new(x)))?;
        let wall_line = (0..=400).map(|k| {
            let r = 0.999 * k as f64 / 400.0;
            (r, g.height(r, *phi))
        });
        chart.draw_series(LineSeries::new(wall_line, BLACK.stroke_width(2))).map_err(|x| e(Box::new(x)))?.label("wall (det A <= 0 on it)").legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
        if (phi - std::f64::consts::FRAC_PI_2).abs() < 1e-12 {
            let circle = (0..=200).map(|k| {
                let r = k as f64 / 200.0;
                (r, -r * (1.0 - r * r).sqrt())
            });
            chart.draw_series(LineSeries::new(circle, RED.stroke_width(1))).map_err(|x| e(Box::new(x)))?.label("singular half-circle z = -r q1").legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        }
        for &(name, z, r, p) in &poses {
            if (p - phi).abs() < 1e-12 {
                chart.draw_series(std::iter::once(Circle::new((r, z), 5, BLACK.filled()))).map_err(|x| e(Box::new(x)))?;
                chart.draw_series(std::iter::once(Text::new(name.to_string(), (r + 0.02, z + 0.1), ("sans-serif", 15)))).map_err(|x| e(Box::new(x)))?;
            }
        }
        chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).position(SeriesLabelPosition::UpperMiddle).draw().map_err(|x| e(Box::new(x)))?;
    }
    root.present().map_err(|x| e(Box::new(x)))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The f64 wall of the figure is the certificate's: it passes through the singular
    /// half-circle on the fold plane (z = -r q1 at w = -1) and separates P8 (below) from P5.
    #[test]
    fn figure_wall_matches_the_certificate_geometry() {
        let g = GraphWall::from_json(&crate::workspace::separation::om2_wall_json()).unwrap();
        for k in 1..10 {
            let r = k as f64 / 10.0;
            let h = g.height(r, std::f64::consts::FRAC_PI_2);
            assert!((h + r * (1.0 - r * r).sqrt()).abs() < 1e-12, "r = {r}: {h}");
        }
        let design = Design::unit();
        for (name, below) in [("P8", true), ("P5", false)] {
            let p = resolve(&design, Om::Two, name).unwrap();
            let [z, _, q2, q3] = p.unknowns;
            assert_eq!(z < g.height(q2.hypot(q3), q3.atan2(q2)), below, "{name}");
        }
    }
}
