"""The humanoid model: mass, support rectangles and reach limits (values in conf/robot/)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.conf import yaml_defaults
from planner.errors import ConfigError, UnknownChoiceError

EFFECTORS: tuple[str, ...] = ("left_foot", "right_foot", "left_palm", "right_palm")
FEET: tuple[str, ...] = ("left_foot", "right_foot")
PALMS: tuple[str, ...] = ("left_palm", "right_palm")
MIRROR: dict[str, str] = {
    "left_foot": "right_foot",
    "right_foot": "left_foot",
    "left_palm": "right_palm",
    "right_palm": "left_palm",
}


def check_effector(name: str) -> str:
    """Return ``name`` if it is an end-effector name, else raise listing the valid ones."""
    if name not in EFFECTORS:
        raise UnknownChoiceError("end-effector", name, EFFECTORS)
    return name


@dataclass(frozen=True)
@yaml_defaults("robot/humanoid.yaml")
class Robot:
    """Centroidal model of the humanoid (defaults: conf/robot/humanoid.yaml).

    Attributes:
        mass: total mass M [kg].
        gravity: gravity vector g in the world frame [m/s^2].
        foot_size: (length along contact x, width along contact y) of the foot rectangle [m].
        palm_size: (length, width) of the palm support rectangle [m].
        com_height: nominal CoM height above the mean feet position [m].
        leg_reach: (min, max) distance from the CoM to a foot contact point [m].
        arm_reach: (min, max) distance from the shoulder to a palm contact point [m].
        hip_offset: (x, y, z) of the left hip in the mean-feet frame [m]; the right one is mirrored.
        shoulder_offset: (x, y, z) of the left shoulder in the mean-feet frame [m]; mirrored right.
        max_foot_tilt: largest surface tilt a foot may stand on [rad].
        name: label used in plan files.
    """

    mass: float
    gravity: tuple[float, float, float]
    foot_size: tuple[float, float]
    palm_size: tuple[float, float]
    com_height: float
    leg_reach: tuple[float, float]
    arm_reach: tuple[float, float]
    hip_offset: tuple[float, float, float]
    shoulder_offset: tuple[float, float, float]
    max_foot_tilt: float
    name: str

    def __post_init__(self) -> None:
        if not self.mass > 0:
            raise ConfigError(f"robot.mass must be > 0 [kg], got {self.mass!r}")
        for key in ("foot_size", "palm_size"):
            val = getattr(self, key)
            if len(val) != 2 or min(val) <= 0:
                raise ConfigError(f"robot.{key} must be two positive lengths [m], got {val!r}")
        for key in ("leg_reach", "arm_reach"):
            lo, hi = getattr(self, key)
            if not 0 <= lo < hi:
                raise ConfigError(
                    f"robot.{key} must be (min, max) with 0 <= min < max, got {(lo, hi)!r}"
                )
        # Hydra passes lists: store tuples so the dataclass stays hashable and immutable.
        for key, val in vars(self).items():
            if not isinstance(val, (str, int, float)):
                object.__setattr__(self, key, tuple(float(v) for v in val))

    @property
    def weight(self) -> float:
        """Body weight M |g| [N]; forces are normalised by it in the optimizer."""
        return self.mass * float(np.linalg.norm(self.gravity))

    def support(self, effector: str) -> tuple[float, float]:
        """Support rectangle (length, width) [m] of an end-effector."""
        check_effector(effector)
        return self.foot_size if effector.endswith("foot") else self.palm_size

    def reach(self, effector: str) -> tuple[float, float]:
        """(min, max) reach [m]: CoM-to-foot for feet, shoulder-to-palm for palms."""
        check_effector(effector)
        return self.leg_reach if effector.endswith("foot") else self.arm_reach

    def shoulder_in_feet_frame(self, effector: str) -> np.ndarray:
        """Shoulder position [m] of a palm's arm in the mean-feet frame."""
        check_effector(effector)
        x, y, z = self.shoulder_offset
        return np.array([x, y if effector.startswith("left") else -y, z])

    def support_dict(self) -> dict[str, list[float]]:
        """{effector: [length, width]} for plan files."""
        return {e: list(self.support(e)) for e in EFFECTORS}
