"""The float64 reference (hp67.studies.reference) against TM-78678 appendix G.

Every expected value below is copied from the paper (appendix G, with the
November 1978 errata for program 1).  Comparison rule, unless a test says
otherwise: the reference value, rounded half away from zero to the number of
decimals the paper printed, must equal the printed digits.

Why that is the right tolerance: the check-case inputs are exact decimals,
the calculator works to 10 significant digits and rounds once per operation,
so its results differ from the exact ones by about 1e-9 relative; float64 is
closer still.  Both round to the same 7 printed decimals unless the exact
value lies within ~1e-9 relative of a rounding tie, which is not the case
for any value here.  Where the paper's own method puts a bigger error into
the printed digits (program 4 rounds its tests to the display, program 3's
secant stops when the polynomial shows 0 at FIX 7) the test derives the
bound from that method and says so.
"""

from __future__ import annotations

import math
from decimal import ROUND_HALF_UP, Decimal

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from hp67.studies import reference as ref


def printed(value: float, paper: str) -> str:
    """``value`` rounded half away from zero to the decimals of ``paper``."""
    decimals = len(paper.split(".")[1]) if "." in paper else 0
    q = Decimal(1).scaleb(-decimals)
    s = Decimal(repr(float(value))).quantize(q, rounding=ROUND_HALF_UP)
    if s == 0:
        s = abs(s)
    return str(s)


def assert_printed(value: float, paper: str, what: str = "") -> None:
    assert printed(value, paper) == str(Decimal(paper)), f"{what}: {value!r} does not print as {paper}"


def unit(paper: str) -> float:
    return 10.0 ** -len(paper.split(".")[1])


# ---------------------------------------------------------------------------
# Appendix G inputs, as printed (by the paper's symbols)
# ---------------------------------------------------------------------------

PROGRAM1_INPUTS = {
    "k_Y": 10.463784, "m": 90909.1, "rho": 1.2929, "C_T_U": -0.000248411, "C_m_alpha": -1.115,
    "g": 9.80665, "U_ss": 77.12, "gamma_ss": -0.052359878, "sigma_u": 2.0, "sigma_w": 0.0,
    "C_D_alpha": 0.529, "C_L_alpha": 4.87, "C_L_thetadot": 0.283, "C_L_alphadot": 0.0889,
    "C_D_0": 0.038, "C_m_alphadot": -0.241, "C_m_thetadot": -0.707, "C_m_0": 0.0,
    "cbar": 7.0104, "S": 267.1, "A": 7.03, "C_L_0": 0.705,
}

# Output column of the program 1 check case; a3, a2, a1, a0 and a12 are the
# errata values (errata sheet, page 49).
PROGRAM1_OUTPUTS = {
    "a3": "1.3980958", "a2": "1.1093007", "a1": "-0.0098076", "a0": "-0.0211448",
    "a21": "5.9757330", "a23": "55.0128915", "a32": "-73.9231523", "a22": "4.2010871",
    "a12": "0.0373094", "a13": "0.2546699", "a26": "0.8064467", "a25": "0.6856605",
    "a35": "0.5113523", "a14": "0.0007159", "a31": "-9.7126460", "a33": "1.5369077",
    "a4": "78.1242394",
}

# The values the errata replaced (as first printed on page 49).
PROGRAM1_PRE_ERRATA = {"a3": "1.3924836", "a2": "1.1016636", "a1": "-0.0160353",
                       "a0": "-0.0210558", "a12": "0.0316972"}

PROGRAM2_INPUTS = {
    "g": 9.80665, "U_ss": 77.12, "rho": 1.2929, "S": 267.1, "b": 43.4, "k_X": 6.559296,
    "sigma_u": 2.0, "sigma_w": -0.5, "k_XZ": -1.28016, "k_Z": 12.249912,
    "C_n_r": -0.057, "C_n_beta": 0.173, "C_n_p": -0.0182, "C_n_betadot": 0.0,
    "C_l_beta": -0.21, "C_l_p": -0.111, "C_l_r": 0.0614, "C_l_betadot": 0.0,
    "C_Y_beta": -0.866, "C_Y_betadot": 0.0, "m": 90909.1, "C_Y_r": 0.0881,
    "gamma_ss": -0.052359878, "C_Y_p": 0.0539,
}

# Output column of the program 2 check case (R0-R3 partial coefficients; the
# b and C elements by their symbols; "B22" in the paper is b22).
PROGRAM2_OUTPUTS = {
    "R0": "0.0", "R1": "0.6027688", "R2": "0.3089144", "R3": "0.0064130",
    "b15": "-0.1779356", "b17": "0.0473607", "b42": "0.0380903", "b43": "0.0109210",
    "b24": "0.1862234", "b35": "-0.5652042", "b16": "0.0594608", "b34": "0.0",
    "b33": "2.3929305", "b14": "1.2648347", "b23": "-0.6996473", "b32": "0.0",
    "b31": "0.1268488", "C30": "1.0", "b22": "-0.0001293", "C21": "0.9870954",
    "b13": "-0.1278111", "C11": "-0.0078951",
}

# Program 3 label A inputs, as printed: b22, b13, C11 and R0-R3 differ from
# the program 2 outputs (the check cases are independent of one another).
PROGRAM3A_ELEMENTS = {
    "b15": -0.1779356, "b17": 0.0473607, "b42": 0.0380903, "b43": 0.0109210,
    "b24": 0.1862234, "b35": -0.5652042, "b16": 0.0594608, "b34": 0.0,
    "b33": 2.3929305, "b14": 1.2648347, "b23": -0.6996473, "b32": 0.0,
    "b31": 0.1268488, "C30": 1.0, "b22": -0.0110087, "C21": 0.9870954,
    "b13": -0.1273814, "C11": -0.0421244,
}
PROGRAM3A_PARTIAL = {"a4": 0.0, "a3": 0.6854141, "a2": 0.3031611, "a1": 0.0063915}  # R0-R3
PROGRAM3A_OUTPUTS = {"a4": "1.5838890", "a3": "0.9679675", "a2": "1.1621140",
                     "a1": "0.0095553", "a0": "-0.0001405"}

# Program 3 label B: input quintic (a5 = 1), output quartic and stack.
PROGRAM3B_QUINTIC = [1.0, 1.583889, 0.9679675, 1.1621140, 0.0095552, -0.0001405]
PROGRAM3B_QUARTIC = ["1.5915011", "0.9800821", "1.1695744", "0.0184581"]
PROGRAM3B_ROOT = "0.0076121"
PROGRAM3B_TD = "91.0398496"  # displayed as a negative number

# Program 4 check case.
PROGRAM4_QUARTIC = [1.0, 1.4007102, 1.1058038, -0.0158317, -0.0227494]
PROGRAM4_COMPLEX = ("-0.6946683", "0.7924165")
PROGRAM4_REAL = ("-0.1489289", "0.1375553")

# Program 5 check case.
PROGRAM5_COMPLEX_IN = (-0.6946683, 0.7924165)
PROGRAM5_COMPLEX_OUT = {"t": "0.9975984", "Delta": "5.5228662", "N": "0.1254783",
                        "period": "7.9291450", "omega_n": "1.0537969", "zeta": "0.6592051"}
PROGRAM5_REAL_IN = (-0.1489288, 0.1375553)
PROGRAM5_REAL_OUT = ("4.6532303", "-5.0379738")


# ---------------------------------------------------------------------------
# Program 1
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("symbol", list(PROGRAM1_OUTPUTS))
def test_program1_outputs(symbol):
    out = ref.longitudinal(PROGRAM1_INPUTS)["outputs"]
    assert_printed(out[symbol], PROGRAM1_OUTPUTS[symbol], symbol)


def test_program1_normalized_coefficients_are_program1_outputs():
    res = ref.longitudinal(PROGRAM1_INPUTS)
    assert res["normalized"][0] == 1.0
    for value, sym in zip(res["normalized"][1:], ("a3", "a2", "a1", "a0")):
        assert_printed(value, PROGRAM1_OUTPUTS[sym], sym)


def test_program1_output_registers():
    """The same outputs by register, as the appendix A storage map places them."""
    regs = ref.longitudinal(PROGRAM1_INPUTS)["registers"]
    where = {"R0": "a3", "R1": "a2", "R2": "a1", "R3": "a0", "S0": "a21", "S1": "a23",
             "S2": "a32", "S3": "a22", "S4": "a12", "S5": "a13", "S6": "a26", "S7": "a25",
             "S8": "a35", "S9": "a14", "A": "a31", "B": "a33", "C": "a4"}
    assert set(regs) == set(where)
    for reg, sym in where.items():
        assert_printed(regs[reg], PROGRAM1_OUTPUTS[sym], reg)


def test_program1_pre_errata_values_are_the_thrust_sign_error():
    """The first-printed a3..a0, a12 come from +C_Tu k3 in a12 (step 105
    before its errata '- to +'); the errata values from -C_Tu k3."""
    el = ref.longitudinal_elements(PROGRAM1_INPUTS)
    el = dict(el, a12=el["a12"] + 2.0 * PROGRAM1_INPUTS["C_T_U"] * el["k3"])
    c = ref.longitudinal_coefficients(el)
    got = {"a3": c[1] / c[0], "a2": c[2] / c[0], "a1": c[3] / c[0], "a0": c[4] / c[0], "a12": el["a12"]}
    for sym, paper in PROGRAM1_PRE_ERRATA.items():
        assert_printed(got[sym], paper, sym)
    # and the reference itself does not give them
    out = ref.longitudinal(PROGRAM1_INPUTS)["outputs"]
    assert printed(out["a12"], PROGRAM1_PRE_ERRATA["a12"]) != PROGRAM1_PRE_ERRATA["a12"]


def test_equation3_is_the_determinant_of_equation1():
    el = ref.longitudinal_elements(PROGRAM1_INPUTS)
    a = ref.longitudinal_coefficients(el)
    d = ref.longitudinal_determinant(el)
    np.testing.assert_allclose(a, d, rtol=1e-12, atol=1e-12 * max(map(abs, a)))


def test_program1_check_case_modes():
    """Wind shear (sigma_u = 2) splits the phugoid into two real roots, one unstable."""
    res = ref.longitudinal(PROGRAM1_INPUTS)
    names = [m["mode"] for m in res["modes"]]
    assert names == ["short period", "phugoid"]
    sp, ph = res["modes"]
    assert len(sp["roots"]) == 1 and sp["roots"][0].imag > 0 and not sp["unstable"]
    assert len(ph["roots"]) == 2 and all(z.imag == 0 for z in ph["roots"]) and ph["unstable"]


# ---------------------------------------------------------------------------
# Program 2
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("symbol", list(PROGRAM2_OUTPUTS))
def test_program2_outputs(symbol):
    out = ref.lateral(PROGRAM2_INPUTS)["program2"]
    assert_printed(out[symbol], PROGRAM2_OUTPUTS[symbol], symbol)


def test_program2_output_registers():
    """By register, as the appendix B storage map places them (R4 aside, see below)."""
    regs = ref.lateral(PROGRAM2_INPUTS)["program2_registers"]
    where = {"R0": "R0", "R1": "R1", "R2": "R2", "R3": "R3", "R6": "b15", "R7": "b17",
             "R8": "b42", "R9": "b43", "S0": "b24", "S1": "b35", "S2": "b16", "S3": "b34",
             "S4": "b33", "S5": "b14", "S6": "b23", "S7": "b32", "S8": "b31", "S9": "C30",
             "A": "b22", "B": "C21", "C": "b13", "D": "C11"}
    assert set(regs) == set(where) | {"R4"}
    for reg, sym in where.items():
        assert_printed(regs[reg], PROGRAM2_OUTPUTS[sym], reg)


def test_program2_R4_is_printed_with_a_digit_missing():
    """Appendix G prints R4 = -11.394069 (6 decimals, all other outputs have 7).

    Program 2 leaves -k6 = -rho S b U^2 / (2 I_X) in R4 (steps 013-022).  Its
    value printed to 7 decimals is the paper's string with one more digit, a
    '9' after '-11.394': a digit dropped in printing, not a different value.
    """
    paper = "-11.394069"
    r4 = ref.lateral(PROGRAM2_INPUTS)["program2"]["R4"]
    mine = printed(r4, "0.0000000")
    assert mine != paper
    dropped = {mine[:i] + mine[i + 1:] for i in range(len(mine))}
    assert paper in dropped


def test_b13_sign_of_the_sigma_w_term():
    """Eq. (10c) is printed b13 = -g sigma_w / U^2 - (g/U) cos gamma; program 2
    (steps 043-053, comment 'g sigma_w/U_ss^2 - g/U_ss cos gamma') and
    appendix G have +g sigma_w / U^2."""
    f = PROGRAM2_INPUTS
    g, U, sw, gam = f["g"], f["U_ss"], f["sigma_w"], f["gamma_ss"]
    as_printed = -g * sw / U**2 - g / U * math.cos(gam)
    assert printed(as_printed, PROGRAM2_OUTPUTS["b13"]) != PROGRAM2_OUTPUTS["b13"]
    assert_printed(ref.lateral_elements(f)["b13"], PROGRAM2_OUTPUTS["b13"], "b13")


def test_equation9_is_the_determinant_of_equation6():
    el = ref.lateral_elements(PROGRAM2_INPUTS)
    a = ref.lateral_coefficients(el)
    d = ref.lateral_determinant(el)
    np.testing.assert_allclose(a, d, rtol=1e-12, atol=1e-12 * max(map(abs, a)))


def test_program2_flight_is_a_quintic_with_named_modes():
    res = ref.lateral(PROGRAM2_INPUTS)
    assert res["degree"] == 5 and len(res["roots"]) == 5
    assert sorted(m["mode"] for m in res["modes"]) == ["Dutch roll", "heading", "roll subsidence", "spiral"]


# ---------------------------------------------------------------------------
# Program 3
# ---------------------------------------------------------------------------


def test_program3_label_A_quintic():
    c = ref.program3_complete(PROGRAM3A_PARTIAL, PROGRAM3A_ELEMENTS)
    normalized = [x / c[0] for x in c]
    for value, sym in zip(normalized[1:], ("a4", "a3", "a2", "a1", "a0")):
        assert_printed(value, PROGRAM3A_OUTPUTS[sym], sym)


def test_program3_inputs_are_program2_partials_of_their_own_elements():
    """R1-R3 of the program 3 check case are program 2's partial sums of the
    program 3 elements, within what rounding those elements to 7 decimals
    allows (bound: half a unit of 1e-7 times the sum of |d partial / d b|)."""
    el = dict(PROGRAM3A_ELEMENTS)
    part = ref.program2_partial(el)
    h = 1e-6
    for sym in ("a3", "a2", "a1"):
        slope = 0.0
        for k in el:
            up = dict(el)
            up[k] += h
            slope += abs(ref.program2_partial(up)[sym] - part[sym]) / h
        bound = 0.5e-7 * slope + 0.5e-7  # + the rounding of the printed partial itself
        assert abs(part[sym] - PROGRAM3A_PARTIAL[sym]) <= bound, sym


def test_program3_completion_matches_equation9():
    el = ref.lateral_elements(PROGRAM2_INPUTS)
    full = ref.lateral_coefficients(el)
    split = ref.program3_complete(ref.program2_partial(el), el)
    np.testing.assert_allclose(split, full, rtol=1e-12, atol=1e-15)


def _quintic_root_near(paper_root: float) -> float:
    roots = ref.polynomial_roots(PROGRAM3B_QUINTIC)
    real = [z.real for z in roots if z.imag == 0]
    return min(real, key=lambda r: abs(r - paper_root))


def test_program3_label_B_root():
    """The secant stops when the polynomial, rounded to FIX 7, is 0: |P(x)| <
    5e-8, so x is within 5e-8/|P'(r)| of the exact root r."""
    r = _quintic_root_near(float(PROGRAM3B_ROOT))
    slope = abs(np.polyval(np.polyder(PROGRAM3B_QUINTIC), r))
    bound = 5e-8 / slope + 0.5 * unit(PROGRAM3B_ROOT)
    assert abs(r - float(PROGRAM3B_ROOT)) <= bound


def test_program3_label_B_time_to_double():
    """t_D = 0.693 / x for the secant's x.  The root x behind the printed
    t_D passes the program's own stopping test, prints as the printed root,
    and lies within the secant bound of the exact root."""
    x = 0.693 / float(PROGRAM3B_TD)
    assert abs(np.polyval(PROGRAM3B_QUINTIC, x)) < 5e-8
    assert_printed(x, PROGRAM3B_ROOT, "root from t_D")
    r = _quintic_root_near(x)
    slope = abs(np.polyval(np.polyder(PROGRAM3B_QUINTIC), r))
    assert abs(x - r) <= 5e-8 / slope
    p = ref.mode_parameters(complex(r, 0.0))
    assert p["unstable"] and p["t"] < 0  # program 3 shows t_D as a negative number
    assert abs(abs(p["t"]) - float(PROGRAM3B_TD)) <= 0.693 / r**2 * (5e-8 / slope)


def test_program3_label_B_quartic():
    """Synthetic division by the secant's root (taken from the printed t_D)
    gives the printed quartic at its printed digits."""
    x = 0.693 / float(PROGRAM3B_TD)
    q, rem = ref.deflate(PROGRAM3B_QUINTIC, x)
    assert q[0] == 1.0
    for value, paper in zip(q[1:], PROGRAM3B_QUARTIC):
        assert_printed(value, paper)
    assert abs(rem) < 5e-8


def test_program3_label_B_modes():
    roots = ref.polynomial_roots(PROGRAM3B_QUINTIC)
    modes = {m["mode"]: m for m in ref.classify_modes(roots, "lateral")}
    assert set(modes) == {"Dutch roll", "roll subsidence", "spiral", "heading"}
    assert modes["heading"]["unstable"] and not modes["roll subsidence"]["unstable"]
    assert_printed(modes["heading"]["roots"][0].real, "0.00761")


# ---------------------------------------------------------------------------
# Program 4
# ---------------------------------------------------------------------------


def _program4_bound() -> float:
    """Size of the error program 4's display rounding puts into the roots.

    Program 4 rounds (1 + Q^3/R^2) and (1 - a0/B^2) to FIX 7 and goes on with
    the rounded values (section "Program 4"), so f and D^2 carry a relative
    error up to 5e-8 / (the rounded quantity).  Propagate that through the
    two quadratics of eq. (19) and add half a printed unit.
    """
    a3, a2, a1, a0 = PROGRAM4_QUARTIC[1:]
    F = ref.ferrari(a3, a2, a1, a0)
    rel_D2 = 5e-8 / abs(1.0 - a0 / F["B"] ** 2)

    def roots_for(scale):
        D = F["D"] * math.sqrt(1.0 + scale * rel_D2)
        C = (F["A"] * F["B"] - a1 / 2.0) / D
        z = list(np.roots([1.0, F["A"] + C, F["B"] + D])) + list(np.roots([1.0, F["A"] - C, F["B"] - D]))
        return sorted(z, key=lambda w: (w.real, w.imag))

    base = roots_for(0.0)
    worst = 0.0
    for s in (-1.0, 1.0):
        for u, v in zip(base, roots_for(s)):
            worst = max(worst, abs(u.real - v.real), abs(u.imag - v.imag))
    return worst + 0.5e-7


def test_program4_roots():
    roots = ref.polynomial_roots(PROGRAM4_QUARTIC)
    bound = _program4_bound()
    assert bound < 1.5e-7  # one unit of the 7th decimal, roughly
    pair = [z for z in roots if z.imag > 0]
    real = sorted(z.real for z in roots if z.imag == 0)
    assert len(pair) == 1 and len(real) == 2
    assert abs(pair[0].real - float(PROGRAM4_COMPLEX[0])) <= bound
    assert abs(pair[0].imag - float(PROGRAM4_COMPLEX[1])) <= bound
    for r, paper in zip(real, PROGRAM4_REAL):
        assert abs(r - float(paper)) <= bound, paper


def test_program4_roots_that_print_exactly():
    """Three of the four printed numbers are the exact roots' digits; the
    first real root (-0.1489289) is one unit off the exact -0.14892882
    (program 5's check case prints the same root as -0.1489288)."""
    roots = ref.polynomial_roots(PROGRAM4_QUARTIC)
    pair = [z for z in roots if z.imag > 0][0]
    real = sorted(z.real for z in roots if z.imag == 0)
    assert_printed(pair.real, PROGRAM4_COMPLEX[0])
    assert_printed(pair.imag, PROGRAM4_COMPLEX[1])
    assert_printed(real[1], PROGRAM4_REAL[1])
    assert_printed(real[0], "-0.1489288")
    assert printed(real[0], PROGRAM4_REAL[0]) != PROGRAM4_REAL[0]


def test_ferrari_quadratics_give_the_roots():
    a3, a2, a1, a0 = PROGRAM4_QUARTIC[1:]
    F = ref.ferrari(a3, a2, a1, a0)
    z = sorted(list(np.roots([1.0, F["A"] + F["C"], F["B"] + F["D"]]))
               + list(np.roots([1.0, F["A"] - F["C"], F["B"] - F["D"]])), key=lambda w: (w.real, -w.imag))
    np.testing.assert_allclose(z, ref.polynomial_roots(PROGRAM4_QUARTIC), atol=1e-10)
    assert F["f"] > 0  # eq. (16) branch: one real root of the resolvent cubic


def test_program4_check_case_modes():
    roots = ref.polynomial_roots(PROGRAM4_QUARTIC)
    modes = ref.classify_modes(roots, "longitudinal")
    assert [m["mode"] for m in modes] == ["short period", "phugoid"]
    assert not modes[0]["unstable"] and modes[1]["unstable"]


# ---------------------------------------------------------------------------
# Program 5
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("key", list(PROGRAM5_COMPLEX_OUT))
def test_program5_complex_root(key):
    p = ref.mode_parameters(complex(*PROGRAM5_COMPLEX_IN))
    assert_printed(p[key], PROGRAM5_COMPLEX_OUT[key], key)


def test_program5_complex_root_magnitudes():
    p = ref.mode_parameters(complex(*PROGRAM5_COMPLEX_IN))
    assert p["t_half"] == p["t"] and p["t_double"] is None
    assert p["N_half"] == p["N"] and not p["unstable"] and p["oscillatory"]
    # the conjugate gives the same parameters
    q = ref.mode_parameters(complex(PROGRAM5_COMPLEX_IN[0], -PROGRAM5_COMPLEX_IN[1]))
    assert all(q[k] == p[k] for k in PROGRAM5_COMPLEX_OUT)


@pytest.mark.parametrize("i", [0, 1])
def test_program5_real_roots(i):
    p = ref.mode_parameters(PROGRAM5_REAL_IN[i])
    assert_printed(p["t"], PROGRAM5_REAL_OUT[i])
    assert p["period"] is None and p["zeta"] is None and p["N"] is None
    assert p["unstable"] == (PROGRAM5_REAL_IN[i] > 0)
    assert (p["t_double"] if p["unstable"] else p["t_half"]) == abs(p["t"])


def test_program5_uses_the_papers_constants():
    """0.693 and 0.110, not ln 2: with ln 2 the printed t_1/2 is not reproduced."""
    exact = ref.mode_parameters(complex(*PROGRAM5_COMPLEX_IN), constants="exact")
    assert printed(exact["t"], PROGRAM5_COMPLEX_OUT["t"]) != PROGRAM5_COMPLEX_OUT["t"]
    re, im = PROGRAM5_COMPLEX_IN
    assert exact["t"] == pytest.approx(math.log(2) / -re, rel=1e-15)
    assert exact["Delta"] == pytest.approx(2 * math.pi * -re / im, rel=1e-14)


def test_mode_parameters_zero_real_part():
    p = ref.mode_parameters(0.5j)
    assert p["t"] == math.inf and p["Delta"] == 0.0 and p["zeta"] == 0.0
    assert p["period"] == pytest.approx(4 * math.pi) and p["omega_n"] == 0.5


# ---------------------------------------------------------------------------
# Quartic lateral case, and properties
# ---------------------------------------------------------------------------


def test_no_wind_shear_lateral_is_a_quartic():
    """sigma_T = 0 makes a0 = 0 (eq. (9f) with b22 = 0): one zero root, quartic."""
    f = dict(PROGRAM2_INPUTS, sigma_u=0.0, sigma_w=0.0)
    res = ref.lateral(f)
    assert res["coefficients"][5] == 0.0 and res["degree"] == 4
    assert len(res["normalized"]) == 5 and len(res["roots"]) == 4
    quintic_roots = np.roots(res["quintic"])
    assert min(abs(quintic_roots)) < 1e-12
    assert sorted(m["mode"] for m in res["modes"]) == ["Dutch roll", "roll subsidence", "spiral"]


def _flight_strategy(base: dict):
    def scaled(name, v):
        if name == "gamma_ss":
            return st.floats(-0.17453, 0.17453)
        if name in ("sigma_u", "sigma_w"):
            return st.floats(-3.0, 3.0)
        if v == 0.0:
            return st.floats(-0.1, 0.1)
        lo, hi = sorted((0.5 * v, 1.5 * v))
        return st.floats(lo, hi)

    return st.fixed_dictionaries({k: scaled(k, v) for k, v in base.items()})


@given(_flight_strategy(PROGRAM1_INPUTS))
def test_longitudinal_flights_give_finite_coefficients(flight):
    res = ref.longitudinal(flight)
    assert all(math.isfinite(c) for c in res["coefficients"])
    d = ref.longitudinal_determinant(res["elements"])
    scale = max(map(abs, res["coefficients"]))
    np.testing.assert_allclose(res["coefficients"], d, rtol=1e-9, atol=1e-12 * scale)
    assert len(res["roots"]) == 4 and all(map(lambda z: math.isfinite(abs(z)), res["roots"]))


@given(_flight_strategy(PROGRAM2_INPUTS))
def test_lateral_flights_give_finite_coefficients(flight):
    res = ref.lateral(flight)
    assert all(math.isfinite(c) for c in res["coefficients"])
    el = res["elements"]
    scale = max(map(abs, res["coefficients"]))
    np.testing.assert_allclose(res["coefficients"], ref.lateral_determinant(el), rtol=1e-9, atol=1e-12 * scale)
    np.testing.assert_allclose(res["coefficients"], ref.program3_complete(ref.program2_partial(el), el),
                               rtol=1e-9, atol=1e-12 * scale)
    assert len(res["roots"]) == res["degree"]


coef = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)


@given(st.lists(coef, min_size=1, max_size=5))
def test_roots_reconstruct_the_polynomial(tail):
    """numpy roots, tidied into exact pairs, rebuild the monic polynomial."""
    p = [1.0] + tail
    roots = ref.polynomial_roots(p)
    assert len(roots) == len(tail)
    back = np.real_if_close(np.poly(roots)) if roots else np.array([1.0])
    # backward error of a stable eigenvalue solver: a small multiple of the
    # coefficient size; clustered roots lose accuracy, the coefficients do not
    scale = 1.0 + max(abs(c) for c in p)
    np.testing.assert_allclose(np.real(back), p, atol=1e-8 * scale ** len(tail))
    for z in roots:
        if z.imag != 0:
            assert z.conjugate() in roots


@given(st.one_of(st.just(0.0), st.floats(-5.0, -1e-6), st.floats(1e-6, 5.0)),
       st.one_of(st.just(0.0), st.floats(1e-6, 5.0)))
def test_mode_parameters_identities(re, im):
    z = complex(re, im)
    p = ref.mode_parameters(z)
    if re == 0.0:
        return
    assert p["t"] == pytest.approx(-0.693 / re)
    assert p["unstable"] == (re > 0)
    if im > 0:
        assert p["omega_n"] == pytest.approx(abs(z))
        assert p["zeta"] == pytest.approx(-re / abs(z))
        assert p["Delta"] * p["N"] == pytest.approx(0.693)
        assert p["period"] == pytest.approx(2 * math.pi / im)
