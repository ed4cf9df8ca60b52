"""Digit entry: the digit, point, EEX and CHS keys (facts sheet §2.5, §5.1–§5.3).

The number being keyed lives in ``m.entry`` (:class:`~hp67.core.state.Entry`) and
its value in ``m.x``.  The same handlers serve keyboard keys and program
steps.  Three rules shape them (docs/edges.md, "Digit entry"):

* after each exponent digit and each CHS of the exponent the keyed value is
  checked: beyond 1E100 it becomes ±9.999999999E99, below 1E-99 it becomes 0,
  and either way the entry ends at once (§5.1);
* EEX on a mantissa with no nonzero digit finishes that number as 0 and
  starts a new ``1 EEX``; so does a second EEX after an implied mantissa 1
  (§5.2);
* CHS is ignored while the mantissa has no nonzero digit and no EEX (§5.3).
"""

from __future__ import annotations

from decimal import Decimal
from typing import Any

from .number import MAX, ONE, ZERO
from .state import Entry, State

_DIGIT_VALUES = [Decimal(d) for d in range(10)]
_NONZERO = frozenset("123456789")


def entry_value(e: Entry) -> Decimal:
    """The keyed number, exactly: typed mantissa × 10^exponent, with its sign."""
    mant = e.mantissa
    v = Decimal(mant) if mant not in ("", ".") else ZERO
    if not v:
        return ZERO  # the canonical zero, whatever was typed (0.000, 00)
    if e.has_exp:
        ex = int(e.exp_digits)
        v = v.scaleb(-ex if e.exp_negative else ex)
    return -v if e.negative else v


def _typed_zero(e: Entry) -> bool:
    """True while no nonzero mantissa digit has been typed."""
    return _NONZERO.isdisjoint(e.mantissa)


def _finish(m: State, v: Decimal) -> None:
    """End the entry with ``v`` in X; the number is finished and lift is enabled."""
    m.x = v
    m.entry = None
    m.lift = True


def _set_checked(m: State, e: Entry) -> None:
    """X <- the keyed value; out of range it is clamped and the entry ends (§5.1)."""
    v = entry_value(e)
    if v:
        a = v.adjusted()
        if a > 99:
            _finish(m, MAX if v > 0 else -MAX)
            return
        if a < -99:
            _finish(m, ZERO)
            return
    m.x = v


def _start(m: State, e: Entry, v: Decimal) -> None:
    """Start a new number: lift if enabled, X <- v."""
    if m.lift:
        m.t = m.z
        m.z = m.y
        m.y = m.x
    m.lift = True
    m.entry = e
    m.x = v


def op_digit(m: State, d: int) -> None:
    """Digit: starts a number (lifting if enabled), extends the mantissa or the exponent."""
    e = m.entry
    if e is None:
        # _start inlined: a digit starting a number is the common program step
        if m.lift:
            m.t = m.z
            m.z = m.y
            m.y = m.x
        m.lift = True
        m.entry = Entry(str(d), False, False, "00", False, 1)
        m.x = _DIGIT_VALUES[d]
        return
    if e.has_exp:
        e.exp_digits = e.exp_digits[1] + str(d)
        _set_checked(m, e)
        return
    if e.ndigits < 10:  # at most 10 mantissa digits; later ones are ignored
        e.mantissa += str(d)
        e.ndigits += 1
        m.x = entry_value(e)


def op_point(m: State, _arg: Any) -> None:
    """Decimal point: starts a number or marks the point; ignored after EEX or a point."""
    e = m.entry
    if e is None:
        _start(m, Entry(".", False, False, "00", False, 0), ZERO)
        return
    if e.has_exp or "." in e.mantissa:
        return
    e.mantissa += "."


def op_eex(m: State, _arg: Any) -> None:
    """EEX: start the exponent of a typed nonzero mantissa, else finish and start ``1 EEX``."""
    e = m.entry
    if e is not None:
        if e.has_exp:
            if not e.implied:
                return  # a second EEX after a typed mantissa is ignored
            _finish(m, m.x)  # the implied 1 (with its exponent) stands
        elif _typed_zero(e):
            _finish(m, ZERO)  # a zero mantissa is finished as 0; its CHS is lost
        else:
            e.has_exp = True
            return
    _start(m, Entry("1", False, True, "00", False, 1, implied=True), ONE)


def op_chs(m: State, _arg: Any) -> None:
    """CHS: negate the exponent or a nonzero mantissa being keyed, else negate X."""
    e = m.entry
    if e is None:
        m.x = -m.x if m.x else ZERO
        m.lift = True
        return
    if e.has_exp:
        e.exp_negative = not e.exp_negative
        _set_checked(m, e)
    elif not _typed_zero(e):
        e.negative = not e.negative
        m.x = -m.x


def entry_display(e: Entry, x: Decimal, m: State) -> str:
    """The display while a number is keyed: the typed form, whatever the format."""
    mant = e.mantissa if "." in e.mantissa else e.mantissa + "."
    exp = ("-" if e.exp_negative else " ") + e.exp_digits if e.has_exp else "   "
    return ("-" if e.negative else " ") + mant.ljust(11) + exp

