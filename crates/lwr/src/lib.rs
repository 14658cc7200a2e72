//! KUKA LWR4+ rigid-body model (placeholder until the lwr issue lands).
#![deny(unsafe_code)]
