//! # The NESC F-16 (NASA/TM-2015-218675): built-in DAVE-ML vehicle and the check-case trim
//!
//! The F-16 of the NESC 6-DOF check-cases 11–16 is a package of DAVE-ML (AIAA S-119) models:
//! `F16_aero.dml` (the Garza & Morelli tables of the NASA TP-1538 wind-tunnel data, about the
//! moment reference centre), `F16_prop.dml` (the Stevens & Lewis engine: thrust along X_b from
//! the power lever angle, altitude and Mach number) and `F16_inertia.dml` (20 500 lbm,
//! I_xx, I_yy, I_zz = 9 496, 55 814, 63 100 slug·ft², J_xz = 982 slug·ft², and the centre of
//! mass relative to the moment reference centre). The files are those of the repository's
//! `validation/nesc/All_models/F16_package/` (see its `PROVENANCE.md`), embedded in the library:
//! [`vehicle`] needs no file at run time.
//!
//! ## Reference point and centre of gravity
//!
//! The package README: the aerodynamic moments are about the moment reference centre at 35 %
//! of the mean aerodynamic chord c̄ = 11.32 ft, and the check-cases put the centre of mass at
//! 25 % (the inertia model's one input, `CG_PCT_MAC` = 25). `F16_inertia.dml` then gives the
//! centre of mass (35 − 25)/100 · c̄ = 1.132 ft ahead of the reference centre
//! (`bodyPositionOfCmWrtMrc_X`, x forward), and [`DaveMlVehicle`] moves every moment to the
//! centre of gravity with M_cg = M_mrc + r_mrc/cg × F (r_mrc/cg = −r_cg/mrc), as the README asks
//! ("the summed aero and propulsion forces and moments … must be transferred from the moment
//! reference center … to the center of mass").
//!
//! ## Controls
//!
//! [`ControlledVehicle`] keys, in order (the rule is in [`super::daveml_vehicle`]):
//!
//! | key | symbol | variable | unit | limits |
//! |---|---|---|---|---|
//! | [`ELEVATOR`] `elevator_deflection_deg` | δe | `el`, positive trailing edge down | deg | ±25 |
//! | [`AILERON`] `aileron_deflection_deg` | δa | `ail`, positive left wing down | deg | ±21.5 |
//! | [`RUDDER`] `rudder_deflection_deg` | δr | `rdr`, positive trailing edge left | deg | ±30.172 |
//! | [`THROTTLE`] `power_lever_angle_pct` | PWR | `PWR` (50 military, 100 maximum afterburner) | % | 0 to 100 |
//!
//! The aerodynamic and propulsion files state no limits on these inputs. The limits are those
//! of the package's own control law, `F16_control.dml`: its outputs are el = −25·s_long,
//! ail = −21.5·s_lat, rdr = −30·s_ped + 0.008·ail and PWR = 100·s_thr with the total stick,
//! pedal and throttle commands held within ±1 (throttle 0 to 1) by their `minValue`/`maxValue`.
//! The horizontal tail of the F-16 is an all-moving stabilator; the file calls it the elevator.
//!
//! ## Trim of the check-cases 11 and 12 ([`trim_level`])
//!
//! Straight, wings-level, horizontal flight over a rotating centred Earth, as the README's
//! Table 11 was trimmed ("wings-level, horizontal, un-accelerated flight using elevator,
//! throttle, and pitch attitude/angle of attack"): given the position and the velocity over
//! the ground (V_N, V_E, V_D = 0), with ψ the course, φ = 0, β = 0 and so α = θ, Newton's method
//! finds θ, δe and the throttle that make the body accelerations u̇, ẇ and q̇ of the equations of
//! motion ([`crate::dynamics::equations::evaluate`]) zero, every other control held. The body
//! turns with the local vertical as it moves over the curved Earth (its rates relative to the
//! Earth are the horizontal components of the transport rate Ω_OE, notes §3-7) and does not turn
//! about it: the flight follows the normal section through the initial course. The NESC SIM 04
//! starts both cases with exactly these rates plus the Earth's rotation (its first row's
//! inertial body rates). This trim is local to the check-cases; the general trim of the library
//! (flat Earth, any flight condition) is a separate module.
//!
//! ## The autopilot of cases 13.1–13.4 ([`AutopilotFlight`])
//!
//! `F16_control.dml` (embedded as [`CONTROL_DML`]) is a static control law (LQR pitch and
//! roll/yaw loops, altitude, airspeed, course and course-offset commands, no states of its
//! own). [`AutopilotFlight`] evaluates it at every evaluation of the equations of motion on the
//! present state and the commands at that time, and sets its surfaces and throttle on the
//! vehicle: the closed loop, integrated with RK4. The lateral deviation of case 13.4 is a
//! command input here (a function of time); a deviation measured from the flown track is not
//! computed.

use super::DynamicsError;
use super::daveml_vehicle::{DaveMlVehicle, DaveMlVehicleError};
use super::equations::evaluate;
use super::operating_point::OperatingPoint;
use super::planet::{CentredEarth, Planet};
use super::state::{InitialCondition, RatesRelativeTo};
use super::vehicle::ControlledVehicle;
use super::wind::WindProfile;
use crate::daveml::{DaveMlError, Model};
use crate::earth::{Ellipsoid, Geodetic};
use crate::frames::{EulerAngles, FO, Vector};
use std::collections::BTreeMap;
use thiserror::Error;

/// `F16_aero.dml` of the NESC package, as published.
pub const AERO_DML: &str =
    include_str!("../../../../validation/nesc/All_models/F16_package/F16_S119_source/F16_aero.dml");
/// `F16_prop.dml` of the NESC package, as published.
pub const PROP_DML: &str =
    include_str!("../../../../validation/nesc/All_models/F16_package/F16_S119_source/F16_prop.dml");
/// `F16_inertia.dml` of the NESC package, as published.
pub const INERTIA_DML: &str = include_str!(
    "../../../../validation/nesc/All_models/F16_package/F16_S119_source/F16_inertia.dml"
);

/// Reference wing area S of the aerodynamic model, m²: `referenceWingArea` = 300 ft² of
/// `F16_aero.dml` (0.3048² m² per ft²).
pub const WING_AREA_M2: f64 = 300.0 * 0.3048 * 0.3048;
/// Reference chord c̄, m: `referenceWingChord` = 11.32 ft of `F16_aero.dml`.
pub const CHORD_M: f64 = 11.32 * 0.3048;
/// Reference span b, m: `referenceWingSpan` = 30 ft of `F16_aero.dml`.
pub const SPAN_M: f64 = 30.0 * 0.3048;

/// Name of the built-in vehicle.
pub const NAME: &str = "f16-nesc";
/// Centre-of-mass position of every check-case, percent of c̄ aft of the leading edge of the
/// mean aerodynamic chord (the README: "the input value for the CG position should be 25%").
pub const CG_PERCENT_MAC: f64 = 25.0;
/// Key of the elevator (stabilator) deflection δe, deg, positive trailing edge down.
pub const ELEVATOR: &str = "elevator_deflection_deg";
/// Key of the aileron deflection δa = (right − left)/2, deg, positive left wing down.
pub const AILERON: &str = "aileron_deflection_deg";
/// Key of the rudder deflection δr, deg, positive trailing edge left.
pub const RUDDER: &str = "rudder_deflection_deg";
/// Key of the power lever angle (throttle), percent: 50 military power, 100 maximum
/// afterburner.
pub const THROTTLE: &str = "power_lever_angle_pct";

/// The control limits of `F16_control.dml` (see the module documentation): key, lowest,
/// highest, in the control's unit.
const LIMITS: [(&str, f64, f64); 4] = [
    (ELEVATOR, -25.0, 25.0),
    (AILERON, -21.5, 21.5),
    (RUDDER, -30.0 - 0.008 * 21.5, 30.0 + 0.008 * 21.5),
    (THROTTLE, 0.0, 100.0),
];

/// The three models, parsed from the embedded files: aerodynamics, propulsion, inertia.
///
/// # Errors
/// None for the embedded files (a [`DaveMlError`] would be a defect of the package).
pub fn models() -> Result<Vec<Model>, DaveMlError> {
    Ok(vec![
        Model::parse(AERO_DML, "F16_aero.dml")?,
        Model::parse(PROP_DML, "F16_prop.dml")?,
        Model::parse(INERTIA_DML, "F16_inertia.dml")?,
    ])
}

/// The built-in `f16-nesc`: the NESC F-16 with the centre of mass at [`CG_PERCENT_MAC`], the
/// surfaces at 0 and the throttle at idle (0 %), with the control limits above.
///
/// ```
/// use phugoid::dynamics::f16_nesc;
/// use phugoid::dynamics::vehicle::{ControlledVehicle, Vehicle};
/// let f16 = f16_nesc::vehicle().unwrap();
/// // 20 500 lbm = 637.1595 slug.
/// assert!((f16.mass_properties().mass_kg() - 9298.6).abs() < 0.1);
/// // The centre of mass 1.132 ft ahead of the moment reference centre.
/// assert!((f16.cg_from_mrc_m().x() - 1.132 * 0.3048).abs() < 1e-12);
/// let keys: Vec<_> = f16.control_inputs().iter().map(|c| c.key.as_str()).collect();
/// assert_eq!(keys, [f16_nesc::ELEVATOR, f16_nesc::AILERON, f16_nesc::RUDDER, f16_nesc::THROTTLE]);
/// ```
///
/// # Errors
/// None for the embedded files (an error would be a defect of the package or the reader).
pub fn vehicle() -> Result<DaveMlVehicle, DaveMlVehicleError> {
    let constants: BTreeMap<String, f64> =
        [("el", 0.0), ("ail", 0.0), ("rdr", 0.0), ("PWR", 0.0), ("CG_PCT_MAC", CG_PERCENT_MAC)]
            .iter()
            .map(|&(k, v)| (k.to_owned(), v))
            .collect();
    let mut f16 = DaveMlVehicle::new(models()?, &constants)?;
    for (key, minimum, maximum) in LIMITS {
        f16 = f16.with_control_limits(key, minimum, maximum)?;
    }
    Ok(f16)
}

/// A straight, wings-level, horizontal flight condition over a centred Earth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelFlight {
    /// Geodetic latitude, longitude (rad) and height above the ellipsoid (m).
    pub geodetic: Geodetic,
    /// Velocity over the ground, north component V_N, m/s.
    pub velocity_north_m_s: f64,
    /// Velocity over the ground, east component V_E, m/s (V_D = 0).
    pub velocity_east_m_s: f64,
}

/// Settings of [`trim_level`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelTrimSettings {
    /// Index of the control that trims the pitching moment (the elevator).
    pub elevator: usize,
    /// Index of the control that trims the axial force (the throttle).
    pub throttle: usize,
    /// Largest number of Newton iterations.
    pub max_iterations: usize,
    /// Converged when |u̇|, |ẇ| (m/s²) and |q̇| (rad/s²) are all below this.
    pub tolerance: f64,
}

/// The trimmed flight condition.
#[derive(Debug, Clone, PartialEq)]
pub struct LevelTrim {
    /// The state and controls in the notes' variables (rates relative to the Earth).
    pub operating_point: OperatingPoint,
    /// The initial condition to fly it from (rates relative to the Earth).
    pub initial: InitialCondition,
    /// The residuals (u̇, ẇ in m/s², q̇ in rad/s²) at the trim.
    pub residuals: [f64; 3],
    /// Newton iterations taken.
    pub iterations: usize,
}

/// Why [`trim_level`] found no trim.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum LevelTrimError {
    /// The equations of motion could not be evaluated (outside the atmosphere, say).
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// The Jacobian of (u̇, ẇ, q̇) in (θ, elevator, throttle) is singular.
    #[error(
        "singular Jacobian at θ = {theta_rad} rad: the pitch attitude, `{elevator}` and `{throttle}` do not control u̇, ẇ and q̇ independently"
    )]
    SingularJacobian {
        /// Pitch attitude where it happened, rad.
        theta_rad: f64,
        /// Elevator key.
        elevator: String,
        /// Throttle key.
        throttle: String,
    },
    /// A trimming control would have to go beyond its limit.
    #[error("`{key}` = {value} {unit} is beyond its limit [{minimum}, {maximum}]")]
    ControlLimit {
        /// The control's key.
        key: String,
        /// The value the trim asked for.
        value: f64,
        /// Its unit.
        unit: String,
        /// Lowest allowed.
        minimum: f64,
        /// Highest allowed.
        maximum: f64,
    },
    /// Newton's method did not reach the tolerance.
    #[error("no trim after {iterations} iterations: largest residual {residual}")]
    NotConverged {
        /// Iterations taken.
        iterations: usize,
        /// Largest residual at the end.
        residual: f64,
    },
}

/// The initial condition of `flight` at pitch attitude θ (α = θ, β = φ = 0), the body turning
/// with the local vertical: rates relative to the Earth T_bO (Ω_OE,N, Ω_OE,E, 0).
fn level_initial(
    ellipsoid: Option<&Ellipsoid>,
    flight: &LevelFlight,
    theta_rad: f64,
) -> InitialCondition {
    let velocity_o = Vector::<FO>::new(flight.velocity_north_m_s, flight.velocity_east_m_s, 0.0);
    let attitude = EulerAngles {
        phi_rad: 0.0,
        theta_rad,
        psi_rad: flight.velocity_east_m_s.atan2(flight.velocity_north_m_s),
    };
    let transport =
        ellipsoid.map_or(Vector::zero(), |e| e.transport_rate_o_rad_s(flight.geodetic, velocity_o));
    let turning = Vector::<FO>::new(transport.x(), transport.y(), 0.0);
    InitialCondition {
        geodetic: flight.geodetic,
        velocity_o_m_s: velocity_o,
        attitude,
        body_rates_b_rad_s: crate::frames::transforms::t_bo(attitude) * turning,
        rates_relative_to: RatesRelativeTo::Earth,
    }
}

/// (u̇, ẇ, q̇) at pitch attitude θ with the vehicle's present controls.
fn residuals<P: Planet, V: ControlledVehicle>(
    planet: &P,
    ellipsoid: Option<&Ellipsoid>,
    vehicle: &V,
    flight: &LevelFlight,
    theta_rad: f64,
) -> Result<[f64; 3], DynamicsError> {
    let state = level_initial(ellipsoid, flight, theta_rad).state(planet)?;
    let (rate, _) = evaluate(planet, vehicle, &WindProfile::Still, 0.0, &state)?;
    let v = rate.velocity_rate_b_m_s2;
    Ok([v.x(), v.z(), rate.omega_rate_b_rad_s2.y()])
}

/// Trims `vehicle` for `flight` over `planet` (see the module documentation): Newton's method on
/// θ, the elevator and the throttle, with a central-difference Jacobian (steps 1e-7 rad,
/// 1e-5 and 1e-5 of the controls' units), starting from θ = 0 and the vehicle's present
/// controls. On success the vehicle is left at the trimmed controls.
///
/// # Errors
/// [`LevelTrimError`]: a singular Jacobian, a control beyond its limit, no convergence, or the
/// equations failing.
pub fn trim_level<V: ControlledVehicle>(
    planet: &CentredEarth,
    vehicle: &mut V,
    flight: &LevelFlight,
    settings: &LevelTrimSettings,
) -> Result<LevelTrim, LevelTrimError> {
    trim_level_over(planet, Some(&planet.ellipsoid), vehicle, flight, settings)
}

/// [`trim_level`] over any Earth model: `ellipsoid` gives the transport rate of the curved
/// Earth, `None` none (the flat Earth, where FO does not turn as the vehicle moves).
///
/// # Errors
/// As [`trim_level`].
pub fn trim_level_over<P: Planet, V: ControlledVehicle>(
    planet: &P,
    ellipsoid: Option<&Ellipsoid>,
    vehicle: &mut V,
    flight: &LevelFlight,
    settings: &LevelTrimSettings,
) -> Result<LevelTrim, LevelTrimError> {
    let (e, t) = (settings.elevator, settings.throttle);
    let mut x = [0.0, vehicle.control_value(e), vehicle.control_value(t)];
    let steps = [1e-7, 1e-5, 1e-5];
    let eval = |vehicle: &mut V, x: &[f64; 3]| {
        vehicle.set_control_value(e, x[1]);
        vehicle.set_control_value(t, x[2]);
        residuals(planet, ellipsoid, vehicle, flight, x[0])
    };
    let scaled = |r: &[f64; 3]| r[0].abs().max(r[1].abs()).max(r[2].abs());
    let mut r = eval(vehicle, &x)?;
    let mut iterations = 0;
    while scaled(&r) > settings.tolerance {
        if iterations == settings.max_iterations {
            return Err(LevelTrimError::NotConverged { iterations, residual: scaled(&r) });
        }
        iterations += 1;
        let mut jacobian = nalgebra::Matrix3::<f64>::zeros();
        for j in 0..3 {
            let (mut up, mut down) = (x, x);
            up[j] += steps[j];
            down[j] -= steps[j];
            let (ru, rd) = (eval(vehicle, &up)?, eval(vehicle, &down)?);
            for i in 0..3 {
                jacobian[(i, j)] = (ru[i] - rd[i]) / (2.0 * steps[j]);
            }
        }
        let keys = vehicle.control_inputs();
        let step =
            jacobian.lu().solve(&nalgebra::Vector3::new(-r[0], -r[1], -r[2])).ok_or_else(|| {
                LevelTrimError::SingularJacobian {
                    theta_rad: x[0],
                    elevator: keys[e].key.clone(),
                    throttle: keys[t].key.clone(),
                }
            })?;
        for j in 0..3 {
            x[j] += step[j];
        }
        r = eval(vehicle, &x)?;
    }
    for (index, value) in [(e, x[1]), (t, x[2])] {
        let c = &vehicle.control_inputs()[index];
        if !(c.minimum..=c.maximum).contains(&value) {
            return Err(LevelTrimError::ControlLimit {
                key: c.key.clone(),
                value,
                unit: c.unit.clone(),
                minimum: c.minimum,
                maximum: c.maximum,
            });
        }
    }
    let initial = level_initial(ellipsoid, flight, x[0]);
    let rates = initial.body_rates_b_rad_s;
    let airspeed = flight.velocity_north_m_s.hypot(flight.velocity_east_m_s);
    let controls = (0..vehicle.control_inputs().len()).map(|i| vehicle.control_value(i)).collect();
    Ok(LevelTrim {
        operating_point: OperatingPoint {
            airspeed_m_s: airspeed,
            alpha_rad: x[0],
            beta_rad: 0.0,
            theta_rad: x[0],
            phi_rad: 0.0,
            psi_rad: initial.attitude.psi_rad,
            p_rad_s: rates.x(),
            q_rad_s: rates.y(),
            r_rad_s: rates.z(),
            altitude_m: flight.geodetic.altitude_m,
            controls,
        },
        initial,
        residuals: r,
        iterations,
    })
}

/// `F16_control.dml` of the NESC package, as published: the stability augmentation and the
/// altitude, airspeed, heading and course-offset autopilot of cases 13.1–13.4.
pub const CONTROL_DML: &str = include_str!(
    "../../../../validation/nesc/All_models/F16_package/F16_S119_source/F16_control.dml"
);

/// The autopilot's commands at one instant (the inputs of `F16_control.dml`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutopilotCommands {
    /// `equivalentAirspeedCommand`, kt (KEAS).
    pub equivalent_airspeed_kt: f64,
    /// `altitudeMslCommand`, ft.
    pub altitude_ft: f64,
    /// `trueBaseCourseCommand`, deg clockwise from north.
    pub course_deg: f64,
    /// `lateralDeviationError`, ft, positive right of the course.
    pub lateral_offset_ft: f64,
}

/// Sea-level density of US-1976, ρ₀ = 1.225 kg/m³, for the equivalent airspeed V √(ρ/ρ₀).
const SEA_LEVEL_DENSITY_KG_M3: f64 = 1.225;
/// 1 kt = 1852/3600 m/s.
const KT_M_S: f64 = 1852.0 / 3600.0;

/// The F-16 flown with `F16_control.dml` in the loop (autopilot and stability augmentation
/// on, as in cases 13.1–13.4): at every evaluation of the equations of motion the control law
/// is evaluated on the present state (altitude, equivalent airspeed, α, β, the Euler angles of
/// Fb relative to FO, the body rates relative to the Earth) and the commands at that time, and
/// its elevator, aileron, rudder and power lever angle are set on the vehicle. The control law
/// has no states of its own.
pub struct AutopilotFlight<'a, C: Fn(f64) -> AutopilotCommands> {
    planet: &'a CentredEarth,
    vehicle: std::cell::RefCell<DaveMlVehicle>,
    control: Model,
    commands: C,
    /// The control law's trimmed throttle (fraction) and longitudinal stick (fraction, +aft).
    trim: [f64; 2],
}

impl<'a, C: Fn(f64) -> AutopilotCommands> AutopilotFlight<'a, C> {
    /// The closed loop of `vehicle` (the built-in F-16) with the control law, trimmed at
    /// `elevator_deg` and `throttle_pct` (the control law's `trimmedPilotControl_long` is
    /// −δe/25, `trimmedPilotControl_throttle` the throttle/100).
    ///
    /// # Errors
    /// A [`DaveMlError`] if the embedded control law does not parse (a defect).
    pub fn new(
        planet: &'a CentredEarth,
        vehicle: DaveMlVehicle,
        elevator_deg: f64,
        throttle_pct: f64,
        commands: C,
    ) -> Result<Self, DaveMlError> {
        Ok(AutopilotFlight {
            planet,
            vehicle: std::cell::RefCell::new(vehicle),
            control: Model::parse(CONTROL_DML, "F16_control.dml")?,
            commands,
            trim: [throttle_pct / 100.0, -elevator_deg / 25.0],
        })
    }

    /// Evaluates the control law on `state` at `time_s` and sets its outputs on the vehicle.
    fn close_loop(
        &self,
        time_s: f64,
        state: &super::state::State<crate::frames::FC>,
    ) -> Result<(), DynamicsError> {
        let (_, e) =
            evaluate(self.planet, &*self.vehicle.borrow(), &WindProfile::Still, time_s, state)?;
        let air = e.air;
        let euler = e.t_bo.to_euler();
        let v = air.velocity_b_m_s;
        let alpha = v.z().atan2(v.x());
        let beta = if air.airspeed_m_s > 0.0 { (v.y() / air.airspeed_m_s).asin() } else { 0.0 };
        let keas = air.airspeed_m_s
            * (air.atmosphere.density_kg_m3 / SEA_LEVEL_DENSITY_KG_M3).sqrt()
            / KT_M_S;
        let c = (self.commands)(time_s);
        let m = &self.control;
        let mut s = m.signals();
        let inputs = [
            ("throttle", 0.0),
            ("longStk", 0.0),
            ("latStk", 0.0),
            ("pedal", 0.0),
            ("sasOn", 1.0),
            ("apOn", 1.0),
            ("keasCmd", c.equivalent_airspeed_kt),
            ("altCmd", c.altitude_ft),
            ("latOffset", c.lateral_offset_ft),
            ("baseChiCmd", c.course_deg),
            ("altMsl", air.altitude_m / 0.3048),
            ("Vequiv", keas),
            ("alpha", alpha.to_degrees()),
            ("beta", beta.to_degrees()),
            ("phi", euler.phi_rad.to_degrees()),
            ("theta", euler.theta_rad.to_degrees()),
            ("psi", euler.psi_rad.to_degrees()),
            ("pb", air.omega_b_rad_s.x()),
            ("qb", air.omega_b_rad_s.y()),
            ("rb", air.omega_b_rad_s.z()),
            ("throttleTrim", self.trim[0]),
            ("longStkTrim", self.trim[1]),
        ];
        for (id, value) in inputs {
            if let Some(i) = m.index_of(id) {
                s.set(i, value);
            }
        }
        m.evaluate(&mut s);
        let mut vehicle = self.vehicle.borrow_mut();
        for (k, id) in ["el", "ail", "rdr", "PWR"].into_iter().enumerate() {
            if let Some(i) = m.index_of(id) {
                vehicle.set_control_value(k, s.get(i));
            }
        }
        Ok(())
    }

    /// The control law's elevator (deg), aileron (deg), rudder (deg) and power lever angle (%)
    /// at `time_s` for the state of `initial`.
    ///
    /// # Errors
    /// Any error of the equations of motion at that state.
    pub fn control_outputs(
        &self,
        time_s: f64,
        initial: &InitialCondition,
    ) -> Result<[f64; 4], DynamicsError> {
        self.close_loop(time_s, &initial.state(self.planet)?)?;
        let vehicle = self.vehicle.borrow();
        Ok([0, 1, 2, 3].map(|k| vehicle.control_value(k)))
    }

    /// Sets the control law's trimmed pilot controls (`trimmedPilotControl_long`, `_throttle`)
    /// so that at t = 0 in the state of `initial`, with the autopilot engaged, it commands
    /// `elevator_deg` and `throttle_pct` (the trim): the LQR loops act on the disturbances from
    /// the file's design point (α = θ = 2.6538°, 287.81 KEAS), which a trim over the rotating
    /// Earth does not meet exactly, and would otherwise kick the trimmed aircraft at t = 0. The
    /// outputs are affine in the two trim inputs below the limits; two Newton steps.
    ///
    /// # Errors
    /// Any error of the equations of motion at that state.
    pub fn trim_through_the_loop(
        &mut self,
        initial: &InitialCondition,
        elevator_deg: f64,
        throttle_pct: f64,
    ) -> Result<(), DynamicsError> {
        for _ in 0..2 {
            let out = self.control_outputs(0.0, initial)?;
            // el = −25·(long stick), PWR = 100·(throttle).
            self.trim[1] += (out[0] - elevator_deg) / 25.0;
            self.trim[0] -= (out[3] - throttle_pct) / 100.0;
        }
        Ok(())
    }

    /// Flies from `initial` for `duration_s` with RK4 steps of `step_s`, one sample every
    /// `steps_per_output` steps.
    ///
    /// # Errors
    /// Any error of the equations of motion.
    pub fn fly(
        &self,
        initial: &InitialCondition,
        duration_s: f64,
        step_s: f64,
        steps_per_output: u64,
    ) -> Result<Vec<super::output::Sample>, DynamicsError> {
        use super::state::{STATE_DIMENSION, State};
        let x0 = initial.state(self.planet)?.to_array();
        let steps = (duration_s / step_s).round() as u64;
        let mut samples = Vec::new();
        super::integrators::rk4(
            self,
            0.0,
            x0,
            step_s,
            steps,
            steps_per_output,
            |t, x: &[f64; STATE_DIMENSION]| {
                let state = State::from_array(x)?;
                self.close_loop(t, &state)?;
                let (_, e) =
                    evaluate(self.planet, &*self.vehicle.borrow(), &WindProfile::Still, t, &state)?;
                samples.push(super::output::Sample::new(self.planet, t, &state, &e));
                // The autopilot's sample-and-hold: the next step evaluates its own k1.
                Ok(None)
            },
        )?;
        Ok(samples)
    }
}

impl<C: Fn(f64) -> AutopilotCommands>
    super::integrators::OdeSystem<{ super::state::STATE_DIMENSION }> for AutopilotFlight<'_, C>
{
    fn rate(
        &self,
        time_s: f64,
        x: &[f64; super::state::STATE_DIMENSION],
    ) -> Result<[f64; super::state::STATE_DIMENSION], DynamicsError> {
        let state = super::state::State::from_array(x)?;
        self.close_loop(time_s, &state)?;
        let (rate, _) =
            evaluate(self.planet, &*self.vehicle.borrow(), &WindProfile::Still, time_s, &state)?;
        Ok(rate.to_array())
    }

    fn project(&self, x: &mut [f64; super::state::STATE_DIMENSION]) {
        let norm = (x[6] * x[6] + x[7] * x[7] + x[8] * x[8] + x[9] * x[9]).sqrt();
        if norm.is_finite() && norm > 0.0 {
            for q in &mut x[6..10] {
                *q /= norm;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::planet::EarthConstants;
    use crate::dynamics::vehicle::Vehicle;

    #[test]
    fn the_f16_controls_are_its_surfaces_and_throttle_with_the_control_law_limits() {
        let f16 = vehicle().unwrap();
        let c = f16.control_inputs();
        let got: Vec<(&str, &str, &str, f64, f64)> = c
            .iter()
            .map(|c| (c.key.as_str(), c.symbol.as_str(), c.unit.as_str(), c.minimum, c.maximum))
            .collect();
        assert_eq!(
            got,
            [
                (ELEVATOR, "δe", "deg", -25.0, 25.0),
                (AILERON, "δa", "deg", -21.5, 21.5),
                (RUDDER, "δr", "deg", -30.172, 30.172),
                (THROTTLE, "PWR", "pct", 0.0, 100.0),
            ]
        );
    }

    /// A trailing-edge-down elevator pitches the nose down, more throttle pushes forward, in
    /// the signs the package README gives (+TED, PWR 0–100).
    #[test]
    fn the_controls_act_with_the_files_signs() {
        let mut f16 = vehicle().unwrap();
        let planet = CentredEarth::wgs84(&EarthConstants::NESC);
        let flight = LevelFlight {
            geodetic: Geodetic { latitude_rad: 0.6, longitude_rad: -1.3, altitude_m: 3000.0 },
            velocity_north_m_s: 120.0,
            velocity_east_m_s: 120.0,
        };
        let state = level_initial(Some(&planet.ellipsoid), &flight, 0.04).state(&planet).unwrap();
        let loads = |f16: &DaveMlVehicle| {
            evaluate(&planet, f16, &WindProfile::Still, 0.0, &state).unwrap().1.loads
        };
        let base = loads(&f16);
        f16.set_control_value(0, 5.0);
        assert!(loads(&f16).aerodynamic.moment_b_n_m.y() < base.aerodynamic.moment_b_n_m.y());
        f16.set_control_value(0, 0.0);
        f16.set_control_value(3, 40.0);
        assert!(loads(&f16).propulsive.force_b_n.x() > base.propulsive.force_b_n.x());
    }

    /// The trim leaves u̇, ẇ, q̇ at zero and reports a control that would pass its limit: at
    /// 10 013 ft the F-16 cannot fly level at 100 ft/s without an elevator beyond 25°.
    #[test]
    fn trim_converges_or_names_the_control_at_its_limit() {
        let planet = CentredEarth::wgs84(&EarthConstants::NESC);
        let mut f16 = vehicle().unwrap();
        let settings =
            LevelTrimSettings { elevator: 0, throttle: 3, max_iterations: 30, tolerance: 1e-11 };
        let at = |speed_ft_s: f64| LevelFlight {
            geodetic: Geodetic {
                latitude_rad: 36.019_166_67_f64.to_radians(),
                longitude_rad: -75.674_444_44_f64.to_radians(),
                altitude_m: 10_013.0 * 0.3048,
            },
            velocity_north_m_s: speed_ft_s * 0.3048,
            velocity_east_m_s: speed_ft_s * 0.3048,
        };
        let t = trim_level(&planet, &mut f16, &at(400.0), &settings).unwrap();
        assert!(t.residuals.iter().all(|r| r.abs() < 1e-11), "{:?}", t.residuals);
        assert_eq!(t.operating_point.controls[0], f16.control_value(0));
        let state = t.initial.state(&planet).unwrap();
        let (rate, _) = evaluate(&planet, &f16, &WindProfile::Still, 0.0, &state).unwrap();
        assert!(rate.velocity_rate_b_m_s2.x().abs() < 1e-11);
        assert!(f16.mass_properties().mass_kg() > 0.0);
        let slow = at(70.0);
        match trim_level(&planet, &mut vehicle().unwrap(), &slow, &settings) {
            Err(LevelTrimError::ControlLimit { key, .. }) => assert_eq!(key, ELEVATOR),
            other => panic!("expected the elevator at its limit, got {other:?}"),
        }
    }
}
