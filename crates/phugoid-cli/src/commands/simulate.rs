//! `phugoid simulate SCENARIO.toml`: one nonlinear 6-DOF run (notes ch. 3) from a scenario
//! file, as CSV (SI channels, or the NESC check-case columns and units), JSON and a plot. The
//! physics and the scenario reader are `phugoid::dynamics`; this module reads files, prints
//! and writes.

use crate::Global;
use crate::failure::{CommandResult, Failure};
use crate::output::Pending;
use anyhow::{Context, anyhow};
use phugoid::dynamics::output::{Columns, history};
use phugoid::dynamics::scenario::parse_scenario;
use phugoid::history::OutputColumn;
use serde::Serialize;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

const AFTER_HELP: &str = "\
The scenario file (TOML; every dimensional key carries its unit: _m/_ft, _m_s/_ft_s,
_deg/_rad, _deg_s/_rad_s) names the vehicle ([vehicle] dave_ml = [files...] relative to the
scenario, or aircraft = \"citation-500:cruise\"), [earth] model (wgs84, round-rotating, round,
flat) and constants (wgs84, nesc), [atmosphere] model = \"us1976\", an optional [wind],
[initial], optional [controls] and [run] (duration_s, dt_s, integrator = rk4 | dopri45 with
rtol, atol, output_interval_s). See docs/equations-of-motion.md.

--format si (default) writes SI channels (altitude_m, velocity_north_m_s, roll_rad, ...);
--format nesc writes the NESC check-case CSV columns and units (time, eiPosition_ft_X, ...,
dynamicPressure_lbf_ft2), to diff against the NASA files.

Examples:
  phugoid simulate validation/nesc/Atmos_06_DroppedSphereEllipsoidalNoWind/scenario.toml --format nesc -o case6.csv
  phugoid simulate my-scenario.toml --plot run.svg";

/// The CSV columns.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// SI channels with unit-suffixed names.
    Si,
    /// The NESC check-case CSV names and English units.
    Nesc,
}

/// Arguments of `phugoid simulate`.
#[derive(clap::Args)]
#[command(after_help = AFTER_HELP)]
pub struct Args {
    /// The scenario file (TOML).
    pub scenario: PathBuf,
    /// Write the samples as CSV to this file (`-` for standard output).
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Column names and units of the CSV and JSON.
    #[arg(long, value_enum, default_value_t = Format::Si)]
    pub format: Format,
    /// Plot altitude, velocity components, Euler angles and body rates to this file (SVG or
    /// PNG by its extension).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    pub plot: Option<PathBuf>,
}

/// The `--json` document.
#[derive(Serialize)]
struct SimulateJson<'a> {
    columns: &'a [OutputColumn<'a>],
    format: &'static str,
    name: &'a str,
    samples: usize,
}

/// Run `phugoid simulate`.
pub fn run(args: Args, global: Global) -> CommandResult {
    if let Some(plot) = &args.plot {
        let ext = plot.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        if !matches!(ext.as_deref(), Some("svg" | "png")) {
            return Err(Failure::usage(format!(
                "--plot '{}': the file must end in .svg or .png",
                plot.display()
            )));
        }
    }
    let to_stdout = args.output.as_deref() == Some(Path::new("-"));
    if global.json && to_stdout {
        return Err(Failure::usage("--json and `-o -` both write to standard output; pick one"));
    }
    // Every destination checked and reserved before any work: no output over another or over
    // the scenario, and an unwritable directory fails now, not after the run.
    let outputs: Vec<(&str, &Path)> = [("-o", &args.output), ("--plot", &args.plot)]
        .into_iter()
        .filter_map(|(flag, p)| p.as_deref().map(|p| (flag, p)))
        .collect();
    crate::output::check_destinations(&outputs, &[("scenario", args.scenario.as_path())])?;
    let csv_file = match args.output.as_deref() {
        Some(path) if !to_stdout => Some(Pending::create(path).map_err(|e| {
            Failure::Data(anyhow!(e).context(format!("-o: cannot create {}", path.display())))
        })?),
        _ => None,
    };
    let plot_file = crate::output::reserve_plot_file(args.plot.as_deref())?;
    let origin = args.scenario.display().to_string();
    let text = crate::read::read_text(&args.scenario)
        .with_context(|| format!("cannot read scenario {origin}"))
        .map_err(Failure::Data)?;
    let scenario = parse_scenario(&text, &origin).map_err(|e| Failure::Data(anyhow!(e)))?;
    let dir = args.scenario.parent().map(Path::to_path_buf).unwrap_or_default();
    let vehicle = scenario
        .vehicle(|path| crate::read::read_text(&dir.join(path)).map_err(|e| format!("{e:#}")))
        .map_err(|e| Failure::Data(anyhow!(e).context(format!("{origin}: [vehicle]"))))?;
    // Progress on standard error when it is a terminal, at most every half second.
    let terminal = std::io::stderr().is_terminal();
    let duration = scenario.setup.run.duration_s;
    let started = std::time::Instant::now();
    let mut shown = 0.0_f64;
    let mut progress = |t: f64| {
        let elapsed = started.elapsed().as_secs_f64();
        if terminal && elapsed - shown >= 0.5 {
            shown = elapsed;
            eprint!("\rsimulated {t:.1} of {duration} s ({:.0} %)", 100.0 * t / duration);
        }
    };
    let result = scenario.setup.simulate_observed(vehicle.as_ref(), &mut progress);
    if terminal && shown > 0.0 {
        eprintln!();
    }
    let (samples, _) = result
        .map_err(|e| Failure::Data(anyhow!(e).context(format!("{origin}: the run failed"))))?;
    let si = history(&samples, Columns::Si);
    let table = match args.format {
        Format::Si => si.clone(),
        Format::Nesc => history(&samples, Columns::Nesc),
    };
    let mut columns = table.output_columns(false);
    if args.format == Format::Nesc {
        columns[0].name = "time";
    }
    if to_stdout {
        super::response::write_columns_csv(std::io::stdout().lock(), &columns)?;
    }
    if let (Some(pending), Some(path)) = (&csv_file, &args.output) {
        super::response::write_columns_csv(std::io::BufWriter::new(pending.file()), &columns)
            .map_err(|e| {
                Failure::Data(e.context(format!("-o: cannot write {}", path.display())))
            })?;
    }
    if let (Some(pending), Some(path)) = (&plot_file, &args.plot) {
        phugoid_plot::simulation::figure(scenario.name.clone(), &si)
            .draw(pending.temp_path())
            .map_err(|e| Failure::Data(anyhow!(e).context(format!("--plot {}", path.display()))))?;
    }
    // Both complete: only now do they replace their targets.
    if let (Some(pending), Some(path)) = (csv_file, &args.output) {
        pending.commit().map_err(|e| {
            Failure::Data(anyhow!(e).context(format!("-o: cannot write {}", path.display())))
        })?;
    }
    if let (Some(pending), Some(path)) = (plot_file, &args.plot) {
        crate::output::commit_plot(pending, path)?;
    }
    if global.json {
        let json = SimulateJson {
            columns: &columns,
            format: if args.format == Format::Nesc { "nesc" } else { "si" },
            name: &scenario.name,
            samples: samples.len(),
        };
        let mut out = std::io::stdout().lock();
        serde_json::to_writer(&mut out, &json).map_err(anyhow::Error::from)?;
        writeln!(out)?;
    } else if !to_stdout {
        let mut out = std::io::stdout().lock();
        let last = samples.last().expect("a run has its first sample");
        writeln!(out, "{}", scenario.name)?;
        writeln!(
            out,
            "{} samples, 0 to {} s; at the end: altitude {:.3} m, airspeed {:.3} m/s",
            samples.len(),
            last.time_s,
            last.altitude_m,
            last.airspeed_m_s
        )?;
        for (what, path) in [("CSV", &args.output), ("plot", &args.plot)] {
            if let Some(p) = path {
                writeln!(out, "{what} written to {}", p.display())?;
            }
        }
    }
    Ok(())
}
