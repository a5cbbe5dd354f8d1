//! `rps3 aspects`: the aspects of an operation mode (connected components of det A != 0 in the
//! projection (z, q2, q3), chart fixed), by a certified cover; prints what is proven and what is
//! not (see `workspace::aspects`).
use super::{CliError, CliResult};
use crate::robot::{dkp_system, Design, Om};
use crate::workspace::aspects::{aspect_cover, AspectGrid};
use crate::workspace::lift::lift_f64;

#[derive(clap::Args, Debug)]
pub struct AspectsArgs {
    /// Operation mode: 1 (q1 = 0) or 2 (q4 = 0).
    #[arg(long)]
    pub om: u8,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Largest joint length rho_max: the domain is |z| <= rho_max + h.
    #[arg(long, default_value_t = 6.0)]
    pub rho_max: f64,
    /// Grid cells along z.
    #[arg(long, default_value_t = 112)]
    pub nz: usize,
    /// Grid cells along q2 and along q3.
    #[arg(long, default_value_t = 32)]
    pub nq: usize,
}

#[derive(serde::Serialize)]
struct Sample {
    z: f64,
    /// The three quaternion unknowns of the mode (OM1: q2, q3, q4; OM2: q1, q2, q3).
    q: [f64; 3],
}

#[derive(serde::Serialize)]
struct AspectJson {
    id: usize,
    det_a_sign: i8,
    certified_cells: usize,
    z_range: [f64; 2],
    sample: Sample,
}

#[derive(serde::Serialize)]
struct Proof {
    domain: String,
    method: String,
    cells_in_chart: usize,
    cells_certified: usize,
    cells_undecided: usize,
    undecided_fraction: f64,
    /// Proven lower bound on the number of aspects.
    at_least: usize,
    /// Connected classes of certified cells, per sign.
    certified_classes_negative: usize,
    certified_classes_positive: usize,
    proven: String,
    not_proven: String,
}

#[derive(serde::Serialize)]
struct AspectsJson {
    om: u8,
    aspects: Vec<AspectJson>,
    proof: Proof,
}

pub fn run(a: &AspectsArgs) -> CliResult {
    let om = Om::from_number(a.om).ok_or_else(|| CliError::usage("--om must be 1 or 2"))?;
    if !(a.rho_max.is_finite() && a.rho_max > 0.0 && a.rho_max <= 100.0) {
        return Err(CliError::usage("--rho-max must be in (0, 100]"));
    }
    if a.nz == 0 || a.nq < 2 || a.nz * a.nq * a.nq > 4_000_000 {
        return Err(CliError::usage("--nz >= 1, --nq >= 2 and nz * nq^2 <= 4e6"));
    }
    let design = Design::unit();
    let sys = dkp_system(&design, om);
    let grid = AspectGrid { z_max: a.rho_max + design.h.to_f64(), nz: a.nz, nq: a.nq };
    let cover = aspect_cover(&sys, &grid);
    let has = |s: i8| cover.classes.iter().any(|c| c.det_a_sign == s);
    let at_least = has(1) as usize + has(-1) as usize;
    let aspects = cover
        .classes
        .iter()
        .map(|c| {
            let u = lift_f64(om, &c.sample).unwrap_or([f64::NAN; 4]);
            AspectJson { id: c.id, det_a_sign: c.det_a_sign, certified_cells: c.cells, z_range: c.z_range, sample: Sample { z: u[0], q: [u[1], u[2], u[3]] } }
        })
        .collect();
    let chart = if om == Om::One { "q4" } else { "q1" };
    let [neg, pos] = cover.components;
    let proof = Proof {
        domain: format!("|z| <= {} (rho_i <= {} gives |z| <= rho + h), q2^2 + q3^2 < 1 ({chart} > 0; the chart boundary {chart} = 0 is excluded)", grid.z_max, a.rho_max),
        method: format!("uniform grid {}x{}x{} of the box; det A enclosed on each lifted cell (f64 intervals, natural and centred forms); certified cells of one sign sharing a face that meets the open disk are joined", a.nz, a.nq, a.nq),
        cells_in_chart: cover.cells_total,
        cells_certified: cover.cells_certified,
        cells_undecided: cover.cells_undecided,
        undecided_fraction: cover.undecided_fraction,
        at_least,
        certified_classes_negative: neg,
        certified_classes_positive: pos,
        proven: format!(
            "at least {at_least} aspects (certified cells of {} sign(s); opposite signs cannot be joined inside the chart without det A = 0); the certified cells of sign - form {neg} connected set(s), those of sign + form {pos}",
            at_least
        ),
        not_proven: "that no other component lies entirely in the undecided cells (near det A = 0 or the chart boundary), and whether classes of one sign join through undecided cells; so 'at most' is not proven".into(),
    };
    let out = AspectsJson { om: om.number(), aspects, proof };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).unwrap_or_default());
    } else {
        println!("OM{}: {} certified class(es) of det A != 0 ({neg} with det A < 0, {pos} with det A > 0)", out.om, out.aspects.len());
        for s in &out.aspects {
            println!(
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
        println!("domain: {}", out.proof.domain);
        println!("undecided: {} of {} chart cells ({:.2}%)", out.proof.cells_undecided, out.proof.cells_in_chart, 100.0 * out.proof.undecided_fraction);
        println!("proven: {}", out.proof.proven);
        println!("not proven: {}", out.proof.not_proven);
    }
    Ok(super::exit::OK)
}
