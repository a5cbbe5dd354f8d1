//! The aspects as a stack of slices z = const of the certified cover
//! (`crate::workspace::aspects::aspect_cover`): each finest cell of the chart disk coloured by the
//! certified sign of det A of its class (green > 0, red < 0), grey where the cover left it
//! undecided (near det A = 0 or on the chart boundary), white outside the disk.
//! Cells of one colour in a row are drawn as one rectangle (keeps the SVG small).

use crate::robot::Om;
use crate::workspace::aspects::AspectCover;
use std::path::Path;

/// What a finest cell of the cover shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CellShade {
    Outside,
    Undecided,
    Sign(i8),
}

/// The shade of every finest cell of the z-layer `iz` (row-major in (q2, q3)), and the
/// layer's z-range.
pub fn layer_shades(cover: &AspectCover, iz: usize) -> (Vec<CellShade>, [f64; 2]) {
    let f = 1usize << cover.grid.depth;
    let (nz, nq) = (cover.grid.nz.max(1) * f, cover.grid.nq.max(2) * f);
    let q = |j: usize| -1.0 + 2.0 * j as f64 / nq as f64;
    let m = |a: f64, b: f64| if a <= 0.0 && b >= 0.0 { 0.0 } else { a.abs().min(b.abs()) };
    let mut out = Vec::with_capacity(nq * nq);
    for j in 0..nq {
        for k in 0..nq {
            let near = m(q(j), q(j + 1)).powi(2) + m(q(k), q(k + 1)).powi(2);
            let c = cover.cell_class[(iz * nq + j) * nq + k];
            out.push(if near >= 1.0 - 1e-12 {
                CellShade::Outside
            } else if c == u32::MAX {
                CellShade::Undecided
            } else {
                CellShade::Sign(cover.classes[c as usize].det_a_sign)
            });
        }
    }
    let zc = |i: usize| -cover.grid.z_max + 2.0 * cover.grid.z_max * i as f64 / nz as f64;
    (out, [zc(iz), zc(iz + 1)])
}

/// Writes the figure: `levels` z-layers evenly spread over the cover, in a grid of panels.
pub fn plot_aspect_slices_svg(file: &Path, om: Om, cover: &AspectCover, levels: usize) -> Result<(), String> {
    use plotters::prelude::*;
    let e = |x: &dyn std::fmt::Display| format!("plot {}: {x}", file.display());
    let f = 1usize << cover.grid.depth;
    let (nz, nq) = (cover.grid.nz.max(1) * f, cover.grid.nq.max(2) * f);
    if cover.cell_class.len() != nz * nq * nq || levels == 0 {
        return Err(format!("plot {}: the cover has no cell classes", file.display()));
    }
    let cols = levels.min(4);
    let rows = levels.div_ceil(cols);
    let root = SVGBackend::new(file, (260 * cols as u32, 40 + 260 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (title, body) = root.split_vertically(40);
    title
        .draw(&Text::new(
            format!("{om}: aspects, slices z = const of the certified cover (green det A > 0, red < 0, grey undecided)"),
            (10, 12),
            ("sans-serif", 15),
        ))
        .map_err(|x| e(&x))?;
    let panels = body.split_evenly((rows, cols));
    let h = 2.0 / nq as f64;
    for (p, area) in panels.iter().enumerate().take(levels) {
        // Layer at the centre of the p-th of `levels` equal parts of the z-range.
        let iz = ((2 * p + 1) * nz / (2 * levels)).min(nz - 1);
        let (shades, zr) = layer_shades(cover, iz);
        let mut chart = ChartBuilder::on(area)
            .caption(format!("z in [{:.3}, {:.3}]", zr[0], zr[1]), ("sans-serif", 12))
            .margin(6)
            .x_label_area_size(26)
            .y_label_area_size(38)
            .build_cartesian_2d(-1.0f64..1.0f64, -1.0f64..1.0f64)
            .map_err(|x| e(&x))?;
        chart.configure_mesh().disable_mesh().x_labels(3).y_labels(3).x_desc("q2").y_desc("q3").draw().map_err(|x| e(&x))?;
        let mut rects = Vec::new();
        for j in 0..nq {
            let mut k = 0;
            while k < nq {
                let s = shades[j * nq + k];
                let mut k1 = k + 1;
                while k1 < nq && shades[j * nq + k1] == s {
                    k1 += 1;
                }
                let colour = match s {
                    CellShade::Outside => None,
                    CellShade::Undecided => Some(RGBColor(190, 190, 190)),
                    CellShade::Sign(v) if v > 0 => Some(RGBColor(40, 160, 60)),
                    CellShade::Sign(_) => Some(RGBColor(220, 60, 60)),
                };
                if let Some(c) = colour {
                    let (x0, x1) = (-1.0 + h * j as f64, -1.0 + h * (j + 1) as f64);
                    let (y0, y1) = (-1.0 + h * k as f64, -1.0 + h * k1 as f64);
                    rects.push(Rectangle::new([(x0, y0), (x1, y1)], c.filled()));
                }
                k = k1;
            }
        }
        chart.draw_series(rects).map_err(|x| e(&x))?;
    }
    root.present().map_err(|x| e(&x))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{dkp_system, Design};
    use crate::workspace::aspects::{aspect_cover, AspectGrid};

    #[test]
    fn certified_shades_agree_with_the_sign_of_det_a_at_cell_centres() {
        for om in Om::ALL {
            let sys = dkp_system(&Design::unit(), om);
            let grid = AspectGrid { depth: 1, ..AspectGrid::default() }; // the demo's grid
            let cover = aspect_cover(&sys, &grid);
            let (nz, nq) = (112, 32);
            let (mut checked, mut signs) = (0, [0usize; 2]);
            for iz in [20, 56, 90] {
                let (shades, zr) = layer_shades(&cover, iz);
                assert_eq!(shades.len(), nq * nq);
                assert!(zr[1] > zr[0] && zr[0] >= -7.0 && zr[1] <= 7.0 && iz < nz);
                for j in 0..nq {
                    for k in 0..nq {
                        let (q2, q3) = (-1.0 + (j as f64 + 0.5) / 16.0, -1.0 + (k as f64 + 0.5) / 16.0);
                        let r2 = q2 * q2 + q3 * q3;
                        match shades[j * nq + k] {
                            // A boundary cell is certified on its part inside the disk.
                            CellShade::Sign(_) if r2 >= 1.0 => {}
                            CellShade::Sign(s) => {
                                let t = (1.0 - r2).sqrt();
                                let z = (zr[0] + zr[1]) / 2.0;
                                let u = match om {
                                    Om::One => [z, q2, q3, t],
                                    Om::Two => [z, t, q2, q3],
                                };
                                if let Some(d) = sys.det_a_sign_chart(&u) {
                                    assert_eq!(d, s, "{om} at {u:?}");
                                    checked += 1;
                                    signs[(s > 0) as usize] += 1;
                                }
                            }
                            CellShade::Outside => assert!(r2 > 0.9, "{om}: ({q2}, {q3}) marked outside"),
                            CellShade::Undecided => {}
                        }
                    }
                }
            }
            assert!(checked > 300 && signs[0] > 0 && signs[1] > 0, "{om}: {checked} {signs:?}");
        }
    }
}
