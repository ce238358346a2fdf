//! A flight condition and its validated constructor: the primary data (m, ρ or the altitude,
//! V, the geometry, θ0, α0, the inertia, the cg and the derivatives) in, the derived values of
//! the notes out (§4-5):
//!
//! - ρ = m/(μc S c̄) when a table prints μc but no density;
//! - μc = m/(ρ S c̄), μb = m/(ρ S b);
//! - CL = W/(½ρV²S) with W = m g₀;
//! - CX0 = CL sin θ0, CZ0 = −CL cos θ0 (the notes' W sin θ0/(½ρV²S), −W cos θ0/(½ρV²S), with the
//!   given CL when there is one so that a table's CL and CZ0 stay consistent).
//!
//! Each of μc, μb, CL, CX0 and CZ0 may instead be given (a published table's rounded value);
//! a given μc or μb must agree with the computed one within
//! [`MU_TOLERANCE`](super::parse::MU_TOLERANCE).

use super::error::UnitSuffix;
use super::parse::MU_TOLERANCE;
use super::{
    AsymmetricData, ConditionError, DensitySource, Geometry, InertiaTensor, SymmetricDerivatives,
};
use crate::atmosphere::G0_M_S2;
use std::f64::consts::FRAC_PI_2;

/// The range a primary value of a flight condition must lie in, in its unit: wide enough for a
/// paper glider and a hypersonic transport alike, narrow enough that every derived quantity
/// (μc, μb, CL, ½ρV², c̄/V, ...) and every characteristic of the modes (λ = λc·V/c̄, ω0, ζ,
/// P, T½) is computed without overflow or underflow of f64.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalRange {
    /// The key in the aircraft file format (`V`, `m`, ...).
    pub key: &'static str,
    /// The smallest value (magnitude, for [`Self::SIGNED`] keys).
    pub min: f64,
    /// The largest value (magnitude, for [`Self::SIGNED`] keys).
    pub max: f64,
    /// The unit, `-` when non-dimensional.
    pub unit: &'static str,
}

impl PhysicalRange {
    /// True airspeed V: 1 mm/s to 100 km/s.
    pub const AIRSPEED: Self = Self { key: "V", min: 1e-3, max: 1e5, unit: "m/s" };
    /// Mass m: 1 mg to 10¹⁰ kg.
    pub const MASS: Self = Self { key: "m", min: 1e-6, max: 1e10, unit: "kg" };
    /// Air density ρ (given or from μc): 10⁻¹⁰ kg/m³ (about 300 km up) to 10⁴ kg/m³.
    pub const DENSITY: Self = Self { key: "rho", min: 1e-10, max: 1e4, unit: "kg/m^3" };
    /// Wing area S: 1 mm² to 1 km².
    pub const WING_AREA: Self = Self { key: "S", min: 1e-6, max: 1e6, unit: "m^2" };
    /// Mean aerodynamic chord c̄: 0.1 mm to 10 km.
    pub const CHORD: Self = Self { key: "c", min: 1e-4, max: 1e4, unit: "m" };
    /// Wing span b: 0.1 mm to 10 km.
    pub const SPAN: Self = Self { key: "b", min: 1e-4, max: 1e4, unit: "m" };
    /// The squared non-dimensional radii of gyration KX², KY², KZ²: 10⁻⁶ to 10⁶.
    pub const RADIUS_OF_GYRATION_SQUARED: Self = Self { key: "K2", min: 1e-6, max: 1e6, unit: "-" };
    /// Every signed non-dimensional coefficient (the stability and control derivatives, KXZ,
    /// CL, CX0, CZ0, xcg, xref): |x| ≤ 10⁶ (zero allowed).
    pub const SIGNED: Self = Self { key: "", min: 0.0, max: 1e6, unit: "-" };

    /// Whether `value` lies in the range (magnitude for [`Self::SIGNED`]); false for NaN.
    fn contains(self, value: f64) -> bool {
        let magnitude = if self.min == 0.0 { value.abs() } else { value };
        (self.min..=self.max).contains(&magnitude)
    }

    /// `value` for `key` if it lies in the range, else [`ConditionError::OutOfRange`].
    fn check(self, key: &'static str, value: f64) -> Result<f64, ConditionError> {
        if self.contains(value) {
            Ok(value)
        } else {
            let (min, max) =
                if self.min == 0.0 { (-self.max, self.max) } else { (self.min, self.max) };
            Err(ConditionError::OutOfRange { key, value, min, max, unit: UnitSuffix(self.unit) })
        }
    }
}

/// A steady, straight, symmetric flight condition with its inertia and derivatives, built and
/// validated by [`Condition::builder`]. The values that depend on each other (m, ρ, V, the
/// geometry, θ0, μc, μb, CL, CX0, CZ0) are read through accessors; the derivatives, which do
/// not, are the public fields of [`Self::symmetric`] and [`Self::asymmetric`].
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// Name of the condition, unique within its aircraft (e.g. "cruise").
    pub name: String,
    geometry: Geometry,
    airspeed_m_s: f64,
    density_kg_m3: f64,
    density_source: DensitySource,
    mass_kg: f64,
    theta0_rad: f64,
    alpha0_rad: Option<f64>,
    mu_c: f64,
    mu_b: f64,
    lift_coefficient: f64,
    inertia: Option<InertiaTensor>,
    x_cg: Option<f64>,
    x_ref: Option<f64>,
    given: Given,
    /// Inertia and derivatives of the symmetric motion, if the condition has them.
    pub symmetric: Option<SymmetricData>,
    /// Inertia and derivatives of the asymmetric motion, if the condition has them.
    pub asymmetric: Option<AsymmetricData>,
}

/// The values a table printed instead of having them derived.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Given {
    mu_c: Option<f64>,
    mu_b: Option<f64>,
    lift_coefficient: Option<f64>,
    cx_0: Option<f64>,
    cz_0: Option<f64>,
}

/// The data of the symmetric motion: the [`SymmetricDerivatives`] as given (KY² and the
/// stability and control derivatives, reached through `Deref`: `data.cm_alpha`) and the
/// steady-flight coefficients CX0 and CZ0 that the [`Condition`] derived or was given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SymmetricData {
    derivatives: SymmetricDerivatives,
    cx_0: f64,
    cz_0: f64,
}

impl SymmetricData {
    /// CX0 = W sin θ0/(½ρV²S), the X-force coefficient of the steady flight.
    #[doc(alias = "CX0")]
    pub fn cx_0(&self) -> f64 {
        self.cx_0
    }

    /// CZ0 = −W cos θ0/(½ρV²S), the Z-force coefficient of the steady flight.
    #[doc(alias = "CZ0")]
    pub fn cz_0(&self) -> f64 {
        self.cz_0
    }

    /// KY² and the derivatives, without CX0 and CZ0 (e.g. to build another condition).
    pub fn derivatives(&self) -> &SymmetricDerivatives {
        &self.derivatives
    }
}

impl std::ops::Deref for SymmetricData {
    type Target = SymmetricDerivatives;
    fn deref(&self) -> &SymmetricDerivatives {
        &self.derivatives
    }
}

impl std::ops::DerefMut for SymmetricData {
    fn deref_mut(&mut self) -> &mut SymmetricDerivatives {
        &mut self.derivatives
    }
}

/// The quantities of a condition derived from m, ρ, V and the geometry alone (never from the
/// values a table printed), so that they can be compared with the given μc, μb and CL. In JSON
/// (`aircraft show --json`, `derived`) under the keys `muc`, `mub`, `CL` and with the SI unit in
/// the other keys.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DerivedQuantities {
    /// μc = m/(ρ S c̄).
    #[serde(rename = "muc")]
    pub mu_c: f64,
    /// μb = m/(ρ S b).
    #[serde(rename = "mub")]
    pub mu_b: f64,
    /// CL = W/(½ρV²S).
    #[serde(rename = "CL")]
    pub lift_coefficient: f64,
    /// Weight W = m g₀, N.
    #[serde(rename = "weight_N")]
    pub weight_n: f64,
    /// Dynamic pressure ½ρV², Pa.
    #[serde(rename = "dynamic_pressure_Pa")]
    pub dynamic_pressure_pa: f64,
    /// Equivalent airspeed Ve = V √(ρ/ρ0), m/s.
    pub equivalent_airspeed_m_s: f64,
    /// Symmetric time scale c̄/V, s.
    pub chord_time_s: f64,
    /// Asymmetric time scale b/V, s.
    pub span_time_s: f64,
}

impl Condition {
    /// A builder for the condition `name` flying with `geometry`: give it at least the
    /// airspeed, the mass, a density source (density, altitude or μc) and the data of one
    /// motion, then [`ConditionBuilder::build`].
    pub fn builder(name: impl Into<String>, geometry: Geometry) -> ConditionBuilder {
        ConditionBuilder {
            name: name.into(),
            geometry,
            airspeed_m_s: None,
            mass_kg: None,
            density: DensityInput::None,
            theta0_rad: 0.0,
            alpha0_rad: None,
            given: Given::default(),
            inertia: None,
            x_cg: None,
            x_ref: None,
            symmetric: None,
            asymmetric: None,
            static_only: false,
        }
    }

    /// A builder holding this condition's primary data and given values, e.g. to change the
    /// mass and have μc, μb, CL, CX0 and CZ0 follow
    /// ([`ConditionBuilder::without_given_values`]).
    pub fn to_builder(&self) -> ConditionBuilder {
        let density = match self.density_source {
            DensitySource::Given => DensityInput::Given(self.density_kg_m3),
            DensitySource::Altitude(h) => DensityInput::Altitude(h),
            DensitySource::FromMuC => DensityInput::None,
        };
        ConditionBuilder {
            name: self.name.clone(),
            geometry: self.geometry,
            airspeed_m_s: Some(self.airspeed_m_s),
            mass_kg: Some(self.mass_kg),
            density,
            theta0_rad: self.theta0_rad,
            alpha0_rad: self.alpha0_rad,
            given: self.given,
            inertia: self.inertia,
            x_cg: self.x_cg,
            x_ref: self.x_ref,
            symmetric: self.symmetric.map(|s| s.derivatives),
            asymmetric: self.asymmetric,
            static_only: self.symmetric.is_none() && self.asymmetric.is_none(),
        }
    }

    /// The geometry the condition flies with (a copy of the aircraft's).
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    /// True airspeed V of the steady flight, m/s.
    #[doc(alias = "V")]
    pub fn airspeed_m_s(&self) -> f64 {
        self.airspeed_m_s
    }

    /// Air density ρ, kg/m³.
    #[doc(alias = "rho")]
    #[doc(alias = "ρ")]
    pub fn density_kg_m3(&self) -> f64 {
        self.density_kg_m3
    }

    /// Where [`Self::density_kg_m3`] came from.
    pub fn density_source(&self) -> DensitySource {
        self.density_source
    }

    /// The geometric altitude the density is the US-1976 density of, m, when it came from one.
    pub fn altitude_m(&self) -> Option<f64> {
        match self.density_source {
            DensitySource::Altitude(h) => Some(h),
            _ => None,
        }
    }

    /// Mass m, kg.
    #[doc(alias = "m")]
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }

    /// Pitch attitude θ0 of the steady condition, rad (positive nose up; in stability axes
    /// θ0 = γ0, the flight-path angle).
    #[doc(alias = "θ0")]
    pub fn theta0_rad(&self) -> f64 {
        self.theta0_rad
    }

    /// Angle of attack α0 of the steady flight, rad: the angle from the airspeed up to the body
    /// X axis, which turns body into stability axes (`frames::transforms::t_sb`). `None` when
    /// not given (the derivatives are in stability axes either way).
    #[doc(alias = "α0")]
    pub fn alpha0_rad(&self) -> Option<f64> {
        self.alpha0_rad
    }

    /// Non-dimensional mass of the symmetric motion μc = m/(ρ S c̄) (or the given value).
    #[doc(alias = "μc")]
    #[doc(alias = "muc")]
    pub fn mu_c(&self) -> f64 {
        self.mu_c
    }

    /// Non-dimensional mass of the asymmetric motion μb = m/(ρ S b) (or the given value).
    #[doc(alias = "μb")]
    #[doc(alias = "mub")]
    pub fn mu_b(&self) -> f64 {
        self.mu_b
    }

    /// Lift coefficient of the steady flight CL (= W/(½ρV²S) unless given).
    #[doc(alias = "CL")]
    pub fn lift_coefficient(&self) -> f64 {
        self.lift_coefficient
    }

    /// The dimensional inertia tensor in body axes, if given.
    pub fn inertia(&self) -> Option<&InertiaTensor> {
        self.inertia.as_ref()
    }

    /// The centre of gravity xcg/c̄: a fraction of c̄ aft of the leading edge of the mean
    /// aerodynamic chord, if given.
    #[doc(alias = "xcg")]
    pub fn x_cg(&self) -> Option<f64> {
        self.x_cg
    }

    /// The reference point of the moment derivatives xref/c̄ (the point Cm, Cl and Cn are taken
    /// about): a fraction of c̄ aft of the leading edge of the mean aerodynamic chord, if given.
    #[doc(alias = "xref")]
    pub fn x_ref(&self) -> Option<f64> {
        self.x_ref
    }

    /// Weight W = m g₀, N.
    pub fn weight_n(&self) -> f64 {
        self.mass_kg * G0_M_S2
    }

    /// Dynamic pressure ½ρV², Pa.
    pub fn dynamic_pressure_pa(&self) -> f64 {
        0.5 * self.density_kg_m3 * self.airspeed_m_s * self.airspeed_m_s
    }

    /// Equivalent airspeed Ve = V √(ρ/ρ0), m/s, with ρ0 = 1.225 kg/m³.
    pub fn equivalent_airspeed_m_s(&self) -> f64 {
        crate::airdata::equivalent_airspeed_m_s(self.airspeed_m_s, self.density_kg_m3)
    }

    /// Symmetric time scale c̄/V, s: λ = λc · V/c̄.
    pub fn chord_time_s(&self) -> f64 {
        self.geometry.chord_m / self.airspeed_m_s
    }

    /// Asymmetric time scale b/V, s: λ = λb · V/b.
    pub fn span_time_s(&self) -> f64 {
        self.geometry.span_m / self.airspeed_m_s
    }

    /// The values a table printed instead of having them derived, by their file key (`muc`,
    /// `mub`, `CL`, `CX0`, `CZ0`), `None` where derived: what a writer of the file format must
    /// write back for the condition to read the same.
    pub fn printed_values(&self) -> [(&'static str, Option<f64>); 5] {
        let g = &self.given;
        [
            ("muc", g.mu_c),
            ("mub", g.mu_b),
            ("CL", g.lift_coefficient),
            ("CX0", g.cx_0),
            ("CZ0", g.cz_0),
        ]
    }

    /// μc, μb, CL, W, ½ρV², Ve, c̄/V and b/V computed from m, ρ, V and the geometry.
    pub fn derived_quantities(&self) -> DerivedQuantities {
        let g = &self.geometry;
        let (m, rho) = (self.mass_kg, self.density_kg_m3);
        DerivedQuantities {
            mu_c: g.mu_c(m, rho),
            mu_b: g.mu_b(m, rho),
            lift_coefficient: g.lift_coefficient_for_weight(m, rho, self.airspeed_m_s),
            weight_n: self.weight_n(),
            dynamic_pressure_pa: self.dynamic_pressure_pa(),
            equivalent_airspeed_m_s: self.equivalent_airspeed_m_s(),
            chord_time_s: self.chord_time_s(),
            span_time_s: self.span_time_s(),
        }
    }
}

/// Where the density of a condition being built comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
enum DensityInput {
    /// Not given: derived from μc, which must then be given.
    None,
    Given(f64),
    Altitude(f64),
}

/// The primary data of a [`Condition`], validated and completed by [`Self::build`].
///
/// Setters that take `impl Into<Option<f64>>` accept a number or `None` (to remove a value, e.g.
/// a printed μc, so that it is derived).
#[derive(Debug, Clone, PartialEq)]
#[must_use = "a builder does nothing until `build` is called"]
pub struct ConditionBuilder {
    name: String,
    geometry: Geometry,
    airspeed_m_s: Option<f64>,
    mass_kg: Option<f64>,
    density: DensityInput,
    theta0_rad: f64,
    alpha0_rad: Option<f64>,
    given: Given,
    inertia: Option<InertiaTensor>,
    x_cg: Option<f64>,
    x_ref: Option<f64>,
    symmetric: Option<SymmetricDerivatives>,
    asymmetric: Option<AsymmetricData>,
    static_only: bool,
}

impl ConditionBuilder {
    /// Allow a condition without derivatives of either motion: a flight condition (weight,
    /// airspeed, density, cg) of the static-stability model only (an aircraft file with a
    /// `[statics]` section).
    #[inline]
    pub fn static_only(mut self) -> Self {
        self.static_only = true;
        self
    }

    /// The condition's name.
    #[inline]
    pub fn name(mut self, name: impl Into<String>) -> Self {
        self.name = name.into();
        self
    }

    /// The geometry (S, c̄, b).
    #[inline]
    pub fn geometry(mut self, geometry: Geometry) -> Self {
        self.geometry = geometry;
        self
    }

    /// True airspeed V, m/s (> 0).
    #[inline]
    pub fn airspeed_m_s(mut self, airspeed_m_s: f64) -> Self {
        self.airspeed_m_s = Some(airspeed_m_s);
        self
    }

    /// Mass m, kg (> 0).
    #[inline]
    pub fn mass_kg(mut self, mass_kg: f64) -> Self {
        self.mass_kg = Some(mass_kg);
        self
    }

    /// Air density ρ, kg/m³ (> 0); replaces an altitude.
    #[inline]
    pub fn density_kg_m3(mut self, density_kg_m3: f64) -> Self {
        self.density = DensityInput::Given(density_kg_m3);
        self
    }

    /// Geometric altitude h, m: the density is the US Standard Atmosphere 1976's there;
    /// replaces a density.
    #[inline]
    pub fn altitude_m(mut self, altitude_m: f64) -> Self {
        self.density = DensityInput::Altitude(altitude_m);
        self
    }

    /// Pitch attitude θ0, rad, |θ0| < π/2 (default 0: level flight).
    #[inline]
    pub fn theta0_rad(mut self, theta0_rad: f64) -> Self {
        self.theta0_rad = theta0_rad;
        self
    }

    /// Angle of attack α0 of the steady flight, rad, |α0| < π/2 (default: not given).
    #[inline]
    pub fn alpha0_rad(mut self, alpha0_rad: impl Into<Option<f64>>) -> Self {
        self.alpha0_rad = alpha0_rad.into();
        self
    }

    /// A printed μc, used instead of m/(ρ S c̄) (and, without a density, to derive ρ).
    #[inline]
    pub fn mu_c(mut self, mu_c: impl Into<Option<f64>>) -> Self {
        self.given.mu_c = mu_c.into();
        self
    }

    /// A printed μb, used instead of m/(ρ S b).
    #[inline]
    pub fn mu_b(mut self, mu_b: impl Into<Option<f64>>) -> Self {
        self.given.mu_b = mu_b.into();
        self
    }

    /// A printed CL, used instead of W/(½ρV²S) (and for CX0, CZ0).
    #[inline]
    pub fn lift_coefficient(mut self, lift_coefficient: impl Into<Option<f64>>) -> Self {
        self.given.lift_coefficient = lift_coefficient.into();
        self
    }

    /// A printed CX0, used instead of CL sin θ0.
    #[inline]
    pub fn cx_0(mut self, cx_0: impl Into<Option<f64>>) -> Self {
        self.given.cx_0 = cx_0.into();
        self
    }

    /// A printed CZ0, used instead of −CL cos θ0.
    #[inline]
    pub fn cz_0(mut self, cz_0: impl Into<Option<f64>>) -> Self {
        self.given.cz_0 = cz_0.into();
        self
    }

    /// Remove every printed μc, μb, CL, CX0 and CZ0, so that all are derived from m, ρ, V, θ0
    /// and the geometry (a density must then be given or come from an altitude).
    #[inline]
    pub fn without_given_values(mut self) -> Self {
        self.given = Given::default();
        self
    }

    /// The inertia tensor in body axes.
    #[inline]
    pub fn inertia(mut self, inertia: impl Into<Option<InertiaTensor>>) -> Self {
        self.inertia = inertia.into();
        self
    }

    /// The centre of gravity xcg/c̄, a fraction of c̄ aft of the leading edge of the MAC.
    #[inline]
    pub fn x_cg(mut self, x_cg: impl Into<Option<f64>>) -> Self {
        self.x_cg = x_cg.into();
        self
    }

    /// The reference point of the moment derivatives xref/c̄, a fraction of c̄ aft of the
    /// leading edge of the MAC.
    #[inline]
    pub fn x_ref(mut self, x_ref: impl Into<Option<f64>>) -> Self {
        self.x_ref = x_ref.into();
        self
    }

    /// KY² and the derivatives of the symmetric motion.
    #[inline]
    pub fn symmetric(mut self, symmetric: impl Into<Option<SymmetricDerivatives>>) -> Self {
        self.symmetric = symmetric.into();
        self
    }

    /// KX², KZ², KXZ and the derivatives of the asymmetric motion.
    #[inline]
    pub fn asymmetric(mut self, asymmetric: impl Into<Option<AsymmetricData>>) -> Self {
        self.asymmetric = asymmetric.into();
        self
    }

    /// Validate the data and derive ρ (from μc), μc, μb, CL, CX0 and CZ0 where not given.
    ///
    /// Errors, in this order: an empty name; a missing V or m; a value that is not finite; S,
    /// c̄, b, V, m, ρ, μc, μb, KY², KX², KZ² ≤ 0; a value outside its [`PhysicalRange`];
    /// |θ0| or |α0| ≥ π/2; KX²KZ² − KXZ² ≤ 0; an altitude outside US-1976; no density source;
    /// a μc that puts ρ = m/(μc S c̄) outside its range; a given μc or μb more than
    /// [`MU_TOLERANCE`] off m/(ρSc̄), m/(ρSb); no motion; a derived value that overflows.
    pub fn build(self) -> Result<Condition, ConditionError> {
        if self.name.trim().is_empty() {
            return Err(ConditionError::EmptyName);
        }
        let g = self.geometry;
        let v = self.airspeed_m_s.ok_or(ConditionError::Missing { key: "V" })?;
        let m = self.mass_kg.ok_or(ConditionError::Missing { key: "m" })?;
        positive("S", g.wing_area_m2, "m^2")?;
        positive("c", g.chord_m, "m")?;
        positive("b", g.span_m, "m")?;
        positive("V", v, "m/s")?;
        positive("m", m, "kg")?;
        PhysicalRange::WING_AREA.check("S", g.wing_area_m2)?;
        PhysicalRange::CHORD.check("c", g.chord_m)?;
        PhysicalRange::SPAN.check("b", g.span_m)?;
        PhysicalRange::AIRSPEED.check("V", v)?;
        PhysicalRange::MASS.check("m", m)?;
        angle("theta0", self.theta0_rad)?;
        if let Some(a) = self.alpha0_rad {
            angle("alpha0", a)?;
        }
        let optional = [
            ("xcg", self.x_cg),
            ("xref", self.x_ref),
            ("CL", self.given.lift_coefficient),
            ("CX0", self.given.cx_0),
            ("CZ0", self.given.cz_0),
        ];
        for (key, x) in optional {
            if let Some(x) = x {
                finite(key, x)?;
                PhysicalRange::SIGNED.check(key, x)?;
            }
        }
        if let Some(x) = self.given.mu_c {
            positive("muc", x, "-")?;
        }
        if let Some(x) = self.given.mu_b {
            positive("mub", x, "-")?;
        }
        // The tables' checks below find the first failing value in the format's order. A
        // table whose every value is within the signed range and whose radii of gyration are
        // within theirs passes all of them, which one pass without the keys tells (the usual
        // case, and the cost of a sweep that builds 10⁵ conditions).
        let k2 = PhysicalRange::RADIUS_OF_GYRATION_SQUARED;
        let signed = |x: f64| x.abs() <= PhysicalRange::SIGNED.max;
        if let Some(s) =
            self.symmetric.as_ref().filter(|s| !(s.values().all(signed) && k2.contains(s.ky2)))
        {
            for (key, x) in s.key_values() {
                finite(key, x)?;
            }
            positive("KY2", s.ky2, "-")?;
            for (key, x) in s.key_values() {
                let range = if key == "KY2" {
                    PhysicalRange::RADIUS_OF_GYRATION_SQUARED
                } else {
                    PhysicalRange::SIGNED
                };
                range.check(key, x)?;
            }
        }
        if let Some(a) = self
            .asymmetric
            .as_ref()
            .filter(|a| !(a.values().all(signed) && k2.contains(a.kx2) && k2.contains(a.kz2)))
        {
            for (key, x) in a.key_values() {
                finite(key, x)?;
            }
            positive("KX2", a.kx2, "-")?;
            positive("KZ2", a.kz2, "-")?;
            for (key, x) in a.key_values() {
                let range = if matches!(key, "KX2" | "KZ2") {
                    PhysicalRange::RADIUS_OF_GYRATION_SQUARED
                } else {
                    PhysicalRange::SIGNED
                };
                range.check(key, x)?;
            }
        }
        if let Some(a) = &self.asymmetric {
            let det = a.kx2 * a.kz2 - a.kxz * a.kxz;
            if det <= 0.0 {
                let what = "KX2*KZ2 - KXZ^2";
                return Err(ConditionError::NotPositiveDefinite { what, value: det });
            }
        }

        let (rho, density_source) = match self.density {
            DensityInput::Given(rho) => {
                positive("rho", rho, "kg/m^3")?;
                PhysicalRange::DENSITY.check("rho", rho)?;
                (rho, DensitySource::Given)
            }
            DensityInput::Altitude(h) => {
                (crate::atmosphere::us1976(h)?.density_kg_m3, DensitySource::Altitude(h))
            }
            DensityInput::None => match self.given.mu_c {
                Some(mu_c) => {
                    // The range of μc that puts ρ = m/(μc S c̄) in its range, for the message.
                    let rho = g.density_from_mu_c(m, mu_c);
                    if PhysicalRange::DENSITY.check("rho", rho).is_err() {
                        let range = PhysicalRange {
                            key: "muc",
                            min: g.mu_c(m, PhysicalRange::DENSITY.max),
                            max: g.mu_c(m, PhysicalRange::DENSITY.min),
                            unit: "-",
                        };
                        range.check("muc", mu_c)?;
                    }
                    (rho, DensitySource::FromMuC)
                }
                None => return Err(ConditionError::NoDensity),
            },
        };
        let from_mu_c = density_source == DensitySource::FromMuC;
        if let Some(mu_c) = self.given.mu_c.filter(|_| !from_mu_c) {
            consistent("muc", mu_c, g.mu_c(m, rho), "m/(rho S c)")?;
        }
        if let Some(mu_b) = self.given.mu_b {
            let formula = if from_mu_c { "m/(rho S b) with rho from muc" } else { "m/(rho S b)" };
            consistent("mub", mu_b, g.mu_b(m, rho), formula)?;
        }
        if self.symmetric.is_none() && self.asymmetric.is_none() && !self.static_only {
            return Err(ConditionError::NoMotion);
        }

        let lift_coefficient =
            self.given.lift_coefficient.unwrap_or_else(|| g.lift_coefficient_for_weight(m, rho, v));
        let mu_c = self.given.mu_c.unwrap_or_else(|| g.mu_c(m, rho));
        let mu_b = self.given.mu_b.unwrap_or_else(|| g.mu_b(m, rho));
        let symmetric = self.symmetric.map(|derivatives| SymmetricData {
            derivatives,
            cx_0: self.given.cx_0.unwrap_or(lift_coefficient * self.theta0_rad.sin()),
            cz_0: self.given.cz_0.unwrap_or(-lift_coefficient * self.theta0_rad.cos()),
        });
        let derived = [
            ("rho", rho),
            ("muc", mu_c),
            ("mub", mu_b),
            ("CL", lift_coefficient),
            ("CX0", symmetric.map_or(0.0, |s| s.cx_0)),
            ("CZ0", symmetric.map_or(0.0, |s| s.cz_0)),
        ];
        if let Some(&(key, value)) = derived.iter().find(|(_, x)| !x.is_finite()) {
            return Err(ConditionError::DerivedNotFinite { key, value });
        }
        Ok(Condition {
            name: self.name,
            geometry: g,
            airspeed_m_s: v,
            density_kg_m3: rho,
            density_source,
            mass_kg: m,
            theta0_rad: self.theta0_rad,
            alpha0_rad: self.alpha0_rad,
            mu_c,
            mu_b,
            lift_coefficient,
            inertia: self.inertia,
            x_cg: self.x_cg,
            x_ref: self.x_ref,
            given: self.given,
            symmetric,
            asymmetric: self.asymmetric,
        })
    }
}

fn finite(key: &'static str, value: f64) -> Result<f64, ConditionError> {
    if value.is_finite() { Ok(value) } else { Err(ConditionError::NotFinite { key, value }) }
}

fn positive(key: &'static str, value: f64, unit: &'static str) -> Result<f64, ConditionError> {
    finite(key, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(ConditionError::NotPositive { key, value, unit: UnitSuffix(unit) })
    }
}

fn angle(key: &'static str, value: f64) -> Result<f64, ConditionError> {
    finite(key, value)?;
    if value.abs() < FRAC_PI_2 {
        Ok(value)
    } else {
        Err(ConditionError::AngleOutOfRange { key, value })
    }
}

fn consistent(
    key: &'static str,
    given: f64,
    computed: f64,
    formula: &'static str,
) -> Result<(), ConditionError> {
    let error = (given - computed).abs() / computed;
    if error.is_finite() && error <= MU_TOLERANCE {
        Ok(())
    } else {
        Err(ConditionError::MuInconsistent { key, given, computed, formula })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aircraft::database;

    fn cruise() -> Condition {
        database::builtin("citation-500").unwrap().conditions[0].clone()
    }

    #[test]
    fn the_builder_derives_what_the_notes_print() {
        // Ce500 cruise (validation/delft-ce500/PROVENANCE.md): muc = 102.7, mub = 15.5, CL = 1.1360 printed;
        // built from m, rho, V and the geometry without them.
        let c = cruise().to_builder().without_given_values().build().unwrap();
        for (what, got, printed, digits) in [
            ("muc", c.mu_c(), 102.7, 0.05),
            ("mub", c.mu_b(), 15.5, 0.05),
            ("CL", c.lift_coefficient(), 1.1360, 5e-4),
        ] {
            assert!((got - printed).abs() < digits, "{what}: printed {printed}, got {got}");
        }
        // A second derivation by hand: CL = 2 m g0/(rho V^2 S).
        let by_hand = 2.0 * 4547.8 * 9.80665 / (0.904627056 * 59.9 * 59.9 * 24.2);
        assert!((c.lift_coefficient() - by_hand).abs() < 1e-12 * by_hand);
        let s = c.symmetric.unwrap();
        assert_eq!((s.cx_0(), s.cz_0()), (0.0, -c.lift_coefficient()));
    }

    #[test]
    fn theta0_tilts_the_steady_force_coefficients() {
        let c = cruise().to_builder().theta0_rad(0.1).cx_0(None).cz_0(None).build().unwrap();
        let s = c.symmetric.unwrap();
        // CL = 1.1360 given: CX0 = CL sin θ0, CZ0 = −CL cos θ0.
        assert!((s.cx_0() - 1.1360 * 0.1f64.sin()).abs() < 1e-15);
        assert!((s.cz_0() + 1.1360 * 0.1f64.cos()).abs() < 1e-15);
        assert!((s.cx_0().powi(2) + s.cz_0().powi(2) - 1.1360f64.powi(2)).abs() < 1e-12);
    }

    #[test]
    fn density_from_mu_c_and_a_changed_mass() {
        // start-2 (validation/delft-ce500/PROVENANCE.md): rho = m/(muc S c) = 6035/(113 · 24.2 · 2.022).
        let start2 = database::builtin("citation-500").unwrap().conditions[2].clone();
        let rho = 6035.0 / (113.0 * 24.2 * 2.022);
        assert!((start2.density_kg_m3() - rho).abs() < 1e-15);
        assert_eq!(start2.density_source(), DensitySource::FromMuC);
        // Twice the mass at the same printed muc: twice the density, the same mub.
        let heavy = start2.to_builder().mass_kg(12070.0).build().unwrap();
        assert!((heavy.density_kg_m3() - 2.0 * rho).abs() < 1e-14);
        assert!((heavy.mu_b() - start2.mu_b()).abs() < 1e-12);
    }

    #[test]
    fn invalid_primary_data_is_rejected_with_key_value_and_unit() {
        let b = || cruise().to_builder();
        let e = b().mass_kg(-1.0).build().unwrap_err();
        assert_eq!(e.to_string(), "m must be positive, got -1 kg");
        let e = b().density_kg_m3(0.0).build().unwrap_err();
        assert_eq!(e.to_string(), "rho must be positive, got 0 kg/m^3");
        let e = b().airspeed_m_s(f64::NAN).build().unwrap_err();
        assert!(matches!(e, ConditionError::NotFinite { key: "V", .. }), "{e}");
        let mut g = *cruise().geometry();
        g.span_m = 0.0;
        assert_eq!(b().geometry(g).build().unwrap_err().key(), Some("b"));
        let e = b().theta0_rad(5.0).build().unwrap_err();
        assert_eq!(e.to_string(), "theta0 must lie between -pi/2 and pi/2 rad, got 5 rad");
        let e = b().alpha0_rad(-2.0).build().unwrap_err();
        assert_eq!(e.key(), Some("alpha0"));
        let e = b().altitude_m(99_000.0).build().unwrap_err();
        assert!(matches!(e, ConditionError::Altitude { .. }), "{e}");
        // muc = 150 against m/(rho S c) = 102.73: 46 % off.
        let e = b().mu_c(150.0).build().unwrap_err();
        assert!(e.to_string().starts_with("muc = 150 disagrees with m/(rho S c) = 102.7"), "{e}");
        let mut a = cruise().asymmetric.unwrap();
        a.kxz = 0.5;
        let e = b().asymmetric(a).build().unwrap_err();
        assert!(matches!(e, ConditionError::NotPositiveDefinite { .. }), "{e}");
        let e = b().symmetric(None).asymmetric(None).build().unwrap_err();
        assert_eq!(e, ConditionError::NoMotion);
        let e = b().without_given_values().density_kg_m3(1e-300).airspeed_m_s(1e-300).build();
        assert!(matches!(e, Err(ConditionError::OutOfRange { key: "V", .. })), "{e:?}");
        assert_eq!(b().name(" ").build().unwrap_err(), ConditionError::EmptyName);
    }

    #[test]
    fn values_beyond_the_physical_range_are_named_with_the_range() {
        // Issue 9 §3: V = 1e-300 gave "ζ inf ω0 0" in `modes`, V = 1e300 ζ = 0 and ω0 = inf,
        // V = 5e-324 "CL inf" in `aircraft show`. Each is now refused, with the range.
        let b = || cruise().to_builder();
        for (v, shown) in [(1e-300, "1e-300"), (1e300, "1e300"), (5e-324, "5e-324")] {
            let e = b().airspeed_m_s(v).build().unwrap_err();
            assert_eq!(
                e.to_string(),
                format!("V must lie between 0.001 and 100000 m/s, got {shown} m/s")
            );
        }
        let e = b().density_kg_m3(1e-200).build().unwrap_err();
        assert_eq!(e.key(), Some("rho"), "{e}");
        let mut s = *cruise().symmetric.unwrap().derivatives();
        s.cm_alpha = -1e200;
        let e = b().symmetric(s).build().unwrap_err();
        assert_eq!(e.to_string(), "Cma must lie between -1000000 and 1000000, got -1e200");
        // start-2 takes ρ from μc = 113: μc = 1e-300 would make ρ = 1e298 kg/m³.
        let start2 = database::builtin("citation-500").unwrap().conditions[2].clone();
        let e = start2.to_builder().mu_c(1e-300).mu_b(None).build().unwrap_err();
        assert!(e.to_string().starts_with("muc must lie between"), "{e}");
        // A given μc a factor 1e298 off: "by a factor", never 300 digits of percent or inf %.
        let e = b().mu_c(1e300).build().unwrap_err().to_string();
        assert!(
            e.starts_with(
                "muc = 1e300 disagrees with m/(rho S c) = 102.7390 by a factor 9.733e297"
            ),
            "{e}"
        );
        // The edges themselves are accepted.
        assert!(b().airspeed_m_s(1e-3).build().is_ok());
        assert!(b().airspeed_m_s(1e5).build().is_ok());
    }

    #[test]
    fn every_table_value_is_checked_finite_and_in_its_range() {
        // The rule of `build` for each key of both tables, value by value: non-finite is
        // NotFinite, beyond ±10⁶ OutOfRange, the edges ±10⁶ accepted; KY², KX², KZ² must be
        // positive and within 10⁻⁶…10⁶ (with KXZ = 0, so that KX²KZ² > KXZ² holds).
        let c = cruise();
        let radius = |k: &str| matches!(k, "KY2" | "KX2" | "KZ2");
        let cases = |k: &str| -> Vec<(f64, Option<&str>)> {
            let mut v = vec![
                (f64::NAN, Some("NotFinite")),
                (f64::INFINITY, Some("NotFinite")),
                (f64::NEG_INFINITY, Some("NotFinite")),
                (2e6, Some("OutOfRange")),
                (1e6, None),
            ];
            if radius(k) {
                v.extend([(0.0, Some("NotPositive")), (-1.0, Some("NotPositive"))]);
                v.extend([(1e-7, Some("OutOfRange")), (1e-6, None)]);
            } else {
                v.extend([(-2e6, Some("OutOfRange")), (-1e6, None), (0.0, None)]);
            }
            if k == "KXZ" {
                // |KXZ| = 10⁶ is in range but makes KX²KZ² − KXZ² negative (another check).
                v.retain(|(x, _)| x.abs() != 1e6);
            }
            v
        };
        let kind = |e: &ConditionError| match e {
            ConditionError::NotFinite { key, .. } => ("NotFinite", *key),
            ConditionError::OutOfRange { key, .. } => ("OutOfRange", *key),
            ConditionError::NotPositive { key, .. } => ("NotPositive", *key),
            other => panic!("unexpected {other}"),
        };
        let s = *c.symmetric.unwrap().derivatives();
        for (key, _) in s.key_values() {
            for (x, want) in cases(key) {
                let mut d = s;
                *SymmetricDerivatives::field_of(key).unwrap()(&mut d) = x;
                let got = c.to_builder().symmetric(d).build();
                match want {
                    None => assert!(got.is_ok(), "{key} = {x}: {got:?}"),
                    Some(w) => assert_eq!(kind(&got.unwrap_err()), (w, key), "{key} = {x}"),
                }
            }
        }
        let a = c.asymmetric.unwrap();
        for (key, _) in a.key_values() {
            for (x, want) in cases(key) {
                let mut d = a;
                d.kxz = 0.0;
                *AsymmetricData::field_of(key).unwrap()(&mut d) = x;
                let got = c.to_builder().asymmetric(d).build();
                match want {
                    None => assert!(got.is_ok(), "{key} = {x}: {got:?}"),
                    Some(w) => assert_eq!(kind(&got.unwrap_err()), (w, key), "{key} = {x}"),
                }
            }
        }
        // Two bad values: the first in the format's order is named (CXu before Cma).
        let mut d = s;
        (d.cm_alpha, d.cx_u) = (f64::NAN, 5e6);
        let e = c.to_builder().symmetric(d).build().unwrap_err();
        assert_eq!(kind(&e), ("NotFinite", "Cma"), "finiteness is checked over all first: {e}");
        d.cm_alpha = -0.4;
        let e = c.to_builder().symmetric(d).build().unwrap_err();
        assert_eq!(kind(&e), ("OutOfRange", "CXu"), "{e}");
    }

    #[test]
    fn field_of_reaches_the_field_of_each_key() {
        // Every key of both tables: the reached field is the one `value` reads, and writing
        // through it changes that key alone.
        let c = cruise();
        let s = *c.symmetric.unwrap().derivatives();
        for (key, x) in s.key_values() {
            let field = SymmetricDerivatives::field_of(key).unwrap();
            let mut d = s;
            assert_eq!(*field(&mut d), x, "{key}");
            *field(&mut d) = 1234.5;
            for (k, y) in d.key_values() {
                assert_eq!(y, if k == key { 1234.5 } else { s.value(k).unwrap() }, "{key}: {k}");
            }
        }
        let a = c.asymmetric.unwrap();
        for (key, x) in a.key_values() {
            let field = AsymmetricData::field_of(key).unwrap();
            let mut d = a;
            assert_eq!(*field(&mut d), x, "{key}");
            *field(&mut d) = -6.5;
            for (k, y) in d.key_values() {
                assert_eq!(y, if k == key { -6.5 } else { a.value(k).unwrap() }, "{key}: {k}");
            }
        }
        assert!(SymmetricDerivatives::field_of("Cnb").is_none());
        assert!(AsymmetricData::field_of("Cma").is_none());
        assert!(SymmetricDerivatives::field_of("m").is_none());
    }

    #[test]
    fn derived_quantities_ignore_the_printed_values() {
        let c = cruise();
        let d = c.derived_quantities();
        assert_eq!(c.mu_c(), 102.7, "printed");
        assert!((d.mu_c - 4547.8 / (0.904627056 * 24.2 * 2.022)).abs() < 1e-12);
        // Ve = V √(ρ/ρ0): the same as the air-data module's for the US-1976 state at ρ.
        assert!((d.equivalent_airspeed_m_s - 59.9 * (0.904627056f64 / 1.225).sqrt()).abs() < 1e-12);
        assert_eq!(d.weight_n, 4547.8 * 9.80665);
    }
}
