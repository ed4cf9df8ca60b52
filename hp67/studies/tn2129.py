"""NACA TN 2129 (Murray & Grant, 1950): lateral motions by the Laplace transform.

Pure numpy (float64) implementation of the paper's method: the stability
quartic, Routh's discriminant, the roots in all three patterns, periods and
damping, the amplitude coefficients of the free and forced motions (table II),
closed-form time histories, Duhamel's integral for arbitrary forcing, and an
independent RK4 integration of the equations of motion (1) used as a check.
See docs/tn2129.md for the method, the data, the checks and the misprints.

Conventions (the paper's, see docs/tn2129.md)
---------------------------------------------
* Nondimensional time ``s_b = t V / b`` (t in seconds); ``D_b = d/ds_b``.
  Roots lambda are per unit s_b; ``lambda * V/b`` is per second.
* phi, psi, beta in radians. p and r in radians per second:
  ``p = (V/b) D_b phi``, ``r = (V/b) D_b psi``. Initial rates p0, r0 are given
  in rad/s and enter the equations as ``(D_b phi)_0 = p0 b/V``,
  ``(D_b psi)_0 = r0 b/V``. Table II's p and r rows (A1', B1', ...) are in
  rad/s, i.e. the paper's eq. (10) coefficients times V/b.
* Forcing C_lc, C_nc, C_Yc are constant coefficients applied at t = 0.
* Root order: real roots by decreasing |lambda| (lambda1 = rolling subsidence,
  lambda2 = spiral); a complex pair is lambda3,4 = R1 +- i I1 with I1 > 0.
  Two complex pairs: lambda1,2 = R1' +- i I1' is the pair with the smaller
  |I|, lambda3,4 the other.
* Phase angles are ``omega = atan2(I_X, R_X)`` (the paper's tan^-1(I/R) taken
  in the right quadrant), so ``X3 e^{l3 s} + X4 e^{l4 s} = K e^{R1 s} cos(I1 s + omega)``.

API
---
Data (``programs/tn2129.toml``):
  ``load_data(path=None) -> dict``; ``case_names(data=None) -> list[str]``;
  ``get_params(case, data=None) -> dict`` (case "140"/"200"/140/200, or a dict
  of parameters, returned normalised).
Parameters dict keys: mu_b, CL, gamma (rad), KX2, KZ2, KXZ, Clb, Cnb, CYb, Clp,
  Cnp, CYp, Clr, Cnr, CYr, V_over_b (1/s).
Stability:
  ``quartic(params) -> ndarray [A, B, C, D, E]`` (appendix expansions);
  ``quartic_det(params)`` (same, by expanding the determinant numerically);
  ``routh(coeffs) -> float`` R = BCD - AD^2 - EB^2;
  ``is_stable(coeffs) -> bool``;
  ``roots(coeffs) -> Roots`` (ordered, ``.pattern`` one of PATTERNS);
  ``oscillation(lam, V_over_b) -> dict(P, T_half, N_half)`` (seconds);
  ``time_to_half(lam, V_over_b) -> float`` for a real root.
Motions:
  ``numerators(params, phi0, psi0, beta0, Dphi0, Dpsi0, Clc, Cnc, CYc)``
      -> dict(a=[a0..a5], b=[b0..b5], c=[c0..c4]) (paper's order, a0 highest);
  ``response(params, phi0=0, psi0=0, beta0=0, p0=0, r0=0, Clc=0, Cnc=0, CYc=0)
      -> Response`` (amplitude coefficients; p0, r0 in rad/s);
  ``Response.table()`` -> table II style dict per variable;
  ``Response.terms()`` -> every exponential / cosine term with its numbers;
  ``Response(t)`` / ``.evaluate(t)`` -> dict var -> array (t in seconds);
  ``Response.modes(t)`` -> dict mode -> dict var -> array;
  ``Response.integral(t)`` -> time integral from 0 to t of the response;
  ``duhamel(params, t, Clc=None, Cnc=None, CYc=None, method="foh", **ic)``
      -> dict var -> array, response to forcing time series (uniform t grid);
  ``rk4(params, t, phi0=0, ..., Clc=0, ..., substeps=8)`` -> dict var -> array;
      forcing may be constants or callables of t (seconds).
Paper products:
  ``figure_data(case, data=None) -> dict[int, dict]`` figures 3-8;
  ``plot_figures(directory, data=None) -> list[Path]`` (needs matplotlib);
  ``report(case, data=None) -> dict`` everything computed, JSON-serialisable,
  for the ``hp67 tn2129`` CLI.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = [
    "VARIABLES", "INITIAL", "FORCING", "PATTERNS", "PARAM_KEYS", "DERIVATIVE_KEYS",
    "load_data", "case_names", "get_params", "quartic", "quartic_det",
    "routh", "is_stable", "roots", "Roots", "oscillation", "time_to_half",
    "numerators", "response", "Response", "duhamel", "rk4", "mu_from_mass",
    "figure_data", "plot_figures", "report", "PlotUnavailable",
]

VARIABLES = ("phi", "psi", "beta", "p", "r")
INITIAL = ("phi0", "psi0", "beta0", "p0", "r0")
FORCING = ("Clc", "Cnc", "CYc")
PATTERNS = ("four real", "two real + complex pair", "two complex pairs")
PARAM_KEYS = ("mu_b", "CL", "gamma", "KX2", "KZ2", "KXZ",
              "Clb", "Cnb", "CYb", "Clp", "Cnp", "CYp", "Clr", "Cnr", "CYr",
              "V_over_b")
DERIVATIVE_KEYS = PARAM_KEYS[6:15]

FT_PER_S_PER_MPH = 5280.0 / 3600.0
LN2 = math.log(2.0)

# ---------------------------------------------------------------- data


def default_data_path() -> Path:
    """programs/tn2129.toml of the checkout, else of an installed share/hp67."""
    from ..cards.paths import programs_dir
    return programs_dir() / "tn2129.toml"


def load_data(path=None) -> dict:
    """Read programs/tn2129.toml (or ``path``)."""
    p = Path(path) if path is not None else default_data_path()
    with open(p, "rb") as fh:
        return tomllib.load(fh)


def case_names(data=None) -> list[str]:
    data = load_data() if data is None else data
    return list(data["cases"])


def _case_entry(case, data):
    data = load_data() if data is None else data
    key = str(case).removesuffix("mph").strip()
    try:
        return key, data["cases"][key], data
    except KeyError:
        raise KeyError(f"unknown TN 2129 case {case!r}; known: "
                       f"{', '.join(data['cases'])}") from None


def _normalise(p: dict) -> dict:
    out = {k: float(p[k]) for k in PARAM_KEYS if k not in ("gamma", "V_over_b")}
    out["gamma"] = float(p.get("gamma", math.radians(float(p.get("gamma_deg", 0.0)))))
    out["V_over_b"] = float(p.get("V_over_b", 1.0))
    return out


def get_params(case, data=None) -> dict:
    """Parameter dict for a table I case ("140", "200") or a dict.

    mu_b, C_L and the K's are table I's printed values (the paper computed
    with them: its A-E are reproduced to 5e-7 with mu_b = 13.51, not with
    m/(rho S b) = 13.5147). V/b is computed from the speed and span.
    """
    if isinstance(case, dict):
        return _normalise(case)
    _, entry, _ = _case_entry(case, data)
    nd = dict(entry["nondimensional"])
    ap = entry["airplane"]
    nd["gamma"] = math.radians(float(ap.get("gamma_deg", 0.0)))
    nd["V_over_b"] = float(entry["mph"]) * FT_PER_S_PER_MPH / float(ap["b"])
    return _normalise(nd)


def mu_from_mass(m, rho, S, b) -> float:
    """Relative density factor mu_b = m / (rho S b)."""
    return float(m) / (float(rho) * float(S) * float(b))


# ---------------------------------------------------------------- quartic


def quartic(p) -> np.ndarray:
    """Stability quartic coefficients [A, B, C, D, E] (appendix expansions)."""
    p = _normalise(p)
    mu, CL, t = p["mu_b"], p["CL"], math.tan(p["gamma"])
    KX2, KZ2, KXZ = p["KX2"], p["KZ2"], p["KXZ"]
    Clb, Cnb, CYb = p["Clb"], p["Cnb"], p["CYb"]
    Clp, Cnp, CYp = p["Clp"], p["Cnp"], p["CYp"]
    Clr, Cnr, CYr = p["Clr"], p["Cnr"], p["CYr"]
    J = KX2 * KZ2 - KXZ ** 2
    A = 8 * mu ** 3 * J
    B = 2 * mu ** 2 * (2 * CYb * (KXZ ** 2 - KX2 * KZ2) + KXZ * (Clr + Cnp)
                       - KX2 * Cnr - KZ2 * Clp)
    C = (4 * mu ** 2 * (KX2 * Cnb - KXZ * Clb)
         + mu * KX2 * (Cnr * CYb - Cnb * CYr)
         + mu * KZ2 * (Clp * CYb - Clb * CYp)
         + mu * KXZ * (Clb * CYr - Clr * CYb + Cnb * CYp - Cnp * CYb)
         + 0.5 * mu * (Clp * Cnr - Clr * Cnp))
    D = (2 * mu * CL * (t * (KXZ * Clb - KX2 * Cnb) + (KXZ * Cnb - KZ2 * Clb))
         + mu * (Clb * Cnp - Clp * Cnb)
         + 0.25 * (Clr * Cnp * CYb + Clp * Cnb * CYr + Clb * Cnr * CYp
                   - Clb * Cnp * CYr - Clp * Cnr * CYb - Clr * Cnb * CYp))
    E = 0.5 * CL * (t * (Clp * Cnb - Clb * Cnp) + Clb * Cnr - Clr * Cnb)
    return np.array([A, B, C, D, E], dtype=np.float64)


def routh(coeffs) -> float:
    """Routh's discriminant R = BCD - AD^2 - EB^2 (eq. 16)."""
    A, B, C, D, E = (float(x) for x in coeffs)
    return B * C * D - A * D * D - E * B * B


def is_stable(coeffs) -> bool:
    """Paper's criterion: every coefficient of the quartic and R positive."""
    return bool(np.all(np.asarray(coeffs, dtype=np.float64) > 0) and routh(coeffs) > 0)


# --- polynomial matrix of the transformed equations (ascending coefficients)

_P = np.polynomial.polynomial


def _system(p):
    """N(sigma): eq. (2) left-hand sides divided by sigma, ascending polys."""
    mu, CL, t = p["mu_b"], p["CL"], math.tan(p["gamma"])
    h = 0.5
    return [
        [np.array([0.0, -h * p["Clp"], 2 * mu * p["KX2"]]),
         np.array([0.0, -h * p["Clr"], 2 * mu * p["KXZ"]]),
         np.array([-p["Clb"]])],
        [np.array([0.0, -h * p["Cnp"], 2 * mu * p["KXZ"]]),
         np.array([0.0, -h * p["Cnr"], 2 * mu * p["KZ2"]]),
         np.array([-p["Cnb"]])],
        [np.array([-CL, -h * p["CYp"]]),
         np.array([-CL * t, 2 * mu - h * p["CYr"]]),
         np.array([-p["CYb"], 2 * mu])],
    ]


def _det3(M):
    m = _P.polymul
    t = lambda a, b, c: m(m(a, b), c)  # noqa: E731
    pos = _P.polyadd(_P.polyadd(t(M[0][0], M[1][1], M[2][2]), t(M[0][1], M[1][2], M[2][0])),
                     t(M[0][2], M[1][0], M[2][1]))
    neg = _P.polyadd(_P.polyadd(t(M[0][2], M[1][1], M[2][0]), t(M[0][0], M[1][2], M[2][1])),
                     t(M[0][1], M[1][0], M[2][2]))
    return _P.polysub(pos, neg)


def _pad(c, n):
    c = np.asarray(c, dtype=np.float64)
    out = np.zeros(n)
    k = min(n, c.size)
    out[:k] = c[:k]
    return out


def quartic_det(p) -> np.ndarray:
    """[A..E] by expanding det N(sigma) = sigma * Delta numerically (check)."""
    d = _pad(_det3(_system(_normalise(p))), 6)
    return d[1:][::-1].copy()


# ---------------------------------------------------------------- roots


@dataclass
class Roots:
    """Roots of Delta = 0 in the paper's order (see module docstring)."""
    values: np.ndarray            # complex128, shape (4,)
    pattern: str                  # one of PATTERNS

    def __iter__(self):
        return iter(self.values)

    def __getitem__(self, i):
        return self.values[i]

    @property
    def pairs(self) -> list[int]:
        """Indices k of lambda_k with I > 0 that start a conjugate pair."""
        return [k for k in range(4) if self.values[k].imag > 0]


def _polish(coeffs, z, iters=3):
    c = np.asarray(coeffs, dtype=np.complex128)
    dc = np.polyder(c)
    for _ in range(iters):
        d = np.polyval(dc, z)
        if d == 0:
            break
        step = np.polyval(c, z) / d
        if not np.isfinite(step):
            break
        z = z - step
    return z


def roots(coeffs, imag_tol=1e-10) -> Roots:
    """Roots of A s^4 + B s^3 + C s^2 + D s + E = 0, ordered and classified."""
    c = np.asarray(coeffs, dtype=np.float64)
    if c.shape != (5,) or c[0] == 0:
        raise ValueError("need five quartic coefficients with A != 0")
    raw = np.roots(c)
    raw = np.array([_polish(c, z) for z in raw])
    scale = max(1.0, float(np.max(np.abs(raw))))
    real = [float(z.real) for z in raw if abs(z.imag) <= imag_tol * scale]
    cplx = [z for z in raw if abs(z.imag) > imag_tol * scale and z.imag > 0]
    if len(real) + 2 * len(cplx) != 4:  # pathological: treat near-real as real
        real = sorted((float(z.real) for z in raw), key=lambda x: -abs(x))
        cplx = []
    real.sort(key=lambda x: -abs(x))
    cplx = [complex(z.real, abs(z.imag)) for z in cplx]
    if len(cplx) == 0:
        vals = np.array(real, dtype=np.complex128)
        pattern = PATTERNS[0]
    elif len(cplx) == 1:
        z = cplx[0]
        vals = np.array([real[0], real[1], z, z.conjugate()], dtype=np.complex128)
        pattern = PATTERNS[1]
    else:
        z1, z2 = sorted(cplx, key=lambda z: abs(z.imag))
        vals = np.array([z1, z1.conjugate(), z2, z2.conjugate()], dtype=np.complex128)
        pattern = PATTERNS[2]
    return Roots(vals, pattern)


def oscillation(lam, V_over_b) -> dict:
    """Period P, time to half amplitude T_half (s), cycles N_half (eqs 17-19).

    T_half = -ln2 b / (R V); negative T_half means the oscillation grows
    (|T_half| is then the time to double).
    """
    lam = complex(lam)
    re_, im_ = lam.real, abs(lam.imag)
    P = 2 * math.pi / (im_ * V_over_b)
    T = -LN2 / (re_ * V_over_b) if re_ != 0 else math.inf
    N = T / P
    return {"P": P, "T_half": T, "N_half": N,
            "omega_rad_s": im_ * V_over_b, "damping_ratio": -re_ / abs(lam)}


def time_to_half(lam, V_over_b) -> float:
    """Time (s) for a real-root mode to halve: -ln2 / (lambda V/b)."""
    lam = float(np.real(lam))
    return -LN2 / (lam * V_over_b) if lam != 0 else math.inf


# ---------------------------------------------------------------- numerators


def _rhs(p, ic, frc):
    """r_1, r_2, r_3 of eqs (2a)-(2c), ascending polynomials in sigma."""
    mu, h = p["mu_b"], 0.5
    phi0, psi0, beta0, Dphi0, Dpsi0 = ic
    Clc, Cnc, CYc = frc
    r1 = np.array([Clc,
                   -h * p["Clp"] * phi0 - h * p["Clr"] * psi0
                   + 2 * mu * p["KX2"] * Dphi0 + 2 * mu * p["KXZ"] * Dpsi0,
                   2 * mu * p["KX2"] * phi0 + 2 * mu * p["KXZ"] * psi0])
    r2 = np.array([Cnc,
                   -h * p["Cnp"] * phi0 - h * p["Cnr"] * psi0
                   + 2 * mu * p["KXZ"] * Dphi0 + 2 * mu * p["KZ2"] * Dpsi0,
                   2 * mu * p["KXZ"] * phi0 + 2 * mu * p["KZ2"] * psi0])
    r3 = np.array([CYc, -h * p["CYp"] * phi0 + (2 * mu - h * p["CYr"]) * psi0
                   + 2 * mu * beta0])
    return [r1, r2, r3]


def _numerators_asc(p, ic, frc):
    N = _system(p)
    r = _rhs(p, ic, frc)

    def replaced(j):
        return [[r[i] if k == j else N[i][k] for k in range(3)] for i in range(3)]

    a = _pad(_det3(replaced(0)), 6)          # phi_sigma = a / (sigma^2 Delta)
    b = _pad(_det3(replaced(1)), 6)          # psi_sigma = b / (sigma^2 Delta)
    c = _pad(_det3(replaced(2)), 6)[1:]      # beta_sigma = c / (sigma Delta); c(0) == 0 exactly
    return a, b, c


def numerators(p, phi0=0.0, psi0=0.0, beta0=0.0, Dphi0=0.0, Dpsi0=0.0,
               Clc=0.0, Cnc=0.0, CYc=0.0) -> dict:
    """The paper's a0..a5, b0..b5, c0..c4 (eqs 3, 5, 6), a0 multiplying sigma^5.

    Initial rates here are nondimensional: Dphi0 = (D_b phi)_0 = p0 b/V.
    """
    p = _normalise(p)
    a, b, c = _numerators_asc(p, (phi0, psi0, beta0, Dphi0, Dpsi0), (Clc, Cnc, CYc))
    return {"a": a[::-1].copy(), "b": b[::-1].copy(), "c": c[:5][::-1].copy()}


# ---------------------------------------------------------------- response


@dataclass
class Response:
    """Closed-form solution (eqs 13-15) for given initial values and forcing.

    ``coef[var]`` holds the four complex coefficients X_k of exp(lambda_k s_b);
    ``ramp[var]`` and ``const[var]`` the zero-root terms (X5 s_b and X6 for phi,
    psi; C5 for beta; A5', B5' for p, r). p and r coefficients are in rad/s.
    """
    params: dict
    quartic: np.ndarray
    roots: Roots
    inputs: dict
    numerators: dict
    coef: dict = field(default_factory=dict)
    ramp: dict = field(default_factory=dict)
    const: dict = field(default_factory=dict)

    @property
    def V_over_b(self) -> float:
        return self.params["V_over_b"]

    # -- evaluation -------------------------------------------------------
    def _sb(self, t):
        return np.asarray(t, dtype=np.float64) * self.V_over_b

    def _terms_value(self, var, ks, s):
        lam = self.roots.values
        out = np.zeros_like(s)
        for k in ks:
            out = out + (self.coef[var][k] * np.exp(lam[k] * s)).real
        return out

    def _zero_value(self, var, s):
        return self.ramp[var] * s + self.const[var]

    def evaluate(self, t) -> dict:
        """Total response at times t (seconds): dict var -> array."""
        s = self._sb(t)
        return {v: self._terms_value(v, range(4), s) + self._zero_value(v, s)
                for v in VARIABLES}

    __call__ = evaluate

    def mode_groups(self) -> dict:
        """mode name -> (root indices, includes zero-root terms)."""
        pat = self.roots.pattern
        if pat == PATTERNS[1]:
            return {"roll": ([0], False), "spiral": ([1], True), "oscillatory": ([2, 3], False)}
        if pat == PATTERNS[0]:
            g = {f"lambda{k + 1}": ([k], False) for k in range(4)}
            g["zero"] = ([], True)
            return g
        return {"oscillatory_1": ([0, 1], False), "oscillatory_2": ([2, 3], False),
                "zero": ([], True)}

    def modes(self, t) -> dict:
        """Each mode's contribution: dict mode -> dict var -> array."""
        s = self._sb(t)
        out = {}
        for name, (ks, zero) in self.mode_groups().items():
            out[name] = {v: self._terms_value(v, ks, s) + (self._zero_value(v, s) if zero else 0.0 * s)
                         for v in VARIABLES}
        return out

    def integral(self, t) -> dict:
        """Integral from 0 to t (seconds) of each variable (for Duhamel, FOH)."""
        t = np.asarray(t, dtype=np.float64)
        s = t * self.V_over_b
        lam = self.roots.values
        out = {}
        for v in VARIABLES:
            acc = np.zeros_like(t)
            for k in range(4):
                acc = acc + (self.coef[v][k] * np.expm1(lam[k] * s) / (lam[k] * self.V_over_b)).real
            out[v] = acc + self.ramp[v] * s * t / 2.0 + self.const[v] * t
        return out

    # -- paper-style tables ------------------------------------------------
    def terms(self) -> list[dict]:
        """Every term: real roots give X; pairs give R_X, I_X, K = 2|X3|, omega."""
        lam = self.roots.values
        rows = []
        for k in range(4):
            z = lam[k]
            if z.imag < 0:
                continue
            row = {"k": k + 1, "lambda": [float(z.real), float(z.imag)]}
            if z.imag == 0:
                row["kind"] = "real"
                row["X"] = {v: float(self.coef[v][k].real) for v in VARIABLES}
            else:
                row["kind"] = "pair"
                row["R_X"] = {v: float(self.coef[v][k].real) for v in VARIABLES}
                row["I_X"] = {v: float(self.coef[v][k].imag) for v in VARIABLES}
                row["K"] = {v: float(2 * abs(self.coef[v][k])) for v in VARIABLES}
                row["omega"] = {v: float(np.angle(self.coef[v][k])) for v in VARIABLES}
            rows.append(row)
        rows.append({"k": 0, "kind": "zero",
                     "ramp": {v: float(self.ramp[v]) for v in VARIABLES},
                     "const": {v: float(self.const[v]) for v in VARIABLES}})
        return rows

    def table(self) -> dict:
        """Table II layout: var -> {roll, osc, spiral, ramp, const}.

        phi: A1, K_A, A2, A5, A6;  psi: B1, K_B, B2, B5, B6;
        beta: C1, K_C, C2, -, C5;  p: A1', K_A sqrt(R1^2+I1^2), A2', -, A5';
        r: B1', K_B sqrt(R1^2+I1^2), B2', -, B5'  (p, r rows in rad/s).
        Only for the pattern of the paper's airplane (two real + a pair);
        other patterns get a generic per-root layout.
        """
        if self.roots.pattern != PATTERNS[1]:
            out = {}
            for v in VARIABLES:
                row = {}
                for k in range(4):
                    z = self.roots.values[k]
                    if z.imag == 0:
                        row[f"lambda{k + 1}"] = float(self.coef[v][k].real)
                    elif z.imag > 0:
                        row[f"K{k + 1}{k + 2}"] = float(2 * abs(self.coef[v][k]))
                        row[f"omega{k + 1}{k + 2}"] = float(np.angle(self.coef[v][k]))
                row["ramp"], row["const"] = float(self.ramp[v]), float(self.const[v])
                out[v] = row
            return out
        out = {}
        for v in VARIABLES:
            row = {"roll": float(self.coef[v][0].real),
                   "osc": float(2 * abs(self.coef[v][2])),
                   "spiral": float(self.coef[v][1].real),
                   "omega": float(np.angle(self.coef[v][2]))}
            if v in ("phi", "psi"):
                row["ramp"] = float(self.ramp[v])
            row["const"] = float(self.const[v])
            out[v] = row
        return out


def _horner(c_asc, z):
    return _P.polyval(z, c_asc)


def response(p, phi0=0.0, psi0=0.0, beta0=0.0, p0=0.0, r0=0.0,
             Clc=0.0, Cnc=0.0, CYc=0.0) -> Response:
    """Amplitude coefficients of the free + forced motion (eqs 7-15).

    phi0, psi0, beta0 in rad; p0, r0 in rad/s; forcing as coefficients.
    The nonzero roots must be distinct and E != 0 (the paper's assumptions).
    """
    p = _normalise(p)
    Vb = p["V_over_b"]
    q = quartic(p)
    rts = roots(q)
    lam = rts.values
    gaps = np.abs(lam[:, None] - lam[None, :]) + np.eye(4) * 1e300
    if gaps.min() <= 1e-12 * max(1.0, float(np.max(np.abs(lam)))):
        raise ValueError("repeated roots: the partial-fraction expansion of TN 2129 needs distinct roots")
    A, B, C, D, E = q
    if E == 0:
        raise ValueError("E = 0: extra zero root, not covered by TN 2129's formulas")
    ic = (phi0, psi0, beta0, p0 / Vb, r0 / Vb)
    a, b, c = _numerators_asc(p, ic, (Clc, Cnc, CYc))
    dq = np.array([D, 2 * C, 3 * B, 4 * A])          # Delta'(sigma), ascending
    dprime = _horner(dq, lam)
    resp = Response(params=p, quartic=q, roots=rts,
                    inputs=dict(phi0=phi0, psi0=psi0, beta0=beta0, p0=p0, r0=r0,
                                Clc=Clc, Cnc=Cnc, CYc=CYc),
                    numerators={"a": a[::-1].copy(), "b": b[::-1].copy(), "c": c[:5][::-1].copy()})
    # residues at lambda_k of a/(sigma^2 Delta), b/(sigma^2 Delta), c/(sigma Delta)
    X_phi = _horner(a, lam) / (lam ** 2 * dprime)
    X_psi = _horner(b, lam) / (lam ** 2 * dprime)
    X_beta = _horner(c, lam) / (lam * dprime)
    resp.coef = {"phi": X_phi, "psi": X_psi, "beta": X_beta,
                 "p": lam * X_phi * Vb, "r": lam * X_psi * Vb}
    # double zero root: d/dsigma [num e^{sigma s}/Delta] at 0 -> X5 s + X6
    A5, A6 = a[0] / E, (a[1] - a[0] * D / E) / E
    B5, B6 = b[0] / E, (b[1] - b[0] * D / E) / E
    C5 = c[0] / E
    resp.ramp = {"phi": A5, "psi": B5, "beta": 0.0, "p": 0.0, "r": 0.0}
    resp.const = {"phi": A6, "psi": B6, "beta": C5, "p": A5 * Vb, "r": B5 * Vb}
    return resp


# ---------------------------------------------------------------- Duhamel


def _grid(t):
    t = np.asarray(t, dtype=np.float64)
    if t.ndim != 1 or t.size < 2 or t[0] != 0.0:
        raise ValueError("t must be a 1-D grid starting at 0")
    dt = np.diff(t)
    if not np.allclose(dt, dt[0], rtol=1e-9, atol=0.0):
        raise ValueError("duhamel needs a uniform time grid")
    return t


def duhamel(p, t, Clc=None, Cnc=None, CYc=None, method="foh",
            phi0=0.0, psi0=0.0, beta0=0.0, p0=0.0, r0=0.0) -> dict:
    """Response to arbitrary forcing time series by Duhamel's integral.

    Each forcing is an array sampled on the uniform grid ``t`` (seconds,
    t[0] = 0), a scalar (constant), or None. The unit-step responses of the
    closed-form solution are superposed:
      method="zoh": forcing held constant between samples (staircase),
        x(t_n) = sum_k [f_k - f_{k-1}] S(t_n - t_k)            (exact for it);
      method="foh": forcing linear between samples,
        x(t_n) = f_0 S(t_n) + sum_k [m_k - m_{k-1}] R(t_n - t_k),
        R(t) = int_0^t S, m_k the slope on [t_k, t_{k+1}]        (exact for it).
    A free motion from the given initial values is added.
    """
    p = _normalise(p)
    t = _grid(t)
    n = t.size
    out = response(p, phi0=phi0, psi0=psi0, beta0=beta0, p0=p0, r0=r0).evaluate(t)
    unit = {"Clc": dict(Clc=1.0), "Cnc": dict(Cnc=1.0), "CYc": dict(CYc=1.0)}
    for name, f in (("Clc", Clc), ("Cnc", Cnc), ("CYc", CYc)):
        if f is None:
            continue
        f = np.broadcast_to(np.asarray(f, dtype=np.float64), t.shape).copy()
        if not np.any(f):
            continue
        step = response(p, **unit[name])
        if method == "zoh":
            S = step.evaluate(t)
            df = np.diff(f, prepend=0.0)
            for v in VARIABLES:
                out[v] = out[v] + np.convolve(df, S[v])[:n]
        elif method == "foh":
            S = step.evaluate(t)
            Rr = step.integral(t)
            m = np.diff(f) / np.diff(t)                 # slopes on each interval
            dm = np.diff(np.concatenate(([0.0], m)))    # slope changes at t_0..t_{n-2}
            for v in VARIABLES:
                out[v] = out[v] + f[0] * S[v] + np.convolve(dm, Rr[v])[:n]
        else:
            raise ValueError("method must be 'zoh' or 'foh'")
    return out


# ---------------------------------------------------------------- RK4


def _as_func(f):
    if callable(f):
        return f
    val = float(f)
    return lambda t: val


def rk4(p, t, phi0=0.0, psi0=0.0, beta0=0.0, p0=0.0, r0=0.0,
        Clc=0.0, Cnc=0.0, CYc=0.0, substeps=8) -> dict:
    """Integrate equations (1) directly with classical RK4 (independent check).

    State (phi, psi, beta, D_b phi, D_b psi) in nondimensional time; t in
    seconds; forcing constants or callables f(t_seconds). Returns dict var ->
    array with p, r in rad/s.
    """
    p = _normalise(p)
    t = np.asarray(t, dtype=np.float64)
    Vb, mu, CL, tg = p["V_over_b"], p["mu_b"], p["CL"], math.tan(p["gamma"])
    M = 2 * mu * np.array([[p["KX2"], p["KXZ"]], [p["KXZ"], p["KZ2"]]])
    Minv = np.linalg.inv(M)
    fl, fn, fy = _as_func(Clc), _as_func(Cnc), _as_func(CYc)

    def f(s, y):
        phi, psi, beta, P_, R_ = y
        tt = s / Vb
        rl = 0.5 * p["Clp"] * P_ + 0.5 * p["Clr"] * R_ + p["Clb"] * beta + fl(tt)
        rn = 0.5 * p["Cnp"] * P_ + 0.5 * p["Cnr"] * R_ + p["Cnb"] * beta + fn(tt)
        dP, dR = Minv @ np.array([rl, rn])
        dbeta = (0.5 * p["CYp"] * P_ + CL * phi - 2 * mu * R_ + CL * tg * psi
                 + 0.5 * p["CYr"] * R_ + p["CYb"] * beta + fy(tt)) / (2 * mu)
        return np.array([P_, R_, dbeta, dP, dR])

    y = np.array([phi0, psi0, beta0, p0 / Vb, r0 / Vb], dtype=np.float64)
    s_grid = t * Vb
    Y = np.empty((t.size, 5))
    Y[0] = y
    for i in range(1, t.size):
        s0, s1 = s_grid[i - 1], s_grid[i]
        h = (s1 - s0) / substeps
        s = s0
        for _ in range(substeps):
            k1 = f(s, y)
            k2 = f(s + h / 2, y + h / 2 * k1)
            k3 = f(s + h / 2, y + h / 2 * k2)
            k4 = f(s + h, y + h * k3)
            y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            s += h
        Y[i] = y
    return {"phi": Y[:, 0], "psi": Y[:, 1], "beta": Y[:, 2],
            "p": Y[:, 3] * Vb, "r": Y[:, 4] * Vb}


# ---------------------------------------------------------------- figures


def _standard_inputs(data) -> dict:
    return {k: float(v) for k, v in data.get("table2_inputs", {}).items()}


def figure_data(case, data=None, n=401) -> dict:
    """Figures 3-8 for one case: {number: {title, inputs, t, total, modes}}.

    ``t`` in seconds from 0 to the figure's t_end; ``total`` and each mode's
    contribution are dicts var -> array (phi, psi, beta rad; p, r rad/s).
    """
    key, entry, data = _case_entry(case, data)
    p = get_params(key, data)
    figs = {}
    for fig in data["figure"]:
        inputs = {k: float(v) for k, v in fig["inputs"].items()}
        t = np.linspace(0.0, float(fig.get("t_end", 8.0)), n)
        resp = response(p, **inputs)
        figs[int(fig["number"])] = {
            "number": int(fig["number"]), "title": fig["title"], "case": key,
            "inputs": inputs, "t": t, "total": resp.evaluate(t), "modes": resp.modes(t),
        }
    return figs


class PlotUnavailable(ImportError):
    """matplotlib is not installed."""


_UNITS = {"phi0": " rad", "psi0": " rad", "beta0": " rad", "p0": " rad/s", "r0": " rad/s"}
_LABELS = {"phi": r"$\phi$, rad", "psi": r"$\psi$, rad", "beta": r"$\beta$, rad",
           "p": "p, rad/s", "r": "r, rad/s"}


def plot_figures(directory, data=None) -> list[Path]:
    """Write PNGs of figures 3-8 for every case; needs matplotlib (hp67[plot])."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:  # pragma: no cover - depends on environment
        raise PlotUnavailable("plot_figures needs matplotlib: install hp67[plot] "
                              "(pip install 'hp67[plot]')") from exc
    data = load_data() if data is None else data
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for key in case_names(data):
        for num, fig in figure_data(key, data).items():
            f, axes = plt.subplots(len(VARIABLES), 1, figsize=(7, 10), sharex=True,
                                   constrained_layout=True)
            for ax, v in zip(axes, VARIABLES, strict=True):
                ax.plot(fig["t"], fig["total"][v], "k-", label="total")
                for mode, vals in fig["modes"].items():
                    ax.plot(fig["t"], vals[v], "--", label=mode)
                ax.set_ylabel(_LABELS[v])
                ax.grid(True, alpha=0.3)
            axes[0].legend(fontsize="small", loc="best")
            axes[-1].set_xlabel("time t, s")
            inp = ", ".join(f"{k} = {v:g}{_UNITS.get(k, '')}" for k, v in fig["inputs"].items())
            f.suptitle(f"TN 2129 figure {num}, {key} mph: {fig['title']} ({inp})", fontsize="small")
            out = directory / f"tn2129_{key}mph_fig{num}.png"
            f.savefig(out, dpi=100)
            plt.close(f)
            written.append(out)
    return written


# ---------------------------------------------------------------- report


def _c(z):
    z = complex(z)
    return [z.real, z.imag]


def report(case, data=None) -> dict:
    """Everything computed for a table I case, as plain JSON-able values."""
    key, entry, data = _case_entry(case, data)
    p = get_params(key, data)
    ap = entry["airplane"]
    q = quartic(p)
    rts = roots(q)
    Vb = p["V_over_b"]
    osc = []
    for k in rts.pairs:
        d = oscillation(rts.values[k], Vb)
        d["roots"] = f"lambda{k + 1},{k + 2}"
        osc.append(d)
    real_modes = [{"root": f"lambda{k + 1}", "lambda": float(rts.values[k].real),
                   "T_half": time_to_half(rts.values[k], Vb)}
                  for k in range(4) if rts.values[k].imag == 0]
    amplitudes = {}
    std = _standard_inputs(data)
    for name in (*INITIAL, *FORCING):
        if name not in std:
            continue
        r = response(p, **{name: std[name]})
        amplitudes[name] = {"input": {name: std[name]}, "table": r.table(),
                            "numerators": {k: v.tolist() for k, v in r.numerators.items()}}
    return {
        "paper": "NACA TN 2129 (Murray & Grant, 1950)",
        "case": key,
        "mph": float(entry["mph"]),
        "V_ft_s": float(entry["mph"]) * FT_PER_S_PER_MPH,
        "V_over_b": Vb,
        "mu_b": p["mu_b"],
        "mu_b_from_mass": mu_from_mass(float(ap["W"]) / float(ap.get("g", 32.2)),
                                       ap["rho"], ap["S"], ap["b"]),
        "params": p,
        "quartic": dict(zip("ABCDE", (float(x) for x in q), strict=True)),
        "routh": routh(q),
        "stable": is_stable(q),
        "pattern": rts.pattern,
        "roots": [_c(z) for z in rts.values],
        "oscillations": osc,
        "real_modes": real_modes,
        "amplitudes": amplitudes,
        "conventions": {
            "time": "s_b = t V/b (nondimensional); roots per unit s_b",
            "angles": "phi, psi, beta in radians",
            "rates": "p, r in rad/s; (D_b phi)_0 = p0 b/V, (D_b psi)_0 = r0 b/V",
            "table": "p, r rows = (V/b) x paper eq.(10)-(11) coefficients",
        },
    }
