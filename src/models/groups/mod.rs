//! Readers and writers of the variable groups several FMUs share (`strut.*`, `solver.*`,
//! `excitation.*`): one ordinary function per group, over the slot struct the generator fills
//! for each FMU (`gen::groups::STRUT_PARAMS` …, structs in [`crate::model::slots`]). Validation
//! of a group is therefore the same in every FMU that has it.

pub mod excitation;
pub mod solver;
pub mod strut;
pub mod terrain;

use crate::model::{ModelError, ModelInfo, VarType};

/// Name of the variable at `slot` of the reals store of `info` (from the generated table).
pub fn real_name(info: &ModelInfo, slot: usize) -> &'static str {
    name_in(info, slot, |t| t == VarType::Real)
}

/// Name of the variable at `slot` of the integers store (Integer and Enumeration variables).
pub fn integer_name(info: &ModelInfo, slot: usize) -> &'static str {
    name_in(info, slot, |t| matches!(t, VarType::Integer | VarType::Enumeration))
}

/// Name of the variable at `slot` of the strings store.
pub fn string_name(info: &ModelInfo, slot: usize) -> &'static str {
    name_in(info, slot, |t| t == VarType::String)
}

fn name_in(info: &ModelInfo, slot: usize, store: impl Fn(VarType) -> bool) -> &'static str {
    info.variables.iter().find(|v| store(v.ty) && v.slot == slot).map_or("?", |v| v.name)
}

/// The message of a parameter outside its valid range, the same for every FMU.
pub fn invalid(name: &str, value: impl std::fmt::Display, range: &str) -> ModelError {
    ModelError::error(format!("parameter {name} = {value} is invalid: valid range {range}"))
}

/// A value as a host's user typed it: 1e300 in exponent form, not its 301 digits.
pub fn number(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e15).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// The message of a mode selector with an unknown code; `items`: `(code, item name)`.
pub fn invalid_item(name: &str, code: i32, items: &[(i32, &str)]) -> ModelError {
    let items: Vec<String> = items.iter().map(|(c, n)| format!("{c} ({n})")).collect();
    ModelError::error(format!("parameter {name} = {code} is invalid: valid items {}", items.join(", ")))
}

/// The value of a mode selector's code: `items` are `(code, item name, value)`; an unknown code
/// is refused by [`invalid_item`].
pub fn choose<T: Copy>(name: &str, code: i32, items: &[(i32, &str, T)]) -> Result<T, ModelError> {
    match items.iter().find(|(c, _, _)| *c == code) {
        Some(&(_, _, value)) => Ok(value),
        None => Err(invalid_item(name, code, &items.iter().map(|&(c, n, _)| (c, n)).collect::<Vec<_>>())),
    }
}

#[cfg(test)]
mod tests;
