"""Generate ``docs/instructions.md`` from the instruction table.

    python -m hp67.interfaces.docgen > docs/instructions.md
"""

from __future__ import annotations

from ..core import ops

_LIFT = {True: "enables", False: "disables", None: "neutral"}


def _family_rows() -> list[list[ops.Instruction]]:
    groups: dict[tuple[str, object], list[ops.Instruction]] = {}
    for r in ops.TABLE:
        key = (r.family, r.handler if r.family in ("STO", "RCL", "LBL", "GTO", "GSB", "DSP", "SF", "CF",
                                                  "F?", "digit") or r.family.startswith("STO") else r)
        groups.setdefault(key, []).append(r)
    return list(groups.values())


def markdown() -> str:
    out = [
        "# The HP-67 instruction table",
        "",
        "Generated from `hp67/core/ops.py` by `python -m hp67.interfaces.docgen`; do not edit by hand.",
        "Key codes are as the HP-67 shows them in PRGM mode. *Lift* is the stack-lift",
        "effect (facts sheet section 5); *LAST X* says whether X is saved first.",
        "",
        "| mnemonic | key codes | lift | LAST X | programmable | accepted spellings | notes |",
        "|---|---|---|---|---|---|---|",
    ]
    for group in _family_rows():
        for r in group:
            al = ", ".join(f"`{a}`" for a in r.aliases if a != r.mnemonic)
            doc = (r.handler.__doc__ or r.doc or "").strip().splitlines()[0] if (
                r.handler.__doc__ or r.doc) else ""
            if r.doc and r.doc not in ("function",):
                doc = r.doc if not r.handler.__doc__ else r.handler.__doc__.strip().splitlines()[0]
            doc = doc.replace("|", "\\|")
            out.append(f"| `{r.mnemonic}` | {r.code_text} | {_LIFT[r.lift]} | "
                       f"{'yes' if r.lastx else 'no'} | {'yes' if r.programmable else 'keyboard only'} | "
                       f"{al} | {doc} |")
    out.append("")
    out.append(f"{len(ops.PROGRAMMABLE)} programmable rows, {len(ops.TABLE)} rows in all.")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    import sys

    sys.stdout.write(markdown())
