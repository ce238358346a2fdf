//! # The Earth models of the notes §3-7: from a rotating ellipsoid down to a flat Earth
//!
//! | [`EarthKind`] | name | frame | shape | gravitation | rotation |
//! |---|---|---|---|---|---|
//! | [`EarthKind::Wgs84`] | `wgs84` | FC | ellipsoid (a, f) | central + J2 | ω_E |
//! | [`EarthKind::RoundRotating`] | `round-rotating` | FC | sphere of radius R | GM/r² | ω_E |
//! | [`EarthKind::Round`] | `round` | FC (= FI) | sphere of radius R | GM/r² | none |
//! | [`EarthKind::Flat`] | `flat` | FE | plane through the origin | uniform g along Z_E | none |
//!
//! Every number comes from an [`EarthConstants`], whose fields can each be overridden; the
//! presets [`EarthConstants::WGS84`] and [`EarthConstants::NESC`] are selectable by name
//! ([`EarthConstants::by_name`]).
//!
//! A [`Planet`] is one built model: [`CentredEarth`] for the first three (position in FC) and
//! [`FlatEarth`] for the last (position in FE). The simulator is generic over it, so each model
//! compiles to its own loop.

use super::DynamicsError;
use crate::earth::{Ellipsoid, Geodetic, Gravitation, M_PER_FT, WGS84_ELLIPSOID};
use crate::frames::{FC, FE, FI, FO, Frame, Position, Rotation, Vector, transforms};
use nalgebra::Matrix3;

/// The constants of all four Earth models. Each field may be overridden after picking a preset:
/// `EarthConstants { j2: 0.0, ..EarthConstants::WGS84 }`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthConstants {
    /// The ellipsoid of `wgs84` (semi-major axis a, m; flattening f).
    pub ellipsoid: Ellipsoid,
    /// Gravitational parameter GM, m³/s² (`wgs84`, `round-rotating`, `round`).
    pub gm_m3_s2: f64,
    /// Second zonal harmonic J2 of `wgs84` (referred to the radius a).
    pub j2: f64,
    /// Rotation rate ω_E of the Earth relative to FI, rad/s (`wgs84`, `round-rotating`).
    #[doc(alias = "ω")]
    pub rotation_rate_rad_s: f64,
    /// Radius R of the spheres of `round-rotating` and `round`, m.
    pub sphere_radius_m: f64,
    /// Gravity g of `flat`, m/s², along +Z_E (down).
    pub flat_gravity_m_s2: f64,
}

impl EarthConstants {
    /// WGS-84 (NIMA TR8350.2): a = 6 378 137 m, 1/f = 298.257223563, GM = 3.986004418e14 m³/s²,
    /// J2 = 1.0826298e-3, ω_E = 7.292115e-5 rad/s; the sphere is the WGS-84 equal-area sphere
    /// R2 = 6 371 007.1809 m and the flat-Earth g the standard 9.80665 m/s².
    pub const WGS84: EarthConstants = EarthConstants {
        ellipsoid: WGS84_ELLIPSOID,
        gm_m3_s2: 3.986_004_418e14,
        j2: 1.082_629_8e-3,
        rotation_rate_rad_s: 7.292_115e-5,
        sphere_radius_m: 6_371_007.180_9,
        flat_gravity_m_s2: 9.806_65,
    };

    /// The constants the NASA NESC check-case simulations were run with (NASA/TM-2015-218675;
    /// `validation/nesc/REFERENCE_VALUES.md`): the WGS-84 ellipsoid, GM = 3.986004418e14
    /// m³/s², J2 = 1.08262982e-3, the round-Earth radius of cases 4 and 5 and flat-Earth
    /// g = 32.174 ft/s².
    ///
    /// The round-Earth radius is the WGS-84 equal-area sphere R2 = 6 371 007.1809 m: the
    /// inertial X of SIMs 04 and 06 at t = 0 in cases 4 and 5 is 20 932 254.5305 ft = R2 +
    /// 30 000 ft with the exact foot. The 20 902 255.199 ft the documents print is R2 converted
    /// with 3.28084 ft/m, 0.67 ft larger ([`crate::earth::NESC_ROUND_EARTH_RADIUS_M`] keeps that
    /// one).
    ///
    /// The rotation rate is the WGS-84 7.292115e-5 rad/s: the inertial velocity of SIMs 04
    /// and 06 at t = 0 (1528.10982905 ft/s at 20 955 646.3255 ft from the axis) is that rate to
    /// ten digits, not the 7.29211302e-5 rad/s (0.004178073 deg/s) the case descriptions print
    /// ([`crate::earth::NESC`] keeps that one).
    pub const NESC: EarthConstants = EarthConstants {
        ellipsoid: WGS84_ELLIPSOID,
        gm_m3_s2: 3.986_004_418e14,
        j2: 1.082_629_82e-3,
        rotation_rate_rad_s: 7.292_115e-5,
        sphere_radius_m: 6_371_007.180_9,
        flat_gravity_m_s2: 32.174 * M_PER_FT,
    };

    /// The preset called `name`: `"wgs84"` ([`Self::WGS84`]) or `"nesc"` ([`Self::NESC`]);
    /// `None` for any other name.
    ///
    /// ```
    /// use phugoid::dynamics::planet::EarthConstants;
    /// assert_eq!(EarthConstants::by_name("nesc"), Some(EarthConstants::NESC));
    /// assert_eq!(EarthConstants::by_name("mars"), None);
    /// ```
    pub fn by_name(name: &str) -> Option<Self> {
        match name {
            "wgs84" => Some(Self::WGS84),
            "nesc" => Some(Self::NESC),
            _ => None,
        }
    }

    /// The names [`Self::by_name`] accepts.
    pub const NAMES: [&'static str; 2] = ["wgs84", "nesc"];
}

/// Which of the four Earth models of §3-7 to fly over.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EarthKind {
    /// `wgs84`: rotating ellipsoid, central gravitation plus J2.
    Wgs84,
    /// `round-rotating`: rotating sphere, GM/r² gravitation.
    RoundRotating,
    /// `round`: non-rotating sphere, GM/r² gravitation.
    Round,
    /// `flat`: flat, non-rotating Earth with uniform gravity.
    Flat,
}

impl EarthKind {
    /// Every model, in the order of the notes' simplifications.
    pub const ALL: [EarthKind; 4] =
        [EarthKind::Wgs84, EarthKind::RoundRotating, EarthKind::Round, EarthKind::Flat];

    /// The model's name: `wgs84`, `round-rotating`, `round` or `flat`.
    pub fn name(self) -> &'static str {
        match self {
            EarthKind::Wgs84 => "wgs84",
            EarthKind::RoundRotating => "round-rotating",
            EarthKind::Round => "round",
            EarthKind::Flat => "flat",
        }
    }

    /// The model called `name` (see [`Self::name`]); `None` for any other.
    ///
    /// ```
    /// use phugoid::dynamics::planet::EarthKind;
    /// for kind in EarthKind::ALL {
    ///     assert_eq!(EarthKind::from_name(kind.name()), Some(kind));
    /// }
    /// ```
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }
}

/// Where the vehicle is: its height and the local north-east-down axes FO, and so its
/// geodetic coordinates ([`Location::geodetic`], computed when asked for: the equations of
/// motion need only the height and the axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Location<E: Frame> {
    /// Height h above the surface, m.
    pub altitude_m: f64,
    /// T_OE: from the Earth frame `E` to the local NED axes FO at the vehicle.
    pub t_oe: Rotation<FO, E>,
    /// Latitude and longitude (rad) where they are labels, not read off T_OE (the flat
    /// Earth); `None` where E is FC and T_OE = T_OC(λ, τ).
    labels_rad: Option<(f64, f64)>,
}

impl<E: Frame> Location<E> {
    /// Geodetic latitude λ, longitude τ (rad) and height h above the surface (m).
    pub fn geodetic(&self) -> Geodetic {
        match self.labels_rad {
            Some((latitude_rad, longitude_rad)) => {
                Geodetic { latitude_rad, longitude_rad, altitude_m: self.altitude_m }
            }
            None => Geodetic::from_local_axes(
                Rotation::from_matrix_unchecked(self.t_oe.matrix()),
                self.altitude_m,
            ),
        }
    }
}

/// One Earth model, as the equations of motion see it.
pub trait Planet {
    /// The Earth-fixed frame positions and attitudes are measured in: FC or FE.
    type Frame: Frame;

    /// The gravitational acceleration G (m/s², without the centrifugal part) at `r`, in
    /// the Earth frame.
    ///
    /// # Errors
    /// [`DynamicsError::Earth`] near the Earth's centre or for a non-finite position.
    fn gravitation_m_s2(
        &self,
        r: Position<Self::Frame>,
    ) -> Result<Vector<Self::Frame>, DynamicsError>;

    /// Ω_EI, the angular velocity of the Earth frame relative to FI, in the Earth frame, rad/s.
    fn rotation_rad_s(&self) -> Vector<Self::Frame>;

    /// The geodetic coordinates of `r` and the local NED axes there.
    ///
    /// # Errors
    /// [`DynamicsError::Earth`] for a position without geodetic coordinates.
    fn locate(&self, r: Position<Self::Frame>) -> Result<Location<Self::Frame>, DynamicsError>;

    /// The point at geodetic coordinates `g`.
    ///
    /// # Errors
    /// [`DynamicsError::Earth`] for a latitude outside ±90° or non-finite coordinates.
    fn position(&self, g: Geodetic) -> Result<Position<Self::Frame>, DynamicsError>;

    /// The inertial position r_I and velocity dr/dt|_I in FI at time t (FI and the Earth frame
    /// coincide at t = 0), for the Earth-relative velocity `v` (in the Earth frame); `None`
    /// where the model has no Earth-centred frame (the flat Earth).
    fn inertial(
        &self,
        r: Position<Self::Frame>,
        v: Vector<Self::Frame>,
        time_s: f64,
    ) -> Option<(Position<FI>, Vector<FI>)>;

    /// The Earth-centred, Earth-fixed position r_C of `r`; `None` where the model has no
    /// Earth-centred frame (the flat Earth).
    fn ecef(&self, r: Position<Self::Frame>) -> Option<Position<FC>>;
}

/// An Earth centred on the origin of FC: the `wgs84`, `round-rotating` and `round` models.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CentredEarth {
    /// The shape (a sphere has flattening 0).
    pub ellipsoid: Ellipsoid,
    /// The gravitation field.
    pub gravitation: Gravitation,
    /// ω_E, rad/s (0 for `round`).
    pub rotation_rate_rad_s: f64,
}

impl CentredEarth {
    /// `wgs84`: the ellipsoid, J2 gravitation and rotation of `c`.
    pub fn wgs84(c: &EarthConstants) -> Self {
        CentredEarth {
            ellipsoid: c.ellipsoid,
            gravitation: Gravitation::J2 {
                gm_m3_s2: c.gm_m3_s2,
                j2: c.j2,
                radius_m: c.ellipsoid.semi_major_axis_m,
            },
            rotation_rate_rad_s: c.rotation_rate_rad_s,
        }
    }

    /// `round-rotating`: the sphere of radius R, GM/r² gravitation and rotation of `c`.
    pub fn round_rotating(c: &EarthConstants) -> Self {
        CentredEarth {
            ellipsoid: Ellipsoid { semi_major_axis_m: c.sphere_radius_m, flattening: 0.0 },
            gravitation: Gravitation::Central { gm_m3_s2: c.gm_m3_s2 },
            rotation_rate_rad_s: c.rotation_rate_rad_s,
        }
    }

    /// `round`: as [`Self::round_rotating`] but not rotating (FC is then inertial).
    pub fn round(c: &EarthConstants) -> Self {
        CentredEarth { rotation_rate_rad_s: 0.0, ..Self::round_rotating(c) }
    }
}

impl Planet for CentredEarth {
    type Frame = FC;

    fn gravitation_m_s2(&self, r: Position<FC>) -> Result<Vector<FC>, DynamicsError> {
        Ok(self.gravitation.acceleration_c_m_s2(r)?)
    }

    fn rotation_rad_s(&self) -> Vector<FC> {
        Vector::new(0.0, 0.0, self.rotation_rate_rad_s)
    }

    fn locate(&self, r: Position<FC>) -> Result<Location<FC>, DynamicsError> {
        let (altitude_m, t_oe) = self.ellipsoid.height_and_local_axes(r)?;
        Ok(Location { altitude_m, t_oe, labels_rad: None })
    }

    fn position(&self, g: Geodetic) -> Result<Position<FC>, DynamicsError> {
        Ok(self.ellipsoid.geodetic_to_ecef(g)?)
    }

    fn inertial(
        &self,
        r: Position<FC>,
        v: Vector<FC>,
        time_s: f64,
    ) -> Option<(Position<FI>, Vector<FI>)> {
        let t_ic = transforms::t_ci(self.rotation_rate_rad_s, time_s).transpose();
        let v_inertial = v + self.rotation_rad_s().cross(&r.from_origin());
        Some((t_ic * r, t_ic * v_inertial))
    }

    fn ecef(&self, r: Position<FC>) -> Option<Position<FC>> {
        Some(r)
    }
}

/// The flat, non-rotating Earth (`flat`): FE is inertial, its origin on the ground at the
/// geodetic point `origin`, gravity uniform g along +Z_E.
///
/// Latitude and longitude are reported by mapping the flat north and east distances onto a
/// sphere of radius R at the origin, λ = λ0 + x_E/R, τ = τ0 + y_E/(R cos λ0), and the height is
/// h = h0 − z_E: a label for the output, not part of the dynamics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatEarth {
    /// Gravity g, m/s², along +Z_E.
    pub gravity_m_s2: f64,
    /// The geodetic point under FE's origin (its height h0 is that of the ground plane).
    pub origin: Geodetic,
    /// The radius R used to label positions with a latitude and longitude, m.
    pub labelling_radius_m: f64,
}

impl FlatEarth {
    /// `flat`: gravity `c.flat_gravity_m_s2`, labelled on the sphere of `c.sphere_radius_m`,
    /// with its origin under `origin` (latitude, longitude; the ground plane at height 0).
    pub fn new(c: &EarthConstants, origin_latitude_rad: f64, origin_longitude_rad: f64) -> Self {
        FlatEarth {
            gravity_m_s2: c.flat_gravity_m_s2,
            origin: Geodetic {
                latitude_rad: origin_latitude_rad,
                longitude_rad: origin_longitude_rad,
                altitude_m: 0.0,
            },
            labelling_radius_m: c.sphere_radius_m,
        }
    }
}

impl Planet for FlatEarth {
    type Frame = FE;

    fn gravitation_m_s2(&self, _r: Position<FE>) -> Result<Vector<FE>, DynamicsError> {
        Ok(Vector::new(0.0, 0.0, self.gravity_m_s2))
    }

    fn rotation_rad_s(&self) -> Vector<FE> {
        Vector::zero()
    }

    fn locate(&self, r: Position<FE>) -> Result<Location<FE>, DynamicsError> {
        let radius = self.labelling_radius_m;
        let labels_rad = Some((
            self.origin.latitude_rad + r.x() / radius,
            self.origin.longitude_rad + r.y() / (radius * self.origin.latitude_rad.cos()),
        ));
        // Over a flat Earth the local vertical is everywhere Z_E: FO is parallel to FE.
        Ok(Location {
            altitude_m: self.origin.altitude_m - r.z(),
            t_oe: Rotation::from_matrix_unchecked(Matrix3::identity()),
            labels_rad,
        })
    }

    fn position(&self, g: Geodetic) -> Result<Position<FE>, DynamicsError> {
        let radius = self.labelling_radius_m;
        Ok(Position::new(
            (g.latitude_rad - self.origin.latitude_rad) * radius,
            (g.longitude_rad - self.origin.longitude_rad) * radius * self.origin.latitude_rad.cos(),
            self.origin.altitude_m - g.altitude_m,
        ))
    }

    fn inertial(
        &self,
        _r: Position<FE>,
        _v: Vector<FE>,
        _time_s: f64,
    ) -> Option<(Position<FI>, Vector<FI>)> {
        None
    }

    fn ecef(&self, _r: Position<FE>) -> Option<Position<FC>> {
        None
    }
}
