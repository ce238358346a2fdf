//! The characteristics of an eigenmotion (notes §10-2, §11-3).
//!
//! For an eigenvalue λ = ξ + jη in 1/s (from the non-dimensional λc = ξc + jηc by
//! λ = λc·V/c̄, or λb·V/b):
//!
//! | quantity | symbol | formula | unit |
//! |---|---|---|---|
//! | period | P | 2π/η | s |
//! | damped natural frequency | ωn | η | rad/s |
//! | undamped natural frequency | ω0 | √(ξ² + η²) = abs(λ) | rad/s |
//! | damping ratio | ζ | −ξ/√(ξ² + η²) | – |
//! | half-amplitude time (ξ < 0) | T½ | ln(½)/ξ | s |
//! | time to double (ξ > 0) | T₂ | ln 2/ξ | s |
//! | time constant (real λ) | τ | −1/λ (x(t + τ) = x(t)/e) | s |
//! | cycles to half amplitude | C½ | T½/P | – |
//! | logarithmic decrement | δ | ln(x(t + P)/x(t)) = ξ·P (negative when damped) | – |
//!
//! A mode of two real roots (an overdamped oscillation, e.g. a short period with ζ > 1) has
//! ω0 = √(λ1λ2) and ζ = −(λ1 + λ2)/(2√(λ1λ2)) (for λ1λ2 > 0), the roots of
//! λ² + 2ζω0λ + ω0² = 0; its T½ / T₂ and τ are those of the slower root, which dominates.

use super::eigen::C64;
use serde::Serialize;

/// The characteristics of one mode, all in seconds and radians per second. A quantity that does
/// not apply (the period of a real root, the half-amplitude time of an unstable mode) is `None`
/// (JSON `null`). Serialized under the field names, except C½ as `cycles_to_half_amplitude` and
/// δ as `logarithmic_decrement` (the keys of `phugoid modes --json`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Characteristics {
    /// Period P = 2π/η, s (oscillatory modes).
    #[doc(alias = "P")]
    pub period_s: Option<f64>,
    /// Damped natural frequency ωn = η, rad/s (oscillatory modes).
    pub damped_frequency_rad_s: Option<f64>,
    /// Undamped natural frequency ω0 = abs(λ), rad/s (oscillatory modes and real pairs with
    /// λ1λ2 > 0).
    #[doc(alias = "ω0")]
    pub natural_frequency_rad_s: Option<f64>,
    /// Damping ratio ζ = −ξ/ω0 (oscillatory modes and real pairs with λ1λ2 > 0).
    #[doc(alias = "ζ")]
    pub damping_ratio: Option<f64>,
    /// Half-amplitude time T½ = ln(½)/ξ, s, for a decaying mode (ξ < 0).
    #[doc(alias = "T1/2")]
    pub half_amplitude_time_s: Option<f64>,
    /// Time to double T₂ = ln 2/ξ, s, for a diverging mode (ξ > 0).
    #[doc(alias = "T2")]
    pub doubling_time_s: Option<f64>,
    /// Time constant τ = −1/λ, s, of a real root (negative for a diverging root).
    #[doc(alias = "τ")]
    pub time_constant_s: Option<f64>,
    /// Cycles to half amplitude C½ = T½/P (decaying oscillatory modes).
    #[doc(alias = "C1/2")]
    #[serde(rename = "cycles_to_half_amplitude")]
    pub cycles_to_half: Option<f64>,
    /// Logarithmic decrement δ = ξ·P = ln(x(t+P)/x(t)) (oscillatory modes; < 0 when damped).
    #[doc(alias = "δ")]
    #[serde(rename = "logarithmic_decrement")]
    pub log_decrement: Option<f64>,
    /// True when every root of the mode has ξ < 0.
    pub stable: bool,
}

/// T½ or T₂ from a real part ξ, 1/s.
#[inline]
fn half_or_double(xi: f64) -> (Option<f64>, Option<f64>) {
    if xi < 0.0 {
        (Some(-std::f64::consts::LN_2 / xi), None)
    } else if xi > 0.0 {
        (None, Some(std::f64::consts::LN_2 / xi))
    } else {
        (None, None)
    }
}

/// Characteristics of an oscillatory mode from the eigenvalue λ = ξ ± jη (1/s, η ≠ 0).
///
/// ```
/// // Ce500 short period λ = −1.16011 ± 1.12396j 1/s (validation/delft-ce500): P 5.590 s, T½ 0.5975 s
/// let c = phugoid::modes::characteristics::oscillatory(nalgebra::Complex::new(-1.16011, 1.12396));
/// assert!((c.period_s.unwrap() - 5.590).abs() < 1e-3);
/// assert!((c.half_amplitude_time_s.unwrap() - 0.5975).abs() < 1e-4);
/// ```
#[inline]
pub fn oscillatory(lambda: C64) -> Characteristics {
    let (xi, eta) = (lambda.re, lambda.im.abs());
    // abs(λ): √(ξ² + η²) where the sum of squares is a normal number (every mode of a real
    // aircraft), else hypot: the squares underflow to 0 for |λ| < 1e-154 (ζ = inf) and
    // overflow to inf for |λ| > 1e154 (ζ = 0). The two agree to an ulp or two; hypot costs
    // about 40 instructions more per oscillatory mode of a sweep's row.
    let squares = xi * xi + eta * eta;
    let omega0 = if squares.is_normal() { squares.sqrt() } else { xi.hypot(eta) };
    let period = 2.0 * std::f64::consts::PI / eta;
    let (half, double) = half_or_double(xi);
    Characteristics {
        period_s: Some(period),
        damped_frequency_rad_s: Some(eta),
        natural_frequency_rad_s: Some(omega0),
        damping_ratio: Some(-xi / omega0),
        half_amplitude_time_s: half,
        doubling_time_s: double,
        time_constant_s: None,
        // C½ = T½/P = T½·η/(2π): a product, not a second division waiting on the first.
        cycles_to_half: half.map(|t| t * eta * (0.5 * std::f64::consts::FRAC_1_PI)),
        log_decrement: Some(xi * period),
        stable: xi < 0.0,
    }
}

/// Characteristics of an aperiodic mode of one real root λ, 1/s.
///
/// ```
/// // Ce500 spiral, λ = +0.0763626 1/s (validation/delft-ce500): T₂ = 9.077 s, τ = −13.10 s.
/// let c = phugoid::modes::characteristics::aperiodic(0.0763626);
/// assert!((c.doubling_time_s.unwrap() - 9.077).abs() < 1e-3);
/// assert!(!c.stable);
/// ```
#[inline]
pub fn aperiodic(lambda: f64) -> Characteristics {
    let (half, double) = half_or_double(lambda);
    Characteristics {
        half_amplitude_time_s: half,
        doubling_time_s: double,
        time_constant_s: (lambda != 0.0).then(|| -1.0 / lambda),
        stable: lambda < 0.0,
        ..Characteristics::default()
    }
}

/// Characteristics of a mode of two real roots λ1, λ2 (1/s), e.g. an overdamped short period.
#[inline]
pub fn real_pair(l1: f64, l2: f64) -> Characteristics {
    let slow = l1.max(l2);
    let mut c = aperiodic(slow);
    // λ1λ2 > 0 by the signs (the product itself may underflow or overflow); ω0 = √(λ1λ2), or
    // √|λ1|·√|λ2| when that is not a normal f64, and ζ = −(λ1 + λ2)/(2ω0), halved first on
    // overflow.
    if l1 != 0.0 && l2 != 0.0 && (l1 > 0.0) == (l2 > 0.0) {
        let product = l1 * l2;
        let omega0 =
            if product.is_normal() { product.sqrt() } else { l1.abs().sqrt() * l2.abs().sqrt() };
        c.natural_frequency_rad_s = Some(omega0);
        let sum = l1 + l2;
        let half_sum = if sum.is_finite() { 0.5 * sum } else { 0.5 * l1 + 0.5 * l2 };
        c.damping_ratio = Some(-half_sum / omega0);
    }
    c.stable = l1 < 0.0 && l2 < 0.0;
    c
}

/// Characteristics of a mode from its eigenvalues (1/s): one real root, a conjugate pair, or two
/// real roots.
#[inline]
pub fn of_roots(roots: &[C64]) -> Characteristics {
    match roots {
        [l] if l.im == 0.0 => aperiodic(l.re),
        [l] => oscillatory(*l),
        [a, _] if a.im != 0.0 => oscillatory(*a),
        [a, b] => real_pair(a.re, b.re),
        _ => Characteristics {
            stable: roots.iter().all(|l| l.re < 0.0),
            ..Characteristics::default()
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extreme_magnitudes_keep_zeta_and_omega0() {
        // λ = ω0(−ζ ± j√(1 − ζ²)) with ζ = 0.718 at ω0 = 1e-300 and 1e300 1/s: the squares
        // ξ² + η² underflow and overflow, hypot does not (issue 9 §3: "ζ inf ω0 0").
        let zeta: f64 = 0.718;
        for omega0 in [1e-300, 1e300] {
            let l = C64::new(-zeta * omega0, (1.0 - zeta * zeta).sqrt() * omega0);
            let c = oscillatory(l);
            let z = c.damping_ratio.unwrap();
            assert!((z - zeta).abs() < 1e-12, "ζ = {z} at ω0 = {omega0:e}");
            let w = c.natural_frequency_rad_s.unwrap();
            assert!((w / omega0 - 1.0).abs() < 1e-12, "ω0 = {w:e}");
            // Real pair (λ + 1e±300)(λ + 4e±300): ω0 = 2e±300, ζ = 5/4.
            let c = real_pair(-omega0, -4.0 * omega0);
            assert!((c.natural_frequency_rad_s.unwrap() / (2.0 * omega0) - 1.0).abs() < 1e-12);
            assert!((c.damping_ratio.unwrap() - 1.25).abs() < 1e-12);
        }
    }

    #[test]
    fn critically_damped_pair_has_zeta_one() {
        // (λ + 2)² = λ² + 4λ + 4: ω0 = 2, ζ = 1 (hand derivation).
        let c = real_pair(-2.0, -2.0);
        assert_eq!(c.natural_frequency_rad_s, Some(2.0));
        assert_eq!(c.damping_ratio, Some(1.0));
        assert!(c.stable);
    }

    #[test]
    fn log_decrement_is_ln_of_the_amplitude_ratio_over_one_period() {
        // λ = −0.3 ± 2j, from the definitions (evaluated independently, Python math module):
        // P = 2π/η = π s; δ = ξP = −0.3π = −0.942477796; T½ = ln 2/0.3 = 2.310490602 s;
        // C½ = T½/P = 0.735452001; ω0 = √(0.09 + 4) = 2.022374842 rad/s;
        // ζ = 0.3/ω0 = 0.148340453. (The test compared δ with ξ·P and C½ with T½/P taken from
        // the same result, which cannot catch a wrong P or T½.)
        let c = oscillatory(C64::new(-0.3, 2.0));
        let close = |what: &str, got: Option<f64>, want: f64| {
            let got = got.unwrap_or_else(|| panic!("{what} missing"));
            assert!((got - want).abs() < 1e-9, "{what}: want {want}, got {got}");
        };
        close("P", c.period_s, std::f64::consts::PI);
        close("δ", c.log_decrement, -0.942_477_796);
        close("T½", c.half_amplitude_time_s, 2.310_490_602);
        close("C½", c.cycles_to_half, 0.735_452_001);
        close("ω0", c.natural_frequency_rad_s, 2.022_374_842);
        close("ζ", c.damping_ratio, 0.148_340_453);
    }
}
