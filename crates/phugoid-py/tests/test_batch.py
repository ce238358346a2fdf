"""modes_batch: the same numbers as modes() condition by condition, dtypes and shapes, the
structured-array form equal to the list of replaced conditions, invalid rows as NaN."""

import numpy as np
import pytest

import phugoid

MODES = ("short_period", "phugoid", "aperiodic_roll", "dutch_roll", "spiral")
QUANTITIES = (
    "period_s",
    "damping_ratio",
    "natural_frequency_rad_s",
    "half_amplitude_time_s",
    "doubling_time_s",
    "time_constant_s",
)


def grid():
    g = np.zeros(12, dtype=[("m", "f8"), ("V", "f8"), ("Cma", "f8")])
    g["m"] = np.repeat([3500.0, 4547.8, 6500.0], 4)
    g["V"] = np.tile([50.0, 59.9, 80.0, 120.0], 3)
    g["Cma"] = np.linspace(-0.8, -0.2, 12)
    return g


def test_equals_modes_one_by_one(cruise, ce500):
    conditions = ce500.conditions + [cruise.replace(m=6000.0, V=90.0)]
    b = phugoid.modes_batch(conditions)
    assert b.size == 4 and b["valid"].all()
    for k, c in enumerate(conditions):
        m = phugoid.modes(c)
        for motion in ("symmetric", "asymmetric"):
            got = b[f"{motion}_eigenvalues"][k]
            if getattr(m, motion) is None:
                assert np.isnan(got).all()
            else:
                assert np.array_equal(got, getattr(m, motion).eigenvalues)
        for name in MODES:
            try:
                mode = m[name]
            except KeyError:
                # A mode the condition lacks (start-2 has no asymmetric data): every slot NaN.
                assert np.isnan(b[f"{name}_eigenvalues"][k]).all()
                for q in QUANTITIES:
                    assert np.isnan(b[f"{name}_{q}"][k]), (name, q)
                continue
            roots = b[f"{name}_eigenvalues"][k]
            assert np.array_equal(roots[: len(mode.eigenvalues)], mode.eigenvalues)
            assert np.isnan(roots[len(mode.eigenvalues) :]).all()
            for q in QUANTITIES:
                want = getattr(mode, q)
                got = b[f"{name}_{q}"][k]
                assert (np.isnan(got) and want is None) or got == want, (name, q)


def test_notes_eigenvalues_in_a_batch(cruise):
    b = phugoid.modes_batch([cruise])
    sp = b.short_period_eigenvalues[0, 0] * cruise.chord_time_s
    assert abs(sp - (-0.0391608 + 0.0379406j)) < 1e-6
    assert np.isnan(b.spiral_eigenvalues[0, 1])  # one real root


def test_dtypes_and_shapes(cruise):
    b = phugoid.modes_batch(grid(), base=cruise)
    assert b["valid"].dtype == np.bool_ and b["valid"].shape == (12,)
    assert b["symmetric_eigenvalues"].dtype == np.complex128
    assert b["symmetric_eigenvalues"].shape == (12, 4)
    assert b["dutch_roll_eigenvalues"].shape == (12, 2)
    assert b["phugoid_damping_ratio"].dtype == np.float64
    assert b["phugoid_damping_ratio"].shape == (12,)


def test_structured_array_equals_replaced_conditions(cruise):
    g = grid()
    by_fields = phugoid.modes_batch(g, base=cruise)
    by_conditions = phugoid.modes_batch(
        [cruise.replace(m=r["m"], V=r["V"], Cma=r["Cma"]) for r in g]
    )
    for key in by_fields:
        assert np.array_equal(by_fields[key], by_conditions[key], equal_nan=key != "valid"), key
    # A mapping of columns is the same as the structured array.
    mapping = phugoid.modes_batch({n: g[n] for n in g.dtype.names}, base=cruise)
    assert np.array_equal(mapping["phugoid_period_s"], by_fields["phugoid_period_s"])


def test_rows_across_task_blocks_are_their_own_conditions(cruise):
    # The batch runs in tasks of 256 rows, each written to a scratch block and then copied out
    # column by column: 600 rows (two full blocks and a short one) with invalid rows at the
    # blocks' edges must each hold the numbers of modes() of their own condition, or NaN.
    n = 600
    mass = np.linspace(3500.0, 6500.0, n)
    bad = [0, 255, 256, 511, 512, 599]
    mass[bad] = -1.0
    b = phugoid.modes_batch({"m": mass}, base=cruise)
    assert np.flatnonzero(~b["valid"]).tolist() == bad
    for k in range(n):
        if k in bad:
            assert np.isnan(b["symmetric_eigenvalues"][k]).all()
            assert np.isnan(b["spiral_time_constant_s"][k])
            continue
        m = phugoid.modes(cruise.replace(m=mass[k]))
        assert np.array_equal(b["symmetric_eigenvalues"][k], m.symmetric.eigenvalues), k
        assert np.array_equal(b["asymmetric_eigenvalues"][k], m.asymmetric.eigenvalues), k
        assert b["phugoid_period_s"][k] == m["phugoid"].period_s, k
        assert b["spiral_time_constant_s"][k] == m["spiral"].time_constant_s, k


def test_strided_field_columns_are_read_in_place(cruise):
    # A structured array's fields and reversed or stepped views are strided; the batch reads
    # them where they lie (no contiguous copy) and must give the rows of a contiguous copy.
    m = np.linspace(3500.0, 6500.0, 40)
    want = phugoid.modes_batch({"m": np.ascontiguousarray(m[::-3])}, base=cruise)
    got = phugoid.modes_batch({"m": m[::-3]}, base=cruise)
    assert m[::-3].strides == (-24,)
    for key in want:
        assert np.array_equal(got[key], want[key], equal_nan=key != "valid"), key
    g = np.zeros(40, dtype=[("pad", "f8"), ("m", "f8"), ("Cma", "f8")])
    g["m"], g["Cma"] = m, np.linspace(-0.8, -0.3, 40)
    assert g["m"].strides == (24,)
    by_fields = phugoid.modes_batch(g[["m", "Cma"]], base=cruise)
    by_copies = phugoid.modes_batch(
        {"m": g["m"].copy(), "Cma": g["Cma"].copy()}, base=cruise
    )
    for key in by_copies:
        assert np.array_equal(by_fields[key], by_copies[key], equal_nan=key != "valid"), key


def test_invalid_rows_are_nan(cruise):
    b = phugoid.modes_batch({"m": np.array([4000.0, -1.0, 5000.0])}, base=cruise)
    assert b["valid"].tolist() == [True, False, True]
    assert np.isnan(b["symmetric_eigenvalues"][1]).all()
    assert not np.isnan(b["symmetric_eigenvalues"][[0, 2]]).any()


def test_a_reused_buffer_is_overwritten_in_every_slot(cruise, ce500):
    # A released batch's buffer is reused by the next (the module keeps one spare): a batch of
    # all-valid rows, released, then a smaller one with an invalid row and a condition without
    # asymmetric data must hold exactly modes()' numbers and NaN, never the first one's values.
    g = np.zeros(3000, dtype=[("m", "f8")])
    g["m"] = np.linspace(3500.0, 6500.0, 3000)
    first = phugoid.modes_batch(g, base=cruise)
    assert first["valid"].all()
    del first
    start2 = ce500.condition("start-2")
    conditions = [start2, cruise.replace(m=5000.0)]
    b = phugoid.modes_batch(conditions)
    for k, c in enumerate(conditions):
        m = phugoid.modes(c)
        assert np.array_equal(b["symmetric_eigenvalues"][k], m.symmetric.eigenvalues)
        assert np.array_equal(b["phugoid_period_s"][k], m["phugoid"].period_s)
    assert np.isnan(b["asymmetric_eigenvalues"][0]).all()
    for name in ("aperiodic_roll", "dutch_roll", "spiral"):
        assert np.isnan(b[f"{name}_eigenvalues"][0]).all()
        assert np.isnan(b[f"{name}_damping_ratio"][0])
    bad = phugoid.modes_batch({"m": np.array([-1.0, 4000.0])}, base=cruise)
    assert bad["valid"].tolist() == [False, True]
    for key, column in bad.items():
        if key != "valid":
            assert np.isnan(column[0]).all(), key


def test_live_batches_do_not_share_memory(cruise):
    # Only a released batch's buffer is reused: two batches alive at once, or one column kept
    # after its batch was dropped, keep their own numbers while later batches run.
    g = grid()
    a = phugoid.modes_batch(g, base=cruise)
    kept = phugoid.modes_batch(g[:4], base=cruise)["phugoid_period_s"]
    want_a = {k: np.array(v) for k, v in a.items()}
    want_kept = np.array(kept)
    g2 = grid()
    g2["m"] *= 1.3
    b = phugoid.modes_batch(g2, base=cruise)
    c = phugoid.modes_batch(g2[:4], base=cruise)
    assert not np.array_equal(b["phugoid_period_s"], want_a["phugoid_period_s"])
    for key in a:
        assert np.array_equal(a[key], want_a[key], equal_nan=key != "valid"), key
        if key != "valid":
            assert not np.shares_memory(a[key], b[key]), key
            assert not np.shares_memory(a[key], c[key]), key
    assert np.array_equal(kept, want_kept)
    assert not np.shares_memory(kept, c["phugoid_period_s"])


def test_errors(cruise):
    with pytest.raises(TypeError):
        phugoid.modes_batch(grid())
    with pytest.raises(ValueError, match="unknown key"):
        phugoid.modes_batch({"mass": np.ones(2)}, base=cruise)


def test_to_pandas(cruise):
    pytest.importorskip("pandas")
    df = phugoid.modes_batch(grid(), base=cruise).to_pandas()
    assert len(df) == 12 and "phugoid_period_s" in df and "symmetric_eigenvalues[3]" in df


def replaced_or_none(base, **fields):
    try:
        return base.replace(**fields)
    except ValueError:
        return None


@pytest.mark.parametrize(
    "aircraft, condition, columns",
    [
        # Primary values and both tables; invalid rows of each kind (a non-finite or negative
        # value, KX2 KZ2 <= KXZ^2, theta0 past pi/2).
        (
            "citation-500",
            "cruise",
            {
                "V": [59.9, 80.0, np.inf, 70.0, 65.0, 59.9],
                "theta0": [0.0, 0.1, 0.0, 2.0, -0.05, 0.0],
                "Cma": [-0.43, np.nan, -0.5, -0.6, -0.3, -0.45],
                "Cnb": [0.1348, 0.2, 0.05, 0.1, 0.16, -0.1],
                "KXZ": [0.002, 0.01, 0.0, 0.002, 0.2, 0.0],
                "KY2": [0.98, 1.2, 0.9, 1.0, 0.8, -1.0],
            },
        ),
        # Density from the printed muc (kept as a given density when m changes); the condition
        # has no asymmetric table, so a row setting Cnb does not build.
        ("citation-500", "start-2", {"m": [5000.0, 6035.0, 7000.0], "rho": [0.5, 0.9, 1.2]}),
        ("citation-500", "start-2", {"m": [5000.0, 6035.0], "Cnb": [0.1, 0.2]}),
        # Altitude and airspeed through their Python names; a condition of another aircraft.
        (
            "b747-cr2144",
            "as-given",
            {"altitude_m": [0.0, 6000.0, 12192.0, 90000.0], "airspeed_m_s": [120.0, 200.0, 265.0, 250.0]},
        ),
        # No derivatives at all: every row builds but has no modes.
        ("citation-ii", "standard", {"m": [5000.0, 6000.0]}),
    ],
)
def test_fields_equal_replace_row_by_row(aircraft, condition, columns):
    # The batch over fields prepares the base once and sets each row's values on copies (the
    # fast route); Condition.replace builds each condition through the library's builder from
    # the base (the route it replaces): every array must be equal, NaN where replace raises.
    base = phugoid.Aircraft.builtin(aircraft).condition(condition)
    cols = {k: np.asarray(v, dtype=float) for k, v in columns.items()}
    n = len(next(iter(cols.values())))
    by_fields = phugoid.modes_batch(cols, base=base)
    rows = [replaced_or_none(base, **{k: float(v[i]) for k, v in cols.items()}) for i in range(n)]
    built = [r for r in rows if r is not None]
    by_conditions = phugoid.modes_batch(built) if built else None
    j = 0
    for i, r in enumerate(rows):
        if r is None:
            assert not by_fields["valid"][i], i
            assert np.isnan(by_fields["symmetric_eigenvalues"][i]).all()
            continue
        for key in by_fields:
            got, want = by_fields[key][i], by_conditions[key][j]
            assert np.array_equal(got, want, equal_nan=key != "valid"), (i, key)
        j += 1
    assert j == len(built)
    if aircraft == "citation-500" and condition == "cruise":
        assert 0 < int(by_fields["valid"].sum()) < n  # both kinds of row were exercised


def test_a_field_given_twice_takes_the_last_value(cruise):
    # "m" and "mass_kg" are one field: as in Condition.replace, the later one wins.
    b = phugoid.modes_batch({"m": np.array([3000.0]), "mass_kg": np.array([6000.0])}, base=cruise)
    want = phugoid.modes_batch([cruise.replace(m=6000.0)])
    assert np.array_equal(b["phugoid_period_s"], want["phugoid_period_s"])
    other = phugoid.modes_batch([cruise.replace(m=3000.0)])
    assert not np.array_equal(b["phugoid_period_s"], other["phugoid_period_s"])
