//! # The run loop
//!
//! [`simulate`] integrates one vehicle over one [`Planet`] in one wind field and returns a
//! [`Sample`] per output instant. [`Setup`] holds a whole run in a scenario's terms (Earth model
//! by name, constants, wind, initial condition, run settings) and picks the Earth model, so that
//! a scenario file reader only fills it in.

use super::DynamicsError;
use super::equations::evaluate;
use super::integrators::{AdaptiveSettings, AdaptiveStatistics, OdeSystem, dormand_prince, rk4};
use super::output::Sample;
use super::planet::{CentredEarth, EarthConstants, EarthKind, FlatEarth, Planet};
use super::state::{InitialCondition, STATE_DIMENSION, State};
use super::vehicle::Vehicle;
use super::wind::WindProfile;
use crate::airdata::Wind;

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator {
    /// Classical RK4 with a fixed step h; the output interval must be a whole number of steps.
    Rk4 {
        /// Step h, s.
        step_s: f64,
    },
    /// Adaptive Dormand–Prince 5(4) with dense output at the output interval.
    DormandPrince45(AdaptiveSettings),
}

/// How long to run and how often to output.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSettings {
    /// Simulated duration, s, from t = 0.
    pub duration_s: f64,
    /// Time between samples, s (the last sample is at the end of the run).
    pub output_interval_s: f64,
    /// The integration method.
    pub integrator: Integrator,
}

/// The equations of motion of one vehicle over one planet in one wind, as an [`OdeSystem`].
pub struct Flight<'a, P: Planet, V: Vehicle + ?Sized, W: Wind + ?Sized> {
    /// The Earth model.
    pub planet: &'a P,
    /// The vehicle.
    pub vehicle: &'a V,
    /// The wind field.
    pub wind: &'a W,
}

impl<P: Planet, V: Vehicle + ?Sized, W: Wind + ?Sized> OdeSystem<STATE_DIMENSION>
    for Flight<'_, P, V, W>
{
    fn rate(
        &self,
        time_s: f64,
        x: &[f64; STATE_DIMENSION],
    ) -> Result<[f64; STATE_DIMENSION], DynamicsError> {
        let state = State::<P::Frame>::from_array(x)?;
        let (rate, _) = evaluate(self.planet, self.vehicle, self.wind, time_s, &state)?;
        Ok(rate.to_array())
    }

    /// Divides the attitude quaternion (components 6 to 9) by its norm.
    fn project(&self, x: &mut [f64; STATE_DIMENSION]) {
        let norm = (x[6] * x[6] + x[7] * x[7] + x[8] * x[8] + x[9] * x[9]).sqrt();
        if norm.is_finite() && norm > 0.0 {
            for q in &mut x[6..10] {
                *q /= norm;
            }
        }
    }
}

impl<P: Planet, V: Vehicle + ?Sized, W: Wind + ?Sized> Flight<'_, P, V, W> {
    /// The sample at (t, x), with the rate f(t, x) computed on the way (as [`OdeSystem::rate`]
    /// gives it, for RK4 to start its next step from).
    fn sample(
        &self,
        time_s: f64,
        x: &[f64; STATE_DIMENSION],
    ) -> Result<(Sample, [f64; STATE_DIMENSION]), DynamicsError> {
        let state = State::<P::Frame>::from_array(x)?;
        let (rate, evaluation) = evaluate(self.planet, self.vehicle, self.wind, time_s, &state)?;
        Ok((Sample::new(self.planet, time_s, &state, &evaluation), rate.to_array()))
    }
}

/// What a run returns besides its samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunStatistics {
    /// Integration steps taken (accepted steps for the adaptive method).
    pub steps: u64,
    /// Evaluations of the equations of motion beyond those made for the outputs (RK4 starts the
    /// step after each output from that output's evaluation, so 4 per step less one per output
    /// but the last).
    pub rate_evaluations: u64,
    /// Steps rejected by the adaptive method (0 for RK4).
    pub rejected_steps: u64,
}

fn positive(what: &'static str, value: f64) -> Result<(), DynamicsError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(DynamicsError::BadSetting { what, value, hint: "must be positive and finite" })
    }
}

/// A whole number of `step` in `span` (within 1e-9 of one), or an error.
fn whole_steps(what: &'static str, span: f64, step: f64) -> Result<u64, DynamicsError> {
    let n = (span / step).round();
    if (span / step - n).abs() > 1e-9 * n.max(1.0) || n < 1.0 {
        return Err(DynamicsError::BadSetting {
            what,
            value: span,
            hint: "must be a whole number of RK4 steps",
        });
    }
    Ok(n as u64)
}

/// Flies `vehicle` over `planet` in `wind` from `initial` (at t = 0) for `run`, returning one
/// [`Sample`] at t = 0 and at every output interval, and the work done.
///
/// # Errors
/// [`DynamicsError::BadSetting`] for a duration, step or output interval that is not positive
/// and finite, or (RK4) an output interval or duration that is not a whole number of steps;
/// any error of the equations on the way (the atmosphere left, the state no longer finite).
pub fn simulate<P: Planet, V: Vehicle + ?Sized, W: Wind + ?Sized>(
    planet: &P,
    vehicle: &V,
    wind: &W,
    initial: &State<P::Frame>,
    run: &RunSettings,
) -> Result<(Vec<Sample>, RunStatistics), DynamicsError> {
    simulate_observed(planet, vehicle, wind, initial, run, &mut |_| {})
}

/// As [`simulate`], calling `progress` with each sample's time t (s) as it is recorded (for a
/// progress display; the physics does not depend on it).
///
/// # Errors
/// As [`simulate`].
pub fn simulate_observed<P: Planet, V: Vehicle + ?Sized, W: Wind + ?Sized>(
    planet: &P,
    vehicle: &V,
    wind: &W,
    initial: &State<P::Frame>,
    run: &RunSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<(Vec<Sample>, RunStatistics), DynamicsError> {
    positive("duration", run.duration_s)?;
    positive("output interval", run.output_interval_s)?;
    let flight = Flight { planet, vehicle, wind };
    let mut samples = Vec::new();
    let mut record = |t: f64, x: &[f64; STATE_DIMENSION]| {
        let (sample, rate) = flight.sample(t, x)?;
        samples.push(sample);
        progress(t);
        Ok(rate)
    };
    let x0 = initial.to_array();
    let statistics = match run.integrator {
        Integrator::Rk4 { step_s } => {
            positive("RK4 step", step_s)?;
            let steps = whole_steps("duration", run.duration_s, step_s)?;
            let per_output = whole_steps("output interval", run.output_interval_s, step_s)?;
            rk4(&flight, 0.0, x0, step_s, steps, per_output, |t, x| record(t, x).map(Some))?;
            // Every output but the last hands its evaluation to the next step as k1.
            let reused = samples.len() as u64 - 1;
            RunStatistics { steps, rate_evaluations: 4 * steps - reused, rejected_steps: 0 }
        }
        Integrator::DormandPrince45(settings) => {
            let (_, AdaptiveStatistics { accepted_steps, rejected_steps, rate_evaluations }) =
                dormand_prince(
                    &flight,
                    0.0,
                    x0,
                    run.duration_s,
                    run.output_interval_s,
                    &settings,
                    &mut |t: f64, x: &[f64; STATE_DIMENSION]| record(t, x).map(|_| ()),
                )?;
            RunStatistics { steps: accepted_steps, rate_evaluations, rejected_steps }
        }
    };
    Ok((samples, statistics))
}

/// A whole run in a scenario's terms.
#[derive(Debug, Clone, PartialEq)]
pub struct Setup {
    /// Which Earth model.
    pub earth: EarthKind,
    /// Its constants.
    pub constants: EarthConstants,
    /// The wind field.
    pub wind: WindProfile,
    /// The initial condition (the flat Earth's origin is under its latitude and longitude).
    pub initial: InitialCondition,
    /// Duration, output interval, integrator.
    pub run: RunSettings,
}

impl Setup {
    /// Flies `vehicle` as set up; the samples only (see [`Self::simulate_with_statistics`]).
    ///
    /// # Errors
    /// As [`simulate`], and [`DynamicsError::Earth`] for an initial point outside the model.
    pub fn simulate<V: Vehicle + ?Sized>(&self, vehicle: &V) -> Result<Vec<Sample>, DynamicsError> {
        Ok(self.simulate_with_statistics(vehicle)?.0)
    }

    /// Flies `vehicle` as set up, with the work done.
    ///
    /// # Errors
    /// As [`Self::simulate`].
    pub fn simulate_with_statistics<V: Vehicle + ?Sized>(
        &self,
        vehicle: &V,
    ) -> Result<(Vec<Sample>, RunStatistics), DynamicsError> {
        self.simulate_observed(vehicle, &mut |_| {})
    }

    /// Flies `vehicle` as set up, calling `progress` with the time of each sample
    /// ([`simulate_observed`]).
    ///
    /// # Errors
    /// As [`Self::simulate`].
    pub fn simulate_observed<V: Vehicle + ?Sized>(
        &self,
        vehicle: &V,
        progress: &mut dyn FnMut(f64),
    ) -> Result<(Vec<Sample>, RunStatistics), DynamicsError> {
        let c = &self.constants;
        match self.earth {
            EarthKind::Wgs84 => self.fly(&CentredEarth::wgs84(c), vehicle, progress),
            EarthKind::RoundRotating => {
                self.fly(&CentredEarth::round_rotating(c), vehicle, progress)
            }
            EarthKind::Round => self.fly(&CentredEarth::round(c), vehicle, progress),
            EarthKind::Flat => {
                let g = self.initial.geodetic;
                self.fly(&FlatEarth::new(c, g.latitude_rad, g.longitude_rad), vehicle, progress)
            }
        }
    }

    fn fly<P: Planet, V: Vehicle + ?Sized>(
        &self,
        planet: &P,
        vehicle: &V,
        progress: &mut dyn FnMut(f64),
    ) -> Result<(Vec<Sample>, RunStatistics), DynamicsError> {
        let initial = self.initial.state(planet)?;
        simulate_observed(planet, vehicle, &self.wind, &initial, &self.run, progress)
    }
}
