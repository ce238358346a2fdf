"""phugoid: flight dynamics of the TU Delft AE3-302 notes, from Rust, with numpy arrays.

The library's aircraft data, eigenmotions (notes ch. 10-11), state-space models (§4-5), time
responses (§10-3, §11-2), the US Standard Atmosphere 1976, air data and attitude conversions.
Every number comes from the Rust crate ``phugoid``; this package converts.

Conventions (those of the library): SI units, angles in rad; eigenvalues λ in 1/s and
non-dimensional (λc = λ c̄/V symmetric, λb = λ b/V asymmetric); state vectors
[û, α, θ, qc̄/V] (symmetric) and [β, φ, pb/2V, rb/2V] (asymmetric); stability axes of the
steady condition, Z down.

Examples
--------
>>> import phugoid
>>> c = phugoid.Aircraft.builtin("citation-500").condition("cruise")
>>> sp = phugoid.modes(c)["short_period"]
>>> round(sp.eigenvalues_nondim[0].real, 7)
-0.0391608
"""

from __future__ import annotations

import json
import math
import os
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union
from typing import Any, Dict, Iterator, List, Mapping, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _phugoid
from ._phugoid import AircraftFileError, Aircraft, Condition, __version__

__all__ = [
    "Aircraft",
    "AircraftFileError",
    "Condition",
    "Mode",
    "MotionModes",
    "Modes",
    "ModesBatch",
    "StateSpace",
    "Response",
    "Atmosphere",
    "AirData",
    "modes",
    "modes_batch",
    "state_space",
    "linearize",
    "Linearization",
    "response",
    "atmosphere",
    "ecef_to_geodetic",
    "geodetic_to_ecef",
    "airdata",
    "euler_to_quaternion",
    "quaternion_to_euler",
    "euler_to_dcm",
    "dcm_to_euler",
    "ModeLevel",
    "HandlingQualities",
    "handling_qualities",
    "steady_turn",
    "steady_sideslip",
    "engine_out",
    "steady_roll",
    "convert",
    "trim",
    "TransferFunction",
    "Bode",
    "RootLocus",
    "transfer_function",
    "bode",
    "root_locus",
    "__version__",
]

# --------------------------------------------------------------------------------------------
# Eigenmotions


def _column(x) -> np.ndarray:
    """`x` as a flat, C-contiguous, aligned float64 array (what the native functions read;
    arrays unpickled by Dask may be unaligned views of a received buffer)."""
    return np.require(np.asarray(x, dtype=np.float64).reshape(-1), np.float64, ["C", "A"])


def _field_column(x) -> np.ndarray:
    """`x` as a flat, aligned float64 array that may be strided: a field of a structured array
    (or any strided view) is read where it lies by the batch, not copied first."""
    return np.require(np.asarray(x, dtype=np.float64).reshape(-1), np.float64, ["A"])


def _complex(values: Sequence[Mapping[str, float]]) -> np.ndarray:
    return np.array([complex(z["re"], z["im"]) for z in values], dtype=np.complex128)


def _fmt(x: Optional[float], digits: int = 4) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    return f"{x:.{digits}g}"


def _fmt_complex(z: complex) -> str:
    if z.imag == 0:
        return f"{z.real:.6g}"
    sign = "+" if z.imag > 0 else "−"
    return f"{z.real:.6g} {sign} {abs(z.imag):.6g}j"


class Mode:
    """One named eigenmotion (notes ch. 10-11) with its eigenvalues and characteristics.

    Attributes
    ----------
    name : str
        ``short_period``, ``phugoid``, ``aperiodic_roll``, ``dutch_roll``, ``spiral``,
        ``lateral_phugoid`` or ``unidentified``.
    motion : str
        ``symmetric`` or ``asymmetric``.
    eigenvalues : numpy.ndarray of complex128, shape (1,) or (2,)
        λ = ξ + jη, 1/s (a conjugate pair with η > 0 first, or one or two real roots).
    eigenvalues_nondim : numpy.ndarray of complex128
        λc = λ c̄/V (symmetric) or λb = λ b/V (asymmetric), non-dimensional.
    period_s, damped_frequency_rad_s, natural_frequency_rad_s, damping_ratio,
    half_amplitude_time_s, doubling_time_s, time_constant_s, cycles_to_half_amplitude,
    logarithmic_decrement : float or None
        P [s], η [rad/s], ω0 [rad/s], ζ [-], T½ [s], T₂ [s], τ [s], C½ [-], δ [-]; None where
        the notes do not define the quantity for this kind of root.
    stable : bool
        All roots have ξ < 0.
    """

    __slots__ = ("_data", "motion")

    def __reduce__(self):
        return (Mode, (self._data, self.motion))

    def __init__(self, data: Dict[str, Any], motion: str) -> None:
        self._data = data
        self.motion = motion

    @property
    def name(self) -> str:
        return self._data["name"]

    @property
    def eigenvalues(self) -> np.ndarray:
        return _complex(self._data["eigenvalues"])

    @property
    def eigenvalues_nondim(self) -> np.ndarray:
        return _complex(self._data["eigenvalues_nondim"])

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self._data["characteristics"][name]
        except KeyError:
            raise AttributeError(f"'Mode' object has no attribute '{name}'") from None

    def to_dict(self) -> Dict[str, Any]:
        """The mode as the library serializes it (complex numbers as ``{"re", "im"}``)."""
        return json.loads(json.dumps(self._data))

    def __repr__(self) -> str:
        lam = ", ".join(_fmt_complex(z) for z in self.eigenvalues)
        return f"Mode({self.name!r}, λ = [{lam}] 1/s)"


_HTML_COLUMNS = [
    ("period_s", "P [s]"),
    ("half_amplitude_time_s", "T½ [s]"),
    ("doubling_time_s", "T₂ [s]"),
    ("damping_ratio", "ζ [-]"),
    ("natural_frequency_rad_s", "ω0 [rad/s]"),
    ("time_constant_s", "τ [s]"),
]


def _modes_table(modes: Sequence[Mode], title: str) -> str:
    head = "".join(f"<th>{h}</th>" for _, h in _HTML_COLUMNS)
    rows = []
    for m in modes:
        lam = "<br>".join(_fmt_complex(z) for z in m.eigenvalues)
        lnd = "<br>".join(_fmt_complex(z) for z in m.eigenvalues_nondim)
        cells = "".join(f"<td>{_fmt(getattr(m, k))}</td>" for k, _ in _HTML_COLUMNS)
        rows.append(
            f"<tr><td>{m.name.replace('_', ' ')}</td><td>{m.motion}</td><td>{lam}</td>"
            f"<td>{lnd}</td>{cells}</tr>"
        )
    return (
        f"<table><caption>{title}</caption><tr><th>mode</th><th>motion</th><th>λ [1/s]</th>"
        f"<th>λc, λb [-]</th>{head}</tr>{''.join(rows)}</table>"
    )


class MotionModes:
    """The eigenmotions of one motion (symmetric or asymmetric) of a condition.

    Attributes
    ----------
    motion : str
        ``symmetric`` or ``asymmetric``.
    time_scale_s : float
        c̄/V or b/V, s: λ [1/s] = λ_nd / time_scale_s.
    eigenvalues, eigenvalues_nondim : numpy.ndarray of complex128, shape (4,)
        All four eigenvalues, 1/s and non-dimensional.
    eigenvectors : numpy.ndarray of complex128, shape (4, 4)
        Column k belongs to eigenvalue k, in the state order of the linear model.
    modes : list of Mode
        The named modes, in the notes' order.
    stability : list of str
        The stability statements (Routh–Hurwitz, the notes' criteria).
    """

    def __init__(self, data: Dict[str, Any]) -> None:
        self._data = data
        m = data["modes"]
        self.motion: str = m["motion"]
        self.time_scale_s: float = m["time_scale_s"]
        self.modes: List[Mode] = [Mode(x, self.motion) for x in m["modes"]]

    @property
    def eigenvalues(self) -> np.ndarray:
        return _complex([e["lambda"] for e in self._data["modes"]["eigenpairs"]])

    @property
    def eigenvalues_nondim(self) -> np.ndarray:
        return _complex([e["lambda_nondim"] for e in self._data["modes"]["eigenpairs"]])

    @property
    def eigenvectors(self) -> np.ndarray:
        return np.array(
            [_complex(e["vector"]) for e in self._data["modes"]["eigenpairs"]]
        ).T.copy()

    @property
    def stability(self) -> List[str]:
        return list(self._data["stability"]["statements"])

    def __getitem__(self, name: str) -> Mode:
        for m in self.modes:
            if m.name == name:
                return m
        raise KeyError(f"no {name!r} mode in the {self.motion} motion")

    def __iter__(self) -> Iterator[Mode]:
        return iter(self.modes)

    def to_dict(self) -> Dict[str, Any]:
        """The motion's analysis as the library serializes it."""
        return json.loads(json.dumps(self._data))

    def _repr_html_(self) -> str:
        return _modes_table(self.modes, f"{self.motion} motion")

    def __repr__(self) -> str:
        return f"MotionModes({self.motion!r}, modes={[m.name for m in self.modes]})"


class Modes:
    """The eigenmotions of both motions of a condition (``phugoid::modes::analyse``).

    Index by mode name (``m["dutch_roll"]``); ``.symmetric`` and ``.asymmetric`` are
    :class:`MotionModes` or None when the condition lacks that motion's derivatives.
    """

    def __init__(self, data: Dict[str, Any], condition: Optional[Condition] = None) -> None:
        self._data = data
        self._condition = condition
        self.condition: str = data["condition"]
        self.symmetric = MotionModes(data["symmetric"]) if data["symmetric"] else None
        self.asymmetric = MotionModes(data["asymmetric"]) if data["asymmetric"] else None
        self.notes: List[str] = list(data["notes"])

    @property
    def modes(self) -> List[Mode]:
        """Every named mode, symmetric first."""
        return [m for mm in (self.symmetric, self.asymmetric) if mm for m in mm.modes]

    def __getitem__(self, name: str) -> Mode:
        for m in self.modes:
            if m.name == name:
                return m
        raise KeyError(f"no {name!r} mode (have: {[m.name for m in self.modes]})")

    def __iter__(self) -> Iterator[Mode]:
        return iter(self.modes)

    def __len__(self) -> int:
        return len(self.modes)

    def to_dict(self) -> Dict[str, Any]:
        """The analysis as the library serializes it (the JSON of ``phugoid::modes::Analysis``)."""
        return json.loads(json.dumps(self._data))

    def _repr_html_(self) -> str:
        return _modes_table(self.modes, f"eigenmotions of '{self.condition}'")

    def _repr_svg_(self) -> Optional[str]:
        """The eigenvalues in the complex plane (λc, λb), as ``phugoid modes --plot``."""
        if self._condition is None:
            return None
        return _phugoid._roots_svg(self._condition)

    def __reduce__(self):
        return (Modes, (self._data, self._condition))

    def __repr__(self) -> str:
        return f"Modes({self.condition!r}, {[m.name for m in self.modes]})"


def modes(condition: Condition) -> Modes:
    """The eigenmotions of both motions of `condition` (notes ch. 10-11).

    Parameters
    ----------
    condition : Condition

    Returns
    -------
    Modes
        Named modes with eigenvalues (1/s and non-dimensional), P, T½/T₂, ζ, ω0, τ, the
        stability statements; ``to_dict()`` gives the library's JSON.

    Raises
    ------
    ValueError
        When the linear model or the eigen-decomposition fails.
    """
    return Modes(json.loads(_phugoid._analyse_json(condition)), condition)


# --------------------------------------------------------------------------------------------
# Flying qualities (MIL-F-8785C)


class ModeLevel:
    """The MIL-F-8785C level of one mode (``phugoid::handling::ModeLevel``).

    Attributes
    ----------
    name : str
        The mode (``short_period``, ``phugoid``, ``aperiodic_roll``, ``dutch_roll``, ``spiral``).
    level : int or str
        1, 2 or 3, or ``"worse than 3"``.
    criteria : list of dict
        Per criterion: ``name``, ``symbol``, ``unit``, ``value``, ``level``, ``boundary`` (the
        limit that decides the level), ``boundary_side``, ``boundary_level``, ``margin``
        (positive on the side that meets the boundary) and ``limits`` (levels 1-3, ``min`` and
        ``max``, None where unlimited).
    statement : str
        The deciding boundary in words, e.g. ``"Dutch roll level 2: ... (level 1 needs ≥ 0.19)"``.
    """

    def __init__(self, data: Mapping[str, Any]) -> None:
        self.name: str = data["mode"]
        self.level: Union[int, str] = data["level"]
        self.criteria: List[Dict[str, Any]] = [dict(c) for c in data["criteria"]]
        self.statement: str = data["statement"]

    def criterion(self, name: str) -> Dict[str, Any]:
        """The criterion called `name` (e.g. ``"dutch_roll_damping"``)."""
        for c in self.criteria:
            if c["name"] == name:
                return c
        raise KeyError(f"no criterion {name!r} (have: {[c['name'] for c in self.criteria]})")

    def __repr__(self) -> str:
        return f"ModeLevel({self.name!r}, level={self.level!r})"


class HandlingQualities(Mapping[str, ModeLevel]):
    """The MIL-F-8785C levels of a condition's modes for one aircraft class and category.

    Index by mode name (``hq["dutch_roll"].level``). ``load_factor_per_alpha_g_per_rad`` is
    n/α = −CZα q̄S/W; ``not_assessed`` lists what could not be assessed, with the reason;
    ``to_dict()`` gives the library's JSON.
    """

    def __init__(self, data: Dict[str, Any]) -> None:
        self._data = data
        self.condition: str = data["condition"]
        self.aircraft_class: str = data["aircraft_class"]
        self.category: str = data["category"]
        self.load_factor_per_alpha_g_per_rad: Optional[float] = data[
            "load_factor_per_alpha_g_per_rad"
        ]
        self._modes = {m["mode"]: ModeLevel(m) for m in data["modes"]}
        self.not_assessed: List[Dict[str, Any]] = list(data["not_assessed"])

    def __getitem__(self, name: str) -> ModeLevel:
        try:
            return self._modes[name]
        except KeyError:
            raise KeyError(f"no assessed mode {name!r} (have: {list(self._modes)})") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._modes)

    def __len__(self) -> int:
        return len(self._modes)

    def to_dict(self) -> Dict[str, Any]:
        """The assessment as the library serializes it."""
        return json.loads(json.dumps(self._data))

    def __reduce__(self):
        return (HandlingQualities, (self._data,))

    def __str__(self) -> str:
        return "\n".join(m.statement for m in self._modes.values())

    def __repr__(self) -> str:
        levels = {k: v.level for k, v in self._modes.items()}
        return (
            f"HandlingQualities({self.condition!r}, class {self.aircraft_class}, "
            f"category {self.category}, {levels})"
        )


def handling_qualities(
    condition: Condition, aircraft_class: str, category: str
) -> HandlingQualities:
    """The MIL-F-8785C flying-qualities levels of `condition`'s modes.

    Criteria: short-period ζsp and CAP = ωn,sp²/(n/α) with n/α = −CZα q̄S/W; phugoid ζp (and T₂
    when divergent); roll time constant τR; Dutch roll ζd, ζd·ωnd, ωnd; spiral T₂ (a convergent
    spiral passes). Boundaries: docs/handling-qualities.md.

    Parameters
    ----------
    condition : Condition
    aircraft_class : str
        ``"I"``, ``"II"`` (land-based, = ``"II-L"``), ``"II-C"``, ``"II-L"``, ``"III"``, ``"IV"``.
    category : str
        Flight-phase category ``"A"``, ``"B"`` or ``"C"``.

    Returns
    -------
    HandlingQualities

    Raises
    ------
    ValueError
        For an unknown class or category, or when the analysis fails.
    """
    return HandlingQualities(
        json.loads(_phugoid._handling_qualities_json(condition, aircraft_class, category))
    )


# --------------------------------------------------------------------------------------------
# Lateral steady flight (notes ch. 9)

_STEADY_DOC = """
    Returns
    -------
    dict
        The library's result, with the keys of ``phugoid steady --json``: ``beta_rad``,
        ``phi_rad``, ``aileron_rad``, ``rudder_rad`` (rad), ``pb_2V``, ``rb_2V``
        (non-dimensional), ``load_factor`` (L/W), ``CL`` (the lift coefficient needed),
        ``turn_rate_rad_s``, ``forces`` (``aileron_N``, ``rudder_N``: ``None`` without hinge
        data), ``external`` (the coefficients of external moments) and ``warnings`` (each
        variable beyond 25°, outside the linear range).

    Raises
    ------
    ValueError
        When the condition has no asymmetric data, a control limit of ``aircraft`` is
        exceeded (the message names the control), or an input is outside its domain.
"""


def steady_turn(
    condition: Condition,
    kind: str,
    *,
    bank_rad: Optional[float] = None,
    turn_rate_rad_s: Optional[float] = None,
    aircraft: Optional[Aircraft] = None,
) -> Dict[str, Any]:
    """A steady horizontal turn (notes §9-3) of `condition`.

    Parameters
    ----------
    condition : Condition
    kind : {"aileron-only", "rudder-only", "coordinated", "flat"}
        δr = 0, δa = 0, β = 0 or φ = 0.
    bank_rad, turn_rate_rad_s : float
        Exactly one: the bank angle φ (rad, right positive) or the rate of turn ψ̇ (rad/s).
    aircraft : Aircraft, optional
        The aircraft whose ``[lateral_controls]`` (limits, hinge data) apply.
    """
    return json.loads(
        _phugoid._steady_turn_json(condition, kind, bank_rad, turn_rate_rad_s, aircraft)
    )


def steady_sideslip(
    condition: Condition,
    *,
    sideslip_rad: Optional[float] = None,
    crosswind_m_s: Optional[float] = None,
    aircraft: Optional[Aircraft] = None,
) -> Dict[str, Any]:
    """A steady straight sideslip (notes §9-4) of `condition`.

    Parameters
    ----------
    condition : Condition
    sideslip_rad, crosswind_m_s : float
        Exactly one: the sideslip angle β (rad, wind from the right positive) or the crosswind
        component W (m/s, from the right positive) of a wing-low approach, β = arcsin(W/V).
    aircraft : Aircraft, optional
        The aircraft whose ``[lateral_controls]`` apply.
    """
    return json.loads(
        _phugoid._steady_sideslip_json(condition, sideslip_rad, crosswind_m_s, aircraft)
    )


def engine_out(
    condition: Condition,
    thrust_n: float,
    arm_m: float,
    *,
    technique: str = "zero-sideslip",
    aircraft: Optional[Aircraft] = None,
) -> Dict[str, Any]:
    """Engine-out straight flight (notes §9-5) of `condition`, with its minimum control speed.

    Parameters
    ----------
    condition : Condition
    thrust_n : float
        The asymmetric thrust T, N (live less dead).
    arm_m : float
        Its lateral arm ye, m, positive right of the plane of symmetry.
    technique : {"zero-sideslip", "wings-level"}
        β = 0 (banked into the live engine) or φ = 0.
    aircraft : Aircraft, optional
        The aircraft whose ``[lateral_controls]`` apply; its rudder limit gives ``vmc_m_s``.

    The result also has ``technique``, ``Cn_T`` (−T ye/(½ρV²Sb)), ``vmc`` (VMC, the control at
    its limit, the state at VMC and the 14 CFR 25.149 checks, or ``None``) and ``vmc_m_s``.
    """
    d = json.loads(_phugoid._engine_out_json(condition, thrust_n, arm_m, technique, aircraft))
    d["vmc_m_s"] = d["vmc"]["vmc_m_s"] if d["vmc"] else None
    return d


def steady_roll(
    condition: Condition,
    aileron_rad: float,
    *,
    model: str = "coupled",
    bank_target_rad: Optional[float] = None,
    aircraft: Optional[Aircraft] = None,
) -> Dict[str, Any]:
    """The steady roll (notes §9-6) of `condition` at the aileron deflection `aileron_rad`.

    Parameters
    ----------
    condition : Condition
    aileron_rad : float
        δa, rad.
    model : {"coupled", "pure"}
        The three equations with δr = 0 (roll–yaw coupling), or −Clδa δa/Clp alone.
    bank_target_rad : float, optional
        The bank angle whose time from wings level is wanted.
    aircraft : Aircraft, optional
        The aircraft whose ``[lateral_controls]`` apply.

    The result also has ``roll``: ``uncoupled_pb_2V``, ``roll_rate_rad_s``,
    ``time_constant_s``, ``bank_target_rad``, ``time_to_bank_s``.
    """
    return json.loads(
        _phugoid._steady_roll_json(condition, aileron_rad, model, bank_target_rad, aircraft)
    )


for _f in (steady_turn, steady_sideslip, engine_out, steady_roll):
    _f.__doc__ += _STEADY_DOC
del _f


# --------------------------------------------------------------------------------------------
# Batches

_BATCH_MODES = ("short_period", "phugoid", "aperiodic_roll", "dutch_roll", "spiral")


class ModesBatch(Mapping[str, np.ndarray]):
    """The modes of many conditions as numpy arrays (one row per condition).

    Keys
    ----
    ``valid`` (bool, n): the condition built and its modes were found; NaN elsewhere.
    ``symmetric_eigenvalues``, ``asymmetric_eigenvalues`` (complex128, (n, 4)): λ, 1/s, in
    the library's order.
    ``<mode>_eigenvalues`` (complex128, (n, 2)) for short_period, phugoid, aperiodic_roll,
    dutch_roll, spiral: λ, 1/s (η > 0 first; the second NaN for a single real root), and
    ``<mode>_period_s``, ``_damping_ratio``, ``_natural_frequency_rad_s``,
    ``_half_amplitude_time_s``, ``_doubling_time_s``, ``_time_constant_s`` (float64, n).

    The arrays but ``valid`` are views of one buffer of the batch (about 530 bytes per row):
    one of them kept alive keeps the whole buffer; ``np.array(b[key])`` copies a column out.
    Once every array of a batch is released, the module keeps its buffer (up to 128 MiB) for
    the next batch to write into.
    """

    def __init__(self, arrays: Dict[str, np.ndarray]) -> None:
        self._arrays = dict(arrays)

    def __getitem__(self, key: str) -> np.ndarray:
        return self._arrays[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._arrays)

    def __len__(self) -> int:
        return len(self._arrays)

    @property
    def size(self) -> int:
        """Number of conditions."""
        return len(self._arrays["valid"])

    def __getattr__(self, name: str) -> np.ndarray:
        try:
            return self.__dict__["_arrays"][name]
        except KeyError:
            raise AttributeError(name) from None

    def __reduce__(self):
        return (ModesBatch, (self._arrays,))

    @staticmethod
    def concatenate(parts: Sequence["ModesBatch"]) -> "ModesBatch":
        """The batches one after the other."""
        keys = list(parts[0].keys())
        return ModesBatch({k: np.concatenate([p[k] for p in parts]) for k in keys})

    def to_pandas(self):
        """A pandas DataFrame, one row per condition; complex columns as they are."""
        import pandas as pd

        cols: Dict[str, np.ndarray] = {}
        for k, v in self._arrays.items():
            if v.ndim == 1:
                cols[k] = v
            else:
                for j in range(v.shape[1]):
                    cols[f"{k}[{j}]"] = v[:, j]
        return pd.DataFrame(cols)

    def __repr__(self) -> str:
        return f"ModesBatch({self.size} conditions, {int(self['valid'].sum())} valid)"


def modes_batch(
    conditions: Union[Sequence[Condition], np.ndarray, Mapping[str, Any]],
    base: Optional[Condition] = None,
) -> ModesBatch:
    """The modes of many conditions on all cores, with the GIL released.

    Parameters
    ----------
    conditions : sequence of Condition, or numpy structured array, or mapping of arrays
        Either the conditions themselves, or the varying fields over `base`: a structured
        array (or a dict of equal-length 1-D arrays) whose field names are TOML keys or
        Condition attribute names (``m`` / ``mass_kg`` [kg], ``V`` / ``airspeed_m_s``
        [m/s], ``rho`` [kg/m³], ``altitude`` [m], ``theta0`` [rad], ``xcg`` [-], ``Cma``,
        ``KY2``, … [-]). Changing V, m, ρ, h or θ0 re-derives μc, μb, CL, CX0, CZ0.
    base : Condition, optional
        The condition the fields vary; required with a structured array or mapping.

    Returns
    -------
    ModesBatch
        Arrays with one row per condition (see :class:`ModesBatch`). A row whose condition
        does not build (e.g. a negative mass) is NaN with ``valid`` False.
    """
    if isinstance(conditions, np.ndarray) and conditions.dtype.names:
        if base is None:
            raise TypeError("modes_batch over a structured array needs base=Condition")
        names = list(conditions.dtype.names)
        cols = [_field_column(conditions[n]) for n in names]
        return ModesBatch(_phugoid._modes_batch_fields(base, names, cols))
    if isinstance(conditions, Mapping):
        if base is None:
            raise TypeError("modes_batch over a mapping of arrays needs base=Condition")
        names = list(conditions.keys())
        cols = [_field_column(conditions[n]) for n in names]
        return ModesBatch(_phugoid._modes_batch_fields(base, names, cols))
    return ModesBatch(_phugoid._modes_batch_conditions(list(conditions)))


# --------------------------------------------------------------------------------------------
# State space


class StateSpace(tuple):
    """``(A, B, C, D)`` of one motion, numpy float64 arrays, so that
    ``control.ss(*phugoid.state_space(c))`` works.

    Attributes
    ----------
    A, B, C, D : numpy.ndarray
        ẋ = A x + B u, y = C x + D u (C = I, D = 0: the outputs are the states); A and B in
        1/s, or per unit of the notes' non-dimensional time when ``nondimensional``.
    states, inputs : list of str
        ASCII keys of the states (``u_hat``, ``alpha``, ``theta``, ``qc_V`` or ``beta``,
        ``phi``, ``pb_2V``, ``rb_2V``) and inputs (``delta_e`` or ``delta_a``, ``delta_r``).
    state_symbols, input_symbols, state_units, input_units : list of str
        The notes' symbols and units (``-`` non-dimensional, ``rad``).
    motion : str
    """

    def __new__(cls, a, b, c, d, states, inputs, motion, nondimensional):
        self = super().__new__(cls, (a, b, c, d))
        self.states = [s[0] for s in states]
        self.state_symbols = [s[1] for s in states]
        self.state_units = [s[2] for s in states]
        self.inputs = [s[0] for s in inputs]
        self.input_symbols = [s[1] for s in inputs]
        self.input_units = [s[2] for s in inputs]
        self.motion = motion
        self.nondimensional = nondimensional
        return self

    @property
    def A(self) -> np.ndarray:
        """State matrix A, 1/s (or non-dimensional)."""
        return self[0]

    @property
    def B(self) -> np.ndarray:
        """Input matrix B, 1/s per rad (or non-dimensional)."""
        return self[1]

    @property
    def C(self) -> np.ndarray:
        """Output matrix C = I."""
        return self[2]

    @property
    def D(self) -> np.ndarray:
        """Feed-through matrix D = 0."""
        return self[3]

    def __reduce__(self):
        return (
            StateSpace,
            (
                self.A,
                self.B,
                self.C,
                self.D,
                list(zip(self.states, self.state_symbols, self.state_units)),
                list(zip(self.inputs, self.input_symbols, self.input_units)),
                self.motion,
                self.nondimensional,
            ),
        )


def state_space(
    condition: Condition, motion: str = "symmetric", nondimensional: bool = False
) -> StateSpace:
    """The linear model of one motion in state-space form (notes eq. 4-46/4-50).

    Parameters
    ----------
    condition : Condition
    motion : {"symmetric", "asymmetric"}
        States [û, α, θ, qc̄/V] with input δe, or [β, φ, pb/2V, rb/2V] with δa, δr.
    nondimensional : bool
        False: time in s (A, B in 1/s). True: the notes' non-dimensional time s = t V/c̄ or
        t V/b.

    Returns
    -------
    StateSpace
        The tuple ``(A, B, C, D)`` (4×4, 4×m, 4×4 identity, 4×m zeros) with the names.
    """
    a, b, c, d, states, inputs = _phugoid._state_space(condition, motion, nondimensional)
    return StateSpace(a, b, c, d, states, inputs, motion, nondimensional)


# --------------------------------------------------------------------------------------------
# Numerical linearization


class Linearization:
    """The numerical linearization of a nonlinear aircraft (notes ch. 4), from
    :func:`linearize`.

    Attributes
    ----------
    A, B, C, D : numpy.ndarray
        ẋ = A x + B u, y = C x + D u in the dimensional body-axis states (``states``: u, v, w
        [m/s], p, q, r [rad/s], phi, theta, psi [rad], h [m]), the controls (``inputs``) and
        the outputs (``outputs``).
    A_error, B_error, C_error, D_error : numpy.ndarray
        The error estimate of each entry (|D(h) − D(2h)|/3 + ε·max|f|/h).
    states, inputs, outputs : list of str
        Keys; ``state_units``, ``input_units``, ``output_units`` and the ``*_symbols`` likewise.
    state_steps, input_steps : list of float
        The step h of each variable, in its unit.
    symmetric, asymmetric : StateSpace
        The notes' forms in seconds ([û, α, θ, qc̄/V] with δe; [β, φ, pb/2V, rb/2V] with δa,
        δr); ``symmetric_nondimensional`` and ``asymmetric_nondimensional`` in c̄/V, b/V.
    coupling_states, coupling_inputs : float
        Norms of the cross blocks over the diagonal ones.
    aircraft : Aircraft
        The extracted stability and control derivatives as an aircraft (``condition`` its one
        condition); ``aircraft_toml`` its file.
    """

    def __init__(self, d):
        for key in ("A", "B", "C", "D", "A_error", "B_error", "C_error", "D_error"):
            setattr(self, key, d[key])
        for what in ("states", "inputs", "outputs"):
            names = d[what]
            singular = what[:-1]
            setattr(self, what, [n[0] for n in names])
            setattr(self, f"{singular}_symbols", [n[1] for n in names])
            setattr(self, f"{singular}_units", [n[2] for n in names])
        self.state_steps = list(d["state_steps"])
        self.input_steps = list(d["input_steps"])
        self.coupling_states = d["coupling_states"]
        self.coupling_inputs = d["coupling_inputs"]
        sym_states = [("u_hat", "û", "-"), ("alpha", "α", "rad"), ("theta", "θ", "rad"), ("qc_V", "qc̄/V", "-")]
        asym_states = [("beta", "β", "rad"), ("phi", "φ", "rad"), ("pb_2V", "pb/2V", "-"), ("rb_2V", "rb/2V", "-")]
        sym_inputs = [("delta_e", "δe", "rad")]
        asym_inputs = [("delta_a", "δa", "rad"), ("delta_r", "δr", "rad")]

        def form(motion, states, inputs, nd):
            suffix = "_nd" if nd else ""
            a, b = d[f"{motion}_A{suffix}"], d[f"{motion}_B{suffix}"]
            c, dd = np.eye(4), np.zeros(b.shape)
            return StateSpace(a, b, c, dd, states, inputs, motion, nd)

        self.symmetric = form("symmetric", sym_states, sym_inputs, False)
        self.symmetric_nondimensional = form("symmetric", sym_states, sym_inputs, True)
        self.asymmetric = form("asymmetric", asym_states, asym_inputs, False)
        self.asymmetric_nondimensional = form("asymmetric", asym_states, asym_inputs, True)
        self.aircraft_toml = d["aircraft_toml"]
        self.aircraft = Aircraft.from_toml(self.aircraft_toml, "phugoid.linearize")
        self.condition = self.aircraft.condition()

    def __repr__(self) -> str:
        return (
            f"Linearization({len(self.states)} states, inputs {self.inputs}, "
            f"outputs {self.outputs})"
        )


def linearize(
    condition: Union[Condition, str],
    outputs: Sequence[str] = ("V", "alpha", "beta", "nz"),
    *,
    airspeed_m_s: Optional[float] = None,
    altitude_m: Optional[float] = None,
    climb_angle_rad: Optional[float] = None,
    turn_rate_rad_s: Optional[float] = None,
    bank_rad: Optional[float] = None,
    pull_up_rad_s: Optional[float] = None,
    sideslip_rad: Optional[float] = None,
    held: Optional[Mapping[str, float]] = None,
) -> Linearization:
    """Linearize the nonlinear 6-DOF equations (flat Earth, still air) numerically (central
    differences with Richardson extrapolation; docs/linearization.md): the derivative build-up
    model of a ``Condition`` about its reference condition, or a built-in nonlinear aircraft
    (``phugoid linearize NAME --airspeed … --altitude …``) about its trim.

    Parameters
    ----------
    condition : Condition or str
        A condition with both symmetric and asymmetric derivatives; or the name of a built-in
        nonlinear aircraft (``"dhc2-beaver"``, ``"citation-500:cruise"``), trimmed first as
        :func:`trim` does with the keyword arguments below (``airspeed_m_s`` and
        ``altitude_m`` required).
    outputs : sequence of str
        The outputs y = C x + D u: ``V`` (m/s), ``alpha``, ``beta`` (rad), ``nx``, ``ny``,
        ``nz`` (load factors).
    airspeed_m_s, altitude_m, climb_angle_rad, turn_rate_rad_s, bank_rad, pull_up_rad_s, sideslip_rad, held
        The flight to trim a named aircraft for, as in :func:`trim` (SI: m/s, m, rad, rad/s).

    Returns
    -------
    Linearization
        A, B, C, D (numpy) with the names, steps and error estimates, the notes' forms and the
        extracted derivatives (``.condition``); for a named aircraft also
        ``operating_point``, the trimmed state and controls (dict, SI keys).

    Raises
    ------
    KeyError
        An unknown aircraft or control.
    ValueError
        No trim found (with the trim's reason), a missing airspeed or height, or trim options
        given with a ``Condition``.

    >>> lin = linearize("dhc2-beaver", airspeed_m_s=35.0, altitude_m=609.6)
    >>> lin.B.shape
    (10, 6)
    """
    flight = {
        "climb_angle_rad": climb_angle_rad,
        "turn_rate_rad_s": turn_rate_rad_s,
        "bank_rad": bank_rad,
        "pull_up_rad_s": pull_up_rad_s,
        "sideslip_rad": sideslip_rad,
    }
    given = [k for k, v in {**flight, "airspeed_m_s": airspeed_m_s, "altitude_m": altitude_m}.items() if v is not None]
    if held:
        given.append("held")
    if not isinstance(condition, str):
        if given:
            raise ValueError(
                f"trim options ({', '.join(given)}) need a built-in nonlinear aircraft by name, "
                "not a Condition (which is linearized at its reference condition)"
            )
        return Linearization(_phugoid._linearize(condition, list(outputs)))
    if airspeed_m_s is None or altitude_m is None:
        raise ValueError(f"linearize('{condition}'): a trim needs airspeed_m_s and altitude_m")
    flight = {k: (None if v is None else float(v)) for k, v in flight.items()}
    pairs = [(str(k), float(v)) for k, v in (held or {}).items()]
    d = _phugoid._linearize_trimmed(
        condition, float(airspeed_m_s), float(altitude_m), flight, pairs, list(outputs)
    )
    lin = Linearization(d)
    lin.operating_point = dict(d["operating_point"])
    return lin


# --------------------------------------------------------------------------------------------
# Responses


class Channel(np.ndarray):
    """One output column: a float64 array with ``.name``, ``.unit``, ``.symbol`` and
    ``.description``."""

    name: str
    unit: str
    symbol: str
    description: str

    def __new__(cls, values, name="", unit="", symbol="", description=""):
        obj = np.asarray(values, dtype=np.float64).view(cls)
        obj.name, obj.unit, obj.symbol, obj.description = name, unit, symbol, description
        return obj

    def __array_finalize__(self, obj):
        for k in ("name", "unit", "symbol", "description"):
            setattr(self, k, getattr(obj, k, ""))


class Response(Mapping[str, np.ndarray]):
    """A time response: one float64 array per output channel, by column name
    (``<quantity>_<unit>``: ``time_s``, ``u_m_s``, ``alpha_rad``, ``theta_rad``, ``q_rad_s``,
    ``gamma_rad``, ``delta_n_g``, ``delta_h_m``, ``delta_e_rad``; ``beta_rad``, ``phi_rad``,
    ``p_rad_s``, ``r_rad_s``, ``psi_rad``, ``track_deviation_m``, ``delta_a_rad``,
    ``delta_r_rad``). Every value is the change from the steady condition.

    Attributes
    ----------
    units : dict of str
        The unit of each channel.
    motions : list of str
        The motions computed (those the inputs excite).
    """

    def __init__(self, native: Any, columns: Optional[list] = None, motions=None) -> None:
        # `native` is the library's response; None for a response unpickled from its columns
        # (then `to_dict` and the figure are not available).
        self._native = native
        self.motions: List[str] = list(native.motions() if native is not None else motions)
        self._channels: Dict[str, Channel] = {
            name: Channel(values, name, unit, symbol, description)
            for name, unit, symbol, description, values in (
                native.columns() if native is not None else columns
            )
        }

    def __reduce__(self):
        columns = [
            (c.name, c.unit, c.symbol, c.description, np.asarray(c)) for c in self._channels.values()
        ]
        return (Response, (None, columns, self.motions))

    def _require_native(self) -> Any:
        if self._native is None:
            raise ValueError("an unpickled Response holds its channels only: compute it again")
        return self._native

    def __getitem__(self, key: str) -> Channel:
        return self._channels[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._channels)

    def __len__(self) -> int:
        return len(self._channels)

    def __getattr__(self, name: str) -> Channel:
        try:
            return self.__dict__["_channels"][name]
        except KeyError:
            raise AttributeError(name) from None

    @property
    def units(self) -> Dict[str, str]:
        return {k: v.unit for k, v in self._channels.items()}

    @property
    def time_s(self) -> Channel:
        """Time t, s, from 0."""
        return self._channels["time_s"]

    def _repr_svg_(self) -> str:
        """The CLI's response figure (``phugoid response --plot``): one panel per channel,
        angles and rates in deg and deg/s; an input that stays zero gets no panel."""
        return self._require_native().svg()

    def to_dict(self) -> Dict[str, Any]:
        """The response as the library serializes it: ``columns`` (name, unit, values),
        ``dt_s``, ``duration_s``, ``motions``, ``samples`` and the ``state_space`` it was
        propagated from (A, B in 1/s per motion)."""
        return json.loads(self._require_native().to_json())

    def to_pandas(self):
        """A pandas DataFrame indexed by ``time_s``; ``df.attrs["units"]`` holds the units."""
        import pandas as pd

        df = pd.DataFrame({k: np.asarray(v) for k, v in self._channels.items() if k != "time_s"})
        df.index = pd.Index(np.asarray(self.time_s), name="time_s")
        df.attrs["units"] = self.units
        return df

    def __repr__(self) -> str:
        n = len(self.time_s)
        return f"Response({self.motions}, {n} samples, channels={list(self._channels)})"


_SURFACES = ("elevator", "aileron", "rudder")
_SYMMETRIC_STATES = ("u", "alpha", "theta", "q")


def _excites_symmetric(spec: str) -> bool:
    parts = spec.split(":")
    if parts[0] == "initial":
        return len(parts) > 1 and parts[1] in _SYMMETRIC_STATES
    return parts[0].startswith("elevator-")


def response(
    condition: Condition,
    input: Union[str, Sequence[str], Mapping[str, Any], None] = None,
    duration: Optional[float] = None,
    dt: float = 0.01,
    interpolation: str = "linear",
) -> Response:
    """The exact (zero-order-hold) time response of the linear models (notes §10-3, §11-2).

    Parameters
    ----------
    condition : Condition
    input : str, list of str, or dict
        Input specs of the CLI (``phugoid response --help``, read by the same parser),
        amplitudes in rad and times in s, or with a unit suffix (``0.3deg``, ``500ms``):
        ``elevator-step:AMP[:START]``, ``<surface>-pulse:AMP:DURATION[:START]``,
        ``-doublet:AMP:HALF_WIDTH[:START]``, ``-impulse:AREA[:TIME]``,
        ``-sine:AMP:FREQ_HZ[:START]``, ``-chirp:AMP:F0_HZ:F1_HZ:SWEEP[:START]``,
        ``initial:<state>:VALUE``; several add up. Or a dict ``{surface: values}`` with one
        deflection [rad] per time sample (t = k dt), or ``{surface: (times_s, values_rad)}``
        interpolated as `interpolation` says; a dict may also hold ``"specs"``, a list of
        spec strings.
    duration : float, optional
        s; 200 when the symmetric motion is excited, else 30 (the CLI's defaults); with
        per-sample arrays, the length of the array.
    dt : float
        Time step, s; the duration must be a whole number of steps.
    interpolation : {"linear", "previous"}
        How (times, values) histories are evaluated between their samples.

    Returns
    -------
    Response
        The channels of each excited motion, as numpy arrays with units.
    """
    specs: List[str] = []
    histories = []
    if isinstance(input, str):
        specs = [input]
    elif isinstance(input, Mapping):
        for key, value in input.items():
            if key == "specs":
                specs.extend([value] if isinstance(value, str) else list(value))
                continue
            if key not in _SURFACES:
                raise ValueError(f"unknown surface {key!r} (expected elevator, aileron or rudder)")
            if isinstance(value, tuple) and len(value) == 2:
                t = _column(value[0])
                v = _column(value[1])
                histories.append((key, t, v, interpolation))
            else:
                v = _column(value)
                t = np.arange(len(v), dtype=np.float64) * dt
                if duration is None:
                    duration = (len(v) - 1) * dt
                # Each sample holds over its step: the array is the per-step input.
                histories.append((key, t, v, "previous"))
    elif input is not None:
        specs = list(input)
    if duration is None:
        symmetric = any(_excites_symmetric(s) for s in specs)
        symmetric = symmetric or any(h[0] == "elevator" for h in histories)
        duration = 200.0 if symmetric else 30.0
    what = ", ".join(specs + [f"{h[0]} input array" for h in histories])
    title = f"{condition.aircraft_name} — {condition.name} — {what}"
    return Response(
        _phugoid._response(condition, specs, histories, float(duration), float(dt), title)
    )


# --------------------------------------------------------------------------------------------
# Atmosphere and air data


class _Fields(Mapping[str, np.ndarray]):
    _doc_fields: Tuple[str, ...] = ()

    def __init__(self, data: Dict[str, np.ndarray], shape: Tuple[int, ...]) -> None:
        self._data = {k: (v.reshape(shape) if shape else float(v[0])) for k, v in data.items()}

    def __getitem__(self, key: str):
        return self._data[key]

    def __iter__(self):
        return iter(self._data)

    def __len__(self) -> int:
        return len(self._data)

    def __getattr__(self, name: str):
        try:
            return self.__dict__["_data"][name]
        except KeyError:
            raise AttributeError(name) from None

    def __repr__(self) -> str:
        return f"{type(self).__name__}({', '.join(self._data)})"


class Atmosphere(_Fields):
    """The US Standard Atmosphere 1976 at some altitudes: arrays of the altitudes' shape
    (floats for a scalar altitude): ``geopotential_altitude_m``, ``temperature_k`` [K],
    ``pressure_pa`` [Pa], ``density_kg_m3`` [kg/m³], ``speed_of_sound_m_s`` [m/s],
    ``dynamic_viscosity_pa_s`` [Pa s], ``kinematic_viscosity_m2_s`` [m²/s]."""


class AirData(_Fields):
    """Air data: ``tas_m_s``, ``eas_m_s``, ``cas_m_s`` [m/s], ``mach`` [-],
    ``dynamic_pressure_pa`` ½ρV² [Pa], ``impact_pressure_pa`` qc [Pa], ``reynolds_per_m``
    [1/m]; arrays of the broadcast shape of the inputs (floats for scalars)."""


def atmosphere(
    altitude_m, temperature_offset_k: float = 0.0, geopotential: bool = False
) -> Atmosphere:
    """The US Standard Atmosphere 1976 at geometric altitudes, element-wise.

    Parameters
    ----------
    altitude_m : float or array_like
        Geometric altitude h, m, 0 to 86,000.
    temperature_offset_k : float
        ΔT added to the standard temperature, K (pressure unchanged: a hot or cold day).
    geopotential : bool
        Read `altitude_m` as geopotential altitude H, m (0 to 84,852), the argument most ISA
        tables are printed against (H = 11,000 m: T = 216.65 K, p = 22,632.1 Pa).

    Returns
    -------
    Atmosphere

    Raises
    ------
    ValueError
        For an altitude outside 0-86 km (the message names the first one).
    """
    h = np.asarray(altitude_m, dtype=np.float64)
    data = _phugoid._atmosphere(
        _column(h), float(temperature_offset_k), bool(geopotential)
    )
    return Atmosphere(data, h.shape)


def ecef_to_geodetic(x_m, y_m, z_m) -> Dict[str, np.ndarray]:
    """Geodetic coordinates on the WGS-84 ellipsoid of Earth-centred, Earth-fixed positions,
    element-wise (arrays broadcast).

    Parameters
    ----------
    x_m, y_m, z_m : float or array_like
        Position in FC (the ECEF frame: origin at the Earth's centre, Z to the north pole, X
        through 0° longitude on the equator), m.

    Returns
    -------
    dict of numpy.ndarray
        ``latitude_rad`` (geodetic λ), ``longitude_rad`` (τ, east positive, -π to π) and
        ``altitude_m`` (height above the ellipsoid), in the broadcast shape.

    Raises
    ------
    ValueError
        For a non-finite coordinate or a position within 1000 m of the Earth's centre.
    """
    x, y, z = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in (x_m, y_m, z_m)))
    data = _phugoid._ecef_to_geodetic(_column(x), _column(y), _column(z))
    return {k: v.reshape(x.shape) for k, v in data.items()}


def geodetic_to_ecef(latitude_rad, longitude_rad, altitude_m) -> Dict[str, np.ndarray]:
    """Earth-centred, Earth-fixed positions of points given on the WGS-84 ellipsoid,
    element-wise (arrays broadcast); the inverse of :func:`ecef_to_geodetic`.

    Parameters
    ----------
    latitude_rad : float or array_like
        Geodetic latitude λ, rad, -π/2 to π/2.
    longitude_rad : float or array_like
        Longitude τ, rad, east positive.
    altitude_m : float or array_like
        Height above the ellipsoid, m.

    Returns
    -------
    dict of numpy.ndarray
        ``x_m``, ``y_m``, ``z_m``: the position in FC, m, in the broadcast shape.

    Raises
    ------
    ValueError
        For a non-finite value or a latitude outside ±π/2.
    """
    lat, lon, h = np.broadcast_arrays(
        *(np.asarray(v, dtype=np.float64) for v in (latitude_rad, longitude_rad, altitude_m))
    )
    data = _phugoid._geodetic_to_ecef(_column(lat), _column(lon), _column(h))
    return {k: v.reshape(lat.shape) for k, v in data.items()}


def airdata(
    altitude_m,
    *,
    tas_m_s=None,
    eas_m_s=None,
    cas_m_s=None,
    mach=None,
    temperature_offset_k: float = 0.0,
) -> AirData:
    """Air data (TAS, EAS, CAS, Mach, ½ρV², qc, Re per m) from one speed, element-wise.

    Parameters
    ----------
    altitude_m : float or array_like
        Geometric altitude, m (US-1976 with `temperature_offset_k`, K).
    tas_m_s, eas_m_s, cas_m_s, mach : float or array_like
        Exactly one: true, equivalent or calibrated airspeed, m/s, or the Mach number.
        Broadcast against `altitude_m`.

    Returns
    -------
    AirData
    """
    given = [(k, v) for k, v in (("tas", tas_m_s), ("eas", eas_m_s), ("cas", cas_m_s), ("mach", mach)) if v is not None]
    if len(given) != 1:
        raise TypeError("give exactly one of tas_m_s, eas_m_s, cas_m_s, mach")
    kind, speed = given[0]
    h, v = np.broadcast_arrays(np.asarray(altitude_m, dtype=np.float64), np.asarray(speed, dtype=np.float64))
    data = _phugoid._airdata(
        _column(h), _column(v), kind, float(temperature_offset_k)
    )
    return AirData(data, h.shape)


# --------------------------------------------------------------------------------------------
# Attitude (T_bO: body axes relative to the vehicle-carried normal earth frame, north-east-down)


def _rows(x, width: int, what: str) -> Tuple[np.ndarray, Tuple[int, ...]]:
    a = np.asarray(x, dtype=np.float64)
    if a.shape[-1:] != (width,):
        raise ValueError(f"{what} must have a last axis of {width}, got shape {a.shape}")
    return _column(a), a.shape[:-1]


def euler_to_quaternion(euler_rad) -> np.ndarray:
    """Quaternions of 3-2-1 Euler angles.

    Parameters
    ----------
    euler_rad : array_like, shape (..., 3)
        (φ, θ, ψ), rad: roll, pitch, yaw of Fb relative to FO; T_bO = T_x(φ) T_y(θ) T_z(ψ).

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        [q0, q1, q2, q3], scalar first, q0 ≥ 0 (notes ch. 2).
    """
    flat, shape = _rows(euler_rad, 3, "euler_rad")
    return _phugoid._euler_to_quaternion(flat).reshape(shape + (4,))


def quaternion_to_euler(quaternion) -> np.ndarray:
    """3-2-1 Euler angles (φ, θ, ψ), rad, shape (..., 3), of quaternions [q0, q1, q2, q3]
    (shape (..., 4), scalar first; normalised first, zero is a ValueError)."""
    flat, shape = _rows(quaternion, 4, "quaternion")
    return _phugoid._quaternion_to_euler(flat).reshape(shape + (3,))


def euler_to_dcm(euler_rad) -> np.ndarray:
    """The transformation matrices T_bO, shape (..., 3, 3), of 3-2-1 Euler angles (φ, θ, ψ),
    rad, shape (..., 3): v_b = T_bO v_O."""
    flat, shape = _rows(euler_rad, 3, "euler_rad")
    return _phugoid._euler_to_dcm(flat).reshape(shape + (3, 3))


def dcm_to_euler(dcm) -> np.ndarray:
    """3-2-1 Euler angles (φ, θ, ψ), rad, shape (..., 3), of transformation matrices T_bO
    (shape (..., 3, 3)), checked to be proper rotations (ValueError otherwise)."""
    a = np.asarray(dcm, dtype=np.float64)
    if a.shape[-2:] != (3, 3):
        raise ValueError(f"dcm must have shape (..., 3, 3), got {a.shape}")
    flat = _column(a)
    return _phugoid._dcm_to_euler(flat).reshape(a.shape[:-2] + (3,))


# --------------------------------------------------------------------------------------------
# Notebook display of conditions (called by Condition._repr_html_)

_CONDITION_ROWS = [
    ("airspeed_m_s", "V", "m/s"),
    ("density_kg_m3", "ρ", "kg/m³"),
    ("altitude_m", "h", "m"),
    ("mass_kg", "m", "kg"),
    ("theta0_rad", "θ0", "rad"),
    ("mu_c", "μc", "-"),
    ("mu_b", "μb", "-"),
    ("lift_coefficient", "CL", "-"),
    ("weight_n", "W", "N"),
    ("dynamic_pressure_pa", "½ρV²", "Pa"),
    ("equivalent_airspeed_m_s", "Ve", "m/s"),
]


def _condition_html(c: Condition) -> str:
    rows = "".join(
        f"<tr><td>{sym}</td><td>{_fmt(getattr(c, attr), 6)}</td><td>{unit}</td><td>{attr}</td></tr>"
        for attr, sym, unit in _CONDITION_ROWS
    )
    derivs = c.values()
    skip = {"V", "rho", "altitude", "m", "theta0", "muc", "mub", "CL"}
    drows = "".join(
        f"<tr><td>{k}</td><td>{_fmt(v, 6)}</td></tr>" for k, v in derivs.items() if k not in skip
    )
    return (
        f"<table><caption>{c.aircraft_name} — {c.name}</caption>"
        f"<tr><th>symbol</th><th>value</th><th>unit</th><th>attribute</th></tr>{rows}</table>"
        f"<table><caption>derivatives and radii of gyration (TOML keys)</caption>"
        f"<tr><th>key</th><th>value</th></tr>{drows}</table>"
    )


def convert(path: Union[str, "os.PathLike[str]"]) -> str:
    """The aircraft file at `path`, in any notation the library reads (the notes', Etkin's
    ``notation = "etkin"``, the dimensional ``notation = "dimensional"`` of NASA CR-2144 and
    Nelson), as the TOML text of an aircraft file in the notes' notation: what
    ``phugoid convert FILE`` writes, without its comment header. The conversion rules are
    docs/conventions.md, "Data from other notations".

    >>> import phugoid, tempfile, os
    >>> etkin = phugoid.Aircraft.builtin("b747-etkin").to_notation("etkin")
    >>> with tempfile.TemporaryDirectory() as d:
    ...     path = os.path.join(d, "747.toml")
    ...     _ = open(path, "w").write(etkin)
    ...     "[condition.symmetric]" in phugoid.convert(path)
    True
    """
    return Aircraft.from_file(path).to_notation("delft")
# --------------------------------------------------------------------------------------------
# Trim of the built-in nonlinear aircraft (notes ch. 4)


def trim(
    aircraft: str,
    airspeed_m_s: float,
    altitude_m: float,
    *,
    climb_angle_rad: Optional[float] = None,
    turn_rate_rad_s: Optional[float] = None,
    bank_rad: Optional[float] = None,
    pull_up_rad_s: Optional[float] = None,
    sideslip_rad: Optional[float] = None,
    held: Optional[Mapping[str, float]] = None,
) -> Dict[str, Any]:
    """The steady flight condition of a built-in nonlinear aircraft (``phugoid trim``).

    Parameters
    ----------
    aircraft : str
        ``"dhc2-beaver"`` (the Delft FDC Beaver) or a built-in condition flown as its
        derivative model (``"citation-500:cruise"``).
    airspeed_m_s, altitude_m : float
        True airspeed V, m/s, and height h, m.
    climb_angle_rad : float, optional
        Flight-path angle γ, rad (default level; free for a vehicle one control short).
    turn_rate_rad_s, bank_rad : float, optional
        A coordinated level turn by its turn rate ψ̇ (rad/s) or bank angle φ (rad), not both.
    pull_up_rad_s : float, optional
        Pitch rate q of a steady pull-up, rad/s.
    sideslip_rad : float, optional
        Sideslip β of a steady straight sideslip, rad (the bank angle is found).
    held : dict, optional
        Controls held at a value, by key, in the unit the key ends in
        (``{"engine_speed_rpm": 2000}``). The Beaver holds its flaps (0) and engine speed
        (1800 rpm) by default.

    Returns
    -------
    dict
        The keys of ``phugoid trim --json``: ``converged``, ``iterations``, ``residual_max``,
        ``state`` (``airspeed_m_s``, ``alpha_rad``, ``beta_rad``, ``theta_rad``, ``phi_rad``,
        ``p_rad_s``, ``q_rad_s``, ``r_rad_s``, ``altitude_m``), ``controls`` (the model's
        control keys), ``residuals`` (per equation) and ``reason`` (None, or why no trim
        was found: then ``converged`` is False and the other values None).

    Raises
    ------
    KeyError
        An unknown aircraft or control.
    ValueError
        A value that is not finite, or both a turn rate and a bank angle.
    """
    flight = {
        "climb_angle_rad": climb_angle_rad,
        "turn_rate_rad_s": turn_rate_rad_s,
        "bank_rad": bank_rad,
        "pull_up_rad_s": pull_up_rad_s,
        "sideslip_rad": sideslip_rad,
    }
    flight = {k: (None if v is None else float(v)) for k, v in flight.items()}
    pairs = [(str(k), float(v)) for k, v in (held or {}).items()]
    return _phugoid._trim(str(aircraft), float(airspeed_m_s), float(altitude_m), flight, pairs)
# --------------------------------------------------------------------------------------------
# Transfer functions, frequency responses, root loci (issue 14)


class TransferFunction(NamedTuple):
    """G(s) = y(s)/δ(s) of one input (rad) to one output (SI), see `transfer_function`."""

    numerator: np.ndarray
    """Coefficients in s, highest power first (output unit per rad)."""
    denominator: np.ndarray
    """det(sI − A), monic, highest power first."""
    poles: np.ndarray
    """Eigenvalues of A, 1/s (complex128)."""
    zeros: np.ndarray
    """Roots of the numerator, 1/s (complex128)."""
    static_gain: Optional[float]
    """G(0) = −C A⁻¹ B + D; None when A is singular."""
    factored_gain: float
    """k of G = k Π(s − z)/Π(s − p)."""
    numerator_nondim: np.ndarray
    """The numerator in λc = λ c̄/V or λb = λ b/V (coefficient of λᵏ times (l/V)^(n−k))."""
    denominator_nondim: np.ndarray
    """The denominator in λc or λb, monic."""
    time_scale_s: float
    """l/V: c̄/V (symmetric) or b/V (asymmetric), s."""


class Bode(NamedTuple):
    """A frequency response, see `bode`."""

    frequencies_rad_s: np.ndarray
    magnitude_db: np.ndarray
    """20 log₁₀|G(jω)|, dB of (output unit per rad)."""
    phase_deg: np.ndarray
    """arg G(jω), deg, unwrapped."""


class RootLocus(NamedTuple):
    """Closed-loop eigenvalues against the gain, see `root_locus`."""

    gains: np.ndarray
    """K, rad per SI unit of y."""
    names: List[str]
    """The branch names (open-loop mode at K = 0, e.g. "dutch_roll"; "washout_r")."""
    eigenvalues: np.ndarray
    """complex128, shape (len(gains), len(names)), 1/s."""
    level_gains: Optional[Dict[str, Dict[int, Optional[float]]]] = None
    """With ``handling``: per mode ("dutch_roll", …) the first gain of ``gains`` (in their order)
    at which it reaches MIL-F-8785C level 1, 2 and 3 (``{1: K, 2: K, 3: K}``, None when never in
    the range), refined by bisection on the locus to ``level_gain_tolerance``."""
    level_gain_tolerance: Optional[float] = None
    """The precision of a refined gain, 1e-6 times the range's width, in the gain's unit."""


def _loops(feedback):
    if feedback is None:
        return []
    if isinstance(feedback, tuple):
        feedback = [feedback]
    return [(str(y), str(d), float(k)) for (y, d, k) in feedback]


def transfer_function(
    condition: Condition,
    input: str,
    output: str,
    feedback=None,
    washout_s: Optional[float] = None,
) -> TransferFunction:
    """The transfer function of one control input to one output (``phugoid transfer-function``).

    Parameters
    ----------
    condition : Condition
    input : {"elevator", "aileron", "rudder"}
        δ, rad.
    output : str
        y in SI: "u" (m/s), "alpha", "theta", "gamma" (rad), "q" (rad/s), "n" (Δn, g);
        "beta", "phi" (rad), "p", "r" (rad/s).
    feedback : (y, δ, K) or list of them, optional
        Close δ = δ_pilot + K·y (K in rad per SI unit of y); a damper has K > 0 with the
        notes' signs.
    washout_s : float, optional
        Feed y back through s/(s + 1/τ), τ in s.
    """
    return TransferFunction(
        *_phugoid._transfer_function(condition, input, output, _loops(feedback), washout_s)
    )


def bode(
    condition: Condition,
    input: str,
    output: str,
    frequencies_rad_s=None,
    feedback=None,
    washout_s: Optional[float] = None,
) -> Bode:
    """The frequency response C (jωI − A)⁻¹ B + D (``phugoid bode``), magnitude in dB and
    unwrapped phase in deg, at ``frequencies_rad_s`` (default 500 log-spaced, 0.01–100 rad/s;
    positive and increasing). ``feedback`` and ``washout_s`` as in `transfer_function`."""
    if frequencies_rad_s is None:
        frequencies_rad_s = np.logspace(-2, 2, 500)
    w = _column(frequencies_rad_s)
    mag, phase = _phugoid._bode(condition, input, output, w, _loops(feedback), washout_s)
    return Bode(w, mag, phase)


def root_locus(
    condition: Condition,
    output: str,
    input: str,
    gains,
    washout_s: Optional[float] = None,
    handling: Optional[str] = None,
) -> RootLocus:
    """The root locus of δ = δ_pilot + K·y over ``gains`` (``phugoid root-locus``), each branch
    named after the open-loop mode it starts from. With ``handling="II:A"`` (CLASS:CATEGORY,
    ``phugoid root-locus --handling``) also ``level_gains``: per mode the first gain at which
    the closed loop reaches each flying-qualities level; an unknown class or category is a
    ValueError."""
    k = _column(gains)
    names, eig, level_json = _phugoid._root_locus(condition, output, input, k, washout_s, handling)
    if level_json is None:
        return RootLocus(k, names, eig)
    doc = json.loads(level_json)
    level_gains = {
        m["mode"]: {int(r["level"]): r["gain"] for r in m["reached"]} for m in doc["modes"]
    }
    return RootLocus(k, names, eig, level_gains, float(doc["tolerance"]))
# --------------------------------------------------------------------------------------------
# The 6-DOF simulator, DAVE-ML models, statics, the flight-test reduction and the twelve Euler
# sequences (each in its own module, re-exported here).

from .simulation import ScenarioFileError, Simulation, simulate, simulate_aircraft  # noqa: E402
from .daveml import CheckShot, DaveMlModel, Variable  # noqa: E402
from .statics import Statics, StaticsValue, statics  # noqa: E402
from .flight_test import FlightTestReduction, reduce_flight_test  # noqa: E402
from .attitude import (  # noqa: E402
    SEQUENCES,
    dcm_to_sequence,
    quaternion_to_sequence,
    sequence_to_dcm,
    sequence_to_quaternion,
)

__all__ += [
    "ScenarioFileError",
    "Simulation",
    "simulate",
    "simulate_aircraft",
    "DaveMlModel",
    "Variable",
    "CheckShot",
    "Statics",
    "StaticsValue",
    "statics",
    "FlightTestReduction",
    "reduce_flight_test",
    "SEQUENCES",
    "sequence_to_dcm",
    "dcm_to_sequence",
    "sequence_to_quaternion",
    "quaternion_to_sequence",
]
