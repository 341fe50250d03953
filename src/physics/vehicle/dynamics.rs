//! The 7-DOF equations of motion about static equilibrium (Lagrange, A.1 with +∂D/∂q̇;
//! MODEL-NOTES N13):
//!
//!   M q̈ = −∂U_track/∂q − Σ_i T_i(ρ_i) ∂ρ_i/∂q − Σ_i F_i ∂δ_i/∂q
//!
//! with M from A.10/A.15 (constant), U_track the tire/pad and track springs (A.17, A.18),
//! T_i the torsion-bar torque with arm stops (N14), F_i the axial force of a damper (N15) or a
//! hydropneumatic strut (N16, dynamic part: static forces balance gravity and cancel, N1).
//! Every term vanishes at q = q̇ = 0 on flat ground: at rest nothing moves.
//!
//! State vector y = (q, q̇, internal states of the axial elements).

use super::damper::Damper;
use super::geometry::{yw, Kinematics, VehicleGeometry, N_DOF, N_STATIONS, PHI, YH};
use super::mass_matrix::{Inertia, MassMatrix};
use super::station::{Conventional, StationKind};
use super::stiffness::StationRates;
use super::torsion_bar::TorsionBar;
use super::track::{Track, TrackParams};
use super::ParamError;

/// Number of mechanical states (q, q̇).
pub const N_MECH: usize = 2 * N_DOF;

/// Parameters of the conventional parts of the vehicle (Tables 4.1–4.3) and the station kinds.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleParams {
    pub geometry: VehicleGeometry,
    pub inertia: Inertia,
    pub track: TrackParams,
    pub torsion_bar: TorsionBar,
    pub damper: Damper,
    pub kinds: [StationKind; N_STATIONS],
}

impl VehicleParams {
    /// Tables 4.1–4.3 with the given station kinds.
    pub fn thesis(kinds: [StationKind; N_STATIONS]) -> Self {
        VehicleParams {
            geometry: VehicleGeometry::thesis(),
            inertia: Inertia::thesis(),
            track: TrackParams::thesis(),
            torsion_bar: TorsionBar::thesis(),
            damper: Damper::thesis(),
            kinds,
        }
    }
}

/// What acts at a station.
#[derive(Debug, Clone)]
pub enum StationModel {
    Conventional(Conventional),
}

/// Kinematic and force state of one station at one instant (outputs, diagnostics).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StationState {
    /// Arm rotation θ_i from static (A.14), rad.
    pub theta: f64,
    /// Torsion-bar twist ρ_i = θ_i − φ_h, rad.
    pub rho: f64,
    /// Shock-axis compression δ_i from static (m) and its rate (m/s).
    pub s: f64,
    pub v: f64,
    /// Axial force of the damper or strut (N, positive pushing the mounts apart): the damper
    /// force, or the strut's total force (static + dynamic); 0 for a bare torsion bar.
    pub force: f64,
    /// Torsion-bar torque (N m).
    pub torque: f64,
}

/// The vehicle: kinematics, factored mass matrix, track, stations.
#[derive(Debug, Clone)]
pub struct Vehicle {
    pub kin: Kinematics,
    pub mass: MassMatrix,
    pub track: Track,
    pub stations: [StationModel; N_STATIONS],
}

impl Vehicle {
    /// Build the vehicle: validate, derive the kinematics, assemble and factor M.
    pub fn new(p: &VehicleParams) -> Result<Self, ParamError> {
        let kin = Kinematics::new(&p.geometry)?;
        let track = Track::new(&p.track, &kin)?;
        if p.kinds.iter().any(|k| *k != StationKind::Hydropneumatic) {
            p.torsion_bar.validate()?;
        }
        if p.kinds.contains(&StationKind::TorsionBarDamper) {
            p.damper.validate()?;
        }
        let mut stations = Vec::with_capacity(N_STATIONS);
        let m_axial = [0.0; N_STATIONS];
        for (i, kind) in p.kinds.iter().enumerate() {
            stations.push(match kind {
                StationKind::TorsionBar => StationModel::Conventional(Conventional { bar: p.torsion_bar, damper: None }),
                StationKind::TorsionBarDamper => {
                    StationModel::Conventional(Conventional { bar: p.torsion_bar, damper: Some(p.damper) })
                }
                StationKind::Hydropneumatic => {
                    return Err(ParamError(format!("station[{}].kind: hydropneumatic station needs the strut model", i + 1)))
                }
            });
        }
        let mass = MassMatrix::new(&kin, &p.inertia, &m_axial)?;
        let stations: [StationModel; N_STATIONS] = stations.try_into().expect("five stations");
        Ok(Vehicle { kin, mass, track, stations })
    }

    /// Linear rates of each station about static (for the modal analysis).
    pub fn station_rates(&self) -> [StationRates; N_STATIONS] {
        let mut r = [StationRates::default(); N_STATIONS];
        for (ri, model) in r.iter_mut().zip(&self.stations) {
            match model {
                StationModel::Conventional(c) => ri.k_torsion = c.bar.rate(0.0),
            }
        }
        r
    }

    /// Linearised stiffness about static.
    pub fn linear_stiffness(&self) -> super::mass_matrix::Mat7 {
        super::stiffness::assemble(&self.kin, &self.track, &self.station_rates())
    }

    /// Undamped natural modes about static, ascending in frequency.
    pub fn modes(&self) -> Vec<super::stiffness::Mode> {
        super::stiffness::modes(&self.mass, &self.linear_stiffness())
    }

    /// Total length of the state vector.
    pub fn n_states(&self) -> usize {
        N_MECH
    }

    /// Generalized forces Q(y, y_R) and the per-station states.
    #[inline]
    fn forces(&self, y: &[f64], y_r: &[f64; N_STATIONS], st_out: Option<&mut [StationState; N_STATIONS]>) -> [f64; N_DOF] {
        let mut q = [0.0; N_DOF];
        let mut qd = [0.0; N_DOF];
        q.copy_from_slice(&y[..N_DOF]);
        qd.copy_from_slice(&y[N_DOF..N_MECH]);
        let mut f = [0.0; N_DOF];
        self.track.add_forces(&q, y_r, &mut f);
        let mut states = [StationState::default(); N_STATIONS];
        for (i, (k, model)) in self.kin.stations.iter().zip(&self.stations).enumerate() {
            let (yh, ph, ywi) = (q[YH], q[PHI], q[yw(i)]);
            let (vyh, vph, vywi) = (qd[YH], qd[PHI], qd[yw(i)]);
            let s = k.delta.eval(yh, ph, ywi);
            let v = k.delta.eval(vyh, vph, vywi);
            let rho = k.rho.eval(yh, ph, ywi);
            let (torque, axial, axial_total) = match model {
                StationModel::Conventional(c) => {
                    let t = c.bar.torque(rho);
                    let fa = c.damper.map_or(0.0, |d| d.force(v));
                    (t, fa, fa)
                }
            };
            // Q = −T ∂ρ/∂q − F ∂δ/∂q (A.17; N13 virtual work along the shock axis).
            f[YH] -= torque * k.rho.c_yh + axial * k.delta.c_yh;
            f[PHI] -= torque * k.rho.c_phi + axial * k.delta.c_phi;
            f[yw(i)] -= torque * k.rho.c_yw + axial * k.delta.c_yw;
            states[i] = StationState { theta: k.theta.eval(yh, ph, ywi), rho, s, v, force: axial_total, torque };
        }
        if let Some(out) = st_out {
            *out = states;
        }
        f
    }

    /// Right-hand side dy/dt at elevations `y_r` under the wheels.
    #[inline]
    pub fn rhs(&self, y: &[f64], y_r: &[f64; N_STATIONS], dy: &mut [f64]) {
        let f = self.forces(y, y_r, None);
        dy[..N_DOF].copy_from_slice(&y[N_DOF..N_MECH]);
        let inv = &self.mass.inv;
        for a in 0..N_DOF {
            let mut acc = 0.0;
            for b in 0..N_DOF {
                acc += inv[(a, b)] * f[b];
            }
            dy[N_DOF + a] = acc;
        }
    }

    /// Accelerations q̈ and station states at `y`.
    pub fn evaluate(&self, y: &[f64], y_r: &[f64; N_STATIONS]) -> ([f64; N_DOF], [StationState; N_STATIONS]) {
        let mut st = [StationState::default(); N_STATIONS];
        let f = self.forces(y, y_r, Some(&mut st));
        let mut acc = [0.0; N_DOF];
        for a in 0..N_DOF {
            for b in 0..N_DOF {
                acc[a] += self.mass.inv[(a, b)] * f[b];
            }
        }
        (acc, st)
    }

    /// Mechanical energy about static: ½ q̇ᵀ M q̇ + U_track + Σ bar energy (J). Exact for
    /// conventional stations (the strut's gas energy is not included).
    pub fn energy(&self, y: &[f64], y_r: &[f64; N_STATIONS]) -> f64 {
        let mut q = [0.0; N_DOF];
        let mut qd = [0.0; N_DOF];
        q.copy_from_slice(&y[..N_DOF]);
        qd.copy_from_slice(&y[N_DOF..N_MECH]);
        let mut e = self.mass.kinetic_energy(&qd) + self.track.energy(&q, y_r);
        for (i, (k, model)) in self.kin.stations.iter().zip(&self.stations).enumerate() {
            let rho = k.rho.eval(q[YH], q[PHI], q[yw(i)]);
            match model {
                StationModel::Conventional(c) => e += c.bar.energy(rho),
            }
        }
        e
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conventional_natural_frequencies_in_the_thesis_bands() {
        let v = Vehicle::new(&VehicleParams::thesis(StationKind::CONVENTIONAL)).unwrap();
        let modes = v.modes();
        for m in &modes {
            eprintln!("{:8.3} Hz  hull share {:.3}  shape {:?}", m.frequency, m.hull_share, m.shape.as_slice().iter().map(|x| (x * 1e4).round() / 1e4).collect::<Vec<_>>());
        }
        // Two hull modes (bounce, pitch) in 1–2 Hz (Ch. 6.3, [34]); five wheel modes in 9–14 Hz.
        let hull: Vec<_> = modes.iter().filter(|m| m.hull_share > 0.5).collect();
        let wheel: Vec<_> = modes.iter().filter(|m| m.hull_share <= 0.5).collect();
        assert_eq!(hull.len(), 2);
        assert_eq!(wheel.len(), 5);
        assert!(hull.iter().all(|m| (1.0..2.0).contains(&m.frequency)));
        assert!(wheel.iter().all(|m| (9.0..14.0).contains(&m.frequency)));
    }

    #[test]
    fn at_rest_on_flat_ground_nothing_accelerates() {
        for kinds in [StationKind::CONVENTIONAL, [StationKind::TorsionBar; 5], [StationKind::TorsionBarDamper; 5]] {
            let v = Vehicle::new(&VehicleParams::thesis(kinds)).unwrap();
            let y = vec![0.0; v.n_states()];
            let mut dy = vec![1.0; v.n_states()];
            v.rhs(&y, &[0.0; 5], &mut dy);
            assert!(dy.iter().all(|&d| d == 0.0), "{kinds:?}: {dy:?}");
        }
    }

    #[test]
    fn power_balance_of_the_conservative_forces() {
        // d/dt(T + U) = q̇ᵀ(M q̈ + ∂U/∂q) = 0 for the undamped vehicle at any state, including
        // states on the arm stops: checks that the forces are the gradient of the energy.
        let v = Vehicle::new(&VehicleParams::thesis([StationKind::TorsionBar; 5])).unwrap();
        let y: Vec<f64> = [0.05, -0.03, 0.12, -0.02, 0.01, 0.2, -0.1, 0.3, 0.1, -0.5, 0.2, 0.4, -0.3, 0.1].to_vec();
        let mut dy = vec![0.0; 14];
        v.rhs(&y, &[0.0; 5], &mut dy);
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
        let (_, st) = v.evaluate(&y, &[0.0; 5]);
        assert!(st.iter().any(|s| s.rho.abs() > 0.401), "{st:?}");
    }
}
