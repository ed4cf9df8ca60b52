"""Independent float64 reference for the equations of NASA TM-78678.

This module restates, in plain numpy float64, the equations that programs 1 to 5
of W. L. Sherman's TM-78678 (1978) put on the HP-67:

* longitudinal: the determinant elements of equation (4) with the trim
  quantities of equation (5), and the quartic of equations (2)-(3);
* lateral: the determinant elements of equation (10) and the quintic of
  equations (7) and (9) (a quartic, with one zero root, when a0 = 0);
* roots with :func:`numpy.roots`, and the stability parameters of equations
  (21)-(26) as program 5 computes them.

It is a cross-check for the emulator and must stay independent of it: it
imports nothing from the rest of the ``hp67`` package, works in binary
floating point rather than the calculator's 10-digit decimal, and uses
``numpy.roots`` instead of Ferrari's method and the secant method.

A *flight* is any mapping from the paper's symbols (the names used by
:mod:`hp67.studies.flight`, e.g. ``"U_ss"``, ``"C_m_alphadot"``) to numbers, in SI
units and stability axes, with the stability derivatives in the paper's
dimensional form.  See ``docs/reference-equations.md`` for every equation as
implemented and the misprints found in the paper.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

# Constants of program 5 (appendix E, steps 022-032) and of equations (21)-(24):
# the paper uses 0.693 for ln 2 and 0.110 for ln 2 / (2 pi).
PAPER_CONSTANTS = {"half": 0.693, "cycles": 0.110}
EXACT_CONSTANTS = {"half": math.log(2.0), "cycles": math.log(2.0) / (2.0 * math.pi)}

# Range of gamma_ss for which the lateral equations are valid (text after eq. (6)).
LATERAL_GAMMA_LIMIT = 0.17453

__all__ = [
    "PAPER_CONSTANTS",
    "EXACT_CONSTANTS",
    "LATERAL_GAMMA_LIMIT",
    "sigma_T",
    "trim",
    "longitudinal_elements",
    "longitudinal_coefficients",
    "longitudinal_determinant",
    "longitudinal",
    "lateral_elements",
    "lateral_coefficients",
    "lateral_determinant",
    "program2_partial",
    "program3_complete",
    "lateral",
    "PROGRAM1_OUTPUT_REGISTERS",
    "PROGRAM2_OUTPUT_REGISTERS",
    "polynomial_roots",
    "deflate",
    "ferrari",
    "mode_parameters",
    "classify_modes",
]


def _f(flight: Mapping[str, float], name: str) -> float:
    return float(flight[name])


def sigma_T(flight: Mapping[str, float]) -> float:
    """sigma_T = sigma_u + sigma_w (list of symbols)."""
    return _f(flight, "sigma_u") + _f(flight, "sigma_w")


# ---------------------------------------------------------------------------
# Longitudinal: equations (1)-(5), program 1
# ---------------------------------------------------------------------------


def trim(flight: Mapping[str, float]) -> dict[str, float]:
    """Trim lift, drag and angle of attack, equations (5a)-(5c).

    C_L  = 2 m g / (rho S U^2) (sigma_T sin^2 gamma - sigma_w + cos gamma)   (5a)
    C_D  = C_D,0 + C_L^2 / (pi A)                                           (5b)
    alpha_tr = (C_L - C_L,0) / C_L_alpha                                    (5c)
    """
    m, g, rho, S, U = (_f(flight, k) for k in ("m", "g", "rho", "S", "U_ss"))
    gam = _f(flight, "gamma_ss")
    sT, sw = sigma_T(flight), _f(flight, "sigma_w")
    C_L = 2.0 * m * g / (rho * S * U * U) * (sT * math.sin(gam) ** 2 - sw + math.cos(gam))
    C_D = _f(flight, "C_D_0") + C_L * C_L / (math.pi * _f(flight, "A"))
    alpha_tr = (C_L - _f(flight, "C_L_0")) / _f(flight, "C_L_alpha")
    return {"C_L": C_L, "C_D": C_D, "alpha_tr": alpha_tr}


def longitudinal_elements(flight: Mapping[str, float]) -> dict[str, float]:
    """Elements a_ij of the longitudinal determinant, equation (4).

    Returns a12 ... a35 and the factors k1 ... k4 (and I_Y = m k_Y^2).
    The thrust term F_Tu/m of a12 is C_T_U k3, with C_T_U in 1/(m/s): that is
    how program 1 uses the C_Tu it is given (steps 034-035 and 103-110 with
    the errata); it reproduces the errata value of a12 in appendix G.
    """
    m, g, rho, S, U = (_f(flight, k) for k in ("m", "g", "rho", "S", "U_ss"))
    cbar, kY = _f(flight, "cbar"), _f(flight, "k_Y")
    gam = _f(flight, "gamma_ss")
    sT, sw = sigma_T(flight), _f(flight, "sigma_w")
    I_Y = m * kY * kY
    k1 = rho * S * U / m
    k2 = rho * S * cbar * U / I_Y
    k3 = rho * S * U * U / (2.0 * m)
    k4 = rho * S * cbar * U * U / (2.0 * I_Y)
    t = trim(flight)
    C_L, C_D, alpha_tr = t["C_L"], t["C_D"], t["alpha_tr"]
    s2g = math.sin(2.0 * gam)
    el = {
        "a12": -g * sT / (2.0 * U) * s2g + C_D * k1 - _f(flight, "C_T_U") * k3,
        "a13": C_L * k1 - g / U * (sT * math.sin(gam) ** 2 - sw),
        "a14": -(_f(flight, "C_m_0") + _f(flight, "C_m_alpha") * alpha_tr) * k2,
        "a21": _f(flight, "C_D_alpha") * k3,
        "a22": (_f(flight, "C_L_alphadot") + _f(flight, "C_L_thetadot")) * k3,
        "a23": _f(flight, "C_L_alpha") * k3,
        "a25": -(_f(flight, "C_m_thetadot") + _f(flight, "C_m_alphadot")) * k4,
        "a26": -_f(flight, "C_m_alpha") * k4,
        "a31": g * (math.cos(gam) - sT * math.cos(2.0 * gam)),
        "a32": -U + _f(flight, "C_L_thetadot") * k3,
        "a33": g * (math.sin(gam) - sT * s2g),
        "a35": -_f(flight, "C_m_thetadot") * k4,
    }
    el.update({"k1": k1, "k2": k2, "k3": k3, "k4": k4, "I_Y": I_Y})
    return {k: v + 0.0 for k, v in el.items()}  # + 0.0: no negative zeros


def longitudinal_coefficients(el: Mapping[str, float]) -> list[float]:
    """[a4, a3, a2, a1, a0] of equation (2), from equations (3a)-(3e)."""
    a12, a13, a14 = el["a12"], el["a13"], el["a14"]
    a21, a22, a23, a25, a26 = el["a21"], el["a22"], el["a23"], el["a25"], el["a26"]
    a31, a32, a33, a35 = el["a31"], el["a32"], el["a33"], el["a35"]
    a4 = a22 - a32
    a3 = a12 * (a22 - a32) + (a23 - a33 - a25 * a32 + a22 * a35)
    a2 = ((a23 * a35 - a25 * a33 - a26 * a32)
          + a12 * (a23 - a33 - a25 * a32 + a22 * a35)
          + a13 * (a31 - a21))
    a1 = (a12 * (a23 * a35 - a25 * a33 - a26 * a32)
          + a31 * (a13 * a25 - a14 * a22)
          - a21 * (a13 * a35 - a14 * a32)
          - a26 * a33)
    a0 = a33 * (a21 * a14 - a26 * a12) + a31 * (a13 * a26 - a14 * a23)
    return [a4, a3, a2, a1, a0]


def _det3(M: Sequence[Sequence[np.ndarray]]) -> np.ndarray:
    """Determinant of a 3x3 matrix of polynomials (numpy poly1d order)."""
    pm, ps = np.polymul, np.polysub

    def minor(a, b, c, d):
        return ps(pm(a, d), pm(b, c))

    t0 = pm(M[0][0], minor(M[1][1], M[1][2], M[2][1], M[2][2]))
    t1 = pm(M[0][1], minor(M[1][0], M[1][2], M[2][0], M[2][2]))
    t2 = pm(M[0][2], minor(M[1][0], M[1][1], M[2][0], M[2][1]))
    return np.polyadd(ps(t0, t1), t2)


def _pad(p: np.ndarray, n: int) -> list[float]:
    p = np.atleast_1d(np.asarray(p, dtype=float))
    if len(p) < n:
        p = np.concatenate([np.zeros(n - len(p)), p])
    return [float(v) for v in p[-n:]]


def longitudinal_determinant(el: Mapping[str, float]) -> list[float]:
    """[a4 .. a0] by expanding the 3x3 determinant of equation (1) directly.

    A second, independent route to equation (3), used to check it.
    """
    e = el
    M = [
        [np.array([1.0, e["a12"]]), np.array([e["a21"]]), np.array([e["a31"]])],
        [np.array([e["a13"]]), np.array([e["a22"], e["a23"]]), np.array([e["a32"], e["a33"]])],
        [np.array([e["a14"]]), np.array([1.0, e["a25"], e["a26"]]), np.array([1.0, e["a35"], 0.0])],
    ]
    return _pad(_det3(M), 5)


#: Where program 1 leaves the determinant elements (appendix A storage map).
PROGRAM1_OUTPUT_REGISTERS = {
    "S0": "a21", "S1": "a23", "S2": "a32", "S3": "a22", "S4": "a12", "S5": "a13",
    "S6": "a26", "S7": "a25", "S8": "a35", "S9": "a14", "A": "a31", "B": "a33",
}

#: Where program 2 leaves the b and C elements (appendix B storage map).
PROGRAM2_OUTPUT_REGISTERS = {
    "R6": "b15", "R7": "b17", "R8": "b42", "R9": "b43", "S0": "b24", "S1": "b35",
    "S2": "b16", "S3": "b34", "S4": "b33", "S5": "b14", "S6": "b23", "S7": "b32",
    "S8": "b31", "S9": "C30", "A": "b22", "B": "C21", "C": "b13", "D": "C11",
}


def longitudinal(flight: Mapping[str, float], constants: str = "paper") -> dict:
    """Everything programs 1, 4 and 5 compute for a longitudinal flight.

    Keys:
      ``trim``        C_L, C_D, alpha_tr (eq. 5)
      ``elements``    a12 ... a35 of eq. (4), plus k1 ... k4 and I_Y
      ``a4``          the leading coefficient a4 = a22 - a32 (program 1 leaves it in C)
      ``coefficients`` [a4, a3, a2, a1, a0] of eq. (2), not normalised
      ``normalized``  [1, a3, a2, a1, a0], divided by a4 (program 1's R0-R3 are
                      the last four)
      ``outputs``     program 1's outputs by symbol: a3, a2, a1, a0 (normalised),
                      the a_ij and a4
      ``registers``   the same by register, as program 1 leaves them: R0-R3
                      a3..a0, S0-S9, A, B the a_ij (storage map), C a4
      ``roots``       the four roots (numpy.roots of ``normalized``)
      ``modes``       :func:`classify_modes` of the roots
    """
    el = longitudinal_elements(flight)
    coeffs = longitudinal_coefficients(el)
    a4 = coeffs[0]
    normalized = [c / a4 for c in coeffs]
    outputs = {"a3": normalized[1], "a2": normalized[2], "a1": normalized[3], "a0": normalized[4]}
    for k in ("a21", "a23", "a32", "a22", "a12", "a13", "a26", "a25", "a35", "a14", "a31", "a33"):
        outputs[k] = el[k]
    outputs["a4"] = a4
    r = polynomial_roots(normalized)
    registers = {"R0": normalized[1], "R1": normalized[2], "R2": normalized[3], "R3": normalized[4]}
    registers.update({reg: el[sym] for reg, sym in PROGRAM1_OUTPUT_REGISTERS.items()})
    registers["C"] = a4
    return {
        "kind": "longitudinal",
        "registers": registers,
        "trim": trim(flight),
        "elements": el,
        "a4": a4,
        "coefficients": coeffs,
        "normalized": normalized,
        "outputs": outputs,
        "roots": r,
        "modes": classify_modes(r, "longitudinal", constants=constants),
    }


# ---------------------------------------------------------------------------
# Lateral: equations (6)-(10), programs 2 and 3
# ---------------------------------------------------------------------------


def lateral_elements(flight: Mapping[str, float]) -> dict[str, float]:
    """b_ij and C_ij of the lateral determinant, equation (10).

    I_X = m k_X^2, I_Z = m k_Z^2, and I_XZ = m k_XZ^2 with the sign of k_XZ
    (the storage map of program 2: "if k_XZ is imaginary, enter k_XZ as a
    negative number"; steps 027-042 make b42 = -I_XZ/I_X positive for a
    negative k_XZ).  b13 uses +g sigma_w / U^2 as program 2 computes it
    (steps 043-053) and appendix G confirms; the printed eq. (10c) has a minus.
    """
    m, g, rho, S, U, b = (_f(flight, k) for k in ("m", "g", "rho", "S", "U_ss", "b"))
    kX, kZ, kXZ = _f(flight, "k_X"), _f(flight, "k_Z"), _f(flight, "k_XZ")
    gam = _f(flight, "gamma_ss")
    su, sw = _f(flight, "sigma_u"), _f(flight, "sigma_w")
    I_X, I_Z = m * kX * kX, m * kZ * kZ
    I_XZ = math.copysign(m * kXZ * kXZ, kXZ)
    k5 = rho * S * U / (2.0 * m)
    k6 = rho * S * b * U * U / (2.0 * I_X)
    k7 = rho * S * b * U * U / (2.0 * I_Z)
    u_w = g * su / U  # wind-shear gradient u_w' = g sigma_u / U_ss
    el = {
        "b11": 0.0,                                                     # (10a)
        "b12": -_f(flight, "C_Y_p") * k5,                               # (10b)
        "b13": g * sw / (U * U) - g / U * math.cos(gam),               # (10c) as programmed
        "b14": -_f(flight, "C_l_p") * k6,                               # (10d)
        "b15": u_w * (-_f(flight, "C_l_r") * k6),                       # (10e)
        "b16": -_f(flight, "C_n_p") * k7,                               # (10f)
        "b17": u_w * (-_f(flight, "C_n_r") * k7),                       # (10g)
        "b21": -_f(flight, "C_Y_r") * k5,                               # (10h)
        "b22": g * (su + sw) / (2.0 * U * U) * math.sin(2.0 * gam),    # (10i)
        "b23": -_f(flight, "C_l_r") * k6,                               # (10j)
        "b24": -_f(flight, "C_n_r") * k7,                               # (10k)
        "b30": -_f(flight, "C_Y_betadot") * k5,                         # (10l)
        "b31": -_f(flight, "C_Y_beta") * k5,                            # (10m)
        "b32": -_f(flight, "C_l_betadot") * k6,                         # (10n)
        "b33": -_f(flight, "C_l_beta") * k6,                            # (10o)
        "b34": -_f(flight, "C_n_betadot") * k7,                         # (10p)
        "b35": -_f(flight, "C_n_beta") * k7,                            # (10q)
        "b42": -I_XZ / I_X,                                             # (10r)
        "b43": -I_XZ / I_Z,                                             # (10s)
    }
    el["C11"] = el["b11"] + el["b12"]                                   # (10t)
    el["C21"] = 1.0 + el["b21"]                                         # (10u)
    el["C30"] = 1.0 + el["b30"]                                         # (10v)
    el.update({"k5": k5, "k6": k6, "k7": k7, "I_X": I_X, "I_Z": I_Z, "I_XZ": I_XZ, "u_w": u_w})
    return {k: v + 0.0 for k, v in el.items()}  # + 0.0: no negative zeros


def lateral_coefficients(el: Mapping[str, float]) -> list[float]:
    """[a5, a4, a3, a2, a1, a0] of equation (7), from equations (9a)-(9f)."""
    C11, C21, C30 = el["C11"], el["C21"], el["C30"]
    b13, b14, b15, b16, b17 = el["b13"], el["b14"], el["b15"], el["b16"], el["b17"]
    b22, b23, b24 = el["b22"], el["b23"], el["b24"]
    b31, b32, b33, b34, b35 = el["b31"], el["b32"], el["b33"], el["b34"], el["b35"]
    b42, b43 = el["b42"], el["b43"]
    a5 = C30 * (1 - b43 * b42)
    a4 = (C11 * (b42 * b34 - b32) - C21 * (b34 - b43 * b32) + b31 * (1 - b43 * b42)
          + C30 * (b24 + b14 - b43 * b23 - b16 * b42))
    a3 = (b13 * (b42 * b34 - b32) - b22 * (b34 - b43 * b32)
          + C11 * (b42 * b35 + b23 * b34 - b24 * b32 - b33)
          - C21 * (b35 + b14 * b34 - b43 * b33 - b16 * b32)
          + b31 * (b24 + b14 - b43 * b23 - b16 * b42)
          + C30 * (b15 + b14 * b24 - b16 * b23 - b17 * b42))
    a2 = (C11 * (b23 * b35 - b24 * b33)
          + b13 * (b42 * b35 + b23 * b34 - b24 * b32 - b33)
          - C21 * (b14 * b35 + b15 * b34 - b16 * b33 - b17 * b32)
          + C30 * (b15 * b24 - b17 * b23)
          - b22 * (b35 + b14 * b34 - b43 * b33 - b16 * b32)
          + b31 * (b15 + b14 * b24 - b16 * b23 - b17 * b42))
    a1 = (b13 * (b23 * b35 - b24 * b33)
          - b22 * (b14 * b35 + b15 * b34 - b16 * b33 - b17 * b32)
          - C21 * (b15 * b35 - b17 * b33)
          + b31 * (b15 * b24 - b17 * b23))
    a0 = -b22 * (b15 * b35 - b17 * b33)
    return [a5, a4, a3, a2, a1, a0]


def lateral_determinant(el: Mapping[str, float]) -> list[float]:
    """[a5 .. a0] by expanding the 3x3 determinant of equation (6) directly."""
    e = el
    M = [
        [np.array([e["C11"], e["b13"]]), np.array([e["C21"], e["b22"]]), np.array([e["C30"], e["b31"]])],
        [np.array([1.0, e["b14"], e["b15"]]), np.array([e["b42"], e["b23"], 0.0]), np.array([e["b32"], e["b33"]])],
        [np.array([e["b43"], e["b16"], e["b17"]]), np.array([1.0, e["b24"], 0.0]), np.array([e["b34"], e["b35"]])],
    ]
    return _pad(_det3(M), 6)


def program2_partial(el: Mapping[str, float]) -> dict[str, float]:
    """The partial sums of eq. (9) that program 2 leaves in R0-R3.

    Program 2 (steps 106-181) computes the terms of eq. (9) that carry C11,
    b13, C21 or b22, except those with (b14 b35 + b15 b34 - b16 b33 - b17 b32)
    or (b15 b35 - b17 b33); program 3 label A adds the rest (see
    :func:`program3_complete`).  R0 = a4, R1 = a3, R2 = a2, R3 = a1 (partial);
    R4 holds the scratch value -k6.
    """
    C11, C21, b13, b22 = el["C11"], el["C21"], el["b13"], el["b22"]
    b14, b16, b23, b24 = el["b14"], el["b16"], el["b23"], el["b24"]
    b32, b33, b34, b35, b42, b43 = el["b32"], el["b33"], el["b34"], el["b35"], el["b42"], el["b43"]
    P1 = b42 * b34 - b32
    P2 = b23 * b35 - b24 * b33
    P3 = b42 * b35 + b23 * b34 - b24 * b32 - b33
    Q1 = b34 - b43 * b32
    Q2 = b35 + b14 * b34 - b43 * b33 - b16 * b32
    return {
        "a4": C11 * P1 - C21 * Q1,
        "a3": C11 * P3 + b13 * P1 - C21 * Q2 - b22 * Q1,
        "a2": b13 * P3 + C11 * P2 - b22 * Q2,
        "a1": b13 * P2,
    }


def program3_complete(partial: Mapping[str, float], el: Mapping[str, float]) -> list[float]:
    """[a5 .. a0]: program 3 label A's completion of eq. (9) from R0-R3.

    ``partial`` maps a4, a3, a2, a1 to the values in R0-R3 (as program 2
    leaves them, or as a check case prints them); ``el`` supplies the b and C
    elements as program 3 reads them.  The terms added are exactly those that
    :func:`program2_partial` leaves out, so
    ``program3_complete(program2_partial(el), el) == lateral_coefficients(el)``
    up to rounding.
    """
    C21, C30, b22, b31 = el["C21"], el["C30"], el["b22"], el["b31"]
    b14, b15, b16, b17 = el["b14"], el["b15"], el["b16"], el["b17"]
    b23, b24, b32, b33, b34, b35 = el["b23"], el["b24"], el["b32"], el["b33"], el["b34"], el["b35"]
    b42, b43 = el["b42"], el["b43"]
    R0p = b15 * b35 - b17 * b33
    R1p = b14 * b35 + b15 * b34 - b16 * b33 - b17 * b32
    T0 = b15 * b24 - b17 * b23
    T1 = b24 + b14 - b43 * b23 - b16 * b42
    T2 = b15 + b14 * b24 - b16 * b23 - b17 * b42
    T3 = 1.0 - b42 * b43
    a5 = C30 * T3
    a4 = partial["a4"] + C30 * T1 + b31 * T3
    a3 = partial["a3"] + b31 * T1 + C30 * T2
    a2 = partial["a2"] - C21 * R1p + C30 * T0 + b31 * T2
    a1 = partial["a1"] - C21 * R0p - b22 * R1p + b31 * T0
    a0 = -b22 * R0p
    return [a5, a4, a3, a2, a1, a0]


def _lateral_result(coeffs: list[float], constants: str) -> dict:
    a5 = coeffs[0]
    quintic = [c / a5 for c in coeffs]
    if coeffs[5] == 0.0:
        degree = 4
        normalized = quintic[:5]  # divide out the zero root
    else:
        degree = 5
        normalized = quintic
    r = polynomial_roots(normalized)
    return {
        "coefficients": coeffs,
        "a5": a5,
        "degree": degree,
        "quintic": quintic,
        "normalized": normalized,
        "roots": r,
        "modes": classify_modes(r, "lateral", constants=constants),
    }


def lateral(flight: Mapping[str, float], constants: str = "paper") -> dict:
    """Everything programs 2 to 5 compute for a lateral flight.

    Keys:
      ``elements``     b_ij, C_ij of eq. (10), with k5, k6, k7, I_X, I_Z, I_XZ, u_w
      ``program2``     program 2's outputs by symbol: the b and C elements it
                       stores, ``R0``-``R3`` (partial a4 .. a1) and ``R4`` (= -k6)
      ``program2_registers`` the same by register, as program 2 leaves them
      ``program3_registers`` R0-R4 = a4 .. a0 / a5 and E = a5, as program 3
                       label A leaves them (for a quartic R4 = 0 and R0-R3 are
                       the quartic program 4 takes)
      ``coefficients`` [a5, a4, a3, a2, a1, a0] of eq. (7), not normalised
      ``degree``       5, or 4 when a0 == 0 (sigma_T sin 2 gamma_ss == 0 or
                       b15 b35 == b17 b33): then the zero root is divided out
      ``quintic``      [1, a4, a3, a2, a1, a0] / a5 (program 3's A-E are the last five)
      ``normalized``   the polynomial that is solved: the quintic, or for
                       degree 4 [1, a4, a3, a2, a1] / a5 (program 3's R0-R3)
      ``roots``        numpy.roots of ``normalized``
      ``modes``        :func:`classify_modes` of the roots
    """
    el = lateral_elements(flight)
    coeffs = lateral_coefficients(el)
    part = program2_partial(el)
    p2 = {k: el[k] for k in ("b15", "b17", "b42", "b43", "b24", "b35", "b16", "b34", "b33",
                             "b14", "b23", "b32", "b31", "C30", "b22", "C21", "b13", "C11")}
    p2.update({"R0": part["a4"], "R1": part["a3"], "R2": part["a2"], "R3": part["a1"],
               "R4": -el["k6"]})
    reg2 = {"R0": part["a4"], "R1": part["a3"], "R2": part["a2"], "R3": part["a1"], "R4": -el["k6"]}
    reg2.update({reg: el[sym] for reg, sym in PROGRAM2_OUTPUT_REGISTERS.items()})
    out = {"kind": "lateral", "elements": el, "program2": p2, "program2_partial": part,
           "program2_registers": reg2}
    out.update(_lateral_result(coeffs, constants))
    q = out["quintic"]
    out["program3_registers"] = {"R0": q[1], "R1": q[2], "R2": q[3], "R3": q[4], "R4": q[5],
                                 "E": out["a5"]}
    return out


# ---------------------------------------------------------------------------
# Roots (programs 3 B and 4) and stability parameters (program 5)
# ---------------------------------------------------------------------------


def polynomial_roots(coeffs: Sequence[float]) -> list[complex]:
    """Roots of sum coeffs[i] x^(n-i) by numpy.roots, tidied.

    A root whose imaginary part is below 1e-12 of its size is made real and
    complex roots come as exact conjugate pairs.  Order: by real part, then
    the root with positive imaginary part first.
    """
    r = np.roots(np.asarray(coeffs, dtype=float))
    out: list[complex] = []
    for z in r:
        z = complex(z)
        if abs(z.imag) <= 1e-12 * max(1.0, abs(z)):
            z = complex(z.real, 0.0)
        out.append(z)
    # Force exact conjugate pairs.
    pos = [z for z in out if z.imag > 0]
    real = [z for z in out if z.imag == 0]
    res = real + [z for p in pos for z in (p, p.conjugate())]
    if len(res) != len(out):  # unpaired (should not happen for real coefficients)
        res = out
    return sorted(res, key=lambda z: (z.real, -z.imag))


def deflate(coeffs: Sequence[float], root: float) -> tuple[list[float], float]:
    """Synthetic division by (x - root): (quotient, remainder).

    Program 3 label B reduces the normalised quintic to the quartic this way
    once it has its real root.
    """
    q: list[float] = []
    acc = 0.0
    for c in coeffs:
        acc = acc * root + float(c)
        q.append(acc)
    return q[:-1], q[-1]


def ferrari(a3: float, a2: float, a1: float, a0: float) -> dict[str, float]:
    """Intermediate quantities of Ferrari's method, equations (14)-(20).

    Computed in float64 for comparing with program 4's tape (it pauses on
    the tested quantities and on Re(y)); ``Re_y`` is the largest real root
    of the resolvent cubic (14), found with numpy.roots, not eq. (16)/(17).
    D == 0 is taken when B^2 == a0 exactly.
    """
    b2 = -a2
    b1 = a1 * a3 - 4.0 * a0
    b0 = a0 * (4.0 * a2 - a3 * a3) - a1 * a1
    Q = (3.0 * b1 - b2 * b2) / 9.0
    R = (9.0 * b2 * b1 - 27.0 * b0 - 2.0 * b2 ** 3) / 54.0
    f = R * R + Q ** 3
    cubic = np.roots([1.0, b2, b1, b0])
    real = [float(z.real) for z in cubic if abs(z.imag) <= 1e-9 * max(1.0, abs(z))]
    Re_y = max(real)
    A = a3 / 2.0
    B = Re_y / 2.0
    D2 = B * B - a0
    D = math.sqrt(max(D2, 0.0))
    C = (A * B - a1 / 2.0) / D if D != 0.0 else math.sqrt(max(A * A - a2 + Re_y, 0.0))
    return {"b2": b2, "b1": b1, "b0": b0, "Q": Q, "R": R, "f": f, "Re_y": Re_y,
            "A": A, "B": B, "C": C, "D": D}


def _constants(constants: str | Mapping[str, float]) -> Mapping[str, float]:
    if isinstance(constants, str):
        if constants == "paper":
            return PAPER_CONSTANTS
        if constants == "exact":
            return EXACT_CONSTANTS
        raise ValueError(f"constants must be 'paper' or 'exact', not {constants!r}")
    return constants


def mode_parameters(root: complex, constants: str | Mapping[str, float] = "paper") -> dict:
    """Stability parameters of one root, equations (21)-(26), as program 5.

    ``constants="paper"`` uses the paper's 0.693 and 0.110 (what program 5
    stores and appendix G prints); ``"exact"`` uses ln 2 and ln 2 / (2 pi).

    Signed values, as program 5 stores them (negative = unstable):
      ``t``      -0.693 / Re: t_1/2 if positive, t_D if negative   (eq. 21)
      ``N``      -0.110 |Im| / Re: N_1/2 or N_D                   (eq. 23)
      ``Delta``  0.693 / N, the logarithmic decrement              (eq. 24)
      ``zeta``   -Re / omega_n (program 5's sign; eq. 26 is printed without the minus)
    Magnitudes:
      ``t_half`` or ``t_double`` = 0.693 / |Re| (the other is None)
      ``N_half`` or ``N_double`` = 0.110 |Im| / |Re|
      ``period`` = 2 pi / |Im|                                      (eq. 22)
      ``omega_n`` = |root|                                          (eq. 25)
    For a real root only ``t`` (and t_half / t_double) is defined, as program 5
    computes only that; the rest are None.  For Re == 0, t and N are infinite
    (program 5 skips them and leaves 0) and Delta and zeta are 0.
    ``unstable`` is Re > 0.
    """
    c = _constants(constants)
    z = complex(root)
    re, im = z.real, abs(z.imag)
    oscillatory = im != 0.0
    if re != 0.0:
        t = -c["half"] / re
    else:
        t = math.inf
    out: dict = {
        "root": z,
        "real": re,
        "imag": im,
        "oscillatory": oscillatory,
        "unstable": re > 0.0,
        "t": t,
        "t_half": abs(t) if re < 0.0 else None,
        "t_double": abs(t) if re > 0.0 else None,
        "N": None, "N_half": None, "N_double": None,
        "Delta": None, "period": None, "omega_n": None, "zeta": None,
    }
    if oscillatory:
        omega_n = math.hypot(re, im)
        if re != 0.0:
            N = -c["cycles"] * im / re
            # 0.693 / N, written so that a tiny Im gives inf rather than 0/0
            Delta = (-c["half"] * re / c["cycles"]) / im
        else:
            N, Delta = math.inf, 0.0
        out.update({
            "N": N,
            "N_half": abs(N) if re < 0.0 else None,
            "N_double": abs(N) if re > 0.0 else None,
            "Delta": Delta,
            "period": 2.0 * math.pi / im,
            "omega_n": omega_n,
            "zeta": -re / omega_n,
        })
    return out


def _split(roots: Sequence[complex]) -> tuple[list[complex], list[float]]:
    pairs = sorted((complex(z) for z in roots if complex(z).imag > 0), key=abs, reverse=True)
    reals = sorted((complex(z).real for z in roots if complex(z).imag == 0), key=abs, reverse=True)
    return pairs, reals


def _mode(name: str, roots: list[complex], constants) -> dict:
    params = [mode_parameters(z, constants) for z in roots]
    return {
        "mode": name,
        "roots": roots,
        "parameters": params,
        "unstable": any(z.real > 0 for z in roots),
    }


def classify_modes(roots: Sequence[complex], kind: str,
                   constants: str | Mapping[str, float] = "paper") -> list[dict]:
    """Name the modes of a set of roots (as from :func:`polynomial_roots`).

    Each mode is ``{"mode", "roots", "parameters", "unstable"}``; a complex
    pair is given by its root with positive imaginary part, ``parameters``
    holds :func:`mode_parameters` of each listed root.

    longitudinal (4 roots): of two complex pairs, the faster (larger omega_n)
    is the ``short period`` and the other the ``phugoid``.  With one pair and
    two real roots (as wind shear makes in appendix G) the pair is the short
    period if its omega_n exceeds both real roots' sizes, and the real roots
    the aperiodic ``phugoid``; otherwise the other way round.  Four real roots:
    the two largest in size are the short period, the others the phugoid.

    lateral (4 or 5 roots): the complex pair is the ``Dutch roll`` (a second
    pair, the slower, is a ``roll-spiral oscillation``); of the real roots, the
    largest in size is the ``roll subsidence``, and a
    fifth (the quintic of eq. (7) with wind shear, a0 != 0) the smallest in
    size the ``heading`` mode, whose root is 0 when sigma_T = 0; the smallest
    of the rest is the ``spiral``.  Four real roots and no pair (Dutch roll
    split in two) name the middle two ``Dutch roll (aperiodic)``.  These are
    the usual orderings, not a proof: an odd airplane can break them.
    """
    pairs, reals = _split(roots)
    modes: list[dict] = []
    rl = [complex(r, 0.0) for r in reals]
    if kind == "longitudinal":
        if len(pairs) == 2:
            modes.append(_mode("short period", [pairs[0]], constants))
            modes.append(_mode("phugoid", [pairs[1]], constants))
        elif len(pairs) == 1:
            if all(abs(pairs[0]) > abs(r) for r in reals):
                modes.append(_mode("short period", [pairs[0]], constants))
                modes.append(_mode("phugoid", rl, constants))
            else:
                modes.append(_mode("short period", rl, constants))
                modes.append(_mode("phugoid", [pairs[0]], constants))
        else:
            modes.append(_mode("short period", rl[:2], constants))
            modes.append(_mode("phugoid", rl[2:], constants))
    elif kind == "lateral":
        for i, p in enumerate(pairs):
            modes.append(_mode("Dutch roll" if i == 0 else "roll-spiral oscillation", [p], constants))
        n = len(rl)
        labels = ["real mode"] * n
        rest = list(range(n))
        if len(roots) == 5 and n:
            labels[-1] = "heading"
            rest = rest[:-1]
        if rest:
            labels[rest[0]] = "roll subsidence"
        if len(rest) > 1:
            labels[rest[-1]] = "spiral"
        for i in rest[1:-1]:
            labels[i] = "Dutch roll (aperiodic)" if not pairs else "real mode"
        for name, r in zip(labels, rl):
            modes.append(_mode(name, [r], constants))
    else:
        raise ValueError(f"kind must be 'longitudinal' or 'lateral', not {kind!r}")
    return modes
