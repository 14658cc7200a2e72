//! The plant of the meat-cutting cell (Long, Khalil & Martinet, ICAR 2013, §II; docs/design.md §2, §4) as
//! an FMI 2.0 Co-Simulation FMU, model identifier `plant`: the MSC Adams side of the paper.
//!
//! - [`cell`]: the physics, plain safe Rust: both KUKA LWR4+ (`lwr`, ABA) driven by joint torques
//!   with viscous joint friction, the grasp spring to muscle B, the modal meat (`meat`) with its
//!   130 aponeurosis links and table friction, cutting at every internal step, the force sensor and
//!   the vision primitives; the semi-implicit Euler integrator and its stability margins.
//! - [`camera`]: the vision primitives as camera frames, held between frames.
//! - [`fmu`]: the variable table (docs/design.md §4 names) and the [`fmi2::export::FmuModel`] glue.
//! - [`params`]: the parameters whose start value stands for the loaded meat's.
//!
//! # Resources
//! The FMU reads `resources/meat.modes` through `fmuResourceLocation`: the meat's modal file,
//! written by the offline reduction `cargo run --release -p meat --bin reduce -- --out meat.modes`
//! with the default mesh and mode counts (docs/design.md §2: 12 × 6 × 10 hexahedra per muscle, 60 modes per
//! muscle plus B's three grasp correction modes). `cargo run -p xtask -- pack plant` runs it into
//! `target/resources/plant/` when the file is missing, older than the meat sources or refused by their
//! reader, and ships that folder as the FMU's `resources/`. A missing, truncated, damaged (checksum),
//! inconsistent file or one of another format version makes `fmi2Instantiate` return NULL with an
//! fmi2Error message that names the file, the fault and how to regenerate it (docs/design.md §2.3).
//! The String parameter `meat_file` names another meat's modal file (an absolute path, or a name under
//! `resources/`), read at initialization; one that cannot be read or fails its checks makes
//! fmi2ExitInitializationMode return fmi2Error with the same kind of message (docs/design.md §4.2).
//!
//! # Cost
//! One 1 ms communication step is one internal step (see [`cell`]'s integrator): the robots (grasp
//! kinematics and spring, two ABAs, knife FK), the meat (the n × n link product, friction points,
//! grasp; then the n × n implicit operator, n = 123) and the cut test. The link matrix and the implicit
//! operator are rebuilt only when a link is cut; the vision primitives are computed once per camera
//! frame ([`camera`]). `cargo bench -p plant-fmu` measures the step and its parts; the figures are in
//! docs/results.md.
#![deny(unsafe_code)]

pub mod camera;
pub mod cell;
pub mod fmu;
pub mod params;

fmi2::export_fmu!(fmu::PlantFmu);
