"""Environment files, fuzzed: 1,000+ generated malformed files (hypothesis) that only ever raise
the project's own exception types, never a bare KeyError, IndexError, TypeError or NumPy error.

Each example starts from a valid two-tile scene and breaks it: a field replaced by an arbitrary
YAML value (nested lists and mappings, NaN, inf, huge numbers, text), a field deleted, an unknown
field added, the text truncated or mangled, or bytes that are no UTF-8. The file is written to
disk and read back by :meth:`Environment.load`, as the planner reads ``env=file``.
"""

from __future__ import annotations

import json
import math
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from planner.errors import DyncontactError
from planner.terrain import Environment
from tests.problems import flat_env

EXAMPLES = 1000
BASE = flat_env(goal_x=0.8).to_dict()
BASE["surfaces"] = BASE["surfaces"][:2]  # small documents keep YAML parsing fast

scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**30), max_value=10**30),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, -1, 1e308, -1e-320, "ground", "wall", "left_foot", "", "nan"]),
    st.text(max_size=8),
)
values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=3)
    ),
    max_leaves=6,
)


def _paths(node, prefix=()):
    """Every key path into a nested document (the root included)."""
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, (*prefix, i))


PATHS = list(_paths(BASE))


def _mutate(doc, path, op, value):
    if not path:
        return value if op == "replace" else doc
    parent = doc
    for k in path[:-1]:
        parent = parent[k]
    key = path[-1]
    if op == "replace":
        parent[key] = value
    elif op == "delete":
        del parent[key]
    elif isinstance(parent[key], dict):
        parent[key]["extra"] = value
    elif isinstance(parent[key], list):
        parent[key].append(value)
    return doc


@st.composite
def malformed_files(draw) -> tuple[str, bytes]:
    doc = json.loads(json.dumps(BASE))
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(PATHS))
        try:
            doc = _mutate(
                doc, path, draw(st.sampled_from(["replace", "delete", "add"])), draw(values)
            )
        except (KeyError, IndexError, TypeError):
            pass  # an earlier mutation removed the path; the document stays as it is
    suffix = draw(st.sampled_from([".yaml", ".json"]))
    if suffix == ".json":
        text = json.dumps(doc, allow_nan=True).encode()
    else:
        dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
        text = yaml.dump(doc, Dumper=dumper, allow_unicode=True).encode()
    damage = draw(st.sampled_from(["none", "none", "truncate", "splice", "bytes"]))
    if damage == "truncate":
        text = text[: draw(st.integers(0, len(text)))]
    elif damage == "splice":
        at = draw(st.integers(0, len(text)))
        text = text[:at] + draw(st.binary(max_size=6)) + text[at:]
    elif damage == "bytes":
        text = draw(st.binary(max_size=64))
    return suffix, text


def test_malformed_environment_files_raise_only_project_errors():
    t0 = time.process_time()
    counts = {"loaded": 0, "refused": 0}
    faults: dict[str, int] = {}
    with tempfile.TemporaryDirectory() as tmp:

        @settings(
            max_examples=EXAMPLES,
            deadline=None,
            database=None,
            derandomize=True,
            suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
        )
        @given(malformed_files())
        def check(file):
            suffix, text = file
            path = Path(tmp) / f"scene{suffix}"
            path.write_bytes(text)
            with warnings.catch_warnings():
                warnings.simplefilter("error", RuntimeWarning)  # NumPy overflow counts as a bug
                with np.errstate(all="raise"):
                    try:
                        env = Environment.load(path)
                    except DyncontactError as exc:
                        counts["refused"] += 1
                        msg = str(exc)
                        assert str(path) in msg, msg  # every refusal names the file
                        key = msg.split(": ", 1)[-1].split(" ")[0:3]
                        faults[" ".join(key)] = faults.get(" ".join(key), 0) + 1
                        return
                    counts["loaded"] += 1
                    assert math.isfinite(env.goal.radius) and env.surfaces
                    env.bounds()
                    env.queries.project_vertical(np.array([env.goal.center]))

        check()
    total = counts["loaded"] + counts["refused"]
    common = sorted(faults.items(), key=lambda kv: -kv[1])[:8]
    print(
        f"\n{total} generated environment files: {counts['refused']} refused with a "
        f"DyncontactError naming the file, {counts['loaded']} valid and loaded; no other "
        f"exception type ({time.process_time() - t0:.1f} s CPU). Most common faults: {common}"
    )
    assert total >= 1000 and counts["refused"] >= 500
