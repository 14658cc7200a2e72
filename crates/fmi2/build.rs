//! Compiles the importer's C shim (`src/import/logger.c`): the FMI logger callback is variadic, and stable
//! Rust can call but not define a variadic function.

fn main() {
    println!("cargo:rerun-if-changed=src/import/logger.c");
    cc::Build::new().file("src/import/logger.c").warnings(true).extra_warnings(true).compile("fmi2rs_import_logger");
}
