"""Standard transition problems shared by the tests and the benchmarks: stances, moves, initial
states and a flat scene. Feet 0.2 m apart at the origin, facing +x, CoM ``robot.com_height``
above the mean feet position.
"""

from __future__ import annotations

import numpy as np

from planner.contact import Contact, Stance
from planner.geometry import frame_from_normal, matrix_to_rpy, rot_x, rot_y, rot_z
from planner.robot import MIRROR, Robot
from planner.scenes.base import FOOT_HALF_WIDTH as HALF_WIDTH
from planner.scenes.base import stance_on, tile
from planner.terrain import Environment, GoalRegion


def foot(
    effector: str,
    x: float = 0.0,
    y: float | None = None,
    z: float = 0.0,
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0),
    mu: float = 0.5,
) -> Contact:
    """A foot contact; y defaults to +-HALF_WIDTH for the left / right foot."""
    if y is None:
        y = HALF_WIDTH if effector == "left_foot" else -HALF_WIDTH
    return Contact(effector, np.array([x, y, z]), np.array(rpy, dtype=float), "ground", mu)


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


def step(stance: Stance, effector: str, dx: float, dy: float = 0.0, dz: float = 0.0) -> tuple:
    """Move (effector, Contact) displacing a foot by (dx, dy, dz) [m], same orientation."""
    c = stance[effector]
    return effector, Contact(effector, c.position + np.array([dx, dy, dz]), c.rpy, c.surface, c.mu)


def slope_stance(angle: float, mu: float = 0.5) -> Stance:
    """Both feet on a plane tilted by ``angle`` [rad] about the world y axis (pitching up in +x)."""
    rpy = matrix_to_rpy(frame_from_normal(rot_y(-angle)[:, 2], 0.0))
    contacts = []
    for e, y in (("left_foot", HALF_WIDTH), ("right_foot", -HALF_WIDTH)):
        contacts.append(Contact(e, np.array([0.0, y, 0.0]), rpy, "slope", mu))
    return Stance.of(*contacts)


def wall_palm(effector: str, stance: Stance, x: float = 0.1, side: float = 0.5, z: float = 1.2):
    """Palm contact on a vertical wall ``side`` [m] to the left/right of the feet centre."""
    sign = 1.0 if effector == "left_palm" else -1.0
    normal = np.array([0.0, -sign, 0.0])  # wall facing the robot
    rpy = matrix_to_rpy(frame_from_normal(normal, 0.0))
    c = stance.feet_mean()
    return Contact(effector, np.array([c[0] + x, sign * side, z]), rpy, "wall", 0.5)


def transform_contact(c: Contact, rot: np.ndarray, shift: np.ndarray) -> Contact:
    """Contact moved rigidly: position -> rot @ position + shift, frame -> rot @ frame."""
    return Contact(
        c.effector, rot @ c.position + shift, matrix_to_rpy(rot @ c.rotation), c.surface, c.mu
    )


def transform_problem(stance: Stance, move: tuple, com, com_vel, yaw: float, shift) -> tuple:
    """Rotate a transition problem by ``yaw`` [rad] about world z and translate it by ``shift``."""
    rot, shift = rot_z(yaw), np.asarray(shift, dtype=float)
    st = Stance(tuple(transform_contact(c, rot, shift) for c in stance.contacts))
    eff, new = move
    mv = (eff, None if new is None else transform_contact(new, rot, shift))
    return st, mv, rot @ np.asarray(com) + shift, rot @ np.asarray(com_vel)


def mirror_contact(c: Contact) -> Contact:
    """Left/right mirror image (y -> -y) of a contact, on the mirrored end-effector."""
    m = np.diag([1.0, -1.0, 1.0])
    # A mirrored right-handed frame: reflect x and z axes, y = z cross x.
    rot = c.rotation
    x, z = m @ rot[:, 0], m @ rot[:, 2]
    frame = np.stack([x, np.cross(z, x), z], axis=1)
    return Contact(MIRROR[c.effector], m @ c.position, matrix_to_rpy(frame), c.surface, c.mu)


def mirror_problem(stance: Stance, move: tuple, com, com_vel) -> tuple:
    """Mirror a transition problem left/right."""
    m = np.diag([1.0, -1.0, 1.0])
    st = Stance(tuple(mirror_contact(c) for c in stance.contacts))
    eff, new = move
    mv = (MIRROR[eff], None if new is None else mirror_contact(new))
    return st, mv, m @ np.asarray(com), m @ np.asarray(com_vel)


def tilted_rpy(roll: float, pitch: float, yaw: float = 0.0) -> np.ndarray:
    """rpy of a contact frame tilted by roll/pitch [rad] then yawed [rad]."""
    return matrix_to_rpy(rot_z(yaw) @ rot_y(pitch) @ rot_x(roll))


def flat_env(length: float = 2.4, width: float = 1.2, goal_x: float = 1.2):
    """A flat slab of ``length`` x ``width`` [m] around the start stance, goal at ``goal_x``."""
    surfaces = (tile(0, (0.5 * length - 0.4, 0.0, 0.0), (length, width)),)
    return Environment("flat", surfaces, stance_on(surfaces, (0.0, 0.0)), GoalRegion((goal_x, 0.0)))
