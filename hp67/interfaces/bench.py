"""``hp67 bench``: standard workloads, wall time (median of runs), steps per second."""

from __future__ import annotations

import platform
import statistics
import sys
import time
from collections.abc import Callable

from ..cards.card import parse
from ..cards.runner import load_into
from ..core import number as N
from ..core.keyboard import Calculator

LOOP = """format: hp67-card 1
title: tight loop
001  LBL A
002  1
003  +
004  DSZ
005  GTO A
006  RTN
"""

MIXED = """format: hp67-card 1
title: mixed instructions
001  LBL A
002  LBL 1
003  RC I
004  SIN
005  STO+ 1
006  RC I
007  LN
008  STO- 2
009  RCL 3
010  x≷I
011  RCL (i)
012  STO+ 4
013  R↓
014  x≷I
015  DSZ
016  GTO 1
017  RTN
"""


def _program_run(text: str, iterations: int, setup: Callable[[Calculator], None] | None = None):
    card = parse(text, "<bench>")

    def once() -> int:
        calc = Calculator()
        calc.max_steps = None
        load_into(calc, card)
        calc.m.regs[25] = N.num(iterations)
        if setup:
            setup(calc)
        calc.press("A")
        assert not calc.m.error
        return calc.m.steps_run

    return once


def _mixed_setup(calc: Calculator) -> None:
    calc.m.regs[3] = N.num(5)
    calc.m.regs[5] = N.num("1.5")


def _appendix_g() -> int:
    from ..studies.checkcases import run_all

    results = run_all()
    assert all(r.ok for r in results)
    return sum(r.calc.m.steps_run for r in results if r.calc is not None)


def _sweep() -> int:
    from ..studies.procedures import bench_sweep

    return bench_sweep(1000)


def measure(fn: Callable[[], int], repeat: int) -> tuple[int, float]:
    times = []
    steps = 0
    for _ in range(repeat):
        t0 = time.perf_counter()
        steps = fn()
        times.append(time.perf_counter() - t0)
    return steps, statistics.median(times)


def run(quick: bool = False, out=sys.stdout) -> list[tuple[str, int, float]]:
    rep = 1 if quick else 5
    rows: list[tuple[str, int, float]] = []

    def show(name: str, steps: int, t: float, target: str = "") -> None:
        rate = steps / t if t else float("inf")
        out.write(f"{name:<34s} {steps:>12,d} {t * 1000:>11.1f} ms {rate:>14,.0f} /s  {target}\n")
        out.flush()
        rows.append((name, steps, t))

    out.write(f"hp67 bench  (Python {platform.python_version()}, {platform.machine()}, "
              f"{platform.processor() or platform.system()}; median of {rep})\n")
    out.write(f"{'workload':<34s} {'steps':>12s} {'wall':>14s} {'steps/s':>16s}\n")
    n = 200_000 if not quick else 20_000
    s, t = measure(_program_run(LOOP, n), rep)
    show("tight loop (LBL 1 + DSZ GTO)", s, t, "target >= 1,000,000/s")
    s, t = measure(_program_run(MIXED, n // 4, _mixed_setup), rep)
    show("mixed (SIN LN STO+ (i) x≷I)", s, t)
    s, t = measure(_appendix_g, rep)
    show("appendix G replay (all cases)", s, t, "target <= 100 ms")
    try:
        s, t = measure(_sweep, 1 if quick else 3)
        show("1,000-point longitudinal sweep", s, t, "target <= 2 s")
    except ImportError:
        out.write("1,000-point longitudinal sweep     (procedures not available)\n")
    out.write("\ncost growth of the tight loop (steps -> time, time per step)\n")
    sizes = (10**5, 10**6) if quick else (10**5, 10**6, 10**7)
    for total in sizes:
        s, t = measure(_program_run(LOOP, total // 5), 1)
        out.write(f"  {s:>12,d} steps  {t:8.3f} s  {t / s * 1e9:8.1f} ns/step\n")
    return rows
