"""Step adjustment: move an overhanging foot candidate within its surface until it fits.

A candidate whose support rectangle overhangs its polygon is moved to the nearest pose, within
``radius`` [m] in the surface plane and a yaw change among ``yaw_offsets`` [rad], whose rectangle
lies inside the polygon by ``margin`` [m]. For each yaw the shift t (in the contact frame's x-y)
is a 2-D minimum-norm problem over half-planes a_e . t >= b_e, one per polygon edge e (a_e the
edge's inward normal in the contact frame, b_e the corners' worst overhang of that edge); its
solution is 0, the projection onto one edge line or the crossing of two, so every such point is
tried and the shortest feasible one kept. Candidates that already fit are never passed here.
"""

from __future__ import annotations

import itertools

import numpy as np

from planner.geometry import frame_from_normal
from planner.terrain.queries import TerrainQueries

#: slack [m] added to every half-plane, so that a solved shift passes the strict inside test
TOL = 1e-9
#: weight of a yaw change against a shift [m/rad] when choosing among the yaw offsets
YAW_WEIGHT = 0.1


def min_norm_shift(a: np.ndarray, b: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Shortest t (K, 2) with a[:, e] . t >= b[:, e] on every valid edge (NaN when none).

    Args:
        a: (K, E, 2) unit half-plane normals; b: (K, E) offsets [m]; valid: (K, E) bool.
    """
    k, e = b.shape
    i, j = np.array(list(itertools.combinations(range(e), 2))).T
    ai, aj, bi, bj = a[:, i], a[:, j], b[:, i], b[:, j]  # (K, P, 2), (K, P)
    det = ai[..., 0] * aj[..., 1] - ai[..., 1] * aj[..., 0]
    safe = np.where(np.abs(det) > 1e-9, det, np.nan)  # parallel edges: no crossing
    cross = np.stack(
        [(bi * aj[..., 1] - bj * ai[..., 1]) / safe, (ai[..., 0] * bj - aj[..., 0] * bi) / safe], -1
    )
    t = np.concatenate([np.zeros((k, 1, 2)), a * b[..., None], cross], 1)  # (K, C, 2)
    lhs = np.einsum("kci,kei->kce", t, a)
    feasible = np.all((lhs >= b[:, None] - 0.5 * TOL) | ~valid[:, None], 2)
    norm = np.where(feasible, np.linalg.norm(t, axis=2), np.inf)
    best = np.argmin(norm, 1)
    rows = np.arange(k)
    return np.where(np.isfinite(norm[rows, best])[:, None], t[rows, best], np.nan)


def fit_inside(
    queries: TerrainQueries,
    surface: np.ndarray,
    pos: np.ndarray,
    yaw: np.ndarray,
    normal: np.ndarray,
    size: tuple[float, float],
    margin: float,
    radius: float,
    yaw_offsets: np.ndarray,
):
    """Adjusted poses of K overhanging foot candidates on their surfaces.

    Args:
        queries: the scene's terrain queries; surface: (K,) surface indices into it.
        pos: (K, 3) contact positions on the surfaces [m]; yaw: (K,) headings [rad];
        normal: (K, 3) surface normals; size: the support rectangle (length, width) [m].
        margin: clearance from the polygon's edges [m]; radius: largest shift [m];
        yaw_offsets: (Y,) yaw changes to try [rad].

    Returns:
        (pos (K, 3), yaw (K,), frames (K, 3, 3), fits (K,) bool): the nearest fitting pose, and
        the inputs unchanged where none lies within ``radius``.
    """
    k, ny = len(pos), len(yaw_offsets)
    lx, ly = 0.5 * size[0], 0.5 * size[1]
    q = np.array([[lx, ly], [-lx, ly], [-lx, -ly], [lx, -ly]])
    s = np.tile(surface, ny)  # rows: every candidate at each yaw offset in turn
    V, N = queries.vertices[s], queries.inward[s]  # (KY, E, 3)
    valid = np.linalg.norm(N, axis=2) > 0.5
    p0, yy = np.tile(pos, (ny, 1)), np.tile(yaw, ny) + np.repeat(yaw_offsets, k)
    R = frame_from_normal(np.tile(normal, (ny, 1)), yy)
    R2 = R[:, :, :2]  # in-plane axes
    corners = p0[:, None] + np.einsum("kij,cj->kci", R2, q)  # (KY, 4, 3)
    dist = np.einsum("kcei,kei->kce", corners[:, :, None] - V[:, None], N)
    b = np.where(valid, margin + TOL - dist.min(1), 0.0)  # (KY, E): the shift each edge needs
    t = min_norm_shift(np.einsum("kei,kij->kej", N, R2), b, valid)
    shift = np.linalg.norm(t, axis=1)
    cost = np.where(shift <= radius, shift + YAW_WEIGHT * np.abs(yy - np.tile(yaw, ny)), np.inf)
    best = np.argmin(cost.reshape(ny, k), 0) * k + np.arange(k)
    fits = np.isfinite(cost[best])
    p = np.where(
        fits[:, None], p0[best] + np.einsum("kij,kj->ki", R2[best], np.nan_to_num(t[best])), pos
    )
    out_yaw, out_R = np.where(fits, yy[best], yaw), R[best]
    fits &= queries.footprint_inside(surface, p, out_R, size, margin)
    return p, out_yaw, out_R, fits
