//! Consistency of the linearization with the linear half (issue 11): the derivative build-up
//! model of a Delft condition, linearized numerically, must give back the analytic A, B of
//! `linear` (a second derivation: the notes' tables coded by hand) and its own derivatives.

use super::*;
use crate::aircraft::{Condition, database};
use crate::linear::{self, StateSpace};
use nalgebra::{Complex, DMatrix};

/// The Ce500 cruise with μc, μb, CL, CX0, CZ0 derived from m, ρ, V (as the derivative vehicle
/// flies it: its CX0, CZ0 balance the weight), not the printed values.
fn ce500_cruise() -> Condition {
    let c = database::builtin("citation-500").unwrap().conditions[0].clone();
    c.to_builder().without_given_values().build().unwrap()
}

/// Entry-wise: |got − want| ≤ tol·(|want| + max|want|·1e-3): relative on every entry, with a
/// floor of 1e-3 of the matrix's largest entry for the entries that are (analytically) zero.
fn assert_close<const R: usize, const C: usize>(
    what: &str,
    got: &nalgebra::SMatrix<f64, R, C>,
    want: &nalgebra::SMatrix<f64, R, C>,
    tol: f64,
) {
    let scale = want.amax();
    for i in 0..R {
        for j in 0..C {
            let (g, w) = (got[(i, j)], want[(i, j)]);
            let bound = tol * (w.abs() + 1e-3 * scale);
            assert!((g - w).abs() <= bound, "{what}[{i},{j}]: got {g:e}, want {w:e}");
        }
    }
}

fn compare_state_space<const M: usize>(
    what: &str,
    got: &StateSpace<4, M>,
    want: &StateSpace<4, M>,
    tol: f64,
) {
    assert_close(&format!("{what} A"), &got.a, &want.a, tol);
    assert_close(&format!("{what} B"), &got.b, &want.b, tol);
}

#[test]
fn ce500_cruise_gives_back_the_analytic_a_and_b() {
    let c = ce500_cruise();
    let result = linearize_condition(&c, &Output::ALL).unwrap();
    let sym = linear::symmetric(&c).unwrap();
    let asym = linear::asymmetric(&c).unwrap();
    let f = &result.forms;
    compare_state_space("symmetric", &f.symmetric.dimensional, &sym.dimensional, 1e-6);
    compare_state_space("symmetric nd", &f.symmetric.nondimensional, &sym.nondimensional, 1e-6);
    compare_state_space("asymmetric", &f.asymmetric.dimensional, &asym.dimensional, 1e-6);
    compare_state_space("asymmetric nd", &f.asymmetric.nondimensional, &asym.nondimensional, 1e-6);
    // The reference condition is an equilibrium: the rates there vanish (to rounding).
    assert!(result.linearization.rates_at_point.iter().all(|r| r.abs() < 1e-12));
    // The symmetric flight of a symmetric aircraft does not couple the motions.
    assert_eq!(f.coupling.verdict, CouplingVerdict::Negligible, "{:?}", f.coupling);
    assert!(f.coupling.states < 1e-9 && f.coupling.inputs < 1e-9, "{:?}", f.coupling);
}

#[test]
fn the_error_estimate_bounds_the_actual_error() {
    // The analytic body-axis A: the notes' A (in seconds) taken back to u, w, q, θ, ... with
    // the same transformation is what the code computes; here instead the actual error of the
    // notes' blocks (against `linear`) must lie within the reported estimates carried through
    // the transformation, which are of the second-order difference D(h) and so an upper
    // estimate for the Richardson value.
    let c = ce500_cruise();
    let r = linearize_condition(&c, &[]).unwrap();
    let lin = &r.linearization;
    let max_error = lin.a_error.amax().max(lin.b_error.amax());
    assert!(max_error > 0.0 && max_error < 1e-6 * lin.a.amax(), "error estimate {max_error:e}");
    let sym = linear::symmetric(&c).unwrap();
    let diff = (r.forms.symmetric.dimensional.a - sym.dimensional.a).amax();
    // T scales the rows by at most 1/V and the columns by V (û, α from u, w): the estimate in
    // the notes' states is within a factor V²/c̄-ish of the body one; a generous factor 1e3.
    assert!(diff <= 1e3 * max_error + 1e-14, "actual {diff:e} vs estimate {max_error:e}");
    // Each step is δ·max(|x|, typical), δ = ε^(1/5).
    let u = lin.state_steps[0];
    assert!((u.step / (c.airspeed_m_s() * relative_step()) - 1.0).abs() < 1e-12);
    assert_eq!(lin.input_steps.len(), 3);
}

/// Every key of the condition that a file would carry, with its value.
fn numeric_keys(c: &Condition) -> Vec<(&'static str, f64)> {
    crate::aircraft::keys::KEYS
        .iter()
        .filter(|k| k.kind == crate::aircraft::keys::Kind::Number)
        .filter_map(|k| crate::aircraft::keys::condition_value(c, k.name).map(|v| (k.name, v)))
        .collect()
}

#[test]
fn the_extracted_derivatives_are_the_ce500_s_own() {
    let c = ce500_cruise();
    let got = linearize_condition(&c, &[]).unwrap().extraction.condition;
    // Tolerance: 1e-8 of the value, or 1e-9 absolute for the derivatives that are zero (CXq,
    // CXα̇, Cmu, CYβ̇, ...). Keys the extraction does not know (xcg) are skipped; `alpha0`
    // (absent in the file, 0 extracted) and the inertia tensor likewise.
    for (key, want) in numeric_keys(&c) {
        let Some(value) = crate::aircraft::keys::condition_value(&got, key) else {
            assert!(matches!(key, "xcg" | "xref" | "altitude"), "{key} missing");
            continue;
        };
        assert!(
            (value - want).abs() <= 1e-8 * want.abs() + 1e-9,
            "{key}: extracted {value}, the Ce500's {want}"
        );
    }
}

/// The eigenvalues of a real square matrix (nalgebra's Schur form).
fn eigenvalues(a: &DMatrix<f64>) -> Vec<Complex<f64>> {
    a.clone().complex_eigenvalues().iter().copied().collect()
}

#[test]
fn modes_of_the_extracted_condition_are_the_eigenvalues_of_the_linearized_a() {
    let c = ce500_cruise();
    let r = linearize_condition(&c, &[]).unwrap();
    let lambdas = eigenvalues(&r.linearization.a);
    let analysis = crate::modes::analyse(&r.extraction.condition).unwrap();
    let mut matched = 0;
    for motion in analysis.motions() {
        for pair in &motion.modes.eigenpairs {
            let nearest =
                lambdas.iter().map(|l| (l - pair.lambda).norm()).fold(f64::INFINITY, f64::min);
            assert!(
                nearest <= 1e-6 * pair.lambda.norm().max(1e-3),
                "λ = {} of modes: nearest eigenvalue of A is {nearest:e} away",
                pair.lambda
            );
            matched += 1;
        }
    }
    assert_eq!(matched, 8);
    // The other two of the ten: ψ and h, which nothing depends on here (λ = 0).
    let zeros = lambdas.iter().filter(|l| l.norm() < 1e-9).count();
    assert_eq!(zeros, 2, "{lambdas:?}");
}

/// A climbing Ce500 with every α̇, β̇ and q derivative non-zero: the symmetric model with
/// θ0 ≠ 0 and the full apparent mass of the notes' C1.
fn climbing_with_every_rate_derivative() -> Condition {
    let mut c = ce500_cruise().to_builder().theta0_rad(0.1).build().unwrap();
    let s = c.symmetric.as_mut().unwrap();
    s.cx_alpha_dot = 0.31;
    s.cx_q = -0.2;
    s.cm_u = 0.05;
    s.cx_delta_e = 0.02;
    let a = c.asymmetric.as_mut().unwrap();
    a.cy_beta_dot = -0.2;
    a.cn_beta_dot = 0.05;
    a.cy_delta_a = 0.01;
    c
}

#[test]
fn apparent_mass_terms_are_recovered_in_a_climb() {
    let c = climbing_with_every_rate_derivative();
    let r = linearize_condition(&c, &[]).unwrap();
    // The symmetric motion has no approximation in the notes' form at θ0 ≠ 0 either.
    let sym = linear::symmetric(&c).unwrap();
    compare_state_space("symmetric", &r.forms.symmetric.dimensional, &sym.dimensional, 1e-6);
    let got = &r.extraction.condition;
    let (gs, ws) = (got.symmetric.unwrap(), c.symmetric.unwrap());
    let (ga, wa) = (got.asymmetric.unwrap(), c.asymmetric.unwrap());
    for (key, value) in ws.key_values() {
        let g = gs.value(key).unwrap();
        assert!((g - value).abs() <= 1e-8 * value.abs() + 1e-9, "{key}: {g} vs {value}");
    }
    for (key, value) in wa.key_values() {
        let g = ga.value(key).unwrap();
        assert!((g - value).abs() <= 1e-8 * value.abs() + 1e-9, "{key}: {g} vs {value}");
    }
    // CX0 = W sin θ0/(q̄S) from the weight terms and from the forces alike.
    let cl = c.lift_coefficient();
    assert!((got.symmetric.unwrap().cx_0() - cl * 0.1f64.sin()).abs() < 1e-9);
    assert!((r.extraction.cx0_of_forces - cl * 0.1f64.sin()).abs() < 1e-9);
    // The notes' φ̇ = p leaves out r tan θ0 (Euler kinematics in a climb): named in the
    // structure, the one entry off the notes' table.
    let off: Vec<_> =
        r.extraction.structure.iter().filter(|e| (e.value - e.expected).abs() > 1e-9).collect();
    assert_eq!(off.len(), 1, "{off:?}");
    assert_eq!((off[0].equation, off[0].term), ("φ", "rb/2V"));
    // ½Db φ = pb/2V + (rb/2V) tan θ0: the entry is tan θ0.
    assert!((off[0].value - 0.1f64.tan()).abs() < 1e-8, "{:?}", off[0]);
}

#[test]
fn a_sideslip_couples_the_motions_and_says_so() {
    // Flown at β = 5° (not an equilibrium; the Jacobian exists anyway), the symmetric rates
    // depend on β and the asymmetric ones on û and α.
    let c = ce500_cruise();
    let vehicle =
        crate::dynamics::derivative_vehicle::DerivativeVehicle::new(&c, Default::default())
            .unwrap();
    let mut point = reference_operating_point(&c, 0.0);
    point.beta_rad = 5f64.to_radians();
    let planet = FlatEarth::new(&EarthConstants::WGS84, 0.0, 0.0);
    let lin = linearize(&vehicle, &planet, &point, &[]).unwrap();
    let forms = notes_forms(&lin, c.geometry()).unwrap();
    assert_eq!(forms.coupling.verdict, CouplingVerdict::Significant);
    assert!(forms.coupling.states > COUPLING_THRESHOLD, "{:?}", forms.coupling);
    assert!(!forms.coupling.terms.is_empty());
    // At β = 90° the notes' states (α, û) say nothing about u and w: an error, not NaN.
    let mut sideways = point.clone();
    sideways.beta_rad = std::f64::consts::FRAC_PI_2;
    let forms = linearize(&vehicle, &planet, &sideways, &[])
        .and_then(|lin| notes_forms(&lin, c.geometry()));
    assert!(forms.is_err(), "{forms:?}");
    // A wrong number of controls is refused, not indexed out of range.
    point.controls.pop();
    let e = linearize(&vehicle, &planet, &point, &[]).unwrap_err();
    assert!(matches!(e, LinearizationError::BadOperatingPoint { what: "controls", .. }), "{e}");
}

#[test]
fn outputs_c_and_d_are_those_of_the_air_data_and_the_load_factor() {
    let c = ce500_cruise();
    let r = linearize_condition(&c, &Output::ALL).unwrap();
    let lin = &r.linearization;
    // V, α, β from (u, v, w) at α = β = 0: ∂V/∂u = 1, ∂α/∂w = 1/V, ∂β/∂v = 1/V.
    let v = c.airspeed_m_s();
    assert!((lin.c[(0, 0)] - 1.0).abs() < 1e-9);
    assert!((lin.c[(1, 2)] - 1.0 / v).abs() < 1e-9 / v);
    assert!((lin.c[(2, 1)] - 1.0 / v).abs() < 1e-9 / v);
    // n_z per δe: −Z_δe/(m g) with the α̇ term of the solved ẇ; an independent check:
    // n_z = −(ẇ − g cos θ − q u)/g at the point, so ∂n_z/∂δe = −B[w, δe]/g.
    let g = lin.gravity_m_s2;
    let want = -lin.b[(2, 0)] / g;
    assert!((lin.d[(5, 0)] - want).abs() < 1e-7 * want.abs(), "{} vs {want}", lin.d[(5, 0)]);
}

/// The derivative vehicle with its body axes tilted nose-up by `alpha1` from its stability
/// axes: the same aircraft, whose operating point now has α = α1, θ = θ0 + α1, and whose
/// inertia has a product J_xz and apparent mass off the notes' axes. Its notes' forms and
/// derivatives must be those of the untilted vehicle: a check of the transformation to the
/// stability axes (T_sb, the Euler angles of Fs, the inertia and apparent mass turned).
#[derive(Debug, Clone)]
struct Tilted {
    inner: crate::dynamics::derivative_vehicle::DerivativeVehicle,
    /// T_sb' (= T_y(−α1)): body components to the inner vehicle's.
    t_sb: nalgebra::Matrix3<f64>,
}

impl crate::dynamics::vehicle::Vehicle for Tilted {
    fn mass_properties(&self) -> crate::dynamics::vehicle::MassProperties {
        let i = self.t_sb.transpose() * self.inner.mass_properties().inertia_kg_m2() * self.t_sb;
        let m = self.inner.mass_properties().mass_kg();
        crate::dynamics::vehicle::MassProperties::new(
            m,
            i[(0, 0)],
            i[(1, 1)],
            i[(2, 2)],
            -i[(0, 1)],
            -i[(0, 2)],
            -i[(1, 2)],
        )
        .unwrap()
    }

    fn loads(&self, air: &crate::dynamics::vehicle::AirState) -> crate::dynamics::vehicle::Loads {
        use crate::frames::{Fb, Vector};
        let to_inner = |v: Vector<Fb>| Vector::<Fb>::from_components(self.t_sb * v.components());
        let back =
            |v: Vector<Fb>| Vector::<Fb>::from_components(self.t_sb.transpose() * v.components());
        let inner_air = crate::dynamics::vehicle::AirState {
            velocity_b_m_s: to_inner(air.velocity_b_m_s),
            omega_b_rad_s: to_inner(air.omega_b_rad_s),
            ..*air
        };
        let mut l = self.inner.loads(&inner_air);
        l.aerodynamic.force_b_n = back(l.aerodynamic.force_b_n);
        l.aerodynamic.moment_b_n_m = back(l.aerodynamic.moment_b_n_m);
        let am = &mut l.apparent_mass;
        am.force_per_acceleration_kg =
            self.t_sb.transpose() * am.force_per_acceleration_kg * self.t_sb;
        am.moment_per_acceleration_kg_m =
            self.t_sb.transpose() * am.moment_per_acceleration_kg_m * self.t_sb;
        l
    }
}

impl crate::dynamics::vehicle::ControlledVehicle for Tilted {
    fn control_inputs(&self) -> &[crate::dynamics::vehicle::ControlInput] {
        self.inner.control_inputs()
    }
    fn control_value(&self, index: usize) -> f64 {
        self.inner.control_value(index)
    }
    fn set_control_value(&mut self, index: usize, value: f64) {
        self.inner.set_control_value(index, value);
    }
}

#[test]
fn body_axes_tilted_from_the_stability_axes_give_the_same_notes_forms() {
    let c = climbing_with_every_rate_derivative().to_builder().theta0_rad(0.0).build().unwrap();
    let alpha1 = 0.12_f64;
    let (s, co) = alpha1.sin_cos();
    let tilted = Tilted {
        inner: crate::dynamics::derivative_vehicle::DerivativeVehicle::new(&c, Default::default())
            .unwrap(),
        t_sb: nalgebra::Matrix3::new(co, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, co),
    };
    let mut point = reference_operating_point(&c, 1000.0);
    point.alpha_rad = alpha1;
    point.theta_rad += alpha1;
    let planet = FlatEarth::new(&EarthConstants::WGS84, 0.0, 0.0);
    let r = linearize_vehicle(&tilted, &planet, &point, &[], c.geometry(), c.density_kg_m3(), "t")
        .unwrap();
    assert!(r.linearization.rates_at_point.iter().all(|x| x.abs() < 1e-12));
    let sym = linear::symmetric(&c).unwrap();
    let asym = linear::asymmetric(&c).unwrap();
    compare_state_space("symmetric", &r.forms.symmetric.dimensional, &sym.dimensional, 1e-6);
    compare_state_space("asymmetric", &r.forms.asymmetric.dimensional, &asym.dimensional, 1e-6);
    assert!(r.forms.theta0_rad.abs() < 1e-12 && (r.forms.alpha0_rad - alpha1).abs() < 1e-15);
    let got = &r.extraction.condition;
    for (key, want) in c.asymmetric.unwrap().key_values().chain(c.symmetric.unwrap().key_values()) {
        let g = got.asymmetric.unwrap().value(key).or_else(|| got.symmetric.unwrap().value(key));
        let g = g.unwrap();
        assert!((g - want).abs() <= 1e-8 * want.abs() + 1e-9, "{key}: {g} vs {want}");
    }
}

#[test]
fn the_extracted_condition_survives_its_aircraft_file() {
    let c = ce500_cruise();
    let got = linearize_condition(&c, &[]).unwrap().extraction.condition;
    let aircraft = crate::aircraft::Aircraft {
        name: "Ce500 linearized".to_owned(),
        source: "phugoid linearize".to_owned(),
        geometry: *got.geometry(),
        conditions: vec![got.clone()],
        statics: None,
        lateral_controls: None,
    };
    let text = crate::aircraft::write::to_toml(&aircraft);
    let back = crate::aircraft::parse_aircraft(&text, "written").unwrap();
    let (a, b) =
        (crate::modes::analyse(&got).unwrap(), crate::modes::analyse(&back.conditions[0]).unwrap());
    assert_eq!(a, b);
}

/// The FDC Beaver trimmed straight and level at 35 m/s, 2000 ft (FDC's test case), with the g
/// it is trimmed in.
fn beaver_trim() -> (crate::dynamics::nonlinear_aircraft::NonlinearAircraft, OperatingPoint, f64) {
    use crate::trim::{TrimRequest, trim};
    let mut aircraft = crate::dynamics::nonlinear_aircraft::builtin("dhc2-beaver").unwrap();
    let h = 609.6;
    let g = (aircraft.gravity_m_s2)(h);
    let mut request = TrimRequest::straight_and_level(35.0, h, g);
    request.held = aircraft.held_controls.clone();
    request.alpha_range_rad = aircraft.alpha_range_rad;
    let t = trim(aircraft.vehicle.as_mut(), &request).unwrap();
    assert!(t.converged);
    (aircraft, t.operating_point, g)
}

/// The eigenvalues of a 4×4 matrix.
fn eigenvalues4(a: &nalgebra::Matrix4<f64>) -> Vec<Complex<f64>> {
    a.complex_eigenvalues().iter().copied().collect()
}

/// The distance from `lambda` to the nearest of `among`.
fn nearest(lambda: Complex<f64>, among: &[Complex<f64>]) -> f64 {
    among.iter().map(|l| (l - lambda).norm()).fold(f64::INFINITY, f64::min)
}

/// Issue 11: the eigenvalues of the linearized Beaver agree with those of its `--to-aircraft`
/// file through `modes`.
///
/// Two agreements, of two different kinds:
/// - the file (written and read back) gives, through `modes`, the eigenvalues of the notes'
///   symmetric and asymmetric forms of the linearization to 1e-9 relative: the extraction is
///   exact for the Beaver, whose only rate-of-flow term, Y_β̇ = q̄S C_Yβ̇ β̇b/2V, has the notes'
///   form (C_Yβ̇);
/// - the ten-state A couples the two motions (the FDC Beaver's asymmetric constants C_Y0,
///   C_l0, C_n0 trim it with β, δa, δr ≠ 0, and its C_n has a q̂ term), which the notes' forms
///   leave out. A coupling of relative size k (the cross blocks over the diagonal ones,
///   [`Coupling::states`]) moves an eigenvalue by second order, about k²·ρ with ρ the
///   spectral radius: the eight eigenvalues of A nearest to the modes' lie within k²·ρ of them
///   (k ≈ 0.086, ρ ≈ 4.5/s: 0.033/s; found: at most 0.008/s). The other two of the ten are
///   ψ (λ = 0) and h (the density gradient, |λ| < 1e-3/s).
#[test]
fn beaver_modes_of_its_aircraft_file_are_the_eigenvalues_of_its_linearization() {
    let (mut aircraft, point, g) = beaver_trim();
    let r = linearize_nonlinear(&mut aircraft, &point, g, &[], "trim").unwrap();
    assert!(r.linearization.rates_at_point.iter().all(|x| x.abs() < 1e-8));
    let got = &r.extraction.condition;
    let file = crate::aircraft::write::to_toml(&crate::aircraft::Aircraft {
        name: "Beaver linearized".to_owned(),
        source: "phugoid linearize".to_owned(),
        geometry: *got.geometry(),
        conditions: vec![got.clone()],
        statics: None,
        lateral_controls: None,
    });
    let back = crate::aircraft::parse_aircraft(&file, "written").unwrap();
    let analysis = crate::modes::analyse(&back.conditions[0]).unwrap();
    let modes: Vec<Complex<f64>> = analysis
        .motions()
        .flat_map(|m| m.modes.eigenpairs.iter().map(|p| p.lambda).collect::<Vec<_>>())
        .collect();
    assert_eq!(modes.len(), 8);
    let mut forms = eigenvalues4(&r.forms.symmetric.dimensional.a);
    forms.extend(eigenvalues4(&r.forms.asymmetric.dimensional.a));
    for &lambda in &modes {
        let d = nearest(lambda, &forms);
        assert!(d <= 1e-9 * lambda.norm(), "λ = {lambda} of modes: the notes' forms' is {d:e} off");
    }
    let full = eigenvalues(&r.linearization.a);
    let k = r.forms.coupling.states;
    let rho = full.iter().map(|l| l.norm()).fold(0.0, f64::max);
    assert!(k > 0.01 && k < 0.2, "coupling {k}");
    for &lambda in &modes {
        let d = nearest(lambda, &full);
        assert!(
            d <= k * k * rho,
            "λ = {lambda} of modes: A's nearest is {d:e} away (k²ρ = {})",
            k * k * rho
        );
    }
    let slow = full.iter().filter(|l| l.norm() < 1e-3).count();
    assert_eq!(slow, 2, "{full:?}");
}

/// Issue 11: a small-amplitude nonlinear simulation agrees with the linear response. The
/// Beaver trimmed at 35 m/s, 2000 ft, an elevator step of −0.2° (nose up) from t = 0, flown
/// 5 s by the 6-DOF equations over the flat Earth (RK4, 0.01 s), against ẋ = A x + B Δu of
/// its linearization integrated with the same RK4: Δα and q at every second within 2 % of
/// their largest excursion (the nonlinear terms are of the order of the excursion over the
/// scales of the model, Δα/α-range ≈ 0.3 %; the margin is for the short-period transient).
#[test]
fn beaver_small_elevator_step_follows_the_linear_model() {
    use crate::dynamics::planet::EarthKind;
    use crate::dynamics::simulate::{Integrator, RunSettings, Setup};
    use crate::frames::transforms;
    let (mut aircraft, point, g) = beaver_trim();
    let r =
        linearize_nonlinear(&mut aircraft, &point, g, &[Output::AngleOfAttack], "trim").unwrap();
    let lin = &r.linearization;
    let step = -0.2f64.to_radians();
    let mut vehicle = aircraft.vehicle;
    for (i, &u) in point.controls.iter().enumerate() {
        vehicle.set_control_value(i, u);
    }
    vehicle.set_control_value(0, point.controls[0] + step);
    let setup = Setup {
        earth: EarthKind::Flat,
        constants: EarthConstants { flat_gravity_m_s2: g, ..EarthConstants::WGS84 },
        wind: crate::dynamics::wind::WindProfile::Still,
        initial: point.initial_condition(0.0, 0.0),
        run: RunSettings {
            duration_s: 5.0,
            output_interval_s: 1.0,
            integrator: Integrator::Rk4 { step_s: 0.01 },
        },
    };
    let samples = setup.simulate(vehicle.as_ref()).unwrap();
    assert_eq!(samples.len(), 6);
    // The linear model: RK4 on ẋ = A x + b Δδe, x the perturbation of the ten states.
    let (a, b) = (&lin.a, lin.b.column(0) * step);
    let f = |x: &nalgebra::DVector<f64>| a * x + &b;
    let mut x = nalgebra::DVector::zeros(STATE_COUNT);
    let mut linear = vec![x.clone()];
    for k in 1..=500 {
        let dt = 0.01;
        let k1 = f(&x);
        let k2 = f(&(&x + &k1 * (dt / 2.0)));
        let k3 = f(&(&x + &k2 * (dt / 2.0)));
        let k4 = f(&(&x + &k3 * dt));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        if k % 100 == 0 {
            linear.push(x.clone());
        }
    }
    let alpha_of = |s: &crate::dynamics::output::Sample| {
        let v = transforms::t_bo(s.attitude) * s.velocity_o_m_s;
        v.z().atan2(v.x())
    };
    let pairs: Vec<[f64; 4]> = samples
        .iter()
        .zip(&linear)
        .map(|(s, x)| {
            let d_alpha_linear = (lin.c.row(0) * x)[0];
            [alpha_of(s) - point.alpha_rad, d_alpha_linear, s.omega_bi_b_rad_s.y(), x[4]]
        })
        .collect();
    let alpha_excursion = pairs.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    let q_excursion = pairs.iter().map(|p| p[3].abs()).fold(0.0, f64::max);
    assert!(alpha_excursion > 1e-4 && q_excursion > 1e-4, "{pairs:?}");
    for (t, p) in pairs.iter().enumerate() {
        assert!((p[0] - p[1]).abs() <= 0.02 * alpha_excursion, "Δα at {t} s: {p:?}");
        assert!((p[2] - p[3]).abs() <= 0.02 * q_excursion, "q at {t} s: {p:?}");
    }
}

/// The Beaver linearized at 35 m/s, 2000 ft: its spiral (sideslip content 0.22, between the
/// thresholds) is named beside the Dutch roll pair, and each of the three asymmetric modes is
/// the eigenvalue nearest the notes' approximation of it.
#[test]
fn beaver_asymmetric_modes_are_named_as_the_notes_approximations_place_them() {
    let (mut aircraft, point, g) = beaver_trim();
    let r = linearize_nonlinear(&mut aircraft, &point, g, &[], "trim").unwrap();
    crate::modes::identify::tests::asymmetric_names_match_the_approximations(
        &r.extraction.condition,
        "Beaver at 35 m/s",
    );
}
