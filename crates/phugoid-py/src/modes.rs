//! The eigenmotions: [`phugoid::modes::analyse`] of one condition (as the JSON of its
//! `Serialize`, which the Python side turns into `Mode` objects with numpy eigenvalues), and
//! [`phugoid::modes::condition_summary`] (the numbers of [`phugoid::modes::condition_modes`]
//! without the eigenvectors) over a batch of conditions on all cores with the GIL released,
//! written straight into the numpy arrays' buffers.

use crate::aircraft::{Field, PyCondition, Sweep};
use crate::errors::value_error;
use nalgebra::Complex;
use numpy::ndarray::{Array1, ArrayView1, s};
use numpy::{PyArray1, PyReadonlyArray1};
use phugoid::aircraft::Condition;
use phugoid::modes::{self, C64, Characteristics, ConditionSummary, ModeName};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PySlice};
use rayon::prelude::*;
use std::sync::Mutex;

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

/// Rows per task: small enough that two cores share a batch evenly and that a task's
/// [`Scratch`] (BLOCK · ROW_SLOTS · 8 bytes = 135 kB) stays in the core's L2 cache, large
/// enough that the split costs nothing (a few hundred tasks for 10⁵ rows). 64 rows (34 kB,
/// within L1) measured no faster (bench/runs/2026-12-24-shared-2core, seventh round).
const BLOCK: usize = 256;

/// The f64 slots of both motions' eigenvalues at the start of a row: 2 × 4 (re, im) pairs.
const EIGENVALUE_SLOTS: usize = 2 * 4 * 2;

/// The f64 slots of one mode in a row (mode k's from EIGENVALUE_SLOTS + k · MODE_SLOTS): its two
/// roots as (re, im) pairs, then its characteristics.
const MODE_SLOTS: usize = 2 * 2 + QUANTITIES.len();

/// f64 slots per row of the output: both motions' eigenvalues, then each mode's slots (the
/// order of [`layout`]'s columns, whose [`column_slots`] sum to it).
const ROW_SLOTS: usize = EIGENVALUE_SLOTS + MODES.len() * MODE_SLOTS;

/// The output of a batch: one f64 buffer that every column is a run of (complex columns as
/// interleaved (re, im) pairs, as numpy's complex128 lays them out), and the `valid` flags.
/// Each task writes every slot of its rows into its [`Scratch`] block, straight from the
/// library's result, then copies that block out column by column; the columns become numpy
/// views of the one buffer without a further copy.
///
/// One buffer, written once, rather than forty columns filled with NaN and then written: 9 %
/// less CPU per row on one thread, 3 % less wall time on two cores
/// (bench/runs/2026-12-24-shared-2core, third round). Asking the kernel for transparent huge
/// pages for it (2 MB faults instead of 4 kB ones) was tried and was slower: the kernel then
/// clears 2 MB at a time ahead of the writes, out of cache.
struct Columns {
    valid: Vec<bool>,
    /// At least `ROW_SLOTS · n` slots (more when it is the reused spare of a larger batch).
    data: Vec<f64>,
}

/// The largest output buffer kept for reuse, bytes (2.4 · 10⁵ rows).
const SPARE_LIMIT: usize = 128 << 20;

/// The buffer of the last batch whose arrays were all released, kept (up to [`SPARE_LIMIT`])
/// for the next batch, which then writes into pages already mapped instead of 53 MB of fresh
/// ones per 10⁵ rows: the kernel's first touch of fresh pages (a fault and a clearing per
/// 4 kB) and the unmapping were about a sixth of a batch's wall time on two cores
/// (bench/runs/2026-12-24-shared-2core, fourth round). One buffer at most, so an idle process
/// keeps at most that much; the contents are never read, only overwritten.
static SPARE: Mutex<Option<Vec<f64>>> = Mutex::new(None);

/// The memory of one batch's output arrays: the numpy base object of their views. When the
/// last of them is released the buffer becomes the [`SPARE`] (if it is not larger than
/// [`SPARE_LIMIT`] and not smaller than the spare already kept).
#[pyclass(frozen, module = "phugoid._phugoid")]
struct BatchBuffer {
    data: Array1<f64>,
}

impl Drop for BatchBuffer {
    fn drop(&mut self) {
        let data = std::mem::take(&mut self.data).into_raw_vec_and_offset().0;
        if std::mem::size_of_val(data.as_slice()) > SPARE_LIMIT {
            return;
        }
        let Ok(mut spare) = SPARE.lock() else { return };
        if spare.as_ref().is_none_or(|s| s.len() <= data.len()) {
            let previous = spare.replace(data);
            drop(spare);
            drop(previous);
        }
    }
}

/// The columns of a batch in the buffer, in order: (name, f64 slots per row, complex). Complex
/// columns hold `slots / 2` complex numbers per row.
fn layout() -> Vec<(String, usize, bool)> {
    let mut names = vec!["symmetric_eigenvalues".to_string(), "asymmetric_eigenvalues".to_string()];
    for mode in MODES {
        names.push(format!("{}_eigenvalues", mode.as_str()));
        for (name, _) in &QUANTITIES {
            names.push(format!("{}_{name}", mode.as_str()));
        }
    }
    names.into_iter().zip(column_slots()).map(|(name, slots)| (name, slots, slots > 1)).collect()
}

/// The f64 slots per row of each column of [`layout`], in its order: both motions' four
/// eigenvalues, then per mode its two roots and its characteristics.
fn column_slots() -> impl Iterator<Item = usize> {
    let mode = std::iter::once(4).chain([1; QUANTITIES.len()]);
    [8, 8].into_iter().chain(std::iter::repeat_n(mode, MODES.len()).flatten())
}

/// `data`, the columns of [`layout`] for `valid.len()` rows (each a run of slots · rows), and
/// `valid` cut into blocks of [`BLOCK`] rows.
fn cut<'a>(data: &'a mut [f64], valid: &'a mut [bool]) -> Vec<Block<'a>> {
    let block = BLOCK;
    let n = valid.len();
    debug_assert_eq!(column_slots().sum::<usize>(), ROW_SLOTS);
    debug_assert_eq!(data.len(), ROW_SLOTS * n);
    let mut columns = Vec::with_capacity(2 + MODES.len() * (1 + QUANTITIES.len()));
    let mut rest = data;
    for slots in column_slots() {
        let (column, tail) = rest.split_at_mut(slots * n);
        columns.push(column.chunks_mut(slots * block));
        rest = tail;
    }
    let mut next = |k: usize| columns[k].next().expect("as many blocks as rows");
    let mut out = Vec::with_capacity(n.div_ceil(block));
    let mut start = 0;
    for valid in valid.chunks_mut(block) {
        let len = valid.len();
        let symmetric = next(0);
        let asymmetric = next(1);
        // Column 2 + k (1 + Q) is mode k's roots, the Q after it its characteristics.
        let q = QUANTITIES.len();
        let roots = std::array::from_fn(|k| next(2 + k * (1 + q)));
        let values = std::array::from_fn(|j| next(2 + (j / q) * (1 + q) + 1 + j % q));
        out.push(Block { start, valid, symmetric, asymmetric, roots, values });
        start += len;
    }
    out
}

/// The rows `start..start + valid.len()` of [`Columns`], for one task.
struct Block<'a> {
    start: usize,
    valid: &'a mut [bool],
    /// (re, im) pairs, 4 per row.
    symmetric: &'a mut [f64],
    asymmetric: &'a mut [f64],
    /// Per mode of [`MODES`]: its roots as (re, im) pairs, 2 per row (the second NaN for a
    /// single real root).
    roots: [&'a mut [f64]; MODES.len()],
    /// Per mode of [`MODES`], per quantity of [`QUANTITIES`]: one value per row.
    values: [&'a mut [f64]; MODES.len() * QUANTITIES.len()],
}

impl Columns {
    /// The columns of `n` rows, in the spare buffer if it is large enough (see [`SPARE`]),
    /// else in a fresh zeroed one (calloc: pages from the kernel, not written here). Either
    /// way every slot of the first `ROW_SLOTS · n` is then written once by its row's task.
    fn new(n: usize) -> Columns {
        let len = ROW_SLOTS * n;
        let spare = SPARE.lock().ok().and_then(|mut s| s.take());
        let data = match spare {
            Some(d) if d.len() >= len => d,
            _ => vec![0.0; len],
        };
        Columns { valid: vec![false; n], data }
    }

    /// The columns cut into blocks of [`BLOCK`] rows.
    fn blocks(&mut self) -> Vec<Block<'_>> {
        let n = self.valid.len();
        cut(&mut self.data[..ROW_SLOTS * n], &mut self.valid)
    }
}

/// One row of the output as a task writes it, its slots in the order of [`layout`]'s columns
/// (each column's slots for this row at [`column_slots`]' running sum).
type Row = [f64; ROW_SLOTS];

/// One task's rows before they go to [`Columns`]: [`BLOCK`] rows, each one [`Row`], small
/// enough to stay in the core's cache. A row's 37 columns lie far apart in the output buffer,
/// so writing rows there directly is 37 interleaved streams of stores (8 to 64 bytes per row
/// each) into lines not in cache; written here and then copied out one column at a time, each
/// column of the output is written in one sequential run (10 % less CPU per row on one
/// thread, 10-15 % less wall time on two cores; bench/runs/2026-12-24-shared-2core, seventh
/// round). Row by row, a row's slots are fixed offsets into one array: writing them needs no
/// per-column slice and index (eighth round there).
struct Scratch {
    valid: Vec<bool>,
    rows: Vec<Row>,
}

impl Scratch {
    fn new() -> Scratch {
        Scratch { valid: vec![false; BLOCK], rows: vec![[0.0; ROW_SLOTS]; BLOCK] }
    }

    /// Row `i` from the modes of its condition: every slot of the row, NaN where a motion, a
    /// mode or the whole row (an error: `valid = False`) has no value.
    fn write(&mut self, i: usize, modes: Option<&ConditionSummary>) {
        self.valid[i] = modes.is_some();
        write_row(&mut self.rows[i], modes);
    }
}

/// Write the complex numbers `z` as (re, im) pairs into `slots`.
#[inline(always)]
fn put<const N: usize>(slots: &mut [f64], z: [C64; N]) {
    for (pair, z) in slots.chunks_exact_mut(2).zip(z) {
        pair[0] = z.re;
        pair[1] = z.im;
    }
}

/// The index of `name` in [`MODES`], if a batch reports it.
#[inline(always)]
fn mode_index(name: ModeName) -> Option<usize> {
    MODES.iter().position(|n| *n == name)
}

/// Every slot of `row` from `modes` (see [`Scratch::write`]).
fn write_row(row: &mut Row, modes: Option<&ConditionSummary>) {
    let mut written = [false; MODES.len()];
    let (symmetric, asymmetric) = match modes {
        Some(m) => (m.symmetric.as_ref(), m.asymmetric.as_ref()),
        None => (None, None),
    };
    let (eigenvalues, modes) = row.split_at_mut(EIGENVALUE_SLOTS);
    let mode_slots = |k: usize| k * MODE_SLOTS..(k + 1) * MODE_SLOTS;
    for (motion, slots) in [symmetric, asymmetric].into_iter().zip(eigenvalues.chunks_exact_mut(8))
    {
        let Some(motion) = motion else {
            put(slots, [NAN_C; 4]);
            continue;
        };
        put(slots, motion.eigenvalues);
        for g in motion.groups() {
            let Some(k) = mode_index(g.name) else { continue };
            written[k] = true;
            let (roots, values) = modes[mode_slots(k)].split_at_mut(4);
            let z = motion.eigenvalues_of(g);
            put(roots, [z[0], z.get(1).copied().unwrap_or(NAN_C)]);
            let c = motion.characteristics(g);
            for (slot, (_, get)) in values.iter_mut().zip(&QUANTITIES) {
                *slot = get(&c).unwrap_or(f64::NAN);
            }
        }
    }
    for (k, _) in written.iter().enumerate().filter(|(_, w)| !**w) {
        modes[mode_slots(k)].fill(f64::NAN);
    }
}

/// `column[r·W..(r + 1)·W]` = `rows[r][offset..offset + W]` for every row: one column of a
/// block gathered from its rows (W a constant, so that each row's copy is W moves, not a
/// `memcpy` call).
#[inline(always)]
fn gather<const W: usize>(column: &mut [f64], rows: &[Row], offset: usize) {
    for (to, row) in column.chunks_exact_mut(W).zip(rows) {
        to.copy_from_slice(&row[offset..offset + W]);
    }
}

impl Block<'_> {
    /// Rows `0..self.valid.len()` of `scratch` copied into this block, one column at a time:
    /// each column's slots are at the same offset of every [`Row`] ([`write_row`]'s layout).
    fn copy_from(&mut self, scratch: &Scratch) {
        let n = self.valid.len();
        self.valid.copy_from_slice(&scratch.valid[..n]);
        let rows = &scratch.rows[..n];
        gather::<8>(self.symmetric, rows, 0);
        gather::<8>(self.asymmetric, rows, EIGENVALUE_SLOTS / 2);
        let q = QUANTITIES.len();
        for (k, roots) in self.roots.iter_mut().enumerate() {
            let at = EIGENVALUE_SLOTS + k * MODE_SLOTS;
            gather::<4>(roots, rows, at);
            for (j, values) in self.values[k * q..(k + 1) * q].iter_mut().enumerate() {
                gather::<1>(values, rows, at + 4 + j);
            }
        }
    }
}

/// The modes of rows `0..n`, on all cores with the GIL released, as a dict of numpy arrays (see
/// `phugoid.modes_batch`): views of one buffer. `modes(k, summary)` computes row k into the
/// task's one `summary` ([`ConditionSummary::compute`]) and tells whether it succeeded (`false`
/// for a condition that does not build or whose modes fail): the result is written where it is
/// read, never moved (a `ConditionSummary` is 464 bytes, and each move of it a `memcpy` call).
fn batch<'py, F>(py: Python<'py>, n: usize, modes: F) -> PyResult<Bound<'py, PyDict>>
where
    F: Fn(usize, &mut ConditionSummary) -> bool + Sync,
{
    let Columns { valid, data } = py.detach(|| {
        let mut columns = Columns::new(n);
        columns.blocks().into_par_iter().for_each_init(
            || (Scratch::new(), ConditionSummary { symmetric: None, asymmetric: None }),
            |(scratch, summary), mut b| {
                for i in 0..b.valid.len() {
                    let ok = modes(b.start + i, summary);
                    scratch.write(i, ok.then_some(&*summary));
                }
                b.copy_from(scratch);
            },
        );
        columns
    });
    let d = PyDict::new(py);
    d.set_item("valid", PyArray1::from_vec(py, valid))?;
    let len = ROW_SLOTS * n;
    let owner = Bound::new(py, BatchBuffer { data: Array1::from_vec(data) })?;
    // SAFETY: the array views `owner`'s data, and `owner` is its base object, which numpy
    // keeps alive as long as the array or any view of it; a `BatchBuffer` never touches its
    // data (frozen: no method changes it) until it is dropped, so it is neither moved nor
    // reallocated while viewed.
    let buffer = unsafe {
        PyArray1::borrow_from_array(&owner.get().data.slice(s![..len]), owner.clone().into_any())
    }
    .into_any();
    let mut offset = 0;
    for (name, slots, complex) in layout() {
        let column =
            buffer.get_item(PySlice::new(py, offset as isize, (offset + slots * n) as isize, 1))?;
        offset += slots * n;
        let column = if complex {
            let c = column.call_method1("view", ("complex128",))?;
            c.call_method1("reshape", ((n, slots / 2),))?
        } else {
            column
        };
        d.set_item(name, column)?;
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
    batch(py, cs.len(), |k, summary| summary.compute(&cs[k]).is_ok())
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
    // Views, strided or not: a field of a structured array is read in place.
    let views: Vec<ArrayView1<f64>> = columns.iter().map(|c| c.as_array()).collect();
    let n = views.first().map_or(0, |s| s.len());
    if views.iter().any(|s| s.len() != n) {
        return Err(PyValueError::new_err("every field column must have the same length"));
    }
    let sweep = Sweep::new(&base.condition, &fields);
    batch(py, n, |k, summary| match &sweep.condition(views.iter().map(|s| s[k])) {
        Ok(condition) => summary.compute(condition).is_ok(),
        Err(_) => false,
    })
}
