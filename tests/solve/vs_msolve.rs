//! Agreement with an independent method: msolve's pose counts (tests/data, produced by
//! scripts/xcheck with msolve 0.10.1) on 402 joint positions, both operation modes.
use rps3::robot::{dkp_system, parse_positive_rational, Design, Om};
use rps3::solve::{solve_with_system, SolveOptions, Status};
use rayon::prelude::*;

#[test]
fn counts_agree_with_msolve_on_402_points() {
    let text = include_str!("../data/dkp_msolve_counts.csv");
    let rows: Vec<Vec<String>> = text.lines().skip(1).map(|l| l.split(',').map(str::to_string).collect()).collect();
    assert!(rows.len() >= 400);
    let systems = [dkp_system(&Design::unit(), Om::One), dkp_system(&Design::unit(), Om::Two)];
    let opts = SolveOptions::default();
    let mismatches: Vec<String> = rows
        .par_iter()
        .flat_map_iter(|r| {
            let rho = [parse_positive_rational(&r[0]).unwrap(), parse_positive_rational(&r[1]).unwrap(), parse_positive_rational(&r[2]).unwrap()];
            let mut bad = Vec::new();
            for (k, sys) in systems.iter().enumerate() {
                let want: usize = r[3 + k].parse().unwrap();
                let o = solve_with_system(sys, &rho, &opts);
                match o.status {
                    Status::Certified if o.real_solutions / 2 == want => {}
                    Status::Certified => bad.push(format!("{:?} OM{}: rps3 {} msolve {}", r, k + 1, o.real_solutions / 2, want)),
                    Status::Undecided { reason } => bad.push(format!("{:?} OM{}: undecided ({reason})", r, k + 1)),
                }
            }
            bad
        })
        .collect();
    assert!(mismatches.is_empty(), "{} disagreements:\n{}", mismatches.len(), mismatches.join("\n"));
}
