//! The 7-DOF equations of motion about static equilibrium (Lagrange, A.1 with +∂D/∂q̇;
//! note N13):
//!
//!   M q̈ = −∂U_track/∂q − Σ_i T_i(ρ_i) ∂ρ_i/∂q − Σ_i F_i ∂δ_i/∂q
//!
//! with M from A.10/A.15 (constant), U_track the tire/pad and track springs (A.17, A.18),
//! T_i the torsion-bar torque with arm stops (N14), F_i the axial force of a damper (N15) or the
//! dynamic force of a hydropneumatic strut (N16; static forces balance gravity and cancel, N1).
//! Every term vanishes at q = q̇ = 0 on flat ground: at rest nothing moves.
//!
//! State vector y = (q, q̇, internal states of the compressible struts, 4 per strut).

use crate::physics::scalar::{Dual64, Scalar};
use crate::physics::strut::{DomainError, StrutOutputs, StrutParams};

use super::damper::Damper;
use super::geometry::{yw, Kinematics, VehicleGeometry, N_DOF, N_STATIONS, PHI, YH};
use super::hp_station::{static_force, HpStation, Sizing};
use super::mass_matrix::{Inertia, MassMatrix, Mat7};
use super::station::{Conventional, StationKind};
use super::stiffness::{Mode, StationRates};
use super::torsion_bar::TorsionBar;
use super::track::{Track, TrackParams};
use super::ParamError;

/// Number of mechanical states (q, q̇).
pub const N_MECH: usize = 2 * N_DOF;

/// A strut left its physical domain (gas or chamber volume ≤ 0, non-finite state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationDomainError {
    /// Station index 0 … 4.
    pub station: usize,
    pub error: DomainError,
}

impl std::fmt::Display for StationDomainError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "strut of station[{}]: {}", self.station + 1, self.error)
    }
}

impl std::error::Error for StationDomainError {}

/// Parameters of the vehicle (Tables 4.1–4.3), the station kinds and the struts.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleParams {
    pub geometry: VehicleGeometry,
    pub inertia: Inertia,
    pub track: TrackParams,
    pub torsion_bar: TorsionBar,
    pub damper: Damper,
    pub kinds: [StationKind; N_STATIONS],
    /// Strut of every hydropneumatic station (Table 4.2, N16).
    pub strut: StrutParams,
    pub sizing: Sizing,
}

impl VehicleParams {
    /// Tables 4.1–4.3 with the given station kinds; struts per Table 4.2 and N16.
    pub fn thesis(kinds: [StationKind; N_STATIONS]) -> Self {
        VehicleParams {
            geometry: VehicleGeometry::thesis(),
            inertia: Inertia::thesis(),
            track: TrackParams::thesis(),
            torsion_bar: TorsionBar::thesis(),
            damper: Damper::thesis(),
            kinds,
            strut: thesis_strut(),
            sizing: Sizing::Equilibrium,
        }
    }
}

/// Table 4.2 strut with note N16 (stops K_s = 3e7 N/m, d = 0.1 m; M_fp = 0;
/// incompressible) and N4's chamber-volume rule for A_p = 0.012 m² (compressible variant).
pub fn thesis_strut() -> StrutParams {
    StrutParams {
        a_p: 0.012,
        alpha: 1.0,
        m_fp: 0.0,
        rho: 797.68,
        n_orifices: 4,
        c_d: 0.8,
        a_o: 3.17e-5,
        f_f: 444.8,
        f_cf: 0.0,
        dv_p: 0.001,
        p_g1: 850_000.0,
        v_g1: 1.401e-3,
        gamma: 1.4,
        p_at: 101_300.0,
        k_s: 3.0e7,
        d_1: 0.1,
        d_2: 0.1,
        fluid: crate::physics::strut::Fluid::Incompressible,
        beta: 1.374e9,
        v_1: 2.4e-3,
        v_2: 2.4e-3,
        dp_laminar: 10.0,
    }
}

/// What acts at a station.
// Unboxed on purpose: stations are evaluated in every right-hand side, an indirection per call costs more
// than the size.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum StationModel {
    Conventional(Conventional),
    /// The strut and the offset of its internal states in y.
    Hydropneumatic(HpStation, usize),
}

/// Kinematic and force state of one station at one instant (outputs, diagnostics); over
/// [`Dual64`] each with its time rate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StationState<S = f64> {
    /// Arm rotation θ_i from static (A.14), rad.
    pub theta: S,
    /// Torsion-bar twist ρ_i = θ_i − φ_h, rad.
    pub rho: S,
    /// Shock-axis compression δ_i from static (m) and its rate (m/s).
    pub s: S,
    pub v: S,
    /// Axial force of the damper or strut (N, positive pushing the mounts apart): the damper
    /// force, or the strut's total force (static + dynamic); 0 for a bare torsion bar.
    pub force: S,
    /// Torsion-bar torque (N m).
    pub torque: S,
    /// Strut outputs at a hydropneumatic station.
    pub strut: Option<StrutOutputs<S>>,
}

impl<S: Scalar> StationState<S> {
    /// All zero, without strut outputs (to be filled by [`Vehicle::evaluate_into`]).
    pub fn zero() -> Self {
        let z = S::from(0.0);
        StationState { theta: z, rho: z, s: z, v: z, force: z, torque: z, strut: None }
    }
}

impl StationState<Dual64> {
    /// The time rates.
    pub fn rates(&self) -> StationState {
        StationState {
            theta: self.theta.eps,
            rho: self.rho.eps,
            s: self.s.eps,
            v: self.v.eps,
            force: self.force.eps,
            torque: self.torque.eps,
            strut: self.strut.map(|o| o.rates()),
        }
    }
}

/// The vehicle: kinematics, factored mass matrix, track, stations.
#[derive(Debug, Clone)]
pub struct Vehicle {
    pub kin: Kinematics,
    pub mass: MassMatrix,
    pub track: Track,
    pub stations: [StationModel; N_STATIONS],
    /// Static force of the hydropneumatic stations (N17), N.
    pub f_static: f64,
    n_states: usize,
    /// Absolute-tolerance scales of the state vector (padded with 1 up to N_MAX).
    scales: [f64; super::ode::N_MAX],
}

impl Vehicle {
    /// Build the vehicle: validate, derive the kinematics, size the struts, assemble and factor
    /// M. Returns the vehicle and the struts' design warnings.
    pub fn new(p: &VehicleParams) -> Result<(Self, Vec<String>), ParamError> {
        let kin = Kinematics::new(&p.geometry)?;
        let track = Track::new(&p.track, &kin)?;
        if p.kinds.iter().any(|k| *k != StationKind::Hydropneumatic) {
            p.torsion_bar.validate()?;
        }
        if p.kinds.contains(&StationKind::TorsionBarDamper) {
            p.damper.validate()?;
        }
        let g = &p.geometry;
        let f_static = static_force(p.sizing, p.inertia.m_h, &kin, g.r_arm, g.r_s, g.theta_o);
        let mut warnings = Vec::new();
        let mut hp: Option<HpStation> = None;
        if p.kinds.contains(&StationKind::Hydropneumatic) {
            let (st, w) = HpStation::new(&p.strut, f_static)?;
            warnings = w;
            hp = Some(st);
        }
        let mut stations = Vec::with_capacity(N_STATIONS);
        let mut m_axial = [0.0; N_STATIONS];
        let mut offset = N_MECH;
        for (i, kind) in p.kinds.iter().enumerate() {
            stations.push(match kind {
                StationKind::TorsionBar => {
                    StationModel::Conventional(Conventional { bar: p.torsion_bar, damper: None })
                }
                StationKind::TorsionBarDamper => {
                    StationModel::Conventional(Conventional { bar: p.torsion_bar, damper: Some(p.damper) })
                }
                StationKind::Hydropneumatic => {
                    let st = hp.expect("built above");
                    m_axial[i] = st.axial_inertia();
                    let here = offset;
                    offset += st.n_states();
                    StationModel::Hydropneumatic(st, here)
                }
            });
        }
        let mass = MassMatrix::new(&kin, &p.inertia, &m_axial)?;
        let stations: [StationModel; N_STATIONS] = stations.try_into().expect("five stations");
        let mut v =
            Vehicle { kin, mass, track, stations, f_static, n_states: offset, scales: [1.0; super::ode::N_MAX] };
        v.scales = v.typical_magnitudes();
        Ok((v, warnings))
    }

    /// Absolute-tolerance scales: 1 cm, 0.01 rad, 0.1 m/s, 0.1 rad/s; strut internal states
    /// (z_fp, v_fp, p_1, p_2) by 1 cm, 0.1 m/s and the static gas pressure.
    fn typical_magnitudes(&self) -> [f64; super::ode::N_MAX] {
        let mut s = [1.0; super::ode::N_MAX];
        for (k, v) in s.iter_mut().enumerate().take(N_MECH) {
            *v = if k < N_DOF { 0.01 } else { 0.1 };
        }
        for m in &self.stations {
            if let StationModel::Hydropneumatic(st, off) = m {
                if st.compressible() {
                    let p = st.strut.stat.p_3phi;
                    s[*off..*off + 4].copy_from_slice(&[0.01, 0.1, p, p]);
                }
            }
        }
        s
    }

    /// Absolute-tolerance scale of each state (see [`Vehicle::typical_magnitudes`]), N_MAX long.
    #[inline]
    pub fn scales(&self) -> &[f64; super::ode::N_MAX] {
        &self.scales
    }

    /// Total length of the state vector.
    pub fn n_states(&self) -> usize {
        self.n_states
    }

    /// The state at static equilibrium: q = q̇ = 0, struts at their static internal state.
    pub fn static_state(&self) -> Vec<f64> {
        let mut y = vec![0.0; self.n_states];
        for m in &self.stations {
            if let StationModel::Hydropneumatic(st, off) = m {
                if st.compressible() {
                    y[*off..*off + 4].copy_from_slice(&st.static_state());
                }
            }
        }
        y
    }

    /// Generalized forces Q and, for compressible struts, their internal rates into `dy`;
    /// with `states`, also the stations' kinematic and force states, and the strut outputs
    /// where they do not depend on the accelerations (an incompressible strut without
    /// floating-piston inertia); the others are left `None` for [`Vehicle::evaluate_into`].
    /// Over dual numbers (state, terrain and orifice factors with their rates) the forces
    /// carry their rates, and `dy` is not written (pass `None`).
    #[inline(always)]
    fn forces<S: Scalar>(
        &self,
        y: &[S],
        y_r: &[S; N_STATIONS],
        u: &[S; N_STATIONS],
        mut dy: Option<&mut [f64]>,
        mut states: Option<&mut [StationState<S>; N_STATIONS]>,
    ) -> Result<[S; N_DOF], StationDomainError> {
        let zero = S::from(0.0);
        let mut q = [zero; N_DOF];
        let mut qd = [zero; N_DOF];
        q.copy_from_slice(&y[..N_DOF]);
        qd.copy_from_slice(&y[N_DOF..N_MECH]);
        let mut f = [zero; N_DOF];
        self.track.add_forces(&q, y_r, &mut f);
        for (i, (k, model)) in self.kin.stations.iter().zip(&self.stations).enumerate() {
            let (yh, ph, ywi) = (q[YH], q[PHI], q[yw(i)]);
            let (torque, axial) = match model {
                StationModel::Conventional(c) => {
                    let rho = k.rho.eval(yh, ph, ywi);
                    let torque = c.bar.torque(rho);
                    let fa = match &c.damper {
                        Some(d) => d.force(k.delta.eval(qd[YH], qd[PHI], qd[yw(i)])),
                        None => zero,
                    };
                    if let Some(st) = states.as_deref_mut() {
                        let out = &mut st[i];
                        out.theta = k.theta.eval(yh, ph, ywi);
                        out.rho = rho;
                        out.s = k.delta.eval(yh, ph, ywi);
                        out.v = k.delta.eval(qd[YH], qd[PHI], qd[yw(i)]);
                        out.torque = torque;
                        out.force = fa;
                        out.strut = None;
                    }
                    (torque, fa)
                }
                StationModel::Hydropneumatic(hp, off) => {
                    let s = k.delta.eval(yh, ph, ywi);
                    let v = k.delta.eval(qd[YH], qd[PHI], qd[yw(i)]);
                    let n = hp.n_states();
                    let domain = |error| StationDomainError { station: i, error };
                    let x = &y[*off..*off + n];
                    let dx = dy.as_deref_mut().map(|dy| &mut dy[*off..*off + n]);
                    match states.as_deref_mut() {
                        None => (zero, hp.force_dyn(s, v, u[i], x, dx).map_err(domain)?),
                        Some(st) => {
                            let out = &mut st[i];
                            out.theta = k.theta.eval(yh, ph, ywi);
                            out.rho = k.rho.eval(yh, ph, ywi);
                            out.s = s;
                            out.v = v;
                            out.torque = zero;
                            out.strut = None;
                            if n == 0 && hp.axial_inertia() == 0.0 {
                                // Incompressible without floating-piston inertia: the outputs do
                                // not depend on the acceleration, so they give the force too
                                // (one gas-law evaluation per station instead of two).
                                let o = hp.outputs(s, v, zero, u[i], x).map_err(domain)?;
                                out.force = o.f;
                                out.strut = Some(o);
                                (zero, o.f_dyn)
                            } else {
                                (zero, hp.force_dyn(s, v, u[i], x, dx).map_err(domain)?)
                            }
                        }
                    }
                }
            };
            // Q = −T ∂ρ/∂q − F ∂δ/∂q (A.17; N13 virtual work along the shock axis).
            f[YH] -= torque * k.rho.c_yh + axial * k.delta.c_yh;
            f[PHI] -= torque * k.rho.c_phi + axial * k.delta.c_phi;
            f[yw(i)] -= torque * k.rho.c_yw + axial * k.delta.c_yw;
        }
        Ok(f)
    }

    #[inline(always)]
    fn solve<S: Scalar>(&self, f: &[S; N_DOF], acc: &mut [S]) {
        for (a, row) in acc.iter_mut().zip(&self.mass.inv_rows) {
            *a = row.iter().zip(f).map(|(&m, &f)| f * m).sum();
        }
    }

    /// Right-hand side dy/dt at terrain elevations `y_r` and orifice factors `u`.
    #[inline(always)]
    pub fn rhs(
        &self,
        y: &[f64],
        y_r: &[f64; N_STATIONS],
        u: &[f64; N_STATIONS],
        dy: &mut [f64],
    ) -> Result<(), StationDomainError> {
        let f = self.forces(y, y_r, u, Some(&mut *dy), None)?;
        dy[..N_DOF].copy_from_slice(&y[N_DOF..N_MECH]);
        self.solve(&f, &mut dy[N_DOF..N_MECH]);
        Ok(())
    }

    /// Predicted time (s) from state `y` with derivative `dy` to the next kink of a station's
    /// force law: a torsion bar reaching its arm stop, a damper its break velocity, a strut its
    /// friction band edge or stop (linear predictions, see [`TorsionBar::time_to_stop`],
    /// [`Damper::time_to_kink`], [`crate::physics::strut::Strut::time_to_kink`]). ∞ when none
    /// is ahead.
    pub fn time_to_kink(&self, y: &[f64], dy: &[f64]) -> f64 {
        let (q, qd, qdd) = (&y[..N_DOF], &y[N_DOF..N_MECH], &dy[N_DOF..N_MECH]);
        let mut tau = f64::INFINITY;
        for (i, (k, model)) in self.kin.stations.iter().zip(&self.stations).enumerate() {
            let w = yw(i);
            match model {
                StationModel::Conventional(c) => {
                    let rho = k.rho.eval(q[YH], q[PHI], q[w]);
                    let rho_dot = k.rho.eval(qd[YH], qd[PHI], qd[w]);
                    tau = tau.min(c.bar.time_to_stop(rho, rho_dot));
                    if let Some(d) = &c.damper {
                        let v = k.delta.eval(qd[YH], qd[PHI], qd[w]);
                        let a = k.delta.eval(qdd[YH], qdd[PHI], qdd[w]);
                        tau = tau.min(d.time_to_kink(v, a));
                    }
                }
                StationModel::Hydropneumatic(st, _) => {
                    let s = k.delta.eval(q[YH], q[PHI], q[w]);
                    let v = k.delta.eval(qd[YH], qd[PHI], qd[w]);
                    let a = k.delta.eval(qdd[YH], qdd[PHI], qdd[w]);
                    tau = tau.min(st.strut.time_to_kink(s, v, a));
                }
            }
        }
        tau
    }

    /// Accelerations q̈ and every station's state at `y`.
    pub fn evaluate(
        &self,
        y: &[f64],
        y_r: &[f64; N_STATIONS],
        u: &[f64; N_STATIONS],
    ) -> Result<([f64; N_DOF], [StationState; N_STATIONS]), StationDomainError> {
        let mut acc = [0.0; N_DOF];
        let mut st = [StationState::default(); N_STATIONS];
        self.evaluate_into(y, y_r, u, &mut acc, &mut st)?;
        Ok((acc, st))
    }

    /// [`Vehicle::evaluate`] into the caller's arrays (no copies of the station states); on
    /// error their content is unspecified.
    ///
    /// Over dual numbers — `y` with its rates ẏ = f(y) from [`Vehicle::rhs`], the terrain and
    /// orifice factors with theirs — the accelerations come with their rates, the jerks
    /// M⁻¹ dQ/dt (M is constant, A.10), and every station state with its rate: the exact time
    /// derivatives of the outputs along the trajectory.
    pub fn evaluate_into<S: Scalar>(
        &self,
        y: &[S],
        y_r: &[S; N_STATIONS],
        u: &[S; N_STATIONS],
        acc: &mut [S; N_DOF],
        st: &mut [StationState<S>; N_STATIONS],
    ) -> Result<(), StationDomainError> {
        let f = self.forces(y, y_r, u, None, Some(st))?;
        self.solve(&f, acc);
        for (i, (k, model)) in self.kin.stations.iter().zip(&self.stations).enumerate() {
            if let StationModel::Hydropneumatic(hp, off) = model {
                let out = &mut st[i];
                if out.strut.is_some() {
                    continue; // evaluated with the forces
                }
                let a = k.delta.eval(acc[YH], acc[PHI], acc[yw(i)]);
                let o = hp
                    .outputs(out.s, out.v, a, u[i], &y[*off..*off + hp.n_states()])
                    .map_err(|error| StationDomainError { station: i, error })?;
                out.force = o.f;
                out.strut = Some(o);
            }
        }
        Ok(())
    }

    /// Mechanical energy about static: ½ q̇ᵀ M q̇ + U_track + Σ bar energy (J). Exact for
    /// conventional stations (a strut's gas energy is not included).
    pub fn energy(&self, y: &[f64], y_r: &[f64; N_STATIONS]) -> f64 {
        let mut q = [0.0; N_DOF];
        let mut qd = [0.0; N_DOF];
        q.copy_from_slice(&y[..N_DOF]);
        qd.copy_from_slice(&y[N_DOF..N_MECH]);
        let mut e = self.mass.kinetic_energy(&qd) + self.track.energy(&q, y_r);
        for (i, (k, model)) in self.kin.stations.iter().zip(&self.stations).enumerate() {
            if let StationModel::Conventional(c) = model {
                e += c.bar.energy(k.rho.eval(q[YH], q[PHI], q[yw(i)]));
            }
        }
        e
    }

    /// Linear rates of each station about static (for the modal analysis).
    pub fn station_rates(&self) -> [StationRates; N_STATIONS] {
        let mut r = [StationRates::default(); N_STATIONS];
        for (ri, model) in r.iter_mut().zip(&self.stations) {
            match model {
                StationModel::Conventional(c) => ri.k_torsion = c.bar.rate(0.0),
                StationModel::Hydropneumatic(h, _) => ri.k_axial = h.static_rate(),
            }
        }
        r
    }

    /// Linearised stiffness about static.
    pub fn linear_stiffness(&self) -> Mat7 {
        super::stiffness::assemble(&self.kin, &self.track, &self.station_rates())
    }

    /// Undamped natural modes about static, ascending in frequency.
    pub fn modes(&self) -> Vec<Mode> {
        super::stiffness::modes(&self.mass, &self.linear_stiffness())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::strut::Fluid;
    use crate::physics::vehicle::ode::{OrificeInput, VehicleOde, N_MAX};
    use crate::physics::vehicle::terrain::{Drive, RoadInput, Terrain};
    use crate::solver::{Method, Settings, SolverState};
    use StationKind::{Hydropneumatic as H, TorsionBar as T, TorsionBarDamper as D};

    const OPEN: [f64; 5] = [1.0; 5];

    fn build(p: &VehicleParams) -> Vehicle {
        Vehicle::new(p).unwrap().0
    }

    fn frequencies_in_bands(v: &Vehicle, label: &str) -> Vec<(f64, bool)> {
        let modes = v.modes();
        for m in &modes {
            eprintln!("{label}: {:8.3} Hz  hull share {:.3}", m.frequency, m.hull_share);
        }
        // Two hull modes (bounce, pitch) in 1–2 Hz (Ch. 6.3, [34]); five wheel modes in 9–14 Hz (C6.5).
        let hull: Vec<_> = modes.iter().filter(|m| m.hull_share > 0.5).collect();
        let wheel: Vec<_> = modes.iter().filter(|m| m.hull_share <= 0.5).collect();
        assert_eq!(hull.len(), 2, "{label}");
        assert_eq!(wheel.len(), 5, "{label}");
        assert!(hull.iter().all(|m| (1.0..2.0).contains(&m.frequency)), "{label}: hull modes");
        assert!(wheel.iter().all(|m| (9.0..14.0).contains(&m.frequency)), "{label}: wheel modes");
        modes.iter().map(|m| (m.frequency, m.hull_share > 0.5)).collect()
    }

    #[test]
    fn natural_frequencies_in_the_thesis_bands() {
        let conv = frequencies_in_bands(&build(&VehicleParams::thesis(StationKind::CONVENTIONAL)), "conventional");
        // Pitch 1.464 Hz, bounce 1.743 Hz (documented in docs/vehicle-model.md).
        assert!((conv[0].0 - 1.464).abs() < 5e-3 && (conv[1].0 - 1.743).abs() < 5e-3, "{conv:?}");
        let hp = frequencies_in_bands(&build(&VehicleParams::thesis(StationKind::HYDROPNEUMATIC)), "hydropneumatic");
        let mut p = VehicleParams::thesis(StationKind::HYDROPNEUMATIC);
        p.sizing = Sizing::ThesisA5;
        let a5 = frequencies_in_bands(&build(&p), "hydropneumatic thesis_A5");
        // The equilibrium-sized strut (425.7 kN/m on δ, 325.6 kN/m at the wheel) is stiffer than
        // the torsion bar it replaces (231.3 kN/m at the wheel), the A.5-sized one softer.
        assert!(hp[1].0 > conv[1].0 && a5[1].0 < conv[1].0, "{hp:?} {a5:?}");
    }

    #[test]
    fn strut_sizing_follows_note_n17() {
        let v = build(&VehicleParams::thesis(StationKind::HYDROPNEUMATIC));
        assert!((v.f_static - 19_896.6).abs() < 0.1, "{}", v.f_static);
        let StationModel::Hydropneumatic(st, _) = &v.stations[0] else { panic!() };
        assert!((st.strut.stat.p_3phi - 1.7594e6).abs() < 100.0, "{}", st.strut.stat.p_3phi);
        assert!((st.strut.stat.v_3phi - 0.8332e-3).abs() < 1e-7, "{}", st.strut.stat.v_3phi);
        assert!((st.static_rate() - 425.7e3).abs() < 100.0, "{}", st.static_rate());
        let mut p = VehicleParams::thesis(StationKind::HYDROPNEUMATIC);
        p.sizing = Sizing::ThesisA5;
        let v = build(&p);
        assert!((v.f_static - 9_023.0).abs() < 1.0, "{}", v.f_static);
        let StationModel::Hydropneumatic(st, _) = &v.stations[4] else { panic!() };
        assert!((st.strut.stat.p_3phi - 0.8532e6).abs() < 200.0, "{}", st.strut.stat.p_3phi);
        assert!((st.static_rate() - 123.1e3).abs() < 100.0, "{}", st.static_rate());
    }

    #[test]
    fn at_rest_on_flat_ground_nothing_accelerates() {
        let mixes = [[D, T, T, T, D], [H, T, T, T, H], [T; 5], [D; 5], [H; 5], [H, D, T, D, H], [T, H, D, H, T]];
        for fluid in [Fluid::Incompressible, Fluid::Compressible] {
            for kinds in mixes {
                let mut p = VehicleParams::thesis(kinds);
                p.strut.fluid = fluid;
                p.strut.m_fp = 1.0;
                let v = build(&p);
                let y = v.static_state();
                let mut dy = vec![1.0; v.n_states()];
                v.rhs(&y, &[0.0; 5], &OPEN, &mut dy).unwrap();
                assert!(dy.iter().all(|&d| d == 0.0), "{fluid:?} {kinds:?}: {dy:?}");
            }
        }
    }

    #[test]
    fn compressible_strut_needs_a_floating_piston_mass() {
        let mut p = VehicleParams::thesis(StationKind::HYDROPNEUMATIC);
        p.strut.fluid = Fluid::Compressible;
        p.strut.m_fp = 0.0;
        // Named by the strut's own symbol; the FMU glue prefixes `strut.`.
        match Vehicle::new(&p).unwrap_err() {
            ParamError::Strut(e) => assert_eq!((e.name, e.value), ("M_fp", 0.0)),
            e => panic!("{e}"),
        }
    }

    #[test]
    fn power_balance_of_the_conservative_forces() {
        // d/dt(T + U) = q̇ᵀ(M q̈ + ∂U/∂q) = 0 for the undamped vehicle at any state, including
        // states on the arm stops: checks that the forces are the gradient of the energy.
        let v = build(&VehicleParams::thesis([T; 5]));
        let y: Vec<f64> = [0.05, -0.03, 0.12, -0.02, 0.01, 0.2, -0.1, 0.3, 0.1, -0.5, 0.2, 0.4, -0.3, 0.1].to_vec();
        let mut dy = vec![0.0; 14];
        v.rhs(&y, &[0.0; 5], &OPEN, &mut dy).unwrap();
        let h = 1e-6;
        let (mut yp, mut ym) = (y.clone(), y.clone());
        for k in 0..14 {
            yp[k] += h * dy[k];
            ym[k] -= h * dy[k];
        }
        let de = (v.energy(&yp, &[0.0; 5]) - v.energy(&ym, &[0.0; 5])) / (2.0 * h);
        let scale = v.mass.kinetic_energy(&y[7..14].try_into().unwrap());
        assert!(de.abs() < 1e-6 * scale, "dE/dt = {de} (KE {scale})");
        // Some station is on its stop at this state, so the test covers the nonlinear branch.
        let (_, st) = v.evaluate(&y, &[0.0; 5], &OPEN).unwrap();
        assert!(st.iter().any(|s| s.rho.abs() > 0.401), "{st:?}");
    }

    fn run<const N: usize>(
        v: &Vehicle,
        terrain: &Terrain,
        y0: &[f64],
        v_x: f64,
        t_end: f64,
        rtol: f64,
        h_comm: f64,
    ) -> Vec<(f64, Vec<f64>)>
    where
        nalgebra::Const<N>: nalgebra::DimMin<nalgebra::Const<N>, Output = nalgebra::Const<N>>,
    {
        let mut y = [0.0; N];
        y[..y0.len()].copy_from_slice(y0);
        let mut s = SolverState::new(0.0, y);
        let settings = Settings { method: Method::DormandPrince, rtol, h_max: 0.01, ..Settings::default() };
        let n = (t_end / h_comm).round() as usize;
        let mut out = vec![(0.0, y0.to_vec())];
        for k in 0..n {
            let t = k as f64 * h_comm;
            let drive = Drive { t_c: t, x_c: v_x * t, v_c: v_x, a_c: 0.0 };
            let breaks = match terrain {
                Terrain::Bump(b) => drive.crossing_times(h_comm, &b.event_distances()),
                _ => Default::default(),
            };
            let ode = VehicleOde {
                vehicle: v,
                terrain,
                drive,
                road: RoadInput::FLAT,
                orifice: OrificeInput::OPEN,
                breaks: &breaks,
            };
            s.integrate_to(&ode, &settings, (k + 1) as f64 * h_comm).unwrap();
            out.push(((k + 1) as f64 * h_comm, s.y[..v.n_states()].to_vec()));
        }
        out
    }

    #[test]
    fn undamped_linear_vehicle_conserves_energy_over_10_s() {
        // Torsion bars only, amplitudes well inside ±θ_b: linear and undamped.
        let v = build(&VehicleParams::thesis([T; 5]));
        let mut y0 = vec![0.0; 14];
        y0[0] = 0.02; // hull 2 cm up
        y0[1] = -0.01; // nose down
        y0[2] = -0.01; // wheel 1 down 1 cm
        y0[11] = 0.1; // wheel 3 moving up
        let e0 = v.energy(&y0, &[0.0; 5]);
        let traj = run::<14>(&v, &Terrain::Input, &y0, 0.0, 10.0, 1e-10, 0.01);
        let mut worst: f64 = 0.0;
        for (_, y) in &traj {
            let (_, st) = v.evaluate(y, &[0.0; 5], &OPEN).unwrap();
            assert!(st.iter().all(|s| s.rho.abs() < 0.401), "left the linear range");
            worst = worst.max((v.energy(y, &[0.0; 5]) - e0).abs() / e0);
        }
        assert!(worst < 1e-6, "relative energy drift {worst:e}");
    }

    #[test]
    fn wheel_5_sees_the_bump_later_by_its_spacing() {
        let p = VehicleParams::thesis(StationKind::CONVENTIONAL);
        let v = build(&p);
        let (r_b, x_o, v_x) = (0.2032, 2.5, 4.17);
        let bump = crate::physics::vehicle::terrain::Bump::new(r_b, x_o, &p.geometry.l).unwrap();
        let terrain = Terrain::Bump(bump);
        let traj = run::<14>(&v, &terrain, &v.static_state(), v_x, 2.5, 1e-6, 1e-3);
        let first_contact =
            |i: usize| traj.iter().find(|(t, _)| bump.elevations(v_x * t)[i] > 0.0).map(|(t, _)| *t).unwrap();
        let delay = first_contact(4) - first_contact(0);
        let expect = (p.geometry.l[4] - p.geometry.l[0]) / v_x;
        assert!((delay - expect).abs() <= 1.001e-3, "delay {delay} vs {expect}");
        // Each wheel's response peaks after its own bump centre, wheel 5 about the spacing later.
        let peak = |i: usize| traj.iter().max_by(|a, b| a.1[2 + i].total_cmp(&b.1[2 + i])).unwrap().0;
        let (p1, p5) = (peak(0), peak(4));
        assert!((p1 - x_o / v_x).abs() < 0.05, "wheel 1 peak at {p1}");
        assert!(((p5 - p1) - expect).abs() < 0.05, "wheel 5 peak {p5} vs wheel 1 {p1}");
    }

    #[test]
    fn compressible_with_stiff_fluid_tracks_incompressible_over_the_bump() {
        let mut p = VehicleParams::thesis(StationKind::HYDROPNEUMATIC);
        p.strut.m_fp = 1.0;
        let inc = build(&p);
        p.strut.fluid = Fluid::Compressible;
        // A nearly rigid fluid: the compressible model must converge to the incompressible one.
        p.strut.beta = 1e11;
        let com = build(&p);
        let bump = crate::physics::vehicle::terrain::Bump::new(0.2032, 0.5, &p.geometry.l).unwrap();
        let terrain = Terrain::Bump(bump);
        let a = run::<14>(&inc, &terrain, &inc.static_state(), 4.17, 0.6, 1e-7, 1e-3);
        let settings_check = com.n_states();
        assert_eq!(settings_check, N_MECH + 8);
        let mut y = [0.0; N_MAX];
        y[..com.n_states()].copy_from_slice(&com.static_state());
        let mut s = SolverState::new(0.0, y);
        let settings = Settings { method: Method::Rosenbrock, rtol: 1e-7, h_max: 0.01, ..Settings::default() };
        let mut worst: f64 = 0.0;
        let peak = a.iter().map(|(_, y)| y[2].abs()).fold(0.0, f64::max);
        for k in 0..600 {
            let t = k as f64 * 1e-3;
            let drive = Drive { t_c: t, x_c: 4.17 * t, v_c: 4.17, a_c: 0.0 };
            let breaks = drive.crossing_times(1e-3, &bump.event_distances());
            let ode = VehicleOde {
                vehicle: &com,
                terrain: &terrain,
                drive,
                road: RoadInput::FLAT,
                orifice: OrificeInput::OPEN,
                breaks: &breaks,
            };
            s.integrate_to(&ode, &settings, t + 1e-3).unwrap();
            worst = worst.max((s.y[2] - a[k + 1].1[2]).abs());
        }
        assert!(peak > 0.05, "wheel 1 peak {peak}");
        assert!(worst < 0.005 * peak, "compressible vs incompressible wheel 1: {worst} of {peak}");
    }
}
