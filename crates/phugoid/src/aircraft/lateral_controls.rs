//! The optional `[lateral_controls]` section of an aircraft file: the deflection limits of the
//! ailerons and the rudder, and in `[lateral_controls.aileron]` and `[lateral_controls.rudder]`
//! their hinge-moment data, for the lateral steady flight of notes ch. 9
//! ([`crate::lateral_steady`]): a control limit that a steady flight needs more than is an
//! error naming the control, the rudder limit gives the minimum control speed, and the hinge
//! data give the control forces of §9-7.
//!
//! [`LATERAL_CONTROL_KEYS`] lists the keys in the same [`Key`] form as the rest of the format,
//! so the reader checks them with the same located errors, and a test checks each row against
//! `docs/aircraft-format.md`.
//!
//! Signs (notes' stability axes): δa positive gives a negative rolling moment (Clδa < 0 for
//! the Ce500), δr positive trailing edge left (CYδr > 0, Cnδr < 0). Hinge moments are
//! positive in the sense of a positive deflection; the pilot's force is positive in the sense
//! of the control displacement that gives a positive deflection.

use super::keys::Absent::{Optional, Required, Zero};
use super::keys::{Key, Kind, Section};

/// A number key of the `[lateral_controls]` tables.
const fn number(
    section: Section,
    name: &'static str,
    symbol: &'static str,
    unit: &'static str,
    absent: super::keys::Absent,
    meaning: &'static str,
    rust: &'static str,
) -> Key {
    Key { name, section, symbol, unit, kind: Kind::Number, absent, meaning, rust }
}

/// A sub-table key of `[lateral_controls]`.
const fn table(name: &'static str, meaning: &'static str) -> Key {
    Key {
        name,
        section: Section::LateralControls,
        symbol: "",
        unit: "",
        kind: Kind::Table,
        absent: Optional,
        meaning,
        rust: "",
    }
}

/// The keys of `[lateral_controls]`, `[lateral_controls.aileron]` and
/// `[lateral_controls.rudder]`, in the order of `docs/aircraft-format.md`.
pub const LATERAL_CONTROL_KEYS: &[Key] = &[
    Key {
        name: "source",
        section: Section::LateralControls,
        symbol: "",
        unit: "",
        kind: Kind::Text,
        absent: Optional,
        meaning: "where the control limits and hinge data come from",
        rust: "",
    },
    number(
        Section::LateralControls,
        "da_max",
        "δa,max",
        "rad",
        Optional,
        "largest aileron deflection |δa| (0 < δa,max ≤ π/2)",
        "aileron_limit_rad",
    ),
    number(
        Section::LateralControls,
        "dr_max",
        "δr,max",
        "rad",
        Optional,
        "largest rudder deflection |δr| (0 < δr,max ≤ π/2)",
        "rudder_limit_rad",
    ),
    table("aileron", "the aileron hinge data of the control forces"),
    table("rudder", "the rudder hinge data of the control forces"),
    number(
        Section::Aileron,
        "Sa",
        "Sa",
        "m^2",
        Required,
        "area of the ailerons aft of their hinge lines, both together (> 0)",
        "area_m2",
    ),
    number(
        Section::Aileron,
        "ca",
        "c̄a",
        "m",
        Required,
        "aileron mean chord aft of the hinge line (> 0)",
        "chord_m",
    ),
    number(
        Section::Aileron,
        "dda_dsa",
        "dδa/dsa",
        "rad/m",
        Required,
        "aileron gearing, per metre of the stick or wheel rim (> 0)",
        "gearing_rad_m",
    ),
    number(
        Section::Aileron,
        "Chda",
        "Chδa",
        "1/rad",
        Required,
        "∂Ch/∂δa of the aileron pair",
        "ch_delta",
    ),
    number(
        Section::Rudder,
        "Sr",
        "Sr",
        "m^2",
        Required,
        "rudder area aft of the hinge line (> 0)",
        "area_m2",
    ),
    number(
        Section::Rudder,
        "cr",
        "c̄r",
        "m",
        Required,
        "rudder mean chord aft of the hinge line (> 0)",
        "chord_m",
    ),
    number(
        Section::Rudder,
        "ddr_dsr",
        "dδr/dsr",
        "rad/m",
        Required,
        "rudder gearing, per metre of pedal travel (> 0)",
        "gearing_rad_m",
    ),
    number(
        Section::Rudder,
        "Cha",
        "Chα",
        "1/rad",
        Zero,
        "∂Ch/∂αv, the fin angle of attack αv = −β",
        "ch_alpha",
    ),
    number(Section::Rudder, "Chdr", "Chδr", "1/rad", Required, "∂Ch/∂δr", "ch_delta"),
];

/// The `[lateral_controls]` section of an aircraft, as read and validated (angles rad, lengths
/// m).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LateralControls {
    /// Where the numbers come from, if the section says.
    pub source: Option<String>,
    /// The largest aileron deflection |δa|, rad, if known.
    #[doc(alias = "δa,max")]
    pub aileron_limit_rad: Option<f64>,
    /// The largest rudder deflection |δr|, rad, if known.
    #[doc(alias = "δr,max")]
    pub rudder_limit_rad: Option<f64>,
    /// The aileron hinge data, if given (`[lateral_controls.aileron]`).
    pub aileron: Option<ControlHinge>,
    /// The rudder hinge data, if given (`[lateral_controls.rudder]`).
    pub rudder: Option<ControlHinge>,
}

/// The hinge-moment data of one lateral control: Ch = Chα αc + Chδ δ, with αc the angle of
/// attack of the surface's fixed part (the fin's αv = −β for the rudder; zero for the aileron
/// pair, whose local angles of attack cancel), and the control system's gearing. The pilot's
/// force is F = −(dδ/ds) Ch ½ρV² S c̄ (notes ch. 8's Fe with the surface's values, the
/// surface's dynamic pressure taken as the free stream's).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ControlHinge {
    /// Area aft of the hinge line S, m² (both ailerons together).
    pub area_m2: f64,
    /// Mean chord aft of the hinge line c̄, m.
    pub chord_m: f64,
    /// Gearing dδ/ds, rad per metre of control displacement.
    pub gearing_rad_m: f64,
    /// ∂Ch/∂αc, 1/rad (zero for the aileron).
    pub ch_alpha: f64,
    /// ∂Ch/∂δ, 1/rad (negative: a restoring hinge moment).
    pub ch_delta: f64,
}

impl LateralControls {
    /// The numbers of `[lateral_controls]` and its `aileron` and `rudder` tables as (table,
    /// key, value), in the order of [`LATERAL_CONTROL_KEYS`], leaving out what the file did not
    /// give: what the file writer writes and `phugoid aircraft show` prints (units and meanings:
    /// [`LATERAL_CONTROL_KEYS`]).
    pub fn key_values(&self) -> Vec<(Section, &'static str, f64)> {
        let mut out: Vec<(Section, &'static str, f64)> =
            [("da_max", self.aileron_limit_rad), ("dr_max", self.rudder_limit_rad)]
                .into_iter()
                .filter_map(|(key, x)| x.map(|x| (Section::LateralControls, key, x)))
                .collect();
        if let Some(a) = &self.aileron {
            out.extend(
                [
                    ("Sa", a.area_m2),
                    ("ca", a.chord_m),
                    ("dda_dsa", a.gearing_rad_m),
                    ("Chda", a.ch_delta),
                ]
                .map(|(key, x)| (Section::Aileron, key, x)),
            );
        }
        if let Some(r) = &self.rudder {
            out.extend(
                [
                    ("Sr", r.area_m2),
                    ("cr", r.chord_m),
                    ("ddr_dsr", r.gearing_rad_m),
                    ("Cha", r.ch_alpha),
                    ("Chdr", r.ch_delta),
                ]
                .map(|(key, x)| (Section::Rudder, key, x)),
            );
        }
        out
    }
}

impl ControlHinge {
    /// The hinge-moment coefficient Ch = Chα αc + Chδ δ at the surface angle of attack αc and
    /// the deflection δ, rad.
    pub fn hinge_moment_coefficient(&self, alpha_rad: f64, deflection_rad: f64) -> f64 {
        self.ch_alpha * alpha_rad + self.ch_delta * deflection_rad
    }

    /// The pilot's force F = −(dδ/ds) Ch ½ρV² S c̄, N, at the dynamic pressure ½ρV² (Pa):
    /// positive in the sense of the displacement that gives a positive deflection.
    pub fn force_n(&self, alpha_rad: f64, deflection_rad: f64, dynamic_pressure_pa: f64) -> f64 {
        -self.gearing_rad_m
            * self.hinge_moment_coefficient(alpha_rad, deflection_rad)
            * dynamic_pressure_pa
            * self.area_m2
            * self.chord_m
    }
}
