"""The card reader: a card file in the slot for W/DATA and MERGE.

* W/DATA with a card in the slot writes the 26 registers to it as a data card
  (atomically); with no card it shows ``Crd`` and waits (facts sheet 11).
* MERGE with a program card keeps memory up to the current step and reads
  the card's steps in after it; a magnetic card holds all 224 steps (the
  unused ones R/S), so the steps after those are R/S, up to step 224.
* MERGE with a data card follows the handbook: only the registers from
  address 0 up to the address in I (int(|I|), the (i) numbering: 0-9 R0-R9,
  10-19 S0-S9, 20-24 A-E, 25 I) are loaded; the others are kept.
* Reading a data card (not merging) loads all registers it holds and sets F3.
"""

from __future__ import annotations

from pathlib import Path

from ..core import number as N
from ..core.state import I_REG, N_STEPS, REG_INDEX, REG_NAMES
from . import card as cardmod


class CardSlot:
    """One card file standing in the reader's slot."""

    def __init__(self, path: str | Path, title: str = "") -> None:
        self.path = Path(path)
        self.title = title
        self.log: list[str] = []

    def attach(self, m) -> None:
        m.card_writer = self.write_data
        m.card_reader = self.merge

    def write_data(self, m) -> bool:
        """Write the registers; refuse (False: the calculator shows Crd) to write
        over a program card, so a W/DATA never destroys a program the user has."""
        if self.path.is_file():
            try:
                old = cardmod.load(self.path)
            except Exception:  # noqa: BLE001 - unreadable: treat as not ours to erase
                old = None
            if not isinstance(old, cardmod.DataCard):
                self.log.append(f"W/DATA refused: {self.path} holds a program card or is not a data card; "
                                "nothing written")
                return False
        regs = {name: m.regs[i] for i, name in enumerate(REG_NAMES)}
        cardmod.atomic_write(self.path, cardmod.format_data(regs, self.title))
        self.log.append(f"W/DATA wrote {self.path}")
        return True

    def merge(self, m, merging: bool = True) -> None:
        c = cardmod.load(self.path)
        if isinstance(c, cardmod.DataCard):
            top = min(N.trunc_abs_int(m.regs[I_REG]), 25) if merging else 25
            for name, v in c.regs.items():
                if REG_INDEX[name] <= top:
                    m.regs[REG_INDEX[name]] = v
            m.flags[3] = True
            self.log.append(f"MERGE read data registers 0-{top} from {self.path}")
            return
        start = m.pc + 1
        room = max(0, N_STEPS - start + 1)
        ins = c.instructions[:room]
        m.set_program(list(m.steps[1:start]) + ins)
        m.program_keyed = True
        self.log.append(f"MERGE wrote steps {start:03d}-{start + len(ins) - 1:03d} from {self.path}")
