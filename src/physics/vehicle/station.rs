//! The suspension element at each trailing-arm station (Ch. 4.2, 6.1; note N14–N16).
//!
//! Every station has the same kinematics (geometry.rs); what acts on it depends on its kind:
//! a torsion bar with arm stops (torque on the twist ρ_i), optionally a damper along the shock
//! axis, or a hydropneumatic strut along the shock axis that replaces bar, stops and damper.
//! Axial elements enter the equations of motion through the virtual work of a force F along
//! the axis, Q = −F ∂δ/∂q (N13); the bar through Q = −T(ρ) ∂ρ/∂q (A.17).

use super::damper::Damper;
use super::torsion_bar::TorsionBar;

/// Station kind (`station[i].kind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StationKind {
    /// Torsion bar with arm stops only.
    TorsionBar = 1,
    /// Torsion bar with arm stops and a piecewise-linear damper.
    TorsionBarDamper = 2,
    /// Hydropneumatic strut along the shock axis (replaces bar, stops and damper: N16).
    Hydropneumatic = 3,
}

impl StationKind {
    /// The thesis's conventional vehicle: dampers at the first and last stations (Ch. 6.1).
    pub const CONVENTIONAL: [StationKind; 5] = [
        StationKind::TorsionBarDamper,
        StationKind::TorsionBar,
        StationKind::TorsionBar,
        StationKind::TorsionBar,
        StationKind::TorsionBarDamper,
    ];

    /// The thesis's hydropneumatic vehicle: struts at the first and last stations (Ch. 6.1).
    pub const HYDROPNEUMATIC: [StationKind; 5] = [
        StationKind::Hydropneumatic,
        StationKind::TorsionBar,
        StationKind::TorsionBar,
        StationKind::TorsionBar,
        StationKind::Hydropneumatic,
    ];
}

/// Bar and damper of a conventional station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conventional {
    pub bar: TorsionBar,
    /// `None` for a bare torsion bar.
    pub damper: Option<Damper>,
}
