//! DAVE-ML (AIAA S-119) vehicle models: read a file, build it once, evaluate it fast, run its
//! own check cases.
//!
//! DAVE-ML is the AIAA standard for exchanging flight-dynamics models (ANSI/AIAA S-119-2011,
//! *Flight Dynamic Model Exchange Standard*). The NESC 6-DOF check-cases (NASA/TM-2015-218675,
//! Murri, Jackson & Shelton, 2015) give their vehicles in it: the sphere, the brick, the F-16
//! (`F16_aero.dml`, `F16_prop.dml`, `F16_inertia.dml`, …) and the two-stage rocket, under
//! `validation/nesc/All_models/`.
//!
//! ```
//! use phugoid::daveml::{Model, run_checks};
//! let path = concat!(env!("CARGO_MANIFEST_DIR"),
//!     "/../../validation/nesc/All_models/F16_package/F16_S119_source/F16_prop.dml");
//! let model = Model::parse(&std::fs::read_to_string(path).unwrap(), "F16_prop.dml").unwrap();
//! // Bind once, by varID, in SI …
//! let mach = model.si_port("RMACH").unwrap();
//! let altitude = model.si_port("ALT").unwrap();
//! let throttle = model.si_port("PWR").unwrap();
//! let thrust = model.si_port("FEX").unwrap();
//! // … then set, evaluate, read: no allocation per call.
//! let mut s = model.signals();
//! s.set_si(mach, 0.0);
//! s.set_si(altitude, 0.0);
//! s.set_si(throttle, 0.5); // 50 % (MIL power)
//! model.evaluate(&mut s);
//! assert!((s.get(thrust.index) - 12680.0).abs() < 1e-9); // lbf, the table's corner
//! assert!((s.get_si(thrust) - 12680.0 * 4.448_221_615_260_5).abs() < 1e-6); // N
//! // The file's own check cases all pass.
//! assert!(run_checks(&model).unwrap().iter().all(|shot| shot.passed()));
//! ```
//!
//! # Supported subset of S-119
//!
//! - `variableDef` with `varID`, `name`, `units`, `symbol`, `initialValue`, `minValue`/`maxValue` (a
//!   limiter after the calculation, input or initial value), `calculation`, and the flags
//!   `isInput` (also `isControl`, `isDisturbance`), `isOutput`, `isStdAIAA`.
//! - `breakpointDef` (`bpVals`, strictly increasing).
//! - `griddedTableDef` (top level, or in place in a `functionDefn`) with `breakpointRefs` and
//!   `dataTable`, the last breakpoint set varying fastest.
//! - `function` with `independentVarRef` (`min`, `max`, `extrapolate`, `interpolate` =
//!   `linear`, `discrete`, `floor`, `ceiling`), `dependentVarRef`, and a `functionDefn` holding a
//!   `griddedTableRef` or a `griddedTableDef`; the simple form `independentVarPts` /
//!   `dependentVarPts` too. The interpolation and extrapolation rules are in [`table`].
//! - MathML 2 content markup in `calculation`s: the operators and constants listed in
//!   [`mathml`] (all those of the NESC files: `plus`, `minus`, `times`, `divide`, `power`,
//!   `abs`, `cos`, `lt`, `gt`, `piecewise`, `csymbol` atan2, and more).
//! - `checkData` `staticShot`s: `checkInputs`, `checkOutputs` with `tol`, `internalValues`;
//!   signals by `signalName` (a variable's `name`) or `varID`, with `signalUnits`
//!   ([`run_checks`]).
//!
//! Not supported, each refused with a located error: `ungriddedTableDef`, spline
//! interpolation, MathML outside the list. Ignored: `fileHeader` details other than its name,
//! `provenance`, `uncertainty`, `isState`/`isStateDeriv`, `description` beyond the text.
//!
//! # Units
//!
//! The model computes in the file's own units, as the standard requires: every value in
//! [`Signals`] is in its variable's declared units, and check cases compare in the signals'
//! units (converted when a signal's `signalUnits` differ from the variable's). The simulator
//! is SI inside, so the conversion happens at the boundary: [`Model::si_port`] binds a variable
//! with its [`SiConversion`] (ft→m, slug→kg, lbf→N, deg→rad, ft·lbf→N·m, slug·ft²→kg·m²,
//! pct→fraction …, the rules and table in [`units`]), and [`Signals::set_si`] /
//! [`Signals::get_si`] convert each value. The conversion's [`Dimension`] lets a caller check
//! it has bound, say, a force.
//!
//! # Evaluation
//!
//! [`Model::parse`] reads the XML, resolves every reference, compiles each calculation into an
//! expression arena (constant subexpressions folded) and from there onto one flat instruction
//! list over registers (the `tape` module: no recursion when evaluated, the same bits as the
//! tree), each table into strides, and orders the computed variables so that each follows
//! everything it reads (a cycle is an error). [`Model::evaluate`] then runs that order over a
//! flat `f64` vector: no allocation, no lookup by name. A variable is an input when marked so,
//! or when nothing computes it and it has no `initialValue`; an input without an
//! `initialValue` starts as NaN, so that forgetting to set it shows in the outputs.
//!
//! # Errors
//!
//! Every problem with a file is a [`DaveMlError`]: the file, line, column and element, the
//! `varID` concerned, and a [`DaveMlErrorKind`] with typed fields. Reading never panics, on
//! any input (property-tested by mutating the NESC files). One NESC file does not read:
//! `orbital_sphere_inertia.dml` gives `initialValue="(2/5)π"`, which is not a number.
//!
//! # Sources
//!
//! AIAA, *Flight Dynamics Model Exchange Standard*, ANSI/AIAA S-119-2011 (DAVE-ML 2.0), and its
//! reference manual at daveml.org; the models and their check data: NASA/TM-2015-218675
//! (NESC-RP-12-00770), Vol. I and its data package (`validation/nesc/All_models/PROVENANCE.md`).

pub mod check;
pub mod document;
pub mod error;
pub mod mathml;
pub mod model;
pub mod parse;
pub mod table;
mod tape;
pub mod units;

pub use check::{ShotResult, SignalCheck, run_check, run_checks};
pub use document::{Extrapolate, Interpolate};
pub use error::{DaveMlError, DaveMlErrorKind, Location};
pub use model::{Model, Role, SiPort, Signals, VarIndex, Variable};
pub use table::{Axis, GriddedTable};
pub use units::{Dimension, SiConversion, Units};
