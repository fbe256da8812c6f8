"""The library's import graph: every module imports, no cycle, dependencies point one way.

The graph is read from the modules' syntax trees (``import`` and ``from ... import``, absolute
and relative, at module level and inside functions), so an import that runs only on one code
path counts as much as one at the top of the file.
"""

from __future__ import annotations

import ast
import functools
import subprocess
import sys
from pathlib import Path

from tests.conftest import ROOT

PACKAGES = ("planner", "datagen", "models")
#: the planner's entry points: where a ``model=`` reference meets the model registry, the one
#: import of the models package the planner has (inside a function)
ENTRY_POINTS = {"planner.api": {"models.resolve"}, "planner.evaluate": {"models.resolve"}}
HEAVY = ("torch", "lightning", "mlflow")


def module_files(root: Path = ROOT, packages=PACKAGES) -> dict[str, Path]:
    """{dotted module name: file} of every module of ``packages`` under ``root``."""
    out = {}
    for pkg in packages:
        for path in sorted((root / pkg).rglob("*.py")):
            parts = path.relative_to(root).with_suffix("").parts
            out[".".join(parts).removesuffix(".__init__")] = path
    return out


def imports_of(name: str, path: Path, modules) -> set[str]:
    """The modules of ``modules`` that module ``name`` (file ``path``) imports anywhere."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            # ``from pkg import mod`` imports the module pkg.mod where there is one
            targets = [
                f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base for a in node.names
            ]
        else:
            continue
        for t in targets:
            while t and t not in modules:  # ``import a.b.c`` of a name inside a module
                t = t.rpartition(".")[0]
            if t and t != name:
                found.add(t)
    return found


def import_graph(root: Path = ROOT, packages=PACKAGES) -> dict[str, set[str]]:
    """{module: the library modules it imports}."""
    files = module_files(root, packages)
    return {name: imports_of(name, path, files) for name, path in files.items()}


@functools.cache
def library_graph() -> dict[str, set[str]]:
    """The import graph of planner, datagen and models (built once per test session)."""
    return import_graph()


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan), each sorted."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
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
                out.append(sorted(comp))

    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(limit, 10 * len(graph) + 100))
    try:
        for v in sorted(graph):
            if v not in index:
                visit(v)
    finally:
        sys.setrecursionlimit(limit)
    return sorted(out)


def test_every_library_module_imports():
    """Each module of planner, datagen and models imports (in one fresh interpreter)."""
    names = sorted(module_files())
    code = (
        "import importlib, traceback\n"
        f"for m in {names!r}:\n"
        "    try:\n"
        "        importlib.import_module(m)\n"
        "    except Exception:\n"
        "        print(m, traceback.format_exc(limit=1).splitlines()[-1])\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.strip() == "", f"modules that do not import:\n{out.stdout}"


def test_no_import_cycle():
    found = cycles(library_graph())
    assert found == [], "import cycles:\n" + "\n".join(" <-> ".join(c) for c in found)


def test_a_cycle_is_found(tmp_path):
    """The graph sees relative, absolute and function-level imports: an injected cycle through
    all three is reported."""
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from .sub import b\n")
    (pkg / "sub" / "b.py").write_text("import pkg.c as c\n")
    (pkg / "c.py").write_text("def f():\n    from pkg.a import x\n")
    (pkg / "d.py").write_text("from pkg import a\n")
    graph = import_graph(tmp_path, ("pkg",))
    assert graph["pkg.d"] == {"pkg.a"} and graph["pkg.a"] == {"pkg.sub.b"}
    assert cycles(graph) == [["pkg.a", "pkg.c", "pkg.sub.b"]]


def test_planner_imports_neither_datagen_nor_models():
    """Dependencies point one way: datagen and models import the planner, never the reverse
    (the entry points' registry lookup apart)."""
    bad = {
        name: sorted(t for t in deps if t.split(".")[0] in ("datagen", "models"))
        for name, deps in library_graph().items()
        if name.split(".")[0] == "planner"
    }
    bad = {k: v for k, v in bad.items() if v and set(v) - ENTRY_POINTS.get(k, set())}
    assert bad == {}, f"planner modules importing datagen/models: {bad}"


def test_planner_entry_chain_loads_no_learning_stack():
    """Importing the planner's entry points and every planner library module loads neither
    torch, Lightning nor MLflow (nor datagen or models)."""
    mods = sorted(module_files(packages=("planner",)))
    code = (
        "import importlib, sys\n"
        f"for m in {mods!r}: importlib.import_module(m)\n"
        f"print(','.join(m for m in {(*HEAVY, 'datagen', 'models')!r} if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.strip() == "", f"planner imports pulled in: {out.stdout.strip()}"
