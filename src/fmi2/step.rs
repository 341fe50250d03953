//! `fmi2DoStep`, input/output derivatives and the status getters.
//!
//! Time: after a successful step the instance's time is exactly `currentCommunicationPoint + h`
//! as the host passed them, so a host that accumulates `t += h` meets it bit for bit, and one
//! that computes `t = t0 + n·h` lands within the tolerance of [`time_matches`]. No drift is
//! accumulated on our side.

use std::ffi::c_int;

use super::guard::{Fail, FmiState, Outcome};
use super::instance::Instance;
use super::slave::{check_finite, copy_values};
use super::types::*;
use super::vars::{check_extrapolated_inputs, typed};
use crate::model::{Causality, InputSignal, Severity, VarType};

/// Relative and absolute tolerance between the host's communication point and ours.
pub const TIME_REL_TOL: f64 = 1e-9;
pub const TIME_ABS_TOL: f64 = 1e-12;

fn time_tolerance(a: f64, b: f64) -> f64 {
    TIME_ABS_TOL + TIME_REL_TOL * a.abs().max(b.abs())
}

/// Whether the host's communication point `t_c` is the instance's time `t`.
pub fn time_matches(t_c: f64, t: f64) -> bool {
    (t_c - t).abs() <= time_tolerance(t_c, t)
}

impl Instance {
    /// `fmi2DoStep`.
    pub fn do_step(&mut self, t_c: f64, h: f64) -> Outcome {
        let s = &mut self.slave;
        if !(h.is_finite() && h > 0.0) {
            return Err(Fail::rejected(format!("communicationStepSize = {h} must be positive and finite")));
        }
        if !t_c.is_finite() || !time_matches(t_c, s.time) {
            return Err(Fail::rejected(format!(
                "currentCommunicationPoint = {t_c} s does not match the instance's time {} s (tolerance {:e} s)",
                s.time,
                time_tolerance(t_c, s.time)
            )));
        }
        let t_end = t_c + h;
        if let Some(stop) = s.experiment.stop_time {
            if t_end > stop + time_tolerance(t_end, stop) {
                return Err(Fail::rejected(format!(
                    "the step to t = {t_end} s goes past stopTime = {stop} s (fmi2SetupExperiment)"
                )));
            }
        }
        if s.ders_active {
            check_extrapolated_inputs(s.info, &s.values, &s.ders, h)?;
        }
        let inputs = InputSignal { t_c, reals: &s.values.reals, ders: &s.ders };
        if let Err(e) = s.model.do_step(t_c, h, &s.values, &inputs, &mut self.log) {
            let msg = format!("step from t = {t_c} s by h = {h} s: {}", e.message);
            return Err(match e.severity {
                Severity::Discard => Fail::discard(format!("{msg}; the outputs keep their values at t = {} s", s.time)),
                Severity::Error => Fail::error(msg),
            });
        }
        // New store: inputs carried along their derivatives to t_end, then the outputs.
        copy_values(&mut s.scratch, &s.values);
        if s.ders_active {
            for var in s.info.variables {
                if var.causality == Causality::Input && var.ty == VarType::Real {
                    s.scratch.reals[var.slot] += s.ders[var.slot] * h;
                }
            }
        }
        s.model.outputs(&mut s.scratch);
        check_finite(s.info, &s.scratch).map_err(|e| Fail::error(format!("{e} at t = {t_end} s")))?;
        std::mem::swap(&mut s.values, &mut s.scratch);
        s.outputs_stale = false;
        s.time = t_end;
        s.last_successful_time = t_end;
        Ok(())
    }

    /// `fmi2SetRealInputDerivatives` (order 1, real inputs only): `u(t) = u(t_c) + du·(t − t_c)`
    /// over the following steps, until set again.
    pub fn set_real_input_derivatives(&mut self, vr: &[u32], order: &[fmi2Integer], value: &[f64]) -> Outcome {
        let info = self.slave.info;
        for ((&r, &k), &x) in vr.iter().zip(order).zip(value) {
            let var = typed(info, r, &[VarType::Real], "a Real")?;
            if var.causality != Causality::Input {
                return Err(Fail::rejected(format!(
                    "{} is not an input: only inputs have input derivatives",
                    var.name
                )));
            }
            if k != 1 {
                return Err(Fail::rejected(format!(
                    "derivative order {k} of {} is not supported (only order 1: canInterpolateInputs)",
                    var.name
                )));
            }
            if !x.is_finite() {
                return Err(Fail::rejected(format!("derivative of {} = {x} is not a finite number", var.name)));
            }
        }
        let s = &mut self.slave;
        for (&r, &x) in vr.iter().zip(value) {
            s.ders[info.lookup(r).expect("checked").slot] = x;
        }
        s.ders_active = s.ders.iter().any(|d| *d != 0.0);
        Ok(())
    }

    /// `fmi2GetRealOutputDerivatives` (order 1, real outputs).
    pub fn get_real_output_derivatives(&mut self, vr: &[u32], order: &[fmi2Integer], value: &mut [f64]) -> Outcome {
        let info = self.slave.info;
        if !self.slave.model.is_initialized() {
            return Err(Fail::rejected("no model state: fmi2ExitInitializationMode did not succeed"));
        }
        for (&r, &k) in vr.iter().zip(order) {
            let var = typed(info, r, &[VarType::Real], "a Real")?;
            if var.causality != Causality::Output {
                return Err(Fail::rejected(format!("{} is not an output", var.name)));
            }
            if k != 1 {
                return Err(Fail::rejected(format!(
                    "derivative order {k} of {} is not supported (maxOutputDerivativeOrder = 1)",
                    var.name
                )));
            }
        }
        let s = &mut self.slave;
        for ((out, &r), _) in value.iter_mut().zip(vr).zip(order) {
            let var = info.lookup(r).expect("checked");
            let d = s
                .model
                .output_derivative(var, &s.values, &s.ders)
                .ok_or_else(|| Fail::rejected(format!("{} has no output derivative", var.name)))?;
            if !d.is_finite() {
                return Err(Fail::rejected(format!("the derivative of {} is {d}", var.name)));
            }
            *out = d;
        }
        Ok(())
    }

    /// `fmi2GetStatus`: only `fmi2DoStepStatus` is fmi2Status-valued, and it is defined only
    /// while a step is pending, which never happens here.
    pub fn get_status(&mut self, kind: c_int, _value: &mut Status) -> Outcome {
        Err(Fail::rejected(match kind {
            FMI2_DO_STEP_STATUS => "fmi2DoStepStatus is only defined while an asynchronous fmi2DoStep is pending; \
                 this FMU steps synchronously and never returns fmi2Pending"
                .to_string(),
            k => format!("{} is not a fmi2Status-valued status kind", status_kind_name(k)),
        }))
    }

    pub fn get_real_status(&mut self, kind: c_int, value: &mut f64) -> Outcome {
        match kind {
            FMI2_LAST_SUCCESSFUL_TIME => {
                *value = self.slave.last_successful_time;
                Ok(())
            }
            k => Err(Fail::rejected(format!("{} is not a Real-valued status kind", status_kind_name(k)))),
        }
    }

    pub fn get_integer_status(&mut self, kind: c_int, _value: &mut fmi2Integer) -> Outcome {
        Err(Fail::rejected(format!(
            "{} is not an Integer-valued status kind (FMI 2.0 defines none)",
            status_kind_name(kind)
        )))
    }

    /// `fmi2Terminated`: the slave wants the simulation to end once it is terminated or has
    /// reached the experiment's stop time. After a discarded step it does not: the last valid
    /// state is kept and the host may restore an FMU state and retry.
    pub fn get_boolean_status(&mut self, kind: c_int, value: &mut fmi2Boolean) -> Outcome {
        match kind {
            FMI2_TERMINATED => {
                let s = &self.slave;
                let at_stop = s.experiment.stop_time.is_some_and(|stop| time_matches(s.time, stop) || s.time > stop);
                *value = if self.state == FmiState::Terminated || at_stop { FMI2_TRUE } else { FMI2_FALSE };
                Ok(())
            }
            k => Err(Fail::rejected(format!("{} is not a Boolean-valued status kind", status_kind_name(k)))),
        }
    }

    pub fn get_string_status(&mut self, kind: c_int, _value: &mut fmi2String) -> Outcome {
        Err(Fail::rejected(match kind {
            FMI2_PENDING_STATUS => {
                "fmi2PendingStatus is only defined while fmi2DoStep is pending, which never happens \
                                    (this FMU steps synchronously)"
                    .to_string()
            }
            k => format!("{} is not a String-valued status kind", status_kind_name(k)),
        }))
    }
}
