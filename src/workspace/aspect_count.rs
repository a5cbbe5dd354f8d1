//! The proven count of aspects of one operation mode in the paper's chart: the lower bound from
//! the certified grid cover (both signs) and the wall certificates (two components of det A > 0
//! and their mirror images), the upper bound from a checked chart certificate, and what each
//! rests on (`rps3 aspects` prints this; the upper bound is checked by the caller).

use super::aspects::{aspect_cover, AspectGrid};
use super::lift::lift_f64;
use crate::robot::{dkp_system, Design, Om};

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
    pub proven: String,
    pub not_proven: String,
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
pub fn aspect_count(design: &Design, om: Om, grid: &AspectGrid, rho_max: f64, join: usize, upper: Option<(String, usize)>) -> AspectsJson {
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
    let proof = Proof {
        domain: format!("|z| <= {} (rho_i <= {} gives |z| <= rho + h), q2^2 + q3^2 < 1 ({chart} > 0; the chart boundary {chart} = 0 is excluded)", grid.z_max, rho_max),
        method: format!("grid {}x{}x{} of the box, each cell bisected adaptively up to {} times per axis ({} interval evaluations); det A enclosed on each lifted cell (f64 intervals, natural and centred forms); certified cells of one sign sharing a face that meets the open disk are joined", grid.nz, grid.nq, grid.nq, grid.depth, cover.evaluations),
        cells_in_chart: cover.cells_total,
        cells_certified: cover.cells_certified,
        cells_undecided: cover.cells_undecided,
        undecided_fraction: cover.undecided_fraction,
        at_least,
        certified_classes_negative: neg,
        certified_classes_positive: pos,
        joined_by_certified_paths: joined.clone(),
        connected_sets_negative: sets_neg,
        connected_sets_positive: sets_pos,
        separation: separation.clone(),
        witnesses,
        upper_bound: upper.as_ref().map(|u| u.0.clone()),
        at_most: upper.as_ref().map(|u| u.1),
        exactly: upper.as_ref().filter(|u| u.1 == at_least).map(|u| u.1),
        proven: format!(
            "{}{}at least {at_least} aspects (certified cells of {signs_seen} sign(s); opposite signs cannot be joined inside the chart without det A = 0); the certified cells of sign - form {neg} connected set(s), those of sign + form {pos}; after joining by {} certified path(s): {sets_neg} and {sets_pos}",
            match &upper {
                Some((_, n)) if *n == at_least => format!("exactly {n} aspects in the paper's chart (the chart certificate's upper bound meets the lower bound); "),
                Some((_, n)) => format!("at most {n} aspects in the paper's chart (chart certificate); "),
                None => String::new(),
            },
            match (&separation, om) {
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
