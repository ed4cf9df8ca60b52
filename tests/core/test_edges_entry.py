"""Digit entry at the edges: facts sheet §5.1 (beyond the range), §5.2 (EEX on a
zero or implied mantissa) and §5.3 (CHS on a zero mantissa).

Every expected value is an example of the facts sheet (the ``edge-…`` ids of
``edges.jsonl``).  The properties at the end hold for any entry sequence.
"""

from decimal import Decimal

from hypothesis import given
from hypothesis import strategies as st

from hp67 import Calculator

MAX = Decimal("9.999999999E99")
STACK = "1 ENTER 2 ENTER 3 ENTER "


def run(keys: str) -> Calculator:
    c = Calculator()
    c.keys(keys.split())
    return c


def stack(c: Calculator) -> tuple[Decimal, ...]:
    m = c.m
    return m.x, m.y, m.z, m.t


# --- §5.1 digit entry beyond the range ----------------------------------------------


def test_exponent_digit_beyond_1e100_ends_entry_with_the_clamped_value():
    c = run("8 0 6 8 5 5 2 0 0 6 . EEX 9 8")  # edge-entry-over-8068552006
    assert c.display() == " 9.999999999 99"
    assert c.m.x == MAX
    assert c.m.entry is None
    c.press("CHS")  # edge-entry-over-chs: CHS negates the finished number
    assert c.display() == "-9.999999999 99"
    assert c.m.x == -MAX


def test_clamped_entry_is_finished_so_a_digit_lifts_it():
    c = run(STACK + "1 2 3 . EEX 9 9 7")  # edge-entry-over-digit
    assert c.display() == " 7.            "
    assert stack(c) == (7, MAX, 3, 2)


def test_clamped_entry_point_and_eex_start_a_new_number():
    c = run(STACK + "1 2 3 . EEX 9 9 .")  # edge-entry-over-point
    assert c.display() == " .             "
    assert (c.m.x, c.m.y) == (0, MAX)
    c = run(STACK + "1 2 3 . EEX 9 9 EEX")  # edge-entry-over-eex
    assert c.display() == " 1.          00"
    assert (c.m.x, c.m.y) == (1, MAX)


def test_clamped_entry_is_an_ordinary_operand():
    c = run(STACK + "1 2 3 . EEX 9 9 ENTER")  # edge-entry-over-enter
    assert stack(c)[:3] == (MAX, MAX, 3)
    c = run(STACK + "1 2 3 . EEX 9 9 +")  # edge-entry-over-plus
    assert (c.m.x, c.m.y, c.m.lastx) == (MAX, 2, MAX)


def test_the_value_counts_not_the_typed_exponent():
    # 123. EEX 98 is 1.23E100: out of range although the exponent is 98
    c = run("1 2 3 . EEX 9 8")
    assert c.m.x == MAX and c.m.entry is None


def test_the_check_runs_after_every_exponent_digit():
    c = run("4 5 EEX 0 9 9")  # edge-entry-over-third: ends at the third digit
    assert c.display() == " 9.999999999 99"
    c = run("1 ENTER 5 0 EEX 9 9 8")  # edge-entry-over-twodigit: the 8 is a new number
    assert c.display() == " 8.            "
    assert stack(c)[:3] == (8, MAX, 1)


def test_exponent_chs_can_take_the_entry_out_of_range():
    c = run("5 0 EEX CHS 9 9 CHS")  # edge-entry-over-expchs: 50E-99 is fine, 50E99 is not
    assert c.display() == " 9.999999999 99"
    assert c.m.x == MAX


def test_entry_below_1e_minus_99_ends_with_zero():
    c = run(STACK + ". 0 1 EEX 9 9 CHS 7")  # edge-entry-under-digit
    assert stack(c)[:3] == (7, 0, 3)
    c = run(STACK + ". 0 1 EEX 9 9 CHS CHS")  # edge-entry-under-chs
    assert c.display() == " 0.00          "
    assert (c.m.x, c.m.y) == (0, 3)
    c = run(". 0 0 1 EEX CHS 9 9")  # edge-entry-under-expfirst
    assert c.display() == " 0.00          "
    assert c.m.x == 0


def test_program_digit_steps_clamp_without_halting():
    c = run("PRGM f SST A 1 2 3 EEX 9 9 5 R/S RUN A")  # edge-nohalt-entry
    assert (c.m.x, c.m.y) == (5, MAX)
    assert c.display() == " 5.00          "


# --- §5.2 EEX when no nonzero mantissa digit has been typed ---------------------------


def test_eex_on_zero_mantissa_lifts_and_starts_1eex():
    for zero in ("0", "."):  # edge-eex-zero-0, edge-eex-zero-point
        c = run(STACK + "4 ENTER " + zero + " EEX")
        assert c.display() == " 1.          00"
        assert stack(c) == (1, 0, 4, 3)


def test_eex_with_nothing_keyed_replaces_x_as_usual():
    c = run(STACK + "4 ENTER EEX")  # edge-eex-empty
    assert stack(c) == (1, 4, 3, 2)


def test_eex_on_zero_mantissa_after_an_operation_lifts_twice():
    c = run(STACK + "4 + 0 EEX")  # edge-eex-zero-after-plus
    assert stack(c) == (1, 0, 7, 2)


def test_eex_on_zero_mantissa_loses_its_chs():
    c = run("0 . CHS EEX")  # edge-eex-zero-chs
    assert c.display() == " 1.          00"
    assert c.m.x == 1


def test_eex_after_ten_zero_digits_sees_a_zero_mantissa():
    c = run("7 ENTER 0 . 0 0 0 0 0 0 0 0 0 1 EEX 5")  # edge-eex-zero-10digits
    assert stack(c)[:3] == (Decimal("1E5"), 0, 7)


def test_eex_on_zero_mantissa_in_a_program():
    c = run("PRGM f SST A 4 ENTER . EEX R/S RUN A")  # edge-eex-zero-prog
    assert stack(c)[:3] == (1, 0, 4)


def test_second_eex_after_implied_mantissa_finishes_it():
    c = run("7 ENTER EEX 5 EEX")  # edge-eex-implied-second
    assert c.display() == " 1.          00"
    assert stack(c)[:3] == (1, Decimal("1E5"), 7)
    c = run("7 ENTER EEX EEX")  # edge-eex-implied-eexeex
    assert stack(c)[:3] == (1, 1, 7)
    c = run("7 ENTER EEX 5 CHS EEX 3")  # edge-eex-implied-chs
    assert stack(c)[:3] == (Decimal("1E3"), Decimal("1E-5"), 7)


def test_second_eex_after_typed_mantissa_is_ignored():
    c = run("7 ENTER 2 EEX 5 EEX")  # edge-eex-typed-second
    assert c.display() == " 2.          05"
    assert (c.m.x, c.m.y) == (Decimal("2E5"), 7)


# --- §5.3 CHS on a zero mantissa --------------------------------------------------------


def test_chs_is_ignored_while_mantissa_is_zero_and_before_eex():
    c = run("0 CHS 3")  # edge-chs-zero-3
    assert (c.display(), c.m.x) == (" 03.           ", 3)
    c.press("CHS")  # edge-chs-zero-3-chs: a nonzero digit was typed, CHS toggles
    assert (c.display(), c.m.x) == ("-03.           ", -3)
    c = run(". CHS 0 7")  # edge-chs-zero-point
    assert (c.display(), c.m.x) == (" .07           ", Decimal("0.07"))
    c = run("0 CHS 0 0 CHS 2")  # edge-chs-zero-0002
    assert (c.display(), c.m.x) == (" 0002.         ", 2)
    c = run("0 . 0 CHS 5")  # edge-chs-zero-005
    assert (c.display(), c.m.x) == (" 0.05          ", Decimal("0.05"))


# --- properties --------------------------------------------------------------------------

ENTRY_KEYS = [str(d) for d in range(10)] + [".", "EEX", "CHS"]


@given(st.lists(st.sampled_from(ENTRY_KEYS + ["ENTER", "CLX"]), max_size=40),
       st.sampled_from(["", "g DSP DSP 2", "h DSP DSP 9", "DSP 0", "PRGM f SST A"]))
def test_any_entry_sequence_keeps_x_in_range_and_a_15_character_display(keys, setup):
    c = Calculator()
    c.keys(setup.split())
    if c.m.prgm:
        c.keys(keys + ["R/S", "RUN", "A"])  # the same keys as program steps
    else:
        c.keys(keys)
    for v in (c.m.x, c.m.y, c.m.z, c.m.t):
        assert abs(v) <= Decimal("9.999999999E99")
        assert v == 0 or abs(v) >= Decimal("1E-99")
        assert not (v == 0 and v.is_signed())
    assert len(c.display()) == 15
    assert not c.m.error


@given(st.lists(st.sampled_from(ENTRY_KEYS), min_size=1, max_size=30))
def test_entry_display_shows_x_while_keying(keys):
    c = Calculator()
    c.keys(keys)
    e = c.m.entry
    if e is None:
        return  # the entry ended (out of range); X is then a formatted value
    s = c.display()
    mant = s[:12].replace(" ", "")
    shown = Decimal(mant) if mant.strip("-") != "." else Decimal(0)
    if e.has_exp:
        shown = shown.scaleb(int(s[12:].replace(" ", "")))
    assert shown == c.m.x


def test_saved_state_keeps_an_implied_mantissa():
    from hp67.interfaces.repl import calc_from_state, state_dict

    c = calc_from_state(state_dict(run("7 ENTER EEX 5")))
    c.press("EEX")  # still the implied 1E5: the second EEX finishes it (§5.2)
    assert (c.m.x, c.m.y, c.m.z) == (1, Decimal("1E5"), 7)
