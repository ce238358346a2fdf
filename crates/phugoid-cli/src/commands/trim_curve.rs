//! `phugoid trim-curve`: the elevator trim curve δe(Ve) and the stick-force curve Fe(Ve) of an
//! aircraft with a `[statics]` section (notes ch. 8), at the condition's weight and cg, with
//! the trim tab set for zero stick force at the condition's equivalent airspeed (the trim
//! point), the reduced speed Ṽe = Ve √(Ws/W) at the standard weight, and the airworthiness
//! checks of `phugoid::statics::airworthiness`, each pass or fail with its margin.

use crate::Global;
use crate::commands::statics::{cg_of, statics_of};
use crate::failure::{CommandResult, Failure};
use crate::resolve;
use crate::table::{Table, sig};
use crate::units::{self, KT_M_S};
use anyhow::anyhow;
use phugoid::statics::airworthiness::{self, Check, Control};
use phugoid::statics::manoeuvre::{self, Manoeuvre};
use phugoid::statics::{Models, StickForceBias, StickFree};
use phugoid_plot::trim_curve::{CurveFigure, CurvePanel};
use serde::Serialize;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Samples of the curve over the speed range.
const SAMPLES: usize = 41;

/// Arguments of `phugoid trim-curve`.
#[derive(clap::Args)]
#[command(after_help = "\
The trim tab is set for zero stick force at the condition's equivalent airspeed (the trim
point). Stick force Fe is positive push; δe positive trailing edge down.

Examples:
  phugoid trim-curve illustrative-tailplane
  phugoid trim-curve illustrative-tailplane --speeds 60..140kt --cg 0.35 -o curve.csv --plot curve.svg")]
pub struct Args {
    /// Built-in name or file with a [statics] section, optionally with `:condition`.
    pub aircraft: String,
    /// Equivalent airspeed range LOW..HIGH with a unit suffix (60..140kt, 30..70m/s; bare
    /// numbers m/s). Default: 0.6 to 1.6 times the condition's Ve.
    #[arg(long, value_name = "LOW..HIGH")]
    pub speeds: Option<String>,
    /// Standard weight Ws of the reduced speed Ṽe = Ve √(Ws/W), N. Default: the condition's W.
    #[arg(long, value_name = "N")]
    pub standard_weight: Option<f64>,
    /// Limit load factor of the Part 23.155 check.
    #[arg(long, default_value_t = 3.8, value_name = "N")]
    pub limit_load: f64,
    /// Write the curve as CSV.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Plot the curves (.svg or .png).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
}

/// A LOW..HIGH speed range in m/s: the unit of HIGH applies to a bare LOW.
pub fn speed_range(text: &str) -> Result<(f64, f64), String> {
    let (low, high) = text
        .split_once("..")
        .ok_or_else(|| format!("'{text}' is not a speed range: write LOW..HIGH, e.g. 60..140kt"))?;
    let suffix: String =
        high.trim().chars().rev().take_while(|c| !c.is_ascii_digit() && *c != '.').collect();
    let suffix: String = suffix.chars().rev().collect();
    let low_has_unit = low.trim().chars().last().is_some_and(|c| !c.is_ascii_digit() && c != '.');
    let low = if low_has_unit { low.to_string() } else { format!("{}{suffix}", low.trim()) };
    let speed = |t: &str| units::speed_arg(t).map(|v| v.si).map_err(|e| e.to_string());
    let (a, b) = (speed(&low)?, speed(high)?);
    if !(a > 0.0 && b > a) {
        return Err(format!("'{text}': need 0 < LOW < HIGH"));
    }
    Ok((a, b))
}

/// One point of the curves.
#[derive(Debug, Clone, Copy, Serialize)]
struct Point {
    #[serde(rename = "Ve_m_s")]
    ve_m_s: f64,
    #[serde(rename = "Ve_reduced_m_s")]
    ve_reduced_m_s: f64,
    elevator_rad: f64,
    stick_force_n: Option<f64>,
    stick_force_reduced_n: Option<f64>,
}

#[derive(Serialize)]
struct Output<'a> {
    aircraft: &'a str,
    condition: &'a str,
    xcg_mac: f64,
    weight_n: f64,
    standard_weight_n: f64,
    #[serde(rename = "trim_Ve_m_s")]
    trim_ve_m_s: f64,
    trim_elevator_rad: f64,
    trim_tab_rad: Option<f64>,
    checks: Vec<Check>,
    notes: Vec<String>,
    curve: Vec<Point>,
}

/// Run `phugoid trim-curve`.
pub fn run(args: Args, global: Global) -> CommandResult {
    // Both outputs checked (never over each other or the aircraft file) and reserved before
    // any work; written to temporary files, they replace their targets only when both are
    // complete (crate::output).
    let outputs: Vec<(&str, &Path)> = [("-o", &args.output), ("--plot", &args.plot)]
        .into_iter()
        .filter_map(|(flag, p)| p.as_deref().map(|p| (flag, p)))
        .collect();
    let input = resolve::input_file(&args.aircraft);
    let inputs: Vec<(&str, &Path)> = input.iter().map(|p| ("aircraft", p.as_path())).collect();
    crate::output::check_destinations(&outputs, &inputs)?;
    let csv_file = match args.output.as_deref() {
        Some(path) => Some(crate::output::Pending::create(path).map_err(|e| {
            Failure::Data(anyhow!(e).context(format!("cannot write {}", path.display())))
        })?),
        None => None,
    };
    let plot_file = crate::output::reserve_plot_file(args.plot.as_deref())?;
    let selected = resolve::select(&args.aircraft)?;
    let statics = statics_of(&selected)?;
    let c = selected.condition();
    let Models { fixed, free, damping } = statics.models(selected.condition());
    let fixed =
        fixed.map_err(|e| Failure::Data(anyhow!("the trim curve of '{}' {e}", selected.origin)))?;
    let xcg = cg_of(&selected).map_err(|e| Failure::usage(format!("trim-curve {e}")))?;
    let weight = c.weight_n();
    let ws = args.standard_weight.unwrap_or(weight);
    if !(ws > 0.0 && ws.is_finite()) {
        return Err(Failure::usage(format!("--standard-weight {ws}: must be positive")));
    }
    let v_trim = c.equivalent_airspeed_m_s();
    let (v0, v1) = match &args.speeds {
        Some(s) => speed_range(s).map_err(|e| Failure::usage(format!("--speeds: {e}")))?,
        None => (0.6 * v_trim, 1.6 * v_trim),
    };
    let bias = StickForceBias::default();
    let free: Result<StickFree, String> = free;
    let tab = free.as_ref().ok().map(|f| f.trim_tab_rad(xcg, weight, v_trim, &bias));
    let mut notes = Vec::new();
    if let Err(e) = &free {
        notes.push(format!("stick force: {e}"));
    }
    let curve: Vec<Point> = (0..SAMPLES)
        .map(|i| {
            let ve = v0 + (v1 - v0) * i as f64 / (SAMPLES - 1) as f64;
            let fe = match (&free, tab) {
                (Ok(f), Some(t)) => Some(f.stick_force_n(xcg, weight, ve, t)),
                _ => None,
            };
            Point {
                ve_m_s: ve,
                ve_reduced_m_s: ve * (ws / weight).sqrt(),
                elevator_rad: fixed.trim_curve_rad(xcg, weight, ve),
                stick_force_n: fe,
                stick_force_reduced_n: fe.map(|f| f * ws / weight),
            }
        })
        .collect();
    let trim_elevator = fixed.trim_curve_rad(xcg, weight, v_trim);

    let mut checks =
        vec![airworthiness::trim_curve_slope(fixed.trim_curve_slope(xcg, weight, v_trim))];
    if let (Ok(f), Some(t)) = (&free, tab) {
        checks.push(airworthiness::stick_force_slope(f.stick_force_slope(v_trim, t)));
        let points: Vec<(f64, f64)> =
            curve.iter().filter_map(|p| Some((p.ve_m_s, p.stick_force_n?))).collect();
        if let Some(slope) = airworthiness::average_slope(&points) {
            checks.push(airworthiness::part25_stick_force_gradient(slope));
        }
        match &damping {
            Ok(damping) => {
                let per_g =
                    manoeuvre::stick_force_per_g(f, xcg, weight, damping, Manoeuvre::PullUp, &bias);
                checks.push(airworthiness::part23_force_at_limit_load(
                    per_g,
                    args.limit_load,
                    weight,
                    Control::WheelTwoHands,
                ));
            }
            Err(_) => notes.push("Part 23.155 check: needs Cmq".into()),
        }
        let forces: Vec<f64> = points.iter().map(|p| p.1).collect();
        checks.push(airworthiness::maximum_pitch_force(&forces, Control::WheelTwoHands));
    }

    if let Some(path) = &args.output {
        let mut csv = String::from(
            "Ve_m_s,Ve_reduced_m_s,elevator_rad,stick_force_n,stick_force_reduced_n\n",
        );
        for p in &curve {
            let opt = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x}"));
            csv.push_str(&format!(
                "{},{},{},{},{}\n",
                p.ve_m_s,
                p.ve_reduced_m_s,
                p.elevator_rad,
                opt(p.stick_force_n),
                opt(p.stick_force_reduced_n)
            ));
        }
        let pending = csv_file.as_ref().expect("reserved with -o");
        std::io::Write::write_all(&mut pending.file(), csv.as_bytes()).map_err(|e| {
            Failure::Data(anyhow!(e).context(format!("cannot write {}", path.display())))
        })?;
    }
    if let Some(pending) = &plot_file {
        let mut panels = vec![CurvePanel {
            x_label: "Ve [m/s]".into(),
            y_label: "δe [deg]".into(),
            line: curve.iter().map(|p| (p.ve_m_s, p.elevator_rad.to_degrees())).collect(),
            trim: Some((v_trim, trim_elevator.to_degrees())),
            y_reversed: true,
            ..CurvePanel::default()
        }];
        if tab.is_some() {
            panels.push(CurvePanel {
                x_label: "Ve [m/s]".into(),
                y_label: "Fe [N] (push +)".into(),
                line: curve.iter().filter_map(|p| Some((p.ve_m_s, p.stick_force_n?))).collect(),
                trim: Some((v_trim, 0.0)),
                y_reversed: true,
                ..CurvePanel::default()
            });
        }
        let figure = CurveFigure {
            title: format!(
                "{} — {} — trim curve, xcg = {xcg:.3} c̄",
                selected.aircraft.name, c.name
            ),
            panels,
        };
        figure.draw(pending.temp_path()).map_err(|e| Failure::Data(anyhow!(e)))?;
    }
    if let (Some(pending), Some(path)) = (csv_file, &args.output) {
        pending.commit().map_err(|e| {
            Failure::Data(anyhow!(e).context(format!("cannot write {}", path.display())))
        })?;
    }
    if let (Some(pending), Some(path)) = (plot_file, &args.plot) {
        crate::output::commit_plot(pending, path)?;
    }

    if global.json {
        let out = Output {
            aircraft: &selected.aircraft.name,
            condition: &c.name,
            xcg_mac: xcg,
            weight_n: weight,
            standard_weight_n: ws,
            trim_ve_m_s: v_trim,
            trim_elevator_rad: trim_elevator,
            trim_tab_rad: tab,
            checks,
            notes,
            curve,
        };
        let text = serde_json::to_string_pretty(&out).map_err(anyhow::Error::from)?;
        outln!("{text}");
        return Ok(());
    }
    outln!(
        "{} — {}: trim curve at xcg = {} c̄, W = {} N",
        selected.aircraft.name,
        c.name,
        sig(xcg, 4),
        sig(weight, 6)
    );
    match tab {
        Some(t) => outln!(
            "trim point: Ve = {} m/s ({} kt), δe = {} deg, tab δte = {} deg for Fe = 0",
            sig(v_trim, 5),
            sig(v_trim / KT_M_S, 5),
            sig(trim_elevator.to_degrees(), 4),
            sig(t.to_degrees(), 4)
        ),
        None => outln!(
            "trim point: Ve = {} m/s ({} kt), δe = {} deg",
            sig(v_trim, 5),
            sig(v_trim / KT_M_S, 5),
            sig(trim_elevator.to_degrees(), 4)
        ),
    }
    outln!();
    let mut t =
        Table::new(["Ve [m/s]", "Ve [kt]", "Ṽe [m/s]", "δe [deg]", "Fe [N]", "Fe* [N]", ""]);
    for (i, p) in curve.iter().enumerate() {
        if i % 4 != 0 {
            continue;
        }
        let opt = |x: Option<f64>| x.map_or("—".into(), |x| sig(x, 4));
        t.row([
            sig(p.ve_m_s, 4),
            sig(p.ve_m_s / KT_M_S, 4),
            sig(p.ve_reduced_m_s, 4),
            sig(p.elevator_rad.to_degrees(), 4),
            opt(p.stick_force_n),
            opt(p.stick_force_reduced_n),
            String::new(),
        ]);
    }
    let fe_trim = tab.map(|_| "0".to_string()).unwrap_or_else(|| "—".into());
    t.row([
        sig(v_trim, 4),
        sig(v_trim / KT_M_S, 4),
        sig(v_trim * (ws / weight).sqrt(), 4),
        sig(trim_elevator.to_degrees(), 4),
        fe_trim.clone(),
        fe_trim,
        "trim".to_string(),
    ]);
    out!("{}", t.render());
    outln!();
    outln!("airworthiness checks (14 CFR Parts 23 and 25):");
    let mut ct = Table::new(["rule", "value", "limit", "margin", "unit", "result"]);
    for ch in &checks {
        ct.row([
            format!("{:?}", ch.rule),
            sig(ch.value, 4),
            sig(ch.limit, 4),
            sig(ch.margin, 4),
            ch.unit.to_string(),
            if ch.passed { "pass".into() } else { "FAIL".to_string() },
        ]);
    }
    out!("{}", ct.render());
    for n in &notes {
        outln!("note: {n}");
    }
    Ok(())
}
