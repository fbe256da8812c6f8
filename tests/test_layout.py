"""The code's shape: functions fit on a screen, no path hacks (the import graph:
tests/test_imports.py)."""

from __future__ import annotations

import ast

import pytest

from tests.conftest import ROOT

MAX_FUNCTION_LINES = 80
#: the search loop is one function on purpose (its state lives in locals for speed)
LONG_ALLOWED = {("planner/search/ana_star.py", "AnaStar.run")}


def python_files(*folders: str):
    for folder in folders:
        yield from sorted((ROOT / folder).rglob("*.py"))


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
        for p in python_files("planner", "datagen", "models", "benchmarks", "studies")
        for f in long_functions(p)
    ]
    assert found == [], f"functions longer than {MAX_FUNCTION_LINES} lines: {found}"


@pytest.mark.parametrize(
    "folder", ["planner", "datagen", "models", "benchmarks", "studies", "tests"]
)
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
