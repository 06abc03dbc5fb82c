"""Every public function, class and method of fogwind is documented (python-control's rule).

Public: a module-level function or class without a leading underscore that fogwind defines
(its ``__module__``), and the methods and properties such a class defines without one. A
method may take its docstring from the class or protocol it implements (``inspect.getdoc``
looks there: :class:`fogwind.program.machine_link.MachineLink` documents its methods by
implementing :class:`fogwind.machine.backend.Backend`). A docstring with a numpydoc
``Parameters`` section names exactly the parameters of the function (of ``__init__`` for
a class), as python-control's docstring test demands. Units and signs are what the
docstrings state; the rule here is that there is one to state them in.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re
import types

import pytest

import fogwind

#: conventional method names, documented once here rather than on every class
CONVENTIONAL = {
    "to_json": "the object as JSON-able data (its keys as its class documents them)",
    "render_text": "the object as text for a terminal",
    "register": "an area's CLI module registers its commands on the app (fogwind.cli)",
}


def _modules() -> list[types.ModuleType]:
    names = ["fogwind"] + [m.name for m in pkgutil.walk_packages(fogwind.__path__, "fogwind.")
                           if not m.name.endswith("__main__")]
    return [importlib.import_module(n) for n in names]


def _public(module: types.ModuleType):
    """(dotted name, object) of each public function, class, method and property of ``module``."""
    for name, obj in vars(module).items():
        if name.startswith("_") or not (inspect.isfunction(obj) or inspect.isclass(obj)):
            continue
        if getattr(obj, "__module__", None) != module.__name__:
            continue
        yield f"{module.__name__}.{name}", obj
        if inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if attr.startswith("_") or attr in CONVENTIONAL:
                    continue
                if isinstance(member, property):
                    yield f"{module.__name__}.{name}.{attr}", member
                elif inspect.isfunction(member) or isinstance(member, (staticmethod, classmethod)):
                    yield f"{module.__name__}.{name}.{attr}", getattr(obj, attr)


def _doc(obj) -> str | None:
    if isinstance(obj, property):
        return obj.__doc__
    if inspect.isclass(obj):
        return obj.__dict__.get("__doc__")
    return inspect.getdoc(obj)


def undocumented(modules) -> list[str]:
    """The public names of ``modules`` without a docstring."""
    return [name for m in modules for name, obj in _public(m)
            if not (_doc(obj) or "").strip() and not (inspect.isfunction(obj) and obj.__name__ in CONVENTIONAL)]


def _section_parameters(doc: str) -> list[str] | None:
    """The names a numpydoc ``Parameters`` section lists (None: the docstring has none)."""
    lines = inspect.cleandoc(doc).splitlines()
    for i, line in enumerate(lines[:-1]):
        if line.strip() == "Parameters" and set(lines[i + 1].strip()) == {"-"}:
            names = []
            for entry in lines[i + 2:]:
                if entry.strip() and set(entry.strip()) == {"-"}:
                    names.pop()      # the next section's title was read as a name
                    break
                if entry and not entry.startswith(" "):
                    head = re.split(r"\s+:(?:\s|$)", entry)[0]
                    names += [n.strip().lstrip("*") for n in head.split(",") if re.fullmatch(r"\s*\**\w+\s*", n)]
            return names
    return None


def parameter_mismatches(modules) -> list[str]:
    """``name: documented X, takes Y`` for each numpydoc Parameters section that does not
    list exactly its function's parameters."""
    bad = []
    for m in modules:
        for name, obj in _public(m):
            if isinstance(obj, property):
                continue
            listed = _section_parameters(_doc(obj) or "")
            if listed is None:
                continue
            target = obj.__init__ if inspect.isclass(obj) else obj
            takes = [p for p in inspect.signature(target).parameters if p not in ("self", "cls")]
            if sorted(listed) != sorted(takes):
                bad.append(f"{name}: documented {sorted(listed)}, takes {sorted(takes)}")
    return bad


@pytest.fixture(scope="module")
def modules():
    return _modules()


def test_every_public_function_class_and_method_has_a_docstring(modules):
    missing = undocumented(modules)
    assert missing == [], f"{len(missing)} public names without a docstring: {missing}"


def test_every_parameters_section_names_exactly_the_parameters(modules):
    assert parameter_mismatches(modules) == []


def test_the_rules_can_fail():
    mod = types.ModuleType("fake")

    def documented(x_m: float) -> float:
        """Twice ``x_m`` [m].

        Parameters
        ----------
        x_m : float
            A length [m].
        y_m : float
            Not a parameter.

        Returns
        -------
        float
        """
        return 2 * x_m

    def bare(t_s):
        return t_s

    class Thing:
        def to_json(self):
            return {}

        def size_m(self):
            return 1.0

    for obj in (documented, bare, Thing):
        obj.__module__ = "fake"
        setattr(mod, obj.__name__, obj)
    assert undocumented([mod]) == ["fake.bare", "fake.Thing", "fake.Thing.size_m"]
    assert parameter_mismatches([mod]) == ["fake.documented: documented ['x_m', 'y_m'], takes ['x_m']"]
