"""Standard transition problems shared by the tests and the benchmarks: feet 0.2 m apart at the
origin facing +x, CoM ``robot.com_height`` above the mean feet position.
"""

from __future__ import annotations

import numpy as np

from planner.contact import Contact, Stance
from planner.geometry import frame_from_normal, matrix_to_rpy, rot_x, rot_y, rot_z
from planner.robot import Robot
from planner.scenes.base import FOOT_HALF_WIDTH as HALF_WIDTH


def flat_stance(x: float = 0.0, yaw: float = 0.0, mu: float = 0.5) -> Stance:
    """Both feet side by side on flat ground, centred at (x, 0, 0), heading ``yaw`` [rad]."""
    c, s = np.cos(yaw), np.sin(yaw)
    contacts = []
    for e, sign in (("left_foot", 1.0), ("right_foot", -1.0)):
        p = np.array([x, 0.0, 0.0]) + sign * HALF_WIDTH * np.array([-s, c, 0.0])
        contacts.append(Contact(e, p, np.array([0.0, 0.0, yaw]), "ground", mu))
    return Stance.of(*contacts)


def nominal_com(stance: Stance, robot: Robot) -> np.ndarray:
    """Nominal CoM [m]: mean feet + [0, 0, com_height]."""
    return stance.feet_mean() + np.array([0.0, 0.0, robot.com_height])


def wall_palm(effector: str, stance: Stance, x: float = 0.1, side: float = 0.5, z: float = 1.2):
    """Palm contact on a vertical wall ``side`` [m] to the left/right of the feet centre."""
    sign = 1.0 if effector == "left_palm" else -1.0
    normal = np.array([0.0, -sign, 0.0])  # wall facing the robot
    rpy = matrix_to_rpy(frame_from_normal(normal, 0.0))
    c = stance.feet_mean()
    return Contact(effector, np.array([c[0] + x, sign * side, z]), rpy, "wall", 0.5)


def tilted_rpy(roll: float, pitch: float, yaw: float = 0.0) -> np.ndarray:
    """rpy of a contact frame tilted by roll/pitch [rad] then yawed [rad]."""
    return matrix_to_rpy(rot_z(yaw) @ rot_y(pitch) @ rot_x(roll))
