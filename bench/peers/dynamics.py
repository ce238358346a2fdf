#!/usr/bin/env python3
"""Peer benchmark of the nonlinear 6-DOF simulator (issue 10): phugoid against JSBSim on the
same vehicles and cases, in one run, with the accuracy of both checked against the NESC
reference trajectories at 30 s.

Usage:  python3 bench/peers/dynamics.py [PASSES]   (from anywhere; makes bench/peers/.venv-jsbsim
        with setup-jsbsim-venv.sh: jsbsim and numpy only; builds the phugoid side with
        `cargo build --release -p phugoid --example simulate_timing`; PASSES timed runs per
        configuration, median reported, default 5)

The cases (NASA/TM-2015-218675, data in validation/nesc/):
- case 6, the sphere with drag (1 slug, C_D = 0.1, S = 0.1963495 ft²) dropped from 30,000 ft
  over the rotating WGS-84 Earth with J2 gravitation, US-1976 atmosphere, 30 s;
- case 2, the tumbling brick (no drag, no damping), initial inertial body rates (10, 20, 30)
  deg/s, same Earth, 30 s.

JSBSim's Python package ships no NESC check-case model (its aircraft/ has a `ball`, with other
mass, inertia and drag), so this script writes JSBSim's model and initial-condition files from
the numbers of the DAVE-ML files in validation/nesc/All_models/ (mass, inertia, reference area,
C_D). JSBSim's own defaults are used for the Earth (WGS-84, J2 gravitation: gravity-model 1)
and the atmosphere (its US-1976 standard atmosphere). JSBSim's initial body rates are relative
to the Earth (FGInitialCondition); the brick's inertial rates are converted by subtracting the
Earth's rate, which at latitude 0, longitude 0 with zero Euler angles lies along x_b.

Timed (both sides, PASSES runs each, model loading and parsing not timed). The machine is
shared (2 cores, the other developers' builds: load average far above 2), so wall times
include other processes' time slices: each side's CPU time of its thread (phugoid: Linux
schedstat over blocks of runs of about 0.2 s; JSBSim: time.thread_time()) is measured too,
and us/step, simulated s per CPU s and the ratios use the best CPU time; the best and median
wall times (ms per run) are printed beside it:
- phugoid: `Setup::simulate_with_statistics` on the vehicle the scenario file builds (the DAVE-ML
  models, as `phugoid simulate` flies them): fixed-step RK4 over a ladder of steps from 3 s to
  0.005 s (four evaluations of the equations per step, the first taken from the previous
  output's evaluation when there was one), with an output sample (position, geodetic
  coordinates, Euler angles, atmosphere, air data) every 0.1 s, or every step for steps longer
  than 0.1 s; and the adaptive Dormand-Prince 5(4) at rtol = atol from 1e-2 to 1e-10 with its
  dense output every 3 s (its largest step). The ladders are dense so that each JSBSim row finds a
  phugoid row of nearly its own accuracy. Samples go into a new vector; CSV writing is not
  included.
- JSBSim: steps from 0.1 s to 0.001 s, its default integrators and Adams-Bashforth 4 for all
  four; `FGFDMExec.run()` once per step from Python after `run_ic()` (one evaluation of its
  models per step: JSBSim integrates with multistep Adams-Bashforth and rectangular-Euler
  schemes); no property is read inside the loop and no output file is written, which favours
  JSBSim (phugoid builds its samples). The Python call overhead is measured and printed.

Accuracy: at t = 30 s, the largest difference from the NESC reference (SIM 04; SIM 06 is shown
for the spread of the reference itself) over altitude and the NED velocity (case 6), or the
Euler angles and the body rates (case 2).

Ratios: JSBSim time / phugoid time (CPU) for the same simulated time (> 1: phugoid faster),
(a) at the scenario's step for both (phugoid is the more accurate there), (b) phugoid's
cheapest row whose error is no larger than JSBSim's default at the scenario step (equal or
better accuracy, as issue 10 asks), (d) every JSBSim row against phugoid's cheapest row that is
at least as accurate; the summary gives the smallest (d), JSBSim's best showing.
"""
import json
import math
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
NESC = ROOT / "validation" / "nesc"
SLUG_LB = 32.174049           # JSBSim's slug-to-lbm factor (weights are given in LBS)
OMEGA_EARTH_DEG_S = math.degrees(7.292115e-5)   # WGS-84 (JSBSim's and the NESC value)
DURATION_S = 30.0


def ensure_venv():
    py = subprocess.run(
        ["bash", str(HERE / "setup-jsbsim-venv.sh")], check=True, capture_output=True, text=True
    ).stdout.strip()
    env = dict(os.environ, PHUGOID_JSBSIM_VENV="1")
    os.execve(py, [py, __file__] + sys.argv[1:], env)


# --- JSBSim model files, from the DAVE-ML numbers ---------------------------------------------

def dml_value(path, var_id):
    text = (NESC / "All_models" / path).read_text()
    m = re.search(r'varID="%s"[^>]*initialValue="([^"]+)"' % var_id, text)
    return float(m.group(1))


def jsbsim_model(name, inertia_file, area_ft2, cd):
    mass = dml_value(inertia_file, "XMASS")
    ixx, iyy, izz = (dml_value(inertia_file, v) for v in ("XIXX", "XIYY", "XIZZ"))
    ixz = dml_value(inertia_file, "XIZX")
    drag = (
        f'<axis name="DRAG"><function name="aero/coefficient/CD"><product>'
        f"<property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>"
        f"<value>{cd!r}</value></product></function></axis>"
        if cd
        else ""
    )
    origin = "<x>0</x><y>0</y><z>0</z>"
    return f"""<?xml version="1.0"?>
<fdm_config name="{name}" version="2.0" release="BETA">
  <metrics>
    <wingarea unit="FT2">{area_ft2!r}</wingarea><wingspan unit="FT">1</wingspan><chord unit="FT">1</chord>
    <location name="AERORP" unit="IN">{origin}</location>
    <location name="EYEPOINT" unit="IN">{origin}</location>
    <location name="VRP" unit="IN">{origin}</location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2">{ixx!r}</ixx><iyy unit="SLUG*FT2">{iyy!r}</iyy><izz unit="SLUG*FT2">{izz!r}</izz>
    <ixy unit="SLUG*FT2">0</ixy><ixz unit="SLUG*FT2">{-ixz!r}</ixz><iyz unit="SLUG*FT2">0</iyz>
    <emptywt unit="LBS">{mass * SLUG_LB!r}</emptywt>
    <location name="CG" unit="IN">{origin}</location>
  </mass_balance>
  <ground_reactions/>
  <propulsion/>
  <aerodynamics>{drag}</aerodynamics>
</fdm_config>
"""


JSBSIM_IC = """<?xml version="1.0"?>
<initialize name="ic">
  <latitude unit="DEG" type="geodetic">0.0</latitude>
  <longitude unit="DEG">0.0</longitude>
  <altitude unit="FT">30000.0</altitude>
  <ubody unit="FT/SEC">0</ubody><vbody unit="FT/SEC">0</vbody><wbody unit="FT/SEC">0</wbody>
  <phi unit="DEG">0</phi><theta unit="DEG">0</theta><psi unit="DEG">0</psi>
</initialize>
"""


JSBSIM_CHANNELS = {
    "altitudeMsl_ft": "position/geod-alt-ft",
    "feVelocity_ft_s_X": "velocities/v-north-fps",
    "feVelocity_ft_s_Y": "velocities/v-east-fps",
    "feVelocity_ft_s_Z": "velocities/v-down-fps",
    "eulerAngle_deg_Yaw": "attitude/psi-deg",
    "eulerAngle_deg_Pitch": "attitude/theta-deg",
    "eulerAngle_deg_Roll": "attitude/phi-deg",
    "bodyAngularRateWrtEi_deg_s_Roll": "velocities/pi-rad_sec",
    "bodyAngularRateWrtEi_deg_s_Pitch": "velocities/qi-rad_sec",
    "bodyAngularRateWrtEi_deg_s_Yaw": "velocities/ri-rad_sec",
}


class quiet_stdout:
    """JSBSim's C++ side prints its banner and notes to file descriptor 1: silence it."""

    def __enter__(self):
        sys.stdout.flush()
        self.saved = os.dup(1)
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.close(null)

    def __exit__(self, *exc):
        os.dup2(self.saved, 1)
        os.close(self.saved)


def run_jsbsim(jsbsim, root, model, rates_deg_s, dt, integrators, passes):
    """JSBSim's version-1 initial-condition files take no body rates: they are set through the
    ic/ properties, relative to the Earth (the Earth's rate subtracted, along x_b here)."""
    times, cpu, final = [], [], None
    steps = round(DURATION_S / dt)
    for _ in range(passes):
        with quiet_stdout():
            fdm = jsbsim.FGFDMExec(str(root), None)
            fdm.set_debug_level(0)
            fdm.load_model(model)
            fdm.load_ic("ic", True)
            p, q, r = rates_deg_s
            fdm["ic/p-rad_sec"] = math.radians(p - OMEGA_EARTH_DEG_S)
            fdm["ic/q-rad_sec"] = math.radians(q)
            fdm["ic/r-rad_sec"] = math.radians(r)
            fdm.set_dt(dt)
            if integrators:
                for k, v in integrators.items():
                    fdm[f"simulation/integrator/{k}"] = v
            fdm.run_ic()
        run = fdm.run
        c, t = time.thread_time(), time.perf_counter()
        for _ in range(steps):
            run()
        times.append(time.perf_counter() - t)
        cpu.append(time.thread_time() - c)
        final = {k: fdm[p] for k, p in JSBSIM_CHANNELS.items()}
        for k in ("Roll", "Pitch", "Yaw"):
            final[f"bodyAngularRateWrtEi_deg_s_{k}"] = math.degrees(final[f"bodyAngularRateWrtEi_deg_s_{k}"])
        final["time"] = fdm.get_sim_time()
        final["gravity_model"] = fdm["simulation/gravity-model"]
    return steps, min(times), statistics.median(times), min(cpu), final


# --- phugoid ----------------------------------------------------------------------------------

def phugoid_example():
    subprocess.run(
        ["cargo", "build", "--quiet", "--release", "-p", "phugoid", "--example", "simulate_timing"],
        cwd=ROOT, check=True,
    )
    return ROOT / "target" / "release" / "examples" / "simulate_timing"


def scenario_with_step(case_dir, dt, tmp, tolerance=None):
    """The case's scenario file with another RK4 step (output every 0.1 s, or every step when
    the step is longer), or with the adaptive Dormand-Prince 5(4) at rtol = atol = tolerance
    (output every 3 s, which is also its largest step), and absolute DAVE-ML paths."""
    text = (NESC / case_dir / "scenario.toml").read_text()
    text = re.sub(r'"\.\./All_models/', '"%s/' % (NESC / "All_models"), text)
    if tolerance is None:
        text = re.sub(r"(?m)^dt_s = .*$", f"dt_s = {dt!r}", text)
        text = re.sub(r"(?m)^output_interval_s = .*$", f"output_interval_s = {max(dt, 0.1)!r}", text)
        path = tmp / f"{case_dir}-{dt}.toml"
    else:
        text = re.sub(r"(?m)^dt_s = .*$", "dt_s = 3.0", text)
        text = re.sub(r'(?m)^integrator = .*$',
                      f'integrator = "dopri45"\nrtol = {tolerance!r}\natol = {tolerance!r}', text)
        text = re.sub(r"(?m)^output_interval_s = .*$", "output_interval_s = 3.0", text)
        path = tmp / f"{case_dir}-dp45-{tolerance}.toml"
    path.write_text(text)
    return path


def run_phugoid(exe, scenarios, passes):
    out = subprocess.run([str(exe), str(passes)] + [str(s) for s in scenarios],
                         check=True, capture_output=True, text=True).stdout
    return [json.loads(line) for line in out.splitlines()]


# --- accuracy ---------------------------------------------------------------------------------

def reference_at_end(np, case_dir, sim):
    path = next((NESC / case_dir).glob(f"*_sim_{sim}.csv"))
    data = np.genfromtxt(path, delimiter=",", names=True)
    row = data[np.argmin(np.abs(data["time"] - DURATION_S))]
    return {k: float(row[k]) for k in data.dtype.names}


def error(final, ref, channels):
    """Largest difference over the channels; angles compared modulo 360 deg (JSBSim's yaw is
    in [0, 360), the NESC files' in (-180, 180])."""
    def diff(k):
        d = final[k] - ref[k]
        return (d + 180.0) % 360.0 - 180.0 if k.startswith("eulerAngle") else d
    return max(abs(diff(k)) for k in channels)


CASES = [
    # name, folder, JSBSim model, inertia file, area, CD, rates, scenario step, error channels, unit
    ("case 6 sphere with drag, WGS-84", "Atmos_06_DroppedSphereEllipsoidalNoWind", "sphere",
     "cannonball_inertia.dml", 0.1963495, 0.1, (0.0, 0.0, 0.0), 0.01,
     ["altitudeMsl_ft", "feVelocity_ft_s_X", "feVelocity_ft_s_Y", "feVelocity_ft_s_Z"],
     "ft or ft/s"),
    ("case 2 tumbling brick, no damping", "Atmos_02_TumblingBrickNoDamping", "brick",
     "brick_inertia.dml", 0.22222, 0.0, (10.0, 20.0, 30.0), 0.005,
     ["eulerAngle_deg_Yaw", "eulerAngle_deg_Pitch", "eulerAngle_deg_Roll",
      "bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch",
      "bodyAngularRateWrtEi_deg_s_Yaw"], "deg or deg/s"),
]
PHUGOID_STEPS = [3.0, 2.5, 2.0, 1.5, 1.2, 1.0, 0.75, 0.6, 0.5, 0.4, 0.3, 0.25, 0.2, 0.15, 0.1, 0.05,
                 0.025, 0.02, 0.01, 0.005]
PHUGOID_TOLERANCES = [1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-6, 1e-8, 1e-10]
JSBSIM_STEPS = [0.1, 0.05, 0.02, 0.01, 0.005, 0.0025, 0.001]
JSBSIM_AB4 = {"rate/rotational": 5, "rate/translational": 5,
              "position/rotational": 5, "position/translational": 5}

CE500_HOUR = """name = "Ce500 cruise, derivative model, one hour at 100 Hz"
[vehicle]
aircraft = "citation-500:cruise"
[earth]
model = "flat"
[initial]
altitude_m = 2000
velocity_north_m_s = 59.9
[controls]
delta_e_rad = -0.001
[run]
duration_s = 3600
dt_s = 0.01
integrator = "rk4"
output_interval_s = 1
"""


def main():
    if os.environ.get("PHUGOID_JSBSIM_VENV") != "1":
        ensure_venv()
    import jsbsim
    import numpy as np

    passes = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    print(f"jsbsim {jsbsim.__version__}, numpy {np.__version__}, python {sys.version.split()[0]}, "
          f"{os.cpu_count()} CPUs, load average {os.getloadavg()}")
    exe = phugoid_example()
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="phugoid-jsbsim-"))
    root = tmp / "jsbsim"
    root.mkdir()

    # The Python overhead of one call into JSBSim (a call that does no work).
    with quiet_stdout():
        fdm = jsbsim.FGFDMExec(str(root), None)
    n = 100_000
    t = time.perf_counter()
    for _ in range(n):
        fdm.get_sim_time()
    call_us = (time.perf_counter() - t) / n * 1e6
    print(f"Python overhead of one call into JSBSim (get_sim_time): {call_us:.3f} us")

    summary = []
    for (name, case_dir, model, inertia, area, cd, rates, step, channels, unit) in CASES:
        (root / "aircraft" / model).mkdir(parents=True, exist_ok=True)
        (root / "aircraft" / model / f"{model}.xml").write_text(jsbsim_model(model, inertia, area, cd))
        (root / "aircraft" / model / "ic.xml").write_text(JSBSIM_IC)
        ref4, ref6 = reference_at_end(np, case_dir, "04"), reference_at_end(np, case_dir, "06")
        spread = error(ref6, ref4, channels)
        print()
        print(f"{name}: {DURATION_S:.0f} s; error = largest |x - SIM 04| at 30 s over {', '.join(channels)} "
              f"({unit}); SIM 06 vs SIM 04: {spread:.2e}")
        print(f"   {'':34s} {'step s':>7s} {'steps':>6s} {'wall best':>9s} {'wall med':>9s} "
              f"{'CPU ms':>9s} {'us/step':>8s} {'sim s/CPU s':>12s} {'error':>9s}")
        rows = []
        scen = [scenario_with_step(case_dir, dt, tmp) for dt in PHUGOID_STEPS]
        for r, dt in zip(run_phugoid(exe, scen, passes), PHUGOID_STEPS):
            rows.append(("phugoid RK4", dt, r["steps"], r["best_s"], r["median_s"], r["cpu_best_s"],
                         error(r["final"], ref4, channels)))
        scen = [scenario_with_step(case_dir, None, tmp, tol) for tol in PHUGOID_TOLERANCES]
        for r, tol in zip(run_phugoid(exe, scen, passes), PHUGOID_TOLERANCES):
            rows.append((f"phugoid DP45 tol {tol:.0e}", DURATION_S / r["steps"], r["steps"], r["best_s"],
                         r["median_s"], r["cpu_best_s"], error(r["final"], ref4, channels)))
        for label, integ in (("JSBSim default integrators", None), ("JSBSim AB4 everywhere", JSBSIM_AB4)):
            for dt in JSBSIM_STEPS:
                steps, wall, med, cpu, final = run_jsbsim(jsbsim, root, model, rates, dt, integ, passes)
                assert abs(final["time"] - DURATION_S) < 1e-6 and final["gravity_model"] == 1.0
                rows.append((label, dt, steps, wall, med, cpu, error(final, ref4, channels)))
        for label, dt, steps, wall, med, cpu, err in rows:
            print(f"   {label:34s} {dt:7.4f} {steps:6d} {wall * 1e3:9.3f} {med * 1e3:9.3f} "
                  f"{cpu * 1e3:9.3f} {cpu / steps * 1e6:8.3f} {DURATION_S / cpu:12.0f} {err:9.2e}")
        # The ratios from the CPU times (the wall times are printed beside them).
        rows = [(label, dt, steps, cpu, err) for label, dt, steps, wall, med, cpu, err in rows]
        ph = next(r for r in rows if r[0] == "phugoid RK4" and r[1] == step)
        js = next(r for r in rows if r[0] == "JSBSim default integrators" and r[1] == step)
        equal = [r for r in rows if r[0].startswith("phugoid") and r[4] <= js[4]]
        ph_equal = min(equal, key=lambda r: r[3])
        best_js = [r for r in rows if r[0].startswith("JSBSim") and r[4] <= ph[4]]
        ratio_a = js[3] / ph[3]
        ratio_b = js[3] / ph_equal[3]
        print(f"   (a) same step {step} s: JSBSim default / phugoid CPU time = {ratio_a:.1f}x "
              f"(per step {js[3] / js[2] / (ph[3] / ph[2]):.1f}x; phugoid error {ph[4]:.1e} vs JSBSim {js[4]:.1e})")
        print(f"   (b) equal or better accuracy: JSBSim default at {step} s (error {js[4]:.1e}) / {ph_equal[0]} at "
              f"{ph_equal[1]:.4g} s (error {ph_equal[4]:.1e}) = {ratio_b:.1f}x   (goal >= 30x)")
        if best_js:
            b = min(best_js, key=lambda r: r[3])
            print(f"   (c) JSBSim's fastest row at phugoid's accuracy at {step} s: {b[0]} {b[1]} s "
                  f"(error {b[4]:.1e}), {b[3] / ph[3]:.1f}x phugoid's time")
        else:
            print(f"   (c) no JSBSim row reaches phugoid's error at {step} s ({ph[4]:.1e})")
        # (d) every JSBSim configuration against phugoid's cheapest run at least as accurate.
        ratios = []
        for r in rows:
            if r[0].startswith("JSBSim"):
                ok = [p for p in rows if p[0].startswith("phugoid") and p[4] <= r[4]]
                if ok:
                    p = min(ok, key=lambda p: p[3])
                    ratios.append(r[3] / p[3])
                    print(f"   (d) {r[0]} {r[1]} s (error {r[4]:.1e}) / {p[0]} {p[1]:.4g} s "
                          f"(error {p[4]:.1e}) = {r[3] / p[3]:.1f}x")
        summary.append((name, ratio_a, ratio_b, min(ratios), max(ratios)))

    print()
    hour = tmp / "ce500-hour.toml"
    hour.write_text(CE500_HOUR)
    (r,) = run_phugoid(exe, [hour], 3)
    r["median_s"] = r["cpu_best_s"]
    f = r["final"]
    print(f"Ce500 cruise derivative model (citation-500:cruise, flat Earth, delta_e step -0.001 rad), "
          f"3600 s at 100 Hz, RK4, output every 1 s:")
    print(f"   {r['steps']} steps, whole run {r['median_s']:.3f} s (CPU time, best of {r['blocks']}; wall best {r['best_s']:.3f} s), "
          f"{r['median_s'] / r['steps'] * 1e9:.0f} ns/step, {3600 / r['median_s']:.0f} simulated s per CPU s; "
          f"at 3600 s: altitude {f['altitudeMsl_ft'] * 0.3048:.1f} m, V_N {f['feVelocity_ft_s_X'] * 0.3048:.2f} m/s")
    print()
    for name, a, b, lo, hi in summary:
        print(f"ratio JSBSim / phugoid (CPU time), {name}: same step {a:.1f}x; equal or better accuracy "
              f"{b:.1f}x against JSBSim's default at that step, {lo:.1f}x to {hi:.1f}x over every JSBSim row")
    print(f"load average at the end {os.getloadavg()}")


if __name__ == "__main__":
    main()
