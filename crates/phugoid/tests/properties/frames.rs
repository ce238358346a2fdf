//! Frames and attitude (notes ch. 2) and the geodetic conversion: invariants for any input.
//!
//! Independent references used here: closed-form matrices written out from the textbook
//! expressions (not from the library's elementary rotations), nalgebra's active rotations,
//! finite differences, and the flight-path angles computed directly from a velocity vector.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use phugoid::earth::{Geodetic, WGS84_ELLIPSOID};
use phugoid::frames::{
    EulerAngles, EulerSequence, FC, FI, FO, Fa, Fb, Position, Quaternion, Rotation, SequenceAngles,
    Vector, rotating, transforms,
};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// Products of a few well-conditioned 3×3 matrices: agreement to 1e-12 per entry.
const MATRIX_TOL: f64 = 1e-12;
/// Euler angles recovered through DCM and quaternion, at least 1e-3 rad from a singularity:
/// the extraction loses at most ~ε/sin(margin) ≈ 1e-13/1e-3 = 1e-10 rad.
const ANGLE_TOL_RAD: f64 = 1e-9;
/// Distance to the singular middle angle kept by the generated Euler angles, rad.
const SINGULARITY_MARGIN_RAD: f64 = 1e-3;
/// The requirement for the geodetic round trip, m.
const GEODETIC_ROUND_TRIP_M: f64 = 1e-6;

fn max_abs_diff(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).amax()
}

fn assert_orthonormal(what: &str, m: &Matrix3<f64>) {
    let ortho = (m * m.transpose() - Matrix3::identity()).amax();
    let det = m.determinant();
    assert!(
        ortho < MATRIX_TOL && (det - 1.0).abs() < MATRIX_TOL,
        "{what}: want T Tᵀ = I and det = +1, got |T Tᵀ − I| = {ortho:e}, det = {det}"
    );
}

/// Angle difference wrapped to (−π, π].
fn wrap(d: f64) -> f64 {
    let mut d = d % (2.0 * PI);
    if d > PI {
        d -= 2.0 * PI;
    } else if d <= -PI {
        d += 2.0 * PI;
    }
    d
}

fn sequence_angles() -> impl Strategy<Value = SequenceAngles> {
    (0..12usize, -PI..PI, 0.0..1.0f64, -PI..PI).prop_map(|(i, a1, t, a3)| {
        let sequence = EulerSequence::ALL[i];
        let m = SINGULARITY_MARGIN_RAD;
        let a2 = if sequence.is_proper_euler() {
            m + t * (PI - 2.0 * m)
        } else {
            -FRAC_PI_2 + m + t * (PI - 2.0 * m)
        };
        SequenceAngles { sequence, angles_rad: [a1, a2, a3] }
    })
}

fn euler_321() -> impl Strategy<Value = EulerAngles> {
    (-PI..PI, -FRAC_PI_2 + 0.01..FRAC_PI_2 - 0.01, -PI..PI)
        .prop_map(|(phi_rad, theta_rad, psi_rad)| EulerAngles { phi_rad, theta_rad, psi_rad })
}

/// The textbook FO → Fb matrix of the 3-2-1 Euler angles, written out entry by entry.
fn t_bo_closed_form(e: EulerAngles) -> Matrix3<f64> {
    let (sf, cf) = e.phi_rad.sin_cos();
    let (st, ct) = e.theta_rad.sin_cos();
    let (sp, cp) = e.psi_rad.sin_cos();
    Matrix3::new(
        ct * cp,
        ct * sp,
        -st,
        sf * st * cp - cf * sp,
        sf * st * sp + cf * cp,
        sf * ct,
        cf * st * cp + sf * sp,
        cf * st * sp - sf * cp,
        cf * ct,
    )
}

proptest! {
    /// Every DCM (all sequences, all §2-2 transforms) is orthonormal with determinant +1.
    #[test]
    fn frames_every_dcm_is_a_proper_rotation(
        s in sequence_angles(), a in -1.0..1.0f64, b in -1.0..1.0f64, c in -3.0..3.0f64,
        lat in -FRAC_PI_2..FRAC_PI_2, lon in -PI..PI, t in 0.0..86_400.0f64,
    ) {
        assert_orthonormal("sequence", &Rotation::<Fb, FO>::from_sequence_unchecked(s).matrix());
        assert_orthonormal("T_CI", &transforms::t_ci(7.292115e-5, t).matrix());
        assert_orthonormal("T_OC", &transforms::t_oc(lat, lon).matrix());
        assert_orthonormal("T_OI", &transforms::t_oi(lat, lon, 7.292115e-5, t).matrix());
        assert_orthonormal("T_EI", &transforms::t_ei(lat, lon, 7.292115e-5, t).matrix());
        assert_orthonormal("T_OE", &transforms::t_oe(lat, lon, b, c).matrix());
        assert_orthonormal("T_aO", &transforms::t_ao(c, a, b).matrix());
        assert_orthonormal("T_kO", &transforms::t_ko(c, a).matrix());
        assert_orthonormal("T_ab", &transforms::t_ab(a, b).matrix());
        assert_orthonormal("T_kb", &transforms::t_kb(a, b, c).matrix());
        assert_orthonormal("T_ak", &transforms::t_ak(c).matrix());
        assert_orthonormal("T_sb", &transforms::t_sb(a).matrix());
        let t_bo = Rotation::<Fb, FO>::from_sequence_unchecked(s);
        let q = t_bo.to_quaternion();
        prop_assert!((q.norm() - 1.0).abs() < MATRIX_TOL, "quaternion norm {}", q.norm());
        assert_orthonormal("from quaternion", &q.to_rotation().matrix());
        // T_bE · T_Eb = I.
        let id = (t_bo * t_bo.transpose()).matrix();
        prop_assert!(max_abs_diff(&id, &Matrix3::identity()) < MATRIX_TOL);
    }

    /// Euler (any of the 12 sequences) → DCM → quaternion → DCM → Euler returns the angles,
    /// away from the singular middle angle.
    #[test]
    fn frames_euler_dcm_quaternion_euler_round_trip(s in sequence_angles()) {
        let t = Rotation::<Fb, FO>::from_sequence_unchecked(s);
        let q = t.to_quaternion();
        let back = Rotation::<Fb, FO>::from_quaternion(q).to_sequence(s.sequence);
        for n in 0..3 {
            let err = wrap(back.angles_rad[n] - s.angles_rad[n]).abs();
            prop_assert!(err < ANGLE_TOL_RAD,
                "{} angle {}: want {} rad, got {} rad, error {err:e} rad",
                s.sequence, n + 1, s.angles_rad[n], back.angles_rad[n]);
        }
        prop_assert!(max_abs_diff(&q.to_rotation().matrix(), &t.matrix()) < MATRIX_TOL);
    }

    /// The sequence matrix equals the direct (active) construction by nalgebra: T is the
    /// transpose of R_i(a1) R_j(a2) R_k(a3) about the intrinsic axes.
    #[test]
    fn frames_sequence_matches_nalgebra_active_rotations(s in sequence_angles()) {
        let [i, j, k] = s.sequence.axes();
        let r = |axis: phugoid::frames::Axis, angle: f64| {
            Rotation3::from_axis_angle(&Unit::new_normalize(axis.unit()), angle)
        };
        let active = r(i, s.angles_rad[0]) * r(j, s.angles_rad[1]) * r(k, s.angles_rad[2]);
        let got = Rotation::<Fb, FO>::from_sequence_unchecked(s).matrix();
        prop_assert!(max_abs_diff(&got, &active.matrix().transpose()) < MATRIX_TOL);
    }

    /// Composition of frame transforms equals the direct transform: T_bO from three
    /// elementary rotations equals the textbook 3-2-1 matrix; T_OI = T_OC T_CI equals the
    /// closed-form NED matrix at the inertial longitude τ + ω_E t.
    #[test]
    fn frames_composition_equals_direct_transform(
        e in euler_321(), lat in -FRAC_PI_2..FRAC_PI_2, lon in -PI..PI, t in 0.0..86_400.0f64,
    ) {
        let composed = (transforms::t_x::<Fb, Fb>(e.phi_rad)
            * transforms::t_y::<Fb, FO>(e.theta_rad)
            * transforms::t_z::<FO, FO>(e.psi_rad)).matrix();
        prop_assert!(max_abs_diff(&composed, &t_bo_closed_form(e)) < MATRIX_TOL);
        prop_assert!(max_abs_diff(&transforms::t_bo(e).matrix(), &t_bo_closed_form(e)) < MATRIX_TOL);

        let w = 7.292115e-5;
        let l = lon + w * t;
        let (sf, cf) = lat.sin_cos();
        let (sl, cl) = l.sin_cos();
        // North, east, down unit vectors in FI at inertial longitude l (textbook form).
        let direct = Matrix3::new(-sf * cl, -sf * sl, cf, -sl, cl, 0.0, -cf * cl, -cf * sl, -sf);
        let t_oi = transforms::t_oc(lat, lon) * transforms::t_ci(w, t);
        prop_assert!(max_abs_diff(&t_oi.matrix(), &direct) < 1e-10);
    }

    /// T_aO = T_ab(α, β) T_bO(ψ, θ, φ): the aerodynamic course χa and flight-path angle γa read
    /// from the composed matrix equal those computed directly from the airspeed vector in FO,
    /// and α, β read from the vector in body axes.
    #[test]
    fn frames_aerodynamic_angles_compose(
        e in euler_321(), vn in -100.0..100.0f64, ve in -100.0..100.0f64, vd in -50.0..50.0f64,
    ) {
        let v_o = Vector::<FO>::new(vn, ve, vd);
        prop_assume!(v_o.norm() > 1.0 && vn.hypot(ve) > 0.1);
        let v_b = transforms::t_bo(e) * v_o;
        let alpha = v_b.z().atan2(v_b.x());
        let beta = (v_b.y() / v_b.norm()).asin();
        let t_ao: Rotation<Fa, FO> = transforms::t_ab(alpha, beta) * transforms::t_bo(e);
        let got = t_ao.to_euler();
        let chi = ve.atan2(vn);
        let gamma = (-vd / v_o.norm()).asin();
        prop_assert!(wrap(got.psi_rad - chi).abs() < 1e-9, "chi_a want {chi}, got {}", got.psi_rad);
        prop_assert!((got.theta_rad - gamma).abs() < 1e-9, "gamma_a want {gamma}, got {}", got.theta_rad);
        let v_a = t_ao * v_o;
        prop_assert!((v_a.x() - v_o.norm()).abs() < 1e-9 && v_a.y().abs() < 1e-9 && v_a.z().abs() < 1e-9);
        // And T_aO = T_ak(μa) T_kO(χa, γa) (no wind).
        let via_k = transforms::t_ak(got.phi_rad) * transforms::t_ko(got.psi_rad, got.theta_rad);
        prop_assert!(max_abs_diff(&via_k.matrix(), &t_ao.matrix()) < MATRIX_TOL);
    }

    /// Euler-angle rates ↔ body rates round trip away from θ = ±90°, and the quaternion
    /// derivative is consistent with finite differences of the Euler-angle DCM.
    #[test]
    fn frames_euler_rates_and_quaternion_derivative(
        e in euler_321(), p in -1.0..1.0f64, q in -1.0..1.0f64, r in -1.0..1.0f64,
    ) {
        let w = Vector::<Fb>::new(p, q, r);
        let rates = e.euler_rates(w.components()).unwrap();
        prop_assert!((e.body_rates_rad_s(rates) - w.components()).norm() < 1e-9);
        // Advance the Euler angles by their rates for a short time and compare the attitude
        // with the quaternion propagated by the body rates (both first order in dt).
        let dt = 1e-6;
        let e2 = EulerAngles {
            phi_rad: e.phi_rad + rates.phi_dot_rad_s * dt,
            theta_rad: e.theta_rad + rates.theta_dot_rad_s * dt,
            psi_rad: e.psi_rad + rates.psi_dot_rad_s * dt,
        };
        let q0 = transforms::t_bo(e).to_quaternion();
        let q1 = q0.propagate(w, dt);
        let diff = max_abs_diff(&q1.to_rotation().matrix(), &transforms::t_bo(e2).matrix());
        prop_assert!(diff < 1e-10, "dcm difference {diff:e} after dt = {dt} s");
        let d = q0.derivative(w).components_per_s();
        let (a1, a0) = (q1.as_array(), q0.as_array());
        let fd: [f64; 4] = std::array::from_fn(|n| (a1[n] - a0[n]) / dt);
        for n in 0..4 {
            prop_assert!((fd[n] - d[n]).abs() < 1e-5, "dq{n}/dt want {}, got {}", fd[n], d[n]);
        }
    }

    /// Geodetic → ECEF → geodetic → ECEF reproduces the position to 1e-6 m and the latitude
    /// to 1e-13 rad anywhere from −100 km to 10 000 km, poles included; the local NED axes
    /// that come with the inverse (built from sines and cosines, no angles) are T_OC(λ, τ) of
    /// the angles it returns.
    #[test]
    fn frames_geodetic_round_trip(
        lat in prop_oneof![Just(FRAC_PI_2), Just(-FRAC_PI_2), Just(0.0), -FRAC_PI_2..FRAC_PI_2],
        lon in -PI..PI,
        h in prop_oneof![Just(100_000.0), Just(0.0), -100_000.0..100_000.0f64, 0.0..1.0e7f64],
    ) {
        let g = Geodetic { latitude_rad: lat, longitude_rad: lon, altitude_m: h };
        let r = WGS84_ELLIPSOID.geodetic_to_ecef(g).unwrap();
        let (height, t_oc) = WGS84_ELLIPSOID.height_and_local_axes(r).unwrap();
        let back = WGS84_ELLIPSOID.ecef_to_geodetic(r).unwrap();
        prop_assert_eq!(height, back.altitude_m);
        let r2 = WGS84_ELLIPSOID.geodetic_to_ecef(back).unwrap();
        let err = (r2 - r).norm();
        prop_assert!(err < GEODETIC_ROUND_TRIP_M, "at {g:?}: position error {err:e} m");
        prop_assert!((back.altitude_m - h).abs() < GEODETIC_ROUND_TRIP_M, "h want {h} m, got {} m", back.altitude_m);
        prop_assert!((back.latitude_rad - lat).abs() < 1e-13, "latitude want {lat}, got {}", back.latitude_rad);
        let axes = (t_oc.matrix() - transforms::t_oc(back.latitude_rad, back.longitude_rad).matrix()).abs().max();
        prop_assert!(axes < 1e-15, "T_OC differs by {axes:e}");
    }

    /// Transport theorem: a point fixed in FC has inertial velocity Ω_CI × r; compare with a
    /// central finite difference of T_IC(t) r_C.
    #[test]
    fn frames_transport_theorem_matches_finite_difference(
        x in -7e6..7e6f64, y in -7e6..7e6f64, z in -7e6..7e6f64, t in 0.0..1000.0f64,
    ) {
        let w = 7.292115e-5;
        let r_c = Position::<FC>::new(x, y, z);
        let r_i = |t: f64| -> Position<FI> { transforms::t_ci(w, t).transpose() * r_c };
        let h = 1e-3;
        let fd = (r_i(t + h) - r_i(t - h)) / (2.0 * h);
        let v_c = rotating::transport(Vector::zero(), rotating::omega_ci_c_rad_s(w), r_c.from_origin());
        let v_i = transforms::t_ci(w, t).transpose() * v_c;
        prop_assert!((fd - v_i).norm() < 1e-6 * (1.0 + v_i.norm()), "want {fd:?}, got {v_i:?}");
    }
}

proptest! {
    /// The typed quaternion rate integrates to the exact propagation: four classical
    /// Runge-Kutta stages of dq/dt = ½ q ⊗ (0, ω) with constant ω, combined with the rates'
    /// own sum and scaling and applied by `step`, agree with the closed-form `propagate` to
    /// the method's error: (λΔt)⁵/120 per step with λ = |ω|/2 ≤ 0.87 rad/s, about 4e-11 over
    /// 100 steps of 0.01 s; allow 1e-10.
    #[test]
    fn frames_quaternion_rate_integrates_to_the_exact_propagation(
        e in euler_321(), p in -1.0..1.0f64, q in -1.0..1.0f64, r in -1.0..1.0f64,
    ) {
        let w = Vector::<Fb>::new(p, q, r);
        let start = transforms::t_bo(e).to_quaternion();
        let dt = 0.01;
        let mut x = start;
        for _ in 0..100 {
            let k1 = x.derivative(w);
            let k2 = x.step(k1, dt / 2.0).unwrap().derivative(w);
            let k3 = x.step(k2, dt / 2.0).unwrap().derivative(w);
            let k4 = x.step(k3, dt).unwrap().derivative(w);
            x = x.step((k1 + k2 * 2.0 + k3 * 2.0 + k4) * (1.0 / 6.0), dt).unwrap();
        }
        let exact = start.propagate(w, 1.0);
        let diff = max_abs_diff(&x.to_rotation().matrix(), &exact.to_rotation().matrix());
        prop_assert!(diff < 1e-10, "RK4 against exact propagation after 1 s: {diff:e}");
        // The inverse attitude is the transposed matrix.
        let inv = exact.inverse().to_rotation().matrix();
        prop_assert!(max_abs_diff(&inv, &exact.to_rotation().transpose().matrix()) < MATRIX_TOL);
    }

    /// Positions and displacements: (P + d) − P = d, P − (P − d) = d, and re-expressing a point
    /// in a frame with the same origin keeps its distance from that origin and the distance
    /// between two points.
    #[test]
    fn frames_positions_and_displacements(
        x in -7e6..7e6f64, y in -7e6..7e6f64, z in -7e6..7e6f64,
        dx in -1e3..1e3f64, dy in -1e3..1e3f64, dz in -1e3..1e3f64, t in 0.0..86_400.0f64,
    ) {
        let p = Position::<FC>::new(x, y, z);
        let d = Vector::<FC>::new(dx, dy, dz);
        prop_assert!(((p + d) - p - d).norm() < 1e-8, "(P + d) − P = d");
        prop_assert!((p - (p - d) - d).norm() < 1e-8, "P − (P − d) = d");
        let t_ic = transforms::t_ci(7.292115e-5, t).transpose();
        let (p_i, q_i) = (t_ic * p, t_ic * (p + d));
        let r = p.distance_from_origin_m();
        prop_assert!((p_i.distance_from_origin_m() - r).abs() < 1e-8 * (1.0 + r));
        prop_assert!(((q_i - p_i).norm() - d.norm()).abs() < 1e-8);
        // The displacement rotates as a vector: T_IC (Q − P) = T_IC Q − T_IC P.
        prop_assert!((t_ic * d - (q_i - p_i)).norm() < 1e-8);
    }
}

/// Euler-angle rates are an error at θ = ±90°, while the quaternion derivative is defined.
#[test]
fn frames_gimbal_lock_is_an_error() {
    for theta in [FRAC_PI_2, -FRAC_PI_2] {
        let e = EulerAngles { phi_rad: 0.2, theta_rad: theta, psi_rad: 0.1 };
        let err = e.euler_rates(Vector3::new(0.1, 0.2, 0.3)).expect_err("gimbal lock");
        assert!(err.to_string().contains("quaternion"), "names the way around it: {err}");
        let q = transforms::t_bo(e).to_quaternion();
        let dq = q.derivative(Vector::<Fb>::new(0.1, 0.2, 0.3));
        assert!(dq.components_per_s().iter().all(|d| d.is_finite()));
    }
    assert!(Quaternion::<Fb, FO>::normalized_unchecked(0.0, 0.0, 0.0, 0.0).is_err());
}

/// At the singular middle angle the extracted angles still reproduce the matrix (the third
/// angle is 0 and the first carries the combination), for every sequence.
#[test]
fn frames_extraction_at_gimbal_lock_reproduces_the_matrix() {
    for sequence in EulerSequence::ALL {
        let middles = if sequence.is_proper_euler() { [0.0, PI] } else { [FRAC_PI_2, -FRAC_PI_2] };
        for a2 in middles {
            let s = SequenceAngles { sequence, angles_rad: [0.4, a2, -0.7] };
            let t = Rotation::<Fb, FO>::from_sequence_unchecked(s);
            let back = t.to_sequence(sequence);
            let again = Rotation::<Fb, FO>::from_sequence_unchecked(back);
            let diff = max_abs_diff(&again.matrix(), &t.matrix());
            assert!(
                diff < 1e-9,
                "{sequence} at a2 = {a2}: got {back:?}, matrix differs by {diff:e}"
            );
            assert_eq!(back.angles_rad[2], 0.0, "{sequence}: third angle set to 0 at gimbal lock");
        }
    }
}
