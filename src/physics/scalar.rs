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
//! The real part of a dual quotient is a · (1/b) (num-dual divides through the reciprocal), so
//! on the dual path a value can differ from the `f64` one by an ulp: report values from the
//! `f64` path and only the rates from the dual one.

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

/// `x.clamp(lo, hi)` of `f64` (the same bits on the `f64` path, NaN passing through): on a
/// dual number the rate of the active branch, 0 where saturated. At an edge itself (x = lo or
/// x = hi) x is inside, so its rate is kept (the one-sided rate from inside the band).
#[inline]
pub fn clamp<S: Scalar>(x: S, lo: f64, hi: f64) -> S {
    if x < lo {
        S::from(lo)
    } else if x > hi {
        S::from(hi)
    } else {
        x
    }
}

/// `x.max(c)` of `f64` for a constant `c` (the same bits; NaN gives `c`): the rate of `x` where
/// x ≥ c (at equality too), 0 below.
#[inline]
pub fn max<S: Scalar>(x: S, c: f64) -> S {
    if x >= c {
        x
    } else {
        S::from(c)
    }
}

/// `x.min(c)` of `f64` for a constant `c` (the same bits; NaN gives `c`): the rate of `x` where
/// x ≤ c (at equality too), 0 above.
#[inline]
pub fn min<S: Scalar>(x: S, c: f64) -> S {
    if x <= c {
        x
    } else {
        S::from(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The helpers against `f64`'s own clamp, max and min, bit for bit, and their rates.
    #[test]
    fn clamp_max_min_are_f64_s_and_carry_the_active_rate() {
        let xs = [-2.0, -1.0, -0.5, -0.0, 0.0, 0.5, 1.0, 2.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        for x in xs {
            assert_eq!(clamp(x, -1.0, 1.0).to_bits(), x.clamp(-1.0, 1.0).to_bits(), "clamp {x}");
            for c in [-1.0, 0.5, 1.0] {
                assert_eq!(max(x, c).to_bits(), x.max(c).to_bits(), "max {x} {c}");
                assert_eq!(min(x, c).to_bits(), x.min(c).to_bits(), "min {x} {c}");
            }
        }
        assert_eq!(clamp(jet(0.5, 3.0), -1.0, 1.0).eps, 3.0);
        assert_eq!(clamp(jet(1.0, 3.0), -1.0, 1.0).eps, 3.0);
        assert_eq!((clamp(jet(1.5, 3.0), -1.0, 1.0).re, clamp(jet(1.5, 3.0), -1.0, 1.0).eps), (1.0, 0.0));
        assert_eq!(clamp(jet(-1.5, 3.0), -1.0, 1.0).eps, 0.0);
        assert_eq!(max(jet(2.0, 3.0), 1.0).eps, 3.0);
        assert_eq!((max(jet(0.0, 3.0), 1.0).re, max(jet(0.0, 3.0), 1.0).eps), (1.0, 0.0));
        assert_eq!((min(jet(2.0, 3.0), 1.0).re, min(jet(2.0, 3.0), 1.0).eps), (1.0, 0.0));
        assert_eq!(min(jet(0.0, 3.0), 1.0).eps, 3.0);
    }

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
