//! # Static longitudinal stability and control (notes ch. 5, 6, 7, 8)
//!
//! The steady symmetric flight of an aircraft with a wing and a horizontal tail, as the notes'
//! Part II teaches it:
//!
//! | module | notes | what |
//! |---|---|---|
//! | [`data`] | ch. 5 | the input: wing, tail, wing-fuselage ac and Cmac, elevator hinge data |
//! | [`equilibrium`] | ch. 5 | force and moment equilibrium, downwash, tail load, hinge moment |
//! | [`stick_fixed`] | ch. 8 | Cmα, Cm(CN), xn,fix, static margin, trim curve δe(Ve), tailless, Cmδ from a cg shift |
//! | [`stick_free`] | ch. 8 | floating angle, xn,free, stick force Fe(Ve), trim tab, bobweight, downspring |
//! | [`manoeuvre`] | ch. 8 | dδe/dn, xm,fix, xm,free, dFe/dn (pull-up, steady turn) |
//! | [`estimates`] | ch. 6, 7 | derivatives from geometry (Table 6-1, lateral), cg shift (Table 6-2) |
//! | [`airworthiness`] | — | Part 23/25 checks on the curves |
//! | [`report`] | ch. 5, 8 | every value above at one condition and cg, with symbol, unit and source (`phugoid statics`) |
//!
//! ## Conventions
//! - x positions aft of the leading edge of the MAC, as fractions of c̄ (`_mac`); lengths m.
//! - Normal forces positive up (CN = −CZ); moments positive nose up; δe positive trailing edge
//!   down (so Cmδ < 0); hinge moments positive trailing edge down; the pilot's stick force Fe
//!   positive push (the Delft data-sheet sign).
//! - SI units, angles in radians; Ve is the equivalent airspeed (½ρV² = ½ρ0Ve², ρ0 = 1.225 kg/m³).
//!
//! ## Status of the formulas
//! `validation/statics/PROVENANCE.md` §4 marks each formula recovered **\[R\]** or a standard
//! result **\[D\]** not found in the notes; every function's doc says which, and formulas
//! derived here say so. The ch. 7 lateral estimates were not recovered at all (§5): those in
//! [`estimates`] are standard strip-theory and fin results, labelled [`estimates::Status::Derived`].
//!
//! A result that needs data the aircraft lacks (hinge moments for stick-free results) is an
//! [`Unavailable`] reason, never a guess.

pub mod airworthiness;
pub mod data;
pub mod equilibrium;
pub mod estimates;
pub mod manoeuvre;
pub mod report;
pub mod stick_fixed;
pub mod stick_free;

pub use data::{ElevatorData, RangeProblem, TailData, WingGeometry};
pub use equilibrium::Equilibrium;
pub use report::{Flight, Models, StaticsReport, StaticsValue};
pub use stick_fixed::StickFixed;
pub use stick_free::{StickForceBias, StickFree};

use serde::Serialize;
use thiserror::Error;

/// Why a static-stability value is absent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error, Serialize)]
#[non_exhaustive]
pub enum Unavailable {
    /// Stick-free values need the elevator's hinge-moment derivatives (Chα, Chδ, Chδt), its
    /// area and chord, the stick gearing and δte0, which the aircraft data does not give.
    #[error(
        "needs the elevator hinge-moment data (Se, ce, dde_dse, Cha, Chde, Chdt, dte0), which this aircraft does not give"
    )]
    HingeMoments,
    /// No formula for this derivative was recovered from the notes, and none is derived here.
    #[error("no formula for this derivative was recovered from the notes (ch. 7)")]
    FormulaNotRecovered,
    /// Control derivatives need aileron or rudder data the model does not take.
    #[error("needs aileron and rudder data, which the geometry model does not take")]
    ControlSurfaceData,
}
