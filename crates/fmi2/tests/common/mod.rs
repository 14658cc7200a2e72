//! What the tests on the workspace's packed FMUs share.

use std::path::PathBuf;

/// `target/fmu/<id>.fmu` (under `$CARGO_TARGET_DIR` if set), or None, with the reason printed, when it is
/// missing and the test command does not require every test to run (`REQUIRE_ALL`).
pub fn packed(id: &str) -> Option<PathBuf> {
    let workspace = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let target = std::env::var_os("CARGO_TARGET_DIR").map_or(workspace.join("target"), PathBuf::from);
    let path = target.join("fmu").join(format!("{id}.fmu"));
    if path.is_file() {
        return Some(path);
    }
    let reason = format!("{} is missing: run `FMU_PROFILE=dev cargo run -p xtask -- pack`", path.display());
    assert!(std::env::var_os("REQUIRE_ALL").is_none(), "{reason} (REQUIRE_ALL is set: a skipped test fails)");
    eprintln!("SKIPPED: {reason}");
    None
}
