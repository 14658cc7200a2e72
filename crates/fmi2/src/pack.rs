//! Packing .fmu archives.
