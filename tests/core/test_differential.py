"""Differential test (style.md, point 8): keys pressed live and the same keys stored
as a program must leave the same state.

Straight-line instructions only (no labels, jumps, tests or card operations), so
the two runs execute the same operations in the same order.  Where the two must
differ by the HP-67's own rules the test says so: keyboard digit entry sets F3
and a program's does not; a result that overflows halts a running program.
"""

from hypothesis import assume, given
from hypothesis import strategies as st

from hp67 import Calculator
from hp67.core import ops
from hp67.interfaces.repl import keyable, keys_for

EXCLUDED_FAMILIES = {"LBL", "GTO", "GSB", "RTN", "R/S", "test", "DSZ", "ISZ", "F?", "W/DATA", "MERGE"}
STRAIGHT = [r for r in ops.PROGRAMMABLE
            if r.family not in EXCLUDED_FAMILIES and r.mnemonic not in ("W/DATA", "MERGE") and keyable(r)]


def _state(m):
    return (m.x, m.y, m.z, m.t, m.lastx, tuple(m.regs), tuple(m.flags[:3]), m.fmt, m.digits, m.angle,
            [(t.kind, t.value) for t in m.tape])


@given(st.lists(st.sampled_from(STRAIGHT), min_size=1, max_size=30),
       st.lists(st.sampled_from(["1", "2", "7", "0", ".", "5"]), min_size=0, max_size=4))
def test_live_keys_and_stored_program_agree(seq, seed_digits):
    # a stack to work on; it ends with x<>y, which enables lift as the program's LBL A does
    setup = seed_digits + ["ENTER", "h", "7"]
    live = Calculator()
    live.keys(setup)
    for ins in seq:
        live.keys(keys_for(ins))
        if live.m.error:
            break

    stored = Calculator()
    stored.keys(setup)
    stored.keys(["PRGM", "f", "SST", "A"])
    for ins in seq:
        stored.keys(keys_for(ins))
    stored.keys(["h", "GTO", "RUN", "A"])
    m = stored.m
    finished = not m.error and m.pc == len(seq) + 3  # halted after the final RTN
    # a result that overflows halts a running program (facts/vectors), not a keyboard key
    assume(finished or m.error)
    assert live.m.error == m.error
    assert _state(live.m) == _state(m)
