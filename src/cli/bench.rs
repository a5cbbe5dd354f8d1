//! `rps3 bench`: wall time of the certified DKP solver per point and operation mode (certificate
//! built and encoded as JSON, not written), on a fixed, reproducible set of joint positions, with
//! the ratio to msolve's ~0.3 s per point and OM (the reference measured for this project, see
//! `docs/performance.md`).
use super::{exit, CliError, CliResult};
use crate::robot::{dkp_system, parse_positive_rational, Design, Om};
use crate::solve::{solve_with_system, SolveOptions, Status};
use rug::Rational;
use std::time::Instant;

/// println! that ignores a closed stdout (`rps3 ... | head`) instead of panicking.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

/// msolve's time per point and operation mode (real root isolation of the same system), seconds.
pub const MSOLVE_SECONDS_PER_POINT_OM: f64 = 0.3;

#[derive(clap::Args, Debug)]
pub struct BenchArgs {
    /// Number of joint positions (fixed seed; the two Table 1 points come first).
    #[arg(long, default_value_t = 200)]
    pub points: usize,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The fixed bench points: the two Table 1 positions, then a fixed LCG in [2.5, 4.5]^3 with two
/// decimals (the same generator as tests/batch/cli.rs).
pub fn bench_points(n: usize) -> Vec<[Rational; 3]> {
    let mut out: Vec<[String; 3]> = vec![
        ["3.90".into(), "3.24".into(), "3.24".into()],
        ["3.79".into(), "3.24".into(), "3.24".into()],
    ];
    let mut x: u64 = 0x2545F4914F6CDD1D;
    let mut next = |lo: u64, span: u64| {
        x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        lo + (x >> 33) % span
    };
    while out.len() < n {
        let v: [u64; 3] = [next(250, 200), next(250, 150), next(250, 150)];
        out.push(v.map(|a| format!("{}.{:02}", a / 100, a % 100)));
    }
    out.truncate(n);
    out.iter()
        .map(|t| std::array::from_fn(|i| parse_positive_rational(&t[i]).unwrap_or_else(|_| Rational::from(3))))
        .collect()
}

#[derive(serde::Serialize)]
struct BenchJson {
    points: usize,
    om_solves: usize,
    certified: usize,
    undecided: usize,
    setup_ms: f64,
    ms_per_point_om: f64,
    ms_per_point_om_by_om: [f64; 2],
    max_ms_point_om: f64,
    msolve_ratio: f64,
}

pub fn run(a: &BenchArgs) -> CliResult {
    if a.points == 0 || a.points > 1_000_000 {
        return Err(CliError::usage("--points must be in 1..=1000000"));
    }
    let t0 = Instant::now();
    let design = Design::unit();
    let systems = [dkp_system(&design, Om::One), dkp_system(&design, Om::Two)];
    let setup_ms = t0.elapsed().as_secs_f64() * 1e3;
    let pts = bench_points(a.points);
    let opts = SolveOptions::default();
    let (mut total, mut by_om, mut worst) = (0.0f64, [0.0f64; 2], 0.0f64);
    let (mut certified, mut undecided) = (0, 0);
    for rho in &pts {
        for (k, sys) in systems.iter().enumerate() {
            let t = Instant::now();
            let out = solve_with_system(sys, rho, &opts);
            let json_len = out.certificate.as_ref().and_then(|c| serde_json::to_string(c).ok()).map(|s| s.len()).unwrap_or(0);
            let dt = t.elapsed().as_secs_f64();
            std::hint::black_box(json_len);
            total += dt;
            by_om[k] += dt;
            worst = worst.max(dt);
            if out.status == Status::Certified {
                certified += 1;
            } else {
                undecided += 1;
            }
        }
    }
    let n = pts.len() as f64;
    let per = total / (2.0 * n);
    let r = BenchJson {
        points: pts.len(),
        om_solves: 2 * pts.len(),
        certified,
        undecided,
        setup_ms,
        ms_per_point_om: per * 1e3,
        ms_per_point_om_by_om: [by_om[0] / n * 1e3, by_om[1] / n * 1e3],
        max_ms_point_om: worst * 1e3,
        msolve_ratio: MSOLVE_SECONDS_PER_POINT_OM / per,
    };
    if a.json {
        say!("{}", serde_json::to_string_pretty(&r).map_err(|e| CliError::invalid(e.to_string()))?);
    } else {
        say!("rps3 bench: {} joint positions x 2 OMs = {} certified solves (certificate built and JSON-encoded), one thread", r.points, r.om_solves);
        say!("  {:.3} ms per point and OM (OM1 {:.3}, OM2 {:.3}; slowest {:.2} ms); {} certified, {} undecided", r.ms_per_point_om, r.ms_per_point_om_by_om[0], r.ms_per_point_om_by_om[1], r.max_ms_point_om, certified, undecided);
        say!("  msolve reference ~{MSOLVE_SECONDS_PER_POINT_OM} s per point and OM: rps3 is {:.0}x faster per solve", r.msolve_ratio);
        say!("  one-off setup (both DKP systems derived from the geometry): {:.1} ms", r.setup_ms);
        say!("  whole process: `time rps3 batch --input pts.csv --out DIR --jobs N` includes start-up, certificate files and summaries; see docs/performance.md");
    }
    Ok(if undecided > 0 { exit::UNDECIDED } else { exit::OK })
}
