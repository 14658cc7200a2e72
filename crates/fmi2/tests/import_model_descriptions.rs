//! The reader against the exporter's real output: every checked-in `modelDescription/*.xml` parses, and
//! writing the parsed description again gives the same bytes (reader and writer agree on everything the
//! writer emits).

use fmi2::model_description::{read, write};
use std::path::PathBuf;

#[test]
fn checked_in_descriptions_parse_and_round_trip_byte_for_byte() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).expect("modelDescription/ exists") {
        let path = entry.expect("dir entry").path();
        if path.extension().and_then(|e| e.to_str()) != Some("xml") {
            continue;
        }
        let xml = std::fs::read_to_string(&path).expect("read");
        let md = read::parse(&xml).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(md.co_simulation.is_some(), "{}", path.display());
        assert_eq!(write::to_xml(&md), xml, "{} does not round-trip", path.display());
        seen += 1;
    }
    assert!(seen > 0, "no model descriptions in {}", dir.display());
}
