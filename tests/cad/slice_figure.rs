//! The slice figure (`rps3 slice --plot`, the demo's section 4) is drawn from the decomposition:
//! every filled polygon of the SVG is probed at points inside it, each probe is located in the
//! decomposition independently of the drawing code (its sector, then the exact number of curve
//! points below it on its fibre), and the polygon's fill must be the colour of that cell's
//! certified count. Changing counts in the decomposition must change the figure accordingly.

use rps3::cad::plot::{count_colour, plot_slice, Frame};
use rps3::cad::slice::{at_x, roots_inside, SliceCad, SliceSpec};
use rps3::robot::Om;
use rug::Rational;
use std::cmp::Ordering;

/// A filled polygon of the SVG: fill colour and pixel points.
struct SvgPolygon {
    fill: String,
    points: Vec<(f64, f64)>,
}

fn attr<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let start = element.find(&format!(" {name}=\""))? + name.len() + 3;
    let len = element[start..].find('"')?;
    Some(&element[start..start + len])
}

fn polygons(svg: &str) -> Vec<SvgPolygon> {
    svg.split("<polygon").skip(1).map(|rest| {
        let element = &rest[..rest.find("/>").expect("closed element")];
        let fill = attr(element, "fill").expect("fill").to_string();
        let points = attr(element, "points")
            .expect("points")
            .split_whitespace()
            .map(|p| {
                let (x, y) = p.split_once(',').expect("x,y");
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        SvgPolygon { fill, points }
    }).collect()
}

fn hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Where a probe falls, decided from the decomposition alone.
enum Located {
    Cell(usize),
    /// Within `margin` of the curve or of a sector boundary: pixel rounding could move it.
    TooClose,
}

fn locate(cad: &SliceCad, frame: &Frame, px: f64, py: f64) -> Located {
    // pixels are integers: a probe is trusted 1.5 px from a sector boundary, 3 px from the curve
    let (x_margin, margin) = (1.5, 3.0);
    let (rx, ry) = frame.data_at(px, py);
    let (rx_l, _) = frame.data_at(px - x_margin, py);
    let (rx_r, _) = frame.data_at(px + x_margin, py);
    let sq = |r: f64| {
        let q = Rational::from_f64(r).unwrap();
        Rational::from(&q * &q)
    };
    let (u, u_l, u_r) = (sq(rx), sq(rx_l.max(1e-9)), sq(rx_r));
    let Some(c) = cad.columns.iter().position(|c| c.sep_lo < u_l && u_r < c.sep_hi) else { return Located::TooClose };
    let col = &cad.columns[c];
    let [_, _, yl, yh] = cad.spec.ubox();
    let mut roots = roots_inside(&at_x(&cad.poly, &u), &yl, &yh);
    assert_eq!(roots.len(), col.sections.len(), "delineability inside sector {c}");
    let (lo, hi) = (sq((ry - margin * frame.y_per_px()).max(1e-9)), sq(ry + margin * frame.y_per_px()));
    let mut below = 0;
    for r in roots.iter_mut() {
        match (r.cmp_rational(&lo), r.cmp_rational(&hi)) {
            (Ordering::Less, _) => below += 1,
            (_, Ordering::Greater) => {}
            _ => return Located::TooClose,
        }
    }
    Located::Cell(col.cells[below])
}

/// Pixel area of a polygon (shoelace).
fn area(p: &[(f64, f64)]) -> f64 {
    let n = p.len();
    (0..n).map(|i| p[i].0 * p[(i + 1) % n].1 - p[(i + 1) % n].0 * p[i].1).sum::<f64>().abs() / 2.0
}

/// What `check_figure` saw: polygons with a probe checked, probes checked, and the share of the
/// plotting area covered by polygons no probe could check (slivers next to the curve).
struct Checked {
    polygons: usize,
    probes: usize,
    unprobed_share: f64,
}

/// Checks every polygon against the cells.
fn check_figure(cad: &SliceCad, name: &str) -> Checked {
    let path = std::env::temp_dir().join(format!("rps3-slice-figure-{name}-{}.svg", std::process::id()));
    let frame = plot_slice(cad, &path).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    let _ = std::fs::remove_file(&path);
    let polys = polygons(&svg);
    assert_eq!(polys.len(), cad.cells.len(), "{name}: one filled polygon per cell of the decomposition");
    let (mut checked, mut probes, mut unprobed) = (0, 0, 0.0);
    for (n, p) in polys.iter().enumerate() {
        let m = p.points.len();
        assert!(m >= 4 && m % 2 == 0, "{name}: polygon {n} has lower and upper boundaries");
        let mut any = false;
        // vertex i (lower boundary) and m-1-i (upper boundary) share their fibre
        for i in 0..m / 2 {
            let (a, b) = (p.points[i], p.points[m - 1 - i]);
            if (a.1 - b.1).abs() < 7.0 {
                continue;
            }
            match locate(cad, &frame, a.0, (a.1 + b.1) / 2.0) {
                Located::TooClose => {}
                Located::Cell(c) => {
                    let want = hex(count_colour(cad.cells[c].count));
                    assert_eq!(p.fill, want, "{name}: polygon {n} at pixel ({}, {}) lies in cell {c} (count {:?})", a.0, (a.1 + b.1) / 2.0, cad.cells[c].count);
                    probes += 1;
                    any = true;
                }
            }
        }
        checked += usize::from(any);
        if !any {
            // only slivers escape: a sector under 4 px wide, or a cell under 12 px high
            let xs = p.points.iter().map(|q| q.0);
            let width = xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min);
            let height = (0..m / 2).map(|i| (p.points[i].1 - p.points[m - 1 - i].1).abs()).fold(0.0, f64::max);
            assert!(width <= 4.0 || height < 12.0, "{name}: polygon {n} ({width} x {height} px) was not probed");
            unprobed += area(&p.points);
        }
    }
    let [l, t, r, b] = frame.px.map(f64::from);
    Checked { polygons: checked, probes, unprobed_share: unprobed / ((r - l) * (b - t)) }
}

fn slice(om: Om) -> SliceCad {
    rps3::cad::slice_with_counts(&SliceSpec::rho1(om, Rational::from(3)), 3).unwrap().0
}

#[test]
fn every_filled_polygon_has_the_colour_of_the_cell_it_lies_in() {
    for om in [Om::One, Om::Two] {
        let cad = slice(om);
        assert!(cad.cells.iter().all(|c| c.count.is_some()), "OM{}: every cell certified at rho1 = 3", om.number());
        let c = check_figure(&cad, &format!("om{}", om.number()));
        // the polygons not probed are slivers a few pixels high (next to cusps and the origin)
        assert!(c.polygons * 2 >= cad.cells.len(), "OM{}: {} of {} polygons probed", om.number(), c.polygons, cad.cells.len());
        assert!(c.unprobed_share < 0.01, "OM{}: {:.4} of the plot in polygons without a probe", om.number(), c.unprobed_share);
        assert!(c.probes > 1000, "OM{}: {} probes", om.number(), c.probes);
    }
}

#[test]
fn the_figure_follows_the_counts_of_the_decomposition() {
    // Change the counts of two large cells (one to "undecided"): their polygons must change
    // colour, the legend must name the undecided cells.
    let mut cad = slice(Om::Two);
    let mut by_size: Vec<usize> = (0..cad.cells.len()).collect();
    by_size.sort_by_key(|&c| {
        let (lo, hi) = &cad.cells[c].gap;
        let col = &cad.columns[cad.cells[c].column];
        std::cmp::Reverse(Rational::from(hi - lo) * Rational::from(&col.sep_hi - &col.sep_lo))
    });
    let (a, b) = (by_size[0], by_size[1]);
    cad.cells[a].count = None;
    cad.cells[b].count = Some(if cad.cells[b].count == Some(8) { 4 } else { 8 });
    let c = check_figure(&cad, "changed");
    assert!(c.polygons > 0 && c.unprobed_share < 0.01);
    let path = std::env::temp_dir().join(format!("rps3-slice-figure-legend-{}.svg", std::process::id()));
    plot_slice(&cad, &path).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    let _ = std::fs::remove_file(&path);
    assert!(svg.contains("undecided (1 cells, ringed)"), "legend names the undecided cell");
    assert!(polygons(&svg).iter().any(|p| p.fill == hex(count_colour(None))));
}
