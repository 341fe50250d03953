//! The thesis physics: pure functions and small structs, SI units, thesis equation numbers.

pub mod vehicle;
