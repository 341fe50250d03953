//! The vehicle's outputs at the current state, their time derivatives
//! (`fmi2GetRealOutputDerivatives`), and the validity warnings (N20, N21).

use super::gen::{boolean, real};
use super::{Evaluation, Vehicle, THETA_WARN};
use crate::model::{Causality, Log, Values, VarInfo, VarType};
use crate::physics::scalar::{jet, Dual64};
use crate::physics::strut::DesignFlags;
use crate::physics::vehicle::dynamics::{StationModel, StationState, N_MECH};
use crate::physics::vehicle::geometry::{yw, N_DOF, N_STATIONS, PHI, YH};
use crate::physics::vehicle::ode::N_MAX;
use crate::physics::vehicle::terrain::RoadInput;
use crate::physics::vehicle::StationDomainError;

impl Vehicle {
    pub(super) fn evaluate_now(&self) -> Result<Evaluation, StationDomainError> {
        let t = self.time();
        let mut e = Evaluation { y_r: self.elevations(t), ..Default::default() };
        self.phys.evaluate_into(self.state(), &e.y_r, &self.orifice.at(t), &mut e.acc, &mut e.stations)?;
        Ok(e)
    }

    pub(super) fn warn_validity(&mut self, log: &mut dyn Log) {
        let t = self.time();
        let Some(e) = &self.current else { return };
        let st = &e.stations;
        if !self.warned_theta {
            if let Some((i, s)) = st.iter().enumerate().find(|(_, s)| s.theta.abs() > THETA_WARN) {
                self.warned_theta = true;
                log.warning(&format!(
                    "t = {t:.6} s: station[{}].theta = {:.3} rad is beyond the small-angle range |theta| <= {THETA_WARN} rad \
                     of the thesis model (note N20); the model runs as stated (warned once per run)",
                    i + 1,
                    s.theta
                ));
            }
        }
        if !self.warned_cavitation {
            if let Some((i, o)) =
                st.iter().enumerate().find_map(|(i, s)| s.strut.filter(|o| o.cavitation).map(|o| (i, o)))
            {
                self.warned_cavitation = true;
                log.warning(&format!(
                    "t = {t:.6} s: station[{}] strut chamber pressure below zero (p_1 = {:.4e} Pa, p_2 = {:.4e} Pa): a real strut \
                     would cavitate; the thesis model does not limit it (note N21; station[i].cavitation shows \
                     when; warned once per run)",
                    i + 1,
                    o.p_1,
                    o.p_2
                ));
            }
        }
    }

    /// [`crate::model::Model::outputs`].
    pub(super) fn write_outputs(&self, values: &mut Values) {
        values.reals[real::STRUT_F_STATIC] = self.phys.f_static;
        let fresh;
        let e = match &self.current {
            Some(e) => e,
            None => match self.evaluate_now() {
                Ok(e) => {
                    fresh = e;
                    &fresh
                }
                // The committed state is always inside the domain (do_step checks it); keep
                // the previous outputs otherwise.
                Err(_) => return,
            },
        };
        let (acc, st, y_r) = (&e.acc, &e.stations, &e.y_r);
        let r = &mut values.reals;
        let y = self.state();
        let (q, qd) = (&y[..N_DOF], &y[N_DOF..N_MECH]);
        r[real::Y_H] = q[YH];
        r[real::V_H] = qd[YH];
        r[real::A_H] = acc[YH];
        r[real::PHI_H] = q[PHI];
        r[real::OMEGA_H] = qd[PHI];
        r[real::ALPHA_H] = acc[PHI];
        r[real::X] = self.x;
        r[real::DRIVER_V_Z] = self.driver.vertical_velocity(qd[YH], qd[PHI]);
        r[real::DRIVER_A_Z] = self.driver.vertical_acceleration(acc[YH], acc[PHI]);
        r[real::DRIVER_A_X] = self.driver.longitudinal_acceleration(self.a_x, acc[PHI]);
        let ride = self.ride.outputs();
        r[real::RIDE_A_WZ] = ride.a_wz;
        r[real::RIDE_A_WZ_RMS] = ride.a_wz_rms;
        r[real::RIDE_A_WZ_OVERALL] = ride.a_wz_overall;
        r[real::RIDE_MTVV_Z] = ride.mtvv_z;
        r[real::RIDE_VDV_Z] = ride.vdv_z;
        r[real::RIDE_ALPHA_WE_OVERALL] = ride.alpha_we_overall;
        for i in 0..N_STATIONS {
            r[real::WHEEL_Y[i]] = q[yw(i)];
            r[real::WHEEL_V[i]] = qd[yw(i)];
            r[real::WHEEL_Y_R[i]] = y_r[i];
            r[real::STATION_THETA[i]] = st[i].theta;
            r[real::STATION_S[i]] = st[i].s;
            r[real::STATION_V[i]] = st[i].v;
            r[real::STATION_V_MOUNT[i]] = self.mounts[i].vertical_velocity(qd[YH], qd[PHI]);
            r[real::STATION_F[i]] = st[i].force;
            let o = st[i].strut.unwrap_or_default();
            r[real::STATION_P_GAS[i]] = o.p_gas;
            r[real::STATION_P_1[i]] = o.p_1;
            r[real::STATION_P_2[i]] = o.p_2;
            r[real::STATION_Q_ORIFICE[i]] = o.q_orifice;
            values.booleans[boolean::STATION_CAVITATION[i]] = o.cavitation;
            values.booleans[boolean::STATION_LARGE_ANGLE[i]] = st[i].theta.abs() > THETA_WARN;
            // The design conditions of the strut at a hydropneumatic station (constant over the
            // run, the warnings at initialization); none at a torsion-bar station.
            let design = match &self.phys.stations[i] {
                StationModel::Hydropneumatic(hp, _) => hp.strut.design_flags(),
                StationModel::Conventional(_) => DesignFlags::default(),
            };
            let b = &mut values.booleans;
            b[boolean::STATION_STOP_BEYOND_GAS[i]] = design.stop_beyond_gas;
            b[boolean::STATION_PRECHARGE_ABOVE_STATIC[i]] = design.precharge_above_static;
            b[boolean::STATION_CHAMBER_1_CAN_EMPTY[i]] = design.chamber_1_can_empty;
            b[boolean::STATION_CHAMBER_2_CAN_EMPTY[i]] = design.chamber_2_can_empty;
        }
    }

    /// The time derivative of a state output from the model's own derivatives: the state's
    /// rates q̇, the accelerations q̈ of the equations of motion (A.10) at the current state, the
    /// forward speed, the terrain's rate under each wheel (`road`: an input terrain moving along
    /// the derivatives in force now), and for the arm rotation θ_i, the
    /// shock-axis compression δ_i and its rate, and the hull points' vertical velocities the
    /// chain rule through their linear forms in q and q̇ (A.14, A.18, N13).
    /// `None` for the outputs that are not such a function of the state.
    fn state_output_derivative(&self, slot: usize, road: &RoadInput) -> Option<f64> {
        let y = self.state();
        let qd = &y[N_DOF..N_MECH];
        let acc = || self.current.as_ref().map(|e| e.acc).or_else(|| self.evaluate_now().ok().map(|e| e.acc));
        let station = |arr: &[usize; N_STATIONS]| arr.iter().position(|&w| w == slot);
        Some(match slot {
            s if s == real::Y_H => qd[YH],
            s if s == real::PHI_H => qd[PHI],
            s if s == real::V_H => acc()?[YH],
            s if s == real::OMEGA_H => acc()?[PHI],
            s if s == real::X => self.v_x,
            s if s == real::DRIVER_V_Z => {
                let a = acc()?;
                self.driver.vertical_acceleration(a[YH], a[PHI])
            }
            _ => {
                if let Some(i) = station(&real::WHEEL_Y) {
                    qd[yw(i)]
                } else if let Some(i) = station(&real::WHEEL_V) {
                    acc()?[yw(i)]
                } else if let Some(i) = station(&real::STATION_THETA) {
                    self.phys.kin.stations[i].theta.eval(qd[YH], qd[PHI], qd[yw(i)])
                } else if let Some(i) = station(&real::STATION_S) {
                    self.phys.kin.stations[i].delta.eval(qd[YH], qd[PHI], qd[yw(i)])
                } else if let Some(i) = station(&real::STATION_V) {
                    let a = acc()?;
                    self.phys.kin.stations[i].delta.eval(a[YH], a[PHI], a[yw(i)])
                } else if let Some(i) = station(&real::STATION_V_MOUNT) {
                    let a = acc()?;
                    self.mounts[i].vertical_acceleration(a[YH], a[PHI])
                } else if let Some(i) = station(&real::WHEEL_Y_R) {
                    self.terrain.elevation_rates(self.time(), self.x, self.v_x, road)[i]
                } else {
                    return None;
                }
            }
        })
    }

    /// The rate of an output that is not a function of the state alone but of its evaluation
    /// (the accelerations, station forces, pressures and orifice flows), read from the rates
    /// `e` of the evaluation ([`Self::evaluation_rates`]; each output is linear in them).
    fn evaluated_rate(&self, slot: usize, e: &Evaluation) -> Option<f64> {
        let station = |arr: &[usize; N_STATIONS]| arr.iter().position(|&w| w == slot);
        let strut = |i: usize| e.stations[i].strut.unwrap_or_default();
        Some(match slot {
            s if s == real::A_H => e.acc[YH],
            s if s == real::ALPHA_H => e.acc[PHI],
            s if s == real::DRIVER_A_Z => self.driver.vertical_acceleration(e.acc[YH], e.acc[PHI]),
            // The forward acceleration is held over a step: its rate is 0.
            s if s == real::DRIVER_A_X => self.driver.longitudinal_acceleration(0.0, e.acc[PHI]),
            _ => {
                if let Some(i) = station(&real::STATION_F) {
                    e.stations[i].force
                } else if let Some(i) = station(&real::STATION_P_GAS) {
                    strut(i).p_gas
                } else if let Some(i) = station(&real::STATION_P_1) {
                    strut(i).p_1
                } else if let Some(i) = station(&real::STATION_P_2) {
                    strut(i).p_2
                } else if let Some(i) = station(&real::STATION_Q_ORIFICE) {
                    strut(i).q_orifice
                } else {
                    return None;
                }
            }
        })
    }

    /// The time rates of the evaluated outputs now: the state as dual numbers carrying its own
    /// rates ẏ = f(y), the terrain under each wheel and the orifice factors carrying theirs
    /// (`road` and `du`: the input derivatives in force now), through
    /// [`crate::physics::vehicle::dynamics::Vehicle::evaluate_into`]: exact, no differences.
    fn evaluation_rates(&self, road: &RoadInput, du: &[f64; N_STATIONS]) -> Option<Evaluation> {
        let (y, t, n) = (self.state(), self.time(), self.phys.n_states());
        let y_r = self.elevations(t);
        let dy_r = self.terrain.elevation_rates(t, self.x, self.v_x, road);
        let u = self.orifice.at(t);
        let mut dy = [0.0; N_MAX];
        self.phys.rhs(y, &y_r, &u, &mut dy[..n]).ok()?;
        let yj: [Dual64; N_MAX] = std::array::from_fn(|k| if k < n { jet(y[k], dy[k]) } else { jet(0.0, 0.0) });
        let y_rj = std::array::from_fn(|i| jet(y_r[i], dy_r[i]));
        let uj = std::array::from_fn(|i| jet(u[i], du[i]));
        let mut acc = [jet(0.0, 0.0); N_DOF];
        let mut st = [StationState::zero(); N_STATIONS];
        self.phys.evaluate_into(&yj[..n], &y_rj, &uj, &mut acc, &mut st).ok()?;
        Some(Evaluation { acc: acc.map(|a| a.eps), stations: st.map(|s| s.rates()), y_r: dy_r })
    }

    /// [`crate::model::Model::output_derivative`]: exact for every real output, the state
    /// outputs from the state's rates ([`Self::state_output_derivative`]), the evaluated ones
    /// from [`Self::evaluation_rates`]; the inputs move along `ders` (by slot), the derivatives
    /// in force now: the terrain inputs y_R[i] (an input terrain) and the orifice factors of
    /// the hydropneumatic stations (the others hold u = 1).
    pub(super) fn output_derivative_of(&self, var: &VarInfo, ders: &[f64]) -> Option<f64> {
        let road = RoadInput { dy: real::Y_R.map(|s| ders[s]), ..self.road };
        if let Some(d) = self.state_output_derivative(var.slot, &road) {
            return Some(d);
        }
        if var.causality != Causality::Output || var.ty != VarType::Real {
            return None;
        }
        let du = std::array::from_fn(|i| if self.hydropneumatic(i) { ders[real::STATION_U_ORIFICE[i]] } else { 0.0 });
        self.evaluated_rate(var.slot, &self.evaluation_rates(&road, &du)?)
    }
}
