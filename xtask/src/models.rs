//! The FMUs' interfaces, read without linking the library: each `modelDescription/<Identifier>.xml`
//! validated by the same generator the build script runs (the `hydropneumatic-modeldesc` crate),
//! so a problem the build would report fails here too, with the same message.
//!
//! Why not the library's generated `INFO`: linking the library made xtask's own build compile the
//! whole model crate (and nalgebra, num-dual …) before the first check of `cargo xtask test`
//! could start. The final modelDescription.xml that goes into an FMU is still the text the library
//! embeds: [`crate::dist`] reads it from the build script's output and checks that it carries the
//! GUID computed here, and that the library's binary does too.

use crate::{root, Result};
use hydropneumatic_modeldesc::{self as modeldesc, Interface, Variable};
use std::fs;
use std::path::PathBuf;
use std::sync::OnceLock;

/// One FMU's validated interface.
#[derive(Debug)]
pub struct Model {
    pub interface: Interface,
    /// The GUID the generator derives from the interface (the library's `INFO.guid`).
    pub guid: String,
}

impl Model {
    pub fn identifier(&self) -> &str {
        &self.interface.identifier
    }

    /// The variables in value-reference order (the order of the library's `INFO.variables`).
    pub fn variables(&self) -> Vec<&Variable> {
        let mut vars: Vec<&Variable> = self.interface.variables.iter().collect();
        vars.sort_by_key(|v| v.vr);
        vars
    }
}

/// Every model of `modelDescription/`, in file-name order (read and validated once per process).
pub fn all() -> Result<&'static [Model]> {
    static MODELS: OnceLock<Result<Vec<Model>>> = OnceLock::new();
    MODELS.get_or_init(load).as_deref().map_err(Clone::clone)
}

/// The model named `identifier`.
pub fn find(identifier: &str) -> Result<&'static Model> {
    all()?.iter().find(|m| m.identifier() == identifier).ok_or_else(|| format!("no FMU named {identifier}"))
}

fn load() -> Result<Vec<Model>> {
    let dir = root().join("modelDescription");
    let mut files: Vec<PathBuf> = fs::read_dir(&dir)
        .map_err(|e| format!("cannot read {}: {e}", dir.display()))?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(format!("no model description in {}", dir.display()));
    }
    files
        .iter()
        .map(|file| {
            let shown = format!("modelDescription/{}", file.file_name().unwrap_or_default().to_string_lossy());
            let identifier = file.file_stem().unwrap_or_default().to_string_lossy().into_owned();
            let text = fs::read_to_string(file).map_err(|e| format!("cannot read {shown}: {e}"))?;
            // The Rust path and generation tool only shape the generated Rust and final XML,
            // which xtask does not use: the interface and GUID are the build script's.
            let g = modeldesc::generate(&identifier, &text, "\"\"", "xtask")
                .map_err(|problems| format!("{shown}:\n  {}", problems.join("\n  ")))?;
            Ok(Model { interface: g.interface, guid: g.guid })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_model_is_read_with_its_variables_in_value_reference_order() {
        let models = all().unwrap();
        assert!(models.iter().any(|m| m.identifier() == "TrackedVehicle"));
        for m in models {
            let vrs: Vec<u32> = m.variables().iter().map(|v| v.vr).collect();
            assert!(vrs.windows(2).all(|w| w[0] < w[1]), "{}: value references not increasing", m.identifier());
            assert!(m.guid.starts_with('{') && m.guid.ends_with('}'), "{}", m.guid);
        }
        assert!(find("NoSuchModel").unwrap_err().contains("NoSuchModel"));
    }
}
