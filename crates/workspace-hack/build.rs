// Cargo honours [build-dependencies] only for a package with a build script: the host-side features
// (proc macros' syn) are unified through them.
fn main() {}
