//! The text form of a response input, as `phugoid response --input` and `phugoid.response`
//! take it: `<surface>-<kind>:FIELD…` (`elevator-step:0.005`, `rudder-pulse:0.025:1`,
//! `aileron-doublet:2deg:1.5s:1`) or `initial:<state>:VALUE` (`initial:beta:0.02`), read into
//! the library's [`ControlInput`] and [`InitialCondition`].
//!
//! Fields in rad or s take a unit suffix as [`crate::units`] reads them (`0.3deg`, `500ms`); a
//! bare number is rad or s. Frequencies (Hz), an impulse's area (rad·s) and the initial
//! values whose unit is neither take a bare number.

use super::{ControlInput, InitialCondition, Shape, StateVariable, Surface};
use crate::units;
use thiserror::Error;

/// A parsed input spec.
#[derive(Debug, Clone, PartialEq)]
pub enum InputSpec {
    /// A control-surface input (`elevator-step:…`).
    Control(ControlInput),
    /// An initial deviation of a state (`initial:<state>:VALUE`).
    Initial(InitialCondition),
}

/// Why an input spec does not read. The messages are those of `phugoid response --input`.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum InputSpecError {
    /// `initial:` without exactly a state and a value.
    #[error("expected initial:<state>:VALUE, e.g. initial:alpha:0.01")]
    InitialShape,
    /// `initial:` with a state that is not one of [`StateVariable::ALL`].
    #[error("unknown state '{state}' (expected one of {expected})")]
    UnknownState {
        /// The state as written.
        state: String,
        /// The states' keys, comma-separated.
        expected: String,
    },
    /// A head that is neither `<surface>-<kind>` nor `initial`.
    #[error("unknown input '{head}': expected <surface>-<kind> (e.g. elevator-step) or initial")]
    UnknownInput {
        /// The head as written.
        head: String,
    },
    /// A surface other than elevator, aileron, rudder.
    #[error("unknown surface '{surface}' (expected elevator, aileron or rudder)")]
    UnknownSurface {
        /// The surface as written.
        surface: String,
    },
    /// A kind other than step, pulse, doublet, impulse, sine, chirp.
    #[error("unknown input kind '{kind}' (expected step, pulse, doublet, impulse, sine or chirp)")]
    UnknownKind {
        /// The kind as written.
        kind: String,
    },
    /// Too few or too many fields for the kind.
    #[error("expected {grammar} ({given} fields given)")]
    FieldCount {
        /// The kind's grammar, e.g. `elevator-pulse:AMP:DURATION[:START]`.
        grammar: String,
        /// How many fields were given.
        given: usize,
    },
    /// A field that is not a number (or has a unit that does not fit).
    #[error("{field} {reason}")]
    Field {
        /// The field's name with its unit, e.g. `AMP [rad]`.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
}

/// How one field is read, from the unit in its name ("AMP [rad]", "START [s]", ...).
fn field_value(text: &str, what: &str) -> Result<f64, InputSpecError> {
    let error = |reason: String| InputSpecError::Field { field: what.to_owned(), reason };
    let read = |parse: fn(&str) -> Result<units::Value, units::UnitError>| {
        parse(text).map(|v| v.si).map_err(|e| error(e.to_string()))
    };
    if what.ends_with("[rad]") {
        read(units::angle_rad)
    } else if what.ends_with("[s]") {
        read(units::time_arg)
    } else if what.ends_with("[m/s]") {
        read(units::speed_arg)
    } else {
        text.trim().parse::<f64>().map_err(|_| error(format!("'{text}' is not a number")))
    }
}

/// Read one input spec (the grammar of the module doc).
///
/// ```
/// use phugoid::response::spec::{InputSpec, parse_input_spec};
/// use phugoid::response::Shape;
/// let InputSpec::Control(c) = parse_input_spec("rudder-pulse:1.5deg:1").unwrap() else { panic!() };
/// assert_eq!(c.shape, Shape::Pulse { amplitude_rad: 1.5_f64.to_radians(), duration_s: 1.0, start_s: 0.0 });
/// assert!(parse_input_spec("flap-step:0.1").is_err());
/// ```
///
/// # Errors
/// [`InputSpecError`], with the message `phugoid response --input` prints.
pub fn parse_input_spec(spec: &str) -> Result<InputSpec, InputSpecError> {
    let mut parts = spec.split(':');
    let head = parts.next().unwrap_or("");
    let fields: Vec<&str> = parts.collect();
    if head == "initial" {
        let [state, value] = fields[..] else {
            return Err(InputSpecError::InitialShape);
        };
        let variable =
            StateVariable::ALL.into_iter().find(|v| v.key() == state).ok_or_else(|| {
                let keys: Vec<_> = StateVariable::ALL.iter().map(|v| v.key()).collect();
                InputSpecError::UnknownState { state: state.to_owned(), expected: keys.join(", ") }
            })?;
        let what = format!("initial {state} [{}]", variable.unit());
        let value = field_value(value, &what)?;
        return Ok(InputSpec::Initial(InitialCondition { variable, value }));
    }
    let (surface_name, kind) = head
        .split_once('-')
        .ok_or_else(|| InputSpecError::UnknownInput { head: head.to_owned() })?;
    let surface = match surface_name {
        "elevator" => Surface::Elevator,
        "aileron" => Surface::Aileron,
        "rudder" => Surface::Rudder,
        other => return Err(InputSpecError::UnknownSurface { surface: other.to_owned() }),
    };
    // (required field names, optional field names) of each kind.
    let (required, optional): (&[&str], &[&str]) = match kind {
        "step" => (&["AMP [rad]"], &["START [s]"]),
        "pulse" => (&["AMP [rad]", "DURATION [s]"], &["START [s]"]),
        "doublet" => (&["AMP [rad]", "HALF_WIDTH [s]"], &["START [s]"]),
        "impulse" => (&["AREA [rad s]"], &["TIME [s]"]),
        "sine" => (&["AMP [rad]", "FREQ_HZ [Hz]"], &["START [s]"]),
        "chirp" => (&["AMP [rad]", "F0_HZ [Hz]", "F1_HZ [Hz]", "SWEEP [s]"], &["START [s]"]),
        other => return Err(InputSpecError::UnknownKind { kind: other.to_owned() }),
    };
    if fields.len() < required.len() || fields.len() > required.len() + optional.len() {
        let mut grammar = format!("{surface_name}-{kind}");
        for r in required {
            grammar.push(':');
            grammar.push_str(r.split(' ').next().unwrap_or(r));
        }
        for o in optional {
            grammar.push_str(&format!("[:{}]", o.split(' ').next().unwrap_or(o)));
        }
        return Err(InputSpecError::FieldCount { grammar, given: fields.len() });
    }
    let names: Vec<&str> = required.iter().chain(optional).copied().collect();
    let mut v = Vec::with_capacity(names.len());
    for (i, f) in fields.iter().enumerate() {
        v.push(field_value(f, names[i])?);
    }
    v.resize(names.len(), 0.0);
    let shape = match kind {
        "step" => Shape::Step { amplitude_rad: v[0], start_s: v[1] },
        "pulse" => Shape::Pulse { amplitude_rad: v[0], duration_s: v[1], start_s: v[2] },
        "doublet" => Shape::Doublet { amplitude_rad: v[0], half_width_s: v[1], start_s: v[2] },
        "impulse" => Shape::Impulse { area_rad_s: v[0], time_s: v[1] },
        "sine" => Shape::Sine { amplitude_rad: v[0], frequency_hz: v[1], start_s: v[2] },
        _ => Shape::Chirp {
            amplitude_rad: v[0],
            start_frequency_hz: v[1],
            end_frequency_hz: v[2],
            duration_s: v[3],
            start_s: v[4],
        },
    };
    Ok(InputSpec::Control(ControlInput { surface, shape }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every kind with every field, units on the fields that take them (1 deg = π/180 rad,
    /// 500 ms = 0.5 s by definition), and the optional start left out.
    #[test]
    fn every_kind_reads_its_fields_in_si() {
        let deg = std::f64::consts::PI / 180.0;
        let cases = [
            ("elevator-step:0.005", Shape::Step { amplitude_rad: 0.005, start_s: 0.0 }),
            (
                "rudder-pulse:1deg:500ms:2",
                Shape::Pulse { amplitude_rad: deg, duration_s: 0.5, start_s: 2.0 },
            ),
            (
                "aileron-doublet:0.01:1.5",
                Shape::Doublet { amplitude_rad: 0.01, half_width_s: 1.5, start_s: 0.0 },
            ),
            ("elevator-impulse:0.02:3", Shape::Impulse { area_rad_s: 0.02, time_s: 3.0 }),
            (
                "elevator-sine:0.01:0.2:1min",
                Shape::Sine { amplitude_rad: 0.01, frequency_hz: 0.2, start_s: 60.0 },
            ),
            (
                "rudder-chirp:0.01:0.05:2:60",
                Shape::Chirp {
                    amplitude_rad: 0.01,
                    start_frequency_hz: 0.05,
                    end_frequency_hz: 2.0,
                    duration_s: 60.0,
                    start_s: 0.0,
                },
            ),
        ];
        for (text, shape) in cases {
            match parse_input_spec(text).unwrap() {
                InputSpec::Control(c) => assert_eq!(c.shape, shape, "{text}"),
                other => panic!("{text}: {other:?}"),
            }
        }
        let InputSpec::Initial(i) = parse_input_spec("initial:beta:2deg").unwrap() else {
            panic!("an initial condition")
        };
        assert_eq!(i.variable.key(), "beta");
        assert!((i.value - 2.0 * deg).abs() < 1e-18);
    }

    #[test]
    fn errors_name_what_is_wrong() {
        let msg = |s: &str| parse_input_spec(s).unwrap_err().to_string();
        assert_eq!(
            msg("elevator-stp:0.005"),
            "unknown input kind 'stp' (expected step, pulse, doublet, impulse, sine or chirp)"
        );
        assert_eq!(
            msg("flap-step:0.1"),
            "unknown surface 'flap' (expected elevator, aileron or rudder)"
        );
        assert_eq!(
            msg("elevator-pulse:0.1"),
            "expected elevator-pulse:AMP:DURATION[:START] (1 fields given)"
        );
        assert_eq!(msg("elevator-step:x"), "AMP [rad] 'x' is not a number");
        assert_eq!(msg("elevator-sine:0.1:fast"), "FREQ_HZ [Hz] 'fast' is not a number");
        assert!(msg("initial:gamma:0.1").starts_with("unknown state 'gamma' (expected one of "));
        assert_eq!(msg("initial:alpha"), "expected initial:<state>:VALUE, e.g. initial:alpha:0.01");
        assert!(msg("step:0.1").starts_with("unknown input 'step'"));
    }
}
