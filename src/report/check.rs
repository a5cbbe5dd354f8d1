//! Is a committed report folder current? ([`compare_reports`], `rps3 demo --check --out DIR`)
//!
//! The demo is deterministic: the same code writes the same `report.md` and the same SVG bytes.
//! So a fresh run is compared with the committed folder file by file: every figure byte for
//! byte, `report.md` line by line. The one allowed difference is in the lines that cite a DKP
//! certificate: the solver is free to change the *shape* of its certificates (how many leaves, in
//! which order) without changing what they prove, and the verifier's message names the number of
//! leaves. Such lines are reported apart, and the committed certificates must still verify.

use std::collections::BTreeSet;
use std::path::Path;

/// The differences between a committed report folder and a fresh run of the demo.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReportDiff {
    /// Figures (`*.svg`) whose bytes differ.
    pub figures_changed: Vec<String>,
    /// Figures only in the fresh run (not committed) or only committed (no longer made).
    pub figures_missing: Vec<String>,
    pub figures_extra: Vec<String>,
    /// Lines of `report.md` that differ, outside the certificate lines (1-based, fresh run).
    pub text_changed: Vec<usize>,
    /// `report.md` lines citing a certificate whose verifier message differs (shape changes).
    pub cert_lines_changed: Vec<usize>,
    /// Committed certificates the verifier rejects (or that are missing), with the reason.
    pub certs_invalid: Vec<(String, String)>,
}

impl ReportDiff {
    /// Everything the demo makes is committed as the current code makes it (certificate shapes
    /// aside, as long as the committed ones verify).
    pub fn is_current(&self) -> bool {
        self.figures_changed.is_empty()
            && self.figures_missing.is_empty()
            && self.figures_extra.is_empty()
            && self.text_changed.is_empty()
            && self.certs_invalid.is_empty()
    }

    /// One line per kind of difference, empty when identical.
    pub fn describe(&self) -> Vec<String> {
        let mut out = Vec::new();
        let list = |v: &[String]| v.join(", ");
        if !self.figures_changed.is_empty() {
            out.push(format!("figures changed: {}", list(&self.figures_changed)));
        }
        if !self.figures_missing.is_empty() {
            out.push(format!("figures not committed: {}", list(&self.figures_missing)));
        }
        if !self.figures_extra.is_empty() {
            out.push(format!("committed figures the demo no longer makes: {}", list(&self.figures_extra)));
        }
        if !self.text_changed.is_empty() {
            let shown: Vec<String> = self.text_changed.iter().take(8).map(|l| l.to_string()).collect();
            out.push(format!("report.md differs at line(s) {}{}", shown.join(", "), if self.text_changed.len() > 8 { ", ..." } else { "" }));
        }
        if !self.cert_lines_changed.is_empty() {
            out.push(format!(
                "certificate shapes changed (report.md line(s) {}): the committed certificates still verify, regenerate to refresh",
                self.cert_lines_changed.iter().map(|l| l.to_string()).collect::<Vec<_>>().join(", ")
            ));
        }
        for (c, e) in &self.certs_invalid {
            out.push(format!("committed certificate {c}: {e}"));
        }
        out
    }
}

fn svgs(dir: &Path) -> Result<BTreeSet<String>, String> {
    let rd = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    Ok(rd
        .filter_map(|e| e.ok())
        .filter_map(|e| e.file_name().into_string().ok())
        .filter(|n| n.ends_with(".svg"))
        .collect())
}

/// A line of report.md that cites a certificate file (its text contains the verifier's message).
fn cites_certificate(line: &str) -> bool {
    line.contains("](certs/")
}

/// Compares the committed folder with a fresh demo output folder.
pub fn compare_reports(committed: &Path, fresh: &Path) -> Result<ReportDiff, String> {
    let mut d = ReportDiff::default();
    let (old, new) = (svgs(committed)?, svgs(fresh)?);
    for f in &new {
        if !old.contains(f) {
            d.figures_missing.push(f.clone());
        } else {
            let a = std::fs::read(committed.join(f)).map_err(|e| format!("{f}: {e}"))?;
            let b = std::fs::read(fresh.join(f)).map_err(|e| format!("{f}: {e}"))?;
            if a != b {
                d.figures_changed.push(f.clone());
            }
        }
    }
    d.figures_extra = old.difference(&new).cloned().collect();

    let read = |p: &Path| std::fs::read_to_string(p.join("report.md")).map_err(|e| format!("{}: {e}", p.join("report.md").display()));
    let (old_md, new_md) = (read(committed)?, read(fresh)?);
    let (a, b): (Vec<&str>, Vec<&str>) = (old_md.lines().collect(), new_md.lines().collect());
    for i in 0..a.len().max(b.len()) {
        match (a.get(i), b.get(i)) {
            (Some(x), Some(y)) if x == y => {}
            (Some(x), Some(y)) if cites_certificate(x) && cites_certificate(y) => d.cert_lines_changed.push(i + 1),
            _ => d.text_changed.push(i + 1),
        }
    }

    // Every certificate the fresh report cites must be committed and verify.
    let mut cited = BTreeSet::new();
    for part in new_md.split("](certs/").skip(1) {
        if let Some(end) = part.find(')') {
            cited.insert(format!("certs/{}", &part[..end]));
        }
    }
    for c in cited {
        if let Err(e) = crate::verify::verify_file(&committed.join(&c)) {
            d.certs_invalid.push((c, e.to_string()));
        }
    }
    Ok(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder(md: &str, figs: &[(&str, &str)]) -> std::path::PathBuf {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static N: AtomicUsize = AtomicUsize::new(0);
        let d = std::env::temp_dir().join(format!("rps3-check-test-{}-{}", std::process::id(), N.fetch_add(1, Ordering::SeqCst)));
        std::fs::create_dir_all(&d).expect("temp dir");
        std::fs::write(d.join("report.md"), md).expect("write");
        for (n, t) in figs {
            std::fs::write(d.join(n), t).expect("write");
        }
        d
    }

    #[test]
    fn identical_folders_are_current_and_each_kind_of_change_is_caught() {
        let md = "# r\n\nsome number 16\n![f](a.svg)\n";
        let a = folder(md, &[("a.svg", "<svg>1</svg>")]);
        let same = folder(md, &[("a.svg", "<svg>1</svg>")]);
        let d = compare_reports(&a, &same).expect("compare");
        assert!(d.is_current() && d.describe().is_empty(), "{d:?}");

        let fig = folder(md, &[("a.svg", "<svg>2</svg>")]);
        let d = compare_reports(&a, &fig).expect("compare");
        assert_eq!(d.figures_changed, vec!["a.svg".to_string()]);
        assert!(!d.is_current());

        let text = folder("# r\n\nsome number 17\n![f](a.svg)\n", &[("a.svg", "<svg>1</svg>")]);
        let d = compare_reports(&a, &text).expect("compare");
        assert_eq!(d.text_changed, vec![3]);

        let more = folder(md, &[("a.svg", "<svg>1</svg>"), ("b.svg", "<svg/>")]);
        let d = compare_reports(&a, &more).expect("compare");
        assert_eq!(d.figures_missing, vec!["b.svg".to_string()]);
        let d = compare_reports(&more, &a).expect("compare");
        assert_eq!(d.figures_extra, vec!["b.svg".to_string()]);

        // A cited certificate that is not committed is not current.
        let cite = folder("# r\n- [`certs/x.json`](certs/x.json): valid (2 leaves)\n", &[]);
        let cite2 = folder("# r\n- [`certs/x.json`](certs/x.json): valid (3 leaves)\n", &[]);
        let d = compare_reports(&cite, &cite2).expect("compare");
        assert_eq!(d.cert_lines_changed, vec![2]);
        assert_eq!(d.certs_invalid.len(), 1, "{d:?}");
        assert!(!d.is_current());
        for p in [a, same, fig, text, more, cite, cite2] {
            let _ = std::fs::remove_dir_all(p);
        }
    }
}
