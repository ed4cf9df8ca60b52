"""Invariants of the instruction table (the single source of truth)."""

from hp67.cards import card
from hp67.core import ops


def test_no_duplicate_codes_or_names():
    codes = [r.codes for r in ops.TABLE]
    assert len(codes) == len(set(codes))
    names = [r.mnemonic for r in ops.TABLE]
    assert len(names) == len(set(names))


def test_every_row_round_trips_through_mnemonic_and_codes():
    for r in ops.TABLE:
        assert ops.lookup_mnemonic(r.mnemonic) is r, r
        for a in r.aliases:
            assert ops.lookup_mnemonic(a) is r, (a, r)
        if r.programmable:
            assert ops.lookup_codes(r.codes) is r


def test_every_programmable_row_round_trips_through_a_card():
    rows = [r for r in ops.PROGRAMMABLE]
    for start in range(0, len(rows), 224):
        chunk = rows[start:start + 224]
        c = card.Card(steps=[card.Step(r, f"step {i}") for i, r in enumerate(chunk)])
        text = card.format_card(c)
        back = card.parse(text, "t.hp67")
        assert [s.ins for s in back.steps] == chunk
        assert card.format_card(back) == text
        listing = card.format_listing(c)
        assert [s.ins for s in card.parse(listing, "l.txt").steps] == chunk


def test_key_codes_match_the_facts_sheet():
    # facts sheet section 10.13, a sample of rows
    expect = {
        "LBL A": (31, 25, 11), "GTO (i)": (22, 24), "STO+ 3": (33, 61, 3), "GSB (i)": (31, 22, 24),
        "GTO a": (22, 31, 11), "SF 2": (35, 51, 2), "RCL Σ+": (34, 21), "x≷I": (35, 24),
        "P≷S": (31, 42), "-x-": (31, 84), "H.MS+": (35, 83), "N!": (35, 81), "LBL e": (32, 25, 15),
        "DSP (i)": (23, 24), "ISZ (i)": (32, 34), "RC I": (35, 34), "π": (35, 73),
    }
    for name, codes in expect.items():
        assert ops.lookup_mnemonic(name).codes == codes


def test_lift_effects_follow_the_facts_sheet():
    disables = {"ENTER", "CLX", "Σ+", "Σ-"}
    neutral = {"DSP 5", "DSP (i)", "FIX", "SCI", "ENG", "-x-", "STK", "REG", "SPACE", "MERGE"}
    for r in ops.PROGRAMMABLE:
        if r.mnemonic in disables:
            assert r.lift is False, r
        elif r.mnemonic in neutral:
            assert r.lift is None, r
    for name in ("STO 1", "RCL 1", "CL REG", "P≷S", "SF 1", "x=0", "LBL 1", "PAUSE", "RND", "DSZ"):
        assert ops.lookup_mnemonic(name).lift is True, name


def test_instruction_docs_are_generated_from_the_table():
    from pathlib import Path

    from hp67.interfaces import docgen

    doc = Path(__file__).resolve().parents[2] / "docs" / "instructions.md"
    assert doc.read_text(encoding="utf-8") == docgen.markdown(), \
        "run: python -m hp67.interfaces.docgen > docs/instructions.md"
