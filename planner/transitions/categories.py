"""The 10 contact transition categories of Fig. 3 and their canonical feature vectors.

Category index (Fig. 3, 0-based) by initial contacts and action:

====  ======================  =========================  ====
idx   initial contacts        transition                 dim
====  ======================  =========================  ====
0     feet                    move a foot                24
1     feet                    add a palm                 24
2     feet + one palm         move the inner foot        30
3     feet + one palm         move the outer foot        30
4     feet + one palm         break the palm             24
5     feet + one palm         move the palm              30
6     feet + one palm         add the other palm         30
7     feet + both palms       move a foot                36
8     feet + both palms       break a palm               30
9     feet + both palms       move a palm                36
====  ======================  =========================  ====

The inner foot is on the palm's side. Right-side transitions are mirrored to left-side ones
(``mirrored`` True), so one network serves both sides: after mirroring, the moving foot of
categories 0 and 7, the added palm of 1, the existing palm of 2-6 and the moved or broken palm of
8 and 9 are the *left* ones.

Feature vector (all in the canonical frame, see :func:`canonical_frame`): the initial contacts in
``EFFECTORS`` order of their (mirrored) names, 6 values each (x, y, z [m], roll, pitch, yaw [rad]
wrapped to [-pi, pi)), then the new contact's 6 values if there is one, then the initial CoM
position [m] and velocity [m/s]. Mirroring reflects y: (x, y, z) -> (x, -y, z) and
(roll, pitch, yaw) -> (-roll, pitch, -yaw).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from planner.contact import Contact, Stance
from planner.errors import DyncontactError
from planner.geometry import matrix_to_rpy, rpy_to_matrix, wrap_angle
from planner.robot import EFFECTORS, FEET, MIRROR, PALMS

#: A move: (end-effector, new Contact) or (palm, None) to break that palm contact.
Move = tuple[str, Contact | None]


_ONE_PALM = (*FEET, "left_palm")
_POSE = ("x", "y", "z", "roll", "pitch", "yaw")


@dataclass(frozen=True)
class Category:
    """One transition category of Fig. 3, in its canonical (mirrored-to-left) form.

    Attributes:
        index: 0..9.
        initial: the initial contacts, in words.
        transition: the action, in words.
        contacts: canonical initial effectors, in ``EFFECTORS`` order (the features' order).
        moved: canonical effector that moves, is added or breaks contact.
        new: whether the transition makes a new contact (False: a palm breaks contact).
    """

    index: int
    initial: str
    transition: str
    contacts: tuple[str, ...]
    moved: str
    new: bool = True

    @property
    def dim(self) -> int:
        """Feature vector size: 6 per initial contact, 6 for the new contact, CoM state 6."""
        return 6 * len(self.contacts) + (6 if self.new else 0) + 6

    @property
    def palms_before(self) -> int:
        """Palms in contact before the transition."""
        return sum(e in PALMS for e in self.contacts)

    @property
    def palms_after(self) -> int:
        """Palms in contact after the transition."""
        adds = self.moved in PALMS and self.moved not in self.contacts
        return self.palms_before + (1 if adds else 0) - (0 if self.new else 1)

    @property
    def walls_needed(self) -> int:
        """Walls a scene needs for this category (one per palm in contact at either end)."""
        return max(self.palms_before, self.palms_after)

    @property
    def held(self) -> tuple[str, ...]:
        """Feature poses of the contacts kept through the transition: the initial ones
        without the one that moves or breaks (the stance of the swing phase)."""
        return tuple(e for e in self.contacts if e != self.moved)

    @property
    def final(self) -> tuple[str, ...]:
        """Feature poses of the contacts after the transition: the held ones and, if the
        transition makes one, the new contact (``new_<effector>``)."""
        return self.held + ((f"new_{self.moved}",) if self.new else ())

    def feature_names(self) -> list[str]:
        """Names of the entries of the feature vector (canonical mean-feet frame)."""
        names = [f"{e}.{p}" for e in self.contacts for p in _POSE]
        if self.new:
            names += [f"new_{self.moved}.{p}" for p in _POSE]
        return names + [f"com0.{a}" for a in "xyz"] + [f"com_vel0.{a}" for a in "xyz"]


CATEGORIES: tuple[Category, ...] = (
    Category(0, "feet", "move a foot", FEET, "left_foot"),
    Category(1, "feet", "add a palm", FEET, "left_palm"),
    Category(2, "feet + one palm", "move the inner foot", _ONE_PALM, "left_foot"),
    Category(3, "feet + one palm", "move the outer foot", _ONE_PALM, "right_foot"),
    Category(4, "feet + one palm", "break the palm", _ONE_PALM, "left_palm", new=False),
    Category(5, "feet + one palm", "move the palm", _ONE_PALM, "left_palm"),
    Category(6, "feet + one palm", "add the other palm", _ONE_PALM, "right_palm"),
    Category(7, "feet + both palms", "move a foot", EFFECTORS, "left_foot"),
    Category(8, "feet + both palms", "break a palm", EFFECTORS, "left_palm", new=False),
    Category(9, "feet + both palms", "move a palm", EFFECTORS, "left_palm"),
)
FEATURE_DIMS: tuple[int, ...] = tuple(c.dim for c in CATEGORIES)


def feature_names(category: int) -> list[str]:
    """Names of the entries of a category's feature vector (see :class:`Category`)."""
    return CATEGORIES[category].feature_names()


_FLIP = np.array([1.0, -1.0, 1.0])
_FLIP_RPY = np.array([-1.0, 1.0, -1.0])


def _right(effector: str) -> bool:
    return effector.startswith("right")


def classify(stance: Stance, move: Move) -> tuple[int, bool]:
    """(category index, mirrored) of the transition ``move`` from ``stance``.

    Raises:
        DyncontactError: the move is not a valid action of the stance.
    """
    eff, contact = move
    palms = stance.palms
    if contact is None and eff not in palms:
        raise DyncontactError(f"cannot break {eff}: not a palm in contact ({palms})")
    if eff not in EFFECTORS:
        raise DyncontactError(f"unknown end-effector {eff!r}")
    if len(palms) == 0:
        return (0 if eff in FEET else 1), _right(eff)
    if len(palms) == 1:
        p = palms[0]
        mirrored = _right(p)
        if eff in FEET:
            return (2 if _right(eff) == mirrored else 3), mirrored
        if eff == p:
            return (4 if contact is None else 5), mirrored
        return 6, mirrored
    if eff in FEET:
        return 7, _right(eff)
    return (8 if contact is None else 9), _right(eff)


def canonical_frame(stance: Stance) -> tuple[np.ndarray, float]:
    """(origin [m], yaw [rad]) of the canonical frame: the initial stance's mean feet position,
    rotated by its mean feet yaw about the vertical axis."""
    return stance.feet_mean(), stance.feet_yaw()


def _rz_t(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])  # Rz(-yaw)


def poses_to_canonical(
    position: np.ndarray,
    rpy: np.ndarray,
    origin: np.ndarray,
    yaw: float,
    mirrored: np.ndarray | bool,
) -> np.ndarray:
    """World poses (K, 3) + (K, 3) -> (K, 6) canonical poses, mirrored where ``mirrored``."""
    Rt = _rz_t(yaw)
    p = (np.atleast_2d(position) - origin) @ Rt.T
    R = Rt @ rpy_to_matrix(np.atleast_2d(rpy))
    a = matrix_to_rpy(R)
    m = np.broadcast_to(np.asarray(mirrored, dtype=bool), (len(p),))[:, None]
    p = np.where(m, p * _FLIP, p)
    a = np.where(m, wrap_angle(a * _FLIP_RPY), a)
    return np.concatenate([p, a], axis=1)


def vectors_to_canonical(v: np.ndarray, yaw: float, mirrored) -> np.ndarray:
    """World vectors (K, 3) (a velocity) -> canonical frame (no translation)."""
    out = np.atleast_2d(v) @ _rz_t(yaw).T
    m = np.broadcast_to(np.asarray(mirrored, dtype=bool), (len(out),))[:, None]
    return np.where(m, out * _FLIP, out)


def _initial_block(stance: Stance, origin, yaw, mirrored: bool) -> np.ndarray:
    cs = list(stance.contacts)
    names = [MIRROR[c.effector] if mirrored else c.effector for c in cs]
    order = sorted(range(len(cs)), key=lambda i: EFFECTORS.index(names[i]))
    pos = np.array([cs[i].position for i in order])
    rpy = np.array([cs[i].rpy for i in order])
    return poses_to_canonical(pos, rpy, origin, yaw, mirrored).ravel()


def encode_batch(
    stance: Stance, moves: Sequence[Move], com, com_vel
) -> tuple[np.ndarray, np.ndarray, dict[int, tuple[np.ndarray, np.ndarray]]]:
    """Features of many transitions from one stance and one initial CoM state.

    Args:
        moves: K moves of ``stance``.
        com: initial CoM position [m], world; com_vel: initial CoM velocity [m/s], world.

    Returns:
        (categories (K,) int, mirrored (K,) bool, {category: (row indices into moves,
        features (k, dim))}).
    """
    k = len(moves)
    cat = np.empty(k, dtype=int)
    mir = np.empty(k, dtype=bool)
    for i, mv in enumerate(moves):
        cat[i], mir[i] = classify(stance, mv)
    origin, yaw = canonical_frame(stance)
    init = {m: _initial_block(stance, origin, yaw, m) for m in (False, True) if np.any(mir == m)}
    com_c = {
        m: np.concatenate(
            [
                poses_to_canonical(np.asarray(com, float), np.zeros(3), origin, yaw, m)[0, :3],
                vectors_to_canonical(np.asarray(com_vel, float), yaw, m)[0],
            ]
        )
        for m in init
    }
    new_idx = [i for i, mv in enumerate(moves) if mv[1] is not None]
    new = np.zeros((k, 6))
    if new_idx:
        pos = np.array([moves[i][1].position for i in new_idx])
        rpy = np.array([moves[i][1].rpy for i in new_idx])
        new[new_idx] = poses_to_canonical(pos, rpy, origin, yaw, mir[new_idx])
    groups: dict[int, tuple[np.ndarray, np.ndarray]] = {}
    for c in np.unique(cat):
        rows = np.flatnonzero(cat == c)
        has_new = CATEGORIES[c].new
        X = np.stack(
            [
                np.concatenate([init[bool(mir[i])], new[i] if has_new else [], com_c[bool(mir[i])]])
                for i in rows
            ]
        )
        if X.shape[1] != FEATURE_DIMS[c]:
            raise DyncontactError(f"category {c}: feature size {X.shape[1]} != {FEATURE_DIMS[c]}")
        groups[int(c)] = (rows, X)
    return cat, mir, groups


def transition_features(stance: Stance, move: Move, com, com_vel) -> tuple[int, bool, np.ndarray]:
    """(category, mirrored, feature vector) of one transition; see the module docstring."""
    cat, mir, groups = encode_batch(stance, [move], com, com_vel)
    return int(cat[0]), bool(mir[0]), groups[int(cat[0])][1][0]


def com_state_to_world(
    stance: Stance, mirrored, com_c: np.ndarray, com_vel_c: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Inverse map of predicted CoM position/velocity (K, 3) from the canonical frame of
    ``stance`` (mirrored rows un-mirrored) to the world [m], [m/s]."""
    origin, yaw = canonical_frame(stance)
    m = np.broadcast_to(np.asarray(mirrored, dtype=bool), (len(np.atleast_2d(com_c)),))[:, None]
    R = _rz_t(yaw).T
    p = np.where(m, np.atleast_2d(com_c) * _FLIP, np.atleast_2d(com_c)) @ R.T + origin
    v = np.where(m, np.atleast_2d(com_vel_c) * _FLIP, np.atleast_2d(com_vel_c)) @ R.T
    return p, v
