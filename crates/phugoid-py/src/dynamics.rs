//! The nonlinear 6-DOF simulator ([`phugoid::dynamics`]): a scenario (the TOML of
//! `phugoid simulate`, its vehicle from DAVE-ML files or a built-in aircraft's derivative
//! model) flown by the library with the GIL released; the time history as numpy columns with
//! their names and units, SI or the NESC check-case columns, and the figure of
//! `phugoid simulate --plot` as SVG.

use numpy::PyArray1;
use phugoid::dynamics::output::{Columns, history};
use phugoid::dynamics::scenario::parse_scenario;
use phugoid::history::TimeHistory;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::path::{Path, PathBuf};

/// The largest DAVE-ML file a scenario may name (a device or FIFO is refused too).
const MAX_BYTES: u64 = 64 * 1024 * 1024;

/// The text of the regular file `path`, below [`MAX_BYTES`].
fn read_bounded(path: &Path) -> Result<String, String> {
    let meta = std::fs::metadata(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if !meta.is_file() {
        return Err(format!("{}: not a regular file", path.display()));
    }
    if meta.len() > MAX_BYTES {
        return Err(format!(
            "{}: {} bytes, more than the {MAX_BYTES}-byte limit",
            path.display(),
            meta.len()
        ));
    }
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// One simulated run: its time history and the work done. The Python class
/// `phugoid.Simulation` wraps it.
#[pyclass(name = "_Simulation", module = "phugoid", frozen)]
pub struct PySimulation {
    /// The SI channels (`altitude_m`, `roll_rad`, …): the figure's, and the columns unless
    /// `nesc`.
    si: TimeHistory,
    /// The NESC check-case columns, when they were asked for: then the columns.
    nesc: Option<TimeHistory>,
    name: String,
    steps: u64,
    rate_evaluations: u64,
    rejected_steps: u64,
}

/// One output column: name, unit, symbol, description, values.
type OutColumn<'py> = (String, String, String, String, Bound<'py, PyArray1<f64>>);

#[pymethods]
impl PySimulation {
    /// The scenario's `name`.
    fn name(&self) -> &str {
        &self.name
    }

    /// (integration steps, evaluations of the equations, rejected steps).
    fn statistics(&self) -> (u64, u64, u64) {
        (self.steps, self.rate_evaluations, self.rejected_steps)
    }

    /// Time (`time_s`, or `time` in the NESC columns), then every channel.
    fn columns<'py>(&self, py: Python<'py>) -> Vec<OutColumn<'py>> {
        let h = self.nesc.as_ref().unwrap_or(&self.si);
        let time_name = if self.nesc.is_some() { "time" } else { "time_s" };
        let mut out = vec![(
            time_name.to_owned(),
            "s".to_owned(),
            "t".to_owned(),
            "simulated time".to_owned(),
            PyArray1::from_slice(py, h.time_s()),
        )];
        for c in h.columns() {
            let ch = c.channel;
            out.push((
                ch.name.to_owned(),
                ch.unit.to_owned(),
                ch.symbol.to_owned(),
                ch.description.to_owned(),
                PyArray1::from_slice(py, c.values),
            ));
        }
        out
    }

    /// The figure of `phugoid simulate --plot` ([`phugoid_plot::simulation`]: h, V_N, V_E,
    /// V_D, ψ, θ, φ, p, q, r against t, from the SI channels whatever the columns) as SVG text.
    fn svg(&self, py: Python<'_>) -> PyResult<String> {
        let figure = phugoid_plot::simulation::figure(self.name.clone(), &self.si);
        py.detach(|| crate::plots::svg(|p| figure.draw(p)))
    }
}

/// Fly the scenario `text` (`origin` names it in errors; DAVE-ML paths are relative to
/// `base_dir`); the columns are SI, or the NESC check-case names and units when `nesc`.
#[pyfunction]
#[pyo3(name = "_simulate")]
pub fn simulate_scenario(
    py: Python<'_>,
    text: String,
    origin: String,
    base_dir: Option<PathBuf>,
    nesc: bool,
) -> PyResult<PySimulation> {
    let scenario = parse_scenario(&text, &origin).map_err(|e| {
        let n = e.diagnostics.len();
        let plural = if n == 1 { "" } else { "s" };
        let text = format!("{e}\nerror: {origin}: {n} problem{plural} found");
        crate::errors::scenario_file_error(py, &e, text)
    })?;
    let dir = base_dir.unwrap_or_default();
    // The vehicle is built and flown with the GIL released (a `dyn Vehicle` stays on this
    // thread).
    let (samples, statistics) = py
        .detach(|| {
            let vehicle = scenario
                .vehicle(|path| read_bounded(&dir.join(path)))
                .map_err(|e| format!("{origin}: [vehicle]: {e}"))?;
            scenario
                .setup
                .simulate_with_statistics(vehicle.as_ref())
                .map_err(|e| format!("{origin}: the run failed: {e}"))
        })
        .map_err(PyValueError::new_err)?;
    Ok(PySimulation {
        si: history(&samples, Columns::Si),
        nesc: nesc.then(|| history(&samples, Columns::Nesc)),
        name: scenario.name,
        steps: statistics.steps,
        rate_evaluations: statistics.rate_evaluations,
        rejected_steps: statistics.rejected_steps,
    })
}
