"""Static longitudinal stability and control (notes ch. 5, 8; ``phugoid statics`` and
``phugoid trim-curve``) of an aircraft with a ``[statics]`` section."""

from __future__ import annotations

import html
import json
from typing import Any, Dict, List, NamedTuple, Optional

import numpy as np

from . import _phugoid

__all__ = ["Statics", "StaticsValue", "statics"]


class StaticsValue(NamedTuple):
    """One value of the static-stability report (a row of ``phugoid statics``).

    Attributes
    ----------
    key : str
        The key of ``phugoid statics --json`` (``xn_fix_mac``, ``Cma``, ``dFe_dn_n``, …).
    symbol : str
        The notes' symbol (``xn,fix/c̄``, ``Cmα``, ``dFe/dn``, …).
    quantity : str
        The quantity in words, with its formula.
    value : float or None
        The value in `unit`; None when it needs data the aircraft does not give.
    unit : str
        SI unit of `value`: ``-`` (a ratio, or a position as a fraction of c̄), ``1/rad``,
        ``rad`` or ``N``.
    source : str
        The formula or data it came from (the CLI's ``from`` column).
    note : str or None
        Why the value is absent, when it is.
    """

    key: str
    symbol: str
    quantity: str
    value: Optional[float]
    unit: str
    source: str
    note: Optional[str]


class Statics:
    """The stick-fixed and stick-free models of an aircraft at a condition.

    Positions are fractions of the MAC c̄ aft of its leading edge (``_mac``); angles rad; Ve
    the equivalent airspeed, m/s; Fe the stick force, N, positive push; δe positive trailing
    edge down. The cg defaults to the condition's ``xcg``, the weight to the condition's.
    A value that needs data the aircraft lacks (elevator hinge moments for the stick-free
    values, Cmq for the manoeuvre points) raises ``ValueError`` naming the data.

    :meth:`report` (and :meth:`to_dict`, and the notebook table ``_repr_html_``) gives every
    value of ``phugoid statics`` at once, with symbol and unit, an absent one as None with
    the reason.
    """

    def __init__(self, native) -> None:
        self._n = native

    def report(self) -> List[StaticsValue]:
        """The values ``phugoid statics`` prints, in its order, at the condition and its cg
        (the condition's ``xcg``), computed by the library (``phugoid::statics::report``).

        The rows: xcg/c̄ [-], CN [-], CNα [1/rad], xn,fix/c̄ and xn,free/c̄ [-], the pull-up
        manoeuvre points xm,fix/c̄ and xm,free/c̄ [-], (xm,fix − xn,fix)/c̄ [-], the static and
        manoeuvre margins stick fixed and free [-] (positive stable), Cmα and Cmδ [1/rad],
        dδe/dα [-], dδe/dn [rad per g], dFe/dn [N per g, push positive, no bobweight], the
        elevator deflection of moment equilibrium δe [rad, trailing edge down positive] and
        the tail load Lh [N, up positive].

        Returns
        -------
        list of StaticsValue
            A value that needs data the aircraft lacks has ``value`` None and a ``note``
            naming the data.
        """
        return [StaticsValue(*row) for row in self._n.report_rows()]

    def to_dict(self) -> Dict[str, Any]:
        """The report as ``phugoid statics --json`` writes it: ``aircraft``, ``condition``,
        ``source`` and ``values`` by key, each with ``quantity``, ``symbol``, ``value``
        (SI, None when absent), ``unit``, ``from`` and ``note``; the keys in the order of
        :meth:`report`."""
        return json.loads(self._n.report_json())

    def _repr_html_(self) -> str:
        d = self.to_dict()
        esc = html.escape
        rows = []
        for v in self.report():
            shown = "—" if v.value is None else f"{v.value:.5g}"
            note = "" if v.note is None else esc(v.note)
            rows.append(
                f"<tr><td>{esc(v.symbol)}</td><td>{shown}</td><td>{esc(v.unit)}</td>"
                f"<td>{esc(v.quantity)}</td><td>{esc(v.key)}</td><td>{note}</td></tr>"
            )
        source = f"<br>data: {esc(d['source'])}" if d.get("source") else ""
        return (
            f"<table><caption>{esc(d['aircraft'])} — {esc(d['condition'])} "
            f"(static stability, notes ch. 5 and 8){source}</caption>"
            "<tr><th>symbol</th><th>value</th><th>unit</th><th>quantity</th><th>key</th>"
            f"<th>absent because</th></tr>{''.join(rows)}</table>"
        )

    @property
    def cn_alpha(self) -> float:
        """CNα = CNwα + CNhα (1 − dε/dα)(Vh/V)² Sh/S, 1/rad."""
        return self._n.cn_alpha()

    @property
    def neutral_point_fixed_mac(self) -> float:
        """The stick-fixed neutral point xn,fix/c̄."""
        return self._n.neutral_point_fixed_mac()

    @property
    def neutral_point_free_mac(self) -> float:
        """The stick-free neutral point xn,free/c̄."""
        return self._n.neutral_point_free_mac()

    @property
    def cm_delta(self) -> float:
        """Cmδ at constant CN, 1/rad."""
        return self._n.cm_delta()

    def manoeuvre_point_fixed_mac(self, manoeuvre: str = "pull-up", load_factor: float = float("nan")) -> float:
        """xm,fix/c̄ for a ``"pull-up"`` or a steady ``"turn"`` at `load_factor` n."""
        return self._n.manoeuvre_point_fixed_mac(manoeuvre, load_factor)

    def manoeuvre_point_free_mac(self, manoeuvre: str = "pull-up", load_factor: float = float("nan")) -> float:
        """xm,free/c̄ for a ``"pull-up"`` or a steady ``"turn"`` at `load_factor` n."""
        return self._n.manoeuvre_point_free_mac(manoeuvre, load_factor)

    def static_margin(self, xcg_mac: Optional[float] = None) -> float:
        """(xn,fix − xcg)/c̄, positive stable."""
        return self._n.static_margin(xcg_mac)

    def cm_alpha(self, xcg_mac: Optional[float] = None) -> float:
        """Cmα = CNα (xcg − xn,fix)/c̄, 1/rad."""
        return self._n.cm_alpha(xcg_mac)

    def elevator_per_g(self, xcg_mac: Optional[float] = None, manoeuvre: str = "pull-up",
                       load_factor: float = float("nan")) -> float:
        """dδe/dn, rad per g, stick fixed."""
        return self._n.elevator_per_g(xcg_mac, manoeuvre, load_factor)

    def stick_force_per_g(self, xcg_mac: Optional[float] = None, weight_n: Optional[float] = None,
                          manoeuvre: str = "pull-up", load_factor: float = float("nan")) -> float:
        """dFe/dn, N per g, stick free (no downspring or bobweight)."""
        return self._n.stick_force_per_g(xcg_mac, weight_n, manoeuvre, load_factor)

    def trim_curve(self, eas_m_s, xcg_mac: Optional[float] = None,
                   weight_n: Optional[float] = None) -> np.ndarray:
        """The elevator trim curve δe(Ve), rad, at the equivalent airspeeds `eas_m_s`."""
        v = np.asarray(eas_m_s, dtype=np.float64)
        flat = np.ascontiguousarray(v.reshape(-1))
        return self._n.trim_curve(flat, xcg_mac, weight_n).reshape(v.shape)

    def trim_tab_rad(self, trim_eas_m_s: float, xcg_mac: Optional[float] = None,
                     weight_n: Optional[float] = None) -> float:
        """The tab angle δte, rad, that trims the stick force to zero at Ve,tr."""
        return self._n.trim_tab_rad(float(trim_eas_m_s), xcg_mac, weight_n)

    def stick_force(self, eas_m_s, tab_rad: float, xcg_mac: Optional[float] = None,
                    weight_n: Optional[float] = None) -> np.ndarray:
        """The stick-force curve Fe(Ve), N (positive push), with the tab at `tab_rad`."""
        v = np.asarray(eas_m_s, dtype=np.float64)
        flat = np.ascontiguousarray(v.reshape(-1))
        return self._n.stick_force(flat, float(tab_rad), xcg_mac, weight_n).reshape(v.shape)


def statics(aircraft, condition=None) -> Statics:
    """The static-stability models of `aircraft` (a :class:`phugoid.Aircraft` with a
    ``[statics]`` section: the built-ins ``citation-ii`` and ``illustrative-tailplane``) at
    `condition` (default its first)."""
    if condition is None:
        condition = aircraft.condition()
    return Statics(_phugoid._statics(aircraft, condition))
