//! What the master's integration tests share.

use std::path::PathBuf;

/// The packed FMU of the workspace crate `id` in target/fmu; scripts/test.sh packs them before `cargo test`.
pub fn packed(id: &str) -> PathBuf {
    let f = xtask::find(id).unwrap_or_else(|e| panic!("no FMU crate `{id}`: {e}"));
    let path = xtask::fmu_path(f);
    assert!(
        path.is_file(),
        "{} is missing: run `cargo run -p xtask -- pack` (scripts/test.sh does) before `cargo test`",
        path.display()
    );
    path
}
