//! The symmetric equations of motion (notes §4-5, eq. 4-39 and the state-space form 4-46,
//! Table 4-9), state [û, α, θ, qc̄/V], input δe.
//!
//! Rows: X force, Z force, kinematic relation Dc θ = qc̄/V, pitching moment.
//!
//! | | û | α | θ | qc̄/V | δe |
//! |---|---|---|---|---|---|
//! | X | CXu − 2μc Dc | CXα + CXα̇ Dc | CZ0 | CXq | CXδe |
//! | Z | CZu | CZα + (CZα̇ − 2μc) Dc | −CX0 | CZq + 2μc | CZδe |
//! | θ | 0 | 0 | −Dc | 1 | 0 |
//! | m | Cmu | Cmα + Cmα̇ Dc | 0 | Cmq − 2μc KY² Dc | Cmδe |

use super::{LinearError, LinearModel, Motion, OperatorForm, StateSpace, Variable};
use crate::aircraft::Condition;
use nalgebra::{Matrix4, SMatrix};

/// The state variables of the symmetric motion, in order.
pub const STATES: [Variable; 4] = [
    Variable { symbol: "û", key: "u_hat", unit: "-" },
    Variable { symbol: "α", key: "alpha", unit: "rad" },
    Variable { symbol: "θ", key: "theta", unit: "rad" },
    Variable { symbol: "qc̄/V", key: "qc_V", unit: "-" },
];

/// The input of the symmetric motion: elevator deflection δe, rad.
pub const INPUTS: [Variable; 1] = [Variable { symbol: "δe", key: "delta_e", unit: "rad" }];

/// The symmetric motion (Table 4-9): state [û, α, θ, qc̄/V], input δe, time scale c̄/V.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Symmetric;

/// The linearized symmetric motion of one condition: Dc = (c̄/V) d/dt, non-dimensional time
/// s_c = t V/c̄, `time_scale_s` = c̄/V (λ [1/s] = λc · V/c̄).
pub type SymmetricModel = LinearModel<Symmetric, 1>;

/// Build the symmetric model of `condition`.
///
/// ```
/// # use phugoid::aircraft::database;
/// let ce500 = database::builtin("citation-500").unwrap();
/// let m = phugoid::linear::symmetric(&ce500.conditions[0]).unwrap();
/// // dθ/dt = (V/c̄)·(qc̄/V): row 3 of A is [0, 0, 0, V/c̄] = 59.9/2.022.
/// assert!((m.dimensional.a[(2, 3)] - 59.9 / 2.022).abs() < 1e-12);
/// ```
pub fn symmetric(condition: &Condition) -> Result<SymmetricModel, LinearError> {
    SymmetricModel::new(condition)
}

/// The non-dimensional state matrix A_nd of [`symmetric()`] alone (for the modes, which need
/// nothing else).
pub(crate) fn symmetric_state_matrix_nd(
    condition: &Condition,
) -> Result<Matrix4<f64>, LinearError> {
    SymmetricModel::state_matrix_nd(condition)
}

impl Motion<1> for Symmetric {
    const NAME: &'static str = "symmetric";
    const STATES: [Variable; 4] = STATES;
    const INPUTS: [Variable; 1] = INPUTS;
    const TIME_SCALE: &'static str = "c̄/V";

    fn time_scale_s(condition: &Condition) -> f64 {
        condition.chord_time_s()
    }

    fn operator_form(condition: &Condition) -> Result<OperatorForm<1>, LinearError> {
        let d = condition.symmetric.as_ref().ok_or_else(|| LinearError::MissingDerivatives {
            condition: condition.name.clone(),
            motion: Self::NAME,
        })?;
        let mu_c = condition.mu_c();
        #[rustfmt::skip]
        let c1 = Matrix4::new(
            -2.0 * mu_c, d.cx_alpha_dot,             0.0,  0.0,
            0.0,         d.cz_alpha_dot - 2.0 * mu_c, 0.0,  0.0,
            0.0,         0.0,                        -1.0,  0.0,
            0.0,         d.cm_alpha_dot,              0.0, -2.0 * mu_c * d.ky2,
        );
        #[rustfmt::skip]
        let c2 = Matrix4::new(
            d.cx_u, d.cx_alpha, d.cz_0(),d.cx_q,
            d.cz_u, d.cz_alpha, -d.cx_0(),d.cz_q + 2.0 * mu_c,
            0.0,    0.0,        0.0,     1.0,
            d.cm_u, d.cm_alpha, 0.0,     d.cm_q,
        );
        let c3 = SMatrix::<f64, 4, 1>::new(d.cx_delta_e, d.cz_delta_e, 0.0, d.cm_delta_e);
        Ok(OperatorForm { c1, c2, c3 })
    }

    fn solve(operator: &OperatorForm<1>) -> Result<StateSpace<4, 1>, LinearError> {
        // C1 is triangular after moving α first: row Z gives Dα, then rows X, θ and m each one
        // unknown (det C1 = product of the diagonal).
        let c1 = &operator.c1;
        let (c00, c01, c11, c22, c31, c33) =
            (c1[(0, 0)], c1[(0, 1)], c1[(1, 1)], c1[(2, 2)], c1[(3, 1)], c1[(3, 3)]);
        let determinant = c00 * c11 * c22 * c33;
        // The diagonal's reciprocals once, not a division per column (five columns: A and B).
        let (i00, i11, i22, i33) = (1.0 / c00, 1.0 / c11, 1.0 / c22, 1.0 / c33);
        operator.solve_structured(Self::NAME, determinant, |r| {
            let alpha = r[1] * i11;
            [(r[0] - c01 * alpha) * i00, alpha, r[2] * i22, (r[3] - c31 * alpha) * i33]
        })
    }
}
