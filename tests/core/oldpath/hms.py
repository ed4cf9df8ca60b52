"""→H, →H.MS and H.MS+ as the firmware computes them, digit for digit.

The firmware does not convert through a correctly rounded quotient.  It works
in place on the 10-digit mantissa extended by three guard digits (a 13-digit
fixed-point integer, the first mantissa digit at position 12), where the units
digit of the hours sits at position ``12 - e``:

* →H multiplies the seconds field by 5/3, adds it under the minutes, and
  multiplies the minutes-and-below field by 5/3 again; then everything below
  the hours is shifted up one digit (×10).  Each ×5/3 is ``v = x/10``, then
  ``v + w + w/10 + w/100 + …`` with ``w = 0.6·v``, every division by ten
  dropping the digit that falls off the right.
* →H.MS multiplies the fraction of the hours by 0.6, rounds to ten digits,
  then multiplies the fraction of the minutes by 0.6 and rounds again.
* The result is normalised and rounded half up from the three guard digits;
  sign and exponent are those of the argument (one more if the sum carried).
* H.MS+ is →H.MS of the 10-digit sum of →H(y) and →H(x).

Arguments of magnitude 10⁹ and above (no fraction digits left) and zero come
back unchanged.  The forms were found by tracing the HP-67 microcode's
register contents for these keys and checked against the firmware on
thousands of random arguments (docs/number-model.md).
"""

from __future__ import annotations

from decimal import Decimal

from hp67.core.number import add, clamp

from . import internal as W

_GUARD = 1000  # the three guard digits under the 10-digit mantissa
_WORD = W.WORD


def _times_five_thirds(acc: int, c: int, top: int) -> tuple[int, int]:
    """Add 5/3 of c's digits 0..top (cut at each shift) into acc's digits 0..top.

    Returns (acc, c) with c's field cleared; digits above ``top`` are kept.
    """
    mod = 10 ** (top + 1)
    field, high = c % mod, c - c % mod
    v = (acc % mod + field // 10) % mod
    w = (v - 4 * (v // 10)) % mod  # 0.6 v, the tenth cut first
    total = v
    while w:
        total = (total + w) % mod
        w //= 10
    return acc - acc % mod + total, high


def _times_six_tenths(c: int, top: int) -> int:
    """c with its digits 0..top multiplied by 0.6, then rounded to ten digits."""
    mod = 10 ** (top + 1)
    field = c % mod
    c = c - field + (field - 4 * (field // 10)) % mod
    c = (c + c % _GUARD) % _WORD
    return c - c % _GUARD


def _place(x: Decimal) -> tuple[int, int, int, int] | None:
    """(sign, mantissa, exponent, top digit of the seconds field) or None for unchanged."""
    if x == 0:
        return None
    sign, m, e = W.wide(x)
    if e >= 9:
        return None
    return sign, m, e, (12 if e <= -3 else 9 - e)


def to_hours(x: Decimal) -> Decimal:
    """→H: h.mmss to decimal hours; minutes and seconds above 59 accepted."""
    placed = _place(x)
    if placed is None:
        return x
    sign, c, e, sec = placed
    acc, c = _times_five_thirds(0, c, sec)
    acc, c = _times_five_thirds(acc, c, 13 if sec == 12 else sec + 2)
    return clamp(W.result(sign, (acc * 10) % _WORD + c, e))


def to_hms(x: Decimal) -> Decimal:
    """→H.MS: decimal hours to h.mmss."""
    placed = _place(x)
    if placed is None:
        return x
    sign, c, e, sec = placed
    c = _times_six_tenths(c, 13 if sec == 12 else sec + 2)
    c = _times_six_tenths(c, sec)
    return clamp(W.result(sign, c, e))


def hms_add(y: Decimal, x: Decimal) -> Decimal:
    """H.MS+: y + x in h.mmss."""
    return to_hms(add(to_hours(y), to_hours(x)))
