"""planner.optimizer.heap: a confirmation keeps its freed workspace, with the same solve."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from planner.optimizer import heap

ROOT = Path(__file__).resolve().parents[1]

#: confirms plan 0 of the confirmation benchmark (25 contacts, 235 intervals) in a fresh process;
#: prints the solve's minor page faults, iterations and the bits of its solution
CHILD = r"""
import hashlib, json, resource, sys
import numpy as np
from planner.contact import Contact, Stance
from planner.optimizer import CentroidalOptimizer, heap
from planner.robot import Robot

plan = json.loads(open(sys.argv[1]).read())["plans"][0]
keys = ("effector", "position", "rpy", "surface", "mu")
stances = [Stance(tuple(Contact(*(c[k] for k in keys)) for c in st)) for st in plan["stances"]]
opt = CentroidalOptimizer(Robot())
f0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
res = opt.solve_sequence(stances, plan["com"], np.zeros(3))
faults = resource.getrusage(resource.RUSAGE_SELF).ru_minflt - f0
print(json.dumps({
    "kept": heap.keep_freed_memory(), "faults": faults, "feasible": bool(res.feasible),
    "iterations": res.iterations, "objective": res.objective.hex(),
    "x": hashlib.sha256(np.asarray(res.raw["x"]).tobytes()).hexdigest(),
}))
"""


def _confirm(keep_malloc: bool) -> dict:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1"}
    env.pop("DYNCONTACT_KEEP_MALLOC", None)
    if keep_malloc:
        env["DYNCONTACT_KEEP_MALLOC"] = "1"
    plans = ROOT / "benchmarks" / "data" / "confirmation_plans.json"
    out = subprocess.run(
        [sys.executable, "-c", CHILD, str(plans)], env=env, capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's mallopt")
def test_confirmation_keeps_its_workspace_and_solves_bit_for_bit_the_same():
    """With the thresholds raised the 25-contact confirmation takes the same iterates to the same
    solution, bit for bit, and touches a fraction of the fresh pages it touches without."""
    kept, plain = _confirm(keep_malloc=False), _confirm(keep_malloc=True)
    assert kept["kept"] is True and plain["kept"] is False
    assert kept["feasible"] and plain["feasible"]
    for key in ("iterations", "objective", "x"):
        assert kept[key] == plain[key], key
    # measured: about 58,000 faults without (a ~6 MB workspace mapped afresh at each of 34
    # iterations), about 8,600 with (the build's pages and the first iteration's)
    assert plain["faults"] > 20_000, plain
    assert kept["faults"] < plain["faults"] / 5, (kept, plain)


def test_keep_freed_memory_is_set_once_and_reports_it(monkeypatch):
    """The first call decides for the process; later calls return that decision unchanged."""
    first = heap.keep_freed_memory()
    assert heap.keep_freed_memory() is first
    monkeypatch.setattr(heap, "_done", None)
    monkeypatch.setenv("DYNCONTACT_KEEP_MALLOC", "1")
    assert heap.keep_freed_memory() is False
