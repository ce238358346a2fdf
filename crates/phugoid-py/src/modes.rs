//! The eigenmotions: [`phugoid::modes::analyse`] of one condition (as the JSON of its
//! `Serialize`, which the Python side turns into `Mode` objects with numpy eigenvalues), and
//! [`phugoid::modes::condition_summary`] (the numbers of [`phugoid::modes::condition_modes`]
//! without the eigenvectors) over a batch of conditions on all cores with the GIL released,
//! written straight into the numpy arrays' buffers.

use crate::aircraft::{Field, PyCondition, Sweep};
use crate::errors::value_error;
use nalgebra::Complex;
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1};
use phugoid::aircraft::Condition;
use phugoid::modes::{self, C64, Characteristics, ConditionSummary, ModeName, MotionSummary};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

/// `modes::analyse(condition)` as JSON (the library's serialization, the schema of
/// docs/conventions.md "Library results as JSON").
#[pyfunction]
#[pyo3(name = "_analyse_json")]
pub fn analyse_json(py: Python<'_>, condition: PyRef<'_, PyCondition>) -> PyResult<String> {
    let c = condition.condition.clone();
    py.detach(move || {
        let analysis = modes::analyse(&c).map_err(value_error)?;
        serde_json::to_string(&analysis).map_err(value_error)
    })
}

/// The modes a batch reports, in the order of the notes.
const MODES: [ModeName; 5] = [
    ModeName::ShortPeriod,
    ModeName::Phugoid,
    ModeName::AperiodicRoll,
    ModeName::DutchRoll,
    ModeName::Spiral,
];

/// A characteristic a batch reports per mode: (array name, value).
type Quantity = (&'static str, fn(&Characteristics) -> Option<f64>);

/// The characteristics a batch reports per mode.
const QUANTITIES: [Quantity; 6] = [
    ("period_s", |c| c.period_s),
    ("damping_ratio", |c| c.damping_ratio),
    ("natural_frequency_rad_s", |c| c.natural_frequency_rad_s),
    ("half_amplitude_time_s", |c| c.half_amplitude_time_s),
    ("doubling_time_s", |c| c.doubling_time_s),
    ("time_constant_s", |c| c.time_constant_s),
];

const NAN_C: C64 = Complex { re: f64::NAN, im: f64::NAN };

/// Rows per task: small enough that two cores share a batch evenly, large enough that the
/// split costs nothing (a few hundred tasks for 10⁵ rows).
const BLOCK: usize = 256;

/// The output columns of a batch, allocated once and written in place by the tasks (each row
/// goes straight from the library's result into the arrays, which then become numpy arrays
/// without a copy: no per-row intermediate record and no gathering pass).
struct Columns {
    valid: Vec<bool>,
    symmetric: Vec<C64>,
    asymmetric: Vec<C64>,
    /// Per mode of [`MODES`]: its roots, two per row (the second NaN for a single real root).
    roots: Vec<Vec<C64>>,
    /// Per mode of [`MODES`], per quantity of [`QUANTITIES`]: one value per row.
    values: Vec<Vec<f64>>,
}

/// The rows `start..start + valid.len()` of [`Columns`], for one task.
struct Block<'a> {
    start: usize,
    valid: &'a mut [bool],
    symmetric: &'a mut [C64],
    asymmetric: &'a mut [C64],
    roots: Vec<&'a mut [C64]>,
    values: Vec<&'a mut [f64]>,
}

/// `len` copies of `x`, written on all cores (the first touch of a fresh page is a page fault:
/// filling 50 MB of columns on one thread would be a serial step of the batch).
fn filled<T: Clone + Send>(x: T, len: usize) -> Vec<T> {
    let mut v = Vec::with_capacity(len);
    v.par_extend(rayon::iter::repeat_n(x, len));
    v
}

impl Columns {
    fn new(n: usize) -> Columns {
        Columns {
            valid: vec![false; n],
            symmetric: filled(NAN_C, 4 * n),
            asymmetric: filled(NAN_C, 4 * n),
            roots: MODES.iter().map(|_| filled(NAN_C, 2 * n)).collect(),
            values: (0..MODES.len() * QUANTITIES.len()).map(|_| filled(f64::NAN, n)).collect(),
        }
    }

    /// The columns cut into blocks of [`BLOCK`] rows.
    fn blocks(&mut self) -> Vec<Block<'_>> {
        let valid = self.valid.chunks_mut(BLOCK);
        let mut symmetric = self.symmetric.chunks_mut(4 * BLOCK);
        let mut asymmetric = self.asymmetric.chunks_mut(4 * BLOCK);
        let mut roots: Vec<_> = self.roots.iter_mut().map(|c| c.chunks_mut(2 * BLOCK)).collect();
        let mut values: Vec<_> = self.values.iter_mut().map(|c| c.chunks_mut(BLOCK)).collect();
        let mut out = Vec::new();
        let mut start = 0;
        for v in valid {
            let len = v.len();
            out.push(Block {
                start,
                valid: v,
                symmetric: symmetric.next().expect("as many blocks as rows"),
                asymmetric: asymmetric.next().expect("as many blocks as rows"),
                roots: roots.iter_mut().map(|c| c.next().expect("as many blocks")).collect(),
                values: values.iter_mut().map(|c| c.next().expect("as many blocks")).collect(),
            });
            start += len;
        }
        out
    }
}

impl Block<'_> {
    /// Row `start + i` from the modes of its condition; an error leaves the row NaN with
    /// `valid = False`, as the columns were filled.
    fn write(&mut self, i: usize, modes: Option<ConditionSummary>) {
        let Some(m) = modes else { return };
        self.valid[i] = true;
        let mut fill = |motion: &MotionSummary, eigenvalues: &mut [C64]| {
            // Element by element: a fixed-size copy the compiler keeps in registers (a slice
            // copy of a length it cannot see is a call to memcpy per row).
            for (x, z) in eigenvalues.iter_mut().zip(motion.eigenvalues) {
                *x = z;
            }
            for g in motion.groups() {
                let Some(k) = MODES.iter().position(|n| *n == g.name) else { continue };
                let roots = motion.eigenvalues_of(g);
                let slot = &mut self.roots[k][2 * i..2 * i + 2];
                slot[1] = NAN_C;
                for (x, z) in slot.iter_mut().zip(roots) {
                    *x = z;
                }
                let c = motion.characteristics(g);
                let columns = &mut self.values[k * QUANTITIES.len()..(k + 1) * QUANTITIES.len()];
                for (column, (_, get)) in columns.iter_mut().zip(&QUANTITIES) {
                    column[i] = get(&c).unwrap_or(f64::NAN);
                }
            }
        };
        if let Some(s) = &m.symmetric {
            fill(s, &mut self.symmetric[4 * i..4 * i + 4]);
        }
        if let Some(a) = &m.asymmetric {
            fill(a, &mut self.asymmetric[4 * i..4 * i + 4]);
        }
    }
}

/// The modes of rows `0..n`, row k `modes(k)` (`None` for a condition that does not build or
/// whose modes fail), on all cores with the GIL released, as a dict of numpy arrays (see
/// `phugoid.modes_batch`).
fn batch<'py, F>(py: Python<'py>, n: usize, modes: F) -> PyResult<Bound<'py, PyDict>>
where
    F: Fn(usize) -> Option<ConditionSummary> + Sync,
{
    let columns = py.detach(|| {
        let mut columns = Columns::new(n);
        columns.blocks().into_par_iter().for_each(|mut b| {
            for i in 0..b.valid.len() {
                b.write(i, modes(b.start + i));
            }
        });
        columns
    });
    let Columns { valid, symmetric, asymmetric, roots, values } = columns;
    let d = PyDict::new(py);
    d.set_item("valid", PyArray1::from_vec(py, valid))?;
    d.set_item("symmetric_eigenvalues", PyArray1::from_vec(py, symmetric).reshape([n, 4])?)?;
    d.set_item("asymmetric_eigenvalues", PyArray1::from_vec(py, asymmetric).reshape([n, 4])?)?;
    let mut values = values.into_iter();
    for (mode, mode_roots) in MODES.iter().zip(roots) {
        d.set_item(
            format!("{}_eigenvalues", mode.as_str()),
            PyArray1::from_vec(py, mode_roots).reshape([n, 2])?,
        )?;
        for (name, _) in &QUANTITIES {
            let column = values.next().expect("one column per mode and quantity");
            d.set_item(format!("{}_{name}", mode.as_str()), PyArray1::from_vec(py, column))?;
        }
    }
    Ok(d)
}

/// The modes of each of `conditions` (a sequence of `Condition`), on all cores.
#[pyfunction]
#[pyo3(name = "_modes_batch_conditions")]
pub fn modes_batch_conditions<'py>(
    py: Python<'py>,
    conditions: Vec<PyRef<'py, PyCondition>>,
) -> PyResult<Bound<'py, PyDict>> {
    let cs: Vec<Condition> = conditions.iter().map(|c| c.condition.clone()).collect();
    batch(py, cs.len(), |k| modes::condition_summary(&cs[k]).ok())
}

/// The modes of `base` with, for each row k, the fields `names` set to `columns[j][k]`, on
/// all cores. A row whose condition does not build or whose modes fail is NaN with
/// `valid = False`.
#[pyfunction]
#[pyo3(name = "_modes_batch_fields")]
pub fn modes_batch_fields<'py>(
    py: Python<'py>,
    base: PyRef<'py, PyCondition>,
    names: Vec<String>,
    columns: Vec<PyReadonlyArray1<'py, f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    if names.len() != columns.len() {
        return Err(PyValueError::new_err("one column per field name"));
    }
    let fields: Vec<Field> = names
        .iter()
        .map(|n| Field::resolve(n).map(|(f, _)| f).map_err(value_error))
        .collect::<PyResult<_>>()?;
    let slices: Vec<&[f64]> = columns.iter().map(|c| c.as_slice()).collect::<Result<_, _>>()?;
    let n = slices.first().map_or(0, |s| s.len());
    if slices.iter().any(|s| s.len() != n) {
        return Err(PyValueError::new_err("every field column must have the same length"));
    }
    let sweep = Sweep::new(&base.condition, &fields);
    batch(py, n, |k| {
        let condition = sweep.condition(slices.iter().map(|s| s[k])).ok()?;
        modes::condition_summary(&condition).ok()
    })
}
