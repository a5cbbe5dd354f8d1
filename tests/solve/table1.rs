//! Table 1 of the paper reproduced by the certified solver, with certificates that the
//! independent checker accepts.
use rps3::robot::{parse_positive_rational, Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};
use rug::Rational;

fn rho(a: &str, b: &str, c: &str) -> [Rational; 3] {
    [parse_positive_rational(a).unwrap(), parse_positive_rational(b).unwrap(), parse_positive_rational(c).unwrap()]
}

/// (OM, rho, printed det A > 0 poses as [z, three quaternion unknowns]) from table1.json.
fn table1() -> Vec<(Om, [Rational; 3], Vec<(String, [f64; 4])>)> {
    let v: serde_json::Value = serde_json::from_str(include_str!("../fixtures/table1.json")).unwrap();
    let mut out = Vec::new();
    for (key, om) in [("om1", Om::One), ("om2", Om::Two)] {
        let r: Vec<String> = v[key]["rho"].as_array().unwrap().iter().map(|x| format!("{:.2}", x.as_f64().unwrap())).collect();
        let poses = v[key]["poses"]
            .as_object()
            .unwrap()
            .iter()
            .map(|(name, p)| {
                let a: Vec<f64> = p.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
                (name.clone(), [a[0], a[1], a[2], a[3]])
            })
            .collect();
        out.push((om, rho(&r[0], &r[1], &r[2]), poses));
    }
    out
}

#[test]
fn table1_poses_reproduced_to_printed_digits() {
    for (om, r, printed) in table1() {
        let o = solve_om(&Design::unit(), om, &r, &SolveOptions::default());
        assert_eq!(o.status, Status::Certified);
        assert_eq!(o.real_solutions, 16, "{om:?}: 8 poses expected");
        let positive: Vec<_> = o.poses.iter().filter(|p| p.det_a_sign == Some(1)).collect();
        assert_eq!(positive.len(), 4, "{om:?}: 4 poses with det A > 0");
        for (name, p) in &printed {
            // The paper rounds to two digits, loosely (P6's q2 is printed 0.586 for 0.578): match
            // every coordinate within 0.01.
            let hit = positive.iter().find(|s| (0..4).all(|i| (s.unknowns[i] - p[i]).abs() <= 0.0101));
            assert!(hit.is_some(), "{om:?} {name} {p:?} not among the certified det A > 0 poses");
        }
        // The other four: z about -3 or +2.88 (OM1) / +3.46 (OM2), with det A < 0.
        assert_eq!(o.poses.iter().filter(|p| p.det_a_sign == Some(-1)).count(), 4);
        let cert = o.certificate.expect("certified outcome has a certificate");
        let v = serde_json::to_value(&cert).unwrap();
        let summary = rps3::verify::verify_value(&v).expect("the checker accepts the certificate");
        assert!(summary.contains("16 real solutions"), "{summary}");
    }
}

#[test]
fn committed_certificates_verify() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().map(|x| x == "json").unwrap_or(false) {
            let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
            if v["schema"].as_str().map(|s| s.starts_with("rps3/dkp/")).unwrap_or(false) {
                rps3::verify::verify_value(&v).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
                n += 1;
            }
        }
    }
    assert!(n >= 2, "the Table 1 certificates are in certs/");
}

#[test]
fn committed_table1_certificates_match_a_fresh_solve() {
    // The committed certificates are what the solver produces now (snapshot of the claim and
    // the solution boxes; the tree is checked by `committed_certificates_verify`).
    for (om, r, _) in table1() {
        // certs/dkp_table1_om<k>.json: the four-unknown search (schema 3, `rps3 solve --four-unknowns`)
        let o = solve_om(&Design::unit(), om, &r, &SolveOptions { four_unknowns: true, ..SolveOptions::default() });
        let Some(rps3::cert::DkpCert::Search(fresh)) = o.certificate else { panic!("the four-unknown search writes schema 3") };
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("certs/dkp_table1_om{}.json", om.number()));
        let stored: rps3::cert::DkpCertificate = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(stored.claim, fresh.claim);
        assert_eq!(stored.rho, fresh.rho);
        insta::assert_json_snapshot!(format!("table1_om{}_claim", om.number()), serde_json::json!({
            "om": stored.om, "rho": stored.rho, "claim": stored.claim, "domain": stored.domain,
            "solution_centers": stored.solutions.iter().map(|s| s.center.iter().map(|c| {
                let q: Rational = c.parse().unwrap(); format!("{:.6}", q.to_f64())
            }).collect::<Vec<_>>()).collect::<Vec<_>>(),
        }));
    }
}

#[test]
fn committed_reduced_table1_certificates_match_a_fresh_solve() {
    // certs/dkp_table1_om<k>_reduced.json: the default (reduced, schema 5) solve
    for (om, r, _) in table1() {
        let o = solve_om(&Design::unit(), om, &r, &SolveOptions::default());
        let Some(rps3::cert::DkpCert::Reduced(fresh)) = o.certificate else { panic!("the default solve writes the reduced schema") };
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("certs/dkp_table1_om{}_reduced.json", om.number()));
        let stored: rps3::cert::ReducedDkpCertificate = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(stored, fresh, "{}: regenerate with rps3 solve --cert", path.display());
        assert_eq!(stored.claim.real_solutions, 16);
        let line = stored.line_solutions.as_ref().expect("rho2 = rho3: the line W = 0");
        // two poses of each OM have w = 0 (P3, P4 / P7, P8 and their mirror images): 2 roots
        // of the line, and one 2D box for the other 8 real solutions (P1, P2 / P5, P6)
        assert_eq!((stored.solutions.len(), line.len()), (1, 2));
    }
}
