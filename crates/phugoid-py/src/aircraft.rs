//! `phugoid.Aircraft` and `phugoid.Condition`: the library's [`Aircraft`] and [`Condition`]
//! with read-only attributes in SI units, the derivatives by their TOML key, and
//! `Condition.replace(**values)` for new conditions (the builder of the library re-derives
//! μc, μb, CL, CX0 and CZ0).
//!
//! Both pickle by their *recipe*: the TOML text they were read from, the condition's name and
//! the replaced values in order, so that a worker process rebuilds exactly the same numbers
//! (the same parse and the same builder calls).

use crate::errors::{aircraft_file_error, value_error};
use phugoid::aircraft::keys::{self, Section};
use phugoid::aircraft::notation::Conversion;
use phugoid::aircraft::{
    Aircraft, AsymmetricData, Condition, ConditionError, DensitySource, SymmetricDerivatives,
    database, parse_aircraft_file,
};
use pyo3::exceptions::{PyAttributeError, PyKeyError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::collections::BTreeMap;
use std::sync::Arc;

/// The TOML text an aircraft was read from and the name it is reported under.
#[derive(Debug, Clone)]
pub struct Source {
    text: Arc<str>,
    origin: Arc<str>,
}

impl Source {
    fn parse(&self, py: Python<'_>) -> PyResult<(Aircraft, Vec<String>, Option<Conversion>)> {
        let file = parse_aircraft_file(&self.text, &self.origin)
            .map_err(|e| aircraft_file_error(py, &e))?;
        let warnings = file.warnings.iter().map(|w| w.render(&file.origin, "warning")).collect();
        Ok((file.aircraft, warnings, file.conversion))
    }
}

/// One value a condition was changed by ([`PyCondition::replace`]), resolved once so that a
/// sweep applies it without looking the key up again.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Field {
    /// V, m/s.
    Airspeed,
    /// m, kg.
    Mass,
    /// ρ, kg/m³.
    Density,
    /// h, m (density from US-1976).
    Altitude,
    /// θ0, rad.
    Theta0,
    /// α0, rad.
    Alpha0,
    /// xcg/c̄.
    Xcg,
    /// xref/c̄.
    Xref,
    /// A key of [`SymmetricDerivatives`] (KY², the derivatives of the symmetric motion).
    Symmetric(&'static str),
    /// A key of [`AsymmetricData`] (KX², KZ², KXZ, the derivatives of the asymmetric motion).
    Asymmetric(&'static str),
}

/// The TOML keys of `Field`s, with the Python names that are accepted for them.
const CONDITION_FIELDS: &[(&str, &str, Field)] = &[
    ("V", "airspeed_m_s", Field::Airspeed),
    ("m", "mass_kg", Field::Mass),
    ("rho", "density_kg_m3", Field::Density),
    ("altitude", "altitude_m", Field::Altitude),
    ("theta0", "theta0_rad", Field::Theta0),
    ("alpha0", "alpha0_rad", Field::Alpha0),
    ("xcg", "x_cg", Field::Xcg),
    ("xref", "x_ref", Field::Xref),
];

impl Field {
    /// The field named `name` (a TOML key such as `m`, `Cma`, `KXZ`, or a Python name such as
    /// `mass_kg`) and its TOML key.
    pub fn resolve(name: &str) -> Result<(Field, &'static str), ConditionError> {
        if let Some((key, _, f)) =
            CONDITION_FIELDS.iter().find(|(k, p, _)| *k == name || *p == name)
        {
            return Ok((*f, key));
        }
        for key in keys::KEYS {
            if key.name != name {
                continue;
            }
            if is_symmetric_key(key.name) {
                return Ok((Field::Symmetric(key.name), key.name));
            }
            if is_asymmetric_key(key.name) {
                return Ok((Field::Asymmetric(key.name), key.name));
            }
        }
        let suggestion = [Section::Condition, Section::Symmetric, Section::Asymmetric]
            .into_iter()
            .find_map(|s| keys::suggest(s, name))
            .map(|k| k.name);
        Err(ConditionError::UnknownKey { key: name.to_owned(), suggestion })
    }

    /// Whether changing this field changes the steady flight, so that μc, μb, CL, CX0 and CZ0
    /// must follow (a table's printed values no longer apply).
    fn changes_steady_flight(self) -> bool {
        matches!(
            self,
            Field::Airspeed | Field::Mass | Field::Density | Field::Altitude | Field::Theta0
        )
    }
}

/// A symmetric-motion data set with every key set, to ask which keys it has.
fn is_symmetric_key(name: &str) -> bool {
    SymmetricDerivatives::from_values(|_| Some(0.0)).is_ok_and(|s| s.value(name).is_some())
}

/// An asymmetric-motion data set with every key set, to ask which keys it has.
fn is_asymmetric_key(name: &str) -> bool {
    AsymmetricData::from_values(|_| Some(0.0)).is_ok_and(|s| s.value(name).is_some())
}

/// `base` with the `fields` set (in order; a later value of the same field wins), re-derived
/// by the library's builder.
pub fn apply(base: &Condition, fields: &[(Field, f64)]) -> Result<Condition, ConditionError> {
    let mut b = base_builder(base, fields.iter().map(|(f, _)| f));
    let mut sym: BTreeMap<&str, f64> = BTreeMap::new();
    let mut asym: BTreeMap<&str, f64> = BTreeMap::new();
    for &(f, v) in fields {
        match f {
            Field::Symmetric(k) => {
                sym.insert(k, v);
            }
            Field::Asymmetric(k) => {
                asym.insert(k, v);
            }
            f => b = set(b, f, v),
        }
    }
    if !sym.is_empty() {
        let Some(s) = base.symmetric.as_ref() else {
            return Err(ConditionError::Missing { key: "symmetric" });
        };
        let d = SymmetricDerivatives::from_values(|k| sym.get(k).copied().or(s.value(k)))?;
        b = b.symmetric(d);
    }
    if !asym.is_empty() {
        let Some(a) = base.asymmetric.as_ref() else {
            return Err(ConditionError::Missing { key: "asymmetric" });
        };
        let d = AsymmetricData::from_values(|k| asym.get(k).copied().or(a.value(k)))?;
        b = b.asymmetric(d);
    }
    b.build()
}

/// Where a [`Sweep`] puts one value of a row: a builder setter, or a field of one of the
/// derivative tables (looked up by key once per batch, not per row).
#[derive(Clone, Copy)]
enum Target {
    /// A primary value of the condition, set on the builder.
    Builder(Field),
    /// A field of the base's [`SymmetricDerivatives`].
    Symmetric(fn(&mut SymmetricDerivatives) -> &mut f64),
    /// A field of the base's [`AsymmetricData`].
    Asymmetric(fn(&mut AsymmetricData) -> &mut f64),
}

/// [`apply`] with the fields resolved once for many rows over one base condition (the batch
/// API, `phugoid.modes_batch` over a structured array): the base's builder (with its printed
/// values dropped when a field changes the steady flight) is prepared once, and each row sets
/// its values on a copy of it and on copies of the base's derivative tables, then builds. The
/// result, condition or error, is the one [`apply`] gives for the same fields and values:
/// a table's key is checked finite in the format's order as `from_values` checks it, before
/// the builder validates the rest.
pub struct Sweep {
    builder: phugoid::aircraft::ConditionBuilder,
    targets: Vec<Target>,
    symmetric: Option<Option<SymmetricDerivatives>>,
    asymmetric: Option<Option<AsymmetricData>>,
    /// Every value of the base's tables is finite: a row whose table values are finite then
    /// needs no scan for the first non-finite key.
    tables_finite: bool,
}

impl Sweep {
    /// The sweep over `base` setting `fields`, in order, in every row.
    pub fn new(base: &Condition, fields: &[Field]) -> Sweep {
        let builder = base_builder(base, fields.iter());
        let targets: Vec<Target> = fields
            .iter()
            .map(|&f| match f {
                Field::Symmetric(k) => Target::Symmetric(
                    SymmetricDerivatives::field_of(k).expect("a resolved symmetric key"),
                ),
                Field::Asymmetric(k) => Target::Asymmetric(
                    AsymmetricData::field_of(k).expect("a resolved asymmetric key"),
                ),
                f => Target::Builder(f),
            })
            .collect();
        let has_symmetric = targets.iter().any(|t| matches!(t, Target::Symmetric(_)));
        let has_asymmetric = targets.iter().any(|t| matches!(t, Target::Asymmetric(_)));
        let tables_finite =
            base.symmetric.is_none_or(|s| s.key_values().all(|(_, x)| x.is_finite()))
                && base.asymmetric.is_none_or(|a| a.key_values().all(|(_, x)| x.is_finite()));
        Sweep {
            builder,
            targets,
            symmetric: has_symmetric.then(|| base.symmetric.map(|s| *s.derivatives())),
            asymmetric: has_asymmetric.then_some(base.asymmetric),
            tables_finite,
        }
    }

    /// The condition of one row: `values[j]` for the j-th field of [`Sweep::new`].
    pub fn condition(
        &self,
        values: impl Iterator<Item = f64>,
    ) -> Result<Condition, ConditionError> {
        let mut b = self.builder.clone();
        let mut symmetric = self.symmetric.flatten();
        let mut asymmetric = self.asymmetric.flatten();
        let mut scan = !self.tables_finite;
        for (target, v) in self.targets.iter().zip(values) {
            scan |= !v.is_finite() && !matches!(target, Target::Builder(_));
            match *target {
                Target::Builder(f) => b = set(b, f, v),
                Target::Symmetric(field) => {
                    if let Some(d) = symmetric.as_mut() {
                        *field(d) = v;
                    }
                }
                Target::Asymmetric(field) => {
                    if let Some(d) = asymmetric.as_mut() {
                        *field(d) = v;
                    }
                }
            }
        }
        if self.symmetric.is_some() {
            b = b
                .symmetric(row_table(symmetric, "symmetric", scan, |d| first_bad(d.key_values()))?);
        }
        if self.asymmetric.is_some() {
            b = b.asymmetric(row_table(asymmetric, "asymmetric", scan, |d| {
                first_bad(d.key_values())
            })?);
        }
        b.build()
    }
}

/// A row's derivative table `[condition.<key>]` as the builder would take it: missing is an
/// error, and (with `scan`) so is its first non-finite value (`first_bad`), by key.
fn row_table<T>(
    table: Option<T>,
    key: &'static str,
    scan: bool,
    first_bad: impl Fn(&T) -> Option<(&'static str, f64)>,
) -> Result<T, ConditionError> {
    let d = table.ok_or(ConditionError::Missing { key })?;
    match scan.then(|| first_bad(&d)).flatten() {
        Some((key, value)) => Err(ConditionError::NotFinite { key, value }),
        None => Ok(d),
    }
}

/// The first (key, value) that is not finite.
fn first_bad(
    mut key_values: impl Iterator<Item = (&'static str, f64)>,
) -> Option<(&'static str, f64)> {
    key_values.find(|(_, x)| !x.is_finite())
}

/// The builder that `fields` are set on over `base`: the base's, with its printed values
/// dropped when a field changes the steady flight (so that μc, μb, CL, CX0 and CZ0 are
/// re-derived), and a density that came from the printed μc kept as a given density.
fn base_builder<'a>(
    base: &Condition,
    mut fields: impl Iterator<Item = &'a Field>,
) -> phugoid::aircraft::ConditionBuilder {
    let b = base.to_builder();
    if !fields.any(|f| f.changes_steady_flight()) {
        return b;
    }
    let b = if base.density_source() == DensitySource::FromMuC {
        b.density_kg_m3(base.density_kg_m3())
    } else {
        b
    };
    b.without_given_values()
}

/// `b` with the primary value `f` set to `v` (a table field is not a builder setter).
fn set(
    b: phugoid::aircraft::ConditionBuilder,
    f: Field,
    v: f64,
) -> phugoid::aircraft::ConditionBuilder {
    match f {
        Field::Airspeed => b.airspeed_m_s(v),
        Field::Mass => b.mass_kg(v),
        Field::Density => b.density_kg_m3(v),
        Field::Altitude => b.altitude_m(v),
        Field::Theta0 => b.theta0_rad(v),
        Field::Alpha0 => b.alpha0_rad(v),
        Field::Xcg => b.x_cg(v),
        Field::Xref => b.x_ref(v),
        Field::Symmetric(_) | Field::Asymmetric(_) => b,
    }
}

/// An aircraft: its name, source, geometry and flight conditions.
///
/// Made by :meth:`Aircraft.builtin`, :meth:`Aircraft.from_file` or
/// :meth:`Aircraft.from_toml`; a bad file raises :class:`AircraftFileError` with the CLI's
/// text.
#[pyclass(name = "Aircraft", module = "phugoid", frozen)]
pub struct PyAircraft {
    aircraft: Aircraft,
    source: Source,
    warnings: Vec<String>,
    /// For a file in another notation: what the conversion on read did.
    conversion: Option<Conversion>,
}

impl PyAircraft {
    /// The aircraft's `[lateral_controls]` (control limits and hinge data), if it has them.
    pub fn lateral_controls(
        &self,
    ) -> Option<&phugoid::aircraft::lateral_controls::LateralControls> {
        self.aircraft.lateral_controls.as_ref()
    }

    fn from_source(py: Python<'_>, source: Source) -> PyResult<Self> {
        let (aircraft, warnings, conversion) = source.parse(py)?;
        Ok(Self { aircraft, source, warnings, conversion })
    }

    fn condition_object(&self, index: usize) -> PyCondition {
        PyCondition {
            condition: self.aircraft.conditions[index].clone(),
            aircraft_name: self.aircraft.name.clone(),
            source: self.source.clone(),
            base: self.aircraft.conditions[index].name.clone(),
            overrides: Vec::new(),
        }
    }

    /// The library's aircraft (for the bindings of other modules: statics).
    pub(crate) fn aircraft(&self) -> &Aircraft {
        &self.aircraft
    }
}

#[pymethods]
impl PyAircraft {
    /// The built-in aircraft `name` (e.g. ``"citation-500"``); KeyError for an unknown name.
    #[staticmethod]
    fn builtin(py: Python<'_>, name: &str) -> PyResult<Self> {
        let Some((n, text)) = database::BUILTIN.iter().find(|(n, _)| *n == name) else {
            let known: Vec<_> = database::names().collect();
            let e = database::DatabaseError::Unknown { name: name.to_owned(), known };
            return Err(PyKeyError::new_err(e.to_string()));
        };
        let origin = format!("aircraft/{n}.toml (built-in)");
        Self::from_source(py, Source { text: Arc::from(*text), origin: Arc::from(origin) })
    }

    /// The aircraft of the TOML file at `path` (str or os.PathLike).
    #[staticmethod]
    fn from_file(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        // Only a regular file, and one no aircraft file comes near (the CLI's default limit):
        // a device or a FIFO would be read until memory runs out, or forever.
        const MAX_BYTES: u64 = 64 * 1024 * 1024;
        let meta = std::fs::metadata(&path)?;
        if !meta.is_file() {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "{}: not a regular file",
                path.display()
            )));
        }
        if meta.len() > MAX_BYTES {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "{}: {} bytes, more than the {MAX_BYTES}-byte limit of an aircraft file",
                path.display(),
                meta.len()
            )));
        }
        let text = std::fs::read_to_string(&path)?;
        let origin = path.display().to_string();
        Self::from_source(py, Source { text: Arc::from(text), origin: Arc::from(origin) })
    }

    /// The aircraft of the TOML `text`; `origin` names it in error messages.
    #[staticmethod]
    #[pyo3(signature = (text, origin = "<string>"))]
    fn from_toml(py: Python<'_>, text: &str, origin: &str) -> PyResult<Self> {
        Self::from_source(py, Source { text: Arc::from(text), origin: Arc::from(origin) })
    }

    /// The condition `name` (the first one when None); KeyError when the aircraft has none
    /// of that name.
    #[pyo3(signature = (name = None))]
    fn condition(&self, name: Option<&str>) -> PyResult<PyCondition> {
        let index = match name {
            None => 0,
            Some(n) => {
                self.aircraft.conditions.iter().position(|c| c.name == n).ok_or_else(|| {
                    let names: Vec<_> =
                        self.aircraft.conditions.iter().map(|c| c.name.as_str()).collect();
                    PyKeyError::new_err(format!(
                        "aircraft '{}' has no condition '{n}' (it has: {})",
                        self.aircraft.name,
                        names.join(", ")
                    ))
                })?
            }
        };
        Ok(self.condition_object(index))
    }

    /// All conditions, in file order.
    #[getter]
    fn conditions(&self) -> Vec<PyCondition> {
        (0..self.aircraft.conditions.len()).map(|i| self.condition_object(i)).collect()
    }

    /// The names of the conditions, in file order.
    #[getter]
    fn condition_names(&self) -> Vec<String> {
        self.aircraft.conditions.iter().map(|c| c.name.clone()).collect()
    }

    /// Display name, e.g. "Cessna Ce500 Citation I".
    #[getter]
    fn name(&self) -> &str {
        &self.aircraft.name
    }

    /// Where the numbers come from.
    #[getter]
    fn source(&self) -> &str {
        &self.aircraft.source
    }

    /// The file name or built-in name the aircraft was read from.
    #[getter]
    fn origin(&self) -> &str {
        &self.source.origin
    }

    /// The TOML text the aircraft was read from.
    #[getter]
    fn toml(&self) -> &str {
        &self.source.text
    }

    /// The reader's warnings, each as the CLI prints it.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// For a file in another notation, what its conversion on read did:
    /// ``{"notation": "etkin" | "dimensional", "description", "defaulted": [keys taken as
    /// zero], "dropped": {key: value (SI, per unit mass or inertia)}}``; None for a file in the
    /// notes' notation.
    #[getter]
    fn conversion<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(c) = &self.conversion else { return Ok(None) };
        let d = PyDict::new(py);
        d.set_item("notation", c.notation.key())?;
        d.set_item("description", &c.description)?;
        d.set_item("defaulted", c.defaulted.clone())?;
        let dropped = PyDict::new(py);
        for (k, x) in &c.dropped {
            dropped.set_item(*k, *x)?;
        }
        d.set_item("dropped", dropped)?;
        Ok(Some(d))
    }

    /// The aircraft as the TOML text of a file in `notation`: ``"delft"`` (the notes' format,
    /// every condition, or only `condition` when given), ``"etkin"`` or ``"dimensional"`` (one
    /// condition, the first when None; `axes` ``"body"`` | ``"stability"``, `primed`, `units`
    /// ``"SI"`` | ``"US"`` for the dimensional one). ValueError for a notation, axes or units
    /// it does not know, or a condition the notation cannot hold (e.g. Etkin's set has no CXq;
    /// body axes need α0).
    #[pyo3(signature = (notation, condition = None, axes = "stability", primed = false, units = "SI"))]
    fn to_notation(
        &self,
        notation: &str,
        condition: Option<&str>,
        axes: &str,
        primed: bool,
        units: &str,
    ) -> PyResult<String> {
        crate::notation::to_notation(&self.aircraft, notation, condition, axes, primed, units)
    }

    /// Wing geometry: ``{"wing_area_m2", "chord_m", "span_m"}``.
    #[getter]
    fn geometry<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let g = &self.aircraft.geometry;
        let d = PyDict::new(py);
        d.set_item("wing_area_m2", g.wing_area_m2)?;
        d.set_item("chord_m", g.chord_m)?;
        d.set_item("span_m", g.span_m)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Aircraft({:?}, conditions={:?})",
            self.aircraft.name,
            self.aircraft.conditions.iter().map(|c| c.name.as_str()).collect::<Vec<_>>()
        )
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let f = py.import("phugoid._phugoid")?.getattr("_aircraft_from_recipe")?;
        let args = PyTuple::new(py, [&*self.source.text, &*self.source.origin])?;
        Ok((f, args))
    }
}

/// A flight condition: steady, straight, symmetric flight with its inertia and derivatives.
///
/// Attributes in SI units (``airspeed_m_s``, ``density_kg_m3``, ``mass_kg``, …), the
/// non-dimensional ``mu_c``, ``mu_b``, ``lift_coefficient``; every numeric key of the aircraft
/// format by its TOML key (``c["Cma"]``, ``c.Cma``, ``c.derivative("Cma")``).
#[pyclass(name = "Condition", module = "phugoid", frozen)]
#[derive(Clone)]
pub struct PyCondition {
    /// The condition.
    pub condition: Condition,
    aircraft_name: String,
    source: Source,
    base: String,
    overrides: Vec<(&'static str, f64)>,
}

impl PyCondition {
    /// A new condition from this one with `fields` set.
    pub fn with_fields(
        &self,
        fields: &[(Field, &'static str, f64)],
    ) -> Result<PyCondition, ConditionError> {
        let f: Vec<(Field, f64)> = fields.iter().map(|(f, _, v)| (*f, *v)).collect();
        let condition = apply(&self.condition, &f)?;
        let mut overrides = self.overrides.clone();
        overrides.extend(fields.iter().map(|(_, k, v)| (*k, *v)));
        Ok(PyCondition {
            condition,
            aircraft_name: self.aircraft_name.clone(),
            source: self.source.clone(),
            base: self.base.clone(),
            overrides,
        })
    }

    fn value_of(&self, key: &str) -> Option<f64> {
        keys::condition_value(&self.condition, key)
    }
}

#[pymethods]
impl PyCondition {
    /// Name of the condition, e.g. "cruise".
    #[getter]
    fn name(&self) -> &str {
        &self.condition.name
    }

    /// Name of the aircraft it belongs to.
    #[getter]
    pub fn aircraft_name(&self) -> &str {
        &self.aircraft_name
    }

    /// True airspeed V, m/s.
    #[getter]
    fn airspeed_m_s(&self) -> f64 {
        self.condition.airspeed_m_s()
    }

    /// Air density ρ, kg/m³.
    #[getter]
    fn density_kg_m3(&self) -> f64 {
        self.condition.density_kg_m3()
    }

    /// Geometric altitude h, m, when the density came from US-1976; else None.
    #[getter]
    fn altitude_m(&self) -> Option<f64> {
        self.condition.altitude_m()
    }

    /// Mass m, kg.
    #[getter]
    fn mass_kg(&self) -> f64 {
        self.condition.mass_kg()
    }

    /// Pitch attitude of the steady flight θ0, rad.
    #[getter]
    fn theta0_rad(&self) -> f64 {
        self.condition.theta0_rad()
    }

    /// Angle of attack of the steady flight α0, rad, if given.
    #[getter]
    fn alpha0_rad(&self) -> Option<f64> {
        self.condition.alpha0_rad()
    }

    /// Non-dimensional mass of the symmetric motion μc = m/(ρ S c̄).
    #[getter]
    fn mu_c(&self) -> f64 {
        self.condition.mu_c()
    }

    /// Non-dimensional mass of the asymmetric motion μb = m/(ρ S b).
    #[getter]
    fn mu_b(&self) -> f64 {
        self.condition.mu_b()
    }

    /// Lift coefficient of the steady flight CL.
    #[getter]
    fn lift_coefficient(&self) -> f64 {
        self.condition.lift_coefficient()
    }

    /// Weight W = m g₀, N.
    #[getter]
    fn weight_n(&self) -> f64 {
        self.condition.weight_n()
    }

    /// Dynamic pressure ½ρV², Pa.
    #[getter]
    fn dynamic_pressure_pa(&self) -> f64 {
        self.condition.dynamic_pressure_pa()
    }

    /// Equivalent airspeed V √(ρ/ρ0), m/s.
    #[getter]
    fn equivalent_airspeed_m_s(&self) -> f64 {
        self.condition.equivalent_airspeed_m_s()
    }

    /// Time scale of the symmetric motion c̄/V, s.
    #[getter]
    fn chord_time_s(&self) -> f64 {
        self.condition.chord_time_s()
    }

    /// Time scale of the asymmetric motion b/V, s.
    #[getter]
    fn span_time_s(&self) -> f64 {
        self.condition.span_time_s()
    }

    /// Wing area S, m².
    #[getter]
    fn wing_area_m2(&self) -> f64 {
        self.condition.geometry().wing_area_m2
    }

    /// Mean aerodynamic chord c̄, m.
    #[getter]
    fn chord_m(&self) -> f64 {
        self.condition.geometry().chord_m
    }

    /// Wing span b, m.
    #[getter]
    fn span_m(&self) -> f64 {
        self.condition.geometry().span_m
    }

    /// Centre of gravity xcg/c̄, if given.
    #[getter]
    fn x_cg(&self) -> Option<f64> {
        self.condition.x_cg()
    }

    /// Whether the condition has the derivatives of the symmetric motion.
    #[getter]
    fn has_symmetric(&self) -> bool {
        self.condition.symmetric.is_some()
    }

    /// Whether the condition has the derivatives of the asymmetric motion.
    #[getter]
    fn has_asymmetric(&self) -> bool {
        self.condition.asymmetric.is_some()
    }

    /// The values the condition was changed by since it was read, as (TOML key, value) pairs.
    #[getter]
    fn replaced(&self) -> Vec<(&'static str, f64)> {
        self.overrides.clone()
    }

    /// The value of the numeric TOML key `key` (``"Cma"``, ``"KY2"``, ``"muc"``, ``"V"``), as
    /// used (given, defaulted or derived). KeyError when the condition has no such value.
    fn derivative(&self, key: &str) -> PyResult<f64> {
        self.value_of(key).ok_or_else(|| {
            PyKeyError::new_err(format!("condition '{}' has no value '{key}'", self.condition.name))
        })
    }

    fn __getitem__(&self, key: &str) -> PyResult<f64> {
        self.derivative(key)
    }

    fn __getattr__(&self, name: &str) -> PyResult<f64> {
        self.value_of(name).ok_or_else(|| {
            PyAttributeError::new_err(format!("'Condition' object has no attribute '{name}'"))
        })
    }

    /// Every numeric value of the condition by its TOML key, in the order of the format.
    fn values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for key in keys::KEYS {
            if let Some(v) = self.value_of(key.name) {
                d.set_item(key.name, v)?;
            }
        }
        Ok(d)
    }

    /// The unit and meaning of each numeric TOML key the condition has: ``{key: (symbol,
    /// unit, meaning)}``.
    #[staticmethod]
    fn key_table() -> Vec<(&'static str, &'static str, &'static str, &'static str)> {
        keys::KEYS.iter().map(|k| (k.name, k.symbol, k.unit, k.short_meaning())).collect()
    }

    /// A new condition with the given values (TOML keys or the attribute names: ``m`` or
    /// ``mass_kg``, ``V`` or ``airspeed_m_s``, ``rho``, ``altitude``, ``theta0``, ``Cma``,
    /// ``KY2``, …). Changing V, m, ρ, h or θ0 re-derives μc, μb, CL, CX0 and CZ0.
    #[pyo3(signature = (**values))]
    fn replace(&self, values: Option<&Bound<'_, PyDict>>) -> PyResult<PyCondition> {
        let mut fields = Vec::new();
        if let Some(values) = values {
            for (k, v) in values.iter() {
                let name: String = k.extract()?;
                let value: f64 = v.extract()?;
                let (f, key) = Field::resolve(&name).map_err(value_error)?;
                fields.push((f, key, value));
            }
        }
        self.with_fields(&fields).map_err(value_error)
    }

    fn __repr__(&self) -> String {
        format!(
            "Condition({:?} of {:?}: V = {} m/s, rho = {} kg/m^3, m = {} kg)",
            self.condition.name,
            self.aircraft_name,
            self.condition.airspeed_m_s(),
            self.condition.density_kg_m3(),
            self.condition.mass_kg()
        )
    }

    /// An HTML table of the condition's values and derivatives, for notebooks.
    fn _repr_html_(slf: &Bound<'_, Self>) -> PyResult<String> {
        slf.py().import("phugoid")?.getattr("_condition_html")?.call1((slf,))?.extract()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<PyCondition>().is_ok_and(|o| o.get().condition == self.condition)
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let f = py.import("phugoid._phugoid")?.getattr("_condition_from_recipe")?;
        let args = (&*self.source.text, &*self.source.origin, &self.base, self.overrides.clone())
            .into_pyobject(py)?;
        Ok((f, args))
    }
}

/// Unpickle an aircraft: parse its TOML text again.
#[pyfunction]
#[pyo3(name = "_aircraft_from_recipe")]
pub fn aircraft_from_recipe(py: Python<'_>, text: &str, origin: &str) -> PyResult<PyAircraft> {
    PyAircraft::from_source(py, Source { text: Arc::from(text), origin: Arc::from(origin) })
}

/// Unpickle a condition: parse the TOML text, take the condition `name` and set the replaced
/// values again, in order.
#[pyfunction]
#[pyo3(name = "_condition_from_recipe")]
pub fn condition_from_recipe(
    py: Python<'_>,
    text: &str,
    origin: &str,
    name: &str,
    overrides: Vec<(String, f64)>,
) -> PyResult<PyCondition> {
    let aircraft = aircraft_from_recipe(py, text, origin)?;
    let base = aircraft.condition(Some(name))?;
    let mut fields = Vec::with_capacity(overrides.len());
    for (k, v) in &overrides {
        let (f, key) = Field::resolve(k).map_err(value_error)?;
        fields.push((f, key, *v));
    }
    // One builder call per replace() in the original would be the same numbers: the builder
    // derives from the primary data only, and a later value of a field wins.
    base.with_fields(&fields).map_err(|e| PyValueError::new_err(e.to_string()))
}
