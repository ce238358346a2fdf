//! `phugoid aircraft list`, `phugoid aircraft show`, `phugoid check`: exit codes, the exact
//! error text of every validation rule of `docs/aircraft-format.md` on a bad file, and the
//! JSON of the built-in Ce500 under the file's own keys.

use crate::support::{phugoid, stderr, stdout};
use std::path::PathBuf;

/// A small valid aircraft file: the Ce500 cruise symmetric data of validation/delft-ce500/PROVENANCE.md.
/// Line numbers matter: the expected errors below point into it.
const BASE: &str = "\
name = \"Test aircraft\"
source = \"phugoid CLI tests; numbers of the notes' Ce500 cruise (validation/delft-ce500)\"

[geometry]
S = 24.2
c = 2.022
b = 13.36

[[condition]]
name = \"cruise\"
V = 59.9
rho = 0.904627056
m = 4547.8
KY2 = 0.980

[condition.symmetric]
CXu = -0.2199
CXa = 0.4653
CZu = -2.2720
CZa = -5.1600
CZadot = -1.4300
CZq = -3.8600
CZde = -0.6238
Cma = -0.4300
Cmadot = -3.7000
Cmq = -7.0400
Cmde = -1.5530
";

/// The asymmetric block of the Ce500 cruise set (validation/delft-ce500/PROVENANCE.md), appended to [`BASE`]
/// (its `[[condition]]` on line 29) with the inertia it needs under a second condition.
const ASYMMETRIC: &str = "
[[condition]]
name = \"lateral\"
V = 59.9
rho = 0.904627056
m = 4547.8
KX2 = 0.012
KZ2 = 0.037
KXZ = 0.002

[condition.asymmetric]
CYb = -0.9896
CYp = -0.0870
CYr = 0.4300
CYdr = 0.3037
Clb = -0.0772
Clp = -0.3444
Clr = 0.2800
Clda = -0.2349
Cldr = 0.0286
Cnb = 0.1638
Cnp = -0.0108
Cnr = -0.1930
Cnda = 0.0286
Cndr = -0.1261
";

/// Write `text` to a file named after the test in cargo's per-target temp dir.
fn write(name: &str, text: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}.toml"));
    std::fs::write(&path, text).expect("write the test file");
    path
}

/// [`BASE`] with `from` replaced by `to` (exactly once: a test that edits nothing is a bug).
fn edit(text: &str, from: &str, to: &str) -> String {
    assert_eq!(text.matches(from).count(), 1, "test bug: `{from}` must occur once");
    text.replacen(from, to, 1)
}

/// Run `phugoid check` on `text`; want exit 1 and exactly `want` on stderr, where `{f}`
/// stands for the file's path.
fn check_fails_with(name: &str, text: &str, want: &str) {
    let path = write(name, text);
    let f = path.display().to_string();
    let out = phugoid(&["check", &f]);
    let got = stderr(&out);
    let want = want.replace("{f}", &f);
    assert_eq!(out.status.code(), Some(1), "want exit 1 (data error), got {:?}\n{got}", out.status);
    assert_eq!(got, want, "\n--- want ---\n{want}\n--- got ---\n{got}");
    assert!(stdout(&out).is_empty(), "nothing on stdout without --json");
}

#[test]
fn the_base_files_are_valid() {
    for (name, text) in
        [("valid_sym", BASE.to_string()), ("valid_both", format!("{BASE}{ASYMMETRIC}"))]
    {
        let path = write(name, &text);
        let out = phugoid(&["check", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(0), "{name}: {}", stderr(&out));
        assert!(stdout(&out).contains(": ok ("), "{}", stdout(&out));
    }
}

#[test]
fn the_builtin_file_is_valid() {
    let out = phugoid(&["check", "../../aircraft/citation-500.toml"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(
        stdout(&out),
        "../../aircraft/citation-500.toml: ok (3 conditions: cruise, landing, start-2)\n"
    );
}

#[test]
fn rule_toml_syntax_error_has_line_and_column() {
    check_fails_with(
        "syntax",
        &edit(BASE, "m = 4547.8", "m = 4547.8.1"),
        "error: {f}:13:11: toml: TOML syntax error: invalid float, expected nothing
   13 | m = 4547.8.1
      |           ^^
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_unknown_key_suggests_the_closest() {
    check_fails_with(
        "unknown_key",
        &edit(BASE, "Cmadot = ", "Cmadt = "),
        "error: {f}:25:1: condition[0].symmetric.Cmadt: unknown key `Cmadt` in [condition.symmetric]
   25 | Cmadt = -3.7000
      | ^^^^^
hint: did you mean `Cmadot`?
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_key_in_the_wrong_table_names_its_table() {
    check_fails_with(
        "wrong_table",
        &edit(&edit(BASE, "KY2 = 0.980\n", ""), "Cmde = -1.5530\n", "Cmde = -1.5530\nKY2 = 0.980\n"),
        "error: {f}:9:1: condition[0].KY2: missing key `KY2` (radius of gyration about Y, Iy/(m c^2) (> 0)), required with [condition.symmetric]
   9 | [[condition]]
     | ^^^^^^^^^^^^^
hint: add `KY2 = <number>` to [[condition]]
error: {f}:27:1: condition[0].symmetric.KY2: unknown key `KY2` in [condition.symmetric]
   27 | KY2 = 0.980
      | ^^^
hint: `KY2` belongs in [[condition]], not [condition.symmetric]
error: {f}: 2 problems found
",
    );
}

#[test]
fn rule_missing_required_key_is_named() {
    check_fails_with(
        "missing",
        &edit(BASE, "Cmq = -7.0400\n", ""),
        "error: {f}:16:1: condition[0].symmetric.Cmq: missing required key `Cmq` (∂Cm/∂(q c̄/V), 1/rad)
   16 | [condition.symmetric]
      | ^^^^^^^^^^^^^^^^^^^^^
hint: add `Cmq = <number>` to [condition.symmetric]
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_non_finite_numbers_are_rejected() {
    for (value, shown) in [("nan", "nan"), ("-inf", "-inf"), ("1e400", "1e400")] {
        check_fails_with(
            &format!("nonfinite_{shown}"),
            &edit(BASE, "V = 59.9", &format!("V = {value}")),
            &format!(
                "error: {{f}}:11:5: condition[0].V: must be a finite number, got {shown}
   11 | V = {value}
      |     {carets}
hint: V is the true airspeed of the steady flight, in m/s
error: {{f}}: 1 problem found
",
                carets = "^".repeat(value.len())
            ),
        );
    }
}

#[test]
fn rule_wrong_type_is_rejected() {
    check_fails_with(
        "wrong_type",
        &edit(BASE, "m = 4547.8", "m = \"heavy\""),
        "error: {f}:13:5: condition[0].m: expected a number, got a string
   13 | m = \"heavy\"
      |     ^^^^^^^
hint: m is the mass, in kg
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_positive_quantities() {
    // (line of BASE, original line, bad line, message, hint)
    let cases = [
        (
            5,
            "S = 24.2",
            "S = -24.2",
            "S must be positive, got -24.2 m^2",
            "S is the wing area, in m^2",
        ),
        (
            6,
            "c = 2.022",
            "c = 0.0",
            "c must be positive, got 0 m",
            "c is the mean aerodynamic chord, in m",
        ),
        (7, "b = 13.36", "b = -1", "b must be positive, got -1 m", "b is the wing span, in m"),
        (
            11,
            "V = 59.9",
            "V = -59.9",
            "V must be positive, got -59.9 m/s",
            "V is the true airspeed of the steady flight, in m/s",
        ),
        (
            12,
            "rho = 0.904627056",
            "rho = 0",
            "rho must be positive, got 0 kg/m^3",
            "rho is the air density, in kg/m^3",
        ),
        (
            13,
            "m = 4547.8",
            "m = -4547.8",
            "m must be positive, got -4547.8 kg",
            "m is the mass, in kg",
        ),
        (
            14,
            "KY2 = 0.980",
            "KY2 = -0.98",
            "KY2 must be positive, got -0.98",
            "KY2 is the radius of gyration about Y, Iy/(m c^2)",
        ),
    ];
    for (line, from, to, message, hint) in cases {
        let key = to.split(' ').next().unwrap();
        let field =
            if line < 9 { format!("geometry.{key}") } else { format!("condition[0].{key}") };
        let value = to.split(" = ").nth(1).unwrap();
        let col = key.len() + 4;
        let pad = " ".repeat(line.to_string().len());
        check_fails_with(
            &format!("positive_{key}"),
            &edit(BASE, from, to),
            &format!(
                "error: {{f}}:{line}:{col}: {field}: {message}
   {line} | {to}
   {pad} | {}{}
hint: {hint}
error: {{f}}: 1 problem found
",
                " ".repeat(col - 1),
                "^".repeat(value.len())
            ),
        );
    }
}

#[test]
fn rule_positive_radii_of_gyration_of_the_asymmetric_motion() {
    let text = format!("{BASE}{ASYMMETRIC}");
    for (from, to, line, hint) in [
        ("KX2 = 0.012", "KX2 = -0.012", 34, "KX2 is the radius of gyration about X, Ix/(m b^2)"),
        ("KZ2 = 0.037", "KZ2 = 0", 35, "KZ2 is the radius of gyration about Z, Iz/(m b^2)"),
    ] {
        let key = &to[..3];
        let value = &to[6..];
        check_fails_with(
            &format!("positive_{key}"),
            &edit(&text, from, to),
            &format!(
                "error: {{f}}:{line}:7: condition[1].{key}: {key} must be positive, got {value}
   {line} | {to}
      |       {}
hint: {hint}
error: {{f}}: 1 problem found
",
                "^".repeat(value.len())
            ),
        );
    }
}

#[test]
fn rule_inertia_tensor_must_be_positive_definite() {
    // KX2 KZ2 = 0.012 * 0.037 = 0.000444 < 0.03^2.
    check_fails_with(
        "inertia",
        &edit(&format!("{BASE}{ASYMMETRIC}"), "KXZ = 0.002", "KXZ = 0.03"),
        "error: {f}:36:7: condition[1].KXZ: KX2*KZ2 - KXZ^2 = -4.5600e-4 must be positive (the inertia tensor is not positive definite)
   36 | KXZ = 0.03
      |       ^^^^
hint: |KXZ| must be below sqrt(KX2*KZ2) = 0.021071
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_muc_and_mub_must_agree_with_the_density() {
    // m/(rho S c) = 4547.8/(0.904627056 * 24.2 * 2.022) = 102.739 (validation/delft-ce500/PROVENANCE.md).
    check_fails_with(
        "muc",
        &edit(BASE, "KY2 = 0.980", "KY2 = 0.980\nmuc = 120.0"),
        "error: {f}:15:7: condition[0].muc: muc = 120 disagrees with m/(rho S c) = 102.7390 by 16.8 % (more than 5 %)
   15 | muc = 120.0
      |       ^^^^^
hint: published tables round muc, but not by this much: check muc, m, rho and the geometry, or leave muc out to have it computed
error: {f}: 1 problem found
",
    );
    // m/(rho S b) = 15.549; 15.5 as printed in the notes is within the rounding allowance.
    let ok = write("mub_ok", &edit(BASE, "KY2 = 0.980", "KY2 = 0.980\nmub = 15.5\nmuc = 102.7"));
    let out = phugoid(&["check", ok.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "published rounding must pass: {}", stderr(&out));
    check_fails_with(
        "mub",
        &edit(BASE, "KY2 = 0.980", "KY2 = 0.980\nmub = 13.0"),
        "error: {f}:15:7: condition[0].mub: mub = 13 disagrees with m/(rho S b) = 15.5493 by 16.4 % (more than 5 %)
   15 | mub = 13.0
      |       ^^^^
hint: published tables round mub, but not by this much: check mub, m, rho and the geometry, or leave mub out to have it computed
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_mub_must_agree_with_the_density_from_muc() {
    // rho from muc = 102.7 gives m/(rho S b) = muc c/b = 102.7 * 2.022/13.36 = 15.5432.
    check_fails_with(
        "mub_from_muc",
        &edit(BASE, "rho = 0.904627056", "muc = 102.7\nmub = 17.0"),
        "error: {f}:13:7: condition[0].mub: mub = 17 disagrees with m/(rho S b) with rho from muc = 15.5434 by 9.4 % (more than 5 %)
   13 | mub = 17.0
      |       ^^^^
hint: published tables round mub, but not by this much: check mub, m, rho and the geometry, or leave mub out to have it computed
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_altitude_outside_the_atmosphere_model() {
    check_fails_with(
        "altitude",
        &edit(BASE, "rho = 0.904627056", "altitude = 90000.0"),
        "error: {f}:12:12: condition[0].altitude: altitude 90000 m is outside the US Standard Atmosphere 1976 range -5000 to 86000 m
   12 | altitude = 90000.0
      |            ^^^^^^^
hint: altitude is the geometric altitude in m; or give `rho` instead
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_duplicate_condition_names() {
    let text = format!("{BASE}{}", ASYMMETRIC.replace("\"lateral\"", "\"cruise\""));
    check_fails_with(
        "duplicate",
        &text,
        "error: {f}:30:8: condition[1].name: duplicate condition name \"cruise\" (first at line 10)
   30 | name = \"cruise\"
      |        ^^^^^^^^
hint: give each condition of a file its own name
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_rho_and_altitude_together_are_an_error() {
    check_fails_with(
        "rho_and_altitude",
        &edit(BASE, "rho = 0.904627056", "rho = 0.904627056\naltitude = 3048.0"),
        "error: {f}:13:12: condition[0].altitude: give either `rho` or `altitude`, not both
   13 | altitude = 3048.0
      |            ^^^^^^
hint: delete one: `rho` is used as given, `altitude` gives the US-1976 density
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_a_density_source_is_required() {
    check_fails_with(
        "no_density",
        &edit(BASE, "rho = 0.904627056\n", ""),
        "error: {f}:9:1: condition[0].rho: no air density: give one of `rho`, `altitude` or `muc`
   9 | [[condition]]
     | ^^^^^^^^^^^^^
hint: e.g. `rho = 0.904627` (kg/m^3) or `altitude = 3048.0` (m, US-1976)
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_a_condition_needs_a_derivative_block() {
    let text = &BASE[..BASE.find("[condition.symmetric]").unwrap()];
    check_fails_with(
        "no_block",
        text,
        "error: {f}:9:1: condition[0]: the condition has neither [condition.symmetric] nor [condition.asymmetric]
   9 | [[condition]]
     | ^^^^^^^^^^^^^
hint: add the derivatives of at least one of the two motions
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_inertia_required_with_the_asymmetric_block() {
    check_fails_with(
        "no_kx2",
        &edit(&format!("{BASE}{ASYMMETRIC}"), "KX2 = 0.012\n", ""),
        "error: {f}:29:1: condition[1].KX2: missing key `KX2` (radius of gyration about X, Ix/(m b^2) (> 0)), required with [condition.asymmetric]
   29 | [[condition]]
      | ^^^^^^^^^^^^^
hint: add `KX2 = <number>` to [[condition]]
error: {f}: 1 problem found
",
    );
}

#[test]
fn rule_theta0_is_in_radians() {
    check_fails_with(
        "theta0",
        &edit(BASE, "m = 4547.8", "m = 4547.8\ntheta0 = 5.0"),
        "error: {f}:14:10: condition[0].theta0: theta0 must lie between -pi/2 and pi/2 rad, got 5 rad
   14 | theta0 = 5.0
      |          ^^^
hint: theta0 is in radians: 5 deg is 0.0873 rad
error: {f}: 1 problem found
",
    );
}

#[test]
fn all_problems_are_reported_at_once() {
    let text =
        edit(&edit(&edit(BASE, "V = 59.9", "V = 0"), "Cmadot", "Cmadt"), "S = 24.2", "S = x");
    let path = write("many", &text);
    let out = phugoid(&["check", path.to_str().unwrap()]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1));
    let starts: Vec<_> = err.lines().filter(|l| l.starts_with("error: ")).collect();
    // A syntax error (`S = x`) stops validation: only it is reported.
    assert_eq!(starts.len(), 2, "{err}");
    let text = edit(&edit(BASE, "V = 59.9", "V = 0"), "Cmadot", "Cmadt");
    let text = edit(&text, "S = 24.2", "S = \"big\"");
    let path = write("many2", &text);
    let out = phugoid(&["check", path.to_str().unwrap()]);
    let err = stderr(&out);
    let fields: Vec<_> = err
        .lines()
        .filter(|l| l.starts_with("error: ") && l.matches(": ").count() >= 3)
        .map(|l| l.split(": ").nth(2).unwrap())
        .collect();
    assert_eq!(fields, ["geometry.S", "condition[0].V", "condition[0].symmetric.Cmadt"], "{err}");
    assert!(err.ends_with(": 3 problems found\n"), "{err}");
}

#[test]
fn check_json_lists_the_diagnostics() {
    let path = write("json_bad", &edit(BASE, "Cmadot = ", "Cmadt = "));
    let out = phugoid(&["check", path.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON on stdout");
    assert_eq!(v["ok"], false);
    let d = &v["diagnostics"][0];
    assert_eq!((d["line"].as_u64(), d["column"].as_u64()), (Some(25), Some(1)), "{v}");
    assert_eq!(d["field"], "condition[0].symmetric.Cmadt");
    assert_eq!(d["hint"], "did you mean `Cmadot`?");

    let out = phugoid(&["check", "../../aircraft/citation-500.toml", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(v["ok"], true);
    assert_eq!(v["conditions"], serde_json::json!(["cruise", "landing", "start-2"]));
}

#[test]
fn usage_errors_exit_2() {
    for args in [
        &["check", "no-such-file.toml"][..],
        &["check"][..],
        &["aircraft", "show", "citation-500:no-such-condition"][..],
        &["aircraft", "show", "no-such-aircraft"][..],
    ] {
        let out = phugoid(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains("error"), "{args:?}: {}", stderr(&out));
    }
    let out = phugoid(&["aircraft", "show", "citation-500:nope"]);
    assert_eq!(
        stderr(&out),
        "error: aircraft 'citation-500' has no condition 'nope' (it has: cruise, landing, start-2)\n"
    );
}

#[test]
fn help_has_an_example() {
    for args in
        [&["check", "--help"][..], &["aircraft", "list", "--help"], &["aircraft", "show", "--help"]]
    {
        let out = phugoid(args);
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        let text = stdout(&out);
        assert!(text.contains("Example") && text.contains("  phugoid "), "{args:?}:\n{text}");
    }
}

#[test]
fn list_shows_the_builtin_conditions() {
    let out = phugoid(&["aircraft", "list", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let conditions: Vec<_> =
        v[0]["conditions"].as_array().unwrap().iter().map(|c| c["address"].clone()).collect();
    assert_eq!(
        conditions,
        ["citation-500:cruise", "citation-500:landing", "citation-500:start-2"]
            .map(|s| serde_json::json!(s))
    );
    let text = stdout(&phugoid(&["aircraft", "list"]));
    assert!(text.contains("V [m/s]") && text.contains("start-2"), "{text}");
}

/// The JSON key convention of docs/conventions.md ("JSON output"): the quantity in words with
/// the unit as suffix, the same key for the same quantity in every command.
#[test]
fn json_keys_name_the_airspeed_alike_across_commands() {
    let list: serde_json::Value =
        serde_json::from_str(&stdout(&phugoid(&["aircraft", "list", "--json"]))).unwrap();
    let cruise = &list[0]["conditions"][0];
    // validation/delft-ce500/PROVENANCE.md: V = 59.9 m/s, m = 4547.8 kg, rho = 0.904627056 kg/m^3.
    assert_eq!(cruise["airspeed_m_s"], 59.9, "{cruise:#}");
    assert_eq!(cruise["mass_kg"], 4547.8, "{cruise:#}");
    assert_eq!(cruise["density_kg_m3"], 0.904627056, "{cruise:#}");
    for old in ["V_m_s", "m_kg", "rho_kg_m3"] {
        assert!(cruise.get(old).is_none(), "old key {old} still there: {cruise:#}");
    }
    let modes: serde_json::Value =
        serde_json::from_str(&stdout(&phugoid(&["modes", "citation-500", "--json"]))).unwrap();
    assert_eq!(modes["airspeed_m_s"], cruise["airspeed_m_s"]);
    let show: serde_json::Value =
        serde_json::from_str(&stdout(&phugoid(&["aircraft", "show", "citation-500", "--json"])))
            .unwrap();
    // The file's own key stays in `condition` (the contract of issue 2); derived values follow
    // the convention.
    assert_eq!(show["condition"]["V"], 59.9);
    assert!(show["derived"]["equivalent_airspeed_m_s"].is_number(), "{:#}", show["derived"]);
}

#[test]
fn show_json_uses_the_files_own_keys() {
    let out = phugoid(&["aircraft", "show", "citation-500", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let c = &v["condition"];
    // validation/delft-ce500/PROVENANCE.md, as printed.
    assert_eq!(c["muc"], 102.7);
    assert_eq!(c["mub"], 15.5);
    assert_eq!(c["symmetric"]["CXu"], -0.2199);
    assert_eq!(c["asymmetric"]["Cndr"], -0.1261);
    assert_eq!(v["geometry"]["c"], 2.022);
    assert_eq!(v["origin"]["muc"], "given");
    assert_eq!(v["units"]["V"], "m/s");
    // Derived from m, rho, S, c by hand: 4547.8/(0.904627056 * 24.2 * 2.022) (validation/delft-ce500/PROVENANCE.md
    // prints 102.7; [C] 102.74).
    const DERIVED_REL_TOL: f64 = 1e-12; // same formula, evaluated independently
    let want = 4547.8 / (0.904627056 * 24.2 * 2.022);
    let got = v["derived"]["muc"].as_f64().unwrap();
    assert!(((got - want) / want).abs() < DERIVED_REL_TOL, "derived muc: want {want}, got {got}");
    // W = m g0 = 4547.8 * 9.80665 N.
    let got = v["derived"]["weight_N"].as_f64().unwrap();
    assert!((got / (4547.8 * 9.80665) - 1.0).abs() < DERIVED_REL_TOL, "W: got {got} N");
}

#[test]
fn show_says_what_was_derived() {
    let out = phugoid(&["aircraft", "show", "citation-500:start-2"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    let rho = text.lines().find(|l| l.starts_with("air density")).expect("a rho row");
    assert!(rho.ends_with("derived"), "start-2 prints no density; rho must be derived: {rho}");
    let out = phugoid(&["aircraft", "show", "citation-500:start-2", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    // rho = m/(muc S c) = 6035/(113 * 24.2 * 2.022) (validation/delft-ce500/PROVENANCE.md).
    let want = 6035.0 / (113.0 * 24.2 * 2.022);
    let got = v["condition"]["rho"].as_f64().unwrap();
    assert!((got / want - 1.0).abs() < 1e-12, "rho: want {want} kg/m^3, got {got}");
    assert!(v["condition"].get("asymmetric").is_none(), "start-2 has no asymmetric data");
}

#[test]
fn show_reads_a_users_file() {
    let path = write("user_file", &format!("{BASE}{ASYMMETRIC}"));
    let spec = format!("{}:lateral", path.display());
    let out = phugoid(&["aircraft", "show", &spec, "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(v["condition"]["name"], "lateral");
    assert_eq!(v["condition"]["asymmetric"]["CYbdot"], 0.0);
    assert_eq!(v["origin"]["CYbdot"], "default");
}

#[test]
fn a_bad_file_fails_show_with_exit_1() {
    let path = write("show_bad", &edit(BASE, "Cmadot = ", "Cmadt = "));
    let out = phugoid(&["aircraft", "show", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).contains("did you mean `Cmadot`?"), "{}", stderr(&out));
}

/// A file that parses but has no state-space model: CZα̇ = 2μc makes the symmetric mass
/// matrix C1 singular (its α̇ coefficient CZα̇ − 2μc vanishes, notes §3.1). `check` said "ok"
/// while `modes` and `response` failed on it; now `check` reports it.
#[test]
fn check_reports_a_singular_mass_matrix() {
    let text = edit(
        &edit(BASE, "CZadot = -1.4300", "CZadot = 205.4"),
        "KY2 = 0.980",
        "KY2 = 0.980\nmuc = 102.7",
    );
    let path = write("czadot_two_muc", &text);
    let f = path.display().to_string();
    let out = phugoid(&["check", &f]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.starts_with(&format!("error: {f}: condition 'cruise': condition.symmetric: "))
            && err.contains("C1 is singular")
            && err.ends_with(&format!("error: {f}: 1 problem found\n")),
        "{err}"
    );
    let out = phugoid(&["check", &f, "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON on stdout");
    assert_eq!(v["ok"], false);
    assert_eq!(v["diagnostics"][0]["field"], "condition.symmetric");
    assert_eq!(v["diagnostics"][0]["condition"], "cruise");
}

/// Every command and subcommand's `--help` ends with an example (`phugoid aircraft --help`
/// had none).
#[test]
fn every_help_has_an_example() {
    let commands: [&[&str]; 12] = [
        &[],
        &["aircraft"],
        &["aircraft", "list"],
        &["aircraft", "show"],
        &["check"],
        &["modes"],
        &["state-space"],
        &["stability-diagram"],
        &["response"],
        &["atmosphere"],
        &["airdata"],
        &["attitude"],
    ];
    for c in commands {
        let args: Vec<&str> = c.iter().copied().chain(["--help"]).collect();
        let o = phugoid(&args);
        let out = stdout(&o);
        assert!(o.status.success(), "{args:?}");
        assert!(
            out.contains("Example:\n  phugoid ") || out.contains("Examples:\n  phugoid "),
            "{args:?}:\n{out}"
        );
    }
}

/// `check --json` printed one compact line while every other command pretty-prints.
#[test]
fn check_json_is_pretty_printed_like_the_other_commands() {
    for args in [&["check", "citation-500", "--json"][..], &["aircraft", "list", "--json"]] {
        let text = stdout(&phugoid(args));
        assert!(text.starts_with("{\n") || text.starts_with("[\n"), "{args:?}: {text}");
        serde_json::from_str::<serde_json::Value>(&text).expect("JSON");
    }
}

/// The exit codes were documented only in the source; `phugoid --help` states them now.
#[test]
fn top_level_help_documents_the_exit_codes() {
    let text = stdout(&phugoid(&["--help"]));
    assert!(text.contains("Exit codes: 0 success; 1 data error"), "{text}");
    assert!(text.contains("2 usage error"), "{text}");
}

#[test]
fn check_prints_warnings_for_suspicious_values_and_exits_0() {
    // Cma > 0 (line 24 of BASE, value at column 7) and Cnb < 0 (line 48: ASYMMETRIC starts on line 28).
    let text = edit(&format!("{BASE}{ASYMMETRIC}"), "Cma = -0.4300", "Cma = 0.4300");
    let text = edit(&text, "Cnb = 0.1638", "Cnb = -0.1638");
    let path = write("check_warnings", &text);
    let file = path.display().to_string();
    let o = phugoid(&["check", &file]);
    let err = stderr(&o);
    assert!(o.status.success(), "warnings keep exit 0: {err}");
    assert!(stdout(&o).contains(": ok (2 conditions"), "{}", stdout(&o));
    let want = format!(
        "warning: {file}:24:7: condition[0].symmetric.Cma: Cma = 0.43 is >= 0: statically \
         unstable (stick fixed)\n   24 | Cma = 0.4300\n      |       ^^^^^^\n"
    );
    assert!(err.starts_with(&want), "want\n{want}\ngot\n{err}");
    assert!(err.contains(&format!("warning: {file}:48:7: condition[1].asymmetric.Cnb: ")), "{err}");
    assert_eq!(err.matches("warning: ").count(), 2, "{err}");

    let o = phugoid(&["check", &file, "--json"]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    let fields: Vec<_> =
        v["warnings"].as_array().unwrap().iter().map(|w| w["field"].clone()).collect();
    assert_eq!(fields, ["condition[0].symmetric.Cma", "condition[1].asymmetric.Cnb"]);
    assert_eq!(v["warnings"][0]["line"], 24);
    assert_eq!(v["ok"], true);

    // Other commands print the warnings once to stderr, before their output.
    let o = phugoid(&["modes", &format!("{file}:cruise")]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o).matches("warning: ").count(), 2, "{}", stderr(&o));
}

#[test]
fn a_clean_file_has_an_empty_warnings_list() {
    let o = phugoid(&["check", "citation-500", "--json"]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(v["warnings"], serde_json::json!([]));
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
}

/// `citation-500:cruise:x` named an aircraft `citation-500:cruise` that does not exist; it must
/// name the unknown condition of the aircraft that does.
#[test]
fn an_unknown_condition_with_a_colon_is_named() {
    let o = phugoid(&["modes", "citation-500:cruise:x"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(
        stderr(&o),
        "error: aircraft 'citation-500' has no condition 'cruise:x' (it has: cruise, landing, \
         start-2)\n"
    );
}

/// A built-in name wins over a same-named file in the current directory (documented in
/// `--help`); `./name` forces the file.
#[test]
fn dot_slash_forces_a_file_named_like_a_builtin() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("shadow-builtin");
    std::fs::create_dir_all(&dir).unwrap();
    let builtin = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../aircraft/citation-500.toml"),
    )
    .unwrap();
    let local = edit(&builtin, "name = \"Cessna Ce500 Citation I\"", "name = \"Local copy\"");
    std::fs::write(dir.join("citation-500"), local).unwrap();
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_phugoid"))
            .args(args)
            .current_dir(&dir)
            .output()
            .expect("the phugoid binary runs")
    };
    let builtin_out = stdout(&run(&["modes", "citation-500:landing"]));
    assert!(builtin_out.starts_with("Cessna Ce500 Citation I — landing"), "{builtin_out}");
    let o = run(&["modes", "./citation-500:landing"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).starts_with("Local copy — landing"), "{}", stdout(&o));
    let o = run(&["check", "./citation-500"]);
    assert!(stdout(&o).starts_with("./citation-500: ok (3 conditions"), "{}", stdout(&o));
    for cmd in ["modes", "response", "state-space", "stability-diagram", "check"] {
        let help = stdout(&phugoid(&[cmd, "--help"]));
        assert!(help.contains("write ./NAME for the file"), "{cmd} --help:\n{help}");
    }
    let help = stdout(&phugoid(&["aircraft", "show", "--help"]));
    assert!(help.contains("write ./NAME for the file"), "{help}");
}

#[test]
fn show_lists_the_optional_keys_of_a_file_that_gives_them() {
    // α0, the inertia tensor and the cg are shown under their keys, given, with their units;
    // the tensor Ixx = KX2 m b², Iyy = KY2 m c², Izz = KZ2 m b², Jxz = KXZ m b² of the Ce500
    // cruise (validation/delft-ce500/PROVENANCE.md), which is then consistent with the radii (no warning).
    let (m, b, c) = (4547.8f64, 13.36f64, 2.022f64);
    let tensor = format!(
        "alpha0 = 0.0\nIxx = {}\nIyy = {}\nIzz = {}\nJxz = {}\nxcg = 0.30\nxref = 0.30\n",
        0.012 * m * b * b,
        0.980 * m * c * c,
        0.037 * m * b * b,
        0.002 * m * b * b
    );
    let text =
        edit(&format!("{BASE}{ASYMMETRIC}"), "KXZ = 0.002\n", &format!("KXZ = 0.002\n{tensor}"));
    let path = write("optional_keys", &text);
    let spec = format!("{}:lateral", path.display());
    let out = phugoid(&["aircraft", "show", &spec, "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stderr(&out).is_empty(), "no warnings: {}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(v["condition"]["xcg"], 0.30);
    assert_eq!(v["condition"]["Ixx"], 0.012 * m * b * b);
    assert_eq!(v["origin"]["Jxz"], "given");
    assert_eq!(v["units"]["Izz"], "kg m^2");
    assert_eq!(v["units"]["alpha0"], "rad");
    // A condition without them (the Ce500 start-2 set gives none) shows none of them.
    let out = phugoid(&["aircraft", "show", "citation-500:start-2", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    for key in ["alpha0", "Ixx", "Iyy", "Izz", "Jxz", "xcg", "xref"] {
        assert!(v["condition"].get(key).is_none(), "{key} shown though not given");
    }
}

#[test]
fn rule_inertia_tensor_is_given_whole() {
    check_fails_with(
        "tensor_part",
        &edit(BASE, "KY2 = 0.980\n", "KY2 = 0.980\nIxx = 9000.0\n"),
        "error: {f}:9:1: condition[0].Iyy: missing key `Iyy` (moment of inertia about the body Y axis, kg m^2): the inertia tensor needs all of Ixx, Iyy, Izz, Jxz
   9 | [[condition]]
     | ^^^^^^^^^^^^^
hint: add `Iyy = <number>` to [[condition]], or remove the other three
error: {f}:9:1: condition[0].Izz: missing key `Izz` (moment of inertia about the body Z axis, kg m^2): the inertia tensor needs all of Ixx, Iyy, Izz, Jxz
   9 | [[condition]]
     | ^^^^^^^^^^^^^
hint: add `Izz = <number>` to [[condition]], or remove the other three
error: {f}:9:1: condition[0].Jxz: missing key `Jxz` (product of inertia, integral of x z dm in body axes, kg m^2): the inertia tensor needs all of Ixx, Iyy, Izz, Jxz
   9 | [[condition]]
     | ^^^^^^^^^^^^^
hint: add `Jxz = <number>` to [[condition]], or remove the other three
error: {f}: 3 problems found
",
    );
}

/// `aircraft show` prints the `[statics]` section with each key's value as written in the
/// built-in file (aircraft/illustrative-tailplane.toml: Sh = 6.0 m², CNha = 4.6274 1/rad, the
/// elevator's Chde = -0.3 1/rad), and no such section for an aircraft without one.
#[test]
fn show_prints_the_statics_section_as_the_file_gives_it() {
    let file = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/illustrative-tailplane.toml"
    ))
    .unwrap();
    let given = |key: &str| -> f64 {
        let line = file.lines().find(|l| l.split('=').next().unwrap().trim() == key).unwrap();
        line.split('=').nth(1).unwrap().split('#').next().unwrap().trim().parse().unwrap()
    };
    let out = phugoid(&["aircraft", "show", "illustrative-tailplane"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("Static-stability data [statics]"), "{text}");
    for (key, table, unit) in [
        ("Sh", "statics", "m^2"),
        ("CNha", "statics", "1/rad"),
        ("Chde", "statics.elevator", "1/rad"),
    ] {
        let row = text
            .lines()
            .find(|l| l.split_whitespace().rev().nth(2) == Some(key))
            .unwrap_or_else(|| panic!("no row for {key}:\n{text}"));
        let cells: Vec<&str> = row.split_whitespace().rev().take(4).collect();
        assert_eq!(cells[0], unit, "{row}");
        assert_eq!(cells[1].parse::<f64>().unwrap(), given(key), "{row}");
        assert_eq!(cells[3], table, "{row}");
    }
    let out = phugoid(&["aircraft", "show", "citation-500"]);
    assert!(!stdout(&out).contains("[statics]"));
}
