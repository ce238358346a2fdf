//! # A vehicle flown from DAVE-ML models (AIAA S-119): the NESC sphere, brick and F-16
//!
//! A [`DaveMlVehicle`] is one or more [`Model`]s (typically an aerodynamic, an inertia and a
//! propulsion file) bound to the equations of motion by the variables' AIAA standard names
//! (the `name` of a `variableDef`, as S-119's `isStdAIAA` variables give it; each file picks
//! its own `varID`s, `VRW` in the brick and `vt` in the F-16 for the true airspeed). The values
//! cross the boundary in SI: every bound variable is converted from its declared units (ft,
//! slug, lbf, deg, …) by [`Model::si_port`], and its dimension is checked once, when the vehicle
//! is built.
//!
//! ## Inputs the simulator sets (each where a model declares it)
//!
//! | standard name | quantity (from [`AirState`]) |
//! |---|---|
//! | `trueAirspeed` | V = \|V_a\|, the airspeed |
//! | `angleOfAttack` | α = atan2(w_a, u_a) |
//! | `angleOfSideslip` | β = asin(v_a / V) (0 at V = 0) |
//! | `bodyAngularRate_Roll`, `_Pitch`, `_Yaw` | p, q, r of Ω_bE, the body relative to the air mass |
//! | `mach` | M = V/a |
//! | `dynamicPressure` | q̄ = ½ρV² |
//! | `altitudeMSL` | h above the surface |
//!
//! Every other input of a model must either have an `initialValue` or be set, once, by name
//! or `varID` through the constant `controls` of [`DaveMlVehicle::new`] (the F-16's `el`,
//! `ail`, `rdr`, `PWR`); the same map may also override a model's constants (a `variableDef`
//! with an `initialValue` and no calculation: the NESC sphere of case 1 flies with `CD` = 0).
//! An input left without a value is an error, not a NaN in flight.
//!
//! ## Outputs the simulator reads
//!
//! - Mass and inertia, evaluated once: `totalMass`, `bodyMomentOfInertia_Roll/Pitch/Yaw`
//!   (I_xx, I_yy, I_zz), `bodyProductOfInertia_XY/ZX/YZ` (J_xy, J_xz, J_yz, the notes' ∫xz dm
//!   sign), and the centre-of-mass position relative to the moment reference centre
//!   `bodyPositionOfCmWrtMrc_X/Y/Z` (x forward, y right, z down; 0 when absent).
//! - Aerodynamic force, in coefficients on q̄S (`referenceWingArea`): either body axes
//!   `aeroBodyForceCoefficient_X/Y/Z`, or the drag `totalCoefficientOfDrag` along −V_a, the
//!   lift `totalCoefficientOfLift` perpendicular to V_a in the body's x-z plane, (sin α, 0,
//!   −cos α) in Fb, and the side force `aeroBodyForceCoefficient_Y` along Y_b.
//! - Aerodynamic moment about the moment reference centre, `aeroBodyMomentCoefficient_Roll`,
//!   `_Pitch`, `_Yaw` on q̄Sb, q̄Sc̄, q̄Sb (`referenceWingSpan`, `referenceWingChord`).
//! - Propulsive force and moment, dimensional: `thrustBodyForce_X/Y/Z`,
//!   `thrustBodyMoment_Roll/Pitch/Yaw`.
//!
//! The moments are moved to the centre of gravity: M_cg = M_mrc + r_mrc/cg × F, with
//! r_mrc/cg = −r_cg/mrc.
//!
//! ## Controls ([`ControlledVehicle`])
//!
//! The controls trim solves for and linearization perturbs are the inputs of the models that
//! give forces or moments (those binding a reference area, a force or moment coefficient or a
//! thrust) which the simulator does not set from the air state: the F-16's elevator `el`,
//! aileron `ail` and rudder `rdr` of `F16_aero.dml` and the power lever angle `PWR` of
//! `F16_prop.dml`. An input of a model that gives only mass properties (the F-16's
//! centre-of-mass position `CG_PCT_MAC`) is no control: the mass properties are evaluated once,
//! when the vehicle is built, so it is set through the constant `controls` of
//! [`DaveMlVehicle::new`].
//!
//! - **Order:** model by model as given, inputs in file order; an input of the same `name` in
//!   several models is one control, set in all of them.
//! - **Key:** the variable's `name` in snake case, then `_` and its declared units with every
//!   character other than a letter or digit written `_`: `elevatorDeflection` in `deg` is
//!   `elevator_deflection_deg`, `powerLeverAngle` in `pct` is `power_lever_angle_pct`,
//!   a rate in `rad_s` ends `_rad_s`. The key is also accepted by [`DaveMlVehicle::new`].
//! - **Unit and value:** the file's declared units (the value is the DAVE-ML signal itself,
//!   no conversion): degrees for the F-16's surfaces, percent for its throttle.
//! - **Symbol:** the variable's `symbol` attribute (`δe`, `δa`, `δr`), else its `varID`.
//! - **Limits:** the variable's `minValue` and `maxValue`; a side the file does not state is
//!   unbounded (±∞) until [`DaveMlVehicle::with_control_limits`] sets it (the NESC F-16's
//!   aerodynamic and propulsion files state none; [`super::f16_nesc`] takes them from the
//!   package's control law).

use super::vehicle::{
    AirState, ControlInput, ControlledVehicle, Loads, MassProperties, Vehicle, Wrench,
};
use crate::daveml::{DaveMlError, Dimension, Model, Role, SiPort, Signals, VarIndex, Variable};
use crate::frames::{Fb, Vector};
use std::cell::RefCell;
use std::collections::BTreeMap;
use thiserror::Error;

/// Why a set of DAVE-ML models does not make a vehicle.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum DaveMlVehicleError {
    /// A model's variable could not be bound (unknown units, say).
    #[error(transparent)]
    Model(#[from] DaveMlError),
    /// No model gives a quantity the vehicle needs.
    #[error("no model gives `{name}` ({what})")]
    Missing {
        /// The AIAA standard name looked for.
        name: &'static str,
        /// What it is.
        what: &'static str,
    },
    /// A bound variable's units are not of the dimension its role needs.
    #[error("{origin}: `{name}` is in `{units}`, which is not {what}")]
    WrongDimension {
        /// The model file.
        origin: String,
        /// The variable's standard name.
        name: &'static str,
        /// Its declared units.
        units: String,
        /// The dimension it must have.
        what: &'static str,
    },
    /// An input that neither the simulator nor the controls set, and that has no initial value.
    #[error("{origin}: input `{var_id}` ({name}) has no value: give it under [controls]")]
    UnsetInput {
        /// The model file.
        origin: String,
        /// Its `varID`.
        var_id: String,
        /// Its `name`.
        name: String,
    },
    /// A control named after no settable variable of any model.
    #[error("control `{control}` is no input or constant of the models (settable: {settable})")]
    UnknownControl {
        /// The name given.
        control: String,
        /// The names it could have been, comma-separated.
        settable: String,
    },
    /// A moment coefficient that is not constant zero, with no reference length to make it a
    /// moment.
    #[error("`{coefficient}` needs `{length}`, which no model gives")]
    NoReferenceLength {
        /// The moment coefficient.
        coefficient: &'static str,
        /// The missing reference length.
        length: &'static str,
    },
    /// A control limit asked for a key that is no control of the vehicle, or limits that are
    /// not ordered (or NaN).
    #[error("control `{key}`: no limits [{minimum}, {maximum}] can be set (controls: {controls})")]
    BadControlLimits {
        /// The key given.
        key: String,
        /// The lower limit given.
        minimum: f64,
        /// The upper limit given.
        maximum: f64,
        /// The vehicle's control keys, comma-separated.
        controls: String,
    },
    /// The mass is not positive or the inertia tensor not positive definite.
    #[error(
        "mass {mass_kg} kg and inertia do not make a rigid body (positive mass, positive-definite tensor)"
    )]
    BadMassProperties {
        /// The mass, kg.
        mass_kg: f64,
    },
}

/// A port in model `model`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Bound {
    model: usize,
    port: SiPort,
}

/// How the aerodynamic force is given.
#[derive(Debug, Clone, Copy, PartialEq)]
enum ForceCoefficients {
    /// C_X, C_Y, C_Z in body axes (each optional, 0 when absent).
    Body([Option<Bound>; 3]),
    /// C_D along −V_a, C_L normal to it in the x-z plane, C_Y along Y_b.
    Wind { drag: Option<Bound>, lift: Option<Bound>, side: Option<Bound> },
}

/// One or more DAVE-ML models flown as a rigid vehicle.
///
/// ```
/// use phugoid::daveml::Model;
/// use phugoid::dynamics::daveml_vehicle::DaveMlVehicle;
/// use phugoid::dynamics::vehicle::Vehicle;
/// use std::collections::BTreeMap;
/// let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../validation/nesc/All_models/");
/// let read = |f: &str| {
///     Model::parse(&std::fs::read_to_string(format!("{dir}{f}")).unwrap(), f).unwrap()
/// };
/// let sphere = DaveMlVehicle::new(
///     vec![read("cannonball_aero.dml"), read("cannonball_inertia.dml")],
///     &BTreeMap::new(),
/// )
/// .unwrap();
/// // 1 slug.
/// assert!((sphere.mass_properties().mass_kg() - 14.593_902_937).abs() < 1e-8);
/// ```
#[derive(Debug, Clone)]
pub struct DaveMlVehicle {
    models: Vec<Model>,
    signals: RefCell<Vec<Signals>>,
    mass: MassProperties,
    cg_from_mrc_m: Vector<Fb>,
    airspeed: Vec<Bound>,
    alpha: Vec<Bound>,
    beta: Vec<Bound>,
    rates: [Vec<Bound>; 3],
    mach: Vec<Bound>,
    dynamic_pressure: Vec<Bound>,
    altitude: Vec<Bound>,
    area: Option<Bound>,
    span: Option<Bound>,
    chord: Option<Bound>,
    force: ForceCoefficients,
    moment: [Option<Bound>; 3],
    thrust: [Option<Bound>; 3],
    thrust_moment: [Option<Bound>; 3],
    controls: Vec<ControlInput>,
    /// For each control, the (model, variable) pairs it sets.
    control_slots: Vec<Vec<(usize, VarIndex)>>,
}

/// The key of a control: `name` in snake case, `_`, the units with every character other than
/// an ASCII letter or digit written `_` (`elevatorDeflection`, `deg` → `elevator_deflection_deg`).
///
/// ```
/// use phugoid::dynamics::daveml_vehicle::control_key;
/// assert_eq!(control_key("elevatorDeflection", "deg"), "elevator_deflection_deg");
/// assert_eq!(control_key("powerLeverAngle", "pct"), "power_lever_angle_pct");
/// assert_eq!(control_key("bodyAngularRate_Roll", "rad_s"), "body_angular_rate_roll_rad_s");
/// ```
pub fn control_key(name: &str, units: &str) -> String {
    let mut key = String::with_capacity(name.len() + units.len() + 4);
    let mut previous_lower = false;
    for c in name.chars() {
        if c.is_ascii_uppercase() {
            if previous_lower {
                key.push('_');
            }
            key.push(c.to_ascii_lowercase());
            previous_lower = false;
        } else if c.is_ascii_alphanumeric() {
            key.push(c);
            previous_lower = true;
        } else {
            if !key.ends_with('_') {
                key.push('_');
            }
            previous_lower = false;
        }
    }
    let unit: String =
        units.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    if !unit.is_empty() {
        if !key.ends_with('_') {
            key.push('_');
        }
        key.push_str(&unit);
    }
    key
}

fn key_of(v: &Variable) -> String {
    control_key(v.name(), v.units().text())
}

const PRESSURE: Dimension = Dimension { length: -1, mass: 1, time: -2, angle: 0, temperature: 0 };

fn dimension_name(d: Dimension) -> &'static str {
    match d {
        Dimension::NONE => "a pure number",
        Dimension::LENGTH => "a length",
        Dimension::MASS => "a mass",
        Dimension::ANGLE => "an angle",
        Dimension::ANGULAR_RATE => "an angular rate",
        Dimension::VELOCITY => "a velocity",
        Dimension::AREA => "an area",
        Dimension::FORCE => "a force",
        Dimension::MOMENT => "a moment",
        Dimension::INERTIA => "a moment of inertia",
        PRESSURE => "a pressure",
        _ => "the dimension needed",
    }
}

/// Every model's variable called `name`, checked to be of dimension `dimension`.
fn bind_all(
    models: &[Model],
    name: &'static str,
    dimension: Dimension,
) -> Result<Vec<Bound>, DaveMlVehicleError> {
    let mut out = Vec::new();
    for (k, m) in models.iter().enumerate() {
        if let Some(i) = m.index_of_name(name) {
            let v = m.variable(i);
            let port = m.si_port(v.var_id())?;
            // A pure number may stand for an angle (rad) and the reverse is not allowed.
            let ok = port.conversion.dimension == dimension
                || (dimension == Dimension::ANGLE && port.conversion.dimension == Dimension::NONE);
            if !ok {
                return Err(DaveMlVehicleError::WrongDimension {
                    origin: m.origin().to_owned(),
                    name,
                    units: v.units().text().to_owned(),
                    what: dimension_name(dimension),
                });
            }
            out.push(Bound { model: k, port });
        }
    }
    Ok(out)
}

/// The first model's variable called `name`.
fn bind_one(
    models: &[Model],
    name: &'static str,
    dimension: Dimension,
) -> Result<Option<Bound>, DaveMlVehicleError> {
    Ok(bind_all(models, name, dimension)?.into_iter().next())
}

fn bind3(
    models: &[Model],
    names: [&'static str; 3],
    dimension: Dimension,
) -> Result<[Option<Bound>; 3], DaveMlVehicleError> {
    Ok([
        bind_one(models, names[0], dimension)?,
        bind_one(models, names[1], dimension)?,
        bind_one(models, names[2], dimension)?,
    ])
}

/// Whether `b` is a constant (not computed, not an input) whose value is 0.
fn constant_zero(models: &[Model], b: Bound) -> bool {
    let v = models[b.model].variable(b.port.index);
    v.role() == Role::Constant && v.initial_value() == Some(0.0)
}

impl DaveMlVehicle {
    /// The vehicle of `models`, with the constant inputs `controls` (value in the variable's
    /// declared units, by `varID`, `name` or, for an input, its control key such as
    /// `elevator_deflection_deg`; set in every model that has it).
    ///
    /// # Errors
    /// [`DaveMlVehicleError::Missing`] without `totalMass`, the three moments of inertia, or
    /// `referenceWingArea` when a force or moment coefficient is given;
    /// [`DaveMlVehicleError::WrongDimension`] for a bound variable of the wrong dimension;
    /// [`DaveMlVehicleError::UnknownControl`] for a control that names no input or constant;
    /// [`DaveMlVehicleError::UnsetInput`] for an input left without a value;
    /// [`DaveMlVehicleError::NoReferenceLength`] for a moment coefficient without its length;
    /// [`DaveMlVehicleError::BadMassProperties`] for a body that is not rigid.
    pub fn new(
        models: Vec<Model>,
        controls: &BTreeMap<String, f64>,
    ) -> Result<Self, DaveMlVehicleError> {
        let ms = &models[..];
        let mut signals: Vec<Signals> = ms.iter().map(Model::signals).collect();

        // Controls and constant overrides.
        let mut controlled = vec![Vec::new(); ms.len()];
        for (control, &value) in controls {
            let mut found = false;
            for (k, m) in ms.iter().enumerate() {
                let i = m.index_of(control).or_else(|| m.index_of_name(control)).or_else(|| {
                    m.inputs().iter().copied().find(|&i| key_of(m.variable(i)) == *control)
                });
                if let Some(i) = i
                    && matches!(m.variable(i).role(), Role::Input | Role::Constant)
                {
                    signals[k].set(i, value);
                    controlled[k].push(i);
                    found = true;
                }
            }
            if !found {
                let settable: Vec<&str> = ms
                    .iter()
                    .flat_map(|m| m.variables())
                    .filter(|v| matches!(v.role(), Role::Input | Role::Constant))
                    .map(|v| v.var_id())
                    .collect();
                return Err(DaveMlVehicleError::UnknownControl {
                    control: control.clone(),
                    settable: settable.join(", "),
                });
            }
        }

        let airspeed = bind_all(ms, "trueAirspeed", Dimension::VELOCITY)?;
        let alpha = bind_all(ms, "angleOfAttack", Dimension::ANGLE)?;
        let beta = bind_all(ms, "angleOfSideslip", Dimension::ANGLE)?;
        let rates = [
            bind_all(ms, "bodyAngularRate_Roll", Dimension::ANGULAR_RATE)?,
            bind_all(ms, "bodyAngularRate_Pitch", Dimension::ANGULAR_RATE)?,
            bind_all(ms, "bodyAngularRate_Yaw", Dimension::ANGULAR_RATE)?,
        ];
        let mach = bind_all(ms, "mach", Dimension::NONE)?;
        let dynamic_pressure = bind_all(ms, "dynamicPressure", PRESSURE)?;
        let altitude = bind_all(ms, "altitudeMSL", Dimension::LENGTH)?;

        // Every input must now have a value: set by the simulator, a control, or initially.
        for (k, m) in ms.iter().enumerate() {
            let simulated: Vec<_> = [&airspeed, &alpha, &beta, &mach, &dynamic_pressure, &altitude]
                .into_iter()
                .chain(rates.iter())
                .flatten()
                .filter(|b| b.model == k)
                .map(|b| b.port.index)
                .collect();
            for &i in m.inputs() {
                let v = m.variable(i);
                if v.initial_value().is_none()
                    && !simulated.contains(&i)
                    && !controlled[k].contains(&i)
                {
                    return Err(DaveMlVehicleError::UnsetInput {
                        origin: m.origin().to_owned(),
                        var_id: v.var_id().to_owned(),
                        name: v.name().to_owned(),
                    });
                }
            }
        }

        let area = bind_one(ms, "referenceWingArea", Dimension::AREA)?;
        let span = bind_one(ms, "referenceWingSpan", Dimension::LENGTH)?;
        let chord = bind_one(ms, "referenceWingChord", Dimension::LENGTH)?;
        let body = bind3(
            ms,
            [
                "aeroBodyForceCoefficient_X",
                "aeroBodyForceCoefficient_Y",
                "aeroBodyForceCoefficient_Z",
            ],
            Dimension::NONE,
        )?;
        let drag = bind_one(ms, "totalCoefficientOfDrag", Dimension::NONE)?;
        let lift = bind_one(ms, "totalCoefficientOfLift", Dimension::NONE)?;
        let force = if body[0].is_some() || body[2].is_some() {
            ForceCoefficients::Body(body)
        } else {
            ForceCoefficients::Wind { drag, lift, side: body[1] }
        };
        let moment = bind3(
            ms,
            [
                "aeroBodyMomentCoefficient_Roll",
                "aeroBodyMomentCoefficient_Pitch",
                "aeroBodyMomentCoefficient_Yaw",
            ],
            Dimension::NONE,
        )?;
        let any_coefficient = moment.iter().chain(body.iter()).any(Option::is_some)
            || drag.is_some()
            || lift.is_some();
        if any_coefficient && area.is_none() {
            return Err(DaveMlVehicleError::Missing {
                name: "referenceWingArea",
                what: "the reference area S of the coefficients",
            });
        }
        let lengths = [
            ("aeroBodyMomentCoefficient_Roll", "referenceWingSpan", span),
            ("aeroBodyMomentCoefficient_Pitch", "referenceWingChord", chord),
            ("aeroBodyMomentCoefficient_Yaw", "referenceWingSpan", span),
        ];
        let mut moment = moment;
        for (axis, (coefficient, length, bound)) in lengths.into_iter().enumerate() {
            if let Some(c) = moment[axis]
                && bound.is_none()
            {
                if !constant_zero(ms, c) {
                    return Err(DaveMlVehicleError::NoReferenceLength { coefficient, length });
                }
                // A constant zero moment coefficient needs no length.
                moment[axis] = None;
            }
        }
        let thrust = bind3(
            ms,
            ["thrustBodyForce_X", "thrustBodyForce_Y", "thrustBodyForce_Z"],
            Dimension::FORCE,
        )?;
        let thrust_moment = bind3(
            ms,
            ["thrustBodyMoment_Roll", "thrustBodyMoment_Pitch", "thrustBodyMoment_Yaw"],
            Dimension::MOMENT,
        )?;

        // Controls: the unset inputs of the models that give loads.
        let mut gives_loads = vec![false; ms.len()];
        let force_bounds: Vec<Option<Bound>> = match force {
            ForceCoefficients::Body(b) => b.to_vec(),
            ForceCoefficients::Wind { drag, lift, side } => vec![drag, lift, side],
        };
        for b in [area, span, chord]
            .into_iter()
            .chain(force_bounds)
            .chain(moment)
            .chain(thrust)
            .chain(thrust_moment)
            .flatten()
        {
            gives_loads[b.model] = true;
        }
        let mut control_inputs: Vec<ControlInput> = Vec::new();
        let mut control_slots: Vec<Vec<(usize, VarIndex)>> = Vec::new();
        for (k, m) in ms.iter().enumerate().filter(|(k, _)| gives_loads[*k]) {
            for &i in m.inputs() {
                let simulated = [&airspeed, &alpha, &beta, &mach, &dynamic_pressure, &altitude]
                    .into_iter()
                    .chain(rates.iter())
                    .flatten()
                    .any(|b| b.model == k && b.port.index == i);
                if simulated {
                    continue;
                }
                let v = m.variable(i);
                let key = key_of(v);
                if let Some(c) = control_inputs.iter().position(|c| c.key == key) {
                    control_slots[c].push((k, i));
                    continue;
                }
                let (minimum, maximum) = v.limits();
                control_inputs.push(ControlInput {
                    key,
                    symbol: v.symbol().unwrap_or(v.var_id()).to_owned(),
                    unit: v.units().text().to_owned(),
                    minimum: minimum.unwrap_or(f64::NEG_INFINITY),
                    maximum: maximum.unwrap_or(f64::INFINITY),
                });
                control_slots.push(vec![(k, i)]);
            }
        }

        // Mass properties, once.
        for (m, s) in ms.iter().zip(signals.iter_mut()) {
            m.evaluate(s);
        }
        let read = |b: Option<Bound>, signals: &[Signals]| {
            b.map_or(0.0, |b| signals[b.model].get_si(b.port))
        };
        let need = |name: &'static str, what: &'static str, dimension| {
            bind_one(ms, name, dimension)?.ok_or(DaveMlVehicleError::Missing { name, what })
        };
        let mass_kg = read(Some(need("totalMass", "the mass m", Dimension::MASS)?), &signals);
        let ixx =
            read(Some(need("bodyMomentOfInertia_Roll", "I_xx", Dimension::INERTIA)?), &signals);
        let iyy =
            read(Some(need("bodyMomentOfInertia_Pitch", "I_yy", Dimension::INERTIA)?), &signals);
        let izz =
            read(Some(need("bodyMomentOfInertia_Yaw", "I_zz", Dimension::INERTIA)?), &signals);
        let jxy = read(bind_one(ms, "bodyProductOfInertia_XY", Dimension::INERTIA)?, &signals);
        let jxz = read(bind_one(ms, "bodyProductOfInertia_ZX", Dimension::INERTIA)?, &signals);
        let jyz = read(bind_one(ms, "bodyProductOfInertia_YZ", Dimension::INERTIA)?, &signals);
        let mass = MassProperties::new(mass_kg, ixx, iyy, izz, jxy, jxz, jyz)
            .ok_or(DaveMlVehicleError::BadMassProperties { mass_kg })?;
        let cg = bind3(
            ms,
            ["bodyPositionOfCmWrtMrc_X", "bodyPositionOfCmWrtMrc_Y", "bodyPositionOfCmWrtMrc_Z"],
            Dimension::LENGTH,
        )?;
        let cg_from_mrc_m =
            Vector::new(read(cg[0], &signals), read(cg[1], &signals), read(cg[2], &signals));

        Ok(DaveMlVehicle {
            models,
            signals: RefCell::new(signals),
            mass,
            cg_from_mrc_m,
            airspeed,
            alpha,
            beta,
            rates,
            mach,
            dynamic_pressure,
            altitude,
            area,
            span,
            chord,
            force,
            moment,
            thrust,
            thrust_moment,
            controls: control_inputs,
            control_slots,
        })
    }

    /// The vehicle with control `key`'s limits set to [`minimum`, `maximum`] (in the control's
    /// unit; ±∞ for an unbounded side), for limits the model files do not state.
    ///
    /// # Errors
    /// [`DaveMlVehicleError::BadControlLimits`] for a key that is no control, or limits that
    /// are NaN or not ordered (`minimum` > `maximum`).
    pub fn with_control_limits(
        mut self,
        key: &str,
        minimum: f64,
        maximum: f64,
    ) -> Result<Self, DaveMlVehicleError> {
        let found = self.controls.iter().position(|c| c.key == key);
        match found {
            Some(c) if minimum <= maximum => {
                self.controls[c].minimum = minimum;
                self.controls[c].maximum = maximum;
                Ok(self)
            }
            _ => Err(DaveMlVehicleError::BadControlLimits {
                key: key.to_owned(),
                minimum,
                maximum,
                controls: self
                    .controls
                    .iter()
                    .map(|c| c.key.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            }),
        }
    }

    /// The index of the control with key `key` (see the module documentation), if any.
    pub fn control_index(&self, key: &str) -> Option<usize> {
        self.controls.iter().position(|c| c.key == key)
    }

    /// The models, in the order given.
    pub fn models(&self) -> &[Model] {
        &self.models
    }

    /// Position of the centre of gravity relative to the moment reference centre, body axes
    /// (x forward, y right, z down), m.
    pub fn cg_from_mrc_m(&self) -> Vector<Fb> {
        self.cg_from_mrc_m
    }
}

impl ControlledVehicle for DaveMlVehicle {
    fn control_inputs(&self) -> &[ControlInput] {
        &self.controls
    }

    fn control_value(&self, index: usize) -> f64 {
        let (k, i) = self.control_slots[index][0];
        self.signals.borrow()[k].get(i)
    }

    fn set_control_value(&mut self, index: usize, value: f64) {
        let signals = self.signals.get_mut();
        for &(k, i) in &self.control_slots[index] {
            signals[k].set(i, value);
        }
    }
}

impl Vehicle for DaveMlVehicle {
    fn mass_properties(&self) -> MassProperties {
        self.mass
    }

    fn loads(&self, air: &AirState) -> Loads {
        let mut signals = self.signals.borrow_mut();
        let s = &mut signals[..];
        let v = air.airspeed_m_s;
        let (u, vb, w) = (air.velocity_b_m_s.x(), air.velocity_b_m_s.y(), air.velocity_b_m_s.z());
        let alpha = w.atan2(u);
        let beta = if v > 0.0 { (vb / v).clamp(-1.0, 1.0).asin() } else { 0.0 };
        let set = |s: &mut [Signals], ports: &[Bound], value: f64| {
            for b in ports {
                s[b.model].set_si(b.port, value);
            }
        };
        set(s, &self.airspeed, v);
        set(s, &self.alpha, alpha);
        set(s, &self.beta, beta);
        set(s, &self.rates[0], air.omega_b_rad_s.x());
        set(s, &self.rates[1], air.omega_b_rad_s.y());
        set(s, &self.rates[2], air.omega_b_rad_s.z());
        set(s, &self.mach, air.mach);
        set(s, &self.dynamic_pressure, air.dynamic_pressure_pa);
        set(s, &self.altitude, air.altitude_m);
        for (m, sig) in self.models.iter().zip(s.iter_mut()) {
            m.evaluate(sig);
        }
        let read = |b: Option<Bound>| b.map_or(0.0, |b| s[b.model].get_si(b.port));
        let qs = air.dynamic_pressure_pa * read(self.area);
        let force_b_n = match self.force {
            ForceCoefficients::Body([cx, cy, cz]) => {
                Vector::<Fb>::new(read(cx), read(cy), read(cz)) * qs
            }
            ForceCoefficients::Wind { drag, lift, side } => {
                let drag_direction =
                    if v > 0.0 { air.velocity_b_m_s * (-1.0 / v) } else { Vector::zero() };
                // (sin α, 0, −cos α) with α = atan2(w, u), without the trigonometry.
                let uw = (u * u + w * w).sqrt();
                let (sin_alpha, cos_alpha) = if uw > 0.0 { (w / uw, u / uw) } else { (0.0, 1.0) };
                let lift_direction = Vector::<Fb>::new(sin_alpha, 0.0, -cos_alpha);
                (drag_direction * read(drag)
                    + lift_direction * read(lift)
                    + Vector::new(0.0, read(side), 0.0))
                    * qs
            }
        };
        let (b, c) = (read(self.span), read(self.chord));
        let moment_mrc = Vector::<Fb>::new(
            qs * b * read(self.moment[0]),
            qs * c * read(self.moment[1]),
            qs * b * read(self.moment[2]),
        );
        let thrust =
            Vector::<Fb>::new(read(self.thrust[0]), read(self.thrust[1]), read(self.thrust[2]));
        let thrust_moment_mrc = Vector::<Fb>::new(
            read(self.thrust_moment[0]),
            read(self.thrust_moment[1]),
            read(self.thrust_moment[2]),
        );
        let arm = self.cg_from_mrc_m * -1.0;
        Loads {
            aerodynamic: Wrench { force_b_n, moment_b_n_m: moment_mrc + arm.cross(&force_b_n) },
            propulsive: Wrench {
                force_b_n: thrust,
                moment_b_n_m: thrust_moment_mrc + arm.cross(&thrust),
            },
            ..Loads::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atmosphere::us1976;

    /// A wing with a lift coefficient C_L = 0.1·δ (δ in deg, limited to ±10 by the file), a
    /// throttle-free propulsion model with thrust 100 lbf per % of `thrustLever` (0 to 100 %),
    /// and a unit mass, a rate input set by the simulator, and a constant.
    fn models() -> Vec<Model> {
        let aero = r#"<DAVEfunc>
          <variableDef name="referenceWingArea" varID="S" units="ft2" initialValue="10"/>
          <variableDef name="flapDeflection" varID="flap" units="deg" symbol="&#x3B4;f"
                       minValue="-10" maxValue="10"><isInput/></variableDef>
          <variableDef name="bodyAngularRate_Roll" varID="p" units="rad_s"><isInput/></variableDef>
          <variableDef name="totalCoefficientOfLift" varID="CL" units="nd"><isOutput/>
            <calculation><math><apply><times/><cn>0.1</cn><ci>flap</ci></apply></math></calculation>
          </variableDef>
        </DAVEfunc>"#;
        let prop = r#"<DAVEfunc>
          <variableDef name="thrustLever" varID="TL" units="pct"><isInput/></variableDef>
          <variableDef name="thrustBodyForce_X" varID="FX" units="lbf"><isOutput/>
            <calculation><math><apply><times/><cn>100</cn><ci>TL</ci></apply></math></calculation>
          </variableDef>
        </DAVEfunc>"#;
        let mass = r#"<DAVEfunc>
          <variableDef name="ballast" varID="B" units="slug"><isInput/></variableDef>
          <variableDef name="totalMass" varID="m" units="slug"><isOutput/>
            <calculation><math><apply><plus/><cn>1</cn><ci>B</ci></apply></math></calculation>
          </variableDef>
          <variableDef name="bodyMomentOfInertia_Roll" varID="I" units="slugft2" initialValue="1"/>
          <variableDef name="bodyMomentOfInertia_Pitch" varID="J" units="slugft2" initialValue="1"/>
          <variableDef name="bodyMomentOfInertia_Yaw" varID="K" units="slugft2" initialValue="1"/>
        </DAVEfunc>"#;
        [("aero.dml", aero), ("prop.dml", prop), ("mass.dml", mass)]
            .iter()
            .map(|(o, t)| Model::parse(t, o).unwrap())
            .collect()
    }

    fn constants(pairs: &[(&str, f64)]) -> BTreeMap<String, f64> {
        pairs.iter().map(|&(k, v)| (k.to_owned(), v)).collect()
    }

    fn air() -> AirState {
        let atmosphere = us1976(0.0).unwrap();
        let v = 50.0;
        AirState {
            time_s: 0.0,
            altitude_m: 0.0,
            atmosphere,
            velocity_b_m_s: Vector::new(v, 0.0, 0.0),
            airspeed_m_s: v,
            mach: v / atmosphere.speed_of_sound_m_s,
            dynamic_pressure_pa: 0.5 * atmosphere.density_kg_m3 * v * v,
            omega_b_rad_s: Vector::zero(),
        }
    }

    #[test]
    fn controls_are_the_unset_inputs_of_the_models_that_give_loads() {
        let vehicle =
            DaveMlVehicle::new(models(), &constants(&[("flap", 0.0), ("TL", 0.0), ("B", 0.0)]))
                .unwrap();
        let c = vehicle.control_inputs();
        // The roll rate is the simulator's; the ballast only feeds the mass properties.
        assert_eq!(c.len(), 2);
        assert_eq!(c[0].key, "flap_deflection_deg");
        assert_eq!(c[0].symbol, "δf");
        assert_eq!(c[0].unit, "deg");
        assert_eq!((c[0].minimum, c[0].maximum), (-10.0, 10.0));
        assert_eq!(c[1].key, "thrust_lever_pct");
        assert_eq!(c[1].symbol, "TL"); // no symbol attribute: the varID
        assert_eq!((c[1].minimum, c[1].maximum), (f64::NEG_INFINITY, f64::INFINITY));
        assert_eq!(vehicle.control_index("thrust_lever_pct"), Some(1));
        assert_eq!(vehicle.control_index("ballast_slug"), None);
    }

    #[test]
    fn setting_a_control_changes_the_loads_in_its_unit() {
        let mut vehicle =
            DaveMlVehicle::new(models(), &constants(&[("flap", 0.0), ("TL", 0.0), ("B", 0.0)]))
                .unwrap();
        let air = air();
        assert_eq!(vehicle.loads(&air).aerodynamic.force_b_n.z(), 0.0);
        vehicle.set_control_value(0, 5.0);
        vehicle.set_control_value(1, 2.0);
        assert_eq!((vehicle.control_value(0), vehicle.control_value(1)), (5.0, 2.0));
        let loads = vehicle.loads(&air);
        // Lift C_L = 0.5 on q̄ S, upward (−Z_b) at α = 0.
        let lift = 0.5 * air.dynamic_pressure_pa * 10.0 * 0.3048 * 0.3048;
        assert!((loads.aerodynamic.force_b_n.z() + lift).abs() < 1e-9 * lift);
        // 2 % of thrust lever: 200 lbf.
        assert!((loads.propulsive.force_b_n.x() - 200.0 * 4.448_221_615_260_5).abs() < 1e-9);
    }

    #[test]
    fn control_keys_are_accepted_as_constants_and_limits_can_be_set() {
        let vehicle = DaveMlVehicle::new(
            models(),
            &constants(&[("flap_deflection_deg", 3.0), ("thrust_lever_pct", 1.0), ("B", 1.0)]),
        )
        .unwrap();
        assert_eq!(vehicle.control_value(0), 3.0);
        assert_eq!(vehicle.control_value(1), 1.0);
        // 2 slug.
        assert!((vehicle.mass_properties().mass_kg() - 2.0 * 14.593_902_937_206).abs() < 1e-9);
        let vehicle = vehicle.with_control_limits("thrust_lever_pct", 0.0, 100.0).unwrap();
        assert_eq!(vehicle.control_inputs()[1].maximum, 100.0);
        let e = vehicle.clone().with_control_limits("thrust_lever_pct", 1.0, 0.0).unwrap_err();
        assert!(matches!(e, DaveMlVehicleError::BadControlLimits { .. }), "{e}");
        let e = vehicle.with_control_limits("rudder_deg", -1.0, 1.0).unwrap_err();
        assert!(e.to_string().contains("flap_deflection_deg, thrust_lever_pct"), "{e}");
    }
}
