"""Statics through Python, checked by the definitions of the points rather than by numbers the
code printed: the trim curve is flat at the stick-fixed neutral point, dδe/dn vanishes at the
manoeuvre point, the trim tab zeroes the stick force at the trim speed, Fe is pure tab term
(∝ Ve²) at the stick-free neutral point; missing data raise."""

import numpy as np
import pytest

import phugoid


@pytest.fixture(scope="module")
def tailplane():
    a = phugoid.Aircraft.builtin("illustrative-tailplane")
    return a, phugoid.statics(a)


def test_trim_curve_is_flat_at_the_neutral_point(tailplane):
    _, s = tailplane
    ve = np.linspace(40.0, 120.0, 9)
    xn = s.neutral_point_fixed_mac
    flat = s.trim_curve(ve, xcg_mac=xn)
    assert np.ptp(flat) < 1e-12 * max(1.0, np.abs(flat).max())
    assert s.static_margin(xn) == pytest.approx(0.0, abs=1e-15)
    assert s.cm_alpha(xn) == pytest.approx(0.0, abs=1e-12)
    # Ahead of it (stable) more trailing-edge-down elevator at higher speed, behind it less.
    fwd, aft = s.trim_curve(ve, xcg_mac=xn - 0.1), s.trim_curve(ve, xcg_mac=xn + 0.1)
    assert np.all(np.diff(fwd) > 0) and np.all(np.diff(aft) < 0)
    assert s.cm_delta < 0


def test_manoeuvre_points(tailplane):
    _, s = tailplane
    xm = s.manoeuvre_point_fixed_mac()
    assert s.elevator_per_g(xcg_mac=xm) == pytest.approx(0.0, abs=1e-12)
    assert xm > s.neutral_point_fixed_mac          # pitch damping moves it aft
    xmf = s.manoeuvre_point_free_mac()
    assert s.stick_force_per_g(xcg_mac=xmf) == pytest.approx(0.0, abs=1e-9)
    # The steady turn's pitch rate factor 1 + 1/n² > 1 moves the point further aft.
    assert s.manoeuvre_point_fixed_mac("turn", 2.0) > xm
    with pytest.raises(ValueError, match="load factor"):
        s.manoeuvre_point_fixed_mac("turn", 0.5)


def test_stick_force_curve(tailplane):
    _, s = tailplane
    xcg = s.neutral_point_free_mac - 0.1
    tab = s.trim_tab_rad(70.0, xcg_mac=xcg)
    assert s.stick_force(np.array([70.0]), tab, xcg_mac=xcg)[0] == pytest.approx(0.0, abs=1e-9)
    ve = np.array([50.0, 70.0, 90.0])
    fe = s.stick_force(ve, tab, xcg_mac=xcg)
    assert fe[0] < 0 < fe[2]                       # stable: push above trim speed
    at_xn = s.stick_force(ve, tab, xcg_mac=s.neutral_point_free_mac)
    assert np.allclose(at_xn / ve**2, at_xn[0] / ve[0] ** 2, rtol=1e-12)


def test_missing_data_raise():
    # The Citation II's [statics] gives the flight-test data only: no wing-fuselage or hinge data.
    s = phugoid.statics(phugoid.Aircraft.builtin("citation-ii"))
    with pytest.raises(ValueError, match="xw"):
        s.neutral_point_fixed_mac
    with pytest.raises(ValueError, match="(?i)hinge"):
        s.neutral_point_free_mac
    with pytest.raises(ValueError, match=r"\[statics\]"):
        phugoid.statics(phugoid.Aircraft.builtin("citation-500"))


# --------------------------------------------------------------------------------------------
# The report of `phugoid statics` (`Statics.report()`, `to_dict()`, `_repr_html_`): the
# library's values, checked against the model's own methods, a hand derivation from the
# aircraft file's numbers and the Citation II course value of Cmq.

import html.parser
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[3]
UNITS = {"-", "1/rad", "rad", "N"}


def _file(name):
    """The numbers of the built-in aircraft file `name` by table (each `[[condition]]` a list
    item), read line by line: the files are `key = number  # comment` lines under table
    headers, and the standard library reads TOML only from Python 3.11 (tomllib) while the
    module supports 3.9."""
    out, table = {}, None
    for line in (ROOT / "aircraft" / f"{name}.toml").read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line.startswith("[["):
            out.setdefault(line.strip("[]"), []).append({})
            table = out[line.strip("[]")][-1]
        elif line.startswith("["):
            table = out.setdefault(line.strip("[]"), {})
        elif "=" in line and table is not None:
            key, value = (x.strip() for x in line.split("=", 1))
            try:
                table[key] = float(value)
            except ValueError:
                pass  # a text value
    return out


def test_report_rows_are_the_cli_values_with_symbol_and_si_unit(tailplane):
    _, s = tailplane
    rows = s.report()
    d = s.to_dict()
    assert [r.key for r in rows] == list(d["values"])
    assert len(rows) == 19 and d["condition"] == "cruise"
    assert d["aircraft"].startswith("Illustrative tailplane")
    for r in rows:
        assert r.symbol and r.quantity and r.source, r.key
        assert r.unit in UNITS, (r.key, r.unit)
        v = d["values"][r.key]
        assert (v["symbol"], v["value"], v["unit"], v["from"]) == (r.symbol, r.value, r.unit, r.source)
    by = {r.key: r for r in rows}
    assert by["xn_fix_mac"].symbol == "xn,fix/c̄" and by["CNa"].unit == "1/rad"
    assert by["tail_load_n"].unit == "N" and by["dde_dn_rad"].unit == "rad"
    # Every value the illustrative aircraft has data for is present.
    assert all(r.value is not None and r.note is None for r in rows)


def test_report_values_equal_the_models_methods_and_a_hand_derivation(tailplane):
    _, s = tailplane
    v = {r.key: r.value for r in s.report()}
    assert v["xn_fix_mac"] == s.neutral_point_fixed_mac
    assert v["xn_free_mac"] == s.neutral_point_free_mac
    assert v["CNa"] == s.cn_alpha and v["Cmde"] == s.cm_delta
    assert v["Cma"] == pytest.approx(s.cm_alpha(), rel=1e-15)
    assert v["static_margin_fix"] == pytest.approx(s.static_margin(), rel=1e-15)
    assert v["xm_fix_mac"] == pytest.approx(s.manoeuvre_point_fixed_mac(), rel=1e-15)
    assert v["xm_free_mac"] == pytest.approx(s.manoeuvre_point_free_mac(), rel=1e-15)
    assert v["dde_dn_rad"] == pytest.approx(s.elevator_per_g(), rel=1e-15)
    assert v["dFe_dn_n"] == pytest.approx(s.stick_force_per_g(), rel=1e-15)
    # xn,fix = xw + (CNhα/CNα)(1 − dε/dα)(Vh/V)² Sh lh/(S c̄), CNα = CNwα + CNhα (1 − dε/dα)(Vh/V)² Sh/S,
    # from the file's numbers (aircraft/illustrative-tailplane.toml).
    f = _file("illustrative-tailplane")
    g, t = f["geometry"], f["statics"]
    tail = (1 - t["deda"]) * t["Vh_V"] ** 2 * t["Sh"]
    cn_alpha = t["CNwa"] + t["CNha"] * tail / g["S"]
    xn = t["xw"] + t["CNha"] / cn_alpha * tail * t["lh"] / (g["S"] * g["c"])
    assert v["CNa"] == pytest.approx(cn_alpha, rel=1e-12)
    assert v["xn_fix_mac"] == pytest.approx(xn, rel=1e-12)
    assert v["xcg_mac"] == f["condition"][0]["xcg"]
    assert v["static_margin_fix"] == pytest.approx(xn - f["condition"][0]["xcg"], rel=1e-12)
    # The stick-free point lies ahead of the fixed one for Chα < 0.
    assert v["xn_free_mac"] < v["xn_fix_mac"]


def test_citation_ii_report_gap_from_the_course_cmq_and_notes_for_the_rest():
    a = phugoid.Aircraft.builtin("citation-ii")
    s = phugoid.statics(a)
    by = {r.key: r for r in s.report()}
    # −Cmq/(2μc) with the course's Cmq (validation/citation-ii/COURSE.md) and μc = m/(ρSc̄).
    course = (ROOT / "validation" / "citation-ii" / "COURSE.md").read_text(encoding="utf-8")
    cm_q = -float(re.search(r"\| Cmq, CZq, CXq \| −([0-9.]+)", course).group(1))
    mu_c = a.condition().mu_c
    assert by["manoeuvre_gap_mac"].value == pytest.approx(-cm_q / (2 * mu_c), rel=1e-12)
    # The stick-fixed values need wing-fuselage data the Citation II file does not give.
    for key in ["xn_fix_mac", "Cma", "Cmde", "tail_load_n"]:
        assert by[key].value is None and "xw" in by[key].note, key
    assert "hinge-moment" in by["xn_free_mac"].note
    assert s.to_dict()["values"]["xn_fix_mac"]["value"] is None


class _Table(html.parser.HTMLParser):
    """The rows of cells of an HTML table."""

    def __init__(self):
        super().__init__()
        self.rows, self.caption, self._cell, self._in_caption = [], "", None, False

    def handle_starttag(self, tag, attrs):
        if tag == "tr":
            self.rows.append([])
        elif tag in ("td", "th"):
            self._cell = ""
        elif tag == "caption":
            self._in_caption = True

    def handle_endtag(self, tag):
        if tag in ("td", "th"):
            self.rows[-1].append(self._cell)
            self._cell = None
        elif tag == "caption":
            self._in_caption = False

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data
        elif self._in_caption:
            self.caption += data


def test_repr_html_is_a_table_of_the_report():
    for name in ["illustrative-tailplane", "citation-ii"]:
        s = phugoid.statics(phugoid.Aircraft.builtin(name))
        p = _Table()
        p.feed(s._repr_html_())
        header, *rows = p.rows
        assert header[:3] == ["symbol", "value", "unit"]
        report = s.report()
        assert len(rows) == len(report)
        for cells, r in zip(rows, report):
            assert cells[0] == r.symbol and cells[2] == r.unit and cells[4] == r.key
            if r.value is None:
                assert cells[1] == "—" and cells[5] == r.note
            else:
                assert float(cells[1]) == pytest.approx(r.value, rel=1e-4)
        assert s.to_dict()["condition"] in p.caption
