"""The firmware's internal arithmetic on 13-digit mantissas.

Inside a function the HP-67 does not round to 10 digits after every step.  It
keeps a mantissa of 13 digits (the 10 a register shows and three guard digits)
as an integer ``m`` with ``10**12 <= m < 10**13``, and an exponent ``e``: the
value is ``m * 10**(e - 12)``.  Each routine cuts (never rounds) the digits it
shifts out, in its own way; only the result handed back to the user is rounded,
half up from the guard digits.  The routines here are those forms, measured on
the HP-67 microcode (register contents traced step by step, then checked on
thousands of random operands — docs/number-model.md):

* :func:`divide` — long division, 13 quotient digits, with the firmware's
  one-unit nudge of the remainder after the tenth digit;
* :func:`multiply` — shift-and-add over the multiplier's digits, the partial
  sum cut by one digit after each;
* :func:`sqrt` — digit-by-digit root of 5·m (the "subtract 5, 15, 25 …"
  method), 12 digits and a zero;
* :func:`add_one` — 1 + v, v cut to the digits 1 has room for.
"""

from __future__ import annotations

from decimal import Context, Decimal
from math import isqrt

TOP = 10**12  # the first mantissa digit
WORD = 10**14  # a register holds 14 digits
#: Shifts by a power of ten, exact whatever the thread's decimal context says.
_EXACT = Context(prec=40, Emax=999999, Emin=-999999, traps=[])
_scaleb = _EXACT.scaleb


def wide(x: Decimal) -> tuple[int, int, int]:
    """(sign, m, e) of a nonzero 10-digit value, m with three zero guard digits."""
    e = x.adjusted()
    m = int(_scaleb(x, 12 - e))  # exact: a register holds at most 10 digits
    return (1, -m, e) if m < 0 else (0, m, e)


def normal(m: int, e: int) -> tuple[int, int]:
    """Bring a carry above the mantissa down (cutting a digit) or lift leading zeros."""
    if m >= 10 * TOP:
        return m // 10, e + 1
    if m >= TOP or not m:
        return m, e
    n = 13 - len(str(m))
    return m * 10**n, e - n


def fixed12(m: int, e: int) -> int:
    """m·10^(e−12) as a whole number of 10⁻¹², the digits below cut."""
    return m * 10**e if e >= 0 else m // 10**-e


def result(sign: int, m: int, e: int) -> Decimal:
    """The 10-digit value the user sees: normalised and rounded half up (not range-checked)."""
    m, e = normal(m, e)
    if m == 0:
        return Decimal(0)
    m += m % 1000
    if m >= 10 * TOP:
        m, e = TOP, e + 1
    v = _scaleb(Decimal(m // 1000), e - 9)
    return v.copy_negate() if sign else v


def divide(a: int, b: int) -> tuple[int, int]:
    """a / b for mantissas a, b (b < 10¹³): (quotient mantissa, exponent change 0 or -1).

    The firmware's long division: 13 quotient digits, each a count of
    subtractions; after the tenth the remainder is nudged up one unit of the
    tenth place unless that makes it reach the divisor.  Ten digits of counting
    are one integer division, the last three another.
    """
    q, r = divmod(a * 10**9, b)
    if r + 1000 < b:
        r += 1000
    return normal(q * 1000 + r * 1000 // b, 0)


def multiply(b: int, c: int, first: int = 0) -> int:
    """b times c's digits first..12, the sum cut one digit after each (b·c / 10¹²).

    Cutting a digit after every partial sum cuts the same digits as cutting
    the whole sum once (⌊(⌊u/10⌋ + v)/10⌋ = ⌊(u + 10v)/100⌋ for whole v).
    """
    p = 10**first
    return c % (10 * TOP) // p * p * b // TOP


def sqrt(m: int, e: int) -> tuple[int, int]:
    """Square root of m·10^(e-12): (root mantissa, exponent).

    The firmware's digit-by-digit root of 5·m ("subtract 5, 15, 25, …") gives
    12 digits of the root, cut, and a zero: one integer square root.
    """
    n = m * 10**11 if e % 2 else m // 2 * 2 * 10**10
    return isqrt(n) * 10, e // 2


def add_one(m: int, e: int) -> tuple[int, int]:
    """1 + m·10^(e-12), for a positive value."""
    if e >= 12:  # no digit of the mantissa is left for the 1
        return m, e
    if e >= 0:
        return normal(m + 10 ** (12 - e), e)
    return normal(m // 10**-e + TOP, 0)


def add(y: Decimal, x: Decimal) -> Decimal:
    """y + x as the firmware adds: the smaller operand shifted into the three guard
    digits (digits beyond them cut), the sum rounded half up (not range-checked)."""
    if not x or not y:
        return Decimal(x or y)
    sy, my, ey = wide(y)
    sx, mx, ex = wide(x)
    if ex > ey or (ex == ey and mx > my):
        sy, my, ey, sx, mx, ex = sx, mx, ex, sy, my, ey
    shift = ey - ex
    mx = mx // 10**shift if shift < 14 else 0
    if sx == sy:
        return result(sy, my + mx, ey)
    return result(sy, my - mx, ey)
