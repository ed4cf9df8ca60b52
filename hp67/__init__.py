"""hp67: an HP-67 programmable calculator emulator.

The core API: :class:`hp67.keyboard.Calculator` (press physical keys, read the
display and the state in ``calc.m``), :mod:`hp67.card` (text cards and
listings) and :mod:`hp67.ops` (the instruction table).
"""

from .core.keyboard import Calculator

__all__ = ["Calculator"]
__version__ = "0.1.0"
