//! Eigenvalues and eigenvectors of the 4×4 state matrices (notes ch. 10-11; app. C-2 "Root
//! finding" and C-3 "Eigenvalue computation").
//!
//! For the free motion Dx = A_nd x (D = Dc or Db) a solution x = v e^{λ s} has
//! (A_nd − λI) v = 0: λ is a non-dimensional eigenvalue (λc = λ c̄/V or λb = λ b/V) and v the
//! eigenvector. In seconds, ẋ = A x with A = (V/l) A_nd: the same eigenvectors and
//! λ [1/s] = λ_nd · V/l (l = c̄ or b). λ = ξ + jη: ξ < 0 is a decaying motion, η ≠ 0 an
//! oscillation.
//!
//! Two types, one per job: [`EigenDecomposition`] (eigenvalues and eigenvectors, every pair
//! checked against the matrix) and [`Spectrum`] (eigenvalues only). Each has `new` (the fast
//! path, falling back to Schur) and `via_schur` (the library route only, the cross-check).
//!
//! # What [`EigenDecomposition::new`] does, in order
//!
//! 1. **Finite entries.** A NaN or infinite entry is [`EigenError::NonFinite`].
//! 2. **Kinematic row** ([`KinematicRow::of`], exact test). The notes' state matrices have one:
//!    row 2 = [0, 0, 0, a_23] (θ̇ = (V/c̄) q) or row 1 = [0, 0, a_12, 0] (φ̇ = (2V/b) p). It
//!    makes steps 3 and 6 cheaper; any other matrix takes the generic 4×4 route.
//! 3. **Characteristic polynomial** det(λI − A) = λ⁴ + c3 λ³ + c2 λ² + c1 λ + c0 from the
//!    principal minors: c3 = −tr A, c2 = Σ 2×2, c1 = −Σ 3×3, c0 = det A (Laplace expansion
//!    along rows 0-1, or along the kinematic row, whose zeros drop most minors).
//! 4. **Ferrari, then Newton.** The quartic's closed-form roots (Ferrari's method: depressed
//!    quartic, largest real root of the resolvent cubic by Cardano or the trigonometric form,
//!    two real quadratics solved without cancellation; imaginary parts within 1e-9·abs(λ)max
//!    count as real), each distinct root (a real one, or a pair's η > 0 member) then polished
//!    by Newton's method on the quartic (at most 8 steps, to a step below 8ε·abs(λ)). This
//!    route is declined when the depressed quartic y⁴ + P y² + Q y + R has Q = 0 (biquadratic),
//!    the resolvent root is not positive, a value is not finite, Newton does not converge, a
//!    complex root ends within 1e-9·abs(λ)max of the real axis (or crosses it), or two roots
//!    lie within 1e-6·abs(λ)max of each other (nearly repeated).
//! 5. **Aberth–Ehrlich**, where step 4 declined: the simultaneous iteration on all four roots,
//!    started from Ferrari's values (or a circle of radius abs(c0)^{1/4}), at most 60 sweeps,
//!    converged when every correction is below 4ε·abs(λ). Its roots are then paired: imaginary
//!    parts within 1e-9·abs(λ)max count as real, the rest must form conjugate pairs to
//!    1e-6·abs(λ). Divergence, no convergence (a repeated root converges only linearly) or
//!    roots that do not pair up send the matrix to step 7.
//! 6. **Eigenvectors**, one null vector of A − λI per eigenvalue (real arithmetic for a real λ,
//!    complex otherwise; one per conjugate pair, the other member its conjugate), by Gaussian
//!    elimination with complete pivoting, the smallest pivot being the one λ makes zero. With a
//!    kinematic row (I, J), that row gives v_J = (λ/a_IJ) v_I and leaves a singular 3×3, whose
//!    null vector is the cross product of its first two rows when they are well apart (at
//!    least 14.5° from parallel), else the largest of the cross products of two of its rows.
//!    Each vector is scaled so that its largest component is exactly 1. **Residual check**:
//!    every eigenpair must satisfy abs(A v − λ v) ≤ [`RESIDUAL_CHECK`]·abs(A)·abs(v) (Frobenius
//!    and Euclidean norms), the normwise backward error of the pair; a backward-stable result
//!    has about 1e-15, a root off by one part in 1e9 already fails. Any failure goes to step 7.
//! 7. **Schur fallback**: nalgebra's real Schur form of the fixed-size `Matrix4` (Hessenberg
//!    reduction and Francis double-shift QR, deflation tolerance ε, at most 1000 sweeps so that
//!    a pathological matrix is [`EigenError::NoConvergence`], not a hang), its eigenvalues'
//!    pairs made exact, then eigenvectors as in step 6 (without the residual check: there is
//!    no further route).
//!
//! [`Spectrum::new`] runs steps 1-5 and falls back to step 7's eigenvalues; it has no
//! eigenvectors and so no residual check. [`EigenDecomposition::route`] and
//! [`Spectrum::route`] tell which of steps 4, 5 or 7 gave the eigenvalues.
//!
//! Ordering: conjugate pairs are exact, the member with η > 0 first, each pair before the real
//! eigenvalues on the fast path; the Schur route keeps nalgebra's order. Nothing downstream
//! relies on the order ([`super::identify`] uses the eigenvalues and the eigenvector content).
//!
//! Sources: Ferrari's method and Cardano's formula (G. Cardano, *Ars Magna*, 1545; the
//! resolvent-cubic form as in any algebra text); O. Aberth, "Iteration methods for finding all
//! zeros of a polynomial simultaneously", *Math. Comp.* 27 (1973), and L. W. Ehrlich, "A
//! modified Newton method for polynomials", *Comm. ACM* 10 (1967); J. G. F. Francis, "The QR
//! transformation", *Comput. J.* 4 (1961-62), via nalgebra's `Schur`; Gaussian elimination with
//! complete pivoting and the residual as backward error of an eigenpair: G. H. Golub and
//! C. F. Van Loan, *Matrix Computations*.
//!
//! Files: `roots.rs` (steps 3-5, the polynomial and its roots), `kinematic.rs` (steps 2, 3 and
//! 6 for a matrix with a kinematic row), `null_vector.rs` (step 6, the eliminations),
//! `schur.rs` (step 7); this file holds the public types and runs the steps in order.

mod kinematic;
mod null_vector;
mod roots;
mod schur;

pub use kinematic::KinematicRow;

use nalgebra::{Complex, Matrix4, Vector4};

/// Complex number type of the eigenvalues and eigenvector components.
pub type C64 = Complex<f64>;

/// Relative eigenpair residual abs(A v − λ v)/(abs(A)·abs(v)) above which the fast path's root is
/// rejected in favour of the Schur route. A backward-stable result has a few ulps (1e-15); a
/// root off by one part in 1e9 already fails.
pub const RESIDUAL_CHECK: f64 = 1e-10;

/// One eigenvalue with its eigenvector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eigenpair {
    /// Eigenvalue λ = ξ + jη in 1/s (of the state matrix A in seconds).
    #[doc(alias = "λ")]
    pub lambda: C64,
    /// Non-dimensional eigenvalue λc = λ c̄/V (symmetric) or λb = λ b/V (asymmetric).
    #[doc(alias = "λc")]
    #[doc(alias = "λb")]
    pub lambda_nondim: C64,
    /// Eigenvector v (A v = λ v), in the motion's state order, scaled so that the component of
    /// largest modulus is exactly 1.
    pub vector: Vector4<C64>,
}

/// The eigenvalue computation failed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum EigenError {
    /// The state matrix has a NaN or infinite entry.
    #[error("the state matrix has a non-finite entry at row {row}, column {column}")]
    NonFinite {
        /// Row (0-based).
        row: usize,
        /// Column (0-based).
        column: usize,
    },
    /// The Schur decomposition did not converge.
    #[error("the Schur decomposition of the state matrix did not converge")]
    NoConvergence,
}

/// Which route gave the eigenvalues (see the [module documentation](self), steps 4, 5 and 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Route {
    /// Roots of the characteristic polynomial: Ferrari's closed form polished by Newton's
    /// method (step 4, the usual case).
    FerrariNewton,
    /// Roots of the characteristic polynomial by the Aberth–Ehrlich iteration (step 5: nearly
    /// repeated roots, or Q = 0 in the depressed quartic).
    Aberth,
    /// nalgebra's real Schur decomposition (step 7: the polynomial routes failed, a root failed
    /// its residual check, or the `via_schur` constructor was called).
    Schur,
}

/// The eigenvalues and eigenvectors of a real 4×4 matrix A, each pair checked against A (nalgebra
/// style: `EigenDecomposition::new(&a)?.eigenvalues()`).
///
/// The eigenvalues are in the inverse of A's time unit: non-dimensional (λc, λb) for A_nd, 1/s
/// for the dimensional A; [`EigenDecomposition::eigenpairs`] gives both for A_nd.
///
/// ```
/// # use nalgebra::{Matrix4, Vector4};
/// # use phugoid::modes::eigen::{C64, EigenDecomposition, Route};
/// // Block-diagonal: −1, −2 and the block [[−1, 4], [−1, −1]], whose eigenvalues are
/// // −1 ± 2j ((1 + λ)² + 4 = 0); for −1 + 2j its first row, −2j v2 + 4 v3 = 0, gives
/// // v3 = (j/2) v2: the eigenvector (0, 0, 1, j/2) (hand derivation).
/// #[rustfmt::skip]
/// let a = Matrix4::new(
///     -1.0, 0.0,  0.0, 0.0,
///      0.0,-2.0,  0.0, 0.0,
///      0.0, 0.0, -1.0, 4.0,
///      0.0, 0.0, -1.0,-1.0,
/// );
/// let d = EigenDecomposition::new(&a)?;
/// assert_eq!(d.route(), Route::FerrariNewton);
/// let k = d.eigenvalues().iter().position(|l| l.im > 0.0).unwrap();
/// assert!((d.eigenvalues()[k] - C64::new(-1.0, 2.0)).norm() < 1e-12);
/// let (zero, one) = (C64::new(0.0, 0.0), C64::new(1.0, 0.0));
/// let want = Vector4::new(zero, zero, one, C64::new(0.0, 0.5));
/// assert!((d.eigenvectors()[k] - want).norm() < 1e-12);
/// # Ok::<(), phugoid::modes::EigenError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EigenDecomposition {
    eigenvalues: [C64; 4],
    eigenvectors: [Vector4<C64>; 4],
    route: Route,
    kinematic_row: Option<KinematicRow>,
}

impl EigenDecomposition {
    /// Decompose `a`: the fast path (roots of the characteristic polynomial, every eigenpair
    /// checked against `a`), the Schur route where a check fails; see the
    /// [module documentation](self) for the steps and tolerances.
    ///
    /// # Errors
    /// [`EigenError::NonFinite`] for a NaN or infinite entry; [`EigenError::NoConvergence`] if
    /// the fast path fails and the Schur decomposition does not converge.
    #[inline]
    pub fn new(a: &Matrix4<f64>) -> Result<Self, EigenError> {
        let mut d = Self::unset();
        d.decompose(a)?;
        Ok(d)
    }

    /// A decomposition to be overwritten by [`EigenDecomposition::decompose`]: zeros, stored
    /// as such (a `const` of the same value is copied from memory, a `memcpy` call).
    #[inline]
    pub(crate) fn unset() -> Self {
        Self {
            eigenvalues: [C64::ZERO; 4],
            eigenvectors: [Vector4::zeros(); 4],
            route: Route::Schur,
            kinematic_row: None,
        }
    }

    /// [`EigenDecomposition::new`] of `a` written into `self`, every field replaced on `Ok`
    /// (on `Err`, `self` is partly overwritten): the eigenvectors are computed where they are
    /// kept, not moved there (256 bytes, a `memcpy` call, twice per sweep row).
    ///
    /// # Errors
    /// As [`EigenDecomposition::new`].
    #[inline]
    pub(crate) fn decompose(&mut self, a: &Matrix4<f64>) -> Result<(), EigenError> {
        check_finite(a)?;
        let row = KinematicRow::of(a);
        if let Some((eigenvalues, route)) = polynomial_eigenvalues(a, row) {
            self.eigenvalues = eigenvalues;
            if eigenvectors(a, row, &self.eigenvalues, true, &mut self.eigenvectors) {
                (self.route, self.kinematic_row) = (route, row);
                return Ok(());
            }
        }
        *self = Self::schur_with(a, row)?;
        Ok(())
    }

    /// Decompose `a` with the eigenvalues from nalgebra's Schur decomposition only (the library
    /// route, the cross-check of the fast path), eigenvectors as in [`EigenDecomposition::new`]
    /// without the residual check.
    ///
    /// # Errors
    /// As [`EigenDecomposition::new`].
    pub fn via_schur(a: &Matrix4<f64>) -> Result<Self, EigenError> {
        check_finite(a)?;
        Self::schur_with(a, KinematicRow::of(a))
    }

    /// The Schur route for a finite `a` with its kinematic row at hand.
    fn schur_with(a: &Matrix4<f64>, row: Option<KinematicRow>) -> Result<Self, EigenError> {
        let mut d =
            Self { eigenvalues: schur::eigenvalues(a)?, kinematic_row: row, ..Self::unset() };
        if !eigenvectors(a, row, &d.eigenvalues, false, &mut d.eigenvectors) {
            return Err(EigenError::NoConvergence);
        }
        Ok(d)
    }

    /// The four eigenvalues λ = ξ + jη (in the inverse of A's time unit), conjugate pairs exact
    /// with η > 0 first.
    pub fn eigenvalues(&self) -> [C64; 4] {
        self.eigenvalues
    }

    /// The eigenvectors, `eigenvectors()[k]` that of `eigenvalues()[k]`, in A's state order,
    /// each scaled so that its largest component is exactly 1; the vectors of a conjugate pair
    /// are conjugate.
    pub fn eigenvectors(&self) -> [Vector4<C64>; 4] {
        self.eigenvectors
    }

    /// The eigenpairs of a non-dimensional A_nd with the eigenvalues also in 1/s:
    /// λ = λ_nd / `time_scale_s`, the time scale c̄/V (symmetric) or b/V (asymmetric) in s.
    #[inline]
    pub fn eigenpairs(&self, time_scale_s: f64) -> [Eigenpair; 4] {
        let lambda = self.eigenvalues_per_second(time_scale_s);
        std::array::from_fn(|k| Eigenpair {
            lambda: lambda[k],
            lambda_nondim: self.eigenvalues[k],
            vector: self.eigenvectors[k],
        })
    }

    /// The eigenvalues of a non-dimensional A_nd in 1/s, λ = λ_nd / `time_scale_s`: those of
    /// [`EigenDecomposition::eigenpairs`], without building the pairs.
    #[inline]
    pub(crate) fn eigenvalues_per_second(&self, time_scale_s: f64) -> [C64; 4] {
        // V/l once: eight divisions would be the slowest instructions of a sweep row.
        let per_second = 1.0 / time_scale_s;
        self.eigenvalues.map(|l| l * per_second)
    }

    /// The eigenvalues and the eigenvectors where they lie (what identification reads), not
    /// copied out as [`EigenDecomposition::eigenvalues`] and
    /// [`EigenDecomposition::eigenvectors`] copy them.
    #[inline]
    pub(crate) fn parts(&self) -> (&[C64; 4], &[Vector4<C64>; 4]) {
        (&self.eigenvalues, &self.eigenvectors)
    }

    /// Which route gave the eigenvalues.
    pub fn route(&self) -> Route {
        self.route
    }

    /// The kinematic row the eigenvectors (and, on the fast path, the characteristic
    /// polynomial) were computed with; `None` where the generic 4×4 route was taken.
    pub fn kinematic_row(&self) -> Option<KinematicRow> {
        self.kinematic_row
    }
}

/// The four eigenvalues of a real 4×4 matrix A, without eigenvectors (nalgebra style:
/// `Spectrum::new(&a)?.eigenvalues()`).
///
/// ```
/// # use nalgebra::Matrix4;
/// # use phugoid::modes::eigen::{C64, Spectrum};
/// // Block-diagonal: eigenvalues −1, −2 and −1 ± 2j (hand derivation).
/// #[rustfmt::skip]
/// let a = Matrix4::new(
///     -1.0, 0.0,  0.0, 0.0,
///      0.0,-2.0,  0.0, 0.0,
///      0.0, 0.0, -1.0, 2.0,
///      0.0, 0.0, -2.0,-1.0,
/// );
/// let fast = Spectrum::new(&a).unwrap().eigenvalues();
/// let schur = Spectrum::via_schur(&a).unwrap().eigenvalues();
/// for l in [fast, schur] {
///     assert!(l.iter().any(|z| (z - C64::new(-1.0, 2.0)).norm() < 1e-12));
/// }
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spectrum {
    eigenvalues: [C64; 4],
    route: Route,
}

impl Spectrum {
    /// The eigenvalues of `a` (in the inverse of its time unit) by the fast path, steps 1-5 of
    /// the [module documentation](self), falling back to the Schur route when the iterations do
    /// not converge. Unlike [`EigenDecomposition::new`] the roots are not checked against `a`
    /// (that needs the eigenvectors).
    ///
    /// # Errors
    /// As [`EigenDecomposition::new`].
    #[inline]
    pub fn new(a: &Matrix4<f64>) -> Result<Self, EigenError> {
        check_finite(a)?;
        match polynomial_eigenvalues(a, KinematicRow::of(a)) {
            Some((eigenvalues, route)) => Ok(Self { eigenvalues, route }),
            None => Ok(Self { eigenvalues: schur::eigenvalues(a)?, route: Route::Schur }),
        }
    }

    /// The eigenvalues of `a` from nalgebra's real Schur decomposition only (the library route,
    /// the cross-check of the fast path).
    ///
    /// # Errors
    /// As [`EigenDecomposition::new`].
    pub fn via_schur(a: &Matrix4<f64>) -> Result<Self, EigenError> {
        check_finite(a)?;
        Ok(Self { eigenvalues: schur::eigenvalues(a)?, route: Route::Schur })
    }

    /// The four eigenvalues λ = ξ + jη (in the inverse of A's time unit), conjugate pairs exact
    /// with η > 0 first.
    pub fn eigenvalues(&self) -> [C64; 4] {
        self.eigenvalues
    }

    /// Which route gave the eigenvalues.
    pub fn route(&self) -> Route {
        self.route
    }
}

/// Step 1: [`EigenError::NonFinite`] at the first NaN or infinite entry (row-major).
fn check_finite(a: &Matrix4<f64>) -> Result<(), EigenError> {
    // Fast test without a branch per entry (is_finite is a test of the exponent bits, and `&`
    // does not stop early, so the sixteen tests are independent): only a failure searches
    // for the entry. A sum of 0·x (NaN exactly for an infinite or NaN x) was one chain of
    // sixteen dependent additions.
    if a.iter().fold(true, |ok, x| ok & x.is_finite()) {
        return Ok(());
    }
    for row in 0..4 {
        for column in 0..4 {
            if !a[(row, column)].is_finite() {
                return Err(EigenError::NonFinite { row, column });
            }
        }
    }
    Ok(())
}

/// Steps 3-5: the characteristic polynomial of `a` (by its kinematic row `row`) and its roots;
/// `None` sends the caller to the Schur route.
#[inline(never)]
fn polynomial_eigenvalues(
    a: &Matrix4<f64>,
    row: Option<KinematicRow>,
) -> Option<([C64; 4], Route)> {
    roots::roots(&kinematic::characteristic_polynomial(a, row))
}

/// Step 6: the eigenvectors for eigenvalues `l` in canonical order (a pair's η > 0 member
/// first, its partner's vector the conjugate), with `a`'s kinematic row `row`, written into
/// `out`; with `residual_check`, `false` as soon as one fails [`RESIDUAL_CHECK`] (`out` then
/// partly written).
#[inline]
fn eigenvectors(
    a: &Matrix4<f64>,
    row: Option<KinematicRow>,
    l: &[C64; 4],
    residual_check: bool,
    out: &mut [Vector4<C64>; 4],
) -> bool {
    let a_norm2 = a.norm_squared();
    let mut k = 0;
    while k < 4 {
        let lambda = l[k];
        let vector = kinematic::eigenvector(a, row, lambda);
        if residual_check && !residual_ok(a, a_norm2, lambda, &vector) {
            return false;
        }
        out[k] = vector;
        if lambda.im > 0.0 && k + 1 < 4 && l[k + 1] == lambda.conj() {
            out[k + 1] = vector.map(|x| x.conj());
            k += 2;
        } else {
            k += 1;
        }
    }
    true
}

/// Whether abs(A v − λ v) ≤ [`RESIDUAL_CHECK`]·abs(A)·abs(v), with abs(A)² given; compared in
/// squares (no square root, no division). A NaN residual fails.
fn residual_ok(a: &Matrix4<f64>, a_norm2: f64, lambda: C64, v: &Vector4<C64>) -> bool {
    if lambda.im == 0.0 && v.iter().all(|x| x.im == 0.0) {
        // A real pair (the null vector of a real λ is real): the same sums in real arithmetic.
        let mut r2 = 0.0;
        for i in 0..4 {
            let mut s = -lambda.re * v[i].re;
            for j in 0..4 {
                s += v[j].re * a[(i, j)];
            }
            r2 += s * s;
        }
        let v2: f64 = v.iter().map(|x| x.re * x.re).sum();
        return r2 <= RESIDUAL_CHECK * RESIDUAL_CHECK * a_norm2 * v2;
    }
    let mut r2 = 0.0;
    for i in 0..4 {
        let mut s = -lambda * v[i];
        for j in 0..4 {
            s += v[j] * a[(i, j)];
        }
        r2 += s.norm_sqr();
    }
    r2 <= RESIDUAL_CHECK * RESIDUAL_CHECK * a_norm2 * v.norm_squared()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Residual |A v − λ v| of an eigenpair relative to |A|·|v|: a backward-stable solver gives a
    /// few ulps times the condition; 1e-12 leaves room for it on these well-scaled matrices.
    const RESIDUAL: f64 = 1e-12;

    /// A rotation block, a coupling and two real roots: λ = −0.5 ± 3j (the block
    /// [[−0.5, 3], [−3, −0.5]], hand derivation), −2 and 0.3 (block-triangular diagonal).
    #[rustfmt::skip]
    const ROTATION_AND_REAL: Matrix4<f64> = Matrix4::new(
        -0.5, 3.0, 0.0,  0.1,
        -3.0,-0.5, 0.2,  0.0,
         0.0, 0.0,-2.0,  1.0,
         0.0, 0.0, 0.0,  0.3,
    );

    #[test]
    fn eigenvectors_satisfy_a_v_equals_lambda_v_for_a_rotation_and_a_real_root() {
        let a = ROTATION_AND_REAL;
        let d = EigenDecomposition::new(&a).unwrap();
        assert_eq!(d.route(), Route::FerrariNewton);
        let ac = a.map(|x| C64::new(x, 0.0));
        for (l, v) in d.eigenvalues().into_iter().zip(d.eigenvectors()) {
            let r = (ac * v - v * l).norm();
            assert!(r <= RESIDUAL * a.norm(), "λ = {l}: residual {r:e}");
        }
        assert!(d.eigenvalues().iter().any(|l| (l - C64::new(-0.5, 3.0)).norm() < 1e-12));
        // Eigenpairs: λ in 1/s is λ_nd over the time scale; the vectors are the same.
        let pairs = d.eigenpairs(0.25);
        for (p, l) in pairs.iter().zip(d.eigenvalues()) {
            assert_eq!(p.lambda_nondim, l);
            assert!((p.lambda - 4.0 * l).norm() <= 1e-15 * l.norm());
        }
    }

    #[test]
    fn fast_path_agrees_with_the_schur_route_and_handles_a_repeated_root() {
        let a = ROTATION_AND_REAL;
        let (fast, lib) = (Spectrum::new(&a).unwrap(), Spectrum::via_schur(&a).unwrap());
        assert_eq!((fast.route(), lib.route()), (Route::FerrariNewton, Route::Schur));
        let (mut fast, mut lib) = (fast.eigenvalues(), lib.eigenvalues());
        let key = |x: &C64, y: &C64| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im));
        fast.sort_by(key);
        lib.sort_by(key);
        for (f, l) in fast.iter().zip(&lib) {
            assert!((f - l).norm() < 1e-13, "fast {f} vs Schur {l}");
        }
        // The decomposition's eigenvalues are the spectrum's; via_schur's eigenvectors pass the
        // same residual test.
        assert_eq!(
            EigenDecomposition::new(&a).unwrap().eigenvalues(),
            Spectrum::new(&a).unwrap().eigenvalues()
        );
        let s = EigenDecomposition::via_schur(&a).unwrap();
        let ac = a.map(|x| C64::new(x, 0.0));
        for (l, v) in s.eigenvalues().into_iter().zip(s.eigenvectors()) {
            assert!((ac * v - v * l).norm() <= RESIDUAL * a.norm(), "Schur λ = {l}");
        }
        // diag(−1, −1, −1, −1) + a nilpotent part: a fourfold root; the result must still be −1.
        let mut j = -Matrix4::<f64>::identity();
        j[(0, 1)] = 1.0;
        // Ferrari declines (Q = 0) and Aberth cannot meet its 4ε test on a fourfold root: Schur.
        let d = EigenDecomposition::new(&j).unwrap();
        assert_eq!(d.route(), Route::Schur);
        assert!(d.eigenvalues().iter().all(|l| (l - C64::new(-1.0, 0.0)).norm() < 1e-3));
    }

    #[test]
    fn decompose_replaces_every_field_of_a_reused_decomposition() {
        // A fast-path result with a kinematic row, then a matrix of the Schur route without
        // one (a fourfold root, as above), then the first again: each time the same as a fresh
        // `new`, whatever the decomposition held before.
        #[rustfmt::skip]
        let kinematic = Matrix4::new(
            -1.0, 0.5, 0.0,  0.2,
             0.3,-2.0, 0.1,  1.0,
             0.0, 0.0, 0.0,  1.0,
             0.1, 0.4, 0.0, -3.0,
        );
        let mut fourfold = -Matrix4::<f64>::identity();
        fourfold[(0, 1)] = 1.0;
        let mut d = EigenDecomposition::unset();
        for a in [kinematic, fourfold, kinematic] {
            d.decompose(&a).unwrap();
            assert_eq!(d, EigenDecomposition::new(&a).unwrap());
        }
        d.decompose(&fourfold).unwrap();
        assert_eq!((d.route(), d.kinematic_row()), (Route::Schur, None));
        d.decompose(&kinematic).unwrap();
        assert_eq!(d.route(), Route::FerrariNewton);
        assert!(d.kinematic_row().is_some());
    }

    #[test]
    fn non_finite_matrix_is_an_error_not_a_hang() {
        let mut a = Matrix4::identity();
        a[(2, 1)] = f64::NAN;
        let nan = EigenError::NonFinite { row: 2, column: 1 };
        assert_eq!(Spectrum::new(&a).unwrap_err(), nan);
        assert_eq!(Spectrum::via_schur(&a).unwrap_err(), nan);
        a[(2, 1)] = 0.0;
        a[(0, 3)] = f64::INFINITY;
        let inf = EigenError::NonFinite { row: 0, column: 3 };
        assert_eq!(EigenDecomposition::new(&a).unwrap_err(), inf);
        assert_eq!(EigenDecomposition::via_schur(&a).unwrap_err(), inf);
    }
}
