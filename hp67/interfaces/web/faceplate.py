"""The HP-67 keyboard as data: each physical key, its face and its f, g, h labels.

Gold f labels are printed above a key, blue g labels below it, black h
labels on the key's front (the HP-67's layout; tests/vectors/README.md has
the table these come from).
"""

from __future__ import annotations

from dataclasses import dataclass

from . import bridge as hp


@dataclass(frozen=True)
class Key:
    token: str  # the physical key token of the vectors
    face: str
    f: str = ""
    g: str = ""
    h: str = ""
    kind: str = "black"  # black, gold, blue, prefix-h, digit, wide
    note: str = ""  # the default function of A-E (empty program memory)

    @property
    def aria(self) -> str:
        parts = [f"key {self.face}"]
        for pre, label in (("f", self.f), ("g", self.g), ("h", self.h)):
            if label:
                parts.append(f"{pre} {label}")
        if self.note:
            parts.append(f"default {self.note}")
        return ", ".join(parts)


def _row(*keys: Key) -> tuple[Key, ...]:
    return keys


ROWS: tuple[tuple[Key, ...], ...] = (
    _row(*(Key(c, c, f=c.lower(), note=n) for c, n in zip("ABCDE", ("1/x", "√x", "yˣ", "R↓", "x≷y")))),
    _row(Key("SIGMA+", "Σ+", "x̄", "s", "Σ−"), Key("GTO", "GTO", "GSB", "GSB f", "RTN"),
         Key("DSP", "DSP", "FIX", "SCI", "ENG"), Key("(i)", "(i)", "RND", "", "x≷I"),
         Key("SST", "SST", "LBL", "LBL f", "BST")),
    _row(Key("f", "f", kind="gold"), Key("g", "g", kind="blue"),
         Key("STO", "STO", "DSZ", "DSZ (i)", "ST I"), Key("RCL", "RCL", "ISZ", "ISZ (i)", "RC I"),
         Key("h", "h", kind="prefix-h")),
    _row(Key("ENTER", "ENTER↑", "W/DATA", "MERGE", "DEG", kind="wide"),
         Key("CHS", "CHS", "P≷S", "", "RAD"), Key("EEX", "EEX", "CL REG", "", "GRD"),
         Key("CLX", "CLx", "CL PRGM", "", "DEL")),
    _row(Key("-", "−", "x=0", "x=y", "SF", kind="op"), Key("7", "7", "LN", "eˣ", "x≷y", kind="digit"),
         Key("8", "8", "LOG", "10ˣ", "R↓", kind="digit"), Key("9", "9", "√x", "x²", "R↑", kind="digit")),
    _row(Key("+", "+", "x≠0", "x≠y", "CF", kind="op"), Key("4", "4", "SIN", "SIN⁻¹", "1/x", kind="digit"),
         Key("5", "5", "COS", "COS⁻¹", "yˣ", kind="digit"),
         Key("6", "6", "TAN", "TAN⁻¹", "ABS", kind="digit")),
    _row(Key("*", "×", "x<0", "x≤y", "F?", kind="op"), Key("1", "1", "→R", "→P", "PAUSE", kind="digit"),
         Key("2", "2", "→D", "→R", "π", kind="digit"), Key("3", "3", "→H", "→H.MS", "REG", kind="digit")),
    _row(Key("/", "÷", "x>0", "x>y", "N!", kind="op"), Key("0", "0", "%", "%CH", "LST X", kind="digit"),
         Key(".", "•", "INT", "FRAC", "H.MS+", kind="digit"),
         Key("R/S", "R/S", "-x-", "STK", "SPACE", kind="op")),
)

KEYS: tuple[Key, ...] = tuple(k for row in ROWS for k in row)
assert sorted(k.token for k in KEYS) == sorted(hp.KEY_CODES), "the faceplate must hold the 35 keys"


def keyboard_map() -> dict[str, list[str]]:
    """The REPL's single-keystroke map (a typed character -> key tokens)."""
    return {ch: list(toks) for ch, toks in hp.KEYSTROKES.items()}
