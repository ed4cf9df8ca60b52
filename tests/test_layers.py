"""The layers of docs/architecture.md, read from the imports of every module (ast).

core <- cards <- studies <- interfaces, and the top-level API (hp67/__init__,
hp67/api) above them all.  A module may import its own layer and the layers
below; an import against the direction, or any cycle between modules, fails.
"""

from __future__ import annotations

import ast
from pathlib import Path

PKG = Path(__file__).resolve().parent.parent / "hp67"
RANK = {"core": 0, "cards": 1, "studies": 2, "interfaces": 3}
TOP = 4  # hp67/__init__.py, hp67/api.py, hp67/__main__.py


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PKG.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in PKG.rglob("*.py")}


def _resolve(mod: str, is_pkg: bool, node: ast.ImportFrom) -> list[str]:
    if node.level == 0:
        base = node.module or ""
    else:
        parts = mod.split(".")
        if not is_pkg:
            parts = parts[:-1]
        parts = parts[: len(parts) - (node.level - 1)]
        base = ".".join(parts + ([node.module] if node.module else []))
    if not base.startswith("hp67"):
        return []
    return [base] + [f"{base}.{a.name}" for a in node.names]


def imports() -> dict[str, set[str]]:
    """Every hp67 module -> the hp67 modules it imports (anywhere in the file)."""
    mods = _modules()
    out: dict[str, set[str]] = {}
    for name, path in mods.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        found: set[str] = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                cands = _resolve(name, path.name == "__init__.py", node)
            elif isinstance(node, ast.Import):
                cands = [a.name for a in node.names if a.name.startswith("hp67")]
            else:
                continue
            found |= {c for c in cands if c in mods and c != name}
        out[name] = found
    return out


def rank(mod: str) -> int:
    parts = mod.split(".")
    return RANK[parts[1]] if len(parts) > 1 and parts[1] in RANK else TOP


def test_every_module_sits_in_a_layer():
    loose = [m for m in _modules() if rank(m) == TOP and m not in ("hp67", "hp67.api", "hp67.__main__")]
    assert loose == [], f"modules outside the layer packages: {loose}"


def test_no_import_against_the_direction():
    bad = [(a, b) for a, deps in imports().items() for b in deps if rank(b) > rank(a)]
    assert bad == [], "imports against the direction (module -> what it imports): " + repr(bad)


def test_core_imports_nothing_above_it():
    for a, deps in imports().items():
        if rank(a) == 0:
            assert all(rank(b) == 0 for b in deps), (a, deps)


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected sets of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    cycles: list[list[str]] = []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return cycles


def test_no_import_cycles():
    found = cycles(imports())
    assert found == [], f"import cycles: {found}"


def test_the_checker_sees_a_planted_cycle_and_a_wrong_direction(tmp_path, monkeypatch):
    # The rules above must be able to fail: plant a core module importing the studies.
    fake = tmp_path / "hp67"
    (fake / "core").mkdir(parents=True)
    (fake / "studies").mkdir()
    (fake / "__init__.py").write_text("")
    (fake / "core" / "__init__.py").write_text("")
    (fake / "studies" / "__init__.py").write_text("")
    (fake / "core" / "a.py").write_text("from ..studies import b\n")
    (fake / "studies" / "b.py").write_text("from ..core import a\n")
    monkeypatch.setattr(__import__(__name__), "PKG", fake)
    g = imports()
    assert cycles(g) == [["hp67.core.a", "hp67.studies.b"]]
    against = {(a, b) for a, d in g.items() for b in d if rank(b) > rank(a)}
    assert against == {("hp67.core.a", "hp67.studies"), ("hp67.core.a", "hp67.studies.b")}
