//! `phugoid atmosphere`: the US Standard Atmosphere 1976 as a table.

use crate::Global;
use crate::failure::{CommandResult, Failure};
use crate::table::{Table, sig};
use crate::units::{self, FT_M, Value};
use phugoid::atmosphere::{ALTITUDE_RANGE_M, AtmosphereError, AtmosphereState, us1976_offset};
use std::io::Write as _;

/// Unit of bare-number altitudes on the command line.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum AltitudeUnit {
    /// Metres.
    M,
    /// International feet (0.3048 m).
    Ft,
}

/// The unit system of the table.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnitSystem {
    /// SI: m, K, Pa, kg/m3, m/s, Pa s, m2/s.
    Si,
    /// English (US customary): ft, °R, lbf/ft2, slug/ft3, ft/s, slug/(ft s), ft2/s.
    Us,
}

/// Exact conversions of the English units: lbf in N, °R in K.
pub const LBF_N: f64 = 4.448_221_615_260_5;
/// Kelvin per degree Rankine.
pub const RANKINE_K: f64 = 1.0 / 1.8;
/// Pa per lbf/ft².
pub const PSF_PA: f64 = LBF_N / (FT_M * FT_M);
/// kg/m³ per slug/ft³.
pub const SLUG_FT3_KG_M3: f64 = LBF_N / FT_M / (FT_M * FT_M * FT_M);

/// Arguments of `phugoid atmosphere`.
#[derive(clap::Args)]
#[command(after_help = "Altitudes are geometric (above mean sea level), -5000 to 86000 m. Each \
takes a unit suffix: m, ft, km, or a flight level FLnnn (pressure altitude nnn*100 ft); a bare \
number is in the unit of --unit (metres by default). A negative altitude with a suffix needs \
-- before it: phugoid atmosphere -- -500ft.\n\
Output is SI: T [K], p [Pa], rho [kg/m3], a [m/s], mu [Pa s], nu [m2/s]; --units us prints \
ft, degR, lbf/ft2, slug/ft3, ft/s, slug/(ft s), ft2/s. The altitude columns Z and H are in ft \
with --unit ft or --units us. JSON is always SI.\n\n\
Example:\n  phugoid atmosphere 0 1000 11000 20000\n  phugoid atmosphere -- -500 FL350 36089ft\n  \
phugoid atmosphere 0 10000 30000 --unit ft --units us\n  \
phugoid atmosphere 0 10000 30000 --unit ft --offset 10 --json")]
pub struct Args {
    /// Geometric altitudes Z: m, ft, km or FLnnn (a bare number is in the unit of --unit, m by
    /// default).
    #[arg(required = true, allow_negative_numbers = true, value_parser = units::altitude_arg, value_name = "ALTITUDE")]
    pub altitudes: Vec<Value>,
    /// Unit of the altitudes given as bare numbers; also the unit of the Z and H columns.
    #[arg(long, value_enum, default_value = "m")]
    pub unit: AltitudeUnit,
    /// Units of the table: si or us (English). JSON stays SI.
    #[arg(long, value_enum, default_value = "si")]
    pub units: UnitSystem,
    /// Temperature offset ΔT from the standard day, K (ISA + ΔT: standard pressure, T + ΔT).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true, value_parser = finite, value_name = "KELVIN")]
    pub offset: f64,
}

/// One row of `phugoid atmosphere --json`: the library's [`AtmosphereState`] (its serde keys)
/// and the altitude as the user gave it.
#[derive(serde::Serialize)]
struct JsonRow<'a> {
    /// The altitude as given on the command line (the number; 350 for FL350), in
    /// `altitude_unit`.
    altitude_given: f64,
    /// The unit of the altitude given: "m", "ft" or "FL".
    altitude_unit: &'static str,
    /// The geometric altitude Z in international feet.
    altitude_ft: f64,
    /// The atmosphere there.
    #[serde(flatten)]
    state: &'a AtmosphereState,
}

/// A finite number (clap value parser): "nan" and "inf" are usage errors.
fn finite(text: &str) -> Result<f64, String> {
    let x: f64 = text.trim().parse().map_err(|_| format!("'{text}' is not a number"))?;
    if x.is_finite() { Ok(x) } else { Err(format!("'{text}' is not a finite number")) }
}

/// The altitude as typed: "FL350", "10000ft", or the bare number.
fn as_typed(v: &Value) -> String {
    match (v.unit, v.bare) {
        ("FL", _) => format!("FL{}", v.given),
        (_, true) => format!("{}", v.given),
        (unit, false) => format!("{}{unit}", v.given),
    }
}

/// Run `phugoid atmosphere`.
pub fn run(args: Args, global: Global) -> CommandResult {
    // A bare number is in the unit of --unit.
    let altitudes: Vec<Value> = args
        .altitudes
        .iter()
        .map(|v| match (v.bare, args.unit) {
            (true, AltitudeUnit::Ft) => Value { si: v.given * FT_M, unit: "ft", ..*v },
            _ => *v,
        })
        .collect();
    let mut states = Vec::with_capacity(altitudes.len());
    for v in &altitudes {
        let s = us1976_offset(v.si, args.offset).map_err(|e| {
            let (lo, hi) = ALTITUDE_RANGE_M;
            let given = as_typed(v);
            let context = match e {
                AtmosphereError::TemperatureOffset { .. } => {
                    format!("--offset {} K at altitude {given}", args.offset)
                }
                _ => format!(
                    "altitude {given} (Z = {} m): the model covers {lo} to {hi} m ({:.0} to {:.0} ft)",
                    sig(v.si, 6),
                    lo / FT_M,
                    hi / FT_M
                ),
            };
            Failure::Data(anyhow::Error::new(e).context(context))
        })?;
        states.push((*v, s));
    }
    if global.json {
        let rows: Vec<JsonRow> = states
            .iter()
            .map(|(v, s)| JsonRow {
                altitude_given: v.given,
                altitude_unit: v.unit,
                altitude_ft: s.altitude_m / FT_M,
                state: s,
            })
            .collect();
        // Through `serde_json::Value`, whose objects keep their keys sorted: the rows print
        // with the keys in alphabetical order, the library's fields among the command's.
        let rows = serde_json::to_value(&rows).map_err(anyhow::Error::from)?;
        outln!("{}", serde_json::to_string_pretty(&rows).map_err(anyhow::Error::from)?);
        return Ok(());
    }
    let us = args.units == UnitSystem::Us;
    let (length, to_length) =
        if us || args.unit == AltitudeUnit::Ft { ("ft", 1.0 / FT_M) } else { ("m", 1.0) };
    // A column with the altitudes as typed when some were not bare numbers in the Z column's
    // unit, so that FL350 or 10000ft visibly became the Z printed.
    let typed_column = altitudes.iter().any(|v| v.unit != length);
    let mut header: Vec<String> = Vec::new();
    if typed_column {
        header.push("given".into());
    }
    header.push(format!("Z [{length}]"));
    header.push(format!("H [{length}]"));
    if us {
        header.extend(
            [
                "T [degR]",
                "p [lbf/ft2]",
                "rho [slug/ft3]",
                "a [ft/s]",
                "mu [slug/(ft s)]",
                "nu [ft2/s]",
            ]
            .map(String::from),
        );
    } else {
        header.extend(
            ["T [K]", "p [Pa]", "rho [kg/m3]", "a [m/s]", "mu [Pa s]", "nu [m2/s]"]
                .map(String::from),
        );
    }
    let mut table = Table::new(header);
    for (v, s) in &states {
        let mut row = Vec::new();
        if typed_column {
            row.push(as_typed(v));
        }
        row.push(if v.unit == length {
            format!("{}", v.given)
        } else {
            format!("{:.2}", s.altitude_m * to_length)
        });
        row.push(format!("{:.2}", s.geopotential_altitude_m * to_length));
        if us {
            // μ in slug/(ft s) = lbf s/ft²: Pa s over Pa per lbf/ft².
            row.extend([
                format!("{:.3}", s.temperature_k / RANKINE_K),
                sig(s.pressure_pa / PSF_PA, 7),
                sig(s.density_kg_m3 / SLUG_FT3_KG_M3, 7),
                format!("{:.3}", s.speed_of_sound_m_s / FT_M),
                format!("{:.5e}", s.dynamic_viscosity_pa_s / PSF_PA),
                format!("{:.5e}", s.kinematic_viscosity_m2_s / (FT_M * FT_M)),
            ]);
        } else {
            row.extend([
                format!("{:.3}", s.temperature_k),
                sig(s.pressure_pa, 6),
                sig(s.density_kg_m3, 6),
                format!("{:.3}", s.speed_of_sound_m_s),
                format!("{:.5e}", s.dynamic_viscosity_pa_s),
                format!("{:.5e}", s.kinematic_viscosity_m2_s),
            ]);
        }
        table.row(row);
    }
    let system = if us { ", English units" } else { "" };
    if args.offset != 0.0 {
        outln!(
            "US Standard Atmosphere 1976, ISA {:+} K (standard pressure, offset temperature){system}",
            args.offset
        );
    } else {
        outln!("US Standard Atmosphere 1976{system}");
    }
    out!("{}", table.render());
    Ok(())
}
