"""Atmosphere against the US-1976 table (validation/us1976/PROVENANCE.md), air data against the
compressible Pitot relations written out here, attitude against the 3-2-1 definitions."""

import numpy as np
import pytest

import phugoid

# Geometric altitude Z (m), T (K), p (Pa), ρ (kg/m³), a (m/s): the table at geometric altitude.
GEOMETRIC = [
    (0, 288.150, 101325, 1.22500, 340.294),
    (1000, 281.651, 89876.3, 1.11166, 336.435),
    (5000, 255.676, 54048.3, 0.736428, 320.546),
    (10000, 223.252, 26499.9, 0.413510, 299.532),
    (11000, 216.774, 22700.0, 0.364802, 295.154),
]
# Geopotential altitude H (m): the layer bases.
GEOPOTENTIAL = [
    (11000, 216.65, 22632.1, 0.363918, 295.070),
    (20000, 216.65, 5474.89, 0.0880348, 295.070),
    (32000, 228.65, 868.019, 0.0132250, 303.131),
]


def half_unit(x):
    """Half a unit in the last printed digit of the table value x (6 significant digits)."""
    return 0.5 * 10.0 ** (np.floor(np.log10(abs(x))) - 5)


@pytest.mark.parametrize("geopotential, table", [(False, GEOMETRIC), (True, GEOPOTENTIAL)])
def test_us1976_table(geopotential, table):
    h = np.array([row[0] for row in table], dtype=float)
    s = phugoid.atmosphere(h, geopotential=geopotential)
    for k, (_, t, p, rho, a) in enumerate(table):
        assert abs(s.temperature_k[k] - t) <= max(half_unit(t), 0.0005)
        assert abs(s.pressure_pa[k] - p) <= max(half_unit(p), 0.05)
        assert abs(s.density_kg_m3[k] - rho) <= half_unit(rho)
        assert abs(s.speed_of_sound_m_s[k] - a) <= 0.0005


def test_shapes_and_scalars():
    h = np.linspace(0, 20000, 12).reshape(3, 4)
    s = phugoid.atmosphere(h)
    assert s.density_kg_m3.shape == (3, 4) and s.density_kg_m3.dtype == np.float64
    assert np.array_equal(s.density_kg_m3.ravel(), phugoid.atmosphere(h.ravel()).density_kg_m3)
    assert isinstance(phugoid.atmosphere(0.0).temperature_k, float)
    # A large array goes through the parallel path: same numbers.
    big = np.linspace(0, 86000, 200_001)
    small = phugoid.atmosphere(big[::1000])
    assert np.array_equal(phugoid.atmosphere(big).pressure_pa[::1000], small.pressure_pa)


def test_temperature_offset_keeps_pressure():
    std, hot = phugoid.atmosphere(3000.0), phugoid.atmosphere(3000.0, temperature_offset_k=15)
    assert hot.pressure_pa == std.pressure_pa
    assert hot.temperature_k == pytest.approx(std.temperature_k + 15, abs=1e-12)


def test_out_of_range_is_a_value_error():
    with pytest.raises(ValueError, match="outside the US Standard Atmosphere 1976 range"):
        phugoid.atmosphere([0.0, 90000.0])


def test_airdata_against_the_pitot_relations():
    h, cas = 3048.0, np.array([50.0, 100.0, 150.0])
    d = phugoid.airdata(h, cas_m_s=cas)
    s = phugoid.atmosphere(h)
    p0, a0, rho0 = 101325.0, 340.294, 1.225
    # Subsonic: qc = p ((1 + 0.2 M²)^3.5 − 1); CAS = a0 sqrt(5 ((qc/p0 + 1)^(2/7) − 1)).
    qc = s.pressure_pa * ((1 + 0.2 * d.mach**2) ** 3.5 - 1)
    assert np.allclose(d.impact_pressure_pa, qc, rtol=1e-12)
    assert np.allclose(a0 * np.sqrt(5 * ((qc / p0 + 1) ** (2 / 7) - 1)), cas, rtol=2e-6)
    assert np.allclose(d.tas_m_s, d.mach * s.speed_of_sound_m_s, rtol=1e-14)
    assert np.allclose(d.eas_m_s, d.tas_m_s * np.sqrt(s.density_kg_m3 / rho0), rtol=1e-14)
    assert np.allclose(d.dynamic_pressure_pa, 0.5 * s.density_kg_m3 * d.tas_m_s**2, rtol=1e-14)
    # Broadcasting: altitudes against one speed.
    assert phugoid.airdata([0, 1000, 2000], tas_m_s=100).mach.shape == (3,)
    with pytest.raises(TypeError):
        phugoid.airdata(0, tas_m_s=1, mach=0.1)
    with pytest.raises(ValueError, match="non-negative"):
        phugoid.airdata(0, tas_m_s=-1)


def test_quaternion_of_a_pure_yaw_and_round_trips():
    psi = 0.7
    q = phugoid.euler_to_quaternion([0, 0, psi])
    assert np.allclose(q, [np.cos(psi / 2), 0, 0, np.sin(psi / 2)], atol=1e-15)
    rng = np.random.default_rng(1)
    e = np.column_stack(
        [rng.uniform(-3, 3, 100), rng.uniform(-1.5, 1.5, 100), rng.uniform(-3, 3, 100)]
    )
    assert phugoid.euler_to_quaternion(e).shape == (100, 4)
    assert np.allclose(phugoid.quaternion_to_euler(phugoid.euler_to_quaternion(e)), e, atol=1e-12)
    assert np.allclose(phugoid.dcm_to_euler(phugoid.euler_to_dcm(e)), e, atol=1e-12)


def test_dcm_is_the_3_2_1_product():
    phi, theta, psi = 0.3, -0.2, 1.1
    def tx(a): return np.array([[1, 0, 0], [0, np.cos(a), np.sin(a)], [0, -np.sin(a), np.cos(a)]])
    def ty(a): return np.array([[np.cos(a), 0, -np.sin(a)], [0, 1, 0], [np.sin(a), 0, np.cos(a)]])
    def tz(a): return np.array([[np.cos(a), np.sin(a), 0], [-np.sin(a), np.cos(a), 0], [0, 0, 1]])
    want = tx(phi) @ ty(theta) @ tz(psi)
    assert np.allclose(phugoid.euler_to_dcm([phi, theta, psi]), want, atol=1e-15)
    with pytest.raises(ValueError):
        phugoid.dcm_to_euler(2 * np.eye(3))
    with pytest.raises(ValueError):
        phugoid.quaternion_to_euler([0, 0, 0, 0])


# --- WGS-84 geodetic <-> ECEF -------------------------------------------------------------------
# WGS-84 (NIMA TR8350.2): a = 6 378 137 m, b = 6 356 752.3142 m. On the equator at 0° the
# ECEF X is a + h; at the north pole Z is b + h.


def test_geodetic_to_ecef_at_the_equator_and_the_pole():
    r = phugoid.geodetic_to_ecef([0.0, np.pi / 2], [0.0, 0.0], [100.0, 0.0])
    assert r["x_m"][0] == pytest.approx(6_378_137.0 + 100.0, abs=1e-6)
    assert abs(r["y_m"][0]) < 1e-9 and abs(r["z_m"][0]) < 1e-9
    assert r["z_m"][1] == pytest.approx(6_356_752.3142, abs=1e-4)
    g = phugoid.ecef_to_geodetic(0.0, 0.0, 6_356_752.3142 + 500.0)
    assert g["latitude_rad"] == pytest.approx(np.pi / 2, abs=1e-15)
    assert g["altitude_m"] == pytest.approx(500.0, abs=1e-4)


def test_geodetic_round_trip_broadcasts():
    lat = np.linspace(-1.5, 1.5, 7)[:, None]
    lon = np.array([-3.0, 0.0, 2.0])
    r = phugoid.geodetic_to_ecef(lat, lon, 10_000.0)
    assert r["x_m"].shape == (7, 3)
    g = phugoid.ecef_to_geodetic(r["x_m"], r["y_m"], r["z_m"])
    assert np.abs(g["latitude_rad"] - lat).max() < 1e-13
    assert np.abs(g["longitude_rad"] - lon).max() < 1e-13
    assert np.abs(g["altitude_m"] - 10_000.0).max() < 1e-6


def test_geodetic_bad_input_raises():
    with pytest.raises(ValueError, match="latitude"):
        phugoid.geodetic_to_ecef(2.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="finite"):
        phugoid.ecef_to_geodetic(np.nan, 0.0, 7e6)
    with pytest.raises(ValueError, match="centre"):
        phugoid.ecef_to_geodetic(0.0, 0.0, 0.0)
