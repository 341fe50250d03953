//! `documentation/index.html` of an FMU: the hand-written fragment (what the model is, the
//! thesis equations it implements) followed by tables generated from the model's interface, so
//! the variable list can never drift from the modelDescription.

use crate::models::Model;
use crate::Result;
use hydropneumatic_modeldesc::{Causality, VarType, Variability, Variable};
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::HashMap;
use std::fmt::Write;

/// An enumeration type: name, description, items (name, value, description).
struct EnumDoc {
    name: String,
    description: String,
    items: Vec<(String, i64, String)>,
}

/// What the tables take from the final modelDescription.xml (as packaged) rather than the interface.
#[derive(Default)]
struct Extras {
    model_description: String,
    enums: Vec<EnumDoc>,
    /// Variable name → (declaredType, displayUnit).
    declared_type: HashMap<String, String>,
    display_unit: HashMap<String, String>,
    /// DefaultExperiment attributes.
    experiment: Vec<(String, String)>,
}

fn attr(e: &BytesStart, name: &str) -> Result<Option<String>> {
    match e.try_get_attribute(name).map_err(|err| format!("modelDescription: {err}"))? {
        Some(a) => Ok(Some(a.unescape_value().map_err(|err| format!("modelDescription: {err}"))?.into_owned())),
        None => Ok(None),
    }
}

fn extras(xml: &str) -> Result<Extras> {
    let mut reader = Reader::from_str(xml);
    let mut x = Extras::default();
    let mut current_type: Option<usize> = None;
    let mut current_var: Option<String> = None;
    loop {
        match reader.read_event().map_err(|e| format!("modelDescription: {e}"))? {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                b"fmiModelDescription" => x.model_description = attr(&e, "description")?.unwrap_or_default(),
                b"SimpleType" => {
                    x.enums.push(EnumDoc {
                        name: attr(&e, "name")?.unwrap_or_default(),
                        description: attr(&e, "description")?.unwrap_or_default(),
                        items: Vec::new(),
                    });
                    current_type = Some(x.enums.len() - 1);
                }
                b"Item" => {
                    if let Some(t) = current_type {
                        let value = attr(&e, "value")?.unwrap_or_default().parse().unwrap_or(0);
                        x.enums[t].items.push((
                            attr(&e, "name")?.unwrap_or_default(),
                            value,
                            attr(&e, "description")?.unwrap_or_default(),
                        ));
                    }
                }
                b"ScalarVariable" => current_var = attr(&e, "name")?,
                b"Real" | b"Integer" | b"Boolean" | b"Enumeration" => {
                    if let Some(v) = &current_var {
                        if let Some(t) = attr(&e, "declaredType")? {
                            x.declared_type.insert(v.clone(), t);
                        }
                        if let Some(d) = attr(&e, "displayUnit")? {
                            x.display_unit.insert(v.clone(), d);
                        }
                    }
                }
                // A mode selector: an Integer whose codes are the items of an enumeration type.
                b"Items" => {
                    if let (Some(v), Some(t)) = (&current_var, attr(&e, "enumeration")?) {
                        x.declared_type.insert(v.clone(), t);
                    }
                }
                b"DefaultExperiment" => {
                    for a in e.attributes().flatten() {
                        let value = a.unescape_value().map_err(|err| format!("modelDescription: {err}"))?;
                        x.experiment.push((String::from_utf8_lossy(a.key.as_ref()).into_owned(), value.into_owned()));
                    }
                }
                _ => {}
            },
            Event::End(e) if e.name().as_ref() == b"SimpleType" => current_type = None,
            Event::End(e) if e.name().as_ref() == b"ScalarVariable" => current_var = None,
            _ => {}
        }
    }
    x.enums.retain(|e| !e.items.is_empty());
    Ok(x)
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// Start value as the XML states it; enumerations also name their item.
fn start(v: &Variable, x: &Extras) -> String {
    let has_start = !matches!(v.causality, Causality::Output | Causality::CalculatedParameter | Causality::Independent);
    if !has_start {
        return String::new();
    }
    // The number the library starts from (0 where the XML gives none).
    let value = v.start.as_ref().map_or(0.0, |s| s.value);
    match v.ty {
        VarType::Real => format!("{}", value),
        VarType::Boolean => (if value != 0.0 { "true" } else { "false" }).into(),
        VarType::Integer | VarType::Enumeration => {
            let item = x
                .declared_type
                .get(&v.name)
                .and_then(|t| x.enums.iter().find(|e| &e.name == t))
                .and_then(|e| e.items.iter().find(|(_, val, _)| *val == value as i64))
                .map(|(name, _, _)| format!(" ({name})"))
                .unwrap_or_default();
            format!("{}{item}", value as i64)
        }
        VarType::String => format!("{:?}", v.start.as_ref().map_or("", |s| s.text.as_str())),
    }
}

fn type_name(v: &Variable, x: &Extras) -> String {
    match v.ty {
        VarType::Real => "Real".into(),
        VarType::Integer => match x.declared_type.get(&v.name) {
            Some(t) => format!("Integer (codes of {t})"),
            None => "Integer".into(),
        },
        VarType::Boolean => "Boolean".into(),
        VarType::Enumeration => x.declared_type.get(&v.name).cloned().unwrap_or_else(|| "Enumeration".into()),
        VarType::String => "String".into(),
    }
}

/// The whole page.
pub fn index_html(m: &Model, model_description: &str, fragment: &str) -> Result<String> {
    let x = extras(model_description)?;
    let mut h = String::new();
    let id = esc(m.identifier());
    let _ = write!(
        h,
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{id}</title>
<style>
body {{ font-family: sans-serif; max-width: 72em; margin: 2em auto; padding: 0 1em; line-height: 1.45; }}
table {{ border-collapse: collapse; margin: 1em 0; }}
th, td {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}
th {{ background: #eee; }}
code, .name {{ font-family: monospace; }}
.eq {{ font-family: serif; font-style: italic; margin: 0.3em 2em; }}
</style>
</head>
<body>
<h1>{id}</h1>
<p>{}</p>
<p>FMI 2.0 co-simulation. GUID <code>{}</code>.</p>
"#,
        esc(&x.model_description),
        esc(&m.guid)
    );
    h.push_str(fragment.trim());
    h.push('\n');

    for (title, wanted) in [
        ("Parameters", &[Causality::Parameter, Causality::CalculatedParameter][..]),
        ("Inputs", &[Causality::Input][..]),
        ("Outputs", &[Causality::Output][..]),
        ("Other variables", &[Causality::Local, Causality::Independent][..]),
    ] {
        let vars: Vec<&Variable> = m.variables().into_iter().filter(|v| wanted.contains(&v.causality)).collect();
        if vars.is_empty() {
            continue;
        }
        let _ = writeln!(h, "<h2>{title}</h2>\n<table>\n<tr><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>");
        for v in vars {
            let unit = match (v.unit.as_deref().unwrap_or(""), x.display_unit.get(&v.name)) {
                ("", _) => String::new(),
                (u, Some(d)) => format!("{} (shown in {})", esc(u), esc(d)),
                (u, None) => esc(u),
            };
            let range = match (v.min, v.max) {
                (None, None) => String::new(),
                (lo, hi) => format!(
                    "[{}, {}]",
                    lo.map(|l| l.to_string()).unwrap_or_else(|| "−∞".into()),
                    hi.map(|h| h.to_string()).unwrap_or_else(|| "∞".into())
                ),
            };
            let _ = writeln!(
                h,
                "<tr><td class=\"name\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                esc(&v.name),
                v.vr,
                esc(&type_name(v, &x)),
                causality(v.causality),
                variability(v.variability),
                unit,
                esc(&start(v, &x)),
                range,
                esc(&v.description)
            );
        }
        h.push_str("</table>\n");
    }

    if !x.enums.is_empty() {
        h.push_str(
            "<h2>Enumerations</h2>\n<p>The codes of the mode selectors: Integer parameters (type \"Integer (codes of T)\" above), set to the value of an item.</p>\n<table>\n<tr><th>type</th><th>value</th><th>item</th><th>description</th></tr>\n",
        );
        for e in &x.enums {
            for (i, (item, value, item_description)) in e.items.iter().enumerate() {
                let first = if i == 0 {
                    format!("{} <br><small>{}</small>", esc(&e.name), esc(&e.description))
                } else {
                    String::new()
                };
                let _ = writeln!(
                    h,
                    "<tr><td>{first}</td><td>{value}</td><td class=\"name\">{}</td><td>{}</td></tr>",
                    esc(item),
                    esc(item_description)
                );
            }
        }
        h.push_str("</table>\n");
    }

    h.push_str("<h2>Default experiment and logging</h2>\n<ul>\n");
    for (k, v) in &x.experiment {
        let _ = writeln!(h, "<li><code>{}</code> = {}</li>", esc(k), esc(v));
    }
    let _ = writeln!(
        h,
        "<li>log categories: {}</li>\n</ul>\n</body>\n</html>",
        m.interface
            .log_categories
            .iter()
            .map(|(c, _)| format!("<code>{}</code>", esc(c)))
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(h)
}
