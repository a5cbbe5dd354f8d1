//! The paper's named poses P1..P8 (Table 1), recomputed: the printed values are only used to pick,
//! among the certified DKP solutions at the Table 1 joint position, the pose nearest to them.

use super::lift::{project, Proj};
use crate::robot::{Design, Om};
use crate::solve::{solve_om, SolveOptions, Status};
use rug::Rational;

/// One printed row of Table 1: name, mode, joint lengths (as printed), unknowns (as printed).
pub struct PrintedPose {
    pub name: &'static str,
    pub om: Om,
    pub rho: [&'static str; 3],
    pub unknowns: [f64; 4],
}

/// Table 1 of the paper, det A > 0 poses, as printed (rounded); unknowns (z, q2, q3, q4) in OM1,
/// (z, q1, q2, q3) in OM2.
pub const TABLE1: [PrintedPose; 8] = [
    PrintedPose { name: "P1", om: Om::One, rho: ["3.90", "3.24", "3.24"], unknowns: [3.01, -0.34, -0.94, 0.06] },
    PrintedPose { name: "P2", om: Om::One, rho: ["3.90", "3.24", "3.24"], unknowns: [3.01, -0.34, 0.94, 0.06] },
    PrintedPose { name: "P3", om: Om::One, rho: ["3.90", "3.24", "3.24"], unknowns: [3.0, 0.85, 0.0, 0.53] },
    PrintedPose { name: "P4", om: Om::One, rho: ["3.90", "3.24", "3.24"], unknowns: [-2.88, -0.35, 0.0, 0.93] },
    PrintedPose { name: "P5", om: Om::Two, rho: ["3.79", "3.24", "3.24"], unknowns: [3.04, 0.35, -0.58, -0.74] },
    PrintedPose { name: "P6", om: Om::Two, rho: ["3.79", "3.24", "3.24"], unknowns: [3.04, 0.35, 0.586, -0.74] },
    PrintedPose { name: "P7", om: Om::Two, rho: ["3.79", "3.24", "3.24"], unknowns: [3.0, 0.24, 0.0, 0.97] },
    PrintedPose { name: "P8", om: Om::Two, rho: ["3.79", "3.24", "3.24"], unknowns: [-3.42, 0.98, 0.0, 0.19] },
];

/// A named pose recomputed by the certified solver.
#[derive(Clone, Debug)]
pub struct NamedPose {
    pub name: String,
    pub om: Om,
    pub rho: [Rational; 3],
    /// Unknowns of the solver's pose (chart representative, f64 centre of its Krawczyk box).
    pub unknowns: [f64; 4],
    /// Distance (max norm over the unknowns) to the printed values.
    pub distance_to_printed: f64,
}

pub fn printed(name: &str) -> Option<&'static PrintedPose> {
    TABLE1.iter().find(|p| p.name.eq_ignore_ascii_case(name))
}

/// The joint lengths of a printed row, exactly.
pub fn printed_rho(p: &PrintedPose) -> [Rational; 3] {
    p.rho.map(|s| crate::robot::parse_positive_rational(s).expect("Table 1 lengths are valid"))
}

/// Recomputes the named pose: certified solve at the Table 1 joint position, then the
/// det A > 0 pose nearest to the printed values. Errors: unknown name, wrong mode, solver
/// undecided, no det A > 0 pose within 0.05 of the printed values.
pub fn resolve(design: &Design, om: Om, name: &str) -> Result<NamedPose, String> {
    let p = printed(name).ok_or_else(|| format!("unknown pose name '{name}' (known: P1..P8)"))?;
    if p.om != om {
        return Err(format!("{} is a pose of OM{}, not of OM{}", p.name, p.om.number(), om.number()));
    }
    let rho = printed_rho(p);
    let out = solve_om(design, om, &rho, &SolveOptions::default());
    if let Status::Undecided { reason } = &out.status {
        return Err(format!("the DKP solve at the Table 1 joint position was undecided: {reason}"));
    }
    let mut best: Option<([f64; 4], f64)> = None;
    for s in out.poses.iter().filter(|s| s.det_a_sign == Some(1)) {
        let d = (0..4).map(|k| (s.unknowns[k] - p.unknowns[k]).abs()).fold(0.0, f64::max);
        if best.map_or(true, |(_, bd)| d < bd) {
            best = Some((s.unknowns, d));
        }
    }
    match best {
        Some((u, d)) if d <= 0.05 => {
            Ok(NamedPose { name: p.name.to_string(), om, rho, unknowns: u, distance_to_printed: d })
        }
        _ => Err(format!("no certified det A > 0 pose near the printed {}", p.name)),
    }
}

impl NamedPose {
    pub fn proj(&self) -> Proj {
        project(self.om, &self.unknowns)
    }
}
