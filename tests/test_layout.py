"""The code's shape: dependencies point one way, functions fit on a screen, no path hacks."""

from __future__ import annotations

import ast
import subprocess
import sys

import pytest

from tests.conftest import ROOT

#: entry-point scripts of the planner: the only places allowed to wire a registered model in
PLANNER_ENTRY_POINTS = {"run.py", "evaluate.py"}
MAX_FUNCTION_LINES = 80
#: the search loop is one function on purpose (its state lives in locals for speed)
LONG_ALLOWED = {("planner/search/ana_star.py", "AnaStar.run")}


def python_files(*folders: str):
    for folder in folders:
        yield from sorted((ROOT / folder).rglob("*.py"))


def imported_modules(path) -> set[str]:
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module.split(".")[0])
    return out


def test_planner_library_imports_neither_models_nor_datagen():
    offenders = {
        str(p.relative_to(ROOT)): sorted(imported_modules(p) & {"models", "datagen"})
        for p in python_files("planner")
        if p.name not in PLANNER_ENTRY_POINTS or p.parent != ROOT / "planner"
    }
    offenders = {k: v for k, v in offenders.items() if v}
    assert offenders == {}, f"planner library modules import models/datagen: {offenders}"


def test_planner_import_chain_is_free_of_torch_lightning_mlflow():
    """Importing every planner library module pulls in no learning or tracking stack."""
    mods = [
        ".".join(p.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
        for p in python_files("planner")
        if p.name not in PLANNER_ENTRY_POINTS | {"show.py"}
    ]
    code = (
        "import importlib, sys\n"
        f"for m in {mods!r}: importlib.import_module(m)\n"
        "bad = sorted(m for m in ('torch', 'lightning', 'mlflow', 'models', 'datagen') "
        "if m in sys.modules)\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "", f"planner imports pulled in: {out.stdout.strip()}"


def long_functions(path):
    tree = ast.parse(path.read_text())
    rel = str(path.relative_to(ROOT))

    def visit(node, prefix=""):
        for child in ast.iter_child_nodes(node):
            name = prefix
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                name = f"{prefix}{child.name}"
                if not isinstance(child, ast.ClassDef):
                    n = child.end_lineno - child.lineno + 1
                    if n > MAX_FUNCTION_LINES and (rel, name) not in LONG_ALLOWED:
                        yield f"{rel}:{child.lineno} {name} ({n} lines)"
                name += "."
            yield from visit(child, name)

    yield from visit(tree)


def test_functions_fit_on_a_screen():
    found = [
        f
        for p in python_files("planner", "datagen", "models", "benchmarks")
        for f in long_functions(p)
    ]
    assert found == [], f"functions longer than {MAX_FUNCTION_LINES} lines: {found}"


@pytest.mark.parametrize("folder", ["planner", "datagen", "models", "benchmarks", "tests"])
def test_no_sys_path_edits(folder):
    """The package is installed editable: scripts import it without touching sys.path."""
    hits = [
        str(p.relative_to(ROOT))
        for p in python_files(folder)
        if "sys.path.insert" in p.read_text() and p.name != "test_layout.py"
    ]
    assert hits == []


def test_tests_import_no_other_test_module():
    """Shared test helpers live in tests/conftest.py or tests/problems.py."""
    bad = {
        str(p.relative_to(ROOT)): sorted(
            n.module
            for n in ast.walk(ast.parse(p.read_text()))
            if isinstance(n, ast.ImportFrom) and (n.module or "").startswith("tests.test_")
        )
        for p in python_files("tests")
    }
    assert {k: v for k, v in bad.items() if v} == {}
