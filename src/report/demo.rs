//! `rps3 demo`: the paper end to end on g = h = 1 (or the same report for another design
//! `--g --h`, where the paper has no printed reference), with whatever the engine has, into a
//! folder with `report.md`, SVG figures and every certificate (re-verified by `crate::verify`).
//!
//! Each part is a [`Section`]: built (with its Markdown), not built yet (said plainly), or failed
//! (the error). The certified-numbers table sits between the markers [`NUMBERS_BEGIN`] and
//! [`NUMBERS_END`] so a test can check that the committed report is current cheaply.

use super::singularity::{plot_singularity_svg, singularity_curves};
use super::table1::{numbers_markdown, reproduce_table1, Table1Om};
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;
use std::path::{Path, PathBuf};
use std::time::Instant;

pub const NUMBERS_BEGIN: &str = "<!-- certified-numbers:begin -->";
pub const NUMBERS_END: &str = "<!-- certified-numbers:end -->";

/// The state of one part of the demo.
#[derive(Clone, Debug, PartialEq)]
pub enum SectionState {
    Built,
    NotBuilt(String),
    /// A part of the paper that is about its own design (named poses, walls): not for another.
    NotForDesign(String),
    Failed(String),
}

#[derive(Clone, Debug)]
pub struct Section {
    pub title: String,
    pub state: SectionState,
    pub markdown: String,
    /// One line for the terminal summary.
    pub summary: String,
    pub seconds: f64,
}

/// A certificate written by the demo and the verifier's answer.
#[derive(Clone, Debug)]
pub struct CertCheck {
    pub rel: String,
    pub result: Result<String, String>,
}

/// Everything the demo did.
#[derive(Clone, Debug)]
pub struct DemoReport {
    pub out: PathBuf,
    /// The robot the report is about (g = h = 1: the paper's).
    pub design: Design,
    pub sections: Vec<Section>,
    pub certs: Vec<CertCheck>,
    pub seconds: f64,
}

impl DemoReport {
    pub fn all_certificates_valid(&self) -> bool {
        self.certs.iter().all(|c| c.result.is_ok())
    }
}

fn section(title: &str, t0: Instant, r: Result<(String, String), String>) -> Section {
    let seconds = t0.elapsed().as_secs_f64();
    match r {
        Ok((md, summary)) => Section { title: title.into(), state: SectionState::Built, markdown: md, summary, seconds },
        Err(e) => Section {
            title: title.into(),
            state: SectionState::Failed(e.clone()),
            markdown: format!("**Failed:** {e}\n"),
            summary: format!("FAILED: {e}"),
            seconds,
        },
    }
}

/// A part that exists for the paper's design only, with why and what to run instead.
fn not_for_design(title: &str, why: &str) -> Section {
    Section {
        title: title.into(),
        state: SectionState::NotForDesign(why.into()),
        markdown: format!("**Not for this design:** {why}\n"),
        summary: format!("not for this design ({why})"),
        seconds: 0.0,
    }
}

#[allow(dead_code)] // for a part of the paper the engine does not build (none at present)
fn not_built(title: &str, what: &str) -> Section {
    Section {
        title: title.into(),
        state: SectionState::NotBuilt(what.into()),
        markdown: format!("**Not built yet:** {what}\n"),
        summary: format!("not built yet ({what})"),
        seconds: 0.0,
    }
}

fn verify_rel(out: &Path, rel: &str, certs: &mut Vec<CertCheck>) -> String {
    let r = crate::verify::verify_file(&out.join(rel)).map_err(|e| e.to_string());
    let line = match &r {
        Ok(m) => format!("[`{rel}`]({rel}): **valid** ({m})"),
        Err(e) => format!("[`{rel}`]({rel}): **NOT VALID** ({e})"),
    };
    certs.push(CertCheck { rel: rel.into(), result: r });
    line
}

fn model_section(design: &Design) -> Result<(String, String), String> {
    let mut md = format!("Design: base circumradius g = {}, platform circumradius h = {} (h/g = {}).\n\n", design.g, design.h, design.ratio());
    let mut summary = Vec::new();
    for om in Om::ALL {
        let sys = dkp_system(design, om);
        let names = sys.names();
        md += &format!("**{om}** ({} = 0), unknowns ({}):\n\n```text\n", if om == Om::One { "q1" } else { "q4" }, names.join(", "));
        for (i, (p, r)) in sys.equations().iter().zip(["a", "b", "c", "0"]).enumerate() {
            let lhs = if i < 3 { format!("F{}", i + 1) } else { "N".into() };
            md += &format!("{lhs} = {r}:  {}\n", p.to_string_with(&names));
        }
        md += "```\n\n";
        let s = sys.singularity_chart();
        md += &format!(
            "det A: D = det Jacobian(F1, F2, F3, N), {} terms, degree {}; S_{om} (chart form, {} terms): `{}`\n\n",
            sys.jac_det.num_terms(),
            sys.jac_det.degree().unwrap_or(0),
            s.num_terms(),
            s.to_string_with(&names)
        );
        summary.push(format!("{om}: D has {} terms, degree {}", sys.jac_det.num_terms(), sys.jac_det.degree().unwrap_or(0)));
    }
    md += "Parameters: a = rho1^2, b = (rho2^2 + rho3^2)/2, c = (rho2^2 - rho3^2)/(2 sqrt3). Sign convention: det A of a pose is the sign of D at the chart representative (q4 > 0 in OM1, q1 > 0 in OM2); see `docs/math.md`.\n";
    Ok((md, summary.join("; ")))
}

fn table1_section(out: &Path, certs: &mut Vec<CertCheck>) -> Result<(String, String, Vec<Table1Om>), String> {
    let t = reproduce_table1(Some(out))?;
    let mut md = format!("{NUMBERS_BEGIN}\n{}{NUMBERS_END}\n\n", numbers_markdown(&t));
    md += "Certificates (re-checked by the independent verifier `rps3 verify`):\n\n";
    for o in &t {
        if let Some(rel) = &o.cert {
            md += &format!("- {}\n", verify_rel(out, rel, certs));
        } else {
            md += &format!("- {}: no certificate ({})\n", o.om, o.reason.clone().unwrap_or_default());
        }
    }
    let summary = t
        .iter()
        .map(|o| {
            format!(
                "{} at ({}, {}, {}): {} poses ({} with det A > 0), printed poses matched within {:.4}",
                o.om,
                o.rho_text[0],
                o.rho_text[1],
                o.rho_text[2],
                o.poses,
                o.det_pos,
                o.matched.iter().map(|m| m.max_diff).fold(0.0, f64::max)
            )
        })
        .collect::<Vec<_>>()
        .join("; ");
    Ok((md, summary, t))
}

/// For a design other than the paper's: Table 1's two joint positions solved for it (certified
/// counts and certificates; the paper prints no poses for this design, so nothing is compared).
fn table1_design_section(design: &Design, out: &Path, certs: &mut Vec<CertCheck>) -> Result<(String, String), String> {
    let mut md = format!(
        "**No printed reference**: Table 1 of the paper is for g = h = 1. Here its two joint positions are solved for g = {}, h = {} (certified counts, certificates re-checked; nothing to compare with).\n\n| OM | rho | status | poses | det A > 0 | det A < 0 |\n|---|---|---|---|---|---|\n",
        design.g, design.h
    );
    let mut lines = Vec::new();
    let mut summary = Vec::new();
    for p in super::table1::printed_table1()? {
        let o = crate::solve::solve_om(design, p.om, &p.rho, &crate::solve::SolveOptions::default());
        let status = match &o.status {
            crate::solve::Status::Certified => "certified".to_string(),
            crate::solve::Status::Undecided { reason } => format!("undecided: {reason}"),
        };
        let pos = o.poses.iter().filter(|q| q.det_a_sign == Some(1)).count();
        let neg = o.poses.iter().filter(|q| q.det_a_sign == Some(-1)).count();
        md += &format!("| {} | ({}) | {status} | {} | {pos} | {neg} |\n", p.om, p.rho_text.join(", "), o.real_solutions / 2);
        summary.push(format!("{} at ({}): {} poses ({status})", p.om, p.rho_text.join(", "), o.real_solutions / 2));
        if let Some(c) = &o.certificate {
            let rel = format!("certs/table1_om{}.json", p.om.number());
            crate::cert::write_json_atomic(&out.join(&rel), c)?;
            lines.push(format!("- {}\n", verify_rel(out, &rel, certs)));
        }
    }
    md += "\nCertificates:\n\n";
    md += &lines.concat();
    Ok((md, summary.join("; ")))
}

fn singularity_section(design: &Design, out: &Path, t1: &[Table1Om]) -> Result<(String, String), String> {
    let mut md = String::from("Curves D = 0 at z = 3 in the plane (q2, q3), chart coordinate from N. **Plots**: D sampled on a 240 x 240 grid, curve by marching squares (the node signs carry a rigorous f64 error bound; the curve between nodes is not certified). Dots: the Table 1 poses with z close to 3, at their certified (q2, q3).\n\n");
    let mut summary = Vec::new();
    for om in Om::ALL {
        let sys = dkp_system(design, om);
        let c = singularity_curves(&sys, 3.0, 240);
        let marks: Vec<(String, f64, f64)> = t1
            .iter()
            .filter(|o| o.om == om)
            .flat_map(|o| o.matched.iter())
            .filter(|m| (m.solved[0] - 3.0).abs() < 0.2)
            .map(|m| match om {
                Om::One => (m.name.clone(), m.solved[1], m.solved[2]),
                Om::Two => (m.name.clone(), m.solved[2], m.solved[3]),
            })
            .collect();
        let file = format!("singularity_z3_om{}.svg", om.number());
        plot_singularity_svg(&out.join(&file), &c, &marks)?;
        md += &format!(
            "![{om} singularity curves at z = 3]({file})\n\n{om}: {} contour segments; grid nodes in the disk with det A > 0: {}, < 0: {}, sign not decided in f64: {}.\n\n",
            c.segments.len(),
            c.signs.0,
            c.signs.1,
            c.signs.2
        );
        summary.push(format!("{om}: figure {file}"));
    }
    Ok((md, summary.join(", ")))
}

/// f64 value of an integer polynomial at a point (for plots only).
/// DV, its slice rho1 = 3, the cusps (elim) and the slice CAD with certified counts (cad).
fn slice_section(design: &Design, out: &Path) -> Result<(String, String), String> {
    use crate::elim::slice::cusps::{singular_points, sqrt_box, SingularKind};
    let three = Rational::from(3);
    let mut md = String::new();
    let mut summary = Vec::new();
    for om in Om::ALL {
        // the DV of the design, proven (committed for g = h = 1, proven in this run otherwise)
        let proven = crate::cad::dvcache::proven_dv(design, om).map_err(|e| format!("{om}: {e}; nothing is claimed for this design"))?;
        let dv = &proven.dv;
        let s_poly = crate::cad::dvcache::slice_poly(dv, 0, &three);
        let pts = singular_points(&s_poly, 40);
        let mut cusps = Vec::new();
        let mut undecided = 0;
        md += &format!(
            "**{om}**: DV in (u1, u2, u3) = rho^2: {} terms, total degree {}, {} irreducible factor(s); slice rho1 = 3: {} terms.\n\nCusps of the slice (certified isolating boxes in (rho2, rho3)):\n\n",
            dv.poly.num_terms(),
            dv.poly.degree().unwrap_or(0),
            dv.factors.len(),
            s_poly.num_terms()
        );
        for p in &pts {
            match p.kind {
                SingularKind::Cusp => {
                    let r2 = sqrt_box(&p.x, 20);
                    let r3 = sqrt_box(&p.y, 20);
                    md += &format!("- rho2 in [{:.6}, {:.6}], rho3 in [{:.6}, {:.6}]\n", r2.0.to_f64(), r2.1.to_f64(), r3.0.to_f64(), r3.1.to_f64());
                    cusps.push(((r2.0.to_f64() + r2.1.to_f64()) / 2.0, (r3.0.to_f64() + r3.1.to_f64()) / 2.0));
                }
                SingularKind::Undecided => undecided += 1,
                _ => {}
            }
        }
        if undecided > 0 {
            md += &format!("- {undecided} singular point(s) whose kind was not decided\n");
        }
        // The CAD of the slice with a certified count per cell.
        let sys = dkp_system(design, om);
        let spec = crate::cad::SliceSpec { design: design.clone(), ..crate::cad::SliceSpec::rho1(om, three.clone()) };
        let file = format!("slice_rho1_3_om{}.svg", om.number());
        let cad_line = match crate::cad::decompose(&spec, &s_poly) {
            Ok(mut cad) => {
                cad.count(&sys, &crate::solve::SolveOptions::default(), 3);
                let und = cad.undecided().len();
                let mut by_count = std::collections::BTreeMap::new();
                for r in &cad.regions {
                    *by_count.entry(r.count).or_insert(0usize) += 1;
                }
                let regions = by_count.iter().map(|(k, v)| format!("{v} region(s) with {k} poses")).collect::<Vec<_>>().join(", ");
                let caption = format!("{om}: slice rho1 = 3, CAD cells by certified pose count, DV curve, cusps (certified boxes)");
                crate::cad::plot::plot_slice_marked(&cad, &out.join(&file), &cusps, &caption)?;
                format!(
                    "CAD of the slice in [0.01, 6]^2: {} critical values, {} cells ({} with an undecided count), {} adjacencies; {regions}; inconsistencies: {}.",
                    cad.critical.len(),
                    cad.cells.len(),
                    und,
                    cad.adjacencies.len(),
                    cad.inconsistencies.len()
                )
            }
            Err(e) => return Err(format!("CAD of the slice failed: {e}")),
        };
        md += &format!("\n{cad_line}\n\nThe figure fills every cell of this decomposition with the colour of its certified count (0, 4 or 8 poses; undecided cells would be ringed), drawn between the exact sections of the DV curve over each sector; the crosses are the cusps above.\n\n");
        md += &format!("![{om} joint-space slice rho1 = 3]({file})\n\n");
        summary.push(format!("{om}: {} cusps, {}", cusps.len(), cad_line.split(';').next().unwrap_or("")));
    }
    Ok((md, summary.join("; ")))
}

/// z-slices drawn per OM in the aspects figure.
const ASPECT_SLICES: usize = 8;

fn aspects_section(design: &Design, out: &Path) -> Result<(String, String), String> {
    use crate::workspace::aspects::{aspect_cover, AspectGrid};
    let mut md = String::new();
    let mut summary = Vec::new();
    for om in Om::ALL {
        let sys = dkp_system(design, om);
        // The default grid of the aspects module (rho_i <= 6, so |z| <= 7).
        // depth 1 keeps the demo within a minute; `rps3 aspects` refines further.
        let grid = AspectGrid { depth: 1, ..AspectGrid::default() };
        let c = aspect_cover(&sys, &grid);
        let signs = c.classes.iter().any(|k| k.det_a_sign > 0) as usize + c.classes.iter().any(|k| k.det_a_sign < 0) as usize;
        md += &format!(
            "**{om}**: certified cover of (z, q2, q3), |z| <= {}, grid {} x {} x {} (adaptive): {} cells in the chart, {} certified (det A enclosed away from 0), {} undecided ({:.1}%). **Proven by this grid: at least {signs} aspects** (certified cells of both signs; opposite signs cannot be joined inside the chart without crossing det A = 0). Connected sets of certified cells: {} with det A < 0, {} with det A > 0 (they may join through undecided cells, so the grid alone bounds nothing from above).\n\n",
            grid.z_max, grid.nz, grid.nq, grid.nq, c.cells_total, c.cells_certified, c.cells_undecided, 100.0 * c.undecided_fraction, c.components[0], c.components[1]
        );
        let file = format!("aspects_om{}.svg", om.number());
        super::aspects_plot::plot_aspect_slices_svg(&out.join(&file), om, &c, ASPECT_SLICES)?;
        md += &format!("![{om}: aspects, {ASPECT_SLICES} slices z = const of the certified cover]({file})\n\n");
        if !design.is_unit() {
            md += &format!("**{om}, beyond the grid**: the wall and chart certificates are built for g = h = 1 only; for this design nothing beyond the grid's lower bound ({signs}) is proven.\n\n");
            summary.push(format!("{om}: at least {signs} aspects (grid; walls for g = h = 1 only), figure {file}"));
            continue;
        }
        // The wall certificate of the mode (produced and checked here; a few seconds) and the
        // committed chart certificate's upper bound (checked by the tests and `rps3 aspects
        // --upper-bound`; up to a minute, so not re-run here).
        let (wall, pair, chart_cert) = match om {
            Om::One => (crate::workspace::separation::om1_p1_p4_certificate(), "P1 | P4", include_str!("../../certs/aspects_om1_chart.json")),
            Om::Two => (crate::workspace::separation::om2_p5_p8_certificate(), "P5 | P8", include_str!("../../certs/aspects_om2_chart.json")),
        };
        // the claim of the committed certificate (embedded at build time; its check is in the tests)
        let upper = serde_json::from_str::<serde_json::Value>(chart_cert).ok().and_then(|v| v["claim"]["at_most"].as_u64()).unwrap_or(0);
        let checked = wall.and_then(|c| crate::verify::path::verify(&c).map_err(|e| e.to_string()));
        // OM1: the aspect wall certificate (the blob and the three strips along the chart
        // boundary; produced and checked now, 0.2 s) raises the lower bound to 10.
        let walls = if om == Om::One {
            crate::workspace::aspect_walls::om1_aspect_walls_certificate().and_then(|c| crate::verify::aspect_walls::verify(&c).map_err(|e| e.to_string()))
        } else {
            Err(String::new())
        };
        let bound = match (&checked, &walls) {
            (Ok(_), Ok(_)) => {
                md += &format!(
                    "**{om}, beyond the grid**: the aspect wall certificate (`rps3 aspects --om 1 --walls certs/aspect_walls_om1.json`, produced and checked now) proves **at least 10 aspects in the paper's chart**: besides P1's component and the blob around P4 (the wall P1 | P4), three strips along the positive arcs of the chart boundary (z < 0) are components of det A > 0 of their own, and the mirror images of all five are components of det A < 0. The committed chart certificate proves at most {upper}. {} In the pose space (q ~ -q, the chart boundary glued antipodally; where the robot moves) the same certificate proves at least 4 and, with the chart's exact count and its pose join across the boundary, at most 4: **exactly 4 components of non-singular poses**.\n\n",
                    if upper == 10 { "So **exactly 10** in the chart; the paper's two per mode is refuted." } else { "So the chart count is not closed here." }
                );
                if upper == 10 { "exactly 10 in the chart, exactly 4 in the pose space".to_string() } else { format!("at least 10 (walls), at most {upper} (chart certificate)") }
            }
            (Ok(_), _) => {
                let n = om.number();
                md += &format!(
                    "**{om}, beyond the grid**: the wall certificate ({pair}, produced and checked now: `rps3 path --om {n} --via {} --prove-separated`) proves **at least 4 aspects** (two components of det A > 0 and their mirror images); the committed chart certificate `certs/aspects_om{n}_chart.json` (`rps3 aspects --om {n} --upper-bound certs/aspects_om{n}_chart.json`) proves at most {upper}. {}\n\n",
                    pair.replace(" | ", ","),
                    if upper == 4 { "So **exactly 4**: the paper's two aspects per operation mode are two per sign. The chart boundary q1 = 0 of OM2 is singular (det A = q1 Ghat), so the pose space (q ~ -q) has exactly 4 components as well.".to_string() } else { format!("So between 4 and {upper}; the paper's two per mode is refuted.") }
                );
                if upper == 4 { "exactly 4 with the chart certificate".to_string() } else { format!("at least 4 (wall), at most {upper} (chart certificate)") }
            }
            (Err(e), _) => {
                md += &format!("**{om}**: the wall certificate was not accepted: {e}\n\n");
                format!("at least {signs}")
            }
        };
        // The proven aspects drawn: the chart certificate's classes (checked here) on slices.
        let cfile = format!("aspects_om{}_classes.svg", om.number());
        let classes = serde_json::from_str::<serde_json::Value>(chart_cert).map_err(|e| e.to_string()).and_then(|v| {
            let loc = super::aspect_classes_plot::ClassLocator::new(&v, om)?;
            let zs: &[f64] = if om == Om::One { &[3.0, 1.0, 0.3, 0.05, -0.05, -0.3, -1.0, -2.88] } else { &[3.04, 2.0, 1.0, 0.3, -0.3, -1.0, -2.0, -3.42] };
            super::aspect_classes_plot::plot_class_slices_svg(&out.join(&cfile), &loc, zs, 160, &super::aspect_classes_plot::named_markers(om))
        });
        match classes {
            Ok(()) => md += &format!("![{om}: the proven aspects, one colour per class of the checked chart certificate]({cfile})\n\n"),
            Err(e) => md += &format!("({om}: the class figure was not drawn: {e})\n\n"),
        }
        summary.push(format!("{om}: {bound} aspects, figures {file}, {cfile}"));
    }
    Ok((md, summary.join("; ")))
}

fn basic_regions_section(design: &Design, out: &Path) -> Result<(String, String), String> {
    use crate::workspace::slice::workspace_slice_with;
    let mut md = String::from("The slice z = 3 of the workspace (chart coordinate from N) cut by det A = 0 and by the characteristic surfaces (preimages of the DV), as computed by `rps3 workspace-slice` (grid signs of D and of the DV; a certified DKP count at one sample per region).\n\n");
    let mut summary = Vec::new();
    for om in Om::ALL {
        let sys = dkp_system(design, om);
        let n = 160;
        let dv = crate::cad::dvcache::proven_dv(design, om).map_err(|e| format!("{om}: {e}"))?;
        let s = workspace_slice_with(&sys, &dv.dv.poly, 3.0, n, n * n / 2000 + 3);
        let file = format!("workspace_z3_om{}.svg", om.number());
        crate::workspace::plot::plot_slice(&s, &out.join(&file))?;
        let mut by = std::collections::BTreeMap::new();
        for r in &s.regions {
            *by.entry((r.det_a_sign, r.dkp_poses)).or_insert(0usize) += 1;
        }
        let list = by
            .iter()
            .map(|((sg, p), k)| {
                format!("{k} with det A {} and {}", if *sg > 0 { "> 0" } else { "< 0" }, p.map(|p| format!("{p} DKP poses")).unwrap_or("an undecided count".into()))
            })
            .collect::<Vec<_>>()
            .join(", ");
        md += &format!("**{om}**: {} basic regions on a {n} x {n} grid: {list}.\n\n![{om} workspace slice z = 3]({file})\n\n", s.regions.len());
        let eight = by.iter().filter(|((sg, p), _)| *sg > 0 && *p == Some(8)).map(|(_, k)| k).sum::<usize>();
        let four = by.iter().filter(|((sg, p), _)| *sg > 0 && *p == Some(4)).map(|(_, k)| k).sum::<usize>();
        summary.push(format!("{om}: det A > 0 regions with 8 poses: {eight}, with 4: {four}"));
    }
    md += "The paper (Fig. 'Slice of an aspect for z = 3 and det A > 0'): three basic regions from basic components with 8 DKP solutions, joined by one from a component with 4. The regions above come from a grid (a plot-level decomposition, not a certified CAD); each region's count is a certified solve at its sample.\n\n";
    // Certified regions (OM2; OM1 takes about 45 s, see docs/workspace.md): cells of the
    // stereographic chart with the exact D_s and K_s of one certified sign.
    let om = Om::Two;
    let z0 = rug::Rational::from(3);
    let certified = if !design.is_unit() {
        Err("the demo computes them for g = h = 1 only (other designs: `rps3 workspace-slice --om 2 --z 3 --certified --n 256 --g G --h H`, up to a minute)".to_string())
    } else {
        Ok(())
    }
    .and_then(|_| {
        let n = 256;
        let (cert, regions, cells) = crate::workspace::slice_cert::slice_certificate(design, om, &z0, n, 4)?;
        let file = "workspace_z3_om2_certified.svg";
        crate::workspace::slice::plot_certified_regions(&out.join(file), om, &z0, &regions, &cells, n)?;
        let cert_file = "workspace_slice_z3_om2.json";
        crate::cert::write_json_atomic(&out.join(cert_file), &cert)?;
        // the checker's word, from the file as written
        let verdict = crate::verify::verify_file(&out.join(cert_file)).map_err(|e| format!("the slice certificate does not verify: {e}"))?;
        Ok((cert, file, cert_file, verdict))
    });
    match certified {
        Ok((cert, file, cert_file, verdict)) => {
            let mut by = std::collections::BTreeMap::new();
            for r in &cert.regions {
                *by.entry((r.det_a_sign, r.poses)).or_insert(0usize) += 1;
            }
            let list = by.iter().map(|((sg, p), k)| format!("{k} with det A {} and {p} poses", if *sg > 0 { "> 0" } else { "< 0" })).collect::<Vec<_>>().join(", ");
            let groups = cert
                .claim
                .aspect_groups
                .iter()
                .map(|g| {
                    let mut c: Vec<usize> = g.iter().map(|&i| cert.regions[i].poses).collect();
                    c.sort_unstable_by(|a, b| b.cmp(a));
                    format!("det A {} 0: {c:?}", if cert.regions[g[0]].det_a_sign > 0 { ">" } else { "<" })
                })
                .collect::<Vec<_>>()
                .join("; ");
            let sign = |x: i8| if x > 0 { "> 0" } else { "< 0" };
            let stars = cert
                .claim
                .separating_stars
                .iter()
                .map(|st| format!("det A {}, K_s {}: the half-axis to ({}, {})", sign(st.class[0]), sign(st.class[1]), st.ray[0], st.ray[1]))
                .collect::<Vec<_>>()
                .join("; ");
            // the paper's picture: one aspect of det A > 0 with three 8-pose regions and a 4-pose
            // one, every listed region in a basic region of its own
            let shown = cert.claim.basic_regions_at_least == cert.regions.len()
                && cert.claim.aspect_groups.iter().any(|g| {
                    let count = |p: usize| g.iter().filter(|&&i| cert.regions[i].poses == p && cert.regions[i].det_a_sign > 0).count();
                    count(8) >= 3 && count(4) >= 1
                });
            let picture = if shown {
                "So the paper's picture (three 8-pose basic regions joined by a 4-pose one, det A > 0) is proven."
            } else {
                "The paper's picture (three distinct 8-pose basic regions in one aspect with a 4-pose one) is not what these certified regions prove."
            };
            md += &format!(
                "**{om}, certified** ([{cert_file}]({cert_file}), `rps3 workspace-slice --om 2 --z 3 --certified --n 256 --out FILE`, checked by `rps3 verify`): the exact characteristic curve K_s of the slice (degree {}; DV(rho^2) (1 + m)^(4d) = c D_s^2 K_s checked exactly), the regions of a 256 x 256 grid of cells of the stereographic chart on which D_s and K_s have certified signs, each with its DKP certificate: {list}. They lie in **at least {} distinct basic regions** (regions of one class of signs are apart when their flood fills never meet or when they lie in different sectors of a star of three rays that the class cannot cross: D_s and K_s are invariant under the rotation by 120 degrees and no point of the half-axis has the class's signs; here {stars}), and joins with det A of one sign put them in these aspects: {groups}. {picture} Not claimed: that no thin basic region hides in the uncertified cells near the curves. The checker: {verdict}\n\n![{om} certified regions of the slice z = 3]({file})\n\n",
                crate::poly::parse_poly(&cert.characteristic, &["s", "t"]).ok().and_then(|p| p.degree()).unwrap_or(0),
                cert.claim.basic_regions_at_least
            );
            let eight = by.iter().filter(|((sg, p), _)| *sg > 0 && *p == 8).map(|(_, k)| k).sum::<usize>();
            let four = by.iter().filter(|((sg, p), _)| *sg > 0 && *p == 4).map(|(_, k)| k).sum::<usize>();
            summary.push(format!("{om} certified: det A > 0 regions with 8 poses: {eight}, with 4: {four}; at least {} distinct basic regions", cert.claim.basic_regions_at_least));
        }
        Err(e) => md += &format!("({om}: the certified regions were not computed: {e})\n\n"),
    }
    Ok((md, summary.join("; ")))
}

/// A trajectory of section 7 with its f64 samples (s, det A, rho), for section 8.
type PlannedPath = (crate::workspace::path::PathPlan, Vec<(f64, f64, [f64; 3])>);

fn paths_section(out: &Path, certs: &mut Vec<CertCheck>, planned: &mut Vec<PlannedPath>) -> Result<(String, String), String> {
    use crate::workspace::path::{parse_waypoint, plan_path, PathOptions};
    let mut md = String::new();
    let mut summary = Vec::new();
    for (om, via) in [(Om::One, "P1,P2,P3,P1"), (Om::Two, "P5,P6,P7,P5")] {
        let specs = via.split(',').map(|s| parse_waypoint(om, s)).collect::<Result<Vec<_>, _>>()?;
        let plan = plan_path(&Design::unit(), om, &specs, &PathOptions::default()).map_err(|e| format!("{om} path {via}: {e:?}"))?;
        let cert = plan.certificate();
        let rel = format!("certs/path_om{}.json", om.number());
        crate::cert::write_json_atomic(&out.join(&rel), &cert)?;
        let samples = plan.samples(200);
        let prefix = out.join(format!("path_om{}", om.number()));
        crate::workspace::plot::plot_path(&plan, &samples, &prefix)?;
        let inserted = plan.waypoints.iter().filter(|w| w.inserted).count();
        md += &format!(
            "**{om}**, cycle {via}: det A {} on every segment, {} waypoints ({} detour point(s) inserted), {} segments.\n\n- certificate {}\n\n![det A along the {om} path](path_om{n}_det.svg)\n![joint-space image of the {om} path](path_om{n}_joints.svg)\n\n",
            if plan.sign > 0 { "> 0" } else { "< 0" },
            plan.waypoints.len(),
            inserted,
            plan.segments.len(),
            verify_rel(out, &rel, certs),
            n = om.number()
        );
        summary.push(format!("{om} {via}: certified, {inserted} detour(s)"));
        planned.push((plan, samples));
    }
    Ok((md, summary.join("; ")))
}

/// The paper's last figure: each trajectory's joint-space loops with the cusp curves around
/// them (the certified cusp tubes, `report::cusp_curves::certified_cusp_curves`).
fn cusp_curves_section(out: &Path, planned: &[PlannedPath]) -> Result<(String, String), String> {
    use super::cusp_curves::{certified_cusp_curves, encircled, joint_loops, plot_cusp_curves_svg};
    if planned.is_empty() {
        return Err("no certified trajectory from section 7".into());
    }
    let mut md = "The image in joint space of each certified trajectory of section 7. All named poses of a cycle are solutions of the same DKP, so the image is made of closed **loops**, one per leg (P1 -> P2, P2 -> P3, ...). Cusp curves: the **certified cusp tubes** of `certs/cusp_tubes_om{1,2}.json*` (`rps3 cusps --tubes`, schema `rps3/cusp-tubes/1`, verified by the independent checker as the report is built: its summary opens each mode below): chains of boxes in which a Krawczyk test with rho1^2 as an interval parameter proves, for every rho1 of the box, a real pose with det A = 0 whose fibre has a solution of multiplicity >= 3, continuous along the chain; drawn through the boxes' centres. **Goes around**: the signed count of crossings of a curve with the cone from the loop's centroid over the loop (its linking number), computed in f64 on the plotted samples: a figure-level statement, not a certificate.\n\n".to_string();
    let mut summary = Vec::new();
    for (plan, samples) in planned {
        let om = plan.om;
        let loops = joint_loops(plan, samples);
        let (lo, hi) = loops.iter().flat_map(|l| l.points.iter()).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[0]), b.max(p[0])));
        if !lo.is_finite() {
            return Err(format!("{om}: the trajectory has no joint-space samples"));
        }
        let (curves, tube_summary) = certified_cusp_curves(om)?;
        let hits = encircled(&loops, &curves);
        let file = format!("cusp_curves_om{}.svg", om.number());
        plot_cusp_curves_svg(&out.join(&file), om, &loops, &curves, 0.5)?;
        let mut all: Vec<usize> = hits.iter().flatten().map(|h| h.0).collect();
        all.sort_unstable();
        all.dedup();
        md += &format!(
            "**{om}**: {tube_summary}; the cycle (rho1 in [{lo:.3}, {hi:.3}]) goes around **{} distinct cusp curve(s)**.\n\n| loop | rho1 range | closure gap | cusp curves it goes around (tube: count) |\n|---|---|---|---|\n",
            all.len()
        );
        let rho1_range = |pts: &[[f64; 3]]| pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[0]), b.max(p[0])));
        for (l, h) in loops.iter().zip(&hits) {
            let (la, lb) = rho1_range(&l.points);
            let list = h
                .iter()
                .map(|&(k, n)| {
                    let (a, b) = rho1_range(&curves.polylines[k]);
                    // The count is a linking number when the curve leaves the loop's rho1 slab on both sides.
                    let kind = if a < la && b > lb { "through the slab" } else { "ends inside the slab: a crossing count" };
                    format!("#{k}: {n:+} (curve rho1 {a:.3}..{b:.3}, {kind})")
                })
                .collect::<Vec<_>>()
                .join("; ");
            md += &format!("| {} -> {} | {la:.3}..{lb:.3} | {:.1e} | {} |\n", l.from, l.to, l.closure_gap, if list.is_empty() { "none".into() } else { list });
        }
        md += &format!("\n![{om}: trajectories in joint space with the cusp curves]({file})\n\n");
        summary.push(format!("{om}: the loops go around {} cusp curve(s), figure {file}", all.len()));
    }
    md += "The paper: the projection of each cycle onto the joint space encloses three curves of cusps.\n";
    Ok((md, summary.join("; ")))
}

/// Number of sections of the report.
pub const SECTIONS: usize = 8;

/// Runs the demo into `out` (created if needed).
pub fn run_demo(out: &Path) -> Result<DemoReport, String> {
    run_demo_with(out, &Design::unit(), &mut |_, _| {})
}

/// [`run_demo`], calling `on_section(k, title)` as section k (1-based, of [`SECTIONS`]) starts
/// (the CLI shows it as progress).
pub fn run_demo_with(out: &Path, design: &Design, on_section: &mut dyn FnMut(usize, &str)) -> Result<DemoReport, String> {
    let t_all = Instant::now();
    std::fs::create_dir_all(out.join("certs")).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut certs = Vec::new();
    let mut sections = Vec::new();
    let mut started = 0;
    let mut begin = |title: &'static str| {
        started += 1;
        on_section(started, title);
        (title, Instant::now())
    };

    let (title, t) = begin("The model and S_OM (crate::robot)");
    sections.push(section(title, t, model_section(design)));

    let (title, t) = begin("Table 1 with certificates (crate::solve, crate::verify)");
    let (t1_section, t1) = if !design.is_unit() {
        (section(title, t, table1_design_section(design, out, &mut certs)), Vec::new())
    } else {
        match table1_section(out, &mut certs) {
            Ok((md, s, t1)) => (section(title, t, Ok((md, s))), t1),
            Err(e) => (section(title, t, Err(e)), Vec::new()),
        }
    };
    sections.push(t1_section);

    let (title, t) = begin("Singularity curves at z = 3");
    sections.push(section(title, t, singularity_section(design, out, &t1)));

    let (title, t) = begin("Joint-space slice rho1 = 3: DV, cusps, CAD (crate::elim, crate::cad)");
    sections.push(section(title, t, slice_section(design, out)));

    let (title, t) = begin("Aspects (crate::workspace::aspects)");
    sections.push(section(title, t, aspects_section(design, out)));

    let (title, t) = begin("Basic regions of the workspace slice z = 3 (crate::workspace::slice)");
    sections.push(section(title, t, basic_regions_section(design, out)));

    let (title, t) = begin("Non-singular assembly-mode changing trajectories (crate::workspace::path)");
    let mut planned = Vec::new();
    if design.is_unit() {
        sections.push(section(title, t, paths_section(out, &mut certs, &mut planned)));
    } else {
        sections.push(not_for_design(title, "the cycles P1 -> P2 -> P3 -> P1 and P5 -> P6 -> P7 -> P5 join the paper's named poses of g = h = 1; for another design `rps3 path --g G --h H --via z:q2:q3,...` certifies a given trajectory"));
    }

    let (title, t) = begin("The trajectories in joint space with the cusp curves (the paper's last figure)");
    if design.is_unit() {
        sections.push(section(title, t, cusp_curves_section(out, &planned)));
    } else {
        sections.push(not_for_design(title, "drawn around the cycles of section 7, which exist for g = h = 1 only; `rps3 cusps --curve --g G --h H` prints this design's cusp curves"));
    }
    debug_assert_eq!(sections.len(), SECTIONS);

    let report = DemoReport { out: out.to_path_buf(), design: design.clone(), sections, certs, seconds: t_all.elapsed().as_secs_f64() };
    crate::cert::write_text_atomic(&out.join("report.md"), &markdown(&report))?;
    Ok(report)
}

/// The whole report.md.
pub fn markdown(r: &DemoReport) -> String {
    let mut s = if r.design.is_unit() {
        String::from("# rps3 demo: the 3-RPS paper reproduced (g = h = 1)\n\n")
    } else {
        format!("# rps3 demo: the 3-RPS paper's computations for the design g = {}, h = {}\n\nThe paper is about g = h = 1: its printed numbers do not apply to this design, and no section compares with them.\n\n", r.design.g, r.design.h)
    };
    s += "Generated by `cargo run --release -- demo` (`rps3 demo --out DIR`). Every count below is certified by interval branch and bound with Krawczyk boxes, and every certificate is re-checked by the independent verifier (`rps3 verify FILE`). Figures are plots unless their caption says otherwise.\n\n";
    s += "## Contents\n\n";
    for (i, sec) in r.sections.iter().enumerate() {
        let state = match &sec.state {
            SectionState::Built => "built".to_string(),
            SectionState::NotBuilt(_) => "**not built yet**".to_string(),
            SectionState::NotForDesign(_) => "not for this design".to_string(),
            SectionState::Failed(_) => "**failed**".to_string(),
        };
        s += &format!("{}. {} ({state})\n", i + 1, sec.title);
    }
    s += "\n";
    for (i, sec) in r.sections.iter().enumerate() {
        s += &format!("## {}. {}\n\n{}\n", i + 1, sec.title, sec.markdown);
    }
    s += "## Certificates\n\n| certificate | verifier |\n|---|---|\n";
    for c in &r.certs {
        s += &format!(
            "| [`{}`]({}) | {} |\n",
            c.rel,
            c.rel,
            match &c.result {
                Ok(m) => format!("valid: {m}"),
                Err(e) => format!("**NOT VALID**: {e}"),
            }
        );
    }
    s += "\nRe-check them yourself: `rps3 verify certs/*.json` in this folder.\n";
    s
}

/// The certified-numbers block of a report.md (between the markers), if present.
pub fn numbers_block(report_md: &str) -> Option<&str> {
    let a = report_md.find(NUMBERS_BEGIN)? + NUMBERS_BEGIN.len();
    let b = report_md[a..].find(NUMBERS_END)? + a;
    Some(report_md[a..b].trim_start_matches('\n'))
}
