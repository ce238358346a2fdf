//! # The transformation matrices of the notes §2-2
//!
//! Every function returns a typed [`Rotation<To, From>`] (passive: v_To = T₍To,From₎ v_From),
//! built from the elementary rotations [`t_x`], [`t_y`], [`t_z`]:
//!
//! | function | matrix | built as |
//! |---|---|---|
//! | [`t_ci`] | FI → FC | T_z(ω_E t) (Earth rotation, X_C on X_I at t = 0) |
//! | [`t_oc`] | FC → FO | T_y(−λ − π/2) T_z(τ) (geodetic latitude λ, longitude τ) |
//! | [`t_oi`] | FI → FO | T_oc(λ, τ) T_ci(t) |
//! | [`t_ec`], [`t_ei`] | FC → FE, FI → FE | the NED axes at the fixed origin (λ0, τ0) of FE |
//! | [`t_oe`] | FE → FO | T_oc(λ, τ) T_ecᵀ(λ0, τ0) (the identity over a flat Earth) |
//! | [`t_bo`] | FO → Fb | T_x(φ) T_y(θ) T_z(ψ) |
//! | [`t_ao`] | FO → Fa | T_x(μa) T_y(γa) T_z(χa) |
//! | [`t_ko`] | FO → Fk | T_y(γk) T_z(χk) |
//! | [`t_ab`] | Fb → Fa | T_z(β) T_y(−α) |
//! | [`t_kb`] | Fb → Fk | T_x(−μk) T_z(βk) T_y(−αk) |
//! | [`t_ak`] | Fk → Fa | T_x(μa) (no wind: X_a = X_k) |
//! | [`t_sb`] | Fb → Fs | T_y(−α0) |
//!
//! Angles in rad: ψ heading, θ pitch, φ roll; χ course (track) angle, γ flight-path angle
//! (positive climbing), μ bank angle of the velocity axes; α angle of attack, β sideslip
//! (positive with the airspeed from the right), α0 the steady-flight angle of attack; λ
//! geodetic latitude (positive north), τ longitude (positive east); ω_E the Earth's rotation
//! rate, rad/s, and t the time since FI and FC coincided, s.

use super::euler::Axis;
use super::{EulerAngles, FC, FE, FI, FO, Fa, Fb, Fk, Frame, Fs, Rotation};
use nalgebra::Matrix3;
use std::f64::consts::FRAC_PI_2;

/// The elementary (passive) rotation matrix of the axes by `angle_rad` about `axis`.
pub fn elementary(axis: Axis, angle_rad: f64) -> Matrix3<f64> {
    let (s, c) = angle_rad.sin_cos();
    match axis {
        Axis::X => Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c),
        Axis::Y => Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c),
        Axis::Z => Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0),
    }
}

/// T_x(φ): frame `To` is frame `From` turned by φ (rad) about their common X axis (the caller
/// asserts that relation).
///
/// ```
/// use phugoid::frames::{Fb, Fs, Vector, transforms::t_x};
/// let t = t_x::<Fs, Fb>(std::f64::consts::FRAC_PI_2);
/// // After a +90° turn about X, the old Y axis is the new −Z axis.
/// assert!(((t * Vector::<Fb>::new(0.0, 1.0, 0.0)).z() + 1.0).abs() < 1e-15);
/// ```
pub fn t_x<To: Frame, From: Frame>(angle_rad: f64) -> Rotation<To, From> {
    Rotation::from_matrix_unchecked(elementary(Axis::X, angle_rad))
}

/// T_y(θ): frame `To` is frame `From` turned by θ (rad) about their common Y axis.
pub fn t_y<To: Frame, From: Frame>(angle_rad: f64) -> Rotation<To, From> {
    Rotation::from_matrix_unchecked(elementary(Axis::Y, angle_rad))
}

/// T_z(ψ): frame `To` is frame `From` turned by ψ (rad) about their common Z axis.
pub fn t_z<To: Frame, From: Frame>(angle_rad: f64) -> Rotation<To, From> {
    Rotation::from_matrix_unchecked(elementary(Axis::Z, angle_rad))
}

/// T_CI: FI → FC, the Earth's rotation by ω_E t about Z (ω_E rad/s, t s).
///
/// ```
/// use phugoid::frames::{FI, Vector, transforms::t_ci};
/// // A quarter turn later, inertial X lies along −Y_C.
/// let v = t_ci(1.0, std::f64::consts::FRAC_PI_2) * Vector::<FI>::new(1.0, 0.0, 0.0);
/// assert!((v.y() + 1.0).abs() < 1e-15);
/// ```
pub fn t_ci(earth_rate_rad_s: f64, time_s: f64) -> Rotation<FC, FI> {
    t_z(earth_rate_rad_s * time_s)
}

/// T_OC: FC → FO, the local north-east-down axes at geodetic latitude λ and longitude τ (rad).
///
/// ```
/// use phugoid::frames::{FC, Vector, transforms::t_oc};
/// // At 0° N, 0° E, the ECEF X axis points up: −Z_O.
/// let v = t_oc(0.0, 0.0) * Vector::<FC>::new(1.0, 0.0, 0.0);
/// assert!((v.z() + 1.0).abs() < 1e-15);
/// ```
pub fn t_oc(latitude_rad: f64, longitude_rad: f64) -> Rotation<FO, FC> {
    t_y::<FO, FO>(-latitude_rad - FRAC_PI_2) * t_z::<FO, FC>(longitude_rad)
}

/// T_OC as [`t_oc`], from sin λ, cos λ, sin τ, cos τ (for a caller that has them without the
/// angles, such as the ECEF to geodetic conversion): the rows are north
/// (−sin λ cos τ, −sin λ sin τ, cos λ), east (−sin τ, cos τ, 0) and down
/// (−cos λ cos τ, −cos λ sin τ, −sin λ) in FC. The pairs must be unit (sin² + cos² = 1).
///
/// ```
/// use phugoid::frames::transforms::{t_oc, t_oc_from_sin_cos};
/// let (lat, lon) = (0.7_f64, -2.1_f64);
/// let m = t_oc_from_sin_cos(lat.sin(), lat.cos(), lon.sin(), lon.cos()).matrix();
/// assert!((m - t_oc(lat, lon).matrix()).abs().max() < 1e-15);
/// ```
pub fn t_oc_from_sin_cos(
    sin_latitude: f64,
    cos_latitude: f64,
    sin_longitude: f64,
    cos_longitude: f64,
) -> Rotation<FO, FC> {
    let (sl, cl, st, ct) = (sin_latitude, cos_latitude, sin_longitude, cos_longitude);
    Rotation::from_matrix_unchecked(Matrix3::new(
        -sl * ct,
        -sl * st,
        cl,
        -st,
        ct,
        0.0,
        -cl * ct,
        -cl * st,
        -sl,
    ))
}

/// T_OI: FI → FO at latitude λ, longitude τ (rad, Earth-fixed), ω_E t after FI and FC
/// coincided: T_OC(λ, τ) T_CI(t).
pub fn t_oi(
    latitude_rad: f64,
    longitude_rad: f64,
    earth_rate_rad_s: f64,
    time_s: f64,
) -> Rotation<FO, FI> {
    t_oc(latitude_rad, longitude_rad) * t_ci(earth_rate_rad_s, time_s)
}

/// T_EC: FC → FE for the frame FE with its origin at latitude λ0, longitude τ0 (rad): the NED
/// axes there, fixed to the Earth.
pub fn t_ec(origin_latitude_rad: f64, origin_longitude_rad: f64) -> Rotation<FE, FC> {
    Rotation::from_matrix_unchecked(t_oc(origin_latitude_rad, origin_longitude_rad).matrix())
}

/// T_EI: FI → FE: T_EC(λ0, τ0) T_CI(t).
pub fn t_ei(
    origin_latitude_rad: f64,
    origin_longitude_rad: f64,
    earth_rate_rad_s: f64,
    time_s: f64,
) -> Rotation<FE, FI> {
    t_ec(origin_latitude_rad, origin_longitude_rad) * t_ci(earth_rate_rad_s, time_s)
}

/// T_OE: FE → FO for a vehicle at (λ, τ) and FE's origin at (λ0, τ0), all rad:
/// T_OC(λ, τ) T_ECᵀ(λ0, τ0). Over a flat, non-rotating Earth (the notes' usual assumption)
/// this is the identity.
pub fn t_oe(
    latitude_rad: f64,
    longitude_rad: f64,
    origin_latitude_rad: f64,
    origin_longitude_rad: f64,
) -> Rotation<FO, FE> {
    t_oc(latitude_rad, longitude_rad) * t_ec(origin_latitude_rad, origin_longitude_rad).transpose()
}

/// T_bO: FO → Fb from the Euler angles ψ, θ, φ (3-2-1): T_x(φ) T_y(θ) T_z(ψ).
pub fn t_bo(attitude: EulerAngles) -> Rotation<Fb, FO> {
    Rotation::from_euler_unchecked(attitude)
}

/// T_aO: FO → Fa from the aerodynamic course χa, flight-path angle γa and bank angle μa
/// (rad, 3-2-1): T_x(μa) T_y(γa) T_z(χa).
pub fn t_ao(chi_a_rad: f64, gamma_a_rad: f64, mu_a_rad: f64) -> Rotation<Fa, FO> {
    Rotation::from_euler_unchecked(EulerAngles {
        phi_rad: mu_a_rad,
        theta_rad: gamma_a_rad,
        psi_rad: chi_a_rad,
    })
}

/// T_kO: FO → Fk from the kinematic course (track) angle χk and flight-path angle γk (rad):
/// T_y(γk) T_z(χk). Z_k stays in the vertical plane, so no bank angle appears.
pub fn t_ko(chi_k_rad: f64, gamma_k_rad: f64) -> Rotation<Fk, FO> {
    t_y::<Fk, Fk>(gamma_k_rad) * t_z::<Fk, FO>(chi_k_rad)
}

/// T_ab: Fb → Fa from the angle of attack α and sideslip angle β (rad): T_z(β) T_y(−α).
/// The airspeed vector in body axes, V(cos α cos β, sin β, sin α cos β), maps to (V, 0, 0).
///
/// ```
/// use phugoid::frames::{Fb, Vector, transforms::t_ab};
/// let (a, b) = (0.1_f64, 0.05_f64);
/// let v_b = Vector::<Fb>::new(a.cos() * b.cos(), b.sin(), a.sin() * b.cos()) * 100.0;
/// let v_a = t_ab(a, b) * v_b;
/// assert!((v_a.x() - 100.0).abs() < 1e-12 && v_a.y().abs() < 1e-12 && v_a.z().abs() < 1e-12);
/// ```
pub fn t_ab(alpha_rad: f64, beta_rad: f64) -> Rotation<Fa, Fb> {
    t_z::<Fa, Fa>(beta_rad) * t_y::<Fa, Fb>(-alpha_rad)
}

/// T_kb: Fb → Fk from the kinematic angle of attack αk and sideslip βk (the angles of V_k in
/// body axes) and the kinematic bank angle μk (rad): T_x(−μk) T_z(βk) T_y(−αk).
pub fn t_kb(alpha_k_rad: f64, beta_k_rad: f64, mu_k_rad: f64) -> Rotation<Fk, Fb> {
    t_x::<Fk, Fa>(-mu_k_rad) * t_ab(alpha_k_rad, beta_k_rad)
}

/// T_ak: Fk → Fa with no wind (X_a = X_k): the roll T_x(μa) of the aerodynamic bank angle,
/// so that T_aO = T_ak T_kO.
pub fn t_ak(mu_a_rad: f64) -> Rotation<Fa, Fk> {
    t_x(mu_a_rad)
}

/// T_sb: Fb → Fs, the stability axes of a steady flight condition with angle of attack α0
/// (rad): T_y(−α0).
pub fn t_sb(alpha0_rad: f64) -> Rotation<Fs, Fb> {
    t_y(-alpha0_rad)
}
