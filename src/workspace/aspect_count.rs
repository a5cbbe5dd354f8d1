//! The proven count of aspects of one operation mode in the paper's chart: the lower bound from
//! the certified grid cover (both signs) and the wall certificates (two components of det A > 0
//! and their mirror images), the upper bound from a checked chart certificate, and what each
//! rests on (`rps3 aspects` prints this; the upper bound is checked by the caller).

use super::aspects::{aspect_cover, AspectGrid};
use super::lift::lift_f64;
use crate::robot::{dkp_system, Design, Om};
use crate::verify::VerifyError;

#[derive(serde::Serialize)]
pub struct Sample {
    pub z: f64,
    /// The three quaternion unknowns of the mode (OM1: q2, q3, q4; OM2: q1, q2, q3).
    pub q: [f64; 3],
}

#[derive(serde::Serialize)]
pub struct AspectJson {
    pub id: usize,
    pub det_a_sign: i8,
    pub certified_cells: usize,
    pub z_range: [f64; 2],
    pub sample: Sample,
}

#[derive(serde::Serialize)]
pub struct Proof {
    pub domain: String,
    pub method: String,
    pub cells_in_chart: usize,
    pub cells_certified: usize,
    pub cells_undecided: usize,
    pub undecided_fraction: f64,
    /// Proven lower bound on the number of aspects.
    pub at_least: usize,
    /// Connected classes of certified cells, per sign.
    pub certified_classes_negative: usize,
    pub certified_classes_positive: usize,
    /// Pairs of classes joined by a certified path (with --join).
    pub joined_by_certified_paths: Vec<(usize, usize)>,
    /// Connected sets after joining: classes of certified cells glued by certified paths.
    pub connected_sets_negative: usize,
    pub connected_sets_positive: usize,
    /// The checker's summary of the wall certificate (OM1: P4's component of det A > 0 is not
    /// P1's; OM2: P8's is not P5's), when it verified.
    pub separation: Option<String>,
    /// One witness pose per proven aspect (with the wall: P1, P4, resp. P5, P8, and their mirror
    /// images).
    pub witnesses: Vec<Witness>,
    /// With --upper-bound: the checker's summary of the chart certificate and its bound.
    pub upper_bound: Option<String>,
    pub at_most: Option<usize>,
    /// Set when the proven bounds meet.
    pub exactly: Option<usize>,
    /// The space `at_least`, `at_most` and `exactly` are about: "chart" or "pose".
    pub space: String,
    /// The proven bounds in each space, with what they rest on.
    pub chart: SpaceBounds,
    pub pose: SpaceBounds,
    /// One line: both spaces' bounds.
    pub spaces: String,
    pub proven: String,
    pub not_proven: String,
}

/// Proven bounds on the number of connected components of {det A != 0} in one space.
#[derive(serde::Serialize, Clone)]
pub struct SpaceBounds {
    pub at_least: usize,
    pub at_most: Option<usize>,
    /// Set when the bounds meet.
    pub exactly: Option<usize>,
    /// What the bounds rest on.
    pub because: String,
}

impl SpaceBounds {
    fn new(at_least: usize, at_most: Option<usize>, because: String) -> SpaceBounds {
        SpaceBounds { at_least, at_most, exactly: at_most.filter(|&m| m == at_least), because }
    }
    fn text(&self) -> String {
        match (self.exactly, self.at_most) {
            (Some(n), _) => format!("exactly {n}"),
            (None, Some(m)) => format!("{} to {m}", self.at_least),
            (None, None) => format!("at least {}", self.at_least),
        }
    }
}

#[derive(serde::Serialize)]
pub struct Witness {
    pub name: String,
    pub det_a_sign: i8,
    pub sample: Sample,
}

#[derive(serde::Serialize)]
pub struct NamedJson {
    pub name: &'static str,
    /// The printed Table 1 values (z, q2, q3) in the projection.
    pub proj: [f64; 3],
    /// Certified class holding it (None: undecided cell).
    pub aspect: Option<usize>,
}

#[derive(serde::Serialize)]
pub struct AspectsJson {
    pub om: u8,
    pub g: String,
    pub h: String,
    pub aspects: Vec<AspectJson>,
    pub named_poses: Vec<NamedJson>,
    pub proof: Proof,
}


/// The aspects report of `om` for `design`: the grid cover over `grid` (|z| <= grid.z_max, from
/// leg lengths up to `rho_max`), `join` of its largest classes glued by certified paths, the
/// walls, and `upper` (the checker's summary and bound of a chart certificate of the same mode
/// and design, if any).
#[allow(clippy::too_many_arguments)]
pub fn aspect_count(design: &Design, om: Om, grid: &AspectGrid, rho_max: f64, join: usize, upper: Option<(String, usize)>, pose_space: bool) -> AspectsJson {
    let sys = dkp_system(design, om);
    let cover = aspect_cover(&sys, &grid);
    let has = |s: i8| cover.classes.iter().any(|c| c.det_a_sign == s);
    let signs_seen = has(1) as usize + has(-1) as usize;
    let mut at_least = signs_seen;
    // The walls: OM1, around P4 (P1 | P4); OM2, the graph wall through the singular
    // half-circles (P5 | P8). Each separates two components of det A > 0; the mirror
    // ((z, q2, q3) -> (-z, -q2, q3) in OM1, (z, q2, q3) -> (-z, q2, -q3) in OM2) maps D to -D
    // (checked by the checker), so the images are two components of det A < 0.
    let (cert, pair) = match om {
        Om::One => (crate::workspace::separation::om1_p1_p4_certificate(), ["P1", "P4"]),
        Om::Two => (crate::workspace::separation::om2_p5_p8_certificate(), ["P5", "P8"]),
    };
    // The walls are certificates of the paper's design: for another design no wall is claimed.
    let separation = if design.is_unit() { cert.ok().and_then(|c| crate::verify::path::verify(&c).ok()) } else { None };
    let mirror = |p: [f64; 3]| if om == Om::One { [-p[0], -p[1], p[2]] } else { [-p[0], p[1], -p[2]] };
    let mut witnesses = Vec::new();
    if separation.is_some() {
        at_least = at_least.max(4);
        for name in pair {
            if let Ok(np) = crate::workspace::named::resolve(design, om, name) {
                let p = np.proj();
                for (label, sign, q) in [(name.to_string(), 1i8, p), (format!("mirror of {name}"), -1, mirror(p))] {
                    let u = lift_f64(om, &q).unwrap_or([f64::NAN; 4]);
                    witnesses.push(Witness { name: label, det_a_sign: sign, sample: Sample { z: u[0], q: [u[1], u[2], u[3]] } });
                }
            }
        }
    }
    // OM1: the aspect wall certificate (the blob, the three strips along the chart boundary and
    // their mirror images): at least 10 in the chart, at least 4 in the pose space.
    let walls_cert = if om == Om::One && design.is_unit() { crate::workspace::aspect_walls::om1_aspect_walls_certificate().ok() } else { None };
    let walls = walls_cert.as_ref().and_then(|c| crate::verify::aspect_walls::verify(c).ok());
    if let (Some(_), Some(c)) = (&walls, &walls_cert) {
        at_least = at_least.max(crate::verify::aspect_walls::CHART_AT_LEAST);
        // One witness per strip and its mirror image (the certificate's exact poses).
        let num = |x: &serde_json::Value| x.as_str().and_then(|t| t.parse::<rug::Rational>().ok()).map_or(f64::NAN, |r| r.to_f64());
        for (k, p) in c["witnesses"]["sectors"].as_array().into_iter().flatten().enumerate() {
            let u: Vec<f64> = (0..4).map(|i| num(&p[i])).collect();
            let deg = 120 * k;
            witnesses.push(Witness { name: format!("strip at {deg} degrees (z < 0)"), det_a_sign: 1, sample: Sample { z: u[0], q: [u[1], u[2], u[3]] } });
            witnesses.push(Witness { name: format!("mirror of the strip at {deg} degrees"), det_a_sign: -1, sample: Sample { z: -u[0], q: [-u[1], u[2], u[3]] } });
        }
    }
    let aspects = cover
        .classes
        .iter()
        .map(|c| {
            let u = lift_f64(om, &c.sample).unwrap_or([f64::NAN; 4]);
            AspectJson { id: c.id, det_a_sign: c.det_a_sign, certified_cells: c.cells, z_range: c.z_range, sample: Sample { z: u[0], q: [u[1], u[2], u[3]] } }
        })
        .collect();
    let (groups, joined) = if join > 0 {
        crate::workspace::aspects::join_classes_by_paths(&sys, &cover, join)
    } else {
        ((0..cover.classes.len()).map(|c| vec![c]).collect(), Vec::new())
    };
    let sets = |s: i8| groups.iter().filter(|g| cover.classes[g[0]].det_a_sign == s).count();
    let (sets_neg, sets_pos) = (sets(-1), sets(1));
    let chart = if om == Om::One { "q4" } else { "q1" };
    let [neg, pos] = cover.components;
    let chart_bounds = SpaceBounds::new(
        at_least,
        upper.as_ref().map(|u| u.1),
        format!(
            "lower bound: {}; upper bound: {}",
            match (&walls, &separation) {
                (Some(_), _) => "the aspect wall certificate (rps3/aspects/walls/1: the blob, three strips along the chart boundary, their mirror images)",
                (None, Some(_)) => "the wall certificate and its mirror image",
                _ => "the signs seen on certified cells",
            },
            if upper.is_some() { "the chart certificate (rps3/aspects/2)" } else { "none (give --upper-bound)" }
        ),
    );
    // The pose space: a pose is q up to sign. OM2's chart boundary q1 = 0 is singular (D = q1
    // Ghat, checked by the separation checker), so a non-singular path stays in one hemisphere:
    // pose components = chart components. OM1: the boundary q4 = 0 is glued antipodally; every
    // pose component holds a chart component, so the chart's upper bound holds for poses; the
    // lower bound 4 is the aspect wall certificate's.
    let pose_bounds = match om {
        Om::Two => SpaceBounds::new(
            chart_bounds.at_least,
            chart_bounds.at_most,
            "OM2's chart boundary q1 = 0 is singular (det A = q1 Ghat modulo N, exact), so a non-singular path of poses stays in one hemisphere and the pose components are the chart's".into(),
        ),
        Om::One => {
            let chart_exact = walls.is_some() && upper.as_ref().is_some_and(|u| u.1 == crate::verify::aspect_walls::CHART_AT_LEAST);
            let at_most = if chart_exact { Some(crate::verify::aspect_walls::POSE_AT_MOST_GIVEN_CHART_EXACT) } else { upper.as_ref().map(|u| u.1) };
            SpaceBounds::new(
                if walls.is_some() { crate::verify::aspect_walls::POSE_AT_LEAST } else if separation.is_some() { 3 } else { 1 },
                at_most,
                format!(
                    "lower bound: {}; upper bound: {}",
                    if walls.is_some() { "the aspect wall certificate (the component with z > 0, its mirror image, the blob, its mirror image; the set Y of the strips and the antipodes of all but the mirrored strips has det A <= 0 on its boundary)" } else if separation.is_some() { "the blob, its mirror image and the rest" } else { "det A != 0 somewhere" },
                    if chart_exact {
                        "the chart has exactly 10 components, one per witness; the certified pose join (one chord across the chart boundary q4 = 0), its rotations by 120 and 240 degrees and their mirror images glue the three strips of each sign to the component outside the walls of the other sign"
                    } else if upper.is_some() {
                        "every pose component holds a component of the chart, so the chart's upper bound holds"
                    } else {
                        "none (give --upper-bound)"
                    }
                ),
            )
        }
    };
    let selected = if pose_space { pose_bounds.clone() } else { chart_bounds.clone() };
    let spaces = format!(
        "OM{}: {} aspect(s) in the paper's chart ({} > 0); {} component(s) of non-singular poses in the pose space (q ~ -q, where the robot moves)",
        om.number(),
        chart_bounds.text(),
        if om == Om::One { "q4" } else { "q1" },
        pose_bounds.text()
    );
    let proof = Proof {
        domain: format!("|z| <= {} (rho_i <= {} gives |z| <= rho + h), q2^2 + q3^2 < 1 ({chart} > 0; the chart boundary {chart} = 0 is excluded)", grid.z_max, rho_max),
        method: format!("grid {}x{}x{} of the box, each cell bisected adaptively up to {} times per axis ({} interval evaluations); det A enclosed on each lifted cell (f64 intervals, natural and centred forms); certified cells of one sign sharing a face that meets the open disk are joined", grid.nz, grid.nq, grid.nq, grid.depth, cover.evaluations),
        cells_in_chart: cover.cells_total,
        cells_certified: cover.cells_certified,
        cells_undecided: cover.cells_undecided,
        undecided_fraction: cover.undecided_fraction,
        at_least: selected.at_least,
        certified_classes_negative: neg,
        certified_classes_positive: pos,
        joined_by_certified_paths: joined.clone(),
        connected_sets_negative: sets_neg,
        connected_sets_positive: sets_pos,
        separation: separation.clone(),
        witnesses,
        upper_bound: upper.as_ref().map(|u| u.0.clone()),
        at_most: selected.at_most,
        exactly: selected.exactly,
        space: if pose_space { "pose".into() } else { "chart".into() },
        chart: chart_bounds,
        pose: pose_bounds,
        spaces,
        proven: format!(
            "{}{}at least {at_least} aspects (certified cells of {signs_seen} sign(s); opposite signs cannot be joined inside the chart without det A = 0); the certified cells of sign - form {neg} connected set(s), those of sign + form {pos}; after joining by {} certified path(s): {sets_neg} and {sets_pos}",
            match &upper {
                Some((_, n)) if *n == at_least => format!("exactly {n} aspects in the paper's chart (the chart certificate's upper bound meets the lower bound); "),
                Some((_, n)) => format!("at most {n} aspects in the paper's chart (chart certificate); "),
                None => String::new(),
            },
            match (&separation, om) {
                _ if walls.is_some() => "aspect wall certificate (the blob around the disk centre and three strips along the positive arcs of the chart boundary with z < 0 are components of det A > 0 of their own, besides the one with z > 0; their mirror images (z, q2, q3) -> (-z, -q2, q3) are components of det A < 0): ",
                (None, _) => "",
                (Some(_), Om::One) => "wall certificate (no path of poses from P4 to P1 avoids det A = 0; P4's component of det A > 0 is not P1's, and their mirror images (z, q2, q3) -> (-z, -q2, q3) are two components of det A < 0): ",
                (Some(_), Om::Two) => "wall certificate (no path of poses from P8 to P5 avoids det A = 0; P8's component of det A > 0 is not P5's, and their mirror images (z, q2, q3) -> (-z, q2, -q3) are two components of det A < 0): ",
            },
            joined.len()
        ),
        not_proven: if upper.is_some() {
            format!(
                "by the grid cover: whether its classes of one sign join through undecided cells (the upper bound comes from the chart certificate instead){}",
                if separation.is_some() { "; the paper's count of 2 per mode is refuted by the wall" } else { "" }
            )
        } else {
            format!(
                "an upper bound (give --upper-bound certs/aspects_om{}_chart.json): the grid cover alone does not exclude components inside its undecided cells, nor classes of one sign joined through them{}",
                om.number(),
                if separation.is_some() { " (the paper's count of 2 per mode is refuted by the wall)" } else { "" }
            )
        },
    };
    let named_poses = crate::workspace::named::TABLE1
        .iter()
        .filter(|p| p.om == om && design.is_unit()) // Table 1 is the paper's robot's
        .map(|p| {
            let proj = crate::workspace::lift::project(om, &p.unknowns);
            NamedJson { name: p.name, proj, aspect: cover.locate(&proj) }
        })
        .collect();
    AspectsJson { om: om.number(), g: design.g.to_string(), h: design.h.to_string(), aspects, named_poses, proof }
}

/// The upper bound of an `rps3/aspects/2` certificate, paired with the lower bound of `design`
/// and `om` only when the file is about exactly that design and mode (read strictly; the
/// checker then rebuilds the model from the same g, h and om): its summary and bound.
pub fn checked_upper_bound(path: &std::path::Path, design: &Design, om: Om) -> Result<(String, usize), VerifyError> {
    use crate::verify::input;
    let err = |e: VerifyError| match e {
        VerifyError::Malformed(m) => VerifyError::Malformed(format!("{}: {m}", path.display())),
        VerifyError::Invalid(m) => VerifyError::Invalid(format!("{}: invalid: {m}", path.display())),
    };
    let v = input::read_certificate(path).map_err(err)?;
    let file_om = input::read_om(&v, "om").map_err(err)?;
    let file_design = input::read_design(&v).map_err(err)?;
    if file_om != om || file_design != *design {
        return Err(VerifyError::Malformed(format!(
            "{} is a certificate of OM{} with {}, not of OM{} with {} (the lower bound it would be paired with)",
            path.display(),
            file_om.number(),
            input::design_text(&file_design),
            om.number(),
            input::design_text(design)
        )));
    }
    let (summary, rep) = crate::verify::aspects::verify_cube_report(&v).map_err(err)?;
    Ok((summary, rep.classes.len()))
}

impl AspectsJson {
    /// The text `rps3 aspects` prints: the classes, the named poses, and what is proven and not.
    pub fn text_report(&self, design: &Design) -> String {
        use std::fmt::Write;
        let mut out = String::new();
        let (neg, pos) = (self.proof.certified_classes_negative, self.proof.certified_classes_positive);
        let _ = writeln!(out, "OM{}: {} certified class(es) of det A != 0 ({neg} with det A < 0, {pos} with det A > 0)", self.om, self.aspects.len());
        if !design.is_unit() {
            let _ = writeln!(out, "design g = {}, h = {}: the walls (lower bound 4) are proven for g = h = 1 only; here the lower bound is the signs seen", design.g, design.h);
        }
        let big = self.aspects.first().map_or(0, |a| a.certified_cells) / 50;
        let small = self.aspects.iter().filter(|s| s.certified_cells < big).count();
        for s in self.aspects.iter().filter(|s| s.certified_cells >= big) {
            let _ = writeln!(
                out,
                "  aspect {}: det A {} , {} certified cells, z in [{:.2}, {:.2}], sample z = {:.3}, q = ({:.3}, {:.3}, {:.3})",
                s.id,
                if s.det_a_sign > 0 { "> 0" } else { "< 0" },
                s.certified_cells,
                s.z_range[0],
                s.z_range[1],
                s.sample.z,
                s.sample.q[0],
                s.sample.q[1],
                s.sample.q[2]
            );
        }
        if small > 0 {
            let _ = writeln!(out, "  ... and {small} smaller certified classes (under 2% of the largest; --json lists all)");
        }
        for n in &self.named_poses {
            let _ = writeln!(out, "  {} (printed Table 1 values) lies in {}", n.name, n.aspect.map_or("an undecided cell".to_string(), |k| format!("certified class {k}")));
        }
        let _ = writeln!(out, "domain: {}", self.proof.domain);
        let _ = writeln!(out, "undecided: {} of {} chart cells ({:.2}%)", self.proof.cells_undecided, self.proof.cells_in_chart, 100.0 * self.proof.undecided_fraction);
        if let Some(sep) = &self.proof.separation {
            let _ = writeln!(out, "wall: {sep}");
        }
        if let Some(up) = &self.proof.upper_bound {
            let _ = writeln!(out, "upper bound: {up}");
        }
        let _ = writeln!(out, "proven: {}", self.proof.proven);
        let _ = writeln!(out, "{}", self.proof.spaces);
        let _ = writeln!(out, "not proven: {}", self.proof.not_proven);
        out
    }
}
