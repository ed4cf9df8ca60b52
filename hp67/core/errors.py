"""The three error families, kept apart.

* :class:`CalcError` is a calculator Error: the machine shows ``Error``.
* :class:`InputError` is bad host input (a card, a listing, a command-line
  value); it carries where it happened and becomes a one-line message.
* Anything else is an emulator bug and propagates.
"""

from __future__ import annotations


class CalcError(Exception):
    """An HP-67 Error condition (shown as ``Error`` on the display)."""


class InputError(Exception):
    """Bad input from the user: a file, line or value, with a clear message."""

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None):
        self.message = message
        self.file = file
        self.line = line
        super().__init__(str(self))

    def __str__(self) -> str:
        where = ""
        if self.file is not None:
            where = f"{self.file}:"
            if self.line is not None:
                where += f"{self.line}:"
            where += " "
        elif self.line is not None:
            where = f"line {self.line}: "
        return f"{where}{self.message}"


class CardError(InputError):
    """A malformed card or listing."""
