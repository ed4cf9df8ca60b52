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

# Vectors of rules owned by the other edge branch (wt-entry): digit entry beyond the
# range, EEX and CHS on a zero mantissa (facts 5.1-5.3), prefixes that form no
# instruction (10.14), program memory at its ends (10.11a), F3 on SST digits (10.9a).
# All pass once that branch is merged (checked on a trial merge); strict, so they show
# as XPASS then: delete these lists.
ELSEWHERE_ENTRY = (
    "edge-nohalt-entry", "edge-entry-over-chs", "edge-entry-over-digit", "edge-entry-over-point",
    "edge-entry-over-eex", "edge-entry-over-twodigit", "edge-entry-under-digit",
    "edge-entry-under-chs", "edge-eex-zero-0", "edge-eex-zero-point", "edge-eex-zero-after-plus",
    "edge-eex-zero-chs", "edge-eex-zero-10digits", "edge-eex-zero-prog", "edge-eex-implied-second",
    "edge-eex-implied-eexeex", "edge-eex-implied-chs", "edge-chs-zero-3", "edge-chs-zero-3-chs",
    "edge-chs-zero-point", "edge-chs-zero-005", "edge-mem-bst-001", "edge-mem-bst-001-bst",
    "edge-mem-sst-224", "edge-mem-key224", "edge-mem-key224-sst", "edge-mem-key224-prefix",
    "edge-mem-223-sst-key", "edge-mem-223-key-key", "edge-mem-key224-default",
    "edge-mem-full-key224", "edge-pfx-gto-f-sqrt", "edge-pfx-gto-f-log0", "edge-pfx-gto-f-pct",
    "edge-pfx-rci-gto-f-0", "edge-pfx-gto-f-a-prgm", "edge-pfx-gto-f-9-prgm", "edge-pfx-lbl-f-ln",
    "edge-pfx-lbl-f-a-prgm", "edge-pfx-lbl-f-sigma", "edge-pfx-stoop-div",
    "edge-pfx-stoop-div-prgm", "edge-pfx-gtodot-dot-prgm", "edge-f3-sst-digit", "edge-f3-sst-eex",
    "r2-chaos-0011", "r2-chaos-0036", "r2-chaos-0039", "r2-chaos-0043", "r2-chaos-0046",
    "r2-chaos-0054", "r2-chaos-0062", "r2-chaos-0076", "r2-chaos-0080", "r2-chaos-0088",
    "r2-chaos-0095", "r2-chaos-0108", "r2-chaos-0109", "r2-chaos-0110", "r2-chaos-0111",
    "r2-chaos-0115", "r2-chaos-0116", "r2-chaos-0122", "r2-chaos-0124", "r2-chaos-0128",
    "r2-chaos-0138", "r2-chaos-0145", "r2-chaos-0188", "r2-chaos-0202", "r2-chaos-0205",
    "r2-chaos-0206", "r2-chaos-0210", "r2-chaos-0225", "r2-chaos-0238", "r2-chaos-0242",
    "r2-chaos-0243", "r2-chaos-0260", "r2-chaos-0263", "r2-chaos-0269", "r2-chaos-0280",
    "r2-chaos-0283", "r2-chaos-0297", "r2-chaos-0328", "r2-chaos-0371", "r2-chaos-0378",
    "r2-chaos-0383", "r2-chaos-0384", "r2-chaos-0392", "r2-chaos-0422", "r2-chaos-0437",
    "r2-chaos-0439", "r2-chaos-0443", "r2-chaos-0458", "r2-chaos-0462", "r2-chaos-0473",
    "r2-chaos-0482", "r2-chaos-0485", "r2-chaos-0502", "r2-chaos-0518", "r2-chaos-0520",
    "r2-chaos-0531", "r2-chaos-0550", "r2-chaos-0557", "r2-chaos-0570", "r2-chaos-0578",
    "r2-chaos-0579", "r2-chaos-0585", "r2-chaos-0589", "r2-chaos-0605", "r2-chaos-0608",
    "r2-chaos-0625", "r2-chaos-0633", "r2-chaos-0667", "r2-chaos-0669", "r2-chaos-0686",
    "r2-chaos-0712", "r2-chaos-0752", "r2-chaos-0797", "r2-chaos-0815", "r2-chaos-0819",
    "r2-chaos-0829", "r2-chaos-0830", "r2-chaos-0834", "r2-chaos-0836", "r2-chaos-0840",
    "r2-chaos-0846", "r2-chaos-0847", "r2-chaos-0851", "r2-chaos-0857", "r2-chaos-0880",
    "r2-chaos-0902", "r2-chaos-0907", "r2-chaos-0959", "r2-chaos-0995", "r2-edit-0012",
    "r2-edit-0015", "r2-edit-0016", "r2-edit-0035", "r2-edit-0047", "r2-edit-0049", "r2-edit-0059",
    "r2-edit-0108", "r2-edit-0116", "r2-edit-0119", "r2-edit-0137", "r2-edit-0152", "r2-edit-0184",
    "r2-edit-0185", "r2-edit-0187", "r2-edit-0190", "r2-edit-0196", "r2-edit-0199", "r2-edit-0228",
    "r2-edit-0231", "r2-edit-0235", "r2-edit-0246", "r2-edit-0250", "r2-edit-0252", "r2-edit-0253",
    "r2-edit-0263", "r2-edit-0274", "r2-edit-0275", "r2-edit-0279", "r2-edit-0292", "r2-edit-0295",
    "r2-edit-0297", "r2-edit-0298", "r2-edit-0310", "r2-edit-0311", "r2-edit-0312", "r2-edit-0324",
    "r2-edit-0327", "r2-edit-0330", "r2-edit-0336", "r2-edit-0347", "r2-edit-0358", "r2-edit-0360",
    "r2-edit-0361", "r2-edit-0371", "r2-edit-0374", "r2-edit-0379", "r2-edit-0382", "r2-edit-0385",
    "r2-edit-0395", "r2-edit-0400", "r2-edit-0402", "r2-edit-0407", "r2-edit-0408", "r2-edit-0414",
    "r2-edit-0428", "r2-edit-0434", "r2-edit-0435", "r2-edit-0436", "r2-edit-0448", "r2-edit-0449",
    "r2-edit-0452", "r2-edit-0470", "r2-edit-0495", "r2-edit-0512", "r2-edit-0515", "r2-edit-0517",
    "r2-edit-0519", "r2-edit-0526", "r2-edit-0533", "r2-edit-0563", "r2-edit-0566", "r2-edit-0577",
    "r2-edit-0590", "r2-edit-0593", "r2-edit-0599", "r2-edit-0600", "r2-edit-0603", "r2-edit-0605",
    "r2-edit-0614", "r2-edit-0623", "r2-edit-0636", "r2-edit-0655", "r2-edit-0664", "r2-edit-0665",
    "r2-edit-0669", "r2-edit-0678", "r2-edit-0679", "r2-edit-0685", "r2-edit-0687", "r2-edit-0688",
    "r2-edit-0695", "r2-edit-0699", "r2-edit-0707", "r2-edit-0715", "r2-edit-0716", "r2-edit-0724",
    "r2-edit-0728", "r2-edit-0742", "r2-edit-0758", "r2-edit-0769", "r2-edit-0772", "r2-edit-0784",
    "r2-edit-0790", "r2-edit-0796", "r2-edit-0797", "r2-edit-0813", "r2-edit-0819", "r2-edit-0844",
    "r2-edit-0850", "r2-edit-0851", "r2-edit-0861", "r2-edit-0878", "r2-edit-0890", "r2-edit-0897",
    "r2-edit-0903", "r2-edit-0910", "r2-edit-0918", "r2-edit-0919", "r2-edit-0924", "r2-edit-0932",
    "r2-edit-0937", "r2-edit-0938", "r2-edit-0941", "r2-edit-0949", "r2-edit-0950", "r2-edit-0957",
    "r2-edit-0962", "r2-edit-0966", "r2-edit-0967", "r2-edit-0971", "r2-edit-0977", "r2-prog-0073",
    "r2-prog-0086", "r2-prog-0109", "r2-prog-0116", "r2-prog-0163", "r2-prog-0173", "r2-prog-0193",
    "r2-prog-0220", "r2-prog-0229", "r2-prog-0264", "r2-prog-0316", "r2-prog-0333", "r2-prog-0345",
    "r2-prog-0369", "r2-prog-0383", "r2-prog-0390", "r2-prog-0473", "r2-prog-0591", "r2-prog-0802",
    "r2-prog-0804", "r2-prog-0829", "r2-prog-0903", "r2-prog-0939", "r2-prog-0950", "r2-prog-0956",
    "r2-prog-0957", "r2-wide-0000", "r2-wide-0004", "r2-wide-0016", "r2-wide-0024", "r2-wide-0051",
    "r2-wide-0070", "r2-wide-0080", "r2-wide-0117", "r2-wide-0120", "r2-wide-0151", "r2-wide-0177",
    "r2-wide-0178", "r2-wide-0215", "r2-wide-0260", "r2-wide-0289", "r2-wide-0327", "r2-wide-0342",
    "r2-wide-0357", "r2-wide-0362", "r2-wide-0363", "r2-wide-0375", "r2-wide-0378", "r2-wide-0385",
    "r2-wide-0395", "r2-wide-0400", "r2-wide-0403", "r2-wide-0404", "r2-wide-0414", "r2-wide-0418",
    "r2-wide-0438", "r2-wide-0440", "r2-wide-0442", "r2-wide-0446", "r2-wide-0480", "r2-wide-0490",
    "r2-wide-0504", "r2-wide-0510", "r2-wide-0513", "r2-wide-0559", "r2-wide-0568", "r2-wide-0580",
    "r2-wide-0582", "r2-wide-0586", "r2-wide-0593", "r2-wide-0606", "r2-wide-0610", "r2-wide-0619",
    "r2-wide-0632", "r2-wide-0694", "r2-wide-0712", "r2-wide-0735", "r2-wide-0739", "r2-wide-0756",
    "r2-wide-0758", "r2-wide-0768", "r2-wide-0775", "r2-wide-0807", "r2-wide-0843", "r2-wide-0855",
    "r2-wide-0904", "r2-wide-0908", "r2-wide-0912", "r2-wide-0926", "r2-wide-0933", "r2-wide-0944",
    "r2-wide-0947", "r2-wide-0968", "r2-wide-0972",
)
#: x-bar with n < 0, then yˣ with a non-integer x, is an Error on the firmware (with
#: y = +0 it is 0): apparently a zero with a minus sign, from 0 ÷ −1 or from Σ−.
#: No section of the sheet covers it; docs/edges.md gives the two rules that fit.
UNEXPLAINED = ("r2-chaos-0908",)
PENDING: dict[str, str] = {
    **{i: "digit entry, prefixes, memory ends, F3: the entry branch" for i in ELSEWHERE_ENTRY},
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
