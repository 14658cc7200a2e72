//! The plant of the meat-cutting cell (Long, Khalil & Martinet, ICAR 2013, §II; DESIGN §2, §4) as
//! an FMI 2.0 Co-Simulation FMU, model identifier `plant`: the MSC Adams side of the paper.
//!
//! - [`cell`]: the physics, plain safe Rust: both KUKA LWR4+ (`lwr`, ABA) driven by joint torques
//!   with viscous joint friction, the grasp spring to muscle B, the modal meat (`meat`) with its
//!   130 aponeurosis links and table friction, cutting at every internal step, the force sensor and
//!   the vision primitives; the semi-implicit Euler integrator and its stability margins.
//! - [`fmu`]: the variable table (DESIGN §4 names) and the [`fmi2::export::FmuModel`] glue.
//!
//! # Resources
//! The FMU reads `resources/meat.modes` through `fmuResourceLocation`: the meat's modal file,
//! written by the offline reduction `cargo run --release -p meat --bin reduce -- --out meat.modes`
//! with the default mesh and mode counts (DESIGN §2: 12 × 6 × 10 hexahedra per muscle, 60 modes per
//! muscle plus B's three grasp correction modes). `cargo run -p xtask -- pack plant` runs it into
//! `target/resources/plant/` when the file is missing or older than the meat sources, and ships that
//! folder as the FMU's `resources/`. A missing file or one of another format version makes
//! `fmi2Instantiate` fail with an fmi2Error message that names the file and says how to regenerate it.
//!
//! # Cost (criterion, `cargo bench -p plant-fmu`, DESIGN sizes: 130 links, 60 + 63 modes, 28 friction points)
//! One 1 ms communication step (4 internal steps) costs about 37 µs, a real-time factor of about 27
//! for the plant alone; reading all 130 link midpoints adds about 15 µs per communication step.
//! Per internal step (≈ 9 µs): robots ≈ 3.4 µs (grasp kinematics and spring 0.9, of which the patch
//! motion 0.5; two ABAs 2.3; knife FK 0.2), meat modal accelerations ≈ 5.0 µs (the n × n link
//! matrix product, n = 123, and the friction points), cutting ≈ 0.4 µs. The link matrix itself is
//! rebuilt only when a link is cut. This is about 4.5× over the 8 µs budget of DESIGN's 100× target;
//! see the issue report for what the meat and lwr crates could offer.
#![deny(unsafe_code)]

pub mod cell;
pub mod fmu;

fmi2::export_fmu!(fmu::PlantFmu);
