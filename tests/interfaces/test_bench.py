"""The benchmark's workloads compute what they say (nothing here is timed)."""

from __future__ import annotations

import math

from hp67.interfaces import bench


def test_the_function_loop_runs_every_function_on_a_changing_argument():
    once = bench._program_run(bench.FUNCTIONS, 50)
    assert once() == 11 * 50  # 11 steps a pass; the last DSZ skips GTO A and RTN stops


def test_the_function_loop_sums_the_chain_of_functions():
    from hp67.cards.card import parse
    from hp67.cards.runner import load_into
    from hp67.core import number as N
    from hp67.core.keyboard import Calculator

    calc = Calculator()
    load_into(calc, parse(bench.FUNCTIONS, "<bench>"))
    calc.m.regs[25] = N.num(50)
    calc.press("A")
    deg = math.pi / 180
    # e^ln √cos(sin(1/i °) °) summed over i = 50 … 1 (DEG), in floats
    exact = sum(math.sqrt(math.cos(math.sin(deg / i) * deg)) for i in range(1, 51))
    assert abs(float(calc.m.regs[2]) - exact) < 1e-7 * exact

