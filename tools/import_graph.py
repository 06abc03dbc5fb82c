"""The import graph of the fogwind package: its cycles, function-local imports and big classes.

Every ``import`` counts, at module level or inside a function (a function-local import
hides a cycle from Python, not from this graph). An edge from a package to its own
children (``fogwind.machine`` importing ``fogwind.machine.twin``) is not a cycle of
concern and is left out. The same logic as the team's ``shared/tools/import_cycles.py``,
kept here so that ``tests/test_structure.py`` can hold the package to it.

    .venv/bin/python tools/import_graph.py            # JSON: modules, cycles, local imports, biggest classes
"""

from __future__ import annotations

import ast
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"


def modules(src: Path = SRC, package: str = "fogwind") -> dict[str, Path]:
    """Dotted module name -> file, for every ``.py`` file of ``package`` under ``src``."""
    out = {}
    for path in sorted((src / package).rglob("*.py")):
        name = ".".join(path.relative_to(src).with_suffix("").parts)
        out[name.removesuffix(".__init__")] = path
    return out


def _imported(node: ast.AST, module: str, is_package: bool) -> list[str]:
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if isinstance(node, ast.ImportFrom):
        base = node.module or ""
        if node.level:
            parts = module.split(".") if is_package else module.split(".")[:-1]
            base = ".".join(parts[: len(parts) - node.level + 1] + ([base] if base else []))
        return [base] + [f"{base}.{a.name}" for a in node.names]
    return []


def imports(module: str, path: Path, known: dict[str, Path]) -> set[str]:
    """The modules of ``known`` that ``module`` imports anywhere in its file."""
    found = set()
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        for name in _imported(node, module, path.name == "__init__.py"):
            while name and name not in known:
                name = name.rpartition(".")[0]
            if name and name != module and not module.startswith(name + ".") and "." in name:
                found.add(name)
    return found


def graph(src: Path = SRC, package: str = "fogwind") -> dict[str, set[str]]:
    """Module -> the package's modules it imports (a package's edges to its children dropped)."""
    known = modules(src, package)
    g = {m: imports(m, p, known) for m, p in known.items()}
    return {m: {w for w in deps if not w.startswith(m + ".")} for m, deps in g.items()}


def cycles(g: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    counter = [0]
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10_000))

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(g.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in sorted(g):
        if v not in index:
            visit(v)
    return sorted(found)


def local_imports(src: Path = SRC, package: str = "fogwind") -> dict[str, int]:
    """Module -> number of its ``import`` statements of ``package``'s own modules inside a
    function (imports of other packages, kept local so that ``fogwind --help`` stays fast,
    are not counted)."""
    out = {}
    for name, path in modules(src, package).items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        inside = {s for fn in ast.walk(tree) if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef))
                  for s in ast.walk(fn) if isinstance(s, (ast.Import, ast.ImportFrom))}
        n = sum(1 for s in inside if any(m == package or m.startswith(package + ".")
                                         for m in _imported(s, name, path.name == "__init__.py")))
        if n:
            out[name] = n
    return out


def class_sizes(src: Path = SRC, package: str = "fogwind") -> list[tuple[int, str]]:
    """(lines, dotted class name) of every class, largest first."""
    big = []
    for name, path in modules(src, package).items():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ClassDef):
                big.append((node.end_lineno - node.lineno + 1, f"{name}.{node.name}"))
    return sorted(big, reverse=True)


def main() -> None:
    g = graph()
    local = local_imports()
    print(json.dumps({"modules": len(g), "cycles": cycles(g), "function_local_package_imports": sum(local.values()),
                      "biggest_classes": class_sizes()[:5]}, indent=1))


if __name__ == "__main__":
    main()
