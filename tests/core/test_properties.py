"""Hypothesis properties of the number model, the display and the stack."""

from decimal import ROUND_HALF_UP, Context, Decimal

from hypothesis import given
from hypothesis import strategies as st

from hp67 import Calculator
from hp67.core import display as disp
from hp67.core import number as N

EXACT = Context(prec=400, Emax=10**6, Emin=-10**6)


@st.composite
def hp_numbers(draw, emin=-99, emax=99):
    digits = draw(st.integers(1, 10))
    mant = draw(st.integers(10 ** (digits - 1), 10**digits - 1))
    e = draw(st.integers(emin, emax))
    sign = draw(st.sampled_from([1, -1]))
    v = Decimal(sign * mant).scaleb(e - digits + 1)
    return N.clamp(v)


def firmware_round(exact: Decimal) -> Decimal:
    """Exact result rounded once to 10 digits half away from zero, then clamped."""
    if not exact:
        return Decimal(0)
    r = Context(prec=10, rounding=ROUND_HALF_UP, Emax=10**6, Emin=-10**6).plus(exact)
    if r.adjusted() > 99:
        return N.MAX if r > 0 else -N.MAX
    if r.adjusted() < -99:
        return Decimal(0)
    return r


@given(hp_numbers(), hp_numbers())
def test_arithmetic_is_exact_then_rounded(a, b):
    assert N.add(a, b) == firmware_round(EXACT.add(a, b))
    assert N.sub(a, b) == firmware_round(EXACT.subtract(a, b))
    assert N.mul(a, b) == firmware_round(EXACT.multiply(a, b))
    if b:
        assert N.div(a, b) == firmware_round(Context(prec=60).divide(a, b))


@given(hp_numbers(-30, 30), st.sampled_from(["FIX", "SCI", "ENG"]), st.integers(0, 9))
def test_display_parses_back_to_the_rounded_value(v, fmt, digits):
    s = disp.format_value(v, fmt, digits)
    assert len(s) == 15
    shown = disp.parse_display(s)
    r = disp.round_display(v, fmt, digits)
    if fmt == "FIX" and (abs(v) >= Decimal("1E10") or (v and not r)):
        # switched automatically to the full-mantissa scientific form
        assert shown == Context(prec=10, rounding=ROUND_HALF_UP).plus(v)
    else:
        assert shown == r


@given(hp_numbers(), hp_numbers(), hp_numbers(), hp_numbers())
def test_stack_identities(a, b, c, d):
    calc = Calculator()
    m = calc.m
    m.x, m.y, m.z, m.t = a, b, c, d
    calc.keys(["h", "7", "h", "7"])  # x<>y twice
    assert (m.x, m.y, m.z, m.t) == (a, b, c, d)
    calc.keys(["h", "8"] * 4)  # R-down four times
    assert (m.x, m.y, m.z, m.t) == (a, b, c, d)
    calc.keys(["h", "9", "h", "8"])  # R-up then R-down
    assert (m.x, m.y, m.z, m.t) == (a, b, c, d)
    calc.keys(["ENTER"])
    assert (m.x, m.y, m.z, m.t) == (a, a, b, c)


@given(hp_numbers())
def test_values_stay_valid_machine_numbers(v):
    for f in (N.sqrt, N.ln, N.exp, N.reciprocal, N.square, N.pow10, N.log10):
        try:
            r = f(v)
        except Exception as e:  # noqa: BLE001
            assert type(e).__name__ == "CalcError"
            continue
        assert r.is_finite()
        assert r == 0 or Decimal("1E-99") <= abs(r) <= N.MAX
        assert len(r.as_tuple().digits) <= 10 or r == 0
