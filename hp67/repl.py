"""``hp67 repl``: an interactive HP-67 keypad in the terminal.

A :class:`Repl` is a :mod:`cmd`-style loop over one
:class:`~hp67.keyboard.Calculator`, with injectable ``stdin`` / ``stdout``
(as py65's monitor) so the tests can feed lines and read the output.

A line is either a command (``list``, ``read FILE``, ``help SIN`` ...; the
first word, lower case) or a sequence of *items*, each pressed in turn:

* a physical key token (``f``, ``4``, ``ENTER``, ``R/S``, ``PRGM`` ...);
* a mnemonic from the instruction table (``SIN``, ``STO+ 3``, ``GSB a``,
  ``x<>y``, ``GTO . 005``), pressed as the physical keys its key codes name,
  so it does exactly what the keys do: executed in RUN mode, keyed in as a
  step in PRGM mode;
* a number literal (``1.4007102``, ``-2.5e-3``), pressed digit by digit.

Nothing here computes: every result comes from the Calculator.
"""

from __future__ import annotations

import cmd
import contextlib
import json
import os
import re
import select
import signal
import sys
import threading
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from pathlib import Path

from . import card as cardmod
from . import ops
from .errors import InputError
from .keyboard import F_KEYS, G_KEYS, H_KEYS, KEY_CODES, PLAIN, SWITCH, TOKENS, Calculator
from .number import to_vector
from .ops import BY_CODES, BY_NAME, BY_NAME_EXACT, TABLE, Instruction, lookup_mnemonic
from .state import N_STEPS, REG_INDEX, REG_NAMES, Entry
from .vm import CARD, ERROR, INTERRUPTED, LIMIT

STATE_FORMAT = "hp67-state 1"
DEFAULT_STATE = Path("~/.hp67/state.json")

# --- mapping instructions back to physical keys -------------------------------------------

#: key code -> physical key token (operand codes 00-09 are the digit keys).
CODE_KEYS: dict[int, str] = {code: key for key, code in KEY_CODES.items()}
CODE_KEYS.update({d: str(d) for d in range(10)})


def keys_for(ins: Instruction) -> list[str]:
    """The physical keys whose PRGM-mode display codes are ``ins.codes``."""
    return [CODE_KEYS[c] for c in ins.codes]


_KEYABLE: dict[int, bool] | None = None


def keyable(ins: Instruction) -> bool:
    """Whether pressing :func:`keys_for` in PRGM mode keys exactly this step.

    Decided by trying it on a scratch calculator, so the keyboard itself is the
    authority.  Card-only codes (``LBL (i)``, ``SF 4`` ...) are not keyable.
    """
    global _KEYABLE
    if _KEYABLE is None:
        table: dict[int, bool] = {}
        c = Calculator()
        for row in TABLE:
            if not row.programmable:
                table[id(row)] = True
                continue
            c.m.set_program([])
            c.m.pc = 0
            c.pending = ()
            c.m.prgm = True
            try:
                c.keys(keys_for(row))
            except InputError:
                table[id(row)] = False
                continue
            table[id(row)] = c.m.steps[1] is row and c.m.pc == 1 and c.pending == ()
        _KEYABLE = table
    return _KEYABLE.get(id(ins), False)


# --- parsing a line of items -----------------------------------------------------------------

_NUMBER = re.compile(r"^(-?)(\d+\.?\d*|\.\d+)(?:[eE](-?)(\d{1,2}))?$")
_GTO_DOT = re.compile(r"^(?:GTO)?\.(\d{3})$", re.IGNORECASE)
_STEP3 = re.compile(r"^\d{3}$")


def _multi_names() -> tuple[set[str], dict[str, set[str]]]:
    """First words of multi-word mnemonics, and the words that may follow a word."""
    firsts: set[str] = set()
    follow: dict[str, set[str]] = {}
    for name in BY_NAME_EXACT:
        words = name.split()
        if len(words) > 1:
            firsts.add(words[0].upper())
        for a, b in zip(words, words[1:]):
            follow.setdefault(a.upper(), set()).add(b)
    return firsts, follow


MULTI_FIRST, FOLLOW = _multi_names()
CASELESS_TOKENS = {t.upper(): t for t in TOKENS if len(t) > 1}


@dataclass
class Item:
    """One thing to press: physical keys, or (card-only codes) a step to insert."""

    text: str
    presses: list[str]
    ins: Instruction | None = None
    direct: bool = False  # not keyable: inserted as a card would load it


def number_keys(text: str) -> list[str] | None:
    """``-1.5e-3`` -> ``1 . 5 CHS EEX 3 CHS`` (None if not a number literal)."""
    m = _NUMBER.match(text)
    if not m or (len(text) == 1 and text.isdigit()):
        return None
    neg, mant, eneg, exp = m.groups()
    keys = list(mant)
    if neg:
        keys.append("CHS")
    if exp is not None:
        keys.append("EEX")
        keys.extend(exp)
        if eneg:
            keys.append("CHS")
    return keys


def _lookup_multi(text: str) -> Instruction | None:
    return BY_NAME_EXACT.get(text) or BY_NAME.get(text.upper())


def _ins_item(text: str, ins: Instruction) -> Item:
    if keyable(ins):
        return Item(text, keys_for(ins), ins)
    return Item(text, [], ins, direct=True)


def parse_items(line: str) -> list[Item]:
    """Split a line into items; an unknown word raises :class:`InputError`."""
    words = line.split()
    items: list[Item] = []
    i = 0
    while i < len(words):
        w = words[i]
        # GTO . nnn  (also GTO .nnn and GTO.nnn)
        if w.upper() == "GTO" and i + 2 < len(words) and words[i + 1] == "." \
                and _STEP3.match(words[i + 2]):
            items.append(Item(" ".join(words[i:i + 3]), ["GTO", "."] + list(words[i + 2])))
            i += 3
            continue
        if w.upper() == "GTO" and i + 1 < len(words) and _GTO_DOT.match(words[i + 1]) \
                and words[i + 1].startswith("."):
            d = _GTO_DOT.match(words[i + 1]).group(1)
            items.append(Item(f"GTO .{d}", ["GTO", "."] + list(d)))
            i += 2
            continue
        g = _GTO_DOT.match(w)
        if g and w.upper().startswith("GTO"):
            items.append(Item(w, ["GTO", "."] + list(g.group(1))))
            i += 1
            continue
        # multi-word mnemonics, longest first
        found = False
        if w.upper() in MULTI_FIRST:
            for n in (4, 3, 2):
                if i + n > len(words):
                    continue
                text = " ".join(words[i:i + n])
                ins = _lookup_multi(text)
                if ins is not None:
                    items.append(_ins_item(text, ins))
                    i += n
                    found = True
                    break
        if found:
            continue
        i += 1
        if w in TOKENS:
            items.append(Item(w, [w]))
            continue
        if w.upper() in CASELESS_TOKENS:
            t = CASELESS_TOKENS[w.upper()]
            items.append(Item(w, [t]))
            continue
        nk = number_keys(w)
        if nk is not None:
            items.append(Item(w, nk))
            continue
        if w in ("a", "b", "c", "d", "e"):
            items.append(Item(w, ["f", w.upper()]))  # label keys a-e are f A ... f E
            continue
        ins = lookup_mnemonic(w)
        if ins is not None:
            items.append(_ins_item(w, ins))
            continue
        hint = ""
        if w.upper() in MULTI_FIRST:
            hint = f" ({w} needs its operand, e.g. {_example(w)}; labels a-e are lower case)"
        raise InputError(f"unknown key or mnemonic {w!r}{hint}; type 'help' for the keys")
    return items


def _example(word: str) -> str:
    for name in BY_NAME_EXACT:
        if name.split()[0].upper() == word.upper() and " " in name:
            return name
    return word


# --- rendering --------------------------------------------------------------------------------

_ARITH_NAMES = {61: "+", 51: "-", 71: "×", 81: "÷"}


def pending_text(p: tuple) -> str:
    """The prefix state of the keyboard, as the keys pressed so far."""
    if not p:
        return ""
    kind = p[0]
    if kind == "STOop":
        return f"STO {_ARITH_NAMES.get(p[1], p[1])}"
    if kind == "GTO.":
        return "GTO . " + p[1] + "_" * (3 - len(p[1]))
    named = {"GTOa": "GTO f", "GSBa": "GSB f", "LBLa": "LBL f", "GSB": "GSB", "LBL": "LBL"}
    if kind in named:
        return named[kind]
    return " ".join(str(v) for v in p)


def step_text(calc: Calculator, n: int) -> str:
    """``NNN  CC CC CC  MNEMONIC`` of step n (000 is the top of memory)."""
    if n == 0:
        return "000" + " " * 12 + "(top of memory)"
    ins = calc.m.steps[n]
    return f"{n:03d}  {ins.code_text:<8s}  {ins.mnemonic}"


def display_line(calc: Calculator) -> str:
    """``[ 5.00          ]``; in PRGM mode followed by the step and its mnemonic."""
    line = f"[{calc.display()}]"
    m = calc.m
    if m.prgm and not (m.error or m.crd):
        line += "   " + step_text(calc, m.pc)
    return line


def status_text(calc: Calculator) -> str:
    m = calc.m
    parts = ["PRGM" if m.prgm else "RUN", f"{m.fmt} {m.digits}", m.angle]
    flags = [str(i) for i in range(4) if m.flags[i]]
    parts.append("flags " + (" ".join(flags) if flags else "-"))
    p = pending_text(calc.pending)
    if p:
        parts.append(f"pending: {p}")
    if m.error:
        parts.append("Error (the next key clears it)")
    elif m.crd:
        parts.append("Crd: waiting for a card (wdata FILE writes one; any key cancels)")
    return "  ".join(parts)


def panel_lines(calc: Calculator) -> list[str]:
    m = calc.m
    out = []
    for name, v in (("T", m.t), ("Z", m.z), ("Y", m.y), ("X", m.x)):
        out.append(f"  {name:<6} {to_vector(v):>16}")
    out.append(f"  {'LAST X':<6} {to_vector(m.lastx):>16}    pc {m.pc:03d}"
               + (f"  returns {' '.join(f'{r:03d}' for r in m.returns)}" if m.returns else ""))
    for i in range(0, 26, 4):
        cells = [f"{REG_NAMES[j]:>3} {to_vector(m.regs[j]):>16}" for j in range(i, min(i + 4, 26))]
        out.append("  " + "  ".join(cells))
    return out


# --- save / restore ---------------------------------------------------------------------------


def state_dict(calc: Calculator, extra: dict | None = None) -> dict:
    """The whole calculator state as plain JSON data (exact decimal strings)."""
    m = calc.m
    steps = list(m.steps[1:])
    while steps and steps[-1].codes == (84,):
        steps.pop()
    e = m.entry
    d = {
        "format": STATE_FORMAT,
        "x": str(m.x), "y": str(m.y), "z": str(m.z), "t": str(m.t), "lastx": str(m.lastx),
        "regs": {name: str(v) for name, v in zip(REG_NAMES, m.regs, strict=True)},
        "flags": [bool(f) for f in m.flags],
        "fmt": m.fmt, "digits": m.digits, "angle": m.angle,
        "pc": m.pc, "returns": list(m.returns), "lift": bool(m.lift),
        "prgm": bool(m.prgm), "program_keyed": bool(m.program_keyed),
        "error": bool(m.error), "crd": bool(m.crd),
        "entry": None if e is None else {
            "mantissa": e.mantissa, "negative": e.negative, "has_exp": e.has_exp,
            "exp_digits": e.exp_digits, "exp_negative": e.exp_negative, "ndigits": e.ndigits,
            "implied": e.implied},
        "pending": list(calc.pending),
        "steps": [list(s.codes) for s in steps],
    }
    if extra:
        d.update(extra)
    return d


def _dec(v, what: str) -> Decimal:
    try:
        d = Decimal(str(v))
    except (InvalidOperation, ValueError):
        raise InputError(f"bad number {v!r} for {what}") from None
    if not d.is_finite():
        raise InputError(f"bad number {v!r} for {what}")
    return d


def _need(d: dict, key: str, kind, what: str = ""):
    if key not in d:
        raise InputError(f"missing field {key!r}")
    v = d[key]
    if kind is bool and not isinstance(v, bool):
        raise InputError(f"field {key!r} must be true or false")
    if kind is int and (not isinstance(v, int) or isinstance(v, bool)):
        raise InputError(f"field {key!r} must be an integer")
    if kind in (list, dict, str) and not isinstance(v, kind):
        raise InputError(f"field {key!r} must be a {kind.__name__}")
    return v


def calc_from_state(d: dict) -> Calculator:
    """Build a calculator from :func:`state_dict` data; InputError if malformed."""
    if not isinstance(d, dict) or d.get("format") != STATE_FORMAT:
        raise InputError(f"not an hp67 state file (expected format {STATE_FORMAT!r})")
    c = Calculator()
    m = c.m
    for k in ("x", "y", "z", "t", "lastx"):
        setattr(m, k, _dec(_need(d, k, str), k))
    regs = _need(d, "regs", dict)
    for name in REG_NAMES:
        if name not in regs:
            raise InputError(f"register {name} missing")
        m.regs[REG_INDEX[name]] = _dec(regs[name], name)
    flags = _need(d, "flags", list)
    if len(flags) != 4 or not all(isinstance(f, bool) for f in flags):
        raise InputError("flags must be four true/false values")
    m.flags[:] = flags
    fmt = _need(d, "fmt", str)
    if fmt not in ("FIX", "SCI", "ENG"):
        raise InputError(f"bad display format {fmt!r}")
    digits = _need(d, "digits", int)
    if not 0 <= digits <= 9:
        raise InputError(f"bad display digits {digits!r}")
    angle = _need(d, "angle", str)
    if angle not in ("DEG", "RAD", "GRD"):
        raise InputError(f"bad angle mode {angle!r}")
    m.fmt, m.digits, m.angle = fmt, digits, angle
    pc = _need(d, "pc", int)
    if not 0 <= pc <= N_STEPS:
        raise InputError(f"bad step pointer {pc!r}")
    returns = _need(d, "returns", list)
    if len(returns) > 3 or not all(isinstance(r, int) and 0 <= r <= N_STEPS for r in returns):
        raise InputError("bad return stack")
    steps = []
    for n, codes in enumerate(_need(d, "steps", list), 1):
        if not isinstance(codes, list) or not all(isinstance(c, int) for c in codes):
            raise InputError(f"step {n:03d}: key codes must be a list of integers")
        ins = ops.lookup_codes(tuple(codes))
        if ins is None:
            raise InputError(f"step {n:03d}: unknown key codes {codes}")
        steps.append(ins)
    if len(steps) > N_STEPS:
        raise InputError("more than 224 steps")
    m.set_program(steps)
    m.pc = pc
    m.returns[:] = returns
    m.lift = _need(d, "lift", bool)
    m.prgm = _need(d, "prgm", bool)
    m.program_keyed = _need(d, "program_keyed", bool)
    m.error = bool(d.get("error", False))
    m.crd = bool(d.get("crd", False))
    e = d.get("entry")
    if e is not None:
        try:
            m.entry = Entry(str(e["mantissa"]), bool(e["negative"]), bool(e["has_exp"]),
                            str(e["exp_digits"]), bool(e["exp_negative"]), int(e["ndigits"]),
                            bool(e.get("implied", False)))
        except (AttributeError, KeyError, TypeError, ValueError):
            raise InputError("bad digit entry") from None
        if not re.fullmatch(r"\d*\.?\d*", m.entry.mantissa) or \
                not re.fullmatch(r"\d\d", m.entry.exp_digits):
            raise InputError("bad digit entry")
    pending = d.get("pending", [])
    if not _valid_pending(pending):
        raise InputError(f"bad pending prefix {pending!r}")
    c.pending = tuple(pending)
    return c


_PENDING_1 = {"f", "g", "h", "STO", "RCL", "GTO", "GSB", "DSP", "GTOa", "GSBa", "LBLa", "LBL",
              "SF", "CF", "F?"}


def _valid_pending(p) -> bool:
    if not isinstance(p, list):
        return False
    if not p:
        return True
    if len(p) == 1:
        return p[0] in _PENDING_1
    if len(p) == 2 and p[0] == "STOop":
        return p[1] in _ARITH_NAMES
    if len(p) == 2 and p[0] == "GTO.":
        return isinstance(p[1], str) and len(p[1]) < 3 and (p[1] == "" or p[1].isdigit())
    return False


# --- the single-keystroke key map ---------------------------------------------------------

KEYSTROKES: dict[str, list[str]] = {
    **{str(d): [str(d)] for d in range(10)},
    ".": ["."], "+": ["+"], "-": ["-"], "*": ["*"], "/": ["/"],
    "\r": ["ENTER"], "\n": ["ENTER"], "\x7f": ["CLX"], "\x08": ["CLX"],
    "f": ["f"], "g": ["g"], "h": ["h"],
    **{c: [c] for c in "ABCDE"},
    "s": ["STO"], "r": ["RCL"], "t": ["GTO"], "d": ["DSP"], "i": ["(i)"],
    "n": ["CHS"], "e": ["EEX"], " ": ["R/S"], "z": ["SIGMA+"], ">": ["SST"],
    "P": ["PRGM"], "R": ["RUN"],
}
KEYMODE_HELP = (
    "single-keystroke mode: digits . + - * / act at once; Enter=ENTER Backspace=CLX; "
    "f g h prefixes; A-E user keys; s=STO r=RCL t=GTO d=DSP i=(i) n=CHS e=EEX "
    "z=SIGMA+ >=SST space=R/S; P=PRGM R=RUN; ? this help; q or Esc leaves"
)

COMMANDS = ("help", "list", "panel", "keys", "trace", "read", "write", "wdata", "merge", "load",
            "check", "save", "restore", "set", "show", "tape", "history", "reset", "quit", "exit")
FILE_COMMANDS = ("read", "write", "wdata", "merge", "save", "restore")


class Repl(cmd.Cmd):
    """The keypad session."""

    intro = ("hp67 keypad. Type keys (2 ENTER 3 +), mnemonics (SIN, STO+ 3, GSB a) or "
             "commands; 'help' lists them, 'quit' leaves.")

    def __init__(self, calc: Calculator | None = None, stdin=None, stdout=None, *,
                 state_path: str | Path | None = None, history_path: str | Path | None = None):
        super().__init__(completekey="tab", stdin=stdin, stdout=stdout)
        self.calc = calc or Calculator()
        self.state_path = Path(state_path) if state_path else None
        self.history_path = Path(history_path) if history_path else None
        real = stdin is None or stdin is sys.stdin
        self.interactive = real and _isatty(sys.stdin)
        self.use_rawinput = self.interactive
        self.echo = not self.interactive
        self.show_panel = False
        self.tracing = False
        self.keymode = False
        self.history: list[str] = []
        self.card: cardmod.Card | None = None  # the last program card read or loaded
        self.program_number: int | None = None
        self._interrupted = False
        self._lastlen = 0
        self._readline = None
        self._attach()

    # --- output -------------------------------------------------------------------------

    def out(self, text: str = "") -> None:
        if self.keymode and self._lastlen:
            self.stdout.write("\r" + " " * self._lastlen + "\r")
            self._lastlen = 0
        self.stdout.write(text + "\n")
        self.stdout.flush()

    def show(self) -> None:
        """The display line, the status line and (toggled) the panel."""
        c = self.calc
        self.out(display_line(c))
        self.out(status_text(c))
        if self.show_panel:
            for line in panel_lines(c):
                self.out(line)

    def _attach(self) -> None:
        m = self.calc.m
        m.on_show = self._on_show
        m.on_step = self._on_step if self.tracing else None

    def _on_show(self, item) -> None:
        self.out(f"  tape {item.step:03d} {item.kind:<5} [{item.display}]")

    def _on_step(self, m, pc, ins) -> None:
        self.out(f"  trace {pc:03d}  {ins.code_text:<8s}  {ins.mnemonic:<8s}  x={to_vector(m.x)}"
                 f"  y={to_vector(m.y)}")

    @property
    def prompt(self) -> str:  # type: ignore[override]
        c = self.calc
        p = pending_text(c.pending)
        return ("PRGM" if c.m.prgm else "RUN") + (f" {p}" if p else "") + "> "

    # --- the loop -------------------------------------------------------------------------

    def cmdloop(self, intro=None) -> None:
        self._setup_readline()
        try:
            self.out(self.intro if intro is None else intro)
            self.show()
            while True:
                try:
                    line = self._read_line()
                except KeyboardInterrupt:
                    self.out("^C (type quit to leave)")
                    continue
                except EOFError:
                    self.out("")
                    break
                if self.onecmd(line):
                    break
        finally:
            self._teardown_readline()

    def _read_line(self) -> str:
        if self.use_rawinput:
            return input(self.prompt)
        self.stdout.write(self.prompt)
        self.stdout.flush()
        line = self.stdin.readline()
        if not line:
            raise EOFError
        line = line.rstrip("\r\n")
        if self.echo:
            self.stdout.write(line + "\n")
        return line

    def _setup_readline(self) -> None:
        if not self.use_rawinput:
            return
        try:
            import readline
        except ImportError:  # pragma: no cover - no readline on this platform
            return
        self._readline = readline
        self._old_completer = readline.get_completer()
        self._old_delims = readline.get_completer_delims()
        readline.set_completer(self.complete)
        readline.set_completer_delims(" \t\n")
        if "libedit" in (readline.__doc__ or ""):
            readline.parse_and_bind("bind ^I rl_complete")
        else:
            readline.parse_and_bind("tab: complete")
        if self.history_path and self.history_path.is_file():
            with contextlib.suppress(OSError):
                readline.read_history_file(str(self.history_path))

    def _teardown_readline(self) -> None:
        rl = self._readline
        if rl is None:
            return
        rl.set_completer(self._old_completer)
        rl.set_completer_delims(self._old_delims)
        if self.history_path:
            with contextlib.suppress(OSError):
                self.history_path.parent.mkdir(parents=True, exist_ok=True)
                rl.set_history_length(1000)
                rl.write_history_file(str(self.history_path))

    def emptyline(self) -> bool:
        self.show()
        return False

    def onecmd(self, line: str) -> bool:
        line = line.strip()
        if not line:
            return self.emptyline()
        self.history.append(line)
        word, _, rest = line.partition(" ")
        if word == "?":
            word = "help"
        try:
            if word in COMMANDS:
                return bool(getattr(self, "do_" + word)(rest.strip()))
            self.press_line(line)
        except InputError as e:
            self.out(f"error: {e}")
        except OSError as e:
            self.out(f"error: {e.strerror or e}" + (f": {e.filename}" if e.filename else ""))
        except KeyboardInterrupt:
            self.out("interrupted")
        except Exception as e:  # noqa: BLE001 - one line, never a traceback
            self.out(f"internal error ({type(e).__name__}: {e}); the state is kept")
        return False

    # --- pressing keys --------------------------------------------------------------------

    @contextlib.contextmanager
    def _sigint(self):
        """Ctrl-C while keys are pressed (a program runs): stop the program."""
        self._interrupted = False
        if threading.current_thread() is not threading.main_thread():
            yield
            return

        def handler(_sig, _frame):
            self._interrupted = True
            self.calc.m.stop_requested = True

        m = self.calc.m
        fd = None
        try:
            if self.stdin.isatty():
                fd = self.stdin.fileno()
        except (AttributeError, OSError, ValueError):
            fd = None

        def any_key(_m) -> None:
            # As on the HP-67, pressing a key while a program runs stops it and the
            # key is not executed (a whole line in line mode, one key in key mode).
            try:
                if select.select([fd], [], [], 0)[0]:
                    os.read(fd, 1024)
                    self._interrupted = True
                    m.stop_requested = True
            except (OSError, ValueError):
                pass

        old = signal.signal(signal.SIGINT, handler)
        old_progress = m.on_progress
        if fd is not None:
            m.on_progress = any_key
        try:
            yield
        finally:
            signal.signal(signal.SIGINT, old)
            m.on_progress = old_progress

    def press_line(self, line: str, *, show: bool = True) -> None:
        items = parse_items(line)
        with self._sigint():
            for it in items:
                if self._interrupted:
                    self.out("interrupted: the rest of the line was not pressed")
                    break
                self.press_item(it)
        if show:
            self.show()

    def press_item(self, it: Item) -> None:
        c = self.calc
        m = c.m
        if it.direct:
            assert it.ins is not None
            if m.prgm and m.pc >= N_STEPS:
                c.pending = ()
                self.out(f"note: nothing is keyed at step {N_STEPS} (facts sheet 10.11a)")
            elif m.prgm:
                c.pending = ()
                c.insert_step(it.ins)
                self.out(f"note: {it.ins.mnemonic} ({it.ins.code_text}) cannot be keyed on the "
                         "HP-67; inserted as a card would load it")
            else:
                self.out(f"{it.ins.mnemonic} ({it.ins.code_text}) cannot be keyed on the HP-67 "
                         "keyboard (a card-only code); nothing done")
            return
        for key in it.presses:
            sst_run = key == "SST" and not m.prgm and not c.pending and not m.error and not m.crd
            before = m.pc or 1
            c.last_stop = None
            c.press(key)
            if sst_run and not self.tracing:
                self.out(f"  sst {step_text(c, before)}")
            self._report_stop()
            if self._interrupted:
                break

    def _report_stop(self) -> None:
        c = self.calc
        m = c.m
        why = c.last_stop
        if why == INTERRUPTED:
            if self.interactive:
                self.stdout.write("\n")  # after the terminal's ^C
            self.out(f"stopped (Ctrl-C or a key) at step {m.pc:03d}")
        elif why == LIMIT:
            self.out(f"stopped after the step limit ({c.max_steps:,} steps) at step {m.pc:03d}")
        elif why == ERROR:
            self.out(f"Error at step {m.pc:03d} ({m.steps[m.pc].mnemonic})")
        elif why == CARD:
            self.out("W/DATA: Crd, waiting for a card (wdata FILE writes it)")

    # --- commands -------------------------------------------------------------------------

    def do_quit(self, arg: str) -> bool:
        """quit (or exit, Ctrl-D): leave; the state is saved unless --no-autosave."""
        return True

    do_exit = do_quit

    def do_help(self, arg: str) -> None:
        """help [KEY|MNEMONIC|COMMAND]: the commands, or what a key / instruction does."""
        arg = arg.strip()
        if not arg:
            self.out(self.intro)
            self.out("commands:")
            for name in COMMANDS:
                if name == "exit":
                    continue
                doc = (getattr(self, "do_" + name).__doc__ or "").strip().splitlines()[0]
                self.out(f"  {doc}")
            self.out("keys: " + " ".join(TOKENS))
            self.out("  a number literal (1.5, -2e-3) presses its digits; a-e alone mean f A ... f E")
            self.out("  " + KEYMODE_HELP)
            return
        lines = help_lines(arg)
        if not lines:
            raise InputError(f"no key, mnemonic or command {arg!r}")
        for line in lines:
            self.out(line)

    def do_panel(self, arg: str) -> None:
        """panel [on|off]: show the stack and registers after every line (toggles)."""
        self.show_panel = _on_off(arg, self.show_panel)
        self.out(f"panel {'on' if self.show_panel else 'off'}")
        self.show()

    def do_show(self, arg: str) -> None:
        """show: the display, status, stack and registers once."""
        self.out(display_line(self.calc))
        self.out(status_text(self.calc))
        for line in panel_lines(self.calc):
            self.out(line)

    def do_trace(self, arg: str) -> None:
        """trace on|off: print each program step as it runs (state before the step)."""
        self.tracing = _on_off(arg, self.tracing)
        self._attach()
        self.out(f"trace {'on' if self.tracing else 'off'}")

    def do_list(self, arg: str) -> None:
        """list [FROM [TO]]: print program memory (> marks the current step)."""
        m = self.calc.m
        last = N_STEPS
        while last > 0 and m.steps[last].codes == (84,):
            last -= 1
        parts = arg.split()
        try:
            lo = int(parts[0]) if parts else 0
            hi = int(parts[1]) if len(parts) > 1 else (lo if len(parts) == 1 else last)
        except ValueError:
            raise InputError("list takes step numbers: list [FROM [TO]]") from None
        lo, hi = max(0, lo), min(N_STEPS, hi)
        comments = self._card_comments()
        for n in range(lo, hi + 1):
            mark = ">" if n == m.pc else " "
            line = f"{mark} {step_text(self.calc, n)}"
            if n and comments and n <= len(comments) and comments[n - 1]:
                line = f"{line:<32s}  ; {comments[n - 1]}"
            self.out(line.rstrip())
        if last == 0 and not parts:
            self.out("  (program memory is empty)")

    def _card_comments(self) -> list[str] | None:
        """The loaded card's step comments, while memory still holds that card's program."""
        card = self.card
        if card is None:
            return None
        m = self.calc.m
        ins = card.instructions
        if any(m.steps[i + 1] is not s for i, s in enumerate(ins)) or \
                any(m.steps[i].codes != (84,) for i in range(len(ins) + 1, N_STEPS + 1)):
            return None
        return [s.comment for s in card.steps]

    def do_keys(self, arg: str) -> None:
        """keys: single-keystroke mode (on a terminal): each key acts at once; q leaves."""
        if not self.interactive:
            raise InputError("single-keystroke mode needs a terminal")
        import termios
        import tty

        fd = sys.stdin.fileno()
        old = termios.tcgetattr(fd)
        self.keymode = True
        try:
            tty.setcbreak(fd, termios.TCSADRAIN)  # keys typed ahead are kept
            self.out(KEYMODE_HELP)
            self._redraw()
            while True:
                try:
                    ch = os.read(fd, 1).decode("latin-1")
                except KeyboardInterrupt:
                    break
                if ch in ("", "\x04", "q"):
                    break
                if ch == "\x1b":
                    # a lone Esc leaves; an escape sequence (arrow keys) is swallowed
                    seq = b""
                    while select.select([fd], [], [], 0.05)[0]:
                        seq += os.read(fd, 16)
                    if not seq:
                        break
                    continue
                if ch == "?":
                    self.out(KEYMODE_HELP)
                elif ch in KEYSTROKES:
                    try:
                        self.press_line(" ".join(KEYSTROKES[ch]), show=False)
                    except InputError as e:
                        self.out(f"error: {e}")
                self._redraw()
        finally:
            termios.tcsetattr(fd, termios.TCSADRAIN, old)
            self.keymode = False
            self.stdout.write("\n")
            self._lastlen = 0
        self.show()

    def _redraw(self) -> None:
        line = f"{display_line(self.calc)}  {status_text(self.calc)}"
        pad = max(0, self._lastlen - len(line))
        self.stdout.write("\r" + line + " " * pad)
        self.stdout.flush()
        self._lastlen = len(line)

    def do_set(self, arg: str) -> None:
        """set REG=VALUE ...: store values directly (R0-R9, S0-S9, A-E, I, X Y Z T)."""
        from .runner import parse_assignment, store

        if not arg.strip():
            raise InputError("set REG=VALUE, e.g. set R0=1.5 I=20")
        pairs = [parse_assignment(a) for a in arg.split()]
        for name, v in pairs:
            store(self.calc, name, v)
        self.show()

    def do_tape(self, arg: str) -> None:
        """tape [clear]: the PAUSE / -x- values shown so far."""
        m = self.calc.m
        if arg.strip() == "clear":
            m.tape.clear()
            self.out("tape cleared")
            return
        if not m.tape:
            self.out("(the tape is empty)")
        for t in m.tape:
            self.out(f"  tape {t.step:03d} {t.kind:<5} [{t.display}]")

    def do_history(self, arg: str) -> None:
        """history: the lines typed in this session."""
        for n, line in enumerate(self.history, 1):
            self.out(f"{n:4d}  {line}")

    def do_reset(self, arg: str) -> None:
        """reset: power the calculator off and on (everything cleared)."""
        self.calc = _fresh_like(self.calc)
        self.card = None
        self.program_number = None
        self._attach()
        self.show()

    # cards

    def do_read(self, arg: str) -> None:
        """read FILE: read a program card, a data card or a key-code listing."""
        from .paths import find_card
        from .runner import load_data, load_into

        path = _need_arg(arg, "read FILE")
        c = cardmod.load(find_card(path))
        if isinstance(c, cardmod.DataCard):
            load_data(self.calc, c)
            self.out(f"read data card {path}: {len(c.regs)} registers")
        else:
            load_into(self.calc, c)
            self.calc.pending = ()
            self.card = c
            self.program_number = _program_number(Path(c.path))
            from .cli import describe_status

            self.out(f"read program card {path}: {len(c.steps)} steps, {describe_status(c)}"
                     + (f" - {c.title}" if c.title else ""))
        self.show()

    def do_load(self, arg: str) -> None:
        """load programN: load cards/programN.hp67 with its modes (for check)."""
        from .paths import cards_dir

        name = _need_arg(arg, "load programN")
        if name.isdigit():
            name = f"program{name}"
        p = cards_dir() / (name if name.endswith(".hp67") else f"{name}.hp67")
        if not p.is_file():
            have = " ".join(sorted(q.stem for q in cards_dir().glob("*.hp67")))
            raise InputError(f"no card {name!r} (cards: {have})")
        self.do_read(str(p))

    def do_write(self, arg: str) -> None:
        """write FILE: record program memory and its status on a program card (atomic)."""
        path = _need_arg(arg, "write FILE")
        m = self.calc.m
        c = cardmod.from_machine(m)
        comments = self._card_comments()
        if self.card is not None and comments is not None:
            c.title, c.source, c.labels = self.card.title, self.card.source, dict(self.card.labels)
            for st, text in zip(c.steps, comments, strict=False):
                st.comment = text
        if not c.steps:
            raise InputError("program memory is empty: nothing to write")
        cardmod.save(c, path)
        self.out(f"wrote program card {path}: {len(c.steps)} steps, {c.fmt} {c.digits}, {c.angle}, "
                 "flags " + " ".join("1" if f else "0" for f in c.flags))

    def do_wdata(self, arg: str) -> None:
        """wdata FILE: write the 26 registers on a data card (atomic)."""
        path = _need_arg(arg, "wdata FILE (type W/DATA for the instruction)")
        m = self.calc.m
        regs = {name: m.regs[REG_INDEX[name]] for name in REG_NAMES}
        cardmod.atomic_write(path, cardmod.format_data(regs))
        self.out(f"wrote data card {path}: {len(regs)} registers")
        if m.crd:
            m.crd = False  # the card W/DATA was waiting for has been passed

    def do_merge(self, arg: str) -> None:
        """merge FILE: a program card's steps after the current step; a data card's registers."""
        from .paths import find_card

        path = _need_arg(arg, "merge FILE (type MERGE for the instruction)")
        from .cardreader import CardSlot

        slot = CardSlot(find_card(path))
        slot.merge(self.calc.m)
        self.calc.pending = ()
        self.out(f"merged {path}: " + slot.log[-1].split(" ", 1)[1])
        self.show()

    def do_check(self, arg: str) -> None:
        """check [N]: run program N's appendix G check cases on program memory; paper vs hp67."""
        from .checkcases import load_program_data, program_files, run_case
        from .paths import cards_dir

        number = int(arg) if arg.strip().isdigit() else self.program_number
        if number is None:
            raise InputError("no program loaded: 'load programN' first (or 'check N')")
        data = None
        for p in program_files():
            d = load_program_data(p)
            if int(d.get("program", {}).get("number", -1)) == number:
                data = d
                break
        if data is None:
            raise InputError(f"no check cases for program {number}")
        ref = cardmod.load_program(cards_dir() / data["program"]["card"])
        mine = cardmod.from_machine(self.calc.m)
        # the program in memory, with the status the program's card records
        mine.fmt, mine.digits, mine.angle = ref.fmt, ref.digits, ref.angle
        mine.flags = None if ref.flags is None else list(ref.flags)
        same = _trimmed(mine.instructions) == _trimmed(ref.instructions)
        self.out(f"program {number}: memory {'matches' if same else 'differs from'} "
                 f"{data['program']['card']}")
        good = total = 0
        for case in data.get("check", []):
            r = run_case(number, case, mine)
            total += 1
            good += r.ok
            self.out(f"{r.name}")
            self.out(f"  {'quantity':<40s} {'where':<8s} {'paper':>12s} {'hp67':>12s}")
            for o in r.outputs:
                self.out(f"  {o.quantity[:40]:<40s} {o.where:<8s} {o.paper:>12s} {o.shown:>12s}  "
                         + ("ok" if o.ok else "MISMATCH"))
            if r.error:
                self.out(f"  {r.error}")
        self.out(f"{good}/{total} check cases pass")

    # state

    def do_save(self, arg: str) -> None:
        """save FILE: the whole calculator state as JSON (atomic)."""
        path = _need_arg(arg, "save FILE")
        self.save_state(path)
        self.out(f"saved the state to {path}")

    def do_restore(self, arg: str) -> None:
        """restore FILE: the state written by save (or the autosave file)."""
        path = _need_arg(arg, "restore FILE")
        self.restore_state(path)
        self.out(f"restored the state from {path}")
        self.show()

    def save_state(self, path: str | Path) -> None:
        extra = {"program_number": self.program_number}
        text = json.dumps(state_dict(self.calc, extra), indent=1) + "\n"
        p = Path(path).expanduser()
        p.parent.mkdir(parents=True, exist_ok=True)
        cardmod.atomic_write(p, text)

    def restore_state(self, path: str | Path) -> None:
        p = Path(path).expanduser()
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise InputError("no such file", file=str(p)) from None
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            raise InputError(f"not a JSON state file ({e})", file=str(p)) from None
        except IsADirectoryError:
            raise InputError("is a directory", file=str(p)) from None
        try:
            c = calc_from_state(data)
        except InputError as e:
            raise InputError(e.message, file=str(p)) from None
        c.max_steps = self.calc.max_steps
        self.calc = c
        n = data.get("program_number")
        self.program_number = n if isinstance(n, int) else None
        self.card = None
        self._attach()

    # --- completion -----------------------------------------------------------------------

    def complete(self, text: str, state: int):
        if state == 0:
            rl = self._readline
            if rl is not None:
                line = rl.get_line_buffer()
                beg = rl.get_begidx()
            else:  # pragma: no cover
                line, beg = text, 0
            self._matches = self.completions(line, text, beg)
        try:
            return self._matches[state]
        except IndexError:
            return None

    def completions(self, line: str, text: str, begidx: int) -> list[str]:
        """Candidates for the word ``text`` starting at ``begidx`` of ``line``."""
        before = line[:begidx].split()
        if before and before[0] in COMMANDS:
            cmd_ = before[0]
            if len(before) > 1 and cmd_ != "help":
                return []
            if cmd_ in FILE_COMMANDS:
                return _complete_path(text)
            if cmd_ == "load":
                from .paths import cards_dir
                cands = sorted(p.stem for p in cards_dir().glob("*.hp67"))
            elif cmd_ in ("trace", "panel"):
                cands = ["on", "off"]
            elif cmd_ == "help":
                cands = sorted(set(COMMANDS) | _key_words())
            elif cmd_ == "tape":
                cands = ["clear"]
            else:
                return []
            return _filter(cands, text)
        cands = set(_key_words())
        if not before:
            cands |= set(COMMANDS)
        elif before[-1].upper() in FOLLOW:
            nxt = FOLLOW[before[-1].upper()]
            got = _filter(sorted(nxt), text)
            if got:
                return got
        return _filter(sorted(cands), text)


# --- helpers ------------------------------------------------------------------------------------


def _isatty(f) -> bool:
    try:
        return f.isatty()
    except (AttributeError, ValueError):
        return False


_KEY_WORDS: set[str] | None = None


def _key_words() -> set[str]:
    """Every key token, single-word mnemonic and first word of a multi-word one."""
    global _KEY_WORDS
    if _KEY_WORDS is None:
        words = set(TOKENS)
        for name in BY_NAME_EXACT:
            words.add(name.split()[0] if " " in name else name)
        _KEY_WORDS = words
    return _KEY_WORDS


def _filter(cands, text: str) -> list[str]:
    got = [c for c in cands if c.startswith(text)]
    if not got:
        low = text.lower()
        got = [c for c in cands if c.lower().startswith(low)]
    return got


def _complete_path(text: str) -> list[str]:
    p = Path(text or ".")
    base = p.parent if text and not text.endswith("/") else p
    prefix = "" if text.endswith("/") or not text else p.name
    try:
        entries = sorted(base.expanduser().iterdir())
    except OSError:
        return []
    out = []
    for e in entries:
        if e.name.startswith(prefix):
            shown = (text[: len(text) - len(prefix)] if prefix else text) + e.name
            out.append(shown + ("/" if e.is_dir() else ""))
    return out


def _on_off(arg: str, current: bool) -> bool:
    a = arg.strip().lower()
    if a in ("", "toggle"):
        return not current
    if a in ("on", "1", "yes"):
        return True
    if a in ("off", "0", "no"):
        return False
    raise InputError(f"expected on or off, got {arg!r}")


def _need_arg(arg: str, usage: str) -> str:
    a = arg.strip()
    if not a:
        raise InputError(f"usage: {usage}")
    return os.path.expanduser(a)


def _program_number(path: Path) -> int | None:
    m = re.fullmatch(r"program(\d+)", path.stem)
    return int(m.group(1)) if m else None


def _trimmed(steps: list[Instruction]) -> list[Instruction]:
    steps = list(steps)
    while steps and steps[-1].codes == (84,):
        steps.pop()
    return steps


def _fresh_like(old: Calculator) -> Calculator:
    c = Calculator()
    c.max_steps = old.max_steps
    return c


_KEYBOARD_ONLY = {
    "SST": "RUN: execute the next step; PRGM: move to the next step",
    "BST": "move back one step (RUN and PRGM)",
    "DEL": "PRGM: delete the current step (the pointer moves back one)",
    "CL PRGM": "PRGM: clear program memory, FIX 2, DEG, flags clear",
    "GTO .": "GTO . nnn: move the pointer to step nnn (three digits)",
}
_LIFT = {True: "enables stack lift", False: "disables stack lift", None: "leaves stack lift as it was"}


def instruction_help(ins: Instruction) -> list[str]:
    keys = " ".join(keys_for(ins))
    head = f"{ins.mnemonic}   codes {ins.code_text}   keys: {keys}"
    lines = [head]
    hdoc = (ins.handler.__doc__ or "").strip().splitlines()
    if ins.programmable:
        if hdoc and ins.handler is not ops.op_keyboard:
            lines.append(f"  {hdoc[0]}")
        if ins.doc:
            lines.append(f"  ({ins.doc})")
        effect = [_LIFT[ins.lift], "saves LAST X" if ins.lastx else "LAST X unchanged"]
        if not ins.ends_entry:
            effect.append("does not end digit entry")
        lines.append("  " + "; ".join(effect) + "; programmable"
                     + ("" if keyable(ins) else " (card-only code: cannot be keyed)"))
    else:
        what = _KEYBOARD_ONLY.get(ins.mnemonic, "")
        lines.append(f"  {what}; keyboard only (acts at once, never stored)".replace("  ; ", "  "))
    if ins.aliases:
        lines.append("  also spelled: " + "  ".join(ins.aliases))
    return lines


_KEY_ROLES = {
    "f": "gold prefix f: the function printed above a key",
    "g": "blue prefix g: the function printed below a key",
    "h": "black prefix h: the function printed on the key's face",
    "STO": "STO n / STO (i) / STO + - × ÷ n: store",
    "RCL": "RCL n / RCL (i) / RCL Σ+: recall",
    "GTO": "GTO n, GTO f a, GTO (i); GTO . nnn moves the pointer",
    "DSP": "DSP n / DSP (i): display digits",
    "SST": "single step (RUN: execute one step; PRGM: show the next step)",
    "PRGM": "W/PRGM-RUN switch to PRGM: key in steps",
    "RUN": "W/PRGM-RUN switch to RUN: execute",
}


def key_help(tok: str) -> list[str]:
    if tok in SWITCH:
        return [f"{tok}: {_KEY_ROLES[tok]}"]
    code = KEY_CODES[tok]
    lines = [f"key {tok}   code {code:02d} (row {code // 10}, column {code % 10})"]
    if tok in _KEY_ROLES:
        lines.append(f"  {tok:<8s} {_KEY_ROLES[tok]}")
    elif tok in "ABCDE":
        lines.append(f"  {tok:<8s} user key: runs label {tok} (GSB {tok}); while program memory is "
                     "empty the default function printed above it")
        lines.append(f"  f {tok:<6s} runs label {tok.lower()} (GSB {tok.lower()})")
    elif tok in PLAIN:
        ins = BY_CODES[PLAIN[tok]]
        lines.append(f"  {tok:<8s} {ins.mnemonic:<8s} ({ins.code_text})")
    for pre, table in (("f", F_KEYS), ("g", G_KEYS), ("h", H_KEYS)):
        v = table.get(tok)
        if v is None:
            if pre == "f" and tok == "GTO":
                lines.append("  f GTO    GSB: go to subroutine")
            elif pre == "f" and tok == "SST":
                lines.append("  f SST    LBL: label")
            elif pre == "g" and tok == "GTO":
                lines.append("  g GTO    GSB f: subroutine a-e")
            elif pre == "g" and tok == "SST":
                lines.append("  g SST    LBL f: label a-e")
            elif pre == "h" and tok in ("-", "+", "*"):
                lines.append(f"  h {tok:<6s} {dict(zip('-+*', ('SF', 'CF', 'F?')))[tok]} n: flags")
            continue
        if isinstance(v, str):
            lines.append(f"  {pre} {tok:<6s} {v} (keyboard only)")
        else:
            ins = BY_CODES[v]
            lines.append(f"  {pre} {tok:<6s} {ins.mnemonic:<8s} ({ins.code_text})")
    return lines


def help_lines(name: str) -> list[str]:
    lines: list[str] = []
    if name in COMMANDS:
        doc = (getattr(Repl, "do_" + name).__doc__ or "").strip()
        lines.append(doc)
    if name in TOKENS:
        lines += key_help(name)
    ins = lookup_mnemonic(name)
    if ins is None and name not in TOKENS and name.upper() in CASELESS_TOKENS:
        lines += key_help(CASELESS_TOKENS[name.upper()])
    if ins is not None:
        if lines:
            lines.append("")
        lines += instruction_help(ins)
    elif not lines and name.upper() in MULTI_FIRST:
        rows = sorted({n for n in BY_NAME_EXACT if n.split()[0].upper() == name.upper()
                       and " " in n and BY_NAME_EXACT[n].mnemonic == n})
        lines.append(f"{name} takes an operand: " + "  ".join(rows))
    return lines


# --- the sub-command ---------------------------------------------------------------------------


def cmd_repl(args) -> int:
    """``hp67 repl [--no-autosave] [--state FILE]``."""
    autosave = not getattr(args, "no_autosave", False)
    state = Path(getattr(args, "state", None) or DEFAULT_STATE).expanduser()
    history = state.parent / "history" if autosave else None
    r = Repl(state_path=state if autosave else None, history_path=history)
    if autosave and state.is_file():
        try:
            r.restore_state(state)
            r.out(f"(restored the state saved in {state})")
        except InputError as e:
            # keep what the user had: the unreadable file is moved aside, not overwritten
            kept = state.with_name(state.name + ".unreadable")
            try:
                os.replace(state, kept)
                where = f"; it is kept as {kept}"
            except OSError:
                where = ""
            r.out(f"warning: could not restore {e}{where}; starting fresh")
    try:
        r.cmdloop()
    finally:
        if autosave:
            try:
                r.save_state(state)
                r.out(f"(state saved to {state})")
            except OSError as e:
                r.out(f"warning: could not save the state to {state}: {e.strerror or e}")
    return 0
