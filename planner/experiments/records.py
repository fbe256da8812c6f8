"""The records store: one JSON file per trial under ``results/<name>/trials/``.

A record is written atomically (:mod:`planner.atomic`) once its trial has finished, with
``complete: true`` and the schema ``dyncontact.trial/1``; a run that is interrupted leaves the
finished trials' records and at most a hidden temporary file, so the next run resumes with the
trials that have no valid record. A file that does not parse, lacks the schema or the flag is not
a finished trial (it is run again and overwritten).
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
from pathlib import Path

from planner.atomic import write_text
from planner.plan_file import _clean

SCHEMA = "dyncontact.trial/1"


def trials_dir(out_dir: str | Path) -> Path:
    """The folder of an experiment's trial records."""
    return Path(out_dir) / "trials"


def record_path(out_dir: str | Path, name: str) -> Path:
    """The record file of trial ``name`` (see :class:`planner.experiments.trial.Trial`)."""
    return trials_dir(out_dir) / f"{name}.json"


def write_record(path: str | Path, record: dict) -> Path:
    """Write a finished trial's record (strict JSON, atomically)."""
    rec = {"schema": SCHEMA, **record, "complete": True}
    return write_text(path, json.dumps(_clean(rec), indent=1, allow_nan=False))


def read_record(path: str | Path) -> dict | None:
    """The record at ``path``; None when it is missing, partial or not a finished trial's."""
    try:
        rec = json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(rec, dict) or rec.get("schema") != SCHEMA or rec.get("complete") is not True:
        return None
    return rec


def load_records(out_dir: str | Path) -> list[dict]:
    """Every finished trial's record of an experiment, sorted by trial name."""
    folder = trials_dir(out_dir)
    if not folder.is_dir():
        return []
    recs = (read_record(p) for p in sorted(folder.glob("*.json")))
    return [r for r in recs if r is not None]


def code_version(root: str | Path | None = None) -> str | None:
    """``git describe --always --dirty`` of the checkout, None outside a git work tree."""
    root = Path(root or Path(__file__).resolve().parents[2])
    try:
        out = subprocess.run(
            ["git", "describe", "--always", "--dirty", "--tags"],
            cwd=root,
            capture_output=True,
            text=True,
            timeout=10,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None if out.returncode == 0 else None


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine() -> dict:
    """The machine a trial ran on: host, CPU, core count, Python."""
    return {
        "host": platform.node(),
        "cpu": _cpu_model(),
        "cores": os.cpu_count(),
        "python": platform.python_version(),
    }
