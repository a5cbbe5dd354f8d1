//! One insta snapshot per certificate kind: the claim summary `rps3 verify` prints for each
//! committed certificate (what it proves: counts, critical values, cells, regions, bounds), so
//! that a change of any proven claim shows up in review as a snapshot diff. The summaries are
//! the checker's own words, computed here by verifying the files.
use std::path::Path;

/// The summary with its wall-clock part ("; 0.31 s") replaced: the claim, not the machine.
fn summary(file: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    let s = rps3::verify::verify_file(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
    s.split("; ")
        .map(|part| match part.strip_suffix(" s") {
            Some(t) if t.parse::<f64>().is_ok() => "(time)",
            _ => part,
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// (snapshot name, committed files of that kind)
const KINDS: &[(&str, &[&str])] = &[
    ("dkp_3", &["certs/dkp_table1_om1.json", "certs/dkp_table1_om2.json"]),
    ("dkp_5", &["certs/dkp_table1_om1_reduced.json", "certs/dkp_table1_om2_reduced.json"]),
    ("dv_1", &["certs/dv_om1.json", "certs/dv_om2.json"]),
    ("slice_1", &["certs/slice_rho1_3_om1.json", "certs/slice_rho1_3_om2.json"]),
    ("path_1", &["certs/path_om1.json", "certs/path_om2.json"]),
    ("path_separation_1", &["certs/path_om1_p1p4.json", "certs/path_om2_p5p8.json"]),
    ("aspects_2", &["certs/aspects_om1_chart.json", "certs/aspects_om2_chart.json"]),
    ("aspects_walls_1", &["certs/aspect_walls_om1.json"]),
    ("cad_3", &["certs/cad3_om1.json.gz", "certs/cad3_om2.json"]),
    ("workspace_slice_1", &["certs/workspace_slice_z3_om1.json", "certs/workspace_slice_z3_om2.json"]),
    ("cusp_tubes_1", &["certs/cusp_tubes_om1.json.gz", "certs/cusp_tubes_om2.json"]),
];

#[test]
fn claim_summaries_of_the_committed_certificates() {
    for (name, files) in KINDS {
        let text: Vec<String> = files.iter().map(|f| format!("{f}: {}", summary(f))).collect();
        insta::assert_snapshot!(*name, text.join("\n"));
    }
}

#[test]
fn every_committed_certificate_is_in_a_snapshot() {
    let listed: Vec<&str> = KINDS.iter().flat_map(|(_, f)| f.iter().copied()).collect();
    for e in std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("certs")).unwrap() {
        let name = format!("certs/{}", e.unwrap().file_name().to_string_lossy());
        if name.ends_with(".json") || name.ends_with(".json.gz") {
            assert!(listed.contains(&name.as_str()), "{name} has no claim snapshot: add it to KINDS");
        }
    }
}
