//! The optional `[statics]` section of an aircraft file: the static-stability data of notes
//! ch. 5 and 8 (horizontal tail, wing-fuselage aerodynamic centre and Cmac, the normal-force
//! slopes, downwash) and, in `[statics.elevator]`, the elevator hinge data of the stick-free
//! results.
//!
//! [`STATICS_KEYS`] lists its keys in the same [`Key`] form as the rest of the format, so the
//! reader checks them with the same located errors (unknown keys with suggestions, missing
//! keys, types, and the physical ranges of [`TailData::problems`] and
//! [`ElevatorData::problems`], each at the key's line and column), and a test checks each row
//! against `docs/aircraft-format.md`. The keys are the serde names of
//! [`crate::statics::TailData`] and [`crate::statics::ElevatorData`].
//!
//! Four tail keys are optional (`xw`, `CNwa`, `CNhde`, `alpha0`): an aircraft whose
//! wing-fuselage data are not public (the Citation II, citation-ii-flight-test.md §6) gives the
//! rest, and [`StaticsData::tail`] then names what is missing instead of guessing.

use super::keys::Absent::{Optional, Required, Zero};
use super::keys::{Key, Kind, Section};
use crate::aircraft::Condition;
use crate::statics::manoeuvre::PitchDamping;
use crate::statics::report::{Flight, Models, StaticsReport};
use crate::statics::{ElevatorData, StickFixed, StickFree, TailData, Unavailable, WingGeometry};
use std::fmt;

/// A number key of the `[statics]` tables.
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

/// The keys of `[statics]` and `[statics.elevator]`, in the order of `docs/aircraft-format.md`.
pub const STATICS_KEYS: &[Key] = &[
    Key {
        name: "source",
        section: Section::Statics,
        symbol: "",
        unit: "",
        kind: Kind::Text,
        absent: Optional,
        meaning: "where the static-stability numbers come from",
        rust: "",
    },
    number(
        Section::Statics,
        "Sh",
        "Sh",
        "m^2",
        Required,
        "horizontal tail area (> 0)",
        "tail_area_m2",
    ),
    number(
        Section::Statics,
        "lh",
        "lh",
        "m",
        Required,
        "tail length from the wing-fuselage ac to the tail ac (> 0)",
        "tail_arm_m",
    ),
    number(
        Section::Statics,
        "bh",
        "bh",
        "m",
        Optional,
        "horizontal tail span (> 0)",
        "tail_span_m",
    ),
    number(
        Section::Statics,
        "Ah",
        "Ah",
        "-",
        Optional,
        "horizontal tail aspect ratio bh^2/Sh (> 0); give at most one of bh and Ah",
        "tail_aspect_ratio",
    ),
    number(
        Section::Statics,
        "ih",
        "ih",
        "rad",
        Required,
        "stabiliser incidence, leading edge up positive (|ih| ≤ 0.35)",
        "incidence_rad",
    ),
    number(
        Section::Statics,
        "Vh_V",
        "Vh/V",
        "-",
        Required,
        "airspeed ratio at the tail (0 < Vh/V ≤ 1.5)",
        "speed_ratio",
    ),
    number(
        Section::Statics,
        "xw",
        "xw/c̄",
        "-",
        Optional,
        "wing-fuselage aerodynamic centre, as a fraction of c aft of the LEMAC",
        "x_ac_mac",
    ),
    number(
        Section::Statics,
        "Cmac",
        "Cmac",
        "-",
        Required,
        "moment coefficient about the aerodynamic centre, nose up positive (|Cmac| ≤ 0.5)",
        "cm_ac",
    ),
    number(
        Section::Statics,
        "CNwa",
        "CNwα",
        "1/rad",
        Optional,
        "wing-fuselage normal-force slope (> 0)",
        "cn_w_alpha",
    ),
    number(
        Section::Statics,
        "CNha",
        "CNhα",
        "1/rad",
        Required,
        "tail normal-force slope on Sh (≥ 0)",
        "cn_h_alpha",
    ),
    number(
        Section::Statics,
        "CNhde",
        "CNhδ",
        "1/rad",
        Optional,
        "tail normal force per elevator deflection (> 0)",
        "cn_h_delta",
    ),
    number(
        Section::Statics,
        "deda",
        "dε/dα",
        "-",
        Required,
        "downwash gradient at the tail (0 ≤ dε/dα ≤ 0.95)",
        "downwash_gradient",
    ),
    number(
        Section::Statics,
        "alpha0",
        "α0",
        "rad",
        Optional,
        "zero-normal-force angle of attack of the wing-fuselage (|α0| ≤ 0.35)",
        "alpha0_rad",
    ),
    number(
        Section::Statics,
        "Cmq",
        "Cmq",
        "1/rad",
        Optional,
        "pitch damping per qc/V about the reference point, for the manoeuvre results when the condition has no [condition.symmetric]",
        "cm_q",
    ),
    Key {
        name: "elevator",
        section: Section::Statics,
        symbol: "",
        unit: "",
        kind: Kind::Table,
        absent: Optional,
        meaning: "the elevator hinge data of the stick-free results",
        rust: "",
    },
    number(
        Section::Elevator,
        "Se",
        "Se",
        "m^2",
        Required,
        "elevator area aft of the hinge line (> 0)",
        "area_m2",
    ),
    number(
        Section::Elevator,
        "ce",
        "c̄e",
        "m",
        Required,
        "elevator mean chord aft of the hinge line (> 0)",
        "chord_m",
    ),
    number(
        Section::Elevator,
        "dde_dse",
        "dδe/dse",
        "rad/m",
        Required,
        "stick gearing, se positive forward (> 0)",
        "gearing_rad_m",
    ),
    number(Section::Elevator, "Ch0", "Ch0", "-", Zero, "hinge moment at αh = δe = δt = 0", "ch0"),
    number(Section::Elevator, "Cha", "Chα", "1/rad", Required, "∂Ch/∂αh", "ch_alpha"),
    number(
        Section::Elevator,
        "Chde",
        "Chδ",
        "1/rad",
        Required,
        "∂Ch/∂δe (< 0: a restoring hinge moment)",
        "ch_delta",
    ),
    number(
        Section::Elevator,
        "Chdt",
        "Chδt",
        "1/rad",
        Required,
        "∂Ch/∂δt, trim tab (≠ 0)",
        "ch_delta_t",
    ),
    number(
        Section::Elevator,
        "dte0",
        "δte0",
        "rad",
        Required,
        "trim-tab angle of zero stick force at CN = 0",
        "tab_zero_force_rad",
    ),
];

/// The `[statics]` section of an aircraft, as read and validated. Positions as fractions of c̄
/// aft of the LEMAC, lengths m, angles rad, slopes per rad; the wing (S, c̄, b) is the
/// aircraft's `[geometry]`.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticsData {
    /// Where the static-stability numbers come from, if the section says.
    pub source: Option<String>,
    /// Horizontal tail area Sh, m².
    pub tail_area_m2: f64,
    /// Tail length lh from the wing-fuselage ac to the tail ac, m.
    pub tail_arm_m: f64,
    /// Horizontal tail aspect ratio Ah = bh²/Sh, if `bh` or `Ah` is given.
    pub tail_aspect_ratio: Option<f64>,
    /// Stabiliser incidence ih, rad (leading edge up positive).
    pub incidence_rad: f64,
    /// Airspeed ratio at the tail Vh/V.
    pub speed_ratio: f64,
    /// Wing-fuselage aerodynamic centre xw/c̄ aft of the LEMAC, if known.
    pub x_ac_mac: Option<f64>,
    /// Cmac, nose up positive.
    pub cm_ac: f64,
    /// Wing-fuselage normal-force slope CNwα, 1/rad, if known.
    pub cn_w_alpha: Option<f64>,
    /// Tail normal-force slope CNhα (on Sh), 1/rad.
    pub cn_h_alpha: f64,
    /// Tail normal force per elevator deflection CNhδ, 1/rad, if known.
    pub cn_h_delta: Option<f64>,
    /// Downwash gradient dε/dα.
    pub downwash_gradient: f64,
    /// Zero-normal-force angle of attack of the wing-fuselage α0, rad, if known.
    pub alpha0_rad: Option<f64>,
    /// Cmq (per qc̄/V, about the condition's reference point) for aircraft without symmetric
    /// derivatives, if given.
    pub cm_q: Option<f64>,
    /// The elevator hinge data, if the aircraft has them (`[statics.elevator]`).
    pub elevator: Option<ElevatorData>,
}

/// The tail keys a stick-fixed model needs and a `[statics]` section left out.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct MissingTailData {
    /// The keys, as written in the file (`xw`, `CNwa`, `CNhde`, `alpha0`).
    pub keys: Vec<&'static str>,
}

impl fmt::Display for MissingTailData {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "needs {} of [statics], which this aircraft does not give", self.keys.join(", "))
    }
}

impl StaticsData {
    /// The numbers of `[statics]` and `[statics.elevator]` as (table, key, value), in the order
    /// of [`STATICS_KEYS`], leaving out the optional keys the file did not give: what the file
    /// writer writes and `phugoid aircraft show` prints (units and meanings: [`STATICS_KEYS`]).
    pub fn key_values(&self) -> Vec<(Section, &'static str, f64)> {
        let mut out: Vec<(Section, &'static str, f64)> = [
            ("Sh", Some(self.tail_area_m2)),
            ("lh", Some(self.tail_arm_m)),
            ("Ah", self.tail_aspect_ratio),
            ("ih", Some(self.incidence_rad)),
            ("Vh_V", Some(self.speed_ratio)),
            ("xw", self.x_ac_mac),
            ("Cmac", Some(self.cm_ac)),
            ("CNwa", self.cn_w_alpha),
            ("CNha", Some(self.cn_h_alpha)),
            ("CNhde", self.cn_h_delta),
            ("deda", Some(self.downwash_gradient)),
            ("alpha0", self.alpha0_rad),
            ("Cmq", self.cm_q),
        ]
        .into_iter()
        .filter_map(|(key, x)| x.map(|x| (Section::Statics, key, x)))
        .collect();
        if let Some(e) = &self.elevator {
            out.extend(
                [
                    ("Se", e.area_m2),
                    ("ce", e.chord_m),
                    ("dde_dse", e.gearing_rad_m),
                    ("Ch0", e.ch0),
                    ("Cha", e.ch_alpha),
                    ("Chde", e.ch_delta),
                    ("Chdt", e.ch_delta_t),
                    ("dte0", e.tab_zero_force_rad),
                ]
                .map(|(key, x)| (Section::Elevator, key, x)),
            );
        }
        out
    }

    /// The stick-fixed and stick-free models of this data with the wing (S, c̄, b) of
    /// `condition`, and its pitch damping (the condition's symmetric Cmq, else `[statics]`
    /// Cmq, per qc̄/V, with the condition's μc = m/(ρSc̄)); for each what is missing instead.
    pub fn models(&self, condition: &Condition) -> Models {
        let g = condition.geometry();
        let wing = WingGeometry { area_m2: g.wing_area_m2, chord_m: g.chord_m, span_m: g.span_m };
        let fixed = self.tail().map(|t| StickFixed::new(wing, t)).map_err(|e| e.to_string());
        let free = match (&fixed, self.elevator) {
            (Ok(f), elevator) => StickFree::new(*f, elevator).map_err(|e| e.to_string()),
            (Err(e), Some(_)) => Err(e.clone()),
            (Err(e), None) => Err(format!("{e}; and {}", Unavailable::HingeMoments)),
        };
        let damping = condition
            .symmetric
            .map(|s| s.derivatives().cm_q)
            .or(self.cm_q)
            .map(|cm_q| PitchDamping { cm_q, mu_c: condition.mu_c() })
            .ok_or_else(|| {
                "needs Cmq: the condition has no [condition.symmetric] and [statics] no Cmq"
                    .to_string()
            });
        Models { fixed, free, damping }
    }

    /// The static-stability report (`phugoid statics`) of the aircraft named `aircraft`, with
    /// this data, at `condition` and its cg (the condition's xcg), CN = W/(½ρV²S) and ½ρV².
    pub fn report(&self, aircraft: &str, condition: &Condition) -> StaticsReport {
        let flight = Flight {
            x_cg_mac: condition.x_cg(),
            normal_force_coefficient: condition.lift_coefficient(),
            weight_n: condition.weight_n(),
            dynamic_pressure_pa: condition.dynamic_pressure_pa(),
        };
        let models = self.models(condition);
        StaticsReport::new(aircraft, &condition.name, self.source.as_deref(), &models, &flight)
    }

    /// The tail and wing-fuselage data of the stick-fixed model, or the keys that are missing.
    pub fn tail(&self) -> Result<TailData, MissingTailData> {
        let missing: Vec<&'static str> = [
            ("xw", self.x_ac_mac),
            ("CNwa", self.cn_w_alpha),
            ("CNhde", self.cn_h_delta),
            ("alpha0", self.alpha0_rad),
        ]
        .into_iter()
        .filter(|(_, v)| v.is_none())
        .map(|(k, _)| k)
        .collect();
        match (self.x_ac_mac, self.cn_w_alpha, self.cn_h_delta, self.alpha0_rad) {
            (Some(x_ac_mac), Some(cn_w_alpha), Some(cn_h_delta), Some(alpha0_rad)) => {
                Ok(TailData {
                    tail_area_m2: self.tail_area_m2,
                    tail_arm_m: self.tail_arm_m,
                    incidence_rad: self.incidence_rad,
                    speed_ratio: self.speed_ratio,
                    x_ac_mac,
                    cm_ac: self.cm_ac,
                    cn_w_alpha,
                    cn_h_alpha: self.cn_h_alpha,
                    cn_h_delta,
                    downwash_gradient: self.downwash_gradient,
                    alpha0_rad,
                })
            }
            _ => Err(MissingTailData { keys: missing }),
        }
    }

    /// The data as a [`TailData`] with each absent optional value replaced by a value inside
    /// its range, for the range checks of the given ones.
    pub(super) fn tail_for_checks(&self) -> TailData {
        TailData {
            tail_area_m2: self.tail_area_m2,
            tail_arm_m: self.tail_arm_m,
            incidence_rad: self.incidence_rad,
            speed_ratio: self.speed_ratio,
            x_ac_mac: self.x_ac_mac.unwrap_or(0.25),
            cm_ac: self.cm_ac,
            cn_w_alpha: self.cn_w_alpha.unwrap_or(1.0),
            cn_h_alpha: self.cn_h_alpha,
            cn_h_delta: self.cn_h_delta.unwrap_or(1.0),
            downwash_gradient: self.downwash_gradient,
            alpha0_rad: self.alpha0_rad.unwrap_or(0.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::statics::StaticsReport;

    /// The report of the illustrative tailplane aircraft at its condition (`[statics]` and
    /// condition from the built-in file).
    fn report() -> StaticsReport {
        let a = crate::aircraft::database::builtin("illustrative-tailplane")
            .expect("a built-in aircraft");
        let statics = a.statics.as_ref().expect("it has a [statics] section");
        statics.report(&a.name, &a.conditions[0])
    }

    #[test]
    fn the_values_are_in_the_order_of_the_keys_and_serialize_by_key() {
        let r = report();
        let keys: Vec<_> = r.values.iter().map(|v| v.key).collect();
        assert_eq!(keys, StaticsReport::KEYS);
        let json = serde_json::to_value(&r).expect("the report serializes");
        let object = json["values"].as_object().expect("values by key");
        assert_eq!(object.len(), StaticsReport::KEYS.len());
        let xn = r.get("xn_fix_mac").and_then(|v| v.value).expect("a neutral point");
        assert_eq!(json["values"]["xn_fix_mac"]["value"].as_f64(), Some(xn));
        assert_eq!(json["values"]["xn_fix_mac"]["symbol"].as_str(), Some("xn,fix/c̄"));
        assert!(json["values"]["xn_fix_mac"].get("key").is_none());
    }

    /// The tail load is the equilibrium's tail normal force times (Vh/V)² ½ρV² Sh, and the
    /// report's margins are differences of its own points.
    #[test]
    fn the_report_is_consistent_with_its_models() {
        let r = report();
        let v = |k: &str| r.get(k).and_then(|v| v.value).unwrap_or_else(|| panic!("{k}"));
        assert!((v("static_margin_fix") - (v("xn_fix_mac") - v("xcg_mac"))).abs() < 1e-15);
        assert!((v("manoeuvre_margin_free") - (v("xm_free_mac") - v("xcg_mac"))).abs() < 1e-15);
        assert!((v("manoeuvre_gap_mac") - (v("xm_fix_mac") - v("xn_fix_mac"))).abs() < 1e-15);
        assert!((v("Cma") - v("CNa") * (v("xcg_mac") - v("xn_fix_mac"))).abs() < 1e-12);
        assert!((v("dde_da") - -v("Cma") / v("Cmde")).abs() < 1e-12);
    }
}
