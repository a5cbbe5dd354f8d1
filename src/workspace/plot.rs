//! SVG figures of the workspace side (plotters' SVG backend): det A along a path (the paper's
//! "Variation of det(A) along trajectory") and the path's image in joint space.

use super::path::PathPlan;
use plotters::prelude::*;
use std::path::Path;

fn with_suffix(prefix: &Path, suffix: &str) -> std::path::PathBuf {
    let mut s = prefix.as_os_str().to_owned();
    s.push(suffix);
    s.into()
}

/// Writes PREFIX_det.svg and PREFIX_joints.svg.
pub fn plot_path(plan: &PathPlan, samples: &[(f64, f64, [f64; 3])], prefix: &Path) -> Result<(), String> {
    let e = |x: Box<dyn std::fmt::Display>| format!("plot: {x}");
    let det_file = with_suffix(prefix, "_det.svg");
    {
        let root = SVGBackend::new(&det_file, (900, 500)).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(Box::new(x)))?;
        let smax = plan.segments.len() as f64;
        let (mut lo, mut hi) = samples.iter().fold((0.0f64, 0.0f64), |(l, h), s| (l.min(s.1), h.max(s.1)));
        let pad = 0.05 * (hi - lo).max(1e-9);
        lo -= pad;
        hi += pad;
        let labels: Vec<String> = plan.waypoints.iter().map(|w| w.label.clone()).collect();
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("det A (D at the chart representative) along the path, OM{}", plan.om.number()), ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..smax, lo..hi)
            .map_err(|x| e(Box::new(x)))?;
        chart
            .configure_mesh()
            .x_desc("path parameter (segment index + t); waypoints at integers")
            .y_desc("det A")
            .x_labels(plan.segments.len() + 1)
            .x_label_formatter(&|x| {
                let k = x.round() as usize;
                if (x - x.round()).abs() < 1e-6 && k < labels.len() { labels[k].clone() } else { String::new() }
            })
            .draw()
            .map_err(|x| e(Box::new(x)))?;
        chart.draw_series(LineSeries::new(vec![(0.0, 0.0), (smax, 0.0)], &BLACK)).map_err(|x| e(Box::new(x)))?;
        chart
            .draw_series(LineSeries::new(samples.iter().map(|s| (s.0, s.1)), RED.stroke_width(2)))
            .map_err(|x| e(Box::new(x)))?;
        root.present().map_err(|x| e(Box::new(x)))?;
    }
    let joints_file = with_suffix(prefix, "_joints.svg");
    {
        let root = SVGBackend::new(&joints_file, (1200, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(Box::new(x)))?;
        let panels = root.split_evenly((1, 3));
        let pairs = [(0usize, 1usize), (0, 2), (1, 2)];
        for (area, (i, j)) in panels.iter().zip(pairs) {
            let (xl, xh) = samples.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), s| (l.min(s.2[i]), h.max(s.2[i])));
            let (yl, yh) = samples.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), s| (l.min(s.2[j]), h.max(s.2[j])));
            let px = 0.05 * (xh - xl).max(1e-6);
            let py = 0.05 * (yh - yl).max(1e-6);
            let mut chart = ChartBuilder::on(area)
                .caption(format!("joint space: rho{} vs rho{}", i + 1, j + 1), ("sans-serif", 16))
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(45)
                .build_cartesian_2d((xl - px)..(xh + px), (yl - py)..(yh + py))
                .map_err(|x| e(Box::new(x)))?;
            chart.configure_mesh().x_desc(format!("rho{}", i + 1)).y_desc(format!("rho{}", j + 1)).draw().map_err(|x| e(Box::new(x)))?;
            chart
                .draw_series(LineSeries::new(samples.iter().map(|s| (s.2[i], s.2[j])), BLUE.stroke_width(2)))
                .map_err(|x| e(Box::new(x)))?;
            if let Some(r) = &plan.rho {
                let p = (r[i].to_f64(), r[j].to_f64());
                chart.draw_series(std::iter::once(Circle::new(p, 5, RED.filled()))).map_err(|x| e(Box::new(x)))?;
            }
        }
        root.present().map_err(|x| e(Box::new(x)))?;
    }
    Ok(())
}

/// The workspace slice: grid points coloured by the DKP count of their region (8: red, 4: blue,
/// other: grey), the singularity curve (black) and the characteristic curves (green).
pub fn plot_slice(s: &super::slice::WorkspaceSlice, file: &Path) -> Result<(), String> {
    let e = |x: Box<dyn std::fmt::Display>| format!("plot: {x}");
    let root = SVGBackend::new(file, (720, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(Box::new(x)))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("OM{} slice z = {}: basic regions (red 8 poses, blue 4), D = 0 black, characteristic green", s.om, s.z),
            ("sans-serif", 15),
        )
        .margin(15)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(-1.0..1.0, -1.0..1.0)
        .map_err(|x| e(Box::new(x)))?;
    chart.configure_mesh().x_desc("q2").y_desc("q3").draw().map_err(|x| e(Box::new(x)))?;
    let count_of = |r: usize| s.regions.get(r).and_then(|g| g.dkp_poses);
    let half = 1.0 / s.n as f64;
    chart
        .draw_series(s.points.iter().filter(|p| p.det_a != 2).map(|p| {
            let c = match (p.det_a, count_of(p.region)) {
                (_, Some(8)) if p.det_a > 0 => RGBColor(230, 80, 80),
                (_, Some(8)) => RGBColor(250, 180, 180),
                (_, Some(4)) if p.det_a > 0 => RGBColor(80, 110, 230),
                (_, Some(4)) => RGBColor(180, 195, 250),
                _ => RGBColor(220, 220, 220),
            };
            Rectangle::new([(p.q2 - half, p.q3 - half), (p.q2 + half, p.q3 + half)], c.filled())
        }))
        .map_err(|x| e(Box::new(x)))?;
    chart
        .draw_series(s.characteristic_edges.iter().map(|m| Circle::new((m[0], m[1]), 1, GREEN.filled())))
        .map_err(|x| e(Box::new(x)))?;
    chart
        .draw_series(s.singular_edges.iter().map(|m| Circle::new((m[0], m[1]), 1, BLACK.filled())))
        .map_err(|x| e(Box::new(x)))?;
    let circle: Vec<(f64, f64)> = (0..=360).map(|k| ((k as f64).to_radians().cos(), (k as f64).to_radians().sin())).collect();
    chart.draw_series(LineSeries::new(circle, &BLACK)).map_err(|x| e(Box::new(x)))?;
    root.present().map_err(|x| e(Box::new(x)))?;
    Ok(())
}
