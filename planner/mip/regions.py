"""Foothold regions of the MIP: each ground polygon as linear constraints on a foot position.

At a fixed foot yaw the contact frame of a surface is fixed (``frame_from_normal(n, yaw)``), so
"the foot rectangle lies inside the polygon" is linear in the foot centre p: for every edge e
with start vertex v_e and in-plane inward unit normal u_e,

    u_e . (p + R c_k - v_e) >= margin  for the 4 corners c_k   <=>   u_e . p >= u_e . v_e + h_e,
    h_e = margin + max_k (-u_e . R c_k),

and "on the plane" is n . p = n . v_0. Without ``footprint`` h_e = margin (the centre only).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.geometry import frame_from_normal
from planner.terrain import Environment
from planner.terrain.surface import Surface


@dataclass(frozen=True)
class Region:
    """One candidate polygon for a foot at the fixed yaw.

    Attributes:
        surface: the terrain surface.
        normal: unit normal (3,); offset: n . p of the plane [m].
        edge_normals: (E, 3) inward in-plane unit normals; edge_rhs: (E,) [m], the rows
            ``edge_normals @ p >= edge_rhs``.
        frame: (3, 3) contact frame (columns x, y, z) at the fixed yaw.
        forward: (min, max) of the polygon's vertices along the heading [m].
    """

    surface: Surface
    normal: np.ndarray
    offset: float
    edge_normals: np.ndarray
    edge_rhs: np.ndarray
    frame: np.ndarray
    forward: tuple[float, float]

    def residuals(self, p: np.ndarray) -> tuple[float, float]:
        """(|plane distance| [m], largest edge violation [m], <= 0 inside) of a foot at p."""
        p = np.asarray(p, dtype=float)
        return abs(float(self.normal @ p) - self.offset), float(
            np.max(self.edge_rhs - self.edge_normals @ p)
        )


def make_region(
    surface: Surface, yaw: float, foot_size: tuple[float, float], margin: float, footprint: bool
) -> Region:
    """The :class:`Region` of ``surface`` for a foot of ``foot_size`` [m] at ``yaw`` [rad]."""
    frame = frame_from_normal(surface.normal, yaw)
    starts, inward = surface.inward_edge_normals()
    rhs = np.einsum("ij,ij->i", inward, starts) + margin
    if footprint:
        hx, hy = 0.5 * foot_size[0], 0.5 * foot_size[1]
        corners = np.array([[sx * hx, sy * hy, 0.0] for sx in (-1, 1) for sy in (-1, 1)])
        world = corners @ frame.T  # (4, 3) corner offsets in the world frame
        rhs = rhs + np.max(-(inward @ world.T), axis=1)
    heading = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    fwd = surface.vertices @ heading
    return Region(
        surface=surface,
        normal=np.asarray(surface.normal, dtype=float),
        offset=float(surface.normal @ surface.vertices[0]),
        edge_normals=np.asarray(inward, dtype=float),
        edge_rhs=rhs,
        frame=frame,
        forward=(float(fwd.min()), float(fwd.max())),
    )


def foot_regions(
    env: Environment,
    yaw: float,
    foot_size: tuple[float, float],
    max_tilt: float,
    margin: float,
    footprint: bool,
) -> list[Region]:
    """Regions of the ground surfaces a foot may stand on (tilt <= ``max_tilt`` [rad])."""
    return [
        make_region(s, yaw, foot_size, margin, footprint)
        for s in env.ground
        if s.tilt <= max_tilt + 1e-12
    ]
