"""Forced CoM acceleration of a stance: the smallest acceleration its contact forces can make.

A set of contacts can hold the robot at rest when some forces inside their friction pyramids
cancel gravity. When they cannot (feet on a surface too steep for its friction), every
trajectory on that stance accelerates, at least by

    a_min = min ||sum_i f_i / m + g||_2   over f_i in contact i's pyramid,

a vector [m/s^2] that is zero exactly when the stance can stand still. With each square pyramid
(|f_x|, |f_y| <= c f_z, c = mu / sqrt(2): the optimizer's inner pyramid) spanned by its four
corner rays, this is a nonnegative least-squares problem in the ray weights (the projection of
-g onto the sum of the cones, which is unique). It ignores moments and reach: a necessary
condition for standing still, not a sufficient one.

These vectors, of a transition's held and final stance, are the ``physics`` input features of a
network (:func:`physics_features`), computed from the contact orientations in the features.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from scipy.optimize import nnls

from planner.geometry import rpy_to_matrix

G = 9.81  # [m/s^2]
#: the friction coefficient the physics features assume (rows store none; the training scenes'
#: is 0.5)
FEATURE_MU = 0.5
_EZ = np.array([0.0, 0.0, 1.0])


def pyramid_rays(mu: float) -> np.ndarray:
    """The four corner rays (3, 4) of the inner friction pyramid, contact frame, unit f_z."""
    c = float(mu) / np.sqrt(2.0)
    return np.array([[c, c, 1.0], [c, -c, 1.0], [-c, c, 1.0], [-c, -c, 1.0]]).T


def forced_acceleration(rotations: Sequence[np.ndarray], mu: float) -> np.ndarray:
    """The smallest CoM acceleration (3,) [m/s^2, world frame] contact forces in the pyramids
    of contacts with world-from-contact ``rotations`` (z: the surface normal) can make; gravity
    along -z. Zero when the stance can hold the robot at rest; -g without contacts."""
    if len(rotations) == 0:
        return -G * _EZ
    return _nearest(_generators(np.asarray(rotations)[None], pyramid_rays(mu))[0])


def _generators(rots: np.ndarray, rays: np.ndarray) -> np.ndarray:
    """(N, 3, 4 K): the world-frame corner rays of K contacts' pyramids, contact by contact,
    from their rotations ``rots`` (N, K, 3, 3) and the contact-frame ``rays`` (3, 4)."""
    return np.einsum("nkij,jr->nikr", rots, rays).reshape(len(rots), 3, -1)


def _nearest(gen: np.ndarray) -> np.ndarray:
    """G (gen lam - e_z) for the nonnegative lam nearest to e_z: ``gen`` (3, rays), forces in
    body weights."""
    lam, _ = nnls(gen, _EZ)
    return G * (gen @ lam - _EZ)


def physics_spec(feature_names: list[str], held: Sequence[str], final: Sequence[str]) -> dict:
    """The input spec entry of the physics features: the (roll, pitch, yaw) columns of the
    held and of the final contacts (names of ``feature_names``' poses, e.g. ``left_foot`` or
    ``new_left_palm``) and the friction coefficient."""
    col = {n: i for i, n in enumerate(feature_names)}

    def rpy(names: Sequence[str]) -> list[list[int]]:
        return [[col[f"{e}.{a}"] for a in ("roll", "pitch", "yaw")] for e in names]

    return {"mu": FEATURE_MU, "held": rpy(held), "final": rpy(final)}


def physics_features(x: np.ndarray, spec: Mapping) -> np.ndarray:
    """(N, 6): the forced acceleration [m/s^2] of the held stance, then of the final stance,
    in the frame of the features ``x`` (N, dim) (canonical: z up), per :func:`physics_spec`."""
    x = np.atleast_2d(np.asarray(x, dtype=np.float64))
    rays = pyramid_rays(float(spec["mu"]))
    out = np.empty((len(x), 6))
    for part, cols in ((0, spec["held"]), (3, spec["final"])):
        cols = np.asarray(cols, dtype=int).reshape(-1, 3)
        if len(cols) == 0:
            out[:, part : part + 3] = -G * _EZ
            continue
        angles = np.ascontiguousarray(x[:, cols.ravel()])
        rots = rpy_to_matrix(angles.reshape(len(x), -1, 3))  # (N, contacts, 3, 3)
        gens = _generators(rots, rays)
        # the children of one expansion share their held stance: one solve per distinct one
        seen: dict[bytes, np.ndarray] = {}
        for i, key in enumerate(map(bytes, angles)):
            acc = seen.get(key)
            if acc is None:
                acc = seen[key] = _nearest(gens[i])
            out[i, part : part + 3] = acc
    return out
