//! Integrators, knowing nothing of FMI.
