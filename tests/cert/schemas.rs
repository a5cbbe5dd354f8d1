//! The certificate contract (issue 18): every certificate kind has serde types in `rps3::cert`
//! (unknown fields refused), and one JSON Schema per kind in docs/schema/, generated from those
//! types. Tests:
//! - the committed schema files are the ones the types generate (so the docs cannot drift;
//!   `RPS3_WRITE_SCHEMAS=1 cargo test --release --test cert schemas::` rewrites them);
//! - every committed certificate reads into its type and writes back to the same JSON, so the
//!   type (and hence the schema) describes every field of it;
//! - a field the type does not know, or a missing one, is refused by `rps3 verify` (exit 2).

use rps3::cert::{aspect_walls, aspects, cad3, cusp_tubes, dv, path, reach, slice, workspace_slice};
use schemars::schema::RootSchema;
use serde::{de::DeserializeOwned, Serialize};
use serde_json::Value;
use std::path::PathBuf;

fn repo(p: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn read(p: &str) -> Value {
    serde_json::from_str(&std::fs::read_to_string(repo(p)).unwrap()).unwrap()
}

/// (schema file, generated schema, committed certificates of the kind).
fn kinds() -> Vec<(&'static str, RootSchema, Vec<&'static str>)> {
    vec![
        ("dv-1", schemars::schema_for!(dv::DvCertificate), vec!["certs/dv_om1.json", "certs/dv_om2.json"]),
        ("slice-1", schemars::schema_for!(slice::SliceCertificate), vec!["certs/slice_rho1_3_om1.json", "certs/slice_rho1_3_om2.json"]),
        ("path-1", schemars::schema_for!(path::PathCertificate), vec!["certs/path_om1.json", "certs/path_om2.json"]),
        ("path-separation-1", schemars::schema_for!(path::SeparationCertificate), vec!["certs/path_om1_p1p4.json", "certs/path_om2_p5p8.json"]),
        ("aspects-1", schemars::schema_for!(aspects::ChartCoverCertificate), vec![]),
        ("aspects-2", schemars::schema_for!(aspects::CubeCoverCertificate), vec!["certs/aspects_om1_chart.json", "certs/aspects_om2_chart.json"]),
        ("aspects-walls-1", schemars::schema_for!(aspect_walls::AspectWallsCertificate), vec!["certs/aspect_walls_om1.json"]),
        ("reach-1", schemars::schema_for!(reach::ReachCertificate), vec![]),
        ("cad-3", schemars::schema_for!(cad3::Cad3Certificate), vec!["certs/cad3_om2.json"]),
        ("workspace-slice-1", schemars::schema_for!(workspace_slice::WorkspaceSliceCertificate), vec!["certs/workspace_slice_z3_om1.json", "certs/workspace_slice_z3_om2.json"]),
        // (the OM1 tubes are committed gzip-compressed: tests/cad/cusp_tubes.rs reads them)
        ("cusp-tubes-1", schemars::schema_for!(cusp_tubes::CuspTubesCertificate), vec!["certs/cusp_tubes_om2.json"]),
    ]
}

#[test]
fn committed_schemas_are_generated_from_the_types() {
    let write = std::env::var("RPS3_WRITE_SCHEMAS").is_ok();
    let mut stale = Vec::new();
    for (name, schema, _) in kinds() {
        let text = serde_json::to_string_pretty(&schema).unwrap() + "\n";
        let file = repo(&format!("docs/schema/{name}.schema.json"));
        if write {
            std::fs::write(&file, &text).unwrap();
        } else if std::fs::read_to_string(&file).ok().as_deref() != Some(text.as_str()) {
            stale.push(name);
        }
    }
    assert!(stale.is_empty(), "docs/schema files differ from the cert types for {stale:?}: RPS3_WRITE_SCHEMAS=1 cargo test --release --test cert schemas::");
}

fn round_trip<T: Serialize + DeserializeOwned>(file: &str) {
    let v = read(file);
    let typed: T = serde_json::from_value(v.clone()).unwrap_or_else(|e| panic!("{file} does not read into its type: {e}"));
    assert_eq!(serde_json::to_value(&typed).unwrap(), v, "{file}: the type does not write back the same JSON");
}

#[test]
fn committed_certificates_read_into_their_types_and_back() {
    let mut n = 0;
    for (name, _, files) in kinds() {
        for f in files {
            match name {
                "dv-1" => round_trip::<dv::DvCertificate>(f),
                "slice-1" => round_trip::<slice::SliceCertificate>(f),
                "path-1" => round_trip::<path::PathCertificate>(f),
                "path-separation-1" => round_trip::<path::SeparationCertificate>(f),
                "aspects-2" => round_trip::<aspects::CubeCoverCertificate>(f),
                "aspects-walls-1" => round_trip::<aspect_walls::AspectWallsCertificate>(f),
                "cad-3" => round_trip::<cad3::Cad3Certificate>(f),
                "workspace-slice-1" => round_trip::<workspace_slice::WorkspaceSliceCertificate>(f),
                "cusp-tubes-1" => round_trip::<cusp_tubes::CuspTubesCertificate>(f),
                other => panic!("no committed certificate expected for {other}"),
            }
            n += 1;
        }
    }
    assert_eq!(n, 15);
    // The slice certificate embeds a DV certificate of its kind, and each of its cells a DKP
    // certificate (typed by the DKP checker).
    let s: slice::SliceCertificate = serde_json::from_value(read("certs/slice_rho1_3_om1.json")).unwrap();
    assert_eq!(s.dv_certificate.as_ref().map(|d| d.schema.as_str()), Some(dv::DV_SCHEMA));
    assert!(s.cells.iter().all(|c| c.certificate.is_some()));
}

#[test]
fn unknown_and_missing_fields_are_refused_by_the_checker() {
    use rps3::verify::{verify_value, VerifyError};
    for (file, extra_at) in [
        ("certs/dv_om2.json", vec![]),
        ("certs/slice_rho1_3_om2.json", vec!["columns", "0"]),
        ("certs/path_om2.json", vec!["claim"]),
        ("certs/path_om2_p5p8.json", vec!["wall"]),
        ("certs/aspects_om2_chart.json", vec!["claim"]),
        ("certs/workspace_slice_z3_om2.json", vec!["regions", "0"]),
        ("certs/cusp_tubes_om2.json", vec!["tubes", "0", "boxes", "0"]),
    ] {
        let base = read(file);
        // An unknown field, at the top and nested.
        let mut v = base.clone();
        let mut at = &mut v;
        for k in &extra_at {
            at = if let Ok(i) = k.parse::<usize>() { &mut at[i] } else { &mut at[*k] };
        }
        at.as_object_mut().unwrap().insert("proven_by_hand".into(), Value::Bool(true));
        match verify_value(&v) {
            Err(VerifyError::Malformed(m)) => assert!(m.contains("unknown field `proven_by_hand`"), "{file}: {m}"),
            other => panic!("{file} with an unknown field at {extra_at:?}: {other:?}"),
        }
        // A required field removed (the first one of the type that is not optional).
        let mut v = base.clone();
        let key = ["schema_version_missing_test", "slice_poly", "segments", "inside", "trees", "poly", "characteristic", "tubes"].iter().find(|k| v.get(**k).is_some()).unwrap().to_string();
        v.as_object_mut().unwrap().remove(&key);
        assert!(matches!(verify_value(&v), Err(VerifyError::Malformed(_))), "{file} without {key}");
    }
}
