//! One file per FMU: glue between physics and the model contract.

pub mod generated;
