//! Hydropneumatic suspension models of F. R. Joo, *Dynamic Analysis of a Hydropneumatic
//! Suspension System* (Concordia), as FMI 2.0 co-simulation FMUs.
//!
//! Layers (each knows nothing of the ones above it):
//! - [`physics`]: the thesis's laws and equations of motion, pure Rust, SI units;
//! - [`solver`]: the integrators (error-controlled and fixed-step RK4), generic over an ODE;
//! - [`model`]: the contract between a model and the FMI layer;
//! - [`models`]: one file per FMU gluing physics to the contract;
//! - [`fmi2`]: the generic FMI 2.0 co-simulation C ABI (state machine, logging, state
//!   serialization), one implementation for every model.

pub mod fmi2;
pub mod model;
pub mod models;
pub mod physics;
pub mod solver;
