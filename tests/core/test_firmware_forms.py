"""Properties of the firmware's internal arithmetic and function forms.

The digits themselves are pinned by the public vectors (tests/core/test_vectors.py,
all 3007 pass).  Here: the 13-digit primitives stay within their truncation
bounds, the fast addition equals the digit-level one, and the exact folding of
angles gives the symmetries the firmware has by construction.
"""

from __future__ import annotations

from decimal import Decimal, localcontext

from hypothesis import given, settings
from hypothesis import strategies as st

from hp67.core import explog, hms, trig
from hp67.core import internal as W
from hp67.core import number as N

MANT13 = st.integers(min_value=10**12, max_value=10**13 - 1)
EXP = st.integers(min_value=-99, max_value=99)


@st.composite
def values(draw, lo=-99, hi=99):
    """A nonzero HP-67 value: 1 to 10 digits, exponent lo..hi, either sign."""
    digits = draw(st.integers(min_value=1, max_value=10))
    m = draw(st.integers(min_value=10 ** (digits - 1), max_value=10**digits - 1))
    e = draw(st.integers(min_value=lo, max_value=hi))
    v = Decimal(m).scaleb(e - digits + 1)
    return -v if draw(st.booleans()) else v


@given(MANT13, MANT13)
def test_multiply_cuts_less_than_two_units(b, c):
    exact = b * c
    got = W.multiply(b, c)
    assert 0 <= exact - got * 10**12 < 2 * 10**12


@given(MANT13, MANT13)
def test_divide_is_within_a_dozen_units_of_the_quotient(a, b):
    # 13 quotient digits, cut; when a < b the first is 0 and the lift to
    # normal form brings in a zero, so the last place can be 10 units out.
    q, shift = W.divide(a, b)
    assert 10**12 <= q < 10**13
    exact = Decimal(a) / Decimal(b) * Decimal(10) ** (12 - shift)
    assert abs(exact - q) <= (2 if a >= b else 12)


@given(MANT13, EXP)
def test_sqrt_is_cut_below_the_root(m, e):
    root, er = W.sqrt(m, e)
    with localcontext() as ctx:
        ctx.prec = 40
        true = (Decimal(m) * Decimal(10) ** (e - 12)).sqrt() * Decimal(10) ** (12 - er)
    assert root % 10 == 0
    assert 0 <= true - root < 20


@given(values(), values())
def test_fast_addition_equals_the_digit_level_one(y, x):
    assert N.firmware_add(y, x) == W.add(y, x)
    assert N.firmware_sub(y, x) == W.add(y, -x)


@given(values(-20, 20), values(-20, 20))
def test_addition_is_one_rounding_when_nothing_is_cut(y, x):
    if abs(y.adjusted() - x.adjusted()) <= 3:
        assert N.add(y, x) == N.clamp(N.CTX10.add(y, x))


@settings(max_examples=60)
@given(values(-6, 3), st.sampled_from(["DEG", "GRD", "RAD"]))
def test_sine_and_cosine_are_odd_and_even(x, mode):
    assert N.sin(-x, mode) == -N.sin(x, mode)
    assert N.cos(-x, mode) == N.cos(x, mode)
    t = N.tan(x, mode)
    if abs(t) != N.MAX:  # an odd number of quarter turns: the firmware gives +MAX both ways
        assert N.tan(-x, mode) == -t


@settings(max_examples=60)
@given(st.integers(min_value=-10**7, max_value=10**7), st.integers(min_value=0, max_value=3))
def test_whole_turns_fold_away_exactly(units, places):
    x = Decimal(units).scaleb(-places)
    for mode, turn in (("DEG", 360), ("GRD", 400)):
        shifted = x + turn
        if len(shifted.as_tuple().digits) <= 10:
            assert N.sin(shifted, mode) == N.sin(x, mode)
            assert N.cos(shifted, mode) == N.cos(x, mode)


@settings(max_examples=60)
@given(st.integers(min_value=1, max_value=8999), st.integers(min_value=0, max_value=2))
def test_complementary_angles_give_the_same_digits(units, places):
    x = Decimal(units).scaleb(-places - 2)  # 0 < x < 90 degrees
    assert N.sin(90 - x, "DEG") == N.cos(x, "DEG")


@settings(max_examples=60)
@given(values(-8, 8), st.sampled_from(["DEG", "GRD", "RAD"]))
def test_inverse_functions_are_odd(x, mode):
    assert N.atan(-x, mode) == -N.atan(x, mode)
    if abs(x) <= 1:
        assert N.asin(-x, mode) == -N.asin(x, mode)


@settings(max_examples=80)
@given(values(-5, 2))
def test_ln_of_exp_comes_back_within_the_rounding_of_exp(x):
    if abs(x) < 200:
        back = N.ln(N.exp(x))
        # e^x is held to 10 digits: a relative 5E-10 there is 5E-10 on x
        assert abs(back - x) <= Decimal("6E-10") + Decimal(3).scaleb(x.adjusted() - 9)


@settings(max_examples=80)
@given(st.integers(min_value=1, max_value=99), st.integers(min_value=2, max_value=12))
def test_integer_powers_agree_with_exact_products_to_a_unit(y, n):
    got = N.power(Decimal(y), Decimal(n))
    exact = N.CTX10.plus(Decimal(y) ** n)
    if exact.adjusted() <= 99:
        assert abs(got - exact) <= Decimal(1).scaleb(exact.adjusted() - 9)


def test_module_forms_reproduce_the_vectors_named_in_the_docs():
    # Values measured on the firmware and recorded in tests/vectors.
    assert hms.to_hours(Decimal("54.59815003")) == Decimal("55.00597230")  # prog-rand-0003
    assert explog.power(Decimal(3), Decimal(45)) == Decimal("2.954312706E21")  # stack-entry-term-YX
    assert N.to_polar(Decimal(3), Decimal(45), "DEG")[0] == Decimal("45.09988913")  # stack-entry-term-toP
    assert trig.rect(Decimal(-7), Decimal(-7), "DEG")[0] == Decimal("-6.947823062")  # prog-rand-0021
