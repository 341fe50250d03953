//! The thesis physics: pure functions and small structs, SI units, thesis equation numbers.
//!
//! Conventions (note N1): vertical displacements upward positive from static
//! equilibrium; strut compression positive when the strut shortens; strut forces positive when
//! pushing the mounts apart; pressures absolute, Pa.
//!
//! - [`gas`], [`orifice`], [`friction`], [`bump_stop`]: the constitutive laws of Ch. 2;
//! - [`strut`]: parameters, validation, static state, incompressible and compressible strut;
//! - [`strut_ode`]: the compressible strut's internal state as an ODE under a given motion;
//! - [`comparator`]: the linear-spring comparator of Ch. 3.5;
//! - [`excitation`]: base excitations of Ch. 3.3;
//! - [`isolator`]: the base-excited single-DOF rig of Fig. 2.5b;
//! - [`sprung_mass`]: that rig's mass alone, the strut's partner in a co-simulation;
//! - [`vehicle`]: the 7-DOF tracked vehicle of Ch. 4 and App. A;
//! - [`driveline`]: the vehicle's longitudinal dynamics (companion Driveline FMU);
//! - [`skyhook`]: semi-active damping laws for the stations (companion SkyhookController FMU);
//! - [`scalar`]: the number type of the force laws (`f64`, or a dual number for exact rates).

// `!(x > 0.0)` is deliberate throughout: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bump_stop;
pub mod comparator;
pub mod driveline;
pub mod excitation;
pub mod friction;
pub mod gas;
pub mod isolator;
pub mod orifice;
pub mod ride;
pub mod road;
pub mod scalar;
pub mod skyhook;
pub mod sprung_mass;
pub mod strut;
pub mod strut_ode;
pub mod vehicle;
