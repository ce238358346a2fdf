//! The roots of the characteristic polynomial det(λI − A) = λ⁴ + c3 λ³ + c2 λ² + c1 λ + c0 (the
//! fast path of [`super::EigenDecomposition`]; notes app. C-2 "Root finding"), in the order they
//! are tried:
//!
//! 1. [`ferrari`]: the closed-form roots of the quartic (Ferrari's method, via the resolvent
//!    cubic solved by [`largest_real_cubic_root`]), in real arithmetic;
//! 2. [`newton_polished`]: each distinct root (the upper member of a pair, or a real root)
//!    polished by Newton's method on the quartic;
//! 3. where either fails (Q = 0 in the depressed quartic, nearly repeated roots, a complex root
//!    that lands on the real axis), [`aberth`]: the Aberth–Ehrlich simultaneous iteration,
//!    started from Ferrari's values, its roots paired by [`pair_up`].
//!
//! `None` from [`roots`] sends the caller to the Schur route.

use super::{C64, Route};
use nalgebra::Matrix4;

/// The most Newton steps per root from Ferrari's values (quadratic convergence: the notes'
/// matrices pass the step test after one or two).
const MAX_NEWTON_STEPS: usize = 8;

/// The most Aberth–Ehrlich sweeps; simple roots converge cubically in well under 20, a repeated
/// root converges only linearly and is handed to the Schur route.
const MAX_ABERTH_ITERATIONS: usize = 60;

/// Imaginary parts at most this fraction of the largest root's modulus count as rounding: such a
/// root is real (in [`ferrari_paired`] and [`pair_up`]), and a polished complex root that ends
/// this close to the real axis fails [`newton_polished`].
const REAL_AXIS: f64 = 1e-9;

/// Two roots closer than this fraction of the largest modulus count as one repeated root:
/// [`newton_polished`] hands them to [`aberth`], and [`pair_up`] requires a pair's members to be
/// conjugate to this (relative) distance.
const COINCIDENT: f64 = 1e-6;

/// Monic characteristic polynomial det(λI − A) = λ⁴ + c3 λ³ + c2 λ² + c1 λ + c0 as
/// [1, c3, c2, c1, c0]: c3 = −tr A, c2 = Σ principal 2×2 minors, c1 = −Σ principal 3×3 minors,
/// c0 = det A ([`determinant`]). For any 4×4 matrix; a matrix with a kinematic row has the
/// cheaper [`super::kinematic::characteristic_polynomial`].
pub(super) fn characteristic_polynomial(a: &Matrix4<f64>) -> [f64; 5] {
    let m2 = |i: usize, j: usize| a[(i, i)] * a[(j, j)] - a[(i, j)] * a[(j, i)];
    let minors2 = m2(0, 1) + m2(0, 2) + m2(0, 3) + m2(1, 2) + m2(1, 3) + m2(2, 3);
    let m3 = |i: usize, j: usize, k: usize| {
        a[(i, i)] * (a[(j, j)] * a[(k, k)] - a[(j, k)] * a[(k, j)])
            - a[(i, j)] * (a[(j, i)] * a[(k, k)] - a[(j, k)] * a[(k, i)])
            + a[(i, k)] * (a[(j, i)] * a[(k, j)] - a[(j, j)] * a[(k, i)])
    };
    let minors3 = m3(1, 2, 3) + m3(0, 2, 3) + m3(0, 1, 3) + m3(0, 1, 2);
    [1.0, -a.trace(), minors2, -minors3, determinant(a)]
}

/// det A by the Laplace expansion along rows 0 and 1: Σ ± (2×2 minor of rows 0-1, columns i j)
/// · (complementary minor of rows 2-3); a quarter of the work of nalgebra's LU for a 4×4.
fn determinant(a: &Matrix4<f64>) -> f64 {
    let top = |i: usize, j: usize| a[(0, i)] * a[(1, j)] - a[(0, j)] * a[(1, i)];
    let bottom = |i: usize, j: usize| a[(2, i)] * a[(3, j)] - a[(2, j)] * a[(3, i)];
    top(0, 1) * bottom(2, 3) - top(0, 2) * bottom(1, 3)
        + top(0, 3) * bottom(1, 2)
        + top(1, 2) * bottom(0, 3)
        - top(1, 3) * bottom(0, 2)
        + top(2, 3) * bottom(0, 1)
}

/// The four roots of the monic quartic `p` = [1, c3, c2, c1, c0], conjugate pairs exact (η > 0
/// first) and real roots exactly real, with the route that found them: Ferrari polished by
/// Newton, else Aberth–Ehrlich. `None` when neither converges or the roots do not pair up.
pub(super) fn roots(p: &[f64; 5]) -> Option<([C64; 4], Route)> {
    if let Some(z) = ferrari(p) {
        // One scale for the pairing and the polish (the paired roots differ from Ferrari's
        // only by imaginary parts below 1e-9 of it).
        let scale = largest_modulus(&z);
        if let Some(l) = newton_polished(p, ferrari_paired(z, scale), scale) {
            return Some((l, Route::FerrariNewton));
        }
    }
    Some((pair_up(aberth(p)?)?, Route::Aberth))
}

/// The largest modulus among `z` (the scale of the relative tests).
fn largest_modulus(z: &[C64; 4]) -> f64 {
    z.iter().fold(0.0f64, |m, x| m.max(x.norm_sqr())).sqrt()
}

/// Newton's method on the quartic `p` from `x`, to a step below 8ε·abs(x); `None` after
/// [`MAX_NEWTON_STEPS`], at a zero derivative off a root, or on a non-finite step.
fn newton(p: &[f64; 5], mut x: C64) -> Option<C64> {
    for _ in 0..MAX_NEWTON_STEPS {
        // Horner for p and p′ from the monic leading term: after it, v = x + c3 and d = 1
        // (what the first step from v = 1, d = 0 gives, exactly, for a finite x).
        let (mut v, mut d) = (C64::new(x.re + p[1], x.im), C64::new(1.0, 0.0));
        for &c in &p[2..] {
            d = d * x + v;
            v = v * x + c;
        }
        if d == C64::new(0.0, 0.0) {
            return if v == C64::new(0.0, 0.0) { Some(x) } else { None };
        }
        // v/d = v·conj(d)/abs(d)²: one division.
        let step = v * d.conj() * (1.0 / d.norm_sqr());
        x -= step;
        if !(x.re.is_finite() && x.im.is_finite()) {
            return None;
        }
        if step.norm_sqr() <= (8.0 * f64::EPSILON).powi(2) * x.norm_sqr() {
            return Some(x);
        }
    }
    None
}

/// [`newton`] for a real root from a real `x`, in real arithmetic (a quarter of the complex
/// products; a real start stays real in either).
fn newton_real(p: &[f64; 5], mut x: f64) -> Option<f64> {
    for _ in 0..MAX_NEWTON_STEPS {
        // As in [`newton`]: v = x + c3 and d = 1 after the leading term.
        let (mut v, mut d) = (x + p[1], 1.0);
        for &c in &p[2..] {
            d = d * x + v;
            v = v * x + c;
        }
        if d == 0.0 {
            return if v == 0.0 { Some(x) } else { None };
        }
        let step = v / d;
        x -= step;
        if !x.is_finite() {
            return None;
        }
        if step.abs() <= 8.0 * f64::EPSILON * x.abs() {
            return Some(x);
        }
    }
    None
}

/// Polish paired roots [u, ū, …, real …] by [`newton`] (a real one by [`newton_real`]); `None`
/// if a step fails, a complex root falls onto the real axis (η ≤ [`REAL_AXIS`]·scale), or two
/// roots end up within [`COINCIDENT`]·scale (then the Aberth route decides); `scale` is the
/// largest modulus of the roots.
fn newton_polished(p: &[f64; 5], z: [C64; 4], scale: f64) -> Option<[C64; 4]> {
    let mut out = z;
    let mut k = 0;
    while k < 4 {
        if out[k].im != 0.0 {
            let r = newton(p, out[k])?;
            if r.im <= REAL_AXIS * scale {
                return None;
            }
            out[k] = r;
            out[k + 1] = r.conj();
            k += 2;
        } else {
            out[k] = C64::new(newton_real(p, out[k].re)?, 0.0);
            k += 1;
        }
    }
    for i in 0..4 {
        for j in i + 1..4 {
            if (out[i] - out[j]).norm_sqr() <= (COINCIDENT * scale).powi(2) {
                return None;
            }
        }
    }
    Some(out)
}

/// Order roots as conjugate pairs (η > 0 first, exact conjugates) followed by real roots (those
/// with imaginary parts within [`REAL_AXIS`]·scale); `None` if they do not pair up.
fn pair_up(mut z: [C64; 4]) -> Option<[C64; 4]> {
    // Real roots carry rounding-level imaginary parts; pair the rest: sorted by imaginary part,
    // upper members first and lower ones last in mirrored order.
    let tiny = REAL_AXIS * largest_modulus(&z);
    z.sort_unstable_by(|x, y| y.im.total_cmp(&x.im));
    let upper = z.iter().filter(|x| x.im > tiny).count();
    let lower = z.iter().filter(|x| x.im < -tiny).count();
    if upper != lower {
        return None;
    }
    let mut out = [C64::new(0.0, 0.0); 4];
    let mut k = 0;
    for i in 0..upper {
        // Two equal frequencies may cross-match here: then the check fails and Schur decides.
        let (u, partner) = (z[i], z[3 - i]);
        if (partner - u.conj()).norm_sqr() > COINCIDENT * COINCIDENT * u.norm_sqr() {
            return None;
        }
        let (re, im) = (0.5 * (u.re + partner.re), 0.5 * (u.im - partner.im));
        out[k] = C64::new(re, im);
        out[k + 1] = C64::new(re, -im);
        k += 2;
    }
    for r in z.iter().filter(|x| x.im.abs() <= tiny) {
        out[k] = C64::new(r.re, 0.0);
        k += 1;
    }
    Some(out)
}

/// [`pair_up`] for [`ferrari`]'s roots without sorting: each of its two quadratics gives either
/// an exact conjugate pair (upper member first) or two real roots, so only the order of two
/// pairs (larger η first) remains to be decided. As in [`pair_up`], a pair with a rounding-level
/// imaginary part (at most [`REAL_AXIS`] of `scale`, the largest modulus) counts as two real
/// roots.
fn ferrari_paired(z: [C64; 4], scale: f64) -> [C64; 4] {
    let tiny = REAL_AXIS * scale;
    let real = |x: C64| C64::new(x.re, 0.0);
    match (z[0].im > tiny, z[2].im > tiny) {
        (true, true) if z[0].im >= z[2].im => z,
        (true, true) => [z[2], z[3], z[0], z[1]],
        (true, false) => [z[0], z[1], real(z[2]), real(z[3])],
        (false, true) => [z[2], z[3], real(z[0]), real(z[1])],
        (false, false) => z.map(real),
    }
}

/// Ferrari's closed-form roots of the monic quartic [1, a, b, c, d], in real arithmetic: the
/// starting values of [`newton_polished`] and [`aberth`]. Depressed by x = y − a/4 to
/// y⁴ + P y² + Q y + R, it splits into y² ± √(2m) y + P/2 + m ∓ Q/(2√(2m)) = 0 with m > 0 the
/// largest root of the resolvent cubic m³ + P m² + (P²/4 − R) m − Q²/8 = 0 (negative at m = 0,
/// so a positive root exists when Q ≠ 0). The two quadratics give the roots in the order
/// [first quadratic, second quadratic]. `None` for Q = 0 or a non-finite step.
fn ferrari(p: &[f64; 5]) -> Option<[C64; 4]> {
    let [_, a, b, c, d] = *p;
    let a2 = a * a;
    let pp = b - 3.0 * a2 / 8.0;
    let q = c - a * b / 2.0 + a2 * a / 8.0;
    let r = d - a * c / 4.0 + a2 * b / 16.0 - 3.0 * a2 * a2 / 256.0;
    if q == 0.0 {
        return None;
    }
    let m = largest_real_cubic_root(pp, pp * pp / 4.0 - r, -q * q / 8.0)?;
    if m.is_nan() || m <= 0.0 {
        return None;
    }
    let w = (2.0 * m).sqrt();
    let half = pp / 2.0 + m;
    let qw = q / (2.0 * w);
    let shift = -a / 4.0;
    let mut out = [C64::new(0.0, 0.0); 4];
    for (k, (sb, c0)) in [(w, half - qw), (-w, half + qw)].into_iter().enumerate() {
        let [r1, r2] = real_quadratic(sb, c0);
        out[2 * k] = r1 + shift;
        out[2 * k + 1] = r2 + shift;
    }
    out.iter().all(|z| z.re.is_finite() && z.im.is_finite()).then_some(out)
}

/// Roots of y² + b y + c (real b, c), cancellation-free: the larger-modulus real root
/// −(b + sign(b)√(b² − 4c))/2 first and the other as c over it; a complex pair upper member
/// first.
fn real_quadratic(b: f64, c: f64) -> [C64; 2] {
    let disc = b * b - 4.0 * c;
    if disc >= 0.0 {
        let q = -0.5 * (b + b.signum() * disc.sqrt());
        let other = if q != 0.0 { c / q } else { -b - q };
        [C64::new(q, 0.0), C64::new(other, 0.0)]
    } else {
        let im = 0.5 * (-disc).sqrt();
        [C64::new(-0.5 * b, im), C64::new(-0.5 * b, -im)]
    }
}

/// The largest real root of t³ + A t² + B t + C (Cardano's formula for one real root, the
/// trigonometric form for three), refined by one Newton step; `None` if not finite. One step is
/// enough because [`ferrari`]'s roots are polished by Newton on the quartic afterwards: on
/// 10,000 built-in conditions (mass 0.5-2×, V 0.7-1.5×) and 200,000 random kinematic-row
/// matrices (entries scaled up to 10^±3) a second step changed no final root beyond the
/// agreement with Schur (2e-12 of abs(λ)max at worst either way) and sent one random matrix
/// fewer to the Aberth route; it cost 2 % of a sweep row's time.
fn largest_real_cubic_root(ca: f64, cb: f64, cc: f64) -> Option<f64> {
    // Thirds and twenty-sevenths as products (a division is the slowest instruction here;
    // the root is polished by Newton below either way).
    const THIRD: f64 = 1.0 / 3.0;
    const TWENTY_SEVENTH: f64 = 1.0 / 27.0;
    let p = cb - ca * ca * THIRD;
    let q = 2.0 * ca * ca * ca * TWENTY_SEVENTH - ca * cb * THIRD + cc;
    let disc = q * q * 0.25 + p * p * p * TWENTY_SEVENTH;
    let s = if disc > 0.0 {
        let u = (-0.5 * q - q.signum() * disc.sqrt()).cbrt();
        if u == 0.0 { 0.0 } else { u - p / (3.0 * u) }
    } else if p < 0.0 {
        let k = (-p * THIRD).sqrt();
        let arg = (1.5 * q / (p * k)).clamp(-1.0, 1.0);
        2.0 * k * (arg.acos() * THIRD).cos()
    } else {
        0.0
    };
    let mut t = s - ca * THIRD;
    let f = ((t + ca) * t + cb) * t + cc;
    let df = (3.0 * t + 2.0 * ca) * t + cb;
    if df != 0.0 {
        t -= f / df;
    }
    t.is_finite().then_some(t)
}

/// The four roots of the monic quartic `p` = [1, c3, c2, c1, c0] by the Aberth–Ehrlich
/// simultaneous iteration (Gauss–Seidel form: z_k −= w_k, w_k = (p/p′)/(1 − (p/p′) Σ_{j≠k}
/// 1/(z_k − z_j))), started from [`ferrari`]'s values (or, should that fail, a circle of radius
/// abs(c0)^{1/4}). Converged when every correction is below 4ε·abs(z_k) in one sweep; `None`
/// after [`MAX_ABERTH_ITERATIONS`] sweeps or on a non-finite correction.
fn aberth(p: &[f64; 5]) -> Option<[C64; 4]> {
    let r = if p[4] != 0.0 {
        p[4].abs().sqrt().sqrt()
    } else {
        1.0 + p[1..].iter().fold(0.0f64, |m, c| m.max(c.abs()))
    };
    let mut z: [C64; 4] = ferrari(p).unwrap_or_else(|| {
        std::array::from_fn(|k| C64::from_polar(r, 0.4 + k as f64 * std::f64::consts::FRAC_PI_2))
    });
    // Coincident starting values would divide by zero in the Aberth correction: separate them.
    for k in 1..4 {
        for j in 0..k {
            if z[k] == z[j] {
                z[k] += C64::new(0.0, 1e-8 * r.max(f64::MIN_POSITIVE));
            }
        }
    }
    for _ in 0..MAX_ABERTH_ITERATIONS {
        let mut converged = true;
        for k in 0..4 {
            let x = z[k];
            let (mut v, mut d) = (C64::new(1.0, 0.0), C64::new(0.0, 0.0));
            for &c in &p[1..] {
                d = d * x + v;
                v = v * x + c;
            }
            if v == C64::new(0.0, 0.0) {
                continue;
            }
            let ratio = v / d;
            let mut s = C64::new(0.0, 0.0);
            for (j, zj) in z.iter().enumerate() {
                if j != k {
                    s += (x - zj).inv();
                }
            }
            let w = ratio / (C64::new(1.0, 0.0) - ratio * s);
            if !(w.re.is_finite() && w.im.is_finite()) {
                return None;
            }
            z[k] = x - w;
            let size = z[k].norm_sqr().max((f64::EPSILON * r).powi(2));
            if w.norm_sqr() > (4.0 * f64::EPSILON).powi(2) * size {
                converged = false;
            }
        }
        if converged {
            return Some(z);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn laplace_determinant_equals_the_lu_determinant() {
        #[rustfmt::skip]
        let a = Matrix4::new(
            -0.5, 3.0, 0.7,  0.1,
            -3.0,-0.5, 0.2,  1.3,
             0.4,-1.1,-2.0,  1.0,
             2.2, 0.6,-0.9,  0.3,
        );
        let lu = a.determinant();
        assert!((determinant(&a) - lu).abs() <= 1e-14 * lu.abs(), "{} vs {lu}", determinant(&a));
        // A permutation of rows flips the sign; a singular matrix gives 0.
        let mut s = a;
        s.swap_rows(0, 3);
        assert!((determinant(&s) + lu).abs() <= 1e-14 * lu.abs());
        let mut z = a;
        z.set_row(2, &(a.row(0) + a.row(1)));
        assert!(determinant(&z).abs() < 1e-14);
    }

    #[test]
    fn ferrari_and_newton_find_the_roots_of_a_hand_expanded_quartic() {
        // (λ + 1)(λ + 2)(λ² + 2λ + 5) = λ⁴ + 5λ³ + 13λ² + 19λ + 10 (hand expansion): roots −1, −2
        // and −1 ± 2j; the pair comes first, upper member first.
        let (l, route) = roots(&[1.0, 5.0, 13.0, 19.0, 10.0]).unwrap();
        assert_eq!(route, Route::FerrariNewton);
        assert!((l[0] - C64::new(-1.0, 2.0)).norm() < 1e-14, "{l:?}");
        assert_eq!(l[1], l[0].conj());
        let mut real = [l[2].re, l[3].re];
        real.sort_by(f64::total_cmp);
        assert!((real[0] + 2.0).abs() < 1e-14 && (real[1] + 1.0).abs() < 1e-14, "{l:?}");
        assert!(l[2].im == 0.0 && l[3].im == 0.0);
    }

    #[test]
    fn a_double_pair_falls_back_from_ferrari_to_aberth() {
        // (λ² + 1)² = λ⁴ + 2λ² + 1: Q = 0 in the depressed quartic, so Ferrari declines; the
        // double pair ±j (hand factorisation) converges under Aberth, to about √ε as a double
        // root allows, and pairs up: two exact conjugate pairs.
        let (l, route) = roots(&[1.0, 0.0, 2.0, 0.0, 1.0]).unwrap();
        assert_eq!(route, Route::Aberth);
        for pair in [&l[0..2], &l[2..4]] {
            assert!((pair[0] - C64::new(0.0, 1.0)).norm() < 1e-7, "{l:?}");
            assert_eq!(pair[1], pair[0].conj());
        }
    }
}
