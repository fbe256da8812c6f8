"""Rotations and small geometric helpers shared by the whole package.

Convention: Tait-Bryan angles rpy = (roll, pitch, yaw) [rad] with R = Rz(yaw) Ry(pitch) Rx(roll).
A contact frame has its z axis along the outward surface normal.
"""

from __future__ import annotations

import numpy as np

TWO_PI = 2.0 * np.pi


def wrap_angle(angle: np.ndarray | float) -> np.ndarray | float:
    """Wrap angles [rad] to [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % TWO_PI - np.pi


def mean_yaw(yaw_a: np.ndarray | float, yaw_b: np.ndarray | float) -> np.ndarray:
    """Circular mean of two yaws [rad]."""
    return wrap_angle(yaw_a + 0.5 * wrap_angle(np.asarray(yaw_b) - yaw_a))


def rot_x(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rpy_to_matrix(rpy: np.ndarray) -> np.ndarray:
    """Rotation matrix R = Rz(yaw) Ry(pitch) Rx(roll) for rpy of shape (..., 3)."""
    rpy = np.asarray(rpy, dtype=float)
    r, p, y = rpy[..., 0], rpy[..., 1], rpy[..., 2]
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    R = np.empty((*rpy.shape[:-1], 3, 3))
    R[..., 0, 0] = cy * cp
    R[..., 0, 1] = cy * sp * sr - sy * cr
    R[..., 0, 2] = cy * sp * cr + sy * sr
    R[..., 1, 0] = sy * cp
    R[..., 1, 1] = sy * sp * sr + cy * cr
    R[..., 1, 2] = sy * sp * cr - cy * sr
    R[..., 2, 0] = -sp
    R[..., 2, 1] = cp * sr
    R[..., 2, 2] = cp * cr
    return R


def matrix_to_rpy(R: np.ndarray) -> np.ndarray:
    """Inverse of :func:`rpy_to_matrix` for R of shape (..., 3, 3); pitch in [-pi/2, pi/2]."""
    R = np.asarray(R, dtype=float)
    pitch = np.arcsin(np.clip(-R[..., 2, 0], -1.0, 1.0))
    roll = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    yaw = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    return wrap_angle(np.stack([roll, pitch, yaw], axis=-1))


def frame_from_normal(normal: np.ndarray, yaw: np.ndarray | float) -> np.ndarray:
    """Contact frame(s) with z along ``normal`` whose x axis has heading ``yaw`` [rad].

    The x axis is the horizontal heading direction projected onto the surface plane, so a foot
    placed with yaw ``yaw`` on a tilted plane still points where the walker looks. For vertical
    normals (walls) the heading is projected the same way; when the heading is parallel to the
    normal, the plane's horizontal direction (z x n) is used instead.

    Args:
        normal: unit normals, shape (..., 3).
        yaw: heading angles [rad], shape (...) broadcastable with normal[..., 0].

    Returns:
        Rotation matrices of shape (..., 3, 3), columns (x, y, z) of the contact frame in world.
    """
    n = np.asarray(normal, dtype=float)
    yaw = np.broadcast_to(np.asarray(yaw, dtype=float), n.shape[:-1])
    heading = np.stack([np.cos(yaw), np.sin(yaw), np.zeros_like(yaw)], axis=-1)
    x = heading - np.sum(heading * n, axis=-1, keepdims=True) * n
    norm = np.linalg.norm(x, axis=-1, keepdims=True)
    # Heading along the normal (facing a wall head-on): use the plane's horizontal direction.
    # (Not world z projected on the plane: an x axis along z is the pitch = -pi/2 gimbal lock of
    # the rpy convention, where a round trip through rpy loses the frame.)
    up = np.broadcast_to(np.array([0.0, 0.0, 1.0]), n.shape)
    alt = np.cross(up, n)
    x = np.where(norm > 1e-6, x, alt)
    x = x / np.linalg.norm(x, axis=-1, keepdims=True)
    y = np.cross(n, x)
    return np.stack([x, y, n], axis=-1)


def polygon_area_normal(vertices: np.ndarray) -> np.ndarray:
    """Area-weighted normal (Newell's method) of a polygon with vertices (N, 3) [m^2]."""
    v = np.asarray(vertices, dtype=float)
    return 0.5 * np.sum(np.cross(v, np.roll(v, -1, axis=0)), axis=0)
