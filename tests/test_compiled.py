"""Compiled solvers (planner.optimizer.compiled, ``optimizer.jit``): the same answers bit for
bit, the cache reused across optimizers, and a clear fallback where nothing can be compiled.

The NLPs are two-interval transitions (``steps_per_phase=1``): they compile in seconds where the
ten-interval ones take 8-20 s, and exercise the same code."""

from __future__ import annotations

import os
import shutil

import numpy as np
import pytest

from planner.conf import defaults
from planner.errors import CompileWarning, ConfigError
from planner.optimizer import CentroidalOptimizer
from planner.optimizer.compiled import CompileCache
from planner.robot import Robot
from tests.problems import flat_stance, nominal_com, step, wall_palm

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="no C compiler")


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot()


def _optimizer(robot: Robot, jit, **over) -> CentroidalOptimizer:
    conf = {**defaults("optimizer/fast.yaml"), "steps_per_phase": 1, "jit": jit, **over}
    return CentroidalOptimizer(robot, **conf)


def _problems(robot: Robot) -> list:
    st = flat_stance()
    com = nominal_com(st, robot)
    return [
        (st, step(st, "left_foot", 0.1), com, np.zeros(3)),
        (st, step(st, "left_foot", 0.15, 0.02), com, np.array([0.1, 0.05, 0.0])),
        (st, ("left_palm", wall_palm("left_palm", st)), com, np.zeros(3)),
    ]


def _solves(opt: CentroidalOptimizer, problems: list) -> list:
    return [opt.solve_transition(*p) for p in problems]


def _same(a, b) -> bool:
    """Same verdict and the same primal solution, bit for bit."""
    return a.feasible == b.feasible and np.array_equal(a.raw["x"], b.raw["x"])


@pytest.fixture(scope="module")
def compiled(robot, tmp_path_factory):
    """(cache directory, results of a first, compiling optimizer, results uncompiled)."""
    cache = tmp_path_factory.mktemp("jit")
    problems = _problems(robot)
    first = _optimizer(robot, str(cache))
    res = _solves(first, problems)
    assert first.compiled.stats["compiled"] >= 1 and first.compiled.stats["uncompiled"] == 0
    return cache, problems, res, _solves(_optimizer(robot, False), problems), first


def test_compiled_solves_are_bit_for_bit_the_uncompiled_ones(compiled):
    _, _, res, plain, _ = compiled
    assert any(r.feasible for r in res)
    assert all(r.solver == "fatrop" for r in res)  # the compiled fatrop solver gave the verdicts
    for a, b in zip(res, plain, strict=True):
        assert _same(a, b)
        assert a.objective == b.objective


def test_a_new_optimizer_loads_the_cache_and_compiles_nothing(compiled, robot):
    cache, problems, res, _, first = compiled
    entries = sorted(p.name for p in cache.glob("*.casadi"))
    assert len(entries) == first.compiled.stats["compiled"]
    assert len(list(cache.glob("*.so"))) == len(entries)  # one linked library per entry
    again = _optimizer(robot, str(cache))
    res2 = _solves(again, problems)
    n_solvers = len(again.builds) + len(again._fallbacks)
    assert again.compiled.stats == {"compiled": 0, "loaded": n_solvers, "uncompiled": 0}
    assert all(_same(a, b) for a, b in zip(res, res2, strict=True))
    assert sorted(p.name for p in cache.glob("*.casadi")) == entries  # nothing rewritten


def test_the_key_covers_the_options_and_the_formulation(compiled, robot, tmp_path):
    first = compiled[-1]
    key = next(iter(first.builds))
    nlp = first._nlps[key]
    cache = first.compiled
    base = cache.key("centroidal", "fatrop", nlp, {"fatrop": {"tol": 1e-6}})
    assert base == cache.key("centroidal", "fatrop", nlp, {"fatrop": {"tol": 1e-6}})
    assert base != cache.key("centroidal", "fatrop", nlp, {"fatrop": {"tol": 1e-5}})
    assert base != cache.key("centroidal", "ipopt", nlp, {"fatrop": {"tol": 1e-6}})
    other = CompileCache(cache.directory, flags=("-O1", "-ffp-contract=off"))
    assert base != other.key("centroidal", "fatrop", nlp, {"fatrop": {"tol": 1e-6}})
    # another formulation (weights enter the expressions) is another key
    heavier = _optimizer(robot, str(tmp_path), weights={"cop": 2.0})
    heavier.built(key[0], key[1], key[2])
    hkey = next(iter(heavier.builds))
    assert heavier.compiled.stats["compiled"] == 1
    assert cache.key("centroidal", "fatrop", heavier._nlps[hkey], {}) != cache.key(
        "centroidal", "fatrop", nlp, {}
    )


def test_an_unreadable_entry_is_compiled_again(compiled, robot, tmp_path):
    cache, problems, res, _, first = compiled
    for f in cache.glob("*.casadi"):  # truncated entries (their libraries stay where they are)
        (tmp_path / f.name).write_bytes(f.read_bytes()[:100])
    opt = _optimizer(robot, str(tmp_path))
    with pytest.warns(CompileWarning, match="unreadable"):
        res2 = _solves(opt, problems)
    assert opt.compiled.stats["compiled"] == len(first.builds)
    assert opt.compiled.stats["loaded"] == 0
    assert all(_same(a, b) for a, b in zip(res, res2, strict=True))


def test_without_a_compiler_the_solvers_are_built_uncompiled(
    compiled, robot, tmp_path, monkeypatch
):
    _, problems, _, plain, _ = compiled
    monkeypatch.setenv("CC", "no-such-compiler-dyncontact")
    opt = _optimizer(robot, str(tmp_path))
    with pytest.warns(CompileWarning, match="no C compiler 'no-such-compiler-dyncontact'"):
        res = _solves(opt, problems)
    assert opt.compiled.stats["compiled"] == 0 and opt.compiled.stats["uncompiled"] >= 1
    assert all(_same(a, b) for a, b in zip(res, plain, strict=True))
    assert not list(tmp_path.iterdir())


def test_compiling_leaves_no_files_behind(robot, tmp_path, monkeypatch):
    """Nothing in the working directory (CasADi 3.8 writes the generated source there) and only
    the entries in the cache."""
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    cache = tmp_path / "cache"
    st = flat_stance()
    opt = _optimizer(robot, str(cache))
    res = opt.solve_transition(st, step(st, "right_foot", 0.1), nominal_com(st, robot), [0, 0, 0])
    assert res.feasible and opt.compiled.stats["compiled"] >= 1
    assert os.listdir(work) == []
    n = len(list(cache.glob("*.casadi")))
    assert n >= 1
    # each entry: the solver, the library it links and the (empty) lock file of its compilers
    assert sorted(p.suffix for p in cache.iterdir()) == sorted([".casadi", ".so", ".lock"] * n)


def test_jit_setting_is_validated(robot, tmp_path, monkeypatch):
    for bad in (3, "", [1]):
        with pytest.raises(ConfigError, match=r"optimizer\.jit must be false, true or a cache"):
            CentroidalOptimizer(robot, jit=bad)
    assert CentroidalOptimizer(robot).compiled is None  # off by default (fast.yaml)
    # a quoted override or an interpolated variable is a boolean, not a folder named "false"
    for word, on in (("false", False), ("Off", False), ("0", False), ("true", True), ("yes", True)):
        assert (CentroidalOptimizer(robot, jit=word).compiled is not None) is on, word
    monkeypatch.setenv("HOME", str(tmp_path))
    assert CentroidalOptimizer(robot, jit="~/jit").compiled.directory == tmp_path / "jit"


def test_an_unwritable_cache_builds_uncompiled(compiled, robot, tmp_path):
    """A cache directory that cannot be created (here: below a file) costs the speed, not the
    answers."""
    _, problems, _, plain, _ = compiled
    blocker = tmp_path / "file"
    blocker.write_text("")
    opt = _optimizer(robot, str(blocker / "cache"))
    with pytest.warns(CompileWarning, match="compiling failed"):
        res = _solves(opt, problems)
    assert opt.compiled.stats["uncompiled"] >= 1 and opt.compiled.stats["compiled"] == 0
    assert all(_same(a, b) for a, b in zip(res, plain, strict=True))


def test_the_compiled_ipopt_fallback_gives_the_uncompiled_verdict(robot, tmp_path):
    """A transition no solver can make (a 1.2 m step, the certificates off so that the solvers
    decide): fatrop fails, the compiled Ipopt fallback declares it infeasible, and both compiled
    solves are bit for bit the uncompiled ones."""
    over = {"reach_certificate": False, "momentum_certificate": "off"}
    st = flat_stance()
    prob = (st, step(st, "left_foot", 1.2), nominal_com(st, robot), np.zeros(3))
    plain = _optimizer(robot, False, **over).solve_transition(*prob)
    opt = _optimizer(robot, str(tmp_path), **over)
    res = opt.solve_transition(*prob)
    assert res.solver == plain.solver == "ipopt_fallback" and not res.feasible
    assert opt.compiled.stats["compiled"] == 2  # fatrop's solver and the fallback's
    assert _same(res, plain) and res.iterations == plain.iterations
