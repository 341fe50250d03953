//! Our vendor annotations on `<ScalarVariable>` (FMI 2.0 `Annotations/Tool`, ignored by every
//! other tool), and the rules that bind them to the rest of the model description:
//!
//! - `<Tool name="hydropneumatic"><Items enumeration="T"/></Tool>` on an `Integer` parameter: a
//!   mode selector whose codes are the items of the `<Enumeration>` type `T` of
//!   `<TypeDefinitions>`. Mode selectors are Integers, not Enumerations, because libcosim and
//!   ecos ignore Enumeration variables; the SimpleType stays the one list of items (the Rust
//!   constants `enums::t::ITEM` are generated from it) and this annotation ties the Integer to
//!   it. The generator checks `min`/`max` against the item codes (contiguous, so the FMI layer's
//!   range check is the item check) and that the description names every item with its code.
//! - `<Tool name="hydropneumatic"><Feedthrough inputs="a b"/></Tool>` on an output: the inputs
//!   it depends on directly (set at a communication point, read without a step), the
//!   `dependencies` of ModelStructure/Outputs. `inputs=""` declares none. `initialization="…"`
//!   names the inputs it depends on during initialization mode when they differ (a model that
//!   computes its initial state from an input); it defaults to `inputs`. `parameters="…"` names
//!   the parameters it depends on during initialization mode (FMI 2.0 §2.2.8: the knowns of
//!   InitialUnknowns are the inputs and the variables with initial="exact", here the
//!   parameters); a name may hold `*` wildcards (`station[*].L`, `terrain.*`), each matching
//!   at least one parameter. Without `parameters` an initial unknown depends on every
//!   parameter. On a calculatedParameter only `initialization` and `parameters` count. Without
//!   the annotation an unknown gets no `dependencies` (FMI: "depends on every known"). The
//!   generator checks every name is an input (a parameter for `parameters`).

use super::{Causality, EnumType, VarType, Variable};
use serde::Deserialize;
use std::collections::BTreeMap;

/// The tool name of our annotations.
pub const TOOL: &str = "hydropneumatic";

/// `<Annotations>` of a `<ScalarVariable>`.
#[derive(Debug, Deserialize)]
pub struct VariableAnnotations {
    #[serde(rename = "Tool", default)]
    pub tools: Vec<Tool>,
}

/// `<Tool name="…">`: other tools' content is skipped; ours has exactly one known child.
#[derive(Debug, Deserialize)]
pub struct Tool {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Items")]
    pub items: Option<ItemsRef>,
    #[serde(rename = "Feedthrough")]
    pub feedthrough: Option<FeedthroughDecl>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ItemsRef {
    #[serde(rename = "@enumeration")]
    pub enumeration: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeedthroughDecl {
    #[serde(rename = "@inputs")]
    pub inputs: String,
    #[serde(rename = "@initialization")]
    pub initialization: Option<String>,
    #[serde(rename = "@parameters")]
    pub parameters: Option<String>,
}

/// What the annotations resolve to.
#[derive(Debug, Clone, Default)]
pub struct Resolved {
    /// Mode selector name → its enumeration type name.
    pub items: BTreeMap<String, String>,
    /// Unknown index (1-based, document order) → indices of the inputs it depends on directly,
    /// ascending: (after a step, during initialization mode).
    pub feedthrough: BTreeMap<usize, (Vec<usize>, Vec<usize>)>,
    /// Unknown index → indices of the parameters its initial value depends on, ascending (the
    /// `parameters` of its `<Feedthrough>`; absent: every parameter).
    pub initial_parameters: BTreeMap<usize, Vec<usize>>,
}

/// The item list as the description of a mode selector must state it: `codes: a = 1, b = 2`.
pub fn codes_text(e: &EnumType) -> String {
    let items: Vec<String> = e.items.iter().map(|(n, _, v, _)| format!("{n} = {v}")).collect();
    format!("codes: {}", items.join(", "))
}

/// Check the annotations of `variables` (`raw[i]` is the annotation element of `variables[i]`,
/// both in document order) and resolve them; problems go to `p`.
pub fn check(
    variables: &[Variable],
    raw: &[Option<&VariableAnnotations>],
    enums: &[EnumType],
    p: &mut Vec<String>,
) -> Resolved {
    let mut r = Resolved::default();
    let by_name: BTreeMap<&str, &Variable> = variables.iter().map(|v| (v.name.as_str(), v)).collect();
    for (v, a) in variables.iter().zip(raw) {
        let what = v.what();
        let ours: Vec<&Tool> = a.iter().flat_map(|a| &a.tools).filter(|t| t.name == TOOL).collect();
        if ours.len() > 1 {
            p.push(format!("{what}: more than one <Tool name=\"{TOOL}\"> annotation"));
        }
        let tool = ours.first();
        match tool {
            Some(t) if t.items.is_some() && t.feedthrough.is_some() => {
                p.push(format!("{what}: a <Tool> annotation holds one element (FMI 2.0 schema): Items or Feedthrough"))
            }
            Some(t) if t.items.is_none() && t.feedthrough.is_none() => {
                p.push(format!("{what}: <Tool name=\"{TOOL}\"> holds neither <Items> nor <Feedthrough>"))
            }
            _ => {}
        }
        if let Some(items) = tool.and_then(|t| t.items.as_ref()) {
            if let Some(e) = check_items(v, &items.enumeration, enums, p) {
                r.items.insert(v.name.clone(), e.name.clone());
            }
        }
        let feedthrough = tool.and_then(|t| t.feedthrough.as_ref());
        let unknown = matches!(v.causality, Causality::Output | Causality::CalculatedParameter);
        match (unknown, feedthrough) {
            // Undeclared: no `dependencies`, which FMI reads as "depends on every known" (safe;
            // tests/feedthrough.rs requires a declaration on every output of the shipped FMUs).
            (_, None) => {}
            (false, Some(_)) => p.push(format!("{what}: <Feedthrough> is only for outputs and calculatedParameters")),
            (true, Some(f)) => {
                let step = input_indices(&what, &f.inputs, &by_name, p);
                let init = match &f.initialization {
                    Some(list) => input_indices(&what, list, &by_name, p),
                    None => step.clone(),
                };
                r.feedthrough.insert(v.index, (step, init));
                if let Some(list) = &f.parameters {
                    r.initial_parameters.insert(v.index, parameter_indices(&what, list, variables, p));
                }
            }
        }
    }
    r
}

/// The indices (ascending) of the inputs named in the space-separated `list`.
fn input_indices(what: &str, list: &str, by_name: &BTreeMap<&str, &Variable>, p: &mut Vec<String>) -> Vec<usize> {
    let mut deps = Vec::new();
    for name in list.split_whitespace() {
        match by_name.get(name) {
            None => p.push(format!("{what}: feedthrough input `{name}` is not a variable")),
            Some(i) if i.causality != Causality::Input => {
                p.push(format!("{what}: feedthrough `{name}` is not an input (causality {:?})", i.causality))
            }
            Some(i) if deps.contains(&i.index) => p.push(format!("{what}: feedthrough input `{name}` is listed twice")),
            Some(i) => deps.push(i.index),
        }
    }
    deps.sort_unstable();
    deps
}

/// The indices (ascending) of the parameters named in the space-separated `list`, each name a
/// parameter or a pattern with `*` wildcards that matches at least one.
fn parameter_indices(what: &str, list: &str, variables: &[Variable], p: &mut Vec<String>) -> Vec<usize> {
    let mut deps: Vec<usize> = Vec::new();
    for pattern in list.split_whitespace() {
        let matched: Vec<&Variable> = variables.iter().filter(|v| wildcard_match(pattern, &v.name)).collect();
        if matched.is_empty() {
            p.push(format!("{what}: initialization parameter `{pattern}` matches no variable"));
        }
        for v in matched {
            if v.causality != Causality::Parameter {
                p.push(format!(
                    "{what}: initialization parameter `{}` (from `{pattern}`) is not a parameter (causality {:?})",
                    v.name, v.causality
                ));
            } else if deps.contains(&v.index) {
                p.push(format!("{what}: initialization parameter `{}` is listed twice", v.name));
            } else {
                deps.push(v.index);
            }
        }
    }
    deps.sort_unstable();
    deps
}

/// `name` matches `pattern`, in which each `*` stands for any run of characters (none too).
pub fn wildcard_match(pattern: &str, name: &str) -> bool {
    let mut parts = pattern.split('*');
    let first = parts.next().unwrap_or("");
    let Some(mut rest) = name.strip_prefix(first) else { return false };
    let parts: Vec<&str> = parts.collect();
    let Some((last, middle)) = parts.split_last() else { return rest.is_empty() };
    for part in middle {
        match rest.find(part) {
            Some(at) => rest = &rest[at + part.len()..],
            None => return false,
        }
    }
    rest.len() >= last.len() && rest.ends_with(last)
}

/// A mode selector: an Integer parameter whose range is exactly the contiguous item codes of
/// `enumeration` and whose description names every item with its code.
fn check_items<'e>(
    v: &Variable,
    enumeration: &str,
    enums: &'e [EnumType],
    p: &mut Vec<String>,
) -> Option<&'e EnumType> {
    let what = v.what();
    let Some(e) = enums.iter().find(|e| e.name == enumeration) else {
        p.push(format!("{what}: <Items enumeration={enumeration:?}> is not an enumeration of <TypeDefinitions>"));
        return None;
    };
    if v.ty != VarType::Integer {
        p.push(format!("{what}: <Items> belongs on an Integer variable (a mode selector), not {:?}", v.ty));
    }
    let mut codes: Vec<i32> = e.items.iter().map(|i| i.2).collect();
    codes.sort_unstable();
    let (lo, hi) = (codes.first().copied().map(f64::from), codes.last().copied().map(f64::from));
    if codes.windows(2).any(|w| w[1] != w[0] + 1) {
        p.push(format!(
            "{what}: the codes of enumeration {:?} are not contiguous, so the range check [min, max] would accept a code that is no item",
            e.name
        ));
    }
    if v.min != lo || v.max != hi {
        p.push(format!(
            "{what}: min/max must be the item range of enumeration {:?}: min=\"{}\" max=\"{}\"",
            e.name,
            lo.unwrap_or(0.0),
            hi.unwrap_or(0.0)
        ));
    }
    let codes = codes_text(e);
    if !v.description.contains(&codes) {
        p.push(format!("{what}: the description must name the items with their codes: \"{codes}\""));
    }
    Some(e)
}

/// ` dependencies="…"` of a ModelStructure `<Unknown>`: for an output, its declared inputs; for
/// an initial unknown, its inputs during initialization and its declared parameters (every
/// parameter when it declares none: all are exact, the initial state is computed from them).
/// Variables without a declaration get no attribute.
pub fn dependencies(r: &Resolved, variables: &[Variable], v: &Variable, initial: bool) -> String {
    let Some((step, init)) = r.feedthrough.get(&v.index) else { return String::new() };
    let mut deps = if initial { init.clone() } else { step.clone() };
    if initial {
        match r.initial_parameters.get(&v.index) {
            Some(params) => deps.extend(params),
            None => deps.extend(variables.iter().filter(|k| k.causality == Causality::Parameter).map(|k| k.index)),
        }
        deps.sort_unstable();
    }
    let list: Vec<String> = deps.iter().map(|i| i.to_string()).collect();
    format!(" dependencies=\"{}\"", list.join(" "))
}
