"""cards/tn2129.hp67 and ``hp67 tn2129``: the TN 2129 quartic on the emulator.

The card computes the stability quartic A-E and Routh's discriminant R from
table I inputs with 10-digit HP-67 arithmetic; programs 4 and 5 of
TM-78678, loaded afterwards, give the roots and the period and damping.
Expected values come from the float64 numpy implementation (hp67.studies.tn2129)
and from the paper's printed tables (programs/tn2129.toml, misprints
corrected there), never from what the emulator printed.

Tolerances (why, next to each constant):

* COEF_REL = 2e-8 (A-E against numpy). The card's longest chain (C) is about
  25 arithmetic steps; each rounds to 10 significant digits, a relative error
  of at most 5e-10, and the terms of each coefficient hardly cancel for these
  airplanes (sum |terms| / |coefficient| <= 1.09 for A-D; E's two products of
  3-4 digit inputs are exact in 10 digits). 25 x 5e-10 x 1.09 = 1.4e-8 -> 2e-8.
  Observed: <= 4.5e-10.
* ROUTH_REL = 1e-7. R = (BC - AD) D - EB^2 is formed from the rounded A-E
  (2e-8 each) with five more roundings and cancels by sum|terms|/R <= 3.5:
  3.5 x (2e-8 + 5 x 5e-10) = 8e-8 -> 1e-7. Observed: <= 1.6e-9.
* NORM_REL = 5e-8 (B/A..E/A): a quotient of two 2e-8 values plus a rounding.
* ROOT_ABS = 5e-7 (program 4's roots against numpy). Program 4 rounds the
  resolvent root Re(y) to the FIX 7 display (step 088, RND): |dy| <= 5e-8
  plus the 10-digit error of its cube roots. Its factorisation keeps a3, a1
  and a0 exactly (D = sqrt(B^2 - a0), C = (AB - a1/2)/D), so dy lands in a2:
  |da2| ~ 1.6 |dy| ~ 8e-8, and the roots move by |z|^2 |da2| / |p'(z)| <= 2e-7
  for these quartics. Observed: <= 1.8e-7.
* Program 5 uses 0.693 for ln 2 and 0.110 for ln 2 / (2 pi) (TM-78678 eqs.
  21, 23), so its T1/2 and N1/2 are compared with numpy's times those
  constants' ratios, at the root tolerance.
* Paper values: half a unit of the last printed digit plus 1e-6 relative for
  A-E (the paper's ~7-digit relay computer; see docs/tn2129.md), one unit
  for R (printed to 2 digits; 8.758 matches "8.7" only to one unit).
"""

from __future__ import annotations

import json
import math
import sys
from decimal import Decimal

import numpy as np
import pytest

from hp67.cards import card as cardmod
from hp67.cards.paths import cards_dir
from hp67.cards.runner import load_into
from hp67.core.keyboard import Calculator
from hp67.core.state import REG_INDEX
from hp67.interfaces.cli import main
from hp67.studies import tn2129 as tn
from hp67.studies import tn2129_run as run

CARD = cards_dir() / "tn2129.hp67"
DATA = tn.load_data()
CASES = list(DATA["cases"])

COEF_REL = 2e-8
ROUTH_REL = 1e-7
NORM_REL = 5e-8
ROOT_ABS = 5e-7
PAPER_REL = 1e-6

# The storage map as documented (card comments, docs/tn2129.md).
INPUTS = {"Clb": "R1", "Cnb": "R2", "CYb": "R3", "Clp": "R4", "Cnp": "R5", "CYp": "R6",
          "Clr": "R7", "Cnr": "R8", "CYr": "R9",
          "mu_b": "A", "CL": "B", "gamma": "C", "KX2": "D", "KZ2": "E", "KXZ": "I"}
OUTPUTS = {"A": "S3", "B": "S6", "C": "S7", "D": "S8", "E": "S9", "R": "I"}
NORMALISED = {"R0": "B", "R1": "C", "R2": "D", "R3": "E"}


def half_unit(s: str) -> float:
    s = s.strip()
    return 0.5 * 10.0 ** (-(len(s.split(".")[1]) if "." in s else 0))


def paper(case, key):
    return DATA["cases"][case]["paper"][key]


def reg(calc, name) -> float:
    return float(calc.m.regs[REG_INDEX[name]])


def run_card(params):
    """Store the inputs by the documented map, press A; the calculator."""
    calc = Calculator()
    load_into(calc, cardmod.load_program(CARD))
    for name, r in INPUTS.items():
        calc.m.regs[REG_INDEX[r]] = Decimal(repr(float(params[name])))
    calc.keys(["A"])
    assert not calc.m.error and calc.last_stop == "stop"
    return calc


@pytest.fixture(scope="module")
def card_runs():
    return {c: run_card(tn.get_params(c)) for c in CASES}


@pytest.fixture(scope="module")
def reports():
    return {c: run.run_case(c) for c in CASES}


# ---------------------------------------------------------------- the card


def test_card_is_canonical_and_fits():
    text = CARD.read_text(encoding="utf-8")
    c = cardmod.parse(text, str(CARD))
    assert isinstance(c, cardmod.Card)
    assert len(c.steps) <= 224
    assert cardmod.format_card(c) == text                     # stored canonical
    assert cardmod.format_card(cardmod.parse(cardmod.format_card(c))) == text
    assert c.source == "NACA TN 2129 appendix expansions, written for hp67"
    assert c.title and "A" in c.labels
    assert (c.fmt, c.digits, c.angle) == ("FIX", 7, "RAD")
    assert c.steps[0].ins.mnemonic == "LBL A"
    assert sum(1 for s in c.steps if s.comment) >= 15           # every block explained


def test_documented_map_is_the_commands():
    assert run.INPUT_REGISTERS == INPUTS
    assert run.OUTPUT_REGISTERS == OUTPUTS
    assert {v: k[0] for k, v in run.NORMALISED_REGISTERS.items()} == NORMALISED


def _check_numpy(calc, params):
    q = tn.quartic(params)
    exact = dict(zip("ABCDE", map(float, q), strict=True)) | {"R": tn.routh(q)}
    for k, r in OUTPUTS.items():
        rel = ROUTH_REL if k == "R" else COEF_REL
        assert abs(reg(calc, r) - exact[k]) <= rel * abs(exact[k]), (k, reg(calc, r), exact[k])
    for r, k in NORMALISED.items():
        want = exact[k] / exact["A"]
        assert abs(reg(calc, r) - want) <= NORM_REL * abs(want), (r, reg(calc, r), want)


@pytest.mark.parametrize("case", CASES)
def test_card_matches_numpy(card_runs, case):
    _check_numpy(card_runs[case], tn.get_params(case))


@pytest.mark.parametrize("case, gamma", [("140", 0.1), ("200", -0.05)])
def test_card_flight_path_angle(case, gamma):
    """Table I is level flight (tan gamma = 0); the tan gamma terms of D and E."""
    p = tn.get_params(case) | {"gamma": gamma}
    _check_numpy(run_card(p), p)


@pytest.mark.parametrize("case", CASES)
def test_card_matches_paper(card_runs, case):
    calc = card_runs[case]
    for k in "ABCDE":
        s = paper(case, k)          # MISPRINT: E at 140 mph, corrected in the TOML
        assert abs(reg(calc, OUTPUTS[k]) - float(s)) <= half_unit(s) + PAPER_REL * abs(float(s)), (k, s)
    s = paper(case, "R")            # MISPRINT: the two R values are swapped in the print
    assert abs(reg(calc, "I") - float(s)) <= 2 * half_unit(s), s


def test_card_rejects_misprinted_E():
    c = next(c for c in DATA["correction"] if c["where"] == "cases.140.paper.E")
    E = float(run_card(tn.get_params("140")).m.regs[REG_INDEX["S9"]])
    assert abs(E - float(c["ocr"])) > 100 * half_unit(c["ocr"])
    assert abs(E - float(c["value"])) <= half_unit(c["value"])


def test_outputs_survive_program4_not_program5():
    """A-E and R sit where program 4 never writes; program 5's CL REGs clear them."""
    calc = run_card(tn.get_params("140"))
    kept = {r: calc.m.regs[REG_INDEX[r]] for r in OUTPUTS.values()}
    load_into(calc, cardmod.load_program(cards_dir() / "program4.hp67"))
    calc.keys(["A"])
    assert {r: calc.m.regs[REG_INDEX[r]] for r in kept} == kept
    load_into(calc, cardmod.load_program(cards_dir() / "program5.hp67"))
    calc.keys(["A"])
    assert all(calc.m.regs[REG_INDEX[r]] == 0 for r in ("S9", "I"))


def test_card_error_is_one_line():
    p = tn.get_params("140") | {"mu_b": 0.0}       # A = 0: B/A divides by zero
    with pytest.raises(run.ChainError, match=r"^tn2129 card: Error at step \d{3}"):
        run.run_card(p)


# ---------------------------------------------------------------- the chain


@pytest.mark.parametrize("case", CASES)
def test_chain_roots(reports, case):
    rep = reports[case]
    q = tn.quartic(tn.get_params(case))
    exact = tn.roots(q).values
    got = np.array([complex(*r["hp67"]) for r in rep["roots"]])
    assert rep["pattern"] == "two real + complex pair"
    for z, w in zip(got, exact, strict=True):
        assert abs(z - w) <= ROOT_ABS, (z, w)
    # program 4's factorisation keeps a3, a1, a0; the FIX 7 rounding of Re(y) goes to a2
    rebuilt = np.real(np.poly(got))[1:]
    a = q[1:] / q[0]
    assert np.all(np.abs(rebuilt - a)[[0, 2, 3]] <= 1e-9), rebuilt - a
    assert abs(rebuilt[1] - a[1]) <= 2e-7


def _paper_root_tol(case, z):
    """Half unit + the effect of +-1 unit in the paper's A-E (cf. test_tn2129) + program 4."""
    c = np.array([float(paper(case, k)) for k in "ABCDE"])
    du = np.array([2 * half_unit(paper(case, k)) for k in "ABCDE"])
    prop = sum(abs(z ** (4 - i)) * du[i] for i in range(5)) / abs(np.polyval(np.polyder(c), z))
    return float(prop) + ROOT_ABS


@pytest.mark.parametrize("case", CASES)
def test_chain_roots_match_paper(reports, case):
    r = reports[case]["roots"]
    z = [complex(*x["hp67"]) for x in r]
    for value, key, zz in ((z[0].real, "lambda1", z[0]), (z[1].real, "lambda2", z[1]),
                           (z[2].real, "R1", z[2]), (z[2].imag, "I1", z[2])):
        s = paper(case, key)
        assert abs(value - float(s)) <= half_unit(s) + _paper_root_tol(case, zz), (key, value, s)


@pytest.mark.parametrize("case", CASES)
def test_chain_periods_and_damping(reports, case):
    rep = reports[case]
    p = tn.get_params(case)
    lam = tn.roots(tn.quartic(p)).values[2]
    osc = tn.oscillation(lam, p["V_over_b"])
    (o,) = rep["oscillations"]
    rel = ROOT_ABS / abs(lam.real)             # program 4's root error, relative
    assert abs(o["P"]["hp67"] / osc["P"] - 1) <= ROOT_ABS / lam.imag
    assert abs(o["T_half"]["hp67"] / (osc["T_half"] * run.P5_LN2 / math.log(2)) - 1) <= rel
    assert abs(o["N_half"]["hp67"] / (osc["N_half"] * run.P5_N * 2 * math.pi / math.log(2)) - 1) \
        <= rel + ROOT_ABS / lam.imag
    assert abs(o["zeta"]["hp67"] - osc["damping_ratio"]) <= 2 * ROOT_ABS / abs(lam)
    assert abs(o["omega_n"]["hp67"] - abs(lam) * p["V_over_b"]) <= ROOT_ABS * p["V_over_b"]
    for key in ("P", "T_half", "N_half"):     # the paper prints 2 decimals
        s = paper(case, key)
        assert o[key]["paper"] == s
        assert abs(o[key]["hp67"] - float(s)) <= half_unit(s), (key, o[key]["hp67"], s)
    for m, k in zip(rep["real_modes"], (0, 1), strict=True):
        w = tn.roots(tn.quartic(p)).values[k]
        want = tn.time_to_half(w, p["V_over_b"]) * run.P5_LN2 / math.log(2)
        assert m["root"] == f"lambda{k + 1}"
        assert abs(m["T_half"]["hp67"] / want - 1) <= ROOT_ABS / abs(w.real)


# ---------------------------------------------------------------- the command


def test_command_text(capsys):
    assert main(["tn2129"]) == 0
    out = capsys.readouterr().out
    for case in CASES:
        assert f"NACA TN 2129, {case} mph" in out
    for word in ("S3", "Routh", "program 4", "lambda3", "period P, s", "T1/2, s", "N1/2",
                 "0.693", "26.19791", "8.7*"):
        assert word in out, word
    assert "Traceback" not in out


def test_command_json(capsys, card_runs):
    assert main(["tn2129", "--case", "200", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    (rep,) = data["cases"]
    assert rep["case"] == "200" and "plots" not in data
    calc = card_runs["200"]
    for k, r in OUTPUTS.items():
        assert rep["quartic"][k]["hp67"] == reg(calc, r)
        assert rep["quartic"][k]["paper"] == paper("200", k)
    assert rep["quartic"]["R"]["corrected"] is True
    assert rep["quartic"]["A"]["numpy"] == float(tn.quartic(tn.get_params("200"))[0])
    assert len(rep["roots"]) == 4 and len(rep["oscillations"]) == 1


def _hide_matplotlib(monkeypatch):
    for name in list(sys.modules):
        if name == "matplotlib" or name.startswith("matplotlib."):
            monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "matplotlib", None)      # import matplotlib fails


def test_command_plot_without_matplotlib(monkeypatch, capsys, tmp_path):
    _hide_matplotlib(monkeypatch)
    assert main(["tn2129", "--plot", str(tmp_path / "figs")]) == 2
    cap = capsys.readouterr()
    assert cap.err == "hp67: plotting needs matplotlib: pip install 'hp67[plot]'\n"
    assert cap.out == ""
    assert not (tmp_path / "figs").exists() or not any((tmp_path / "figs").iterdir())


def test_command_plot(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    assert main(["tn2129", "--case", "140", "--plot", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    pngs = sorted(tmp_path.glob("*.png"))
    assert len(pngs) == 6 * len(CASES)
    assert all(f.stat().st_size > 0 and f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for f in pngs)
    assert all(str(f) in out for f in pngs)
