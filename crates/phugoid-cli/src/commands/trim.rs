//! `phugoid trim AIRCRAFT --airspeed V --altitude h`: the steady flight condition of a built-in
//! nonlinear aircraft (notes ch. 4): straight and level, climbing, a coordinated turn, a
//! steady pull-up or a steady sideslip. The physics is `phugoid::trim`; this module reads the
//! arguments and prints.

use crate::Global;
use crate::failure::{CommandResult, Failure};
use crate::table::sig;
use crate::units::{self, Value};
use anyhow::anyhow;
use phugoid::dynamics::nonlinear_aircraft::{self, NonlinearAircraft, NonlinearAircraftError};
use phugoid::trim::{Trim, TrimRequest, Turn, trim};
use serde::Serialize;
use std::io::Write as _;

const AFTER_HELP: &str = "\
Aircraft: dhc2-beaver (the Delft FDC Beaver), f16-nesc (the NASA NESC F-16 DAVE-ML package),
and every built-in Delft-notation condition as its derivative build-up model (citation-500,
citation-500:landing, ...).

Flight: straight and level by default; --climb-angle γ climbs (negative: descends);
--turn-rate or --bank trims a coordinated level turn (no lateral specific force);
--pull-up q a steady pull-up through the flight path; --sideslip β a steady straight
sideslip (the bank angle is found). Angles take deg or rad (a bare number is deg), rates
deg/s or rad/s (a bare number is deg/s), speeds m/s, kt, km/h, ft/s, mph (bare m/s),
altitudes m, ft, km or FLnnn (bare m).

The unknowns are the attitude and the free controls. The Beaver holds its flaps at 0 and its
engine speed at 1800 rpm; --set NAME=VALUE holds a control at a value in the unit its name
ends in (--set engine_speed_rpm=2000, --set flap_rad=0.1). With one control too few for the
equations and no --climb-angle, the flight-path angle is found instead (a derivative model,
whose thrust is inside CX, or the Beaver with its manifold pressure held).

The Beaver is trimmed in FDC's atmosphere and with FDC's g(h) at the trim height, over the
flat Earth; a derivative model with g0.

Exit code 1 (with \"converged\": false and the reason in JSON) when no trim is found: a
control at its limit, a variable out of the model's range (below the stall speed), a
singular Jacobian, or no convergence.

Examples:
  phugoid trim dhc2-beaver --airspeed 35m/s --altitude 2000ft
  phugoid trim dhc2-beaver --airspeed 40m/s --altitude 2000ft --bank 30deg --json
  phugoid trim dhc2-beaver --airspeed 35m/s --altitude 2000ft --set engine_speed_rpm=2000
  phugoid trim citation-500 --airspeed 59.9m/s --altitude 0m";

/// The flight condition to trim for: the trim options that `phugoid trim` and
/// `phugoid linearize` share.
#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("turn").args(["turn_rate", "bank"])))]
pub struct TrimArgs {
    /// True airspeed V: m/s, kt, km/h, ft/s or mph (a bare number is m/s).
    #[arg(long, allow_hyphen_values = true, value_parser = units::speed_arg, value_name = "SPEED")]
    pub airspeed: Option<Value>,
    /// Height h: m, ft, km or FLnnn (a bare number is m).
    #[arg(long, allow_hyphen_values = true, value_parser = units::altitude_arg, value_name = "ALTITUDE")]
    pub altitude: Option<Value>,
    /// Flight-path angle γ, climb positive (a bare number is deg).
    #[arg(long, allow_hyphen_values = true, value_parser = units::angle_deg, value_name = "ANGLE")]
    pub climb_angle: Option<Value>,
    /// Turn rate ψ̇ of a coordinated level turn, right positive (a bare number is deg/s).
    #[arg(long, allow_hyphen_values = true, value_parser = units::rate_deg_s, value_name = "RATE")]
    pub turn_rate: Option<Value>,
    /// Bank angle φ of a coordinated level turn, right wing down positive (bare: deg).
    #[arg(long, allow_hyphen_values = true, value_parser = units::angle_deg, value_name = "ANGLE")]
    pub bank: Option<Value>,
    /// Pitch rate q of a steady pull-up (a bare number is deg/s).
    #[arg(long, allow_hyphen_values = true, value_parser = units::rate_deg_s, value_name = "RATE")]
    pub pull_up: Option<Value>,
    /// Sideslip angle β of a steady straight sideslip (a bare number is deg).
    #[arg(long, allow_hyphen_values = true, value_parser = units::angle_deg, value_name = "ANGLE")]
    pub sideslip: Option<Value>,
    /// Hold a control at a value, in the unit its name ends in (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = name_value)]
    pub set: Vec<(String, f64)>,
}

impl TrimArgs {
    /// Whether any trim option is given.
    pub fn given(&self) -> bool {
        self.airspeed.is_some()
            || self.altitude.is_some()
            || self.climb_angle.is_some()
            || self.turn_rate.is_some()
            || self.bank.is_some()
            || self.pull_up.is_some()
            || self.sideslip.is_some()
            || !self.set.is_empty()
    }

    /// The airspeed and height, which every trim needs.
    fn speed_and_height(&self) -> Result<(Value, Value), Failure> {
        match (self.airspeed, self.altitude) {
            (Some(v), Some(h)) => Ok((v, h)),
            (None, _) => Err(Failure::usage("a trim needs --airspeed (e.g. --airspeed 35m/s)")),
            (_, None) => Err(Failure::usage("a trim needs --altitude (e.g. --altitude 2000ft)")),
        }
    }
}

/// Arguments of `phugoid trim`.
#[derive(clap::Args)]
#[command(after_help = AFTER_HELP)]
pub struct Args {
    /// The aircraft: dhc2-beaver, f16-nesc, or a built-in condition (citation-500:cruise).
    pub aircraft: String,
    /// The flight condition.
    #[command(flatten)]
    pub flight: TrimArgs,
    /// Also write a scenario file that flies the trimmed condition (`phugoid simulate FILE`):
    /// the flat Earth with the trim's g, the trimmed state and controls.
    #[arg(long, value_name = "FILE.toml")]
    pub scenario: Option<std::path::PathBuf>,
    /// Duration of the scenario's run (with --scenario; a bare number is s).
    #[arg(long, value_parser = units::time_arg, value_name = "TIME", requires = "scenario")]
    pub duration: Option<Value>,
}

/// A trim ready to solve: the aircraft with its held controls set, the control keys and the
/// request.
pub struct Prepared {
    /// The nonlinear aircraft, `--set` controls at their values.
    pub aircraft: NonlinearAircraft,
    /// Its control keys, in the vehicle's order.
    pub keys: Vec<String>,
    /// What to trim for.
    pub request: TrimRequest,
    /// The airspeed and height as given.
    pub speed_and_height: (Value, Value),
    /// The flight in words.
    pub flight: String,
}

/// The built-in nonlinear aircraft `name` and the trim `flight` asks of it.
pub fn prepare(name: &str, flight: &TrimArgs) -> Result<Prepared, Failure> {
    let mut aircraft = nonlinear_aircraft::builtin(name).map_err(|e| match e {
        NonlinearAircraftError::Unknown { .. } => Failure::usage(e),
        other => Failure::Data(anyhow!(other)),
    })?;
    let (airspeed, altitude) = flight.speed_and_height()?;
    let keys: Vec<String> =
        aircraft.vehicle.control_inputs().iter().map(|c| c.key.clone()).collect();
    let mut held = aircraft.held_controls.clone();
    for (name, value) in &flight.set {
        let index = keys.iter().position(|k| k == name).ok_or_else(|| {
            Failure::usage(format!(
                "--set {name}: {} has no control `{name}` (its controls: {})",
                aircraft.name,
                keys.join(", ")
            ))
        })?;
        aircraft.vehicle.set_control_value(index, *value);
        if !held.contains(&index) {
            held.push(index);
        }
    }
    let h = altitude.si;
    let g = (aircraft.gravity_m_s2)(h);
    let mut request = TrimRequest::straight_and_level(airspeed.si, h, g);
    request.held = held;
    request.alpha_range_rad = aircraft.alpha_range_rad;
    request.climb_angle_rad = flight.climb_angle.map(|v| v.si);
    request.pull_up_rate_rad_s = flight.pull_up.map(|v| v.si);
    request.sideslip_rad = flight.sideslip.map(|v| v.si);
    request.turn = match (flight.turn_rate, flight.bank) {
        (Some(rate), _) => Turn::Rate(rate.si),
        (None, Some(bank)) => Turn::Bank(bank.si),
        (None, None) => Turn::Straight,
    };
    Ok(Prepared {
        aircraft,
        keys,
        request,
        speed_and_height: (airspeed, altitude),
        flight: describe_flight(flight),
    })
}

/// Why a trim that ran its iterations did not converge, in words.
pub fn no_convergence_reason(t: &Trim, tolerance: f64) -> String {
    let worst = t
        .residuals
        .iter()
        .max_by(|a, b| a.value.abs().total_cmp(&b.value.abs()))
        .map_or("?", |r| r.equation);
    format!(
        "no convergence in {} iterations: the largest residual is {} ({}), above {}",
        t.iterations,
        sig(t.residual_max, 3),
        worst,
        tolerance
    )
}

/// `NAME=VALUE` with a finite number.
fn name_value(text: &str) -> Result<(String, f64), String> {
    let (name, value) =
        text.split_once('=').ok_or_else(|| format!("'{text}': write NAME=VALUE"))?;
    let x: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("'{text}': '{value}' is not a number (in the unit of {name})"))?;
    if !x.is_finite() {
        return Err(format!("'{text}': the value is not finite"));
    }
    Ok((name.trim().to_owned(), x))
}

/// The state of the JSON output.
#[derive(Serialize)]
struct StateJson {
    airspeed_m_s: f64,
    alpha_rad: f64,
    beta_rad: f64,
    theta_rad: f64,
    phi_rad: f64,
    p_rad_s: f64,
    q_rad_s: f64,
    r_rad_s: f64,
    altitude_m: f64,
}

/// The `--json` document: the issue's keys, the residuals by equation and the reason of a
/// failure (null on success).
#[derive(Serialize)]
struct TrimJson {
    converged: bool,
    iterations: Option<usize>,
    residual_max: Option<f64>,
    state: Option<StateJson>,
    controls: Option<Ordered<String>>,
    residuals: Option<Ordered<&'static str>>,
    reason: Option<String>,
}

/// A JSON object whose keys keep the model's order (controls as the vehicle lists them,
/// equations as the trim solves them).
struct Ordered<K>(Vec<(K, f64)>);

impl<K: AsRef<str>> Serialize for Ordered<K> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k.as_ref(), v)?;
        }
        map.end()
    }
}

impl TrimJson {
    fn of(t: &Trim, keys: &[String], reason: Option<String>) -> Self {
        let op = &t.operating_point;
        TrimJson {
            converged: t.converged,
            iterations: Some(t.iterations),
            residual_max: Some(t.residual_max),
            state: Some(StateJson {
                airspeed_m_s: op.airspeed_m_s,
                alpha_rad: op.alpha_rad,
                beta_rad: op.beta_rad,
                theta_rad: op.theta_rad,
                phi_rad: op.phi_rad,
                p_rad_s: op.p_rad_s,
                q_rad_s: op.q_rad_s,
                r_rad_s: op.r_rad_s,
                altitude_m: op.altitude_m,
            }),
            controls: Some(Ordered(
                keys.iter().cloned().zip(op.controls.iter().copied()).collect(),
            )),
            residuals: Some(Ordered(t.residuals.iter().map(|r| (r.equation, r.value)).collect())),
            reason,
        }
    }

    fn failed(reason: String) -> Self {
        TrimJson {
            converged: false,
            iterations: None,
            residual_max: None,
            state: None,
            controls: None,
            residuals: None,
            reason: Some(reason),
        }
    }
}

/// Run `phugoid trim`.
pub fn run(args: Args, global: Global) -> CommandResult {
    let Prepared { mut aircraft, keys, request, speed_and_height, flight } =
        prepare(&args.aircraft, &args.flight)?;
    if let Some(path) = &args.scenario {
        crate::output::check_destinations(&[("--scenario", path.as_path())], &[])?;
    }
    let duration_s = args.duration.map_or(60.0, |d| d.si);
    if duration_s.is_nan() || duration_s <= 0.0 {
        return Err(Failure::usage(format!("--duration {duration_s} s: give a positive time")));
    }
    let pending = match &args.scenario {
        Some(path) => Some(crate::output::Pending::create(path).map_err(|e| {
            Failure::Data(
                anyhow!(e).context(format!("--scenario: cannot create {}", path.display())),
            )
        })?),
        None => None,
    };
    let g = request.gravity_m_s2;
    let result = trim(aircraft.vehicle.as_mut(), &request);
    let vehicle = aircraft.vehicle.as_ref();
    match result {
        Ok(t) if t.converged => {
            if let (Some(pending), Some(path)) = (pending, &args.scenario) {
                let text = scenario_text(&aircraft.name, &flight, g, duration_s, &t, &keys);
                let cannot = |e: std::io::Error| {
                    Failure::Data(
                        anyhow!(e).context(format!("--scenario: cannot write {}", path.display())),
                    )
                };
                (&mut pending.file()).write_all(text.as_bytes()).map_err(cannot)?;
                pending.commit().map_err(cannot)?;
            }
            if global.json {
                write_json(&TrimJson::of(&t, &keys, None))?;
            } else {
                write_text(&aircraft.name, &flight, speed_and_height, g, &t, vehicle)?;
            }
            Ok(())
        }
        Ok(t) => {
            let reason = no_convergence_reason(&t, request.tolerance);
            if global.json {
                write_json(&TrimJson::of(&t, &keys, Some(reason.clone())))?;
            } else {
                write_text(&aircraft.name, &flight, speed_and_height, g, &t, vehicle)?;
            }
            Err(Failure::Data(anyhow!(reason).context(format!("{}: no trim", aircraft.name))))
        }
        Err(e) => {
            let reason = e.to_string();
            if global.json {
                write_json(&TrimJson::failed(reason.clone()))?;
            }
            Err(Failure::Data(anyhow!(reason).context(format!("{}: no trim", aircraft.name))))
        }
    }
}

/// The scenario file (see `docs/equations-of-motion.md`, "Scenario files") that flies the
/// trim `t` for `duration_s`: every number with all its digits.
fn scenario_text(
    name: &str,
    flight: &str,
    g: f64,
    duration_s: f64,
    t: &Trim,
    keys: &[String],
) -> String {
    use std::fmt::Write as _;
    let op = &t.operating_point;
    let ic = op.initial_condition(0.0, 0.0);
    let v = ic.velocity_o_m_s;
    let title = format!("{name} trimmed by phugoid trim: {flight}").replace(['"', '\\'], "");
    let mut s = String::new();
    let _ = writeln!(s, "name = \"{title}\"");
    let _ = writeln!(s, "\n[vehicle]\nnonlinear = \"{name}\"");
    let _ = writeln!(s, "\n[earth]\nmodel = \"flat\"\nflat_gravity_m_s2 = {g:?}");
    let _ = writeln!(s, "\n[initial]\naltitude_m = {:?}", op.altitude_m);
    let _ = writeln!(s, "velocity_north_m_s = {:?}", v.x());
    let _ = writeln!(s, "velocity_east_m_s = {:?}", v.y());
    let _ = writeln!(s, "velocity_down_m_s = {:?}", v.z());
    let _ = writeln!(s, "roll_rad = {:?}\npitch_rad = {:?}", op.phi_rad, op.theta_rad);
    let _ = writeln!(s, "yaw_rad = {:?}", op.psi_rad);
    let _ = writeln!(s, "roll_rate_rad_s = {:?}", op.p_rad_s);
    let _ = writeln!(s, "pitch_rate_rad_s = {:?}", op.q_rad_s);
    let _ = writeln!(s, "yaw_rate_rad_s = {:?}", op.r_rad_s);
    let _ = writeln!(s, "\n[controls]");
    for (key, value) in keys.iter().zip(&op.controls) {
        let _ = writeln!(s, "{key} = {value:?}");
    }
    let _ =
        writeln!(s, "\n[run]\nduration_s = {duration_s:?}\ndt_s = 0.01\noutput_interval_s = 1.0");
    s
}

fn write_json(json: &TrimJson) -> CommandResult {
    let mut out = std::io::stdout().lock();
    serde_json::to_writer(&mut out, json).map_err(anyhow::Error::from)?;
    writeln!(out).map_err(Failure::stdout)?;
    Ok(())
}

fn describe_flight(args: &TrimArgs) -> String {
    let mut parts = Vec::new();
    match (&args.turn_rate, &args.bank) {
        (Some(r), _) => {
            parts.push(format!("coordinated level turn at ψ̇ = {}", r.describe("rad/s")))
        }
        (None, Some(b)) => {
            parts.push(format!("coordinated level turn at φ = {}", b.describe("rad")))
        }
        (None, None) if args.sideslip.is_some() => {
            parts.push("steady straight sideslip".to_owned())
        }
        (None, None) if args.pull_up.is_some() => parts.push("steady pull-up".to_owned()),
        (None, None) => parts.push("straight, wings level".to_owned()),
    }
    if let Some(q) = &args.pull_up {
        parts.push(format!("q = {}", q.describe("rad/s")));
    }
    if let Some(b) = &args.sideslip {
        parts.push(format!("β = {}", b.describe("rad")));
    }
    if let Some(gamma) = &args.climb_angle {
        parts.push(format!("γ = {}", gamma.describe("rad")));
    }
    parts.join(", ")
}

fn write_text(
    name: &str,
    flight: &str,
    (airspeed, altitude): (Value, Value),
    g: f64,
    t: &Trim,
    vehicle: &dyn phugoid::dynamics::vehicle::ControlledVehicle,
) -> CommandResult {
    let op = &t.operating_point;
    let mut s = String::new();
    use std::fmt::Write as _;
    let _ = writeln!(s, "{name}: trim, {flight}");
    let _ = writeln!(
        s,
        "V = {}, h = {}, g = {} m/s² (flat Earth, still air)",
        airspeed.describe("m/s"),
        altitude.describe("m"),
        sig(g, 6)
    );
    let _ = writeln!(
        s,
        "{} in {} iterations, largest residual {}",
        if t.converged { "converged" } else { "NOT converged" },
        t.iterations,
        sig(t.residual_max, 3)
    );
    let _ = writeln!(s, "\nstate");
    let deg = |x: f64| sig(x.to_degrees(), 6);
    let rows: [(&str, f64, &str, Option<String>); 9] = [
        ("airspeed V", op.airspeed_m_s, "m/s", None),
        ("angle of attack α", op.alpha_rad, "rad", Some(deg(op.alpha_rad))),
        ("sideslip β", op.beta_rad, "rad", Some(deg(op.beta_rad))),
        ("pitch θ", op.theta_rad, "rad", Some(deg(op.theta_rad))),
        ("bank φ", op.phi_rad, "rad", Some(deg(op.phi_rad))),
        ("roll rate p", op.p_rad_s, "rad/s", None),
        ("pitch rate q", op.q_rad_s, "rad/s", None),
        ("yaw rate r", op.r_rad_s, "rad/s", None),
        ("height h", op.altitude_m, "m", None),
    ];
    for (label, value, unit, degrees) in rows {
        let extra = degrees.map(|d| format!("  ({d} deg)")).unwrap_or_default();
        let _ = writeln!(s, "  {label:<20} {:>16} {unit}{extra}", sig(value, 10));
    }
    let _ = writeln!(s, "  {:<20} {:>16} rad", "flight path γ", sig(t.climb_angle_rad, 10));
    if t.turn_rate_rad_s != 0.0 {
        let _ = writeln!(s, "  {:<20} {:>16} rad/s", "turn rate ψ̇", sig(t.turn_rate_rad_s, 10));
    }
    let _ = writeln!(s, "\ncontrols");
    for (c, value) in vehicle.control_inputs().iter().zip(&op.controls) {
        let label = format!("{} {}", c.key, c.symbol);
        let _ = writeln!(s, "  {label:<28} {:>16} {}", sig(*value, 10), c.unit);
    }
    let _ = writeln!(s, "\nresiduals");
    for r in &t.residuals {
        let _ = writeln!(s, "  {:<28} {:>16}", r.equation, sig(r.value, 3));
    }
    crate::failure::print_out(&s)
}
