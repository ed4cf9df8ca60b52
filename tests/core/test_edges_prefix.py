"""Prefixes that form no instruction: the seven rules of facts sheet §10.14.

The same rules hold in RUN mode (the key finally taken executes) and in PRGM
mode (it is keyed).  Expected values are the sheet's examples (``edge-pfx-…``).
"""

from decimal import Decimal

import pytest
from hypothesis import given
from hypothesis import strategies as st

from hp67 import Calculator
from hp67.core.keyboard import TOKENS


def run(keys: str) -> Calculator:
    c = Calculator()
    c.keys(keys.split())
    return c


def test_rule1_a_prefix_replaces_any_incomplete_instruction():
    c = run(". 5 STO g 4")  # edge-pfx-sto-g: SIN-1
    assert c.m.x == 30
    c = run("1 ENTER 2 STO + h 7")  # edge-pfx-sto-plus-h: x<>y
    assert (c.m.x, c.m.y) == (1, 2)
    c = run(". 5 f g 4")  # edge-pfx-f-g
    assert c.m.x == 30


def test_rule2_f_after_gto_waits_for_a_letter_else_is_gold():
    c = run("2 ENTER 9 GTO f 9")  # edge-pfx-gto-f-sqrt
    assert (c.m.x, c.m.y, c.m.lastx) == (3, 2, 9)
    c = run("GTO f 8")  # edge-pfx-gto-f-log0: LOG of 0
    assert c.display() == " Error         "
    c = run("2 0 0 ENTER 1 5 GTO f 0")  # edge-pfx-gto-f-pct
    assert (c.m.x, c.m.y, c.m.lastx) == (30, 200, 15)
    c = run("h RCL GTO f 0")  # edge-pfx-rci-gto-f-0: RC I, then % of 0
    assert c.display() == " 0.00          "
    assert run("PRGM GTO f 9").display() == " 001      31 54"  # edge-pfx-gto-f-9-prgm
    assert run("PRGM GTO . 1 f A").display() == " 001   22 31 11"  # edge-pfx-gto-f-a-prgm: GTO a


def test_rule3_f_after_lbl_is_a_new_prefix():
    c = run("1 0 f SST f 7")  # edge-pfx-lbl-f-ln
    assert c.m.x == Decimal("2.302585093")
    assert run("PRGM f SST f A").display() == " 001   32 22 11"  # edge-pfx-lbl-f-a-prgm: GSB a
    assert run("f SST f SIGMA+").display() == " Error         "  # edge-pfx-lbl-f-sigma: x-bar, n=0
    assert run("PRGM g SST A").display() == " 001   32 25 11"  # only g SST gives LBL a


def test_rule4_sto_arith_then_divide_waits_as_sto_divide():
    c = run("8 STO 4 2 STO + / 4")  # edge-pfx-stoop-div
    assert c.m.reg("R4") == 4
    assert run("PRGM STO - / 4").display() == " 001   33 81 04"  # edge-pfx-stoop-div-prgm
    c = run("8 STO 4 2 STO + - 4")  # edge-pfx-stoop-minus: the - executes
    assert (c.m.x, c.m.y, c.m.reg("R4")) == (4, 6, 8)


def test_rule5_gto_point_then_point_starts_the_digits_again():
    assert run("PRGM GTO . 1 . 0 0 7").display() == " 007         84"  # edge-pfx-gtodot-dot-prgm


def test_rule6_a_key_that_cannot_continue_drops_the_instruction():
    c = run("5 ENTER f GTO . 5")  # edge-pfx-gsb-point: GSB takes no .
    assert c.display() == " .5            "
    assert (c.m.x, c.m.y) == (Decimal("0.5"), 5)
    c = run("5 ENTER g GTO 3")  # edge-pfx-gsbf-digit
    assert (c.m.x, c.m.y) == (3, 5)
    c = run("5 ENTER g SST 7")  # edge-pfx-lblf-digit
    assert (c.m.x, c.m.y) == (7, 5)
    c = run("3 STO STO 2")  # edge-pfx-sto-sto
    assert c.m.reg("R2") == 3
    assert run("PRGM STO ENTER").display() == " 001         41"  # edge-pfx-sto-enter-prgm
    assert run("PRGM GTO . 1 +").display() == " 001         61"  # edge-pfx-gtodot-plus-prgm


@pytest.mark.parametrize("keys", ["GTO f 8", "f SST f SIGMA+", "2 STO g 4"])
def test_rule7_errors_come_only_from_the_key_finally_taken(keys):
    c = run(keys)
    assert c.display() == " Error         "
    # the same prefixes with a harmless final key give no Error
    c = run(keys.rsplit(" ", 1)[0] + " CHS")
    assert not c.m.error


PREFIX_KEYS = ["f", "g", "h", "STO", "RCL", "GTO", "DSP"]


@given(st.lists(st.sampled_from(PREFIX_KEYS), max_size=12), st.sampled_from(["CHS", "R/S"]))
def test_rule7_prefix_sequences_alone_never_error(prefixes, last):
    """Any run of prefix keys, then a key whose every meaning is harmless here."""
    c = Calculator()
    c.keys(["1", "0", "ENTER", "2"] + prefixes + [last])
    assert not c.m.error


@given(st.lists(st.sampled_from(list(TOKENS)), max_size=25))
def test_prefix_decoding_never_raises_in_either_mode(keys):
    for start in ([], ["PRGM"]):
        c = Calculator()
        c.max_steps = 2000
        c.keys(start + keys)
        assert len(c.display()) == 15
