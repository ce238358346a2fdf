//! # Outputs: the NESC check-case quantities at each output instant
//!
//! One [`Sample`] per output instant, SI units, every vector with its frame. The names follow
//! the physics; the NESC CSV column each maps to is given in its doc (the CSVs use ft, slug,
//! lbf, deg, °R).

use super::equations::Evaluation;
use super::planet::Planet;
use super::state::State;
use crate::atmosphere::AtmosphereState;
use crate::frames::{EulerAngles, FC, FI, FO, Fb, Position, Vector};
use crate::history::{Channel, TimeHistory};

/// The simulated quantities at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time t, s (`time`).
    pub time_s: f64,
    /// Position in FI (`eiPosition_*`), m; `None` over the flat Earth.
    pub position_i_m: Option<Position<FI>>,
    /// Inertial velocity dr/dt|_I in FI (`eiVelocity_*`), m/s; `None` over the flat Earth.
    pub velocity_i_m_s: Option<Vector<FI>>,
    /// Position in FC (`gePosition_*`), m; `None` over the flat Earth.
    pub position_c_m: Option<Position<FC>>,
    /// Velocity relative to the Earth in local NED axes FO (`feVelocity_*`), m/s.
    pub velocity_o_m_s: Vector<FO>,
    /// Height above the surface (ellipsoid, sphere or plane) (`altitudeMsl_ft`), m.
    pub altitude_m: f64,
    /// Geodetic latitude λ (`latitude_deg`), rad.
    pub latitude_rad: f64,
    /// Longitude τ (`longitude_deg`), rad.
    pub longitude_rad: f64,
    /// Magnitude of the gravitational acceleration, without centrifugal relief
    /// (`localGravity_ft_s2`), m/s².
    pub gravitation_m_s2: f64,
    /// Euler angles ψ, θ, φ of the body relative to the local NED axes FO
    /// (`eulerAngle_deg_Yaw/Pitch/Roll`).
    pub attitude: EulerAngles,
    /// Body rates relative to inertial space Ω_bI in body axes (p, q, r)
    /// (`bodyAngularRateWrtEi_deg_s_Roll/Pitch/Yaw`), rad/s.
    pub omega_bi_b_rad_s: Vector<Fb>,
    /// The atmosphere at the vehicle (`speedOfSound_ft_s`, `airDensity_slug_ft3`,
    /// `ambientPressure_lbf_ft2`, `ambientTemperature_dgR`).
    pub atmosphere: AtmosphereState,
    /// True airspeed V (`trueAirspeed_nmi_h`), m/s.
    pub airspeed_m_s: f64,
    /// Mach number (`mach`).
    pub mach: f64,
    /// Dynamic pressure q̄ (`dynamicPressure_lbf_ft2`), Pa.
    pub dynamic_pressure_pa: f64,
    /// Aerodynamic force in body axes (`aero_bodyForce_lbf_X/Y/Z`), N.
    pub aerodynamic_force_b_n: Vector<Fb>,
    /// Aerodynamic moment about the centre of gravity in body axes
    /// (`aero_bodyMoment_ftlbf_L/M/N`), N·m.
    pub aerodynamic_moment_b_n_m: Vector<Fb>,
    /// Rate of climb −V_D (`altitudeRateWrtMsl_ft_min`), m/s.
    pub climb_rate_m_s: f64,
}

impl Sample {
    /// The sample of `state` at `time_s` from the equations' evaluation there
    /// ([`crate::dynamics::equations::evaluate`]).
    pub fn new<P: Planet>(
        planet: &P,
        time_s: f64,
        state: &State<P::Frame>,
        evaluation: &Evaluation<P::Frame>,
    ) -> Self {
        let t_eb = state.attitude.to_rotation().transpose();
        let velocity_e = t_eb * state.velocity_b_m_s;
        let velocity_o_m_s = evaluation.t_bo.transpose() * state.velocity_b_m_s;
        let inertial = planet.inertial(state.position_m, velocity_e, time_s);
        let geodetic = evaluation.location.geodetic();
        Sample {
            time_s,
            position_i_m: inertial.map(|(r, _)| r),
            velocity_i_m_s: inertial.map(|(_, v)| v),
            position_c_m: planet.ecef(state.position_m),
            velocity_o_m_s,
            altitude_m: geodetic.altitude_m,
            latitude_rad: geodetic.latitude_rad,
            longitude_rad: geodetic.longitude_rad,
            gravitation_m_s2: evaluation.gravitation_m_s2.norm(),
            attitude: evaluation.t_bo.to_euler(),
            omega_bi_b_rad_s: state.omega_bi_b_rad_s,
            atmosphere: evaluation.air.atmosphere,
            airspeed_m_s: evaluation.air.airspeed_m_s,
            mach: evaluation.air.mach,
            dynamic_pressure_pa: evaluation.air.dynamic_pressure_pa,
            aerodynamic_force_b_n: evaluation.loads.aerodynamic.force_b_n,
            aerodynamic_moment_b_n_m: evaluation.loads.aerodynamic.moment_b_n_m,
            climb_rate_m_s: -velocity_o_m_s.z(),
        }
    }
}

/// Which set of columns [`history`] makes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Columns {
    /// SI units, names `<quantity>_<unit>` (`altitude_m`, `velocity_north_m_s`, `roll_rad` …).
    Si,
    /// The NESC check-case CSVs' names and English units (`altitudeMsl_ft`,
    /// `feVelocity_ft_s_X`, `eulerAngle_deg_Roll` …), to diff against the NASA files; the
    /// Earth-centred columns only over a centred Earth.
    Nesc,
}

const FT_M: f64 = 0.3048;
const LBF_N: f64 = 4.448_221_615_260_5;
const SLUG_KG: f64 = LBF_N / FT_M;

/// One output column: its channel, and its value from a sample (`None` where the Earth model
/// has no such quantity).
type Column = (Channel, fn(&Sample) -> Option<f64>);

const fn ch(
    name: &'static str,
    symbol: &'static str,
    unit: &'static str,
    d: &'static str,
) -> Channel {
    Channel::new(name, symbol, unit, d)
}

fn si_columns() -> Vec<Column> {
    vec![
        (ch("position_i_x_m", "x_I", "m", "position in FI, X"), |s| s.position_i_m.map(|p| p.x())),
        (ch("position_i_y_m", "y_I", "m", "position in FI, Y"), |s| s.position_i_m.map(|p| p.y())),
        (ch("position_i_z_m", "z_I", "m", "position in FI, Z"), |s| s.position_i_m.map(|p| p.z())),
        (ch("velocity_north_m_s", "V_N", "m/s", "Earth-relative velocity, north"), |s| {
            Some(s.velocity_o_m_s.x())
        }),
        (ch("velocity_east_m_s", "V_E", "m/s", "Earth-relative velocity, east"), |s| {
            Some(s.velocity_o_m_s.y())
        }),
        (ch("velocity_down_m_s", "V_D", "m/s", "Earth-relative velocity, down"), |s| {
            Some(s.velocity_o_m_s.z())
        }),
        (ch("altitude_m", "h", "m", "height above the surface"), |s| Some(s.altitude_m)),
        (Channel::angle("latitude_rad", "latitude_deg", "λ", "rad", "geodetic latitude"), |s| {
            Some(s.latitude_rad)
        }),
        (Channel::angle("longitude_rad", "longitude_deg", "τ", "rad", "longitude"), |s| {
            Some(s.longitude_rad)
        }),
        (ch("gravitation_m_s2", "g", "m/s^2", "gravitational acceleration"), |s| {
            Some(s.gravitation_m_s2)
        }),
        (Channel::angle("yaw_rad", "yaw_deg", "ψ", "rad", "yaw angle"), |s| {
            Some(s.attitude.psi_rad)
        }),
        (Channel::angle("pitch_rad", "pitch_deg", "θ", "rad", "pitch angle"), |s| {
            Some(s.attitude.theta_rad)
        }),
        (Channel::angle("roll_rad", "roll_deg", "φ", "rad", "roll angle"), |s| {
            Some(s.attitude.phi_rad)
        }),
        (Channel::angle("p_rad_s", "p_deg_s", "p", "rad/s", "roll rate relative to FI"), |s| {
            Some(s.omega_bi_b_rad_s.x())
        }),
        (Channel::angle("q_rad_s", "q_deg_s", "q", "rad/s", "pitch rate relative to FI"), |s| {
            Some(s.omega_bi_b_rad_s.y())
        }),
        (Channel::angle("r_rad_s", "r_deg_s", "r", "rad/s", "yaw rate relative to FI"), |s| {
            Some(s.omega_bi_b_rad_s.z())
        }),
        (ch("speed_of_sound_m_s", "a", "m/s", "speed of sound"), |s| {
            Some(s.atmosphere.speed_of_sound_m_s)
        }),
        (ch("density_kg_m3", "ρ", "kg/m^3", "air density"), |s| Some(s.atmosphere.density_kg_m3)),
        (ch("pressure_pa", "p", "Pa", "ambient pressure"), |s| Some(s.atmosphere.pressure_pa)),
        (ch("temperature_k", "T", "K", "ambient temperature"), |s| {
            Some(s.atmosphere.temperature_k)
        }),
        (ch("airspeed_m_s", "V", "m/s", "true airspeed"), |s| Some(s.airspeed_m_s)),
        (ch("mach", "M", "-", "Mach number"), |s| Some(s.mach)),
        (ch("dynamic_pressure_pa", "q̄", "Pa", "dynamic pressure"), |s| {
            Some(s.dynamic_pressure_pa)
        }),
        (ch("aero_force_x_n", "X", "N", "aerodynamic force, X_b"), |s| {
            Some(s.aerodynamic_force_b_n.x())
        }),
        (ch("aero_force_y_n", "Y", "N", "aerodynamic force, Y_b"), |s| {
            Some(s.aerodynamic_force_b_n.y())
        }),
        (ch("aero_force_z_n", "Z", "N", "aerodynamic force, Z_b"), |s| {
            Some(s.aerodynamic_force_b_n.z())
        }),
        (ch("aero_moment_l_n_m", "L", "N m", "aerodynamic rolling moment"), |s| {
            Some(s.aerodynamic_moment_b_n_m.x())
        }),
        (ch("aero_moment_m_n_m", "M", "N m", "aerodynamic pitching moment"), |s| {
            Some(s.aerodynamic_moment_b_n_m.y())
        }),
        (ch("aero_moment_n_n_m", "N", "N m", "aerodynamic yawing moment"), |s| {
            Some(s.aerodynamic_moment_b_n_m.z())
        }),
    ]
}

fn nesc_columns() -> Vec<Column> {
    vec![
        (ch("eiPosition_ft_X", "x_I", "ft", "position in FI, X"), |s| {
            s.position_i_m.map(|p| p.x() / FT_M)
        }),
        (ch("eiPosition_ft_Y", "y_I", "ft", "position in FI, Y"), |s| {
            s.position_i_m.map(|p| p.y() / FT_M)
        }),
        (ch("eiPosition_ft_Z", "z_I", "ft", "position in FI, Z"), |s| {
            s.position_i_m.map(|p| p.z() / FT_M)
        }),
        (ch("eiVelocity_ft_s_X", "V_I,x", "ft/s", "inertial velocity in FI, X"), |s| {
            s.velocity_i_m_s.map(|v| v.x() / FT_M)
        }),
        (ch("eiVelocity_ft_s_Y", "V_I,y", "ft/s", "inertial velocity in FI, Y"), |s| {
            s.velocity_i_m_s.map(|v| v.y() / FT_M)
        }),
        (ch("eiVelocity_ft_s_Z", "V_I,z", "ft/s", "inertial velocity in FI, Z"), |s| {
            s.velocity_i_m_s.map(|v| v.z() / FT_M)
        }),
        (ch("feVelocity_ft_s_X", "V_N", "ft/s", "Earth-relative velocity, north"), |s| {
            Some(s.velocity_o_m_s.x() / FT_M)
        }),
        (ch("feVelocity_ft_s_Y", "V_E", "ft/s", "Earth-relative velocity, east"), |s| {
            Some(s.velocity_o_m_s.y() / FT_M)
        }),
        (ch("feVelocity_ft_s_Z", "V_D", "ft/s", "Earth-relative velocity, down"), |s| {
            Some(s.velocity_o_m_s.z() / FT_M)
        }),
        (ch("altitudeMsl_ft", "h", "ft", "height above the surface"), |s| {
            Some(s.altitude_m / FT_M)
        }),
        (ch("latitude_deg", "λ", "deg", "geodetic latitude"), |s| {
            Some(s.latitude_rad.to_degrees())
        }),
        (ch("longitude_deg", "τ", "deg", "longitude"), |s| Some(s.longitude_rad.to_degrees())),
        (ch("localGravity_ft_s2", "g", "ft/s^2", "gravitational acceleration"), |s| {
            Some(s.gravitation_m_s2 / FT_M)
        }),
        (ch("eulerAngle_deg_Yaw", "ψ", "deg", "yaw angle"), |s| {
            Some(s.attitude.psi_rad.to_degrees())
        }),
        (ch("eulerAngle_deg_Pitch", "θ", "deg", "pitch angle"), |s| {
            Some(s.attitude.theta_rad.to_degrees())
        }),
        (ch("eulerAngle_deg_Roll", "φ", "deg", "roll angle"), |s| {
            Some(s.attitude.phi_rad.to_degrees())
        }),
        (ch("bodyAngularRateWrtEi_deg_s_Roll", "p", "deg/s", "roll rate relative to FI"), |s| {
            Some(s.omega_bi_b_rad_s.x().to_degrees())
        }),
        (ch("bodyAngularRateWrtEi_deg_s_Pitch", "q", "deg/s", "pitch rate relative to FI"), |s| {
            Some(s.omega_bi_b_rad_s.y().to_degrees())
        }),
        (ch("bodyAngularRateWrtEi_deg_s_Yaw", "r", "deg/s", "yaw rate relative to FI"), |s| {
            Some(s.omega_bi_b_rad_s.z().to_degrees())
        }),
        (ch("speedOfSound_ft_s", "a", "ft/s", "speed of sound"), |s| {
            Some(s.atmosphere.speed_of_sound_m_s / FT_M)
        }),
        (ch("airDensity_slug_ft3", "ρ", "slug/ft^3", "air density"), |s| {
            Some(s.atmosphere.density_kg_m3 / SLUG_KG * FT_M.powi(3))
        }),
        (ch("ambientPressure_lbf_ft2", "p", "lbf/ft^2", "ambient pressure"), |s| {
            Some(s.atmosphere.pressure_pa / LBF_N * FT_M * FT_M)
        }),
        (ch("ambientTemperature_dgR", "T", "°R", "ambient temperature"), |s| {
            Some(s.atmosphere.temperature_k * 1.8)
        }),
        (ch("aero_bodyForce_lbf_X", "X", "lbf", "aerodynamic force, X_b"), |s| {
            Some(s.aerodynamic_force_b_n.x() / LBF_N)
        }),
        (ch("aero_bodyForce_lbf_Y", "Y", "lbf", "aerodynamic force, Y_b"), |s| {
            Some(s.aerodynamic_force_b_n.y() / LBF_N)
        }),
        (ch("aero_bodyForce_lbf_Z", "Z", "lbf", "aerodynamic force, Z_b"), |s| {
            Some(s.aerodynamic_force_b_n.z() / LBF_N)
        }),
        (ch("aero_bodyMoment_ftlbf_L", "L", "ft lbf", "aerodynamic rolling moment"), |s| {
            Some(s.aerodynamic_moment_b_n_m.x() / (LBF_N * FT_M))
        }),
        (ch("aero_bodyMoment_ftlbf_M", "M", "ft lbf", "aerodynamic pitching moment"), |s| {
            Some(s.aerodynamic_moment_b_n_m.y() / (LBF_N * FT_M))
        }),
        (ch("aero_bodyMoment_ftlbf_N", "N", "ft lbf", "aerodynamic yawing moment"), |s| {
            Some(s.aerodynamic_moment_b_n_m.z() / (LBF_N * FT_M))
        }),
        (ch("mach", "M", "-", "Mach number"), |s| Some(s.mach)),
        (ch("dynamicPressure_lbf_ft2", "q̄", "lbf/ft^2", "dynamic pressure"), |s| {
            Some(s.dynamic_pressure_pa / LBF_N * FT_M * FT_M)
        }),
    ]
}

/// The samples as a [`TimeHistory`] of `columns`; a column the Earth model lacks (the
/// Earth-centred position and velocity over the flat Earth) is left out.
pub fn history(samples: &[Sample], columns: Columns) -> TimeHistory {
    let all = match columns {
        Columns::Si => si_columns(),
        Columns::Nesc => nesc_columns(),
    };
    let time = samples.iter().map(|s| s.time_s).collect();
    let data = all
        .into_iter()
        .filter(|(_, f)| samples.first().is_none_or(|s| f(s).is_some()))
        .map(|(c, f)| (c, samples.iter().map(|s| f(s).unwrap_or(f64::NAN)).collect()))
        .collect();
    TimeHistory::from_columns(time, data).expect("one value per sample, names unique")
}
