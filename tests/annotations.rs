//! The generator's vendor annotations: mode selectors (Integer parameters whose codes are the items
//! of an enumeration type) and the outputs' direct feedthrough (ModelStructure `dependencies`).

use hydropneumatic_modeldesc::{generate, Generated};

const DESCRIPTION: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Mini" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Mini" canGetAndSetFMUstate="true"/>
  <TypeDefinitions>
    <SimpleType name="Kind"><Enumeration><Item name="input" value="1"/><Item name="bump" value="2"/><Item name="harmonic" value="3"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError"/><Category name="logStatusWarning"/><Category name="logEvents"/><Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-6"/>
  <ModelVariables>
    <ScalarVariable name="kind" valueReference="1" causality="parameter" variability="fixed" description="Terrain; codes: input = 1, bump = 2, harmonic = 3">
      <Integer start="2" min="1" max="3"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="Kind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="2" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="w" valueReference="3" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="4" causality="output" variability="continuous" initial="calculated">
      <Real/>
      <Annotations><Tool name="other.tool"><Anything at="all"/></Tool><Tool name="hydropneumatic"><Feedthrough inputs="w u"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="5" causality="output" variability="continuous" initial="calculated">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
"#;

fn run(text: &str) -> Result<Generated, Vec<String>> {
    generate("Mini", text, "\"x.xml\"", "test")
}

fn with(from: &str, to: &str) -> String {
    assert!(DESCRIPTION.contains(from), "test bug: {from:?} not in the description");
    DESCRIPTION.replacen(from, to, 1)
}

fn refused(text: &str, expected: &[&str]) {
    let all = run(text).expect_err("accepted, expected an error").join("\n");
    for e in expected {
        assert!(all.contains(e), "expected {e:?} in:\n{all}");
    }
}

#[test]
fn dependencies_follow_the_declared_feedthrough() {
    let g = run(DESCRIPTION).unwrap();
    let xml = &g.model_description;
    // Outputs: y on u (index 2) and w (3), ascending; x on nothing; z undeclared: no attribute.
    let outputs = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
    assert!(outputs.contains(r#"<Unknown index="4" dependencies="2 3"/>"#), "{outputs}");
    assert!(outputs.contains(r#"<Unknown index="5" dependencies=""/>"#), "{outputs}");
    assert!(outputs.contains(r#"<Unknown index="6"/>"#), "{outputs}");
    // Initial unknowns also depend on the parameters (kind, index 1).
    let initial = &xml[xml.find("<InitialUnknowns>").unwrap()..xml.find("</InitialUnknowns>").unwrap()];
    assert!(initial.contains(r#"<Unknown index="4" dependencies="1 2 3"/>"#), "{initial}");
    assert!(initial.contains(r#"<Unknown index="5" dependencies="1"/>"#), "{initial}");
}

#[test]
fn a_mode_selector_is_an_integer_tied_to_its_items() {
    let g = run(DESCRIPTION).unwrap();
    let kind = g.interface.variables.iter().find(|v| v.name == "kind").unwrap();
    assert_eq!((kind.min, kind.max), (Some(1.0), Some(3.0)));
    assert_eq!(g.interface.annotations.items.get("kind").map(String::as_str), Some("Kind"));
    // The item constants are generated from the enumeration type.
    assert!(g.rust.contains("pub const HARMONIC: i32 = 3;"), "{}", g.rust);
}

#[test]
fn broken_mode_selectors_are_refused() {
    refused(&with(r#"min="1" max="3""#, r#"min="1" max="4""#), &["`kind`", "min=\"1\" max=\"3\""]);
    refused(&with(r#"<Integer start="2" min="1" max="3"/>"#, r#"<Integer start="2"/>"#), &["`kind`", "item range"]);
    refused(&with(r#"enumeration="Kind""#, r#"enumeration="Terrain""#), &["`kind`", "\"Terrain\""]);
    refused(
        &with("codes: input = 1, bump = 2, harmonic = 3", "input, bump or harmonic"),
        &["`kind`", "\"codes: input = 1, bump = 2, harmonic = 3\""],
    );
    refused(
        &with(r#"<Item name="harmonic" value="3"/>"#, r#"<Item name="harmonic" value="5"/>"#),
        &["`kind`", "not contiguous"],
    );
    // The start value must still lie in the range (an item).
    refused(&with(r#"<Integer start="2""#, r#"<Integer start="7""#), &["`kind`", "above max"]);
}

#[test]
fn broken_feedthrough_declarations_are_refused() {
    refused(&with(r#"inputs="w u""#, r#"inputs="w v""#), &["`y`", "`v` is not a variable"]);
    refused(&with(r#"inputs="w u""#, r#"inputs="w kind""#), &["`y`", "`kind` is not an input"]);
    refused(&with(r#"inputs="w u""#, r#"inputs="w u w""#), &["`y`", "`w` is listed twice"]);
    refused(
        &with(
            r#"<Integer start="2" min="1" max="3"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="Kind"/></Tool></Annotations>"#,
            r#"<Integer start="2" min="1" max="3"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="u"/></Tool></Annotations>"#,
        ),
        &["`kind`", "only for outputs"],
    );
}

/// A second parameter beside `kind` (index 1): `gain` (index 7), for the `parameters` lists.
fn with_gain(feedthrough_of_x: &str) -> String {
    with(
        r#"<Annotations><Tool name="hydropneumatic"><Feedthrough inputs=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="z""#,
        &format!(
            r#"<Annotations><Tool name="hydropneumatic">{feedthrough_of_x}</Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="z""#
        ),
    )
    .replace(
        "  </ModelVariables>",
        r#"    <ScalarVariable name="gain" valueReference="7" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
  </ModelVariables>"#,
    )
}

#[test]
fn initial_unknowns_depend_on_the_declared_parameters_only() {
    let initial_of = |text: &str| {
        let g = run(text).unwrap();
        let xml = &g.model_description;
        xml[xml.find("<InitialUnknowns>").unwrap()..xml.find("</InitialUnknowns>").unwrap()].to_string()
    };
    // x declares gain only: its initial value depends on index 7, not on kind (1).
    let initial = initial_of(&with_gain(r#"<Feedthrough inputs="" parameters="gain"/>"#));
    assert!(initial.contains(r#"<Unknown index="5" dependencies="7"/>"#), "{initial}");
    // y declares none: every parameter, besides its inputs.
    assert!(initial.contains(r#"<Unknown index="4" dependencies="1 2 3 7"/>"#), "{initial}");
    // An empty list: no parameter; initialization inputs and parameters combine, ascending.
    let initial = initial_of(&with_gain(r#"<Feedthrough inputs="" parameters=""/>"#));
    assert!(initial.contains(r#"<Unknown index="5" dependencies=""/>"#), "{initial}");
    let initial = initial_of(&with_gain(r#"<Feedthrough inputs="" initialization="w" parameters="gain kind"/>"#));
    assert!(initial.contains(r#"<Unknown index="5" dependencies="1 3 7"/>"#), "{initial}");
    // Wildcards: `*` matches any run, here both parameters and nothing else.
    let initial = initial_of(&with_gain(r#"<Feedthrough inputs="" parameters="*i*"/>"#));
    assert!(initial.contains(r#"<Unknown index="5" dependencies="1 7"/>"#), "{initial}");
    // The Outputs list is unchanged by `parameters` (they are not knowns at communication points).
    let g = run(&with_gain(r#"<Feedthrough inputs="" parameters="gain"/>"#)).unwrap();
    let xml = &g.model_description;
    let outputs = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
    assert!(outputs.contains(r#"<Unknown index="5" dependencies=""/>"#), "{outputs}");
}

#[test]
fn broken_parameter_declarations_are_refused() {
    refused(&with_gain(r#"<Feedthrough inputs="" parameters="gains"/>"#), &["`x`", "`gains` matches no variable"]);
    refused(&with_gain(r#"<Feedthrough inputs="" parameters="u"/>"#), &["`x`", "`u`", "is not a parameter"]);
    refused(&with_gain(r#"<Feedthrough inputs="" parameters="gain g*"/>"#), &["`x`", "`gain` is listed twice"]);
}

#[test]
fn wildcards_match_runs_of_characters() {
    use hydropneumatic_modeldesc::annotations::wildcard_match as m;
    assert!(m("station[*].L", "station[3].L") && !m("station[*].L", "station[3].L_s"));
    assert!(m("terrain.*", "terrain.kind") && !m("terrain.*", "strut.kind"));
    assert!(m("*", "") && m("a*b*c", "abc") && m("a*b*c", "a_b_b_c") && !m("a*b*c", "a_c"));
    assert!(m("exact", "exact") && !m("exact", "exactly") && !m("ab*ba", "aba"));
}
