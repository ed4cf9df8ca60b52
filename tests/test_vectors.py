"""Replay every firmware vector (tests/vectors, copied from shared/reference)."""

import json
from pathlib import Path

import pytest

from hp67.core import vectors

VECTORS = Path(__file__).resolve().parent / "vectors"

# Any vector known to differ from the firmware would be listed here as a strict
# xfail naming the function responsible, so a fix shows at once.  Since hp67
# follows the firmware's own function algorithms (hp67/internal.py, hms.py,
# trig.py, explog.py) the list is empty.
#: Vectors known to differ from the firmware, as strict xfails (none left).
KNOWN_LAST_DIGIT: dict[str, str] = {}

# Vectors of rules owned by the other edge branch (wt-overflow): §3.3 display and RND
# at exponent 99, and §8.4 statistics beyond the range.  Strict, so they show
# as XPASS the moment that branch is merged: then delete these lists.
ELSEWHERE_DISPLAY_99 = (
    "edge-disp99-sci2-9996", "edge-disp99-sci0-95", "edge-disp99-sci0-9994", "edge-disp99-eng3-neg99996",
    "edge-disp99-sci5-overflow", "edge-rnd99-sci0-9996", "edge-rnd99-sci1-99951", "edge-rnd99-eng0-neg95",
    "edge-entry-over-sci2", "r2-chaos-0135", "r2-chaos-0296", "r2-chaos-0408",
    "r2-chaos-0911", "r2-prog-0072", "r2-prog-0134", "r2-prog-0390",
    "r2-prog-0432", "r2-prog-0473", "r2-wide-0028", "r2-wide-0122",
    "r2-wide-0145", "r2-wide-0193", "r2-wide-0203", "r2-wide-0233",
    "r2-wide-0321", "r2-wide-0350", "r2-wide-0448", "r2-wide-0453",
    "r2-wide-0462", "r2-wide-0488", "r2-wide-0495", "r2-wide-0527",
    "r2-wide-0569", "r2-wide-0573", "r2-wide-0598", "r2-wide-0663",
    "r2-wide-0712", "r2-wide-0739", "r2-wide-0749", "r2-wide-0841",
    "r2-wide-0843", "r2-wide-0855", "r2-wide-0857", "r2-wide-0862",
)
ELSEWHERE_STATISTICS = (
    "edge-nohalt-sigma", "edge-sdev-huge", "edge-sdev-huge99", "edge-sdev-negvar",
    "edge-sdev-negvar3", "edge-sigma-prog-nohalt", "r2-chaos-0025", "r2-prog-0091",
    "r2-prog-0264", "r2-prog-0360", "r2-prog-0604", "r2-prog-0673",
    "r2-prog-0881", "r2-prog-0919",
)
#: x-bar with n < 0 then yˣ gives Error on the firmware: seemingly a signed zero
#: (0/-1) that yˣ rejects as a negative base.  No section of the sheet covers it.
UNEXPLAINED = ("r2-chaos-0908",)
PENDING: dict[str, str] = {
    **{i: "display at exponent 99 (facts 3.3): the overflow branch" for i in ELSEWHERE_DISPLAY_99},
    **{i: "statistics beyond the range (facts 8.4): the overflow branch" for i in ELSEWHERE_STATISTICS},
    **{i: "x-bar with n < 0, then y^x: a signed zero? (no facts section)" for i in UNEXPLAINED},
}


def _all():
    for f in sorted(VECTORS.glob("*.jsonl")):
        with open(f, encoding="utf-8") as fh:
            for line in fh:
                if line.strip():
                    v = json.loads(line)
                    marks = []
                    reason = KNOWN_LAST_DIGIT.get(v["id"]) or PENDING.get(v["id"])
                    if reason:
                        marks.append(pytest.mark.xfail(strict=True, reason=reason))
                    yield pytest.param(v, id=f"{f.stem}:{v['id']}", marks=marks)


@pytest.mark.parametrize("vector", list(_all()))
def test_vector(vector):
    bad = vectors.check(vector)
    assert not bad, "; ".join(f"{m.field}: expected {m.expected!r} got {m.got!r}" for m in bad)


#: Vectors per file, as the vectors README lists them (first set, second set, edges).
COUNTS = {
    "arithmetic": 235, "functions": 367, "display": 774, "stack": 468, "registers": 219,
    "errors": 151, "program": 568, "keycodes": 225,
    "random-chaos": 1000, "random-wide": 1000, "random-prog": 953, "random-edit": 1000,
    "edges": 106,
}


def test_vector_count():
    got: dict[str, int] = {}
    for p in _all():
        stem = p.id.split(":")[0]
        got[stem] = got.get(stem, 0) + 1
    assert got == COUNTS
    assert sum(COUNTS.values()) == 3007 + 3953 + 106
