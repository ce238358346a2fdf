//! Invariants of the nonlinear simulator (`phugoid::dynamics`): conservation laws of rigid-body
//! motion, exact solutions, the order of the integrators, the quaternion norm.

use phugoid::dynamics::DynamicsError;
use phugoid::dynamics::equations::evaluate;
use phugoid::dynamics::integrators::{AdaptiveSettings, OdeSystem, dormand_prince, rk4};
use phugoid::dynamics::nesc_vehicles::NescBrick;
use phugoid::dynamics::planet::{EarthConstants, FlatEarth, Planet};
use phugoid::dynamics::simulate::{Integrator, RunSettings, simulate};
use phugoid::dynamics::state::{InitialCondition, RatesRelativeTo};
use phugoid::dynamics::vehicle::{AirState, Loads, MassProperties, Vehicle};
use phugoid::dynamics::wind::WindProfile;
use phugoid::frames::{FE, Fb, Vector};
use proptest::prelude::*;

/// A rigid body with no aerodynamic or propulsive load and a constant rotor momentum h (body
/// axes): torque-free but for the gyroscopic term.
struct FreeBody {
    mass: MassProperties,
    rotor_b_kg_m2_s: Vector<Fb>,
}

impl Vehicle for FreeBody {
    fn mass_properties(&self) -> MassProperties {
        self.mass
    }
    fn loads(&self, _air: &AirState) -> Loads {
        Loads { rotor_angular_momentum_b_kg_m2_s: self.rotor_b_kg_m2_s, ..Loads::default() }
    }
}

/// A flat Earth with g = 0 (every constant can be overridden), origin at 0° N 0° E.
fn weightless() -> FlatEarth {
    FlatEarth::new(&EarthConstants { flat_gravity_m_s2: 0.0, ..EarthConstants::WGS84 }, 0.0, 0.0)
}

fn tumbling(p: f64, q: f64, r: f64) -> InitialCondition {
    InitialCondition {
        body_rates_b_rad_s: Vector::new(p, q, r),
        rates_relative_to: RatesRelativeTo::Inertial,
        ..InitialCondition::at_rest(0.0, 0.0, 10_000.0)
    }
}

/// The rates after `duration` s of RK4 with step h.
fn rates_after(body: &FreeBody, duration: f64, h: f64) -> Vector<Fb> {
    let planet = weightless();
    let x0 = tumbling(0.5, 1.0, 1.5).state(&planet).unwrap();
    let run = RunSettings {
        duration_s: duration,
        output_interval_s: duration,
        integrator: Integrator::Rk4 { step_s: h },
    };
    let (samples, _) = simulate(&planet, body, &WindProfile::Still, &x0, &run).unwrap();
    samples.last().unwrap().omega_bi_b_rad_s
}

fn brick_body() -> FreeBody {
    FreeBody { mass: NescBrick::undamped().mass, rotor_b_kg_m2_s: Vector::zero() }
}

/// RK4 is 4th order: halving the step cuts the error of the tumbling brick's rates 16-fold
/// (the error measured against a run at 1/16 of the finest step).
#[test]
fn rk4_converges_at_fourth_order() {
    let body = brick_body();
    let reference = rates_after(&body, 5.0, 0.05 / 64.0);
    let errors: Vec<f64> = [0.05, 0.025, 0.0125]
        .iter()
        .map(|&h| (rates_after(&body, 5.0, h) - reference).norm())
        .collect();
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!((3.8..4.3).contains(&order), "observed order {order} (errors {errors:?})");
    }
}

/// Over 10⁶ RK4 steps of the tumbling brick the attitude quaternion stays on the unit sphere
/// to 1e-12. The full equations cost too much for 10⁶ steps in a debug test build, so this
/// integrates the brick's rotational half alone, with the same pieces the simulator uses: the
/// brick's inertia, [`phugoid::frames::Quaternion::derivative`], [`rk4`] and the simulator's
/// projection (division by the norm after every step, through the [`OdeSystem`] of
/// [`Flight`](phugoid::dynamics::simulate::Flight), applied to the full 13-state layout).
#[test]
fn quaternion_norm_holds_over_a_million_steps() {
    use phugoid::dynamics::simulate::Flight;
    use phugoid::frames::Quaternion;
    struct Rotation<'a> {
        inertia: nalgebra::Matrix3<f64>,
        inverse: nalgebra::Matrix3<f64>,
        flight: Flight<'a, FlatEarth, FreeBody, WindProfile>,
    }
    impl OdeSystem<13> for Rotation<'_> {
        fn rate(&self, _t: f64, x: &[f64; 13]) -> Result<[f64; 13], DynamicsError> {
            let q = Quaternion::<Fb, FE>::normalized_unchecked(x[6], x[7], x[8], x[9])?;
            let w = nalgebra::Vector3::new(x[10], x[11], x[12]);
            let dq = q.derivative(Vector::from_components(w)).components_per_s();
            let dw = self.inverse * (-w.cross(&(self.inertia * w)));
            Ok([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, dq[0], dq[1], dq[2], dq[3], dw.x, dw.y, dw.z])
        }
        fn project(&self, x: &mut [f64; 13]) {
            self.flight.project(x);
        }
    }
    let planet = weightless();
    let body = brick_body();
    let x0 = tumbling(10f64.to_radians(), 20f64.to_radians(), 30f64.to_radians())
        .state(&planet)
        .unwrap()
        .to_array();
    let system = Rotation {
        inertia: body.mass.inertia_kg_m2(),
        inverse: body.mass.inverse_inertia_per_kg_m2(),
        flight: Flight { planet: &planet, vehicle: &body, wind: &WindProfile::Still },
    };
    let mut worst = 0.0_f64;
    rk4(&system, 0.0, x0, 0.001, 1_000_000, 1000, |_, x| {
        let n = x[6..10].iter().map(|q| q * q).sum::<f64>().sqrt();
        worst = worst.max((n - 1.0).abs());
        Ok(None)
    })
    .unwrap();
    assert!(worst < 1e-12, "quaternion norm drifted by {worst:e}");
}

/// Free fall over the flat Earth is ½gt² exactly (RK4 integrates a quadratic exactly), and the
/// body stays level.
#[test]
fn flat_earth_free_fall_is_half_g_t_squared() {
    let planet = FlatEarth::new(&EarthConstants::WGS84, 0.9, 0.1);
    let x0 = InitialCondition::at_rest(0.9, 0.1, 5000.0).state(&planet).unwrap();
    let run = RunSettings {
        duration_s: 20.0,
        output_interval_s: 1.0,
        integrator: Integrator::Rk4 { step_s: 0.05 },
    };
    let body = brick_body();
    let (samples, _) = simulate(&planet, &body, &WindProfile::Still, &x0, &run).unwrap();
    let g = EarthConstants::WGS84.flat_gravity_m_s2;
    for s in &samples {
        let want = 5000.0 - 0.5 * g * s.time_s * s.time_s;
        assert!(
            (s.altitude_m - want).abs() < 1e-9,
            "t = {}: h {} m, want {want} m",
            s.time_s,
            s.altitude_m
        );
        assert!((s.velocity_o_m_s.z() - g * s.time_s).abs() < 1e-10);
        assert!((s.latitude_rad - 0.9).abs() < 1e-15 && s.attitude.theta_rad.abs() < 1e-15);
    }
}

/// The gyroscopic moment of a rotor (notes §3-6): with h_e along X_b and a pitch rate q, the
/// moment equation gives I_zz ṙ = q h_e and nothing about X or Y (derived by hand from
/// I ω̇ = −ω × (Iω + h) with ω = (0, q, 0), h = (h_e, 0, 0), principal axes).
#[test]
fn rotor_momentum_couples_pitch_rate_into_yaw() {
    let (h_e, q) = (3.0, 0.2);
    let body = FreeBody {
        mass: MassProperties::new(100.0, 10.0, 20.0, 25.0, 0.0, 0.0, 0.0).unwrap(),
        rotor_b_kg_m2_s: Vector::new(h_e, 0.0, 0.0),
    };
    let planet = weightless();
    let x0 = tumbling(0.0, q, 0.0).state(&planet).unwrap();
    let (rate, _) = evaluate(&planet, &body, &WindProfile::Still, 0.0, &x0).unwrap();
    let w_dot = rate.omega_rate_b_rad_s2;
    assert!((w_dot.z() - q * h_e / 25.0).abs() < 1e-15, "r-dot {}", w_dot.z());
    assert!(w_dot.x().abs() < 1e-15 && w_dot.y().abs() < 1e-15);
}

/// Dormand–Prince dense output on ẋ = (v, −x) (x = cos t): every output instant between steps
/// within 1e-8 of the exact solution at rtol = atol = 1e-10, with steps much longer than the
/// output interval.
#[test]
fn dormand_prince_dense_output_follows_the_exact_solution() {
    struct Oscillator;
    impl OdeSystem<2> for Oscillator {
        fn rate(&self, _t: f64, x: &[f64; 2]) -> Result<[f64; 2], DynamicsError> {
            Ok([x[1], -x[0]])
        }
    }
    let settings = AdaptiveSettings {
        rtol: 1e-10,
        atol: 1e-10,
        initial_step_s: 0.1,
        max_step_s: 1.0,
        min_step_s: 1e-9,
    };
    let mut outputs = 0;
    let (_, stats) = dormand_prince(&Oscillator, 0.0, [1.0, 0.0], 20.0, 0.01, &settings, |t, x| {
        outputs += 1;
        assert!((x[0] - t.cos()).abs() < 1e-8, "t = {t}: x {} want {}", x[0], t.cos());
        assert!((x[1] + t.sin()).abs() < 1e-8);
        Ok(())
    })
    .unwrap();
    assert_eq!(outputs, 2001);
    assert!(stats.accepted_steps < 600, "{} steps for 2000 outputs", stats.accepted_steps);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Torque-free motion of any rigid body, products of inertia included (J_xz, J_xy, J_yz),
    /// and with a rotor: the kinetic energy ½ωᵀIω and the angular momentum Iω + h in inertial
    /// space are conserved (checked in body axes through |Iω + h| and ½ωᵀIω).
    #[test]
    fn torque_free_body_conserves_energy_and_momentum(
        ixx in 1.0..10.0_f64, iyy in 1.0..10.0_f64, izz in 1.0..10.0_f64,
        jxz in -0.3..0.3_f64, jxy in -0.2..0.2_f64, jyz in -0.2..0.2_f64,
        p in -1.0..1.0_f64, q in -1.0..1.0_f64, r in -1.0..1.0_f64,
        h_e in 0.0..2.0_f64,
    ) {
        let mass = MassProperties::new(50.0, ixx, iyy, izz, jxy, jxz * ixx.min(izz), jyz)
            .expect("positive definite for these ranges");
        let rotor = Vector::new(h_e, 0.0, 0.0);
        let body = FreeBody { mass, rotor_b_kg_m2_s: rotor };
        let planet = weightless();
        let x0 = tumbling(p, q, r).state(&planet).unwrap();
        let run = RunSettings { duration_s: 5.0, output_interval_s: 0.5, integrator: Integrator::Rk4 { step_s: 0.002 } };
        let (samples, _) = simulate(&planet, &body, &WindProfile::Still, &x0, &run).unwrap();
        let i = mass.inertia_kg_m2();
        let invariants = |w: Vector<Fb>| {
            let w = w.components();
            (0.5 * w.dot(&(i * w)), (i * w + rotor.components()).norm())
        };
        let (e0, h0) = invariants(samples[0].omega_bi_b_rad_s);
        for s in &samples {
            let (e, h) = invariants(s.omega_bi_b_rad_s);
            prop_assert!((e - e0).abs() <= 1e-9 * e0.max(1e-3), "energy {e} vs {e0}");
            prop_assert!((h - h0).abs() <= 1e-9 * h0.max(1e-3), "|H| {h} vs {h0}");
        }
    }
}

/// A planet's position and location invert each other (the initial condition lands where it
/// was asked for).
#[test]
fn flat_earth_position_and_location_invert() {
    let planet = FlatEarth::new(&EarthConstants::NESC, 0.6, -1.3);
    let g = phugoid::earth::Geodetic {
        latitude_rad: 0.6001,
        longitude_rad: -1.2999,
        altitude_m: 1234.0,
    };
    let back = planet.locate(planet.position(g).unwrap()).unwrap().geodetic();
    assert!((back.latitude_rad - g.latitude_rad).abs() < 1e-15);
    assert!((back.longitude_rad - g.longitude_rad).abs() < 1e-15);
    assert!((back.altitude_m - g.altitude_m).abs() < 1e-9);
}

/// The Citation 500 cruise condition as a derivative build-up vehicle, flown nonlinearly on a
/// flat Earth (g = g₀, the weight of the condition's C_X0 and C_Z0) from its reference flight,
/// against the linear response of `phugoid::response` to the same input, over 20 s, sampled
/// at 0.01 s (RK4 at 0.0025 s: the pulse's end falls inside the steps' last stages, an error
/// of the order of the step). Returns, for the excited motion's four channels, the largest
/// |nonlinear − linear| over the largest |linear|, and for the other motion's four channels
/// (which the linear models leave at zero: the motions decouple) the largest nonlinear value,
/// in SI (m/s, rad, rad/s).
fn nonlinear_minus_linear(control: phugoid::response::ControlInput) -> ([f64; 4], [f64; 4]) {
    use phugoid::aircraft::database;
    use phugoid::dynamics::derivative_vehicle::DerivativeVehicle;
    use phugoid::frames::transforms::t_bo;
    use phugoid::frames::{EulerAngles, FO};
    use phugoid::response::{self, Excitation, TimeGrid};
    // The linear models from the same primary data as the vehicle: μc, μb, CL, CX0 and CZ0
    // derived from m, ρ, V and the geometry, not as the table rounded them (μb = 15.5 for the
    // derived 15.549: a first-order difference of 0.3 %).
    let cruise = database::builtin("citation-500").unwrap().conditions[0]
        .to_builder()
        .without_given_values()
        .build()
        .unwrap();
    let symmetric = control.surface.is_symmetric();
    let excitation = Excitation { controls: vec![control], initial: vec![] };
    let vehicle = DerivativeVehicle::new(&cruise, excitation.clone()).unwrap();
    let (v0, theta0) = (vehicle.reference_airspeed_m_s(), vehicle.reference_pitch_rad());
    let planet = FlatEarth::new(&EarthConstants::WGS84, 0.0, 0.0);
    let initial = InitialCondition {
        velocity_o_m_s: Vector::<FO>::new(v0 * theta0.cos(), 0.0, -v0 * theta0.sin()),
        attitude: EulerAngles { psi_rad: 0.0, theta_rad: theta0, phi_rad: 0.0 },
        ..InitialCondition::at_rest(0.0, 0.0, 2000.0)
    };
    let (duration, h) = (20.0, 0.01);
    let run = RunSettings {
        duration_s: duration,
        output_interval_s: h,
        integrator: Integrator::Rk4 { step_s: h / 4.0 },
    };
    let x0 = initial.state(&planet).unwrap();
    let (samples, _) = simulate(&planet, &vehicle, &WindProfile::Still, &x0, &run).unwrap();
    let grid = TimeGrid::from_duration_and_step(duration, h).unwrap();
    let (linear, channels): (_, [&str; 4]) = if symmetric {
        let r = response::symmetric(&cruise, &excitation, &grid).unwrap();
        (r, ["u_m_s", "alpha_rad", "theta_rad", "q_rad_s"])
    } else {
        let r = response::asymmetric(&cruise, &excitation, &grid).unwrap();
        (r, ["beta_rad", "phi_rad", "p_rad_s", "r_rad_s"])
    };
    // (u, α, θ, q) and (β, φ, p, r) changes from the reference flight.
    let motions = |s: &phugoid::dynamics::output::Sample| -> ([f64; 4], [f64; 4]) {
        let v = t_bo(s.attitude) * s.velocity_o_m_s;
        let w = s.omega_bi_b_rad_s;
        (
            [v.norm() - v0, v.z().atan2(v.x()), s.attitude.theta_rad - theta0, w.y()],
            [(v.y() / v.norm()).asin(), s.attitude.phi_rad, w.x(), w.z()],
        )
    };
    assert_eq!(samples.len(), linear[channels[0]].len());
    let mut excited = [0.0; 4];
    let mut other = [0.0_f64; 4];
    for (i, name) in channels.iter().enumerate() {
        let lin = &linear[*name];
        let peak = lin.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let mut diff = 0.0_f64;
        for (s, l) in samples.iter().zip(lin) {
            let (sym, asym) = motions(s);
            let (ours, theirs) = if symmetric { (sym, asym) } else { (asym, sym) };
            diff = diff.max((ours[i] - l).abs());
            other[i] = other[i].max(theirs[i].abs());
        }
        excited[i] = diff / peak;
    }
    (excited, other)
}

/// A 0.001 rad elevator step and a 0.001 rad, 1 s rudder pulse flown nonlinearly with the
/// derivative build-up agree with the linear responses of `phugoid::response`, and what the
/// linear models leave out is of second order in the amplitude A: at 2A it is four times as
/// large.
///
/// - Elevator step: the symmetric channels' difference (the phugoid's û reaches 1.5 %: a few
///   per cent of the peak); the asymmetric channels stay at zero by symmetry.
/// - Rudder pulse: the asymmetric channels are odd in A (a mirrored pulse gives the mirrored
///   motion), so their difference has no A² term and stays at the integration's 1e-3; the A²
///   term shows in the symmetric channels, which the rudder moves only nonlinearly (the linear
///   models decouple the motions).
#[test]
fn derivative_vehicle_agrees_with_the_linear_responses_to_second_order() {
    use phugoid::response::{ControlInput, Surface};
    let step = |a| ControlInput::step(Surface::Elevator, a);
    let (small, other_small) = nonlinear_minus_linear(step(0.001));
    let (large, other_large) = nonlinear_minus_linear(step(0.002));
    for i in 0..4 {
        // Relative differences: the absolute ratio is 2 × the relative one.
        let ratio = 2.0 * large[i] / small[i];
        println!(
            "elevator step, symmetric channel {i}: |NL − L|/peak {:.3e} at 0.001 rad, {:.3e} at 0.002 rad, absolute ratio {ratio:.3}",
            small[i], large[i]
        );
        assert!(small[i] < 0.05, "channel {i}: agree to 5 % of the peak: {}", small[i]);
        assert!((ratio - 4.0).abs() < 0.2, "channel {i}: second order, ratio {ratio}");
        assert!(other_small[i] < 1e-12 && other_large[i] < 1e-12, "no asymmetric motion");
    }
    let pulse = |a| ControlInput::pulse(Surface::Rudder, a, 1.0);
    let (small, other_small) = nonlinear_minus_linear(pulse(0.001));
    let (large, other_large) = nonlinear_minus_linear(pulse(0.002));
    for i in 0..4 {
        let ratio = other_large[i] / other_small[i];
        println!(
            "rudder pulse: asymmetric channel {i} |NL − L|/peak {:.3e}; symmetric channel {i} max {:.3e} at 0.001 rad, {:.3e} at 0.002 rad, ratio {ratio:.3}",
            small[i], other_small[i], other_large[i]
        );
        assert!(small[i] < 1e-3 && large[i] < 1e-3, "channel {i}: {} {}", small[i], large[i]);
        assert!((ratio - 4.0).abs() < 0.2, "symmetric channel {i}: second order, ratio {ratio}");
    }
}
