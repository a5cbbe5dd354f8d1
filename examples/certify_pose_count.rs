//! Certify the pose count of one joint position with the library, and check the certificate the
//! way a third party would:
//!
//! `cargo run --release --example certify_pose_count -- 3.90 3.24 3.24`
//!
//! For each operation mode: the solver's certified count and poses, then the certificate
//! serialized to JSON, read back, and re-checked by the independent verifier (`rps3::verify`,
//! which re-evaluates every box with its own exact arithmetic).
use rps3::robot::{parse_positive_rational, Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let texts: Vec<&str> = if args.len() == 3 { args.iter().map(|s| s.as_str()).collect() } else { vec!["3.90", "3.24", "3.24"] };
    let mut rho = Vec::new();
    for t in &texts {
        match parse_positive_rational(t) {
            Ok(r) => rho.push(r),
            Err(e) => {
                eprintln!("error: {t}: {e}");
                std::process::exit(2);
            }
        }
    }
    let rho: [rug::Rational; 3] = [rho[0].clone(), rho[1].clone(), rho[2].clone()];
    for om in Om::ALL {
        let out = solve_om(&Design::unit(), om, &rho, &SolveOptions::default());
        if let Status::Undecided { reason } = &out.status {
            println!("OM{}: undecided ({reason})", om.number());
            continue;
        }
        println!("OM{}: {} poses ({} real solutions)", om.number(), out.poses.len(), out.real_solutions);
        for p in &out.poses {
            println!("  z = {:+.6}, q = ({:+.6}, {:+.6}, {:+.6}, {:+.6}), det A sign {:?}", p.unknowns[0], p.quaternion[0], p.quaternion[1], p.quaternion[2], p.quaternion[3], p.det_a_sign);
        }
        let Some(cert) = &out.certificate else {
            // No pose: the proof is that two legs cannot close (schema rps3/reach/1).
            println!("  no DKP certificate (reach proof: {})", out.reach.is_some());
            continue;
        };
        let json = match cert {
            rps3::cert::DkpCert::Search(c) => serde_json::to_value(c),
            rps3::cert::DkpCert::Reduced(c) => serde_json::to_value(c),
        }
        .expect("a certificate serializes");
        match rps3::verify::verify_value(&json) {
            Ok(summary) => println!("  certificate {} re-checked: {summary}", cert.schema()),
            Err(e) => {
                println!("  certificate refused: {e}");
                std::process::exit(1);
            }
        }
    }
}
