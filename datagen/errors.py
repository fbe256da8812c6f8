"""Exception types of the datagen package."""

from __future__ import annotations

from planner.errors import DyncontactError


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
