//! Mode selectors through the C API as libcosim and ecos set them: Integer variables, every item
//! code accepted, a code outside the items refused with an error naming the variable.

use crate::common;

use common::*;
use hydropneumatic::model::VarType;

/// The mode selectors of a packaged model description (Integers carrying our `<Items>`).
fn mode_selectors(xml: &str) -> Vec<String> {
    let mut out = Vec::new();
    for chunk in xml.split("<ScalarVariable").skip(1) {
        let body = &chunk[..chunk.find("</ScalarVariable>").unwrap_or(chunk.len())];
        if body.contains("<Items enumeration=") {
            let name = body.split("name=\"").nth(1).unwrap().split('"').next().unwrap();
            out.push(name.to_string());
        }
    }
    out
}

#[test]
fn every_mode_selector_is_an_integer_that_takes_its_codes_and_refuses_others() {
    let mut seen = 0;
    for entry in models() {
        for name in mode_selectors(entry.model_description) {
            seen += 1;
            let v = entry.info.variables.iter().find(|v| v.name == name).unwrap();
            assert_eq!(v.ty, VarType::Integer, "{name}");
            let (lo, hi) = (v.min.unwrap() as i32, v.max.unwrap() as i32);
            let f = Fmu::new(entry);
            for code in lo..=hi {
                assert_eq!(unsafe { (api().SetInteger)(f.c, &v.vr, 1, &code) }, OK, "{name} = {code}");
            }
            for bad in [lo - 1, hi + 1] {
                assert_eq!(unsafe { (api().SetInteger)(f.c, &v.vr, 1, &bad) }, ERROR, "{name} = {bad}");
                assert!(f.logged(&format!("{name} = {bad} is outside")), "{name}: {:?}", f.records());
            }
        }
    }
    // strut: fluid, method, input_extrapolation; isolator: fluid, method, spring,
    // excitation.kind; vehicle: + 5 stations, terrain, sizing, terrain.interpolation; driveline:
    // solver.method, mode; skyhook controller: mode, variant; sprung mass: excitation.kind,
    // F_extrapolation; road profile: x_source, terrain.kind, terrain.interpolation
    assert_eq!(seen, 3 + 4 + 10 + 2 + 2 + 2 + 3);
}
