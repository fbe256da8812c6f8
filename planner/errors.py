"""Exception types owned by the planner package.

Every message names what was wrong (file, field, value) and, where there is a closed set of
valid choices, lists them.
"""

from __future__ import annotations

from collections.abc import Iterable


class DyncontactError(Exception):
    """Base class of every error raised on purpose by dyncontact."""


class TerrainError(DyncontactError, ValueError):
    """An environment file or surface definition is invalid."""

    def __init__(self, fault: str, *, source: str | None = None, surface: object | None = None):
        parts = []
        if source is not None:
            parts.append(str(source))
        if surface is not None:
            parts.append(f"surface {surface!r}")
        prefix = ": ".join(parts)
        super().__init__(f"{prefix}: {fault}" if prefix else fault)
        self.source = source
        self.surface = surface
        self.fault = fault


class UnknownChoiceError(DyncontactError, KeyError):
    """A name was given that is not one of a closed set of choices."""

    def __init__(self, what: str, value: object, choices: Iterable[object]):
        self.what = what
        self.value = value
        self.choices = sorted(str(c) for c in choices)
        super().__init__(f"unknown {what} {value!r}; valid choices: {', '.join(self.choices)}")

    def __str__(self) -> str:  # KeyError would add quotes around the message
        return self.args[0]


class ConfigError(DyncontactError, ValueError):
    """A configuration value is out of its valid range."""


class CompileWarning(UserWarning):
    """A solver could not be compiled, or a compiled one not loaded (planner.optimizer.compiled):
    it was built uncompiled (the same answers, slower) or compiled again."""
