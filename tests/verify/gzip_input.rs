//! Gzip-compressed certificates (how the large OM1 3D decomposition is committed): a compressed
//! copy verifies with the same claim as the plain file; a small file that decompresses beyond
//! the size limit, a truncated stream and bytes that are not UTF-8 are refused with one line,
//! never a panic.
use rps3::verify::{verify_file, VerifyError};
use std::io::Write;
use std::path::Path;

fn committed(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("certs").join(name)
}

fn gzip(bytes: &[u8]) -> Vec<u8> {
    let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    e.write_all(bytes).unwrap();
    e.finish().unwrap()
}

fn malformed(r: Result<String, VerifyError>, why: &str) {
    match r {
        Err(VerifyError::Malformed(m)) => assert!(m.contains(why), "expected {why:?}, got {m:?}"),
        other => panic!("expected a malformed-input error ({why}), got {other:?}"),
    }
}

#[test]
fn compressed_copy_verifies_with_the_same_claim() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(committed("dv_om2.json")).unwrap();
    let gz = dir.path().join("dv_om2.json.gz");
    rps3::cert::write_text_atomic(&gz, &text).unwrap();
    assert_eq!(&std::fs::read(&gz).unwrap()[..2], &[0x1f, 0x8b], "written compressed");
    let plain = verify_file(&committed("dv_om2.json")).unwrap();
    let packed = verify_file(&gz).unwrap();
    // the claim without the file name and the time
    let claim = |s: &str| s.split_once(": ").map(|(_, c)| c.rsplit_once("; ").map_or(c, |(a, _)| a).to_string()).unwrap();
    assert_eq!(claim(&plain), claim(&packed));
}

#[test]
fn bombs_truncated_streams_and_binary_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    // 257 MiB of spaces compress to ~250 KB: refused after decompressing no more than the limit
    let bomb = dir.path().join("bomb.json.gz");
    std::fs::write(&bomb, gzip(&vec![b' '; (257 << 20) as usize])).unwrap();
    malformed(verify_file(&bomb), "once decompressed");
    let text = std::fs::read(committed("dv_om2.json")).unwrap();
    let mut z = gzip(&text);
    z.truncate(z.len() / 2);
    let cut = dir.path().join("cut.json.gz");
    std::fs::write(&cut, z).unwrap();
    malformed(verify_file(&cut), "not a readable gzip file");
    let bin = dir.path().join("bin.json.gz");
    std::fs::write(&bin, gzip(&[0xff, 0xfe, 0x00, 0x7b])).unwrap();
    malformed(verify_file(&bin), "not UTF-8");
}
