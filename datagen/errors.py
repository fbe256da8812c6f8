"""Exception types of the datagen package.

Every message names the file (or config field), the value found and what was expected.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path

from datagen.layout import MANIFEST
from planner.errors import ConfigError, DyncontactError


class DatasetError(DyncontactError):
    """A dataset version on disk is inconsistent with the request or with itself."""


class ConfigMismatchError(DatasetError):
    """Appending to a version whose generator config differs; names the differing keys."""

    def __init__(self, version_dir: str, differences: dict[str, tuple[object, object]]):
        self.differences = differences
        lines = [
            f"  {k}: dataset has {a!r}, this run has {b!r}" for k, (a, b) in differences.items()
        ]
        super().__init__(
            f"{version_dir} was generated with a different config; refusing to append. "
            f"Differing keys:\n" + "\n".join(lines) + "\nUse a new version= or the same config."
        )


class ShardError(DatasetError):
    """One shard is unreadable, of another format, or holds values no label may have.

    Attributes:
        path: the shard file.
        field: the column or metadata key at fault (``file`` when it cannot be read at all).
        value: what was found.
    """

    def __init__(self, path: Path | str, field: str, value: object, expected: str):
        self.path, self.field, self.value = Path(path), field, value
        super().__init__(f"{path}: {field} is {value}, expected {expected}")


class VerifyError(DatasetError):
    """A version's files disagree with its manifest; lists every bad file.

    Attributes:
        problems: ``(file, what is wrong)`` pairs.
    """

    def __init__(self, version_dir: Path | str, problems: Sequence[tuple[str, str]]):
        self.problems = list(problems)
        lines = "\n".join(f"  {f}: {why}" for f, why in self.problems)
        super().__init__(
            f"{version_dir}: {len(self.problems)} file(s) disagree with {MANIFEST}:\n{lines}\n"
            "See datasets/README.md, 'Verifying and recovering'."
        )


class LockHeldError(DatasetError):
    """Another live run holds the writer lock of a category of a version."""

    def __init__(self, lock: Path, holder: str, category: int, version: str):
        self.lock, self.holder = lock, holder
        super().__init__(
            f"{lock}: another run (pid {holder}) is writing category {category} of version "
            f"{version} ({lock.parent / f'category={category}'}); wait for it or stop it, then "
            "re-run to resume"
        )


class UnitsLostError(DatasetError):
    """A worker died and its work unit could not be completed; the run stopped.

    Attributes:
        units: the units of the category that no shard holds yet (``first..`` onward).
    """

    def __init__(self, category: int, failed_unit: int, first_missing: int, cause: str):
        self.failed_unit, self.first_missing = failed_unit, first_missing
        super().__init__(
            f"category {category}: work unit {failed_unit} was lost ({cause}); units "
            f"{first_missing}.. are not written (every shard on disk is complete). Re-run the "
            "same command to generate them."
        )


class RunConfigError(ConfigError):
    """A value of conf/generate.yaml (or its command-line override) is out of range."""

    def __init__(self, field: str, value: object, valid: str | Iterable[object]):
        self.field, self.value = field, value
        if not isinstance(valid, str):
            valid = "valid choices: " + ", ".join(str(v) for v in valid)
        super().__init__(f"conf/generate.yaml: {field}={value!r} is invalid; {valid}")


class TaskLostError(DatasetError):
    """An executor lost a task: its worker died (and Ray's retries, if any, were spent).

    Attributes:
        task: the task that was lost.
        cause: what the executor reported.
    """

    def __init__(self, task: object, cause: str):
        self.task, self.cause = task, cause
        super().__init__(f"task {task!r} was lost: {cause}")
