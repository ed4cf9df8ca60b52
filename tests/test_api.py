"""The public API: docs/api.md runs as doctests; the API's own promises."""

from __future__ import annotations

import doctest
from decimal import Decimal
from pathlib import Path

import pytest

import hp67

DOCS = Path(__file__).resolve().parent.parent / "docs"


def test_docs_api_md_doctests_pass():
    res = doctest.testfile(str(DOCS / "api.md"), module_relative=False, optionflags=doctest.ELLIPSIS)
    assert res.attempted > 30 and res.failed == 0


def test_package_docstring_doctest_passes():
    res = doctest.testmod(hp67)
    assert res.attempted >= 3 and res.failed == 0


def test_issue_example_prints_five():
    c = hp67.Calculator()
    c.keys("2 ENTER 3 +".split())
    assert c.display().rstrip() == " 5.00" and len(c.display()) == 15


def test_registers_by_name_follow_p_s_physically():
    # facts 8.1: P<>S swaps the banks; S0-S9 name the bank as it sits.
    c = hp67.Calculator()
    c.keys("4 STO 2 f CHS")  # f CHS is P<>S (key code 31 42)
    assert c.register("S2") == Decimal(4) and c.register("R2") == 0
    assert set(c.registers) == {*(f"R{n}" for n in range(10)), *(f"S{n}" for n in range(10)), *"ABCDE", "I"}


def test_store_rounds_to_ten_digits_and_saturates():
    c = hp67.Calculator()
    c.store("R0", "1.23456789012")
    c.store("X", "1e200")
    assert c.register("R0") == Decimal("1.234567890")
    assert c.x == Decimal("9.999999999E99")


@pytest.mark.parametrize("name", ["R10", "S", "Q"])
def test_unknown_register_is_a_clear_input_error(name):
    with pytest.raises(hp67.InputError, match="unknown register"):
        hp67.Calculator().register(name)


def test_store_rejects_what_is_not_a_number():
    c = hp67.Calculator()
    with pytest.raises(hp67.InputError, match="not a number"):
        c.store("R1", "pi")
    assert c.register("R1") == 0


def test_run_digit_label_is_gsb_and_lower_case_is_f_letter():
    c = hp67.Calculator()
    c.keys("PRGM f SST 1 5 h GTO g SST A 7 h GTO RUN")  # LBL 1 5 RTN LBL a 7 RTN
    assert c.run(1).ok and c.x == 5
    assert c.run("a").ok and c.x == 7 and c.y == 5


def test_run_of_a_missing_label_shows_error():
    r = hp67.Calculator().run("a")  # facts 9: f a-e with no such label -> Error
    assert r.reason in ("stop", "error") and r.display.strip() == "Error"


def test_load_card_by_path_and_by_name_are_the_same(tmp_path):
    by_name = hp67.load_card("program5")
    by_path = hp67.load_card(Path(by_name.path))
    assert [s.ins.codes for s in by_name.steps] == [s.ins.codes for s in by_path.steps]


def test_load_card_names_the_bad_line(tmp_path):
    bad = tmp_path / "bad.hp67"
    bad.write_text("hp67-card 1\n001 FROB\n", encoding="utf-8")
    with pytest.raises(hp67.CardError) as e:
        hp67.load_card(bad)
    assert "bad.hp67" in str(e.value)


def test_readme_python_example_runs():
    readme = DOCS.parent / "README.md"
    res = doctest.testfile(str(readme), module_relative=False)
    assert res.attempted >= 4 and res.failed == 0
