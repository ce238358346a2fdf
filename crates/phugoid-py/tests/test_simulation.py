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


# --------------------------------------------------------------------------------------------
# The notebook figure (`_repr_svg_`): the figure of `phugoid simulate --plot`, read back from
# the SVG: its panels' labels with SI units, and each curve's pixels mapped back to numbers by
# the panel's own tick labels agree with the simulated channel.

import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"
CURVE = "#0046A0"  # the colour the plot crate draws data in

#: The figure's panels, by SI channel, with the axis label they must carry.
PANELS = {
    "velocity_north_m_s": "V_N [m/s]",
    "velocity_east_m_s": "V_E [m/s]",
    "velocity_down_m_s": "V_D [m/s]",
    "altitude_m": "h [m]",
    "yaw_rad": "ψ [deg]",
    "pitch_rad": "θ [deg]",
    "roll_rad": "φ [deg]",
    "p_rad_s": "p [deg/s]",
    "q_rad_s": "q [deg/s]",
    "r_rad_s": "r [deg/s]",
}


def _points(polyline):
    return np.array([[float(v) for v in p.split(",")] for p in polyline.get("points").split()])


def _panels(svg):
    """{axis label: {"y": y ticks [(pixel y, value)], "x": x ticks [(pixel x, value)],
    "curve": the data's points, "axis": the y axis' end pixels}} of each panel, in drawing order: a panel starts at its rotated axis label."""
    root = ET.fromstring(svg)
    assert root.tag == SVG + "svg"
    panels, current = {}, None
    for e in root.iter():
        text = (e.text or "").strip()
        if e.tag == SVG + "text" and "rotate" in (e.get("transform") or ""):
            current = panels.setdefault(text, {"y": [], "x": [], "curve": None, "axis": None})
        elif current is None:
            continue
        elif e.tag == SVG + "text" and e.get("text-anchor") == "end":
            current["y"].append((float(e.get("y")), float(text)))
        elif e.tag == SVG + "text" and e.get("dy") == "0.76em" and text != "t [s]":
            current["x"].append((float(e.get("x")), float(text)))
        elif e.tag == SVG + "polyline" and e.get("stroke") == CURVE:
            current["curve"] = _points(e)
        elif e.tag == SVG + "polyline" and current["axis"] is None:
            # The y axis: the panel's first line, vertical, its ends the axis range.
            p = _points(e)
            if len(p) == 2 and p[0, 0] == p[1, 0]:
                current["axis"] = p[:, 1]
    return root, panels


def _to_value(ticks, pixels):
    """Pixel coordinates to values by the straight line through the tick labels."""
    px, v = np.array(ticks).T
    slope, intercept = np.polyfit(px, v, 1)
    return intercept + slope * np.asarray(pixels), abs(slope)


@pytest.fixture(scope="module")
def case6():
    return phugoid.simulate(CASE6 / "scenario.toml")


@pytest.fixture(scope="module")
def manoeuvre():
    # The Ce500 with an elevator and an aileron step: every panel's channel moves.
    return phugoid.simulate_aircraft(
        "citation-500:cruise", duration_s=20, altitude_m=2000, airspeed_m_s=59.9,
        output_interval_s=0.1, controls={"delta_e": -0.01, "delta_a": 0.01},
    )


def _check_curve(run, name, panel):
    """The panel's curve, read back through its tick labels, spans the channel's values
    (angles in deg) over the run's time."""
    values = np.asarray(run[name])
    if name.endswith("_rad") or name.endswith("_rad_s"):
        values = np.degrees(values)
    assert np.ptp(values) > 0, name
    drawn, per_px = _to_value(panel["y"], panel["curve"][:, 1])
    # The pixels are whole numbers: the drawn extremes within 1.5 px of the channel's.
    tol = 1.5 * per_px
    assert tol < 0.1 * max(np.ptp(values), np.abs(values).max()), name
    assert drawn.min() == pytest.approx(values.min(), abs=tol), name
    assert drawn.max() == pytest.approx(values.max(), abs=tol), name
    t = np.asarray(run.time_s)
    times, per_px_t = _to_value(panel["x"], panel["curve"][:, 0])
    assert times.min() == pytest.approx(t[0], abs=1.5 * per_px_t), name
    assert times.max() == pytest.approx(t[-1], abs=1.5 * per_px_t), name


def test_repr_svg_is_the_simulate_figure_with_si_labels(manoeuvre):
    root, panels = _panels(manoeuvre._repr_svg_())
    texts = [(e.text or "").strip() for e in root.iter(SVG + "text")]
    assert manoeuvre.name in texts                  # the title: the scenario's name
    assert texts.count("t [s]") == 2                # the time axis, under each column
    assert set(panels) == set(PANELS.values())
    # Two columns of five panels: 2 x 640 px wide.
    assert root.get("width") == "1280"


def test_svg_curves_span_the_simulated_values(manoeuvre, case6):
    _, panels = _panels(manoeuvre.svg())
    for name, label in PANELS.items():
        _check_curve(manoeuvre, name, panels[label])
    # The dropped sphere falls thousands of metres: its altitude axis spans all of them, and
    # its curve and that of the sinking speed V_D match the run.
    _, drop = _panels(case6.svg())
    h = np.asarray(case6.altitude_m)
    assert np.ptp(h) > 1000
    axis, _ = _to_value(drop["h [m]"]["y"], drop["h [m]"]["axis"])
    assert axis.min() <= h.min() and axis.max() >= h.max()
    _check_curve(case6, "altitude_m", drop["h [m]"])
    _check_curve(case6, "velocity_down_m_s", drop["V_D [m/s]"])


def test_nesc_columns_draw_the_same_si_figure(case6):
    nesc = phugoid.simulate(CASE6 / "scenario.toml", nesc=True)
    assert "altitude_m" not in nesc and "altitudeMsl_ft" in nesc
    assert nesc.svg() == case6.svg()


def test_an_unpickled_simulation_keeps_its_channels_but_not_its_figure(case6):
    import pickle

    back = pickle.loads(pickle.dumps(case6))
    assert back.name == case6.name and back.steps == case6.steps
    assert list(back) == list(case6)
    assert np.array_equal(back.altitude_m, case6.altitude_m) and back.altitude_m.unit == "m"
    assert back._repr_svg_() is None
    with pytest.raises(ValueError, match="unpickled"):
        back.svg()
