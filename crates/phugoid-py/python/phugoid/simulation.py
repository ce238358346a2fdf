"""The nonlinear 6-DOF simulator (notes ch. 3; ``phugoid simulate``): a scenario flown by the
library, its time history as numpy arrays with their names and units."""

from __future__ import annotations

import os
import pathlib
from typing import Dict, Iterator, List, Mapping, Optional, Tuple, Union

import numpy as np

from . import _phugoid
from ._phugoid import ScenarioFileError

__all__ = ["Simulation", "simulate", "simulate_aircraft", "ScenarioFileError"]


class Simulation(Mapping[str, np.ndarray]):
    """A simulated run: one float64 array per output channel, by column name.

    SI columns (the default) are named ``<quantity>_<unit>``: ``time_s``, ``altitude_m``,
    ``velocity_north_m_s``, ``roll_rad``, ``roll_rate_rad_s``, … (those of
    ``phugoid simulate -o run.csv``); with ``nesc=True`` the NESC check-case names and
    English units (``time``, ``altitudeMsl_ft``, ``feVelocity_ft_s_X``,
    ``eulerAngle_deg_Roll``, …) to compare with the NASA files directly.

    Attributes
    ----------
    name : str
        The scenario's ``name``.
    units : dict of str
        The unit of each channel.
    steps, rate_evaluations, rejected_steps : int
        Integration steps, evaluations of the equations of motion, rejected steps (adaptive).

    Notes
    -----
    In a notebook a simulation shows as the figure of ``phugoid simulate --plot`` (its
    ``_repr_svg_``): altitude h [m], the Earth-relative velocity components V_N, V_E, V_D
    [m/s], the Euler angles ψ, θ, φ [deg] and the body rates p, q, r [deg/s] against time
    t [s], drawn by the library's plot crate whichever columns (SI or NESC) were asked for.
    """

    def __init__(self, native, state: Optional[tuple] = None) -> None:
        from . import Channel

        # `native` is the library's run; None for a simulation unpickled from its columns
        # (then it has no figure).
        self._native = native
        if native is not None:
            self.name: str = native.name()
            self.steps, self.rate_evaluations, self.rejected_steps = native.statistics()
            columns = native.columns()
        else:
            self.name, (self.steps, self.rate_evaluations, self.rejected_steps), columns = state
        self._channels: Dict[str, np.ndarray] = {
            name: Channel(values, name, unit, symbol, description)
            for name, unit, symbol, description, values in columns
        }

    def __reduce__(self):
        columns = [
            (c.name, c.unit, c.symbol, c.description, np.asarray(c)) for c in self._channels.values()
        ]
        statistics = (self.steps, self.rate_evaluations, self.rejected_steps)
        return (Simulation, (None, (self.name, statistics, columns)))

    def svg(self) -> str:
        """The figure of ``phugoid simulate --plot`` as SVG text.

        Ten panels on one time axis t [s]: h [m]; V_N, V_E, V_D [m/s] (Earth-relative,
        north-east-down); ψ, θ, φ [deg]; p, q, r [deg/s] (body rates relative to the inertial
        frame), titled with the scenario's name.

        Returns
        -------
        str
            A standalone SVG document.

        Raises
        ------
        ValueError
            An unpickled simulation (it keeps its columns only), or a run the figure cannot
            draw (fewer than two samples, a non-finite value).
        """
        if self._native is None:
            raise ValueError("an unpickled Simulation holds its channels only: run it again")
        return self._native.svg()

    def _repr_svg_(self) -> Optional[str]:
        """The notebook display: :meth:`svg`, or None (the text repr) for an unpickled
        simulation."""
        if self._native is None:
            return None
        return self.svg()

    def __repr__(self) -> str:
        time = self._channels.get("time_s", self._channels.get("time"))
        end = float(time[-1]) if time is not None and len(time) else float("nan")
        return f"Simulation({self.name!r}, {len(time) if time is not None else 0} samples, 0 to {end:g} s)"

    def __getitem__(self, key: str) -> np.ndarray:
        return self._channels[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._channels)

    def __len__(self) -> int:
        return len(self._channels)

    def __getattr__(self, name: str) -> np.ndarray:
        try:
            return self.__dict__["_channels"][name]
        except KeyError:
            raise AttributeError(name) from None

    @property
    def units(self) -> Dict[str, str]:
        return {k: v.unit for k, v in self._channels.items()}

    def to_pandas(self):
        """A pandas DataFrame indexed by time; ``df.attrs["units"]`` holds the units."""
        import pandas as pd

        time = "time_s" if "time_s" in self._channels else "time"
        df = pd.DataFrame({k: np.asarray(v) for k, v in self._channels.items() if k != time})
        df.index = pd.Index(np.asarray(self._channels[time]), name=time)
        df.attrs["units"] = self.units
        return df


def simulate(
    scenario: Union[str, os.PathLike],
    *,
    text: Optional[str] = None,
    base_dir: Union[str, os.PathLike, None] = None,
    nesc: bool = False,
) -> Simulation:
    """Fly a scenario file (the TOML of ``phugoid simulate``, docs/simulate.md).

    Parameters
    ----------
    scenario : str or os.PathLike
        The scenario file; its DAVE-ML paths are relative to its folder. With `text`, only a
        name for error messages.
    text : str, optional
        The scenario's TOML itself instead of a file; DAVE-ML paths are then relative to
        `base_dir` (default: the current directory).
    nesc : bool
        The NESC check-case columns and English units instead of SI.

    Returns
    -------
    Simulation

    Raises
    ------
    ScenarioFileError
        A scenario that does not read, with the CLI's text and ``.line``, ``.column``,
        ``.field``.
    ValueError
        A vehicle that cannot be built (a DAVE-ML file that does not read) or a run that fails
        (e.g. the vehicle leaves the atmosphere).
    """
    if text is None:
        path = pathlib.Path(scenario)
        if not path.is_file():
            raise ValueError(f"{path}: not a regular file")
        text = path.read_text(encoding="utf-8")
        origin, folder = str(path), path.parent
    else:
        origin = str(scenario)
        folder = pathlib.Path(base_dir) if base_dir is not None else pathlib.Path(".")
    return Simulation(_phugoid._simulate(text, origin, str(folder), bool(nesc)))


def _toml_number(x: float) -> str:
    x = float(x)
    if not np.isfinite(x):
        raise ValueError(f"{x} is not a finite number")
    return repr(x)


def simulate_aircraft(
    aircraft: str,
    *,
    duration_s: float,
    altitude_m: float,
    airspeed_m_s: float,
    dt_s: float = 0.01,
    output_interval_s: float = 0.1,
    pitch_rad: float = 0.0,
    earth: str = "flat",
    controls: Optional[Mapping[str, float]] = None,
    latitude_deg: float = 0.0,
    longitude_deg: float = 0.0,
    nesc: bool = False,
) -> Simulation:
    """Fly a built-in aircraft's derivative model (``aircraft = "citation-500:cruise"`` in a
    scenario) from level flight heading north, with RK4.

    Parameters
    ----------
    aircraft : str
        Built-in name, optionally ``:condition`` (e.g. ``"citation-500:cruise"``).
    duration_s, dt_s, output_interval_s : float
        Run length, RK4 step and output interval, s (the interval a whole number of steps).
    altitude_m, airspeed_m_s, pitch_rad : float
        The initial height (m), Earth-relative speed north (m/s) and pitch attitude θ (rad).
    earth : str
        ``flat``, ``round``, ``round-rotating`` or ``wgs84``.
    controls : mapping of str to float, optional
        Surface deflections from the reference condition, rad: ``delta_e``, ``delta_a``,
        ``delta_r`` (steps from t = 0).

    Returns
    -------
    Simulation
    """
    lines = [
        f"name = {aircraft!r}",
        "[vehicle]",
        f'aircraft = "{aircraft}"',
        "[earth]",
        f'model = "{earth}"',
        "[initial]",
        f"latitude_deg = {_toml_number(latitude_deg)}",
        f"longitude_deg = {_toml_number(longitude_deg)}",
        f"altitude_m = {_toml_number(altitude_m)}",
        f"velocity_north_m_s = {_toml_number(airspeed_m_s)}",
        f"pitch_rad = {_toml_number(pitch_rad)}",
    ]
    if controls:
        lines.append("[controls]")
        for k, v in controls.items():
            if k not in ("delta_e", "delta_a", "delta_r"):
                raise KeyError(f"unknown control '{k}' (expected delta_e, delta_a or delta_r)")
            lines.append(f"{k}_rad = {_toml_number(v)}")
    lines += [
        "[run]",
        f"duration_s = {_toml_number(duration_s)}",
        f"dt_s = {_toml_number(dt_s)}",
        'integrator = "rk4"',
        f"output_interval_s = {_toml_number(output_interval_s)}",
    ]
    return simulate(f"<simulate_aircraft {aircraft}>", text="\n".join(lines) + "\n", nesc=nesc)
