//! The Python module `phugoid` (its native part, `phugoid._phugoid`): the library's aircraft
//! data, eigenmotions, state-space models, time responses, atmosphere, air data and attitude
//! conversions, with numpy arrays in and out. The Python package (`python/phugoid/`) wraps
//! these functions in classes with numpy-style docstrings, `_repr_html_` and `to_pandas`.
//!
//! The binding is thin on purpose: every number comes from the `phugoid` crate; this crate
//! converts arguments and results, releases the GIL around work on arrays and batches, and
//! maps the library's errors to Python exceptions (`phugoid.AircraftFileError` for a bad
//! aircraft file, `ValueError` for bad values, `KeyError` for unknown names).

#![warn(missing_docs)]

mod aircraft;
mod attitude;
mod daveml;
mod dynamics;
mod environment;
mod errors;
mod flight_test;
mod handling;
mod lateral_steady;
mod linear;
mod linearization;
mod modes;
mod notation;
mod plots;
mod response;
mod statics;
mod transfer;
mod trim;

use pyo3::prelude::*;

/// The native module `phugoid._phugoid`.
#[pymodule]
fn _phugoid(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("AircraftFileError", py.get_type::<errors::AircraftFileError>())?;
    m.add_class::<aircraft::PyAircraft>()?;
    m.add_class::<aircraft::PyCondition>()?;
    m.add_function(wrap_pyfunction!(aircraft::condition_from_recipe, m)?)?;
    m.add_function(wrap_pyfunction!(aircraft::aircraft_from_recipe, m)?)?;
    m.add_function(wrap_pyfunction!(modes::analyse_json, m)?)?;
    m.add_function(wrap_pyfunction!(modes::modes_batch_conditions, m)?)?;
    m.add_function(wrap_pyfunction!(modes::modes_batch_fields, m)?)?;
    m.add_function(wrap_pyfunction!(linear::state_space, m)?)?;
    m.add_function(wrap_pyfunction!(linearization::linearize, m)?)?;
    m.add_function(wrap_pyfunction!(linearization::linearize_trimmed, m)?)?;
    m.add_function(wrap_pyfunction!(response::time_response, m)?)?;
    m.add_class::<response::PyResponse>()?;
    m.add_function(wrap_pyfunction!(plots::roots_svg, m)?)?;
    m.add_function(wrap_pyfunction!(environment::us1976_arrays, m)?)?;
    m.add_function(wrap_pyfunction!(environment::airdata, m)?)?;
    m.add_function(wrap_pyfunction!(environment::ecef_to_geodetic, m)?)?;
    m.add_function(wrap_pyfunction!(environment::geodetic_to_ecef, m)?)?;
    m.add_function(wrap_pyfunction!(environment::euler_to_quaternion, m)?)?;
    m.add_function(wrap_pyfunction!(environment::quaternion_to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(environment::euler_to_dcm, m)?)?;
    m.add_function(wrap_pyfunction!(environment::dcm_to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(handling::handling_qualities_json, m)?)?;
    m.add_function(wrap_pyfunction!(lateral_steady::steady_turn_json, m)?)?;
    m.add_function(wrap_pyfunction!(lateral_steady::steady_sideslip_json, m)?)?;
    m.add_function(wrap_pyfunction!(lateral_steady::engine_out_json, m)?)?;
    m.add_function(wrap_pyfunction!(lateral_steady::steady_roll_json, m)?)?;
    m.add_function(wrap_pyfunction!(trim::trim_aircraft, m)?)?;
    m.add_function(wrap_pyfunction!(transfer::transfer_function, m)?)?;
    m.add_function(wrap_pyfunction!(transfer::bode, m)?)?;
    m.add_function(wrap_pyfunction!(transfer::root_locus, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("ScenarioFileError", py.get_type::<errors::ScenarioFileError>())?;
    m.add_class::<daveml::PyDaveMlModel>()?;
    m.add_class::<dynamics::PySimulation>()?;
    m.add_function(wrap_pyfunction!(dynamics::simulate_scenario, m)?)?;
    m.add_class::<statics::PyStatics>()?;
    m.add_function(wrap_pyfunction!(statics::statics_of, m)?)?;
    m.add_function(wrap_pyfunction!(flight_test::reduce_json, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::sequence_to_dcm, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::dcm_to_sequence, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::sequence_to_quaternion, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::quaternion_to_sequence, m)?)?;
    Ok(())
}
