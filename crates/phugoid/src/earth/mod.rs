//! # The Earth (notes ch. 3): WGS-84 ellipsoid, geodetic coordinates, rotation and gravitation
//!
//! Positions are Earth-centred, Earth-fixed points [`Position<FC>`] (m from the Earth's
//! centre; a point, not a vector, see [`crate::frames::Position`]): X_C through latitude
//! 0°, longitude 0°, Z_C along the spin axis to the north. Geodetic coordinates
//! ([`Geodetic`]) are the latitude λ of the ellipsoid normal (rad, positive north), the
//! longitude τ (rad, positive east) and the height h above the ellipsoid along the normal (m).
//! The local north-east-down axes FO at a point are [`Geodetic::t_oc`].
//!
//! With the semi-major axis a, flattening f and e² = f(2 − f), the prime-vertical radius is
//! $N = a/\sqrt{1 - e^2\sin^2\lambda}$ and
//!
//! $$ \mathbf r_C = \begin{bmatrix}(N + h)\cos\lambda\cos\tau\\ (N + h)\cos\lambda\sin\tau\\ (N(1-e^2) + h)\sin\lambda\end{bmatrix}. $$
//!
//! The inverse ([`Ellipsoid::ecef_to_geodetic`]) starts from Bowring's (1976) closed form and
//! refines the latitude by two fixed-point steps; the round trip is within 1e-6 m for heights
//! from −10 km to geostationary altitude (35 786 km), poles included (tested).
//!
//! Gravitation ([`Gravitation`]) is uniform, central (GM/r²) or central plus the J2 zonal
//! term; gravity ([`EarthModel::gravity_c_m_s2`]) adds the centrifugal acceleration −Ω×(Ω×r) of the
//! rotating Earth. Units: SI (m, s, rad).
//!
//! Constant sets: [`WGS84`] (NIMA TR8350.2 defining constants) and [`NESC`], the constants of
//! the NASA NESC 6-DOF check-cases (NASA/TM-2015-218675), whose Earth rate and J2 differ in the
//! last digits (listed in the repository's `validation/nesc/REFERENCE_VALUES.md`).

use crate::frames::{FC, FO, Position, Rotation, Vector, transforms};
use thiserror::Error;

/// Metres per international foot (exact), for the NESC constants given in feet.
pub const M_PER_FT: f64 = 0.3048;

/// An ellipsoid of revolution: semi-major axis a (m) and flattening f.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipsoid {
    /// Equatorial radius (semi-major axis) a, m.
    pub semi_major_axis_m: f64,
    /// Flattening f = (a − b)/a.
    pub flattening: f64,
}

/// The WGS-84 ellipsoid: a = 6 378 137 m, 1/f = 298.257223563.
pub const WGS84_ELLIPSOID: Ellipsoid =
    Ellipsoid { semi_major_axis_m: 6_378_137.0, flattening: 1.0 / 298.257_223_563 };

/// The Earth: ellipsoid, gravitational parameter, J2 and rotation rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthModel {
    /// The reference ellipsoid.
    pub ellipsoid: Ellipsoid,
    /// Gravitational parameter GM, m³/s² (including the atmosphere).
    pub gm_m3_s2: f64,
    /// Second zonal harmonic J2 (unnormalised, positive for an oblate Earth).
    pub j2: f64,
    /// Rotation rate ω_E of FC relative to FI about Z, rad/s.
    #[doc(alias = "ω")]
    pub rotation_rate_rad_s: f64,
}

/// WGS-84: GM = 3.986004418e14 m³/s², J2 = 1.0826298e-3 (−√5 C̄20), ω_E = 7.292115e-5 rad/s.
pub const WGS84: EarthModel = EarthModel {
    ellipsoid: WGS84_ELLIPSOID,
    gm_m3_s2: 3.986_004_418e14,
    j2: 1.082_629_8e-3,
    rotation_rate_rad_s: 7.292_115e-5,
};

/// The NESC check-case constants (NASA/TM-2015-218675): WGS-84 ellipsoid, J2 = 1.08262982e-3,
/// ω_E = 7.29211302386770e-5 rad/s (0.004178073 deg/s), GM = 3.986004418e14 m³/s².
///
/// The NESC documents quote GM = 1.407644311e16 ft³/s², which is 3.986004418e14 m³/s²
/// converted with 3.28084 ft/m and differs from it by 9.6e-8 relative with the exact foot. The
/// simulations' own `localGravity` (32.19881021 ft/s² on the equator at h = 0) matches
/// 3.986004418e14 m³/s² to all ten printed digits and the ft³/s² figure only to seven, so the
/// SI value is the one used here.
///
/// **Warning**: the NESC CSVs of SIMs 04 and 06 (Atmos_01) turn their inertial frame into FC
/// at the WGS-84 rate 7.292115e-5 rad/s; 7.29211302e-5 rad/s is the rate the case
/// descriptions use for the initial Earth-relative body rates. Pick the rate that matches the
/// data being compared.
pub const NESC: EarthModel = EarthModel {
    ellipsoid: WGS84_ELLIPSOID,
    gm_m3_s2: 3.986_004_418e14,
    j2: 1.082_629_82e-3,
    rotation_rate_rad_s: 7.292_113_023_867_70e-5,
};

/// The radius of the NESC round-Earth cases 4 and 5: 20 902 255.199 ft, m.
pub const NESC_ROUND_EARTH_RADIUS_M: f64 = 20_902_255.199 * M_PER_FT;

/// Error of the Earth functions.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[non_exhaustive]
pub enum EarthError {
    /// A coordinate is not finite.
    #[error("{what} must be finite, got {value}")]
    NotFinite {
        /// Which coordinate.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// The latitude is outside [−90°, 90°].
    #[error(
        "latitude {} rad is outside -pi/2 to pi/2 (-90 to 90 deg)",
        crate::number::Compact(*latitude_rad)
    )]
    LatitudeOutOfRange {
        /// The latitude asked for, rad.
        latitude_rad: f64,
    },
    /// The point is too close to the Earth's centre for geodetic coordinates (or gravitation).
    #[error(
        "position {} m from the Earth's centre is too close to it (at least 1000 m needed)",
        crate::number::Compact(*distance_m)
    )]
    NearCentre {
        /// Distance from the centre, m.
        distance_m: f64,
    },
}

/// Smallest distance from the Earth's centre accepted for geodetic conversion and gravitation,
/// m: nearer the centre the normal to the ellipsoid is ill-defined.
pub const MIN_RADIUS_M: f64 = 1000.0;

/// A point in geodetic coordinates on an ellipsoid.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Geodetic {
    /// Geodetic latitude λ, rad, positive north, in [−π/2, π/2].
    #[doc(alias = "λ")]
    pub latitude_rad: f64,
    /// Longitude τ, rad, positive east.
    #[doc(alias = "τ")]
    pub longitude_rad: f64,
    /// Height h above the ellipsoid, along its normal, m.
    pub altitude_m: f64,
}

impl Geodetic {
    /// T_OC: FC → FO, the north-east-down axes at this point (see
    /// [`transforms::t_oc`]).
    pub fn t_oc(&self) -> Rotation<FO, FC> {
        transforms::t_oc(self.latitude_rad, self.longitude_rad)
    }

    /// The point at height `altitude_m` (m) whose local NED axes are T_OC: the inverse of
    /// [`Self::t_oc`], λ = atan2(−T_OC[D, Z], T_OC[N, Z]) and τ = atan2(−T_OC[E, X],
    /// T_OC[E, Y]) (rad; τ in [−π, π], 0 where east is undefined, on the axis).
    ///
    /// ```
    /// use phugoid::earth::Geodetic;
    /// let g = Geodetic { latitude_rad: -0.4, longitude_rad: 2.9, altitude_m: 100.0 };
    /// let back = Geodetic::from_local_axes(g.t_oc(), g.altitude_m);
    /// assert!((back.latitude_rad - g.latitude_rad).abs() < 1e-15);
    /// assert!((back.longitude_rad - g.longitude_rad).abs() < 1e-15);
    /// ```
    pub fn from_local_axes(t_oc: Rotation<FO, FC>, altitude_m: f64) -> Self {
        let m = t_oc.matrix();
        Geodetic {
            latitude_rad: (-m[(2, 2)]).atan2(m[(0, 2)]),
            longitude_rad: (-m[(1, 0)]).atan2(m[(1, 1)]),
            altitude_m,
        }
    }

    fn check(&self) -> Result<(), EarthError> {
        for (what, value) in [
            ("latitude", self.latitude_rad),
            ("longitude", self.longitude_rad),
            ("altitude", self.altitude_m),
        ] {
            if !value.is_finite() {
                return Err(EarthError::NotFinite { what, value });
            }
        }
        if self.latitude_rad.abs() > std::f64::consts::FRAC_PI_2 {
            return Err(EarthError::LatitudeOutOfRange { latitude_rad: self.latitude_rad });
        }
        Ok(())
    }
}

impl Ellipsoid {
    /// Polar radius (semi-minor axis) b = a(1 − f), m.
    pub fn semi_minor_axis_m(&self) -> f64 {
        self.semi_major_axis_m * (1.0 - self.flattening)
    }

    /// First eccentricity squared e² = f(2 − f).
    pub fn eccentricity_squared(&self) -> f64 {
        self.flattening * (2.0 - self.flattening)
    }

    /// Prime-vertical radius of curvature N(λ) = a/√(1 − e² sin²λ), m.
    pub fn prime_vertical_radius_m(&self, latitude_rad: f64) -> f64 {
        let s = latitude_rad.sin();
        self.semi_major_axis_m / (1.0 - self.eccentricity_squared() * s * s).sqrt()
    }

    /// Meridian radius of curvature M(λ) = a(1 − e²)/(1 − e² sin²λ)^{3/2}, m.
    pub fn meridian_radius_m(&self, latitude_rad: f64) -> f64 {
        let e2 = self.eccentricity_squared();
        let s = latitude_rad.sin();
        let w2 = 1.0 - e2 * s * s;
        self.semi_major_axis_m * (1.0 - e2) / (w2 * w2.sqrt())
    }

    /// The ECEF position r_C (m from the Earth's centre) of a geodetic point.
    ///
    /// ```
    /// use phugoid::earth::{Geodetic, WGS84_ELLIPSOID};
    /// // The north pole at h = 0 is (0, 0, b).
    /// let g = Geodetic { latitude_rad: std::f64::consts::FRAC_PI_2, ..Default::default() };
    /// let r = WGS84_ELLIPSOID.geodetic_to_ecef(g).unwrap();
    /// assert!((r.z() - 6_356_752.3142).abs() < 1e-4 && r.x().abs() < 1e-9);
    /// ```
    pub fn geodetic_to_ecef(&self, point: Geodetic) -> Result<Position<FC>, EarthError> {
        point.check()?;
        let (sl, cl) = point.latitude_rad.sin_cos();
        let (st, ct) = point.longitude_rad.sin_cos();
        let n = self.prime_vertical_radius_m(point.latitude_rad);
        let h = point.altitude_m;
        Ok(Position::new(
            (n + h) * cl * ct,
            (n + h) * cl * st,
            (n * (1.0 - self.eccentricity_squared()) + h) * sl,
        ))
    }

    /// The geodetic coordinates of an ECEF position r_C (m); longitude in [−π, π].
    ///
    /// ```
    /// use phugoid::earth::{Geodetic, WGS84_ELLIPSOID};
    /// let g = Geodetic { latitude_rad: 0.7, longitude_rad: -1.2, altitude_m: 100_000.0 };
    /// let back = WGS84_ELLIPSOID.ecef_to_geodetic(WGS84_ELLIPSOID.geodetic_to_ecef(g).unwrap()).unwrap();
    /// assert!((back.latitude_rad - g.latitude_rad).abs() < 1e-14);
    /// assert!((back.altitude_m - g.altitude_m).abs() < 1e-7);
    /// ```
    pub fn ecef_to_geodetic(&self, r_c: Position<FC>) -> Result<Geodetic, EarthError> {
        let (altitude_m, t_oc) = self.height_and_local_axes(r_c)?;
        Ok(Geodetic::from_local_axes(t_oc, altitude_m))
    }

    /// The height h above the ellipsoid (m) of an ECEF position r_C (m) and T_OC, the local
    /// north-east-down axes FO there: what the equations of motion need at every evaluation,
    /// without a trigonometric function ([`Geodetic::from_local_axes`] gives the angles λ and
    /// τ from T_OC when they are wanted; [`Self::ecef_to_geodetic`] does both).
    ///
    /// Method: Bowring's iteration through the parametric (reduced) latitude β, tan β =
    /// (1 − f) tan λ, carried as (sin β, cos β) and (sin λ, cos λ) pairs normalised by a
    /// square root instead of angles:
    /// tan λ = (z + e′² b sin³β) / (p − e² a cos³β), p = √(x² + y²), started from
    /// tan β = a z / (b p) and iterated twice (B. R. Bowring, "Transformation from spatial to
    /// geographical coordinates", *Survey Review* 23 (1976)). On WGS-84 one iteration leaves
    /// at most 1.5e-11 rad of latitude error at h = ±100 km (8e-9 rad at 10 000 km); the
    /// second leaves rounding (2.2e-16 rad) from −100 km to 10 000 km, all latitudes, against
    /// [`Self::geodetic_to_ecef`]: `tests/properties/frames.rs` checks that round trip. Then
    /// h = p cos λ + z sin λ − a √(1 − e² sin²λ); sin τ = y/p and cos τ = x/p (τ = 0 on the
    /// axis, p = 0).
    ///
    /// # Errors
    /// As [`Self::ecef_to_geodetic`].
    pub fn height_and_local_axes(
        &self,
        r_c: Position<FC>,
    ) -> Result<(f64, Rotation<FO, FC>), EarthError> {
        let (x, y, z) = (r_c.x(), r_c.y(), r_c.z());
        for (what, value) in [("x_C", x), ("y_C", y), ("z_C", z)] {
            if !value.is_finite() {
                return Err(EarthError::NotFinite { what, value });
            }
        }
        let distance_m = r_c.distance_from_origin_m();
        if distance_m < MIN_RADIUS_M {
            return Err(EarthError::NearCentre { distance_m });
        }
        let a = self.semi_major_axis_m;
        let b = self.semi_minor_axis_m();
        let e2 = self.eccentricity_squared();
        let ep2 = e2 / (1.0 - e2);
        let p = (x * x + y * y).sqrt();
        let unit = |s: f64, c: f64| {
            let r = 1.0 / (s * s + c * c).sqrt();
            (s * r, c * r)
        };
        // Bowring's λ from β, as a direction (tan λ), not yet unit.
        let toward_latitude =
            |(sb, cb): (f64, f64)| (z + ep2 * b * sb * sb * sb, p - e2 * a * cb * cb * cb);
        let (tl_s, tl_c) = toward_latitude(unit(z * a, p * b));
        let (sl, cl) = {
            let (s, c) = toward_latitude(unit(b * tl_s, a * tl_c));
            unit(s, c)
        };
        let altitude_m = p * cl + z * sl - a * (1.0 - e2 * sl * sl).sqrt();
        if !(sl.is_finite() && cl.is_finite() && altitude_m.is_finite()) {
            return Err(EarthError::NotFinite { what: "geodetic altitude", value: altitude_m });
        }
        let (st, ct) = if p > 0.0 { (y / p, x / p) } else { (0.0, 1.0) };
        Ok((altitude_m, transforms::t_oc_from_sin_cos(sl, cl, st, ct)))
    }

    /// Geocentric latitude φ_c = atan2(z_C, √(x_C² + y_C²)) of a geodetic point, rad. On the
    /// surface, tan φ_c = (1 − e²) tan λ.
    ///
    /// ```
    /// use phugoid::earth::{Geodetic, WGS84_ELLIPSOID as E};
    /// let lat = 0.8_f64;
    /// let g = Geodetic { latitude_rad: lat, ..Default::default() };
    /// let want = ((1.0 - E.eccentricity_squared()) * lat.tan()).atan();
    /// assert!((E.geocentric_latitude_rad(g).unwrap() - want).abs() < 1e-15);
    /// ```
    pub fn geocentric_latitude_rad(&self, point: Geodetic) -> Result<f64, EarthError> {
        let r = self.geodetic_to_ecef(point)?;
        Ok(r.z().atan2(r.x().hypot(r.y())))
    }

    /// Ω_OE, the angular velocity of the vehicle-carried frame FO relative to the Earth (the
    /// transport rate), in FO, rad/s, for a velocity over ground V_k = (V_N, V_E, V_D) in FO,
    /// m/s:
    ///
    /// $$ \Omega_{OE} = \left(\frac{V_E}{N + h},\ -\frac{V_N}{M + h},\ -\frac{V_E\tan\lambda}{N + h}\right). $$
    ///
    /// Undefined at the poles (tan λ unbounded), where FO's north is undefined.
    pub fn transport_rate_o_rad_s(
        &self,
        point: Geodetic,
        velocity_o_m_s: Vector<FO>,
    ) -> Vector<FO> {
        let n = self.prime_vertical_radius_m(point.latitude_rad) + point.altitude_m;
        let m = self.meridian_radius_m(point.latitude_rad) + point.altitude_m;
        Vector::new(
            velocity_o_m_s.y() / n,
            -velocity_o_m_s.x() / m,
            -velocity_o_m_s.y() * point.latitude_rad.tan() / n,
        )
    }
}

/// A gravitation model: the gravitational acceleration (m/s²) at a position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gravitation {
    /// Uniform: magnitude g (m/s²), directed to the Earth's centre (in FO over a flat Earth:
    /// (0, 0, g)).
    Uniform {
        /// Magnitude g, m/s².
        g_m_s2: f64,
    },
    /// Central, inverse square: −GM r/|r|³.
    Central {
        /// Gravitational parameter GM, m³/s².
        gm_m3_s2: f64,
    },
    /// Central plus the J2 zonal harmonic of an oblate Earth.
    J2 {
        /// Gravitational parameter GM, m³/s².
        gm_m3_s2: f64,
        /// J2.
        j2: f64,
        /// Reference (equatorial) radius a of the harmonic, m.
        radius_m: f64,
    },
}

impl Gravitation {
    /// The J2 model of an Earth model's constants.
    pub fn j2_of(earth: &EarthModel) -> Self {
        Gravitation::J2 {
            gm_m3_s2: earth.gm_m3_s2,
            j2: earth.j2,
            radius_m: earth.ellipsoid.semi_major_axis_m,
        }
    }

    /// The gravitational acceleration (m/s²) at the ECEF position r_C, components in FC (the
    /// same formula holds in FI: the field is symmetric about Z). With r = |r|, k = 3/2 J2 (a/r)²,
    /// ζ = (z/r)²:
    ///
    /// $$ g_x = -\frac{GM x}{r^3}\left(1 + k(1 - 5\zeta)\right),\quad
    ///    g_y = -\frac{GM y}{r^3}\left(1 + k(1 - 5\zeta)\right),\quad
    ///    g_z = -\frac{GM z}{r^3}\left(1 + k(3 - 5\zeta)\right). $$
    ///
    /// # Errors
    /// [`EarthError::NearCentre`] within [`MIN_RADIUS_M`] of the centre, and
    /// [`EarthError::NotFinite`] for a non-finite position.
    ///
    /// ```
    /// use phugoid::earth::{Gravitation, WGS84};
    /// use phugoid::frames::{FC, Position};
    /// let g = Gravitation::Central { gm_m3_s2: WGS84.gm_m3_s2 };
    /// let a = WGS84.ellipsoid.semi_major_axis_m;
    /// let gx = g.acceleration_c_m_s2(Position::<FC>::new(a, 0.0, 0.0)).unwrap().x();
    /// assert!((gx + WGS84.gm_m3_s2 / (a * a)).abs() < 1e-12);
    /// ```
    pub fn acceleration_c_m_s2(&self, r_c: Position<FC>) -> Result<Vector<FC>, EarthError> {
        for (what, value) in [("x_C", r_c.x()), ("y_C", r_c.y()), ("z_C", r_c.z())] {
            if !value.is_finite() {
                return Err(EarthError::NotFinite { what, value });
            }
        }
        let r = r_c.distance_from_origin_m();
        if r < MIN_RADIUS_M {
            return Err(EarthError::NearCentre { distance_m: r });
        }
        let r_c = r_c.from_origin();
        Ok(match *self {
            Gravitation::Uniform { g_m_s2 } => r_c * (-g_m_s2 / r),
            Gravitation::Central { gm_m3_s2 } => r_c * (-gm_m3_s2 / (r * r * r)),
            Gravitation::J2 { gm_m3_s2, j2, radius_m } => {
                let k = 1.5 * j2 * (radius_m / r) * (radius_m / r);
                let zeta = (r_c.z() / r) * (r_c.z() / r);
                let c = -gm_m3_s2 / (r * r * r);
                let horizontal = c * (1.0 + k * (1.0 - 5.0 * zeta));
                Vector::new(
                    horizontal * r_c.x(),
                    horizontal * r_c.y(),
                    c * (1.0 + k * (3.0 - 5.0 * zeta)) * r_c.z(),
                )
            }
        })
    }
}

impl EarthModel {
    /// Ω_CI (the Earth's angular velocity relative to FI), in FC: (0, 0, ω_E), rad/s.
    pub fn omega_ci_c_rad_s(&self) -> Vector<FC> {
        crate::frames::rotating::omega_ci_c_rad_s(self.rotation_rate_rad_s)
    }

    /// Gravity as felt in the rotating Earth frame, m/s², in FC: the J2 gravitation of this
    /// model plus the centrifugal acceleration −Ω×(Ω×r).
    ///
    /// ```
    /// use phugoid::earth::{Geodetic, WGS84};
    /// // On the equator, centrifugal relief is ω² a ≈ 0.0339 m/s².
    /// let r = WGS84.ellipsoid.geodetic_to_ecef(Geodetic::default()).unwrap();
    /// let grav = phugoid::earth::Gravitation::j2_of(&WGS84).acceleration_c_m_s2(r).unwrap();
    /// let g = WGS84.gravity_c_m_s2(r).unwrap();
    /// let w = WGS84.rotation_rate_rad_s;
    /// assert!((g.x() - grav.x() - w * w * r.x()).abs() < 1e-12);
    /// ```
    pub fn gravity_c_m_s2(&self, r_c: Position<FC>) -> Result<Vector<FC>, EarthError> {
        let g = Gravitation::j2_of(self).acceleration_c_m_s2(r_c)?;
        let w = self.omega_ci_c_rad_s();
        Ok(g - w.cross(&w.cross(&r_c.from_origin())))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Round trip geodetic → ECEF → geodetic over a grid that includes the poles, points a
    /// hair from them, and heights from −10 km to geostationary altitude.
    #[test]
    fn geodetic_round_trip_grid() {
        let e = WGS84_ELLIPSOID;
        let lats = [-90.0, -89.999_999, -45.0, 0.0, 1e-9, 30.0, 89.9, 90.0];
        let heights = [-10_000.0, 0.0, 10_000.0, 100_000.0, 1_000_000.0, 35_786_000.0];
        for lat in lats {
            for h in heights {
                let g = Geodetic {
                    latitude_rad: f64::to_radians(lat),
                    longitude_rad: 2.0,
                    altitude_m: h,
                };
                let r = e.geodetic_to_ecef(g).unwrap();
                let back = e.ecef_to_geodetic(r).unwrap();
                let err = (e.geodetic_to_ecef(back).unwrap() - r).norm();
                assert!(err < 1e-6, "lat {lat} deg, h {h} m: position error {err:e} m");
                assert!(
                    (back.altitude_m - h).abs() < 1e-6,
                    "h want {h} m, got {} m",
                    back.altitude_m
                );
            }
        }
    }

    /// Geodetic errors are named, never NaN.
    #[test]
    fn bad_coordinates_are_errors() {
        let e = WGS84_ELLIPSOID;
        let bad = Geodetic { latitude_rad: 2.0, ..Default::default() };
        assert!(matches!(e.geodetic_to_ecef(bad), Err(EarthError::LatitudeOutOfRange { .. })));
        let nan = Geodetic { altitude_m: f64::NAN, ..Default::default() };
        assert!(matches!(e.geodetic_to_ecef(nan), Err(EarthError::NotFinite { .. })));
        let centre = Position::origin();
        assert!(matches!(e.ecef_to_geodetic(centre), Err(EarthError::NearCentre { .. })));
        // Far enough out that the squares overflow: an error, not NaN coordinates.
        let far = Position::new(1e200, -1e200, 1e200);
        assert!(matches!(e.height_and_local_axes(far), Err(EarthError::NotFinite { .. })));
        assert!(matches!(e.ecef_to_geodetic(far), Err(EarthError::NotFinite { .. })));
    }
}
