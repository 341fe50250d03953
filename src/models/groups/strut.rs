//! The `strut.*` groups: the strut's parameters (Table 2.1) into [`StrutParams`], its outputs
//! from [`StrutOutputs`], and the strut physics's [`ParamError`] named by the FMU's variable.

use super::{integer_name, invalid_item, real_name};
use crate::model::slots::{fluid, StrutOutputSlots, StrutParamSlots};
use crate::model::{ModelError, ModelInfo, Values};
use crate::physics::strut::{DesignFlags, Fluid, ParamError, StrutOutputs, StrutParams};

/// The fluid model of code `code` of `strut.fluid`.
pub fn fluid_of(code: i32) -> Option<Fluid> {
    match code {
        fluid::INCOMPRESSIBLE => Some(Fluid::Incompressible),
        fluid::COMPRESSIBLE => Some(Fluid::Compressible),
        _ => None,
    }
}

/// The strut parameters of an FMU with the group `slots`. An unknown `strut.fluid` code is an
/// error; the numbers are checked by the physics (`StrutParams::validate`), whose error
/// [`param_error`] names.
pub fn params(info: &ModelInfo, slots: &StrutParamSlots, values: &Values) -> Result<StrutParams, ModelError> {
    let (r, i) = (&values.reals, &values.integers);
    let code = i[slots.fluid];
    let fluid = fluid_of(code).ok_or_else(|| {
        invalid_item(
            integer_name(info, slots.fluid),
            code,
            &[(fluid::INCOMPRESSIBLE, "incompressible"), (fluid::COMPRESSIBLE, "compressible")],
        )
    })?;
    Ok(StrutParams {
        a_p: r[slots.a_p],
        alpha: r[slots.alpha],
        m_fp: r[slots.m_fp],
        rho: r[slots.rho],
        n_orifices: i[slots.n_orifices],
        c_d: r[slots.c_d],
        a_o: r[slots.a_o],
        f_f: r[slots.f_f],
        f_cf: r[slots.f_cf],
        dv_p: r[slots.dv_p],
        p_g1: r[slots.p_g1],
        v_g1: r[slots.v_g1],
        gamma: r[slots.gamma],
        p_at: r[slots.p_at],
        k_s: r[slots.k_s],
        d_1: r[slots.d_1],
        d_2: r[slots.d_2],
        fluid,
        beta: r[slots.beta],
        v_1: r[slots.v_1],
        v_2: r[slots.v_2],
        dp_laminar: r[slots.dp_laminar],
    })
}

/// The FMU variable of strut physics parameter `name`: the group's member of that name, else
/// the FMU's own variable for it from `others` (`(physics name, variable name)`, e.g. the strut
/// FMU's `F_static`), else the physics name.
pub fn variable_of<'a>(info: &ModelInfo, slots: &StrutParamSlots, name: &'a str, others: &[(&str, &'a str)]) -> &'a str
where
    'static: 'a,
{
    if let Some(k) = StrutParamSlots::NAMES.iter().position(|n| *n == name) {
        let slot = slots.slots()[k];
        return if name == "n_orifices" || name == "fluid" { integer_name(info, slot) } else { real_name(info, slot) };
    }
    others.iter().find(|(n, _)| *n == name).map_or(name, |(_, v)| v)
}

/// A strut physics parameter error as the FMU's message, naming its variable, value and range.
pub fn param_error(info: &ModelInfo, slots: &StrutParamSlots, e: &ParamError, others: &[(&str, &str)]) -> ModelError {
    super::invalid(variable_of(info, slots, e.name, others), e.value, e.range)
}

/// Write the `strut.*` outputs: the strut's state `o` at compression `s` (m) and rate `v` (m/s),
/// its design's validity conditions `design` and whether the fixed-step solver is beyond the
/// compressible strut's stability limit, `rk4_beyond_stability` (both constant over a run).
pub fn write_outputs(
    slots: &StrutOutputSlots,
    values: &mut Values,
    o: &StrutOutputs,
    s: f64,
    v: f64,
    design: DesignFlags,
    rk4_beyond_stability: bool,
) {
    let r = &mut values.reals;
    r[slots.p_gas] = o.p_gas;
    r[slots.p_1] = o.p_1;
    r[slots.p_2] = o.p_2;
    r[slots.q_orifice] = o.q_orifice;
    r[slots.v_gas] = o.v_gas;
    r[slots.z_fp] = o.z_fp;
    r[slots.f] = o.f;
    r[slots.f_spring] = o.f_spring;
    r[slots.f_damping] = o.f_damping;
    r[slots.f_friction] = o.f_friction;
    r[slots.f_bumpstop] = o.f_bumpstop;
    r[slots.s] = s;
    r[slots.v] = v;
    let b = &mut values.booleans;
    b[slots.cavitation] = o.cavitation;
    b[slots.stop_beyond_gas] = design.stop_beyond_gas;
    b[slots.precharge_above_static] = design.precharge_above_static;
    b[slots.chamber_1_can_empty] = design.chamber_1_can_empty;
    b[slots.chamber_2_can_empty] = design.chamber_2_can_empty;
    b[slots.rk4_beyond_stability] = rk4_beyond_stability;
}

/// The `strut.*` real output at reals slot `slot`, if it is one: from `o`, `s`, `v` as
/// [`write_outputs`] writes them.
pub fn output_at(slots: &StrutOutputSlots, slot: usize, o: &StrutOutputs, s: f64, v: f64) -> Option<f64> {
    Some(match slot {
        x if x == slots.p_gas => o.p_gas,
        x if x == slots.p_1 => o.p_1,
        x if x == slots.p_2 => o.p_2,
        x if x == slots.q_orifice => o.q_orifice,
        x if x == slots.v_gas => o.v_gas,
        x if x == slots.z_fp => o.z_fp,
        x if x == slots.f => o.f,
        x if x == slots.f_spring => o.f_spring,
        x if x == slots.f_damping => o.f_damping,
        x if x == slots.f_friction => o.f_friction,
        x if x == slots.f_bumpstop => o.f_bumpstop,
        x if x == slots.s => s,
        x if x == slots.v => v,
        _ => return None,
    })
}
