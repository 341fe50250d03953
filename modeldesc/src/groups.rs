//! Slot arrays and slot groups: the parts of the generated Rust interface that let the glue
//! handle indexed variables and shared variable families with one ordinary function each.
//!
//! - **Arrays**: the variables `station[1].kind` … `station[5].kind` become one constant
//!   `integer::STATION_KIND: [usize; 5]` (slots, index 0 = `station[1]`) and one
//!   `vr::STATION_KIND: [u32; 5]`; likewise `wheel[i].y`, `y_R[i]` …
//! - **Groups**: a family of variables under one prefix that several FMUs share (`strut.*`,
//!   `solver.*`, `excitation.*`) is declared once in [`GROUPS`]. The generator writes its slot
//!   struct (e.g. `StrutParamSlots`) once, into `slots.rs` (included as `crate::model::slots`),
//!   and in every FMU that has all the group's variables a constant filled with that FMU's slots
//!   (`groups::STRUT_PARAMS`). The glue reads the struct's fields by name, so a group that
//!   changes here and not in the glue (or the reverse) does not compile; an FMU whose variable
//!   of a group has the wrong store, or whose enumeration items differ from the group's codes,
//!   fails the build.

use super::{Interface, VarType, Variable};
use std::collections::BTreeMap;
use std::fmt::Write;

/// The store a group member lives in (`Values::reals`, `integers`, `booleans`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Store {
    Real,
    /// Integer or Enumeration.
    Integer,
    Boolean,
    String,
}

impl Store {
    fn of(ty: VarType) -> Store {
        match ty {
            VarType::Real => Store::Real,
            VarType::Integer | VarType::Enumeration => Store::Integer,
            VarType::Boolean => Store::Boolean,
            VarType::String => Store::String,
        }
    }
    fn name(self) -> &'static str {
        match self {
            Store::Real => "reals",
            Store::Integer => "integers",
            Store::Boolean => "booleans",
            Store::String => "strings",
        }
    }
}

/// One variable of a group: its name after the prefix, the store, and for a mode selector the
/// codes of its items, `(item name, value)`, the same in every FMU.
#[derive(Debug, Clone, Copy)]
pub struct Member {
    pub name: &'static str,
    pub store: Store,
    pub codes: &'static [(&'static str, i32)],
}

/// A family of variables shared by several FMUs.
#[derive(Debug, Clone, Copy)]
pub struct Group {
    /// Variable-name prefix, with its dot (`strut.`).
    pub prefix: &'static str,
    /// Generated struct (`StrutParamSlots`).
    pub type_name: &'static str,
    /// Generated constant in each FMU's `groups` module (`STRUT_PARAMS`).
    pub constant: &'static str,
    pub description: &'static str,
    pub members: &'static [Member],
}

const fn real(name: &'static str) -> Member {
    Member { name, store: Store::Real, codes: &[] }
}
const fn int(name: &'static str) -> Member {
    Member { name, store: Store::Integer, codes: &[] }
}
const fn mode(name: &'static str, codes: &'static [(&'static str, i32)]) -> Member {
    Member { name, store: Store::Integer, codes }
}
const fn boolean(name: &'static str) -> Member {
    Member { name, store: Store::Boolean, codes: &[] }
}
const fn string(name: &'static str) -> Member {
    Member { name, store: Store::String, codes: &[] }
}

/// Every group. The strut parameters and outputs are separate groups: the vehicle has the
/// parameters (one strut design for every hydropneumatic station) but its strut outputs are
/// per station.
pub static GROUPS: &[Group] = &[
    Group {
        prefix: "strut.",
        type_name: "StrutParamSlots",
        constant: "STRUT_PARAMS",
        description: "The `strut.*` parameters of the hydropneumatic strut (Ch. 2, Table 2.1).",
        members: &[
            real("A_p"),
            real("alpha"),
            real("M_fp"),
            real("rho"),
            int("n_orifices"),
            real("C_d"),
            real("A_o"),
            real("F_f"),
            real("F_cf"),
            real("dv_p"),
            real("P_g1"),
            real("V_g1"),
            real("gamma"),
            real("P_at"),
            real("K_s"),
            real("d_1"),
            real("d_2"),
            mode("fluid", &[("incompressible", 1), ("compressible", 2)]),
            real("beta"),
            real("V_1"),
            real("V_2"),
            real("dp_laminar"),
        ],
    },
    Group {
        prefix: "strut.",
        type_name: "StrutOutputSlots",
        constant: "STRUT_OUTPUTS",
        description: "The `strut.*` outputs of one strut.",
        members: &[
            real("p_gas"),
            real("p_1"),
            real("p_2"),
            real("Q_orifice"),
            real("V_gas"),
            real("z_fp"),
            real("F"),
            real("F_spring"),
            real("F_damping"),
            real("F_friction"),
            real("F_bumpstop"),
            real("s"),
            real("v"),
            boolean("cavitation"),
            boolean("stop_beyond_gas"),
            boolean("precharge_above_static"),
            boolean("chamber_1_can_empty"),
            boolean("chamber_2_can_empty"),
            boolean("rk4_beyond_stability"),
        ],
    },
    Group {
        prefix: "solver.",
        type_name: "SolverSlots",
        constant: "SOLVER",
        description: "The `solver.*` parameters: the internal integrator.",
        members: &[
            mode("method", &[("adaptive", 1), ("rk4", 2)]),
            real("h_rk4"),
            real("h_max"),
            int("max_evaluations"),
        ],
    },
    Group {
        prefix: "excitation.",
        type_name: "ExcitationSlots",
        constant: "EXCITATION",
        description: "The `excitation.*` parameters: an analytic base motion (Ch. 3.3).",
        members: &[
            mode("kind", &[("input", 1), ("rounded_step", 2), ("rounded_pulse", 3), ("harmonic", 4)]),
            real("Z"),
            real("nu"),
            real("omega_o"),
            real("f"),
            real("t_0"),
        ],
    },
    Group {
        prefix: "terrain.",
        type_name: "TerrainSlots",
        constant: "TERRAIN",
        description: "The `terrain.*` parameters: the ground under the contact points (Ch. 6.3, 6.4; ISO 8608).",
        members: &[
            mode("kind", &[("input", 1), ("bump", 2), ("harmonic", 3), ("random", 4), ("table", 5)]),
            real("r_B"),
            real("x_o"),
            real("Y"),
            real("f"),
            int("iso_class"),
            real("Gd_n0"),
            real("w"),
            real("n_min"),
            real("n_max"),
            int("seed"),
            int("n_harmonics"),
            real("l_contact"),
            real("x_start"),
            string("file"),
            mode("interpolation", &[("linear", 1), ("spline", 2)]),
        ],
    },
];

/// Field name of a member: lower case (`A_p` → `a_p`, `Q_orifice` → `q_orifice`).
pub fn field_name(member: &str) -> String {
    member.to_ascii_lowercase()
}

/// Module name of a mode selector's codes in `slots.rs`: `fluid`, `solver_method`, `excitation_kind`.
fn codes_module(g: &Group, m: &Member) -> String {
    let prefix = g.prefix.trim_end_matches('.');
    if prefix == "strut" {
        m.name.to_string()
    } else {
        format!("{prefix}_{}", m.name)
    }
}

/// `slots.rs`: the struct of every group and the codes of its mode selectors (shared by all FMUs).
pub fn slots_module() -> String {
    let mut s = String::from("// @generated by build.rs (modeldesc::groups). Do not edit.\n\n");
    for g in GROUPS {
        let _ = writeln!(s, "/// {} Slots in the stores of `crate::model::Values`.", g.description);
        let _ = writeln!(s, "#[derive(Debug, Clone, Copy, PartialEq, Eq)]\npub struct {} {{", g.type_name);
        for m in g.members {
            let _ = writeln!(s, "    /// `{}{}` (`Values::{}`)", g.prefix, m.name, m.store.name());
            let _ = writeln!(s, "    pub {}: usize,", field_name(m.name));
        }
        let _ = writeln!(s, "}}\n");
        let n = g.members.len();
        let names = list(g.members.iter().map(|m| format!("{:?}", m.name)));
        let fields = list(g.members.iter().map(|m| format!("self.{}", field_name(m.name))));
        let _ = writeln!(s, "impl {} {{", g.type_name);
        let _ = writeln!(s, "    /// Member names after the prefix `{}`, in the order of [`Self::slots`].", g.prefix);
        let _ = writeln!(s, "    pub const NAMES: [&'static str; {n}] = [{names}];");
        let _ = writeln!(s, "    /// Variable-name prefix of the group.");
        let _ = writeln!(s, "    pub const PREFIX: &'static str = {:?};", g.prefix);
        let _ = writeln!(s, "    /// Every member's slot, in the order of [`Self::NAMES`].");
        let _ = writeln!(s, "    pub const fn slots(&self) -> [usize; {n}] {{\n        [{fields}]\n    }}");
        let _ = writeln!(s, "}}\n");
        for m in g.members.iter().filter(|m| !m.codes.is_empty()) {
            let _ =
                writeln!(s, "/// Codes of `{}{}`, the same in every FMU (the build checks them).", g.prefix, m.name);
            let _ = writeln!(s, "pub mod {} {{", codes_module(g, m));
            for (item, value) in m.codes {
                let _ = writeln!(s, "    pub const {}: i32 = {value};", super::constant_name(item));
            }
            let _ = writeln!(s, "}}\n");
        }
    }
    s
}

/// The groups of one FMU: `(group, slot of each member)` for every group whose variables are all
/// present; errors for a member of the wrong store or with codes that differ from the group's;
/// notes (build warnings) for groups present only in part.
pub struct FmuGroups<'a> {
    pub present: Vec<(&'static Group, Vec<&'a Variable>)>,
    pub notes: Vec<String>,
}

pub fn resolve(i: &Interface) -> Result<FmuGroups<'_>, Vec<String>> {
    let by_name: BTreeMap<&str, &Variable> = i.variables.iter().map(|v| (v.name.as_str(), v)).collect();
    let mut problems = Vec::new();
    let mut out = FmuGroups { present: Vec::new(), notes: Vec::new() };
    for g in GROUPS {
        let found: Vec<Option<&Variable>> =
            g.members.iter().map(|m| by_name.get(format!("{}{}", g.prefix, m.name).as_str()).copied()).collect();
        let n = found.iter().filter(|v| v.is_some()).count();
        if n == 0 {
            continue;
        }
        if n < g.members.len() {
            let missing: Vec<String> = g
                .members
                .iter()
                .zip(&found)
                .filter(|(_, v)| v.is_none())
                .map(|(m, _)| format!("{}{}", g.prefix, m.name))
                .collect();
            out.notes.push(format!(
                "group {} is incomplete (missing {}): no `groups::{}` generated",
                g.type_name,
                missing.join(", "),
                g.constant
            ));
            continue;
        }
        let vars: Vec<&Variable> = found.into_iter().flatten().collect();
        for (m, v) in g.members.iter().zip(&vars) {
            if Store::of(v.ty) != m.store {
                problems.push(format!(
                    "{}: group {} keeps it in `Values::{}`, the XML makes it a {:?}",
                    v.what(),
                    g.type_name,
                    m.store.name(),
                    v.ty
                ));
            }
            if !m.codes.is_empty() {
                check_codes(i, g, m, v, &mut problems);
            }
        }
        out.present.push((g, vars));
    }
    if problems.is_empty() {
        Ok(out)
    } else {
        Err(problems)
    }
}

/// A mode selector's items must carry the group's codes: the items of its enumeration type (the
/// declared type of an Enumeration, or the type an Integer selector names in its `Items`
/// annotation), names and values; an Integer without such a list is checked by its range
/// min..=max.
fn check_codes(i: &Interface, g: &Group, m: &Member, v: &Variable, problems: &mut Vec<String>) {
    let expected: Vec<String> = m.codes.iter().map(|(n, c)| format!("{n}={c}")).collect();
    let type_name = match v.ty {
        VarType::Enumeration => v.declared_type.clone(),
        _ => i.annotations.items.get(&v.name).cloned(),
    };
    if let Some(t) = type_name {
        let Some(e) = i.enums.iter().find(|e| e.name == t) else {
            return; // check() already reported the missing type
        };
        let items: Vec<String> = e.items.iter().map(|(n, _, c, _)| format!("{n}={c}")).collect();
        if items != expected {
            problems.push(format!(
                "{}: group {} expects the items {}, type {} has {}",
                v.what(),
                g.type_name,
                expected.join(", "),
                e.name,
                items.join(", ")
            ));
        }
        return;
    }
    let lo = m.codes.iter().map(|c| c.1).min().map(f64::from);
    let hi = m.codes.iter().map(|c| c.1).max().map(f64::from);
    if v.min != lo || v.max != hi {
        problems.push(format!(
            "{}: group {} expects min = {:?}, max = {:?} (codes {})",
            v.what(),
            g.type_name,
            lo,
            hi,
            expected.join(", ")
        ));
    }
}

/// One array of indexed variables: the constant name and the variables by index (1-based in the
/// names, 0-based in the array).
#[derive(Debug, Clone)]
pub struct SlotArray<'a> {
    pub constant: String,
    /// The name with the index written `[i]`, e.g. `station[i].kind`.
    pub pattern: String,
    pub store: Store,
    pub vars: Vec<&'a Variable>,
}

/// `station[3].kind` → `Some(("station[i].kind", 3))`; names with no or several indices → `None`.
fn split_index(name: &str) -> Option<(String, usize)> {
    let open = name.find('[')?;
    let close = open + name[open..].find(']')?;
    if name[close + 1..].contains('[') {
        return None;
    }
    let k: usize = name[open + 1..close].parse().ok()?;
    Some((format!("{}[i]{}", &name[..open], &name[close + 1..]), k))
}

/// Every array of indexed variables, each checked: indices 1..=N each once, one store.
pub fn arrays(i: &Interface) -> Result<Vec<SlotArray<'_>>, Vec<String>> {
    let mut by_pattern: BTreeMap<String, Vec<(usize, &Variable)>> = BTreeMap::new();
    for v in &i.variables {
        if let Some((pattern, k)) = split_index(&v.name) {
            by_pattern.entry(pattern).or_default().push((k, v));
        }
    }
    let mut problems = Vec::new();
    let mut out = Vec::new();
    for (pattern, mut members) in by_pattern {
        members.sort_by_key(|(k, _)| *k);
        let ks: Vec<usize> = members.iter().map(|(k, _)| *k).collect();
        if ks != (1..=ks.len()).collect::<Vec<_>>() {
            problems.push(format!("indexed variables `{pattern}` have indices {ks:?}: expected 1, 2, … without gaps"));
            continue;
        }
        let store = Store::of(members[0].1.ty);
        if let Some((_, v)) = members.iter().find(|(_, v)| Store::of(v.ty) != store) {
            problems.push(format!("{}: `{pattern}` mixes stores ({:?} in {})", v.what(), v.ty, store.name()));
            continue;
        }
        let constant = super::constant_name(&pattern.replace("[i]", ""));
        let clash = i.variables.iter().find(|v| v.constant == constant && Store::of(v.ty) == store);
        if let Some(v) = clash {
            problems.push(format!("{}: its constant {constant} is also the array of `{pattern}`", v.what()));
            continue;
        }
        out.push(SlotArray { constant, pattern, store, vars: members.into_iter().map(|(_, v)| v).collect() });
    }
    if problems.is_empty() {
        Ok(out)
    } else {
        Err(problems)
    }
}

fn list(xs: impl Iterator<Item = String>) -> String {
    xs.collect::<Vec<_>>().join(", ")
}

/// The array constants of one store's module (`real`, `integer`, `boolean`; `None`: the `vr`
/// module, value references). Called by [`crate::emit::rust_module`] inside each module; the
/// arrays were checked by [`arrays`] before.
pub fn array_consts(i: &Interface, store: Option<Store>) -> String {
    let mut s = String::new();
    for a in arrays(i).unwrap_or_default() {
        let (ty, items) = match store {
            None => ("u32", list(a.vars.iter().map(|v| v.vr.to_string()))),
            Some(st) if st == a.store => ("usize", list(a.vars.iter().map(|v| v.slot.to_string()))),
            Some(_) => continue,
        };
        let what = a.vars[0].description.replace('\n', " ");
        let _ = writeln!(s, "    /// `{}` for i = 1 … {} (index 0 = `[1]`): {what}", a.pattern, a.vars.len());
        let _ = writeln!(s, "    pub const {}: [{ty}; {}] = [{items}];", a.constant, a.vars.len());
    }
    s
}

/// The `groups` module of one FMU: a constant per group it has, filled with its slots.
pub fn groups_module(groups: &FmuGroups<'_>) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "/// The shared variable groups this FMU has (their structs: `crate::model::slots`).");
    let _ = writeln!(s, "#[allow(dead_code)]\npub mod groups {{");
    for (g, vars) in &groups.present {
        let _ = writeln!(s, "    /// {}", g.description);
        let ty = format!("crate::model::slots::{}", g.type_name);
        let _ = writeln!(s, "    pub const {}: {ty} = {ty} {{", g.constant);
        for (m, v) in g.members.iter().zip(vars) {
            let _ = writeln!(s, "        {}: {},", field_name(m.name), v.slot);
        }
        let _ = writeln!(s, "    }};");
    }
    let _ = writeln!(s, "}}");
    s
}
