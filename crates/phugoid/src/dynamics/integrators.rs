//! # Time integration: fixed-step RK4 and adaptive Dormand–Prince 5(4)
//!
//! Both integrate a system ẋ = f(t, x) of N scalars ([`OdeSystem`]) and hand each output
//! instant's state to a callback, so that nothing is stored but what the caller keeps.
//!
//! - [`rk4`]: the classical 4th-order Runge–Kutta method with a fixed step h, output every
//!   `steps_per_output` steps (global error O(h⁴)).
//! - [`dormand_prince`]: the Dormand–Prince 5(4) pair (Dormand & Prince 1980; the coefficients
//!   of Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.5), 5th order propagated, the embedded
//!   4th-order solution for the error estimate, first-same-as-last, step control on the RMS
//!   of err_i/(atol + rtol·max(|x_i|, |x_i,new|)), and the 4th-order continuous extension
//!   (dense output, Hairer's `dopri5`) for states at the fixed output instants between steps.
//!
//! After every accepted step the system's [`OdeSystem::project`] is applied to the new state:
//! the simulator divides the attitude quaternion by its norm there (the nearest unit
//! quaternion), which keeps |q| − 1 at the round-off level.

use super::DynamicsError;

/// A system of N first-order ordinary differential equations ẋ = f(t, x).
pub trait OdeSystem<const N: usize> {
    /// The rate f(t, x).
    ///
    /// # Errors
    /// Whatever the model cannot evaluate (it stops the integration).
    fn rate(&self, time_s: f64, x: &[f64; N]) -> Result<[f64; N], DynamicsError>;

    /// Puts an accepted state back on its manifold (e.g. renormalises a quaternion). The
    /// default leaves it alone.
    fn project(&self, _x: &mut [f64; N]) {}
}

fn axpy<const N: usize>(x: &[f64; N], terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = *x;
    for (c, k) in terms {
        for i in 0..N {
            out[i] += c * k[i];
        }
    }
    out
}

/// One classical RK4 step of size h from (t, x): x + h(k1 + 2k2 + 2k3 + k4)/6.
///
/// # Errors
/// The first error of the system's rate.
pub fn rk4_step<const N: usize, S: OdeSystem<N> + ?Sized>(
    system: &S,
    time_s: f64,
    x: &[f64; N],
    step_s: f64,
) -> Result<[f64; N], DynamicsError> {
    let k1 = system.rate(time_s, x)?;
    rk4_step_from(system, time_s, x, &k1, step_s)
}

/// As [`rk4_step`], given k1 = f(t, x) already evaluated.
fn rk4_step_from<const N: usize, S: OdeSystem<N> + ?Sized>(
    system: &S,
    time_s: f64,
    x: &[f64; N],
    k1: &[f64; N],
    step_s: f64,
) -> Result<[f64; N], DynamicsError> {
    let h = step_s;
    let k2 = system.rate(time_s + 0.5 * h, &axpy(x, &[(0.5 * h, k1)]))?;
    let k3 = system.rate(time_s + 0.5 * h, &axpy(x, &[(0.5 * h, &k2)]))?;
    let k4 = system.rate(time_s + h, &axpy(x, &[(h, &k3)]))?;
    let mut out = axpy(x, &[(h / 6.0, k1), (h / 3.0, &k2), (h / 3.0, &k3), (h / 6.0, &k4)]);
    system.project(&mut out);
    Ok(out)
}

/// Integrates `steps` RK4 steps of `step_s` from (t0, x0), calling `output(t, x)` at t0 and
/// after every `steps_per_output` steps (and after the last step if it is not one of those).
/// The time of step n is t0 + n·h (not a running sum). Returns the final state.
///
/// `output` may return the rate f(t, x) at the state it was given, if it evaluated the system
/// there anyway (the simulator does, for the sample's forces and air data): the next step then
/// starts from it as its k1 instead of evaluating f again, which is the same number. Return
/// `None` otherwise.
///
/// # Errors
/// The first error of the system or of `output`.
pub fn rk4<const N: usize, S: OdeSystem<N> + ?Sized>(
    system: &S,
    t0_s: f64,
    x0: [f64; N],
    step_s: f64,
    steps: u64,
    steps_per_output: u64,
    mut output: impl FnMut(f64, &[f64; N]) -> Result<Option<[f64; N]>, DynamicsError>,
) -> Result<[f64; N], DynamicsError> {
    let mut x = x0;
    let mut k1 = output(t0_s, &x)?;
    for n in 0..steps {
        let t = t0_s + n as f64 * step_s;
        x = match k1.take() {
            Some(k1) => rk4_step_from(system, t, &x, &k1, step_s)?,
            None => rk4_step(system, t, &x, step_s)?,
        };
        let done = n + 1;
        if done % steps_per_output.max(1) == 0 || done == steps {
            k1 = output(t0_s + done as f64 * step_s, &x)?;
        }
    }
    Ok(x)
}

/// Settings of the adaptive Dormand–Prince integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveSettings {
    /// Relative tolerance rtol per component.
    pub rtol: f64,
    /// Absolute tolerance atol per component (in each component's unit).
    pub atol: f64,
    /// First step tried, s.
    pub initial_step_s: f64,
    /// Largest step allowed, s.
    pub max_step_s: f64,
    /// Smallest step allowed before giving up, s.
    pub min_step_s: f64,
}

// Dormand–Prince 5(4) tableau.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error coefficients: 5th-order minus embedded 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's dopri5 continuous extension).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Counts of the work an adaptive run did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct AdaptiveStatistics {
    /// Steps accepted.
    pub accepted_steps: u64,
    /// Steps rejected (and retried smaller).
    pub rejected_steps: u64,
    /// Evaluations of the rate.
    pub rate_evaluations: u64,
}

/// Integrates from (t0, x0) to `t_end_s` with the adaptive Dormand–Prince 5(4) pair, calling
/// `output(t, x)` at t0 + k·`output_interval_s` (k = 0, 1, …) up to t_end (and at t_end) with
/// states from the dense output. Returns the final state and the work statistics.
///
/// # Errors
/// [`DynamicsError::BadSetting`] for tolerances or steps that are not positive and finite,
/// [`DynamicsError::StepTooSmall`] when the error control asks for a step below
/// `min_step_s`, and the first error of the system or of `output`.
pub fn dormand_prince<const N: usize, S: OdeSystem<N> + ?Sized>(
    system: &S,
    t0_s: f64,
    x0: [f64; N],
    t_end_s: f64,
    output_interval_s: f64,
    settings: &AdaptiveSettings,
    mut output: impl FnMut(f64, &[f64; N]) -> Result<(), DynamicsError>,
) -> Result<([f64; N], AdaptiveStatistics), DynamicsError> {
    for (what, value) in [
        ("rtol", settings.rtol),
        ("atol", settings.atol),
        ("initial step", settings.initial_step_s),
        ("maximum step", settings.max_step_s),
        ("minimum step", settings.min_step_s),
        ("output interval", output_interval_s),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(DynamicsError::BadSetting {
                what,
                value,
                hint: "must be positive and finite",
            });
        }
    }
    let mut stats = AdaptiveStatistics::default();
    let mut t = t0_s;
    let mut x = x0;
    let mut h = settings.initial_step_s.min(settings.max_step_s);
    let mut k1 = system.rate(t, &x)?;
    stats.rate_evaluations += 1;
    let mut next_output = 0u64;
    let output_time = |k: u64| (t0_s + k as f64 * output_interval_s).min(t_end_s);
    output(t, &x)?;
    next_output += 1;
    let end_tolerance = 1e-12 * t_end_s.abs().max(1.0);
    while t < t_end_s - end_tolerance {
        let last = t + h >= t_end_s - end_tolerance;
        if last {
            h = t_end_s - t;
        }
        let k2 = system.rate(t + C2 * h, &axpy(&x, &[(h * A21, &k1)]))?;
        let k3 = system.rate(t + C3 * h, &axpy(&x, &[(h * A31, &k1), (h * A32, &k2)]))?;
        let k4 = system
            .rate(t + C4 * h, &axpy(&x, &[(h * A41, &k1), (h * A42, &k2), (h * A43, &k3)]))?;
        let k5 = system.rate(
            t + C5 * h,
            &axpy(&x, &[(h * A51, &k1), (h * A52, &k2), (h * A53, &k3), (h * A54, &k4)]),
        )?;
        let k6 = system.rate(
            t + h,
            &axpy(
                &x,
                &[(h * A61, &k1), (h * A62, &k2), (h * A63, &k3), (h * A64, &k4), (h * A65, &k5)],
            ),
        )?;
        let x_new = axpy(
            &x,
            &[(h * A71, &k1), (h * A73, &k3), (h * A74, &k4), (h * A75, &k5), (h * A76, &k6)],
        );
        let k7 = system.rate(t + h, &x_new)?;
        stats.rate_evaluations += 6;
        let mut sum = 0.0;
        for i in 0..N {
            let err =
                h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            let scale = settings.atol + settings.rtol * x[i].abs().max(x_new[i].abs());
            sum += (err / scale) * (err / scale);
        }
        let error = (sum / N as f64).sqrt();
        if !error.is_finite() {
            return Err(DynamicsError::StepTooSmall { time_s: t, step_s: h });
        }
        let factor = (0.9 * error.powf(-0.2)).clamp(0.2, 5.0);
        if error <= 1.0 {
            // Dense output for the output instants in (t, t + h].
            let t_new = if last { t_end_s } else { t + h };
            while next_output_time_in(output_time(next_output), t, t_new, end_tolerance) {
                let to = output_time(next_output);
                let theta = (to - t) / h;
                let theta1 = 1.0 - theta;
                let mut xo = [0.0; N];
                for i in 0..N {
                    let r2 = x_new[i] - x[i];
                    let r3 = h * k1[i] - r2;
                    let r4 = r2 - h * k7[i] - r3;
                    let r5 = h
                        * (D1 * k1[i]
                            + D3 * k3[i]
                            + D4 * k4[i]
                            + D5 * k5[i]
                            + D6 * k6[i]
                            + D7 * k7[i]);
                    xo[i] = x[i] + theta * (r2 + theta1 * (r3 + theta * (r4 + theta1 * r5)));
                }
                if (to - t_new).abs() <= end_tolerance {
                    xo = x_new;
                    system.project(&mut xo);
                }
                output(to, &xo)?;
                next_output += 1;
                if to >= t_end_s - end_tolerance {
                    break;
                }
            }
            stats.accepted_steps += 1;
            x = x_new;
            system.project(&mut x);
            t = t_new;
            k1 = k7;
            h = (h * factor).min(settings.max_step_s);
        } else {
            stats.rejected_steps += 1;
            h *= factor.min(1.0);
        }
        if h < settings.min_step_s && t < t_end_s - end_tolerance {
            return Err(DynamicsError::StepTooSmall { time_s: t, step_s: h });
        }
    }
    Ok((x, stats))
}

fn next_output_time_in(to: f64, t: f64, t_new: f64, tolerance: f64) -> bool {
    to > t + tolerance && to <= t_new + tolerance
}
