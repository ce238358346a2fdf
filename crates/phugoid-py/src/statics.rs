//! Static longitudinal stability and control ([`phugoid::statics`], notes ch. 5, 8) of an
//! aircraft with a `[statics]` section at one of its conditions: the neutral and manoeuvre
//! points stick fixed and free, the static margin, Cmα and Cmδ, the elevator trim curve
//! δe(Ve) and the stick-force curve Fe(Ve) over numpy arrays of equivalent airspeed; and the
//! report of `phugoid statics` ([`StaticsReport`], the library's, shared with the CLI).
//!
//! A value that needs data the aircraft lacks raises `ValueError` with the library's reason
//! (e.g. no elevator hinge-moment data for the stick-free values), never a guess.

use crate::aircraft::{PyAircraft, PyCondition};
use numpy::{PyArray1, PyReadonlyArray1};
use phugoid::aircraft::Condition;
use phugoid::statics::manoeuvre::{self, Manoeuvre, PitchDamping};
use phugoid::statics::{Models, StaticsReport, StickFixed, StickForceBias, StickFree};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The stick-fixed and stick-free models of one aircraft at one condition. The Python class
/// `phugoid.Statics` wraps it.
#[pyclass(name = "_Statics", module = "phugoid", frozen)]
pub struct PyStatics {
    fixed: Result<StickFixed, String>,
    free: Result<StickFree, String>,
    damping: Result<PitchDamping, String>,
    condition: Condition,
    /// The report of `phugoid statics` at the condition and its xcg.
    report: StaticsReport,
}

/// One value of the report: key, symbol, quantity, value (None when absent), unit, source,
/// note (why it is absent).
type ReportRow = (
    &'static str,
    &'static str,
    &'static str,
    Option<f64>,
    &'static str,
    &'static str,
    Option<String>,
);

fn err<T>(r: &Result<T, String>) -> PyResult<&T> {
    r.as_ref().map_err(|e| PyValueError::new_err(e.clone()))
}

fn manoeuvre_of(kind: &str, load_factor: f64) -> PyResult<Manoeuvre> {
    match kind {
        "pull-up" => Ok(Manoeuvre::PullUp),
        "turn" if load_factor.is_finite() && load_factor > 1.0 => {
            Ok(Manoeuvre::SteadyTurn { load_factor })
        }
        "turn" => Err(PyValueError::new_err(format!(
            "a steady turn needs a load factor above 1, not {load_factor}"
        ))),
        other => Err(PyValueError::new_err(format!(
            "unknown manoeuvre '{other}' (expected 'pull-up' or 'turn')"
        ))),
    }
}

impl PyStatics {
    /// The cg: `xcg_mac`, else the condition's xcg.
    fn cg(&self, xcg_mac: Option<f64>) -> PyResult<f64> {
        xcg_mac.or(self.condition.x_cg()).ok_or_else(|| {
            PyValueError::new_err("needs the cg: give xcg_mac or set the condition's xcg")
        })
    }

    fn weight(&self, weight_n: Option<f64>) -> f64 {
        weight_n.unwrap_or_else(|| self.condition.weight_n())
    }
}

/// Element-wise `f` over `eas` (m/s) into a new array.
fn curve<'py>(
    py: Python<'py>,
    eas: &PyReadonlyArray1<'py, f64>,
    f: impl Fn(f64) -> f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    Ok(PyArray1::from_iter(py, eas.as_slice()?.iter().map(|&v| f(v))))
}

#[pymethods]
impl PyStatics {
    /// The report of `phugoid statics --json` (aircraft, condition, source, values by key),
    /// as JSON text.
    fn report_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.report).map_err(crate::errors::value_error)
    }

    /// The values of the report in the order of the CLI's table.
    fn report_rows(&self) -> Vec<ReportRow> {
        self.report
            .values
            .iter()
            .map(|v| (v.key, v.symbol, v.quantity, v.value, v.unit, v.from, v.note.clone()))
            .collect()
    }

    /// CNα = CNwα + CNhα (1 − dε/dα)(Vh/V)² Sh/S, 1/rad.
    fn cn_alpha(&self) -> PyResult<f64> {
        Ok(err(&self.fixed)?.cn_alpha())
    }

    /// The stick-fixed neutral point xn,fix/c̄ aft of the leading edge of the MAC.
    fn neutral_point_fixed_mac(&self) -> PyResult<f64> {
        Ok(err(&self.fixed)?.neutral_point_mac())
    }

    /// The stick-free neutral point xn,free/c̄.
    fn neutral_point_free_mac(&self) -> PyResult<f64> {
        Ok(err(&self.free)?.neutral_point_mac())
    }

    /// The stick-fixed manoeuvre point xm,fix/c̄ (`manoeuvre` "pull-up" or "turn" at
    /// `load_factor`).
    #[pyo3(signature = (manoeuvre = "pull-up", load_factor = f64::NAN))]
    fn manoeuvre_point_fixed_mac(&self, manoeuvre: &str, load_factor: f64) -> PyResult<f64> {
        let m = manoeuvre_of(manoeuvre, load_factor)?;
        let (f, d) = (err(&self.fixed)?, err(&self.damping)?);
        Ok(manoeuvre::manoeuvre_point_fixed_mac(f, d, m))
    }

    /// The stick-free manoeuvre point xm,free/c̄.
    #[pyo3(signature = (manoeuvre = "pull-up", load_factor = f64::NAN))]
    fn manoeuvre_point_free_mac(&self, manoeuvre: &str, load_factor: f64) -> PyResult<f64> {
        let m = manoeuvre_of(manoeuvre, load_factor)?;
        let (f, d) = (err(&self.free)?, err(&self.damping)?);
        Ok(manoeuvre::manoeuvre_point_free_mac(f, d, m))
    }

    /// The stick-fixed static margin (xn,fix − xcg)/c̄ (positive: stable).
    #[pyo3(signature = (xcg_mac = None))]
    fn static_margin(&self, xcg_mac: Option<f64>) -> PyResult<f64> {
        Ok(err(&self.fixed)?.static_margin(self.cg(xcg_mac)?))
    }

    /// Cmα = CNα (xcg − xn,fix)/c̄, 1/rad.
    #[pyo3(signature = (xcg_mac = None))]
    fn cm_alpha(&self, xcg_mac: Option<f64>) -> PyResult<f64> {
        Ok(err(&self.fixed)?.cm_alpha(self.cg(xcg_mac)?))
    }

    /// Cmδ at constant CN, 1/rad.
    fn cm_delta(&self) -> PyResult<f64> {
        Ok(err(&self.fixed)?.cm_delta())
    }

    /// dδe/dn, rad per g, stick fixed.
    #[pyo3(signature = (xcg_mac = None, manoeuvre = "pull-up", load_factor = f64::NAN))]
    fn elevator_per_g(
        &self,
        xcg_mac: Option<f64>,
        manoeuvre: &str,
        load_factor: f64,
    ) -> PyResult<f64> {
        let m = manoeuvre_of(manoeuvre, load_factor)?;
        let (f, d) = (err(&self.fixed)?, err(&self.damping)?);
        let cn = self.condition.lift_coefficient();
        Ok(manoeuvre::elevator_per_g(f, self.cg(xcg_mac)?, cn, d, m))
    }

    /// dFe/dn, N per g (positive push), stick free, no downspring or bobweight.
    #[pyo3(signature = (xcg_mac = None, weight_n = None, manoeuvre = "pull-up", load_factor = f64::NAN))]
    fn stick_force_per_g(
        &self,
        xcg_mac: Option<f64>,
        weight_n: Option<f64>,
        manoeuvre: &str,
        load_factor: f64,
    ) -> PyResult<f64> {
        let m = manoeuvre_of(manoeuvre, load_factor)?;
        let (f, d) = (err(&self.free)?, err(&self.damping)?);
        let bias = StickForceBias::default();
        Ok(manoeuvre::stick_force_per_g(f, self.cg(xcg_mac)?, self.weight(weight_n), d, m, &bias))
    }

    /// The elevator trim curve δe(Ve), rad, at each equivalent airspeed Ve (m/s), for the
    /// weight W (N; default the condition's) and cg.
    #[pyo3(signature = (eas_m_s, xcg_mac = None, weight_n = None))]
    fn trim_curve<'py>(
        &self,
        py: Python<'py>,
        eas_m_s: PyReadonlyArray1<'py, f64>,
        xcg_mac: Option<f64>,
        weight_n: Option<f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (f, x, w) = (err(&self.fixed)?, self.cg(xcg_mac)?, self.weight(weight_n));
        curve(py, &eas_m_s, |v| f.trim_curve_rad(x, w, v))
    }

    /// The tab angle δte (rad) that trims the stick force to zero at Ve,tr (m/s).
    #[pyo3(signature = (trim_eas_m_s, xcg_mac = None, weight_n = None))]
    fn trim_tab_rad(
        &self,
        trim_eas_m_s: f64,
        xcg_mac: Option<f64>,
        weight_n: Option<f64>,
    ) -> PyResult<f64> {
        let (f, x, w) = (err(&self.free)?, self.cg(xcg_mac)?, self.weight(weight_n));
        Ok(f.trim_tab_rad(x, w, trim_eas_m_s, &StickForceBias::default()))
    }

    /// The stick-force curve Fe(Ve), N (positive push), at each Ve (m/s) with the tab at
    /// `tab_rad`.
    #[pyo3(signature = (eas_m_s, tab_rad, xcg_mac = None, weight_n = None))]
    fn stick_force<'py>(
        &self,
        py: Python<'py>,
        eas_m_s: PyReadonlyArray1<'py, f64>,
        tab_rad: f64,
        xcg_mac: Option<f64>,
        weight_n: Option<f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (f, x, w) = (err(&self.free)?, self.cg(xcg_mac)?, self.weight(weight_n));
        curve(py, &eas_m_s, |v| f.stick_force_n(x, w, v, tab_rad))
    }
}

/// The static-stability models of `aircraft` (its `[statics]` section) at `condition`.
#[pyfunction]
#[pyo3(name = "_statics")]
pub fn statics_of(
    aircraft: PyRef<'_, PyAircraft>,
    condition: PyRef<'_, PyCondition>,
) -> PyResult<PyStatics> {
    let a = aircraft.aircraft();
    let statics = a.statics.as_ref().ok_or_else(|| {
        PyValueError::new_err(format!(
            "aircraft '{}' has no [statics] section (docs/aircraft-format.md); the built-ins with one are citation-ii and illustrative-tailplane",
            a.name
        ))
    })?;
    let c = condition.condition.clone();
    let Models { fixed, free, damping } = statics.models(&c);
    let report = statics.report(&a.name, &c);
    Ok(PyStatics { fixed, free, damping, condition: c, report })
}
