"""Command-line helpers shared by the entry points."""

from __future__ import annotations

from planner.errors import DyncontactError


def call_or_exit(fn, *args, **kwargs):
    """``fn(*args, **kwargs)``; a DyncontactError ends the command with its message, not a
    traceback (the entry points' common error handling)."""
    try:
        return fn(*args, **kwargs)
    except DyncontactError as exc:
        raise SystemExit(f"error: {exc}") from None
