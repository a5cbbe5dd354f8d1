//! Issue 16 for the DKP, any design (g, h): rps3's certified pose counts against msolve's on
//! tests/data/designs_msolve.csv (12 designs, computed by scripts/xcheck/msolve_designs.py from
//! its own derivation of the equations), every certificate re-checked by `verify_value`; the
//! ratio law (only h/g matters up to scale); bad designs on the command line.
use rayon::prelude::*;
use rps3::robot::{parse_positive_rational, Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};
use rug::Rational;
use std::collections::BTreeSet;

struct Row {
    design: Design,
    rho: [Rational; 3],
    /// msolve's poses in OM1, OM2.
    msolve: [usize; 2],
    line: String,
}

fn rows() -> Vec<Row> {
    let text = include_str!("../data/designs_msolve.csv");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("g,h,rho1,rho2,rho3,om1,om2"));
    lines
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            assert_eq!(c.len(), 7, "{l}");
            let q = |k: usize| parse_positive_rational(c[k]).unwrap_or_else(|e| panic!("{l}: {e}"));
            Row {
                design: Design::new(q(0), q(1)).unwrap(),
                rho: [q(2), q(3), q(4)],
                msolve: [c[5].parse().unwrap(), c[6].parse().unwrap()],
                line: l.to_string(),
            }
        })
        .collect()
}

/// rps3's certified pose count and how many poses have det A > 0 (None when some sign is not
/// decided); None when undecided.
fn certified_poses(design: &Design, om: Om, rho: &[Rational; 3]) -> Option<(usize, Option<usize>)> {
    let o = solve_om(design, om, rho, &SolveOptions::default());
    let signs: Option<Vec<i8>> = o.poses.iter().map(|p| p.det_a_sign).collect();
    let positive = signs.map(|s| s.iter().filter(|&&x| x > 0).count());
    matches!(o.status, Status::Certified).then_some((o.real_solutions / 2, positive))
}

/// Solves one mode and, when certified, checks its certificate with the independent checker:
/// accepted, for this design and mode, with the same count. Returns the count (None: undecided).
fn solve_and_verify(row: &Row, om: Om) -> Option<usize> {
    let o = solve_om(&row.design, om, &row.rho, &SolveOptions::default());
    if !matches!(o.status, Status::Certified) {
        return None;
    }
    let cert = match (&o.certificate, &o.reach) {
        (Some(c), _) => serde_json::to_value(c).unwrap(),
        (None, Some(r)) => serde_json::to_value(r).unwrap(),
        (None, None) => panic!("{} OM{}: certified without a certificate", row.line, om.number()),
    };
    let summary = rps3::verify::verify_value(&cert).unwrap_or_else(|e| panic!("{} OM{}: certificate refused: {e}", row.line, om.number()));
    let design = format!("g = {}, h = {}", row.design.g, row.design.h);
    for want in [design, format!("OM{}", om.number()), format!("{} poses", o.real_solutions / 2)] {
        assert!(summary.contains(&want), "{} : summary {summary:?} does not state {want:?}", row.line);
    }
    Some(o.real_solutions / 2)
}

#[test]
fn certified_counts_agree_with_msolve_on_many_designs() {
    let rows = rows();
    let designs: BTreeSet<(String, String)> = rows.iter().map(|r| (r.design.g.to_string(), r.design.h.to_string())).collect();
    assert!(rows.len() >= 200 && designs.len() >= 10, "{} rows, {} designs", rows.len(), designs.len());
    assert!(designs.iter().filter(|(g, _)| g != "1").count() >= 2, "designs with g != 1");
    for k in 0..2 {
        for n in [0, 4, 8] {
            assert!(rows.iter().any(|r| r.msolve[k] == n), "no row with {n} poses in OM{}", k + 1);
        }
    }
    // (row, mode, rps3's count or None)
    let results: Vec<(usize, usize, Option<usize>)> = (0..rows.len() * 2)
        .into_par_iter()
        .map(|i| (i / 2, i % 2, solve_and_verify(&rows[i / 2], Om::ALL[i % 2])))
        .collect();
    let undecided: Vec<String> = results.iter().filter(|r| r.2.is_none()).map(|&(i, k, _)| format!("{} OM{}", rows[i].line, k + 1)).collect();
    let wrong: Vec<String> = results
        .iter()
        .filter_map(|&(i, k, got)| {
            let got = got?;
            (got != rows[i].msolve[k]).then(|| format!("{} OM{}: rps3 {got}, msolve {}", rows[i].line, k + 1, rows[i].msolve[k]))
        })
        .collect();
    eprintln!("{} rows x 2 modes: {} certified, {} undecided {undecided:?}", rows.len(), results.len() - undecided.len(), undecided.len());
    assert!(wrong.is_empty(), "{} certified counts differ from msolve:\n{}", wrong.len(), wrong.join("\n"));
    assert!(undecided.len() * 100 <= results.len() * 3, "more than 3% undecided: {undecided:?}");
}

/// Counts at (g, h, rho) and at (lambda g, lambda h, lambda rho): scaling the robot by lambda maps
/// poses (P, q) to (lambda P, q), and D to lambda^5 D, so the number of poses with det A > 0 is
/// kept too. Checked with lambda = 1/g (the design (1, h/g)) and 7/3.
#[test]
fn only_h_over_g_matters_up_to_scale() {
    let rows = rows();
    let lambdas = |r: &Row| [Rational::from(r.design.g.recip_ref()), Rational::from((7, 3))];
    let compared: Vec<(usize, bool)> = (0..rows.len() * 4)
        .into_par_iter()
        .filter_map(|i| {
            let (r, om, lambda) = (&rows[i / 4], Om::ALL[i % 2], lambdas(&rows[i / 4])[(i / 2) % 2].clone());
            let scaled = Design::new(Rational::from(&r.design.g * &lambda), Rational::from(&r.design.h * &lambda)).unwrap();
            let rho: [Rational; 3] = std::array::from_fn(|k| Rational::from(&r.rho[k] * &lambda));
            let (a, b) = (certified_poses(&r.design, om, &r.rho)?, certified_poses(&scaled, om, &rho)?);
            assert_eq!(a.0, b.0, "{} {om}: {} poses, but {} at g = {}, h = {}, rho scaled by {lambda}", r.line, a.0, b.0, scaled.g, scaled.h);
            if let (Some(pa), Some(pb)) = (a.1, b.1) {
                assert_eq!(pa, pb, "{} {om}: poses with det A > 0 after scaling by {lambda}", r.line);
            }
            Some((i, a.1.is_some() && b.1.is_some()))
        })
        .collect();
    let rescaled = |i: &usize| rows[i / 4].design.g != 1 || (i / 2) % 2 == 1;
    let possible = (0..rows.len() * 4).filter(rescaled).count();
    let done = compared.iter().filter(|(i, _)| rescaled(i)).count();
    let signs = compared.iter().filter(|(i, s)| *s && rescaled(i)).count();
    eprintln!("ratio law: {done} of {possible} rescaled pairs certified on both sides and equal ({signs} with every det A sign decided, equal too)");
    assert!(done * 100 >= possible * 97, "only {done} of {possible} rescaled pairs certified on both sides");
}

/// `rps3 solve` with a design that is not an exact positive rational: exit 2, one line naming it.
#[test]
fn bad_designs_are_refused_with_one_line() {
    for (flag, value) in [("--g", "0"), ("--h", "-1"), ("--g", "nan"), ("--g", "abc"), ("--h", "inf"), ("--g", "-0"), ("--h", "1/0"), ("--g", "")] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
            .args(["solve", "--rho", "3.9,3.24,3.24", flag, value])
            .output()
            .expect("run rps3");
        let err = String::from_utf8_lossy(&out.stderr);
        let what = format!("{flag} {value:?}");
        assert_eq!(out.status.code(), Some(2), "{what}: {err}");
        assert!(out.stdout.is_empty(), "{what}: printed a result");
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(lines.len(), 1, "{what}: {err:?}");
        assert!(lines[0].starts_with(&format!("rps3: error: {flag}:")), "{what}: {:?}", lines[0]);
    }
}

/// A certificate is a claim about its own design: the same file with another g or h is refused.
#[test]
fn a_certificate_does_not_hold_for_another_design() {
    let rows = rows();
    let picked: Vec<&Row> = rows.iter().filter(|r| r.design.g != r.design.h && r.msolve[0] > 0).take(6).collect();
    assert_eq!(picked.len(), 6);
    for r in picked {
        let o = solve_om(&r.design, Om::One, &r.rho, &SolveOptions::default());
        let cert = serde_json::to_value(o.certificate.expect("certified")).unwrap();
        let (g, h) = (r.design.g.to_string(), r.design.h.to_string());
        for (key, value) in [("g", h.clone()), ("h", g.clone()), ("h", format!("{}", Rational::from(&r.design.h * Rational::from((11, 10)))))] {
            let mut bad = cert.clone();
            bad[key] = serde_json::Value::String(value.clone());
            match rps3::verify::verify_value(&bad) {
                Err(rps3::verify::VerifyError::Invalid(_)) => {}
                other => panic!("{} with {key} = {value}: {other:?}", r.line),
            }
        }
    }
}
