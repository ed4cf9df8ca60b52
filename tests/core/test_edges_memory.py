"""Program memory at its ends (facts sheet §10.11a) and F3 set by single-stepped
digits (§10.9a).  Expected values are the sheet's examples (``edge-mem-…``,
``edge-f3-…``).
"""

from decimal import Decimal

from hp67 import Calculator

#: 224 digit steps 1 2 ... 9 1 2 ...: step 223 holds 7 and step 224 holds 8.
FULL = "PRGM " + " ".join(str(n % 9 + 1) for n in range(224))


def run(keys: str) -> Calculator:
    c = Calculator()
    c.keys(keys.split())
    return c


# --- §10.11a ---------------------------------------------------------------------------


def test_keying_at_224_stores_nothing():
    c = run("PRGM GTO . 2 2 4 g 1")  # edge-mem-key224: ->P is not keyed
    assert c.display() == " 224         84"
    c.press("SST")  # edge-mem-key224-sst
    assert c.display() == " 001         84"


def test_keying_at_224_collects_and_forgets_prefixes():
    c = run("PRGM GTO . 2 2 4 STO 1 SST")  # edge-mem-key224-prefix
    assert c.display() == " 001         84"
    assert c.pending == ()


def test_keying_at_224_leaves_a_to_e_default():
    c = run("PRGM GTO . 2 2 4 5 RUN 4 A")  # edge-mem-key224-default: A is still 1/x
    assert c.display() == " 0.25          "
    assert c.m.x == Decimal("0.25")


def test_keying_at_223_fills_224_and_the_next_key_is_not_keyed():
    assert run("PRGM GTO . 2 2 3 SST f SST A").display() == " 224         84"  # edge-mem-223-sst-key
    assert run("PRGM GTO . 2 2 3 f SST A CHS").display() == " 224   31 25 11"  # edge-mem-223-key-key


def test_keying_at_full_memory_224_keeps_memory():
    assert run(FULL + " 0").display() == " 224         08"  # edge-mem-full-key224


def test_insertion_loses_step_224_whatever_it_holds():
    c = run("PRGM 1 2 GTO . 2 2 3 5 GTO . 0 0 0 7 GTO . 2 2 4")  # edge-mem-insert-loses224
    assert c.display() == " 224         84"
    assert run(FULL + " GTO . 1 0 0 0 GTO . 2 2 4").display() == " 224         07"  # edge-mem-full-insert
    assert run(FULL + " GTO . 2 2 3 0").display() == " 224         00"  # edge-mem-full-key223


def test_sst_from_224_goes_to_001_in_prgm():
    assert run("PRGM GTO . 2 2 4 SST").display() == " 001         84"  # edge-mem-sst-224


def test_bst_from_001_goes_to_224_in_prgm():
    c = run("PRGM 4 h SST")  # edge-mem-bst-001
    assert c.display() == " 224         84"
    c.keys(["h", "SST"])  # edge-mem-bst-001-bst
    assert c.display() == " 223         84"
    assert run("PRGM GTO . 0 0 0 h SST").display() == " 224         84"  # from 000 as well


def test_sst_and_bst_never_show_000_but_clprgm_and_rtn_do():
    assert run("PRGM 1 2 3 f CLX").display() == " 000           "  # edge-mem-clprgm-000
    assert run("PRGM 1 2 3 RUN h GTO PRGM").display() == " 000           "  # edge-mem-rtn-000
    c = run("PRGM 1 2 3")
    seen = set()
    for _ in range(230):
        c.press("SST")
        seen.add(c.m.pc)
    assert 0 not in seen and len(seen) == 224


def test_del_at_001_shows_000_and_at_224_shows_223():
    c = run("PRGM 1 2 3 GTO . 0 0 1 h CLX")  # edge-mem-del-001
    assert c.display() == " 000           "
    c.press("SST")  # edge-mem-del-001-sst
    assert c.display() == " 001         02"
    c = run("PRGM 1 2 GTO . 2 2 3 5 h CLX")  # edge-mem-del-224
    assert c.display() == " 223         84"
    c.press("SST")  # edge-mem-del-224-sst
    assert c.display() == " 224         84"


def test_run_mode_sst_at_224_executes_it_and_goes_to_001():
    c = run("PRGM 1 2 GTO . 2 2 3 7 RUN GTO . 2 2 4 SST")  # edge-mem-run-sst-224
    assert c.m.x == 7
    c.press("PRGM")  # edge-mem-run-sst-224-prgm
    assert c.display() == " 001         01"


# --- §10.9a -------------------------------------------------------------------------------

F3_PROGRAM = "PRGM f SST A h + 3 {} h * 3 STO 1 h GTO RUN"  # LBL A CF 3 ... F? 3 STO 1 RTN


def test_sst_digit_step_that_starts_a_number_sets_f3():
    c = run(F3_PROGRAM.format("5") + " GTO A SST SST SST R/S")  # edge-f3-sst-digit
    assert c.m.reg("R1") == 5


def test_running_digit_step_does_not_set_f3():
    c = run(F3_PROGRAM.format("5") + " A")  # edge-f3-run-digit
    assert c.m.reg("R1") == 0


def test_sst_eex_step_that_starts_a_number_sets_f3():
    c = run(F3_PROGRAM.format("EEX 5") + " GTO A SST SST SST SST R/S")  # edge-f3-sst-eex
    assert c.m.reg("R1") == Decimal("1E5")



def test_repl_card_only_code_at_224_is_not_inserted_either():
    import io

    from hp67.interfaces.repl import Repl

    out = io.StringIO()
    r = Repl(stdin=io.StringIO("PRGM\nGTO . 224\nLBL (i)\n"), stdout=out)
    r.cmdloop()
    assert r.calc.m.pc == 224
    assert all(s.codes == (84,) for s in r.calc.m.steps[1:])
    assert "nothing is keyed at step 224" in out.getvalue()
