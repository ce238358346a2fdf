//! Eigenvectors as null vectors of A − λI: for any 4×4 matrix ([`eigenvector_4x4`]) by Gaussian
//! elimination with complete pivoting, where after N − 1 pivot steps the remaining pivot is the
//! one that λ makes (nearly) zero, so the null vector follows by back substitution with that
//! unknown set to 1; for the 3×3 problem of a matrix with a kinematic row ([`null_vector3`],
//! called from [`super::kinematic`]) as the cross product of two of its rows well apart. Real
//! arithmetic for a real λ, complex otherwise. The result is then scaled by [`normalise`] (or
//! [`normalise_real`]) so that its largest component is exactly 1.

use super::C64;
use nalgebra::{Matrix4, Vector4};

/// The field arithmetic the eliminations need, for real (`f64`) and complex ([`C64`]) matrices:
/// the real route of a real λ and the complex route of a complex one share one code.
pub(super) trait Field:
    Copy
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Mul<f64, Output = Self>
    + std::ops::Neg<Output = Self>
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// The real number x in this field.
    fn real(x: f64) -> Self;
    /// The squared modulus abs(x)².
    fn abs2(self) -> f64;
    /// The complex conjugate (the identity for a real number).
    fn conj(self) -> Self;
}

impl Field for f64 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    #[inline(always)]
    fn real(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn abs2(self) -> f64 {
        self * self
    }
    #[inline(always)]
    fn conj(self) -> Self {
        self
    }
}

impl Field for C64 {
    const ZERO: Self = C64::new(0.0, 0.0);
    const ONE: Self = C64::new(1.0, 0.0);
    #[inline(always)]
    fn real(x: f64) -> Self {
        C64::new(x, 0.0)
    }
    #[inline(always)]
    fn abs2(self) -> f64 {
        self.norm_sqr()
    }
    #[inline(always)]
    fn conj(self) -> Self {
        C64::new(self.re, -self.im)
    }
}

/// The eigenvector of any 4×4 `a` for the eigenvalue `lambda`: the null vector of A − λI by the
/// 4×4 elimination ([`null_vector_real`] for a real λ, [`null_vector_complex`] otherwise),
/// scaled by [`normalise`]. For a repeated eigenvalue with two independent eigenvectors one of
/// them is returned.
pub(super) fn eigenvector_4x4(a: &Matrix4<f64>, lambda: C64) -> Vector4<C64> {
    // Row-major copies of A − λI (real and imaginary parts apart: the elimination works on rows
    // and the imaginary part is zero off the diagonal).
    let mut re = [[0.0; 4]; 4];
    for (i, row) in re.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = a[(i, j)];
        }
        row[i] -= lambda.re;
    }
    if lambda.im == 0.0 {
        normalise_real(null_vector_real(re))
    } else {
        let mut im = [[0.0; 4]; 4];
        for (i, row) in im.iter_mut().enumerate() {
            row[i] = -lambda.im;
        }
        let (vr, vi) = null_vector_complex(re, im);
        normalise(Vector4::from_fn(|i, _| C64::new(vr[i], vi[i])))
    }
}

/// Scale so that the component of largest modulus is exactly 1 + 0j (the first of equal ones).
pub(super) fn normalise(v: Vector4<C64>) -> Vector4<C64> {
    let (mut big, mut big2) = (0, v[0].norm_sqr());
    for i in 1..4 {
        let n2 = v[i].norm_sqr();
        if n2 > big2 {
            (big, big2) = (i, n2);
        }
    }
    // 1/v[big] = conj(v[big])/abs(v[big])², abs(v[big])² at hand: one division.
    let s = v[big].conj() * (1.0 / big2);
    let mut out = v.map(|x| x * s);
    out[big] = C64::new(1.0, 0.0);
    out
}

/// [`normalise`] of a real null vector (a real λ's), in real arithmetic: divided by its
/// component of largest magnitude, which becomes exactly 1.
pub(super) fn normalise_real(v: [f64; 4]) -> Vector4<C64> {
    let mut big = 0;
    for i in 1..4 {
        if v[i].abs() > v[big].abs() {
            big = i;
        }
    }
    let s = 1.0 / v[big];
    let mut out = Vector4::from_fn(|i, _| C64::new(v[i] * s, 0.0));
    out[big] = C64::new(1.0, 0.0);
    out
}

/// Of two rows r_i, r_j of [`null_vector3`], r_i × r_j is taken without looking at the other
/// pairs when abs(r_i × r_j)² ≥ APART · abs(r_i)² abs(r_j)² (for real rows: when they are at
/// least 14.5° from parallel). The rounding error of r_i × r_j relative to its size grows as
/// 1/sin of that angle, so such a product is within 4 times the accuracy of the best pair's.
const APART: f64 = 1.0 / 16.0;

/// A null vector of a (numerically) singular 3×3 matrix (rows of `m`): the cross product of
/// two of its rows, r_i × r_j, which the bilinear products r_i·(r_i × r_j) and r_j·(r_i × r_j)
/// make orthogonal to both (for complex rows too: no conjugation), and so to the third row,
/// which a singular matrix of rank 2 has in their span. The product of the first two rows is
/// taken when they are well apart ([`APART`]), as they are in the notes' state matrices; else,
/// of the three pairs, the one with the largest cross product: its rows are the furthest from
/// parallel (the others may be nearly so, their product then mostly rounding). A matrix of
/// rank 1 (every cross product zero) has every row parallel to its largest row r: r × e_k is
/// orthogonal to it, for e_k the unit vector of r's smallest component (so that r × e_k ≠ 0); a
/// zero matrix gives e_2. Not normalised. No division, and no data-dependent index up to the
/// rank test: cheaper than the complete pivoting of [`null_vector_real`] at N = 3, whose pivot
/// positions are data-dependent indices (measured: bench/runs/2026-12-24-shared-2core). Taking
/// the first pair when it is well apart rather than always computing all three products:
/// 3.9 % less CPU per condition in the batch (seventh round there).
#[inline(always)]
pub(super) fn null_vector3<T: Field>(m: [[T; 3]; 3]) -> [T; 3] {
    let size = |v: &[T; 3]| v[0].abs2() + v[1].abs2() + v[2].abs2();
    let first = cross(&m[0], &m[1]);
    let n_first = size(&first);
    if n_first > 0.0 && n_first >= APART * size(&m[0]) * size(&m[1]) {
        return first;
    }
    let c = [first, cross(&m[0], &m[2]), cross(&m[1], &m[2])];
    let k = index_of_largest(c.map(|v| size(&v)));
    if size(&c[k]) > 0.0 {
        return c[k];
    }
    // Rank 1 or 0: the largest row, crossed with the unit vector of its smallest component.
    let largest = index_of_largest(m.map(|r| size(&r)));
    let r = m[largest];
    if size(&r) == 0.0 {
        return [T::ZERO, T::ZERO, T::ONE];
    }
    let mut e = [T::ZERO; 3];
    e[index_of_largest(r.map(|x| -x.abs2()))] = T::ONE;
    cross(&r, &e)
}

/// The index of the largest of three values, the first of equals.
#[inline(always)]
fn index_of_largest(x: [f64; 3]) -> usize {
    if x[0] >= x[1] && x[0] >= x[2] {
        0
    } else if x[1] >= x[2] {
        1
    } else {
        2
    }
}

/// The cross product a × b (bilinear, no conjugation).
#[inline(always)]
fn cross<T: Field>(a: &[T; 3], b: &[T; 3]) -> [T; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// A null vector of a (numerically) singular real N×N matrix (rows of `m`, N = 3 or 4) by
/// Gaussian elimination with complete pivoting: after N − 1 steps the remaining pivot is the one
/// made (nearly) zero; the null vector follows by back substitution with its last permuted
/// unknown set to 1. Should the matrix have rank k < N − 1, the remaining unknowns are free and
/// set to 0. Not normalised.
fn null_vector_real<const N: usize>(m: [[f64; N]; N]) -> [f64; N] {
    let mut e = RealElimination { m, col: std::array::from_fn(|k| k), inv: [0.0; N] };
    // One step per pivot, each with constant loop bounds (unrolled by the compiler).
    let _ = e.step::<0>() && e.step::<1>() && (N < 4 || e.step::<2>());
    let RealElimination { m, col, inv } = e;
    let mut y = [0.0; N];
    y[N - 1] = 1.0;
    for k in (0..N - 1).rev() {
        let mut s = 0.0;
        for c in k + 1..N {
            s += m[k][c] * y[c];
        }
        y[k] = -s * inv[k];
    }
    let mut v = [0.0; N];
    for k in 0..N {
        v[col[k]] = y[k];
    }
    v
}

/// The state of [`null_vector_real`]'s elimination: the matrix (rows), the column order and the
/// pivots' inverses (0 for a zero pivot: its unknown is free and set to 0; the last is unused).
struct RealElimination<const N: usize> {
    m: [[f64; N]; N],
    col: [usize; N],
    inv: [f64; N],
}

impl<const N: usize> RealElimination<N> {
    /// Pivot step K (complete pivoting over rows and columns K..N); false when the remaining
    /// block is zero (rank K).
    #[inline(always)]
    fn step<const K: usize>(&mut self) -> bool {
        let m = &mut self.m;
        // Branch-free search (selects, not jumps: the winner is unpredictable).
        let (mut at, mut best) = (N * K + K, -1.0);
        for (r, row) in m.iter().enumerate().skip(K) {
            for (c, x) in row.iter().enumerate().skip(K) {
                let better = x * x > best;
                at = if better { N * r + c } else { at };
                best = if better { x * x } else { best };
            }
        }
        let (pr, pc) = (at / N, at % N);
        m.swap(K, pr);
        for row in m.iter_mut() {
            row.swap(K, pc);
        }
        self.col.swap(K, pc);
        if best == 0.0 {
            return false;
        }
        let inv = 1.0 / m[K][K];
        self.inv[K] = inv;
        let pivot = m[K];
        for row in &mut m[K + 1..] {
            let f = row[K] * inv;
            for c in K + 1..N {
                row[c] -= f * pivot[c];
            }
        }
        true
    }
}

/// As [`null_vector_real`] for a complex matrix given by its real and imaginary parts; the
/// pivots' inverses are conj(p)/abs(p)², abs(p)² being the pivot search's measure.
fn null_vector_complex<const N: usize>(
    re: [[f64; N]; N],
    im: [[f64; N]; N],
) -> ([f64; N], [f64; N]) {
    let mut e =
        ComplexElimination { re, im, col: std::array::from_fn(|k| k), inv: [(0.0, 0.0); N] };
    // One step per pivot, each with constant loop bounds (unrolled by the compiler).
    let _ = e.step::<0>() && e.step::<1>() && (N < 4 || e.step::<2>());
    let ComplexElimination { re, im, col, inv } = e;
    let (mut yr, mut yi) = ([0.0; N], [0.0; N]);
    yr[N - 1] = 1.0;
    for k in (0..N - 1).rev() {
        let (mut sr, mut si) = (0.0, 0.0);
        for c in k + 1..N {
            sr += re[k][c] * yr[c] - im[k][c] * yi[c];
            si += re[k][c] * yi[c] + im[k][c] * yr[c];
        }
        let (ir, ii) = inv[k];
        yr[k] = -(sr * ir - si * ii);
        yi[k] = -(sr * ii + si * ir);
    }
    let (mut vr, mut vi) = ([0.0; N], [0.0; N]);
    for k in 0..N {
        vr[col[k]] = yr[k];
        vi[col[k]] = yi[k];
    }
    (vr, vi)
}

/// The state of [`null_vector_complex`]'s elimination: the matrix (rows), the column order and
/// the pivots' inverses (0 for a zero pivot: its unknown is free and set to 0; the last is
/// unused).
struct ComplexElimination<const N: usize> {
    re: [[f64; N]; N],
    im: [[f64; N]; N],
    col: [usize; N],
    inv: [(f64, f64); N],
}

impl<const N: usize> ComplexElimination<N> {
    /// Pivot step K (complete pivoting over rows and columns K..N); false when the remaining
    /// block is zero (rank K).
    #[inline(always)]
    fn step<const K: usize>(&mut self) -> bool {
        let (re, im) = (&mut self.re, &mut self.im);
        // Branch-free search (selects, not jumps: the winner is unpredictable).
        let (mut at, mut best) = (N * K + K, -1.0);
        for r in K..N {
            for c in K..N {
                let v = re[r][c] * re[r][c] + im[r][c] * im[r][c];
                let better = v > best;
                at = if better { N * r + c } else { at };
                best = if better { v } else { best };
            }
        }
        let (pr, pc) = (at / N, at % N);
        re.swap(K, pr);
        im.swap(K, pr);
        for r in 0..N {
            re[r].swap(K, pc);
            im[r].swap(K, pc);
        }
        self.col.swap(K, pc);
        if best == 0.0 {
            return false;
        }
        // 1/p = conj(p)/abs(p)², one division.
        let inv_best = 1.0 / best;
        let (ir, ii) = (re[K][K] * inv_best, -im[K][K] * inv_best);
        self.inv[K] = (ir, ii);
        let (pivot_re, pivot_im) = (re[K], im[K]);
        for r in K + 1..N {
            let (xr, xi) = (re[r][K], im[r][K]);
            let (fr, fi) = (xr * ir - xi * ii, xr * ii + xi * ir);
            for c in K + 1..N {
                re[r][c] -= fr * pivot_re[c] - fi * pivot_im[c];
                im[r][c] -= fr * pivot_im[c] + fi * pivot_re[c];
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvector_of_a_double_eigenvalue_with_two_free_unknowns() {
        // diag(−1, −1, −2, −3): A + I has rank 2; any vector in span(e0, e1) is an eigenvector.
        let a = Matrix4::from_diagonal(&Vector4::new(-1.0, -1.0, -2.0, -3.0));
        let v = eigenvector_4x4(&a, C64::new(-1.0, 0.0));
        assert_eq!(v[2], C64::new(0.0, 0.0));
        assert_eq!(v[3], C64::new(0.0, 0.0));
        assert!(v[0].norm() + v[1].norm() >= 1.0);
        // A complex pair with a rank-2 A − λI: two decoupled copies of the same rotation.
        #[rustfmt::skip]
        let b = Matrix4::new(
            0.0, 2.0, 0.0, 0.0,
           -2.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 2.0,
            0.0, 0.0,-2.0, 0.0,
        );
        let lambda = C64::new(0.0, 2.0);
        let v = eigenvector_4x4(&b, lambda);
        let r = b.map(|x| C64::new(x, 0.0)) * v - v * lambda;
        assert!(r.norm() < 1e-15 && v.norm() >= 1.0, "v = {v}, residual {}", r.norm());
    }

    #[test]
    fn three_by_three_null_vector_of_rank_two_one_and_zero_matrices() {
        // Rank 2: rows r0, r1 and r0 + 2 r1; null vector ∝ r0 × r1 = (1, −2, 1) for
        // r0 = (1, 2, 3), r1 = (4, 5, 6) (hand derivation).
        let m = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [9.0, 12.0, 15.0]];
        let v = null_vector3(m);
        let (k, want) = (v[0], [1.0, -2.0, 1.0]);
        assert!(v.iter().zip(want).all(|(x, w)| (x - k * w).abs() < 1e-14 * k.abs()), "{v:?}");
        // Rank 2 with the first two rows 8e-9 rad from parallel: their product is mostly
        // rounding (relative error about 1e-8), so the best pair is taken instead. The rows
        // r0 = (1, 1, 1), r1 = r0 + 1e-8 (2, 1, 0) and r2 = (1, 0, −1) are all orthogonal to
        // (1, −2, 1) (hand derivation).
        let near = [[1.0, 1.0, 1.0], [1.0 + 2e-8, 1.0 + 1e-8, 1.0], [1.0, 0.0, -1.0]];
        let v = null_vector3(near);
        let k = v[0];
        assert!(v.iter().zip(want).all(|(x, w)| (x - k * w).abs() < 1e-14 * k.abs()), "{v:?}");
        // Rank 1: the null space is a plane; the result lies in it and is not zero.
        let r = [C64::new(1.0, 1.0), C64::new(-2.0, 0.5), C64::new(0.0, 3.0)];
        let m1 = [r, r.map(|x| x * 2.0), r.map(|x| x * C64::new(0.0, -1.0))];
        let v = null_vector3(m1);
        let dot = |row: &[C64; 3]| row.iter().zip(&v).map(|(a, b)| a * b).sum::<C64>();
        assert!(m1.iter().all(|row| dot(row).norm() < 1e-14));
        assert!(v.iter().map(|x| x.norm()).fold(0.0, f64::max) >= 1.0);
        // Zero matrix: any vector; a unit one.
        assert_eq!(null_vector3([[0.0; 3]; 3]), [0.0, 0.0, 1.0]);
    }

    #[test]
    fn normalise_makes_the_largest_component_exactly_one() {
        // (1, 2j, −4, 0.5): the largest is −4; divided by it, (−1/4, −j/2, 1, −1/8).
        let v = Vector4::new(
            C64::new(1.0, 0.0),
            C64::new(0.0, 2.0),
            C64::new(-4.0, 0.0),
            C64::new(0.5, 0.0),
        );
        let want = Vector4::new(
            C64::new(-0.25, 0.0),
            C64::new(0.0, -0.5),
            C64::new(1.0, 0.0),
            C64::new(-0.125, 0.0),
        );
        assert_eq!(normalise(v), want);
        // The real route: (1, 2, −4, 0.5) divided by its largest, −4, is (−1/4, −1/2, 1, −1/8)
        // (every quotient exact in binary), the largest by magnitude whatever its sign.
        assert_eq!(
            normalise_real([1.0, 2.0, -4.0, 0.5]),
            Vector4::new(-0.25, -0.5, 1.0, -0.125).map(|x| C64::new(x, 0.0))
        );
        assert_eq!(
            normalise_real([0.5, -1.0, 0.25, 0.0]),
            Vector4::new(-0.5, 1.0, -0.25, -0.0).map(|x| C64::new(x, 0.0))
        );
    }
}
