"""Shared test problems: the standard problems of :mod:`planner.problems` and the stances,
moves, rigid transforms and mirror images the tests build from them.
"""

import numpy as np

from planner.contact import Contact, Stance
from planner.geometry import frame_from_normal, matrix_to_rpy, rot_y, rot_z
from planner.problems import HALF_WIDTH, flat_stance, nominal_com, tilted_rpy, wall_palm
from planner.robot import MIRROR
from planner.scenes.base import stance_on, tile
from planner.terrain import Environment, GoalRegion

__all__ = ["HALF_WIDTH", "flat_stance", "nominal_com", "tilted_rpy", "wall_palm"]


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


def flat_env(length: float = 2.4, width: float = 1.2, goal_x: float = 1.2):
    """A flat slab of ``length`` x ``width`` [m] around the start stance, goal at ``goal_x``."""
    surfaces = (tile(0, (0.5 * length - 0.4, 0.0, 0.0), (length, width)),)
    return Environment("flat", surfaces, stance_on(surfaces, (0.0, 0.0)), GoalRegion((goal_x, 0.0)))


def write_bundle_json(folder, ops, n_in: int, name: str, files: tuple[str, str], **inputs):
    """A one-category bundle.json (category 0) in ``folder``: classifier and regressor with the
    layer ``ops``, ``n_in`` standardised inputs (zero mean, unit std, plus ``inputs`` in the
    input spec) and the weight ``files`` (classifier, regressor) the caller saved there."""
    import json

    net = {
        "input": {"mean": [0.0] * n_in, "std": [1.0] * n_in, **inputs},
        "layers": ops,
        "output": {"offset": [0.0] * 7, "scale": [1.0] * 7},
    }
    meta = {
        "schema": "dyncontact.bundle/1",
        "name": name,
        "objective_units": "si",
        "categories": {
            "0": {"classifier": {**net, "file": files[0]}, "regressor": {**net, "file": files[1]}}
        },
    }
    (folder / "bundle.json").write_text(json.dumps(meta))
