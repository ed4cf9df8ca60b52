"""Per-instruction unit tests, values from the facts sheet (measured on the firmware)."""

from decimal import Decimal

import pytest

from hp67 import Calculator

D = Decimal


def run(keys: str) -> Calculator:
    c = Calculator()
    c.keys(keys.split())
    return c


CASES = [
    # (keys, expected x, expected y or None) -- facts sheet sections 3, 4, 7, 8
    ("1 ENTER 5 EEX 1 0 CHS +", "1.000000001", None),
    ("1 CHS ENTER 5 EEX 1 0 CHS -", "-1.000000001", None),
    ("2 . 0 0 0 0 0 0 0 0 1 ENTER 2 /", "1.000000001", None),
    ("1 . 0 0 0 0 0 0 0 0 2 ENTER 1 . 2 5 *", "1.250000003", None),
    ("1 ENTER 3 / 3 *", "0.9999999999", None),
    ("9 . 9 9 9 9 9 9 9 9 9 EEX 9 9 ENTER 1 0 *", "9.999999999E99", None),
    ("1 EEX 9 9 CHS ENTER 1 0 /", "0", None),
    ("2 f 9", "1.414213562", None),
    ("1 0 f 8", "1", None),
    ("2 3 0 g 7", "7.722018500E99", None),
    ("3 g 8", "1000", None),
    ("2 CHS ENTER 3 h 5", "-8", None),
    ("3 0 f 4", "0.5", None),
    ("9 0 f 5", "0", None),
    ("4 5 f 6", "1", None),
    ("9 0 f 6", "9.999999999E99", None),
    ("1 EEX 1 0 f 4", "-0.984807753", None),
    ("h CHS 1 EEX 1 0 f 4", "-0.4880805565", None),
    ("1 g 4", "90", None),
    ("1 CHS g 5", "180", None),
    ("3 ENTER 4 g 1", "5", "36.86989765"),
    ("3 0 ENTER 2 f 1", "1.732050808", "1"),
    ("h 2 f 2", "180", None),
    ("1 8 0 g 2", "3.141592654", None),
    ("1 . 3 0 3 f 3", "1.508333333", None),
    ("1 . 7 5 f 3", "2.25", None),
    ("1 . 9 9 9 9 9 9 9 g 3", "1.595999964", None),
    ("1 . 3 0 ENTER 2 . 4 5 h .", "4.15", None),
    ("1 . 5 9 5 9 ENTER 0 . 0 0 0 1 h .", "2", None),
    ("2 0 0 ENTER 1 5 f 0", "30", "200"),
    ("2 0 0 ENTER 2 5 0 g 0", "25", "200"),
    ("6 9 h /", "1.711224524E98", None),
    ("7 0 h /", "9.999999999E99", None),
    ("5 . 5 CHS f .", "-5", None),
    ("5 . 5 CHS g .", "-0.5", None),
    ("3 ENTER 4 SIGMA+", "1", "3"),
    ("7 STO 5 3 STO / 5 RCL 5", "2.333333333", None),
]


@pytest.mark.parametrize("keys,x,y", CASES, ids=[c[0] for c in CASES])
def test_facts(keys, x, y):
    c = run(keys)
    assert not c.m.error
    assert c.m.x == D(x)
    if y is not None:
        assert c.m.y == D(y)


ERRORS = ["0 h 4", "4 CHS f 9", "0 f 7", "2 g 4", "0 ENTER 0 h 5", "2 CHS ENTER . 5 h 5",
          "2 . 5 h /", "0 ENTER 5 g 0", "f SIGMA+", "5 STO 1 0 STO / 1", "3 0 h STO 1 STO (i)",
          "2 0 h STO GTO (i)", "1 0 h STO DSP (i)", "GTO 1", "f A"]


@pytest.mark.parametrize("keys", ERRORS)
def test_error_conditions(keys):
    c = run(keys)
    assert c.m.error and c.display() == " Error         "
    c.press("7")  # the next key only clears the Error
    assert not c.m.error


def test_error_leaves_operands():
    c = run("5 ENTER 0 /")
    assert c.m.x == 0 and c.m.y == 5


def test_p_exchange_s_and_cl_reg():
    c = run("1 STO 1 f CHS 2 STO 1 f EEX")
    m = c.m
    assert m.regs[1] == 0 and m.regs[11] == 1  # CL REG never clears S0-S9


def test_indirect_addressing():
    c = run("1 4 . 5 CHS h STO 7 STO (i)")
    assert c.m.regs[14] == 7  # I = -14.5 -> S4


def test_dsz_skips_when_below_one():
    c = Calculator()
    c.keys("PRGM f SST A f STO 8 9 R/S RUN".split())
    c.keys("1 . 5 h STO A".split())
    assert c.m.x == 9  # I=0.5 -> |I| < 1 -> 8 skipped


def test_flags_2_3_cleared_by_test():
    c = run("h - 2")
    assert c.m.flags[2]
    c.keys("h * 2".split())
    assert not c.m.flags[2]
    c = run("5")
    assert c.m.flags[3]  # keyboard digit entry sets F3


def test_rapid_reverse_branch():
    c = Calculator()
    c.keys("PRGM 1 2 3 4 5 6 7 8 R/S GTO (i) RUN".split())
    c.keys("5 CHS h STO CLX GTO . 0 1 0 R/S".split())
    assert c.m.x == 5678


def test_subroutine_nesting_drops_oldest_return():
    c = Calculator()
    prog = "PRGM f SST A f GTO 1 8 h GTO f SST 1 f GTO 2 7 h GTO f SST 2 f GTO 3 6 h GTO " \
           "f SST 3 f GTO 4 5 h GTO f SST 4 4 h GTO RUN A"
    c.keys(prog.split())
    assert not c.m.error


def test_pause_and_show_x_record_a_tape():
    c = Calculator()
    c.keys("PRGM f SST A 5 h 1 6 f R/S R/S RUN A".split())
    assert [t.kind for t in c.m.tape] == ["PAUSE", "-x-"]
    assert [t.value for t in c.m.tape] == [5, 6]
    assert c.m.tape[0].display == " 5.00          "


def test_default_functions_with_empty_memory():
    assert run("4 A").m.x == D("0.25")
    assert run("2 ENTER 3 C").m.x == 8
    assert run("1 6 B").m.x == 4


def test_prgm_display_and_editing():
    c = run("PRGM f SST A")
    assert c.display() == " 001   31 25 11"
    c.keys("h CLX".split())
    assert c.display() == " 000           "


def test_cl_prgm_resets_modes():
    c = run("h CHS DSP 5 h - 1 PRGM 1 f CLX RUN")
    m = c.m
    assert (m.fmt, m.digits, m.angle, m.flags) == ("FIX", 2, "DEG", [False] * 4)
    assert not m.program_keyed


def test_sigma_registers_add_before_the_range_check():
    # facts sheet 8.1: 1 EEX 60 ENTER 1 EEX 60 Σ+ Σ- leaves S7 = -9.999999999E99
    c = run("1 EEX 6 0 ENTER 1 EEX 6 0 SIGMA+ h SIGMA+")
    assert c.m.regs[17] == D("-9.999999999E99")
    c = run("1 EEX 6 0 SIGMA+")
    assert c.m.regs[15] == D("9.999999999E99")


def test_statistics_means_and_deviations():
    # facts sheet 7: points (x=7, y=3) and (x=9, y=4), then 11 ENTER 22 ENTER 33 ENTER 44
    c = run("3 ENTER 7 SIGMA+ 4 ENTER 9 SIGMA+ 1 1 ENTER 2 2 ENTER 3 3 ENTER 4 4 f SIGMA+")
    assert (c.m.x, c.m.y, c.m.z, c.m.t, c.m.lastx) == (8, D("3.5"), 22, 11, 44)
    c = run("3 ENTER 7 SIGMA+ 4 ENTER 9 SIGMA+ g SIGMA+")
    assert (c.m.x, c.m.y) == (D("1.414213562"), D("0.7071067812"))
    c = run("3 ENTER 7 SIGMA+ 4 ENTER 9 SIGMA+ RCL SIGMA+")
    assert (c.m.x, c.m.y) == (16, 7)
