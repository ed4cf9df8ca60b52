"""The one place the web interface imports the rest of hp67 from.

Everything the web package needs of the calculator, the cards, the check
cases, the storage maps and the REPL (its key map and state file) is named
here, so moving the core modules means changing these imports only.
"""

from __future__ import annotations

import io
from pathlib import Path

from ... import card as cardmod
from ...card import Card, DataCard, format_card, format_data, from_machine
from ...checkcases import load_program_data, program_files, run_case
from ...cli import describe_status
from ...cli import main as cli_main
from ...errors import CardError, InputError
from ...keyboard import KEY_CODES, SWITCH, TOKENS, Calculator
from ...number import to_vector
from ...paths import cards_dir
from ...repl import DEFAULT_STATE, KEYSTROKES, Repl, pending_text, step_text
from ...runner import load_data, load_into
from ...state import N_STEPS, REG_INDEX, REG_NAMES
from ...vm import CARD, ERROR, INTERRUPTED, LIMIT

__all__ = [
    "CARD", "DEFAULT_STATE", "ERROR", "INTERRUPTED", "KEYSTROKES", "KEY_CODES", "LIMIT", "N_STEPS",
    "REG_INDEX", "REG_NAMES", "SWITCH", "TOKENS", "Calculator", "Card", "CardError", "DataCard",
    "InputError", "cards_dir", "cli_main", "describe_status", "format_card", "format_data", "from_machine",
    "load_card_file", "load_data", "load_into", "load_program_data", "parse_card", "pending_text",
    "program_files", "restore_state", "run_case", "save_state", "step_text", "to_vector",
]

#: The codes of PAUSE and -x- (a program holding one is stopped at the next step).
PAUSE_CODES = ((35, 72), (31, 84))


def parse_card(text: str, name: str) -> Card | DataCard:
    """A program card, data card or key-code listing from its text (CardError if bad)."""
    return cardmod.parse(text, name)


def load_card_file(path: Path) -> Card | DataCard:
    return cardmod.load(path)


def _quiet_repl(calc: Calculator | None = None) -> Repl:
    return Repl(calc, stdin=io.StringIO(), stdout=io.StringIO())


def save_state(calc: Calculator, program_number: int | None, path: Path) -> None:
    """Write the state file exactly as the REPL's autosave does."""
    r = _quiet_repl(calc)
    r.program_number = program_number
    r.save_state(path)


def restore_state(path: Path) -> tuple[Calculator, int | None]:
    """Read a state file written by the REPL or the web server (InputError if bad)."""
    r = _quiet_repl()
    r.restore_state(path)
    calc = r.calc
    m = calc.m
    m.on_show = m.on_step = None
    return calc, r.program_number
