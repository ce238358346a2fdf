//! `phugoid airdata`: all airspeeds and the Mach number at one flight condition.

use crate::Global;
use crate::commands::atmosphere::{PSF_PA, RANKINE_K, SLUG_FT3_KG_M3, UnitSystem};
use crate::failure::{CommandResult, Failure};
use crate::table::{Table, sig};
use crate::units::{self, FT_M, KT_M_S, Value};
use phugoid::airdata::AirData;
use phugoid::atmosphere::{AtmosphereError, us1976_offset};
use serde::Serialize;
use std::io::Write as _;

/// `phugoid airdata --json`: the library's [`AirData`] (its serde keys), which speed was
/// given, and the atmosphere it was computed in.
#[derive(Serialize)]
struct JsonReport<'a> {
    /// The speed given on the command line: "TAS", "EAS", "CAS" or "Mach".
    given: &'static str,
    /// The number given for that speed, in `given_unit` (what the user typed, before any
    /// conversion: 120 for `--cas 120kt`).
    given_value: f64,
    /// The unit that number was read in: "m/s", "kt", "km/h", "ft/s", "mph" (a bare number is
    /// "m/s"), or "-" for a Mach number.
    given_unit: &'static str,
    /// The number given for the altitude, in `altitude_unit` (350 for FL350).
    altitude_given: f64,
    /// The unit of the altitude given: "m", "ft" or "FL".
    altitude_unit: &'static str,
    /// The air data.
    #[serde(flatten)]
    air_data: &'a AirData,
    /// Geometric altitude Z, m.
    altitude_m: f64,
    /// Temperature offset ΔT from the standard day, K.
    #[serde(rename = "temperature_offset_K")]
    temperature_offset_k: f64,
    /// Temperature T, K.
    #[serde(rename = "temperature_K")]
    temperature_k: f64,
    /// Static pressure p, Pa.
    #[serde(rename = "pressure_Pa")]
    pressure_pa: f64,
    /// Density ρ, kg/m³.
    density_kg_m3: f64,
    /// Speed of sound a, m/s.
    speed_of_sound_m_s: f64,
}

/// Arguments of `phugoid airdata`.
#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("speed").required(true).args(["tas", "eas", "cas", "mach"])))]
#[command(
    after_help = "Speeds take a unit suffix: m/s, kt (knots), km/h, ft/s or mph, e.g. 120kt \
or 61.7m/s; a bare number is m/s. The header repeats the speed and altitude as understood.\n\
Altitudes take m, ft, km or a flight level FLnnn (pressure altitude nnn*100 ft), e.g. 10000ft or \
FL350; a bare number is metres (geometric, -5000 to 86000 m).\n\
CAS uses the compressible Pitot relations, subsonic and (above Mach 1) Rayleigh.\n\
--units us prints the tables in ft/s, kt, mph, lbf/ft2, degR, slug/ft3; JSON stays SI.\n\n\
Example:\n  phugoid airdata --altitude 3048 --cas 120kt\n  phugoid airdata --altitude FL350 --mach 0.8 --units us\n  \
phugoid airdata --altitude 30000ft --mach 0.8 --json"
)]
pub struct Args {
    /// Geometric altitude Z: m, ft, km or FLnnn (a bare number is m), e.g. 10000ft.
    #[arg(long, allow_hyphen_values = true, value_parser = units::altitude_arg, value_name = "ALTITUDE")]
    pub altitude: Value,
    /// True airspeed V: m/s, kt, km/h, ft/s or mph (a bare number is m/s), e.g. 250kt.
    #[arg(long, allow_hyphen_values = true, value_parser = units::speed_arg, value_name = "SPEED")]
    pub tas: Option<Value>,
    /// Equivalent airspeed V_e = V √(ρ/ρ0) (a bare number is m/s).
    #[arg(long, allow_hyphen_values = true, value_parser = units::speed_arg, value_name = "SPEED")]
    pub eas: Option<Value>,
    /// Calibrated airspeed V_c (a bare number is m/s).
    #[arg(long, allow_hyphen_values = true, value_parser = units::speed_arg, value_name = "SPEED")]
    pub cas: Option<Value>,
    /// Mach number M = V/a.
    #[arg(long, allow_negative_numbers = true, value_parser = non_negative, value_name = "MACH")]
    pub mach: Option<f64>,
    /// Temperature offset ΔT from the standard day, K.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true, value_parser = finite, value_name = "KELVIN")]
    pub offset: f64,
    /// Units of the tables: si or us (English). JSON stays SI.
    #[arg(long, value_enum, default_value = "si")]
    pub units: UnitSystem,
}

fn finite(text: &str) -> Result<f64, String> {
    let x: f64 = text.trim().parse().map_err(|_| format!("'{text}' is not a number"))?;
    if x.is_finite() { Ok(x) } else { Err(format!("'{text}' is not a finite number")) }
}

fn non_negative(text: &str) -> Result<f64, String> {
    let x = finite(text)?;
    if x >= 0.0 { Ok(x) } else { Err(format!("'{text}' is negative")) }
}

/// Run `phugoid airdata`.
pub fn run(args: Args, global: Global) -> CommandResult {
    let altitude = args.altitude;
    let atm = us1976_offset(altitude.si, args.offset).map_err(|e| {
        let given = altitude.describe("m");
        let context = match e {
            AtmosphereError::TemperatureOffset { .. } => {
                format!("--offset {} K at --altitude {given}", args.offset)
            }
            _ => format!(
                "--altitude {given}: the model covers -5000 to 86000 m (-16404 to 282152 ft)"
            ),
        };
        Failure::Data(anyhow::Error::new(e).context(context))
    })?;
    let speed_value = |v: Value| (v.given, v.unit, v.describe("m/s"));
    let (given, symbol, data, (given_value, given_unit, speed)) =
        match (args.tas, args.eas, args.cas, args.mach) {
            (Some(v), ..) => ("TAS", "V", AirData::from_tas(&atm, v.si), speed_value(v)),
            (_, Some(v), ..) => ("EAS", "V_e", AirData::from_eas(&atm, v.si), speed_value(v)),
            (_, _, Some(v), _) => ("CAS", "V_c", AirData::from_cas(&atm, v.si), speed_value(v)),
            (.., Some(m)) => ("Mach", "M", AirData::from_mach(&atm, m), (m, "-", format!("{m}"))),
            _ => return Err(Failure::usage("give one of --tas, --eas, --cas, --mach")),
        };
    let d = data.map_err(|e| {
        Failure::Data(anyhow::Error::new(e).context(format!("--{}", given.to_lowercase())))
    })?;
    if global.json {
        let out = JsonReport {
            given,
            given_value,
            given_unit,
            altitude_given: altitude.given,
            altitude_unit: altitude.unit,
            air_data: &d,
            altitude_m: atm.altitude_m,
            temperature_offset_k: atm.temperature_offset_k,
            temperature_k: atm.temperature_k,
            pressure_pa: atm.pressure_pa,
            density_kg_m3: atm.density_kg_m3,
            speed_of_sound_m_s: atm.speed_of_sound_m_s,
        };
        // Through `serde_json::Value`, whose objects keep their keys sorted: the keys print
        // in alphabetical order, the library's fields among the atmosphere's.
        let out = serde_json::to_value(&out).map_err(anyhow::Error::from)?;
        outln!("{}", serde_json::to_string_pretty(&out).map_err(anyhow::Error::from)?);
        return Ok(());
    }
    // What was understood: the speed with its unit (a bare number says it is m/s), the
    // altitude likewise.
    let altitude_words = if altitude.bare || altitude.unit == "m" {
        format!(
            "Z = {} m ({:.0} ft)",
            phugoid::number::Compact(altitude.given),
            atm.altitude_m / FT_M
        )
    } else {
        format!("Z = {}", altitude.describe("m"))
    };
    outln!(
        "Air data at {altitude_words}, US Standard Atmosphere 1976{}, from {given} {symbol} = {speed}",
        if atm.temperature_offset_k != 0.0 {
            format!(" ISA {:+} K", atm.temperature_offset_k)
        } else {
            String::new()
        }
    );
    let us = args.units == UnitSystem::Us;
    let speeds: [(&str, f64); 3] = if us {
        [("[ft/s]", FT_M), ("[kt]", KT_M_S), ("[mph]", 1609.344 / 3600.0)]
    } else {
        [("[m/s]", 1.0), ("[kt]", KT_M_S), ("[km/h]", 1.0 / 3.6)]
    };
    let mut table = Table::new(["quantity", speeds[0].0, speeds[1].0, speeds[2].0]);
    for (name, v) in [("TAS  V", d.tas_m_s), ("EAS  V_e", d.eas_m_s), ("CAS  V_c", d.cas_m_s)] {
        let mut row = vec![name.to_string()];
        row.extend(speeds.iter().map(|(_, size)| sig(v / size, 6)));
        table.row(row);
    }
    out!("{}", table.render());
    outln!();
    let mut more = Table::new(["quantity", "value", "unit"]);
    let mut add = |name: &str, value: f64, unit: &str| {
        more.row([name.to_string(), sig(value, 6), unit.to_string()]);
    };
    add("Mach M", d.mach, "-");
    if us {
        add("dynamic pressure q", d.dynamic_pressure_pa / PSF_PA, "lbf/ft2");
        add("impact pressure q_c", d.impact_pressure_pa / PSF_PA, "lbf/ft2");
        add("Reynolds number per foot", d.reynolds_per_m * FT_M, "per ft");
        add("temperature T", atm.temperature_k / RANKINE_K, "degR");
        add("pressure p", atm.pressure_pa / PSF_PA, "lbf/ft2");
        add("density rho", atm.density_kg_m3 / SLUG_FT3_KG_M3, "slug/ft3");
        add("speed of sound a", atm.speed_of_sound_m_s / FT_M, "ft/s");
    } else {
        add("dynamic pressure q", d.dynamic_pressure_pa, "Pa");
        add("impact pressure q_c", d.impact_pressure_pa, "Pa");
        add("Reynolds number per metre", d.reynolds_per_m, "per m");
        add("temperature T", atm.temperature_k, "K");
        add("pressure p", atm.pressure_pa, "Pa");
        add("density rho", atm.density_kg_m3, "kg/m3");
        add("speed of sound a", atm.speed_of_sound_m_s, "m/s");
    }
    out!("{}", more.render());
    Ok(())
}
