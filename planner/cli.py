"""Command-line helpers shared by the entry points."""

from __future__ import annotations

from collections.abc import Sequence


def model_as_reference(argv: Sequence[str]) -> list[str]:
    """Rewrite ``model=NAME`` to ``model_ref=NAME`` in Hydra overrides.

    ``conf/model/`` is the network-architecture config group (``models/train.py model=resmlp``),
    so Hydra would read ``model=cdyn-mlp3x256`` as a group choice. In the planner and report
    commands ``model=`` names a registered model instead; this keeps that spelling working.
    """
    out = []
    for a in argv:
        for prefix in ("model=", "++model=", "+model="):
            if a.startswith(prefix):
                a = "model_ref=" + a[len(prefix) :]
                break
        out.append(a)
    return out


def call_or_exit(fn, *args, **kwargs):
    """``fn(*args, **kwargs)``; a DyncontactError ends the command with its message, not a
    traceback (the entry points' common error handling)."""
    from planner.errors import DyncontactError

    try:
        return fn(*args, **kwargs)
    except DyncontactError as exc:
        raise SystemExit(f"error: {exc}") from None
