"""A zero with a minus sign: x-bar leaves -0 in Y when Σy = 0 and n < 0
(docs/edges.md, "A zero with a minus sign").

Expected values are vector r2-chaos-0908 and runs of the HP-67 microcode
(the ACT simulator described in docs/number-model.md, on the public ROM image);
the register contents named in the comments are the simulator's, digit for digit
(sign digit 9 = minus).
"""

from decimal import Decimal

import pytest

from hp67 import Calculator
from hp67.core import number as N

D = Decimal

#: Sigma- on empty statistics with x = 1, y = 0 (n = -1, Σx = -1, Σy = 0),
#: then x-bar: X = Σx/n = 1, Y = Σy/n = 0/(-1), the firmware's 90000000000000.
MINUS_ZERO_IN_Y = "1 h SIGMA+ f SIGMA+"


def calc(keys: str) -> Calculator:
    c = Calculator()
    c.keys(keys.split())
    return c


def program(body: str, after: str) -> Calculator:
    """Key ``LBL A body RTN`` in PRGM mode, switch to RUN, key ``after``, then A."""
    return calc(f"PRGM f SST A {body} h GTO RUN {after} A")


def minus_zero(v: Decimal) -> bool:
    return v == 0 and v.is_signed()


def plain_zero(v: Decimal) -> bool:
    return v == 0 and not v.is_signed()


# --- where it comes from ------------------------------------------------------------------


def test_mean_quotient_keeps_the_sign_of_a_zero_sum_y_over_negative_n():
    m = calc(MINUS_ZERO_IN_Y).m
    assert m.x == 1 and minus_zero(m.y)  # simulator: X 01000000000000, Y 90000000000000
    assert plain_zero(m.z) and plain_zero(m.t)
    assert not m.error


def test_mean_gives_minus_zero_when_sigma_y_cancels_to_zero():
    # y = 3, y = -3, then three Sigma- of y = 0: n = -1, Σy = 0.
    m = calc("3 ENTER 1 SIGMA+ 3 CHS ENTER 1 SIGMA+ 0 ENTER 1 "
             "h SIGMA+ h SIGMA+ h SIGMA+ f SIGMA+").m
    assert plain_zero(m.x) and minus_zero(m.y)  # simulator: X 0, Y 90000000000000
    assert m.z == -3 and m.t == 3


def test_mean_of_a_zero_sum_y_over_positive_n_is_a_plain_zero():
    m = calc("1 SIGMA+ f SIGMA+").m  # n = 1, Σy = 0
    assert plain_zero(m.y)


def test_mean_x_is_a_plain_zero_even_for_zero_sum_x_over_negative_n():
    # 1 CHS h SIGMA+: n = -1, Σx = 1, Σy = 0; X = -1, Y = -0.
    m = calc("1 CHS h SIGMA+ f SIGMA+").m
    assert m.x == -1 and minus_zero(m.y)


def test_keyed_division_and_multiplication_never_give_minus_zero():
    # The distinguishing sequence of the two candidate rules: the firmware gives
    # 0 and no Error, so the quotient the ÷ key leaves in X is a plain zero.
    for keys in ("0 ENTER 1 CHS / 2 . 5 h 5", "0 ENTER 1 CHS * 2 . 5 h 5"):
        c = calc(keys)
        assert plain_zero(c.m.x) and not c.m.error, keys
    assert plain_zero(calc("0 ENTER 1 CHS /").m.x)


def test_statistics_registers_never_hold_minus_zero():
    # Sigma+ and Sigma- with Y = -0: Σy, Σy², Σxy stay plain zeros (simulator RAM).
    for keys in (MINUS_ZERO_IN_Y + " SIGMA+", MINUS_ZERO_IN_Y + " h SIGMA+"):
        m = calc(keys).m
        assert all(not minus_zero(v) for v in m.regs), keys
    m = calc(MINUS_ZERO_IN_Y + " SIGMA+ RCL SIGMA+").m
    assert plain_zero(m.x) and plain_zero(m.y)


# --- where it can go ------------------------------------------------------------------------


def test_x_is_always_a_plain_zero():
    # x<>y and R-down bring Y's -0 into X; the firmware's exit clears its sign.
    m = calc(MINUS_ZERO_IN_Y + " h 7").m
    assert plain_zero(m.x) and m.y == 1
    m = calc(MINUS_ZERO_IN_Y + " h 8").m
    assert plain_zero(m.x) and m.t == 1
    m = calc(MINUS_ZERO_IN_Y + " h 8 h 8 h 8").m  # T -> X after three turns
    assert all(not minus_zero(v) for v in (m.x, m.lastx))


def test_minus_zero_rides_up_the_stack():
    m = calc(MINUS_ZERO_IN_Y + " h 9").m  # R-up: X 0, Y 1, Z 90000000000000
    assert plain_zero(m.x) and m.y == 1 and minus_zero(m.z)
    m = calc(MINUS_ZERO_IN_Y + " ENTER").m  # X 1, Y 1, Z 90000000000000
    assert m.x == 1 and m.y == 1 and minus_zero(m.z)
    m = calc(MINUS_ZERO_IN_Y + " h 9 h 9 h 8 h 8").m  # back where it was
    assert m.x == 1 and minus_zero(m.y)


def test_to_polar_of_two_zeros_keeps_theta_minus_zero():
    m = calc(MINUS_ZERO_IN_Y + " CLX g 1").m  # X 0, Y 90000000000000
    assert plain_zero(m.x) and minus_zero(m.y)


def test_dump_and_display_show_minus_zero_as_zero():
    c = calc(MINUS_ZERO_IN_Y)
    assert N.to_vector(c.m.y) == "0.000000000e+00"
    c = calc(MINUS_ZERO_IN_Y + " h 7")
    assert c.display() == " 0.00          "


# --- what sees its sign -----------------------------------------------------------------------


def test_power_treats_minus_zero_as_a_negative_base():
    c = calc(MINUS_ZERO_IN_Y + " CLX 2 . 5 h 5")
    assert c.m.error  # simulator: Error, X 2.5 and Y -0 kept
    assert c.m.x == D("2.5") and minus_zero(c.m.y)
    c = calc("4 0 . 3 h SIGMA+ f SIGMA+ h 5")  # the yˣ of vector r2-chaos-0908
    assert c.m.error and c.m.x == D("40.3")


def test_power_of_a_plain_zero_is_still_zero():
    c = calc(MINUS_ZERO_IN_Y + " h 7 ENTER 2 . 5 h 5")  # x<>y made it a plain 0
    assert plain_zero(c.m.x) and not c.m.error


@pytest.mark.parametrize(("test", "true"), [
    ("g -", False),  # x=y compares the sign digit too
    ("g +", True),   # x≠y
    ("g *", True),   # x≤y compares values
    ("g /", False),  # x>y
])
def test_comparisons_with_minus_zero_in_y(test, true):
    # X = 0, Y = -0; a true test runs the step "1".
    m = program(f"{test} 1", MINUS_ZERO_IN_Y + " CLX").m
    assert (m.x == 1) is true, (test, m.x)


def test_x_equals_y_with_two_plain_zeros_is_true():
    assert program("g - 1", "0 ENTER CLX").m.x == 1


@pytest.mark.xfail(strict=True, reason="->P of y = -0, x != 0: the firmware's arctangent "
                   "of a -0 ratio is not modelled (docs/edges.md)")
@pytest.mark.parametrize(("keys", "theta"), [
    (MINUS_ZERO_IN_Y + " g 1", D("-65.66201562")),       # x = 1
    ("1 CHS h SIGMA+ f SIGMA+ g 1", D("-237.2957795")),  # x = -1
])
def test_to_polar_of_minus_zero_y(keys, theta):
    assert calc(keys).m.y == theta
