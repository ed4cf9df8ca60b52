"""Flight-condition input: a FLIGHT.toml of named inputs for programs 1 and 2.

A flight is a plain ``dict``: ``"kind"`` (``"longitudinal"``, ``"lateral"`` or
``"both"``), an optional ``"title"``, and one float per input, named with the
paper's symbols (``U_ss``, ``gamma_ss``, ``C_m_alphadot`` ...).  Units are SI,
axes are stability axes and the stability derivatives are in TM-78678's
dimensional form (per rad, or per rad/s for the rate derivatives), exactly as
programs 1 and 2 take them.

A FLIGHT.toml is flat::

    kind = "longitudinal"
    title = "Appendix G check case"      # optional
    U_ss = 77.12                         # m/s
    gamma_ss = -0.052359878              # rad
    ...

Loading is strict: every input of the kind must be there, nothing else may
be, every value must be a finite number, and the few physical limits below
hold.  Any breach raises :class:`FlightInputError` naming the field.

:func:`registers_for_program1` and :func:`registers_for_program2` place a
flight in the registers as the storage maps of appendixes A and B (and the
check cases of appendix G) do, as value strings for the emulator.
"""

from __future__ import annotations

import math
import re
import tomllib
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path

from ..core.errors import InputError

__all__ = [
    "FlightInputError",
    "FIELDS",
    "KINDS",
    "LATERAL_GAMMA_LIMIT",
    "fields_for",
    "load_flight",
    "loads_flight",
    "validate_flight",
    "default_longitudinal",
    "default_lateral",
    "template",
    "registers_for_program1",
    "registers_for_program2",
    "value_string",
]

KINDS = ("longitudinal", "lateral", "both")

#: gamma_ss range in which the lateral equations are valid (TM-78678, text after eq. (6)).
LATERAL_GAMMA_LIMIT = 0.17453


class FlightInputError(InputError):
    """A bad FLIGHT.toml or flight dict: ``field`` names the input at fault.

    ``field`` is None for a problem with the file as a whole (not found, not
    TOML).  ``str()`` gives one line: ``FILE:LINE: field: message``.
    """

    def __init__(self, field: str | None, message: str, *, file: str | None = None,
                 line: int | None = None):
        self.field = field
        self.detail = message
        text = f"{field}: {message}" if field else message
        super().__init__(text, file=file, line=line)


# name: (unit, meaning, program-1 register, program-2 register, constraint)
# constraint: "positive", "nonzero" or "" (any finite number).
FIELDS: dict[str, tuple[str, str, str | None, str | None, str]] = {
    # flight condition
    "U_ss": ("m/s", "steady-state velocity", "R6", "R1", "positive"),
    "gamma_ss": ("rad", "steady-state flight-path angle", "R7", "C", ""),
    "sigma_u": ("-", "wind-shear parameter U_ss u_w' / g", "R8", "R6", ""),
    "sigma_w": ("-", "updraft-gradient parameter U_ss w_w' / g", "R9", "R7", ""),
    "g": ("m/s^2", "acceleration of gravity", "R5", "R0", "positive"),
    "rho": ("kg/m^3", "atmospheric density", "R2", "R2", "positive"),
    # airplane
    "m": ("kg", "mass", "R1", "A", "positive"),
    "S": ("m^2", "wing area", "B", "R3", "positive"),
    "cbar": ("m", "mean aerodynamic chord", "A", None, "positive"),
    "b": ("m", "wing span", None, "R4", "positive"),
    "A": ("-", "aspect ratio", "C", None, "positive"),
    "k_X": ("m", "radius of gyration about X (I_X = m k_X^2)", None, "R5", "positive"),
    "k_Y": ("m", "radius of gyration about Y (I_Y = m k_Y^2)", "R0", None, "positive"),
    "k_Z": ("m", "radius of gyration about Z (I_Z = m k_Z^2)", None, "R9", "positive"),
    "k_XZ": ("m", "product radius of gyration, I_XZ = m k_XZ^2 with the sign of k_XZ "
                  "(negative when k_XZ is imaginary)", None, "R8", ""),
    # longitudinal derivatives (program 1)
    "C_T_U": ("1/(m/s)", "dC_T/du: F_Tu = C_T_U rho S U_ss^2 / 2", "R3", None, ""),
    "C_D_alpha": ("1/rad", "dC_D/dalpha", "S0", None, ""),
    "C_L_alpha": ("1/rad", "dC_L/dalpha", "S1", None, "nonzero"),
    "C_L_thetadot": ("1/(rad/s)", "dC_L/dthetadot", "S2", None, ""),
    "C_L_alphadot": ("1/(rad/s)", "dC_L/dalphadot", "S3", None, ""),
    "C_D_0": ("-", "drag coefficient at C_L = 0", "S4", None, ""),
    "C_m_alpha": ("1/rad", "dC_m/dalpha", "R4", None, ""),
    "C_m_alphadot": ("1/(rad/s)", "dC_m/dalphadot", "S7", None, ""),
    "C_m_thetadot": ("1/(rad/s)", "dC_m/dthetadot", "S8", None, ""),
    "C_m_0": ("-", "pitching-moment coefficient at zero angle of attack", "S9", None, ""),
    "C_L_0": ("-", "lift coefficient at zero angle of attack", "D", None, ""),
    # lateral derivatives (program 2)
    "C_n_r": ("1/(rad/s)", "dC_n/dr", None, "S0", ""),
    "C_n_beta": ("1/rad", "dC_n/dbeta", None, "S1", ""),
    "C_n_p": ("1/(rad/s)", "dC_n/dp", None, "S2", ""),
    "C_n_betadot": ("1/(rad/s)", "dC_n/dbetadot", None, "S3", ""),
    "C_l_beta": ("1/rad", "dC_l/dbeta", None, "S4", ""),
    "C_l_p": ("1/(rad/s)", "dC_l/dp", None, "S5", ""),
    "C_l_r": ("1/(rad/s)", "dC_l/dr", None, "S6", ""),
    "C_l_betadot": ("1/(rad/s)", "dC_l/dbetadot", None, "S7", ""),
    "C_Y_beta": ("1/rad", "dC_Y/dbeta", None, "S8", ""),
    "C_Y_betadot": ("1/(rad/s)", "dC_Y/dbetadot", None, "S9", ""),
    "C_Y_r": ("1/(rad/s)", "dC_Y/dr", None, "B", ""),
    "C_Y_p": ("1/(rad/s)", "dC_Y/dp", None, "D", ""),
}

# Registers each program takes as constants (storage maps, appendix G).
_CONSTANTS_PROGRAM1 = {"S5": "0.0", "S6": "0.0", "E": "0.0", "I": "20"}
_CONSTANTS_PROGRAM2 = {"E": "0.0", "I": "24"}

_REGISTER_ORDER = [f"R{n}" for n in range(10)] + [f"S{n}" for n in range(10)] + list("ABCDE") + ["I"]

def _check_inputs(program: int) -> dict[str, float]:
    """Appendix G check-case inputs of program 1 or 2, by the paper's symbols.

    Read from ``programs/programN.toml`` (the single copy of the check cases)
    through the storage map in :data:`FIELDS`.
    """
    import tomllib

    from ..cards.paths import programs_dir

    with open(programs_dir() / f"program{program}.toml", "rb") as fh:
        inputs = tomllib.load(fh)["check"][0]["inputs"]
    col = 2 if program == 1 else 3
    return {name: float(inputs[f[col]]) for name, f in FIELDS.items() if f[col] is not None}


def fields_for(kind: str) -> list[str]:
    """The input names a flight of ``kind`` must have, in FIELDS order."""
    if kind not in KINDS:
        raise FlightInputError("kind", f"must be one of {', '.join(repr(k) for k in KINDS)}, not {kind!r}")
    want1 = kind in ("longitudinal", "both")
    want2 = kind in ("lateral", "both")
    return [n for n, f in FIELDS.items() if (want1 and f[2]) or (want2 and f[3])]


def _line_of(text: str | None, key: str) -> int | None:
    if not text:
        return None
    pat = re.compile(rf"^\s*{re.escape(key)}\s*=", re.MULTILINE)
    m = pat.search(text)
    return text.count("\n", 0, m.start()) + 1 if m else None


def validate_flight(data: dict, *, file: str | None = None, text: str | None = None) -> dict:
    """Check a raw flight mapping strictly and return a clean flight dict.

    ``data`` is what a FLIGHT.toml parses to (or any dict of the same shape).
    Raises :class:`FlightInputError` at the first problem.
    """

    def err(field, message):
        return FlightInputError(field, message, file=file, line=_line_of(text, field) if field else None)

    if not isinstance(data, dict):
        raise err(None, "a flight must be a table of named inputs")
    if "kind" not in data:
        raise err("kind", 'missing: say kind = "longitudinal", "lateral" or "both"')
    kind = data["kind"]
    if kind not in KINDS:
        raise err("kind", f"must be one of {', '.join(repr(k) for k in KINDS)}, not {kind!r}")
    out: dict = {"kind": kind}
    if "title" in data:
        if not isinstance(data["title"], str):
            raise err("title", "must be a string")
        out["title"] = data["title"]
    need = fields_for(kind)
    for key in data:
        if key in ("kind", "title"):
            continue
        if key not in FIELDS:
            raise err(key, "unknown field (see hp67.studies.flight.FIELDS for the inputs' names)")
        if key not in need:
            raise err(key, f"not an input of a {kind} flight (programs 1 and 2 take it for kind "
                           f"{'lateral' if kind == 'longitudinal' else 'longitudinal'} or both)")
    for key in need:
        if key not in data:
            unit, meaning = FIELDS[key][0], FIELDS[key][1]
            raise err(key, f"missing ({meaning}, {unit})")
        v = data[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise err(key, f"must be a number, not {type(v).__name__} {v!r}")
        v = float(v)
        if not math.isfinite(v):
            raise err(key, f"must be a finite number, not {v!r}")
        rule = FIELDS[key][4]
        if rule == "positive" and not v > 0.0:
            raise err(key, f"must be positive, not {v!r}")
        if rule == "nonzero" and v == 0.0:
            raise err(key, "must not be zero (it divides the trim lift, eq. (5c))")
        out[key] = v
    if kind in ("lateral", "both"):
        gam = out["gamma_ss"]
        if not -LATERAL_GAMMA_LIMIT <= gam <= LATERAL_GAMMA_LIMIT:
            raise err("gamma_ss", f"{gam!r} rad is outside -{LATERAL_GAMMA_LIMIT}..{LATERAL_GAMMA_LIMIT}, "
                                  "where the lateral equations are valid (TM-78678, after eq. (6))")
    return out


def loads_flight(text: str, *, file: str = "<string>") -> dict:
    """Parse FLIGHT.toml text strictly; see :func:`load_flight`."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise FlightInputError(None, f"not valid TOML: {e}", file=file) from None
    for key, v in data.items():
        if isinstance(v, dict):
            raise FlightInputError(key, "tables are not used: write every input as key = number "
                                        "at the top level", file=file, line=_line_of(text, f"[{key}]"))
    return validate_flight(data, file=file, text=text)


def load_flight(path: str | Path) -> dict:
    """Load a FLIGHT.toml strictly and return the flight dict.

    Raises :class:`FlightInputError` for a missing file, bad TOML, a missing
    or unknown field, a non-numeric or non-finite value, a non-positive mass,
    density, area, length, speed or g, C_L_alpha = 0, or (for a lateral flight)
    gamma_ss outside -0.17453..0.17453 rad.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as e:
        raise FlightInputError(None, f"cannot read flight file: {e.strerror or e}", file=str(p)) from None
    except UnicodeDecodeError:
        raise FlightInputError(None, "flight file is not UTF-8 text", file=str(p)) from None
    return loads_flight(text, file=str(p))


def default_longitudinal() -> dict:
    """The airplane and flight of appendix G's program 1 check case."""
    return {"kind": "longitudinal", "title": "TM-78678 appendix G, check case for program 1",
            **_check_inputs(1)}


def default_lateral() -> dict:
    """The airplane and flight of appendix G's program 2 check case."""
    return {"kind": "lateral", "title": "TM-78678 appendix G, check case for program 2",
            **_check_inputs(2)}


def _default_both() -> dict:
    d = {"kind": "both", "title": "TM-78678 appendix G check-case airplane (sigma_w of the program 2 case)"}
    d.update(_check_inputs(1))
    d.update(_check_inputs(2))
    return d


_GROUPS = [
    ("Flight condition", ["U_ss", "gamma_ss", "sigma_u", "sigma_w", "g", "rho"]),
    ("Airplane", ["m", "S", "cbar", "b", "A", "k_X", "k_Y", "k_Z", "k_XZ"]),
    ("Longitudinal derivatives (program 1)",
     ["C_L_0", "C_L_alpha", "C_L_alphadot", "C_L_thetadot", "C_D_0", "C_D_alpha", "C_T_U",
      "C_m_0", "C_m_alpha", "C_m_alphadot", "C_m_thetadot"]),
    ("Lateral derivatives (program 2)",
     ["C_Y_beta", "C_Y_betadot", "C_Y_p", "C_Y_r", "C_l_beta", "C_l_betadot", "C_l_p", "C_l_r",
      "C_n_beta", "C_n_betadot", "C_n_p", "C_n_r"]),
]


def template(kind: str) -> str:
    """A commented FLIGHT.toml for ``kind``, filled with appendix G's check case.

    Loading it gives :func:`default_longitudinal` / :func:`default_lateral`
    (for ``"both"``: the same airplane, with sigma_w = -0.5 of the lateral case).
    """
    need = fields_for(kind)
    d = {"longitudinal": default_longitudinal, "lateral": default_lateral, "both": _default_both}[kind]()
    lines = [
        "# FLIGHT.toml: one flight condition of one airplane, for TM-78678 programs 1-5.",
        "# SI units, stability axes, stability derivatives in the paper's dimensional",
        "# form (per rad; per rad/s for the rate derivatives).  Every input below is",
        "# required and no other key is allowed.  The values are appendix G's check case.",
        "",
        f'kind = "{kind}"            # "longitudinal" (program 1), "lateral" (program 2) or "both"',
        f'title = "{d["title"]}"',
    ]
    if kind in ("lateral", "both"):
        lines.append(f"# lateral: gamma_ss must lie in -{LATERAL_GAMMA_LIMIT}..{LATERAL_GAMMA_LIMIT} rad.")
    for heading, names in _GROUPS:
        names = [n for n in names if n in need]
        if not names:
            continue
        lines += ["", f"# --- {heading}"]
        for n in names:
            unit, meaning, r1, r2, _ = FIELDS[n]
            regs = []
            if r1 and kind in ("longitudinal", "both"):
                regs.append(f"program 1 {r1}")
            if r2 and kind in ("lateral", "both"):
                regs.append(f"program 2 {r2}")
            val = value_string(d[n], digits=17)
            lines.append(f"{n} = {val}".ljust(28) + f"# {unit}; {meaning} [{', '.join(regs)}]")
    return "\n".join(lines) + "\n"


def value_string(x: float, digits: int = 10) -> str:
    """A decimal string for ``x``: its shortest repr, rounded to ``digits``
    significant digits half away from zero (10: what an HP-67 register holds),
    in positional notation unless the exponent is beyond +-10."""
    if x == 0.0:
        return "0.0"
    d = Decimal(repr(float(x)))
    if len(d.as_tuple().digits) > digits:
        q = Decimal(1).scaleb(d.adjusted() - digits + 1)
        d = d.quantize(q, rounding=ROUND_HALF_UP)
    if -10 <= d.adjusted() < 10:
        s = format(d, "f")
        if "." in s:
            s = s.rstrip("0")
            if s.endswith("."):
                s += "0"
        else:
            s += ".0"
        return s
    return format(d.normalize(), "E")


def _registers(flight: dict, program: int) -> dict[str, str]:
    col = 2 if program == 1 else 3
    kind = "longitudinal" if program == 1 else "lateral"
    regs: dict[str, str] = {}
    for name, f in FIELDS.items():
        reg = f[col]
        if reg is None:
            continue
        if name not in flight:
            raise FlightInputError(name, f"missing: program {program} ({kind}) needs it in {reg}")
        v = flight[name]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(float(v)):
            raise FlightInputError(name, f"must be a finite number, not {v!r}")
        regs[reg] = value_string(float(v))
    if program == 2 and not -LATERAL_GAMMA_LIMIT <= float(flight["gamma_ss"]) <= LATERAL_GAMMA_LIMIT:
        raise FlightInputError("gamma_ss", f"{flight['gamma_ss']!r} rad is outside -{LATERAL_GAMMA_LIMIT}.."
                                           f"{LATERAL_GAMMA_LIMIT}, where the lateral equations are valid "
                                           "(TM-78678, after eq. (6))")
    regs.update(_CONSTANTS_PROGRAM1 if program == 1 else _CONSTANTS_PROGRAM2)
    return {r: regs[r] for r in _REGISTER_ORDER if r in regs}


def registers_for_program1(flight: dict) -> dict[str, str]:
    """Register -> value string for program 1 (appendix A storage map).

    R0 k_Y, R1 m, R2 rho, R3 C_T_U, R4 C_m_alpha, R5 g, R6 U_ss, R7 gamma_ss,
    R8 sigma_u, R9 sigma_w, S0 C_D_alpha, S1 C_L_alpha, S2 C_L_thetadot,
    S3 C_L_alphadot, S4 C_D_0, S5 0.0, S6 0.0, S7 C_m_alphadot, S8 C_m_thetadot,
    S9 C_m_0, A cbar, B S, C A, D C_L_0, E 0.0, I 20.
    """
    return _registers(flight, 1)


def registers_for_program2(flight: dict) -> dict[str, str]:
    """Register -> value string for program 2 (appendix B storage map).

    R0 g, R1 U_ss, R2 rho, R3 S, R4 b, R5 k_X, R6 sigma_u, R7 sigma_w, R8 k_XZ,
    R9 k_Z, S0 C_n_r, S1 C_n_beta, S2 C_n_p, S3 C_n_betadot, S4 C_l_beta,
    S5 C_l_p, S6 C_l_r, S7 C_l_betadot, S8 C_Y_beta, S9 C_Y_betadot, A m,
    B C_Y_r, C gamma_ss, D C_Y_p, E 0.0, I 24.
    """
    return _registers(flight, 2)
