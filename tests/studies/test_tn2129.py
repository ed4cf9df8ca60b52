"""NACA TN 2129 (Murray & Grant 1950): hp67.studies.tn2129 against the paper.

Every expected value comes from programs/tn2129.toml, i.e. from the paper's
printed tables (strings with the paper's digits). Tolerances are "one half
unit of the last printed digit" plus a relative term for the accuracy of the
paper's own arithmetic, justified next to each test (evidence in
docs/tn2129.md). Corrected misprints are marked "MISPRINT" in comments.
"""

from __future__ import annotations

import json
import math
import sys

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from hp67.studies import tn2129 as tn

DATA = tn.load_data()
CASES = list(DATA["cases"])
STD = {k: float(v) for k, v in DATA["table2_inputs"].items()}
CORRECTED = {c["where"]: c for c in DATA["correction"]}


def half_unit(s: str) -> float:
    """Half a unit of the last digit printed in s."""
    s = s.strip()
    decimals = len(s.split(".")[1]) if "." in s else 0
    return 0.5 * 10.0 ** (-decimals)


def tol(s: str, rel: float = 0.0) -> float:
    return half_unit(s) + rel * abs(float(s))


def paper(case, key):
    return DATA["cases"][case]["paper"][key]


@pytest.fixture(scope="module", params=CASES)
def case(request):
    return request.param


# ---------------------------------------------------------------- table I


def test_table1_derived_quantities(case):
    """V/b = (mph x 22/15)/b rounds to table I's 6.111 / 8.730; mu_b = m/(rho S b)
    rounds to 13.51 with m = W/g = 270.19 slugs (g = 32.2, not printed; the
    printed m = 270.2 would give 13.5154 -> 13.52)."""
    ap = DATA["cases"][case]["airplane"]
    Vb = tn.get_params(case)["V_over_b"]
    assert abs(Vb - float(paper(case, "V_over_b"))) <= half_unit(paper(case, "V_over_b"))
    m = ap["W"] / ap["g"]
    assert abs(m - ap["m"]) <= 0.05
    mu = tn.mu_from_mass(m, ap["rho"], ap["S"], ap["b"])
    assert abs(mu - float(paper(case, "mu_b"))) <= half_unit(paper(case, "mu_b"))
    assert abs(tn.mu_from_mass(ap["m"], ap["rho"], ap["S"], ap["b"]) - 13.52) < 0.005


def test_paper_used_rounded_mu(case):
    """The paper computed with the printed mu_b = 13.51 exactly, not with
    m/(rho S b) (13.5147 or 13.5154): with those, A is >= 1e-3 off its 7 digits."""
    ap = DATA["cases"][case]["airplane"]
    p = tn.get_params(case)
    p_mass = dict(p, mu_b=tn.mu_from_mass(ap["W"] / ap["g"], ap["rho"], ap["S"], ap["b"]))
    A = float(paper(case, "A"))
    assert abs(tn.quartic(p)[0] / A - 1) < 1e-6
    assert abs(tn.quartic(p_mass)[0] / A - 1) > 1e-4


# ---------------------------------------------------------------- quartic


# Printed to 7 significant digits. The paper's relay computer carried about 7
# significant digits, so the last printed digit can be off by a unit or two:
# tolerance = half a unit of the last printed digit + 1e-6 relative (observed
# worst: A at 140 mph, 4.6e-7 relative).
QUARTIC_REL = 1e-6


@pytest.mark.parametrize("name", list("ABCDE"))
def test_quartic_coefficients(case, name):
    # MISPRINT: E at 140 mph is printed (OCR) "0.00235618"; the TOML holds the
    # corrected 0.002235618 (digit "2" dropped); test_misprint_E_140 shows why.
    q = dict(zip("ABCDE", tn.quartic(tn.get_params(case)), strict=True))
    s = paper(case, name)
    assert abs(q[name] - float(s)) <= tol(s, QUARTIC_REL), (name, q[name], s)


def test_misprint_E_140():
    """MISPRINT: E(140 mph). Table I gives E = 0.002235618 exactly; so do the
    paper's own roots (E = A l1 l2 |l3|^2) and its table II C5 = c4/E."""
    c = CORRECTED["cases.140.paper.E"]
    E = tn.quartic(tn.get_params("140"))[4]
    assert abs(E - float(c["value"])) <= tol(c["value"], QUARTIC_REL)
    assert abs(E / float(c["ocr"]) - 1) > 0.05           # the OCR value is 5 % off
    l1, l2 = float(paper("140", "lambda1")), float(paper("140", "lambda2"))
    l3 = complex(float(paper("140", "R1")), float(paper("140", "I1")))
    E_roots = float(paper("140", "A")) * l1 * l2 * abs(l3) ** 2
    assert abs(E_roots - float(c["value"])) < 1e-9
    C5 = float(DATA["cases"]["140"]["table2"]["Clc"]["beta"]["const"])
    c4 = tn.numerators(tn.get_params("140"), Clc=STD["Clc"])["c"][4]
    assert abs(c4 / float(c["value"]) - C5) < 1e-6
    assert abs(c4 / float(c["ocr"]) - C5) > 1e-2


def test_quartic_explicit_equals_determinant(case):
    p = tn.get_params(case)
    np.testing.assert_allclose(tn.quartic(p), tn.quartic_det(p), rtol=1e-13)


# ---------------------------------------------------------------- Routh


def test_routh_discriminant(case):
    # MISPRINT: the two printed R values are swapped between the rows
    # (OCR: 5.8 at 140 mph, 8.7 at 200 mph); the TOML holds them swapped back.
    # R is printed to two digits; R(140) = 8.758 matches "8.7" only to one unit
    # of the last digit (not half a unit), so the tolerance is one unit.
    q = tn.quartic(tn.get_params(case))
    s = paper(case, "R")
    assert abs(tn.routh(q) - float(s)) <= 2 * half_unit(s)
    assert tn.is_stable(q)


def test_misprint_routh_rows_swapped():
    """MISPRINT: R from the paper's own printed A-E (eq. 16) puts 8.7 at 140 mph
    and 5.8 at 200 mph, the reverse of the OCR'd table."""
    for case in CASES:
        printed = [float(paper(case, k)) for k in "ABCDE"]
        R = tn.routh(printed)
        c = CORRECTED[f"cases.{case}.paper.R"]
        assert abs(R - float(c["value"])) <= 0.1
        assert abs(R - float(c["ocr"])) > 2.5


def test_routh_formula():
    A, B, C, D, E = 2.0, 3.0, 5.0, 7.0, 11.0
    assert tn.routh([A, B, C, D, E]) == B * C * D - A * D * D - E * B * B


# ---------------------------------------------------------------- roots


def root_tolerance(case, z):
    """Uncertainty of a root given A-E to +-1 unit of their last printed digit
    (first-order propagation |dz| = sum |z^(4-i)| du_i / |Delta'(z)|)."""
    names = "ABCDE"
    c = np.array([float(paper(case, k)) for k in names])
    du = np.array([2 * half_unit(paper(case, k)) for k in names])
    return float(sum(abs(z ** (4 - i)) * du[i] for i in range(5)) / abs(np.polyval(np.polyder(c), z)))


def test_roots(case):
    q = tn.quartic(tn.get_params(case))
    r = tn.roots(q)
    assert r.pattern == "two real + complex pair"
    lam = r.values
    checks = [("lambda1", lam[0].real, lam[0]), ("lambda2", lam[1].real, lam[1]),
              ("R1", lam[2].real, lam[2]), ("I1", lam[2].imag, lam[2])]
    for key, value, z in checks:
        s = paper(case, key)
        assert abs(value - float(s)) <= half_unit(s) + root_tolerance(case, z), (key, value, s)
    assert lam[3] == np.conj(lam[2])


def test_periods_and_damping(case):
    """P, T1/2, N1/2 (eqs 17-19) at half a unit of the printed 2nd decimal."""
    p = tn.get_params(case)
    lam = tn.roots(tn.quartic(p)).values[2]
    osc = tn.oscillation(lam, p["V_over_b"])
    for key in ("P", "T_half", "N_half"):
        s = paper(case, key)
        assert abs(osc[key] - float(s)) <= half_unit(s), (key, osc[key], s)
    # the same from the paper's printed roots
    lam_p = complex(float(paper(case, "R1")), float(paper(case, "I1")))
    osc_p = tn.oscillation(lam_p, p["V_over_b"])
    for key in ("P", "T_half", "N_half"):
        assert abs(osc_p[key] - float(paper(case, key))) <= half_unit(paper(case, key))


# ---------------------------------------------------------------- table II

# Tolerances (evidence in docs/tn2129.md, "Table II accuracy"):
# * BASE_REL = 1e-4 plus half a unit of the last printed digit. Table II is
#   printed to 7-8 digits but the paper's arithmetic is not that good: its
#   own spiral mode shape B2/A2 at 200 mph, which must be the same in all
#   seven rows, is -37.8976 in four rows and -37.8942 in three (9e-5).
#   Observed: median 1.8e-6, worst 7.7e-5 (small roll-mode psi/beta parts).
# * SPIRAL_200_REL = 3.5e-4 for the spiral (lambda2) entries at 200 mph in
#   the rows phi0, beta0, p0, r0, C_Yc: the paper's values are up to 2.7e-4
#   low there (phi, psi 1.7-2.7e-4), while its C_lc / C_nc spiral entries
#   agree to 1e-6.
# * Rows p0 and r0 equal our values times one common factor c per row,
#   1 - 2.3e-4 < c < 1 - 1.9e-4 (the paper converted p0, r0 to (D_b phi)_0 =
#   p0 b/V with an effective V/b of 6.1124 and 8.7321 instead of 6.1111 and
#   8.7302); entries are compared after that factor, with the tolerances above.
#   Observed: c = 0.999793-0.999796 (140 mph), 0.999776-0.999777 (200 mph).
BASE_REL = 1e-4
SPIRAL_200_REL = 3.5e-4
ROW_SCALE = {"p0", "r0"}
ROW_SCALE_RANGE = (1 - 2.5e-4, 1 - 1.8e-4)

TABLE2 = [(case, inp, var, term, s)
          for case in CASES
          for inp, rows in DATA["cases"][case]["table2"].items()
          for var, row in rows.items()
          for term, s in row.items()]


_computed_cache: dict = {}


def computed_table(case, inp):
    key = (case, inp)
    if key not in _computed_cache:
        r = tn.response(tn.get_params(case), **{inp: STD[inp]})
        _computed_cache[key] = r.table()
    return _computed_cache[key]


def row_scale(case, inp):
    """Median of paper/computed over the row's roll and oscillatory entries."""
    ours = computed_table(case, inp)
    ratios = [float(s) / ours[var][term]
              for var, row in DATA["cases"][case]["table2"][inp].items()
              for term, s in row.items() if term in ("roll", "osc") and float(s) != 0]
    return float(np.median(ratios))


def entry_rel(case, inp, term):
    if case == "200" and term == "spiral" and inp in ("phi0", "beta0", "p0", "r0", "CYc"):
        return SPIRAL_200_REL
    return BASE_REL


@pytest.mark.parametrize("case,inp,var,term,s", TABLE2,
                         ids=[f"{c}-{i}-{v}-{t}" for c, i, v, t, _ in TABLE2])
def test_table2_entry(case, inp, var, term, s):
    # MISPRINTS corrected in the TOML (each listed in its [[correction]] with
    # the OCR text and evidence, and re-checked in test_table2_corrections):
    # 140 beta0 phi roll, 140 beta0 beta spiral, 140 Clc phi roll,
    # 140 Cnc beta const, 200 phi0 phi osc, 200 phi0 psi roll.
    ours = computed_table(case, inp)[var][term]
    if inp in ROW_SCALE:
        ours *= row_scale(case, inp)
    if float(s) == 0.0:
        assert abs(ours) < 1e-12, (ours, s)
        return
    assert abs(ours - float(s)) <= tol(s, entry_rel(case, inp, term)), (ours, s)


@pytest.mark.parametrize("inp", sorted(ROW_SCALE))
def test_table2_p0_r0_row_scale(case, inp):
    """The p0 / r0 rows differ from b/V-converted values by one uniform factor."""
    lo, hi = ROW_SCALE_RANGE
    assert lo < row_scale(case, inp) < hi


@pytest.mark.parametrize("where", sorted(k for k in CORRECTED if ".table2." in k))
def test_table2_corrections(where):
    """MISPRINT / OCR errors of table II: the corrected value matches the
    computation, the OCR reading does not."""
    c = CORRECTED[where]
    _, case, _, inp, var, term = where.split(".")
    ours = computed_table(case, inp)[var][term]
    assert abs(ours - float(c["value"])) <= tol(c["value"], BASE_REL)
    # the OCR reading, taken literally (a missing point means a leading ".";
    # with neither sign nor point the sign is unknown: both must fail)
    ocr = c["ocr"]
    body = ocr.lstrip("-")
    if "." not in body:
        body = "." + body
    if "." in ocr:
        readings = [float(ocr)]
    elif ocr.startswith("-"):
        readings = [-float(body)]
    else:
        readings = [float(body), -float(body)]
    for v in readings:
        assert abs(ours - v) > half_unit(body) + BASE_REL * abs(v), v


def test_table2_rate_rows_are_rad_per_s():
    """Scaling convention, from the paper's own numbers only: table II's p and r
    rows are (V/b) x lambda x (phi, psi rows), i.e. rad/s, and B5' = (V/b) B5."""
    for case in CASES:
        Vb = tn.get_params(case)["V_over_b"]
        l1, l2 = float(paper(case, "lambda1")), float(paper(case, "lambda2"))
        for rows in DATA["cases"][case]["table2"].values():
            for x, xp in (("phi", "p"), ("psi", "r")):
                for term, lam in (("roll", l1), ("spiral", l2)):
                    X, Xp = float(rows[x][term]), float(rows[xp][term])
                    allowed = tol(rows[xp][term], 2e-4) + abs(lam * Vb) * half_unit(rows[x][term])
                    assert abs(Xp - lam * Vb * X) <= allowed, (case, x, term)
            B5, B5p = float(rows["psi"]["ramp"]), float(rows["r"]["const"])
            assert abs(B5p - Vb * B5) <= tol(rows["r"]["const"], 1e-5)


def test_table2_conventions_initial_values():
    """Table II rows are for phi0 = 0.5 rad, beta0 = 0.2 rad, p0 = r0 = 0.5 rad/s
    and C_lc = C_nc = C_Yc = 0.02 (figures 3-8): zero-root terms, which
    are exact rational expressions of table I, fix the magnitudes."""
    p = tn.get_params("200")
    E = tn.quartic(p)[4]
    rows = DATA["cases"]["200"]["table2"]
    # C5 = c4/E = (1/2) C_L (C_lr C_nc - C_lc C_nr) / E  (appendix, gamma = 0)
    c4 = 0.5 * p["CL"] * (-STD["Clc"] * p["Cnr"])
    assert abs(c4 / E - float(rows["Clc"]["beta"]["const"])) < half_unit(rows["Clc"]["beta"]["const"])
    # B6 = b4/E, b4 = phi0 (1/2) C_L (C_lb C_np - C_lp C_nb)
    b4 = STD["phi0"] * 0.5 * p["CL"] * (p["Clb"] * p["Cnp"] - p["Clp"] * p["Cnb"])
    assert abs(b4 / E - float(rows["phi0"]["psi"]["const"])) < half_unit(rows["phi0"]["psi"]["const"])


# ---------------------------------------------------------------- closed form


def _ode_residual(p, resp, s):
    """Residuals of equations (1) for the closed form at nondimensional times s."""
    lam = resp.roots.values
    Vb = p["V_over_b"]
    E = np.exp(np.outer(s, lam))

    def val(var, order):
        X = resp.coef[var]
        return (E * X * lam ** order).sum(axis=1).real

    phi = val("phi", 0) + resp.ramp["phi"] * s + resp.const["phi"]
    psi = val("psi", 0) + resp.ramp["psi"] * s + resp.const["psi"]
    Dphi, Dpsi = val("phi", 1) + resp.ramp["phi"], val("psi", 1) + resp.ramp["psi"]
    D2phi, D2psi = val("phi", 2), val("psi", 2)
    beta, Dbeta = val("beta", 0) + resp.const["beta"], val("beta", 1)
    mu, CL, t = p["mu_b"], p["CL"], math.tan(p["gamma"])
    i = resp.inputs
    e1 = (2 * mu * p["KX2"] * D2phi - 0.5 * p["Clp"] * Dphi + 2 * mu * p["KXZ"] * D2psi
          - 0.5 * p["Clr"] * Dpsi - p["Clb"] * beta - i["Clc"])
    e2 = (2 * mu * p["KXZ"] * D2phi - 0.5 * p["Cnp"] * Dphi + 2 * mu * p["KZ2"] * D2psi
          - 0.5 * p["Cnr"] * Dpsi - p["Cnb"] * beta - i["Cnc"])
    e3 = (-0.5 * p["CYp"] * Dphi - CL * phi + 2 * mu * Dpsi - CL * t * psi
          - 0.5 * p["CYr"] * Dpsi - p["CYb"] * beta + 2 * mu * Dbeta - i["CYc"])
    assert np.allclose(resp.evaluate(s / Vb)["p"], Dphi * Vb)
    return np.abs(np.concatenate([e1, e2, e3])).max()


def test_closed_form_satisfies_equations(case):
    p = tn.get_params(case)
    for name, value in STD.items():
        resp = tn.response(p, **{name: value})
        s = np.linspace(0, 60, 31)
        assert _ode_residual(p, resp, s) < 1e-9


def test_initial_values_reproduced(case):
    p = tn.get_params(case)
    for name, value in STD.items():
        resp = tn.response(p, **{name: value})
        y0 = resp.evaluate(np.array([0.0]))
        expect = {v: 0.0 for v in tn.VARIABLES}
        if name in tn.INITIAL:
            expect[name[:-1]] = value
        for v in tn.VARIABLES:
            # terms may cancel (psi for C_lc at 200 mph: B2 = 13855, B6 = -13855)
            size = max(1.0, np.abs(resp.coef[v]).max(), abs(resp.const[v]))
            assert abs(y0[v][0] - expect[v]) < 1e-14 * size, (name, v)


def test_psi0_no_response_level_flight(case):
    """'No airplane response to psi0 occurs when the angle of climb is zero.'"""
    r = tn.response(tn.get_params(case), psi0=0.3)
    t = np.linspace(0, 8, 9)
    y = r.evaluate(t)
    assert np.allclose(y["psi"], 0.3, atol=1e-12)
    for v in ("phi", "beta", "p", "r"):
        assert np.allclose(y[v], 0.0, atol=1e-12)


def test_numerators_zero_root_terms(case):
    """A5 = a5/E, A6 = (a4 - a5 D/E)/E, B5, B6, C5 = c4/E (eqs 7-9)."""
    p = tn.get_params(case)
    A, B, C, D, E = tn.quartic(p)
    r = tn.response(p, Clc=0.02, Cnc=0.01, CYc=0.005, phi0=0.1, beta0=0.05)
    a, b, c = r.numerators["a"], r.numerators["b"], r.numerators["c"]
    assert np.isclose(r.ramp["phi"], a[5] / E) and np.isclose(r.const["phi"], (a[4] - a[5] * D / E) / E)
    assert np.isclose(r.ramp["psi"], b[5] / E) and np.isclose(r.const["psi"], (b[4] - b[5] * D / E) / E)
    assert np.isclose(r.const["beta"], c[4] / E)
    # with gamma = 0, a5 = tan(gamma) C_L (...) vanishes: phi has no ramp
    assert r.ramp["phi"] == 0.0


# ---------------------------------------------------------------- RK4


def _rk4_vs_closed(p, inputs, t_end=8.0, n=81, substeps=8):
    t = np.linspace(0.0, t_end, n)
    closed = tn.response(p, **inputs).evaluate(t)
    num = tn.rk4(p, t, substeps=substeps, **inputs)
    for v in tn.VARIABLES:
        scale = max(1e-12, np.abs(closed[v]).max())
        err = np.abs(num[v] - closed[v]).max() / scale
        assert err < 1e-7, (inputs, v, err)


@pytest.mark.parametrize("fig", [f["number"] for f in DATA["figure"]])
def test_rk4_matches_closed_form_figures(case, fig):
    inputs = next(f["inputs"] for f in DATA["figure"] if f["number"] == fig)
    _rk4_vs_closed(tn.get_params(case), inputs)


FOUR_REAL = dict(Cnb=0.0, Cnr=-1.0, CYb=-3.0, Clp=-1.0)
TWO_PAIRS = dict(Cnb=0.02, Cnr=-1.0)


@pytest.mark.parametrize("mods,pattern", [({}, "two real + complex pair"),
                                          (FOUR_REAL, "four real"),
                                          (TWO_PAIRS, "two complex pairs")])
def test_root_patterns_closed_form(mods, pattern):
    """All three root patterns: pattern detection, RK4 = closed form, modes add up."""
    p = dict(tn.get_params("140"), **mods)
    p["gamma"] = math.radians(3.0)          # also exercise the climb terms
    r = tn.roots(tn.quartic(p))
    assert r.pattern == pattern
    inputs = dict(phi0=0.1, beta0=0.05, p0=0.2, r0=-0.1, psi0=0.02, Clc=0.01, Cnc=-0.005, CYc=0.01)
    _rk4_vs_closed(p, inputs)
    resp = tn.response(p, **inputs)
    t = np.linspace(0, 8, 17)
    total, modes = resp.evaluate(t), resp.modes(t)
    for v in tn.VARIABLES:
        assert np.allclose(sum(m[v] for m in modes.values()), total[v], rtol=1e-12, atol=1e-12)
    # pair terms: K cos form equals the complex exponential form
    s = t * p["V_over_b"]
    for row in resp.terms():
        if row["kind"] == "pair":
            k = row["k"] - 1
            lam = r.values[k]
            for v in ("phi", "psi", "beta"):
                cos_form = row["K"][v] * np.exp(lam.real * s) * np.cos(lam.imag * s + row["omega"][v])
                exp_form = 2 * (resp.coef[v][k] * np.exp(lam * s)).real
                assert np.allclose(cos_form, exp_form, atol=1e-14)


# ---------------------------------------------------------------- Duhamel


@pytest.mark.parametrize("method", ["zoh", "foh"])
def test_duhamel_step_equals_closed_form(case, method):
    p = tn.get_params(case)
    t = np.linspace(0.0, 8.0, 161)
    for name in tn.FORCING:
        closed = tn.response(p, **{name: 0.02}).evaluate(t)
        duh = tn.duhamel(p, t, method=method, **{name: np.full(t.shape, 0.02)})
        for v in tn.VARIABLES:
            scale = max(1e-300, np.abs(closed[v]).max())
            assert np.abs(duh[v] - closed[v]).max() <= 1e-10 * scale, (name, v)


def test_duhamel_arbitrary_input_matches_rk4(case):
    """A trapezoidal aileron + rudder input (piecewise linear, breakpoints on the
    grid): Duhamel (first-order hold, exact for it) against RK4."""
    p = tn.get_params(case)
    t = np.linspace(0.0, 6.0, 121)
    knots_t, knots_f = [0.0, 0.5, 2.0, 2.5, 6.0], [0.0, 0.02, 0.02, 0.0, 0.0]
    fl = np.interp(t, knots_t, knots_f)
    fn = -0.5 * np.interp(t, [0.0, 1.0, 3.0, 6.0], [0.0, 0.01, -0.01, 0.0])
    duh = tn.duhamel(p, t, Clc=fl, Cnc=fn, method="foh", beta0=0.01)
    num = tn.rk4(p, t, beta0=0.01, substeps=20,
                 Clc=lambda x: np.interp(x, knots_t, knots_f),
                 Cnc=lambda x: -0.5 * np.interp(x, [0.0, 1.0, 3.0, 6.0], [0.0, 0.01, -0.01, 0.0]))
    for v in tn.VARIABLES:
        scale = np.abs(num[v]).max()
        assert np.abs(duh[v] - num[v]).max() <= 1e-6 * scale, v


def test_duhamel_zoh_staircase():
    p = tn.get_params("140")
    t = np.linspace(0.0, 4.0, 81)
    f = np.where(t < 1.0, 0.02, 0.0)
    duh = tn.duhamel(p, t, Clc=f, method="zoh")
    # staircase = step at 0 minus step at 1 s
    r = tn.response(p, Clc=0.02)
    a, b = r.evaluate(t), r.evaluate(np.clip(t - 1.0, 0.0, None))
    for v in tn.VARIABLES:
        expect = a[v] - np.where(t >= 1.0, b[v], 0.0)
        assert np.allclose(duh[v], expect, rtol=1e-10, atol=1e-13)


def test_duhamel_rejects_nonuniform_grid():
    with pytest.raises(ValueError):
        tn.duhamel(tn.get_params("140"), np.array([0.0, 0.1, 0.3]), Clc=0.02)


# ---------------------------------------------------------------- hypothesis

BASE = tn.get_params("140")


@st.composite
def airplanes(draw, wide=False):
    f = (lambda lo, hi: draw(st.floats(lo, hi)))
    p = dict(BASE)
    if wide:
        p.update(Clb=f(-0.3, 0.05), Cnb=f(-0.05, 0.25), CYb=f(-3.0, -0.1), Clp=f(-1.0, -0.01),
                 Cnp=f(-0.3, 0.2), CYp=f(-0.5, 0.8), Clr=f(-0.1, 0.4), Cnr=f(-3.0, -0.02),
                 CYr=f(-0.2, 0.8), CL=f(0.05, 1.5), mu_b=f(3.0, 60.0), gamma=f(-0.3, 0.3))
    else:
        for k in tn.DERIVATIVE_KEYS + ("CL",):
            p[k] = BASE[k] * f(0.6, 1.4)
        p["gamma"] = f(-0.2, 0.2)
    kx2, kz2 = f(0.01, 0.08), f(0.03, 0.12)
    p.update(KX2=kx2, KZ2=kz2, KXZ=f(-0.5, 0.5) * math.sqrt(kx2 * kz2))
    return p


@settings(max_examples=60, deadline=None, database=None)
@given(airplanes(wide=True))
def test_property_roots_rebuild_quartic(p):
    """A (s - l1)(s - l2)(s - l3)(s - l4) reproduces [A, B, C, D, E]."""
    q = tn.quartic(p)
    r = tn.roots(q)
    lam = r.values
    # (nearly) multiple roots are ill-conditioned: error ~ sqrt(eps); not the point here
    assume((np.abs(lam[:, None] - lam[None, :]) + np.eye(4)).min() > 1e-4 * max(1.0, np.abs(lam).max()))
    rebuilt = q[0] * np.poly(r.values).real
    assert np.allclose(rebuilt, q, rtol=0, atol=1e-9 * np.abs(q).max())
    assert r.pattern in tn.PATTERNS
    n_pairs = len(r.pairs)
    assert r.pattern == tn.PATTERNS[n_pairs]


@settings(max_examples=60, deadline=None, database=None)
@given(airplanes(wide=True))
def test_property_explicit_quartic_equals_determinant(p):
    q, qd = tn.quartic(p), tn.quartic_det(p)
    assert np.allclose(q, qd, rtol=1e-12, atol=1e-12 * np.abs(q).max())


@settings(max_examples=40, deadline=None, database=None)
@given(airplanes(), st.lists(st.floats(-0.5, 0.5), min_size=8, max_size=8))
def test_property_closed_form_solves_equations(p, v):
    lam = tn.roots(tn.quartic(p)).values
    gaps = np.abs(lam[:, None] - lam[None, :]) + np.eye(4)
    assume(gaps.min() > 1e-3 and abs(tn.quartic(p)[4]) > 1e-6)
    inputs = dict(zip(("phi0", "psi0", "beta0", "p0", "r0"), v[:5], strict=True))
    inputs.update(Clc=0.05 * v[5], Cnc=0.05 * v[6], CYc=0.05 * v[7])
    resp = tn.response(p, **inputs)
    s = np.linspace(0.0, 20.0, 11)
    size = max(1.0, max(abs(np.asarray(resp.coef[x])).max() for x in ("phi", "psi", "beta")),
               abs(resp.const["psi"]), abs(resp.const["phi"]))
    assert _ode_residual(p, resp, s) < 1e-9 * size * p["mu_b"]
    y0 = resp.evaluate(np.array([0.0]))
    for name in ("phi0", "psi0", "beta0", "p0", "r0"):
        assert abs(y0[name[:-1]][0] - inputs[name]) < 1e-9 * size


# ---------------------------------------------------------------- products


def test_figure_data(case):
    figs = tn.figure_data(case)
    assert sorted(figs) == [3, 4, 5, 6, 7, 8]
    f3 = figs[3]
    assert f3["inputs"] == {"phi0": 0.5}
    assert set(f3["modes"]) == {"roll", "spiral", "oscillatory"}
    for fig in figs.values():
        t = fig["t"]
        assert t[0] == 0.0 and t[-1] == 8.0
        for v in tn.VARIABLES:
            assert np.allclose(sum(m[v] for m in fig["modes"].values()), fig["total"][v], atol=1e-12)
        # p = d(phi)/dt and r = d(psi)/dt in rad/s
        for x, rate in (("phi", "p"), ("psi", "r")):
            d = np.gradient(fig["total"][x], t)
            scale = np.abs(fig["total"][rate]).max()
            assert np.abs(d[2:-2] - fig["total"][rate][2:-2]).max() < 2e-3 * scale + 1e-12
    assert abs(f3["total"]["phi"][0] - 0.5) < 1e-12


def test_plot_figures_without_matplotlib(monkeypatch, tmp_path):
    for name in list(sys.modules):
        if name == "matplotlib" or name.startswith("matplotlib."):
            monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "matplotlib", None)      # makes the import fail
    with pytest.raises(ImportError, match=r"install hp67\[plot\]") as exc:
        tn.plot_figures(tmp_path)
    assert isinstance(exc.value, tn.PlotUnavailable)


def test_plot_figures_with_matplotlib(tmp_path):
    pytest.importorskip("matplotlib")
    files = tn.plot_figures(tmp_path)
    assert len(files) == 6 * len(CASES)
    assert all(f.exists() and f.stat().st_size > 0 for f in files)


def test_report(case):
    rep = tn.report(case)
    json.dumps(rep)                                     # plain JSON-able values
    p = tn.get_params(case)
    q = tn.quartic(p)
    assert rep["quartic"] == dict(zip("ABCDE", map(float, q), strict=True))
    assert rep["routh"] == tn.routh(q)
    assert rep["pattern"] == "two real + complex pair"
    assert rep["stable"] is True
    assert len(rep["roots"]) == 4 and len(rep["oscillations"]) == 1
    assert {m["root"] for m in rep["real_modes"]} == {"lambda1", "lambda2"}
    assert set(rep["amplitudes"]) == {"phi0", "beta0", "p0", "r0", "Clc", "Cnc", "CYc"}
    assert rep["amplitudes"]["Clc"]["table"] == tn.response(p, Clc=0.02).table()
    assert len(rep["amplitudes"]["phi0"]["numerators"]["a"]) == 6
    assert len(rep["amplitudes"]["phi0"]["numerators"]["c"]) == 5
    assert tn.report(f"{case}mph")["case"] == case
    with pytest.raises(KeyError):
        tn.report("999")
