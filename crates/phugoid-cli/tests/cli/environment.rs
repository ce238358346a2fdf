//! `phugoid atmosphere`, `phugoid airdata` and `phugoid attitude`, end to end.
//!
//! Expected numbers are reference values (the US-1976 tables of
//! `validation/us1976/PROVENANCE.md`, the NESC case-12 trim state of NASA/TM-2015-218675 in
//! `validation/nesc/REFERENCE_VALUES.md`) or closed forms written out here (quaternion half-angle
//! formulas, the 3-2-1 and 3-1-3 direction-cosine matrices).

use crate::support::{phugoid, stderr, stdout};
use serde_json::Value;

/// JSON carries full double precision; the published tables print six digits: agree to half a
/// unit in the sixth digit.
const SIX_DIGITS_REL: f64 = 5e-6;
/// Closed forms evaluated here against the command's JSON: rounding only.
const CLOSED_FORM_TOL: f64 = 1e-12;

fn json(args: &[&str]) -> Value {
    let out = phugoid(args);
    assert!(out.status.success(), "phugoid {args:?} failed: {}", stderr(&out));
    serde_json::from_str(&stdout(&out))
        .unwrap_or_else(|e| panic!("JSON from {args:?}: {e}\n{}", stdout(&out)))
}

fn num(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("key {key} in {v}"))
}

fn assert_rel(what: &str, got: f64, want: f64, rel: f64) {
    let err = (got / want - 1.0).abs();
    assert!(err <= rel, "{what}: want {want}, got {got}, relative error {err:.2e}");
}

#[test]
fn atmosphere_table_has_units_and_published_values() {
    let out = phugoid(&["atmosphere", "0", "1000", "11000", "20000"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    for header in ["Z [m]", "T [K]", "p [Pa]", "rho [kg/m3]", "a [m/s]", "mu [Pa s]"] {
        assert!(text.contains(header), "header {header} in:\n{text}");
    }
    // US-1976 (validation/us1976) at Z = 11 000 m: 216.774 K, 22 700.0 Pa, 0.364802 kg/m³.
    let row = text.lines().find(|l| l.trim_start().starts_with("11000")).expect("row 11000");
    for want in ["216.774", "22700.0", "0.364802", "295.154"] {
        assert!(row.contains(want), "want {want} in row: {row}");
    }
}

#[test]
fn atmosphere_json_keys_and_values() {
    let v = json(&["atmosphere", "0", "1000", "11000", "20000", "--json"]);
    let rows = v.as_array().expect("a list");
    assert_eq!(rows.len(), 4);
    // (Z m, T K, p Pa, ρ kg/m³, a m/s, μ Pa·s): US-1976, validation/us1976.
    let want = [
        (0.0, 288.150, 101_325.0, 1.22500, 340.294, 1.7894e-5),
        (1000.0, 281.651, 89_876.3, 1.11166, 336.435, 1.7579e-5),
        (11000.0, 216.774, 22_700.0, 0.364802, 295.154, 1.4223e-5),
        (20000.0, 216.650, 5529.31, 0.0889099, 295.070, 1.4216e-5),
    ];
    for (row, (z, t, p, rho, a, mu)) in rows.iter().zip(want) {
        assert_eq!(num(row, "altitude_m"), z);
        assert_rel("temperature_K", num(row, "temperature_K"), t, SIX_DIGITS_REL);
        assert_rel("pressure_Pa", num(row, "pressure_Pa"), p, SIX_DIGITS_REL);
        assert_rel("density_kg_m3", num(row, "density_kg_m3"), rho, SIX_DIGITS_REL);
        assert_rel("speed_of_sound_m_s", num(row, "speed_of_sound_m_s"), a, SIX_DIGITS_REL);
        // μ is printed to five digits.
        assert_rel("dynamic_viscosity_Pa_s", num(row, "dynamic_viscosity_Pa_s"), mu, 5e-5);
    }
}

#[test]
fn atmosphere_feet_and_offset() {
    // US-1976 English units (validation/us1976): 30 000 ft, 411.8389 °R, 629.668 lbf/ft².
    let v = json(&["atmosphere", "30000", "--unit", "ft", "--offset", "10", "--json"]);
    let row = &v[0];
    assert_rel("altitude_m", num(row, "altitude_m"), 9144.0, 1e-15);
    assert_rel("temperature_K", num(row, "temperature_K"), 411.8389 / 1.8 + 10.0, 1e-6);
    assert_rel("pressure_Pa", num(row, "pressure_Pa"), 629.668 * 47.880_259, 2e-6);
    // ISA + 10 K: standard pressure, density from the gas law at the offset temperature.
    let r = 8.314_32 / 0.028_964_4;
    let rho = num(row, "pressure_Pa") / (r * num(row, "temperature_K"));
    assert_rel("density_kg_m3", num(row, "density_kg_m3"), rho, CLOSED_FORM_TOL);
}

#[test]
fn atmosphere_out_of_range_is_exit_1_with_the_range() {
    let out = phugoid(&["atmosphere", "0", "90000"]);
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(err.contains("90000") && err.contains("-5000 to 86000 m"), "{err}");
    assert!(stdout(&out).is_empty(), "no partial table: {}", stdout(&out));
}

#[test]
fn atmosphere_bad_input_is_exit_2_naming_the_argument() {
    for (args, names) in [
        (vec!["atmosphere", "abc"], "ALTITUDE"),
        (vec!["atmosphere", "nan"], "ALTITUDE"),
        (vec!["atmosphere", "1000", "--unit", "yards"], "--unit"),
        (vec!["atmosphere", "1000", "--offset", "inf"], "--offset"),
    ] {
        let out = phugoid(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(names), "{args:?} names {names}: {}", stderr(&out));
    }
}

#[test]
fn airdata_cas_120kt_at_3048m() {
    let v = json(&["airdata", "--altitude", "3048", "--cas", "120kt", "--json"]);
    let kt = 1852.0 / 3600.0;
    assert_rel("cas_m_s", num(&v, "cas_m_s"), 120.0 * kt, 1e-12);
    // Second derivation of TAS from CAS: the subsonic St Venant relations written out here,
    // with p, a, ρ at 3048 m from the command's JSON (validated by the US-1976 tests).
    let (p, a, rho) =
        (num(&v, "pressure_Pa"), num(&v, "speed_of_sound_m_s"), num(&v, "density_kg_m3"));
    let (p0, a0) = (101_325.0, (1.4 * 8.314_32 / 0.028_964_4 * 288.15_f64).sqrt());
    let qc = p0 * ((1.0 + 0.2 * (120.0 * kt / a0).powi(2)).powf(3.5) - 1.0);
    let mach = (5.0 * ((qc / p + 1.0).powf(2.0 / 7.0) - 1.0)).sqrt();
    assert_rel("mach", num(&v, "mach"), mach, 1e-12);
    assert_rel("tas_m_s", num(&v, "tas_m_s"), mach * a, 1e-12);
    assert_rel("eas_m_s", num(&v, "eas_m_s"), mach * a * (rho / 1.225).sqrt(), 1e-12);
    assert_rel(
        "dynamic_pressure_Pa",
        num(&v, "dynamic_pressure_Pa"),
        0.5 * rho * (mach * a).powi(2),
        1e-12,
    );
}

/// NESC case 12 (NASA/TM-2015-218675; validation/nesc/REFERENCE_VALUES.md): 30 013 ft,
/// Mach 2.0104687, q̄ = 1780.523 lbf/ft².
#[test]
fn airdata_supersonic_nesc_case_12() {
    let v = json(&["airdata", "--altitude", "30013ft", "--mach", "2.0104687", "--json"]);
    assert_rel("dynamic_pressure_Pa", num(&v, "dynamic_pressure_Pa"), 1780.523 * 47.880_259, 1e-5);
    // The TAS is √2 · 1414.2136 ft/s (V_N = V_E) in the case.
    assert_rel("tas_m_s", num(&v, "tas_m_s"), 2f64.sqrt() * 1414.2136 * 0.3048, 1e-5);
    // Supersonic CAS is above a0 and round-trips through --cas.
    let cas = num(&v, "cas_m_s");
    assert!(cas > 340.294, "CAS {cas} m/s above a0 for this q_c");
    let back = json(&["airdata", "--altitude", "30013ft", "--cas", &format!("{cas}m/s"), "--json"]);
    assert_rel("mach via CAS", num(&back, "mach"), 2.0104687, 1e-12);
}

#[test]
fn airdata_units_and_errors() {
    let a = json(&["airdata", "--altitude", "1000", "--tas", "360km/h", "--json"]);
    assert_rel("tas_m_s from km/h", num(&a, "tas_m_s"), 100.0, 1e-14);
    let b = json(&["airdata", "--altitude", "1000", "--tas", "100", "--json"]);
    assert_rel("tas_m_s bare number is m/s", num(&b, "tas_m_s"), 100.0, 1e-14);
    let c = json(&["airdata", "--altitude", "1000", "--tas", "328.0839895013123ft/s", "--json"]);
    assert_rel("tas_m_s from ft/s", num(&c, "tas_m_s"), 100.0, 1e-14);
    for (args, names) in [
        (vec!["airdata", "--altitude", "3048", "--cas", "120knots"], "--cas"),
        (vec!["airdata", "--altitude", "3048", "--cas", "-5kt"], "--cas"),
        (vec!["airdata", "--altitude", "3048"], "--tas"),
        (vec!["airdata", "--altitude", "3048", "--tas", "1", "--mach", "0.3"], "--mach"),
        (vec!["airdata", "--altitude", "3mi", "--tas", "100"], "--altitude"),
    ] {
        let out = phugoid(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(names), "{args:?} names {names}: {}", stderr(&out));
    }
    let out = phugoid(&["airdata", "--altitude", "-6000", "--tas", "100"]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).contains("-5000 to 86000 m"), "{}", stderr(&out));
}

/// Quaternion of the 3-2-1 Euler angles by the half-angle formulas; DCM written out.
fn closed_form_321(psi: f64, theta: f64, phi: f64) -> ([f64; 4], [[f64; 3]; 3]) {
    let (sf, cf) = (phi / 2.0).sin_cos();
    let (st, ct) = (theta / 2.0).sin_cos();
    let (sp, cp) = (psi / 2.0).sin_cos();
    let q = [
        cf * ct * cp + sf * st * sp,
        sf * ct * cp - cf * st * sp,
        cf * st * cp + sf * ct * sp,
        cf * ct * sp - sf * st * cp,
    ];
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    let m = [
        [ct * cp, ct * sp, -st],
        [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
        [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct],
    ];
    (q, m)
}

#[test]
fn attitude_euler_to_quaternion_and_dcm() {
    let v = json(&["attitude", "--euler", "30,10,5", "--json"]);
    let (q, m) = closed_form_321(30f64.to_radians(), 10f64.to_radians(), 5f64.to_radians());
    let got_q: Vec<f64> =
        v["quaternion"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    for n in 0..4 {
        assert!((got_q[n] - q[n]).abs() < CLOSED_FORM_TOL, "q{n}: want {}, got {}", q[n], got_q[n]);
    }
    for i in 0..3 {
        for j in 0..3 {
            let got = v["dcm"][i][j].as_f64().unwrap();
            assert!(
                (got - m[i][j]).abs() < CLOSED_FORM_TOL,
                "dcm[{i}][{j}]: want {}, got {got}",
                m[i][j]
            );
        }
    }
    assert_eq!(v["sequence"], "3-2-1");
    let e: Vec<f64> =
        v["euler_deg"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    for (got, want) in e.iter().zip([30.0, 10.0, 5.0]) {
        assert!((got - want).abs() < 1e-9, "euler_deg want {want}, got {got}");
    }
    // Negative angles are values, not flags.
    let neg = json(&["attitude", "--euler", "-30,-10,-5", "--json"]);
    let e: Vec<f64> =
        neg["euler_deg"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    for (got, want) in e.iter().zip([-30.0, -10.0, -5.0]) {
        assert!((got - want).abs() < 1e-9, "euler_deg want {want}, got {got}");
    }
    // The table output names the representation; q0 as the closed form gives it, not as an
    // earlier run printed it.
    let text = stdout(&phugoid(&["attitude", "--euler", "30,10,5", "--to", "quaternion"]));
    let q0 = format!("{:.9}", q[0]);
    assert!(text.contains("scalar first") && text.contains(&q0), "want q0 = {q0}: {text}");
}

/// 3-1-3 angles printed by the command rebuild the same DCM through the 3-1-3 closed form
/// T = T_z(a3) T_x(a2) T_z(a1).
#[test]
fn attitude_euler_to_313() {
    let v = json(&["attitude", "--euler", "30,10,5", "--to", "euler:3-1-3", "--json"]);
    assert_eq!(v["sequence"], "3-1-3");
    let e: Vec<f64> = v["euler_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap().to_radians())
        .collect();
    let (s1, c1) = e[0].sin_cos();
    let (s2, c2) = e[1].sin_cos();
    let (s3, c3) = e[2].sin_cos();
    let m313 = [
        [c3 * c1 - s3 * c2 * s1, c3 * s1 + s3 * c2 * c1, s3 * s2],
        [-s3 * c1 - c3 * c2 * s1, -s3 * s1 + c3 * c2 * c1, c3 * s2],
        [s2 * s1, -s2 * c1, c2],
    ];
    let (_, m) = closed_form_321(30f64.to_radians(), 10f64.to_radians(), 5f64.to_radians());
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (m313[i][j] - m[i][j]).abs() < 1e-9,
                "[{i}][{j}]: 3-2-1 {} vs 3-1-3 {}",
                m[i][j],
                m313[i][j]
            );
        }
    }
}

#[test]
fn attitude_from_quaternion_and_dcm() {
    let (q, m) = closed_form_321(0.4, -0.3, 1.2);
    let q_text = q.map(|x| format!("{x}")).join(",");
    let v = json(&["attitude", "--quaternion", &q_text, "--to", "euler", "--json"]);
    let e: Vec<f64> =
        v["euler_deg"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    for (got, want) in e.iter().zip([0.4f64, -0.3, 1.2].map(f64::to_degrees)) {
        assert!((got - want).abs() < 1e-9, "from quaternion: want {want} deg, got {got} deg");
    }
    let m_text = m.iter().flatten().map(|x| format!("{x}")).collect::<Vec<_>>().join(",");
    let v = json(&["attitude", "--dcm", &m_text, "--json"]);
    let got_q: Vec<f64> =
        v["quaternion"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    for n in 0..4 {
        assert!((got_q[n] - q[n]).abs() < 1e-12, "from dcm q{n}: want {}, got {}", q[n], got_q[n]);
    }
}

#[test]
fn attitude_bad_input_is_exit_2_naming_the_argument() {
    for (args, names) in [
        (vec!["attitude", "--euler", "30,10"], "--euler"),
        (vec!["attitude", "--euler", "30,x,5"], "--euler"),
        (vec!["attitude", "--euler", "30,nan,5"], "--euler"),
        (vec!["attitude", "--euler", "30,10,5", "--to", "euler:3-3-1"], "--to"),
        (vec!["attitude", "--euler", "30,10,5", "--to", "rodrigues"], "--to"),
        (vec!["attitude", "--euler", "30,10,5", "--sequence", "1-1-2"], "--sequence"),
        (vec!["attitude", "--quaternion", "1,1,0,0"], "--quaternion"),
        (vec!["attitude", "--dcm", "1,0,0,0,1,0,0,0,-1"], "--dcm"),
        (vec!["attitude"], "--euler"),
    ] {
        let out = phugoid(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(names), "{args:?} names {names}: {}", stderr(&out));
    }
}

/// A failing standard output (a full disk) is a data error with an `error:` line, never the
/// panic of `print!` (exit 101) that these commands gave before.
#[cfg(target_os = "linux")]
#[test]
fn a_failing_stdout_is_an_error_not_a_panic() {
    for args in [
        &["atmosphere", "0", "1000"][..],
        &["airdata", "--altitude", "0", "--cas", "100"],
        &["attitude", "--euler", "30,10,5", "--to", "all"],
    ] {
        let o = crate::support::phugoid_stdout_to(args, "/dev/full");
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.starts_with("error: ") && !err.contains("panicked"), "{args:?}: {err}");
    }
}

/// A speed past f64 range in the Pitot relations printed "impact pressure must be finite and
/// non-negative, got NaN Pa"; now the error names the speed given.
#[test]
fn airdata_huge_speed_is_named_not_nan() {
    for (flag, what) in [
        ("--tas", "true airspeed"),
        ("--eas", "true airspeed"),
        ("--cas", "calibrated airspeed"),
        ("--mach", "true airspeed"),
    ] {
        let o = phugoid(&["airdata", "--altitude", "0", flag, "1e300"]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{flag}: {err}");
        assert!(err.starts_with(&format!("error: {flag}\nCaused by: {what} ")), "{flag}: {err}");
        assert!(err.contains("is too large") && !err.contains("NaN"), "{flag}: {err}");
    }
}

/// A bad --offset was blamed on the altitude ("altitude 0 m: the model covers 0 to 86000 m"),
/// and an offset so large that the viscosity overflows printed `inf`.
#[test]
fn atmosphere_bad_offset_is_blamed_on_the_offset() {
    for offset in ["-300", "1e300"] {
        for args in [
            &["atmosphere", "0", "--offset", offset][..],
            &["airdata", "--altitude", "0", "--cas", "50", "--offset", offset],
        ] {
            let o = phugoid(args);
            let (out, err) = (stdout(&o), stderr(&o));
            assert_eq!(o.status.code(), Some(1), "{args:?}: {out}{err}");
            assert!(err.starts_with("error: --offset "), "{args:?}: {err}");
            assert!(err.contains("Caused by: temperature offset"), "{args:?}: {err}");
            assert!(!out.contains("inf") && !err.contains("model covers"), "{args:?}: {out}{err}");
        }
    }
}

/// Attitude edge cases: an overflowing quaternion norm and a DCM entry near f64::MAX printed
/// `inf` in their errors; the identity DCM printed "-0.000000000" for θ.
#[test]
fn attitude_overflow_and_negative_zero() {
    let o = phugoid(&["attitude", "--quaternion", "1e308,1e308,0,0"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(
        err,
        "error: --quaternion: the norm overflows f64; give a unit quaternion q0,q1,q2,q3\n"
    );
    let o = phugoid(&["attitude", "--dcm", "1e308,0,0,0,1,0,0,0,1"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.starts_with("error: --dcm: T11 = ") && !err.contains("inf"), "{err}");
    let o = phugoid(&["attitude", "--dcm", "1,0,0,0,1,0,0,0,1", "--to", "all"]);
    let out = stdout(&o);
    assert!(o.status.success() && !out.contains("-0.0"), "{out}");
    let o = phugoid(&["attitude", "--dcm", "1,0,0,0,1,0,0,0,1", "--to", "all", "--json"]);
    assert!(!stdout(&o).contains("-0.0"), "{}", stdout(&o));
}

/// `--sequence` with `--quaternion` or `--dcm` was silently ignored; it is a usage error now.
#[test]
fn attitude_sequence_without_euler_is_a_usage_error() {
    for args in [
        &["attitude", "--quaternion", "1,0,0,0", "--sequence", "3-1-3"][..],
        &["attitude", "--dcm", "1,0,0,0,1,0,0,0,1", "--sequence", "3-1-3"],
    ] {
        let o = phugoid(args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.starts_with("error: --sequence applies to --euler only"), "{err}");
    }
    let o = phugoid(&["attitude", "--euler", "30,10,5", "--sequence", "3-1-3", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// The not-a-rotation error printed `|T Tᵀ − I| = 3e0, det = 2` with the raw Display of f64
/// (and up to 17 digits for an inexact determinant); it prints fixed precision now.
#[test]
fn dcm_not_a_rotation_prints_fixed_precision() {
    let o = phugoid(&["attitude", "--dcm", "0.5,0,0,0,1,0,0,0,1"]);
    assert_eq!(o.status.code(), Some(2));
    // T Tᵀ − I = diag(−0.75, 0, 0): by hand.
    assert_eq!(
        stderr(&o),
        "error: --dcm: matrix is not a rotation: |T Tᵀ − I| = 7.500e-1, det = 0.500000 (want 0 and +1) (tolerance 0.001)\n"
    );
    let o = phugoid(&["attitude", "--dcm", "2,0,0,0,1,0,0,0,1"]);
    assert_eq!(
        stderr(&o),
        "error: --dcm: T11 = 2 is not a direction cosine (entries lie in [-1, 1])\n"
    );
}

/// The row of a table whose first cell is `first`.
fn row_starting<'a>(text: &'a str, first: &str) -> &'a str {
    text.lines()
        .find(|l| l.split_whitespace().next() == Some(first))
        .unwrap_or_else(|| panic!("no row {first} in:\n{text}"))
}

/// Below sea level (issue 9 §4): US-1976 Table I at Z = −500 m, T = 291.400 K,
/// p = 1.0748E+05 Pa, ρ = 1.2849 kg/m³ (validation/us1976/PROVENANCE.md). Refused on main.
#[test]
fn atmosphere_below_sea_level_to_minus_5_km() {
    let out = phugoid(&["atmosphere", "--", "-500"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    let row = row_starting(&text, "-500");
    for want in ["291.400", "107478", "1.28489"] {
        assert!(row.contains(want), "want {want} in row: {row}");
    }
    let v = json(&["atmosphere", "-5000", "--json"]);
    assert_eq!(num(&v[0], "altitude_m"), -5000.0);
    let out = phugoid(&["atmosphere", "--", "-5001"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("-5000 to 86000 m"), "{}", stderr(&out));
}

/// Unit suffixes on the positional altitudes (issue 9 §4): 36089ft is Z = 10 999.93 m
/// (0.3048 m/ft); FL350 is the pressure altitude 35 000 ft, H = 10 668 m geopotential, so
/// Z = r0 H/(r0 − H) = 10 685.93 m; the table shows what each was read as.
#[test]
fn atmosphere_altitudes_take_unit_suffixes_and_flight_levels() {
    let out = phugoid(&["atmosphere", "36089ft", "FL350", "1000"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.lines().nth(1).unwrap().starts_with("given"), "{text}");
    assert!(row_starting(&text, "36089ft").contains("10999.93"), "{text}");
    let fl = row_starting(&text, "FL350");
    assert!(fl.contains("10685.93") && fl.contains("10668.00"), "{fl}");
    let v = json(&["atmosphere", "FL350", "--json"]);
    assert_eq!(v[0]["altitude_unit"], "FL");
    assert_eq!(num(&v[0], "altitude_given"), 350.0);
    assert_rel("geopotential", num(&v[0], "geopotential_altitude_m"), 10_668.0, 1e-12);
    // 1 km = 1000 m: the same row as 11000 m.
    let v = json(&["atmosphere", "11km", "11000", "--json"]);
    assert_eq!(num(&v[0], "altitude_m"), 11_000.0);
    assert_eq!(v[0]["altitude_unit"], "km");
    assert_eq!(num(&v[0], "pressure_Pa"), num(&v[1], "pressure_Pa"));
    let out = phugoid(&["atmosphere", "3mi"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("ALTITUDE") && stderr(&out).contains("FLnnn"),
        "{}",
        stderr(&out)
    );
}

/// `--unit ft` printed Z in ft next to H in m; both altitude columns are in ft now, and
/// `--units us` prints English units throughout, checked against the US-1976 English table
/// (validation/us1976): 30 000 ft, 411.8389 °R, 629.668 lbf/ft², 8.906858e-4 slug/ft³,
/// 994.850 ft/s; H = r0 Z/(r0 + Z) = 29 956.91 ft.
#[test]
fn atmosphere_feet_and_english_units_are_consistent() {
    let out = phugoid(&["atmosphere", "30000", "--unit", "ft"]);
    let text = stdout(&out);
    assert!(
        text.contains("Z [ft]") && text.contains("H [ft]") && !text.contains("H [m]"),
        "{text}"
    );
    assert!(row_starting(&text, "30000").contains("29956.91"), "{text}");
    let out = phugoid(&["atmosphere", "30000", "--unit", "ft", "--units", "us"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    for header in ["Z [ft]", "H [ft]", "T [degR]", "p [lbf/ft2]", "rho [slug/ft3]", "a [ft/s]"] {
        assert!(text.contains(header), "header {header} in:\n{text}");
    }
    let row = row_starting(&text, "30000");
    for want in ["29956.91", "411.839", "629.668", "0.0008906858", "994.850"] {
        assert!(row.contains(want), "want {want} in row: {row}");
    }
    // Metres given, English printed: Z in ft.
    let out = phugoid(&["atmosphere", "9144", "--units", "us"]);
    let text = stdout(&out);
    assert!(row_starting(&text, "9144").contains("30000.00"), "{text}");
}

/// `airdata --cas 120` silently meant 120 m/s (issue 9 §4): the header says what was read.
#[test]
fn airdata_header_states_the_speed_and_altitude_as_understood() {
    let header = |args: &[&str]| {
        let out = phugoid(args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
        stdout(&out).lines().next().unwrap().to_string()
    };
    let h = header(&["airdata", "--altitude", "3048", "--cas", "120"]);
    assert!(h.contains("CAS V_c = 120 m/s (a bare number is m/s)"), "{h}");
    assert!(h.contains("Z = 3048 m (10000 ft)"), "{h}");
    // 120 kt = 120·1852/3600 = 61.7333 m/s; FL100 = H 3048 m, Z = r0 H/(r0 − H) = 3049.46 m.
    let h = header(&["airdata", "--altitude", "FL100", "--cas", "120kt"]);
    assert!(h.contains("CAS V_c = 120 kt = 61.7333 m/s"), "{h}");
    assert!(h.contains("Z = FL100 = 3049.46 m"), "{h}");
    let v = json(&["airdata", "--altitude", "FL100", "--cas", "120kt", "--json"]);
    assert_eq!((num(&v, "given_value"), &v["given_unit"]), (120.0, &serde_json::json!("kt")));
    assert_eq!((num(&v, "altitude_given"), &v["altitude_unit"]), (100.0, &serde_json::json!("FL")));
    let help = stdout(&phugoid(&["airdata", "--help"]));
    assert!(help.contains("a bare number is m/s") && help.contains("a bare number is m"), "{help}");
}

/// Negative values reach the value parser (issue 9 §3, §4): `--mach -0.5` was "unexpected
/// argument"; it is refused as negative, and a negative altitude with a suffix is accepted.
#[test]
fn airdata_negative_values_are_values_not_flags() {
    let out = phugoid(&["airdata", "--altitude", "0", "--mach", "-0.5"]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("--mach") && err.contains("negative") && !err.contains("unexpected"),
        "{err}"
    );
    // −1000 ft = −304.8 m: T = 288.15 + 0.0065·304.81 K (H = −304.81 m), the first layer.
    let v = json(&["airdata", "--altitude", "-1000ft", "--tas", "50", "--json"]);
    assert_rel("altitude_m", num(&v, "altitude_m"), -304.8, 1e-12);
    let h = -304.8 * 6_356_766.0 / (6_356_766.0 - 304.8);
    assert_rel("temperature_K", num(&v, "temperature_K"), 288.15 - 0.0065 * h, 1e-12);
}

/// English units for airdata (issue 9 §4): at sea level a = 1116.450 ft/s, p = 2116.217 lbf/ft²,
/// ρ = 2.376891e-3 slug/ft³ (validation/us1976, English units); TAS 100 kt = 168.781 ft/s.
#[test]
fn airdata_english_units() {
    let out = phugoid(&["airdata", "--altitude", "0", "--tas", "100kt", "--units", "us"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("[ft/s]") && text.contains("[mph]") && !text.contains("[m/s]"), "{text}");
    assert!(row_starting(&text, "TAS").contains("168.781"), "{text}");
    for (name, want, unit) in [
        ("speed of sound a", "1116.45", "ft/s"),
        ("pressure p", "2116.22", "lbf/ft2"),
        ("density rho", "0.00237689", "slug/ft3"),
    ] {
        let line = text.lines().find(|l| l.starts_with(name)).expect(name);
        assert!(line.contains(want) && line.ends_with(unit), "{name}: {line}");
    }
}

/// Euler angles take unit suffixes; a bare number stays degrees (issue 9 §4).
#[test]
fn attitude_euler_angles_take_units() {
    let a = json(&["attitude", "--euler", "0.5rad,10deg,5", "--to", "quaternion", "--json"]);
    let deg = 0.5f64.to_degrees().to_string();
    let b = json(&["attitude", "--euler", &format!("{deg},10,5"), "--to", "quaternion", "--json"]);
    for k in 0..4 {
        let (x, y) = (a["quaternion"][k].as_f64().unwrap(), b["quaternion"][k].as_f64().unwrap());
        assert!((x - y).abs() < 1e-15, "q{k}: {x} vs {y}");
    }
    let out = phugoid(&["attitude", "--euler", "30,10grad,5"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--euler") && stderr(&out).contains("'grad'"),
        "{}",
        stderr(&out)
    );
}
