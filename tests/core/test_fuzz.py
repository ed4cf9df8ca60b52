"""Fuzzing (issue 9): bad cards, random programs and random key presses.

What is checked (see docs/robustness.md):

* a mutated card, or random text, either parses or raises a CardError whose
  one-line message names the file (and the line, when a line is at fault);
* a random program of up to 224 programmable steps, run with a step limit,
  ends in a stop, an Error, a card wait or the step limit -- never a Python
  exception -- and leaves only valid HP-67 numbers everywhere;
* random physical key sequences (PRGM/RUN included) behave the same way.

The normal run uses a small, bounded number of examples.  The long profile,
``HP67_FUZZ=long python -m pytest tests/core/test_fuzz.py``, runs 25 000 examples
in each of the four fuzz tests (100 000 in all).  ``HP67_FUZZ_EXAMPLES=n``
overrides the per-test count of either profile.
"""

from __future__ import annotations

import os
import re
from decimal import Decimal
from pathlib import Path

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from hp67.cards import card as cardmod
from hp67.cards.runner import load_into
from hp67.core import display as disp
from hp67.core import number as N
from hp67.core import ops
from hp67.core.errors import CardError
from hp67.core.keyboard import TOKENS, Calculator
from hp67.core.state import N_STEPS
from hp67.core.vm import CARD, ERROR, LIMIT, STOPPED, Machine

# --- profiles -----------------------------------------------------------------------

_COMMON = dict(deadline=None, database=None, print_blob=True,
               suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                      HealthCheck.filter_too_much])
settings.register_profile("hp67-fuzz", max_examples=300, **_COMMON)
settings.register_profile("hp67-fuzz-long", max_examples=25_000, **_COMMON)
_PROFILE = "hp67-fuzz-long" if os.environ.get("HP67_FUZZ", "").lower() == "long" else "hp67-fuzz"
FUZZ = settings.get_profile(_PROFILE)
if os.environ.get("HP67_FUZZ_EXAMPLES"):
    FUZZ = settings(FUZZ, max_examples=int(os.environ["HP67_FUZZ_EXAMPLES"]))

ROOT = Path(__file__).resolve().parents[2]
CARD_FILES = sorted((ROOT / "cards").glob("*.hp67"))
CARD_TEXTS = [p.read_text(encoding="utf-8") for p in CARD_FILES]
CARDS = [cardmod.parse(t, p.name) for t, p in zip(CARD_TEXTS, CARD_FILES, strict=True)]

# --- the HP-67 number invariant ------------------------------------------------------

MIN = Decimal("1E-99")


def bad_number(v: object, minus_zero: bool = False) -> str | None:
    """Why ``v`` is not a value an HP-67 can hold (None when it is one).

    A zero with a minus sign is allowed only where ``minus_zero`` says so: in
    Y, Z and T, where x-bar's -0 can travel (docs/edges.md); never in X,
    LAST X, a register or on the tape.
    """
    if not isinstance(v, Decimal):
        return f"not a Decimal: {v!r}"
    if not v.is_finite():
        return f"not finite: {v!r}"
    if v.is_zero():
        return "negative zero" if v.is_signed() and not minus_zero else None
    a = abs(v)
    if a > N.MAX:
        return f"beyond 9.999999999E99: {v!r}"
    if a < MIN:
        return f"nonzero below 1E-99: {v!r}"
    digits = v.as_tuple().digits
    sig = len(digits)
    while sig > 1 and digits[sig - 1] == 0:
        sig -= 1
    if sig > 10:
        return f"more than 10 significant digits: {v!r}"
    return None


def display_ok(text: str) -> bool:
    return isinstance(text, str) and len(text) == 15


def check_machine(m: Machine) -> None:
    """Every number the machine holds is valid; the pointers are in range."""
    problems = []
    for name, v in (("X", m.x), ("Y", m.y), ("Z", m.z), ("T", m.t), ("LAST X", m.lastx)):
        why = bad_number(v, minus_zero=name in ("Y", "Z", "T"))
        if why:
            problems.append(f"{name}: {why}")
    assert len(m.regs) == 26
    for i, v in enumerate(m.regs):
        why = bad_number(v)
        if why:
            problems.append(f"register {i}: {why}")
    for item in m.tape:
        why = bad_number(item.value)
        if why:
            problems.append(f"tape {item.kind} at {item.step:03d}: {why}")
        assert display_ok(item.display), item
    assert not problems, problems
    assert 0 <= m.pc <= N_STEPS, m.pc
    assert len(m.steps) == N_STEPS + 1
    assert len(m.returns) <= 3 and all(0 <= r <= N_STEPS for r in m.returns), m.returns
    assert m.fmt in ("FIX", "SCI", "ENG") and 0 <= m.digits <= 9
    assert m.angle in ("DEG", "RAD", "GRD")
    assert len(m.flags) == 4 and all(isinstance(f, bool) for f in m.flags)
    # the display is a total function of every valid state
    assert display_ok(disp.format_value(m.x, m.fmt, m.digits)), (m.x, m.fmt, m.digits)
    assert display_ok(m.display_value()), m.display_value()


# --- strategies ----------------------------------------------------------------------


@st.composite
def hp_numbers(draw) -> Decimal:
    """Valid HP-67 values, biased to the edges (0, integers, 1E-99, MAX)."""
    kind = draw(st.integers(0, 5))
    if kind == 0:
        return draw(st.sampled_from([N.ZERO, N.ONE, -N.ONE, N.MAX, -N.MAX, MIN, -MIN,
                                     Decimal("0.5"), Decimal("-0.5"), Decimal(69), N.PI]))
    if kind == 1:
        return Decimal(draw(st.integers(-30, 30)))
    if kind == 2:
        return Decimal(draw(st.integers(-10**10 + 1, 10**10 - 1)))
    mant = draw(st.integers(10**9, 10**10 - 1))
    exp = draw(st.integers(-99, 99) if kind == 3 else st.integers(-12, 12))
    v = Decimal(mant).scaleb(exp - 9)
    return -v if draw(st.booleans()) else v


def machine_state(draw, m: Machine) -> None:
    """Give the machine a random valid stack, registers and modes."""
    if draw(st.booleans()):
        m.x, m.y, m.z, m.t, m.lastx = (draw(hp_numbers()) for _ in range(5))
    if draw(st.booleans()):
        m.regs[:] = [draw(hp_numbers()) for _ in range(26)]
    m.fmt = draw(st.sampled_from(["FIX", "SCI", "ENG"]))
    m.digits = draw(st.integers(0, 9))
    m.angle = draw(st.sampled_from(["DEG", "RAD", "GRD"]))
    m.flags[:] = draw(st.lists(st.booleans(), min_size=4, max_size=4))


# Characters a mutation may put in: card syntax, digits, letters, and the awkward ones
# (unicode digits and superscripts that str.isdigit() accepts, line separators, NUL).
ALPHABET = ("0123456789 :;#=.,-+ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefxyz()/*\t"
            "²³¹٣۴߂०×÷≠≤≷↓↑ΣσπéЖ\x00\x0b\x0c\x1c\x85\u2028\r\n\ufeff")
chars = st.text(alphabet=ALPHABET, min_size=0, max_size=6)
NUMBER = re.compile(r"\d+")


@st.composite
def mutated_cards(draw) -> tuple[str, str]:
    i = draw(st.integers(0, len(CARD_TEXTS) - 1))
    name = CARD_FILES[i].name
    lines = CARD_TEXTS[i].splitlines(keepends=True)
    for _ in range(draw(st.integers(1, 6))):
        if not lines:
            break
        kind = draw(st.sampled_from(["delete", "duplicate", "swap", "flip", "insert", "number",
                                     "truncate", "replace", "move"]))
        k = draw(st.integers(0, len(lines) - 1))
        line = lines[k]
        if kind == "delete":
            del lines[k]
        elif kind == "duplicate":
            lines.insert(k, line)
        elif kind == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[k], lines[j] = lines[j], lines[k]
        elif kind == "move":
            j = draw(st.integers(0, len(lines) - 1))
            lines.insert(j, lines.pop(k))
        elif kind in ("flip", "insert"):
            p = draw(st.integers(0, len(line)))
            c = draw(chars)
            lines[k] = line[:p] + c + line[p + (1 if kind == "flip" else 0):]
        elif kind == "number":
            found = list(NUMBER.finditer(line))
            if found:
                mt = draw(st.sampled_from(found))
                new = draw(st.one_of(st.integers(0, 999).map(str),
                                     st.integers(0, 99).map(lambda n: f"{n:02d}"),
                                     st.integers(0, 300).map(lambda n: f"{n:03d}"),
                                     st.text(alphabet="0123456789", max_size=5)))
                lines[k] = line[:mt.start()] + new + line[mt.end():]
        elif kind == "truncate":
            text = "".join(lines)
            lines = text[:draw(st.integers(0, len(text)))].splitlines(keepends=True)
        elif kind == "replace":
            lines[k] = draw(st.text(alphabet=ALPHABET, max_size=40)) + "\n"
    return name, "".join(lines)


def check_parse(text: str, name: str) -> None:
    try:
        got = cardmod.parse(text, name)
    except CardError as e:
        msg = str(e)
        event("CardError" + (" with a line" if e.line is not None else " (whole file)"))
        assert "\n" not in msg and "\r" not in msg, msg
        assert msg.startswith(f"{name}:"), msg
        if e.line is not None:
            assert msg.startswith(f"{name}:{e.line}: "), msg
            assert 1 <= e.line <= max(1, len(text.splitlines())), (e.line, msg)
        assert e.message.strip(), msg
        return
    assert isinstance(got, cardmod.Card | cardmod.DataCard)
    event(f"parsed: {type(got).__name__}")
    if isinstance(got, cardmod.Card):
        assert 1 <= len(got.steps) <= N_STEPS
        assert all(s.ins.programmable for s in got.steps)
        # what parses can be written and read back to the same thing
        again = cardmod.parse(cardmod.format_card(got), name)
        assert [s.ins for s in again.steps] == [s.ins for s in got.steps]
        assert (again.fmt, again.digits, again.angle, again.flags) == \
            (got.fmt, got.digits, got.angle, got.flags)
    else:
        for reg, v in got.regs.items():
            assert bad_number(v) is None, (reg, v)


# --- the fuzz tests -------------------------------------------------------------------


@FUZZ
@given(mutated_cards())
def test_mutated_cards_parse_or_name_file_and_line(case):
    name, text = case
    check_parse(text, name)


@st.composite
def random_card_text(draw) -> str:
    """Random text, often shaped like a card, a data card or a listing."""
    head = draw(st.sampled_from(["", "format: hp67-card 1\n", "format: hp67-data 1\n",
                                 "format: hp67-card 2\n", "# comment\n"]))
    # step lines are numbered in order (so that some cards parse) or at random
    step_line = st.builds(
        lambda n, mn, codes, tail: (n, f"  {mn}  {codes}{tail}\n"),
        st.integers(0, 230), st.sampled_from([i.mnemonic for i in ops.TABLE] + ["FOO", ""]),
        st.lists(st.integers(0, 99).map(lambda c: f"{c:02d}"), max_size=4).map(" ".join),
        st.sampled_from(["", "  ; note", " x"]))
    good_step = st.sampled_from(PROGRAMMABLE).map(
        lambda i: (0, f"  {i.mnemonic}  {i.code_text}\n"))
    listing_line = st.lists(st.integers(0, 99).map(lambda c: f"{c:02d}"), min_size=1,
                            max_size=3).map(lambda cs: (None, " ".join(cs) + "\n"))
    data_line = st.builds(lambda r, v: (None, f"{r} = {v}\n"),
                          st.sampled_from(["R0", "S9", "A", "I", "Q", "r1", ""]),
                          st.sampled_from(["1.5", "-2e99", "1e200", "1e9999999", "1e-9999999",
                                           "nan", "inf", "-0", "abc", "", "1_0", "٣"]))
    header_line = st.builds(lambda k, v: (None, f"{k}: {v}\n"),
                            st.sampled_from(["title", "display", "angle", "flags", "label A",
                                             "label z", "colour", "format"]),
                            st.sampled_from(["FIX 2", "SCI ²", "ENG 12", "RAD", "XYZ", "0 1 0 1",
                                             "0 1", "", "hp67-card 1"]))
    junk = st.text(alphabet=ALPHABET, max_size=30).map(lambda s: (None, s + "\n"))
    lines = draw(st.lists(st.one_of(step_line, good_step, good_step, listing_line, data_line,
                                    header_line, junk), max_size=12))
    in_order = draw(st.booleans())
    out, k = [], 0
    for n, text in lines:
        if n is None:
            out.append(text)
        else:
            k += 1
            out.append(f"{k if in_order else n:03d}{text}")
    return head + "".join(out)


@FUZZ
@given(st.one_of(random_card_text(), st.text(max_size=200)))
def test_random_text_parses_or_gives_card_error(text):
    check_parse(text, "fuzz.hp67")


OUTCOMES = {STOPPED, ERROR, CARD, LIMIT}
PROGRAMMABLE = [ins for ins in ops.PROGRAMMABLE]
LABELLED = [ins for ins in PROGRAMMABLE if ins.family == "LBL"]


@FUZZ
@given(st.data())
def test_random_programs_end_cleanly_with_valid_numbers(data):
    draw = data.draw
    prog = draw(st.lists(st.sampled_from(PROGRAMMABLE), max_size=N_STEPS), label="program")
    # sprinkle labels so that GTO/GSB find targets more often
    for _ in range(draw(st.integers(0, 4))):
        if prog:
            prog[draw(st.integers(0, len(prog) - 1))] = draw(st.sampled_from(LABELLED))
    m = Machine()
    m.set_program(prog)
    machine_state(draw, m)
    m.pc = draw(st.integers(0, N_STEPS))
    limit = draw(st.sampled_from([1, 7, 300, 2000]))
    for _ in range(draw(st.integers(1, 4))):
        why = m.run(limit)
        assert why in OUTCOMES, why
        event(f"run ended: {why}")
        check_machine(m)
        if why == ERROR:
            assert 1 <= m.pc <= N_STEPS  # the pointer stays on the faulting step
            m.error = False
            m.pc = m.pc + 1 if m.pc < N_STEPS else 1
        m.crd = False


@st.composite
def key_sequences(draw) -> list[str]:
    """Random tokens, with runs of digits and prefixes to reach deep states."""
    word = st.one_of(
        st.sampled_from(TOKENS),
        st.sampled_from([["f"], ["g"], ["h"], ["STO"], ["RCL"], ["GTO"], ["DSP"], ["GTO", "."],
                         ["f", "SST"], ["g", "SST"], ["f", "GTO"], ["h", "-"], ["h", "*"],
                         ["PRGM"], ["RUN"], ["R/S"], ["EEX"], ["CHS"], ["SST"], ["h", "SST"],
                         ["A"], ["B"], ["C"], ["D"], ["E"], ["f", "A"], ["f", "E"],
                         ["RUN", "A"], ["RUN", "R/S"]]).map(tuple),
        st.lists(st.sampled_from("0123456789."), min_size=1, max_size=12).map(tuple))
    out: list[str] = []
    for w in draw(st.lists(word, max_size=60)):
        if isinstance(w, tuple):
            out.extend(w)
        else:
            out.append(w)
    return out


@FUZZ
@given(st.data())
def test_random_key_sequences_behave(data):
    draw = data.draw
    calc = Calculator()
    calc.max_steps = 2000
    which = draw(st.integers(-1, len(CARDS) - 1), label="card")
    if which >= 0:
        load_into(calc, CARDS[which])
    machine_state(draw, calc.m)
    keys = draw(key_sequences(), label="keys")
    # user keys and R/S at random places, so that most examples run a program
    for _ in range(draw(st.integers(0, 3))):
        keys.insert(draw(st.integers(0, len(keys))), draw(st.sampled_from("ABCDE") | st.just("R/S")))
    if draw(st.booleans(), label="RUN mode only"):
        keys = [t for t in keys if t != "PRGM"]
    for t in keys:
        calc.press(t)
        assert calc.last_stop in OUTCOMES | {None}, calc.last_stop
        shown = calc.display()
        assert display_ok(shown), shown
    check_machine(calc.m)
    event(f"last run: {calc.last_stop}")
    # a digit entry in progress still holds a valid X
    assert bad_number(calc.m.x) is None


# --- fixed regressions found by the fuzzers ------------------------------------------


@pytest.mark.parametrize("value", ["1e9999999", "-1e9999999", "1e200", "-1e200"])
def test_data_card_huge_values_saturate(value):
    got = cardmod.parse(f"format: hp67-data 1\nR0 = {value}\n", "d.hp67")
    v = got.regs["R0"]
    assert bad_number(v) is None
    assert abs(v) == N.MAX and (v < 0) == value.startswith("-")


@pytest.mark.parametrize("text", [",", "001  31 25 11\n , ,\n", "001\n"])
def test_listing_line_without_codes_is_a_card_error(text):
    # found by the long fuzz run: a listing line of commas only raised IndexError
    with pytest.raises(CardError) as e:
        cardmod.parse(text, "l.hp67")
    assert re.match(r"l\.hp67:\d+: bad key codes", str(e.value)), str(e.value)


@pytest.mark.parametrize("value", ["FIX ²", "SCI ٣", "ENG ¹"])
def test_display_field_with_unicode_digits_is_a_card_error(value):
    text = f"format: hp67-card 1\ndisplay: {value}\n\n001  LBL A  31 25 11\n"
    with pytest.raises(CardError) as e:
        cardmod.parse(text, "u.hp67")
    assert str(e.value).startswith("u.hp67:2: bad display")


@pytest.mark.parametrize("mode", ["FIX", "SCI", "ENG"])
@pytest.mark.parametrize("digits", [0, 2, 8, 9])
def test_display_of_max_has_15_positions(mode, digits):
    # found by the key fuzzer: 9 . 9 9 EEX 9 9 g DSP DSP 0 showed ' 1.          100' (16
    # positions: SCI rounded 9.99E99 up to a three-digit exponent); fixed in display.py
    for v in (N.MAX, -N.MAX, Decimal("9.5E99"), MIN, -MIN):
        assert len(disp.format_value(v, mode, digits)) == 15, (v, mode, digits)


# found by the key fuzzer: H.MS+ with a result of 1E10 or more came back unrounded and
# unsaturated (to_hms returned its high-precision argument); fixed in hms.py
@pytest.mark.parametrize("keys", [
    "9 EEX 9 9 ENTER h .",      # X = 1.8E+100, beyond 9.999999999E99
    "1 EEX 1 0 ENTER . 5 h .",  # X = 10000000000.83333333333333333333333 (33 digits)
])
def test_hms_plus_of_large_values_is_a_valid_number(keys):
    # found by the long key-fuzz run ('A A A A 7 A 7 0 0 0 0 0 0 0 g 0 A A h .')
    calc = Calculator()
    calc.keys(keys.split())
    assert bad_number(calc.m.x) is None, calc.m.x
