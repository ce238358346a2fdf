//! Writing an [`Aircraft`] as an aircraft file in the notes' notation (`docs/aircraft-format.md`),
//! the inverse of [`parse_aircraft`](super::parse_aircraft): `parse(to_toml(a)) == a` for every
//! aircraft the reader can produce.
//!
//! What is written is what the condition was built from, so that the reader rebuilds the same
//! numbers: the primary data (V, the density source — `rho`, `altitude`, or neither when ρ came
//! from μc —, m, θ0, α0, the inertia tensor, xcg, xref), the values a table printed (μc, μb,
//! CL, CX0, CZ0, only when printed), KX², KY², KZ², KXZ and every derivative of the blocks the
//! condition has, and the `[statics]` and `[lateral_controls]` sections. Numbers are written in the shortest form that
//! reads back to the same `f64` (`{:?}`), so nothing is rounded.

use super::keys::{self, Section};
use super::lateral_controls::LateralControls;
use super::statics::StaticsData;
use super::{Aircraft, Condition, ConditionRecord, DensitySource, keys::condition_value};
use std::fmt::Write;

/// The aircraft as the text of an aircraft file in the notes' notation, without the
/// conditions' own sources (see [`to_toml_with_sources`]).
///
/// ```
/// use phugoid::aircraft::{database, parse_aircraft, write};
/// let ce500 = database::builtin("citation-500")?;
/// let text = write::to_toml(&ce500);
/// assert_eq!(parse_aircraft(&text, "written")?, ce500);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn to_toml(aircraft: &Aircraft) -> String {
    to_toml_with_sources(aircraft, &[])
}

/// The aircraft as the text of an aircraft file, each condition with the `source` of its
/// record (`records[i]` for `aircraft.conditions[i]`; missing records write no source).
pub fn to_toml_with_sources(aircraft: &Aircraft, records: &[ConditionRecord]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "name = {}", quoted(&aircraft.name));
    let _ = writeln!(out, "source = {}", quoted(&aircraft.source));
    let g = &aircraft.geometry;
    let _ = writeln!(out, "\n[geometry]");
    let _ = writeln!(out, "S = {}", number(g.wing_area_m2));
    let _ = writeln!(out, "c = {}", number(g.chord_m));
    let _ = writeln!(out, "b = {}", number(g.span_m));
    if let Some(s) = &aircraft.statics {
        write_statics(&mut out, s);
    }
    if let Some(l) = &aircraft.lateral_controls {
        write_lateral_controls(&mut out, l);
    }
    for (i, c) in aircraft.conditions.iter().enumerate() {
        let source = records.get(i).and_then(|r| r.source.as_deref());
        write_condition(&mut out, c, source);
    }
    out
}

fn write_condition(out: &mut String, c: &Condition, source: Option<&str>) {
    let _ = writeln!(out, "\n[[condition]]");
    let _ = writeln!(out, "name = {}", quoted(&c.name));
    if let Some(s) = source {
        let _ = writeln!(out, "source = {}", quoted(s));
    }
    let _ = writeln!(out, "V = {}", number(c.airspeed_m_s()));
    match c.density_source() {
        DensitySource::Given => {
            let _ = writeln!(out, "rho = {}", number(c.density_kg_m3()));
        }
        DensitySource::Altitude(h) => {
            let _ = writeln!(out, "altitude = {}", number(h));
        }
        DensitySource::FromMuC => {} // muc is printed, below
    }
    let _ = writeln!(out, "m = {}", number(c.mass_kg()));
    let _ = writeln!(out, "theta0 = {}", number(c.theta0_rad()));
    let printed = c.printed_values();
    let mut block_printed = Vec::new();
    for (key, value) in printed {
        let Some(x) = value else { continue };
        if matches!(key, "CX0" | "CZ0") {
            block_printed.push((key, x));
        } else {
            let _ = writeln!(out, "{key} = {}", number(x));
        }
    }
    // The rest of the condition table's numbers, as used (alpha0, KX2..KXZ, the tensor, xcg,
    // xref), in the format's order; absent optional values are not written.
    for key in keys::in_section(Section::Condition) {
        if matches!(key.name, "V" | "rho" | "altitude" | "m" | "theta0" | "muc" | "mub" | "CL")
            || key.kind != keys::Kind::Number
        {
            continue;
        }
        if let Some(x) = condition_value(c, key.name) {
            let _ = writeln!(out, "{} = {}", key.name, number(x));
        }
    }
    if let Some(s) = &c.symmetric {
        let _ = writeln!(out, "\n[condition.symmetric]");
        for (key, x) in &block_printed {
            let _ = writeln!(out, "{key} = {}", number(*x));
        }
        for (key, x) in s.key_values().filter(|(k, _)| *k != "KY2") {
            let _ = writeln!(out, "{key} = {}", number(x));
        }
    }
    if let Some(a) = &c.asymmetric {
        let _ = writeln!(out, "\n[condition.asymmetric]");
        for (key, x) in a.key_values().filter(|(k, _)| !matches!(*k, "KX2" | "KZ2" | "KXZ")) {
            let _ = writeln!(out, "{key} = {}", number(x));
        }
    }
}

fn write_statics(out: &mut String, s: &StaticsData) {
    let _ = writeln!(out, "\n[statics]");
    if let Some(source) = &s.source {
        let _ = writeln!(out, "source = {}", quoted(source));
    }
    write_tables(out, &s.key_values());
}

fn write_lateral_controls(out: &mut String, l: &LateralControls) {
    let _ = writeln!(out, "\n[lateral_controls]");
    if let Some(source) = &l.source {
        let _ = writeln!(out, "source = {}", quoted(source));
    }
    write_tables(out, &l.key_values());
}

/// `key = value` lines, with a `[table]` header where a sub-table (`statics.elevator`,
/// `lateral_controls.aileron`, `lateral_controls.rudder`) starts.
fn write_tables(out: &mut String, values: &[(Section, &str, f64)]) {
    let mut table = None;
    for &(section, key, x) in values {
        if table != Some(section) {
            // The section's own header comes before its source; a sub-table's starts here.
            if matches!(section, Section::Elevator | Section::Aileron | Section::Rudder) {
                let _ = writeln!(out, "\n{}", section.header());
            }
            table = Some(section);
        }
        let _ = writeln!(out, "{key} = {}", number(x));
    }
}

/// A number as TOML: the shortest text that reads back to the same `f64` (`1.0`, `-0.43`,
/// `1e-7`, `1e300`); TOML has no NaN or infinity in an aircraft file, and a condition holds
/// none.
pub(crate) fn number(x: f64) -> String {
    format!("{x:?}")
}

/// A string as a TOML basic string: quotes, backslashes and control characters escaped.
pub(crate) fn quoted(s: &str) -> String {
    let mut q = String::with_capacity(s.len() + 2);
    q.push('"');
    for ch in s.chars() {
        match ch {
            '"' => q.push_str("\\\""),
            '\\' => q.push_str("\\\\"),
            '\n' => q.push_str("\\n"),
            '\t' => q.push_str("\\t"),
            '\r' => q.push_str("\\r"),
            c if c.is_control() => {
                let _ = write!(q, "\\u{:04X}", c as u32);
            }
            c => q.push(c),
        }
    }
    q.push('"');
    q
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aircraft::{database, parse_aircraft_file};

    #[test]
    fn every_builtin_reads_back_the_same_after_writing() {
        for name in database::names() {
            let file = database::builtin_file(name).unwrap();
            let text = to_toml_with_sources(&file.aircraft, &file.records);
            let again = parse_aircraft_file(&text, "written")
                .unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
            assert_eq!(again.aircraft, file.aircraft, "{name}");
            let sources = |f: &crate::aircraft::AircraftFile| {
                f.records.iter().map(|r| r.source.clone()).collect::<Vec<_>>()
            };
            assert_eq!(sources(&again), sources(&file), "{name}");
        }
    }

    #[test]
    fn lateral_controls_read_back_the_same_after_writing() {
        use crate::aircraft::lateral_controls::{ControlHinge, LateralControls};
        let mut a = database::builtin("citation-500").unwrap();
        let hinge = |ch_alpha| ControlHinge {
            area_m2: 1.25,
            chord_m: 0.3,
            gearing_rad_m: 2.5,
            ch_alpha,
            ch_delta: -0.45,
        };
        a.lateral_controls = Some(LateralControls {
            source: Some("illustrative".into()),
            aileron_limit_rad: Some(0.35),
            rudder_limit_rad: Some(0.4),
            aileron: Some(hinge(0.0)),
            rudder: Some(hinge(-0.2)),
        });
        let again = crate::aircraft::parse_aircraft(&to_toml(&a), "x").unwrap();
        assert_eq!(again, a);
    }

    #[test]
    fn text_with_quotes_and_control_characters_survives() {
        let mut a = database::builtin("citation-500").unwrap();
        a.name = "a \"quoted\" name \\ with\ttab\u{1b}".into();
        let again = crate::aircraft::parse_aircraft(&to_toml(&a), "x").unwrap();
        assert_eq!(again.name, a.name);
    }

    #[test]
    fn extreme_numbers_are_written_without_rounding() {
        for x in [1e-7, 1e300, -0.0, 0.1 + 0.2, 5e-324, 1.0 / 3.0] {
            let text = number(x);
            let back: f64 = text.parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{text}");
        }
    }
}
