"""Replay every firmware vector (tests/vectors, copied from shared/reference)."""

import json
from pathlib import Path

import pytest

from hp67 import vectors

VECTORS = Path(__file__).resolve().parent / "vectors"

# Any vector known to differ from the firmware would be listed here as a strict
# xfail naming the function responsible, so a fix shows at once.  Since hp67
# follows the firmware's own function algorithms (hp67/internal.py, hms.py,
# trig.py, explog.py) the list is empty.
#: Vectors known to differ from the firmware, as strict xfails (none left).
KNOWN_LAST_DIGIT: dict[str, str] = {}


def _all():
    for f in sorted(VECTORS.glob("*.jsonl")):
        with open(f, encoding="utf-8") as fh:
            for line in fh:
                if line.strip():
                    v = json.loads(line)
                    marks = []
                    if v["id"] in KNOWN_LAST_DIGIT:
                        marks.append(pytest.mark.xfail(strict=True, reason=KNOWN_LAST_DIGIT[v["id"]]))
                    yield pytest.param(v, id=f"{f.stem}:{v['id']}", marks=marks)


@pytest.mark.parametrize("vector", list(_all()))
def test_vector(vector):
    bad = vectors.check(vector)
    assert not bad, "; ".join(f"{m.field}: expected {m.expected!r} got {m.got!r}" for m in bad)


def test_vector_count():
    assert sum(1 for _ in _all()) == 7066  # first set 3007, second set 3953, edges 106
