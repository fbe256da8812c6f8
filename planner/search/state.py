"""Search states and their discretisation for duplicate detection (paper section V)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from planner.contact import Stance
from planner.transitions.categories import Move


@dataclass(frozen=True)
class StateGrid:
    """Grid on which two states count as the same node of the search graph.

    Every contact's position is rounded to ``position`` [m] cells (x, y and z) and its yaw to
    ``yaw_deg`` cells; the key is the tuple of (effector, cells) over the stance's contacts. The
    defaults, 0.05 m and 30 deg, are those of the paper's code. The CoM state is not part of the
    key: the first path reaching a stance (or a cheaper one later) defines its CoM state.
    """

    position: float = 0.05
    yaw_deg: float = 30.0

    def key(self, stance: Stance) -> tuple:
        yaw_cell = np.deg2rad(self.yaw_deg)
        out = []
        for c in stance.contacts:
            p = np.floor(c.position / self.position + 0.5).astype(int)
            y = int(np.floor(c.yaw / yaw_cell + 0.5)) % round(360.0 / self.yaw_deg)
            out.append((c.effector, int(p[0]), int(p[1]), int(p[2]), y))
        return tuple(out)


@dataclass(eq=False)
class SearchState:
    """One node of the contact search.

    Attributes:
        stance: the contacts (both feet, optional palms), world frame.
        com: CoM position [m], world frame (predicted by the dynamics oracle).
        com_vel: CoM velocity [m/s], world frame.
        parent: the state this one was reached from (None at the start).
        move: the action from the parent: (effector, new Contact) or (palm, None).
        d_dyn: dynamics cost of the transition from the parent (oracle objective).
        g: path cost from the start along the parent chain (eq. 6 summed).
        key: duplicate-detection key (see :class:`StateGrid`).
        xy: weighted mean contact position on the XY plane [m] (heuristic and eq. 6 distance).
        yaw: mean feet yaw [rad].
    """

    stance: Stance
    com: np.ndarray
    com_vel: np.ndarray
    parent: SearchState | None = None
    move: Move | None = None
    d_dyn: float = 0.0
    g: float = 0.0
    key: tuple = field(default=())
    xy: np.ndarray = field(default_factory=lambda: np.zeros(2))
    yaw: float = 0.0

    def path(self) -> list[SearchState]:
        """States from the start to this one."""
        out, s = [], self
        while s is not None:
            out.append(s)
            s = s.parent
        return out[::-1]
