"""Vectorised geometric queries on a set of surfaces (paper section V).

All inputs are batches: K query points or poses at once, tested against every surface with numpy
broadcasting.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from planner.terrain.surface import Surface

EPS = 1e-9


class TerrainQueries:
    """Batched geometry over ``surfaces`` (indices below refer to that sequence)."""

    def __init__(self, surfaces: Sequence[Surface]):
        self.surfaces = tuple(surfaces)
        n_max = max(len(s.vertices) for s in self.surfaces)
        # Pad each polygon to n_max vertices by repeating its last one: the padded edges have zero
        # length, so their in-plane normals are zero and the inside tests ignore them.
        self.vertices = np.stack([_pad(s.vertices, n_max) for s in self.surfaces])  # (S, V, 3)
        self.normals = np.stack([s.normal for s in self.surfaces])  # (S, 3)
        self.kinds = np.array([s.kind for s in self.surfaces])
        edges = np.roll(self.vertices, -1, axis=1) - self.vertices
        inward = np.cross(self.normals[:, None, :], edges)
        norm = np.linalg.norm(inward, axis=2, keepdims=True)
        self.inward = np.where(norm > EPS, inward / np.maximum(norm, EPS), 0.0)  # (S, V, 3)
        self.edges = edges

    def indices(self, kind: str | None) -> np.ndarray:
        """Indices of surfaces of ``kind`` (all when None)."""
        return np.arange(len(self.surfaces)) if kind is None else np.flatnonzero(self.kinds == kind)

    # -- vertical projection --------------------------------------------------------------------
    def project_vertical(self, xy: np.ndarray, kind: str = "ground", max_tilt: float = np.pi / 2.5):
        """Project points straight down (or up) onto the highest surface above or below them.

        Args:
            xy: (K, 2) or (K, 3) points [m]; only x and y are used.
            kind: which surfaces to project on.
            max_tilt: surfaces steeper than this [rad] are ignored.

        Returns:
            (index (K,) int, -1 where no surface lies under the point; z (K,) [m], NaN there;
            normal (K, 3), NaN there).
        """
        p = np.asarray(xy, dtype=float)[:, :2]
        idx = self.indices(kind)
        idx = idx[self.normals[idx, 2] > np.cos(max_tilt)]
        k = len(p)
        if len(idx) == 0:
            return np.full(k, -1), np.full(k, np.nan), np.full((k, 3), np.nan)
        V = self.vertices[idx][:, :, :2]  # (S, V, 2)
        E = self.edges[idx][:, :, :2]
        d = p[:, None, None, :] - V[None]  # (K, S, V, 2)
        cross = E[None, ..., 0] * d[..., 1] - E[None, ..., 1] * d[..., 0]  # (K, S, V)
        inside = np.all(cross >= -1e-12, axis=2)  # CCW from above since n_z > 0
        n = self.normals[idx]  # (S, 3)
        v0 = self.vertices[idx, 0]  # (S, 3)
        z = (
            v0[None, :, 2]
            - (
                n[None, :, 0] * (p[:, None, 0] - v0[None, :, 0])
                + n[None, :, 1] * (p[:, None, 1] - v0[None, :, 1])
            )
            / n[None, :, 2]
        )
        z = np.where(inside, z, -np.inf)
        best = np.argmax(z, axis=1)
        zb = z[np.arange(k), best]
        hit = np.isfinite(zb)
        out_idx = np.where(hit, idx[best], -1)
        out_z = np.where(hit, zb, np.nan)
        out_n = np.where(hit[:, None], self.normals[idx[best]], np.nan)
        return out_idx, out_z, out_n

    # -- footprints -----------------------------------------------------------------------------
    def footprint_inside(
        self,
        surface: np.ndarray,
        position: np.ndarray,
        rotation: np.ndarray,
        size: tuple[float, float],
        margin: float = 0.0,
    ) -> np.ndarray:
        """Whether rectangular footprints lie entirely inside their surfaces' polygons.

        Args:
            surface: (K,) surface indices (-1 counts as outside).
            position: (K, 3) contact frame origins on the surface [m].
            rotation: (K, 3, 3) contact frames (z along the normal; footprint in the x-y plane).
            size: (length, width) of the rectangle [m].
            margin: required clearance from every polygon edge [m].

        Returns:
            (K,) bool.
        """
        surface = np.asarray(surface)
        ok = surface >= 0
        s = np.where(ok, surface, 0)
        lx, ly = 0.5 * size[0], 0.5 * size[1]
        corners_local = np.array([[lx, ly], [-lx, ly], [-lx, -ly], [lx, -ly]])  # (4, 2)
        corners = position[:, None, :] + np.einsum(
            "kij,cj->kci", rotation[:, :, :2], corners_local
        )  # (K, 4, 3)
        V, N = self.vertices[s], self.inward[s]  # (K, V, 3)
        dist = np.einsum("kcvi,kvi->kcv", corners[:, :, None, :] - V[:, None], N)  # (K, 4, V)
        valid = np.linalg.norm(N, axis=2) > 0.5  # ignore padded edges
        inside = np.all((dist >= margin) | ~valid[:, None, :], axis=(1, 2))
        # the corners must also lie in the plane: the frame's z must be the surface normal
        on_plane = np.abs(np.einsum("ki,ki->k", position - V[:, 0], self.normals[s])) < 1e-6
        return ok & inside & on_plane

    def points_inside(
        self, surface: np.ndarray, points: np.ndarray, margin: float = 0.0, plane_tol: float = 1e-6
    ):
        """Whether points (K, 3) lie on their surfaces' planes (within ``plane_tol`` [m]) and
        inside their polygons by ``margin`` [m] (negative: outside by at most that much)."""
        surface = np.asarray(surface)
        s = np.where(surface >= 0, surface, 0)
        V, N = self.vertices[s], self.inward[s]
        dist = np.einsum("kvi,kvi->kv", points[:, None, :] - V, N)
        valid = np.linalg.norm(N, axis=2) > 0.5
        inside = np.all((dist >= margin) | ~valid, axis=1)
        plane = np.abs(np.einsum("ki,ki->k", points - V[:, 0], self.normals[s]))
        return (surface >= 0) & inside & (plane <= plane_tol)

    # -- collision ------------------------------------------------------------------------------
    def box_collides(self, centers: np.ndarray, yaw: np.ndarray, half_extents, kind=None):
        """Separating-axis test of yawed boxes against every surface polygon of ``kind``.

        Args:
            centers: (K, 3) box centres [m].
            yaw: (K,) box yaw about world z [rad].
            half_extents: (3,) half sizes along the box axes [m].
            kind: surfaces to test (None: all).

        Returns:
            (K,) bool, True where a box intersects at least one polygon.
        """
        c = np.asarray(centers, dtype=float)
        yaw = np.broadcast_to(np.asarray(yaw, dtype=float), (len(c),))
        h = np.asarray(half_extents, dtype=float)
        cy, sy = np.cos(yaw), np.sin(yaw)
        axes_box = np.stack(
            [
                np.stack([cy, sy, np.zeros_like(cy)], -1),
                np.stack([-sy, cy, np.zeros_like(cy)], -1),
                np.broadcast_to([0.0, 0.0, 1.0], (len(c), 3)),
            ],
            axis=1,
        )  # (K, 3, 3): rows are box axes
        hit = np.zeros(len(c), dtype=bool)
        for s in self.indices(kind):
            srf = self.surfaces[s]
            V = srf.vertices
            E = np.roll(V, -1, axis=0) - V
            cand = [np.broadcast_to(srf.normal, (len(c), 3)), *axes_box.transpose(1, 0, 2)]
            for b in range(3):
                for e in E:
                    cand.append(np.cross(axes_box[:, b], e))
            A = np.stack(cand, axis=1)  # (K, n_axes, 3)
            A_norm = np.linalg.norm(A, axis=2)
            A = A / np.maximum(A_norm, EPS)[..., None]
            proj_v = np.einsum("kai,vi->kav", A, V)
            r = np.abs(np.einsum("kai,kbi->kab", A, axes_box)) @ h
            pc = np.einsum("kai,ki->ka", A, c)
            separated = (pc - r > proj_v.max(2) + 1e-12) | (pc + r < proj_v.min(2) - 1e-12)
            separated &= A_norm > 1e-9
            hit |= ~np.any(separated, axis=1)
        return hit


def _pad(v: np.ndarray, n: int) -> np.ndarray:
    return np.concatenate([v, np.repeat(v[-1:], n - len(v), axis=0)]) if len(v) < n else v
