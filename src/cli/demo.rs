//! `rps3 demo`: reproduces the paper end to end on g = h = 1 and writes a report folder
//! (report.md, SVG figures, certificates). Exit 0 when every built part succeeded and every
//! certificate verified; 1 when a certificate was rejected; 3 when a built part failed.
//! `--check`: run the demo into a temporary folder and compare it with the report in `--out`
//! (`crate::report::check`); exit 0 when current, 1 when stale (the differences on stderr).
use super::{exit, CliError, CliResult};
use super::progress::Progress;
use crate::report::{run_demo_with, SectionState, SECTIONS};
use std::path::PathBuf;

/// println! that ignores a closed stdout (`rps3 ... | head`) instead of panicking.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

#[derive(clap::Args, Debug)]
pub struct DemoArgs {
    /// Output folder for report.md, the figures and certs/.
    #[arg(long, default_value = "rps3-report")]
    pub out: PathBuf,
    /// Do not write: check that the report in --out is what the demo makes now (figures byte
    /// for byte, report.md line by line, committed certificates verified).
    #[arg(long)]
    pub check: bool,
    /// No progress lines (they are never drawn when stderr is not a terminal).
    #[arg(long, short)]
    pub quiet: bool,
    /// The design (default the paper's g = h = 1; another gets the same report, without the
    /// paper's printed numbers, which are for g = h = 1).
    #[command(flatten)]
    pub design: super::design::DesignArgs,
}

/// The demo into `out`, its sections shown as progress steps.
fn demo_into(out: &std::path::Path, design: &crate::robot::Design, quiet: bool) -> Result<crate::report::DemoReport, String> {
    let progress = Progress::spinner(quiet);
    run_demo_with(out, design, &mut |k, title| progress.step(format!("[{k}/{SECTIONS}] {title}")))
}

fn check(a: &DemoArgs) -> CliResult {
    if !a.out.join("report.md").is_file() {
        return Err(CliError::usage(format!("--check: no report.md in {}", a.out.display())));
    }
    let tmp = std::env::temp_dir().join(format!("rps3-demo-check-{}", std::process::id()));
    let r = demo_into(&tmp, &a.design.design()?, a.quiet).map_err(CliError::usage);
    let d = r.and_then(|r| Ok((r.all_certificates_valid(), crate::report::compare_reports(&a.out, &tmp).map_err(CliError::usage)?)));
    let _ = std::fs::remove_dir_all(&tmp);
    let (fresh_valid, d) = d?;
    if !fresh_valid {
        return Err(CliError::invalid("the demo's fresh certificates were rejected by the verifier: nothing to compare against"));
    }
    for line in d.describe() {
        eprintln!("rps3 demo --check: {line}");
    }
    if d.is_current() {
        say!("rps3 demo --check: {} is current", a.out.display());
        Ok(exit::OK)
    } else {
        Err(CliError::invalid(format!("{} is stale: regenerate with `rps3 demo --out {}`", a.out.display(), a.out.display())))
    }
}

pub fn run(a: &DemoArgs) -> CliResult {
    if a.check {
        return check(a);
    }
    let design = a.design.design()?;
    let r = demo_into(&a.out, &design, a.quiet).map_err(CliError::usage)?;
    say!("rps3 demo: the 3-RPS paper on g = {}, h = {}, {:.1} s", design.g, design.h, r.seconds);
    for (i, s) in r.sections.iter().enumerate() {
        let tag = match &s.state {
            SectionState::Built => "ok",
            SectionState::NotBuilt(_) => "NOT BUILT YET",
            SectionState::NotForDesign(_) => "not for this design",
            SectionState::Failed(_) => "FAILED",
        };
        say!("{:>2}. [{tag}] {} ({:.1} s): {}", i + 1, s.title, s.seconds, s.summary);
    }
    let bad = r.certs.iter().filter(|c| c.result.is_err()).count();
    say!("certificates: {} written, {} verified valid, {} rejected", r.certs.len(), r.certs.len() - bad, bad);
    say!("report: {}", a.out.join("report.md").display());
    if bad > 0 {
        return Err(CliError::invalid(format!("{bad} certificate(s) rejected by the verifier; see the report")));
    }
    let failed = r.sections.iter().any(|s| matches!(s.state, SectionState::Failed(_)));
    Ok(if failed { exit::UNDECIDED } else { exit::OK })
}
