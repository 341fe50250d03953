//! The number type of the force laws.
//!
//! The laws are written once, generic over a [`Scalar`]: `f64` when the models integrate, and a
//! first-order dual number [`Dual64`] (value, time rate) when a host asks for output
//! derivatives (`fmi2GetRealOutputDerivatives`). Fed the state with its own rates, every output
//! then carries its exact time derivative along the trajectory: no finite differences, and the
//! rate and the value come from the same formula.
//!
//! Writing rules that keep the `f64` path bit-identical to plain `f64` code: a constant goes on
//! the right of `*` and `+` (IEEE multiplication and addition commute exactly), `f64 / x`
//! becomes `S::from(c) / x`, and branches test the real part (`x > 0.0` compares it).

pub use num_dual::{Dual64, DualNum, DualStruct};

/// `f64` or a dual number over `f64`.
pub trait Scalar: DualNum<Primitive = f64> + Copy {
    /// The time rate carried (0 for `f64`).
    fn rate(self) -> f64;
    /// The number with `extra` added to its rate (for `f64`: itself). For a dependence that a
    /// law applies outside the generic formula, by its own chain rule.
    fn plus_rate(self, extra: f64) -> Self;
}

impl Scalar for f64 {
    #[inline(always)]
    fn rate(self) -> f64 {
        0.0
    }
    #[inline(always)]
    fn plus_rate(self, _extra: f64) -> Self {
        self
    }
}

impl Scalar for Dual64 {
    #[inline]
    fn rate(self) -> f64 {
        self.eps
    }
    #[inline]
    fn plus_rate(self, extra: f64) -> Self {
        Dual64::new(self.re, self.eps + extra)
    }
}

/// A value and its time rate.
#[inline]
pub fn jet(value: f64, rate: f64) -> Dual64 {
    Dual64::new(value, rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law<S: Scalar>(x: S) -> S {
        (x.ln() * 1.4).exp() * 2.0 + S::from(3.0) / x
    }

    #[test]
    fn a_generic_law_gives_the_plain_value_and_the_chain_rule_rate() {
        let x = 0.7;
        assert_eq!(law(x), (1.4 * x.ln()).exp() * 2.0 + 3.0 / x);
        let d = law(jet(x, 0.5));
        assert_eq!(d.re, law(x));
        let exact = 0.5 * (2.0 * 1.4 * x.powf(0.4) - 3.0 / (x * x));
        assert!((d.eps - exact).abs() < 1e-14 * exact.abs(), "{} vs {exact}", d.eps);
    }
}
