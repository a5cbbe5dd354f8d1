//! The paper's last figure: the images in joint space of the certified non-singular trajectories,
//! with the cusp curves they encircle (a 3D view and the (rho2, rho3) projection).
//!
//! The cusp curves are sampled by `crate::elim::slice::cusps::cusp_curve_polylines` (cusps of the DV
//! slices rho1 = r, exact H = 0 test, chained by nearest neighbour; the real pose above is not
//! checked there). A trajectory P1 -> P2 -> P3 -> P1 meets the same joint position at every named
//! pose (they are the solutions of one DKP), so its image splits into closed *loops*, one per leg.
//! Whether a loop goes around a cusp curve is measured by [`linking_count`]: the signed number
//! of crossings of the curve with the cone from the loop's centroid over the loop. For a closed
//! curve that is the linking number; for a curve that leaves the slab of rho1 values the loop
//! spans (as the sampled curves do) it is the same number. Computed in f64 on plot samples: a
//! figure-level statement, not a certificate.

use crate::elim::slice::cusps::cusp_curve_polylines;
use crate::robot::Om;
use crate::workspace::path::PathPlan;
use rug::Rational;
use std::path::Path;

/// Sampled cusp curves of one operation mode in joint space (rho1, rho2, rho3).
#[derive(Clone, Debug)]
pub struct CuspCurves {
    pub om: Om,
    /// The slices rho1 = r that were sampled.
    pub rho1s: Vec<Rational>,
    pub polylines: Vec<Vec<[f64; 3]>>,
}

/// The slices rho1 = k/den for k/den in [lo, hi] (den > 0).
pub fn rho1_grid(lo: f64, hi: f64, den: i64) -> Vec<Rational> {
    let (a, b) = ((lo * den as f64).floor() as i64, (hi * den as f64).ceil() as i64);
    (a.max(1)..=b).map(|k| Rational::from((k, den))).collect()
}

/// Distance below which the cusps of consecutive slices are chained into one polyline.
pub const CUSP_JOIN: f64 = 1.0;

/// Cusp curves of `om` sampled at the slices `rho1s` (increasing), in parallel: the slices are
/// cut into runs that share their end slice, each run is chained by `cusp_curve_polylines`, and
/// the runs are glued at the shared slice. The chaining only looks one slice back, so this gives
/// the same polylines as one sequential call (tested), up to their order.
pub fn cusp_curves(om: Om, rho1s: &[Rational]) -> Result<CuspCurves, String> {
    let dv = crate::elim::discriminant_variety(om)?;
    Ok(CuspCurves { om, rho1s: rho1s.to_vec(), polylines: cusp_polylines_in_runs(&dv, rho1s, rayon::current_num_threads()) })
}

/// The committed cusp tube certificates (`rps3 cusps --tubes`), embedded so that the demo needs
/// no file: OM1 gzip-compressed.
const TUBES_OM1_GZ: &[u8] = include_bytes!("../../certs/cusp_tubes_om1.json.gz");
const TUBES_OM2: &str = include_str!("../../certs/cusp_tubes_om2.json");

/// The cusp curves of `om` from its committed tube certificate, verified here by the
/// independent checker: the centre lines of the certified boxes (one point per box), each
/// carrying a real cusp pose above every point. Returns the curves and the checker's summary.
pub fn certified_cusp_curves(om: Om) -> Result<(CuspCurves, String), String> {
    use std::io::Read;
    let text = match om {
        Om::One => {
            let mut s = String::new();
            flate2::read::GzDecoder::new(TUBES_OM1_GZ).read_to_string(&mut s).map_err(|e| format!("the embedded OM1 cusp tubes: {e}"))?;
            s
        }
        Om::Two => TUBES_OM2.to_string(),
    };
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("the embedded cusp tubes: {e}"))?;
    let summary = crate::verify::verify_value(&v).map_err(|e| format!("the embedded {om} cusp tubes do not verify: {e}"))?;
    let cert: crate::cert::cusp_tubes::CuspTubesCertificate = serde_json::from_value(v).map_err(|e| e.to_string())?;
    let polylines = crate::cad::cusp_tubes::centre_lines(&cert, &crate::robot::Design::unit(), om);
    Ok((CuspCurves { om, rho1s: Vec::new(), polylines }, summary))
}

/// `cusp_curve_polylines` over `rho1s` cut into at most `runs` runs computed in parallel.
fn cusp_polylines_in_runs(dv: &crate::elim::dv::Dv, rho1s: &[Rational], runs: usize) -> Vec<Vec<[f64; 3]>> {
    use rayon::prelude::*;
    if rho1s.len() < 4 || runs < 2 {
        return cusp_curve_polylines(dv, rho1s, CUSP_JOIN);
    }
    let runs = runs.min(rho1s.len() / 2);
    let last = rho1s.len() - 1;
    let per = last.div_ceil(runs);
    let bounds: Vec<(usize, usize)> = (0..runs).map(|k| (k * per, ((k + 1) * per).min(last))).filter(|(a, b)| a < b).collect();
    let parts: Vec<Vec<Vec<[f64; 3]>>> = bounds.par_iter().map(|&(a, b)| cusp_curve_polylines(dv, &rho1s[a..=b], CUSP_JOIN)).collect();
    glue_runs(parts)
}

/// Glues the polylines of consecutive runs of slices that share their end slice: a polyline of
/// a run that ends on the shared slice continues the one of the next run that starts at the same
/// (bitwise equal: same computation) point.
fn glue_runs(parts: Vec<Vec<Vec<[f64; 3]>>>) -> Vec<Vec<[f64; 3]>> {
    let mut done: Vec<Vec<[f64; 3]>> = Vec::new();
    let mut open: Vec<Vec<[f64; 3]>> = Vec::new();
    for (k, part) in parts.into_iter().enumerate() {
        if k == 0 {
            open = part;
            continue;
        }
        let mut next = Vec::new();
        let mut used = vec![false; open.len()];
        for mut line in part {
            let start = line[0];
            match (0..open.len()).find(|&i| !used[i] && open[i].last() == Some(&start)) {
                Some(i) => {
                    used[i] = true;
                    let mut joined = std::mem::take(&mut open[i]);
                    line.remove(0);
                    joined.extend(line);
                    next.push(joined);
                }
                None => next.push(line),
            }
        }
        for (i, l) in open.into_iter().enumerate() {
            if !used[i] {
                done.push(l);
            }
        }
        open = next;
    }
    done.extend(open);
    done
}

/// One leg of a trajectory between two named poses, as a closed curve in joint space.
#[derive(Clone, Debug)]
pub struct JointLoop {
    pub from: String,
    pub to: String,
    pub points: Vec<[f64; 3]>,
    /// Distance between the first and last joint positions (0 up to rounding: same DKP).
    pub closure_gap: f64,
}

/// Splits the joint-space samples of a trajectory (`PathPlan::samples`) at its named
/// (not inserted) waypoints. Samples carry s = segment index + t, and segment k joins waypoints
/// k and k + 1 (`plan_path`).
pub fn joint_loops(plan: &PathPlan, samples: &[(f64, f64, [f64; 3])]) -> Vec<JointLoop> {
    let named: Vec<usize> = (0..plan.waypoints.len()).filter(|&i| !plan.waypoints[i].inserted).collect();
    let mut out = Vec::new();
    for w in named.windows(2) {
        let (a, b) = (w[0] as f64, w[1] as f64);
        let points: Vec<[f64; 3]> = samples.iter().filter(|s| s.0 >= a - 1e-12 && s.0 <= b + 1e-12).map(|s| s.2).collect();
        let (Some(first), Some(last)) = (points.first(), points.last()) else { continue };
        let closure_gap = dist(first, last);
        out.push(JointLoop { from: plan.waypoints[w[0]].label.clone(), to: plan.waypoints[w[1]].label.clone(), points, closure_gap });
    }
    out
}

fn dist(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// +1 / -1 when the segment p -> q crosses the triangle (a, b, c) (sign: direction of the
/// segment against the normal (b - a) x (c - a)), 0 otherwise. Moeller-Trumbore; the segment
/// is half-open [p, q) so a polyline crossing at a vertex counts once.
fn segment_crosses_triangle(p: &[f64; 3], q: &[f64; 3], a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]) -> i32 {
    let d = sub(q, p);
    let (e1, e2) = (sub(b, a), sub(c, a));
    let h = cross(&d, &e2);
    let det = dot(&e1, &h);
    if det.abs() < 1e-300 {
        return 0;
    }
    let s = sub(p, a);
    let u = dot(&s, &h) / det;
    if !(0.0..=1.0).contains(&u) {
        return 0;
    }
    let qv = cross(&s, &e1);
    let v = dot(&d, &qv) / det;
    if v < 0.0 || u + v > 1.0 {
        return 0;
    }
    let t = dot(&e2, &qv) / det;
    if !(0.0..1.0).contains(&t) {
        return 0;
    }
    if dot(&d, &cross(&e1, &e2)) > 0.0 {
        1
    } else {
        -1
    }
}

/// Signed number of crossings of the polyline `curve` with the cone from the centroid of the
/// closed polyline `lp` (closed by joining its last point to its first). Nonzero: the loop goes
/// around the curve (for a closed curve this is the linking number).
pub fn linking_count(lp: &[[f64; 3]], curve: &[[f64; 3]]) -> i32 {
    if lp.len() < 3 || curve.len() < 2 {
        return 0;
    }
    let n = lp.len() as f64;
    let c = lp.iter().fold([0.0; 3], |s, p| [s[0] + p[0] / n, s[1] + p[1] / n, s[2] + p[2] / n]);
    let mut total = 0;
    for seg in curve.windows(2) {
        for i in 0..lp.len() {
            let (a, b) = (&lp[i], &lp[(i + 1) % lp.len()]);
            total += segment_crosses_triangle(&seg[0], &seg[1], &c, a, b);
        }
    }
    total
}

/// For each loop, the indices of the cusp polylines it goes around (nonzero [`linking_count`]).
pub fn encircled(loops: &[JointLoop], curves: &CuspCurves) -> Vec<Vec<(usize, i32)>> {
    loops
        .iter()
        .map(|l| {
            curves
                .polylines
                .iter()
                .enumerate()
                .map(|(k, c)| (k, linking_count(&l.points, c)))
                .filter(|&(_, n)| n != 0)
                .collect()
        })
        .collect()
}

/// Splits a polyline into the runs of its points inside the box [lo, hi] (for plotting).
fn clip(line: &[[f64; 3]], lo: &[f64; 3], hi: &[f64; 3]) -> Vec<Vec<[f64; 3]>> {
    let inside = |p: &[f64; 3]| (0..3).all(|i| p[i] >= lo[i] && p[i] <= hi[i]);
    let mut out: Vec<Vec<[f64; 3]>> = Vec::new();
    let mut cur = Vec::new();
    for p in line {
        if inside(p) {
            cur.push(*p);
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

const LOOP_COLOURS: [plotters::style::RGBColor; 4] =
    [plotters::style::RGBColor(220, 40, 40), plotters::style::RGBColor(30, 120, 220), plotters::style::RGBColor(20, 150, 60), plotters::style::RGBColor(200, 120, 0)];

/// The figure: a 3D view (rho2, rho1 vertical, rho3) and the (rho2, rho3) projection of the
/// loops (one colour per leg) and of the cusp curves (thick purple: encircled by some loop;
/// thin grey: the others), clipped to the box of the loops plus `margin`.
pub fn plot_cusp_curves_svg(file: &Path, om: Om, loops: &[JointLoop], curves: &CuspCurves, margin: f64) -> Result<(), String> {
    use plotters::prelude::*;
    let e = |x: &dyn std::fmt::Display| format!("plot {}: {x}", file.display());
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in loops.iter().flat_map(|l| l.points.iter()) {
        for i in 0..3 {
            lo[i] = lo[i].min(p[i] - margin);
            hi[i] = hi[i].max(p[i] + margin);
        }
    }
    if !lo[0].is_finite() {
        return Err(format!("plot {}: no trajectory samples", file.display()));
    }
    let hits = encircled(loops, curves);
    let is_hit = |k: usize| hits.iter().any(|h| h.iter().any(|&(j, _)| j == k));
    let pieces: Vec<(bool, Vec<[f64; 3]>)> =
        curves.polylines.iter().enumerate().flat_map(|(k, c)| clip(c, &lo, &hi).into_iter().map(move |p| (is_hit(k), p))).collect();
    let curve_style = |hit: bool| if hit { RGBColor(130, 30, 160).stroke_width(3) } else { RGBColor(150, 150, 150).stroke_width(1) };

    let root = SVGBackend::new(file, (1240, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (left, right) = root.split_horizontally(640);
    {
        let mut chart = ChartBuilder::on(&left)
            .caption(format!("{om}: trajectories in joint space and cusp curves (x: rho2, up: rho1, depth: rho3)"), ("sans-serif", 14))
            .margin(10)
            .build_cartesian_3d(lo[1]..hi[1], lo[0]..hi[0], lo[2]..hi[2])
            .map_err(|x| e(&x))?;
        chart.with_projection(|mut pb| {
            pb.yaw = 0.6;
            pb.pitch = 0.25;
            pb.scale = 0.8;
            pb.into_matrix()
        });
        chart.configure_axes().light_grid_style(BLACK.mix(0.08)).max_light_lines(4).draw().map_err(|x| e(&x))?;
        let at = |p: &[f64; 3]| (p[1], p[0], p[2]);
        for (hit, p) in &pieces {
            chart.draw_series(LineSeries::new(p.iter().map(at), curve_style(*hit))).map_err(|x| e(&x))?;
        }
        for (k, l) in loops.iter().enumerate() {
            let col = LOOP_COLOURS[k % LOOP_COLOURS.len()];
            chart.draw_series(LineSeries::new(l.points.iter().map(at), col.stroke_width(2))).map_err(|x| e(&x))?;
        }
        for (txt, p) in [("rho2", (hi[1], lo[0], lo[2])), ("rho1", (lo[1], hi[0], lo[2])), ("rho3", (lo[1], lo[0], hi[2]))] {
            chart.draw_series(std::iter::once(Text::new(txt, p, ("sans-serif", 14)))).map_err(|x| e(&x))?;
        }
    }
    {
        let mut chart = ChartBuilder::on(&right)
            .caption("projection on (rho2, rho3); purple: cusp curves a loop goes around", ("sans-serif", 14))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(45)
            .build_cartesian_2d(lo[1]..hi[1], lo[2]..hi[2])
            .map_err(|x| e(&x))?;
        chart.configure_mesh().x_desc("rho2").y_desc("rho3").light_line_style(BLACK.mix(0.05)).draw().map_err(|x| e(&x))?;
        for (hit, p) in &pieces {
            chart.draw_series(LineSeries::new(p.iter().map(|q| (q[1], q[2])), curve_style(*hit))).map_err(|x| e(&x))?;
        }
        for (k, l) in loops.iter().enumerate() {
            let col = LOOP_COLOURS[k % LOOP_COLOURS.len()];
            chart
                .draw_series(LineSeries::new(l.points.iter().map(|q| (q[1], q[2])), col.stroke_width(2)))
                .map_err(|x| e(&x))?
                .label(format!("{} -> {}", l.from, l.to))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], col.stroke_width(2)));
        }
        chart.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).draw().map_err(|x| e(&x))?;
    }
    root.present().map_err(|x| e(&x))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle(n: usize, z: f64) -> Vec<[f64; 3]> {
        (0..n).map(|k| {
            let t = k as f64 * std::f64::consts::TAU / n as f64;
            [t.cos(), t.sin(), z]
        }).collect()
    }

    #[test]
    fn a_loop_links_a_line_through_it_and_not_one_beside_it() {
        let lp = circle(64, 0.0);
        let axis = vec![[0.1, 0.2, -2.0], [0.1, 0.2, 0.5], [0.0, 0.0, 2.0]];
        assert_eq!(linking_count(&lp, &axis), 1);
        let reversed: Vec<_> = axis.iter().rev().copied().collect();
        assert_eq!(linking_count(&lp, &reversed), -1);
        let beside = vec![[3.0, 0.0, -2.0], [3.0, 0.0, 2.0]];
        assert_eq!(linking_count(&lp, &beside), 0);
        // Up through the disk and back down outside it: one crossing.
        let hairpin = vec![[0.0, 0.0, -1.0], [0.0, 0.0, 1.0], [5.0, 0.0, 1.0], [5.0, 0.0, -1.0]];
        assert_eq!(linking_count(&lp, &hairpin), 1);
        // Up through the disk and down through it again: no net linking.
        let through_twice = vec![[0.0, 0.0, -1.0], [0.0, 0.0, 1.0], [0.3, 0.0, 1.0], [0.3, 0.0, -1.0]];
        assert_eq!(linking_count(&lp, &through_twice), 0);
    }

    #[test]
    fn linking_agrees_with_the_gauss_integral_for_two_closed_curves() {
        // A tilted loop and a closed curve, against a slow obvious method: the Gauss linking
        // integral by the midpoint rule.
        let lp: Vec<[f64; 3]> = circle(80, 0.0).into_iter().map(|p| [p[0], p[1] + 0.3 * p[0], 0.2 * p[1]]).collect();
        for (cx, expect) in [(0.9, 1), (2.6, 0), (-0.9, 1)] {
            let other: Vec<[f64; 3]> = (0..80)
                .map(|k| {
                    let t = k as f64 * std::f64::consts::TAU / 80.0;
                    [cx + t.cos(), 0.0, t.sin()]
                })
                .collect();
            let mut closed = other.clone();
            closed.push(other[0]);
            let n = linking_count(&lp, &closed);
            let gauss = gauss_linking(&lp, &other);
            assert_eq!(n.abs(), expect, "cx = {cx}");
            assert!((gauss - n as f64).abs() < 0.05, "cx = {cx}: Gauss {gauss}, crossings {n}");
        }
    }

    fn gauss_linking(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
        let mut s = 0.0;
        for i in 0..a.len() {
            let (a0, a1) = (a[i], a[(i + 1) % a.len()]);
            let da = sub(&a1, &a0);
            let ma = [(a0[0] + a1[0]) / 2.0, (a0[1] + a1[1]) / 2.0, (a0[2] + a1[2]) / 2.0];
            for j in 0..b.len() {
                let (b0, b1) = (b[j], b[(j + 1) % b.len()]);
                let db = sub(&b1, &b0);
                let mb = [(b0[0] + b1[0]) / 2.0, (b0[1] + b1[1]) / 2.0, (b0[2] + b1[2]) / 2.0];
                let r = sub(&ma, &mb);
                let d = dot(&r, &r).sqrt();
                s += dot(&r, &cross(&da, &db)) / (d * d * d);
            }
        }
        s / (4.0 * std::f64::consts::PI)
    }

    #[test]
    fn runs_glued_at_a_shared_slice_give_the_sequential_polylines() {
        let dv = crate::elim::discriminant_variety(Om::Two).expect("DV OM2");
        let grid = rho1_grid(2.5, 4.5, 4);
        let sort = |mut v: Vec<Vec<[f64; 3]>>| {
            v.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
            v
        };
        let one = sort(cusp_curve_polylines(&dv, &grid, CUSP_JOIN));
        assert!(one.iter().any(|l| l.len() >= 5), "some curve crosses the slab: {one:?}");
        for runs in [2, 3, 4] {
            assert_eq!(sort(cusp_polylines_in_runs(&dv, &grid, runs)), one, "{runs} runs");
        }
    }

    #[test]
    fn rho1_grid_is_exact_quarters() {
        let g = rho1_grid(1.6, 2.1, 4);
        assert_eq!(g, vec![Rational::from((3, 2)), Rational::from((7, 4)), Rational::from(2), Rational::from((9, 4))]);
    }
}
