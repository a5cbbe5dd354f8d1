//! The demo and its committed report (docs/report/): Table 1 against the paper, the committed
//! numbers are current, the committed certificates verify, and the z = 3 singularity plot has the
//! symmetry the paper's poses show (P1/P2 mirror in q3 for OM1, P5/P6 mirror in q2 for OM2),
//! and the committed figures (docs/report, docs/figures) are byte for byte what the code makes.

use rps3::report::singularity::{singularity_curves, unknowns_at};
use rps3::report::{numbers_block, numbers_markdown, reproduce_table1};
use rps3::robot::{dkp_system, Design, Om};
use std::path::Path;

fn committed() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/report"))
}

#[test]
fn table1_matches_the_paper_and_the_committed_report_is_current() {
    let t = reproduce_table1(None).expect("table 1");
    for o in &t {
        assert!(o.certified, "{}: {:?}", o.om, o.reason);
        // The paper: 8 poses per OM at these joint values, 4 of them with det A > 0.
        assert_eq!((o.real_solutions, o.poses, o.det_pos, o.det_neg), (16, 8, 4, 4), "{}", o.om);
        assert_eq!(o.matched.len(), 4);
        for m in &o.matched {
            // Printed with two decimals (P6's q2 is printed 0.586 for 0.578: the paper's typo).
            let tol = if m.name == "P6" { 0.01 } else { 0.0075 };
            assert!(m.max_diff < tol, "{}: {:?} vs printed {:?}", m.name, m.solved, m.printed);
            assert_eq!(m.det_a_sign, Some(1), "{} must have det A > 0", m.name);
        }
        // Four distinct printed poses match four distinct certified poses.
        for i in 0..4 {
            for j in i + 1..4 {
                assert_ne!(o.matched[i].solved, o.matched[j].solved);
            }
        }
    }
    let md = std::fs::read_to_string(committed().join("report.md")).expect("docs/report/report.md is committed");
    let block = numbers_block(&md).expect("numbers markers in report.md");
    assert_eq!(block, numbers_markdown(&t), "docs/report is stale: run `cargo run --release -- demo --out docs/report`");
}

#[test]
fn committed_report_links_exist_and_certificates_verify() {
    let dir = committed();
    let md = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
    let mut links = 0;
    for part in md.split("](").skip(1) {
        let target = &part[..part.find(')').expect("closing parenthesis")];
        if target.starts_with("http") {
            continue;
        }
        assert!(dir.join(target).exists(), "report.md links to missing {target}");
        links += 1;
    }
    assert!(links >= 6, "figures and certificates are linked");
    for name in ["singularity_z3_om1.svg", "singularity_z3_om2.svg"] {
        let svg = std::fs::read_to_string(dir.join(name)).expect("figure");
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "{name} is a complete SVG");
    }
    for c in ["certs/table1_om1.json", "certs/table1_om2.json"] {
        let r = rps3::verify::verify_file(&dir.join(c));
        assert!(r.as_ref().is_ok_and(|m| m.contains("exactly 16 real solutions")), "{c}: {r:?}");
    }
}

#[test]
fn singularity_plot_has_the_mirror_symmetry_of_the_paper() {
    // OM1: (q2, q3) -> (q2, -q3) maps P1 to P2; OM2: (q2, q3) -> (-q2, q3) maps P5 to P6.
    for om in Om::ALL {
        let sys = dkp_system(&Design::unit(), om);
        let n = 60;
        let h = 2.0 / n as f64;
        let (mut checked, mut pos, mut neg) = (0, 0, 0);
        for i in 0..=n {
            for j in 0..=n {
                let (q2, q3) = (-1.0 + h * i as f64, -1.0 + h * j as f64);
                let (m2, m3) = if om == Om::One { (q2, -q3) } else { (-q2, q3) };
                let (Some(u), Some(v)) = (unknowns_at(om, 3.0, q2, q3), unknowns_at(om, 3.0, m2, m3)) else { continue };
                if let (Some(a), Some(b)) = (sys.det_a_sign_chart(&u), sys.det_a_sign_chart(&v)) {
                    assert_eq!(a, b, "{om}: sign of det A at ({q2}, {q3}) and its mirror");
                    checked += 1;
                    if a > 0 { pos += 1 } else { neg += 1 }
                }
            }
        }
        assert!(checked > 2000 && pos > 100 && neg > 100, "{om}: {checked} {pos} {neg}");
        let c = singularity_curves(&sys, 3.0, 80);
        assert!(!c.segments.is_empty(), "{om}: det A = 0 meets the slice z = 3");
    }
}

#[test]
fn demo_runs_end_to_end() {
    let t = tempfile::tempdir().expect("tempdir");
    let out = t.path().join("r");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_rps3")).args(["demo", "--out", out.to_str().unwrap()]).output().expect("run demo");
    let text = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{text}{}", String::from_utf8_lossy(&o.stderr));
    assert!(text.contains("0 rejected"), "{text}");
    let md = std::fs::read_to_string(out.join("report.md")).expect("report.md");
    let committed_md = std::fs::read_to_string(committed().join("report.md")).expect("committed report.md");
    assert_eq!(numbers_block(&md), numbers_block(&committed_md));
    assert!(out.join("certs/table1_om1.json").exists() && out.join("singularity_z3_om2.svg").exists());
    // The committed report is current: figures byte for byte, report.md line by line (the
    // verifier's leaf counts aside: the solver may change certificate shapes).
    let d = rps3::report::compare_reports(committed(), &out).expect("compare");
    assert!(d.is_current(), "docs/report is stale: run `cargo run --release -- demo --out docs/report`\n{}", d.describe().join("\n"));
    // Section 8: each loop of each cycle goes around a cusp curve, three per OM (the paper).
    for om in ["OM1", "OM2"] {
        assert!(md.contains(&format!("**{om}**: ")) && text.contains(&format!("{om}: the loops go around 3 cusp curve(s)")), "{text}");
    }
    // A bad --out is a one-line usage error.
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_rps3")).args(["demo", "--out", "/proc/none/x"]).output().expect("run demo");
    assert_eq!(o.status.code(), Some(2));
}

/// The commands of the ```sh block of docs/figures/README.md, run into a temporary folder,
/// remake every committed figure of docs/figures byte for byte.
#[test]
fn committed_figures_are_current() {
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/figures"));
    let readme = std::fs::read_to_string(dir.join("README.md")).expect("docs/figures/README.md");
    let block = readme.split("```sh\n").nth(1).and_then(|b| b.split("```").next()).expect("a sh block");
    let t = tempfile::tempdir().expect("tempdir");
    let mut made = Vec::new();
    for line in block.lines().filter(|l| l.starts_with("rps3 ")) {
        let args: Vec<String> = line
            .split_whitespace()
            .skip(1)
            .map(|a| match a.strip_prefix("docs/figures/") {
                Some(rest) => t.path().join(rest).to_string_lossy().into_owned(),
                None => a.to_string(),
            })
            .collect();
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_rps3")).args(&args).output().expect("run rps3");
        assert!(o.status.success(), "{line}: {}", String::from_utf8_lossy(&o.stderr));
        made.push(line.to_string());
    }
    assert!(made.len() >= 6, "{made:?}");
    let mut compared = 0;
    for e in std::fs::read_dir(dir).expect("docs/figures") {
        let name = e.expect("entry").file_name().into_string().expect("utf-8 name");
        if !name.ends_with(".svg") {
            continue;
        }
        let fresh = std::fs::read(t.path().join(&name)).unwrap_or_else(|_| panic!("{name} is committed but no command of docs/figures/README.md makes it"));
        let old = std::fs::read(dir.join(&name)).expect("committed figure");
        assert!(fresh == old, "docs/figures/{name} is stale: rerun the commands of docs/figures/README.md");
        compared += 1;
    }
    assert_eq!(compared, 14, "every figure of docs/figures is compared");
}
