"""The package's shape: no import cycles, one home per vocabulary, the product apart from the studies.

Each rule is checked on the real tree and, once, on a small made-up tree that breaks it,
so a rule that could not fail would show here.
"""

from __future__ import annotations

import ast
import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
STUDIES = ROOT / "studies"


def _tool():
    spec = importlib.util.spec_from_file_location("import_graph", ROOT / "tools" / "import_graph.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _write(root: Path, files: dict[str, str]) -> None:
    for rel, text in files.items():
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text, encoding="utf-8")


# ---------------------------------------------------------------- import cycles
def test_the_package_has_no_import_cycle():
    ig = _tool()
    found = ig.cycles(ig.graph())
    assert found == [], f"import cycles (module-level or function-local imports): {found}"


def test_a_cycle_through_a_function_local_import_is_found(tmp_path):
    ig = _tool()
    _write(tmp_path, {
        "pkg/__init__.py": "",
        "pkg/a.py": "from pkg.b import g\n\ndef f():\n    return g()\n",
        "pkg/b.py": "def g():\n    from pkg import a\n    return a\n",
        "pkg/c.py": "from . import a\n",
    })
    assert ig.cycles(ig.graph(tmp_path, "pkg")) == [["pkg.a", "pkg.b"]]


# ---------------------------------------------------------------- small classes
#: no class of the product over this many lines (issue 13: "no class over about 400 lines")
MAX_CLASS_LINES = 400


def test_no_class_is_over_400_lines():
    ig = _tool()
    big = [(n, name) for n, name in ig.class_sizes() if n > MAX_CLASS_LINES]
    assert big == [], f"classes over {MAX_CLASS_LINES} lines: {big}"


def test_a_big_class_is_found(tmp_path):
    ig = _tool()
    body = "".join(f"    def m{i}(self):\n        return {i}\n" for i in range(250))
    _write(tmp_path, {"pkg/__init__.py": "", "pkg/big.py": f"class Big:\n{body}", "pkg/small.py": "class S:\n    x = 1\n"})
    assert [name for n, name in ig.class_sizes(tmp_path, "pkg") if n > MAX_CLASS_LINES] == ["pkg.big.Big"]


# ---------------------------------------------------------------- one vocabulary
def vocabulary_copies(src: Path) -> list[str]:
    """``file:line: NAME`` of every literal tuple, list or set of strings in ``src`` (but
    ``fogwind/vocabulary.py``) that spells one of the vocabulary's collections again."""
    from fogwind import vocabulary as V

    words = {name: frozenset(getattr(V, name)) for name in
             ("UNIT_NAMES", "AXIS_NAMES", "TENSION_STATES", "FAULT_KINDS", "UNIT_FAULTS", "DETECTED_FAULTS")}
    bad = []
    for path in sorted(src.rglob("*.py")):
        if path.relative_to(src).as_posix() == "fogwind/vocabulary.py":
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, (ast.Tuple, ast.List, ast.Set)) and node.elts and all(
                    isinstance(e, ast.Constant) and isinstance(e.value, str) for e in node.elts):
                spelled = frozenset(e.value for e in node.elts)
                bad.extend(f"{path.relative_to(src)}:{node.lineno}: {name}"
                           for name, w in words.items() if spelled == w)
    return bad


def test_the_vocabulary_has_one_home():
    assert vocabulary_copies(SRC) == []


def test_a_copied_vocabulary_is_found(tmp_path):
    _write(tmp_path, {"fogwind/vocabulary.py": "UNIT_NAMES = ('A', 'B')\n",
                      "fogwind/runlog/schema.py": "STATES = ('OFF', 'PASSIVE', 'ACTIVE', 'RIDE', 'RIDE_PREP', "
                                                   "'RIDE_ACTIVE')\nfor u in ['B', 'A']:\n    pass\n"})
    assert vocabulary_copies(tmp_path) == ["fogwind/runlog/schema.py:1: TENSION_STATES",
                                           "fogwind/runlog/schema.py:2: UNIT_NAMES"]


def test_the_vocabulary_is_a_leaf():
    ig = _tool()
    assert ig.graph()["fogwind.vocabulary"] == set()


# ---------------------------------------------------------------- studies apart from the product
def _imports_of(path: Path) -> list[tuple[int, str]]:
    """(line, dotted name) of every import in ``path`` (any depth, relative ones resolved
    only as far as their level: a product module never imports relatively out of src)."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out.extend((node.lineno, a.name) for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.append((node.lineno, node.module))
            out.extend((node.lineno, f"{node.module}.{a.name}") for a in node.names)
    return out


def product_imports_of_studies(src: Path, studies: Path) -> list[str]:
    """``file:line: name`` of every import of a study (the ``studies`` package or one of
    its scripts by module name) in the product tree ``src``."""
    names = {"studies"} | {p.stem for p in studies.glob("*.py")}
    bad = []
    for path in sorted(src.rglob("*.py")):
        for line, name in _imports_of(path):
            if name.split(".")[0] in names:
                bad.append(f"{path.relative_to(src)}:{line}: {name}")
    return bad


def private_names_used_by_studies(studies: Path) -> list[str]:
    """``file:line: name`` of every fogwind module or name a study imports that is not
    public (a leading underscore anywhere in its dotted path)."""
    bad = []
    for path in sorted(studies.rglob("*.py")):
        for line, name in _imports_of(path):
            if name.split(".")[0] == "fogwind" and any(part.startswith("_") for part in name.split(".")):
                bad.append(f"{path.name}:{line}: {name}")
    return bad


def test_the_product_never_imports_a_study():
    assert STUDIES.is_dir() and list(STUDIES.glob("*.py"))
    assert product_imports_of_studies(SRC, STUDIES) == []


def test_studies_use_only_the_public_api():
    assert private_names_used_by_studies(STUDIES) == []


def test_the_separation_rules_can_fail(tmp_path):
    _write(tmp_path, {
        "src/fogwind/x.py": "def f():\n    import studies.fit_thesis\n",
        "src/fogwind/y.py": "from fit_thesis import objective\n",
        "studies/fit_thesis.py": "from fogwind.tension.simulate import _private\nfrom fogwind._secret import x\n",
    })
    assert product_imports_of_studies(tmp_path / "src", tmp_path / "studies") == [
        "fogwind/x.py:2: studies.fit_thesis", "fogwind/y.py:1: fit_thesis", "fogwind/y.py:1: fit_thesis.objective"]
    assert private_names_used_by_studies(tmp_path / "studies") == [
        "fit_thesis.py:1: fogwind.tension.simulate._private", "fit_thesis.py:2: fogwind._secret",
        "fit_thesis.py:2: fogwind._secret.x"]
