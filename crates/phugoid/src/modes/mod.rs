//! The eigenmotions (notes ch. 10 symmetric, ch. 11 asymmetric): eigenvalues and eigenvectors of
//! the linear models of [`crate::linear`], the named modes and their characteristics, the
//! characteristic polynomials, Routh–Hurwitz, the classical approximations and the lateral
//! stability diagram.
//!
//! Conventions: an eigenvalue λ = ξ + jη is given in 1/s and non-dimensional, λc = λ c̄/V
//! (symmetric) or λb = λ b/V (asymmetric). Eigenvectors are in the state order of the linear
//! models: [û, α, θ, qc̄/V] and [β, φ, pb/2V, rb/2V]. A mode is stable when all its roots have
//! ξ < 0.
//!
//! Every result derives `serde::Serialize`; the JSON schema is in `docs/conventions.md`
//! ("Library results as JSON"). Verdicts and ambiguities are enums ([`StabilityVerdict`],
//! [`AmbiguityReason`], [`AnalysisNote`]) that display, and serialize, as sentences.
//!
//! | module | job |
//! |---|---|
//! | [`analyse`] | the one entry point: both motions of a condition, everything below, as an [`Analysis`] |
//! | [`eigen`] | eigenvalues (roots of det(λI − A) checked against the matrix; nalgebra Schur as fallback and cross-check) and eigenvectors (null space of A − λI) |
//! | [`identify`] | naming the modes from eigenvalues and eigenvector content |
//! | [`characteristics`] | P, ω0, ζ, T½/T₂, τ, C½, δ of each mode |
//! | [`polynomial`] | the characteristic quartic by three routes |
//! | [`routh`] | Routh–Hurwitz and R = BCD − AD² − B²E |
//! | [`stability`] | the quartic of a condition with its Routh test and a plain-words verdict |
//! | [`approximations`] | the approximate solutions of §10-4 and §11-5 |
//! | [`stability_diagram`] | the E = 0 and R = 0 boundaries in the Clβ–Cnβ plane (§11-4) |
//! | [`summary`] | [`condition_modes`] without the eigenvectors, held inline: the row of a parameter sweep |
//!
//! ```
//! # use phugoid::aircraft::database;
//! let ce500 = database::builtin("citation-500").unwrap();
//! let modes = phugoid::modes::condition_modes(&ce500.conditions[0]).unwrap();
//! let spiral = modes.asymmetric.as_ref().unwrap().mode(phugoid::modes::ModeName::Spiral).unwrap();
//! // validation/delft-ce500: λb = +0.0170318, the spiral is unstable.
//! assert!((spiral.eigenvalues_nondim[0].re - 0.0170318).abs() < 1e-6);
//! assert!(!spiral.characteristics.stable);
//! ```

mod analysis;
pub mod approximations;
pub mod characteristics;
pub mod eigen;
pub mod identify;
pub mod polynomial;
pub mod routh;
pub mod stability;
pub mod stability_diagram;
pub mod summary;

pub use analysis::{Analysis, AnalysisNote, ComparedApproximation, MotionAnalysis, analyse};
pub use characteristics::Characteristics;
pub use eigen::{C64, EigenError, Eigenpair};
pub use identify::{Ambiguity, AmbiguityReason, ModeName};
pub use polynomial::{Coefficient, Motion};
pub use stability::StabilityVerdict;
pub use summary::{ConditionSummary, MotionSummary, condition_summary};

use crate::aircraft::Condition;
use crate::linear::{self, AsymmetricModel, LinearError, SymmetricModel};
use nalgebra::Matrix4;
use serde::{Serialize, Serializer};
use std::fmt;
use std::ops::Deref;

/// The roots of one mode, or one value per root (their indices, their eigenvectors), stored
/// inline: a mode is one real root, a conjugate pair (η > 0 first) or two real roots, so the
/// list holds one or two items. Derefs to a slice; serializes as a sequence.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ModeRoots<T: Copy + Default> {
    items: [T; 2],
    len: u8,
}

impl<T: Copy + Default> ModeRoots<T> {
    /// One item (a real root).
    pub fn one(a: T) -> Self {
        Self { items: [a, T::default()], len: 1 }
    }

    /// Two items (a conjugate pair or two real roots).
    pub fn two(a: T, b: T) -> Self {
        Self { items: [a, b], len: 2 }
    }

    /// The items as a slice.
    pub fn as_slice(&self) -> &[T] {
        &self.items[..self.len as usize]
    }

    /// Map each item.
    pub fn map<U: Copy + Default>(&self, f: impl Fn(T) -> U) -> ModeRoots<U> {
        let mut out = ModeRoots { items: [U::default(); 2], len: self.len };
        for k in 0..self.len as usize {
            out.items[k] = f(self.items[k]);
        }
        out
    }
}

impl<T: Copy + Default> Deref for ModeRoots<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        self.as_slice()
    }
}

impl<T: Copy + Default> IntoIterator for ModeRoots<T> {
    type Item = T;
    type IntoIter = std::iter::Take<std::array::IntoIter<T, 2>>;
    fn into_iter(self) -> Self::IntoIter {
        self.items.into_iter().take(self.len as usize)
    }
}

impl<'a, T: Copy + Default> IntoIterator for &'a ModeRoots<T> {
    type Item = &'a T;
    type IntoIter = std::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_slice().iter()
    }
}

impl<T: Copy + Default> FromIterator<T> for ModeRoots<T> {
    /// Collect one or two items.
    ///
    /// # Panics
    /// On more than two items (a misuse: no mode has more than two roots).
    #[track_caller]
    fn from_iter<I: IntoIterator<Item = T>>(iter: I) -> Self {
        let mut out = ModeRoots { items: [T::default(); 2], len: 0 };
        for x in iter {
            assert!(out.len < 2, "a mode has at most two roots");
            out.items[out.len as usize] = x;
            out.len += 1;
        }
        out
    }
}

impl<T: Copy + Default + Serialize> Serialize for ModeRoots<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.as_slice())
    }
}

/// One named eigenmotion with its eigenvalues and characteristics.
///
/// Serializes as `{name, eigenvalues, eigenvalues_nondim, indices, characteristics}`, each
/// eigenvalue as `{"re": ξ, "im": η}` (docs/conventions.md, "Library results as JSON").
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// The mode's name.
    pub name: ModeName,
    /// Its eigenvalues λ, 1/s (one real root, a conjugate pair with η > 0 first, or two real
    /// roots).
    #[serde(serialize_with = "complex_json::roots")]
    pub eigenvalues: ModeRoots<C64>,
    /// The same, non-dimensional (λc or λb).
    #[serde(serialize_with = "complex_json::roots")]
    pub eigenvalues_nondim: ModeRoots<C64>,
    /// Indices into [`MotionModes::eigenpairs`].
    pub indices: ModeRoots<usize>,
    /// P, ω0, ζ, T½/T₂, τ, … (seconds).
    pub characteristics: Characteristics,
}

/// The eigenmotions of one motion (symmetric or asymmetric) of a condition.
///
/// Serializes as `{motion, time_scale_s, eigenpairs, modes, ambiguity}`; an eigenpair as
/// `{lambda, lambda_nondim, vector}` with complex numbers as `{"re", "im"}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotionModes {
    /// Which motion.
    pub motion: Motion,
    /// The time scale l/V, s (c̄/V or b/V): λ [1/s] = λ_nd / (l/V).
    pub time_scale_s: f64,
    /// All four eigenpairs of the state matrix.
    #[serde(serialize_with = "complex_json::eigenpairs")]
    pub eigenpairs: [Eigenpair; 4],
    /// The named modes, in the notes' order; [`ModeName::Unidentified`] groups last.
    pub modes: Vec<Mode>,
    /// Why some eigenvalues could not be named; `None` when all were.
    pub ambiguity: Option<Ambiguity>,
}

impl MotionModes {
    /// The mode of that name, if identified.
    pub fn mode(&self, name: ModeName) -> Option<&Mode> {
        self.modes.iter().find(|m| m.name == name)
    }

    /// All four eigenvalues, non-dimensional.
    pub fn eigenvalues_nondim(&self) -> [C64; 4] {
        self.eigenpairs.map(|e| e.lambda_nondim)
    }
}

/// Error computing the modes of a condition.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ModesError {
    /// The linear model could not be built.
    #[error(transparent)]
    Linear(#[from] LinearError),
    /// The eigenvalue computation failed.
    #[error("{motion:?} motion: {source}")]
    Eigen {
        /// Which motion.
        motion: Motion,
        /// What failed.
        source: EigenError,
    },
    /// A number of the result is past f64 range: derivatives, μ or K² so large that the
    /// quartic's coefficients overflow ([`analyse`] refuses a verdict built on `inf` or NaN).
    #[error(
        "condition '{condition}': the {motion} motion's {quantity} is not finite (f64 overflow); \
         check the magnitudes of the condition's derivatives, μ and K²"
    )]
    NotFinite {
        /// The condition's name.
        condition: String,
        /// Which motion.
        motion: Motion,
        /// The first quantity found not finite.
        quantity: NonFinite,
    },
    /// The condition has derivatives for neither motion: nothing to analyse.
    #[error("condition '{condition}' has neither symmetric nor asymmetric derivatives")]
    NoDerivatives {
        /// The condition's name.
        condition: String,
    },
}

/// The quantity of a motion's analysis found not finite ([`ModesError::NotFinite`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NonFinite {
    /// A coefficient of the characteristic quartic (the notes' or the Routh-scaled one).
    PolynomialCoefficient(Coefficient),
    /// The Routh discriminant R = BCD − AD² − B²E.
    RouthDiscriminant,
    /// An eigenvalue λ or λc, λb.
    Eigenvalue,
    /// A root of the named approximation ([`approximations::Approximation::name`]).
    Approximation(&'static str),
}

impl fmt::Display for NonFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NonFinite::PolynomialCoefficient(c) => {
                write!(f, "characteristic polynomial coefficient {c}")
            }
            NonFinite::RouthDiscriminant => f.write_str("Routh discriminant R"),
            NonFinite::Eigenvalue => f.write_str("eigenvalue"),
            NonFinite::Approximation(name) => write!(f, "approximation {name}"),
        }
    }
}

/// One motion's A_nd decomposed and its eigenmotions named: `then` gets the decomposition and
/// the named groups with the ambiguity, the steps [`motion_modes`] and
/// [`summary::condition_summary`] share before each keeps what it needs (the eigenpairs, or
/// the eigenvalues in 1/s alone).
#[inline]
pub(crate) fn decompose_and_identify<R>(
    motion: Motion,
    a_nd: &Matrix4<f64>,
    then: impl FnOnce(&eigen::EigenDecomposition, identify::Groups) -> R,
) -> Result<R, ModesError> {
    // Decomposed in place and read there, never moved (each move a `memcpy` call).
    let mut d = eigen::EigenDecomposition::unset();
    if let Err(source) = d.decompose(a_nd) {
        return Err(ModesError::Eigen { motion, source });
    }
    let (lambda_nondim, vectors) = d.parts();
    let groups = match motion {
        Motion::Symmetric => identify::symmetric_groups(lambda_nondim, vectors),
        Motion::Asymmetric => identify::asymmetric_groups(lambda_nondim, vectors),
    };
    Ok(then(&d, groups))
}

/// Decompose, identify and characterise one motion from its A_nd.
#[inline]
fn motion_modes(
    motion: Motion,
    a_nd: &Matrix4<f64>,
    time_scale_s: f64,
) -> Result<MotionModes, ModesError> {
    let (eigenpairs, (groups, ambiguity)) =
        decompose_and_identify(motion, a_nd, |d, groups| (d.eigenpairs(time_scale_s), groups))?;
    let mut modes = Vec::with_capacity(groups.len());
    for g in groups.iter() {
        let eigenvalues = g.indices.map(|i| eigenpairs[i].lambda);
        let eigenvalues_nondim = g.indices.map(|i| eigenpairs[i].lambda_nondim);
        let characteristics = characteristics::of_roots(&eigenvalues);
        modes.push(Mode {
            name: g.name,
            eigenvalues,
            eigenvalues_nondim,
            indices: g.indices,
            characteristics,
        });
    }
    Ok(MotionModes { motion, time_scale_s, eigenpairs, modes, ambiguity })
}

/// Short period and phugoid of a symmetric model.
pub fn symmetric_modes(model: &SymmetricModel) -> Result<MotionModes, ModesError> {
    motion_modes(Motion::Symmetric, &model.nondimensional.a, model.time_scale_s)
}

/// Aperiodic roll, Dutch roll and spiral (or a lateral phugoid) of an asymmetric model.
pub fn asymmetric_modes(model: &AsymmetricModel) -> Result<MotionModes, ModesError> {
    motion_modes(Motion::Asymmetric, &model.nondimensional.a, model.time_scale_s)
}

/// The modes of both motions of a condition; a motion whose derivatives the condition lacks is
/// `None`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConditionModes {
    /// Symmetric motion, if the condition has its derivatives.
    pub symmetric: Option<MotionModes>,
    /// Asymmetric motion, if the condition has its derivatives.
    pub asymmetric: Option<MotionModes>,
}

/// Both motions of `condition`: linear models, eigen-decomposition, identification and
/// characteristics; the fast path of a parameter sweep. [`analyse`] adds the characteristic
/// polynomials, Routh–Hurwitz, the verdicts and the approximations.
pub fn condition_modes(condition: &Condition) -> Result<ConditionModes, ModesError> {
    let [symmetric, asymmetric] = nondimensional_state_matrices(condition)?;
    let modes = |m: Option<MotionMatrix>| {
        m.map(|(motion, a, time_scale_s)| motion_modes(motion, &a, time_scale_s)).transpose()
    };
    Ok(ConditionModes { symmetric: modes(symmetric)?, asymmetric: modes(asymmetric)? })
}

/// One motion's non-dimensional state matrix A_nd and its time scale l/V, s.
pub(crate) type MotionMatrix = (Motion, Matrix4<f64>, f64);

/// The non-dimensional state matrix A_nd of each motion `condition` has derivatives for, with
/// the motion's time scale l/V (s: c̄/V or b/V), symmetric first: what [`condition_modes`]
/// and [`condition_summary`] decompose. Only A_nd is built, not the models' dimensional copies
/// (what `linear::symmetric` adds).
pub(crate) fn nondimensional_state_matrices(
    condition: &Condition,
) -> Result<[Option<MotionMatrix>; 2], LinearError> {
    let symmetric = match condition.symmetric {
        Some(_) => {
            let a = linear::symmetric::symmetric_state_matrix_nd(condition)?;
            Some((Motion::Symmetric, a, condition.chord_time_s()))
        }
        None => None,
    };
    let asymmetric = match condition.asymmetric {
        Some(_) => {
            let a = linear::asymmetric::asymmetric_state_matrix_nd(condition)?;
            Some((Motion::Asymmetric, a, condition.span_time_s()))
        }
        None => None,
    };
    Ok([symmetric, asymmetric])
}

/// Complex numbers in JSON: `{"re": ξ, "im": η}` (nalgebra's `Complex` has no `Serialize`
/// without a feature, and that one writes `[re, im]`).
mod complex_json {
    use super::{C64, Eigenpair, ModeRoots};
    use serde::{Serialize, Serializer};

    /// One complex number.
    #[derive(Serialize)]
    struct ReIm {
        re: f64,
        im: f64,
    }

    impl From<&C64> for ReIm {
        fn from(z: &C64) -> Self {
            ReIm { re: z.re, im: z.im }
        }
    }

    pub(super) fn roots<S: Serializer>(z: &ModeRoots<C64>, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(z.iter().map(ReIm::from))
    }

    pub(super) fn list<S: Serializer>(z: &[C64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(z.iter().map(ReIm::from))
    }

    /// An eigenpair as `{lambda, lambda_nondim, vector}` (its type lives in [`super::eigen`]).
    #[derive(Serialize)]
    struct EigenpairJson {
        lambda: ReIm,
        lambda_nondim: ReIm,
        vector: [ReIm; 4],
    }

    pub(super) fn eigenpairs<S: Serializer>(e: &[Eigenpair; 4], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(e.iter().map(|e| EigenpairJson {
            lambda: ReIm::from(&e.lambda),
            lambda_nondim: ReIm::from(&e.lambda_nondim),
            vector: std::array::from_fn(|k| ReIm::from(&e.vector[k])),
        }))
    }
}
