"""The 6-DOF simulator through Python: NESC check-case 6 against the NASA SIM 04 trajectory
(validation/nesc, every output row), the trimmed Ce500 derivative model staying in its reference
flight (an equilibrium), and the scenario errors."""

import pathlib

import numpy as np
import pytest

import phugoid

ROOT = pathlib.Path(__file__).resolve().parents[3]
CASE6 = ROOT / "validation" / "nesc" / "Atmos_06_DroppedSphereEllipsoidalNoWind"


def nasa(case_dir, sim="04"):
    path = next(case_dir.glob(f"*_sim_{sim}.csv"))
    return np.genfromtxt(path, delimiter=",", names=True)


def test_case6_against_nasa_sim04_every_row():
    run = phugoid.simulate(CASE6 / "scenario.toml", nesc=True)
    ref = nasa(CASE6)
    assert run.name.startswith("NESC Atmos_06")
    assert run["time"].shape == ref["time"].shape == (301,)
    assert np.allclose(run["time"], ref["time"], rtol=0, atol=1e-9)
    # NASA's own two simulations differ by 1e-2 ft in altitude at 30 s (SIM 06 vs SIM 04):
    # phugoid must agree with SIM 04 at least that well on every row.
    assert np.abs(run["altitudeMsl_ft"] - ref["altitudeMsl_ft"]).max() < 1e-2
    assert np.abs(run["feVelocity_ft_s_Z"] - ref["feVelocity_ft_s_Z"]).max() < 1e-2
    assert np.abs(run["feVelocity_ft_s_Y"] - ref["feVelocity_ft_s_Y"]).max() < 1e-3
    assert run.units["altitudeMsl_ft"] == "ft"
    # RK4: four evaluations a step, less one per output but the last (its evaluation is the
    # next step's k1, crates/phugoid/src/dynamics/simulate.rs).
    assert run.steps == 3000 and run.rate_evaluations == 4 * 3000 - (301 - 1)


def test_si_columns_and_pandas():
    run = phugoid.simulate(CASE6 / "scenario.toml")
    assert "time_s" in run and "altitude_m" in run
    assert run.altitude_m.unit == "m"
    ref = nasa(CASE6)
    assert abs(run.altitude_m[-1] - ref["altitudeMsl_ft"][-1] * 0.3048) < 3e-3
    pd = pytest.importorskip("pandas")
    df = run.to_pandas()
    assert isinstance(df, pd.DataFrame) and df.index.name == "time_s"
    assert df.attrs["units"]["altitude_m"] == "m"


def test_scenario_text_with_base_dir_equals_the_file():
    text = (CASE6 / "scenario.toml").read_text()
    a = phugoid.simulate("case6", text=text, base_dir=CASE6)
    b = phugoid.simulate(CASE6 / "scenario.toml")
    assert np.array_equal(a.altitude_m, b.altitude_m)


def test_trimmed_ce500_stays_in_its_reference_flight():
    # The cruise condition is an equilibrium: flown without input from its reference flight
    # (2000 m, 59.9 m/s, the test of `phugoid simulate` in the CLI), it stays there.
    run = phugoid.simulate_aircraft(
        "citation-500:cruise", duration_s=10, altitude_m=2000, airspeed_m_s=59.9, output_interval_s=1
    )
    assert run.altitude_m.shape == (11,)
    assert np.abs(run.altitude_m - 2000).max() < 1e-6
    assert np.abs(run.velocity_north_m_s - 59.9).max() < 1e-6


def test_elevator_step_climbs_or_dives_by_its_sign():
    # A trailing-edge-up elevator (negative δe) pitches the nose up: the aircraft climbs at first.
    up = phugoid.simulate_aircraft(
        "citation-500:cruise", duration_s=5, altitude_m=2000, airspeed_m_s=59.9,
        output_interval_s=1, controls={"delta_e": -0.005},
    )
    down = phugoid.simulate_aircraft(
        "citation-500:cruise", duration_s=5, altitude_m=2000, airspeed_m_s=59.9,
        output_interval_s=1, controls={"delta_e": 0.005},
    )
    assert up.altitude_m[-1] > 2000 > down.altitude_m[-1]
    assert up.pitch_rad[-1] > 0 > down.pitch_rad[-1]


def test_scenario_errors_are_located():
    text = (CASE6 / "scenario.toml").read_text().replace("altitude_ft", "altitude_km")
    with pytest.raises(phugoid.ScenarioFileError) as e:
        phugoid.simulate("bad.toml", text=text, base_dir=CASE6)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if l.startswith("altitude_km"))
    assert e.value.line == line and e.value.column == 1
    assert e.value.field == "initial.altitude_km"
    assert "unknown key" in str(e.value) and e.value.path == "bad.toml"


def test_a_missing_dave_ml_file_is_a_value_error(tmp_path):
    text = (CASE6 / "scenario.toml").read_text()
    with pytest.raises(ValueError, match=r"\[vehicle\]"):
        phugoid.simulate("moved.toml", text=text, base_dir=tmp_path)
