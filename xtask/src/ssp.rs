//! `cargo xtask dist`, second part: SSP 1.0 systems (`dist/<Name>.ssp`), each a zip of
//! `SystemStructure.ssd` and the FMUs it uses under `resources/`.
//!
//! A system is described in [`SYSTEMS`] by its components (an instance name, the FMU, the
//! parameter values that differ from the FMU's start values) and its connections; the SSD's
//! connectors (with their FMI types) come from the FMUs' generated interface, so a name that does
//! not exist in an FMU fails `dist` instead of an engine.

use crate::models::{self, Model};
use crate::{dist::write_zip, root, step, Result};
use hydropneumatic_modeldesc::{Causality, VarType};
use std::fmt::Write;
use std::fs;
use std::path::PathBuf;

/// Name of every component's parameter set: ecos applies the sets of one name, chosen at
/// initialization (`init(parameter_set="default")`); libcosim and fmpy apply every binding.
pub const PARAMETER_SET: &str = "default";

/// A parameter value of a component (written as an inline SSV parameter set).
#[derive(Debug, Clone, Copy)]
pub enum Value {
    Real(f64),
    /// Integer and enumeration codes (mode selectors such as the vehicle's station kinds).
    Integer(i32),
}

/// One FMU instance of a system.
pub struct Component {
    /// Instance name (`ssd:Component/@name`).
    pub name: &'static str,
    /// The FMU's modelIdentifier.
    pub fmu: &'static str,
    /// Parameter values set by the system (variable name, value).
    pub parameters: &'static [(&'static str, Value)],
}

/// A system: components and connections `("component.output", "component.input")` (the first
/// dot separates the instance name from the variable name).
pub struct System {
    pub name: &'static str,
    pub description: &'static str,
    pub components: &'static [Component],
    pub connections: &'static [(&'static str, &'static str)],
    /// `DefaultExperiment` stop time, s.
    pub stop_time: f64,
}

/// Every system `dist` writes.
pub static SYSTEMS: &[System] = &[
    System {
        name: "StrutIsolator",
        description:
            "The base-excited isolator of Fig. 2.5b (F. R. Joo) as a co-simulation: HydropneumaticStrut between \
                  SprungMass and its moving base; the same physics as the monolithic HydropneumaticIsolator (0.05 m, \
                  1 Hz harmonic base motion by default)",
        components: &[
            Component {
                name: "strut",
                fmu: "HydropneumaticStrut",
                // The static load of the 500 kg mass, M g (eq. 2.1). The strut moves its held inputs
                // kinematically (s along v, v along a) and the mass extrapolates the strut force
                // linearly: a second-order coupling in engines that hold inputs (libcosim, ecos),
                // within 1 % of the monolithic isolator at 1 ms on the rounded step
                // (docs/cosimulation.md).
                parameters: &[("F_static", Value::Real(500.0 * 9.81)), ("input_extrapolation", Value::Integer(2))],
            },
            // The excitation is left to the FMU's defaults (the thesis's resonance case, the 0.05 m,
            // 1 Hz harmonic) so that users set it through their engine: ecos applies the SSD's
            // parameter set at initialization, over values set before.
            Component {
                name: "mass",
                fmu: "SprungMass",
                parameters: &[("M", Value::Real(500.0)), ("F_extrapolation", Value::Integer(2))],
            },
        ],
        connections: &[
            ("mass.s", "strut.s"),
            ("mass.v", "strut.v"),
            ("mass.a", "strut.a"),
            ("strut.strut.F", "mass.F"),
        ],
        stop_time: 10.0,
    },
    System {
        name: "DrivelineVehicle",
        description: "Driveline -> TrackedVehicle: the driveline's PI speed controller accelerates the hydropneumatic \
                  vehicle (stations 3,1,1,1,3) from rest to the thesis's bump speed 6.94 m/s (Ch. 6.4); wheel 1 meets \
                  the 0.3048 m bump 100 m from the start, at 17.6 s, when the speed has settled",
        components: &[
            // The Driveline's defaults are the schedule of this system: rest to 6.94 m/s at 1 m/s^2.
            Component { name: "driveline", fmu: "Driveline", parameters: &[] },
            Component { name: "vehicle", fmu: "TrackedVehicle", parameters: HYDROPNEUMATIC_BUMP_AT_100_M },
        ],
        connections: &[("driveline.v_x", "vehicle.v_x")],
        stop_time: 22.0,
    },
    System {
        name: "SkyhookVehicle",
        description:
            "TrackedVehicle (hydropneumatic stations 3,1,1,1,3) with SkyhookController closing the loop over the \
                  hydropneumatic stations' orifice commands station[i].u_orifice (i = 1, 5) from their compression \
                  rates, mount and wheel velocities; by default skyhook, continuous, on the thesis's 0.3048 m bump at \
                  the vehicle's default 4.17 m/s (terrain.kind = 3 gives the harmonic terrain)",
        components: &[
            Component { name: "vehicle", fmu: "TrackedVehicle", parameters: HYDROPNEUMATIC_LARGE_BUMP },
            Component { name: "controller", fmu: "SkyhookController", parameters: &[] },
        ],
        connections: &[
            ("vehicle.station[1].v", "controller.station[1].v"),
            ("vehicle.station[1].v_mount", "controller.station[1].v_mount"),
            ("vehicle.wheel[1].v", "controller.wheel[1].v"),
            ("vehicle.station[5].v", "controller.station[5].v"),
            ("vehicle.station[5].v_mount", "controller.station[5].v_mount"),
            ("vehicle.wheel[5].v", "controller.wheel[5].v"),
            ("controller.station[1].u_orifice", "vehicle.station[1].u_orifice"),
            ("controller.station[5].u_orifice", "vehicle.station[5].u_orifice"),
        ],
        stop_time: 4.0,
    },
];

/// The thesis's hydropneumatic vehicle (Ch. 6: stations 3,1,1,1,3; codes of `StationKind`) on
/// the larger bump (r_B = 0.3048 m; terrain.kind bump = 2) 100 m ahead, reached after the
/// driveline's speed has settled.
static HYDROPNEUMATIC_BUMP_AT_100_M: &[(&str, Value)] = &[
    ("station[1].kind", Value::Integer(3)),
    ("station[2].kind", Value::Integer(1)),
    ("station[3].kind", Value::Integer(1)),
    ("station[4].kind", Value::Integer(1)),
    ("station[5].kind", Value::Integer(3)),
    ("terrain.kind", Value::Integer(2)),
    ("terrain.r_B", Value::Real(0.3048)),
    ("terrain.x_o", Value::Real(100.0)),
];

/// The thesis's hydropneumatic vehicle (stations 3,1,1,1,3) on the larger bump (r_B = 0.3048
/// m). terrain.kind is left to the FMU's default (bump) so that an engine can choose the harmonic
/// terrain: ecos applies the SSD's set over values set before initialization.
static HYDROPNEUMATIC_LARGE_BUMP: &[(&str, Value)] = &[
    ("station[1].kind", Value::Integer(3)),
    ("station[2].kind", Value::Integer(1)),
    ("station[3].kind", Value::Integer(1)),
    ("station[4].kind", Value::Integer(1)),
    ("station[5].kind", Value::Integer(3)),
    ("terrain.r_B", Value::Real(0.3048)),
];

fn model(id: &str) -> Result<&'static Model> {
    models::find(id)
}

/// XML attribute text.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The connector's type. Units are left to the FMUs' model descriptions (an SSD unit would need
/// its own `ssd:Units` definition); Enumeration variables are Integer in the FMI 2.0 API.
fn type_element(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "<ssc:Real/>",
        VarType::Integer | VarType::Enumeration => "<ssc:Integer/>",
        VarType::Boolean => "<ssc:Boolean/>",
        VarType::String => "<ssc:String/>",
    }
}

/// `component.variable` → (component, variable), checked against the system.
fn endpoint<'a>(sys: &System, key: &'a str) -> Result<(&'a str, &'a str)> {
    let (c, v) = key.split_once('.').ok_or_else(|| format!("{}: connection end {key:?} has no instance", sys.name))?;
    let comp = sys.components.iter().find(|x| x.name == c).ok_or_else(|| format!("{}: no component {c}", sys.name))?;
    if !model(comp.fmu)?.interface.variables.iter().any(|x| x.name == v) {
        return Err(format!("{}: {} has no variable {v}", sys.name, comp.fmu));
    }
    Ok((c, v))
}

/// The `SystemStructure.ssd` of `sys`.
pub fn ssd(sys: &System) -> Result<String> {
    let mut x = String::new();
    let _ = writeln!(x, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        x,
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{}\" \
         generationTool=\"hydropneumatic xtask\">",
        esc(sys.name)
    );
    let _ = writeln!(x, "  <ssd:System name=\"{}\" description=\"{}\">", esc(sys.name), esc(sys.description));
    let _ = writeln!(x, "    <ssd:Elements>");
    for c in sys.components {
        let info = model(c.fmu)?;
        let _ = writeln!(
            x,
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}.fmu\">",
            esc(c.name),
            esc(c.fmu)
        );
        let _ = writeln!(x, "        <ssd:Connectors>");
        for v in info.variables() {
            let kind = match v.causality {
                Causality::Input => "input",
                Causality::Output => "output",
                _ => continue,
            };
            let _ = writeln!(
                x,
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{}</ssd:Connector>",
                esc(&v.name),
                type_element(v.ty)
            );
        }
        let _ = writeln!(x, "        </ssd:Connectors>");
        if !c.parameters.is_empty() {
            let _ = writeln!(x, "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>");
            let _ = writeln!(x, "            <ssd:ParameterValues>");
            let _ = writeln!(x, "              <ssv:ParameterSet version=\"1.0\" name=\"{PARAMETER_SET}\">");
            let _ = writeln!(x, "                <ssv:Parameters>");
            for (name, value) in c.parameters {
                let var = info
                    .interface
                    .variables
                    .iter()
                    .find(|v| v.name == *name && v.causality == Causality::Parameter)
                    .ok_or_else(|| format!("{}: {} has no parameter {name}", sys.name, c.fmu))?;
                let typed = match (value, var.ty) {
                    (Value::Real(r), VarType::Real) => format!("<ssv:Real value=\"{r:?}\"/>"),
                    (Value::Integer(i), VarType::Integer | VarType::Enumeration) => {
                        format!("<ssv:Integer value=\"{i}\"/>")
                    }
                    _ => return Err(format!("{}: {}.{name} is a {:?}, not {value:?}", sys.name, c.name, var.ty)),
                };
                let _ = writeln!(x, "                  <ssv:Parameter name=\"{}\">{typed}</ssv:Parameter>", esc(name));
            }
            let _ = writeln!(x, "                </ssv:Parameters>\n              </ssv:ParameterSet>");
            let _ = writeln!(x, "            </ssd:ParameterValues>");
            let _ = writeln!(x, "          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>");
        }
        let _ = writeln!(x, "      </ssd:Component>");
    }
    let _ = writeln!(x, "    </ssd:Elements>");
    let _ = writeln!(x, "    <ssd:Connections>");
    for (from, to) in sys.connections {
        let (a, b) = (endpoint(sys, from)?, endpoint(sys, to)?);
        let _ = writeln!(
            x,
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>",
            esc(a.0),
            esc(a.1),
            esc(b.0),
            esc(b.1)
        );
    }
    let _ = writeln!(x, "    </ssd:Connections>");
    let _ = writeln!(x, "  </ssd:System>");
    let _ = writeln!(x, "  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{:?}\"/>", sys.stop_time);
    let _ = writeln!(x, "</ssd:SystemStructureDescription>");
    Ok(x)
}

/// Write every system into `dist/` (after the FMUs); returns the paths written.
pub fn run() -> Result<Vec<PathBuf>> {
    let dist = root().join("dist");
    step(&format!("packaging {} SSP system(s) into {}", SYSTEMS.len(), dist.display()));
    let mut written = Vec::new();
    for sys in SYSTEMS {
        let text = ssd(sys)?;
        let mut fmus: Vec<(String, Vec<u8>)> = Vec::new();
        for c in sys.components {
            let name = format!("resources/{}.fmu", c.fmu);
            if fmus.iter().any(|(n, _)| *n == name) {
                continue;
            }
            let path = dist.join(format!("{}.fmu", c.fmu));
            fmus.push((name, fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?));
        }
        let mut files: Vec<(String, &[u8], u32)> = vec![("SystemStructure.ssd".into(), text.as_bytes(), 0o644)];
        files.extend(fmus.iter().map(|(n, b)| (n.clone(), b.as_slice(), 0o644)));
        let path = dist.join(format!("{}.ssp", sys.name));
        write_zip(&path, &files)?;
        println!("    wrote {}", path.display());
        written.push(path);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    static MASS: &[Component] = &[Component {
        name: "mass",
        fmu: "SprungMass",
        parameters: &[("M", Value::Real(250.0)), ("excitation.kind", Value::Integer(2))],
    }];

    fn system(connections: &'static [(&'static str, &'static str)], components: &'static [Component]) -> System {
        System { name: "T", description: "t", components, connections, stop_time: 1.0 }
    }

    #[test]
    fn parameters_are_typed_from_the_fmu() {
        let x = ssd(&system(&[], MASS)).unwrap();
        assert!(x.contains(r#"<ssv:Parameter name="M"><ssv:Real value="250.0"/></ssv:Parameter>"#), "{x}");
        assert!(x.contains(r#"<ssv:Parameter name="excitation.kind"><ssv:Integer value="2"/></ssv:Parameter>"#));
        assert!(x.contains(r#"<ssd:Connector name="F" kind="input"><ssc:Real/></ssd:Connector>"#));
        assert!(x.contains(r#"<ssd:Connector name="a_p" kind="output"><ssc:Real/></ssd:Connector>"#));
        // Parameters are bound, not connectors.
        assert!(!x.contains(r#"<ssd:Connector name="M""#));
    }

    #[test]
    fn unknown_names_and_wrong_types_fail() {
        static WRONG_TYPE: &[Component] =
            &[Component { name: "mass", fmu: "SprungMass", parameters: &[("excitation.kind", Value::Real(2.0))] }];
        static NO_PARAM: &[Component] =
            &[Component { name: "mass", fmu: "SprungMass", parameters: &[("F", Value::Real(1.0))] }];
        assert!(ssd(&system(&[("mass.zz", "mass.F")], MASS)).unwrap_err().contains("no variable zz"));
        assert!(ssd(&system(&[("other.s", "mass.F")], MASS)).unwrap_err().contains("no component other"));
        assert!(ssd(&system(&[], WRONG_TYPE)).unwrap_err().contains("excitation.kind"));
        assert!(ssd(&system(&[], NO_PARAM)).unwrap_err().contains("no parameter F"));
    }

    #[test]
    fn every_declared_system_is_written() {
        for sys in SYSTEMS {
            let x = ssd(sys).unwrap();
            assert_eq!(x.matches("<ssd:Connection ").count(), sys.connections.len());
            assert_eq!(x.matches("<ssd:Component ").count(), sys.components.len());
        }
    }
}
