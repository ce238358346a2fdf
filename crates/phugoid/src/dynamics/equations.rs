//! # The equations of motion (notes §3-1 to §3-6), in body axes
//!
//! With E the Earth frame of the model (FC or FE), Ω = Ω_EI the Earth's rotation, r the
//! position in E, V the velocity relative to the Earth in body axes, ω = Ω_bI the inertial body
//! rates, F and M the aerodynamic plus propulsive force and moment (body axes, about the centre
//! of gravity), G the gravitational acceleration, m the mass, I the inertia tensor and h the
//! angular momentum of the rotating masses (body axes):
//!
//! - force equation (Newton in FI, written in the rotating body axes):
//!   $$ \dot{\mathbf V} = \frac{\mathbf F}{m} + \mathbf G - (\boldsymbol\omega + \boldsymbol\Omega)\times\mathbf V - \boldsymbol\Omega\times(\boldsymbol\Omega\times\mathbf r) $$
//!   (the Coriolis term 2Ω×V split as Ω×V from the Earth and (ω − Ω)×V + Ω×V from turning
//!   the axes at Ω_bE = ω − Ω), all in body axes;
//! - moment equation (Euler, with rotating masses):
//!   $$ \mathbf I\dot{\boldsymbol\omega} = \mathbf M - \boldsymbol\omega\times(\mathbf I\boldsymbol\omega + \mathbf h); $$
//! - kinematics: $\dot{\mathbf r} = \mathbf T_{Eb}\mathbf V$ and $\dot q = \tfrac12 q\otimes(0, \boldsymbol\Omega_{bE})$
//!   with $\boldsymbol\Omega_{bE} = \boldsymbol\omega - \mathbf T_{bE}\boldsymbol\Omega$.
//!
//! The derivation and its signs are in the repository's `docs/equations-of-motion.md`.

use super::DynamicsError;
use super::planet::{Location, Planet};
use super::state::{STATE_DIMENSION, State};
use super::vehicle::{AirState, Loads, Vehicle};
use crate::airdata::Wind;
use crate::atmosphere::us1976;
use crate::frames::{FO, Fb, Frame, QuaternionRate, Rotation, Vector};

/// The time derivative of a [`State`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateRate<E: Frame> {
    /// dr/dt|_E = T_Eb V, m/s, in E.
    pub position_rate_m_s: Vector<E>,
    /// dV/dt seen from the body axes, m/s², in Fb.
    pub velocity_rate_b_m_s2: Vector<Fb>,
    /// dq/dt of the attitude of Fb relative to E, 1/s.
    pub attitude_rate: QuaternionRate<Fb, E>,
    /// dΩ_bI/dt seen from the body axes, rad/s², in Fb.
    pub omega_rate_b_rad_s2: Vector<Fb>,
}

impl<E: Frame> StateRate<E> {
    /// The 13 rates in the order of [`State::to_array`].
    pub fn to_array(&self) -> [f64; STATE_DIMENSION] {
        let r = self.position_rate_m_s.components();
        let v = self.velocity_rate_b_m_s2.components();
        let q = self.attitude_rate.components_per_s();
        let w = self.omega_rate_b_rad_s2.components();
        [r.x, r.y, r.z, v.x, v.y, v.z, q[0], q[1], q[2], q[3], w.x, w.y, w.z]
    }
}

/// Everything the equations computed on the way to the rates, for the outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation<E: Frame> {
    /// Where the vehicle is, and the local NED axes.
    pub location: Location<E>,
    /// T_bO, the attitude of the body relative to the local NED axes.
    pub t_bo: Rotation<Fb, FO>,
    /// The air as the vehicle meets it.
    pub air: AirState,
    /// The vehicle's forces, moments and rotor momentum.
    pub loads: Loads,
    /// The gravitational acceleration G (without centrifugal relief) in the Earth frame, m/s².
    pub gravitation_m_s2: Vector<E>,
}

/// A state rate with what was computed on the way to it.
pub type Evaluated<E> = (StateRate<E>, Evaluation<E>);

/// The state rate at time t, with what was computed on the way.
///
/// # Errors
/// [`DynamicsError::Earth`] for a position without geodetic coordinates or gravitation,
/// [`DynamicsError::Atmosphere`] outside the atmosphere's altitude range.
pub fn evaluate<P: Planet, V: Vehicle + ?Sized, W: Wind + ?Sized>(
    planet: &P,
    vehicle: &V,
    wind: &W,
    time_s: f64,
    state: &State<P::Frame>,
) -> Result<Evaluated<P::Frame>, DynamicsError> {
    let r = state.position_m;
    let v_b = state.velocity_b_m_s;
    let omega_bi = state.omega_bi_b_rad_s;
    let location = planet.locate(r)?;
    let t_be = state.attitude.to_rotation();
    let t_bo = t_be * location.t_oe.transpose();

    // The air: airspeed from the wind at this height, the atmosphere, air data.
    let altitude_m = location.altitude_m;
    let atmosphere =
        us1976(altitude_m).map_err(|source| DynamicsError::Atmosphere { time_s, source })?;
    let wind_b = t_bo * wind.velocity_o_m_s(altitude_m);
    let air_velocity_b = v_b - wind_b;
    let airspeed = air_velocity_b.norm();
    let earth_rate_e = planet.rotation_rad_s();
    let earth_rate_b = t_be * earth_rate_e;
    let omega_be = omega_bi - earth_rate_b;
    let air = AirState {
        time_s,
        altitude_m,
        atmosphere,
        velocity_b_m_s: air_velocity_b,
        airspeed_m_s: airspeed,
        mach: airspeed / atmosphere.speed_of_sound_m_s,
        dynamic_pressure_pa: 0.5 * atmosphere.density_kg_m3 * airspeed * airspeed,
        omega_b_rad_s: omega_be,
    };
    let mut loads = vehicle.loads(&air);
    let mass = vehicle.mass_properties();

    // Force equation in body axes.
    let force_b = loads.aerodynamic.force_b_n + loads.propulsive.force_b_n;
    let gravitation = planet.gravitation_m_s2(r)?;
    let centripetal_e = earth_rate_e.cross(&earth_rate_e.cross(&r.from_origin()));
    let mut velocity_rate_b = force_b / mass.mass_kg() + t_be * (gravitation - centripetal_e)
        - (omega_bi + earth_rate_b).cross(&v_b);
    if !loads.apparent_mass.is_zero() {
        // (1 − A_F/m) V̇ = the rest; then the acceleration-proportional loads join the
        // aerodynamic ones.
        let a = loads.apparent_mass;
        let system = nalgebra::Matrix3::identity() - a.force_per_acceleration_kg / mass.mass_kg();
        // nalgebra's closed-form 3×3 inverse: a quarter of the derivative model's evaluation
        // went to an LU factorisation here.
        let solved = system.try_inverse().map(|inverse| inverse * velocity_rate_b.components());
        let solved = solved.ok_or(DynamicsError::BadSetting {
            what: "apparent mass",
            value: mass.mass_kg(),
            hint: "1 - A_F/m must be invertible",
        })?;
        velocity_rate_b = Vector::from_components(solved);
        loads.aerodynamic.force_b_n +=
            Vector::from_components(a.force_per_acceleration_kg * solved);
        loads.aerodynamic.moment_b_n_m +=
            Vector::from_components(a.moment_per_acceleration_kg_m * solved);
    }

    // Moment equation (Euler) with the rotating masses.
    let moment_b = loads.aerodynamic.moment_b_n_m + loads.propulsive.moment_b_n_m;
    let inertia = mass.inertia_kg_m2();
    let angular_momentum =
        inertia * omega_bi.components() + loads.rotor_angular_momentum_b_kg_m2_s.components();
    let omega_rate_b = Vector::<Fb>::from_components(
        mass.inverse_inertia_per_kg_m2()
            * (moment_b.components() - omega_bi.components().cross(&angular_momentum)),
    );

    let rate = StateRate {
        position_rate_m_s: t_be.transpose() * v_b,
        velocity_rate_b_m_s2: velocity_rate_b,
        attitude_rate: state.attitude.derivative(omega_be),
        omega_rate_b_rad_s2: omega_rate_b,
    };
    let evaluation = Evaluation { location, t_bo, air, loads, gravitation_m_s2: gravitation };
    Ok((rate, evaluation))
}
