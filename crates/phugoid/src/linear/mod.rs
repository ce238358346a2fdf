//! The linearized, non-dimensional equations of motion of the notes (ch. 4 §4-5; the matrix forms
//! used in ch. 10-11), in operator form and in state-space form.
//!
//! Both motions are written as
//!
//! $$ C_1 \, D\mathbf{x} + C_2\, \mathbf{x} + C_3\, \mathbf{u} = 0 $$
//!
//! with the non-dimensional differential operator D = Dc = (c̄/V) d/dt (symmetric) or
//! D = Db = (b/V) d/dt (asymmetric). Solving for Dx gives the non-dimensional state-space form
//! Dx = A_nd x + B_nd u with A_nd = −C1⁻¹C2, B_nd = −C1⁻¹C3, and in seconds
//! ẋ = A x + B u with A = (V/l) A_nd, B = (V/l) B_nd (l = c̄ or b). These are the
//! matrices of the notes' eq. 4-46/4-50 (symbols x_u … m_δ of Table 4-9 and y_β … n_δr of
//! Table 4-10), here including CXα̇, CXq, CYβ̇ and Cnβ̇.
//!
//! - [`symmetric`](mod@symmetric): state [û, α, θ, qc̄/V] (û = u/V, the change of airspeed over the steady
//!   airspeed; α and θ the changes from the steady condition, rad), input δe (rad).
//! - [`asymmetric`](mod@asymmetric): state [β, φ, pb/2V, rb/2V] (rad), inputs [δa, δr] (rad); optionally the
//!   5-state form with the heading ψ.
//!
//! Each motion is a type implementing [`Motion`] ([`Symmetric`], [`Asymmetric`]): its states,
//! inputs, time scale and C1, C2, C3. The algorithm from them to the state-space forms,
//! [`LinearModel::new`], is written once for both.
//!
//! Axes: stability axes of the steady condition (Fs), X forward along the steady airspeed,
//! Z down. Signs as in the notes.

pub mod asymmetric;
pub mod symmetric;

pub use asymmetric::{Asymmetric, AsymmetricModel, asymmetric};
pub use symmetric::{Symmetric, SymmetricModel, symmetric};

use crate::aircraft::Condition;
use nalgebra::{Matrix4, SMatrix, SVector};
use serde::Serialize;
use serde::ser::{SerializeSeq, Serializer};
use std::marker::PhantomData;
use thiserror::Error;

/// Error building a linear model from a condition.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum LinearError {
    /// The condition has no derivatives for the motion asked for.
    #[error("condition '{condition}' has no [condition.{motion}] derivatives")]
    MissingDerivatives {
        /// The condition's name.
        condition: String,
        /// "symmetric" or "asymmetric".
        motion: &'static str,
    },
    /// C1 (the matrix multiplying Dx) is singular, so the state-space form does not exist,
    /// e.g. CZα̇ = 2μc or KX²KZ² = KXZ²; or its determinant is not finite (the condition's
    /// numbers overflow), which the message says instead of calling C1 singular.
    #[error("{}", c1_message(motion, *determinant))]
    SingularC1 {
        /// "symmetric" or "asymmetric".
        motion: &'static str,
        /// det C1.
        determinant: f64,
    },
}

/// The [`LinearError::SingularC1`] message: singular for det C1 = 0, overflow otherwise.
fn c1_message(motion: &str, determinant: f64) -> String {
    if determinant.is_finite() {
        format!(
            "the {motion} mass matrix C1 is singular (det C1 = {determinant:.3e}); check μ, K² \
             and CZα̇/CYβ̇"
        )
    } else {
        format!(
            "the {motion} mass matrix C1 cannot be inverted: det C1 = {} overflows f64; the \
             condition's μ, K² or derivatives are too large",
            crate::number::Compact(determinant)
        )
    }
}

/// One state or input variable of a linear model: its symbol, a plain-ASCII key and its unit.
///
/// Serialized as `{"key": "qc_V", "symbol": "qc̄/V", "unit": "-"}`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Variable {
    /// ASCII key for files and JSON, e.g. "qc_V".
    pub key: &'static str,
    /// The notes' symbol, e.g. "qc̄/V".
    pub symbol: &'static str,
    /// Unit ("-" for non-dimensional, "rad").
    pub unit: &'static str,
}

/// One of the two decoupled motions of the linear equations (notes §4-5): the symmetric
/// ([`Symmetric`], Table 4-9) or the asymmetric ([`Asymmetric`], Table 4-10). It states what
/// differs between them (the state and input variables, the time scale c̄/V or b/V and the
/// matrices C1, C2, C3 of the condition); [`LinearModel`] does the rest once for both. `M` is
/// the number of inputs (1: δe; 2: δa, δr).
///
/// This trait is sealed: the notes have exactly these two motions.
pub trait Motion<const M: usize>:
    Copy + std::fmt::Debug + PartialEq + Send + Sync + 'static + sealed::Sealed
{
    /// "symmetric" or "asymmetric".
    const NAME: &'static str;
    /// The state variables x, in order: [û, α, θ, qc̄/V] or [β, φ, pb/2V, rb/2V].
    const STATES: [Variable; 4];
    /// The input variables u, in order: \[δe\] or \[δa, δr\].
    const INPUTS: [Variable; M];
    /// The symbol of the time scale l/V of the non-dimensional time: "c̄/V" or "b/V".
    const TIME_SCALE: &'static str;

    /// The time scale l/V of `condition`, s: c̄/V or b/V (λ \[1/s\] = λ_nd / (l/V)).
    fn time_scale_s(condition: &Condition) -> f64;

    /// The operator form C1·Dx + C2·x + C3·u = 0 of `condition` (the rows of the notes' table).
    fn operator_form(condition: &Condition) -> Result<OperatorForm<M>, LinearError>;

    /// The non-dimensional state-space form Dx = A_nd x + B_nd u of `operator`, by C1's known
    /// sparse structure (at most one 2×2 block; a general 4×4 inverse would be three times the
    /// work).
    fn solve(operator: &OperatorForm<M>) -> Result<StateSpace<4, M>, LinearError>;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for super::Symmetric {}
    impl Sealed for super::Asymmetric {}
}

/// The linearized motion `T` of one condition, in operator form and in state-space form,
/// non-dimensional and in seconds. [`SymmetricModel`] and [`AsymmetricModel`] name the two.
///
/// Serialized (`phugoid state-space --json`) as `{"dimensional", "inputs", "nondimensional",
/// "outputs", "states", "time_scale_s"}`: the variables as [`Variable`]s (outputs = states,
/// y = C x + D u with C = I, D = 0), each system as `{"a", "b", "c", "d", "time_unit"}` with
/// the matrices as arrays of rows, time unit "s" or the time scale's symbol.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearModel<T: Motion<M>, const M: usize> {
    /// Operator form in D = (l/V) d/dt.
    pub operator: OperatorForm<M>,
    /// D x = A_nd x + B_nd u (non-dimensional time s = t V/l).
    pub nondimensional: StateSpace<4, M>,
    /// ẋ = A x + B u, time in seconds.
    pub dimensional: StateSpace<4, M>,
    /// l/V (c̄/V or b/V), s: λ [1/s] = λ_nd · V/l.
    pub time_scale_s: f64,
    /// Steady true airspeed V, m/s (û = u/V).
    pub airspeed_m_s: f64,
    /// Steady pitch attitude θ0, rad.
    pub theta0_rad: f64,
    motion: PhantomData<T>,
}

impl<T: Motion<M>, const M: usize> LinearModel<T, M> {
    /// Build the model of motion `T` of `condition`: C1, C2, C3, then A_nd = −C1⁻¹C2,
    /// B_nd = −C1⁻¹C3 and A = (V/l) A_nd, B = (V/l) B_nd.
    pub fn new(condition: &Condition) -> Result<Self, LinearError> {
        let operator = T::operator_form(condition)?;
        let nondimensional = T::solve(&operator)?;
        let time_scale_s = T::time_scale_s(condition);
        Ok(Self {
            operator,
            nondimensional,
            dimensional: nondimensional.time_scaled(1.0 / time_scale_s),
            time_scale_s,
            airspeed_m_s: condition.airspeed_m_s(),
            theta0_rad: condition.theta0_rad(),
            motion: PhantomData,
        })
    }

    /// A_nd of [`Self::new`] alone (for the modes, which need nothing else): only A_nd is
    /// moved out, not the operator form and the rest of the state-space forms (a sweep row's
    /// largest copies).
    #[inline]
    pub(crate) fn state_matrix_nd(condition: &Condition) -> Result<Matrix4<f64>, LinearError> {
        Ok(T::solve(&T::operator_form(condition)?)?.a)
    }
}

/// `{"dimensional", "inputs", "nondimensional", "outputs", "states", "time_scale_s"}`, see
/// [`LinearModel`].
impl<T: Motion<M>, const M: usize> Serialize for LinearModel<T, M> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        #[derive(Serialize)]
        struct Model<'a, const M: usize> {
            dimensional: System<'a, M>,
            inputs: &'a [Variable],
            nondimensional: System<'a, M>,
            outputs: &'a [Variable],
            states: &'a [Variable],
            time_scale_s: f64,
        }
        #[derive(Serialize)]
        struct System<'a, const M: usize> {
            a: Rows<'a, 4, 4>,
            b: Rows<'a, 4, M>,
            c: Rows<'a, 4, 4>,
            d: Rows<'a, 4, M>,
            time_unit: &'static str,
        }
        fn system<'a, const M: usize>(
            ss: &'a StateSpace<4, M>,
            (identity, zero): (&'a Matrix4<f64>, &'a SMatrix<f64, 4, M>),
            time_unit: &'static str,
        ) -> System<'a, M> {
            System { a: Rows(&ss.a), b: Rows(&ss.b), c: Rows(identity), d: Rows(zero), time_unit }
        }
        let (identity, zero) = (Matrix4::identity(), SMatrix::<f64, 4, M>::zeros());
        let c_d = (&identity, &zero);
        Model {
            dimensional: system(&self.dimensional, c_d, "s"),
            inputs: &T::INPUTS,
            nondimensional: system(&self.nondimensional, c_d, T::TIME_SCALE),
            outputs: &T::STATES,
            states: &T::STATES,
            time_scale_s: self.time_scale_s,
        }
        .serialize(serializer)
    }
}

/// A matrix serialized as an array of its rows, each an array of numbers.
#[derive(Debug, Clone, Copy)]
pub struct Rows<'a, const R: usize, const C: usize>(pub &'a SMatrix<f64, R, C>);

impl<const R: usize, const C: usize> Serialize for Rows<'_, R, C> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut rows = serializer.serialize_seq(Some(R))?;
        for i in 0..R {
            let row: [f64; C] = std::array::from_fn(|j| self.0[(i, j)]);
            rows.serialize_element(&row[..])?;
        }
        rows.end()
    }
}

/// The operator form C1·Dx + C2·x + C3·u = 0 of one motion (4 states, M inputs), D the
/// non-dimensional time derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatorForm<const M: usize> {
    /// C1, the coefficients of Dx.
    pub c1: Matrix4<f64>,
    /// C2, the coefficients of x.
    pub c2: Matrix4<f64>,
    /// C3, the coefficients of u.
    pub c3: SMatrix<f64, 4, M>,
}

impl<const M: usize> OperatorForm<M> {
    /// The operator matrix C1·λ + C2 of the free motion at a (real) non-dimensional λ, whose
    /// determinant is the characteristic polynomial (notes §10-1, §11-1).
    pub fn operator_matrix(&self, lambda: f64) -> Matrix4<f64> {
        self.c1 * lambda + self.c2
    }

    /// Solve for Dx: A_nd = −C1⁻¹C2, B_nd = −C1⁻¹C3, given det C1 and `solve_c1`, which
    /// returns y with C1·y = r by C1's known sparse structure (each motion's C1 has at most one
    /// 2×2 block; a general 4×4 inverse would be three times the work). Singular when det C1
    /// is zero or not finite.
    pub(crate) fn solve_structured(
        &self,
        motion: &'static str,
        determinant: f64,
        solve_c1: impl Fn([f64; 4]) -> [f64; 4],
    ) -> Result<StateSpace<4, M>, LinearError> {
        if !(determinant.is_finite() && determinant != 0.0) {
            return Err(LinearError::SingularC1 { motion, determinant });
        }
        let mut a = Matrix4::zeros();
        for j in 0..4 {
            let c = self.c2.column(j);
            a.set_column(j, &SVector::from(solve_c1([-c[0], -c[1], -c[2], -c[3]])));
        }
        let mut b = SMatrix::<f64, 4, M>::zeros();
        for j in 0..M {
            let c = self.c3.column(j);
            b.set_column(j, &SVector::from(solve_c1([-c[0], -c[1], -c[2], -c[3]])));
        }
        Ok(StateSpace { a, b })
    }
}

/// A state-space system ẋ = A x + B u (N states, M inputs), in the time unit its owner states.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateSpace<const N: usize, const M: usize> {
    /// State matrix A.
    pub a: SMatrix<f64, N, N>,
    /// Input matrix B.
    pub b: SMatrix<f64, N, M>,
}

impl<const N: usize, const M: usize> StateSpace<N, M> {
    /// The same system with time scaled: ẋ = k A x + k B u (k = V/l turns non-dimensional
    /// time into seconds).
    pub fn time_scaled(&self, k: f64) -> Self {
        Self { a: self.a * k, b: self.b * k }
    }

    /// State derivative A x + B u.
    pub fn derivative(&self, x: &SVector<f64, N>, u: &SVector<f64, M>) -> SVector<f64, N> {
        self.a * x + self.b * u
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aircraft::database;

    /// The structured solve of C1 must give −C1⁻¹C2 and −C1⁻¹C3 of nalgebra's general inverse,
    /// here with every coupling term of C1 non-zero (CXα̇, Cmα̇, CYβ̇, Cnβ̇, KXZ).
    #[test]
    fn structured_c1_solve_equals_the_general_inverse() {
        let mut c = database::builtin("citation-500").unwrap().conditions[0].clone();
        {
            let s = c.symmetric.as_mut().unwrap();
            s.cx_alpha_dot = 0.31;
            s.cm_alpha_dot = -4.1;
        }
        {
            let a = c.asymmetric.as_mut().unwrap();
            a.cy_beta_dot = -0.2;
            a.cn_beta_dot = 0.05;
            a.kxz = 0.01;
        }
        let check = |op_c1: Matrix4<f64>, c2: Matrix4<f64>, a: Matrix4<f64>| {
            let want = -op_c1.try_inverse().unwrap() * c2;
            let err = (a - want).norm() / want.norm();
            assert!(err < 1e-14, "relative difference {err:e}\n{a}\n{want}");
        };
        let s = symmetric(&c).unwrap();
        check(s.operator.c1, s.operator.c2, s.nondimensional.a);
        let b_want = -s.operator.c1.try_inverse().unwrap() * s.operator.c3;
        assert!((s.nondimensional.b - b_want).norm() < 1e-14 * b_want.norm());
        let m = asymmetric(&c).unwrap();
        check(m.operator.c1, m.operator.c2, m.nondimensional.a);
        let b_want = -m.operator.c1.try_inverse().unwrap() * m.operator.c3;
        assert!((m.nondimensional.b - b_want).norm() < 1e-14 * b_want.norm());
    }

    #[test]
    fn singular_inertia_block_is_an_error() {
        let mut c = database::builtin("citation-500").unwrap().conditions[0].clone();
        let a = c.asymmetric.as_mut().unwrap();
        // KX²·KZ² = KXZ²: the roll–yaw inertia block of C1 is singular.
        a.kxz = (a.kx2 * a.kz2).sqrt();
        a.kx2 = a.kxz;
        a.kz2 = a.kxz;
        assert!(matches!(
            asymmetric(&c),
            Err(LinearError::SingularC1 { motion: "asymmetric", .. })
        ));
    }

    #[test]
    fn an_overflowing_c1_is_not_called_singular() {
        // Issue 9 §3: "C1 is singular (det C1 = inf)": a determinant that overflows is no
        // singular matrix.
        for det in [f64::INFINITY, f64::NAN] {
            let e = LinearError::SingularC1 { motion: "symmetric", determinant: det }.to_string();
            assert!(!e.contains("singular") && e.contains("overflows f64"), "{e}");
        }
        let e = LinearError::SingularC1 { motion: "symmetric", determinant: 0.0 }.to_string();
        assert!(
            e.starts_with("the symmetric mass matrix C1 is singular (det C1 = 0.000e0)"),
            "{e}"
        );
    }
}
