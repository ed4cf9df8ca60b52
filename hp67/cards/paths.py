"""Where the text cards and program data live (checkout or installed copy)."""

from __future__ import annotations

import sys
from pathlib import Path

_CHECKOUT = Path(__file__).resolve().parents[2]  # hp67/cards/paths.py -> checkout


def data_root() -> Path:
    """The folder holding ``cards/`` and ``programs/``."""
    for base in (_CHECKOUT, Path(sys.prefix) / "share" / "hp67"):
        if (base / "cards").is_dir() and (base / "programs").is_dir():
            return base
    return _CHECKOUT


def cards_dir() -> Path:
    return data_root() / "cards"


def programs_dir() -> Path:
    return data_root() / "programs"


def find_card(name: str) -> Path:
    """A card by path, or by name in ``cards/`` (``program4`` -> cards/program4.hp67)."""
    p = Path(name)
    if p.exists():
        return p
    for cand in (cards_dir() / name, cards_dir() / f"{name}.hp67"):
        if cand.exists():
            return cand
    return p
