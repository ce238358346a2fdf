//! Physical values on the command line, as users write them: a number with an optional unit
//! suffix (`0.3deg`, `120kt`, `10000ft`, `FL350`, `2min`), converted to SI.
//!
//! A bare number keeps the SI meaning documented for its argument (`--help` says which: rad
//! for control amplitudes, deg for Euler angles, m/s, m, s). The parser is here, in the
//! library, so that the command line and the Python module read values alike (the input specs of
//! [`crate::response::spec`]); the physics takes SI `f64`s.
//!
//! Each kind of quantity has one table of units ([`ANGLE`], [`SPEED`], [`ALTITUDE`],
//! [`TIME`], [`FORCE`], [`LENGTH`], [`ANGULAR_RATE`]); [`parse`] reads a value against one table, and the `*_arg` functions are clap
//! value parsers with the bare-number meaning of the commands. To take units in a new
//! argument, use one of these, or `parse(text, &TIME, "s")` for a custom default.
//!
//! Altitudes: `m`, `ft` and `km` are geometric altitude Z; `FLnnn` is a flight level, the pressure
//! altitude nnn·100 ft, i.e. geopotential altitude H = nnn·100 ft in the US Standard
//! Atmosphere 1976, converted to Z with H = r0 Z/(r0 + Z) (FL350: H = 10 668 m, Z = 10 686 m).
//! The temperature offset of `--offset` keeps the standard pressure, so a flight level is the
//! same Z on any day of the model.

use crate::atmosphere::geometric_altitude_m;
use crate::number::Compact;

/// Metres per international foot (exact).
pub const FT_M: f64 = 0.3048;
/// Metres per second per knot (1852 m per hour, exact).
pub const KT_M_S: f64 = 1852.0 / 3600.0;

/// Why a value with a unit could not be read. Each message names the text as given (and, for
/// an unknown unit, the units that are accepted), one line, as clap prints it under the
/// argument.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum UnitError {
    /// The number part is not a number.
    #[error("'{text}' is not a number")]
    NotANumber {
        /// The value as given.
        text: String,
    },
    /// The number part is NaN or infinite.
    #[error("'{text}' is not a finite number")]
    NotFinite {
        /// The value as given.
        text: String,
    },
    /// A negative flight level.
    #[error("'{text}' is negative: a flight level is FL0 or above")]
    NegativeFlightLevel {
        /// The value as given.
        text: String,
    },
    /// A negative value of a quantity that has no sign (a speed, an altitude, a time, …).
    #[error("'{text}' is negative")]
    Negative {
        /// The value as given.
        text: String,
    },
    /// A suffix that is not a unit of the quantity.
    #[error("unknown {quantity} unit '{suffix}' in '{text}': use {accepted}")]
    UnknownUnit {
        /// The quantity ("speed", "altitude", …).
        quantity: &'static str,
        /// The suffix as given.
        suffix: String,
        /// The value as given.
        text: String,
        /// The accepted units as a list ("m/s, kt, km/h, ft/s or mph").
        accepted: String,
    },
    /// A finite number whose SI value overflows.
    #[error("'{text}' is too large")]
    TooLarge {
        /// The value as given.
        text: String,
    },
}

/// One unit: the symbols users may write (the first is how it prints) and its size in SI.
#[derive(Debug, Clone, Copy)]
pub struct Unit {
    /// Accepted spellings, compared without case; the first is the canonical symbol.
    pub symbols: &'static [&'static str],
    /// SI units per this unit (rad, m/s, m or s).
    pub si: f64,
}

impl Unit {
    /// The canonical symbol ("deg", "kt", "ft", "min").
    pub fn symbol(&self) -> &'static str {
        self.symbols[0]
    }
}

/// One kind of quantity: its name (for messages) and units.
#[derive(Debug, Clone, Copy)]
pub struct Kind {
    /// "angle", "speed", "altitude", "time".
    pub name: &'static str,
    /// The units, SI first.
    pub units: &'static [Unit],
    /// Whether values below zero are physical (a speed is not).
    pub signed: bool,
}

/// Angles: rad, deg.
pub const ANGLE: Kind = Kind {
    name: "angle",
    units: &[
        Unit { symbols: &["rad"], si: 1.0 },
        Unit { symbols: &["deg", "°"], si: std::f64::consts::PI / 180.0 },
    ],
    signed: true,
};

/// Speeds: m/s, kt, km/h, ft/s, mph.
pub const SPEED: Kind = Kind {
    name: "speed",
    units: &[
        Unit { symbols: &["m/s"], si: 1.0 },
        Unit { symbols: &["kt", "kts"], si: KT_M_S },
        Unit { symbols: &["km/h"], si: 1000.0 / 3600.0 },
        Unit { symbols: &["ft/s"], si: FT_M },
        Unit { symbols: &["mph"], si: 1609.344 / 3600.0 },
    ],
    signed: false,
};

/// Geometric altitudes: m, ft, km (and flight levels `FLnnn`, see the module doc).
pub const ALTITUDE: Kind = Kind {
    name: "altitude",
    units: &[
        Unit { symbols: &["m"], si: 1.0 },
        Unit { symbols: &["ft"], si: FT_M },
        Unit { symbols: &["km"], si: 1000.0 },
    ],
    signed: true,
};

/// Times: s, ms, min.
pub const TIME: Kind = Kind {
    name: "time",
    units: &[
        Unit { symbols: &["s"], si: 1.0 },
        Unit { symbols: &["ms"], si: 1e-3 },
        Unit { symbols: &["min"], si: 60.0 },
    ],
    signed: true,
};

/// Pounds-force in newtons: 0.45359237 kg × 9.80665 m/s² (exact by definition).
pub const LBF_N: f64 = 0.453_592_37 * 9.806_65;

/// Forces: N, kN, lbf.
pub const FORCE: Kind = Kind {
    name: "force",
    units: &[
        Unit { symbols: &["N"], si: 1.0 },
        Unit { symbols: &["kN"], si: 1000.0 },
        Unit { symbols: &["lbf"], si: LBF_N },
    ],
    signed: true,
};

/// Lengths (not altitudes: no flight levels): m, ft, km.
pub const LENGTH: Kind = Kind {
    name: "length",
    units: &[
        Unit { symbols: &["m"], si: 1.0 },
        Unit { symbols: &["ft"], si: FT_M },
        Unit { symbols: &["km"], si: 1000.0 },
    ],
    signed: true,
};

/// Angular rates: rad/s, deg/s.
pub const ANGULAR_RATE: Kind = Kind {
    name: "angular rate",
    units: &[
        Unit { symbols: &["rad/s"], si: 1.0 },
        Unit { symbols: &["deg/s", "°/s"], si: std::f64::consts::PI / 180.0 },
    ],
    signed: true,
};

/// Speeds that have a direction (a crosswind component): the units of [`SPEED`], signed.
pub const SIGNED_SPEED: Kind = Kind { signed: true, ..SPEED };

/// A value read from the command line: what the user wrote and what it means in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Value {
    /// The value in SI (rad, m/s, geometric m, s).
    pub si: f64,
    /// The number as written (350 for `FL350`).
    pub given: f64,
    /// The unit as understood: the canonical symbol of the suffix, "FL", or the bare-number
    /// unit.
    pub unit: &'static str,
    /// No suffix was written: `unit` is the argument's default.
    pub bare: bool,
}

impl Value {
    /// What was understood, for an output header: "120 m/s (a bare number is m/s)",
    /// "120 kt = 61.7333 m/s", "FL350 = 10685.9 m".
    pub fn describe(&self, si_symbol: &str) -> String {
        if self.bare {
            format!("{} {} (a bare number is {})", Compact(self.given), self.unit, self.unit)
        } else if self.unit == "FL" {
            format!("FL{} = {} {si_symbol}", Compact(self.given), sig6(self.si))
        } else if self.unit == si_symbol {
            format!("{} {}", Compact(self.given), self.unit)
        } else {
            format!("{} {} = {} {si_symbol}", Compact(self.given), self.unit, sig6(self.si))
        }
    }
}

/// Six significant digits, trailing zeros dropped.
fn sig6(x: f64) -> String {
    crate::number::sig(x, 6)
}

/// A finite number, or an error naming the whole text.
fn number(text: &str, whole: &str) -> Result<f64, UnitError> {
    let x: f64 =
        text.trim().parse().map_err(|_| UnitError::NotANumber { text: whole.to_owned() })?;
    if x.is_finite() { Ok(x) } else { Err(UnitError::NotFinite { text: whole.to_owned() }) }
}

/// Split "120kt" into ("120", "kt"): the number is the longest prefix of digits, signs,
/// points and exponent letters.
fn split_unit(text: &str) -> (&str, &str) {
    let t = text.trim();
    let at = t
        .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E')))
        .unwrap_or(t.len());
    (t[..at].trim(), t[at..].trim())
}

/// Read `text` as a value of `kind`; a bare number is in the unit whose symbol is `bare`.
///
/// # Errors
/// [`UnitError`], whose messages are one line for clap ("unknown speed unit 'knots' in
/// '120knots': use m/s, kt, km/h, ft/s or mph").
pub fn parse(text: &str, kind: &Kind, bare: &'static str) -> Result<Value, UnitError> {
    let trimmed = text.trim();
    if kind.name == ALTITUDE.name
        && let Some(level) = trimmed.strip_prefix("FL").or_else(|| trimmed.strip_prefix("fl"))
    {
        let given = number(level, text)?;
        if given < 0.0 {
            return Err(UnitError::NegativeFlightLevel { text: text.to_owned() });
        }
        let si = geometric_altitude_m(given * 100.0 * FT_M);
        return Ok(Value { si, given, unit: "FL", bare: false });
    }
    let (digits, suffix) = split_unit(trimmed);
    let given = number(digits, text)?;
    if !kind.signed && given < 0.0 {
        return Err(UnitError::Negative { text: text.to_owned() });
    }
    let (unit, is_bare) = if suffix.is_empty() {
        let unit = kind.units.iter().find(|u| u.symbol() == bare).expect("bare unit in table");
        (unit, true)
    } else {
        let unit =
            kind.units.iter().find(|u| u.symbols.iter().any(|s| s.eq_ignore_ascii_case(suffix)));
        let unit = unit.ok_or_else(|| {
            let names: Vec<&str> = kind.units.iter().map(Unit::symbol).collect();
            let (last, rest) = names.split_last().expect("units");
            let extra = if kind.name == ALTITUDE.name { ", or FLnnn" } else { "" };
            UnitError::UnknownUnit {
                quantity: kind.name,
                suffix: suffix.to_owned(),
                text: text.to_owned(),
                accepted: format!("{} or {last}{extra}", rest.join(", ")),
            }
        })?;
        (unit, false)
    };
    let si = given * unit.si;
    if !si.is_finite() {
        return Err(UnitError::TooLarge { text: text.to_owned() });
    }
    Ok(Value { si, given, unit: unit.symbol(), bare: is_bare })
}

/// clap value parser: a speed, bare number m/s.
pub fn speed_arg(text: &str) -> Result<Value, UnitError> {
    parse(text, &SPEED, "m/s")
}

/// clap value parser: a geometric altitude, bare number m.
pub fn altitude_arg(text: &str) -> Result<Value, UnitError> {
    parse(text, &ALTITUDE, "m")
}

/// clap value parser: an angle, bare number deg (Euler angles).
pub fn angle_deg(text: &str) -> Result<Value, UnitError> {
    parse(text, &ANGLE, "deg")
}

/// clap value parser: an angle, bare number rad (control amplitudes, `response --input`).
pub fn angle_rad(text: &str) -> Result<Value, UnitError> {
    parse(text, &ANGLE, "rad")
}

/// clap value parser: a force, bare number N.
pub fn force_arg(text: &str) -> Result<Value, UnitError> {
    parse(text, &FORCE, "N")
}

/// clap value parser: a length, bare number m.
pub fn length_arg(text: &str) -> Result<Value, UnitError> {
    parse(text, &LENGTH, "m")
}

/// clap value parser: an angular rate, bare number rad/s.
pub fn angular_rate_arg(text: &str) -> Result<Value, UnitError> {
    parse(text, &ANGULAR_RATE, "rad/s")
}

/// clap value parser: a signed speed (a wind component), bare number m/s.
pub fn signed_speed_arg(text: &str) -> Result<Value, UnitError> {
    parse(text, &SIGNED_SPEED, "m/s")
}

/// clap value parser: an angular rate, bare number deg/s (turn and pitch rates).
pub fn rate_deg_s(text: &str) -> Result<Value, UnitError> {
    parse(text, &ANGULAR_RATE, "deg/s")
}

/// clap value parser: a time, bare number s.
pub fn time_arg(text: &str) -> Result<Value, UnitError> {
    parse(text, &TIME, "s")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn si(text: &str, kind: &Kind, bare: &'static str) -> f64 {
        parse(text, kind, bare).unwrap().si
    }

    /// Each suffix against its exact definition (international foot and knot, π rad = 180°).
    #[test]
    fn suffixes_convert_to_si_by_their_definitions() {
        assert_eq!(si("0.005rad", &ANGLE, "deg"), 0.005);
        assert!((si("0.3deg", &ANGLE, "rad") - 0.3 * std::f64::consts::PI / 180.0).abs() < 1e-18);
        assert!((si("180°", &ANGLE, "rad") - std::f64::consts::PI).abs() < 1e-15);
        assert!((si("120kt", &SPEED, "m/s") - 120.0 * 1852.0 / 3600.0).abs() < 1e-12);
        assert!((si("360km/h", &SPEED, "m/s") - 100.0).abs() < 1e-12);
        assert!((si("100ft/s", &SPEED, "m/s") - 30.48).abs() < 1e-12);
        assert!((si("10000ft", &ALTITUDE, "m") - 3048.0).abs() < 1e-9);
        assert!((si("-500 m", &ALTITUDE, "ft") - -500.0).abs() < 1e-12);
        assert!((si("2min", &TIME, "s") - 120.0).abs() < 1e-12);
        assert!((si("250ms", &TIME, "s") - 0.25).abs() < 1e-15);
        assert!((si("1.5e-2rad", &ANGLE, "deg") - 0.015).abs() < 1e-18);
    }

    /// A bare number is in the argument's documented unit, and says so.
    #[test]
    fn a_bare_number_takes_the_documented_unit() {
        let v = parse("120", &SPEED, "m/s").unwrap();
        assert_eq!((v.si, v.bare, v.unit), (120.0, true, "m/s"));
        assert_eq!(v.describe("m/s"), "120 m/s (a bare number is m/s)");
        assert!((si("30", &ANGLE, "deg") - 30f64.to_radians()).abs() < 1e-15);
        assert_eq!(si("0.1", &ANGLE, "rad"), 0.1);
        assert!((si("1000", &ALTITUDE, "ft") - 304.8).abs() < 1e-12);
        let kt = parse("120kt", &SPEED, "m/s").unwrap();
        assert_eq!(kt.describe("m/s"), "120 kt = 61.7333 m/s");
    }

    /// FL350 is the pressure altitude 35 000 ft: H = 10 668 m geopotential in US-1976, so
    /// Z = r0 H/(r0 − H) = 10 685.93 m (r0 = 6 356 766 m).
    #[test]
    fn a_flight_level_is_a_standard_pressure_altitude() {
        let v = parse("FL350", &ALTITUDE, "m").unwrap();
        let h = 35_000.0 * 0.3048;
        let z = 6_356_766.0 * h / (6_356_766.0 - h);
        assert!((v.si - z).abs() < 1e-9, "{} vs {z}", v.si);
        assert!((z - 10_685.93).abs() < 0.01);
        assert_eq!((v.unit, v.given), ("FL", 350.0));
        let p = crate::atmosphere::us1976(v.si).unwrap().pressure_pa;
        let p_h = crate::atmosphere::us1976_geopotential(h).unwrap().pressure_pa;
        assert!((p / p_h - 1.0).abs() < 1e-12);
    }

    /// Bad values are refused with a message that names the text and the units.
    #[test]
    fn unknown_units_and_non_numbers_are_refused_by_name() {
        let e = parse("120knots", &SPEED, "m/s").unwrap_err();
        assert!(
            matches!(&e, UnitError::UnknownUnit { quantity: "speed", suffix, .. } if suffix == "knots")
        );
        let e = e.to_string();
        assert!(e.contains("'knots'") && e.contains("kt"), "{e}");
        assert_eq!(
            parse("-5kt", &SPEED, "m/s").unwrap_err(),
            UnitError::Negative { text: "-5kt".into() }
        );
        assert!(parse("3mi", &ALTITUDE, "m").unwrap_err().to_string().contains("FLnnn"));
        // 1 km = 1000 m by definition.
        assert_eq!(parse("11km", &ALTITUDE, "ft").unwrap().si, 11_000.0);
        assert_eq!(parse("-0.5 km", &LENGTH, "m").unwrap().si, -500.0);
        for bad in ["nan", "inf", "1e400", "kt", "", "1.2.3m/s"] {
            assert!(parse(bad, &SPEED, "m/s").is_err(), "{bad}");
        }
        assert!(parse("1e308ft", &ALTITUDE, "m").is_ok());
        assert!(parse("1e308min", &TIME, "s").unwrap_err().to_string().contains("too large"));
        assert_eq!(
            parse("FL-10", &ALTITUDE, "m").unwrap_err(),
            UnitError::NegativeFlightLevel { text: "FL-10".into() }
        );
        assert_eq!(
            parse("1e400kt", &SPEED, "m/s").unwrap_err(),
            UnitError::NotFinite { text: "1e400kt".into() }
        );
        assert_eq!(
            parse("1.2.3m/s", &SPEED, "m/s").unwrap_err(),
            UnitError::NotANumber { text: "1.2.3m/s".into() }
        );
    }

    /// Forces by the definitions of the kilonewton and the pound-force (0.45359237 kg ×
    /// 9.80665 m/s²: 1 lbf = 4.4482216152605 N); lengths, rates and signed speeds likewise.
    #[test]
    fn forces_lengths_rates_and_signed_speeds_convert_by_their_definitions() {
        assert_eq!(si("2500N", &FORCE, "N"), 2500.0);
        assert_eq!(si("2500", &FORCE, "N"), 2500.0);
        assert!((si("3.5kN", &FORCE, "N") - 3500.0).abs() < 1e-12);
        assert!((si("1lbf", &FORCE, "N") - 4.448_221_615_260_5).abs() < 1e-12);
        assert!((si("150 lbf", &FORCE, "N") - 667.233_242_289_075).abs() < 1e-9);
        assert!((si("-2kn", &FORCE, "N") + 2000.0).abs() < 1e-12, "case-insensitive, signed");
        assert!((si("10ft", &LENGTH, "m") - 3.048).abs() < 1e-12);
        assert!(parse("FL100", &LENGTH, "m").is_err(), "a flight level is not a length");
        assert!((si("3deg/s", &ANGULAR_RATE, "rad/s") - 3f64.to_radians()).abs() < 1e-15);
        assert_eq!(si("0.05", &ANGULAR_RATE, "rad/s"), 0.05);
        assert!((si("-15kt", &SIGNED_SPEED, "m/s") + 15.0 * KT_M_S).abs() < 1e-12);
        let e = parse("3lb", &FORCE, "N").unwrap_err().to_string();
        assert!(e.contains("unknown force unit 'lb'") && e.contains("N, kN or lbf"), "{e}");
        assert!(parse("1e400N", &FORCE, "N").is_err());
    }
}
