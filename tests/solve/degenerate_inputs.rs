//! Degenerate joint positions: exactly on the discriminant variety (rational points of
//! tests/data/dv_om*_u.txt, u = rho^2), next to it, tiny lengths, the serial singularity
//! rho_i = 0 (rejected as input) and the border of the reachable set. The solver may say
//! undecided (exit 3), but whenever it answers (exit 0) its certificate must pass the independent
//! checker and certify exactly the input (rho, g, h, om): never a wrong count.
//!
//! The DV points were found by fixing rho2, rho3 rational and factoring the DV polynomial in u1
//! over Q (sympy); each is re-checked here: the DV polynomial vanishes exactly at u = rho^2.
use rps3::poly::parse_poly;
use rug::Rational;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const TIMEOUT: Duration = Duration::from_secs(120);

/// Runs `rps3 solve` with a time limit; returns (exit code, stdout, stderr, certificate path).
fn solve(rho: &str, om: u8) -> (i32, String, String, Option<serde_json::Value>) {
    let dir = tempfile::tempdir().unwrap();
    let cert = dir.path().join("c.json");
    let mut child = Command::new(env!("CARGO_BIN_EXE_rps3"))
        .args(["solve", "--rho", rho, "--om", &om.to_string(), "--cert", cert.to_str().unwrap()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if t0.elapsed() > TIMEOUT {
            let _ = child.kill();
            panic!("rps3 solve --rho {rho} --om {om} took more than {TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let out = child.wait_with_output().unwrap();
    let c = std::fs::read_to_string(&cert).ok().map(|t| serde_json::from_str(&t).unwrap());
    (
        status.code().expect("signal"),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        c,
    )
}

fn q(s: &str) -> Rational {
    rps3::robot::parse_positive_rational(s).unwrap()
}

/// The solver's answer at rho is undecided, or certified with a certificate for exactly this
/// input that the independent checker accepts. Returns the certified pose count, if any.
fn never_wrong(rho: &str, om: u8) -> Option<i64> {
    let (code, out, err, cert) = solve(rho, om);
    assert!(!err.contains("panicked"), "rho {rho} om {om}: {err}");
    match code {
        3 => {
            assert!(!out.contains("certified;"), "undecided but printed a certified count: {out}");
            None
        }
        0 => {
            let c = cert.unwrap_or_else(|| panic!("rho {rho} om {om}: certified without a certificate: {out}"));
            let summary = rps3::verify::verify_value(&c).unwrap_or_else(|e| panic!("rho {rho} om {om}: certificate rejected: {e}"));
            let want: Vec<Rational> = rho.split(',').map(q).collect();
            let got: Vec<Rational> = c["rho"].as_array().unwrap().iter().map(|s| q(s.as_str().unwrap())).collect();
            assert_eq!(got, want, "certificate for another rho");
            assert_eq!(c["om"].as_u64(), Some(om as u64));
            assert_eq!((q(c["g"].as_str().unwrap()), q(c["h"].as_str().unwrap())), (Rational::from(1), Rational::from(1)));
            let poses = c["claim"]["poses"].as_i64().unwrap();
            assert!(out.contains(&format!("OM{om}: {poses} poses")), "printed count differs from the certificate ({summary}): {out}");
            Some(poses)
        }
        other => panic!("rho {rho} om {om}: exit {other}: {err}"),
    }
}

/// The DV polynomial of `om` (in u = rho^2) vanishes exactly at rho.
fn on_dv(rho: [i64; 3], rho_den: [i64; 3], om: u8) -> bool {
    let path = format!("{}/tests/data/dv_om{om}_u.txt", env!("CARGO_MANIFEST_DIR"));
    let p = parse_poly(std::fs::read_to_string(path).unwrap().trim(), &["u1", "u2", "u3"]).unwrap();
    let u: Vec<Rational> = (0..3).map(|i| Rational::from((rho[i] * rho[i], rho_den[i] * rho_den[i]))).collect();
    p.eval(&u) == 0
}

#[test]
fn dv_points_are_exactly_on_the_dv() {
    assert!(on_dv([4, 2, 2], [1, 1, 1], 2));
    assert!(on_dv([1, 2, 2], [1, 1, 1], 2));
    assert!(on_dv([5, 4, 4], [1, 1, 1], 2));
    assert!(on_dv([2, 2, 3], [1, 1, 1], 1));
    assert!(on_dv([5, 4, 4], [1, 1, 1], 1));
    assert!(on_dv([2, 5, 2], [1, 2, 1], 1));
    assert!(!on_dv([39, 324, 324], [10, 100, 100], 1), "Table 1 point is generic");
}

#[test]
fn om2_on_the_quartic_factor_4_2_2() {
    never_wrong("4,2,2", 2);
}
#[test]
#[ignore = "slow: ~40 s, the solver exhausts its box budget and says undecided"]
fn om2_on_the_dv_1_2_2() {
    never_wrong("1,2,2", 2);
}
#[test]
#[ignore = "slow: ~40 s, the solver exhausts its box budget and says undecided"]
fn om2_on_the_sextic_factor_5_4_4() {
    never_wrong("5,4,4", 2);
}
#[test]
fn om1_on_the_dv_2_2_3() {
    never_wrong("2,2,3", 1);
}
#[test]
fn om1_on_the_dv_5_4_4() {
    never_wrong("5,4,4", 1);
}
#[test]
fn om1_on_the_dv_2_5over2_2() {
    never_wrong("2,5/2,2", 1);
}
#[test]
fn om2_next_to_the_dv() {
    // 1e-9 off the quartic factor: generic, but the solutions are nearly double.
    never_wrong("4.000000001,2,2", 2);
}
#[test]
fn om1_next_to_the_dv() {
    never_wrong("2,2,3.000000001", 1);
}
/// Near the OM2 cusp of the slice rho1 = 3 (`rps3 cusps --om 2 --rho1 3`: rho2 = 4.24264...,
/// rho3 = 3; 4.242640687 is 3 sqrt 2 to 9 decimals).
#[test]
#[ignore = "slow: ~40 s, undecided"]
fn om2_near_a_cusp() {
    never_wrong("3,4.242640687,3", 2);
}
#[test]
fn om1_near_the_om2_cusp_is_generic() {
    never_wrong("3,4.242640687,3", 1);
}
#[test]
fn tiny_lengths() {
    // The platform is almost on the base: what is certified must verify.
    never_wrong("0.001,0.001,0.001", 1);
    never_wrong("0.001,0.001,0.001", 2);
}
#[test]
fn serial_singularity_rho_zero_is_rejected() {
    let (code, _o, err, cert) = solve("0,3.24,3.24", 1);
    assert_eq!(code, 2, "{err}");
    assert!(cert.is_none());
    assert!(err.contains("rho1") && !err.contains("panicked"), "{err}");
}
#[test]
fn beyond_the_reachable_set_is_zero_poses() {
    // One leg much longer than the others plus both circumradii: no pose (|A1 - B1| <= g + h +
    // ... is violated); the count must be a certified 0 or undecided.
    if let Some(n) = never_wrong("20,1,1", 1) {
        assert_eq!(n, 0, "rho1 = 20 with rho2 = rho3 = 1 cannot be reached");
    }
}
#[test]
#[ignore = "slow: ~40 s, the solver exhausts its box budget and says undecided"]
fn border_of_the_reachable_set_om1_2_1_2() {
    // (2, 1, 2) lies on both DVs (rational point found by factoring).
    assert!(on_dv([2, 1, 2], [1, 1, 1], 1) && on_dv([2, 1, 2], [1, 1, 1], 2));
    never_wrong("2,1,2", 1);
    never_wrong("2,1,2", 2);
}
