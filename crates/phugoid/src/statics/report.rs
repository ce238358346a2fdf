//! The static-stability report of an aircraft's `[statics]` section at one condition and cg
//! (notes ch. 5, 8): what `phugoid statics` prints and `phugoid.statics(...).report()` returns.
//!
//! Every value is computed here from the models of this module's siblings, once, for both
//! front ends: the neutral and manoeuvre points stick fixed and free (pull-up), the static and
//! manoeuvre margins, CNα, Cmα, Cmδ, dδe/dα, dδe/dn, dFe/dn, the elevator deflection of moment
//! equilibrium δe and the tail load Lh. Each value carries its symbol, its unit, the formula
//! or data it came from and, when the aircraft lacks the data for it, a note saying which data
//! instead of a number, never a guess.
//!
//! Conventions are those of [`crate::statics`]: positions as fractions of c̄ aft of the
//! leading edge of the MAC, angles rad, forces N, δe positive trailing edge down, Fe positive
//! push, Lh positive up.
//!
//! This module takes the models and the flight as plain numbers ([`Models`], [`Flight`]);
//! [`StaticsData::report`](crate::aircraft::statics::StaticsData::report) builds them from an
//! aircraft's `[statics]` section and a condition (the `aircraft` module builds on `statics`,
//! not the reverse).

use super::equilibrium::Equilibrium;
use super::manoeuvre::{self, Manoeuvre, PitchDamping};
use super::{StickFixed, StickForceBias, StickFree};
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};

/// The stick-fixed and stick-free models of an aircraft with the wing of a condition, and its
/// pitch damping, or for each what data it lacks
/// ([`StaticsData::models`](crate::aircraft::statics::StaticsData::models) builds them from a
/// `[statics]` section).
#[derive(Debug, Clone)]
pub struct Models {
    /// The stick-fixed model (Cm(CN), xn,fix, δe(Ve)), or the `[statics]` keys it lacks.
    pub fixed: Result<StickFixed, String>,
    /// The stick-free model (floating elevator, xn,free, Fe(Ve)), or what it lacks (the
    /// stick-fixed model's data and/or the elevator hinge-moment data).
    pub free: Result<StickFree, String>,
    /// The pitch damping Cmq (per qc̄/V) with the condition's μc = m/(ρSc̄), for the manoeuvre
    /// values: the condition's symmetric Cmq, else `[statics] Cmq`, else what is missing.
    pub damping: Result<PitchDamping, String>,
}

/// The flight condition of a report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flight {
    /// The cg xcg/c̄ aft of the leading edge of the MAC, if known.
    pub x_cg_mac: Option<f64>,
    /// The normal-force coefficient CN = W/(½ρV²S) of the steady flight, -.
    pub normal_force_coefficient: f64,
    /// The weight W, N.
    pub weight_n: f64,
    /// The dynamic pressure ½ρV², Pa.
    pub dynamic_pressure_pa: f64,
}

/// One value of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticsValue {
    /// The key of the value (`xn_fix_mac`, `Cma`, `dFe_dn_n`, …): the JSON key of
    /// `phugoid statics --json`, with the unit as its suffix where it has one.
    #[serde(skip)]
    pub key: &'static str,
    /// The quantity in the notes' words, with its formula (e.g. "stick-fixed neutral point
    /// xn,fix/c̄").
    pub quantity: &'static str,
    /// The notes' symbol alone (e.g. "xn,fix/c̄", "Cmα", "dFe/dn").
    pub symbol: &'static str,
    /// The value in `unit`, `None` when it needs data the aircraft lacks.
    pub value: Option<f64>,
    /// The SI unit of `value` ("-" for a ratio or a fraction of c̄, "1/rad", "rad", "N").
    pub unit: &'static str,
    /// The formula or data it came from.
    pub from: &'static str,
    /// Why it is absent, when it is.
    pub note: Option<String>,
}

/// The static-stability report of one aircraft at one condition and cg.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticsReport {
    /// The aircraft's name.
    pub aircraft: String,
    /// The condition's name.
    pub condition: String,
    /// Where the `[statics]` numbers come from, if the section says.
    pub source: Option<String>,
    /// The values in the order of the printed table (see [`StaticsReport::KEYS`]); serialized
    /// as one object by key.
    #[serde(serialize_with = "by_key")]
    pub values: Vec<StaticsValue>,
}

fn by_key<S: Serializer>(values: &[StaticsValue], s: S) -> Result<S::Ok, S::Error> {
    let mut map = s.serialize_map(Some(values.len()))?;
    for v in values {
        map.serialize_entry(v.key, v)?;
    }
    map.end()
}

/// Both results, or the first one's reason (then the second's).
fn both<A: Clone, B: Clone>(
    a: &Result<A, String>,
    b: &Result<B, String>,
) -> Result<(A, B), String> {
    match (a, b) {
        (Ok(a), Ok(b)) => Ok((a.clone(), b.clone())),
        (Err(e), _) | (_, Err(e)) => Err(e.clone()),
    }
}

/// A value of the report from `x`: the number, or the reason it is absent.
fn value(
    key: &'static str,
    symbol: &'static str,
    quantity: &'static str,
    unit: &'static str,
    from: &'static str,
    x: Result<f64, String>,
) -> StaticsValue {
    let (value, note) = match x {
        Ok(v) => (Some(v), None),
        Err(note) => (None, Some(note)),
    };
    StaticsValue { key, quantity, symbol, value, unit, from, note }
}

impl StaticsReport {
    /// The keys of the values, in the order of [`StaticsReport::values`].
    pub const KEYS: [&'static str; 19] = [
        "xcg_mac",
        "CN",
        "CNa",
        "xn_fix_mac",
        "xn_free_mac",
        "xm_fix_mac",
        "xm_free_mac",
        "manoeuvre_gap_mac",
        "static_margin_fix",
        "static_margin_free",
        "manoeuvre_margin_fix",
        "manoeuvre_margin_free",
        "Cma",
        "Cmde",
        "dde_da",
        "dde_dn_rad",
        "dFe_dn_n",
        "elevator_trim_rad",
        "tail_load_n",
    ];

    /// The report of the aircraft `aircraft` (its static-stability data from `source`) at the
    /// condition `condition`, flown as `flight`, with the `models` of its data. The manoeuvre
    /// values are for a pull-up; the stick force per g has no downspring or bobweight.
    pub fn new(
        aircraft: &str,
        condition: &str,
        source: Option<&str>,
        models: &Models,
        flight: &Flight,
    ) -> Self {
        let Models { fixed, free, damping } = models;
        let xcg = flight
            .x_cg_mac
            .ok_or_else(|| "needs the cg: give --cg X or the condition's xcg".to_string());
        let cn = flight.normal_force_coefficient;
        let weight = flight.weight_n;
        let fx_cg = both(fixed, &xcg);
        let fr_cg = both(free, &xcg);
        let bias = StickForceBias::default();
        let pull_up = Manoeuvre::PullUp;
        let xm_fix = both(fixed, damping)
            .map(|(f, d)| manoeuvre::manoeuvre_point_fixed_mac(&f, &d, pull_up));
        let xm_free =
            both(free, damping).map(|(f, d)| manoeuvre::manoeuvre_point_free_mac(&f, &d, pull_up));
        let equilibrium = fx_cg.clone().map(|(f, x)| Equilibrium::solve(&f.wing, &f.tail, x, cn));
        let values = vec![
            value(
                "xcg_mac",
                "xcg/c̄",
                "centre of gravity xcg/c̄",
                "-",
                "--cg, else the condition's xcg",
                xcg.clone(),
            ),
            value(
                "CN",
                "CN",
                "normal force CN = W/(½ρV²S) at the condition",
                "-",
                "the condition's m, ρ, V, S",
                Ok(cn),
            ),
            value(
                "CNa",
                "CNα",
                "CNα = CNwα + CNhα (1 − dε/dα)(Vh/V)² Sh/S",
                "1/rad",
                "[statics] CNwa, CNha, deda, Vh_V, Sh",
                fixed.as_ref().map(StickFixed::cn_alpha).map_err(Clone::clone),
            ),
            value(
                "xn_fix_mac",
                "xn,fix/c̄",
                "stick-fixed neutral point xn,fix/c̄",
                "-",
                "xw + (CNhα/CNα)(1 − dε/dα)(Vh/V)² Sh lh/(S c̄) (delft-notes §4.3 [D])",
                fixed.as_ref().map(StickFixed::neutral_point_mac).map_err(Clone::clone),
            ),
            value(
                "xn_free_mac",
                "xn,free/c̄",
                "stick-free neutral point xn,free/c̄",
                "-",
                "xn,fix with CNhα,free = CNhα − CNhδ Chα/Chδ (delft-notes §4.3 [D])",
                free.as_ref().map(StickFree::neutral_point_mac).map_err(Clone::clone),
            ),
            value(
                "xm_fix_mac",
                "xm,fix/c̄",
                "stick-fixed manoeuvre point xm,fix/c̄ (pull-up)",
                "-",
                "xn,fix − Cmq/(2μc) (delft-notes §4.3 [D])",
                xm_fix.clone(),
            ),
            value(
                "xm_free_mac",
                "xm,free/c̄",
                "stick-free manoeuvre point xm,free/c̄ (pull-up)",
                "-",
                "zero of dFe/dn in xcg (statics::manoeuvre, derived [D])",
                xm_free.clone(),
            ),
            value(
                "manoeuvre_gap_mac",
                "(xm,fix − xn,fix)/c̄",
                "xm,fix − xn,fix = −Cmq/(2μc)",
                "-",
                "Cmq and the condition's μc",
                damping.as_ref().map(|d| -d.cm_q / (2.0 * d.mu_c)).map_err(Clone::clone),
            ),
            value(
                "static_margin_fix",
                "(xn,fix − xcg)/c̄",
                "static margin stick fixed (xn,fix − xcg)/c̄",
                "-",
                "xn,fix and xcg",
                fx_cg.clone().map(|(f, x)| f.static_margin(x)),
            ),
            value(
                "static_margin_free",
                "(xn,free − xcg)/c̄",
                "static margin stick free (xn,free − xcg)/c̄",
                "-",
                "xn,free and xcg",
                fr_cg.clone().map(|(f, x)| f.neutral_point_mac() - x),
            ),
            value(
                "manoeuvre_margin_fix",
                "(xm,fix − xcg)/c̄",
                "manoeuvre margin stick fixed (xm,fix − xcg)/c̄",
                "-",
                "xm,fix and xcg",
                both(&xm_fix, &xcg).map(|(m, x)| m - x),
            ),
            value(
                "manoeuvre_margin_free",
                "(xm,free − xcg)/c̄",
                "manoeuvre margin stick free (xm,free − xcg)/c̄",
                "-",
                "xm,free and xcg",
                both(&xm_free, &xcg).map(|(m, x)| m - x),
            ),
            value(
                "Cma",
                "Cmα",
                "Cmα = CNα (xcg − xn,fix)/c̄",
                "1/rad",
                "stick-fixed model (delft-notes §4.3 [D])",
                fx_cg.clone().map(|(f, x)| f.cm_alpha(x)),
            ),
            value(
                "Cmde",
                "Cmδ",
                "Cmδ at constant CN = −CNhδ (Vh/V)² Sh (lh − (xn,fix − xw))/(S c̄)",
                "1/rad",
                "stick-fixed model (statics::stick_fixed)",
                fixed.as_ref().map(StickFixed::cm_delta).map_err(Clone::clone),
            ),
            value(
                "dde_da",
                "dδe/dα",
                "dδe/dα = −Cmα/Cmδ",
                "-",
                "delft-notes §4.1 [R]",
                fx_cg.clone().map(|(f, x)| f.elevator_per_alpha(x)),
            ),
            value(
                "dde_dn_rad",
                "dδe/dn",
                "stick displacement per g dδe/dn (pull-up)",
                "rad",
                "−(CN/Cmδ)[(xcg − xn,fix)/c̄ + Cmq/(2μc)] (delft-notes §4.3 [D])",
                both(&fx_cg, damping)
                    .map(|((f, x), d)| manoeuvre::elevator_per_g(&f, x, cn, &d, pull_up)),
            ),
            value(
                "dFe_dn_n",
                "dFe/dn",
                "stick force per g dFe/dn (pull-up, push positive)",
                "N",
                "statics::manoeuvre::stick_force_per_g (derived [D]), no bobweight",
                both(&fr_cg, damping).map(|((f, x), d)| {
                    manoeuvre::stick_force_per_g(&f, x, weight, &d, pull_up, &bias)
                }),
            ),
            value(
                "elevator_trim_rad",
                "δe",
                "elevator deflection for moment equilibrium δe",
                "rad",
                "notes ch. 5 equilibrium (statics::equilibrium)",
                equilibrium.as_ref().map(|e| e.elevator_rad).map_err(Clone::clone),
            ),
            value(
                "tail_load_n",
                "Lh",
                "tail load Lh = CNh (Vh/V)² ½ρV² Sh (up positive)",
                "N",
                "notes ch. 5 equilibrium at the condition's ½ρV²",
                both(fixed, &equilibrium)
                    .map(|(f, e)| e.tail_load_n(&f.wing, &f.tail, flight.dynamic_pressure_pa)),
            ),
        ];
        Self {
            aircraft: aircraft.to_owned(),
            condition: condition.to_owned(),
            source: source.map(str::to_owned),
            values,
        }
    }

    /// The value of `key` (one of [`StaticsReport::KEYS`]), if the report has it.
    pub fn get(&self, key: &str) -> Option<&StaticsValue> {
        self.values.iter().find(|v| v.key == key)
    }
}
