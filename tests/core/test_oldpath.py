"""The fast firmware arithmetic equals the digit loops it replaced (issue 16).

``tests/oldpath`` is a frozen copy of hp67's internal, trig, explog and hms
modules as they were before the speed work: long division and square root
digit by digit, repeated subtraction for every pseudo-division count.  Every
routine of the new path is compared with it here on random arguments over the
whole range of magnitudes, both signs and all three angle modes; the public
vectors (tests/core/test_vectors.py) pin both to the firmware.
"""

from __future__ import annotations

from decimal import Decimal
from unittest import mock

from hypothesis import assume, given, settings
from hypothesis import strategies as st
from oldpath import explog as OE
from oldpath import internal as OW
from oldpath import trig as OT
from test_firmware_forms import values

from hp67.core import explog, hms, trig
from hp67.core import internal as W
from hp67.core import number as N

MANT13 = st.integers(min_value=10**12, max_value=10**13 - 1)
#: 13-digit mantissas with runs of zeros and nines, where cutting and carries bite.
EDGY13 = st.one_of(MANT13, st.sampled_from([10**12, 10**13 - 1, 5 * 10**12, 3162277660168,
                                             7853981633975, 1570796326795, 2302585092994]),
                   st.integers(min_value=10**12, max_value=10**13 - 1).map(lambda m: m - m % 10**6))
MODES = st.sampled_from(["DEG", "GRD", "RAD"])
#: More draws than the default profile; HP67_FUZZ=long raises it to the long profile.
MANY = settings(max_examples=max(300, settings().max_examples))


#: Angles: mostly the magnitudes programs use, sometimes anything in range.
ANGLES = st.one_of(values(-12, 4), values())
FINITE = st.one_of(values(-12, 12), values())


def same(new, old):
    """Equal values and, for Decimals, the same digits and exponent (same display)."""
    assert new == old
    if isinstance(new, Decimal):
        assert new.as_tuple() == old.as_tuple()
    elif isinstance(new, tuple):
        for a, b in zip(new, old, strict=True):
            same(a, b)


# --- the 13-digit primitives -------------------------------------------------


@MANY
@given(st.integers(min_value=0, max_value=10**14 - 1), st.integers(min_value=1, max_value=10**13 - 1))
def test_divide(a, b):
    a %= 10 * b  # the old loop counts each digit: keep the first one below 10
    same(W.divide(a, b), OW.divide(a, b))


@MANY
@given(EDGY13, EDGY13)
def test_divide_mantissas(a, b):
    same(W.divide(a, b), OW.divide(a, b))


@MANY
@given(st.integers(min_value=0, max_value=10**13), st.integers(min_value=0, max_value=10**14 - 1),
       st.integers(min_value=0, max_value=12))
def test_multiply(b, c, first):
    same(W.multiply(b, c, first), OW.multiply(b, c, first))


@MANY
@given(EDGY13, st.integers(min_value=-240, max_value=240))
def test_sqrt(m, e):
    same(W.sqrt(m, e), OW.sqrt(m, e))


@MANY
@given(st.integers(min_value=0, max_value=10**15), st.integers(min_value=-30, max_value=30))
def test_normal(m, e):
    same(W.normal(m, e), OW.normal(m, e))


@MANY
@given(st.integers(min_value=0, max_value=1), st.integers(min_value=1, max_value=10**14 - 1),
       st.integers(min_value=-120, max_value=120))
def test_result(sign, m, e):
    same(W.result(sign, m, e), OW.result(sign, m, e))


@MANY
@given(FINITE)
def test_wide(x):
    same(W.wide(x), OW.wide(x))


@MANY
@given(EDGY13, st.integers(min_value=-30, max_value=30))
def test_add_one(m, e):
    same(W.add_one(m, e), OW.add_one(m, e))


@MANY
@given(FINITE, FINITE)
def test_add(y, x):
    same(W.add(y, x), OW.add(y, x))


# --- the keys ----------------------------------------------------------------


@MANY
@given(ANGLES, MODES)
def test_sin_cos_tan(x, mode):
    same(trig.sin_cos(x, mode, "SIN"), OT.sin_cos(x, mode, "SIN"))
    same(trig.sin_cos(x, mode, "COS"), OT.sin_cos(x, mode, "COS"))
    same(trig.tangent(x, mode), OT.tangent(x, mode))


@MANY
@given(FINITE, ANGLES, MODES)
def test_rect(r, theta, mode):
    same(trig.rect(r, theta, mode), OT.rect(r, theta, mode))


@MANY
@given(FINITE, MODES)
def test_arctan(x, mode):
    same(trig.arctan(x, mode), OT.arctan(x, mode))


#: Arguments of SIN⁻¹ and COS⁻¹: |u| < 1 over all magnitudes, and ±1.
UNIT = st.one_of(values(-12, -1), values(-99, -1), st.sampled_from([Decimal(1), Decimal(-1)]))


@MANY
@given(UNIT, MODES)
def test_arcsin_arccos(u, mode):
    same(trig.arcsin(u, mode), OT.arcsin(u, mode))
    same(trig.arccos(u, mode), OT.arccos(u, mode))


@MANY
@given(FINITE, FINITE, MODES)
def test_polar_angle(x, y, mode):
    # The old path predates the rule for a y/x below 1E-99 (docs/edges.md, →P).
    assume(y.adjusted() - x.adjusted() >= -98)
    same(trig.polar_angle(x, y, mode), OT.polar_angle(x, y, mode))


@MANY
@given(FINITE)
def test_degrees_and_radians(x):
    same(trig.degrees_to_radians(x), OT.degrees_to_radians(x))
    same(trig.radians_to_degrees(x), OT.radians_to_degrees(x))


@MANY
@given(FINITE)
def test_logarithms_and_exponentials(x):
    ax = abs(x)
    same(explog.ln(ax), OE.ln(ax))
    same(explog.log10(ax), OE.log10(ax))
    same(explog.exp(x), OE.exp(x))
    same(explog.pow10(x), OE.pow10(x))


@MANY
@given(st.one_of(values(-3, 3), values(-10, 10)), values(-12, 3))
def test_power(y, x):
    same(explog.power(y, x), OE.power(y, x))


@MANY
@given(FINITE, FINITE)
def test_hours(y, x):
    # hms.py itself did not change; only the internal arithmetic under it did, so
    # the old path is hms.py running on the frozen internal module.
    new = hms.to_hours(x), hms.to_hms(x), hms.hms_add(y, x)
    with mock.patch.object(hms, "W", OW):
        old = hms.to_hours(x), hms.to_hms(x), hms.hms_add(y, x)
    for a, b in zip(new, old, strict=True):
        same(a, b)


def test_the_strategies_reach_every_path():
    # Exact quarter turns, tiny angles and the e = 0 / e = -1 logarithm forms.
    for x, mode in ((Decimal(90), "DEG"), (Decimal(100), "GRD"), (Decimal("1E-9"), "RAD"),
                    (Decimal("0.7853981634"), "RAD"), (Decimal(-45), "DEG")):
        same(trig.sin_cos(x, mode, "SIN"), OT.sin_cos(x, mode, "SIN"))
        same(trig.sin_cos(x, mode, "COS"), OT.sin_cos(x, mode, "COS"))
        same(trig.tangent(x, mode), OT.tangent(x, mode))
    for x in ("1", "1.000000001", "0.9999999999", "9.999999999", "0.1", "1E-99", "9.999999999E99"):
        same(explog.ln(Decimal(x)), OE.ln(Decimal(x)))


# --- + and - of the number model, and the DSZ/ISZ test -----------------------


def _old_rounded(op, y, x):
    """number.add / number.sub as they were: firmware_add or _sub, then the range check."""
    v = op(y, x)
    if not v:
        return N.ZERO
    return v if -99 <= v.adjusted() <= 99 else N.clamp(v)


@MANY
@given(FINITE, FINITE)
def test_number_add_and_sub(y, x):
    same(N.add(y, x), _old_rounded(N.firmware_add, y, x))
    same(N.sub(y, x), _old_rounded(N.firmware_sub, y, x))


@MANY
@given(st.one_of(FINITE, st.just(Decimal(0))))
def test_the_dsz_test_is_magnitude_below_one(v):
    assert (not v or v.adjusted() < 0) == (abs(v) < 1)
