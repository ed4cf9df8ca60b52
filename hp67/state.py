"""Machine state: a small explicit object, nothing more.

Register file layout (index = the indirect address of section 8.3):
0-9 primary R0-R9, 10-19 secondary S0-S9, 20-24 A-E, 25 I.
P<>S swaps 0-9 with 10-19 physically, so ``regs[10 + n]`` is always the
register the vectors call ``Sn``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from decimal import Decimal

from .number import ZERO

REG_NAMES = [f"R{n}" for n in range(10)] + [f"S{n}" for n in range(10)] + list("ABCDE") + ["I"]
REG_INDEX = {name: i for i, name in enumerate(REG_NAMES)}
I_REG = 25
N_STEPS = 224


@dataclass(slots=True)
class Entry:
    """A number being keyed: the typed mantissa and exponent fields."""

    mantissa: str = ""  # digits and at most one '.', as typed
    negative: bool = False
    has_exp: bool = False
    exp_digits: str = "00"
    exp_negative: bool = False
    ndigits: int = 0  # mantissa digits accepted (max 10)
    implied: bool = False  # the mantissa 1 was supplied by EEX, not typed

    def copy(self) -> Entry:
        return Entry(self.mantissa, self.negative, self.has_exp, self.exp_digits,
                     self.exp_negative, self.ndigits, self.implied)


@dataclass(slots=True)
class TapeItem:
    """One value shown by PAUSE or -x- (or listed by STK/REG)."""

    kind: str  # "PAUSE", "-x-", "STK", "REG"
    value: Decimal
    display: str
    step: int


@dataclass(slots=True)
class State:
    """Everything the HP-67 holds, as plain fields."""

    x: Decimal = ZERO
    y: Decimal = ZERO
    z: Decimal = ZERO
    t: Decimal = ZERO
    lastx: Decimal = ZERO
    regs: list[Decimal] = field(default_factory=lambda: [ZERO] * 26)
    flags: list[bool] = field(default_factory=lambda: [False] * 4)
    fmt: str = "FIX"
    digits: int = 2
    angle: str = "DEG"
    pc: int = 0
    returns: list[int] = field(default_factory=list)
    lift: bool = True
    entry: Entry | None = None
    error: bool = False
    crd: bool = False
    prgm: bool = False
    program_keyed: bool = False  # False: A-E act as default functions

    def reg(self, name: str) -> Decimal:
        return self.regs[REG_INDEX[name]]
