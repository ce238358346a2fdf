//! The asymmetric equations of motion (notes §4-5, eq. 4-40 and the state-space form 4-50,
//! Table 4-10), state [β, φ, pb/2V, rb/2V], inputs [δa, δr].
//!
//! Rows: Y force, kinematic relation ½ Db φ = pb/2V, rolling moment, yawing moment.
//!
//! | | β | φ | pb/2V | rb/2V | δa | δr |
//! |---|---|---|---|---|---|---|
//! | Y | CYβ + (CYβ̇ − 2μb) Db | CL | CYp | CYr − 4μb | CYδa | CYδr |
//! | φ | 0 | −½ Db | 1 | 0 | 0 | 0 |
//! | l | Clβ | 0 | Clp − 4μb KX² Db | Clr + 4μb KXZ Db | Clδa | Clδr |
//! | n | Cnβ + Cnβ̇ Db | 0 | Cnp + 4μb KXZ Db | Cnr − 4μb KZ² Db | Cnδa | Cnδr |

use super::{LinearError, LinearModel, Motion, OperatorForm, StateSpace, Variable};
use crate::aircraft::Condition;
use nalgebra::{Matrix4, SMatrix};

/// The state variables of the asymmetric motion, in order.
pub const STATES: [Variable; 4] = [
    Variable { symbol: "β", key: "beta", unit: "rad" },
    Variable { symbol: "φ", key: "phi", unit: "rad" },
    Variable { symbol: "pb/2V", key: "pb_2V", unit: "-" },
    Variable { symbol: "rb/2V", key: "rb_2V", unit: "-" },
];

/// The inputs of the asymmetric motion: aileron δa and rudder δr deflection, rad.
pub const INPUTS: [Variable; 2] = [
    Variable { symbol: "δa", key: "delta_a", unit: "rad" },
    Variable { symbol: "δr", key: "delta_r", unit: "rad" },
];

/// The asymmetric motion (Table 4-10): state [β, φ, pb/2V, rb/2V], inputs [δa, δr], time scale
/// b/V.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Asymmetric;

/// The linearized asymmetric motion of one condition: Db = (b/V) d/dt, non-dimensional time
/// s_b = t V/b, `time_scale_s` = b/V (λ [1/s] = λb · V/b).
pub type AsymmetricModel = LinearModel<Asymmetric, 2>;

impl AsymmetricModel {
    /// The 5-state form in seconds with the heading ψ appended: x = [β, φ, pb/2V, rb/2V, ψ],
    /// ψ̇ = r/cos θ0 = (2V/b)(rb/2V)/cos θ0 (linearized about φ = 0), rad.
    pub fn with_heading(&self) -> StateSpace<5, 2> {
        let mut a = SMatrix::<f64, 5, 5>::zeros();
        let mut b = SMatrix::<f64, 5, 2>::zeros();
        a.fixed_view_mut::<4, 4>(0, 0).copy_from(&self.dimensional.a);
        b.fixed_view_mut::<4, 2>(0, 0).copy_from(&self.dimensional.b);
        a[(4, 3)] = 2.0 / self.time_scale_s / self.theta0_rad.cos();
        StateSpace { a, b }
    }
}

/// Build the asymmetric model of `condition`.
///
/// ```
/// # use phugoid::aircraft::database;
/// let ce500 = database::builtin("citation-500").unwrap();
/// let m = phugoid::linear::asymmetric(&ce500.conditions[0]).unwrap();
/// // dφ/dt = (2V/b)·(pb/2V): row 2 of A is [0, 0, 2V/b, 0].
/// assert!((m.dimensional.a[(1, 2)] - 2.0 * 59.9 / 13.36).abs() < 1e-12);
/// ```
pub fn asymmetric(condition: &Condition) -> Result<AsymmetricModel, LinearError> {
    AsymmetricModel::new(condition)
}

/// The non-dimensional state matrix A_nd of [`asymmetric()`] alone (for the modes, which need
/// nothing else).
pub(crate) fn asymmetric_state_matrix_nd(
    condition: &Condition,
) -> Result<Matrix4<f64>, LinearError> {
    AsymmetricModel::state_matrix_nd(condition)
}

impl Motion<2> for Asymmetric {
    const NAME: &'static str = "asymmetric";
    const STATES: [Variable; 4] = STATES;
    const INPUTS: [Variable; 2] = INPUTS;
    const TIME_SCALE: &'static str = "b/V";

    fn time_scale_s(condition: &Condition) -> f64 {
        condition.span_time_s()
    }

    fn operator_form(condition: &Condition) -> Result<OperatorForm<2>, LinearError> {
        let d = condition.asymmetric.as_ref().ok_or_else(|| LinearError::MissingDerivatives {
            condition: condition.name.clone(),
            motion: Self::NAME,
        })?;
        let mu_b = condition.mu_b();
        let (kx2, kz2, kxz) = (d.kx2, d.kz2, d.kxz);
        #[rustfmt::skip]
        let c1 = Matrix4::new(
            d.cy_beta_dot - 2.0 * mu_b, 0.0,  0.0,               0.0,
            0.0,                       -0.5,  0.0,               0.0,
            0.0,                        0.0, -4.0 * mu_b * kx2,  4.0 * mu_b * kxz,
            d.cn_beta_dot,              0.0,  4.0 * mu_b * kxz, -4.0 * mu_b * kz2,
        );
        #[rustfmt::skip]
        let c2 = Matrix4::new(
            d.cy_beta, condition.lift_coefficient(), d.cy_p, d.cy_r - 4.0 * mu_b,
            0.0,       0.0,                        1.0,    0.0,
            d.cl_beta, 0.0,                        d.cl_p, d.cl_r,
            d.cn_beta, 0.0,                        d.cn_p, d.cn_r,
        );
        #[rustfmt::skip]
        let c3 = SMatrix::<f64, 4, 2>::new(
            d.cy_delta_a, d.cy_delta_r,
            0.0,          0.0,
            d.cl_delta_a, d.cl_delta_r,
            d.cn_delta_a, d.cn_delta_r,
        );
        Ok(OperatorForm { c1, c2, c3 })
    }

    fn solve(operator: &OperatorForm<2>) -> Result<StateSpace<4, 2>, LinearError> {
        // C1: Dβ and Dφ from rows Y and φ alone, then the 2×2 block of rows l and n in (Dp, Dr)
        // with Cnβ̇·Dβ moved to the right-hand side (det C1 = c00·c11·det of the block).
        let c1 = &operator.c1;
        let (c00, c11, c22, c23, c30, c32, c33) =
            (c1[(0, 0)], c1[(1, 1)], c1[(2, 2)], c1[(2, 3)], c1[(3, 0)], c1[(3, 2)], c1[(3, 3)]);
        let block = c22 * c33 - c23 * c32;
        let determinant = c00 * c11 * block;
        // The reciprocals once, not four divisions per column (six columns: A and B).
        let (i00, i11, ib) = (1.0 / c00, 1.0 / c11, 1.0 / block);
        operator.solve_structured(Self::NAME, determinant, |r| {
            let beta = r[0] * i00;
            let (l, n) = (r[2], r[3] - c30 * beta);
            [beta, r[1] * i11, (c33 * l - c23 * n) * ib, (c22 * n - c32 * l) * ib]
        })
    }
}
