//! The special route for a state matrix with a kinematic row: a row that is zero but for one
//! entry, as the attitude rows of the notes' state matrices are (symmetric, state
//! [û, α, θ, qc̄/V]: Dc θ = qc̄/V, row 2 = [0, 0, 0, a_23]; asymmetric, state
//! [β, φ, pb/2V, rb/2V]: Db φ = 2 pb/2V, row 1 = [0, 0, a_12, 0]; the same rows, scaled by V/c̄
//! or 2V/b, in the dimensional A). That row shortens both halves of the decomposition:
//!
//! - the characteristic polynomial skips the minors the row makes zero
//!   ([`characteristic_polynomial`]);
//! - the eigenvector's row I of (A − λI) v = 0 gives v_J = (λ/a_IJ) v_I, which leaves a 3×3
//!   null-vector problem ([`eigenvector`]).
//!
//! The test for the structure is exact ([`KinematicRow::of`]): a matrix that only nearly has it
//! takes the generic 4×4 route.

use super::C64;
use super::null_vector::{self, Field, normalise, normalise_real};
use nalgebra::{Matrix4, Vector4};

/// Which kinematic row a state matrix has: a row zero but for one entry, as the attitude rows of
/// the notes' state matrices are (in A_nd, and scaled by V/c̄ or 2V/b in the dimensional A).
/// With it the characteristic polynomial skips the minors the row makes zero, and the
/// eigenvector's row I of (A − λI) v = 0 gives v_J = (λ/a_IJ) v_I, leaving a 3×3 null-vector
/// problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum KinematicRow {
    /// Row 2 = [0, 0, 0, a_23 ≠ 0]: the symmetric motion's θ̇ = (V/c̄) q (non-dimensional:
    /// Dc θ = qc̄/V), state [û, α, θ, qc̄/V].
    Pitch,
    /// Row 1 = [0, 0, a_12 ≠ 0, 0]: the asymmetric motion's φ̇ = (2V/b) p (non-dimensional:
    /// Db φ = 2 pb/2V), state [β, φ, pb/2V, rb/2V].
    Roll,
}

impl KinematicRow {
    /// The kinematic row of `a`, if it has one (exact test: every other entry of the row is
    /// exactly 0 and the one entry is not); [`KinematicRow::Pitch`] is tried first.
    pub fn of(a: &Matrix4<f64>) -> Option<Self> {
        let zero = |i: usize, cols: [usize; 3]| cols.iter().all(|&c| a[(i, c)] == 0.0);
        if a[(2, 3)] != 0.0 && zero(2, [0, 1, 2]) {
            Some(Self::Pitch)
        } else if a[(1, 2)] != 0.0 && zero(1, [0, 1, 3]) {
            Some(Self::Roll)
        } else {
            None
        }
    }

    /// The (row, column) of the row's one non-zero entry, 0-based: (2, 3) or (1, 2).
    pub const fn entry(self) -> (usize, usize) {
        match self {
            Self::Pitch => (2, 3),
            Self::Roll => (1, 2),
        }
    }
}

/// The three indices 0..4 other than n, in order.
const fn other_indices(n: usize) -> [usize; 3] {
    [if n == 0 { 1 } else { 0 }, if n <= 1 { 2 } else { 1 }, if n <= 2 { 3 } else { 2 }]
}

/// The monic characteristic polynomial [1, c3, c2, c1, c0] of `a`, by the cheapest route its
/// kinematic row `row` allows: [`characteristic_polynomial_reduced`] with that row, or the
/// generic [`super::roots::characteristic_polynomial`] without one.
#[inline(always)]
pub(super) fn characteristic_polynomial(a: &Matrix4<f64>, row: Option<KinematicRow>) -> [f64; 5] {
    match row {
        Some(KinematicRow::Pitch) => characteristic_polynomial_reduced::<2, 3>(a),
        Some(KinematicRow::Roll) => characteristic_polynomial_reduced::<1, 2>(a),
        None => super::roots::characteristic_polynomial(a),
    }
}

/// [`super::roots::characteristic_polynomial`] of a matrix with the kinematic row `(I, J)` (row
/// I zero but for a_IJ), without the terms that row makes zero: of the principal 2×2 minors
/// with I only the one with J remains, −a_IJ a_JI; of the 3×3 ones with I only those with J,
/// det[(I, J, k)] = −a_IJ (a_JI a_kk − a_Jk a_kI) (expanded along row I); and det A =
/// (−1)^(I+J) a_IJ · det(A without row I and column J).
fn characteristic_polynomial_reduced<const I: usize, const J: usize>(a: &Matrix4<f64>) -> [f64; 5] {
    let [x, y, z] = other_indices(I);
    let aij = a[(I, J)];
    let m2 = |i: usize, j: usize| a[(i, i)] * a[(j, j)] - a[(i, j)] * a[(j, i)];
    let minors2 = m2(x, y) + m2(x, z) + m2(y, z) - aij * a[(J, I)];
    let det3 = |r: [usize; 3], c: [usize; 3]| {
        let e = |i: usize, j: usize| a[(r[i], c[j])];
        e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1))
            - e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0))
            + e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0))
    };
    let mut minors3 = det3([x, y, z], [x, y, z]);
    for k in [x, y, z] {
        if k != J {
            minors3 -= aij * (a[(J, I)] * a[(k, k)] - a[(J, k)] * a[(k, I)]);
        }
    }
    let sign = if (I + J).is_multiple_of(2) { 1.0 } else { -1.0 };
    let det = sign * aij * det3([x, y, z], other_indices(J));
    [1.0, -a.trace(), minors2, -minors3, det]
}

/// The eigenvector of `a` for the eigenvalue `lambda`, largest component 1, by the cheapest route
/// its kinematic row `row` allows: [`eigenvector_reduced`] with that row, the 4×4 elimination
/// ([`null_vector::eigenvector_4x4`]) without one.
#[inline(always)]
pub(super) fn eigenvector(
    a: &Matrix4<f64>,
    row: Option<KinematicRow>,
    lambda: C64,
) -> Vector4<C64> {
    match row {
        Some(KinematicRow::Pitch) => eigenvector_reduced::<2, 3>(a, lambda),
        Some(KinematicRow::Roll) => eigenvector_reduced::<1, 2>(a, lambda),
        None => null_vector::eigenvector_4x4(a, lambda),
    }
}

/// The eigenvector for a matrix with the kinematic row `(I, J)`: that row of (A − λI) v = 0
/// reads −λ v_I + a_IJ v_J = 0, so v_J = (λ/a_IJ) v_I exactly (no division by λ, which may be
/// 0). Substituted into the other three rows, column J folds into column I: B = the rows r ≠ I
/// and columns c ≠ J of A − λI, with B_rI = a_rI + (A − λI)_rJ λ/a_IJ. The null vector of the
/// singular 3×3 B ([`null_vector::null_vector3`], the cross product of two rows well apart) gives
/// v_c (c ≠ J), and v_J follows. Real arithmetic for a real λ. `I`, `J` are constants so that
/// every index below is one.
fn eigenvector_reduced<const I: usize, const J: usize>(
    a: &Matrix4<f64>,
    lambda: C64,
) -> Vector4<C64> {
    if lambda.im == 0.0 {
        normalise_real(reduced_null_vector::<f64, I, J>(a, lambda.re))
    } else {
        normalise(Vector4::from(reduced_null_vector::<C64, I, J>(a, lambda)))
    }
}

/// The null vector of A − λI of [`eigenvector_reduced`], not normalised.
#[inline(always)]
fn reduced_null_vector<T: Field, const I: usize, const J: usize>(
    a: &Matrix4<f64>,
    lambda: T,
) -> [T; 4] {
    // rows[k], cols[k]: the row and column of A that the reduced row/column k stands for.
    let (rows, cols) = (other_indices(I), other_indices(J));
    // The column of B that unknown v_I occupies.
    let column_i = if I < J { I } else { I - 1 };
    // v_J = (λ/a_IJ) v_I.
    let lambda_over_aij = lambda * (1.0 / a[(I, J)]);
    let entry = |r: usize, c: usize| {
        let x = T::real(a[(r, c)]);
        if r == c { x - lambda } else { x }
    };
    let mut b = [[T::ZERO; 3]; 3];
    for (row, &r) in b.iter_mut().zip(&rows) {
        for (x, &c) in row.iter_mut().zip(&cols) {
            *x = entry(r, c);
        }
        row[column_i] = row[column_i] + entry(r, J) * lambda_over_aij;
    }
    let w = null_vector::null_vector3(b);
    let mut v = [T::ZERO; 4];
    for (m, &c) in cols.iter().enumerate() {
        v[c] = w[m];
    }
    v[J] = lambda_over_aij * w[column_i];
    v
}

#[cfg(test)]
mod tests {
    use super::super::EigenDecomposition;
    use super::*;

    /// Residual |A v − λ v| of an eigenpair relative to |A|·|v|: a backward-stable solver gives a
    /// few ulps times the condition; 1e-12 leaves room for it on these well-scaled matrices.
    const RESIDUAL: f64 = 1e-12;

    /// abs(A v − λ v) / (abs(A)·abs(v)) of one eigenpair.
    fn relative_residual(a: &Matrix4<f64>, lambda: C64, v: &Vector4<C64>) -> f64 {
        let r = a.map(|x| C64::new(x, 0.0)) * v - v * lambda;
        r.norm() / (a.norm() * v.norm())
    }

    /// A block matrix with a kinematic row (row 2 = [0, 0, 0, 1]) whose spectrum is known by
    /// hand: det(λI − A) = (λ + 1)(λ + 2)(λ² + 4), eigenvalues −1, −2, ±2j.
    fn block_matrix_with_kinematic_row() -> Matrix4<f64> {
        #[rustfmt::skip]
        let a = Matrix4::new(
            -1.0, 0.0,  0.0, 0.0,
             0.0,-2.0,  0.0, 1.0,
             0.0, 0.0,  0.0, 1.0,
             0.0, 0.0, -4.0, 0.0,
        );
        a
    }

    /// A dense matrix (no zero entry) to plant kinematic rows in.
    #[rustfmt::skip]
    const DENSE: Matrix4<f64> = Matrix4::new(
        -0.5, 3.0, 0.7,  0.1,
        -3.0,-0.5, 0.2,  1.3,
         0.4,-1.1,-2.0,  1.0,
         2.2, 0.6,-0.9,  0.3,
    );

    #[test]
    fn kinematic_row_reduction_reproduces_a_hand_derived_eigenvector() {
        // Row 2 = [0, 0, 0, 1] (θ̇ = q-like), rows 2-3 a rotation: λ = ±2j; with λ = 2j,
        // v3 = λ v2 = 2j v2, v1 = v3/(λ + 2) and v0 = 0 (hand derivation): scaled to v3 = 1,
        // v = (0, (1 − j)/4, −j/2, 1). The other eigenvalues −1 (e0) and −2 (e1).
        let a = block_matrix_with_kinematic_row();
        let row = KinematicRow::of(&a);
        assert_eq!(row, Some(KinematicRow::Pitch));
        let v = eigenvector(&a, row, C64::new(0.0, 2.0));
        let want = Vector4::new(
            C64::new(0.0, 0.0),
            C64::new(0.25, -0.25),
            C64::new(0.0, -0.5),
            C64::new(1.0, 0.0),
        );
        assert!((v - want).norm() < 1e-15, "v = {v}");
        let e1 = eigenvector(&a, row, C64::new(-2.0, 0.0));
        assert!((e1 - Vector4::new(0.0, 1.0, 0.0, 0.0).map(C64::from)).norm() < 1e-15, "{e1}");
        let d = EigenDecomposition::new(&a).unwrap();
        assert_eq!(d.kinematic_row(), Some(KinematicRow::Pitch));
        for (l, v) in d.eigenvalues().iter().zip(&d.eigenvectors()) {
            assert!(relative_residual(&a, *l, v) < 1e-15, "λ = {l}");
        }
    }

    #[test]
    fn reduced_and_full_eigenvectors_agree_on_the_ce500_state_matrices() {
        let cruise =
            crate::aircraft::database::builtin("citation-500").unwrap().conditions[0].clone();
        let sym = crate::linear::symmetric(&cruise).unwrap();
        let asym = crate::linear::asymmetric(&cruise).unwrap();
        // Both the non-dimensional and the dimensional A of each motion have the kinematic row
        // exactly (θ̇ = (V/c̄) q: row 2; φ̇ = (2V/b) p: row 1), so the 3×3 route is taken.
        for (a, row) in [
            (sym.nondimensional.a, KinematicRow::Pitch),
            (sym.dimensional.a, KinematicRow::Pitch),
            (asym.nondimensional.a, KinematicRow::Roll),
            (asym.dimensional.a, KinematicRow::Roll),
        ] {
            let d = EigenDecomposition::new(&a).unwrap();
            assert_eq!(d.kinematic_row(), Some(row));
            for (&l, v) in d.eigenvalues().iter().zip(&d.eigenvectors()) {
                assert!(relative_residual(&a, l, v) < RESIDUAL, "λ = {l}");
                let full = null_vector::eigenvector_4x4(&a, l);
                assert!((v - full).norm() < 1e-12, "λ = {l}: {v} vs {full}");
            }
        }
    }

    #[test]
    fn generic_matrix_without_a_kinematic_row_takes_the_full_route() {
        // Dense (no zero entry): the 4×4 elimination; a near-miss of the structure (a 1e-300 in
        // row 2) likewise. Residuals as for any eigenpair.
        let mut near = DENSE;
        near.set_row(2, &nalgebra::RowVector4::new(0.0, 1e-300, 0.0, 1.0));
        for a in [DENSE, near] {
            let d = EigenDecomposition::new(&a).unwrap();
            assert_eq!(d.kinematic_row(), None);
            for (&l, v) in d.eigenvalues().iter().zip(&d.eigenvectors()) {
                assert!(relative_residual(&a, l, v) < RESIDUAL, "λ = {l}");
            }
        }
    }

    #[test]
    fn reduced_route_with_a_zero_and_a_real_eigenvalue() {
        // Row 1 = [0, 0, 2, 0] (φ̇ = (2V/b) p-like) and a zero column 1: λ = 0 with eigenvector
        // e1 (hand derivation: A e1 = 0); the division-free substitution v_2 = (λ/a_12) v_1
        // handles λ = 0. Block-triangular: the others are the eigenvalues −3 (a_00) and those of
        // [[−1, 0.5], [−0.5, −1]] in rows/columns 2-3: −1 ± 0.5j.
        #[rustfmt::skip]
        let a = Matrix4::new(
            -3.0, 0.0, 0.4, 0.2,
             0.0, 0.0, 2.0, 0.0,
             0.0, 0.0,-1.0, 0.5,
             0.0, 0.0,-0.5,-1.0,
        );
        let row = KinematicRow::of(&a);
        assert_eq!(row, Some(KinematicRow::Roll));
        let v = eigenvector(&a, row, C64::new(0.0, 0.0));
        assert!((v - Vector4::new(0.0, 1.0, 0.0, 0.0).map(C64::from)).norm() < 1e-15, "{v}");
        let d = EigenDecomposition::new(&a).unwrap();
        let has = |l: C64| d.eigenvalues().iter().any(|x| (x - l).norm() < 1e-12);
        assert!(has(C64::new(0.0, 0.0)) && has(C64::new(-3.0, 0.0)) && has(C64::new(-1.0, 0.5)));
        for (&l, v) in d.eigenvalues().iter().zip(&d.eigenvectors()) {
            assert!(relative_residual(&a, l, v) < RESIDUAL, "λ = {l}");
        }
    }

    #[test]
    fn characteristic_polynomial_of_a_kinematic_row_matrix_equals_the_generic_one() {
        // Hand check: the block matrix of the hand-derived eigenvector test, det(λI − A) =
        // (λ + 1)(λ + 2)(λ² + 4) = λ⁴ + 3λ³ + 6λ² + 12λ + 8.
        let a = block_matrix_with_kinematic_row();
        assert_eq!(characteristic_polynomial_reduced::<2, 3>(&a), [1.0, 3.0, 6.0, 12.0, 8.0]);
        // Dense otherwise (every other entry non-zero), both patterns: the generic minors.
        let close = |x: [f64; 5], y: [f64; 5]| x.iter().zip(&y).all(|(p, q)| (p - q).abs() < 1e-14);
        let generic = super::super::roots::characteristic_polynomial;
        let mut s = DENSE;
        s.set_row(2, &nalgebra::RowVector4::new(0.0, 0.0, 0.0, 1.7));
        assert_eq!(KinematicRow::of(&s), Some(KinematicRow::Pitch));
        assert_eq!(s[KinematicRow::Pitch.entry()], 1.7);
        let (k, g) = (characteristic_polynomial(&s, KinematicRow::of(&s)), generic(&s));
        assert!(close(k, g), "{k:?} vs {g:?}");
        let mut t = DENSE;
        t.set_row(1, &nalgebra::RowVector4::new(0.0, 0.0, 2.0, 0.0));
        assert_eq!(KinematicRow::of(&t), Some(KinematicRow::Roll));
        assert_eq!(t[KinematicRow::Roll.entry()], 2.0);
        let (k, g) = (characteristic_polynomial(&t, KinematicRow::of(&t)), generic(&t));
        assert!(close(k, g), "{k:?} vs {g:?}");
    }
}
